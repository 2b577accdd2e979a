"""§4.2.1: the stereo perception error by camera resolution at babbling-like arm postures — analytic (the
ball's true centre projected through the lens, quantised to the pixel grid, undistorted and triangulated:
the thesis's simulation) and from rendered images, the ball located there by the thesis's colour-blob
centroid and, beyond the thesis, by its fitted outline, both on the same frames."""

from __future__ import annotations

import numpy as np

from nico.core import vision
from nico.experiments import rendered_perception
from nico.experiments.figures import pyplot, save_figure
from nico.experiments.sweeps import seen_postures
from nico.experiments.thesis import Context, Outcome

WIDTHS = (80, 160, 320, 640)


def run(ctx: Context) -> Outcome:
    points, rendered = (500, 30) if ctx.quick else (5000, 200)
    ctx.status(f"perception: {points} arm postures seen at every resolution, {rendered} of them rendered")
    theta, truth = seen_postures(points, WIDTHS, np.random.default_rng([ctx.seed, 3]))
    per_width = {}
    for w in WIDTHS:
        error = vision.perception_errors(vision.peripheral_rig_from_model(w), truth)["error_mm"]
        per_width[_name(w)] = _summary(error)
    images = rendered_perception.ball_errors(
        theta[:rendered], truth[:rendered], WIDTHS, progress=ctx.progress
    )
    per_method = {m: {} for m in vision.BALL_METHODS}
    for w, by_method in images.items():
        both = np.logical_and.reduce([np.isfinite(e) for e in by_method.values()])
        for m, error in by_method.items():
            per_method[m][_name(w)] = {**_summary(error[both]), "seen": int(both.sum())}
    figure = _figure(per_width, per_method, ctx.folder("perception") / "perception_error.png")
    notes = {
        f"perception.{name}": f"p95 {v['p95_mm']:.2f}, max {v['max_mm']:.2f} mm over {points} postures"
        for name, v in per_width.items()
    }
    for m, words in (("centroid", "the colour blob's centroid, as the thesis"), ("outline", _OUTLINE)):
        for name, v in per_method[m].items():
            notes[f"perception.{m}_{name}"] = (
                f"{words}; median {v['median_mm']:.2f}, p95 {v['p95_mm']:.2f}, max {v['max_mm']:.2f} mm over "
                f"the {v['seen']} of {rendered} rendered postures both methods saw (partly hidden balls too)"
            )
    metrics = {"points": points, "resolutions": per_width, "rendered": {"postures": rendered, **per_method}}
    return Outcome(metrics, notes, [figure])


_OUTLINE = "beyond the thesis: the sphere's outline fitted to the blob's edge (a hidden rim does not pull it)"


def _name(width: int) -> str:
    return f"{width}x{vision.height_of(width)}"


def _summary(error: np.ndarray) -> dict:
    return {
        "mean_mm": float(np.mean(error)),
        "median_mm": float(np.median(error)),
        "p95_mm": float(np.percentile(error, 95)),
        "max_mm": float(np.max(error)),
    }


def _figure(per_width: dict, per_method: dict, path):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    names = list(per_width)
    ax.plot(names, [per_width[n]["mean_mm"] for n in names], "o-", label="analytic (true centre), mean")
    ax.plot(names, [per_width[n]["p95_mm"] for n in names], "o:", color="C0", label="analytic, p95")
    for m, color in (("centroid", "C1"), ("outline", "C2")):
        for key, style, what in (("mean_mm", "s-", "mean"), ("p95_mm", "s:", "p95")):
            values = [per_method[m][n][key] for n in names]
            ax.plot(names, values, style, color=color, label=f"rendered, {m}, {what}")
    ax.set(xlabel="resolution", ylabel="stereo perception error [mm]", title="Perception error (§4.2.1)")
    ax.set_yscale("log")
    ax.legend(fontsize=7)
    return save_figure(fig, path)
