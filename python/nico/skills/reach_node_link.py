"""How a RobotReacher drives the reach node that runs its controller, by messages alone (as ``nico-reach
--lockstep`` is driven): the target as seen on NICO_TARGET (its fine sighting on NICO_TARGET_FINE, one
utime), an unseen NICO_TARGET as each look begins (the node starts over, ``--restart-on-unseen-target``), the
seen hand on NICO_HAND and a NICO_TICK per robot tick, all stamped with the robot's clock. The node publishes
the joint command the simulator obeys and the reach's status.

``LockstepReachNode``: nico-reach's node (nodes.ReachNode) on the bus of a lock-step robot in this process,
made for each reach with that reach's controller. ``ProcessReachNode``: a ``nico-reach --lockstep`` process on
the LCM of a nico-sim in another process; its controller comes from its options (reach_args of the same
reacher)."""

from __future__ import annotations

import abc
import dataclasses
import time

import nico_lcm
import numpy as np

from nico._core import nodes, runtime
from nico.core import control
from nico.robot.message_bus import Bus, tick_message
from nico.robot.sim_over_lcm import NoAnswerError, SimOverLcm

#: reach_status_t's states as the controller's.
STATUS_STATES = {
    nico_lcm.reach_status_t.HOLDING: control.ReachState.IDLE,
    nico_lcm.reach_status_t.REACHING: control.ReachState.REACHING,
    nico_lcm.reach_status_t.POINTING: control.ReachState.POINTING,
    nico_lcm.reach_status_t.ARRIVED: control.ReachState.CONVERGED,
    nico_lcm.reach_status_t.FAILED: control.ReachState.NOT_CONVERGED,
}


@dataclasses.dataclass
class StatusTick:
    """A tick of a node in another process, as its messages tell it (the fields of control.ReachTick a reacher
    reads)."""

    state: control.ReachState
    moved: bool
    command: np.ndarray  #: [deg]; the last command when it did not move
    fine_phase: bool
    distance: float  #: |target - predicted| [mm]
    steps: int


class _Link(abc.ABC):
    bus: Bus

    @property
    @abc.abstractmethod
    def utime(self) -> int:
        """The robot's clock now [us]: the stamp of everything published."""

    def publish_point(self, channel: str, position_mm: np.ndarray | None) -> None:
        """A point3_t in the left eye's frame now, on ``channel``; None: not seen."""
        point = nico_lcm.point3_t()
        point.utime, point.frame, point.valid = self.utime, "left_eye", position_mm is not None
        if position_mm is not None:
            point.position = [float(v) / 1000.0 for v in position_mm]
        self.bus.publish(channel, point.encode())

    def publish_target(self, seen: tuple[np.ndarray, ...]) -> None:
        """The target as seen: coarse, and fine when given (NICO_TARGET_FINE first: nico-reach pairs them)."""
        if len(seen) > 1:
            self.publish_point(runtime.TARGET_FINE_CHANNEL, seen[1])
        self.publish_point(runtime.TARGET_CHANNEL, seen[0])

    def publish_tick(self, hand: np.ndarray | None) -> None:
        if hand is not None:
            self.publish_point(runtime.HAND_CHANNEL, hand)
        self.bus.publish(runtime.TICK_CHANNEL, tick_message(self.utime))


class LockstepReachNode(_Link):
    """The node on ``driver``'s in-process bus; each reach's controller joins with ``begin``."""

    def __init__(self, driver: nodes.LockstepDriver, arm_joints, neck_joints):
        self.driver, self.bus = driver, driver.bus
        self.arm_joints, self.neck_joints = list(arm_joints), list(neck_joints)
        self._node: nodes.ReachNode | None = None

    @property
    def utime(self) -> int:
        return self.driver.utime

    def begin(self, controller: control.ReachController, looking: bool = False) -> None:
        """``controller``'s node joins the bus until ``end``. ``looking``: the look for a reach's target
        begins (an unseen target starts it over); it integrates the head's rotation from the newest gyro
        sample."""
        self._node = nodes.ReachNode(
            controller,
            self.driver,
            self.arm_joints,
            self.neck_joints,
            lockstep=True,
            restart_on_unseen_target=True,
        )
        if looking:
            self.publish_point(runtime.TARGET_CHANNEL, None)
        self.driver.announce_state(imu=looking)

    def set_target(self, seen: tuple[np.ndarray, ...]) -> None:
        self.publish_target(seen)
        self.driver.deliver()

    def step(self, hand: np.ndarray | None) -> control.ReachTick:
        """The node's iteration on the newest state (and ``hand``, the seen hand [mm]) and its command."""
        self.publish_tick(hand)
        self.driver.deliver()
        return self._node.last_tick

    def end(self) -> None:
        self._node = None  # it leaves the bus


class ProcessReachNode(_Link):
    """nico-reach in another process, on ``world``'s LCM; it hears the joint state and the gyro itself.
    ``pointing``: it was started with ``--point`` (reach_args.nico_point_args), else to reach
    (reach_args.nico_reach_args)."""

    def __init__(self, world: SimOverLcm, pointing: bool = False):
        self.world, self.bus, self.pointing = world, world.lc, pointing
        self._last_command = np.zeros(0)
        # the newest of each; the handlers hold this dict, not self (see SimOverLcm's inbox)
        newest: dict[str, object] = {"status": None, "command": None}
        self._newest = newest
        self.bus.subscribe(
            runtime.REACH_STATUS_CHANNEL,
            lambda _c, d: newest.update(status=nico_lcm.reach_status_t.decode(d)),
        )
        self.bus.subscribe(
            runtime.JOINT_COMMAND_CHANNEL,
            lambda _c, d: newest.update(command=nico_lcm.joint_command_t.decode(d)),
        )

    @property
    def utime(self) -> int:
        return self.world.utime

    def begin(self, controller: control.ReachController, looking: bool = False) -> None:
        """nico-reach's own controller (``controller``, this process's copy of it, goes unused) starts over,
        as a new one would."""
        self.publish_point(runtime.TARGET_CHANNEL, None)

    def set_target(self, seen: tuple[np.ndarray, ...]) -> None:
        self.publish_target(seen)

    def step(self, hand: np.ndarray | None) -> StatusTick:
        """nico-reach's tick on the newest state, from its status (and command) of that tick."""
        utime, newest = self.utime, self._newest
        newest["status"] = None
        self.publish_tick(hand)
        end = time.monotonic() + self.world.answer_timeout
        while newest["status"] is None or newest["status"].utime != utime:
            if time.monotonic() > end:
                raise NoAnswerError(
                    f"nico-reach on {self.world.url}: no reach status for the tick at {utime} us"
                )
            self.bus.handle_timeout(10)
        command, s = newest["command"], newest["status"]
        moved = command is not None and command.utime == utime
        if moved:
            self._last_command = np.degrees(command.position)
        return StatusTick(
            state=STATUS_STATES[s.state],
            moved=moved,
            command=self._last_command,
            fine_phase=bool(s.fine_phase),
            distance=1000.0 * s.distance,
            steps=int(s.steps),
        )

    def end(self) -> None:
        """Nothing: nico-reach holds once its reach has ended."""
