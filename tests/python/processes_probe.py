"""The reach stage on the robot in process and as processes (in a private network namespace:
lcm_processes.run_probe).

`python processes_probe.py TMP_DIR MODEL TARGETS SPEED [KILL_AFTER]` reaches for TARGETS targets
(robot_reach.targets) on a readied in-process lock-step robot, then with nico-sim (at --speed SPEED) and
nico-reach as processes (reach_processes.reaches). With KILL_AFTER, nico-reach is killed (SIGKILL) after that
many reaches, and the run's end is reported instead. Prints one JSON line.
"""

import os
import signal
import sys
from pathlib import Path

from lcm_processes import emit
from nico.core.learning import Rbfn
from nico.experiments import reach_processes, robot_reach
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher


def children(pattern: str) -> list[int]:
    """This process's child processes whose command line contains ``pattern``."""
    pids = []
    for task in Path(f"/proc/{os.getpid()}/task").iterdir():
        for pid in (task / "children").read_text().split():
            cmdline = Path(f"/proc/{pid}/cmdline")
            if cmdline.exists() and pattern in cmdline.read_bytes().decode(errors="replace"):
                pids.append(int(pid))
    return pids


def main(tmp: Path, model: str, count: int, speed: float, kill_after: int | None) -> None:
    targets = robot_reach.targets(count, 4)
    babbling, config = BabbleConfig(seed=0), RobotReachConfig()
    options = reach_processes.ProcessOptions(logs=tmp / "nodes", speed=speed)
    if kill_after is not None:

        def kill_reach(k: int) -> None:
            if k == kill_after:
                for pid in children("nico-reach"):
                    os.kill(pid, signal.SIGKILL)

        try:
            reach_processes.reaches(model, targets, babbling, config, options, kill_reach)
        except reach_processes.NodeDied as error:
            emit({"died": str(error), "left": children("nico-")})
            return
        emit({"died": None, "left": children("nico-")})
        return
    reacher = RobotReacher(ready_robot(babbling), Rbfn.load(model), config)
    in_process = robot_reach.reaches(reacher, targets)
    processes = reach_processes.reaches(model, targets, babbling, config, options)
    emit({"in_process": in_process, **processes, "left": children("nico-")})


if __name__ == "__main__":
    kill = int(sys.argv[5]) if len(sys.argv) > 5 else None
    main(Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), kill)
