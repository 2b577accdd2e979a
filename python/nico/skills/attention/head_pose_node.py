"""The head-pose node: the caregiver's head pose estimated in each rendered foveal frame, published as
``head_pose_t`` on ``NICO_HEAD_POSE`` (``head_pose_stream``) stamped with the frame's time on the robot's
clock."""

from __future__ import annotations

import numpy as np

from nico._core.vision import HeadPose
from nico.robot.message_bus import Bus
from nico.skills.attention import head_pose_stream
from nico.skills.attention.head_pose import HeadPoseCamera


class HeadPoseNode:
    """Estimates the head pose in each foveal frame of ``camera`` and publishes it on ``bus``."""

    def __init__(self, camera: HeadPoseCamera, bus: Bus):
        self.camera = camera
        self.bus = bus

    def frame(self, utime: int, camera_pose: np.ndarray) -> HeadPose:
        """The frame the camera sees now, taken at ``utime`` [us] with the camera at ``camera_pose``
        (camera -> world, 4x4 [m]): its estimate, published (invalid if the features were not all found) and
        returned."""
        pose = self.camera.estimate(camera_pose=camera_pose)
        head_pose_stream.publish(self.bus, utime, np.asarray(pose.direction) if pose.found else None)
        return pose
