"""The caregiver's head pose from the robot's foveal camera (thesis §6.2, Fig. 6.5).

The robot looks at its caregiver with the head upright (the ``home`` posture, where the Fig. 6.5 eye frame
is defined) through ``left_eye_foveal``, the long-focal camera whose image the face fills. The C++
``HeadPoseEstimator`` finds the facial features by colour (the blue irises and the markers on the nose tip
and the mouth, ``models/nico/scene_joint_attention.xml``), undistorts their centroids and solves for the
head's rotation with ``cv::solvePnP``; the features' layout and colours are read here from the model.

Directions are unit vectors in the eye frame [X right, Y down, Z toward the caregiver], relative to the
reference pose [0, 0, -1] (looking straight at the robot), as in ``nico.skills.attention.protocols``.

Measured (``python -m nico.skills.attention.head_pose``, 300 poses of the caregivers' range, seed 7): mean
error 0.17 deg at 640x480 (p95 0.32, max 0.48), 0.40 deg at 320x240, every pose found; about 1 ms per
estimate beside 60-80 ms per 640x480 render.

Rendering dominates a watched frame, and the floor half of that: with ``view=True`` the camera renders a copy
of the scene that draws only the caregiver (``caregiver_view_scene``), kept at the robot's joint angles and
her head's pose before every frame. The robot's body, the table and the objects lie outside the foveal view
and leave the image unchanged; the floor (a band at the horizon behind her) and the sky are left out, and
the background is black. ``bench/bench_attention.py`` measures the time and the head-pose error both ways.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import hashlib
import json
import os
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np

from nico._core import sim
from nico._core.vision import (
    CameraModel,
    FacialFeature,
    HeadPose,
    HeadPoseConfig,
    HeadPoseEstimator,
    HsvRange,
)
from nico.body.kinematics import eye_from_world
from nico.core.geometry import matrix_quaternion, quaternion_matrix
from nico.core.paths import scene_path
from nico.core.robot_description import NICO
from nico.skills.attention.caregiver import OBJECTS_MM, REFERENCE_POSE, direction_to, slerp, unit

#: The robot's camera that watches the caregiver.
CAMERA = NICO.foveal_camera
HEAD_BODY = "caregiver_head"
#: The site on the head's facing axis (its z axis).
GAZE_SITE = "caregiver_gaze"
#: The feature geoms; features of one colour are listed as they appear left to right in the image.
FEATURE_GEOMS = ("caregiver_right_eye", "caregiver_left_eye", "caregiver_nose_tip", "caregiver_mouth_mark")
#: Hue half-width of the feature thresholds [OpenCV units of 2 deg]: the marker hues lie >= 19 deg from every
#: object and ball colour.
HUE_HALF_WIDTH = 2
#: Saturation floor of the feature thresholds: skin and hair stay below ~150 when rendered.
SATURATION_MIN = 180
#: The bodies whose geoms the caregiver's view draws: her head, and her body with the chair behind her.
VIEW_BODIES = (HEAD_BODY, "caregiver_body")
#: A geom group the renderer does not draw (MuJoCo's default visual options show groups 0-2).
HIDDEN_GROUP = "3"


@functools.cache
def caregiver_view_scene(scene: str = "joint_attention") -> Path:
    """A copy of the scene's MJCF, its included files written in, in which every geom outside
    ``VIEW_BODIES`` (the robot's too) is in the hidden group and the sky is left out (black behind her: her
    features are the estimator's, none of them sky), beside links to the model folder's other files (the
    robot description the simulator reads beside a scene). In the temporary folder, named by the model
    folder and the copy's text: every process of a run shares one."""
    source = scene_path(scene)
    root = ET.parse(source).getroot()
    for include in root.findall("include"):
        at = list(root).index(include)
        root.remove(include)
        root[at:at] = list(ET.parse(source.parent / include.get("file")).getroot())
    kept = {id(g) for body in root.iter("body") if body.get("name") in VIEW_BODIES for g in body.iter("geom")}
    for world in root.findall("worldbody"):
        for geom in world.iter("geom"):
            if id(geom) not in kept:
                geom.set("group", HIDDEN_GROUP)
    for asset in root.findall("asset"):
        for sky in [t for t in asset.findall("texture") if t.get("type") == "skybox"]:
            asset.remove(sky)
    text = ET.tostring(root, encoding="unicode")
    digest = hashlib.sha256(f"{source.parent.resolve()}\n{text}".encode()).hexdigest()[:16]
    folder = Path(tempfile.gettempdir()) / f"nico_caregiver_view_{digest}"
    folder.mkdir(exist_ok=True)
    for item in source.parent.iterdir():
        link = folder / item.name
        if item != source and not link.exists():
            with contextlib.suppress(FileExistsError):  # another process made it meanwhile
                link.symlink_to(item.resolve())
    path = folder / source.name
    if not path.is_file() or path.read_text() != text:
        partial = folder / f".{source.name}.{os.getpid()}"
        partial.write_text(text)
        partial.replace(path)  # atomic: a process reading it meanwhile sees the whole file
    return path


def head_model(scene: str = "joint_attention") -> tuple[list[FacialFeature], np.ndarray]:
    """The facial features (head-frame points [mm], colour thresholds) and the facing axis of the caregiver's
    head, read from the scene's MJCF."""
    model = mujoco.MjModel.from_xml_path(str(scene_path(scene)))
    head = model.body(HEAD_BODY).id
    features = []
    for name in FEATURE_GEOMS:
        geom = model.geom(name)
        if geom.bodyid[0] != head:
            raise ValueError(f"{name} must be a geom of {HEAD_BODY}")
        r, g, b = model.mat_rgba[geom.matid[0]][:3]
        colour = HsvRange.around_rgb(float(r), float(g), float(b), HUE_HALF_WIDTH, SATURATION_MIN)
        features.append(FacialFeature(name, geom.pos * 1000.0, colour))
    site = model.site(GAZE_SITE)
    rotation = np.zeros(9)
    mujoco.mju_quat2Mat(rotation, site.quat)
    return features, rotation.reshape(3, 3)[:, 2]


class HeadPoseCamera:
    """Nico watching the caregiver through the foveal camera: poses the head, renders, estimates, and tells
    the truth for evaluation. On its own simulator of the joint-attention scene at ``home`` by default, or
    on the caller's (whose robot should then look at the caregiver). With ``view``, it renders the
    caregiver's view (``caregiver_view_scene``) on a simulator of its own that follows the caller's."""

    def __init__(
        self,
        width: int = 640,
        height: int = 480,
        scene: str = "joint_attention",
        simulator: sim.Simulator | None = None,
        view: bool = False,
    ):
        if simulator is None:
            simulator = sim.Simulator(str(scene_path(scene)))
            simulator.world.reset_to_keyframe(NICO.power_on_keyframe)
            simulator.world.forward_kinematics()
        self.simulator = simulator
        self.view = sim.Simulator(str(caregiver_view_scene(scene))) if view else None
        self.renderer = sim.CameraRenderer((self.view or simulator).world)
        self.size = (width, height)
        k, lens = self.renderer.intrinsics(CAMERA, width, height), self.renderer.distortion(CAMERA)
        self.camera = CameraModel(width, height, k.fx, k.fy, k.cx, k.cy, lens.k1, lens.k2)
        home = sim.World(str(scene_path(scene)))
        home.reset_to_keyframe(NICO.power_on_keyframe)
        home.forward_kinematics()
        self.eye_from_world = eye_from_world(home)  # the Fig. 6.5 frame is the eye camera's at home
        self.features, self.facing = head_model(scene)
        self.head_position = np.asarray(simulator.truth.caregiver_head().position)

    def estimator(self, camera_pose: np.ndarray | None = None) -> HeadPoseEstimator:
        """The estimator for the camera at ``camera_pose`` (camera -> world, 4x4 [m]; by default where the
        simulator has it now: a robot passes its own body model's, nico.body.frames)."""
        pose = np.asarray(self.simulator.world.camera_pose(CAMERA)) if camera_pose is None else camera_pose
        camera_to_eye = self.eye_from_world @ pose @ np.diag([1e-3, 1e-3, 1e-3, 1.0])
        return HeadPoseEstimator(self.camera, HeadPoseConfig(self.features, self.facing, camera_to_eye))

    def _world_from_eye(self) -> np.ndarray:
        return self.eye_from_world[:3, :3].T / 1000.0

    def head_pose(self, direction: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The caregiver's head turned about its centre to face ``direction`` (eye frame), without roll: its
        position [m, world] and orientation (w, x, y, z)."""
        facing = self._world_from_eye() @ unit(direction)
        world_axes = np.column_stack([facing, *_level_completion(facing)])
        head_axes = np.column_stack([self.facing, *_level_completion(self.facing)])
        return self.head_position, matrix_quaternion(world_axes @ head_axes.T)

    def set_head(self, direction: np.ndarray) -> None:
        """Turns the caregiver's head in the simulator to face ``direction`` (``head_pose``)."""
        self.simulator.scene.set_pose(HEAD_BODY, *self.head_pose(direction))

    def facing_direction(self, quaternion: np.ndarray) -> np.ndarray:
        """The facing direction in the eye frame of the head at orientation ``quaternion`` (w, x, y, z)."""
        return self._world_from_eye().T @ quaternion_matrix(quaternion) @ self.facing

    def true_direction(self) -> np.ndarray:
        """The head's true facing direction in the eye frame (simulator truth, for evaluation)."""
        return self.facing_direction(self.simulator.truth.caregiver_head().quaternion)

    def render(self, width: int | None = None, height: int | None = None) -> np.ndarray:
        """The foveal image now (at the camera's size unless given); the caregiver's view first takes the
        robot's joint angles and her head's pose from the simulator it follows."""
        if self.view is not None:
            head = self.simulator.truth.caregiver_head()
            self.view.world.joint_positions = self.simulator.world.joint_positions
            self.view.scene.set_pose(HEAD_BODY, head.position, head.quaternion)
            self.view.world.forward_kinematics()
        return self.renderer.render(CAMERA, width or self.size[0], height or self.size[1])

    def estimate(self, image: np.ndarray | None = None, camera_pose: np.ndarray | None = None) -> HeadPose:
        """The head pose in ``image``, by default a fresh render of the foveal camera (``estimator`` for
        ``camera_pose``)."""
        return self.estimator(camera_pose).estimate(self.render() if image is None else image)


def _level_completion(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """y, z completing a facing axis x to a right-handed frame with y level (z up as far as x allows): in
    the world and in the head frame alike (both have z up), so the head turns without rolling."""
    y = np.cross([0.0, 0.0, 1.0], x)
    y = y / np.linalg.norm(y)
    return y, np.cross(x, y)


def random_head_directions(count: int, rng: np.random.Generator) -> np.ndarray:
    """Head directions the caregivers take: on the way from the robot (the reference pose) to one of the six
    objects, a uniform share of the way (nico.skills.attention.caregiver: head shares 0.2-1, and the turns in
    between)."""
    names = list(OBJECTS_MM)
    return np.array(
        [
            slerp(REFERENCE_POSE, direction_to(OBJECTS_MM[names[rng.integers(len(names))]]), rng.uniform())
            for _ in range(count)
        ]
    )


def angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))))


def measure_error(
    n_poses: int = 100, seed: int = 0, width: int = 640, height: int = 480, view: bool = False
) -> dict:
    """Angular error [deg] of the image-based estimate against the simulator's truth over random caregiver
    head poses (rendered in the caregiver's view with ``view``), the share of poses whose features were
    found, and the time per frame [ms]."""
    cam = HeadPoseCamera(width, height, view=view)
    rng = np.random.default_rng(seed)
    errors, render_s, estimate_s = [], [], []
    for direction in random_head_directions(n_poses, rng):
        cam.set_head(direction)
        t0 = time.perf_counter()
        image = cam.render()
        t1 = time.perf_counter()
        pose = cam.estimate(image)
        render_s.append(t1 - t0)
        estimate_s.append(time.perf_counter() - t1)
        if pose.found:
            errors.append(angle_deg(np.asarray(pose.direction), cam.true_direction()))
    e = np.asarray(errors) if errors else np.array([np.nan])
    return {
        "mean_deg": float(np.mean(e)),
        "median_deg": float(np.median(e)),
        "p95_deg": float(np.percentile(e, 95)),
        "max_deg": float(np.max(e)),
        "found_fraction": len(errors) / n_poses,
        "poses": n_poses,
        "seed": seed,
        "resolution": [width, height],
        "caregiver_view": view,
        "render_ms": 1000.0 * float(np.mean(render_s)),
        "estimate_ms": 1000.0 * float(np.mean(estimate_s)),
    }


def main(argv: list[str] | None = None) -> None:
    """``python -m nico.skills.attention.head_pose [--poses N] [--seed S] [--width W --height H]``: one JSON
    line."""
    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--poses", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--view", action="store_true", help="render the caregiver's view only")
    args = parser.parse_args(argv)
    print(json.dumps(measure_error(args.poses, args.seed, args.width, args.height, args.view)))


if __name__ == "__main__":
    main()
