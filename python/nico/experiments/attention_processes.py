"""Joint attention on the simulated robot with its nodes as processes (node_processes): nico-sim in the
joint-attention scene, and the head-pose node (``python -m nico.skills.attention.head_pose_node``) estimating
the foveal frames nico-sim renders on request. This process moves the robot, plays the caregiver (her head,
on NICO_SCENE_COMMAND), announces the points (NICO_POINTING) and runs the learner, which takes its episodes
from the head poses and pointing events it receives over LCM (embodied.EmbodiedRobot over SimOverLcm). The
frames and events are stamped with nico-sim's simulated clock (NICO_SIM_CLOCK), which stands still while it
renders, as the lock-step robot's are."""

from __future__ import annotations

import sys
from collections.abc import Callable

from nico.core.learning import Rbfn
from nico.core.robot_description import NICO
from nico.experiments.node_processes import NodeProcesses, ProcessOptions, nico_sim_command
from nico.robot.sim_over_lcm import SimOverLcm
from nico.skills.attention import embodied
from nico.skills.attention.protocols import AttentionConfig


class AttentionProcesses(NodeProcesses):
    """nico-sim and the head-pose node as processes, and the embodied robot on them (``robot``), powered on
    with ``seed`` as embodied.EmbodiedRobot powers its own on."""

    def __init__(
        self,
        net: Rbfn,
        options: ProcessOptions,
        seed: int = 0,
        attention: AttentionConfig | None = None,
        config: embodied.EmbodiedConfig | None = None,
    ):
        super().__init__(nico_sim_command(embodied.SCENE, seed, options), options)
        self.net, self.seed, self.attention = net, seed, attention
        self.config = config or embodied.EmbodiedConfig()

    def start(self) -> None:
        width = str(self.config.face_width)
        node = [sys.executable, "-m", "nico.skills.attention.head_pose_node", "--lcm-url", self.options.url]
        self.add("head_pose", [*node, "--width", width, "--json"], "head-pose node:")
        world = SimOverLcm(self.options.url, NICO, embodied.SCENE)
        self.robot = embodied.EmbodiedRobot(self.net, self.attention, self.config, self.seed, world)


def session(
    net: Rbfn,
    subjects: list[str],
    train: int,
    test: int,
    options: ProcessOptions,
    seed: int = 0,
    config: embodied.EmbodiedConfig | None = None,
    progress: Callable[[str, int, int], None] = lambda what, done, total: None,
) -> dict:
    """embodied.session with the robot's nodes as processes (AttentionProcesses); its result, with each
    node's report and exit code."""
    with AttentionProcesses(net, options, seed, config=config) as nodes, nodes.watching():
        result = embodied.session(net, subjects, train, test, seed, progress=progress, robot=nodes.robot)
    return result | nodes.run
