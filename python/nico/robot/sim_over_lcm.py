"""nico-sim in another process, from the client's side: the robot over LCM (``Robot.over_lcm``) in the
calibration nico-sim reports, and what only a simulator offers beyond the robot's own messages — its scene's
bodies moved (NICO_SCENE_COMMAND), stereo pairs of its newest state on request (NICO_STEREO_REQUEST, answered
on NICO_STEREO) and the true hand and shoulder for scoring (NICO_TRUTH_HAND, NICO_TRUTH_SHOULDER). nico-sim
runs with ``--calibrate --images-on-request --truth``. The same calls as ``SimSenses`` (nico.robot.sim_senses)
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


class _Inbox:
    """The newest of what nico-sim publishes, as the handlers leave it (they hold this, not the client: a
    cycle through an LCM subscription can crash Python's garbage collector, see PointingEvents)."""

    def __init__(self, sites: dict[str, str]):
        self.utime = 0  # the newest joint state's [us]
        self.clocked = False  # its simulated time has come (NICO_SIM_CLOCK follows each state)
        self.sim_utime = 0  # [us of simulated time]
        self.pair: nico_lcm.stereo_image_t | None = None
        self.truth: dict[str, nico_lcm.point3_t] = {}  # site -> its newest true position
        self.calibration: bytes | None = None
        self.images = 0  # single-camera images nico-sim has answered with
        self.sites = sites  # channel -> site

    def subscribe(self, lc: lcm.LCM) -> None:
        def on_state(_c: str, data: bytes) -> None:
            self.utime, self.clocked = max(self.utime, nico_lcm.joint_state_t.decode(data).utime), False

        def on_clock(_c: str, data: bytes) -> None:
            self.sim_utime, self.clocked = nico_lcm.tick_t.decode(data).utime, True

        def on_pair(_c: str, data: bytes) -> None:
            self.pair = nico_lcm.stereo_image_t.decode(data)

        def on_truth(channel: str, data: bytes) -> None:
            self.truth[self.sites[channel]] = nico_lcm.point3_t.decode(data)

        def on_calibration(_c: str, data: bytes) -> None:
            self.calibration = data

        def on_image(_c: str, _data: bytes) -> None:
            self.images += 1

        lc.subscribe(runtime.JOINT_STATE_CHANNEL, on_state)
        lc.subscribe(runtime.SIM_CLOCK_CHANNEL, on_clock)
        lc.subscribe(runtime.STEREO_CHANNEL, on_pair)
        for channel in self.sites:
            lc.subscribe(channel, on_truth)
        lc.subscribe(runtime.JOINT_CALIBRATION_STATE_CHANNEL, on_calibration)
        lc.subscribe(runtime.CAMERA_CHANNEL, on_image)


class SimOverLcm:
    """The simulated robot of a nico-sim at ``url`` in its ``scene`` (a role): ``robot`` is commanded and read
    over LCM; the other calls reach the simulator. Every robot tick waits until this client has the state the
    driver took and its simulated time, so that images, truth and stamps are of that state."""

    def __init__(
        self,
        url: str,
        description: RobotDescription = NICO,
        scene: str = "reach",
        connect_timeout: float = 10.0,
        answer_timeout: float = 2.0,
    ):
        self.description, self.url = description, url
        self.answer_timeout = answer_timeout
        self.lc = lcm.LCM(url)
        sites = {runtime.TRUTH_HAND_CHANNEL: description.hand_site}
        sites[runtime.TRUTH_SHOULDER_CHANNEL] = description.shoulder_site
        inbox = self._inbox = _Inbox(sites)
        inbox.subscribe(self.lc)
        self.robot = Robot.over_lcm(url, connect_timeout, answer_timeout, description)
        self._wait(lambda: inbox.calibration is not None, connect_timeout, "its calibration (--calibrate)")
        self.robot.calibration = runtime.calibration_from_message(inbox.calibration)
        self._synced = 0
        self.robot.tick_hooks.insert(0, self._sync)
        #: The model the simulator runs, for what does not change: joint ranges, the head's geometry.
        self.world = sim.World(description.scene(scene))

    def posed_world(self) -> sim.World:
        """``world`` at the robot's measured joint angles, for the geometry that depends on them (the eyes in
        the head)."""
        positions = np.asarray(self.world.joint_positions)
        for name, value in zip(self.robot.joint_names, self.robot.joint_positions(), strict=True):
            positions[self.world.joint_index(name)] = value
        self.world.joint_positions = positions
        self.world.forward_kinematics()
        return self.world

    @property
    def utime(self) -> int:
        """The newest joint state's utime [us]: nico-sim's real-time clock, which messages are stamped by."""
        return self._inbox.utime

    @property
    def sim_utime(self) -> int:
        """The simulated time of that state [us since power-on] (NICO_SIM_CLOCK): unlike ``utime`` it does not
        run on while nico-sim renders."""
        return self._inbox.sim_utime

    @property
    def sim_time(self) -> float:
        """The same [s]."""
        return self._inbox.sim_utime / 1e6

    def _wait(self, done: Callable[[], bool], seconds: float, what: str) -> None:
        end = time.monotonic() + seconds
        while not done():
            if time.monotonic() > end:
                raise NoAnswerError(f"nico-sim on {self.url}: no {what} within {seconds:g} s")
            self.lc.handle_timeout(10)

    def _sync(self) -> None:
        """After a robot tick: every message so far taken in, at least a state newer than the last tick's and
        its simulated time."""
        inbox, synced = self._inbox, self._synced
        self._wait(lambda: inbox.utime > synced and inbox.clocked, self.answer_timeout, "joint state")
        dispatch_pending(self.lc)
        self._synced = inbox.utime

    # ---- the simulator ----------------------------------------------------------------------------------
    def stereo(self, width: int) -> tuple[np.ndarray, np.ndarray]:
        """The left and right peripheral images of the newest state, ``width`` wide (4:3)."""
        request = nico_lcm.stereo_request_t()
        request.utime, request.width, request.height = self.utime, width, width * 3 // 4
        inbox = self._inbox
        inbox.pair = None
        self.lc.publish(runtime.STEREO_REQUEST_CHANNEL, request.encode())

        def answered() -> bool:
            pair = inbox.pair
            return pair is not None and pair.left.width == width and pair.utime >= inbox.utime

        self._wait(answered, self.answer_timeout, f"stereo pair at {width} px (--images-on-request)")
        return image_array(inbox.pair.left), image_array(inbox.pair.right)

    def request_image(self, camera: str, width: int, utime: int) -> None:
        """Asks for ``camera``'s image of the newest state, ``width`` wide (4:3), stamped ``utime``; it comes
        on NICO_CAMERA to whoever listens (the head-pose node). Returns once nico-sim has sent it: a burst of
        requests would queue the commands behind them until they are too old to obey."""
        request = nico_lcm.camera_request_t()
        request.utime, request.camera, request.width, request.height = utime, camera, width, width * 3 // 4
        inbox = self._inbox
        answered = inbox.images + 1
        self.lc.publish(runtime.CAMERA_REQUEST_CHANNEL, request.encode())
        self._wait(
            lambda: inbox.images >= answered, self.answer_timeout, f"{camera} image (--images-on-request)"
        )

    def place(self, body: str, position_m: np.ndarray, quaternion=(1.0, 0.0, 0.0, 0.0)) -> None:
        """Moves the scene's mocap ``body`` to ``position_m`` [m, world], at ``quaternion`` (w, x, y, z;
        default upright)."""
        command = nico_lcm.scene_command_t()
        # stamped now: nico-sim judges a command's age by the wall clock, and frames rendered since the newest
        # state (its clock standing still meanwhile) can leave that state's stamp too old
        command.utime, command.body = runtime.now_utime(), body
        command.position = [float(v) for v in position_m]
        command.quaternion = [float(v) for v in quaternion]
        self.lc.publish(runtime.SCENE_COMMAND_CHANNEL, command.encode())

    def hand_m(self) -> np.ndarray:
        """The true hand now [m, world] (for scoring: what the robot cannot know)."""
        return self.site_m(self.description.hand_site)

    def site_m(self, site: str) -> np.ndarray:
        """A site's true position now [m, world]: the hand's or the shoulder's (nico-sim publishes those)."""
        if site not in (self.description.hand_site, self.description.shoulder_site):
            raise ValueError(f"nico-sim tells the truth of the hand and the shoulder only, not of '{site}'")
        truth, inbox = self._inbox.truth, self._inbox

        def told() -> bool:
            return site in truth and truth[site].utime >= inbox.utime

        self._wait(told, self.answer_timeout, f"true position of '{site}' (--truth)")
        return np.asarray(truth[site].position, float)
