"""Reaching after a head turn, the same on the in-process robot lock-step and with nico-reach against
nico-sim as processes over real LCM (private network namespace): the neck turns, the gyro's rotation is
integrated by the C++ controller, the target is seen in the turned eyes, and the blind reach lands within
2 mm of where the lock-step one does — and far closer than without compensation."""

import json

import numpy as np
import pytest
from lcm_processes import joint_ranges, needs_namespace, run_probe, train_arm_model
from moved_head_probe import SPEED, Body
from nico.body.kinematics import ARM_JOINTS, HAND_SITE, ArmKinematics, eye_from_world, to_eye_mm
from nico.core import control
from nico.core.learning import Rbfn
from nico.experiments.thesis import moved_head
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.neck_gyro import NeckGyro, eye_in_imu

TURN_DEG = 15.0


@pytest.fixture(scope="module")
def model_file(tmp_path_factory):
    """Exact kinematics of the right arm with the body at the babble keyframe (where nico-reach's gyro frame
    is Nico's)."""
    return train_arm_model(ArmKinematics(), tmp_path_factory.mktemp("moved") / "arm.rbfn")


@pytest.fixture(scope="module")
def targets():
    config = moved_head.MovedHeadConfig(targets=2, angles_deg=(TURN_DEG,), seed=9)
    world, directions = moved_head.targets(config)
    return world, [moved_head.turn(TURN_DEG, d) for d in directions]


def lockstep(model_file, world_targets, turns, scheme) -> list[float]:
    """The probe's sequence on the in-process robot, one simulator tick per controller tick: the final
    errors [mm] as the body model places the hand."""
    robot = ready_robot(BabbleConfig(seed=0, ideal_gyro=True))
    net = Rbfn.load(model_file)
    gyro, body = NeckGyro(robot), Body()
    neck = dict(zip(gyro.neck_joints, np.radians(gyro.neck_deg()), strict=True))
    ranges = joint_ranges()
    head = control.HeadCompensationOptions(scheme=scheme, eye_in_imu=eye_in_imu(robot))
    controller = control.ReachController(
        net,
        net,
        np.degrees([ranges[n] for n in ARM_JOINTS]),
        options=control.ReachControllerOptions(head=head),
        step_size=10.0,
        max_steps=300,
    )
    arm = [robot.driver.joint_index(n) for n in ARM_JOINTS]
    gyro.restart()
    fed = 0

    def feed() -> None:  # every sample since the last, as nico-reach takes each NICO_IMU
        nonlocal fed
        for sample in gyro.samples[fed:]:
            controller.take_imu(*sample)
        fed = len(gyro.samples)

    def turn_to(posture) -> None:
        gyro.turn(posture, 0.5, settle_deg=0.05, max_ticks=60)
        feed()

    def believed() -> Body:
        return body.at(robot.joint_names, robot.joint_positions())

    errors = []
    for target_m, turn in zip(world_targets, turns, strict=True):
        turn_to(neck | {n: neck[n] + np.radians(d) for n, d in turn.items()})
        controller.set_target(to_eye_mm(eye_from_world(believed().world), target_m))
        theta = np.degrees(robot.joint_positions()[arm])
        while (tick := controller.tick(theta)).moved:
            robot.command_positions(dict(zip(ARM_JOINTS, np.radians(tick.command), strict=True)))
            robot.tick()
            gyro.sample()
            feed()
            theta = tick.command
        assert tick.state == control.ReachState.CONVERGED
        # nico-reach now commands nothing, and nico-sim's watchdog (0.3 s) holds the arm where it is
        robot.tick(round(0.3 * SPEED / 0.1))
        for j in arm:
            robot.driver.stop(j)
        robot.tick_until_still(0.05, 60, on_tick=gyro.sample)
        feed()
        hand = np.asarray(believed().world.site_position(HAND_SITE))
        errors.append(float(np.linalg.norm(hand - target_m) * 1000.0))
        turn_to(neck)
    return errors


@needs_namespace
def test_nico_reach_against_nico_sim_reaches_after_a_head_turn_as_the_lockstep_robot(
    tmp_path, model_file, targets
):
    world_targets, turns = targets
    args = (tmp_path, model_file, json.dumps(world_targets.tolist()), json.dumps(turns))
    result = run_probe("moved_head_probe.py", *args, timeout=240)
    assert result["ready"], result
    processes = np.array([r["error_mm"] for r in result["runs"]])
    assert all(r["state"] == 3 for r in result["runs"]), result  # ARRIVED
    assert result["report"]["imus"] > 0
    compensated = np.array(lockstep(model_file, world_targets, turns, control.HeadCompensation.EVERY_TICK))
    uncompensated = np.array(lockstep(model_file, world_targets, turns, control.HeadCompensation.OFF))
    np.testing.assert_allclose(processes, compensated, atol=2.0)
    assert np.all(processes < 0.6 * uncompensated), (processes, uncompensated)
