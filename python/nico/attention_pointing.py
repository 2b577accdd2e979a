"""The robot's point in a joint-attention episode (§6.2: look back at the caregiver and point, blind, from the
learned forward model). The object, seen with the head at ``home`` (where the Fig. 6.5 frame of the objects
is defined), is moved into the frame the forward model was babbled in and pointed at by
``reaching.point_at``; the caregiver follows the arm, to the object the arm line passes closest to — so a
poor point sends the caregiver's gaze, and the learning sample, elsewhere.
"""

from __future__ import annotations

import functools

import numpy as np

from nico import control, reaching
from nico.caregiver import OBJECTS_MM
from nico.kinematics import ArmKinematics
from nico.learning import Rbfn


class RobotPointer:
    """Points at the joint-attention objects with a saved forward model; each object's point is computed
    once (it is deterministic: from the mid-range posture, blind)."""

    def __init__(self, model_path: str):
        self.net = Rbfn.load(model_path)
        self.arm = ArmKinematics("joint_attention", keyframe="babble")  # the frame babbling taught the model
        home = ArmKinematics("joint_attention", keyframe="home")
        self._model_from_home = self.arm.eye_from_world @ np.linalg.inv(home.eye_from_world)
        self.targets = {name: self._to_model_frame(p) for name, p in OBJECTS_MM.items()}
        self._points: dict[str, tuple[str, float]] = {}

    def _to_model_frame(self, point_mm: np.ndarray) -> np.ndarray:
        return self._model_from_home[:3, :3] @ point_mm + self._model_from_home[:3, 3]

    def point(self, name: str) -> tuple[str, float]:
        """Points at object ``name``: (the object the true arm line passes closest to, the angle [deg] between
        the arm line and the shoulder -> ``name`` line)."""
        if name not in self._points:
            theta = reaching.point_at(self.net, self.arm, self.targets[name]).theta
            shoulder, hand = self.arm.shoulder_mm(), self.arm(theta)
            angles = {o: control.pointing_angle(shoulder, hand, t) for o, t in self.targets.items()}
            self._points[name] = (min(angles, key=angles.get), angles[name])
        return self._points[name]


@functools.lru_cache(maxsize=4)
def pointer(model_path: str) -> RobotPointer:
    """One RobotPointer per model file and process (sweep workers each load their own)."""
    return RobotPointer(model_path)
