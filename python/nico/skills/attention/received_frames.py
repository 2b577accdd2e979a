"""What the embodied joint-attention learner receives: the caregiver's head poses on ``NICO_HEAD_POSE`` (the
head-pose node's, ``head_pose_stream``) and the pointing events on ``NICO_POINTING``, on one bus; an
episode's frames timed from the pointing completion received."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from nico.robot.pointing_events import PointingEvents
from nico.skills.attention.caregiver import REFERENCE_POSE
from nico.skills.attention.head_pose_stream import HeadPoseStream


class ReceivedFrames:
    """The frames received on the bus of ``events`` since the last take: their stamps and head directions,
    a frame whose face was not found holding the last direction received (the reference pose before any).
    ``on_pose(utime, direction or None)`` sees each frame's estimate as it is taken."""

    def __init__(
        self,
        events: PointingEvents,
        on_pose: Callable[[int, np.ndarray | None], None] = lambda utime, direction: None,
    ):
        self.events, self.on_pose = events, on_pose
        self.poses = HeadPoseStream(events.bus)
        self._held = REFERENCE_POSE

    def since_completion(self, episode: int, frames: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """The frames' times since the completion received of episode ``episode``'s point [s], and their head
        directions; ``frames``: wait until that many have come (a head-pose node of another process)."""
        utimes, head = self._take(frames)
        return (utimes - self.events.completion_utime(episode)) / 1e6, head

    def since_first(self, frames: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """The frames' times since the first of them [s], and their head directions (``frames``: as above)."""
        utimes, head = self._take(frames)
        return (utimes - utimes[0]) / 1e6, head

    def _take(self, frames: int) -> tuple[np.ndarray, np.ndarray]:
        received = self.poses.take(frames)
        self.poses.clear()
        head = []
        for utime, direction in received:
            self.on_pose(utime, direction)
            if direction is not None:
                self._held = direction
            head.append(self._held)
        return np.array([utime for utime, _ in received], dtype=np.int64), np.array(head)
