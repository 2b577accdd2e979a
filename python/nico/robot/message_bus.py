"""The two LCM handles the project uses behind one pair of calls: the C++ core's ``runtime.LcmBus`` (a
lock-step robot's bus, ``LockstepDriver.bus``) and the ``lcm`` package's ``LCM`` (any URL). Both publish
``(channel, bytes)`` and call ``handler(channel, bytes)``; they differ in how pending messages are handled."""

from __future__ import annotations

import lcm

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
