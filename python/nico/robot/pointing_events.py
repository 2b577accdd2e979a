"""Pointing events on LCM (``nico_lcm.pointing_event_t`` on ``NICO_POINTING``): the robot announces when a
point starts, completes and is retracted, and the joint-attention module times its head-pose sample from the
completion it receives (§6.3.1: the pose 2 s after pointing completes). In process the bus is ``memq://``, or
a lock-step robot's own bus; with a ``udpm://`` URL the same events reach a joint-attention module in another
process.
"""

from __future__ import annotations

import lcm
import nico_lcm
import numpy as np

from nico.robot.message_bus import Bus, dispatch_pending

CHANNEL = "NICO_POINTING"
START, COMPLETE, RETRACT = (
    nico_lcm.pointing_event_t.START,
    nico_lcm.pointing_event_t.COMPLETE,
    nico_lcm.pointing_event_t.RETRACT,
)


class PointingEvents:
    """Both ends of the pointing-event stream on one LCM bus (``bus``, else a new one at ``url``): ``publish``
    (the robot), ``completion_s`` (the joint-attention module, from what it received)."""

    def __init__(self, url: str = "memq://", bus: Bus | None = None):
        self.bus = bus if bus is not None else lcm.LCM(url)
        received: list[nico_lcm.pointing_event_t] = []
        self.received = received
        # The handler must not hold self: a cycle through an LCM subscription makes Python's garbage
        # collector free the LCM object in an order its binding does not survive (a segfault).
        self.bus.subscribe(CHANNEL, lambda _, data: received.append(nico_lcm.pointing_event_t.decode(data)))

    def publish(
        self, event: int, episode: int, object_name: str, target_mm: np.ndarray, time_s: float
    ) -> None:
        """One event at simulated time ``time_s``; the target in the eye frame [mm] (sent in m)."""
        msg = nico_lcm.pointing_event_t()
        msg.utime = int(round(time_s * 1e6))
        msg.event = event
        msg.episode = episode
        msg.object_name = object_name
        msg.target = [float(v) / 1000.0 for v in target_mm]
        self.bus.publish(CHANNEL, msg.encode())

    def completion_s(self, episode: int) -> float:
        """When the received stream says episode ``episode``'s point completed [s]; LookupError if not yet."""
        return self.completion_utime(episode) / 1e6

    def completion_utime(self, episode: int) -> int:
        """The same, as received [us]."""
        dispatch_pending(self.bus)
        for msg in reversed(self.received):
            if msg.episode == episode and msg.event == COMPLETE:
                return msg.utime
        raise LookupError(f"no pointing completion received for episode {episode}")
