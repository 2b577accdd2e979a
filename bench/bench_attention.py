"""What an embodied joint-attention episode spends its time on (nico.skills.attention.embodied): the foveal
frames (render, then the image head-pose estimate), the peripheral pair that locates the objects (640x480
render and colour blobs), the physics ticks, and the rest (planning, the caregiver model, Python).

The same learning and evaluation episodes (same seeds) run twice in one process: the foveal camera rendering
the whole scene (the baseline) and the caregiver's view only (head_pose.caregiver_view_scene, the default);
the speedup is the baseline's episode time over the view's, and the head-pose error of both over the same
frames says whether leaving the rest of the scene out changed what the estimator finds. The forward model the
robot points with is a small one from analytic babbling (the pointing's quality is not measured here).
Times are wall clock; the load average is recorded because other work shares the cores.
Prints a table, then one JSON object as its last line.

    .venv/bin/python bench/bench_attention.py [--learning 6] [--tests 6] [--babbling 300]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from collections import defaultdict

import numpy as np
from nico.skills.attention import embodied
from nico.skills.attention.caregiver import SUBJECTS, Caregiver
from nico.skills.babbling import BabbleConfig, Babbler
from nico.skills.reaching import itga_protocols as reaching

PARTS = ("foveal_render", "head_pose_estimate", "peripheral_locate", "physics", "other")


class Timed:
    """Wraps a callable: adds its wall time to ``spent[part]``."""

    def __init__(self, fn, spent: dict, part: str):
        self.fn, self.spent, self.part = fn, spent, part

    def __call__(self, *args, **kwargs):
        start = time.perf_counter()
        try:
            return self.fn(*args, **kwargs)
        finally:
            self.spent[self.part] += time.perf_counter() - start


def instrument(robot: embodied.EmbodiedRobot, spent: dict) -> None:
    """Times the robot's parts; the estimate's time is its total less the render inside it."""
    camera = robot.camera
    camera.render = Timed(camera.render, spent, "foveal_render")
    camera.estimate = Timed(camera.estimate, spent, "_estimate_total")
    robot.locate_objects = Timed(robot.locate_objects, spent, "peripheral_locate")
    robot.robot.tick = Timed(robot.robot.tick, spent, "physics")


def run(net, view: bool, learning: int, tests: int, seed: int) -> dict:
    config = embodied.EmbodiedConfig(caregiver_view=view)
    robot = embodied.EmbodiedRobot(net, config=config, seed=seed)
    spent: dict = defaultdict(float)
    instrument(robot, spent)
    caregiver, rng = Caregiver(SUBJECTS["ada"], seed), np.random.default_rng(seed)
    totals = {}
    for kind, count in (("learning", learning), ("evaluation", tests)):
        before = dict(spent)
        start = time.perf_counter()
        for _ in range(count):
            if kind == "learning":
                robot.learning_episode(caregiver, rng)
            else:
                robot.test_episode(caregiver, rng)
        wall = time.perf_counter() - start
        part = {k: spent[k] - before.get(k, 0.0) for k in list(spent)}
        part["head_pose_estimate"] = part.pop("_estimate_total", 0.0) - part.get("foveal_render", 0.0)
        part["other"] = wall - sum(part.get(p, 0.0) for p in PARTS[:-1])
        totals[kind] = {
            "episode_s": wall / count,
            "ms_per_episode": {p: round(1e3 * part.get(p, 0.0) / count, 2) for p in PARTS},
            "share": {p: round(part.get(p, 0.0) / wall, 3) for p in PARTS},
        }
    frames = len(robot.face_errors) + robot.face_missed
    totals["frames"] = frames
    totals["foveal_ms_per_frame"] = round(1e3 * spent["foveal_render"] / frames, 2)
    totals["head_pose_error_deg"] = float(np.mean(robot.face_errors))
    totals["head_pose_found_fraction"] = len(robot.face_errors) / frames
    return totals


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--learning", type=int, default=6, help="learning episodes per configuration")
    parser.add_argument("--tests", type=int, default=6, help="evaluation episodes per configuration")
    parser.add_argument("--babbling", type=int, default=300, help="analytic babbling samples of the model")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    data = Babbler(BabbleConfig(samples=args.babbling, perception="analytic", seed=4)).run()
    net = reaching.train_forward_model(data.theta_deg, data.x_mm).net
    load_before = os.getloadavg()[0]
    modes = {
        name: run(net, view, args.learning, args.tests, args.seed)
        for name, view in (("whole_scene", False), ("caregiver_view", True))
    }
    base, view = modes["whole_scene"], modes["caregiver_view"]
    print(f"{'':>16} {'episode s':>10} " + " ".join(f"{p:>18}" for p in PARTS))
    for name, m in modes.items():
        for kind in ("learning", "evaluation"):
            t = m[kind]
            cells = " ".join(f"{t['ms_per_episode'][p]:8.0f} ms {t['share'][p]:5.0%}" for p in PARTS)
            print(f"{name[:7] + ' ' + kind[:8]:>16} {t['episode_s']:10.3f} {cells}")
    learning = view["learning"]["share"]
    result = {
        "benchmark": "attention",
        "learning_episodes": args.learning,
        "evaluation_episodes": args.tests,
        "modes": modes,
        "learning_episode_s": round(view["learning"]["episode_s"], 3),
        "evaluation_episode_s": round(view["evaluation"]["episode_s"], 3),
        "learning_speedup_vs_whole_scene": round(
            base["learning"]["episode_s"] / view["learning"]["episode_s"], 2
        ),
        "evaluation_speedup_vs_whole_scene": round(
            base["evaluation"]["episode_s"] / view["evaluation"]["episode_s"], 2
        ),
        "foveal_render_speedup": round(base["foveal_ms_per_frame"] / view["foveal_ms_per_frame"], 2),
        "head_pose_error_deg": {k: m["head_pose_error_deg"] for k, m in modes.items()},
        "dominant_learning_part": max(learning, key=learning.get),
        "cpus": os.cpu_count(),
        "load_average": [round(load_before, 2), round(os.getloadavg()[0], 2)],  # before, after
        "machine": platform.processor() or platform.machine(),
    }
    print(json.dumps(result))


if __name__ == "__main__":
    main()
