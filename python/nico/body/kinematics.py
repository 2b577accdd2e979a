"""The arm's exact kinematics from the simulator's model: f(θ) and J(θ) of Eq. 4.9–4.12, for evaluation.

The robot never uses these to act on what it learned; they are the benchmark variants ITGA(f, ·) and
ITGA(·, J) and the ground truth a reach is scored against. Units follow the thesis: θ in degrees, x in mm
in the eye frame of thesis Fig. 6.5 (the left peripheral camera's frame: x right, y down, z forward).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from nico._core import sim
from nico.core.robot_description import NICO, RobotDescription

#: The reaching arm's joints the forward model maps from, in input order (θ ∈ R⁶ for Nico).
ARM_JOINTS: tuple[str, ...] = tuple(NICO.arm_joints)
#: The neck joints that move during neck babbling (§5.1); the eyes stay parallel and fixed in the head.
NECK_JOINTS: tuple[str, ...] = tuple(NICO.neck_joints)
#: The camera whose frame is the eye frame.
EYE_CAMERA = NICO.left_camera
#: The peripheral stereo pair, left first.
PERIPHERAL_CAMERAS = (EYE_CAMERA, NICO.right_camera)
#: The end-effector ball's site.
HAND_SITE = NICO.hand_site
#: The shoulder's centre, where the arm line of a point starts.
SHOULDER_SITE = NICO.shoulder_site
ELBOW_SITE = NICO.elbow_site  #: on the elbow axis (evaluation only: adult-like pointing's forearm)


def eye_from_world(world: sim.World, camera: str = EYE_CAMERA) -> np.ndarray:
    """4×4 transform world [m] -> eye frame [mm] at the world's current posture (FK must be up to date): the
    frame of ``camera``, a robot's cameras.left (Nico's by default)."""
    camera_to_world = np.asarray(world.camera_pose(camera))
    rotation, origin = camera_to_world[:3, :3], camera_to_world[:3, 3]
    transform = np.eye(4)
    transform[:3, :3] = rotation.T * 1000.0
    transform[:3, 3] = -rotation.T @ origin * 1000.0
    return transform


def to_eye_mm(eye_from_world_: np.ndarray, point_world_m: np.ndarray) -> np.ndarray:
    return eye_from_world_[:3, :3] @ np.asarray(point_world_m) + eye_from_world_[:3, 3]


class ArmKinematics:
    """Exact f: θ (deg, ``joints`` order) -> hand-ball centre (mm, eye frame) with the rest of the body fixed.

    The arm, its hand, the eye camera and the scene are ``robot``'s (Nico by default; ``scene`` is one of its
    scene roles). ``posture`` gives the other joints [rad] (the head's above all); by default the robot's
    babbling keyframe. J is by central differences of f (``step_deg``), which agree with MuJoCo's analytic
    site Jacobian to far below a millimetre per degree's precision needs.
    """

    def __init__(
        self,
        scene: str = "reach",
        posture: Mapping[str, float] | None = None,
        joints: Sequence[str] | None = None,
        keyframe: str | None = None,
        step_deg: float = 1e-3,
        robot: RobotDescription = NICO,
    ):
        self.robot = robot
        self.world = sim.World(robot.scene(scene))
        self.world.reset_to_keyframe(keyframe or robot.babble_keyframe)
        self.joints = tuple(joints or robot.arm_joints)
        self._index = np.array([self.world.joint_index(n) for n in self.joints])
        q = self.world.joint_positions.copy()
        for name, value in (posture or {}).items():
            q[self.world.joint_index(name)] = value
        self._q = q
        self.world.joint_positions = q
        self.world.forward_kinematics()
        self.eye_from_world = eye_from_world(self.world, robot.left_camera)
        self.step_deg = step_deg
        infos = {j.name: j for j in self.world.joints}
        self.limits_deg = np.degrees([[infos[n].range_min, infos[n].range_max] for n in self.joints])

    @property
    def mid_range_deg(self) -> np.ndarray:
        """The mid-range posture the thesis starts every reach from [deg]."""
        return self.limits_deg.mean(axis=1)

    def __call__(self, theta_deg: np.ndarray) -> np.ndarray:
        q = self._q.copy()
        q[self._index] = np.radians(np.asarray(theta_deg, dtype=float))
        self.world.joint_positions = q
        self.world.forward_kinematics()
        return to_eye_mm(self.eye_from_world, self.world.site_position(self.robot.hand_site))

    def shoulder_mm(self) -> np.ndarray:
        """The shoulder's centre (both shoulder axes cross there) in the eye frame [mm]."""
        return to_eye_mm(self.eye_from_world, self.world.site_position(self.robot.shoulder_site))

    def elbow_mm(self, theta_deg: np.ndarray) -> np.ndarray:
        """The elbow (on its axis) at posture θ, in the eye frame [mm]."""
        self(theta_deg)
        return to_eye_mm(self.eye_from_world, self.world.site_position(self.robot.elbow_site))

    def lower_arm_mm(self, theta_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The lower arm's geom at posture θ, in the eye frame: its centre [mm] and its axis (unit), directed
        towards the hand ball (evaluation only: what the taped lower arm is seen against)."""
        hand = self(theta_deg)
        pose = np.asarray(self.world.geom_pose(self.robot.lower_arm_geom))
        centre = to_eye_mm(self.eye_from_world, pose[:3, 3])
        axis = self.eye_from_world[:3, :3] @ pose[:3, 2]
        axis /= np.linalg.norm(axis)
        return centre, axis if axis @ (hand - centre) >= 0 else -axis

    def jacobian(self, theta_deg: np.ndarray) -> np.ndarray:
        """J = ∂f/∂θ, 3 × d [mm/deg], by central differences."""
        theta = np.asarray(theta_deg, dtype=float)
        columns = []
        for i in range(theta.size):
            step = np.zeros_like(theta)
            step[i] = self.step_deg
            columns.append((self(theta + step) - self(theta - step)) / (2.0 * self.step_deg))
        return np.column_stack(columns)

    def random_posture_deg(self, rng: np.random.Generator, count: int | None = None) -> np.ndarray:
        """Postures uniform in the joint ranges [deg], (d,) or (count, d)."""
        shape = (len(self.joints),) if count is None else (count, len(self.joints))
        return rng.uniform(self.limits_deg[:, 0], self.limits_deg[:, 1], size=shape)
