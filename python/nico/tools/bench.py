"""The benchmarks of bench/ behind one entry point. Each runs in its own process (so one's threads, renderer
or BLAS settings cannot slow another) and prints its table and one JSON object as its last line; this module
keeps that JSON whole and picks the headline figures, each beside a ratio against a baseline of the same run
where the benchmark has one. `ols` is the C++ bench_ols_columns, installed beside `nico`; `develop` times
`nico develop --quick` in a temporary folder.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import json
import math
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from nico.core.paths import bench_dir

GP_MISSING = "scikit-learn is not installed: the GP baseline of rbfn is skipped (pip install scikit-learn)"


class BenchmarkError(RuntimeError):
    pass


@dataclasses.dataclass(frozen=True)
class Benchmark:
    arguments: Callable[[bool], list[str]]  #: the command's arguments, given quick
    headline: Callable[[dict], dict]  #: the headline figures from the benchmark's JSON
    script: str | None = None  #: bench/<script>; None: `arguments` is the whole command


def _rbfn_arguments(quick: bool, gp: bool | None = None) -> list[str]:
    gp = importlib.util.find_spec("sklearn") is not None if gp is None else gp
    return (["--repeats", "3"] if quick else []) + ([] if gp else ["--no-gp"])


def _rbfn_headline(r: dict) -> dict:
    fit = r["fit_ols"]["150"]
    acc = r["heldout_accuracy"]
    out = {
        "rbfn_fit_ms": fit["cpp_ms"],
        "rbfn_fit_speedup_vs_numpy": fit["speedup_vs_incremental"],
        "rbfn_fit_speedup_vs_numpy_refit": fit["speedup_vs_straightforward"],
        "rbfn_predict_jacobian_us": r["predict_jacobian_us_per_point"]["python_call_per_point"],
        "rbfn_knee_fit_ms": acc["rbfn_ols_knee"]["fit_ms"],
        "rbfn_heldout_rmse_mm": acc["rbfn_ols_knee"]["heldout_rmse_mm"],
    }
    gp = acc.get("gaussian_process")
    if gp:
        out["rbfn_knee_fit_speedup_vs_gp"] = round(1e3 * gp["fit_s"] / acc["rbfn_ols_knee"]["fit_ms"], 1)
        out["rbfn_heldout_rmse_ratio_vs_gp"] = round(
            acc["rbfn_ols_knee"]["heldout_rmse_mm"] / gp["heldout_rmse_mm"], 2
        )
        # every centre, spread and ridge chosen by cross-validation on the training set: what closes the gap
        out["rbfn_cv_heldout_rmse_ratio_vs_gp"] = acc["ratio_to_gp"]["rbfn_ols_all_centres_cv"]
    return out


def _reach_headline(r: dict) -> dict:
    keys = ("tick_compute_p50_ms", "tick_compute_p99_ms", "loop_jitter_p99_ms")
    out = {k: r[k] for k in keys} | {f"itga_{k}": r[f"itga_{k}"] for k in keys}
    out["tick_compute_p99_fraction_of_budget"] = round(r["tick_compute_p99_ms"] / (1e3 / r["rate_hz"]), 4)
    return out


def _vision_headline(r: dict) -> dict:
    out = {}
    for size in ("320x240", "640x480"):
        width, base = size.split("x")[0], r["baseline"][size]
        out[f"vision_stereo_{width}_ms"] = r["pair_ms"][size]["both_balls"]["median"]
        out[f"vision_stereo_{width}_speedup_vs_opencv"] = base["pipeline_speedup_vs_opencv_pipeline"]
        out[f"vision_undistort_{width}_speedup_vs_opencv"] = base["undistort_speedup"]
    return out


def _render_headline(r: dict) -> dict:
    frame = r["frame_ms"]["320x240"]
    return {
        "render_320_ms": frame["distorted"]["median"],
        "render_320_stereo_pair_ms": r["stereo_pair_ms"]["320x240"]["distorted"]["median"],
        "render_320_distortion_cost_ratio": round(frame["distorted"]["median"] / frame["ideal"]["median"], 2),
    }


def _sim_headline(r: dict) -> dict:
    return {
        "sim_lock_step_ticks_per_s": r["lock_step_ticks_per_s"],
        "sim_real_time_factor": r["real_time_factor"],
        "calibration_trial_s": r["calibration_trial_s"],
    }


def _attention_headline(r: dict) -> dict:
    view = r["modes"]["caregiver_view"]["learning"]["share"]
    return {
        "attention_learning_episode_s": r["learning_episode_s"],
        "attention_evaluation_episode_s": r["evaluation_episode_s"],
        "attention_learning_speedup_vs_whole_scene": r["learning_speedup_vs_whole_scene"],
        "attention_foveal_render_speedup": r["foveal_render_speedup"],
        "attention_learning_render_share": round(view["foveal_render"] + view["peripheral_locate"], 3),
    }


def _ols_command(quick: bool) -> list[str]:
    """The C++ OLS column benchmark, installed beside `nico`, one thread."""
    binary = Path(sys.executable).parent / "bench_ols_columns"
    return [str(binary), "--threads", "1", "--repeats", "1" if quick else "5"]


def _ols_headline(r: dict) -> dict:
    # the cost per candidate entry and step, largest N against smallest: flat while no cache level is outgrown
    return {
        "ols_fit_ms_n400": r["fit_ms"]["400"],
        "ols_ns_per_element_step_n1600": r["ns_per_element_step"]["1600"],
        "ols_element_step_max_over_min": r["element_step_max_over_min"],
        "ols_cpu_element_step_max_over_min": r["cpu_element_step_max_over_min"],
    }


def _develop_command(quick: bool) -> list[str]:
    """`nico develop --quick` whatever `quick` (it is the figure); {tmp}: `run_one`'s temporary folder."""
    return [str(Path(sys.executable).parent / "nico"), "develop", "--quick", "--json", "--out", "{tmp}/run"]


def _develop_headline(r: dict) -> dict:
    return {"develop_quick_wall_s": round(r["measured_wall_s"], 2)}


def _transport_headline(r: dict) -> dict:
    return {
        "transport_lockstep_over_direct": r["lockstep_over_direct"],
        "transport_messages": r["messages_total"],
    }


BENCHMARKS: dict[str, Benchmark] = {
    "rbfn": Benchmark(_rbfn_arguments, _rbfn_headline, "bench_rbfn.py"),
    "reach": Benchmark(lambda q: ["--duration", "4" if q else "20"], _reach_headline, "bench_reach.py"),
    "vision": Benchmark(
        lambda q: ["--repeats", "60", "--blocks", "3", "--points", "500", "--images", "5"] if q else [],
        _vision_headline,
        "bench_vision.py",
    ),
    "render": Benchmark(lambda q: ["--frames", "8" if q else "40"], _render_headline, "bench_render.py"),
    "sim": Benchmark(
        lambda q: ["--seconds", "1", "--trials", "1"] if q else [], _sim_headline, "bench_sim.py"
    ),
    "attention": Benchmark(
        lambda q: ["--learning", "2", "--tests", "2", "--babbling", "150"] if q else [],
        _attention_headline,
        "bench_attention.py",
    ),
    "ols": Benchmark(_ols_command, _ols_headline),
    "develop": Benchmark(_develop_command, _develop_headline),
    "transport": Benchmark(
        lambda q: ["--repeats", "1", "--stages", "calibrate,cameras,babble"] if q else [],
        _transport_headline,
        "bench_transport.py",
    ),
}


def notes(names: list[str]) -> list[str]:
    return [GP_MISSING] if "rbfn" in names and importlib.util.find_spec("sklearn") is None else []


def run_one(name: str, quick: bool) -> dict:
    """One benchmark in a subprocess: its JSON (last line of stdout) plus its measured wall time."""
    bench = BENCHMARKS[name]
    with tempfile.TemporaryDirectory() as tmp:
        if bench.script is None:
            command = [a.replace("{tmp}", tmp) for a in bench.arguments(quick)]
        else:
            command = [sys.executable, str(bench_dir() / bench.script), *bench.arguments(quick)]
        start = time.perf_counter()
        out = subprocess.run(command, capture_output=True, text=True, cwd=tmp)
        wall = time.perf_counter() - start
    lines = out.stdout.strip().splitlines()
    if out.returncode != 0 or not lines:
        tail = "\n".join((out.stderr or out.stdout).strip().splitlines()[-5:])
        raise BenchmarkError(f"{name} exited with {out.returncode}: {tail}")
    try:
        result = json.loads(lines[-1])
    except json.JSONDecodeError as error:
        raise BenchmarkError(f"{name} did not end with a JSON line: {lines[-1][:200]}") from error
    return result | {"measured_wall_s": wall, "command": command}


def headline(name: str, result: dict) -> dict:
    """The benchmark's headline figures; every one must be a positive finite number."""
    figures = BENCHMARKS[name].headline(result)
    for key, value in figures.items():
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise BenchmarkError(f"{name}: {key} = {value!r} is not a positive finite number")
    return figures


def run(
    names: list[str], quick: bool, progress: Callable[[str, int], None] | None = None
) -> tuple[dict, dict]:
    """Runs the named benchmarks; returns (summary: headline figures, notes and failures; full results)."""
    summary: dict = {"quick": quick, "benchmarks": names, "notes": notes(names), "failed": {}, "wall_s": {}}
    full: dict = {}
    for i, name in enumerate(names):
        if progress:
            progress(name, i)
        try:
            full[name] = run_one(name, quick)
            summary["wall_s"][name] = round(full[name]["measured_wall_s"], 1)
            summary |= headline(name, full[name])
        except BenchmarkError as error:
            summary["failed"][name] = str(error)
    return summary, full
