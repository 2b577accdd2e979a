"""The simulated robot behind the MotorDriver interface: raw encoder counts with hidden seeded
power-on offsets, servos with velocity and effort limits that stall at a stop, the gyro, scene
control, ground truth kept apart, and lock-step and real-time stepping."""

import numpy as np
import pytest
from nico._core import drivers, runtime, sim
from nico.core.paths import scene_path
from nico.robot import encoder_calibration as calib


def test_counts_are_integers_with_seeded_hidden_offsets():
    a, b, c = calib.simulator(seed=1), calib.simulator(seed=1), calib.simulator(seed=2)
    assert isinstance(a.motors, drivers.MotorDriver)
    assert a.motors.num_joints() == 21
    counts = [a.motors.read(j).counts for j in range(21)]
    assert all(isinstance(n, int) for n in counts)
    assert counts == [b.motors.read(j).counts for j in range(21)]
    assert counts != [c.motors.read(j).counts for j in range(21)]
    assert not hasattr(a.motors, "joint_positions")  # uncalibrated: counts only


def test_counts_per_unit_is_encoder_times_gear():
    s = calib.simulator()
    spec = sim.motor_spec(s.robot, "neck_pitch")
    assert spec.counts_per_unit == pytest.approx(64 * 141 / (2 * np.pi))
    assert s.motors.counts_per_unit(s.motors.joint_index("neck_pitch")) == pytest.approx(spec.counts_per_unit)


def test_servo_moves_at_the_velocity_limit_and_stalls_at_the_stop():
    s = calib.simulator()
    m = s.motors
    j = m.joint_index("neck_pitch")
    cpu = m.counts_per_unit(j)
    start = m.read(j).counts
    m.command(j, start - int(3 * cpu), 0.3 * cpu, 0.6)
    s.tick()
    s.run(9)
    assert start - m.read(j).counts == pytest.approx(0.3 * cpu, rel=0.05)
    assert not m.stalled(j)
    s.run(30)
    assert m.stalled(j)
    assert s.truth.joint_position("neck_pitch") == pytest.approx(-0.7854, abs=1e-4)
    assert abs(m.effort(j)) == pytest.approx(0.6)
    m.stop(j)
    s.run(3)
    assert not m.stalled(j) and not m.commanded(j)


def test_gyro_noise_bias_and_truth():
    options = sim.SimOptions()
    options.gyro = sim.GyroOptions.ideal()
    options.gyro.noise_density = 0.02 * np.sqrt(2 * options.tick_seconds)  # sigma 0.02 rad/s per tick
    options.gyro.bias = np.array([0.01, 0.0, -0.03])
    s = sim.Simulator(str(scene_path("reach")), options)
    samples = []
    for _ in range(300):
        s.tick()
        samples.append(s.gyro.read().angular_velocity - s.truth.head_angular_velocity())
    samples = np.array(samples)
    assert samples.mean(axis=0) == pytest.approx([0.01, 0.0, -0.03], abs=0.005)
    assert samples.std(axis=0) == pytest.approx([0.02] * 3, rel=0.15)
    assert s.gyro.read().utime == s.utime


def test_the_default_gyro_is_the_adxrs150():
    options = sim.GyroOptions()
    assert options.noise_density == pytest.approx(np.radians(0.05))  # 0.05 deg/s/sqrt(Hz)
    assert options.scale_error == 0.08 and options.bias_instability > 0
    s = sim.Simulator(str(scene_path("reach")), sim.SimOptions())
    assert np.all(np.abs(s.gyro.scale_factors - 1) <= 0.08) and np.any(s.gyro.scale_factors != 1)
    ideal = sim.GyroOptions.ideal()
    assert ideal.noise_density == ideal.scale_error == ideal.bias_instability == 0


def test_scene_control_and_truth_are_separate_from_the_driver():
    s = calib.simulator("joint_attention")
    assert "caregiver_head" in s.scene.mocap_bodies
    s.scene.set_pose("obj_M", [0.7, 0.0, 0.72], [1, 0, 0, 0])
    assert s.truth.object_positions()["obj_M"] == pytest.approx([0.7, 0.0, 0.72])
    s.scene.set_position("caregiver_head", [1.1, 0.05, 1.0])
    assert s.truth.caregiver_head().position == pytest.approx([1.1, 0.05, 1.0])
    assert s.truth.hand() == pytest.approx(s.truth.site_position(s.robot.hand_site))
    with pytest.raises(IndexError, match="mocap"):
        s.scene.set_position("table", [0, 0, 0])
    for name in ("hand", "object_positions", "encoder_offsets"):
        assert not hasattr(s.motors, name)


def test_lock_step_and_real_time():
    # Lock-step advances simulated time only; real time goes through a PacedDriver's clock, whose
    # schedule (not wall-clock timing, which belongs in bench/) is what this checks.
    s = calib.simulator()
    s.run(20)
    assert s.time == pytest.approx(2.0)
    paced = runtime.PacedDriver(s.motors, 0.05)
    for _ in range(6):
        paced.tick()
    assert s.time == pytest.approx(2.6)
    stats = paced.statistics
    assert stats.ticks == 6 and stats.period == pytest.approx(0.05) and stats.skipped == 0


def test_fault_injection_and_bad_input_are_clear_errors():
    s = calib.simulator()
    with pytest.raises(ValueError, match="inside its range"):
        s.motors.inject_obstruction(0, 9.0)
    with pytest.raises(drivers.DriverError, match="no joint 'tail'"):
        s.motors.joint_index("tail")
    with pytest.raises(drivers.DriverError, match="out of range"):
        s.motors.read(21)
    with pytest.raises(RuntimeError, match="cannot load"):
        sim.Simulator("/nonexistent.xml")
