"""The short clips of a run (``--video``): babbling, a blind and a feedback reach, pointing at an out-of-reach
target and one joint-attention episode, each an MP4 (nico.robot.video) listed with its caption in the folder's
videos.json, which the report reads. The reaching, pointing and attention clips run on a robot of their
own (powered on with the run's seed), so recording them leaves the measured episodes untouched; babbling is
recorded as it is measured (a clip only observes)."""

from __future__ import annotations

import contextlib
import dataclasses
import json
from pathlib import Path

import cv2
import numpy as np

from nico.core.learning import Rbfn
from nico.experiments import robot_reach
from nico.robot.handle import Robot
from nico.robot.video import FPS, HEIGHT, WIDTH, Clip, label
from nico.skills.attention import embodied
from nico.skills.attention.caregiver import SUBJECTS, Caregiver
from nico.skills.attention.head_pose import CAMERA as FACE_CAMERA
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, point_on_robot

MANIFEST = "videos.json"
#: nico develop's still of the robot in its scene (the top of its report), rendered as babbling starts.
STILL = "robot.png"
#: Per clip: its file's stem, the seconds it may last at most, its caption.
CLIPS = {
    "babbling": (
        5.0,
        "Motor babbling: the arm moves to random postures while the cameras look for the green hand ball.",
    ),
    "blind_reach": (
        10.0,
        "A blind reach toward the red target ball, seen once with the arm out of view: ITGA on the forward "
        "model alone, 10 mm steps, then 5 mm steps within 50 mm.",
    ),
    "feedback_reach": (
        10.0,
        "The same target reached as §4.3 does: blind until the model puts the hand within 50 mm, then 5 mm "
        "steps with the hand seen at 640x480.",
    ),
    "pointing": (
        15.0,
        "Pointing at an out-of-reach target: ITGA steps that turn into shoulder-only steps aimed along the "
        "shoulder-target line.",
    ),
    "joint_attention": (
        15.0,
        "One joint-attention learning episode. Left: the robot's foveal view of its caregiver, with her head "
        "direction as estimated from the image (yellow) and the true one (thin white). Right: the scene.",
    ),
}


@dataclasses.dataclass
class Recorded:
    file: str  #: relative to the folder of videos.json
    caption: str
    frames: int
    seconds: float


def read_manifest(folder: Path) -> list[Recorded]:
    path = Path(folder) / MANIFEST
    return [Recorded(**r) for r in json.loads(path.read_text())] if path.is_file() else []


class Videos:
    """The clips a command records into ``folder`` (none unless ``enabled``)."""

    def __init__(self, folder: Path, enabled: bool = True):
        self.folder, self.enabled = Path(folder), enabled

    @contextlib.contextmanager
    def clip(self, name: str, robot: Robot, panel=None):
        """Records ``robot``'s ticks into <folder>/<name>.mp4 while inside, then lists it in videos.json."""
        if not self.enabled:
            yield None
            return
        seconds, caption = CLIPS[name]
        self.folder.mkdir(parents=True, exist_ok=True)
        with Clip(robot, self.folder / f"{name}.mp4", seconds, panel) as clip:
            yield clip
        entries = [r for r in read_manifest(self.folder) if r.file != f"{name}.mp4"]
        entries.append(Recorded(f"{name}.mp4", caption, clip.frames, clip.frames / FPS))
        (self.folder / MANIFEST).write_text(json.dumps([dataclasses.asdict(r) for r in entries], indent=1))


def reaching(videos: Videos, babbling: BabbleConfig, net: Rbfn, config: RobotReachConfig, seed: int) -> None:
    """A blind and a feedback reach to one reachable target (robot_reach.targets), on a robot of their own."""
    if not videos.enabled:
        return
    robot = ready_robot(babbling)
    target = robot_reach.targets(1, seed, robot.description)
    shown = dataclasses.replace(config, remove_seen_target=False)  # the clip shows the target all along
    for name, feedback in (("blind_reach", False), ("feedback_reach", True)):
        reacher = RobotReacher(robot, net, dataclasses.replace(shown, feedback=feedback))
        with videos.clip(name, robot):
            robot_reach.reaches(reacher, target)


def pointing(videos: Videos, babbling: BabbleConfig, net: Rbfn, config: RobotReachConfig, seed: int) -> None:
    """Pointing at one out-of-reach target it sees, on a robot of its own."""
    if not videos.enabled:
        return
    reacher = RobotReacher(ready_robot(babbling), net, dataclasses.replace(config, remove_seen_target=False))
    with videos.clip("pointing", reacher.robot):
        point_on_robot(reacher, 1, np.random.default_rng(seed))


def joint_attention(
    videos: Videos,
    net: Rbfn,
    seed: int,
    subject: str = "dan",
    attention=None,
    config: embodied.EmbodiedConfig | None = None,
) -> None:
    """One learning episode with ``subject`` on a robot of its own, the foveal view beside the scene."""
    if not videos.enabled:
        return
    robot = embodied.EmbodiedRobot(net, attention, config, seed)
    with videos.clip("joint_attention", robot.robot, lambda: foveal_panel(robot)):
        robot.learning_episode(Caregiver(SUBJECTS[subject], seed), np.random.default_rng(seed + 10_000))


def foveal_panel(robot: embodied.EmbodiedRobot) -> np.ndarray:
    """The foveal camera's image now, with the caregiver's head direction drawn from her head's centre: as the
    robot last estimated it (yellow) and the truth (thin white)."""
    camera = robot.camera
    image = camera.render(WIDTH, HEIGHT)
    world_from_eye = camera.eye_from_world[:3, :3].T  # a rotation scaled by m -> mm: directions only
    start = camera.head_position
    for direction, colour, thickness in (
        (camera.true_direction(), (255, 255, 255), 1),
        (robot.head_estimate, (255, 220, 0), 2),
    ):
        if direction is None:
            continue
        towards = world_from_eye @ direction
        ends = [
            camera.renderer.project(FACE_CAMERA, p, WIDTH, HEIGHT)
            for p in (start, start + 0.25 * towards / np.linalg.norm(towards))
        ]
        if all(e is not None for e in ends):
            a, b = (tuple(int(round(c)) for c in e) for e in ends)
            cv2.arrowedLine(image, a, b, colour, thickness, cv2.LINE_AA, tipLength=0.15)
    return label(image, "foveal view: head direction estimated / true")
