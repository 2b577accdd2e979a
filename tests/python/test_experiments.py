"""`nico experiment`: the experiments, REPRODUCTION.md beside the thesis's numbers, the CLI."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
from cli_output import json_line
from nico.experiments import reproduction
from nico.experiments import thesis as experiments
from nico.experiments.comparisons import JUDGED, KINDS, TABLE, Row
from nico.experiments.sweeps import SerialExecutor
from nico.experiments.thesis import Context, run_experiments

NICO = str(Path(sys.executable).parent / "nico")


def nico_experiment(*args, timeout=600, cwd=None):
    return subprocess.run(
        [NICO, "experiment", *args], capture_output=True, text=True, timeout=timeout, cwd=cwd
    )


def test_thesis_numbers_are_looked_up_by_their_key():
    assert experiments.thesis("fig6_7_social_delay.mean_s") == 2.08
    assert experiments.thesis("sec6_3_2_recognition.mixed") == 0.85
    with pytest.raises(KeyError):
        experiments.thesis("fig4_10_small_steps.no_such_number")


def test_a_row_deviates_only_from_a_number():
    assert Row("Fig. 6.7", "delay", 2.1, 2.08, "compared", True).deviation == pytest.approx(0.02)
    assert Row("§5.2", "pointing", 0.9, "on the line", "compared", True).deviation is None


def test_one_experiment_from_the_command_line(tmp_path):
    out = nico_experiment("perception", "--quick", "--workers", "1", "--out", str(tmp_path), "--json")
    assert out.returncode == 0, out.stderr
    result = json_line(out.stdout)
    assert list(result["experiments"]) == ["perception"]
    rows = result["experiments"]["perception"]["rows"]
    assert [r["quantity"] for r in rows][0] == "stereo perception error at 80x60, mean [mm]"
    # the error grows as the resolution falls whatever the code does: shown, not counted
    assert (rows[0]["kind"], rows[0]["ok"]) == ("by construction", None)
    metrics = json.loads((tmp_path / "perception" / "metrics.json").read_text())
    assert metrics["resolutions"]["80x60"]["mean_mm"] == rows[0]["ours"]
    assert metrics["thesis_comparison"] == rows  # the thesis's numbers beside ours in the file itself
    assert metrics["run"] == {"experiment": "perception", "quick": True, "seed": 0}
    # from rendered images: the thesis's blob centroid shown, the fitted outline beside it as beyond
    kinds = {r["quantity"].split(":")[0]: r["kind"] for r in rows if r["quantity"].startswith("rendered")}
    assert kinds == {
        "rendered images, blob centroid (the thesis's)": "no claim",
        "rendered images, fitted outline": "beyond",
    }
    rendered = metrics["rendered"]
    assert rendered["centroid"]["640x480"]["seen"] == rendered["outline"]["640x480"]["seen"] > 0
    markdown = Path(result["reproduction"]).read_text()
    assert "stereo perception error at 640x480" in markdown
    assert (tmp_path / "perception" / "perception_error.png").is_file()


def test_without_out_a_run_gets_a_timestamped_folder_and_a_latest_link(tmp_path):
    for _ in range(2):
        out = nico_experiment("perception", "--quick", "--workers", "1", "--json", cwd=tmp_path)
        assert out.returncode == 0, out.stderr
    runs = sorted(p for p in (tmp_path / "results").iterdir() if not p.is_symlink())
    assert len(runs) == 2 and all(p.name.startswith("perception-2") for p in runs)
    latest = tmp_path / "results" / "perception-latest"
    assert latest.is_symlink() and latest.resolve() == runs[-1].resolve()
    assert (latest / "perception" / "metrics.json").is_file()


def test_unknown_experiments_and_unreachable_schedulers_fail_clearly(tmp_path):
    out = nico_experiment("no-such-figure", "--out", str(tmp_path))
    assert out.returncode != 0 and "unknown experiment 'no-such-figure'" in out.stderr
    out = nico_experiment("perception", "--dask-scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path))
    assert out.returncode != 0 and "no Dask scheduler reachable" in out.stderr


def test_a_failed_experiment_is_reported_and_the_others_kept(tmp_path, monkeypatch):
    from nico.experiments.thesis import perception

    def broken(ctx):
        raise RuntimeError("the simulator is on fire\nsecond line")

    monkeypatch.setattr(perception, "run", broken)
    with SerialExecutor() as executor:
        results = run_experiments(["perception", "encoders"], Context(tmp_path, executor, quick=True))
    assert results["perception"]["error"] == "RuntimeError: the simulator is on fire"
    assert results["encoders"]["rows"] and "error" not in results["encoders"]
    summary = {"command": "nico experiment", "date": "today", "wall_s": 1.0, "machine": "m", "executor": "e"}
    summary |= {"mode": "Quick run.", "out": str(tmp_path)}
    paths = reproduction.write(results, summary, tmp_path, tmp_path / "elsewhere" / "REPRODUCTION.md")
    markdown = paths["markdown"].read_text()
    assert "| – | **failed** |" in markdown and "the simulator is on fire" in markdown
    written = json.loads(paths["json"].read_text())
    assert written["summary"]["compared"] == sum(r["ok"] is not None for r in results["encoders"]["rows"])


def test_figure_links_are_relative_to_the_reproduction_file(tmp_path):
    results = {
        "perception": {
            "title": "t",
            "wall_s": 1.0,
            "metrics": {},
            "rows": [],
            "figures": ["perception/a.png"],
        }
    }
    summary = {"command": "c", "date": "d", "wall_s": 1.0, "machine": "m", "executor": "e", "mode": "M"}
    summary["out"] = str(tmp_path / "run")
    paths = reproduction.write(results, summary, tmp_path / "run", tmp_path / "REPRODUCTION.md")
    assert "[a.png](run/perception/a.png)" in paths["markdown"].read_text()


def test_every_experiment_runs_quick(tmp_path):
    """The whole `nico experiment all --quick`: every experiment runs; the table reads what each reports."""
    out = nico_experiment("all", "--quick", "--workers", "2", "--out", str(tmp_path), "--json", timeout=900)
    result = json_line(out.stdout)
    assert out.returncode == 0, out.stderr
    assert sorted(result["experiments"]) == sorted(experiments.EXPERIMENTS)
    markdown = (tmp_path / "REPRODUCTION.md").read_text()
    for name, e in result["experiments"].items():
        assert "error" not in e, e["error"]
        # every row of the table reads metrics the quick run has (a missing one would have failed it)
        required = [row["quantity"] for row in TABLE if row["group"] == name and not row.get("optional")]
        assert set(required) <= {r["quantity"] for r in e["rows"]}, name
        assert f"## `{name}`" in markdown
        for r in e["rows"]:
            assert r["kind"] in KINDS and (r["ok"] is None) == (r["kind"] not in JUDGED), r["quantity"]
        for figure in e["figures"]:
            assert (tmp_path / figure).is_file()
    counted = [r for e in result["experiments"].values() for r in e["rows"] if r["kind"] == "compared"]
    met = sum(r["ok"] for r in counted)
    assert f"**{met} meet, {len(counted) - met} miss** of the thesis's claims" in markdown
    ratios = result["experiments"]["peers"]["metrics"]["ratios"]
    shown = {
        k: "–" if v is None else f"{v:.3g}" for k, v in ratios.items()
    }  # None: a learner never got there
    assert ratios and all(f"| {k} | {v} |" in markdown for k, v in shown.items())
    # reach-summary: the reaching experiment again (on the babbling saved above), its headline as the JSON
    out = nico_experiment("reach-summary", "--quick", "--workers", "1", "--out", str(tmp_path), "--json")
    assert out.returncode == 0, out.stderr
    summary = json_line(out.stdout)
    metrics = result["experiments"]["reaching"]["metrics"]
    assert summary["blind_mean_mm"] == pytest.approx(metrics["blind_mean_error_mm"])
    for key in ("blind_frac_below_5mm", "fJ_step2_mean_mm", "feedback_mean_mm", "neck_blind_mean_mm"):
        assert 0.0 <= summary[key] < 100.0, key
    assert summary["neck_curvature"] > 0.0 and summary["pointing_max_angle_deg"] >= 0.0
    assert summary["samples"] == 150
