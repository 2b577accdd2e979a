"""How a simulated robot's commands and readings travel (``Robot.simulated(transport=...)``).

``lcm-lockstep`` (the default): the simulator node of nico-sim and the LCM motor driver share a memq:// bus
inside the process, stepped by the simulated clock; every command and every joint state and IMU reading
crosses it as nico_lcm bytes, as they would between nico-sim and a controller. ``direct``: straight into the
simulator's own driver. Both give the same numbers; ``direct`` is there to measure what the bus costs. The
default comes from ``$NICO_TRANSPORT``, so that the worker processes of a run inherit it. ``recording(path)``
puts the traffic of every lock-step robot made meanwhile into one LCM event log (what lcm-logger writes).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path

from nico._core import drivers, nodes, sim

TRANSPORTS = ("lcm-lockstep", "direct")
#: The environment variable naming this process's (and its workers') default transport.
ENV = "NICO_TRANSPORT"

_log: nodes.EventLog | None = None  # where lock-step robots made now record their traffic


def check(transport: str) -> str:
    if transport not in TRANSPORTS:
        raise ValueError(f"unknown transport '{transport}'; one of {', '.join(TRANSPORTS)}")
    return transport


def default() -> str:
    """$NICO_TRANSPORT, else lcm-lockstep."""
    return check(os.environ.get(ENV, TRANSPORTS[0]))


def motor_driver(simulator: sim.Simulator, transport: str | None = None) -> drivers.MotorDriver:
    """The driver a robot commands ``simulator`` through over ``transport`` (default: default())."""
    if check(transport or default()) == "direct":
        return simulator.motors
    return nodes.LockstepDriver(simulator, log=_log)


@contextlib.contextmanager
def using(transport: str) -> Iterator[str]:
    """Robots made inside the block, in this process and the workers it starts, default to ``transport``."""
    previous = os.environ.get(ENV)
    os.environ[ENV] = check(transport)
    try:
        yield transport
    finally:
        if previous is None:
            os.environ.pop(ENV, None)
        else:
            os.environ[ENV] = previous


def traffic() -> dict[str, int]:
    """Messages published on this process's lock-step buses so far, by channel."""
    return dict(nodes.process_message_counts())


@contextlib.contextmanager
def recording(path: str | Path) -> Iterator[nodes.EventLog]:
    """Every lock-step robot made inside the block records its traffic from power-on into the LCM event log
    ``path`` (created, or emptied), stamped with the simulated clock, until the block ends."""
    global _log
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    log = nodes.EventLog(str(path))
    previous, _log = _log, log
    try:
        yield log
    finally:
        _log = previous
        log.close()
