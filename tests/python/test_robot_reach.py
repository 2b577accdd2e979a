"""§4.3 and §5.2 on the simulated robot itself: the C++ ReachController lock-step with the motors, the target
and the hand seen in rendered images."""

import numpy as np
import pytest
from nico.body.kinematics import ARM_JOINTS, ArmKinematics
from nico.core import vision
from nico.core.robot_description import NICO
from nico.skills.babbling import BabbleConfig, Babbler
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.robot_reacher import (
    RobotReachConfig,
    RobotReacher,
    point_on_robot,
    target_positions,
)


@pytest.fixture(scope="module")
def reacher():
    babbler = Babbler(BabbleConfig(samples=400, perception="analytic", seed=11))
    data = babbler.run()
    model = reaching.train_forward_model(data.theta_deg, data.x_mm)
    return RobotReacher(babbler.robot, model.net)


def test_the_robot_reaches_seen_targets_with_visual_feedback(reacher):
    arm = ArmKinematics()
    # Whole in both views: the centre well inside the images.
    _, postures = reaching.visible_targets(
        arm, vision.peripheral_rig_from_model(320, 240), 4, np.random.default_rng(5), border_margin_px=30.0
    )
    results = [reacher.reach(p) for p in target_positions(arm, postures)]
    seen = [r for r in results if r["seen"]]
    assert len(seen) >= 3
    errors = np.array([r["error_mm"] for r in seen])
    assert np.median(errors) < 5.0
    assert all(r["feedback_ticks"] > 0 for r in seen)
    # The joints stayed within their ranges the whole time.
    theta = reacher.theta_deg()
    assert np.all(theta >= reacher.limits[:, 0] - 1.0) and np.all(theta <= reacher.limits[:, 1] + 1.0)


def test_a_blind_reach_never_looks_at_the_hand_and_feedback_improves_on_it(reacher):
    arm = ArmKinematics()
    _, postures = reaching.visible_targets(
        arm, vision.peripheral_rig_from_model(320, 240), 1, np.random.default_rng(5), border_margin_px=30.0
    )
    target = target_positions(arm, postures)[0]
    blind = RobotReacher(reacher.robot, reacher.net, RobotReachConfig(feedback=False)).reach(target)
    assert blind["seen"] and blind["feedback_ticks"] == 0
    assert blind["state"] == "CONVERGED" and blind["perceived_distance_mm"] < 10.0  # within a step on f~
    assert blind["error_mm"] < 5.0  # Fig. 4.8's bound for blind ITGA
    assert reacher.reach(target)["error_mm"] < blind["error_mm"]  # seeing the hand takes out f~'s error


def test_the_robot_points_along_the_shoulder_target_line(reacher):
    result = point_on_robot(reacher, 3, np.random.default_rng(7))
    assert result["targets"] == 3
    assert result["aligned"] == 3  # each ended "aligned", not at the step cap
    assert result["max_deg"] < 3.0
    theta = reacher.theta_deg()
    assert np.all(theta >= reacher.limits[:, 0] - 1.0) and np.all(theta <= reacher.limits[:, 1] + 1.0)


def test_a_target_out_of_view_is_reported_not_reached(reacher):
    assert reacher.reach(np.array([0.0, 2.0, 0.5])) == {"seen": False}


def test_an_uncalibrated_robot_is_refused():
    from nico.robot.handle import Robot

    with pytest.raises(ValueError, match="calibrated"):
        RobotReacher(Robot.simulated(), None)


def test_the_robot_perceives_with_the_calibration_it_is_given(reacher, tmp_path):
    """A calibration whose focal lengths are 5 % long places the ball 5 % further: the reacher's perception
    reads that file, not the simulator's true cameras."""
    arm = ArmKinematics()
    true_rig = vision.peripheral_rig_from_model(640)
    cameras = [
        vision.CameraModel(c.width, c.height, 1.05 * c.fx, 1.05 * c.fy, c.cx, c.cy, c.k1, c.k2)
        for c in (true_rig.left, true_rig.right)
    ]
    long_focus = tmp_path / "stereo.yaml"
    vision.save_stereo_yaml(str(long_focus), vision.StereoRig.parallel(*cameras, true_rig.baseline_mm))
    calibrated = RobotReacher(reacher.robot, reacher.net, RobotReachConfig(camera_yaml=str(long_focus)))
    _, postures = reaching.visible_targets(arm, true_rig, 1, np.random.default_rng(3), border_margin_px=60.0)
    reacher.robot.sim.scene.set_position("target", target_positions(arm, postures)[0])
    reacher.robot.command_positions(dict(zip(ARM_JOINTS, NICO.arm_rest, strict=True)))  # out of view
    for _ in range(15):
        reacher.robot.tick()
    seen_true, seen_calibrated = (r.perceive("target_ball", 640) for r in (reacher, calibrated))
    assert seen_true is not None and seen_calibrated is not None
    assert seen_calibrated[2] / seen_true[2] == pytest.approx(1.05, abs=0.01)  # depth scales with f


def test_after_a_head_turn_the_gyro_compensated_reach_lands_closer(reacher):
    """§5.1, Eq. 5.4: with the neck turned 15° the target is seen in the turned eyes; rotated back by the
    gyro's integral it is reached within the eyes' translation, used as seen it is missed by far more."""
    import dataclasses

    from nico.core import control
    from nico.experiments.thesis import moved_head

    config = moved_head.MovedHeadConfig(targets=2, angles_deg=(15.0,), seed=3)
    world_targets, directions = moved_head.targets(config)
    base = reacher.config
    errors = {}
    try:
        for scheme in (control.HeadCompensation.EVERY_TICK, control.HeadCompensation.OFF):
            reacher.config = dataclasses.replace(base, feedback=False, head_compensation=scheme)
            results = [
                reacher.reach(t, moved_head.turn(15.0, d))
                for t, d in zip(world_targets, directions, strict=True)
            ]
            assert all(r["seen"] for r in results)
            errors[scheme.name] = np.array([r["error_mm"] for r in results])
            if scheme == control.HeadCompensation.EVERY_TICK:
                # the gyro integrated the turn: a 15° pan-tilt turn rotates the eyes by 15–18°
                assert all(14.0 < r["head_rotation_deg"] < 19.0 for r in results)
    finally:
        reacher.config = base
    translation = [moved_head.TurnedHead().eye_translation_mm(moved_head.turn(15.0, d)) for d in directions]
    assert np.all(errors["EVERY_TICK"] < 0.6 * errors["OFF"])
    assert np.all(errors["EVERY_TICK"] < 1.5 * np.array(translation) + 5.0)
    # the head turned back to where the model was learned
    assert np.allclose(reacher.gyro.neck_deg(), reacher.neck_reference_deg, atol=1.0)


def test_on_the_lock_step_bus_the_reach_nodes_commands_are_what_the_simulator_obeys(reacher):
    arm = ArmKinematics()
    _, postures = reaching.visible_targets(
        arm, vision.peripheral_rig_from_model(320, 240), 1, np.random.default_rng(8), border_margin_px=30.0
    )
    bus = reacher.link.driver
    assert bus is not None and reacher.robot.transport == "lcm-lockstep"
    before, obeyed = dict(bus.message_counts), bus.sim_node_counters.joint_commands
    result = reacher.reach(target_positions(arm, postures)[0])
    counts = bus.message_counts
    sent = counts["NICO_JOINT_COMMAND"] - before.get("NICO_JOINT_COMMAND", 0)
    assert sent > 0 and bus.sim_node_counters.joint_commands - obeyed == sent
    assert counts["NICO_REACH_STATUS"] - before.get("NICO_REACH_STATUS", 0) == result["ticks"]
    # the hand seen, or carried on from its last sighting while hidden
    assert counts["NICO_HAND"] - before.get("NICO_HAND", 0) >= result["feedback_ticks"] > 0
    assert bus.sim_node_counters.rejected == 0 and result["error_mm"] < 5.0
