"""The rbfn experiment's claims beyond its sweep: §5.1.1's samples with the wrists frozen against the
six-joint arm's, and Fig. 4.4's optimal margin against the stereo error."""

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


def test_the_optimal_margin_grows_with_the_stereo_error():
    from nico.experiments import margin_noise

    config = margin_noise.MarginNoiseConfig(errors=((320, 1.0), (160, 2.0)), sets=2, test_points=300)
    result = margin_noise.sweep(config, sweeps.SerialExecutor())
    small, large = result["errors"]
    assert large["stereo_rms_mm"] > 3.0 * small["stereo_rms_mm"]
    assert large["optimal_margin_mm"] > small["optimal_margin_mm"]
    assert result["optimal_margin_per_rms_mm"] > 0.0
