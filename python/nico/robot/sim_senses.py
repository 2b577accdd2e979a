"""What a skill needs of a simulated world beyond the robot's own motors and encoders, for the in-process
simulator: its cameras rendered, its scene's bodies moved, and the truth it scores by. ``SimOverLcm``
(nico.robot.sim_over_lcm) makes the same calls of a nico-sim in another process."""

from __future__ import annotations

import numpy as np

from nico._core import sim
from nico.core import vision
from nico.robot.handle import Robot


class SimSenses:
    """The cameras, scene and truth of ``robot``'s in-process simulator."""

    def __init__(self, robot: Robot):
        if robot.sim is None:
            raise ValueError("SimSenses needs a simulated robot in this process")
        self.robot, self.description, self.world = robot, robot.description, robot.sim.world
        self.renderer = sim.CameraRenderer(robot.sim.world)

    def stereo(self, width: int) -> tuple[np.ndarray, np.ndarray]:
        """The left and right peripheral images now, ``width`` wide (4:3)."""
        cameras = (self.description.left_camera, self.description.right_camera)
        left, right = (self.renderer.render(c, width, vision.height_of(width)) for c in cameras)
        return left, right

    def posed_world(self) -> sim.World:
        """The simulator's world, at the robot's joint angles as they are."""
        return self.world

    @property
    def sim_time(self) -> float:
        """The simulated time [s]."""
        return self.robot.sim.time

    @property
    def sim_utime(self) -> int:
        """The robot's clock now [us] (Robot.utime): the simulated time, as its messages are stamped."""
        return self.robot.utime

    def place(self, body: str, position_m: np.ndarray, quaternion: np.ndarray | None = None) -> None:
        """Moves the scene's mocap ``body`` to ``position_m`` [m, world], at ``quaternion`` (w, x, y, z) if
        given."""
        position = np.asarray(position_m, float)
        if quaternion is None:
            self.robot.sim.scene.set_position(body, position)
        else:
            self.robot.sim.scene.set_pose(body, position, np.asarray(quaternion, float))

    def hand_m(self) -> np.ndarray:
        """The true hand now [m, world]."""
        return np.asarray(self.robot.sim.truth.hand())

    def site_m(self, site: str) -> np.ndarray:
        """A site of the robot's body now [m, world]."""
        return np.asarray(self.robot.sim.truth.site_position(site))
