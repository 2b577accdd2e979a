"""Reaching on the simulated robot itself, lock-step at 10 Hz (thesis §4.3): the target ball is found in the
peripheral images, then the C++ ReachController steps once per tick from the encoders' θ — 10 mm steps on
the forward model until it predicts the hand within 50 mm, then 5 mm steps with the hand seen at 640×480
whenever it is visible (the target as first seen at 320×240) — and the motors follow each command.
Scored by the true hand and target.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from nico import control, vision
from nico._core import sim
from nico.kinematics import (
    ARM_JOINTS,
    HAND_SITE,
    PERIPHERAL_CAMERAS,
    ArmKinematics,
    eye_from_world,
    to_eye_mm,
)
from nico.learning import Rbfn
from nico.robot import Robot

#: The right arm hanging by the body, out of the cameras' view (as the babble keyframe holds the left) [rad].
REST_POSTURE_RAD = np.array([0.1, 0.0, 0.3, 0.0, 0.0, 0.0])


@dataclasses.dataclass
class RobotReachConfig:
    coarse_step: float = 10.0  #: mm, blind, on the forward model
    switch_mm: float = 50.0  #: predicted distance at which the fine phase starts
    fine_step: float = 5.0  #: mm, with visual feedback
    coarse_width: int = 320
    fine_width: int = 640
    max_ticks: int = 120
    tolerance_mm: float = 1.0  #: the fine phase keeps stepping until the perceived hand is this close


class RobotReacher:
    """Reaches of a calibrated simulated robot, with its cameras rendered for perception."""

    def __init__(self, robot: Robot, net: Rbfn, config: RobotReachConfig | None = None):
        if robot.sim is None or not robot.calibrated:
            raise ValueError("RobotReacher needs a calibrated simulated robot")
        self.robot, self.net = robot, net
        self.config = config or RobotReachConfig()
        self.renderer = sim.CameraRenderer(robot.sim.world)
        self.index = [robot.driver.joint_index(n) for n in ARM_JOINTS]
        ranges = {j.name: (j.range_min, j.range_max) for j in robot.sim.world.joints}
        self.limits = np.degrees([ranges[n] for n in ARM_JOINTS])
        self.pipelines = {
            w: vision.ball_pipeline(vision.peripheral_rig_from_model(w, w * 3 // 4), min_area_fraction=0.7)
            for w in (self.config.coarse_width, self.config.fine_width)
        }

    def theta_deg(self) -> np.ndarray:
        return np.degrees(self.robot.joint_positions()[self.index])

    def perceive(self, obj: str, width: int) -> np.ndarray | None:
        left, right = (self.renderer.render(c, width, width * 3 // 4) for c in PERIPHERAL_CAMERAS)
        o = self.pipelines[width].locate(left, right, obj)
        return np.asarray(o.position_mm) if o.visible else None

    def _move_to(self, posture_rad: np.ndarray, ticks: int = 15) -> None:
        self.robot.command_positions(dict(zip(ARM_JOINTS, posture_rad, strict=True)))
        for _ in range(ticks):
            self.robot.tick()

    def _controller(self, step: float, tolerance: float) -> control.ReachController:
        return control.ReachController(
            self.net,
            self.net,
            self.limits,
            step_size=step,
            max_steps=self.config.max_ticks,
            tolerance=tolerance,
            redistribute_at_limits=True,
        )

    def _tick(self, controller: control.ReachController, hand: np.ndarray | None) -> control.ReachTick:
        tick = controller.tick(self.theta_deg(), hand)
        if tick.moved:
            self.robot.command_positions(dict(zip(ARM_JOINTS, np.radians(tick.command), strict=True)))
        self.robot.tick()
        return tick

    def reach(self, target_world_m: np.ndarray) -> dict:
        """Look at the target ball with the arm hanging out of view, move to the mid-range posture (where
        every reach starts, §4.3), reach for it. Returns what happened, with the true final error."""
        c = self.config
        self.robot.sim.scene.set_position("target", np.asarray(target_world_m, float))
        self._move_to(REST_POSTURE_RAD)
        target = self.perceive("target_ball", c.coarse_width)
        if target is None:
            return {"seen": False}
        self._move_to(np.radians(self.limits.mean(axis=1)))
        ticks, feedback_ticks = 0, 0
        coarse = self._controller(c.coarse_step, c.switch_mm)
        coarse.set_target(target)
        while ticks < c.max_ticks:
            tick = self._tick(coarse, None)
            ticks += 1
            if tick.state != control.ReachState.REACHING:
                break
        fine = self._controller(c.fine_step, c.tolerance_mm)
        fine.set_target(target)
        while ticks < c.max_ticks:
            hand = self.perceive("hand_ball", c.fine_width)
            feedback_ticks += hand is not None
            tick = self._tick(fine, hand)
            ticks += 1
            if tick.state != control.ReachState.REACHING:
                break
        for _ in range(5):  # let the servos settle before scoring
            self.robot.tick()
        frame = eye_from_world(self.robot.sim.world)
        truth = self.robot.sim.truth
        error = np.linalg.norm(
            to_eye_mm(frame, truth.site_position(HAND_SITE)) - to_eye_mm(frame, target_world_m)
        )
        return {
            "seen": True,
            "error_mm": float(error),
            "ticks": ticks,
            "feedback_ticks": feedback_ticks,
            "state": tick.state.name,
            "perceived_distance_mm": float(tick.distance),
        }


def target_positions(arm: ArmKinematics, postures_deg: np.ndarray) -> np.ndarray:
    """World positions [m] of the hand ball at arm postures (where a target is certainly reachable)."""
    out = []
    for theta in postures_deg:
        arm(theta)
        out.append(np.asarray(arm.world.site_position(HAND_SITE)))
    return np.array(out)
