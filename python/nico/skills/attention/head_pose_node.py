"""The head-pose node: the caregiver's head pose estimated in each foveal frame, published as ``head_pose_t``
on ``NICO_HEAD_POSE`` (``head_pose_stream``) stamped with the frame's time on the robot's clock.

In process (``HeadPoseNode``) it renders the frames itself. As a process of its own (``python -m
nico.skills.attention.head_pose_node --lcm-url URL``) it estimates the frames nico-sim renders on request
(image_t on NICO_CAMERA, ``nico-sim --images-on-request``), with the camera where the robot's body model puts
it at the newest joint state received before the frame (nico-sim publishes a tick's state before the frames
asked for after it); SIGINT or SIGTERM ends it, with a report (``--json``: one JSON line).
"""

from __future__ import annotations

import argparse
import json
import signal
import time

import lcm
import nico_lcm
import numpy as np

from nico._core import runtime
from nico._core.vision import HeadPose
from nico.body.frames import BodyFrames
from nico.core import vision
from nico.robot.message_bus import Bus
from nico.robot.sim_over_lcm import image_array
from nico.skills.attention import head_pose_stream
from nico.skills.attention.head_pose import CAMERA, HeadPoseCamera

SCENE = "joint_attention"


class HeadPoseNode:
    """Estimates the head pose in each foveal frame of ``camera`` and publishes it on ``bus``."""

    def __init__(self, camera: HeadPoseCamera, bus: Bus):
        self.camera = camera
        self.bus = bus

    def frame(self, utime: int, camera_pose: np.ndarray) -> HeadPose:
        """The frame the camera sees now, taken at ``utime`` [us] with the camera at ``camera_pose``
        (camera -> world, 4x4 [m]): its estimate, published and returned (``estimate``)."""
        return self.estimate(self.camera.render(), utime, camera_pose)

    def estimate(self, image: np.ndarray, utime: int, camera_pose: np.ndarray) -> HeadPose:
        """The head pose in ``image``, taken at ``utime`` with the camera at ``camera_pose``: published
        (invalid if the features were not all found) and returned."""
        pose = self.camera.estimate(image, camera_pose)
        head_pose_stream.publish(self.bus, utime, np.asarray(pose.direction) if pose.found else None)
        return pose


class _Frames:
    """The node's process side: the newest joint state, and each foveal frame estimated as it comes (the
    handlers hold this, not the LCM object)."""

    def __init__(self, node: HeadPoseNode, frames: BodyFrames):
        self.node, self.body = node, frames
        self.joints: tuple[list[str], np.ndarray] | None = None
        self.estimated = self.found = self.rejected = 0
        self.last_error = ""

    def on_state(self, _channel: str, data: bytes) -> None:
        state = nico_lcm.joint_state_t.decode(data)
        if state.calibrated:
            self.joints = (list(state.name), np.asarray(state.position, float))

    def on_image(self, _channel: str, data: bytes) -> None:
        try:
            image = nico_lcm.image_t.decode(data)
            if image.camera_name != CAMERA:
                return
            if self.joints is None:
                raise ValueError("a frame before any calibrated joint state")
            camera = self.body.camera_pose_at(CAMERA, *self.joints)
            pose = self.node.estimate(image_array(image), image.utime, camera)
            self.estimated += 1
            self.found += bool(pose.found)
        except ValueError as error:
            self.rejected += 1
            self.last_error = str(error)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        prog="python -m nico.skills.attention.head_pose_node", description=__doc__.split("\n\n")[0]
    )
    parser.add_argument("--lcm-url", default="", help="the LCM URL (default: LCM's)")
    parser.add_argument("--width", type=int, default=320, help="the foveal frames' width [px] (4:3)")
    parser.add_argument("--json", action="store_true", help="print one JSON line of counters at the end")
    args = parser.parse_args(argv)
    lc = lcm.LCM(args.lcm_url)
    camera = HeadPoseCamera(args.width, vision.height_of(args.width), SCENE)
    frames = _Frames(HeadPoseNode(camera, lc), BodyFrames(SCENE))
    lc.subscribe(runtime.JOINT_STATE_CHANNEL, frames.on_state)
    lc.subscribe(runtime.CAMERA_CHANNEL, frames.on_image)
    stop: list[int] = []
    for number in (signal.SIGINT, signal.SIGTERM):
        signal.signal(number, lambda n, _frame: stop.append(n))
    print(f"head-pose node: {CAMERA} at {args.width} px, on '{args.lcm_url or 'default'}'", flush=True)
    while not stop:
        try:
            lc.handle_timeout(100)
        except OSError:  # the wait interrupted by a signal, whose handler runs by the time the sleep ends
            time.sleep(0.01)
            if not stop:
                raise
    report = {"node": "head-pose", "frames": frames.estimated, "found": frames.found}
    report |= {"rejected": frames.rejected, "last_error": frames.last_error}
    print(json.dumps(report) if args.json else f"head-pose node: {report}", flush=True)


if __name__ == "__main__":
    main()
