"""``NicoReach-v0``: reaching on the simulated Nico as a Gymnasium environment.

One step is one 10 Hz control tick of the motor-driven robot: the action is where to put the right arm's six
joints (each in [-1, 1] across its range), the motors follow for one tick, and the robot perceives its hand
through its cameras (the thesis's analytic stereo error by default, or the rendered images). The target ball
is seen once, at reset, with the arm hanging out of view; the episode ends when the true hand is within
``tolerance_mm`` of the true target. Positions are in the eye frame of thesis Fig. 6.5 [mm].
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from nico._core import sim
from nico.body.kinematics import (
    ARM_JOINTS,
    HAND_SITE,
    PERIPHERAL_CAMERAS,
    ArmKinematics,
    eye_from_world,
    to_eye_mm,
)
from nico.core import vision
from nico.robot.handle import Robot
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.reaching.itga_protocols import visible_targets
from nico.skills.robot_reacher import target_positions

REWARDS = ("distance", "sparse")
POSITION_BOUND_MM = 2000.0  #: the observation space's bound on any perceived coordinate


class NicoReachEnv(gym.Env):
    """Reach the target ball with the right hand; see the module docstring.

    Parameters
    ----------
    perception : "analytic" (the true centres projected into both cameras, quantised, triangulated: fast)
        or "rendered" (the simulator's images through the colour-blob pipeline).
    images : also observe both peripheral images ("left", "right"; uint8, H×W×3), rendered every step.
    reward : "distance" (minus the true hand-target distance in metres, every step) or "sparse" (1 on
        arrival, else 0).
    tolerance_mm : arrival, which ends the episode.
    width : camera width [px] of perception and images (4:3).
    camera_yaml : the robot's stereo calibration it perceives with (default: the simulator's cameras).
    render_mode : "rgb_array": ``render()`` returns the left peripheral camera's image.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        perception: str = "analytic",
        images: bool = False,
        reward: str = "distance",
        tolerance_mm: float = 5.0,
        width: int = 320,
        camera_yaml: str | None = None,
        render_mode: str | None = None,
    ):
        if perception not in ("analytic", "rendered"):
            raise ValueError(f"perception must be 'analytic' or 'rendered', got {perception!r}")
        if reward not in REWARDS:
            raise ValueError(f"reward must be one of {', '.join(REWARDS)}, got {reward!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.perception, self.images, self.reward_kind = perception, images, reward
        self.tolerance_mm, self.render_mode = float(tolerance_mm), render_mode
        self.size = (width, vision.height_of(width))
        self.rig = vision.robot_rig(width, camera_yaml)
        self.pipeline = vision.ball_pipeline(self.rig, min_area_fraction=0.7, method="outline")
        self.arm = ArmKinematics()
        self.limits_rad = np.radians(self.arm.limits_deg)
        self.robot: Robot | None = None
        self.renderer: sim.CameraRenderer | None = None
        self.arm_index: list[int] = []  #: the arm joints' places in the robot's joint vector
        self.target_world_m = np.zeros(3)
        self.target_posture_deg = np.zeros(len(ARM_JOINTS))
        self.target_seen_mm = np.zeros(3)
        position = spaces.Box(-POSITION_BOUND_MM, POSITION_BOUND_MM, (3,), np.float64)
        observed = {
            "joints": spaces.Box(-1.0, 1.0, (len(ARM_JOINTS),), np.float64),
            "hand_mm": position,
            "hand_seen": spaces.Discrete(2),
            "target_mm": position,
        }
        if images:
            h, w = self.size[1], self.size[0]
            observed |= {side: spaces.Box(0, 255, (h, w, 3), np.uint8) for side in ("left", "right")}
        self.observation_space = spaces.Dict(observed)
        self.action_space = spaces.Box(-1.0, 1.0, (len(ARM_JOINTS),), np.float32)

    # ---- gymnasium API -----------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """A fresh robot (powered on and calibrated) when seeded or at the first reset, so that a seed
        reproduces its episodes; then a new reachable target both cameras see, looked at with the arm hanging
        out of view, and the arm at its mid-range posture."""
        super().reset(seed=seed)
        if self.robot is None or seed is not None:
            self.robot = ready_robot(BabbleConfig(seed=0 if seed is None else seed))
            self.renderer = sim.CameraRenderer(self.robot.sim.world)
            self.arm_index = [self.robot.driver.joint_index(n) for n in ARM_JOINTS]
        self.frame = eye_from_world(self.robot.sim.world)  # the head is fixed: one eye frame per robot
        self.target_posture_deg, self.target_world_m = self._reachable_target()
        self.robot.sim.scene.set_position("target", self.target_world_m)
        self._hold(np.asarray(self.robot.description.arm_rest))
        seen = self._perceive("target_ball", self.target_world_m)
        self.target_seen_mm = seen if seen is not None else to_eye_mm(self.frame, self.target_world_m)
        self._hold(self.limits_rad.mean(axis=1))
        return self._observation(), self._info()

    def step(self, action):
        action = np.clip(np.asarray(action, float), -1.0, 1.0)
        if action.shape != (len(ARM_JOINTS),) or not np.all(np.isfinite(action)):
            raise ValueError(f"action must be {len(ARM_JOINTS)} finite numbers in [-1, 1], got {action!r}")
        low, high = self.limits_rad[:, 0], self.limits_rad[:, 1]
        posture = low + 0.5 * (action + 1.0) * (high - low)
        self.robot.command_positions(dict(zip(ARM_JOINTS, posture, strict=True)))
        self.robot.tick()
        info = self._info()
        arrived = info["distance_mm"] <= self.tolerance_mm
        if self.reward_kind == "distance":
            reward = -info["distance_mm"] / 1000.0
        else:
            reward = float(arrived)
        return self._observation(), reward, arrived, False, info

    def render(self):
        if self.render_mode == "rgb_array":
            return self.renderer.render(PERIPHERAL_CAMERAS[0], *self.size)
        return None

    # ---- the robot -----------------------------------------------------------------------------------
    def _reachable_target(self) -> tuple[np.ndarray, np.ndarray]:
        """A random posture [deg] where both cameras see the hand ball, and the ball's world position there
        [m]."""
        _, postures = visible_targets(self.arm, self.rig, 1, self.np_random)
        return postures[0], target_positions(self.arm, postures)[0]

    def _hold(self, posture_rad: np.ndarray) -> None:
        self.robot.command_positions(dict(zip(ARM_JOINTS, posture_rad, strict=True)))
        self.robot.tick_until_still(0.2, 20, min_ticks=2)

    def _perceive(self, ball: str, truth_world_m: np.ndarray) -> np.ndarray | None:
        """Where the robot sees a ball [mm], or None when it does not."""
        if self.perception == "analytic":
            o = vision.perceive_point(self.rig, to_eye_mm(self.frame, truth_world_m))
            return np.asarray(o.estimate.position_mm) if o.visible else None
        left, right = self._images()
        o = self.pipeline.locate(left, right, ball)
        return np.asarray(o.position_mm) if o.visible else None

    def _images(self) -> tuple[np.ndarray, np.ndarray]:
        return tuple(self.renderer.render(c, *self.size) for c in PERIPHERAL_CAMERAS)

    def _hand_world_m(self) -> np.ndarray:
        return np.asarray(self.robot.sim.truth.site_position(HAND_SITE))

    def _observation(self) -> dict:
        theta = self.robot.joint_positions()[self.arm_index]
        low, high = self.limits_rad[:, 0], self.limits_rad[:, 1]
        hand = self._perceive("hand_ball", self._hand_world_m())
        observation = {
            "joints": np.clip(2.0 * (theta - low) / (high - low) - 1.0, -1.0, 1.0),
            "hand_mm": np.zeros(3) if hand is None else np.clip(hand, -POSITION_BOUND_MM, POSITION_BOUND_MM),
            "hand_seen": int(hand is not None),
            "target_mm": np.clip(self.target_seen_mm, -POSITION_BOUND_MM, POSITION_BOUND_MM),
        }
        if self.images:
            observation["left"], observation["right"] = self._images()
        return observation

    def _info(self) -> dict:
        """The truth, for scoring, rewards and tests: never part of the observation. ``target_action`` is the
        action of the posture the target was placed by (one way to reach it)."""
        hand, target = (to_eye_mm(self.frame, p) for p in (self._hand_world_m(), self.target_world_m))
        low, high = self.arm.limits_deg[:, 0], self.arm.limits_deg[:, 1]
        return {
            "distance_mm": float(np.linalg.norm(hand - target)),
            "hand_true_mm": hand,
            "target_true_mm": target,
            "target_action": 2.0 * (self.target_posture_deg - low) / (high - low) - 1.0,
        }
