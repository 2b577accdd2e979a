"""The caregiver's head pose on LCM (``nico_lcm.head_pose_t`` on ``NICO_HEAD_POSE``): the head-pose node
publishes each foveal frame's estimate stamped with the frame's time, and the joint-attention learner takes
the head's trajectory from what it receives."""

from __future__ import annotations

import time

import nico_lcm
import numpy as np

from nico.robot.message_bus import Bus, dispatch_pending, wait

CHANNEL = "NICO_HEAD_POSE"


def publish(bus: Bus, utime: int, direction: np.ndarray | None) -> None:
    """One frame's estimate: the facing direction in the eye frame, or None if the face was not found."""
    msg = nico_lcm.head_pose_t()
    msg.utime, msg.valid = int(utime), direction is not None
    msg.direction = [0.0, 0.0, 0.0] if direction is None else [float(v) for v in direction]
    msg.position, msg.confidence = [0.0, 0.0, 0.0], 1.0 if direction is not None else 0.0
    bus.publish(CHANNEL, msg.encode())


class HeadPoseStream:
    """The head poses received on ``bus`` since ``clear``: (utime [us], facing direction or None)."""

    def __init__(self, bus: Bus):
        self.bus = bus
        received: list[tuple[int, np.ndarray | None]] = []
        self.received = received

        def take(_: str, data: bytes) -> None:  # holds no reference to self (see PointingEvents)
            msg = nico_lcm.head_pose_t.decode(data)
            received.append((msg.utime, np.array(msg.direction) if msg.valid else None))

        bus.subscribe(CHANNEL, take)

    def clear(self) -> None:
        dispatch_pending(self.bus)
        self.received.clear()

    def take(self, count: int = 0, timeout_s: float = 5.0) -> list[tuple[int, np.ndarray | None]]:
        """Every pose received since ``clear`` (after handling the pending ones), in arrival order; first,
        until ``count`` have come: TimeoutError if they do not within ``timeout_s``."""
        dispatch_pending(self.bus)
        end = time.monotonic() + timeout_s
        while len(self.received) < count:
            if time.monotonic() > end:
                raise TimeoutError(f"{CHANNEL}: {len(self.received)} of {count} head poses came")
            wait(self.bus, 0.01)
        return list(self.received)
