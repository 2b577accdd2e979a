"""Short MP4 clips (H.264, 10 fps) of a simulated robot, one frame per 10 Hz tick, from the scene's
third-person camera (the robot description's cameras.observer), rendered offscreen by nico's CameraRenderer.
A clip only observes: it renders the world as it is after each tick and changes nothing in the simulation."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import cv2
import imageio_ffmpeg
import numpy as np

from nico._core import sim
from nico.robot.handle import Robot

FPS = 10  #: one frame per control tick
WIDTH, HEIGHT = 320, 240  #: a panel of a clip (a resolution the renderer supports)


def still(robot: Robot, path: Path, width: int = 640, height: int = 480) -> Path:
    """A PNG of the robot in its scene now, from the observer camera."""
    camera = robot.description.observer_camera
    image = sim.CameraRenderer(robot.sim.world).render(camera, width, height, distorted=False)
    cv2.imwrite(str(path), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    return path


def label(image: np.ndarray, text: str) -> np.ndarray:
    """``text`` in the image's top left corner, white on a dark band (in place; returns the image)."""
    cv2.rectangle(image, (0, 0), (image.shape[1], 18), (0, 0, 0), -1)
    cv2.putText(image, text, (4, 13), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1, cv2.LINE_AA)
    return image


class Clip:
    """A clip of ``robot`` written to ``path`` while recording (``with Clip(...)``): the observer's view after
    every tick, at most ``seconds`` of it, with the image ``panel()`` returns (if given, WIDTH x HEIGHT RGB)
    on its left and ``caption()`` written on the view."""

    def __init__(
        self,
        robot: Robot,
        path: Path,
        seconds: float,
        panel: Callable[[], np.ndarray] | None = None,
        caption: Callable[[], str] | None = None,
    ):
        if robot.sim is None:
            raise ValueError("a clip needs a simulated robot")
        self.robot, self.path = robot, Path(path)
        self.max_frames = round(seconds * FPS)
        self.panel, self.caption = panel, caption
        self.renderer = sim.CameraRenderer(robot.sim.world)
        self.frames = 0
        self._writer = None

    def __enter__(self) -> Clip:
        width = WIDTH * (2 if self.panel else 1)
        self._writer = imageio_ffmpeg.write_frames(
            str(self.path),
            (width, HEIGHT),
            fps=FPS,
            codec="libx264",
            pix_fmt_out="yuv420p",  # what browsers decode
            quality=7,
            macro_block_size=16,
            output_params=["-movflags", "+faststart"],  # the index first: playable while loading
        )
        self._writer.send(None)
        self.capture()
        self.robot.tick_hooks.append(self.capture)
        return self

    def capture(self) -> None:
        """One frame of the robot now; ends the recording once the clip is full."""
        if self.frames >= self.max_frames:
            self._detach()
            return
        view = self.renderer.render(self.robot.description.observer_camera, WIDTH, HEIGHT, distorted=False)
        if self.caption:
            label(view, self.caption())
        frame = np.hstack([self.panel(), view]) if self.panel else view
        self._writer.send(np.ascontiguousarray(frame))
        self.frames += 1

    def _detach(self) -> None:
        if self.capture in self.robot.tick_hooks:
            self.robot.tick_hooks.remove(self.capture)

    def __exit__(self, *exc) -> None:
        self._detach()
        self._writer.close()
