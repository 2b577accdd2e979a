"""Benchmark of the simulated eye cameras: milliseconds per rendered frame and per stereo pair.

Renders the peripheral cameras of the reaching scene (head looking down at the hand) at every supported
resolution, with and without lens distortion, and prints a table, then one JSON object as its last line:
  {"frame_ms": {"320x240": {"ideal": {"median": .., "min": ..}, "distorted": {..}}, ..},
   "stereo_pair_ms": {..}, ...}
Times are medians and minima over --frames frames after a warm-up (the first frame of a resolution
also builds its distortion lookup table and compiles shaders); the load average is recorded because
other processes on the two cores inflate the medians.
Usage: python bench/bench_render.py [--frames 40] [--shadows]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

from nico import scene_path
from nico._core import build_info, sim
from nico.body.kinematics import PERIPHERAL_CAMERAS

LEFT, RIGHT = "left_eye_peripheral", "right_eye_peripheral"


def time_ms(action, frames: int) -> dict[str, float]:
    """Median and fastest wall time of `action` [ms] over `frames` calls, after one warm-up call."""
    action()  # warm-up: lookup table, shaders, caches
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        action()
        times.append(1000.0 * (time.perf_counter() - start))
    return {"median": round(statistics.median(times), 2), "min": round(min(times), 2)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=40, help="timed frames per configuration")
    parser.add_argument("--shadows", action="store_true", help="render with shadow maps")
    args = parser.parse_args()

    world = sim.World(str(scene_path("reach")))
    world.reset_to_keyframe("home")
    q = world.joint_positions.copy()
    q[world.joint_index("head_pitch")] = 0.45  # the hand and the table in view, as when babbling
    q[world.joint_index("eye_tilt")] = 0.3
    world.joint_positions = q
    world.forward_kinematics()
    renderer = sim.CameraRenderer(world, shadows=args.shadows)

    load_before = os.getloadavg()[0]
    frame_ms: dict[str, dict] = {}
    pair_ms: dict[str, dict] = {}
    ideal_size: dict[str, list[int]] = {}
    modes = (("ideal", False), ("distorted", True))
    print(f"{'':>10} {'frame ms (median/min)':>29} {'stereo pair ms (median/min)':>31}")
    print(f"{'resolution':>10} {'ideal':>14} {'distorted':>14} {'ideal':>15} {'distorted':>15}  ideal render")
    for width, height in sim.supported_resolutions():
        key = f"{width}x{height}"
        frame_ms[key] = {
            mode: time_ms(
                lambda d=d, w=width, h=height: renderer.render(LEFT, w, h, distorted=d), args.frames
            )
            for mode, d in modes
        }
        pair_ms[key] = {
            mode: time_ms(
                lambda d=d, w=width, h=height: renderer.render_stereo(
                    w, h, distorted=d, left=PERIPHERAL_CAMERAS[0], right=PERIPHERAL_CAMERAS[1]
                ),
                args.frames,
            )
            for mode, d in modes
        }
        k = renderer.ideal_intrinsics(LEFT, width, height)
        ideal_size[key] = [k.width, k.height]
        cells = [
            f"{t[m]['median']:6.1f}/{t[m]['min']:<6.1f}"
            for t in (frame_ms[key], pair_ms[key])
            for m, _ in modes
        ]
        print(f"{key:>10} {cells[0]:>14} {cells[1]:>14} {cells[2]:>15} {cells[3]:>15}  {k.width}x{k.height}")

    result = {
        "benchmark": "render",
        "camera": LEFT,
        "frames": args.frames,
        "shadows": args.shadows,
        "frame_ms": frame_ms,
        "stereo_pair_ms": pair_ms,
        "ideal_render_size": ideal_size,
        "offscreen_size": list(renderer.offscreen_size),
        "cpus": os.cpu_count(),
        "load_average": [round(load_before, 2), round(os.getloadavg()[0], 2)],  # before, after
        "machine": platform.processor() or platform.machine(),
        "mujoco": build_info()["mujoco"],
    }
    print(json.dumps(result))


if __name__ == "__main__":
    main()
