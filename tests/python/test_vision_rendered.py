"""Stereo vision on simulator images: the hand ball triangulated by nico.core.vision's pipeline from
rendered peripheral stereo pairs lies within the quantisation-predicted bound of the truth.

Truth: the site right_hand_ball in the eye frame, i.e. the left peripheral camera's OpenCV frame (x right,
y down, z forward) from CameraRenderer.camera_to_world, in mm. The bound is the pipeline's own
StereoEstimate.bound_mm: the +-0.5 px quantisation box of both corrected centroids mapped through the
triangulation (nico/vision/triangulation.hpp).
"""

import numpy as np
import pytest
from nico.body.kinematics import PERIPHERAL_CAMERAS as PERIPHERAL
from nico.core import vision
from scene_helpers import ball_outline, random_reach_posture, set_posture

#: A view counts as unoccluded when the green pixels cover at least this fraction of the ball outline.
OCCLUSION_AREA_FRACTION = 0.93


def eye_frame_mm(renderer, world_point):
    """A world point [m] in the eye frame (left peripheral camera, x right, y down, z forward) [mm]."""
    pose = np.asarray(renderer.camera_to_world("left_eye_peripheral"))
    return pose[:3, :3].T @ (np.asarray(world_point) - pose[:3, 3]) * 1000.0


def green_area(image):
    """Pixels of the saturated green hand ball (a truth-side check for occlusion, not the pipeline)."""
    rgb = image.astype(np.int32)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return int(np.count_nonzero((g > 30) & (2 * r < g) & (2 * b < g)))


def visible_ball_views(world, renderer, count, width, height, seed=11):
    """Seeded random head and right-arm postures in which both peripheral cameras see the whole hand ball.

    The pipeline segments the corrected (undistorted) image, which for a barrel lens shows less than the
    raw one, so "seen" means: the ball's ideal image lies inside the corrected image with a margin, and
    the hand does not hide part of it in the raw render. Yields (truth_eye_mm, left, right).
    """
    rng = np.random.default_rng(seed)
    rig = vision.peripheral_rig_from_model(width, height)
    found = 0
    for _ in range(20000):
        posture = random_reach_posture(world, rng)
        set_posture(world, **posture)
        ball = world.site_position("right_hand_ball")
        truth = eye_frame_mm(renderer, ball)
        if truth[2] < 3.0 * vision.BALL_RADIUS_MM:
            continue
        # Semi-major axis of the ball's ideal image, elongated by 1 + r^2 toward the image edge.
        slope = (truth[0] ** 2 + truth[1] ** 2) / truth[2] ** 2
        margin = rig.left.fy * vision.BALL_RADIUS_MM / truth[2] * (1.0 + slope) + 5.0
        ideal = [rig.left.project_ideal(truth), rig.right.project_ideal(rig.to_right(truth))]
        if any(
            p is None or not (margin < p[0] < width - 1 - margin and margin < p[1] < height - 1 - margin)
            for p in ideal
        ):
            continue
        images = []
        for cam in PERIPHERAL:  # left first: most rejected postures are already rejected there
            image = renderer.render(cam, width, height)
            outline = ball_outline(renderer, cam, ball, width, height, rim_points=180)[1]
            if green_area(image) < OCCLUSION_AREA_FRACTION * outline:
                break
            images.append(image)
        if len(images) < 2:
            continue
        left, right = images
        yield truth, left, right
        found += 1
        if found == count:
            return
    raise AssertionError(f"only {found} of {count} postures show the whole hand ball in both cameras")


def triangulation_errors(world, renderer, rig, count, width, height):
    pipeline = vision.ball_pipeline(rig, method="outline")
    errors, bounds, invisible = [], [], []
    for truth, left, right in visible_ball_views(world, renderer, count, width, height):
        o = pipeline.locate(left, right, "hand_ball")
        if not o.visible:
            invisible.append(o.reason)
            continue
        errors.append(float(np.linalg.norm(np.asarray(o.position_mm) - truth)))
        bounds.append(o.estimate.bound_mm)
    return np.array(errors), np.array(bounds), invisible


def check_within_bound(world, renderer, rig, count, width, height):
    """Every view is seen and every error lies within bound_mm."""
    errors, bounds, invisible = triangulation_errors(world, renderer, rig, count, width, height)
    assert not invisible, invisible
    assert len(errors) == count
    ratio = errors / bounds
    assert np.all(ratio <= 1.0), f"{np.sum(ratio > 1.0)} of {count} beyond the bound, max {ratio.max():.2f}x"
    return errors, bounds


# The views admit a ball up to 7% hidden (OCCLUSION_AREA_FRACTION): the hand box cuts into the ball, and
# from many postures the hand or forearm hides a rim of it. The blob centroid moves away from the hidden
# part: at 640x480 it lay (+0.04, -0.40) px from the ellipse centre on average in the left view and
# (-0.28, -0.45) px in the right one, up to 1.6 px, and 2 of 100 postures (seed 11) reached 1.2x the bound;
# with the arm's geoms hidden from the renderer the same postures gave (+0.08, -0.18) and (+0.02, -0.15) px,
# all within 0.33x. That remainder is the lower (darker) rim, whose edge pixels blended with a bright
# background fail the saturation threshold sooner. So ball_pipeline fits the predicted outline to the blob's
# edge, leaving out the points inside it (the occluder's edge), with each edge point placed by the local
# coverage across it (StereoPipelineConfig.fit_outline, BlobParams.keep_edge): all 100 within the bound at
# both resolutions, max 0.52x at 640x480 and 0.39x at 320x240 (centroids: 1.20x and 0.63x), mean offsets
# under 0.06 px.


def test_ball_within_the_quantisation_bound_at_320x240(world, renderer):
    errors, bounds = check_within_bound(
        world, renderer, vision.peripheral_rig_from_model(320, 240), 30, 320, 240
    )
    assert np.median(errors) < 1.0


def test_ball_within_the_tighter_bound_at_640x480(world, renderer):
    errors, bounds = check_within_bound(
        world, renderer, vision.peripheral_rig_from_model(640, 480), 15, 640, 480
    )
    assert np.median(errors) < 0.6


def test_bound_halves_from_320x240_to_640x480(world, renderer):
    """Same postures (same seed): the 640x480 bound is about half the 320x240 one."""
    rig320, rig640 = vision.peripheral_rig_from_model(320, 240), vision.peripheral_rig_from_model(640, 480)
    truths = np.array([t for t, _, _ in visible_ball_views(world, renderer, 10, 320, 240)])
    b320 = vision.perception_errors(rig320, truths)["bound_mm"]
    b640 = vision.perception_errors(rig640, truths)["bound_mm"]
    assert np.all(b640 < 0.6 * b320)


def test_ball_with_the_calibrated_rig(world, renderer):
    """The rig calibrated from rendered chessboards (640x480) scaled to 320x240 works as well as the truth."""
    from nico.robot import camera_calibration as cc

    calibrated = cc.calibrate(cc.CalibrationConfig(views=12, stereo_views=6, seed=5))["rig"].scaled_to(
        320, 240
    )
    errors, bounds = check_within_bound(world, renderer, calibrated, 20, 320, 240)
    assert np.median(errors) < 1.0


def test_out_of_view_ball_is_not_visible(world, renderer):
    set_posture(world)  # home: the right hand ball is not in front of the eyes
    ball = world.site_position("right_hand_ball")
    rig = vision.peripheral_rig_from_model(320, 240)
    truth = eye_frame_mm(renderer, ball)
    left, right = rig.project(truth)
    assert left is None or not rig.left.contains(left)
    o = vision.ball_pipeline(rig).locate(
        *renderer.render_stereo(320, 240, left=PERIPHERAL[0], right=PERIPHERAL[1]), "hand_ball"
    )
    assert not o.visible and "absent" in o.reason
    assert not vision.perception_errors(rig, truth[None])["visible"][0]


@pytest.mark.slow
@pytest.mark.parametrize("width,height", [(320, 240), (640, 480)])
def test_ball_within_bound_over_100_postures(world, renderer, width, height):
    """The criterion: every one of 100 random postures within the bound, at both resolutions."""
    rig = vision.peripheral_rig_from_model(width, height)
    errors, bounds = check_within_bound(world, renderer, rig, 100, width, height)
    print(
        f"{width}x{height}: error mean {errors.mean():.3f} p95 {np.percentile(errors, 95):.3f} max "
        f"{errors.max():.3f} mm; bound mean {bounds.mean():.3f} min {bounds.min():.3f} "
        f"max {bounds.max():.3f} mm; max error/bound {np.max(errors / bounds):.2f}"
    )
