"""Figs. 5.4 and 5.9 on a forward model of babbling-like samples: the head-fixed and neck models' feedback
paths and their curvature; pointing's shoulder phase oscillating about the line when the step size is held."""

import numpy as np
import pytest
from nico.body.kinematics import ArmKinematics
from nico.core import vision
from nico.experiments import pointing_step, straight_and_curved, sweeps
from nico.skills.pointing import plan as pointing
from nico.skills.reaching import itga_protocols as reaching


@pytest.fixture(scope="module")
def setup():
    theta, truth = sweeps.seen_postures(300, (320,), np.random.default_rng(7))
    x = vision.perception_errors(vision.peripheral_rig_from_model(320), truth)["perceived_mm"]
    model = reaching.train_forward_model(theta, x)
    return model.net, ArmKinematics()


def test_sign_changes_count_crossings_of_the_line():
    assert pointing_step.sign_changes(np.array([5.0, 2.0, -1.0, 1.0, -0.5, -0.2])) == 3
    assert pointing_step.sign_changes(np.array([5.0, 2.0, 0.5])) == 0


def test_a_held_step_size_swings_across_the_line_and_the_controllers_settles(setup):
    net, arm = setup
    far = pointing.pointing_targets(arm, vision.peripheral_rig_from_model(640), 4, np.random.default_rng(1))
    result = pointing_step.run(net, arm, far, steps=30)
    m = result["metrics"]
    assert set(m) >= {"fixed", "adaptive", "eq5_9"} and m["targets"] == 4
    # once within half a step of the line a full step overshoots it; the shortened step does not
    assert m["fixed"]["sign_changes_median"] >= pointing_step.OSCILLATING
    assert m["adaptive"]["sign_changes_median"] < pointing_step.OSCILLATING
    assert m["fixed"]["late_rms_offset_mm_median"] > m["adaptive"]["late_rms_offset_mm_median"]
    assert all(len(s["offsets_mm"]) == 31 for s in result["runs"]["fixed"])


def test_fig5_4_scores_both_models_paths_from_the_same_start(setup):
    net, arm = setup
    rig = vision.peripheral_rig_from_model(320)
    targets, _ = reaching.visible_targets(arm, rig, 3, np.random.default_rng(2))
    task = straight_and_curved.feedback_paths(net, arm, rig, targets)
    assert all(np.allclose(p[0], arm(arm.mid_range_deg)) for p in task["paths"])
    assert all(c >= 0.0 for c in task["curvature"]) and np.mean(task["errors_mm"]) < 5.0
    bent = {**task, "curvature": [2.0 * c + 0.01 for c in task["curvature"]]}
    compared = straight_and_curved.compare(task, bent)
    assert compared["curvature_ratio"] > 2.0
    assert compared["more_curved"]["fraction"] == 1.0
