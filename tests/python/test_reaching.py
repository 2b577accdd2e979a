"""Reaching and pointing on the simulated Nico: ITGA on a forward model learned from babbling,
scored by the exact kinematics; pointing ends on the shoulder-target line."""

import numpy as np
import pytest
from nico.body.kinematics import ArmKinematics
from nico.core import control, vision
from nico.experiments import comparisons
from nico.experiments import reach_tests as reach_experiment
from nico.skills.babbling import BabbleConfig, babble
from nico.skills.pointing import plan as pointing
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.reaching import reachability


@pytest.fixture(scope="module")
def setup():
    data = babble(BabbleConfig(samples=300, perception="analytic", seed=7))
    model = reaching.train_forward_model(data.theta_deg, data.x_mm)
    arm = ArmKinematics()
    rig = vision.peripheral_rig_from_model(320, 240)
    targets, postures = reaching.visible_targets(arm, rig, 15, np.random.default_rng(1))
    return data, model, arm, rig, targets, postures


def test_the_knee_picks_a_margin_and_about_a_hundred_units(setup):
    _, model, *_ = setup
    assert 0.5 < model.margin_mm < 8.0
    assert 40 <= model.net.num_centers <= 200
    assert model.net.training_curve[-1] <= model.margin_mm


def test_targets_are_reachable_postures_seen_by_both_cameras(setup):
    *_, arm, rig, targets, postures = setup
    assert np.allclose([arm(p) for p in postures], targets)
    assert all(vision.perceive_point(rig, t).visible for t in targets)


def test_exact_small_steps_reach_and_the_learned_model_gets_close(setup):
    _, model, arm, _, targets, _ = setup
    exact = [reaching.reach(model.net, arm, t, "fJ", 2.0) for t in targets]
    assert np.median(reaching.final_errors(arm, exact, targets)) < 0.5
    learned = [reaching.reach(model.net, arm, t, "f~J~", 10.0) for t in targets]
    errors = reaching.final_errors(arm, learned, targets)
    assert np.median(errors) < 8.0
    # The blind reach stops where the model predicts the target, not where the arm is.
    assert np.median([r.distance for r in learned]) < 10.0


def test_visual_feedback_beats_the_blind_reach(setup):
    _, model, arm, _, targets, _ = setup
    fine_rig = vision.peripheral_rig_from_model(640, 480)
    blind = reaching.final_errors(arm, [reaching.reach(model.net, arm, t) for t in targets], targets)
    fine = [reaching.protocol_4_3(model.net, arm, t, fine_rig)[1] for t in targets]
    assert np.median(reaching.final_errors(arm, fine, targets)) < np.median(blind)
    assert np.mean([np.mean(r.perceived) for r in fine if r.steps]) > 0.5


def test_pointing_ends_near_the_shoulder_target_line(setup):
    _, model, arm, rig, *_ = setup
    far = pointing.pointing_targets(arm, rig, 20, np.random.default_rng(2))
    shoulder = arm.shoulder_mm()
    assert np.all(np.linalg.norm(far - shoulder, axis=1) >= 400.0)
    # the robot's own estimate of its shoulder, from f~ alone, lies near the true one
    assert np.linalg.norm(pointing.shoulder_estimate(model.net) - shoulder) < 15.0
    aimed, plain = [], []
    for target in far:
        result = pointing.point_at(model.net, arm, target, aim=True)
        assert result.truncated.any() and not result.converged
        assert result.stop_reason == control.StopReason.ALIGNED
        aimed.append(pointing.pointing_angle_deg(arm, result.theta, target))
        unaimed = pointing.point_at(model.net, arm, target, aim=False)
        plain.append(pointing.pointing_angle_deg(arm, unaimed.theta, target))
    assert max(aimed) < 3.0
    assert np.mean(aimed) < np.mean(plain)  # Eq. 5.9's fixed point lies off the line where J~ is off


def test_path_curvature():
    line = np.outer(np.linspace(0, 1, 11), [10.0, 0.0, 0.0])
    assert reaching.path_curvature(line) == pytest.approx(0.0, abs=1e-12)
    arc = np.column_stack(
        [np.cos(np.linspace(0, np.pi, 21)), np.sin(np.linspace(0, np.pi, 21)), np.zeros(21)]
    )
    assert reaching.path_curvature(arc) == pytest.approx(0.5, abs=1e-3)


def test_unknown_variant_is_refused(setup):
    _, model, arm, *_ = setup
    with pytest.raises(ValueError, match="variant"):
        reaching.variant_functions("fJJ", model.net, arm)


@pytest.fixture(scope="module")
def rendered_run():
    """The thesis-protocol run with the project's improvements (the balls' outlines fitted, pointing aimed):
    400 rendered samples at 320x240, spread 130, knee margin, 100 targets; the neck-babbled model from 400
    more at the neck's default (§5.1's) range."""
    data = babble(BabbleConfig(samples=400, perception="rendered", ball_method="outline", seed=0))
    neck = babble(BabbleConfig(samples=400, perception="rendered", ball_method="outline", neck=True, seed=5))
    return reach_experiment.run(data, reach_experiment.ReachConfig(), neck_dataset=neck)


@pytest.mark.slow
def test_issue_6_numbers_on_rendered_babbling(rendered_run, tmp_path):
    m = rendered_run["metrics"]
    assert m["blind_mean_error_mm"] <= 5.0
    assert m["fJ_step2_mean_error_mm"] <= 0.3
    assert m["feedback_640_mean_error_mm"] <= 1.0
    # The issue asks for all 20 within 3 deg. Eq. 5.9 alone left 18/20 here (3-4 deg misses: J~'s direction
    # error at stretched-arm postures); aimed at the shoulder f~ implies, all end within 3 deg.
    assert m["tests"]["pointing"]["blind_aimed"]["fraction_within_3deg"] == 1.0
    assert m["tests"]["pointing"]["feedback_aimed"]["fraction_within_3deg"] == 1.0
    assert m["tests"]["pointing"]["shoulder_estimate_error_mm"] < 15.0
    assert m["reachability_accuracy"] >= 0.9
    assert m["tests"]["fig5_4"]["more_curved"]["sign_test_p"] < 0.05  # Fig. 5.4: curved beside straight
    files = reach_experiment.write(rendered_run, tmp_path)
    assert all(p.exists() for p in files.values())


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="at the range of Fig. 5.3's ratio of 3 the ignored head translation alone puts the analytic "
    "babbling's model about 30 mm off and the realistic gyro's drift adds to it (REPRODUCTION.md's row)",
)
def test_the_neck_models_blind_error_is_about_20mm(rendered_run):
    """§5.1's "about 20mm" by the claim's own rule (neither a bound below nor only "above head fixed")."""
    neck_row = next(row for row in comparisons.TABLE if row["id"] == "reaching.neck_blind")
    assert comparisons.evaluate(neck_row, rendered_run["metrics"]).ok


def test_the_reachability_classifier_learns_from_its_own_tries(setup):
    _, model, arm, rig, *_ = setup
    result = reachability.evaluate(model.net, arm, rig, train=120, test=60, seed=3)
    assert 0.3 < result["test_reachable_fraction"] < 0.8  # both classes are there
    assert result["accuracy"] >= 0.85
    assert result["accuracy"] > max(result["test_reachable_fraction"], 1 - result["test_reachable_fraction"])


def test_the_knee_over_the_whole_curve_learns_from_samples_too_noisy_for_the_usual_margins():
    """Neck babbling's samples carry the head's translation: no margin of the usual grid is reached."""
    arm = ArmKinematics()
    rng = np.random.default_rng(4)
    theta = np.array([arm.random_posture_deg(rng) for _ in range(150)])
    x = np.array([arm(t) for t in theta]) + rng.normal(0.0, 25.0, (150, 3))
    usual = reaching.train_forward_model(theta, x)
    model = reaching.train_forward_model(theta, x, margins=None)
    step = reaching.CURVE_MARGIN_STEP_MM
    assert model.margins[-1] < model.net.training_curve[0] <= model.margins[-1] + step  # the whole curve
    assert model.margin_mm > reaching.DEFAULT_MARGINS_MM[-1]
    # the usual grid's knee lies where only fitting the noise gets: nearly every sample a centre
    assert model.net.num_centers < usual.net.num_centers // 2
