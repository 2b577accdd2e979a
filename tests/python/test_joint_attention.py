"""Joint attention: the caregiver model, the social delay as §6.3.1 measures it, the
noisy-truth head-pose estimator, the pointing events on LCM and the RBFN learner under the §6.3.2
protocols."""

import dataclasses

import numpy as np
import pytest
from caregivers import head_pointer
from nico.robot import pointing_events
from nico.robot.pointing_events import PointingEvents
from nico.skills.attention import caregiver as cg
from nico.skills.attention import protocols as ja
from nico.skills.attention.caregiver import OBJECTS_MM, SUBJECTS, Caregiver


def test_five_distinct_subjects_and_a_response_that_looks_at_the_object():
    assert len(cg.SUBJECTS) >= 5
    assert len({tuple(s.parameters.values()) for s in cg.SUBJECTS.values()}) == len(cg.SUBJECTS)
    response = cg.Caregiver(cg.SUBJECTS["ada"], seed=1).respond("LL")
    gaze = response.gaze_target

    def off_robot(direction):
        return np.degrees(np.arccos(np.clip(direction @ cg.REFERENCE_POSE, -1.0, 1.0)))

    sway = 4 * cg.SUBJECTS["ada"].parameters["sway_sd_deg"]
    assert off_robot(response.head(-5.0)[0]) < sway  # looking at the robot before, swaying
    resting = response.head(response.settle_s + 0.5 * response.dwell_s)[0]
    assert np.allclose(np.linalg.norm(resting), 1.0)
    # The head turns part of the way; the eyes finish the shift.
    assert 0.2 * off_robot(gaze) < off_robot(resting) < off_robot(gaze)
    assert np.allclose(response.gaze(response.settle_s)[0], gaze, atol=1e-9)
    after = response.settle_s + response.dwell_s + response.turn_s + 0.1
    assert off_robot(response.head(after)[0]) < sway


def test_noisy_truth_estimator_has_its_documented_error():
    rng = np.random.default_rng(0)
    truth = np.tile(cg.direction_to(cg.OBJECTS_MM["M"]), (4000, 1))
    measured = ja.noisy(truth, 1.5, rng)
    per_axis = ja.pose_angles(measured) - ja.pose_angles(truth)
    assert np.std(per_axis, axis=0) == pytest.approx([1.5, 1.5], rel=0.1)
    assert np.abs(per_axis.mean(axis=0)).max() < 0.1


def test_social_delays_as_the_thesis_measures_them():
    delays = ja.social_delays(ja.AttentionConfig(), seed=0, per_subject=40)
    # The true delay comes out of the caregivers' stated timing: a share of the point watched, a choice
    # reaction time among the six objects, the head turn.
    expected = []
    for subject in cg.SUBJECTS.values():
        p = subject.parameters
        choice = p["simple_reaction_s"] + p["choice_s_per_bit"] * np.log2(7)
        reaction = choice * np.exp(p["reaction_log_sd"] ** 2 / 2)  # the lognormal's mean
        turn = p["head_duration_base_s"] + p["head_duration_per_deg_s"] * 15.0  # a typical head turn
        expected.append(-1.5 * (1 - p["wait_share"]) + reaction + turn)
    assert delays["true_mean_s"] == pytest.approx(np.mean(expected), abs=0.15)
    # The filtered curve's minimum comes after the true settling, by about half the filter's width.
    assert 0.3 < delays["mean_s"] - delays["true_mean_s"] < 1.2
    assert delays["sim_minutes_per_100"] < 30.0


def test_a_subject_whose_head_makes_the_whole_shift_is_learned_almost_perfectly(monkeypatch):
    """The learner itself: a caregiver whose head points at the object, steadily, and rests there past the
    sampling moment."""
    pointer = head_pointer()
    monkeypatch.setitem(cg.SUBJECTS, "dan", pointer)
    config = ja.AttentionConfig(pose_noise_deg=0.5)
    rate = ja.recognition_rate(ja.collect("dan", 80, config, 3), ja.tests("dan", 20, config, 3), config)
    assert rate >= 0.9


def test_objects_within_the_eye_only_range_share_a_head_pose():
    """L and R lie 15 and 13 deg to either side: within a typical eye-only range the head does not turn
    toward either, so the head alone cannot tell them apart, and the eyes can."""
    subject = cg.SUBJECTS["ada"].replace(fixation_sd_of_size=0.0, head_amplitude_cv=0.0)
    assert subject.parameters["eye_only_range_yaw_deg"] > 15.0
    left, right = (cg.Caregiver(subject, 0).respond(o) for o in ("L", "R"))
    head = ja.pose_angles(np.array([left.head_target, right.head_target]))
    eyes = ja.pose_angles(np.array([left.gaze_target, right.gaze_target]))
    assert np.linalg.norm(head[0] - head[1]) < 0.5
    assert np.linalg.norm(eyes[0] - eyes[1]) > 25.0


def test_protocols_and_the_eye_cue_across_subjects():
    result = ja.experiment([0], ["thesis", "eye_cue"])["metrics"]
    chance = 1 / len(ja.OBJECT_NAMES)
    assert result["same_subject_rate"] > chance + 0.4 and result["mixed_rate"] > chance + 0.4
    assert result["cross_subject_rate"] < result["same_subject_rate"]  # subjects differ
    assert result["eye_cue_cross_subject_rate"] > result["cross_subject_rate"]


def test_the_learner_picks_its_spread_and_margin_by_cross_validation():
    config = ja.AttentionConfig()
    episodes = ja.collect("cleo", 60, config, 5)
    learner = ja.AttentionLearner(
        ja.training_inputs(episodes, config), [e.pointed_at for e in episodes], config
    )
    assert learner.spread in config.spreads_deg and learner.margin in config.margins_mm
    assert 0.5 < learner.cv_accuracy <= 1.0
    assert set(learner.answer(ja.training_inputs(episodes, config))) <= set(ja.OBJECT_NAMES)


@pytest.mark.slow
def test_over_seeds_the_eyes_and_a_measured_window_recover_what_the_head_alone_loses():
    """The head alone cannot tell apart objects within a caregiver's eye-only range, and a fixed 2-s sample
    catches heads already turning back; her eyes, sampled at her measured delay, tell them apart."""
    variants = ja.experiment([0, 1, 2, 3, 4], ["thesis", "learned_window_eye_cue"], image_poses=0)
    rates = variants["metrics"]["variants"]
    head, both = rates["thesis"], rates["learned_window_eye_cue"]
    assert both["cross_subject"]["mean"] >= 0.9
    for protocol in ("same_subject", "cross_subject", "mixed"):
        assert both[protocol]["mean"] > head[protocol]["mean"] + 0.15, protocol


def test_pointing_events_go_out_on_lcm_and_time_the_sample():
    events = PointingEvents()
    config = ja.AttentionConfig()
    rng = np.random.default_rng(2)
    episode = ja.learning_episode(Caregiver(SUBJECTS["dan"], 1), config, rng, events, number=7, start_s=100.0)
    assert [(m.episode, m.event) for m in events.received] == [
        (7, pointing_events.START),
        (7, pointing_events.COMPLETE),
        (7, pointing_events.RETRACT),
    ]
    start, complete, retract = events.received
    assert complete.object_name == f"obj_{episode.pointed_at}"
    assert np.array(complete.target) * 1000.0 == pytest.approx(OBJECTS_MM[episode.pointed_at])
    assert complete.utime / 1e6 == pytest.approx(
        100.0 + config.engage_s + config.look_down_s + config.look_back_s + config.point_s
    )
    assert start.utime < complete.utime < retract.utime
    assert np.min(np.abs(episode.times_s)) < 1e-9  # a frame at the received completion: the sample's clock
    with pytest.raises(LookupError, match="episode 8"):
        events.completion_s(8)


def test_the_caregiver_follows_the_robots_arm_to_the_object_it_indicates(tmp_path):
    from nico.skills.attention.robot_pointer import RobotPointer
    from nico.skills.babbling import BabbleConfig, Babbler
    from nico.skills.reaching import itga_protocols as reaching

    data = Babbler(BabbleConfig(samples=300, perception="analytic", seed=4)).run()
    path = str(tmp_path / "model.rbfn")
    reaching.train_forward_model(data.theta_deg, data.x_mm).net.save(path)
    robot = RobotPointer(path)
    points = {name: robot.point(name) for name in OBJECTS_MM}
    assert all(o in OBJECTS_MM and np.isfinite(a) and a >= 0 for o, a in points.values())
    # Turning its trunk toward each object, the robot's point indicates every one; the right arm alone
    # cannot point at the far-left ones.
    assert all(o == n for n, (o, _) in points.items()), points
    alone = RobotPointer(path, trunk_turn=False)
    assert alone.point("R")[1] > 8.0 and alone.point("RR")[1] > 8.0
    # An episode's caregiver answers the indicated object, not the intended one.
    config = ja.AttentionConfig(pointing_model=path)
    care = Caregiver(SUBJECTS["ada"].replace(wrong_object_p=0.0), 3)
    rng = np.random.default_rng(6)
    for number in range(12):
        episode = ja.learning_episode(care, config, rng, PointingEvents(), number)
        assert episode.looked_at == points[episode.pointed_at][0]


def test_fig6_9_plots_the_mixed_run_whose_rate_the_protocol_reports(tmp_path):
    from nico.experiments import sweeps
    from nico.experiments.thesis import attention

    config = sweeps.AttentionSweepConfig(seeds=(0,), variants=("thesis",))
    metrics, figure = attention.fig6_9(config, 0, tmp_path / "fig6_9.png")
    rate = ja.mixed_rate(
        dataclasses.replace(config.attention, **ja.LEARNER_VARIANTS["thesis"]), 0, list(SUBJECTS)
    )
    assert metrics["test_samples"] == 100 and metrics["rate"] == rate
    assert metrics["misclassified"] == round(100 * (1 - rate))
    assert figure.is_file()
