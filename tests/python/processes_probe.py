"""The robot's reaches and points in process and as processes (in a private network namespace:
lcm_processes.run_probe).

`python processes_probe.py TMP_DIR MODEL MODE COUNT SPEED` on a readied in-process lock-step robot, then with
nico-sim (at --speed SPEED) and nico-reach as processes (robot_processes): MODE reach reaches for COUNT
targets (robot_reach.targets), point points at COUNT out-of-reach ones (point_on_robot), kill reaches with
nico-reach killed (SIGKILL) after the first reach and reports how the run ended, interrupt the same with
Ctrl-C (SIGINT to the probe) instead; attend runs a joint-attention
session of COUNT episodes, four in five of them learning (embodied.session), in process and with nico-sim and
the head-pose node as processes (attention_processes). Prints one JSON line.
"""

import os
import signal
import sys
from pathlib import Path

import numpy as np
from lcm_processes import emit
from nico.core.learning import Rbfn
from nico.experiments import attention_processes, node_processes, robot_processes, robot_reach
from nico.skills.attention import embodied
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.reach_args import nico_reach_args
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


def interrupted(model: str, targets: np.ndarray, options: node_processes.ProcessOptions) -> dict:
    """Ctrl-C (SIGINT to this process) during the second reach: how the run ends, and whether the nodes that
    ran during it are still there."""
    nodes: list[int] = []
    # as at a terminal: a parent without job control (a background test run) leaves SIGINT ignored
    signal.signal(signal.SIGINT, signal.default_int_handler)

    def interrupt(k: int) -> None:
        if k == 1:
            nodes.extend(children("nico"))
            os.kill(os.getpid(), signal.SIGINT)

    try:
        robot_processes.reaches(model, targets, BABBLING, CONFIG, options, interrupt)
    except KeyboardInterrupt:
        alive = [pid for pid in nodes if Path(f"/proc/{pid}").exists()]
        return {"interrupted": True, "nodes": len(nodes), "alive": alive, "left": children("nico")}
    return {"interrupted": False}


def killed(model: str, targets: np.ndarray, options: node_processes.ProcessOptions) -> dict:
    def kill_reach(k: int) -> None:
        if k == 1:
            for pid in children("nico-reach"):
                os.kill(pid, signal.SIGKILL)

    try:
        robot_processes.reaches(model, targets, BABBLING, CONFIG, options, kill_reach)
    except node_processes.NodeDied as error:
        return {"died": str(error), "left": children("nico-")}
    return {"died": None, "left": children("nico-")}


def attended(result: dict) -> dict:
    """What a session learned and answered, in JSON."""
    trials = result["samples"]["test"][1]
    metrics = {k: v for k, v in result["metrics"].items() if isinstance(v, int | float | str)}
    episodes = [(e.pointed_at, e.looked_at, e.times_s.tolist(), e.head.tolist()) for e in result["episodes"]]
    return {"episodes": episodes, "trials": [list(t) for t in trials], "metrics": metrics}


def main(tmp: Path, model: str, mode: str, count: int, speed: float) -> None:
    options = node_processes.ProcessOptions(logs=tmp / "nodes", speed=speed)
    if mode == "attend":
        net, train = Rbfn.load(model), count * 4 // 5
        here = embodied.session(net, ["dan"], train, count - train, seed=2)
        there = attention_processes.session(net, ["dan"], train, count - train, options, seed=2)
        emit(
            {"in_process": attended(here), **attended(there), "nodes": there["nodes"]}
            | {"exit_codes": there["exit_codes"], "left": children("nico")}
        )
        return
    targets = robot_reach.targets(count, 4)
    if mode in ("kill", "interrupt"):
        emit((killed if mode == "kill" else interrupted)(model, targets, options))
        return
    reacher = RobotReacher(ready_robot(BABBLING), Rbfn.load(model), CONFIG)
    if mode == "reach":
        reach_args = nico_reach_args(reacher, model)  # before the reaches: the posture it is made at
        here = robot_reach.reaches(reacher, targets)
        there = robot_processes.reaches(model, targets, BABBLING, CONFIG, options)
    else:
        rng = (np.random.default_rng(5) for _ in range(2))
        here = point_on_robot(reacher, count, next(rng))
        there = robot_processes.points(model, count, next(rng), BABBLING, CONFIG, options)
    emit(
        {"in_process": here, **there, "left": children("nico-")}
        | ({"reach_args": reach_args} if mode == "reach" else {})
    )


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]))
