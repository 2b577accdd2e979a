"""Figs. 4.3–4.7: the RBFN's spread, margin and training-set size on babbling-like data
(``nico.experiments.sweeps. rbfn_sweep``): held-out RMSE against spread (true positions) and against margin
(positions perceived at 160x120 and 320x240), hidden-layer size against margin with the knee heuristic, and
random centres; the stereo error's RMS at each resolution (which the optimal margins follow) and §5.1.1's
sample count with the wrists frozen (``nico.experiments.wrists_frozen``)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from nico.core import vision
from nico.experiments import margin_noise, sweeps, wrists_frozen
from nico.experiments.figures import pyplot, save_figure
from nico.experiments.thesis import Context, Outcome, thesis

QUICK = sweeps.RbfnSweepConfig(
    sizes=(100, 400),
    sets=3,
    spreads=(70.0, 130.0, 200.0),
    margins_mm=tuple(np.arange(1.0, 9.0)),
    test_points=300,
)


def run(ctx: Context) -> Outcome:
    config = QUICK if ctx.quick else sweeps.RbfnSweepConfig()
    config = dataclasses.replace(config, seed=ctx.seed)
    ctx.status(f"rbfn: {len(config.sizes)} set sizes x {config.sets} sets x {len(config.widths)} resolutions")
    result = sweeps.rbfn_sweep(config, ctx.executor, ctx.progress)
    folder = ctx.folder("rbfn")
    sweeps.write_result(result, folder / "rbfn_sweep.json")
    s = result["summary"]
    figures = [
        _spread_figure(config, s, folder / "fig4_3_rmse_vs_spread.png"),
        _margin_figure(
            config, s, "rmse_mm", "held-out RMSE [mm]", "Fig. 4.4", folder / "fig4_4_rmse_vs_margin.png"
        ),
        _margin_figure(
            config, s, "hidden_units", "hidden units", "Fig. 4.5", folder / "fig4_5_hidden_vs_margin.png"
        ),
        _random_figure(config, s, folder / "fig4_7_random_centres.png"),
    ]
    knee = s["margin"]["160"]["400"]  # the knee the comparisons' rbfn.knee row reads
    s["stereo_rms_mm"] = rms = stereo_rms(config)
    gap = rms["160"] - rms["320"]
    s["stereo_rms_160_minus_320_mm"] = gap
    noise_config = margin_noise.MarginNoiseConfig(sets=3 if ctx.quick else 20, seed=ctx.seed)
    ctx.status(f"rbfn: the optimal margin against the stereo error, {noise_config.sets} sets per error")
    noise = margin_noise.sweep(noise_config, ctx.executor, ctx.progress)
    s["margin_vs_stereo_error"] = noise
    figures.append(margin_noise.figure(noise, folder / "fig4_4_margin_vs_stereo_error.png"))
    slope = noise["optimal_margin_per_rms_mm"]
    wrists_config = wrists_frozen.WristsConfig(sets=3 if ctx.quick else 40, seed=ctx.seed)
    ctx.status(f"rbfn: wrists frozen, {len(wrists_config.sizes_4dof)} set sizes x {wrists_config.sets} sets")
    wrists = wrists_frozen.sweep(wrists_config, ctx.executor, ctx.progress)
    sweeps.write_result(wrists, folder / "wrists_frozen.json")
    s["wrists_frozen"] = {k: v for k, v in wrists.items() if k != "tasks"}
    figures.append(wrists_frozen.figure(wrists, folder / "sec5_1_wrists_frozen_samples.png"))
    gap_needed = thesis("fig4_4_rmse_vs_margin.optimal_margin_160_minus_320_mm_at_least") / slope
    optima = {w: [v["optimal_margin_mm"] for v in s["margin"][w].values()] for w in ("160", "320")}
    sets = f"{config.sets} random sets per point"
    notes = {
        "rbfn.optimal_spread": (
            f"{sets}, trained on true positions to {config.spread_margin_mm:g} mm; per size "
            + ", ".join(f"{n}: {v['optimal_spread']:g}" for n, v in s["spread"].items())
            + "; the grid is coarse and small sets prefer wider Gaussians"
        ),
        "rbfn.optimal_margin_by_resolution": (
            "mean over the set sizes; the optimal margin (a training RMSE) rises with the set size towards "
            f"the training positions' stereo error (3-D RMS {rms['160']:.2f} mm at 160x120, "
            f"{rms['320']:.2f} at 320x240; optima {', '.join(f'{m:g}' for m in optima['160'])} and "
            f"{', '.join(f'{m:g}' for m in optima['320'])} mm "
            f"over the sizes). With the stereo error scaled ({noise_config.size} samples, "
            f"fig4_4_margin_vs_stereo_error.png) the optimum is {slope:.2f} × its RMS, so a gap above "
            f"{thesis('fig4_4_rmse_vs_margin.optimal_margin_160_minus_320_mm_at_least'):g} mm needs the RMS "
            f"at 160x120 to exceed 320x240's by {gap_needed:.2f} mm; our cameras' differ by {gap:.2f}. The "
            "thesis simulated stereo error alone too, so its cameras (baseline, field of view, distance to "
            "the arm) must have erred more at 160x120 than ours"
        ),
        "rbfn.stereo_rms_gap": (
            "the analytic stereo error of the held-out postures, 3-D RMS over "
            f"{config.test_points} postures seen at both resolutions"
        ),
        "rbfn.margin_per_stereo_rms": (
            f"{noise_config.sets} sets of {noise_config.size} samples per error: "
            + ", ".join(
                f"{e['width']} ×{e['factor']:g}: RMS {e['stereo_rms_mm']:.2f} mm, "
                f"optimum {e['optimal_margin_mm']:g}"
                for e in noise["errors"]
            )
        ),
        "rbfn.wrists_frozen_samples": (
            f"{wrists_config.sets} sets per size, perceived at {wrists_config.width}x240, knee margin; the "
            f"six-joint arm's held-out RMSE at 400 is {wrists['rmse_6dof_at_400_mm']:.2f} mm; 400 over "
            f"ours is {_ratio(wrists['sample_ratio'])} (the thesis: triples)"
        ),
        "rbfn.400_over_800": (
            "the model, not the perception, limits 400 samples: trained on the true positions it is still "
            "about twice as far off as with 800 (Fig. 4.3 curves), so more samples keep helping"
        ),
        "rbfn.knee": (
            f"mean of the per-set knees; the optimum is the margin of least mean held-out RMSE; at the knee "
            f"the held-out RMSE is {_rmse_at(config, knee, knee['knee_margin_mm_mean']):.2f} mm against "
            f"{knee['optimal_rmse_mm']:.2f} at the optimum"
        ),
        "rbfn.random_centres": f"same count of centres drawn from the training inputs, {sets}",
    }
    return Outcome({"config": result["config"], **{k: v for k, v in s.items()}}, notes, figures)


def stereo_rms(config: sweeps.RbfnSweepConfig) -> dict[str, float]:
    """The analytic stereo error of postures seen at every width, 3-D RMS [mm] per width."""
    _, truth = sweeps.seen_postures(
        config.test_points, config.widths, np.random.default_rng([config.seed, 3])
    )
    out = {}
    for w in config.widths:
        perceived = vision.perception_errors(vision.peripheral_rig_from_model(w), truth)["perceived_mm"]
        out[str(w)] = float(np.sqrt(np.mean(np.sum((perceived - truth) ** 2, axis=1))))
    return out


def _ratio(value: float | None) -> str:
    return "undefined (the curve never reaches it)" if value is None else f"{value:.2f}"


def _rmse_at(config, curve: dict, margin: float) -> float:
    """The mean held-out RMSE at the tried margin nearest ``margin``."""
    return curve["rmse_mm"][int(np.argmin(np.abs(np.asarray(config.margins_mm) - margin)))]


def _spread_figure(config, s: dict, path: Path) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for n, v in s["spread"].items():
        ax.plot(config.spreads, v["rmse_mm"], "o-", ms=3, label=f"{n} samples")
    ax.set(
        xlabel="spread [deg]", ylabel="held-out RMSE [mm]", title="RMSE vs spread, true positions (Fig. 4.3)"
    )
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    return _save(fig, plt, path)


def _margin_figure(config, s: dict, key: str, label: str, title: str, path: Path) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for k, (w, per_size) in enumerate(s["margin"].items()):
        for n, v in per_size.items():
            ax.plot(config.margins_mm, np.array(v[key], float), ["-", "--"][k % 2], label=f"{w}, {n} samples")
    ax.set(xlabel="margin [mm]", ylabel=label, title=f"{label} vs margin ({title})")
    ax.legend(fontsize=7, ncol=2)
    return _save(fig, plt, path)


def _random_figure(config, s: dict, path: Path) -> Path:
    plt = pyplot()
    w = str(max(config.widths))
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for n, v in s["margin"][w].items():
        hidden = np.array(v["hidden_units"], float)
        line = ax.plot(hidden, v["rmse_mm"], "-", label=f"OLS, {n} samples")[0]
        ax.plot(hidden, v["random_rmse_mm"], "--", color=line.get_color(), label=f"random, {n}")
    ax.set(xlabel="hidden units", ylabel="held-out RMSE [mm]", title=f"OLS vs random centres, {w} (Fig. 4.7)")
    ax.legend(fontsize=7)
    return _save(fig, plt, path)


def _save(fig, plt, path: Path) -> Path:
    return save_figure(fig, path)
