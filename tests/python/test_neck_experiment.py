"""The §5.1 neck experiment (Figs. 5.3, 5.5, 5.6) in quick mode, in this process."""

import math

import numpy as np
import pytest
from nico.experiments import comparisons
from nico.experiments.sweeps import SerialExecutor
from nico.experiments.thesis import Context, neck
from nico.skills.babbling import BabbleConfig


def test_the_neck_experiment_runs_quick(tmp_path):
    with SerialExecutor() as executor:
        outcome = neck.run(Context(tmp_path, executor, quick=True, seed=0))
    m = outcome.metrics
    names = [
        "fig5_3_hand_over_eye_sd",
        "fig5_3_hand_over_eye_sd_full_neck_range",
        "fig5_5_curvature_median_normal",
        "fig5_5_curvature_median_enlarged",
        *(f"fig5_6_curvature_median_step{s:g}" for s in neck.LARGER_STEPS_MM),
    ]
    for name in names:
        assert math.isfinite(m[name]), name
    for summary in m["reaches"].values():
        assert all(math.isfinite(v) for v in summary.values())
    # At the derived range, on postures other than the derivation's, the ratio is the thesis's 3 within 1.
    assert m["neck_range"] == BabbleConfig().neck_range
    assert abs(m["fig5_3_hand_over_eye_sd"] - neck.RATIO) <= 1.0
    assert m["fig5_3_hand_over_eye_sd_full_neck_range"] < m["fig5_3_hand_over_eye_sd"]
    rows = comparisons.rows("neck", m, outcome.notes)
    assert {r.figure for r in rows} == {"Fig. 5.3", "Fig. 5.5", "Fig. 5.6"}
    assert abs(m["neck_range_derived"] - m["neck_range"]) <= 0.005
    assert all(isinstance(r.ours, float) and np.isfinite(r.ours) for r in rows)
    assert all(r.note for r in rows)
    assert len(outcome.figures) == 3
    for figure in outcome.figures:
        assert figure.is_file() and figure.parent == tmp_path / "neck"


def test_the_eye_moves_with_the_neck_range():
    rng = np.random.default_rng(0)
    narrow_eye, hand = neck.eye_and_hand_positions(0.1, 200, rng)
    wide_eye, _ = neck.eye_and_hand_positions(1.0, 200, rng)
    assert neck.spread_mm(narrow_eye) < neck.spread_mm(wide_eye) < neck.spread_mm(hand)


def test_babbling_moves_the_neck_within_the_derived_range():
    """BabbleConfig's neck range is Fig. 5.3's measurement inverted for the thesis's ratio, to its two
    decimals."""
    assert abs(neck.derive_neck_range() - BabbleConfig().neck_range) <= 0.005


def test_the_derivation_inverts_the_measurement():
    derived = neck.derive_neck_range(5.0, count=200, seed=1)
    assert abs(neck.hand_over_eye(derived, 200, 1) - 5.0) < 0.01
    assert derived < neck.derive_neck_range(3.0, count=200, seed=1)
    with pytest.raises(ValueError, match="no neck range"):
        neck.derive_neck_range(1.0, count=200, seed=1)  # the eye never moves as far as the hand
