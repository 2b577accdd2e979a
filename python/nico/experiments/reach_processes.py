"""§4.3 on the simulated robot with its nodes as processes (``nico develop --transport processes``): nico-sim
on a real-time clock, nico-reach stepping on this process's NICO_TICKs, over one LCM URL (``udpm://…?ttl=0``
by default: nothing leaves the machine), started and watched by the launcher. This process is the robot's
perception and the experimenter: it places each target (NICO_SCENE_COMMAND), finds the target and the hand in
nico-sim's stereo pairs, drives nico-reach by messages (RobotReacher.over_lcm) and scores by nico-sim's true
hand. Each tick waits for the state nico-sim published; nico-sim's clock stands still while it renders, so
the same seed gives the in-process lock-step run's reaches as long as every tick's messages arrive within its
period (nico-sim's report counts the deadlines it missed)."""

from __future__ import annotations

import contextlib
import dataclasses
import json
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from nico._core import drivers
from nico.core.learning import Rbfn
from nico.robot.launcher import Launcher, NodeSpec, describe_exit
from nico.robot.sim_over_lcm import NoAnswerError, SimOverLcm
from nico.skills.babbling import BabbleConfig, to_start_posture
from nico.skills.reach_args import nico_point_args, nico_reach_args
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, point_on_robot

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


class RobotProcesses:
    """nico-sim and nico-reach as processes, the robot readied as ready_robot readies it (calibrated, at the
    keyframe posture, settled), and the reacher that drives them (``reacher``), for ``with``; nico-reach runs
    the reacher's reaches, or with ``pointing`` its points. On leaving, every node is stopped; ``run``
    holds how each ended and its report. NodeDied (naming the node and how it ended) if one ends first."""

    def __init__(
        self,
        model_path: str,
        babbling: BabbleConfig,
        config: RobotReachConfig,
        options: ProcessOptions,
        pointing: bool = False,
    ):
        self.model_path, self.babbling, self.config, self.options = model_path, babbling, config, options
        self.pointing = pointing
        self.launcher = Launcher([], options.logs, None, options.grace_s)
        self.run: dict = {}

    def __enter__(self) -> RobotProcesses:
        check_receive_buffer()
        try:
            self.launcher.add(NodeSpec("sim", tuple(nico_sim_command(self.babbling, self.options))))
            with self.watching():
                world = SimOverLcm(self.options.url, self.babbling.description)
                to_start_posture(world.robot, self.babbling)
                net = Rbfn.load(self.model_path)
                self.reacher = RobotReacher.over_lcm(world, net, self.config, self.pointing)
                args = (nico_point_args if self.pointing else nico_reach_args)(self.reacher, self.model_path)
                args += ["--lockstep", "--lcm-url", self.options.url, "--json"]
                self.launcher.add(NodeSpec("reach", (binary("nico-reach"), *args)))
                wait_for_start(self.launcher, "reach", "nico-reach:")
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    @contextlib.contextmanager
    def watching(self) -> Iterator[None]:
        """NodeDied for an LCM timeout, or at the end of the block, if a node has ended."""
        try:
            yield
        except (NoAnswerError, drivers.DriverError) as error:
            self.check(f": {error}")
            raise
        self.check(" during the run")

    def check(self, why: str = "") -> None:
        """NodeDied if a node has ended."""
        if (name := self.launcher.ended()) is not None:
            code = self.launcher.processes[name].poll()
            raise NodeDied(f"node '{name}' {describe_exit(code)}{why}")

    def __exit__(self, *exc) -> None:
        codes = self.launcher.stop()
        self.run = {"nodes": {n: _report(self.launcher, n) for n in codes}, "exit_codes": codes}


def reaches(
    model_path: str,
    world_targets: np.ndarray,
    babbling: BabbleConfig,
    reach_config: RobotReachConfig,
    options: ProcessOptions,
    progress: Callable[[int], None] = lambda k: None,
) -> dict:
    """RobotReacher's reach to each target, with the robot's nodes as processes (RobotProcesses). Returns the
    reaches, each node's report and exit code."""
    results: list[dict] = []
    with RobotProcesses(model_path, babbling, reach_config, options) as nodes, nodes.watching():
        for k, target in enumerate(world_targets, start=1):
            results.append(nodes.reacher.reach(target))
            progress(k)
            nodes.check(" during the run")
    return {"results": results, **nodes.run}


def points(
    model_path: str,
    count: int,
    rng: np.random.Generator,
    babbling: BabbleConfig,
    reach_config: RobotReachConfig,
    options: ProcessOptions,
    progress: Callable[[int], None] = lambda k: None,
) -> dict:
    """point_on_robot's points at ``count`` out-of-reach targets, with the robot's nodes as processes
    (RobotProcesses, nico-reach started with ``--point``). Returns its summary, with each node's report and
    exit code."""
    with (
        RobotProcesses(model_path, babbling, reach_config, options, pointing=True) as nodes,
        nodes.watching(),
    ):
        summary = point_on_robot(nodes.reacher, count, rng, progress)
    sim_s = nodes.run["nodes"]["sim"]["ticks"] * TICK_S
    return summary | {"sim_s": sim_s, **nodes.run}
