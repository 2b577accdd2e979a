"""The robot's point in a fast joint-attention episode (§6.2: look back at the caregiver and point, blind,
from the learned forward model), with the trunk turned toward the object (``skills.pointing.trunk_turn``);
the caregiver follows the arm, to the object the arm line passes closest to — so a poor point sends the
caregiver's gaze, and the learning sample, elsewhere.
"""

from __future__ import annotations

import functools

from nico.body.frames import WAIST, BodyFrames, transform
from nico.body.kinematics import ArmKinematics
from nico.core import control
from nico.core.learning import Rbfn
from nico.core.robot_description import NICO
from nico.skills.attention.caregiver import OBJECTS_MM
from nico.skills.pointing.trunk_turn import familiar_place, turned_point

SCENE = "joint_attention"


class RobotPointer:
    """Points at the joint-attention objects with a saved forward model; each object's point is computed
    once (it is deterministic: from the mid-range posture, blind)."""

    def __init__(self, model_path: str, trunk_turn: bool = True):
        self.net = Rbfn.load(model_path)
        self.frames = BodyFrames(SCENE)
        self.trunk_turn = trunk_turn
        self.familiar = familiar_place(self.net)
        self.arm = ArmKinematics(SCENE, keyframe=NICO.babble_keyframe)
        self._points: dict[str, tuple[str, float]] = {}

    def point(self, name: str) -> tuple[str, float]:
        """Points at object ``name``: (the object the true arm line passes closest to, the angle [deg] between
        the arm line and the shoulder -> ``name`` line)."""
        if name not in self._points:
            # aimed (beyond Eq. 5.9): nico develop, the product, is what points through a RobotPointer
            waist, theta = turned_point(
                self.net, self.arm, self.frames, OBJECTS_MM[name], self.familiar, self.trunk_turn, aim=True
            )
            # The exact arm with the trunk turned; its eye frame is the model's frame at that turn.
            arm = ArmKinematics(SCENE, posture={WAIST: waist}, keyframe=NICO.babble_keyframe)
            to_model = self.frames.model_from_home(waist)
            shoulder, hand = arm.shoulder_mm(), arm(theta)
            angles = {
                o: control.pointing_angle(shoulder, hand, transform(to_model, p))
                for o, p in OBJECTS_MM.items()
            }
            self._points[name] = (min(angles, key=angles.get), angles[name])
        return self._points[name]


@functools.lru_cache(maxsize=4)
def pointer(model_path: str) -> RobotPointer:
    """One RobotPointer per model file and process (sweep workers each load their own)."""
    return RobotPointer(model_path)
