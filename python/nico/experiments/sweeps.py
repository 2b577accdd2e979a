"""Sweeps through one ``concurrent.futures.Executor``: a local process pool, or a Dask distributed cluster.

``make_executor`` picks the executor; ``run_tasks`` submits independent tasks and returns their results in
task order, so a sweep's result is the same whichever executor ran it. The two sweeps of the thesis:

- ``rbfn_sweep`` (Figs. 4.3–4.7): spread × margin × training-set size × random training sets, on
  babbling-like data (random arm postures through the exact kinematics, kept when both peripheral cameras
  see the ball, the position perceived analytically at each resolution: the thesis's "stereo perception
  error"); held-out error against the true positions, hidden-layer size, OLS against random centres.
- ``attention_sweep`` (§6.3.2): subjects × seeds × variants of the joint-attention protocols.

Every task is a module-level function of plain arguments, so it pickles to a worker process or a Dask
worker (which needs ``nico`` installed); tasks seed their own generators and never share state.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import functools
import multiprocessing
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import learning, strict_json, vision
from nico.experiments.thesis_numbers import thesis
from nico.skills.attention import protocols as ja
from nico.skills.attention.caregiver import SUBJECTS


class SweepError(RuntimeError):
    """The executor cannot be made: Dask is not installed or its scheduler is unreachable."""


class SerialExecutor(cf.Executor):
    """Runs each task at submission, in this process (``--workers 1``: no process start-up, easy to debug)."""

    def submit(self, fn, /, *args, **kwargs) -> cf.Future:
        future: cf.Future = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as error:  # noqa: BLE001  (delivered through the future, as a pool would)
            future.set_exception(error)
        return future


class DaskExecutor(cf.Executor):
    """A Dask client's executor that also closes the client on shutdown."""

    def __init__(self, client):
        self.client = client
        self._inner = client.get_executor()

    def submit(self, fn, /, *args, **kwargs) -> cf.Future:
        return self._inner.submit(fn, *args, **kwargs)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._inner.shutdown(wait=wait and not cancel_futures)
        self.client.close()


def make_executor(
    workers: int | None = None, dask_scheduler: str | None = None, connect_timeout_s: float = 10.0
) -> cf.Executor:
    """A process pool of ``workers`` (default: one per core; 1: in this process), or, with a scheduler
    address (``tcp://host:8786``), an executor on that Dask cluster. Use it as a context manager."""
    if dask_scheduler is not None:
        try:
            from distributed import Client
        except ImportError:
            raise SweepError(
                "--dask-scheduler needs Dask's distributed package: pip install -e '.[dask]'"
            ) from None
        try:
            client = Client(dask_scheduler, timeout=connect_timeout_s)
        except (OSError, TimeoutError) as error:
            raise SweepError(f"no Dask scheduler reachable at {dask_scheduler}: {error}") from None
        return DaskExecutor(client)
    if workers is not None and workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    if workers == 1:
        return SerialExecutor()
    # spawn: the parent may hold rendering contexts and progress threads that a fork would copy.
    return cf.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))


def run_tasks(
    executor: cf.Executor,
    calls: Sequence[tuple[Callable, tuple]],
    on_done: Callable[[int, int], None] | None = None,
) -> list:
    """``[fn(*args) for fn, args in calls]`` through the executor, all submitted at once; ``on_done(done,
    total)`` as each finishes."""
    futures = [executor.submit(fn, *args) for fn, args in calls]
    for done, _ in enumerate(cf.as_completed(futures), start=1):
        if on_done:
            on_done(done, len(futures))
    return [f.result() for f in futures]


def write_result(result: dict, path: Path) -> Path:
    """A sweep's result (its config, every task's result and the summary) as one JSON file."""
    return strict_json.write(result, path)


# ---- RBFN sweep (Figs. 4.3–4.7) -------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class RbfnSweepConfig:
    sizes: tuple[int, ...] = (100, 200, 400, 800)  #: training-set sizes (the four curves of Figs. 4.3–4.5)
    sets: int = 40  #: random training sets per point (the thesis's 40)
    widths: tuple[int, ...] = (160, 320)  #: camera widths of Figs. 4.4/4.5 (4:3)
    spreads: tuple[float, ...] = (40.0, 70.0, 100.0, 130.0, 160.0, 200.0, 250.0, 300.0)  #: Fig. 4.3
    #: Fig. 4.3 trains on the true positions (no perception noise) down to this training RMSE [mm].
    spread_margin_mm: float = 0.5
    margins_mm: tuple[float, ...] = tuple(np.round(np.arange(0.5, 12.01, 0.5), 2))  #: Figs. 4.4–4.7
    spread: float = float(thesis("sec4_3_physical.spread"))  #: spread of the margin curves
    test_points: int = 1000  #: held-out postures; the error is against their true positions
    seed: int = 0


@functools.lru_cache(maxsize=1)
def _arm() -> ArmKinematics:
    return ArmKinematics()


@functools.lru_cache(maxsize=8)
def _rig(width: int) -> vision.StereoRig:
    return vision.peripheral_rig_from_model(width)


def seen_postures(
    count: int, widths: Sequence[int], rng: np.random.Generator, arm: ArmKinematics | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """``count`` random postures [deg] of ``arm`` (the six-joint arm unless given) whose ball both cameras
    see at every width (quantised), with the true ball positions [mm]: the samples babbling would keep."""
    arm = arm or _arm()
    thetas, points = [], []
    while sum(len(t) for t in thetas) < count:
        theta = arm.random_posture_deg(rng, 4 * count)
        x = np.array([arm(t) for t in theta])
        seen = np.logical_and.reduce([vision.perception_errors(_rig(w), x)["visible"] for w in widths])
        thetas.append(theta[seen])
        points.append(x[seen])
    return np.concatenate(thetas)[:count], np.concatenate(points)[:count]


@functools.lru_cache(maxsize=2)
def _test_set(config: RbfnSweepConfig) -> tuple[np.ndarray, np.ndarray]:
    return seen_postures(config.test_points, config.widths, np.random.default_rng([config.seed, 1]))


def _training_set(config: RbfnSweepConfig, size: int, index: int) -> tuple[np.ndarray, np.ndarray]:
    return seen_postures(size, config.widths, np.random.default_rng([config.seed, 2, size, index]))


def spread_task(config: RbfnSweepConfig, size: int, index: int) -> dict:
    """Fig. 4.3, one training set: held-out RMSE per spread, trained on the true positions."""
    theta, truth = _training_set(config, size, index)
    test_theta, test_truth = _test_set(config)
    rmse = [
        learning.Rbfn.fit_ols(theta, truth, s, config.spread_margin_mm).rmse(test_theta, test_truth)
        for s in config.spreads
    ]
    return {"size": size, "set": index, "heldout_rmse_mm": rmse}


def margin_task(config: RbfnSweepConfig, width: int, size: int, index: int) -> dict:
    """Figs. 4.4–4.7, one training set perceived at ``width``: per margin the OLS hidden-layer size and
    held-out RMSE, and the held-out RMSE of random centres of the same count (Fig. 4.7); the knee margin."""
    theta, truth = _training_set(config, size, index)
    x = vision.perception_errors(_rig(width), truth)["perceived_mm"]
    test_theta, test_truth = _test_set(config)
    margins = np.asarray(config.margins_mm)
    sizes = learning.size_margin_curve(theta, x, config.spread, margins)
    ols, random = [], []
    for margin in margins:
        net = learning.Rbfn.fit_ols(theta, x, config.spread, margin)
        ols.append(net.rmse(test_theta, test_truth))
        # Seeded by the set, so every margin's random network is drawn the same way.
        rand = learning.Rbfn.fit_random_centers(theta, x, config.spread, net.num_centers, seed=index)
        random.append(rand.rmse(test_theta, test_truth))
    return {
        "width": width,
        "size": size,
        "set": index,
        "hidden_units": [int(s) for s in sizes],
        "heldout_rmse_mm": ols,
        "random_rmse_mm": random,
        "knee_margin_mm": float(learning.knee_of_curve(margins, sizes).margin),
    }


def rbfn_sweep(
    config: RbfnSweepConfig, executor: cf.Executor, on_done: Callable[[int, int], None] | None = None
) -> dict:
    """Every spread and margin task; returns {config, spread_tasks, margin_tasks, summary}."""
    spread_calls = [(spread_task, (config, n, k)) for n in config.sizes for k in range(config.sets)]
    margin_calls = [
        (margin_task, (config, w, n, k))
        for w in config.widths
        for n in config.sizes
        for k in range(config.sets)
    ]
    results = run_tasks(executor, spread_calls + margin_calls, on_done)
    spread, margin = results[: len(spread_calls)], results[len(spread_calls) :]
    return {
        "config": dataclasses.asdict(config),
        "spread_tasks": spread,
        "margin_tasks": margin,
        "summary": summarize_rbfn(config, spread, margin),
    }


def summarize_rbfn(config: RbfnSweepConfig, spread: list[dict], margin: list[dict]) -> dict:
    """Curves averaged over the training sets, and the numbers the thesis states about them."""
    margins = np.asarray(config.margins_mm)
    spreads = np.asarray(config.spreads)
    out: dict = {"spread": {}, "margin": {}}
    for n in config.sizes:
        rmse = np.mean([t["heldout_rmse_mm"] for t in spread if t["size"] == n], axis=0)
        out["spread"][str(n)] = {"rmse_mm": rmse.tolist(), "optimal_spread": float(spreads[np.argmin(rmse)])}
    out["optimal_spread_avg"] = float(np.mean([v["optimal_spread"] for v in out["spread"].values()]))
    for w in config.widths:
        per_size = {}
        for n in config.sizes:
            tasks = [t for t in margin if t["width"] == w and t["size"] == n]
            ols = np.mean([t["heldout_rmse_mm"] for t in tasks], axis=0)
            random = np.mean([t["random_rmse_mm"] for t in tasks], axis=0)
            hidden = np.array([t["hidden_units"] for t in tasks], dtype=float)
            reached = hidden >= 0  # -1: a margin the set's training curve never gets below
            counts = reached.sum(axis=0)
            mean_hidden = np.where(reached, hidden, 0.0).sum(axis=0) / np.maximum(counts, 1)
            best = int(np.argmin(ols))
            per_size[str(n)] = {
                "rmse_mm": ols.tolist(),
                "random_rmse_mm": random.tolist(),
                "random_over_ols": (random / ols).tolist(),
                "hidden_units": [float(h) if c else None for h, c in zip(mean_hidden, counts, strict=True)],
                "optimal_margin_mm": float(margins[best]),
                "optimal_rmse_mm": float(ols[best]),
                "knee_margin_mm_mean": float(np.mean([t["knee_margin_mm"] for t in tasks])),
            }
        out["margin"][str(w)] = per_size
    if {160, 320} <= set(config.widths):
        out["optimal_margin_160_minus_320_mm"] = float(
            np.mean(
                [
                    out["margin"]["160"][str(n)]["optimal_margin_mm"]
                    - out["margin"]["320"][str(n)]["optimal_margin_mm"]
                    for n in config.sizes
                ]
            )
        )
    largest = str(max(config.widths))
    at = out["margin"][largest]
    out["random_over_ols_max"] = float(max(max(v["random_over_ols"]) for v in at.values()))
    if {400, 800} <= set(config.sizes):
        out["rmse_400_over_800_at_optimum"] = at["400"]["optimal_rmse_mm"] / at["800"]["optimal_rmse_mm"]
    return out


# ---- joint-attention sweep (§6.3.2) -------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class AttentionSweepConfig:
    seeds: tuple[int, ...] = (0, 1, 2, 3, 4)
    variants: tuple[str, ...] = tuple(ja.LEARNER_VARIANTS)
    subjects: tuple[str, ...] = tuple(SUBJECTS)
    attention: ja.AttentionConfig = dataclasses.field(default_factory=ja.AttentionConfig)


def _variant_config(config: AttentionSweepConfig, variant: str) -> ja.AttentionConfig:
    return dataclasses.replace(config.attention, **ja.LEARNER_VARIANTS[variant])


# The tasks call protocols()'s own subject_rates and mixed_rate (which hold the seeds and the subject
# pairing); tests/python/test_sweeps.py checks that the sweep's rates equal protocols()'s.
def attention_subject_task(config: AttentionSweepConfig, variant: str, seed: int, i: int) -> dict:
    """One subject, one seed: same subject (80 train / 20 test) and across subjects (100 of this one,
    tested on 100 of the next)."""
    names = list(config.subjects)
    same, cross = ja.subject_rates(_variant_config(config, variant), seed, i, names)
    return {
        "variant": variant,
        "seed": seed,
        "subject": names[i],
        "same_subject": same,
        "cross_subject": cross,
    }


def attention_mixed_task(config: AttentionSweepConfig, variant: str, seed: int) -> dict:
    """Mixed: 100 training samples, an equal share from each subject, tested on another mixed 100."""
    rate = ja.mixed_rate(_variant_config(config, variant), seed, list(config.subjects))
    return {"variant": variant, "seed": seed, "mixed": rate}


def attention_delay_task(config: AttentionSweepConfig) -> dict:
    """Fig. 6.7: the social delays measured over every subject's learning episodes."""
    delays = ja.social_delays(config.attention, config.seeds[0])
    return {**delays, "measured": delays["measured"].tolist()}


def attention_sweep(
    config: AttentionSweepConfig, executor: cf.Executor, on_done: Callable[[int, int], None] | None = None
) -> dict:
    """Every (variant, seed, subject) task, the mixed tasks and the delays; metrics as
    ``joint_attention.experiment`` reports them."""
    subject_calls = [
        (attention_subject_task, (config, v, s, i))
        for v in config.variants
        for s in config.seeds
        for i in range(len(config.subjects))
    ]
    mixed_calls = [(attention_mixed_task, (config, v, s)) for v in config.variants for s in config.seeds]
    results = run_tasks(executor, [*subject_calls, *mixed_calls, (attention_delay_task, (config,))], on_done)
    subjects, mixed, delays = results[: len(subject_calls)], results[len(subject_calls) : -1], results[-1]
    variants = {}
    for v in config.variants:
        rates = {
            key: [t[key] for t in subjects if t["variant"] == v] for key in ("same_subject", "cross_subject")
        }
        rates["mixed"] = [t["mixed"] for t in mixed if t["variant"] == v]
        variants[v] = {key: ja.interval(values) for key, values in rates.items()}
    metrics = ja.experiment_metrics(variants, delays, config.attention, len(config.seeds))
    return {
        "config": dataclasses.asdict(config),
        "subject_tasks": subjects,
        "mixed_tasks": mixed,
        "delays": delays,
        "metrics": metrics,
    }
