"""§4.3 on the simulated robot itself, on many targets: the motor-driven, rendered reach of ``RobotReacher``
(the C++ ReachController lock-step with the motors and cameras), the targets split over the executor's
workers, each on its own calibrated robot with the same forward model."""

from __future__ import annotations

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import vision
from nico.core.learning import Rbfn
from nico.core.robot_description import NICO, RobotDescription
from nico.experiments.sweeps import run_tasks
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, target_positions


def targets(count: int, seed: int, robot: RobotDescription = NICO) -> np.ndarray:
    """World positions [m] of ``count`` targets ``robot`` can reach whose centres lie 30 px inside both
    320×240 images (so the ball is seen whole)."""
    arm = ArmKinematics(robot=robot)
    rig = vision.peripheral_rig_from_model(320, robot=robot)
    _, postures = reaching.visible_targets(
        arm, rig, count, np.random.default_rng(seed), border_margin_px=30.0
    )
    return target_positions(arm, postures)


def reaches(reacher: RobotReacher, world_targets: np.ndarray, progress=lambda k: None) -> list[dict]:
    out = []
    for k, target in enumerate(world_targets, start=1):
        out.append(reacher.reach(target))
        progress(k)
    return out


def reach_task(
    model_path: str, world_targets: np.ndarray, seed: int, camera_yaml: str | None, ball_method: str
) -> list[dict]:
    """One worker's share: a robot powered on with ``seed`` and calibrated, reaching each target, the balls
    located by ``ball_method``."""
    robot = ready_robot(BabbleConfig(seed=seed, camera_yaml=camera_yaml))
    config = RobotReachConfig(camera_yaml=camera_yaml, ball_method=ball_method)
    reacher = RobotReacher(robot, Rbfn.load(model_path), config)
    return reaches(reacher, world_targets)


def summary(results: list[dict], sim_s: float | None = None) -> dict:
    """The reaches' numbers: targets seen, final true errors [mm], ticks."""
    seen = [r for r in results if r["seen"]]
    errors = np.array([r["error_mm"] for r in seen])
    out = {
        "targets": len(results),
        "seen": len(seen),
        "mean_mm": float(errors.mean()) if len(seen) else float("nan"),
        "median_mm": float(np.median(errors)) if len(seen) else float("nan"),
        "p95_mm": float(np.percentile(errors, 95)) if len(seen) else float("nan"),
        "max_mm": float(errors.max()) if len(seen) else float("nan"),
        "mean_ticks": float(np.mean([r["ticks"] for r in seen])) if seen else 0.0,
        "mean_feedback_ticks": float(np.mean([r["feedback_ticks"] for r in seen])) if seen else 0.0,
        "errors_mm": errors.tolist(),
    }
    return out if sim_s is None else out | {"sim_s": sim_s}


def run(
    model_path: str,
    count: int,
    seed: int,
    executor,
    workers: int = 2,
    camera_yaml: str | None = None,
    ball_methods: tuple[str, ...] = ("centroid",),
) -> dict[str, dict]:
    """``count`` targets (``targets``) in ``workers`` shares through ``executor``, once per ball method (the
    same targets and robots); per method, ``summary`` of them all."""
    shares = np.array_split(targets(count, seed), workers)
    calls = [
        (reach_task, (model_path, share, seed + k, camera_yaml, method))
        for method in ball_methods
        for k, share in enumerate(shares)
    ]
    done = run_tasks(executor, calls)
    return {
        method: summary([r for share in done[i * workers : (i + 1) * workers] for r in share])
        for i, method in enumerate(ball_methods)
    }
