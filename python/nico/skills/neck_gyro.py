"""The head gyro as the reaching controller takes it (thesis §5.1): every tick's sample with the neck's
measured posture, kept from the start of one reach, so that its controller, made once the target has been
seen, integrates the head's turn before it; and the neck turns that the samples record."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from nico._core import sim
from nico.core import control
from nico.robot.handle import Robot


def eye_in_imu(robot: Robot) -> np.ndarray:
    """The eye frame's axes in the head gyro's frame (v_gyro = E v_eye). Fixed while the eyes are parallel and
    still in the head — hardware geometry, read once from the simulated head."""
    return np.asarray(sim.eye_in_imu(robot.sim.world, robot.description))


class NeckGyro:
    """Gyro samples (utime [us], rate [rad/s, gyro frame], neck [deg]) since ``restart``, of the robot's
    in-process simulator. Of a robot over LCM it keeps none: there the reach node hears the gyro
    (NICO_IMU)."""

    def __init__(self, robot: Robot):
        self.robot = robot
        self.reads_gyro = robot.sim is not None
        self.neck_joints = tuple(robot.description.neck_joints)
        self._index = [robot.driver.joint_index(n) for n in self.neck_joints]
        self.samples: list[tuple[int, np.ndarray, np.ndarray]] = []

    def neck_deg(self) -> np.ndarray:
        return np.degrees(self.robot.joint_positions()[self._index])

    def restart(self) -> None:
        """Forget the samples; the next controller integrates from the newest one on."""
        self.samples = [self._read()] if self.reads_gyro else []

    def sample(self) -> tuple[int, np.ndarray, np.ndarray] | None:
        """Reads the sample of the tick just taken and keeps it (None over LCM)."""
        if not self.reads_gyro:
            return None
        self.samples.append(self._read())
        return self.samples[-1]

    def feed(self, controller: control.ReachController) -> None:
        """Gives a new controller every sample so far."""
        for utime, rate, neck in self.samples:
            controller.take_imu(utime, rate, neck)

    def turn(self, posture_rad: Mapping[str, float], speed: float, settle_deg: float, max_ticks: int) -> int:
        """Servos the neck joints to ``posture_rad`` at ``speed`` [rad/s] and ticks until every joint is
        still, sampling each tick; returns the ticks taken."""
        self.robot.command_positions(posture_rad, max_velocity=speed)
        return self.robot.tick_until_still(settle_deg, max_ticks, min_ticks=2, on_tick=self.sample)

    def _read(self) -> tuple[int, np.ndarray, np.ndarray]:
        s = self.robot.sim.gyro.read()
        # stamped by the robot's clock, which a reach node's gyro samples carry too
        return self.robot.utime, np.asarray(s.angular_velocity, float), self.neck_deg()
