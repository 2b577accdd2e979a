"""The simulated eye cameras: offscreen renders, lens distortion, and the true pixel of a world point."""

import math

import cv2
import numpy as np
import pytest
from nico._core import sim
from nico.body.kinematics import PERIPHERAL_CAMERAS as PERIPHERAL
from scene_helpers import ball_outline, random_reach_posture, set_posture

CAMERAS = ["left_eye_peripheral", "left_eye_foveal", "right_eye_peripheral", "right_eye_foveal"]


def green_blob(image):
    """Centroid (u, v) and area [px²] of the saturated green hand ball; (None, 0) if absent."""
    rgb = image.astype(np.int32)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    v, u = np.nonzero((g > 30) & (2 * r < g) & (2 * b < g))
    return (np.array([u.mean(), v.mean()]) if len(u) else None), len(u)


def visible_ball_postures(world, renderer, count, width=320, height=240, seed=7):
    """Seeded random head and right-arm postures in which both peripheral cameras see the whole hand ball.

    Postures where the hand hides part of the ball are skipped: a partly hidden ball's centroid is not its
    centre. Yields (posture, ball position, [(image, projection, centroid)] per peripheral camera).
    """
    rng = np.random.default_rng(seed)
    found = 0
    for _ in range(2000):
        posture = random_reach_posture(world, rng)
        set_posture(world, **posture)
        ball = world.site_position("right_hand_ball")
        projections = [renderer.project(cam, ball, width, height) for cam in PERIPHERAL]
        if any(p is None or not (20 < p[0] < width - 20 and 20 < p[1] < height - 20) for p in projections):
            continue
        views = []
        for cam, projection in zip(PERIPHERAL, projections, strict=True):
            image = renderer.render(cam, width, height)
            centroid, area = green_blob(image)
            if area < 0.93 * ball_outline(renderer, cam, ball, width, height)[1]:
                break
            views.append((image, projection, centroid))
        if len(views) == 2:
            yield posture, ball, views
            found += 1
            if found == count:
                return
    raise AssertionError(f"only {found} of {count} postures show the whole hand ball in both cameras")


def test_every_camera_renders_every_resolution_with_the_right_shape(renderer, world):
    set_posture(world)
    assert renderer.camera_names == ["observer", *CAMERAS]  # the scene's third-person view, then the robot's
    assert sim.supported_resolutions() == [(80, 60), (160, 120), (320, 240), (640, 480)]
    assert renderer.offscreen_size[0] >= 640 and renderer.offscreen_size[1] >= 480
    for camera in CAMERAS:
        for width, height in sim.supported_resolutions():
            for distorted in (False, True):
                image = renderer.render(camera, width, height, distorted=distorted)
                assert image.shape == (height, width, 3) and image.dtype == np.uint8
                assert image.flags.c_contiguous and image.flags.owndata  # the C++ render wrote it in place
                assert image.std() > 5.0, f"{camera} {width}x{height} is blank"


def test_render_writes_into_a_caller_buffer(renderer, world):
    set_posture(world)
    out = np.zeros((240, 320, 3), np.uint8)
    assert renderer.render("left_eye_peripheral", out=out) is out
    assert np.array_equal(out, renderer.render("left_eye_peripheral"))
    with pytest.raises(ValueError, match=r"shape \(240, 320, 3\)"):
        renderer.render("left_eye_peripheral", out=np.zeros((240, 320, 4), np.uint8))
    with pytest.raises(ValueError, match="uint8"):
        renderer.render("left_eye_peripheral", out=np.zeros((240, 320, 3), np.float32))
    with pytest.raises(ValueError, match="C-contiguous"):
        renderer.render("left_eye_peripheral", out=np.zeros((240, 640, 3), np.uint8)[:, ::2])


def test_unknown_camera_is_a_clear_error(renderer):
    with pytest.raises(ValueError, match=r"unknown camera 'nose_camera'.*left_eye_peripheral"):
        renderer.render("nose_camera")
    with pytest.raises(ValueError, match="unknown camera"):
        renderer.project("nose_camera", np.zeros(3))


def test_unsupported_resolution_is_a_clear_error(renderer):
    with pytest.raises(
        ValueError, match=r"unsupported camera resolution 300x200; supported: 80x60, .*640x480"
    ):
        renderer.render("left_eye_peripheral", 300, 200)
    with pytest.raises(ValueError, match="1280x960"):
        renderer.render_stereo(1280, 960, left=PERIPHERAL[0], right=PERIPHERAL[1])


def test_intrinsics_follow_the_mujoco_projection(renderer):
    k = renderer.intrinsics("left_eye_peripheral", 320, 240)
    assert k.fx == k.fy == pytest.approx(120.0 / math.tan(math.radians(32.5)))
    assert (k.cx, k.cy) == (159.5, 119.5)  # pixel centres at integers: w/2 - 0.5, h/2 - 0.5
    np.testing.assert_allclose(k.K, [[k.fx, 0, k.cx], [0, k.fy, k.cy], [0, 0, 1]])
    pose = renderer.camera_to_world("left_eye_peripheral")
    assert renderer.project("left_eye_peripheral", pose[:3, 3] - 0.3 * pose[:3, 2]) is None  # behind


def test_hand_ball_in_a_stereo_pair_lands_where_its_projection_says(world, renderer, tmp_path):
    """Done-when (c): both peripheral cameras see the hand ball within 2 px of its true projection."""
    errors = []
    for index, (posture, ball, _) in enumerate(visible_ball_postures(world, renderer, count=5)):
        set_posture(world, **posture)
        for width, height in ((320, 240), (640, 480)):
            pair = renderer.render_stereo(width, height, left=PERIPHERAL[0], right=PERIPHERAL[1])
            marked = []
            for cam, image in zip(PERIPHERAL, pair, strict=True):
                projection = renderer.project(cam, ball, width, height)
                centroid, _ = green_blob(image)
                errors.append(np.linalg.norm(centroid - projection))
                assert errors[-1] < 2.0, f"posture {index} {cam} {width}x{height}: {centroid} vs {projection}"
                # and closer still to where the ball's outline puts the centre of its image
                outline_centre, _ = ball_outline(renderer, cam, ball, width, height)
                assert np.linalg.norm(centroid - outline_centre) < 1.0, (
                    f"posture {index} {cam} {width}x{height}"
                )
                bgr = np.ascontiguousarray(image[:, :, ::-1])
                cv2.drawMarker(
                    bgr, tuple(int(round(c)) for c in projection), (255, 0, 255), cv2.MARKER_CROSS, 9
                )
                marked.append(bgr)
            cv2.imwrite(str(tmp_path / f"stereo_{index}_{width}x{height}.png"), np.hstack(pair)[:, :, ::-1])
            cv2.imwrite(str(tmp_path / f"stereo_{index}_{width}x{height}_marked.png"), np.hstack(marked))
    print(
        f"hand ball centroid vs projection: max {max(errors):.2f} px, {len(errors)} views; PNGs: {tmp_path}"
    )


def test_distortion_moves_the_ball_as_the_lens_model_predicts(world, renderer):
    # of several fully visible postures, the one with the ball farthest from the left image's centre while
    # its undistorted image stays inside the pinhole image
    k = renderer.intrinsics("left_eye_peripheral")

    def ideal_offset(candidate):
        set_posture(world, **candidate[0])
        u, v = renderer.project("left_eye_peripheral", candidate[1], distorted=False) - [k.cx, k.cy]
        return math.hypot(u, v) if abs(u) < k.cx - 20 and abs(v) < k.cy - 20 else 0.0

    posture, ball, _ = max(visible_ball_postures(world, renderer, count=4, seed=11), key=ideal_offset)
    set_posture(world, **posture)
    for cam in PERIPHERAL:
        ideal, distorted = (renderer.render(cam, distorted=d) for d in (False, True))
        assert np.abs(ideal.astype(int) - distorted.astype(int)).mean() > 5.0
        measured = green_blob(distorted)[0] - green_blob(ideal)[0]
        predicted = renderer.project(cam, ball, distorted=True) - renderer.project(cam, ball, distorted=False)
        assert np.linalg.norm(predicted) > 3.0
        assert np.linalg.norm(measured - predicted) < 0.5, (
            f"{cam}: moved {measured}, lens model says {predicted}"
        )
        # barrel distortion (K1 < 0) pulls the ball toward the image centre
        off_centre = renderer.project(cam, ball, distorted=False) - [k.cx, k.cy]
        assert predicted @ off_centre < 0.0


def test_set_distortion_configures_a_camera_lens(world, renderer):
    set_posture(world)
    camera = "right_eye_foveal"
    default = renderer.distortion(camera)
    assert (default.k1, default.k2) == (-0.10, 0.02)
    assert renderer.distortion("left_eye_peripheral").k1 == -0.25
    try:
        renderer.set_distortion(camera, 0.0, 0.0)
        assert np.array_equal(renderer.render(camera), renderer.render(camera, distorted=False))
        with pytest.raises(ValueError, match="folds back"):
            renderer.set_distortion(camera, sim.RadialDistortion(k1=-30.0))
    finally:
        renderer.set_distortion(camera, default)
    assert renderer.distortion(camera).k1 == -0.10
