"""Camera calibration from rendered chessboards: OpenCV's calibrateCamera and stereoCalibrate
on images the simulator renders through its distorting lens, checked against the simulator's true lens.

The board is the mocap body ``chessboard`` of ``models/props/chessboard.xml``, which every robot's
calibration scene includes: 9 x 7 squares of 18 mm (8 x 6 inner corners) with a white border; its front face
is the body's local z = 0 plane, facing +z. Poses are drawn in the camera's frame (OpenCV: x right, y down,
z forward) and placed in the world through ``CameraRenderer.camera_to_world``. Object points are in mm, so the
stereo translation is in mm, as ``nico.core.vision.StereoRig`` expects (X_right = R X_left + t).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import cv2
import numpy as np

from nico.core import robot_description, vision
from nico.core.geometry import axis_angle_matrix, matrix_quaternion
from nico.core.robot_description import RobotDescription

BOARD_BODY = "chessboard"
#: Inner corners of the board (columns along the board's local x, rows along its local -y).
BOARD_INNER = (8, 6)
BOARD_SQUARE_MM = 18.0
#: Half extent of the board including its white border [mm] (local x, local y).
BOARD_HALF_EXTENT_MM = (4.5 * BOARD_SQUARE_MM + BOARD_SQUARE_MM, 3.5 * BOARD_SQUARE_MM + BOARD_SQUARE_MM)
CALIBRATION_FLAGS = cv2.CALIB_ZERO_TANGENT_DIST | cv2.CALIB_FIX_K3


@dataclass
class CalibrationConfig:
    """Everything that determines a calibration run (written as config.json next to the results)."""

    views: int = 25  # board views per peripheral camera
    stereo_views: int = 15  # views seen by both peripheral cameras
    width: int = 640
    height: int = 480
    distance_mm: tuple[float, float] = (200.0, 450.0)
    max_tilt_deg: float = 35.0
    max_roll_deg: float = 20.0
    margin_px: float = 8.0  # the whole board (with its border) at least this far inside the image
    seed: int = 0
    robot: str = ""  #: the robot's description (robot.toml); "" = Nico's
    scene: str = "calibration"  #: the robot's scene role
    cameras: tuple[str, ...] = ()  #: its stereo pair, left first; () = the robot's cameras.left and .right
    true_k1: dict[str, float] = field(default_factory=dict)  # lens to set in the simulator (default lens)
    true_k2: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not self.cameras:
            self.cameras = (self.description.left_camera, self.description.right_camera)

    @property
    def description(self) -> RobotDescription:
        return robot_description.load(self.robot)


def board_object_points() -> np.ndarray:
    """(48, 3) float32 inner-corner positions in the board frame [mm], in findChessboardCorners' row order."""
    cols, rows = BOARD_INNER
    i, j = np.meshgrid(np.arange(cols), np.arange(rows))
    x = (i.ravel() - (cols - 1) / 2.0) * BOARD_SQUARE_MM
    y = ((rows - 1) / 2.0 - j.ravel()) * BOARD_SQUARE_MM
    return np.stack([x, y, np.zeros_like(x)], axis=1).astype(np.float32)


def board_outline_points() -> np.ndarray:
    """(4, 3) corners of the board with its border, in the board frame [mm]."""
    hx, hy = BOARD_HALF_EXTENT_MM
    return np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]], float)


# Board frame -> camera frame with the board facing the camera upright: local x -> x (right),
# local y -> -y (up), local z (the face normal) -> -z (toward the camera).
_FACING = np.diag([1.0, -1.0, -1.0])


def random_board_pose(
    rng: np.random.Generator, config: CalibrationConfig, k: vision.CameraModel
) -> tuple[np.ndarray, np.ndarray]:
    """A random board pose (R, t [mm]) in the frame of a camera whose nominal intrinsics are ``k``: board
    point p -> R p + t."""
    distance = rng.uniform(*config.distance_mm)
    # Direction of the board centre: half the views anywhere on the image, half near its corners.
    if rng.uniform() < 0.5:  # anywhere
        fu, fv = rng.uniform(-0.1, 1.1), rng.uniform(-0.1, 1.1)
    else:  # toward an image corner, where the distortion is strongest
        fu, fv = rng.uniform(0.0, 0.3), rng.uniform(0.0, 0.3)
        fu, fv = (fu if rng.uniform() < 0.5 else 1.0 - fu), (fv if rng.uniform() < 0.5 else 1.0 - fv)
    u, v = fu * (config.width - 1), fv * (config.height - 1)
    ray = np.array([(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0])
    tilt = math.radians(config.max_tilt_deg)
    r = (
        axis_angle_matrix([0, 0, 1], rng.uniform(-1, 1) * math.radians(config.max_roll_deg))
        @ axis_angle_matrix([1, 0, 0], rng.uniform(-tilt, tilt))
        @ axis_angle_matrix([0, 1, 0], rng.uniform(-tilt, tilt))
        @ _FACING
    )
    return r, ray / np.linalg.norm(ray) * distance


class BoardScene:
    """The calibration scene: a World with the robot at its power-on posture (its camera_calibration posture:
    the arms out of view), its renderer, the mocap board and the cameras' nominal intrinsics (the model's)."""

    def __init__(self, config: CalibrationConfig):
        from nico._core import sim

        self.config = config
        robot = config.description
        # The Simulator owns the World and its mocap Scene control; it is never ticked here.
        self.simulator = sim.Simulator(robot.scene(config.scene))
        self.nominal = vision.peripheral_rig_from_model(config.width, config.height, robot=robot).left
        self.world = self.simulator.world
        self.world.reset_to_keyframe(robot.power_on_keyframe)
        q = self.world.joint_positions.copy()
        for joint, position in robot.camera_calibration_posture.items():  # the arms out of view
            q[self.world.joint_index(joint)] = position
        self.world.joint_positions = q
        self.world.forward_kinematics()
        self.scene = self.simulator.scene
        self.renderer = sim.CameraRenderer(self.world)
        for camera in config.cameras:
            lens = self.renderer.distortion(camera)
            k1 = config.true_k1.get(camera, lens.k1)
            k2 = config.true_k2.get(camera, lens.k2)
            self.renderer.set_distortion(camera, k1, k2)
        self.poses = {c: np.asarray(self.renderer.camera_to_world(c)) for c in config.cameras}

    def true_lens(self, camera: str) -> tuple[float, float]:
        lens = self.renderer.distortion(camera)
        return lens.k1, lens.k2

    def place_board(self, camera: str, r_cam: np.ndarray, t_cam_mm: np.ndarray) -> None:
        """Puts the board at pose (R, t [mm]) in `camera`'s frame."""
        pose = self.poses[camera]
        r_world = pose[:3, :3] @ r_cam
        t_world = pose[:3, :3] @ (t_cam_mm / 1000.0) + pose[:3, 3]
        self.scene.set_pose(BOARD_BODY, t_world, matrix_quaternion(r_world))

    def board_in(self, camera: str, reference: str, r_ref: np.ndarray, t_ref_mm: np.ndarray):
        """The pose given in `reference`'s frame, expressed in `camera`'s frame."""
        a, b = self.poses[reference], self.poses[camera]
        rel = np.linalg.inv(b) @ a  # reference frame -> camera frame [m]
        return rel[:3, :3] @ r_ref, rel[:3, :3] @ t_ref_mm + rel[:3, 3] * 1000.0

    def fits(self, camera: str, r_cam: np.ndarray, t_cam_mm: np.ndarray) -> bool:
        """True when the whole board with its border images inside `camera` with the margin."""
        pose = self.poses[camera]
        w, h, m = self.config.width, self.config.height, self.config.margin_px
        for p in board_outline_points():
            world = pose[:3, :3] @ ((r_cam @ p + t_cam_mm) / 1000.0) + pose[:3, 3]
            px = self.renderer.project(camera, world, w, h)
            if px is None or not (m <= px[0] <= w - 1 - m and m <= px[1] <= h - 1 - m):
                return False
        return True

    def true_corners(self, camera: str, r_cam: np.ndarray, t_cam_mm: np.ndarray) -> np.ndarray:
        pose = self.poses[camera]
        out = []
        for p in board_object_points().astype(float):
            world = pose[:3, :3] @ ((r_cam @ p + t_cam_mm) / 1000.0) + pose[:3, 3]
            out.append(self.renderer.project(camera, world, self.config.width, self.config.height))
        return np.array(out, float)

    def render(self, camera: str) -> np.ndarray:
        return self.renderer.render(camera, self.config.width, self.config.height)


def find_corners(image: np.ndarray, expected: np.ndarray | None = None) -> np.ndarray | None:
    """(48, 2) sub-pixel inner corners of the board in an RGB image, or None if not found.

    findChessboardCorners may start from either end of the (symmetric under 180 deg) board; with the
    expected (true) corners given, the order that matches them is returned.
    """
    gray = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
    flags = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
    found, corners = cv2.findChessboardCorners(gray, BOARD_INNER, flags=flags)
    if not found:
        return None
    criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 100, 1e-4)
    corners = cv2.cornerSubPix(gray, corners, (4, 4), (-1, -1), criteria).reshape(-1, 2).astype(float)
    if expected is not None:
        flipped = corners[::-1]
        if (
            np.linalg.norm(flipped - expected, axis=1).mean()
            < np.linalg.norm(corners - expected, axis=1).mean()
        ):
            corners = flipped
        if np.linalg.norm(corners - expected, axis=1).max() > 3.0:
            return None  # a wrong detection
    return corners


def _sample_views(
    board: BoardScene,
    cameras: tuple[str, ...],
    count: int,
    rng: np.random.Generator,
    on_view: Callable[[], None] | None,
) -> dict:
    """`count` board views seen (and detected) by every camera in `cameras` (poses drawn in the first)."""
    ref = cameras[0]
    views: dict = {"corners": {c: [] for c in cameras}, "truth": {c: [] for c in cameras}, "images": []}
    rejected = 0
    while len(views["images"]) < count:
        if rejected > 50 * count:
            raise RuntimeError(f"only {len(views['images'])} of {count} board views found for {cameras}")
        r, t = random_board_pose(rng, board.config, board.nominal)
        in_cams = {c: board.board_in(c, ref, r, t) for c in cameras}
        if not all(board.fits(c, *in_cams[c]) for c in cameras):
            rejected += 1
            continue
        board.place_board(ref, r, t)
        detections, images = {}, {}
        for c in cameras:
            images[c] = board.render(c)
            truth = board.true_corners(c, *in_cams[c])
            detections[c] = (find_corners(images[c], truth), truth)
        if any(d[0] is None for d in detections.values()):
            rejected += 1
            continue
        for c in cameras:
            views["corners"][c].append(detections[c][0].astype(np.float32))
            views["truth"][c].append(detections[c][1])
        views["images"].append(images)
        if on_view is not None:
            on_view()
    return views


def _camera_model(k: np.ndarray, d: np.ndarray, width: int, height: int) -> vision.CameraModel:
    d = np.asarray(d, float).ravel()
    return vision.CameraModel(width, height, k[0, 0], k[1, 1], k[0, 2], k[1, 2], d[0], d[1])


def _rel_error(value: float, truth: float) -> float:
    return abs(value - truth) / abs(truth) if truth != 0 else abs(value)


def calibrate(
    config: CalibrationConfig | None = None,
    on_view: Callable[[], None] | None = None,
    keep_images: bool = False,
) -> dict:
    """Renders the board views, calibrates each peripheral camera and the pair; returns the metrics.

    The result has ``rig`` (a vision.StereoRig at the calibration resolution), ``cameras`` (per camera:
    reprojection_px, k1/k2 true and recovered with relative errors, fx/fy/cx/cy true and recovered),
    ``stereo`` (reprojection_px, baseline_mm, R, t), and the summary ``reprojection_px``,
    ``k1_rel_error``, ``k2_rel_error`` (max over the cameras). With keep_images, ``images`` holds the
    first mono view per camera and the first stereo pair.
    """
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)  # OpenCV's threads sum in no fixed order: with one, a seed fixes the calibration
    try:
        return _calibrate(config or CalibrationConfig(), on_view, keep_images)
    finally:
        cv2.setNumThreads(threads)


def _calibrate(config: CalibrationConfig, on_view: Callable[[], None] | None, keep_images: bool) -> dict:
    start = time.perf_counter()
    rng = np.random.default_rng(config.seed)
    board = BoardScene(config)
    size = (config.width, config.height)
    objp = board_object_points()
    per_camera, models, mono_views = {}, {}, {}
    centre = np.array([(config.width - 1) / 2.0, (config.height - 1) / 2.0])
    for camera in config.cameras:
        views = _sample_views(board, (camera,), config.views, rng, on_view)
        mono_views[camera] = views
        rms, k, d, _, _ = cv2.calibrateCamera(
            [objp] * config.views, views["corners"][camera], size, None, None, flags=CALIBRATION_FLAGS
        )
        models[camera] = _camera_model(k, d, *size)
        true_k1, true_k2 = board.true_lens(camera)
        truth_k = board.renderer.intrinsics(camera, *size)
        detection = np.concatenate(views["corners"][camera]) - np.concatenate(views["truth"][camera])
        per_camera[camera] = {
            "views": config.views,
            "reprojection_px": float(rms),
            "k1": float(d.ravel()[0]),
            "k2": float(d.ravel()[1]),
            "true_k1": true_k1,
            "true_k2": true_k2,
            "k1_rel_error": _rel_error(float(d.ravel()[0]), true_k1),
            "k2_rel_error": _rel_error(float(d.ravel()[1]), true_k2),
            "fx": float(k[0, 0]),
            "fy": float(k[1, 1]),
            "cx": float(k[0, 2]),
            "cy": float(k[1, 2]),
            "true_fx": truth_k.fx,
            "true_fy": truth_k.fy,
            "true_cx": truth_k.cx,
            "true_cy": truth_k.cy,
            "corner_error_rms_px": float(np.sqrt((detection**2).sum(axis=1).mean())),
            # How far out the views reach: largest corner distance from the image centre / half diagonal.
            "coverage_radius": float(
                np.max(np.linalg.norm(np.concatenate(views["corners"][camera]) - centre, axis=1))
                / np.linalg.norm(centre + 0.5)
            ),
        }
    left, right = config.cameras[0], config.cameras[1]
    stereo_views = _sample_views(board, (left, right), config.stereo_views, rng, on_view)

    def _matrices(model: vision.CameraModel) -> tuple[np.ndarray, np.ndarray]:
        k = np.ascontiguousarray(np.array(model.camera_matrix, float))
        return k, np.ascontiguousarray(np.array(model.distortion_coefficients, float).reshape(1, -1))

    kl, dl = _matrices(models[left])
    kr, dr = _matrices(models[right])
    rms, _, _, _, _, r, t, _, _ = cv2.stereoCalibrate(
        [objp] * config.stereo_views,
        stereo_views["corners"][left],
        stereo_views["corners"][right],
        kl,
        dl,
        kr,
        dr,
        size,
        flags=cv2.CALIB_FIX_INTRINSIC,
    )
    t = np.asarray(t, float).ravel()
    true_rel = np.linalg.inv(board.poses[right]) @ board.poses[left]
    rig = vision.StereoRig(models[left], models[right], np.asarray(r, float), t)
    metrics = {
        "config": _config_dict(config),
        "cameras": per_camera,
        "stereo": {
            "views": config.stereo_views,
            "reprojection_px": float(rms),
            "baseline_mm": float(np.linalg.norm(t)),
            "true_baseline_mm": float(np.linalg.norm(true_rel[:3, 3]) * 1000.0),
            "t_mm": t.tolist(),
            "true_t_mm": (true_rel[:3, 3] * 1000.0).tolist(),
            "rotation_error_deg": float(
                math.degrees(np.linalg.norm(cv2.Rodrigues(np.asarray(r, float) @ true_rel[:3, :3].T)[0]))
            ),
            "R": np.asarray(r, float).tolist(),
        },
        "reprojection_px": max(max(c["reprojection_px"] for c in per_camera.values()), float(rms)),
        "k1_rel_error": max(c["k1_rel_error"] for c in per_camera.values()),
        "k2_rel_error": max(c["k2_rel_error"] for c in per_camera.values()),
        "wall_s": time.perf_counter() - start,
        "rig": rig,
    }
    if keep_images:
        metrics["images"] = {
            "mono": {c: mono_views[c]["images"][0][c] for c in config.cameras},
            "stereo": (stereo_views["images"][0][left], stereo_views["images"][0][right]),
        }
    return metrics


def _config_dict(config: CalibrationConfig) -> dict:
    d = asdict(config)
    d["distance_mm"] = list(config.distance_mm)
    d["cameras"] = list(config.cameras)
    return d


def write_results(metrics: dict, folder: Path) -> dict[str, Path]:
    """Writes stereo.yaml and <camera>.yaml (nico.core.vision's format) in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    rig: vision.StereoRig = metrics["rig"]
    paths = {"stereo": folder / "stereo.yaml"}
    vision.save_stereo_yaml(str(paths["stereo"]), rig)
    for camera, model in zip(metrics["config"]["cameras"], (rig.left, rig.right), strict=True):
        paths[camera] = folder / f"{camera}.yaml"
        vision.save_camera_yaml(str(paths[camera]), model)
    return paths


def plain_metrics(metrics: dict) -> dict:
    """The JSON-serialisable part of calibrate()'s result."""
    return {k: v for k, v in metrics.items() if k not in ("rig", "images")}
