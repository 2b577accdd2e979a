"""The simulated arm taped as the thesis taped Nico's (§5.2, Fig. 5.10): the upper and the lower arm each one
colour (``nico.core.arm_segments.TAPE_RGB``), so that the cameras can tell them apart."""

from __future__ import annotations

from nico._core import sim
from nico.core.arm_segments import TAPE_RGB
from nico.core.robot_description import NICO, RobotDescription


def tape_arm(world: sim.World, robot: RobotDescription = NICO) -> None:
    """Paints ``robot``'s upper_arm_geom and lower_arm_geom in ``world`` with their tape; a ValueError if its
    description names no segments."""
    segments = {"upper": robot.upper_arm_geom, "lower": robot.lower_arm_geom}
    missing = [name for name, geom in segments.items() if not geom]
    if missing:
        raise ValueError(
            f"{robot.path} names no {' or '.join(missing)} arm geom ([arm] upper_arm_geom, lower_arm_geom)"
        )
    for segment, geom in segments.items():
        world.set_geom_colour(geom, [*TAPE_RGB[segment], 1.0])
