"""The two LCM handles the project uses behind one pair of calls: the C++ core's ``runtime.LcmBus`` (a
lock-step robot's bus, ``LockstepDriver.bus``) and the ``lcm`` package's ``LCM`` (any URL). Both publish
``(channel, bytes)`` and call ``handler(channel, bytes)``; they differ in how pending messages are handled."""

from __future__ import annotations

import lcm
import nico_lcm

from nico._core import runtime

Bus = runtime.LcmBus | lcm.LCM


def dispatch_pending(bus: Bus) -> None:
    """Calls the handlers of every message already waiting on ``bus``; returns once none is left."""
    if isinstance(bus, runtime.LcmBus):
        while bus.handle(0):
            pass
    else:
        while bus.handle_timeout(0) > 0:
            pass


def wait(bus: Bus, seconds: float) -> None:
    """Handles one message on ``bus`` if one comes within ``seconds``."""
    if isinstance(bus, runtime.LcmBus):
        bus.handle(max(1, round(seconds * 1000)))
    else:
        bus.handle_timeout(max(1, round(seconds * 1000)))


def tick_message(utime: int) -> bytes:
    """A ``tick_t`` at ``utime`` [us]: one step of a lock-step node (NICO_TICK)."""
    msg = nico_lcm.tick_t()
    msg.utime = utime
    return msg.encode()
