"""§5.1.1: how many babbling samples a forward model needs with the two wrist joints frozen (the 4-DOF arm)
against the six-joint arm's 400. Each training set is babbling-like (postures whose ball both cameras see,
perceived at 320x240 with the analytic stereo error), the margin is the knee's (the robot's own choice,
``itga_protocols.train_forward_model``) and the error is held-out RMSE against the true positions. The
4-DOF arm's curve is interpolated (log-log) where it reaches the 6-DOF arm's error at 400 samples."""

from __future__ import annotations

import dataclasses
import functools
from pathlib import Path

import numpy as np

from nico.body.kinematics import ARM_JOINTS, ArmKinematics
from nico.core import vision
from nico.experiments import sweeps
from nico.experiments.figures import budget_ticks, pyplot, save_figure
from nico.experiments.thesis_numbers import thesis
from nico.skills.reaching import itga_protocols as reaching

SIX = int(thesis("sec5_1_neck.samples_all_six_joints_approx"))
JOINTS = {4: ARM_JOINTS[:4], 6: ARM_JOINTS}  #: the wrists frozen at the babbling posture, or babbled


@dataclasses.dataclass(frozen=True)
class WristsConfig:
    sizes_4dof: tuple[int, ...] = (40, 60, 80, 100, 120, 160, 200, 300, 400)
    sets: int = 10  #: random training sets per point
    width: int = 320  #: babbling resolution (§4.3)
    spread: float = float(thesis("sec4_3_physical.spread"))
    test_points: int = 1000
    seed: int = 0


@functools.lru_cache(maxsize=2)
def _arm(dof: int) -> ArmKinematics:
    return ArmKinematics(joints=JOINTS[dof])


def _postures(config: WristsConfig, dof: int, count: int, key) -> tuple[np.ndarray, np.ndarray]:
    return sweeps.seen_postures(
        count, (config.width,), np.random.default_rng([config.seed, dof, *key]), _arm(dof)
    )


def task(config: WristsConfig, dof: int, size: int, index: int) -> dict:
    """One training set of ``size`` samples of the ``dof``-joint arm: its knee margin, hidden units and
    held-out RMSE [mm]."""
    theta, truth = _postures(config, dof, size, (2, size, index))
    x = vision.perception_errors(vision.peripheral_rig_from_model(config.width), truth)["perceived_mm"]
    model = reaching.train_forward_model(theta, x, config.spread)
    test_theta, test_truth = _postures(config, dof, config.test_points, (1,))
    return {
        "dof": dof,
        "size": size,
        "set": index,
        "rmse_mm": float(model.net.rmse(test_theta, test_truth)),
        "margin_mm": model.margin_mm,
        "hidden_units": int(model.net.num_centers),
    }


def sweep(config: WristsConfig, executor, on_done=None) -> dict:
    """Every set of both arms; the mean curves and the 4-DOF sample count matching the 6-DOF error at 400."""
    calls = [(task, (config, 4, n, k)) for n in config.sizes_4dof for k in range(config.sets)]
    calls += [(task, (config, 6, SIX, k)) for k in range(config.sets)]
    results = sweeps.run_tasks(executor, calls, on_done)
    curve = [
        float(np.mean([r["rmse_mm"] for r in results if r["dof"] == 4 and r["size"] == n]))
        for n in config.sizes_4dof
    ]
    six = float(np.mean([r["rmse_mm"] for r in results if r["dof"] == 6]))
    matched = matching_size(np.asarray(config.sizes_4dof, float), np.asarray(curve), six)
    return {
        "config": dataclasses.asdict(config),
        "tasks": results,
        "rmse_4dof_mm": curve,
        "rmse_6dof_at_400_mm": six,
        "samples_4dof_matching_6dof_at_400": matched,
        "sample_ratio": SIX / matched if matched else None,
    }


def matching_size(sizes: np.ndarray, rmse: np.ndarray, level: float) -> float | None:
    """The sample count at which the falling RMSE curve first reaches ``level``, interpolated between the
    sizes tried on log-log axes; None when it never does (or already does at the smallest size)."""
    below = np.flatnonzero(rmse <= level)
    if below.size == 0 or below[0] == 0:
        return None
    i = below[0]
    a, b = np.log(sizes[i - 1 : i + 1]), np.log(rmse[i - 1 : i + 1])
    return float(np.exp(a[0] + (np.log(level) - b[0]) * (a[1] - a[0]) / (b[1] - b[0])))


def figure(result: dict, path: Path) -> Path:
    """Held-out RMSE against training-set size with the wrists frozen, and the six-joint arm's at 400."""
    plt = pyplot()
    sizes = result["config"]["sizes_4dof"]
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    ax.plot(sizes, result["rmse_4dof_mm"], "o-", label="wrists frozen (4 DOFs)")
    six = result["rmse_6dof_at_400_mm"]
    ax.plot([SIX], [six], "ks", label=f"6 DOFs at {SIX}: {six:.2f} mm")
    ax.axhline(six, color="k", ls=":", lw=1)
    matched = result["samples_4dof_matching_6dof_at_400"]
    if matched:
        ax.axvline(matched, color="C3", ls="--", lw=1, label=f"4 DOFs match it at {matched:.0f}")
    ax.axvline(
        thesis("sec5_1_neck.samples_wrists_frozen_approx"), color="0.6", lw=1, label="thesis: about 120"
    )
    budget_ticks(ax, sizes)
    ax.set_yscale("log")
    ax.set(
        xlabel="training samples",
        ylabel="held-out RMSE [mm]",
        title="Samples needed with the wrists frozen (§5.1.1)",
    )
    ax.legend(fontsize=8)
    return save_figure(fig, path)
