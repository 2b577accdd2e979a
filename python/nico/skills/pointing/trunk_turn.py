"""Pointing with the trunk turned toward the target: the right arm alone cannot point far to the robot's left,
so the robot turns its waist until the target lies, in the forward model's frame, where babbling saw the hand,
and plans the point blind in the frame babbling took place in, turned with the trunk."""

from __future__ import annotations

import numpy as np

from nico.body.frames import BodyFrames, transform
from nico.body.kinematics import ArmKinematics
from nico.core.learning import Rbfn
from nico.skills.pointing.plan import point_at


def familiar_place(net: Rbfn) -> np.ndarray:
    """Where babbling saw the hand [mm, the model's frame]: the mean prediction at the RBFN's centres."""
    return net.predict(np.asarray(net.centers)).mean(axis=0)


def turned_point(
    net: Rbfn,
    arm: ArmKinematics,
    frames: BodyFrames,
    target_home_mm: np.ndarray,
    familiar_mm: np.ndarray,
    turn: bool = True,
    aim: bool = False,
) -> tuple[float, np.ndarray]:
    """The waist angle [rad] toward ``target_home_mm`` (the head at home, Fig. 6.5's frame; 0 without
    ``turn``) and the arm posture [deg] that points at it from there (``point_at``, blind: Eq. 5.9, or
    with ``aim`` the aimed shoulder steps)."""
    waist = frames.trunk_turn(target_home_mm, familiar_mm) if turn else 0.0
    target = transform(frames.model_from_home(waist), target_home_mm)
    return waist, point_at(net, arm, target, aim=aim).theta
