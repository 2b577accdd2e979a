"""What the embodied joint-attention learner receives: the caregiver's head poses on ``NICO_HEAD_POSE`` (the
head-pose node's, ``head_pose_stream``) and the pointing events on ``NICO_POINTING``, on one bus; an
episode's frames timed from the pointing completion received."""

from __future__ import annotations

import numpy as np

from nico.robot.pointing_events import PointingEvents
from nico.skills.attention.caregiver import REFERENCE_POSE
from nico.skills.attention.head_pose_stream import HeadPoseStream


class ReceivedFrames:
    """The frames received on the bus of ``events`` since the last take: their stamps and head directions,
    a frame whose face was not found holding the last direction received (the reference pose before any)."""

    def __init__(self, events: PointingEvents):
        self.events = events
        self.poses = HeadPoseStream(events.bus)
        self._held = REFERENCE_POSE

    def since_completion(self, episode: int) -> tuple[np.ndarray, np.ndarray]:
        """The frames' times since the completion received of episode ``episode``'s point [s], and their head
        directions."""
        utimes, head = self._take()
        return (utimes - self.events.completion_utime(episode)) / 1e6, head

    def since_first(self) -> tuple[np.ndarray, np.ndarray]:
        """The frames' times since the first of them [s], and their head directions."""
        utimes, head = self._take()
        return (utimes - utimes[0]) / 1e6, head

    def _take(self) -> tuple[np.ndarray, np.ndarray]:
        received = self.poses.take()
        self.poses.clear()
        head = []
        for _, direction in received:
            if direction is not None:
                self._held = direction
            head.append(self._held)
        return np.array([utime for utime, _ in received], dtype=np.int64), np.array(head)
