"""The simulated robot behind the lock-step LCM bus (nico.robot.transport): the same numbers as the direct
driver, every command and reading on the bus, and the traffic recorded as a standard LCM event log."""

import lcm
import nico_lcm
import numpy as np
import pytest
from nico._core import nodes
from nico.robot import transport
from nico.robot.handle import Robot


def exercise(robot: Robot, moves: int = 30) -> np.ndarray:
    """Calibrates, then drives the arm through random postures; the encoder readings after every move."""
    robot.calibrate()
    rng = np.random.default_rng(1)
    readings = []
    for _ in range(moves):
        robot.command_positions({n: float(rng.uniform(-0.4, 0.4)) for n in robot.description.arm_joints})
        robot.tick(3)
        readings.append(robot.encoder_counts())
    return np.array(readings)


def test_lockstep_gives_the_direct_drivers_numbers():
    direct = Robot.simulated("reach", seed=4, transport="direct")
    lockstep = Robot.simulated("reach", seed=4, transport="lcm-lockstep")
    assert (direct.transport, lockstep.transport) == ("direct", "lcm-lockstep")
    np.testing.assert_array_equal(exercise(direct), exercise(lockstep))
    np.testing.assert_array_equal(direct.sim.truth.joint_positions(), lockstep.sim.truth.joint_positions())


def test_every_command_and_reading_crosses_the_bus():
    before = transport.traffic()
    robot = Robot.simulated("reach", seed=2)
    robot.calibrate()
    ticks_before, utime_before = robot.motors.message_counts["NICO_JOINT_STATE"], robot.motors.utime
    robot.command_positions({robot.description.arm_joints[0]: 0.2})
    robot.tick(5)
    counts = robot.motors.message_counts
    assert counts["NICO_JOINT_STATE"] - ticks_before == 5
    assert counts["NICO_IMU"] == counts["NICO_JOINT_STATE"]
    assert counts["NICO_JOINT_CALIBRATION"] == 1
    node = robot.motors.sim_node_counters
    assert node.motor_commands == counts["NICO_MOTOR_COMMAND"] > 0  # each one applied by the simulator node
    assert node.rejected == 0
    assert robot.motors.utime - utime_before == 500_000  # the simulated clock: 100 ms a tick
    after = transport.traffic()
    assert after["NICO_JOINT_STATE"] - before.get("NICO_JOINT_STATE", 0) == counts["NICO_JOINT_STATE"]


def test_the_simulated_clock_stamps_the_messages_and_goes_on_across_robots(tmp_path):
    path = tmp_path / "run.lcmlog"
    with transport.recording(path) as log:
        first = Robot.simulated("reach", seed=0)
        first.tick(10)
        end_of_first = first.motors.utime
        second = Robot.simulated("reach", seed=1)
        second.tick(3)
    assert second.motors.utime == end_of_first + 300_000
    assert log.closed
    second.tick()  # after the block: not recorded
    events = list(lcm.EventLog(str(path), "r"))
    assert {e.channel for e in events} >= {"NICO_JOINT_STATE", "NICO_IMU", "NICO_MOTOR_INFO"}
    stamps = [e.timestamp for e in events]
    assert stamps == sorted(stamps)
    state_events = [e for e in events if e.channel == "NICO_JOINT_STATE"]
    states = [nico_lcm.joint_state_t.decode(e.data) for e in state_events]
    assert len(states) == 1 + 10 + 1 + 3  # each robot's power-on state, then one per tick
    assert [s.utime for s in states] == [e.timestamp for e in state_events]
    assert len(events) == log.events
    second_robot_states = states[11:]
    assert second_robot_states[0].utime == end_of_first
    assert states[-1].utime == second.motors.utime - 100_000  # the tick after the block is not in the log


def test_an_unknown_transport_is_refused():
    with pytest.raises(ValueError, match="one of lcm-lockstep, direct"):
        Robot.simulated("reach", transport="carrier-pigeon")


def test_a_log_that_cannot_be_written_is_a_clear_error(tmp_path):
    (tmp_path / "dir").mkdir()
    with pytest.raises(RuntimeError, match="cannot write the LCM log"):
        nodes.EventLog(str(tmp_path / "dir"))
