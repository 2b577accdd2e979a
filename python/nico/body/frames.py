"""The robot's model of its own body: the scene's kinematics evaluated at joint angles the robot knows (its
encoders, its own commands), never the simulator's state. It says where the eyes are at the neck's angles and
where the frame the forward model was babbled in has gone when the trunk turns.

Frames are the eye frames of ``nico.body.kinematics`` [mm]; ``home`` is the Fig. 6.5 frame (the head upright),
``model`` the eye frame of the babbling posture, which the forward model maps arm angles into. Both are fixed
to the trunk: turning the waist carries the shoulders, the arms and the head with it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from nico._core import sim
from nico.body.kinematics import eye_from_world
from nico.core.paths import scene_path
from nico.core.robot_description import NICO

WAIST = NICO.trunk_joint


def transform(frame: np.ndarray, point: np.ndarray) -> np.ndarray:
    return frame[:3, :3] @ np.asarray(point, float) + frame[:3, 3]


class BodyFrames:
    def __init__(
        self,
        scene: str,
        model_keyframe: str = NICO.babble_keyframe,
        home_keyframe: str = NICO.power_on_keyframe,
    ):
        self.world = sim.World(str(scene_path(scene)))
        self.model_keyframe = model_keyframe
        self.world.reset_to_keyframe(home_keyframe)
        self.world.forward_kinematics()
        self.home_from_world = eye_from_world(self.world)
        infos = {j.name: j for j in self.world.joints}
        self.waist_range = (infos[WAIST].range_min, infos[WAIST].range_max)
        self._model_from_home: dict[float, np.ndarray] = {}

    def eye_from_world_at(self, names: Sequence[str], positions: Sequence[float]) -> np.ndarray:
        """World -> eye frame with the joints at ``positions`` [rad] (the rest as they were last set)."""
        q = self.world.joint_positions.copy()
        for name, value in zip(names, positions, strict=True):
            q[self.world.joint_index(name)] = value
        self.world.joint_positions = q
        self.world.forward_kinematics()
        return eye_from_world(self.world)

    def camera_pose_at(self, camera: str, names: Sequence[str], positions: Sequence[float]) -> np.ndarray:
        """Camera -> world (4x4 [m]) with the joints at ``positions`` [rad]."""
        self.eye_from_world_at(names, positions)
        return np.asarray(self.world.camera_pose(camera))

    def home_from_eye_at(self, names: Sequence[str], positions: Sequence[float]) -> np.ndarray:
        """Eye frame at those angles -> the Fig. 6.5 frame."""
        return self.home_from_world @ np.linalg.inv(self.eye_from_world_at(names, positions))

    def model_from_home(self, waist_rad: float) -> np.ndarray:
        """The Fig. 6.5 frame -> the forward model's frame with the waist turned by ``waist_rad``."""
        key = round(float(waist_rad), 6)
        if key not in self._model_from_home:
            self.world.reset_to_keyframe(self.model_keyframe)
            model = self.eye_from_world_at([WAIST], [key])
            self._model_from_home[key] = model @ np.linalg.inv(self.home_from_world)
        return self._model_from_home[key]

    def trunk_turn(self, target_home_mm: np.ndarray, familiar_mm: np.ndarray, step_deg: float = 5.0) -> float:
        """The waist angle [rad] that puts the target, seen from the model's frame, closest in direction to
        ``familiar_mm`` (where babbling saw the hand): an infant turns toward what it points at until the
        object is where its hand usually is."""
        familiar = np.asarray(familiar_mm, float) / np.linalg.norm(familiar_mm)
        low, high = np.degrees(self.waist_range)
        best, best_cos = 0.0, -2.0
        for w in np.radians(np.arange(np.ceil(low / step_deg), np.floor(high / step_deg) + 1) * step_deg):
            t = transform(self.model_from_home(w), target_home_mm)
            cos = float(t @ familiar / np.linalg.norm(t))
            if cos > best_cos:
                best, best_cos = float(w), cos
        return best
