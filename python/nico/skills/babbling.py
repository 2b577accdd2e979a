"""Motor babbling (thesis §4.2, §5.1): the arm — and optionally the neck — moves to random postures; a
sample is kept when both peripheral cameras see the hand ball.

Each sample holds what the robot knows: θ [deg] from its calibrated encoders, the perceived ball
position x [mm] in the current eye frame, and the head rotation since the start integrated from the
gyro [rotation vector, rad]. Ground truth (the ball in the current and in the start eye frame) rides
along for evaluation only. Perception is either the rendered-image path (simulator images through the
lens, then ``nico.core.vision``'s pipeline, the ball located by its blob's centroid as in the thesis or by
its fitted outline) or the analytic mode (the true centre projected, quantised and
triangulated: the thesis's "stereo perception error").
"""

from __future__ import annotations

import dataclasses
import json
import zipfile
import zlib
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from nico._core import GyroIntegrator, sim
from nico.body.kinematics import (
    ARM_JOINTS,
    NECK_JOINTS,
    eye_from_world,
    to_eye_mm,
)
from nico.core import robot_description, vision
from nico.core.geometry import rotation_matrices, rotation_vector
from nico.core.robot_description import RobotDescription
from nico.robot.handle import Robot
from nico.skills.neck_gyro import eye_in_imu

DATASET_FORMAT = "nico-babble"
DATASET_VERSION = 1
PERCEPTION_MODES = ("rendered", "analytic")


class DatasetError(ValueError):
    """A babbling dataset file that is missing, corrupt or of another format."""


@dataclasses.dataclass
class BabbleConfig:
    samples: int = 400  #: samples to keep (ball seen by both cameras)
    seed: int = 0  #: seeds the postures and the simulator (power-on offsets, the gyro's errors)
    width: int = 320  #: camera resolution [px]; the height follows at 4:3
    perception: str = "rendered"  #: "rendered" or "analytic"
    neck: bool = False  #: move the neck joints too (§5.1)
    #: Neck postures are uniform in a window this share of each neck joint's range wide, centred on the start
    #: posture (0.5: ±25 % of the range): §5.1's range, the one at which Nico's hand's position spread is the
    #: thesis's three times the eye's (Fig. 5.3; derived by nico.experiments.thesis.neck.derive_neck_range,
    #: and a test checks that this is its result).
    neck_range: float = 0.5
    robot: str = ""  #: the robot's description (robot.toml); "" = Nico's
    scene: str = "reach"  #: the robot's scene role
    #: Posture babbling starts from (after calibrating at power-on): the head looks at the arm's workspace;
    #: "" = the robot's postures.babble.
    keyframe: str = ""
    max_attempts: int = 0  #: postures tried before giving up (0: 20 per sample)
    settle_ticks: int = 40  #: ticks a move may take before θ is read anyway
    settle_deg: float = 0.05  #: the move is over when no joint changes by more than this in one tick
    neck_speed: float = 0.5  #: neck velocity limit while babbling [rad/s]: slow moves integrate well
    #: A gyro without noise, bias or scale error (the truth); else the ADXRS150 (models/nico/README.md).
    ideal_gyro: bool = False
    camera_yaml: str | None = None  #: stereo calibration (nico calibrate-cameras); default: the model's
    #: Rendered mode: how the ball's image is located (vision.BALL_METHODS): the thesis's blob centroid, or
    #: beyond the thesis its fitted outline.
    ball_method: str = "centroid"
    #: Rendered mode, "outline" only (the centroid has no model of the ball's image): a ball whose blob covers
    #: less of a whole ball's image than this is partly hidden behind the hand and not used.
    min_area_fraction: float = 0.7

    @property
    def height(self) -> int:
        return vision.height_of(self.width)

    @property
    def description(self) -> RobotDescription:
        return robot_description.load(self.robot)

    @property
    def start_keyframe(self) -> str:
        return self.keyframe or self.description.babble_keyframe

    def validate(self) -> None:
        if self.samples < 1:
            raise ValueError(f"samples must be >= 1, got {self.samples}")
        if self.perception not in PERCEPTION_MODES:
            raise ValueError(f"perception must be one of {PERCEPTION_MODES}, got '{self.perception}'")
        if (self.width, self.height) not in vision.RESOLUTIONS:
            raise ValueError(f"width must be one of {[w for w, _ in vision.RESOLUTIONS]}, got {self.width}")
        if self.ball_method not in vision.BALL_METHODS:
            raise ValueError(f"ball_method must be one of {vision.BALL_METHODS}, got '{self.ball_method}'")
        if not 0.0 <= self.neck_range <= 1.0:
            raise ValueError(f"neck_range must be in [0, 1], got {self.neck_range}")


@dataclasses.dataclass
class BabbleDataset:
    theta_deg: np.ndarray  #: (N, d) arm joints in config["arm_joints"] order [deg], from the encoders
    x_mm: np.ndarray  #: (N, 3) perceived ball centre, current eye frame [mm]
    head_rotation: np.ndarray  #: (N, 3) head rotation since the start from the gyro, rotation vector [rad]
    neck_deg: np.ndarray  #: (N, k) its neck joints in config["neck_joints"] order [deg], from the encoders
    truth_mm: np.ndarray  #: (N, 3) true ball centre, current eye frame [mm] (evaluation only)
    truth_start_frame_mm: np.ndarray  #: (N, 3) true ball centre, the start eye frame [mm] (evaluation only)
    true_head_rotation: np.ndarray  #: (N, 3) true eye-frame rotation since the start [rad] (evaluation only)
    config: dict
    stats: dict

    def __len__(self) -> int:
        return len(self.theta_deg)

    @property
    def x_start_frame_mm(self) -> np.ndarray:
        """x' = R x (Eq. 5.4): the perceived positions rotated into the start eye frame by the gyro."""
        return np.einsum("nij,nj->ni", rotation_matrices(self.head_rotation), self.x_mm)

    @property
    def gyro_error_deg(self) -> np.ndarray:
        """Per sample, the angle of the gyro's head rotation against the true one [deg] (evaluation only)."""
        return rotation_error_deg(self.head_rotation, self.true_head_rotation)

    @property
    def perception_error_mm(self) -> np.ndarray:
        return np.linalg.norm(self.x_mm - self.truth_mm, axis=1)

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        arrays = {
            f.name: getattr(self, f.name)
            for f in dataclasses.fields(self)
            if f.name not in ("config", "stats")
        }
        meta = {
            "format": DATASET_FORMAT,
            "version": DATASET_VERSION,
            "config": self.config,
            "stats": self.stats,
        }
        np.savez_compressed(path, meta=np.array(json.dumps(meta)), **arrays)
        return path

    @classmethod
    def load(cls, path: str | Path) -> BabbleDataset:
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as data:
                meta = json.loads(str(data["meta"]))
                arrays = {
                    f.name: data[f.name] for f in dataclasses.fields(cls) if f.name not in ("config", "stats")
                }
        except FileNotFoundError:
            raise DatasetError(f"{path}: no such dataset file") from None
        except (
            OSError,
            EOFError,
            ValueError,
            KeyError,
            NotImplementedError,
            RuntimeError,  # zipfile: a member flagged as encrypted
            zipfile.BadZipFile,
            zlib.error,
        ) as error:
            raise DatasetError(
                f"{path}: not a readable babbling dataset ({error})"
            ) from None  # JSON errors too
        meta = meta if isinstance(meta, dict) else {}
        if meta.get("format") != DATASET_FORMAT or meta.get("version") != DATASET_VERSION:
            raise DatasetError(
                f"{path}: format {meta.get('format')} v{meta.get('version')}, expected {DATASET_FORMAT} "
                f"v{DATASET_VERSION}"
            )
        if not isinstance(meta.get("config"), dict) or not isinstance(meta.get("stats"), dict):
            raise DatasetError(f"{path}: its metadata lacks the config or the stats")
        raw = [name for name, array in arrays.items() if not isinstance(array, np.ndarray)]
        if raw:  # np.load hands back a zip member that is not a .npy file as its bytes
            raise DatasetError(f"{path}: member '{raw[0]}' is not an array")
        n = len(arrays["theta_deg"]) if arrays["theta_deg"].ndim == 2 else -1
        config = meta["config"]
        widths = {
            "theta_deg": len(config.get("arm_joints", ARM_JOINTS)),
            "neck_deg": len(config.get("neck_joints", NECK_JOINTS)),
        }
        for name, array in arrays.items():
            shaped = array.dtype.kind == "f" and array.shape == (n, widths.get(name, 3))
            if not shaped or not np.all(np.isfinite(array)):
                raise DatasetError(f"{path}: array '{name}' has shape {array.shape} or non-finite values")
        return cls(**arrays, config=meta["config"], stats=meta["stats"])


class Babbler:
    """Runs babbling on a simulated robot (``simulated_robot(config)`` unless given one), calibrating its
    encoders first if they are not yet, then samples postures."""

    def __init__(self, config: BabbleConfig, robot: Robot | None = None):
        config.validate()
        self.config = config
        self.rng = np.random.default_rng(config.seed)
        self.robot = ready_robot(config, robot)
        self.body = self.robot.description
        self.world = self.robot.sim.world
        self.rig = vision.robot_rig(config.width, config.camera_yaml, self.body)
        self.renderer = sim.CameraRenderer(self.world) if config.perception == "rendered" else None
        hidden = config.min_area_fraction
        self.pipeline = (
            vision.ball_pipeline(self.rig, method=config.ball_method, min_area_fraction=hidden)
            if self.renderer
            else None
        )
        self.start_eye_from_world = eye_from_world(self.world, self.body.left_camera)
        self.start_neck = self._measured(self.body.neck_joints)
        self.gyro = GyroIntegrator(self.robot.sim.gyro.read().utime)
        self.eye_in_imu = eye_in_imu(self.robot)
        self.ranges = {j.name: (j.range_min, j.range_max) for j in self.world.joints}

    def _measured(self, joints: Sequence[str]) -> np.ndarray:
        q = self.robot.joint_positions()
        return np.array([q[self.robot.driver.joint_index(n)] for n in joints])

    def _random_posture(self) -> dict[str, float]:
        posture = {n: self.rng.uniform(*self.ranges[n]) for n in self.body.arm_joints}
        if self.config.neck:
            for name, start in zip(self.body.neck_joints, self.start_neck, strict=True):
                low, high = self.ranges[name]
                half = 0.5 * self.config.neck_range * (high - low)
                posture[name] = float(np.clip(self.rng.uniform(start - half, start + half), low, high))
        return posture

    def _move(self, posture: dict[str, float]) -> None:
        """Command the posture; tick until the encoders settle, integrating the gyro while the neck moves."""
        arm = {n: posture[n] for n in self.body.arm_joints}
        self.robot.command_positions(arm)
        neck = {n: posture[n] for n in self.body.neck_joints if n in posture}
        if neck:
            self.robot.command_positions(neck, max_velocity=self.config.neck_speed)

        def integrate_gyro() -> None:
            sample = self.robot.sim.gyro.read()
            # The robot knows when it moves its neck: integrate from the command until the move settles.
            self.gyro.update(sample.utime, np.asarray(sample.angular_velocity), integrate=bool(neck))

        settle(self.robot, self.config, integrate_gyro)

    def _perceive(self, truth_mm: np.ndarray) -> np.ndarray | None:
        if self.renderer is None:
            o = vision.perceive_point(self.rig, truth_mm)
            return np.asarray(o.estimate.position_mm) if o.visible else None
        if not self._may_be_seen(truth_mm):
            return None
        w, h = self.config.width, self.config.height
        left, right = (self.renderer.render(c, w, h) for c in (self.body.left_camera, self.body.right_camera))
        o = self.pipeline.locate(left, right, "hand_ball")
        return np.asarray(o.position_mm) if o.visible else None

    def _may_be_seen(self, truth_mm: np.ndarray) -> bool:
        """A render-saving shortcut of the simulator only: skip the images of a ball that is certainly out
        of view (centre behind the eyes, or projected beyond an image side by more than a quarter width)."""
        if truth_mm[2] <= vision.BALL_RADIUS_MM:
            return False
        margin = 0.25 * self.config.width
        for camera, point in ((self.rig.left, truth_mm), (self.rig.right, self.rig.to_right(truth_mm))):
            u, v = camera.fx * point[0] / point[2] + camera.cx, camera.fy * point[1] / point[2] + camera.cy
            if not (-margin < u < camera.width + margin and -margin < v < camera.height + margin):
                return False
        return True

    def run(self, progress: Callable[[int, int], None] | None = None) -> BabbleDataset:
        """Babble until config.samples are kept; progress(kept, attempts) after every attempt."""
        c = self.config
        max_attempts = c.max_attempts or 20 * c.samples
        rows: dict[str, list] = {k: [] for k in ("theta", "x", "rot", "neck", "truth", "truth0", "rot_true")}
        attempts = 0
        while len(rows["theta"]) < c.samples:
            if attempts == max_attempts:
                raise RuntimeError(
                    f"babbling kept only {len(rows['theta'])} of {c.samples} samples in {attempts} postures: "
                    f"the ball is rarely seen by both cameras from keyframe '{c.start_keyframe}'"
                )
            attempts += 1
            self._move(self._random_posture())
            eye_from_world_ = eye_from_world(self.world, self.body.left_camera)
            ball = self.robot.sim.truth.hand()
            truth = to_eye_mm(eye_from_world_, ball)
            x = self._perceive(truth)
            if x is not None:
                rows["theta"].append(np.degrees(self._measured(self.body.arm_joints)))
                rows["x"].append(x)
                rows["rot"].append(rotation_vector(self.eye_in_imu.T @ self.gyro.rotation @ self.eye_in_imu))
                rows["neck"].append(np.degrees(self._measured(self.body.neck_joints)))
                rows["truth"].append(truth)
                rows["truth0"].append(to_eye_mm(self.start_eye_from_world, ball))
                rows["rot_true"].append(
                    rotation_vector(self.start_eye_from_world[:3, :3] @ eye_from_world_[:3, :3].T / 1e6)
                )
            if progress:
                progress(len(rows["theta"]), attempts)
        self.robot.stop()
        arrays = {k: np.array(v, dtype=float) for k, v in rows.items()}
        gyro_error = rotation_error_deg(arrays["rot"], arrays["rot_true"])
        return BabbleDataset(
            theta_deg=arrays["theta"],
            x_mm=arrays["x"],
            head_rotation=arrays["rot"],
            neck_deg=arrays["neck"],
            truth_mm=arrays["truth"],
            truth_start_frame_mm=arrays["truth0"],
            true_head_rotation=arrays["rot_true"],
            config={
                **dataclasses.asdict(c),
                "height": c.height,
                "arm_joints": list(self.body.arm_joints),
                "neck_joints": list(self.body.neck_joints),
            },
            stats={
                "attempts": attempts,
                "visible_fraction": len(arrays["theta"]) / attempts,
                "sim_s": self.robot.sim.time,
                "ticks": self.robot.sim.ticks,
                "gyro_error_deg_mean": float(gyro_error.mean()),
                "gyro_error_deg_max": float(gyro_error.max()),
            },
        )


def rotation_error_deg(rotation: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """The angles [deg] between (N, 3) rotation vectors and the true ones."""
    estimate, true = rotation_matrices(rotation), rotation_matrices(truth)
    cosine = (np.einsum("nji,nji->n", true, estimate) - 1.0) / 2.0  # trace(Tᵀ R) = 1 + 2 cos(angle)
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))


def simulated_robot(config: BabbleConfig) -> Robot:
    """A freshly powered-on simulated robot at its power-on posture (not yet calibrated)."""
    return Robot.simulated(
        config.scene, seed=config.seed, description=config.description, gyro=_gyro_options(config.ideal_gyro)
    )


def settle(robot: Robot, config: BabbleConfig, on_tick: Callable[[], None] | None = None) -> None:
    """Tick until no joint's encoder changes by more than settle_deg in one tick (or settle_ticks)."""
    robot.tick_until_still(config.settle_deg, config.settle_ticks, min_ticks=2, on_tick=on_tick)


def ready_robot(config: BabbleConfig, robot: Robot | None = None) -> Robot:
    """A simulated robot (``simulated_robot(config)`` unless given), its encoders calibrated, every joint
    servoed to the config's keyframe posture and settled."""
    robot = robot or simulated_robot(config)
    if robot.sim is None:
        raise ValueError("babbling needs a simulated robot (its cameras are rendered)")
    if not robot.calibrated:
        robot.calibrate()
    to_start_posture(robot, config)
    return robot


def to_start_posture(robot: Robot, config: BabbleConfig) -> None:
    """Every joint of the calibrated ``robot`` (in process or over LCM) servoed to the config's keyframe
    posture, and settled."""
    model = sim.World(robot.description.scene(config.scene))
    model.reset_to_keyframe(config.start_keyframe)
    robot.command_positions(dict(zip(model.joint_names, model.joint_positions, strict=True)))
    settle(robot, config)


def _gyro_options(ideal: bool) -> sim.GyroOptions:
    return sim.GyroOptions.ideal() if ideal else sim.GyroOptions()


def babble(config: BabbleConfig, progress: Callable[[int, int], None] | None = None) -> BabbleDataset:
    """Calibrate a fresh simulated robot and babble (see Babbler)."""
    return Babbler(config).run(progress)
