"""nico.skills.forward_models: each peer against a case its source reports, its Jacobian against finite
differences, and every one driving the same blind ITGA on the arm."""

import numpy as np
import pytest
from nico.body.kinematics import ArmKinematics
from nico.core import model_selection, vision
from nico.experiments.sweeps import seen_postures
from nico.skills.forward_models import LEARNERS
from nico.skills.forward_models.gaussian_process import GaussianProcess
from nico.skills.forward_models.knn_local_linear import KnnLocalLinear
from nico.skills.forward_models.lwr import LocallyWeightedRegression
from nico.skills.forward_models.rbfn_cv import RbfnCv
from nico.skills.forward_models.rbfn_knee import RbfnKnee
from nico.skills.reaching import itga_protocols as reaching


@pytest.fixture(scope="module")
def arm_data():
    """200 babbling-like samples (perceived at 320x240) and 200 held-out true positions."""
    theta, truth = seen_postures(400, (320,), np.random.default_rng(3))
    x = vision.perception_errors(vision.peripheral_rig_from_model(320), truth[:200])["perceived_mm"]
    return theta[:200], x, theta[200:], truth[200:]


def finite_difference_jacobian(model, theta: np.ndarray, step: float = 1e-4) -> np.ndarray:
    columns = [
        (model.predict(theta + step * e) - model.predict(theta - step * e)) / (2 * step)
        for e in np.eye(theta.size)
    ]
    return np.column_stack(columns)


def cross(x: np.ndarray) -> np.ndarray:
    """The 'cross' function of Vijayakumar, D'Souza & Schaal 2005 (§4.1, their 2-D benchmark)."""
    r2 = (x**2).sum(axis=1)
    return np.maximum.reduce([np.exp(-10 * x[:, 0] ** 2), np.exp(-50 * x[:, 1] ** 2), 1.25 * np.exp(-5 * r2)])


def test_lwr_learns_the_cross_function_to_a_small_nmse():
    # Vijayakumar et al. 2005 train on 500 noisy samples (σ = 0.1) of the cross in [-1, 1]² and test on a
    # noise-free 41×41 grid; LWPR, adapting each field's D, reaches an nMSE of about 0.02. One D for every
    # field (CV picks 0.05 of the span) gets about 0.05; one twice as wide, 0.17.
    rng = np.random.default_rng(0)
    x = rng.uniform(-1, 1, (500, 2))
    y = cross(x) + rng.normal(0, 0.1, 500)
    model = LocallyWeightedRegression().fit(x, y[:, None])
    grid = np.stack(np.meshgrid(np.linspace(-1, 1, 41), np.linspace(-1, 1, 41)), axis=-1).reshape(-1, 2)
    truth = cross(grid)
    predicted = np.array([model.predict(g)[0] for g in grid])
    nmse = np.mean((predicted - truth) ** 2) / np.var(truth)
    assert nmse < 0.06
    # fields created by LWPR's rule: fewer than the samples, and none activating another above w_gen
    assert 10 < len(model.centres) < 500


def test_gp_ard_finds_the_irrelevant_joint_and_its_gradient_is_the_posterior_means():
    # Rasmussen & Williams 2006 §5.1, Fig. 5.1: ARD gives an input the output ignores a long length scale.
    rng = np.random.default_rng(1)
    theta = rng.uniform(-90, 90, (120, 3))
    radians = np.radians(theta)
    x = np.column_stack([100 * np.sin(radians[:, 0]), 100 * np.cos(radians[:, 1]), 50 * radians[:, 0]])
    model = GaussianProcess().fit(theta, x)
    relevant, irrelevant = model.length_scales_deg[:2], model.length_scales_deg[2]
    assert irrelevant > 10 * relevant.max()
    test = rng.uniform(-80, 80, (50, 3))
    r = np.radians(test)
    truth = np.column_stack([100 * np.sin(r[:, 0]), 100 * np.cos(r[:, 1]), 50 * r[:, 0]])
    assert np.abs(np.array([model.predict(t) for t in test]) - truth).max() < 1.0
    q = test[0]
    # The fitted noise may sit at its 1e-8 bound, leaving ~1e-9 mm of round-off in each prediction: a 0.01°
    # step keeps it out of the difference quotient, whose truncation error at length scales > 100° is ~1e-8.
    np.testing.assert_allclose(model.jacobian(q), finite_difference_jacobian(model, q, step=1e-2), atol=1e-5)


def test_knn_local_linear_reproduces_a_linear_map_exactly():
    # a first-degree local fit is exact on a linear function (Cleveland 1979), whatever the weights
    rng = np.random.default_rng(2)
    slope, offset = rng.normal(size=(3, 6)), np.array([10.0, -5.0, 300.0])
    theta = rng.uniform(-50, 50, (60, 6))
    model = KnnLocalLinear(ridge=0.0).fit(theta, theta @ slope.T + offset)
    q = rng.uniform(-40, 40, 6)
    np.testing.assert_allclose(model.predict(q), slope @ q + offset, atol=1e-8)
    np.testing.assert_allclose(model.jacobian(q), slope, atol=1e-9)


def test_the_rbfn_wrappers_are_the_projects_fits(arm_data):
    theta, x, test, _ = arm_data
    knee = RbfnKnee().fit(theta, x)
    np.testing.assert_array_equal(
        knee.predict(test[0]), reaching.train_forward_model(theta, x).net.predict(test[0])
    )
    cv = RbfnCv(spreads=(100.0, 160.0), ridges=(0.0, 1e-8)).fit(theta, x)
    choice = model_selection.fit_cross_validated(theta, x, (100.0, 160.0), (0.0, 1e-8))
    assert (cv.choice.spread, cv.choice.ridge) == (choice.spread, choice.ridge)
    np.testing.assert_allclose(cv.jacobian(test[0]), choice.net.jacobian(test[0]))


@pytest.mark.parametrize("name", ["gaussian_process", "lwr"])
def test_analytic_jacobians_match_finite_differences_on_the_arm(arm_data, name):
    theta, x, test, _ = arm_data
    model = LEARNERS[name]().fit(theta, x)
    for q in test[:3]:
        np.testing.assert_allclose(model.jacobian(q), finite_difference_jacobian(model, q), atol=1e-4)


@pytest.mark.parametrize("name", sorted(LEARNERS))
def test_every_peer_drives_the_blind_itga_close_to_reachable_targets(arm_data, name):
    theta, x, test, truth = arm_data
    model = LEARNERS[name](**({"spreads": (130.0,)} if name == "rbfn_cv" else {})).fit(theta, x)
    heldout = np.sqrt(np.mean(np.sum((np.array([model.predict(t) for t in test]) - truth) ** 2, axis=1)))
    arm = ArmKinematics()
    targets, _ = reaching.visible_targets(
        arm, vision.peripheral_rig_from_model(320), 10, np.random.default_rng(5)
    )
    results = [reaching.reach(model, arm, t) for t in targets]
    errors = reaching.final_errors(arm, results, targets)
    # 200 samples in 6-D: the blind error stays within the model's held-out error's order (mean ~1-30 mm)
    assert np.mean(errors) < 2.0 * heldout + 5.0
    assert np.mean(errors) < 40.0
