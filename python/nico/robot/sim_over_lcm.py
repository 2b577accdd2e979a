"""nico-sim in another process, from the client's side: the robot over LCM (``Robot.over_lcm``) in the
calibration nico-sim reports, and what only a simulator offers beyond the robot's own messages — its scene's
bodies moved (NICO_SCENE_COMMAND), stereo pairs of its newest state on request (NICO_STEREO_REQUEST, answered
on NICO_STEREO) and the true hand and shoulder for scoring (NICO_TRUTH_HAND, NICO_TRUTH_SHOULDER). nico-sim
runs with ``--calibrate --stereo-on-request --truth``. The same calls as ``SimSenses`` (nico.robot.sim_senses)
on the in-process simulator, so a skill runs unchanged on either."""

from __future__ import annotations

import time
from collections.abc import Callable

import lcm
import nico_lcm
import numpy as np

from nico._core import runtime, sim
from nico.core.robot_description import NICO, RobotDescription
from nico.robot.handle import Robot
from nico.robot.message_bus import dispatch_pending


class NoAnswerError(RuntimeError):
    """nico-sim did not answer in time (it is gone, late, or runs without the option the call needs)."""


def image_array(image: nico_lcm.image_t) -> np.ndarray:
    """An rgb8 image_t as a (height, width, 3) uint8 array; ValueError for another format or size."""
    if image.pixel_format != "rgb8" or image.row_stride != 3 * image.width:
        raise ValueError(f"image '{image.camera_name}': expected packed rgb8, got {image.pixel_format}")
    data = np.frombuffer(bytes(image.data), dtype=np.uint8)
    if data.size != image.height * image.row_stride:
        raise ValueError(f"image '{image.camera_name}': {data.size} bytes for {image.width}x{image.height}")
    return data.reshape(image.height, image.width, 3)


class SimOverLcm:
    """The simulated robot of a nico-sim at ``url``: ``robot`` is commanded and read over LCM; the other calls
    reach the simulator. Every robot tick waits until this client has the state the driver took, so that
    images, truth and stamps are of that state."""

    def __init__(
        self,
        url: str,
        description: RobotDescription = NICO,
        connect_timeout: float = 10.0,
        answer_timeout: float = 2.0,
    ):
        self.description, self.url = description, url
        self.answer_timeout = answer_timeout
        self.lc = lcm.LCM(url)
        self.utime = 0  #: the newest joint state's utime [us]: nico-sim's clock
        self._pair: nico_lcm.stereo_image_t | None = None
        #: the newest true positions by site (NICO_TRUTH_HAND, NICO_TRUTH_SHOULDER)
        self._truth: dict[str, nico_lcm.point3_t] = {}
        truth = {description.hand_site: runtime.TRUTH_HAND_CHANNEL}
        truth[description.shoulder_site] = runtime.TRUTH_SHOULDER_CHANNEL
        self._calibration: bytes | None = None
        self.lc.subscribe(runtime.JOINT_STATE_CHANNEL, self._on_state)
        self.lc.subscribe(runtime.STEREO_CHANNEL, self._on_pair)
        for site, channel in truth.items():
            self.lc.subscribe(channel, lambda _c, data, site=site: self._on_truth(site, data))
        self.lc.subscribe(runtime.JOINT_CALIBRATION_STATE_CHANNEL, self._on_calibration)
        self.robot = Robot.over_lcm(url, connect_timeout, answer_timeout, description)
        self._wait(lambda: self._calibration is not None, connect_timeout, "its calibration (--calibrate)")
        self.robot.calibration = runtime.calibration_from_message(self._calibration)
        self._synced = 0
        self.robot.tick_hooks.insert(0, self._sync)
        #: The model the simulator runs, for what does not change: joint ranges, the head's geometry.
        self.world = sim.World(description.scene("reach"))

    # ---- handlers -------------------------------------------------------------------------------------
    def _on_state(self, _channel: str, data: bytes) -> None:
        self.utime = max(self.utime, nico_lcm.joint_state_t.decode(data).utime)

    def _on_pair(self, _channel: str, data: bytes) -> None:
        self._pair = nico_lcm.stereo_image_t.decode(data)

    def _on_truth(self, site: str, data: bytes) -> None:
        self._truth[site] = nico_lcm.point3_t.decode(data)

    def _on_calibration(self, _channel: str, data: bytes) -> None:
        self._calibration = data

    def _wait(self, done: Callable[[], bool], seconds: float, what: str) -> None:
        end = time.monotonic() + seconds
        while not done():
            if time.monotonic() > end:
                raise NoAnswerError(f"nico-sim on {self.url}: no {what} within {seconds:g} s")
            self.lc.handle_timeout(10)

    def _sync(self) -> None:
        """After a robot tick: every message so far taken in, at least a state newer than the last tick's."""
        self._wait(lambda: self.utime > self._synced, self.answer_timeout, "joint state")
        dispatch_pending(self.lc)
        self._synced = self.utime

    # ---- the simulator ----------------------------------------------------------------------------------
    def stereo(self, width: int) -> tuple[np.ndarray, np.ndarray]:
        """The left and right peripheral images of the newest state, ``width`` wide (4:3)."""
        request = nico_lcm.stereo_request_t()
        request.utime, request.width, request.height = self.utime, width, width * 3 // 4
        self._pair = None
        self.lc.publish(runtime.STEREO_REQUEST_CHANNEL, request.encode())

        def answered() -> bool:
            return (
                self._pair is not None and self._pair.left.width == width and self._pair.utime >= self.utime
            )

        self._wait(answered, self.answer_timeout, f"stereo pair at {width} px (--stereo-on-request)")
        return image_array(self._pair.left), image_array(self._pair.right)

    def place(self, body: str, position_m: np.ndarray) -> None:
        """Moves the scene's mocap ``body`` to ``position_m`` [m, world], upright."""
        command = nico_lcm.scene_command_t()
        command.utime, command.body = self.utime, body
        command.position = [float(v) for v in position_m]
        command.quaternion = [1.0, 0.0, 0.0, 0.0]
        self.lc.publish(runtime.SCENE_COMMAND_CHANNEL, command.encode())

    def hand_m(self) -> np.ndarray:
        """The true hand now [m, world] (for scoring: what the robot cannot know)."""
        return self.site_m(self.description.hand_site)

    def site_m(self, site: str) -> np.ndarray:
        """A site's true position now [m, world]: the hand's or the shoulder's (nico-sim publishes those)."""
        if site not in (self.description.hand_site, self.description.shoulder_site):
            raise ValueError(f"nico-sim tells the truth of the hand and the shoulder only, not of '{site}'")

        def told() -> bool:
            return site in self._truth and self._truth[site].utime >= self.utime

        self._wait(told, self.answer_timeout, f"true position of '{site}' (--truth)")
        return np.asarray(self._truth[site].position, float)
