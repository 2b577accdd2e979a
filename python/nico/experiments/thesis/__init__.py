"""`nico experiment`: every thesis figure and table experiment the project has, with REPRODUCTION.md.

Each experiment module has ``run(ctx) -> Outcome``: its metrics, the notes of its rows and its figures, all
written under ``ctx.out/<name>/``; the rows that put ours beside the thesis's number (``comparisons.toml``,
the numbers from ``thesis_numbers.json``, a copy of the reference's) are evaluated on those metrics.
Experiments with several independent runs send them through ``ctx.executor`` (a process pool or a Dask
cluster, ``nico.experiments.sweeps.make_executor``); an optional ``prefetch(ctx)`` submits long inputs
(babbling) before any experiment starts, so they overlap with the others.
"""

from __future__ import annotations

import time

from nico.experiments import comparisons
from nico.experiments.context import Context, Outcome  # noqa: F401  (the experiments import them from here)
from nico.experiments.run_folder import RunFolder
from nico.experiments.thesis_numbers import thesis  # noqa: F401  (the experiments import it from here)


def _registry() -> dict:
    from nico.experiments.peers import experiment as peers
    from nico.experiments.thesis import (
        attend,
        attention,
        cameras,
        encoders,
        itga_resolution,
        moved_head,
        neck,
        perception,
        rbfn,
        reaching,
    )

    return {
        "encoders": encoders,
        "cameras": cameras,
        "perception": perception,
        "rbfn": rbfn,
        "itga_resolution": itga_resolution,
        "reaching": reaching,
        "neck": neck,
        "moved_head": moved_head,
        "attention": attention,
        "attend": attend,
        "peers": peers,
    }


#: The experiments in run order, each with the thesis figures and tables it regenerates.
EXPERIMENTS = {
    "encoders": "§3.1.3 encoder calibration against the limiters",
    "cameras": "§4.2.1 camera calibration (K1, K2) from rendered chessboards",
    "perception": "§4.2.1 stereo perception error by resolution (the noise of Figs. 4.4–4.10)",
    "rbfn": "Figs. 4.3–4.7 RBFN spread, margin, hidden-layer size, knee, random centres; §5.1.1 wrists",
    "itga_resolution": "Figs. 4.8–4.10 ITGA variants at 320x240 and 80x60 (simulated stereo error)",
    "reaching": "§4.3, §5.1 (Fig. 5.4), §5.2 (Fig. 5.9) on rendered babbling: reaching, neck, pointing",
    "neck": "§5.1 Figs. 5.3, 5.5, 5.6: eye and hand ranges, the neck's range and the step size bend the path",
    "moved_head": "§5.1, Eq. 5.4 on the robot: reaching after the head turned, with and without the gyro",
    "attention": "§6.3.2, Figs. 6.7 and 6.9: joint attention with five simulated caregivers, the fast path",
    "attend": "§6.3 on the simulated robot, Figs. 6.6–6.9, Table 6.1: the three protocols, every frame seen",
    "peers": "beyond the thesis: other forward models, goal babbling, joint-attention learners (Table 6.1)",
}


def run_experiments(names: list[str], ctx: Context) -> dict[str, dict]:
    """Runs the named experiments in order; returns per name its title, wall time, metrics, rows and
    figures (paths relative to ctx.out). Each experiment's metrics.json is written as it ends."""
    modules = _registry()
    for name in names:
        prefetch = getattr(modules[name], "prefetch", None)
        if prefetch:
            prefetch(ctx)
    results = {}
    for name in names:
        ctx.status(f"{name}: {EXPERIMENTS[name]}")
        start = time.perf_counter()
        try:
            outcome = modules[name].run(ctx)
            rows = comparisons.rows(name, outcome.metrics, outcome.notes)
        except Exception as error:  # noqa: BLE001  (one broken experiment must not lose the others' results)
            failed = f"{type(error).__name__}: {error}".splitlines()[0]
            results[name] = {
                "title": EXPERIMENTS[name],
                "wall_s": time.perf_counter() - start,
                "error": failed,
            }
            results[name] |= {"metrics": {}, "rows": [], "figures": []}
            continue
        wall = time.perf_counter() - start
        rows = [comparisons.as_dict(r) for r in rows]
        # the metrics file stands alone: the thesis's numbers beside ours, and the run's settings
        settings = {"experiment": name, "quick": ctx.quick, "seed": ctx.seed}
        record = {**outcome.metrics, "wall_s": wall, "thesis_comparison": rows, "run": settings}
        RunFolder(ctx.folder(name)).write_metrics(record)
        results[name] = {
            "title": EXPERIMENTS[name],
            "wall_s": wall,
            "metrics": outcome.metrics,
            "rows": rows,
            "figures": [str(p.relative_to(ctx.out)) for p in outcome.figures],
        }
    return results
