"""Pointing that stops when the robot *sees* its lower arm aligned with the target: the thesis's conjecture of
how adult-like pointing arises (§5.2, after Fig. 5.10). Pointing keeps the hand in view, so the robot sees
mostly its lower arm; an infant rewarded for pointing may come to stop "as soon as the lower arm is already
aligned with the desired object", which can happen while the elbow is still bent.

The lower arm is the taped segment (``nico.core.arm_segments``). In each image of the stereo pair its axis,
directed towards the hand ball the stereo pipeline locates, is compared with the line from it to the
target's image; the lower arm is aligned when it points at the target in both images.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence

import numpy as np

from nico.core import arm_segments, vision

StereoPair = tuple[np.ndarray, np.ndarray]
TOLERANCE_DEG = 3.0  #: the seen lower arm this close to the line to the target in both images is aligned


class SeenForearm:
    """The angle between the lower arm the robot sees and the line from it to a target. ``see`` gives the
    stereo pair (left, right; RGB uint8) at a posture θ [deg]; ``rig`` is the pair's cameras."""

    def __init__(self, rig: vision.StereoRig, see: Callable[[np.ndarray], StereoPair]):
        self.rig, self.see = rig, see
        self.hand = vision.ball_pipeline(rig)

    def _ideal_pixels(self, point_mm: np.ndarray) -> tuple[np.ndarray | None, np.ndarray | None]:
        rig = self.rig
        return rig.left.project_ideal(point_mm), rig.right.project_ideal(rig.to_right(point_mm))

    def angles_deg(self, pair: StereoPair, target_mm: np.ndarray) -> tuple[float, float] | None:
        """(left, right): in each image the angle between the lower arm, directed towards the hand, and the
        line from it to the target; None if the lower arm or the hand is not seen in both."""
        hand = self.hand.locate(*pair, "hand_ball")
        if not hand.visible:
            return None
        lower = arm_segments.TAPE_RGB["lower"]
        cameras = (self.rig.left, self.rig.right)
        axes = [
            arm_segments.image_axis(c, arm_segments.colour_mask(i, lower))
            for c, i in zip(cameras, pair, strict=True)
        ]
        hands, targets = self._ideal_pixels(np.asarray(hand.position_mm)), self._ideal_pixels(target_mm)
        if any(x is None for x in (*axes, *hands, *targets)):
            return None
        left, right = (
            arm_segments.angle_to_deg(a, h, t) for a, h, t in zip(axes, hands, targets, strict=True)
        )
        return left, right

    def angle_deg(self, theta_deg: np.ndarray, target_mm: np.ndarray) -> float | None:
        """At posture θ: the larger of the two images' angles (see ``angles_deg``), or None if not seen."""
        angles = self.angles_deg(self.see(np.asarray(theta_deg, dtype=float)), np.asarray(target_mm, float))
        return None if angles is None else max(angles)


@dataclasses.dataclass
class SeenStop:
    theta: np.ndarray  #: where the movement stops [deg]: the first aligned posture, else the path's end
    step: int  #: its index in the path
    aligned: bool  #: the seen lower arm came within the tolerance (else the movement ran to its end)
    seen_angle_deg: float | None  #: the seen angle there (None: the lower arm or the hand not seen)
    seen_postures: int  #: of the step + 1 postures looked at, those at which the lower arm and hand were seen


def stop_when_aligned(
    path_deg: Sequence[np.ndarray],
    target_mm: np.ndarray,
    seen: SeenForearm,
    tolerance_deg: float = TOLERANCE_DEG,
) -> SeenStop:
    """A pointing movement along ``path_deg`` (its postures in order) stopped at the first posture where the
    seen lower arm lies within ``tolerance_deg`` of the line to the target in both images. The robot looks at
    every posture the movement passes; a movement whose steps do not depend on what is seen (blind pointing)
    stopped at step k is the path's first k + 1 postures."""
    target = np.asarray(target_mm, dtype=float)
    if not np.all(np.isfinite(target)):
        raise ValueError("stop_when_aligned: the target must be finite")
    if len(path_deg) == 0:
        raise ValueError("stop_when_aligned: the path is empty")
    angle, seen_postures = None, 0
    for step, theta in enumerate(path_deg):
        angle = seen.angle_deg(theta, target)
        seen_postures += angle is not None
        if angle is not None and angle < tolerance_deg:
            return SeenStop(np.asarray(theta, dtype=float), step, True, angle, seen_postures)
    return SeenStop(np.asarray(path_deg[-1], dtype=float), len(path_deg) - 1, False, angle, seen_postures)
