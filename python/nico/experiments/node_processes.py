"""The simulated robot's nodes as processes (``nico develop --transport processes``): nico-sim on a real-time
clock and the nodes beside it (nico-reach, the head-pose node) over one LCM URL (``udpm://…?ttl=0`` by
default: nothing leaves the machine), started and watched by the launcher, while this process is the
experimenter and whatever else runs in Python. ``NodeProcesses`` is what every such run shares: the launcher,
the robot readied over LCM, and NodeDied naming a node that ended before the run (robot_processes: reaching
and pointing; attention_processes: joint attention). nico-sim's clock stands still while it renders, so the
same seed gives the in-process lock-step run's numbers as long as every tick's messages arrive within its
period (nico-sim's report counts the deadlines it missed)."""

from __future__ import annotations

import contextlib
import dataclasses
import json
import time
from collections.abc import Iterator
from pathlib import Path

from nico._core import drivers
from nico.core.robot_description import NICO, RobotDescription
from nico.robot.launcher import Launcher, NodeSpec, describe_exit, node_binary
from nico.robot.sim_over_lcm import NoAnswerError

#: The LCM URL of a run's processes: multicast that stays on this machine, with receive buffers that hold two
#: 640×480 stereo pairs (every subscriber's socket gets them; the kernel allows at most net.core.rmem_max).
RECEIVE_BUFFER = 4 * 1024 * 1024
URL = f"udpm://239.255.76.67:7667?ttl=0&recv_buf_size={RECEIVE_BUFFER}"
RMEM_MAX = Path("/proc/sys/net/core/rmem_max")
TICK_S = 0.1  #: nico-sim's simulated seconds per tick


class ProcessesError(RuntimeError):
    """The run's nodes cannot run as processes here, or one failed."""


class NodeDied(ProcessesError):
    """A node of the run ended before the run did."""


@dataclasses.dataclass
class ProcessOptions:
    logs: Path  #: the nodes' output, one <name>.log each
    url: str = URL
    speed: float = 1.0  #: nico-sim --speed: simulated seconds per second
    grace_s: float = 5.0  #: a node's time to stop after SIGINT before it is killed


def check_receive_buffer() -> None:
    """ProcessesError, saying what to do, if the kernel would cap LCM's receive buffers below RECEIVE_BUFFER:
    stereo pairs would then be dropped."""
    if RMEM_MAX.exists() and (rmem_max := int(RMEM_MAX.read_text())) < RECEIVE_BUFFER:
        raise ProcessesError(
            f"net.core.rmem_max is {rmem_max} bytes; LCM needs {RECEIVE_BUFFER} for the "
            f"stereo pairs: sudo sysctl -w net.core.rmem_max={RECEIVE_BUFFER}"
        )


def nico_sim_command(
    scene: str,
    seed: int,
    options: ProcessOptions,
    description: RobotDescription = NICO,
    ideal_gyro: bool = False,
) -> list[str]:
    """nico-sim as an in-process simulated robot in ``scene`` powered on with ``seed`` is: calibrated at
    power-on (lock-step, as Robot.calibrate is), no joint-command watchdog (the lock-step robot has none)."""
    command = [node_binary("nico-sim"), "--lcm-url", options.url, "--robot", description.path]
    command += ["--scene", scene]
    command += ["--seed", str(seed), "--speed", repr(options.speed)]
    command += ["--calibrate", "--images-on-request", "--truth", "--watchdog", "0", "--json"]
    return command + (["--gyro-ideal"] if ideal_gyro else [])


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


class NodeProcesses:
    """nico-sim of ``sim_command`` as a process, watched, for ``with``; ``start`` (of a subclass) connects to
    it and starts more nodes (``add``). On leaving, every node is stopped; ``run`` then holds each node's
    report, exit code and command line. NodeDied (naming the node and how it ended) if one ends first."""

    def __init__(self, sim_command: list[str], options: ProcessOptions):
        self.sim_command, self.options = sim_command, options
        self.launcher = Launcher([], options.logs, None, options.grace_s)
        self.run: dict = {}

    def __enter__(self):
        check_receive_buffer()
        try:
            self.add("sim", self.sim_command, "nico-sim:")
            with self.watching():
                self.start()
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def start(self) -> None:
        """With nico-sim running: connect to it and start the other nodes (subclasses)."""

    def add(self, name: str, command: list[str], banner: str) -> None:
        """Starts node ``name`` and waits until it printed ``banner`` (it listens); ProcessesError if its
        command is not found."""
        try:
            self.launcher.add(NodeSpec(name, tuple(command)))
        except FileNotFoundError as error:
            raise ProcessesError(str(error)) from None
        wait_for_start(self.launcher, name, banner)

    @contextlib.contextmanager
    def watching(self) -> Iterator[None]:
        """NodeDied for an LCM timeout, or at the end of the block, if a node has ended."""
        try:
            yield
        except (NoAnswerError, drivers.DriverError, TimeoutError) as error:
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
        commands = {node.name: list(node.command) for node in self.launcher.nodes}
        self.run = {"nodes": {n: _report(self.launcher, n) for n in codes}, "exit_codes": codes}
        self.run["commands"] = commands
