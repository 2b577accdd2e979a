"""Fig. 4.4's margin gap against the stereo error: the optimal margin of training sets whose positions carry
the analytic stereo error of a resolution scaled by a factor (the same error's shape, larger), so the
optimum can be read against the error's RMS beyond the two resolutions the thesis compares."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from nico.core import learning, vision
from nico.experiments import sweeps
from nico.experiments.figures import pyplot, save_figure


@dataclasses.dataclass(frozen=True)
class MarginNoiseConfig:
    #: (width, factor on its stereo error): 320x240 and 160x120 as they are, 160x120's error enlarged
    errors: tuple[tuple[int, float], ...] = ((320, 1.0), (160, 1.0), (160, 1.5), (160, 2.0))
    size: int = 400  #: training samples
    sets: int = 10
    margins_mm: tuple[float, ...] = tuple(np.round(np.arange(0.5, 12.01, 0.5), 2))
    spread: float = sweeps.RbfnSweepConfig.spread
    test_points: int = 1000
    seed: int = 0


def task(config: MarginNoiseConfig, width: int, factor: float, index: int) -> dict:
    """One training set: the held-out RMSE [mm] at every margin and the training positions' error RMS."""
    rng = np.random.default_rng([config.seed, 4, index])
    widths = sweeps.RbfnSweepConfig.widths  # seen at both resolutions, as the Fig. 4.4 sweep's sets are
    theta, truth = sweeps.seen_postures(config.size, widths, rng)
    perceived = vision.perception_errors(vision.peripheral_rig_from_model(width), truth)["perceived_mm"]
    x = truth + factor * (perceived - truth)
    test_rng = np.random.default_rng([config.seed, 5])
    test_theta, test_truth = sweeps.seen_postures(config.test_points, widths, test_rng)
    rmse = [
        learning.Rbfn.fit_ols(theta, x, config.spread, m).rmse(test_theta, test_truth)
        for m in config.margins_mm
    ]
    return {
        "width": width,
        "factor": factor,
        "rmse_mm": rmse,
        "stereo_rms_mm": float(np.sqrt(np.mean(np.sum((x - truth) ** 2, axis=1)))),
    }


def sweep(config: MarginNoiseConfig, executor, on_done=None) -> dict:
    """Per stereo error: its RMS and the margin of least mean held-out RMSE."""
    calls = [(task, (config, w, f, k)) for w, f in config.errors for k in range(config.sets)]
    results = sweeps.run_tasks(executor, calls, on_done)
    rows = []
    for w, f in config.errors:
        mine = [r for r in results if r["width"] == w and r["factor"] == f]
        rmse = np.mean([r["rmse_mm"] for r in mine], axis=0)
        rows.append(
            {
                "width": w,
                "factor": f,
                "stereo_rms_mm": float(np.mean([r["stereo_rms_mm"] for r in mine])),
                "optimal_margin_mm": float(config.margins_mm[int(np.argmin(rmse))]),
                "rmse_mm": rmse.tolist(),
            }
        )
    rms, optimal = (
        np.array([r["stereo_rms_mm"] for r in rows]),
        np.array([r["optimal_margin_mm"] for r in rows]),
    )
    slope = float(np.polyfit(rms, optimal, 1)[0])
    return {"config": dataclasses.asdict(config), "errors": rows, "optimal_margin_per_rms_mm": slope}


def figure(result: dict, path: Path) -> Path:
    """The optimal margin against the training positions' stereo error RMS, with the line fitted to them."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.6))
    rows = result["errors"]
    rms = np.array([r["stereo_rms_mm"] for r in rows])
    for r in rows:
        colour = "C0" if r["width"] == 320 else "C1"
        ax.plot(r["stereo_rms_mm"], r["optimal_margin_mm"], "o", color=colour)
        ax.annotate(
            f"{r['width']}, ×{r['factor']:g}",
            (r["stereo_rms_mm"], r["optimal_margin_mm"]),
            fontsize=8,
            xytext=(4, -10),
            textcoords="offset points",
        )
    slope = result["optimal_margin_per_rms_mm"]
    intercept = np.mean([r["optimal_margin_mm"] for r in rows]) - slope * rms.mean()
    xs = np.array([0.0, rms.max() * 1.1])
    ax.plot(xs, intercept + slope * xs, "k:", lw=1, label=f"fit: {slope:.2f} mm of margin per mm of error")
    n = result["config"]["size"]
    ax.set(
        xlabel="stereo error of the training positions, 3-D RMS [mm]",
        ylabel="optimal margin [mm]",
        title=f"Optimal margin against the stereo error ({n} samples)",
    )
    ax.legend(fontsize=8)
    return save_figure(fig, path)
