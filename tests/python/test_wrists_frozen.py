"""§5.1.1: the samples a forward model of the arm needs with its wrists frozen against the six-joint arm."""

import numpy as np
from nico.experiments import sweeps, wrists_frozen


def test_matching_size_interpolates_where_the_curve_reaches_the_level():
    sizes, rmse = np.array([50.0, 100.0, 200.0]), np.array([8.0, 4.0, 2.0])
    assert np.isclose(wrists_frozen.matching_size(sizes, rmse, 4.0), 100.0)
    assert np.isclose(wrists_frozen.matching_size(sizes, rmse, np.sqrt(8.0 * 4.0)), np.sqrt(50.0 * 100.0))
    assert wrists_frozen.matching_size(sizes, rmse, 1.0) is None  # never reached
    assert wrists_frozen.matching_size(sizes, rmse, 9.0) is None  # already at the smallest


def test_frozen_wrists_need_fewer_samples_for_the_same_error():
    config = wrists_frozen.WristsConfig(sizes_4dof=(60, 120, 240, 400), sets=2, test_points=300)
    result = wrists_frozen.sweep(config, sweeps.SerialExecutor())
    assert len(result["tasks"]) == 2 * 4 + 2
    assert {t["dof"] for t in result["tasks"]} == {4, 6}
    # two fewer joints: at 400 samples the 4-DOF model is the better one, so it matches sooner
    assert result["rmse_4dof_mm"][-1] < result["rmse_6dof_at_400_mm"]
    assert result["samples_4dof_matching_6dof_at_400"] < 400
    assert result["sample_ratio"] > 1.0
