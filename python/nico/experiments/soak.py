"""Soak test of the 10 Hz reaching loop: the C++ ReachController on the simulated robot (``RobotReacher``),
lock-step, reaching for random reachable targets one after another for a given simulated time.

Measured: the controller's compute per tick (the stereo vision of that tick plus the ReachController step,
not the simulator's rendering or physics) against the 100 ms budget, the process's resident memory from the
end of the warm-up to the end, and the true final reach error over the run (first tenth against last).
Everything that grows with the run is preallocated, so the bookkeeping itself does not show as a leak.
"""

from __future__ import annotations

import dataclasses
import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import vision
from nico.core.learning import Rbfn
from nico.skills.babbling import BabbleConfig, Babbler, ready_robot
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.robot_reacher import RobotReacher, target_positions

TICK_S = 0.1
#: The fewest ticks one reach takes (the two 15-tick moves and the 5 settling ticks, and one step).
MIN_TICKS_PER_REACH = 36


@dataclasses.dataclass
class SoakConfig:
    sim_hours: float = 1.0
    seed: int = 0
    model: str | None = None  #: a saved Rbfn; None: babble (analytic perception) and train one first
    babble_samples: int = 300
    budget_ms: float = 100.0  #: a tick's compute beyond this is a deadline miss
    warmup_reaches: int = 5  #: reaches before the starting memory is taken (caches, lookup tables, arenas)
    memory_samples: int = 200  #: resident-memory readings over the run (for the slope)

    def validate(self) -> None:
        if not self.sim_hours > 0:
            raise ValueError("sim_hours must be positive")
        if self.babble_samples < 50:
            raise ValueError("babble_samples must be at least 50")


def rss_mb() -> float:
    """Resident set size of this process [MB]."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


class TickClock:
    """Controller compute per tick [ms]: the vision calls since the last controller tick plus the tick."""

    def __init__(self, capacity: int):
        self.compute_ms = np.full(capacity, np.nan)  # written now: untouched zero pages would count as growth
        self.ticks = 0
        self.pending_s = 0.0

    def add_vision(self, seconds: float) -> None:
        self.pending_s += seconds

    def end_tick(self, seconds: float) -> None:
        self.compute_ms[self.ticks] = 1e3 * (self.pending_s + seconds)
        self.ticks += 1
        self.pending_s = 0.0

    def values(self) -> np.ndarray:
        return self.compute_ms[: self.ticks]


class _TimedPipeline:
    def __init__(self, pipeline, clock: TickClock):
        self.pipeline, self.clock = pipeline, clock

    def locate(self, *args):
        start = time.perf_counter()
        out = self.pipeline.locate(*args)
        self.clock.add_vision(time.perf_counter() - start)
        return out


class _Timed:
    """``target`` with each call of its ``method`` timed as one control tick; everything else passed
    through."""

    def __init__(self, target, method: str, clock: TickClock):
        self.target, self.method, self.clock = target, method, clock

    def __getattr__(self, name: str):
        attribute = getattr(self.target, name)
        if name != self.method:
            return attribute

        def timed(*args):
            start = time.perf_counter()
            out = attribute(*args)
            self.clock.end_tick(time.perf_counter() - start)
            return out

        return timed


class TimedReacher(RobotReacher):
    """RobotReacher whose vision and controller calls (on a lock-step robot: the reach node's steps) are
    timed per tick (the reach itself unchanged)."""

    def __init__(self, robot, net: Rbfn, clock: TickClock):
        super().__init__(robot, net)
        self.clock = clock
        self.pipelines = {w: _TimedPipeline(p, clock) for w, p in self.pipelines.items()}
        if self.link is not None:
            self.link = _Timed(self.link, "step", clock)

    def _controller(self):
        controller = super()._controller()
        return controller if self.link is not None else _Timed(controller, "tick", self.clock)


def prepare(config: SoakConfig) -> tuple[TimedReacher, TickClock, dict]:
    """The calibrated robot and its forward model: loaded from config.model or babbled and trained now."""
    robot_config = BabbleConfig(samples=config.babble_samples, perception="analytic", seed=config.seed)
    if config.model:
        net = Rbfn.load(config.model)
        robot = ready_robot(robot_config)
        info = {"model": str(config.model)}
    else:
        babbler = Babbler(robot_config)
        data = babbler.run()
        model = reaching.train_forward_model(data.theta_deg, data.x_mm)
        net, robot = model.net, babbler.robot
        info = {"model": "babbled", "babble_samples": len(data), "margin_mm": model.margin_mm}
    info["hidden_units"] = net.num_centers
    ticks = round(config.sim_hours * 3600 / TICK_S)
    # Controller ticks are at most the simulated ticks, plus the warm-up and one reach overrunning the end.
    clock = TickClock(ticks + 200 * (config.warmup_reaches + 1))
    return TimedReacher(robot, net, clock), clock, info


def run(config: SoakConfig, progress: Callable[[float], None] | None = None) -> dict:
    """Reach for random seen-able targets until config.sim_hours have been simulated after the warm-up;
    progress(simulated seconds so far) after every reach. Returns the metrics and the per-reach arrays."""
    config.validate()
    reacher, clock, info = prepare(config)
    sim = reacher.robot.sim
    arm, rig = ArmKinematics(), vision.peripheral_rig_from_model(320, 240)
    rng = np.random.default_rng(config.seed + 1)

    def next_target() -> np.ndarray:
        _, postures = reaching.visible_targets(arm, rig, 1, rng, border_margin_px=30.0)
        return target_positions(arm, postures)[0]

    for _ in range(config.warmup_reaches):
        reacher.reach(next_target())
    sim_start, ticks_start, wall_start = sim.time, clock.ticks, time.perf_counter()
    duration = config.sim_hours * 3600
    capacity = int(duration / TICK_S / MIN_TICKS_PER_REACH) + 1
    errors, converged = np.full(capacity, np.nan), np.zeros(capacity, bool)
    memory = np.zeros((config.memory_samples + 1, 2))  # (simulated s since start, RSS MB)
    memory[0] = 0.0, rss_mb()
    memory_every = duration / config.memory_samples
    reaches = unseen = samples = 0
    while sim.time - sim_start < duration and reaches < capacity:
        result = reacher.reach(next_target())
        if result["seen"]:
            errors[reaches], converged[reaches] = result["error_mm"], result["state"] == "CONVERGED"
            reaches += 1
        else:
            unseen += 1
        elapsed = sim.time - sim_start
        if samples < config.memory_samples and elapsed >= (samples + 1) * memory_every:
            samples += 1
            memory[samples] = elapsed, rss_mb()
        if progress:
            progress(elapsed)
    wall = time.perf_counter() - wall_start
    memory_end = rss_mb()
    sim_s = sim.time - sim_start
    compute = clock.values()[ticks_start:]
    metrics = {
        **info,
        "sim_hours": sim_s / 3600,
        "wall_s": wall,
        "real_time_factor": sim_s / wall,
        "ticks": int(compute.size),
        "budget_ms": config.budget_ms,
        "deadline_misses": int((compute > config.budget_ms).sum()),
        "tick_compute_p50_ms": float(np.percentile(compute, 50)),
        "tick_compute_p99_ms": float(np.percentile(compute, 99)),
        "tick_compute_max_ms": float(compute.max()),
        "warmup_tick_compute_max_ms": float(clock.values()[:ticks_start].max(initial=0.0)),
        **memory_metrics(memory[: samples + 1], memory_end, sim_s),
        "reaches": reaches,
        "targets_unseen": unseen,
        **error_metrics(errors[:reaches], converged[:reaches]),
    }
    return {"metrics": metrics, "errors_mm": errors[:reaches], "memory": memory[: samples + 1]}


def memory_metrics(memory: np.ndarray, end_mb: float, sim_s: float) -> dict:
    """Growth from the first reading (after warm-up) to the end, and the least-squares slope of the readings
    (less sensitive to one allocation arena being mapped late in a short run)."""
    hours = sim_s / 3600
    growth = end_mb - memory[0, 1]
    slope = np.polyfit(memory[:, 0] / 3600, memory[:, 1], 1)[0] if len(memory) > 2 else growth / hours
    return {
        "rss_start_mb": float(memory[0, 1]),
        "rss_end_mb": float(end_mb),
        "memory_growth_mb": float(growth),
        "memory_growth_mb_per_sim_hour": float(growth / hours),
        "memory_slope_mb_per_sim_hour": float(slope),
    }


def error_metrics(errors: np.ndarray, converged: np.ndarray) -> dict:
    """Final reach errors [mm] and their drift: the last tenth of the reaches' mean minus the first's."""
    if errors.size == 0:
        return {"error_median_mm": float("nan"), "error_drift_mm": float("nan")}
    tenth = max(1, errors.size // 10)
    first, last = errors[:tenth].mean(), errors[-tenth:].mean()
    return {
        "error_median_mm": float(np.median(errors)),
        "error_mean_mm": float(errors.mean()),
        "error_max_mm": float(errors.max()),
        "fraction_below_5mm": float((errors < 5.0).mean()),
        "converged_fraction": float(converged.mean()),
        "error_first_tenth_mm": float(first),
        "error_last_tenth_mm": float(last),
        "error_drift_mm": float(last - first),
    }


def write(result: dict, folder: Path) -> Path:
    """The per-reach errors and memory readings (series.npz) in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "series.npz"
    np.savez(path, errors_mm=result["errors_mm"], memory_sim_s_rss_mb=result["memory"])
    return path
