"""The robot described by data: ``robot.toml`` beside its MJCF names which joint, site, camera, sensor and
keyframe plays which role (``models/nico/robot.toml`` is Nico's). The C++ core reads it
(``nico._core.body.RobotDescription``), so the simulator, the standalone binaries and this layer see one
description; ``sim.Simulator`` checks it against the scene's model and raises ``DescriptionError`` naming what
does not match.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from nico._core import body, sim
from nico.core.paths import models_dir

RobotDescription = body.RobotDescription
DescriptionError = body.DescriptionError


def nico_path() -> Path:
    """Nico's description, the robot every command runs by default."""
    return models_dir() / "nico" / "robot.toml"


#: Nico's description, read once.
NICO: body.RobotDescription = body.RobotDescription.load(str(nico_path()))


@cache
def load(path: str = "") -> body.RobotDescription:
    """A robot's description by the path of its robot.toml, checked against every scene it names; Nico's
    for "". Raises DescriptionError naming the file and the key for one that is missing or malformed, and
    every name its model lacks."""
    if not path:
        return NICO
    description = body.RobotDescription.load(str(Path(path).resolve()))
    for scene in description.scenes.values():
        sim.check_description(sim.World(scene), description)
    return description
