"""Nodes as processes, watched (``nico launch``): each node starts in a session of its own with its output in
a log file; the launcher polls them. When a node ends on its own, the others are stopped: a node that died
(a non-zero exit, or killed by a signal) fails the run naming it. Ctrl-C (SIGINT) or SIGTERM to the launcher
stops every node with SIGINT, then SIGKILL after a grace period, so none is left behind; a node also gets
SIGTERM should the launcher itself die (Linux's parent-death signal)."""

from __future__ import annotations

import ctypes
import dataclasses
import os
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

_PR_SET_PDEATHSIG = 1


def node_binary(name: str) -> str:
    """A nico binary: beside this Python's (the venv's bin), else on PATH."""
    here = Path(sys.executable).parent / name
    return str(here) if here.exists() else name


def _die_with_the_launcher() -> None:  # in the child, before exec
    ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)


@dataclasses.dataclass(frozen=True)
class NodeSpec:
    name: str
    command: tuple[str, ...]

    @classmethod
    def parse(cls, text: str) -> NodeSpec:
        """``NAME=COMMAND LINE`` (shell quoting); ValueError if either part is missing."""
        name, sep, command = text.partition("=")
        argv = tuple(shlex.split(command))
        if not sep or not name.strip() or not argv:
            raise ValueError(f"a node is NAME=COMMAND, e.g. sim='nico-sim --quiet'; got {text!r}")
        return cls(name.strip(), argv)


def describe_exit(code: int) -> str:
    return f"killed by {signal.Signals(-code).name}" if code < 0 else f"exited with {code}"


class Launcher:
    """Starts ``nodes`` with ``env`` added to this process's environment, output in ``logs/<name>.log``."""

    def __init__(
        self, nodes: list[NodeSpec], logs: Path, env: dict[str, str] | None = None, grace_s: float = 5
    ):
        names = [n.name for n in nodes]
        if len(set(names)) != len(names):
            raise ValueError(f"node names must differ: {', '.join(names)}")
        self.nodes, self.logs, self.grace_s = list(nodes), logs, grace_s
        self.env = {**os.environ, **(env or {})}
        self.processes: dict[str, subprocess.Popen] = {}

    def start(self) -> None:
        """Starts every node; FileNotFoundError (naming the node) if a command is not found, the others
        stopped."""
        for node in self.nodes:
            self._start(node)

    def add(self, node: NodeSpec) -> None:
        """Starts one more node (e.g. one whose options depend on the others), watched with them."""
        if node.name in self.processes:
            raise ValueError(f"node names must differ: {node.name}")
        self.nodes.append(node)
        self._start(node)

    def _start(self, node: NodeSpec) -> None:
        self.logs.mkdir(parents=True, exist_ok=True)
        with open(self.log(node.name), "w") as log:
            try:
                self.processes[node.name] = subprocess.Popen(
                    node.command,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    env=self.env,
                    start_new_session=True,  # a terminal's Ctrl-C reaches the launcher, which stops them
                    preexec_fn=_die_with_the_launcher,
                )
            except FileNotFoundError:
                self.stop()
                raise FileNotFoundError(f"node '{node.name}': no such command: {node.command[0]}") from None

    def log(self, name: str) -> Path:
        """Where node ``name``'s output goes."""
        return self.logs / f"{name}.log"

    def ended(self) -> str | None:
        """The first node that has ended, else None."""
        return next((n for n, p in self.processes.items() if p.poll() is not None), None)

    def watch(self, duration_s: float = 0.0, poll_s: float = 0.1) -> dict:
        """Until a node ends, ``duration_s`` passes (0: no limit) or SIGINT/SIGTERM; then stops them all.
        Returns how it ended (``ended_by``: node, duration or signal; the node's name) and every exit code."""
        interrupted: list[str] = []

        def on_signal(number, _frame) -> None:
            interrupted.append(signal.Signals(number).name)

        previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        start, ended = time.monotonic(), None
        try:
            while ended is None and not interrupted:
                ended = self.ended()
                if duration_s > 0 and time.monotonic() - start >= duration_s:
                    break
                time.sleep(poll_s)
        finally:
            for number, handler in previous.items():
                signal.signal(number, handler)
        codes = self.stop()
        if ended is not None:
            how = {"ended_by": "node", "node": ended, "died": codes[ended] != 0}
        else:
            how = {"ended_by": interrupted[0] if interrupted else "duration", "node": None, "died": False}
        return how | {"exit_codes": codes, "wall_s": time.monotonic() - start}

    def stop(self) -> dict[str, int]:
        """SIGINT to every node still running, SIGKILL to any still running after the grace period; every
        node's exit code (negative: the signal that ended it)."""
        for process in self.processes.values():
            if process.poll() is None:
                process.send_signal(signal.SIGINT)
        deadline = time.monotonic() + self.grace_s
        for process in self.processes.values():
            try:
                process.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        return {name: p.returncode for name, p in self.processes.items()}
