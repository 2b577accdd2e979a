"""§4.3 and §5.2 on the simulated robot with its nodes as processes (node_processes): nico-sim, and nico-reach
stepping on this process's NICO_TICKs. This process is the robot's perception and the experimenter: it places
each target (NICO_SCENE_COMMAND), finds the target and the hand in nico-sim's stereo pairs, drives nico-reach
by messages (RobotReacher.over_lcm) and scores by nico-sim's true hand and shoulder."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from nico.core.learning import Rbfn
from nico.experiments.node_processes import TICK_S, NodeProcesses, ProcessOptions, nico_sim_command
from nico.robot.launcher import node_binary
from nico.robot.sim_over_lcm import SimOverLcm
from nico.skills.babbling import BabbleConfig, to_start_posture
from nico.skills.reach_args import nico_point_args, nico_reach_args
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, point_on_robot


class RobotProcesses(NodeProcesses):
    """nico-sim and nico-reach as processes, the robot readied as ready_robot readies it (calibrated, at the
    keyframe posture, settled), and the reacher that drives them (``reacher``); nico-reach runs the reacher's
    reaches, or with ``pointing`` its points."""

    def __init__(
        self,
        model_path: str,
        babbling: BabbleConfig,
        config: RobotReachConfig,
        options: ProcessOptions,
        pointing: bool = False,
    ):
        b = babbling
        super().__init__(nico_sim_command(b.scene, b.seed, options, b.description, b.ideal_gyro), options)
        self.model_path, self.babbling, self.config, self.pointing = model_path, babbling, config, pointing

    def start(self) -> None:
        world = SimOverLcm(self.options.url, self.babbling.description, self.babbling.scene)
        to_start_posture(world.robot, self.babbling)
        net = Rbfn.load(self.model_path)
        self.reacher = RobotReacher.over_lcm(world, net, self.config, self.pointing)
        args = (nico_point_args if self.pointing else nico_reach_args)(self.reacher, self.model_path)
        args += ["--lockstep", "--lcm-url", self.options.url, "--json"]
        self.add("reach", [node_binary("nico-reach"), *args], "nico-reach:")


def reaches(
    model_path: str,
    world_targets: np.ndarray,
    babbling: BabbleConfig,
    reach_config: RobotReachConfig,
    options: ProcessOptions,
    progress: Callable[[int], None] = lambda k: None,
) -> dict:
    """RobotReacher's reach to each target, with the robot's nodes as processes (RobotProcesses). Returns the
    reaches, each node's report and exit code."""
    results: list[dict] = []
    with RobotProcesses(model_path, babbling, reach_config, options) as nodes, nodes.watching():
        for k, target in enumerate(world_targets, start=1):
            results.append(nodes.reacher.reach(target))
            progress(k)
            nodes.check(" during the run")
    return {"results": results, **nodes.run}


def points(
    model_path: str,
    count: int,
    rng: np.random.Generator,
    babbling: BabbleConfig,
    reach_config: RobotReachConfig,
    options: ProcessOptions,
    progress: Callable[[int], None] = lambda k: None,
) -> dict:
    """point_on_robot's points at ``count`` out-of-reach targets, with the robot's nodes as processes
    (RobotProcesses, nico-reach started with ``--point``). Returns its summary, with each node's report and
    exit code."""
    with (
        RobotProcesses(model_path, babbling, reach_config, options, pointing=True) as nodes,
        nodes.watching(),
    ):
        summary = point_on_robot(nodes.reacher, count, rng, progress)
    sim_s = nodes.run["nodes"]["sim"]["ticks"] * TICK_S
    return summary | {"sim_s": sim_s, **nodes.run}
