"""§4.3 on the simulated robot with its nodes as processes (``nico develop --transport processes``): nico-sim
on a real-time clock, nico-reach stepping on this process's NICO_TICKs, over one LCM URL (``udpm://…?ttl=0``
by default: nothing leaves the machine), started and watched by the launcher. This process is the robot's
perception and the experimenter: it places each target (NICO_SCENE_COMMAND), finds the target and the hand in
nico-sim's stereo pairs, drives nico-reach by messages (RobotReacher.over_lcm) and scores by nico-sim's true
hand. Each tick waits for the state nico-sim published; nico-sim's clock stands still while it renders, so
the same seed gives the in-process lock-step run's reaches as long as every tick's messages arrive within its
period (nico-sim's report counts the deadlines it missed)."""

from __future__ import annotations

import dataclasses
import json
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from nico._core import drivers
from nico.core.learning import Rbfn
from nico.robot.launcher import Launcher, NodeSpec, describe_exit
from nico.robot.sim_over_lcm import NoAnswerError, SimOverLcm
from nico.skills.babbling import BabbleConfig, to_start_posture
from nico.skills.reach_args import nico_reach_args
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher

#: The LCM URL of a run's processes: multicast that stays on this machine, with receive buffers that hold two
#: 640×480 stereo pairs (every subscriber's socket gets them; the kernel allows at most net.core.rmem_max).
RECEIVE_BUFFER = 4 * 1024 * 1024
URL = f"udpm://239.255.76.67:7667?ttl=0&recv_buf_size={RECEIVE_BUFFER}"
RMEM_MAX = Path("/proc/sys/net/core/rmem_max")
TICK_S = 0.1  #: nico-sim's simulated seconds per tick


class NodeDied(RuntimeError):
    """A node of the run ended before the run did."""


@dataclasses.dataclass
class ProcessOptions:
    logs: Path  #: the nodes' output, one <name>.log each
    url: str = URL
    speed: float = 1.0  #: nico-sim --speed: simulated seconds per second
    grace_s: float = 5.0  #: a node's time to stop after SIGINT before it is killed


def check_receive_buffer() -> None:
    """RuntimeError, saying what to do, if the kernel would cap LCM's receive buffers below RECEIVE_BUFFER:
    stereo pairs would then be dropped."""
    if RMEM_MAX.exists() and int(RMEM_MAX.read_text()) < RECEIVE_BUFFER:
        raise RuntimeError(
            f"net.core.rmem_max is {int(RMEM_MAX.read_text())} bytes; LCM needs {RECEIVE_BUFFER} for the "
            f"stereo pairs: sudo sysctl -w net.core.rmem_max={RECEIVE_BUFFER}"
        )


def binary(name: str) -> str:
    """A nico binary: beside this Python's (the venv's bin), else on PATH."""
    here = Path(sys.executable).parent / name
    return str(here) if here.exists() else name


def nico_sim_command(config: BabbleConfig, options: ProcessOptions) -> list[str]:
    """nico-sim as the in-process simulated robot of ``config`` is: its seed and gyro, calibrated at power-on
    (lock-step, as Robot.calibrate is), no joint-command watchdog (the lock-step robot has none)."""
    command = [binary("nico-sim"), "--lcm-url", options.url, "--robot", config.description.path]
    command += ["--scene", config.scene, "--seed", str(config.seed), "--speed", repr(options.speed)]
    command += ["--calibrate", "--stereo-on-request", "--truth", "--watchdog", "0", "--json"]
    return command + (["--gyro-ideal"] if config.ideal_gyro else [])


def wait_for_start(launcher: Launcher, name: str, banner: str, seconds: float = 10.0) -> None:
    """Until node ``name`` printed ``banner`` (its start report: it listens); NodeDied if it ended first."""
    end = time.monotonic() + seconds
    while banner not in launcher.log(name).read_text():
        if launcher.processes[name].poll() is not None or time.monotonic() > end:
            code = launcher.processes[name].poll()
            how = "did not start" if code is None else describe_exit(code)
            raise NodeDied(f"node '{name}' {how}: {launcher.log(name).read_text().strip()[-500:]}")
        time.sleep(0.02)


def _report(launcher: Launcher, name: str) -> dict | None:
    """The JSON report a node printed last, if it did."""
    for line in reversed(launcher.log(name).read_text().splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    return None


def reaches(
    model_path: str,
    world_targets: np.ndarray,
    babbling: BabbleConfig,
    reach_config: RobotReachConfig,
    options: ProcessOptions,
    progress: Callable[[int], None] = lambda k: None,
) -> dict:
    """nico-sim and nico-reach started as processes, the robot readied as ready_robot readies it (calibrated,
    at the keyframe posture, settled), then RobotReacher's reach to each target. Returns the reaches and each
    node's report; NodeDied (naming the node and how it ended) if one ends before the run."""
    check_receive_buffer()
    sim_node = NodeSpec("sim", tuple(nico_sim_command(babbling, options)))
    launcher = Launcher([sim_node], options.logs, None, options.grace_s)
    results: list[dict] = []
    try:
        launcher.start()
        try:
            world = SimOverLcm(options.url, babbling.description)
            to_start_posture(world.robot, babbling)
            reacher = RobotReacher.over_lcm(world, Rbfn.load(model_path), reach_config)
            args = nico_reach_args(reacher, model_path)
            reach = (binary("nico-reach"), *args, "--lockstep", "--lcm-url", options.url, "--json")
            launcher.add(NodeSpec("reach", reach))
            wait_for_start(launcher, "reach", "nico-reach:")
            for k, target in enumerate(world_targets, start=1):
                results.append(reacher.reach(target))
                progress(k)
                if (name := launcher.ended()) is not None:
                    break
        except (NoAnswerError, drivers.DriverError) as error:
            name = launcher.ended()
            if name is None:
                raise
            raise NodeDied(
                f"node '{name}' {describe_exit(launcher.processes[name].poll())}: {error}"
            ) from None
        if (name := launcher.ended()) is not None:
            raise NodeDied(f"node '{name}' {describe_exit(launcher.processes[name].poll())} during the run")
    finally:
        codes = launcher.stop()
    return {
        "results": results,
        "nodes": {name: _report(launcher, name) for name in codes},
        "exit_codes": codes,
    }
