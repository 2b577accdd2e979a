"""What the lock-step LCM bus costs: `nico develop --quick --no-video` with the simulated robot behind the
bus (--transport lcm-lockstep, the default) against the direct driver (--transport direct), in the same run,
alternating which goes first. Prints each run's wall time by stage, the median ratio lock-step / direct (in
all and per stage) and the messages the bus carried; one JSON object as the last line.

    .venv/bin/python bench/bench_transport.py [--repeats 2] [--stages calibrate,cameras,babble,train,reach]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

TRANSPORTS = ("direct", "lcm-lockstep")


def develop(transport: str, folder: Path, stages: str) -> dict:
    """One `nico develop --quick` run's JSON summary."""
    command = [str(Path(sys.executable).parent / "nico"), "develop", "--quick", "--no-video", "--json"]
    command += ["--transport", transport, "--out", str(folder)] + (["--stages", stages] if stages else [])
    out = subprocess.run(command, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"nico develop --transport {transport} failed:\n{out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=2, help="runs per transport (alternating the order)")
    parser.add_argument("--stages", default="", help="only these develop stages (default: all)")
    args = parser.parse_args()

    walls: dict[str, list[float]] = {t: [] for t in TRANSPORTS}
    stage_walls: dict[str, dict[str, list[float]]] = {t: {} for t in TRANSPORTS}
    messages: dict[str, int] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for repeat in range(args.repeats):
            order = TRANSPORTS if repeat % 2 == 0 else TRANSPORTS[::-1]
            for transport in order:
                result = develop(transport, Path(tmp) / f"{transport}-{repeat}", args.stages)
                walls[transport].append(result["wall_s"])
                for stage, metrics in result["stages"].items():
                    stage_walls[transport].setdefault(stage, []).append(metrics["wall_s"])
                if transport == "lcm-lockstep":
                    messages = result["messages"]
                print(f"{transport:13s} run {repeat + 1}: {result['wall_s']:6.1f} s", flush=True)
    median = {t: statistics.median(v) for t, v in walls.items()}
    per_stage = {
        stage: round(statistics.median(stage_walls["lcm-lockstep"][stage]) / statistics.median(times), 3)
        for stage, times in stage_walls["direct"].items()
        if statistics.median(times) > 0.5  # shorter stages are all noise
    }
    metrics = {
        "machine": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "repeats": args.repeats,
        "direct_wall_s": round(median["direct"], 2),
        "lockstep_wall_s": round(median["lcm-lockstep"], 2),
        "lockstep_over_direct": round(median["lcm-lockstep"] / median["direct"], 3),
        "stage_lockstep_over_direct": per_stage,
        "messages": messages,
        "messages_total": sum(messages.values()),
    }
    for key, value in metrics.items():
        print(f"{key:28s} {value}")
    print(json.dumps(metrics))


if __name__ == "__main__":
    main()
