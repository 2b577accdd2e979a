"""The robot's reaches and points in process and as processes (in a private network namespace:
lcm_processes.run_probe).

`python processes_probe.py TMP_DIR MODEL MODE COUNT SPEED` on a readied in-process lock-step robot, then with
nico-sim (at --speed SPEED) and nico-reach as processes (reach_processes): MODE reach reaches for COUNT
targets (robot_reach.targets), point points at COUNT out-of-reach ones (point_on_robot), kill reaches with
nico-reach killed (SIGKILL) after the first reach and reports how the run ended. Prints one JSON line.
"""

import os
import signal
import sys
from pathlib import Path

import numpy as np
from lcm_processes import emit
from nico.core.learning import Rbfn
from nico.experiments import reach_processes, robot_reach
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, point_on_robot

BABBLING, CONFIG = BabbleConfig(seed=0), RobotReachConfig()


def children(pattern: str) -> list[int]:
    """This process's child processes whose command line contains ``pattern``."""
    pids = []
    for task in Path(f"/proc/{os.getpid()}/task").iterdir():
        for pid in (task / "children").read_text().split():
            cmdline = Path(f"/proc/{pid}/cmdline")
            if cmdline.exists() and pattern in cmdline.read_bytes().decode(errors="replace"):
                pids.append(int(pid))
    return pids


def killed(model: str, targets: np.ndarray, options: reach_processes.ProcessOptions) -> dict:
    def kill_reach(k: int) -> None:
        if k == 1:
            for pid in children("nico-reach"):
                os.kill(pid, signal.SIGKILL)

    try:
        reach_processes.reaches(model, targets, BABBLING, CONFIG, options, kill_reach)
    except reach_processes.NodeDied as error:
        return {"died": str(error), "left": children("nico-")}
    return {"died": None, "left": children("nico-")}


def main(tmp: Path, model: str, mode: str, count: int, speed: float) -> None:
    options = reach_processes.ProcessOptions(logs=tmp / "nodes", speed=speed)
    targets = robot_reach.targets(count, 4)
    if mode == "kill":
        emit(killed(model, targets, options))
        return
    reacher = RobotReacher(ready_robot(BABBLING), Rbfn.load(model), CONFIG)
    if mode == "reach":
        here = robot_reach.reaches(reacher, targets)
        there = reach_processes.reaches(model, targets, BABBLING, CONFIG, options)
    else:
        rng = (np.random.default_rng(5) for _ in range(2))
        here = point_on_robot(reacher, count, next(rng))
        there = reach_processes.points(model, count, next(rng), BABBLING, CONFIG, options)
    emit({"in_process": here, **there, "left": children("nico-")})


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]))
