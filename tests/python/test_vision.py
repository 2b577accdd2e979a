"""nico.core.vision from Python: numpy images in, the model files' rig and colours, errors as exceptions."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from nico.core import vision as V


def _background(width: int, height: int) -> np.ndarray:
    img = np.empty((height, width, 3), np.uint8)
    img[: height // 2] = (200, 202, 205)
    img[height // 2 :] = (158, 140, 122)
    return img


def _render(rig: V.StereoRig, balls: list[V.SphereSpec]) -> tuple[np.ndarray, np.ndarray]:
    left = _background(rig.left.width, rig.left.height)
    right = _background(rig.right.width, rig.right.height)
    options = V.RenderOptions(ambient=0.45)
    V.render_spheres(rig, False, balls, left, options)
    V.render_spheres(rig, True, balls, right, options)
    return left, right


def _rgb8(preset: str) -> list[int]:
    return [round(c * 255) for c in V.colour_preset(preset).rgb]


def _reach_points(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    z = rng.uniform(150, 450, 4 * n)
    pts = np.column_stack(
        [22.5 + rng.uniform(-0.45, 0.45, z.size) * z, rng.uniform(-0.3, 0.3, z.size) * z, z]
    )
    rig80 = V.StereoRig.nico_default(80, 60)
    ok = V.perceive_points(rig80, pts, V.AnalyticOptions(border_margin_px=1.0))["visible"]
    return pts[ok][:n]


def test_rig_and_colours_come_from_the_model_files():
    rig = V.peripheral_rig_from_model(320, 240)
    assert rig.is_parallel()
    assert rig.baseline_mm == pytest.approx(V.NICO_BASELINE_MM)
    assert rig.left.fy == pytest.approx(V.StereoRig.nico_default(320, 240).left.fy)
    colours = {c.object: c.range for c in V.object_colours_from_model()}
    assert list(colours)[:2] == ["hand_ball", "target_ball"]
    assert colours["hand_ball"].contains(60, 255, 230)  # rgba 0 0.9 0 -> H = 60
    assert colours["target_ball"].contains(8, 255, 255)  # rgba 1 0.25 0 -> H = 7.5
    for preset in V.colour_presets():
        h, s, v = V.rgb_to_hsv(*(round(c * 255) for c in preset.rgb))
        owners = [name for name, r in colours.items() if r.contains(h, s, v)]
        assert len(owners) <= 1, (preset.name, owners)


def test_camera_model_round_trips_and_scales():
    cam = V.CameraModel.nico_peripheral(640, 480)
    p = np.array([30.0, -20.0, 300.0])
    raw = cam.project(p)
    ideal = cam.undistort_pixel(raw)
    np.testing.assert_allclose(ideal, cam.normalised_to_pixel(p[:2] / p[2]), atol=1e-9)
    assert cam.project(np.array([0.0, 0.0, -1.0])) is None
    small = cam.scaled_to(80, 60)
    assert small.fx == pytest.approx(cam.fx / 8)
    assert small.cx == pytest.approx(39.5)
    np.testing.assert_array_equal(cam.camera_matrix[2], [0, 0, 1])
    with pytest.raises(ValueError, match="aspect ratio"):
        cam.scaled_to(640, 400)


def test_lookup_table_agrees_with_opencv_within_one_pixel():
    for width, height in V.RESOLUTIONS:
        cam = V.CameraModel.nico_peripheral(width, height)
        mx, my = cv2.initUndistortRectifyMap(
            cam.camera_matrix,
            cam.distortion_coefficients,
            None,
            cam.camera_matrix,
            (width, height),
            cv2.CV_32FC1,
        )
        lut = V.UndistortLut(cam)
        np.testing.assert_allclose(lut.map_x, mx, atol=1e-3)
        np.testing.assert_allclose(lut.map_y, my, atol=1e-3)
        fixed = lut.fixed_map.astype(float)
        assert np.abs(fixed[..., 0] - mx).max() <= 0.5 + 1e-3
        assert np.abs(fixed[..., 1] - my).max() <= 0.5 + 1e-3
        # An image that encodes its own coordinates, corrected both ways.
        ys, xs = np.mgrid[0:height, 0:width]
        coords = np.dstack([xs & 255, ys & 255, (xs >> 8) | ((ys >> 8) << 4)]).astype(np.uint8)
        ours = lut.apply(coords)
        theirs = cv2.remap(coords, mx, my, cv2.INTER_NEAREST)

        def decode(img):
            b = img[..., 2].astype(int)
            return img[..., 0] + ((b & 15) << 8), img[..., 1] + ((b >> 4) << 8)

        (ax, ay), (bx, by) = decode(ours), decode(theirs)
        assert max(np.abs(ax - bx).max(), np.abs(ay - by).max()) <= 1


def test_images_are_wrapped_not_copied_and_views_work():
    cam = V.CameraModel.nico_peripheral(320, 240)
    lut = V.UndistortLut(cam)
    raw = np.random.default_rng(0).integers(0, 256, (240, 320, 3), dtype=np.uint8)
    out = np.zeros_like(raw)
    result = lut.apply(raw, out=out)
    assert result is out
    np.testing.assert_array_equal(out, lut.apply(raw))
    # A strided view (every other column of a wider image) is accepted and gives the same answer.
    wide = np.zeros((240, 640, 3), np.uint8)
    wide[:, ::2] = raw
    np.testing.assert_array_equal(lut.apply(wide[:, ::2]), out)
    padded = np.zeros((240, 400, 3), np.uint8)  # rows 400 pixels apart: wrapped as is, not copied
    padded[:, :320] = raw
    np.testing.assert_array_equal(lut.apply(padded[:, :320]), out)
    readonly = raw.copy()
    readonly.setflags(write=False)
    np.testing.assert_array_equal(lut.apply(readonly), out)
    grey = lut.apply(raw[..., 0].copy())
    assert grey.shape == (240, 320)
    with pytest.raises(ValueError, match="read-only"):
        lut.apply(raw, out=readonly)


def test_pipeline_locates_rendered_balls_within_the_bound():
    for width, height in ((320, 240), (640, 480)):
        rig = V.peripheral_rig_from_model(width, height)
        pipe = V.ball_pipeline(rig, V.object_colours_from_model(), method="outline")
        hand, target = np.array([-20.0, 30.0, 260.0]), np.array([60.0, -20.0, 330.0])
        left, right = _render(
            rig,
            [
                V.SphereSpec(hand, V.BALL_RADIUS_MM, _rgb8("green")),
                V.SphereSpec(target, V.BALL_RADIUS_MM, _rgb8("red_orange")),
            ],
        )
        seen = {o.object: o for o in pipe.process(left, right)}
        for name, truth in (("hand_ball", hand), ("target_ball", target)):
            o = seen[name]
            assert o.visible, o.reason
            assert np.linalg.norm(o.position_mm - truth) <= o.estimate.bound_mm
            assert o.left.area_px > 20
        assert not seen["obj_LL"].visible
        assert seen["obj_LL"].reason == "left: absent; right: absent"
        only = pipe.process(left, right, ["target_ball"])
        assert [o.object for o in only] == ["target_ball"]
        np.testing.assert_allclose(
            pipe.locate(left, right, "hand_ball").position_mm, seen["hand_ball"].position_mm
        )
        # The straightforward OpenCV pipeline finds the same blobs.
        ref = {o.object: o for o in V.reference_process(pipe, left, right)}
        np.testing.assert_allclose(
            ref["hand_ball"].left.centroid_px, seen["hand_ball"].left.centroid_px, atol=0.05
        )


def test_not_visible_and_bgr_frames():
    rig = V.StereoRig.nico_default(320, 240)
    pipe = V.ball_pipeline(rig)
    # Straddling the left border of the left image.
    edge_x = (-0.5 - rig.left.cx) / rig.left.fx * 250.0
    left, right = _render(rig, [V.SphereSpec([edge_x, 0.0, 250.0], V.BALL_RADIUS_MM, _rgb8("green"))])
    o = pipe.locate(left, right, "hand_ball")
    assert not o.visible
    assert o.left.status == V.BlobStatus.CUT
    assert o.reason.startswith("left: cut")
    # Out of view.
    left, right = _render(rig, [V.SphereSpec([900.0, 0.0, 100.0], V.BALL_RADIUS_MM, _rgb8("green"))])
    assert pipe.locate(left, right, "hand_ball").reason == "left: absent; right: absent"
    # BGR frames need the BGR order.
    left, right = _render(rig, [V.SphereSpec([0.0, 0.0, 250.0], V.BALL_RADIUS_MM, _rgb8("red_orange"))])
    params = V.BlobParams(order=V.ChannelOrder.BGR)
    bgr = V.StereoPipeline(rig, config=V.StereoPipelineConfig(blob=params, sphere_radius_mm=V.BALL_RADIUS_MM))
    assert bgr.locate(left[..., ::-1], right[..., ::-1], "target_ball").visible
    assert pipe.locate(left, right, "target_ball").visible
    assert not pipe.locate(left[..., ::-1], right[..., ::-1], "target_ball").visible  # orange reads as blue


def test_bad_input_raises_value_error():
    rig = V.StereoRig.nico_default(160, 120)
    pipe = V.StereoPipeline(rig)
    good = np.zeros((120, 160, 3), np.uint8)
    for bad, message in (
        (np.zeros((120, 160, 3), np.float32), "uint8"),
        (np.zeros((120, 160), np.uint8), "shape"),
        (np.zeros((240, 320, 3), np.uint8), "160x120"),
        (np.zeros((0, 160, 3), np.uint8), "empty"),
        (None, "None"),
    ):
        with pytest.raises(ValueError, match=message):
            pipe.process(good, bad)
    with pytest.raises(ValueError, match="unknown object"):
        pipe.locate(good, good, "unicorn")
    assert issubclass(V.VisionError, ValueError)
    with pytest.raises(ValueError):
        V.CameraModel(320, 240, -1.0, 1.0, 0.0, 0.0)
    with pytest.raises(ValueError):
        V.StereoPipeline(rig, config=V.StereoPipelineConfig(half_px=-1.0))
    with pytest.raises(ValueError, match="not saturated"):
        V.HsvRange.around_rgb(0.5, 0.5, 0.5)


def test_yaml_files(tmp_path):
    rig = V.StereoRig(
        V.CameraModel.nico_peripheral(640, 480),
        V.CameraModel(640, 480, 380.0, 379.0, 321.0, 238.0, -0.24, 0.07),
        np.eye(3),
        np.array([-44.8, 0.2, 0.1]),
    )
    path = tmp_path / "stereo.yml"
    rig.save(str(path))
    back = V.StereoRig.load(str(path))
    np.testing.assert_allclose(back.t, rig.t)
    assert back.right.k1 == pytest.approx(-0.24)
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)  # readable by plain OpenCV
    assert fs.getNode("left_camera_matrix").mat().shape == (3, 3)
    fs.release()
    cam_path = tmp_path / "left.yml"
    V.save_camera_yaml(str(cam_path), rig.left)
    assert V.load_camera_yaml(str(cam_path)).fx == pytest.approx(rig.left.fx)
    with pytest.raises(FileNotFoundError):
        V.load_stereo_yaml(str(tmp_path / "missing.yml"))
    corrupt = tmp_path / "corrupt.yml"
    corrupt.write_text("%YAML:1.0\n---\nleft_camera_matrix: [1, 2\n")
    with pytest.raises(ValueError, match="corrupt.yml"):
        V.load_stereo_yaml(str(corrupt))


def test_analytic_perception_error_within_bound_and_tighter_at_640():
    points = _reach_points(100, 4)
    assert len(points) == 100
    means = {}
    for width, height in ((320, 240), (640, 480)):
        rig = V.StereoRig.nico_default(width, height)
        r = V.perception_errors(rig, points)
        assert r["visible"].all()
        assert (r["error_mm"] <= r["bound_mm"] * (1 + 1e-9)).all()
        means[width] = (r["error_mm"].mean(), r["bound_mm"].mean())
        exact = V.perception_errors(rig, points, quantise=False)
        assert np.nanmax(exact["error_mm"]) < 1e-6
    assert means[640][1] < 0.55 * means[320][1]
    assert means[640][0] < 0.7 * means[320][0]


def test_analytic_perception_reports_not_visible():
    rig = V.StereoRig.nico_default(320, 240)
    pts = np.array([[0.0, 0.0, -100.0], [np.nan, 0.0, 200.0], [2000.0, 0.0, 100.0], [20.0, 10.0, 300.0]])
    r = V.perception_errors(rig, pts)
    np.testing.assert_array_equal(r["visible"], [False, False, False, True])
    assert np.isnan(r["perceived_mm"][:3]).all()
    assert V.perceive_point(rig, pts[0]).reason == "behind the left camera"
    assert V.perceive_point(rig, pts[1]).reason == "non-finite point"
    z = V.triangulate_pixels(rig, np.array([160.0, 120.0]), np.array([160.0, 120.0]))
    assert not z.valid and "disparity" in z.reason


def test_a_partly_hidden_ball_is_reported_not_located():
    rig = V.StereoRig.nico_default(320, 240)
    left, right = _render(rig, [V.SphereSpec([10.0, 0.0, 200.0], V.BALL_RADIUS_MM, _rgb8("green"))])
    assert (
        V.ball_pipeline(rig, min_area_fraction=0.7, method="outline").locate(left, right, "hand_ball").visible
    )
    u = int(round(rig.left.cx + rig.left.fx * 10.0 / 200.0))
    left[:, u:] = (40, 40, 40)  # a dark hand covers the ball's right half in the left view
    o = V.ball_pipeline(rig, min_area_fraction=0.7, method="outline").locate(left, right, "hand_ball")
    assert not o.visible
    assert o.reason.startswith("left: partly hidden (")
    assert V.ball_pipeline(rig, method="outline").locate(left, right, "hand_ball").visible  # off by default
    # The thesis's centroid has no model of the ball's image to tell: it locates the half ball anyway.
    assert V.ball_pipeline(rig, min_area_fraction=0.7).locate(left, right, "hand_ball").visible
    with pytest.raises(V.VisionError, match="min_area_fraction"):
        V.ball_pipeline(rig, min_area_fraction=1.5, method="outline")


def test_the_centroid_is_the_blobs_and_a_hidden_rim_pulls_it_but_not_the_outline():
    rig = V.StereoRig.nico_default(320, 240)
    truth = np.array([10.0, 0.0, 200.0])
    left, right = _render(rig, [V.SphereSpec(truth, V.BALL_RADIUS_MM, _rgb8("green"))])
    radius_px = rig.left.fx * V.BALL_RADIUS_MM / truth[2]
    u = int(round(rig.left.cx + rig.left.fx * truth[0] / truth[2] + 0.5 * radius_px))
    left[:, u:] = (40, 40, 40)  # a dark hand covers the ball's right rim in the left view
    centroid = V.ball_pipeline(rig).locate(left, right, "hand_ball")
    assert centroid.visible, centroid.reason
    # "centroid" (the default) triangulates the two blobs' centroids as they are
    plain = V.triangulate_pixels(
        rig, centroid.left.centroid_px, centroid.right.centroid_px, V.PixelDomain.CORRECTED
    )
    np.testing.assert_allclose(centroid.position_mm, plain.position_mm, atol=1e-9)
    outline = V.ball_pipeline(rig, method="outline").locate(left, right, "hand_ball")
    centroid_error = np.linalg.norm(centroid.position_mm - truth)
    outline_error = np.linalg.norm(outline.position_mm - truth)
    assert centroid_error > 5.0  # the cut blob's centroid lies off the ball's centre in the left view
    assert outline_error < 0.2 * centroid_error
    with pytest.raises(V.VisionError, match="ball method"):
        V.ball_pipeline(rig, method="hough")
