"""A robot behind a MotorDriver — the in-process simulator, nico-sim or a real robot over LCM, or
any driver written in Python: raw encoder counts until calibrated, joint positions after.
Composes the C++ core; it computes nothing itself beyond unit bookkeeping."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np

from nico._core import drivers, nodes, runtime
from nico.core.robot_description import NICO, RobotDescription
from nico.robot import encoder_calibration as calib
from nico.robot import transport as transports


class NotCalibratedError(RuntimeError):
    """Joint positions were asked for before calibration."""


class Robot:
    def __init__(
        self,
        driver: drivers.MotorDriver,
        table: drivers.JointTable | None = None,
        joints: drivers.CalibratedJoints | None = None,
        description: RobotDescription = NICO,
    ):
        self.driver = driver
        #: What the robot is: its joints' roles, cameras, scenes and calibration order (robot.toml).
        self.description = description
        self.table = table or calib.joint_table(robot=description)
        self.calibration = joints
        self.sim = None  # the Simulator, for simulated robots (scene control and ground truth)
        self.motors = driver  # the driver under any pacing: a LockstepDriver tells its bus's traffic
        #: Called after every tick (e.g. nico.robot.video.Clip recording a frame); they only observe.
        self.tick_hooks: list[Callable[[], None]] = []

    @classmethod
    def simulated(
        cls,
        scene: str = "reach",
        seed: int = 0,
        real_time: bool = False,
        description: RobotDescription = NICO,
        transport: str | None = None,
        **sim_options,
    ) -> Robot:
        """An in-process simulated robot in one of its description's scenes (a role), commanded over
        `transport` (nico.robot.transport; default: over a lock-step LCM bus); lock-step unless `real_time`
        (ticks paced by the wall clock)."""
        simulated = calib.simulator(scene, seed, description, **sim_options)
        motors = transports.motor_driver(simulated, transport)
        driver = runtime.PacedDriver(motors) if real_time else motors
        robot = cls(driver, description=description)
        robot.motors = motors
        robot.sim = simulated
        return robot

    @classmethod
    def over_lcm(
        cls,
        url: str = "",
        connect_timeout: float = 5.0,
        tick_timeout: float = 1.0,
        description: RobotDescription = NICO,
    ) -> Robot:
        """The robot at `url` (nico-sim, or a real robot's daemon speaking nico_lcm) that `description` is."""
        options = runtime.LcmMotorDriverOptions()
        options.connect_timeout = connect_timeout
        options.tick_timeout = tick_timeout
        return cls(runtime.LcmMotorDriver(url, options), description=description)

    @property
    def joint_names(self) -> list[str]:
        return self.driver.joint_names

    @property
    def calibrated(self) -> bool:
        return self.calibration is not None

    def calibrate(self, options=None, plan=None, progress=None) -> drivers.CalibrationResult:
        """Limiter calibration (C++); over LCM the references are also published to the robot."""
        result = calib.calibrate(self.driver, self.table, options, plan, progress, self.description)
        self.calibration = result.joints
        if isinstance(self.motors, runtime.LcmMotorDriver | nodes.LockstepDriver):
            self.motors.publish_calibration(result.joints)
        return result

    @property
    def transport(self) -> str:
        """How commands reach the robot: lcm-lockstep, lcm (another process or a robot), or direct."""
        if isinstance(self.motors, nodes.LockstepDriver):
            return "lcm-lockstep"
        return "lcm" if isinstance(self.motors, runtime.LcmMotorDriver) else "direct"

    @property
    def bus(self) -> runtime.LcmBus | None:
        """The bus a lock-step robot's messages cross, for other in-process nodes to join; else None."""
        return self.motors.bus if isinstance(self.motors, nodes.LockstepDriver) else None

    @property
    def utime(self) -> int:
        """A simulated robot's clock now [us]: the stamps of its lock-step bus's messages, else the
        simulator's."""
        return self.motors.utime if isinstance(self.motors, nodes.LockstepDriver) else self.sim.utime

    def tick(self, ticks: int = 1) -> None:
        for _ in range(ticks):
            self.driver.tick()
            for hook in list(self.tick_hooks):
                hook()

    def tick_until_still(
        self,
        tolerance_deg: float,
        max_ticks: int,
        min_ticks: int = 1,
        joints: Sequence[str] | None = None,
        on_tick: Callable[[], None] | None = None,
    ) -> int:
        """Ticks until no joint of ``joints`` (default: all) moved more than ``tolerance_deg`` in one tick,
        after at least ``min_ticks`` and at most ``max_ticks`` ticks; returns the ticks taken."""
        index = [self.driver.joint_index(n) for n in joints] if joints is not None else slice(None)
        previous = self.joint_positions()[index]
        for tick in range(1, max_ticks + 1):
            self.tick()
            if on_tick:
                on_tick()
            now = self.joint_positions()[index]
            still = np.degrees(np.abs(now - previous)).max() <= tolerance_deg
            previous = now
            if tick >= min_ticks and still:
                return tick
        return max_ticks

    def encoder_counts(self) -> np.ndarray:
        """Raw readings of every joint [counts], in joint order."""
        return np.array([self.driver.read(j).counts for j in range(self.driver.num_joints())], dtype=np.int64)

    def joint_positions(self) -> np.ndarray:
        """Calibrated joint positions [rad, or m], in joint order."""
        if self.calibration is None:
            raise NotCalibratedError(
                "the robot is not calibrated: only raw encoder counts exist; calibrate() first"
            )
        counts = self.encoder_counts()
        return np.array(
            [self.calibration.position(n, int(c)) for n, c in zip(self.joint_names, counts, strict=True)]
        )

    def command_positions(
        self, positions: Mapping[str, float], max_velocity: float = 0.0, max_effort: float = 0.0
    ) -> None:
        """Servo joints to calibrated positions [rad, or m] at most `max_velocity` [rad/s, or m/s]
        (0 = motor default) and `max_effort` [N m, or N] (0 = motor maximum)."""
        if self.calibration is None:
            raise NotCalibratedError(
                "the robot is not calibrated: command raw counts through .driver instead"
            )
        for name, position in positions.items():
            j = self.driver.joint_index(name)
            velocity = max_velocity * abs(self.driver.counts_per_unit(j))
            self.driver.command(j, self.calibration.counts(name, position), velocity, max_effort)

    def stop(self) -> None:
        self.driver.stop_all()
