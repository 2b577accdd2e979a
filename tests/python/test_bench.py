"""`nico bench`: one entry point over bench/, its JSON headline and its results file (speeds not asserted)."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from cli_output import json_line
from nico.tools import bench as bench_suite

NICO = str(Path(sys.executable).parent / "nico")


def nico_bench(*args, tmp_path):
    return subprocess.run(
        [NICO, "bench", *args, "--out", str(tmp_path)], capture_output=True, text=True, timeout=300
    )


def test_the_sim_benchmark_prints_positive_finite_figures_and_writes_the_full_json(tmp_path):
    out = nico_bench("--quick", "--only", "sim", "--json", tmp_path=tmp_path)
    assert out.returncode == 0, out.stderr
    summary = json_line(out.stdout)
    assert summary["failed"] == {} and summary["benchmarks"] == ["sim"]
    figures = ("sim_lock_step_ticks_per_s", "sim_real_time_factor", "calibration_trial_s")
    for key in figures:
        assert isinstance(summary[key], int | float) and math.isfinite(summary[key]) and summary[key] > 0, key
    full = json.loads(Path(summary["results"]).read_text())
    assert full["benchmarks"]["sim"]["physics_steps_per_s"] > 0
    assert full["summary"]["sim_real_time_factor"] == summary["sim_real_time_factor"]


def test_an_unknown_benchmark_is_refused_naming_the_ones_there_are(tmp_path):
    out = nico_bench("--only", "nope", tmp_path=tmp_path)
    assert out.returncode != 0
    assert "nope" in out.stderr and "rbfn" in out.stderr


def test_without_scikit_learn_the_gp_baseline_is_skipped_with_a_note(monkeypatch):
    assert "--no-gp" in bench_suite._rbfn_arguments(quick=True, gp=False)
    assert "--no-gp" not in bench_suite._rbfn_arguments(quick=False, gp=True)
    monkeypatch.setattr(bench_suite.importlib.util, "find_spec", lambda name: None)
    assert bench_suite.notes(["rbfn"]) == [bench_suite.GP_MISSING]
    assert bench_suite.notes(["sim"]) == []


def test_a_figure_that_is_not_positive_and_finite_fails_the_benchmark():
    result = {"lock_step_ticks_per_s": 150.0, "real_time_factor": float("nan"), "calibration_trial_s": 2.0}
    with pytest.raises(bench_suite.BenchmarkError, match="sim_real_time_factor"):
        bench_suite.headline("sim", result)


def quick_run(name: str, tmp_path) -> tuple[dict, dict]:
    """`nico bench --quick --only name`: its headline figures and its full JSON, after it succeeded."""
    out = nico_bench("--quick", "--only", name, "--json", tmp_path=tmp_path)
    assert out.returncode == 0, out.stderr
    summary = json_line(out.stdout)
    assert summary["failed"] == {}
    return summary, json.loads(Path(summary["results"]).read_text())["benchmarks"][name]


def test_the_ols_benchmark_runs_the_installed_cpp_binary_and_reports_the_entry_cost_spread(tmp_path):
    summary, full = quick_run("ols", tmp_path)
    assert set(full["ns_per_element_step"]) == {"400", "800", "1600"}
    costs = full["ns_per_element_step"].values()
    assert summary["ols_element_step_max_over_min"] == pytest.approx(max(costs) / min(costs), rel=0.02)


#: What bench_attention splits an episode's time into.
PARTS = ("foveal_render", "head_pose_estimate", "peripheral_locate", "physics", "other")


def test_the_attention_benchmark_says_what_an_episode_spends_its_time_on(tmp_path):
    summary, full = quick_run("attention", tmp_path)
    for mode in ("whole_scene", "caregiver_view"):
        for kind in ("learning", "evaluation"):
            share = full["modes"][mode][kind]["share"]
            assert set(share) == set(PARTS) and sum(share.values()) == pytest.approx(1, abs=0.01)
    # the caregiver's view leaves the estimator's frames as they were: the same estimates
    errors = full["head_pose_error_deg"]
    assert errors["caregiver_view"] == pytest.approx(errors["whole_scene"], abs=0.02)
    assert summary["attention_foveal_render_speedup"] == full["foveal_render_speedup"]
