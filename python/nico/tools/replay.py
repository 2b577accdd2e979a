"""Replaying a recorded run into nico-reach (``nico replay``): a fresh ``nico-reach --lockstep`` hears the
log's inputs (joint state, IMU, targets, seen hands and the lock-step ticks) played back by Debian's
lcm-logplayer, and the commands it sends are set against the ones the log recorded. A run whose reaches
nico-reach drove lock-step (on NICO_TICK) with the same options replays to the same commands, one for one."""

from __future__ import annotations

import signal
import subprocess
import time
from pathlib import Path

import lcm
import nico_lcm
import numpy as np

from nico.robot.launcher import node_binary
from nico.robot.message_bus import tick_message

#: What nico-reach hears, not what it says.
INPUTS = "^NICO_(JOINT_STATE|IMU|TARGET|TARGET_FINE|HAND|TICK)$"
PLAYER = "/usr/bin/lcm-logplayer"  # Debian's (liblcm-bin); the lcm wheel installs one of its own


class ReplayError(RuntimeError):
    pass


def recorded_commands(log: Path) -> list[list[float]]:
    """The NICO_JOINT_COMMAND positions [rad] the log holds, in order."""
    return [
        list(nico_lcm.joint_command_t.decode(e.data).position)
        for e in lcm.EventLog(str(log), "r")
        if e.channel == "NICO_JOINT_COMMAND"
    ]


def _handshake(bus: lcm.LCM, statuses: list, reach: subprocess.Popen, seconds: float = 10.0) -> None:
    """Ticks nico-reach at utime 0 until it answers with a status: it has subscribed."""
    end = time.monotonic() + seconds
    while not statuses:
        if reach.poll() is not None or time.monotonic() > end:
            raise ReplayError("nico-reach did not answer a NICO_TICK (see its output)")
        bus.publish("NICO_TICK", tick_message(0))
        bus.handle_timeout(100)


def replay(
    log: Path, reach_args: list[str], url: str, speed: float = 4.0, output: Path | None = None
) -> dict:
    """Plays ``log``'s inputs into ``nico-reach --lockstep REACH_ARGS`` on ``url``; its commands beside the
    recorded ones. ``output``: where nico-reach's own output goes (default: discarded)."""
    if not Path(PLAYER).is_file():
        raise ReplayError(f"{PLAYER} is missing: apt-get install liblcm-bin")
    recorded = recorded_commands(log)
    bus = lcm.LCM(url)
    statuses, replayed = [], []
    bus.subscribe("NICO_REACH_STATUS", lambda _, data: statuses.append(data))
    bus.subscribe(
        "NICO_JOINT_COMMAND", lambda _, d: replayed.append(list(nico_lcm.joint_command_t.decode(d).position))
    )
    command = [node_binary("nico-reach"), "--lockstep", "--lcm-url", url, "--json", *reach_args]
    with open(output or "/dev/null", "w") as out:
        reach = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT)
        try:
            _handshake(bus, statuses, reach)
            player = subprocess.Popen(
                [PLAYER, "-l", url, "-e", INPUTS, "-s", str(speed), str(log)],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE,
                text=True,
            )
            while player.poll() is None:  # take commands as they come: a long log overflows the socket buffer
                bus.handle_timeout(50)
            if player.returncode != 0:
                raise ReplayError(f"lcm-logplayer failed: {player.stderr.read().strip()}")
            end = time.monotonic() + 5.0  # the last commands' way back
            while len(replayed) < len(recorded) and time.monotonic() < end:
                bus.handle_timeout(50)
        finally:
            if reach.poll() is None:
                reach.send_signal(signal.SIGINT)
            reach.wait(timeout=10)
    return compare(recorded, replayed)


def compare(recorded: list[list[float]], replayed: list[list[float]]) -> dict:
    """How the replayed commands stand against the recorded ones."""
    same = [np.array_equal(a, b) for a, b in zip(recorded, replayed, strict=False)]
    first = next((i for i, s in enumerate(same) if not s), None)
    if first is None and len(recorded) != len(replayed):
        first = min(len(recorded), len(replayed))
    common = min(len(recorded), len(replayed))
    gap = np.abs(np.array(recorded[:common]) - np.array(replayed[:common])).max() if common else 0.0
    return {
        "commands_recorded": len(recorded),
        "commands_replayed": len(replayed),
        "identical": first is None,
        "first_difference": first,
        "max_difference_rad": float(gap),
        "recorded": recorded,
        "replayed": replayed,
    }
