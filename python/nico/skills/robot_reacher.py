"""Reaching and pointing on the simulated robot itself, lock-step at 10 Hz (thesis §4.3, §5.2): the target
ball is found in the peripheral images, then the C++ ReachController steps once per tick from θ~, the
integral of its own commands (Table 4.1), and the motors follow each command. Reaching: 10 mm steps on the
forward model until it predicts the hand within 50 mm (the target as seen at 320×240), then 5 mm steps with
the hand seen at 640×480 whenever it is visible (the target as seen at 640×480; while the hand is hidden, its
last sighting carried on by f~). Pointing: blind 10 mm steps of ITGA that turn into shoulder-only steps
aimed at the line from the shoulder, as the forward model places it, through the target (pointing.point_at's
settings). Neck-gyro compensation (§5.1) is on: after the head turned (``reach(..., neck_turn_deg=...)``)
the target and the seen hand, perceived in the turned eyes, are rotated into the frame the model learned by
the gyro's integral over the turn (the C++ HeadCompensator). Scored by the true hand, shoulder and target.

On a lock-step robot (nico.robot.transport) the controller runs inside nico-reach's node on the robot's bus,
driven by messages alone (nico.skills.reach_node_link), as ``nico-reach --lockstep`` would be, so that a
recording of the bus replays (see reach_args). ``RobotReacher.over_lcm`` reaches the same way with a nico-sim
and a nico-reach that are processes of their own (nico.experiments.robot_processes starts them).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import numpy as np

from nico._core import nodes, sim
from nico.body.kinematics import ArmKinematics
from nico.core import control, vision
from nico.core.geometry import rotation_vector
from nico.core.learning import Rbfn
from nico.robot.handle import Robot
from nico.robot.sim_over_lcm import SimOverLcm
from nico.robot.sim_senses import SimSenses
from nico.skills.neck_gyro import NeckGyro
from nico.skills.pointing import plan as pointing
from nico.skills.reach_node_link import LockstepReachNode, ProcessReachNode

#: Where a seen target ball is put out of every camera's view: under the floor [m, world].
TARGET_AWAY_M = np.array([0.0, 0.0, -1.0])


@dataclasses.dataclass
class RobotReachConfig:
    coarse_step: float = 10.0  #: mm, blind, on the forward model
    switch_mm: float = 50.0  #: predicted distance at which the fine phase starts
    fine_step: float = 5.0  #: mm, with visual feedback
    coarse_width: int = 320
    fine_width: int = 640
    max_ticks: int = 120
    #: mm. 0: the fine phase ends as §4.3's does (presets.feedback_phase: after a full step that leaves x~
    #: within a step of the target); > 0: it keeps stepping until x~ (the hand as seen, when it is) is this
    #: close. At 1 mm most reaches ran to max_ticks: the servos do not follow the last tenths of a degree.
    tolerance_mm: float = 0.0
    max_point_ticks: int = 400  #: pointing's step cap (10 mm steps; the shoulder-only phase is slow)
    camera_yaml: str | None = None  #: the robot's stereo calibration it perceives with; default: the model's
    #: How the balls' images are located (vision.BALL_METHODS): the thesis's blob centroid, or beyond the
    #: thesis their fitted outlines (which also tell a hand ball partly hidden, and drop that sighting).
    ball_method: str = "centroid"
    #: While the hand is hidden in the fine phase (near arrival the target ball covers it), x~ is where it was
    #: last seen moved on by f~'s prediction since, instead of f~(θ~) with all of the model's error.
    dead_reckoning: bool = True
    #: Once seen, the target ball is taken out of the scene (the robot reaches for where it saw it): at
    #: arrival the hand ball would sit inside it, hidden, and the last millimetres ran blind.
    remove_seen_target: bool = True
    #: False: the fine phase runs blind too (x~ = f~(θ~) throughout; no image is rendered while reaching).
    feedback: bool = True
    #: How the gyro's head rotation enters the controller (control.HeadCompensation); OFF: uncompensated.
    head_compensation: control.HeadCompensation = control.HeadCompensation.EVERY_TICK
    neck_speed: float = 0.5  #: neck velocity limit of a head turn [rad/s]
    neck_settle_ticks: int = 60  #: ticks a head turn may take before the robot looks anyway


class RobotReacher:
    """Reaches of a calibrated simulated robot, with its cameras rendered for perception. Made at the
    posture the forward model was babbled in (the head there is the gyro's reference); ``config`` may be
    replaced between reaches. ``senses``: the simulator's cameras, scene and truth (default: the robot's
    in-process simulator, SimSenses); ``link``: the reach node the controller runs in (default: nico-reach's
    node on a lock-step robot's bus, none on a direct one). ``over_lcm`` makes one for a nico-sim and a
    nico-reach in other processes."""

    def __init__(
        self,
        robot: Robot,
        net: Rbfn,
        config: RobotReachConfig | None = None,
        senses: SimSenses | SimOverLcm | None = None,
        link: LockstepReachNode | ProcessReachNode | None = None,
    ):
        if not robot.calibrated or (senses is None and robot.sim is None):
            raise ValueError("RobotReacher needs a calibrated simulated robot")
        self.robot, self.net = robot, net
        self.config = config or RobotReachConfig()
        self.body = robot.description
        self.senses = senses or SimSenses(robot)
        if link is None and isinstance(robot.motors, nodes.LockstepDriver):
            link = LockstepReachNode(robot.motors, self.body.arm_joints, self.body.neck_joints)
        #: The reach node the controller runs in, driven by messages; None: direct calls.
        self.link = link
        self.index = [robot.driver.joint_index(n) for n in self.body.arm_joints]
        ranges = {j.name: (j.range_min, j.range_max) for j in self.senses.world.joints}
        self.limits = np.degrees([ranges[n] for n in self.body.arm_joints])
        self.shoulder = pointing.shoulder_estimate(net)  # where f~ places the shoulder: pointing's aim
        self.gyro = NeckGyro(robot)
        # v_gyro = E v_eye: hardware geometry, fixed while the eyes are parallel and still in the head
        self.eye_in_imu = np.asarray(sim.eye_in_imu(self.senses.posed_world(), self.body))
        self.neck_reference_deg = self.gyro.neck_deg()  # the head now (babble posture): the model's frame
        self.pipelines = {
            w: vision.ball_pipeline(
                vision.robot_rig(w, self.config.camera_yaml, self.body),
                min_area_fraction=0.7,
                method=self.config.ball_method,
            )
            for w in (self.config.coarse_width, self.config.fine_width)
        }

    @classmethod
    def over_lcm(
        cls, world: SimOverLcm, net: Rbfn, config: RobotReachConfig | None = None, pointing: bool = False
    ) -> RobotReacher:
        """The reacher of the robot of a nico-sim in another process (``world``), its controller in a
        ``nico-reach --lockstep`` on the same LCM started with ``reach_args.nico_reach_args`` of it (with
        ``pointing``, ``nico_point_args``: then it points and does not reach)."""
        return cls(world.robot, net, config, senses=world, link=ProcessReachNode(world, pointing))

    def _check_link(self, pointing: bool) -> None:
        """ValueError if the reach node is another process's, started for the other of reach and point."""
        if isinstance(self.link, ProcessReachNode) and self.link.pointing != pointing:
            started, asked = ("--point", "reach") if self.link.pointing else ("to reach", "point")
            raise ValueError(f"nico-reach of another process was started {started}; it cannot {asked}")

    def _predict(self, theta_deg: np.ndarray) -> np.ndarray:
        return np.asarray(self.net.predict(np.asarray(theta_deg, float)))

    def theta_deg(self) -> np.ndarray:
        return np.degrees(self.robot.joint_positions()[self.index])

    def perceive(self, obj: str, width: int) -> np.ndarray | None:
        left, right = self.senses.stereo(width)
        o = self.pipelines[width].locate(left, right, obj)
        return np.asarray(o.position_mm) if o.visible else None

    def _move_to(self, posture_rad: np.ndarray, ticks: int = 15) -> None:
        self.robot.command_positions(dict(zip(self.body.arm_joints, posture_rad, strict=True)))
        for _ in range(ticks):
            self.robot.tick()
            self.gyro.sample()

    def _turn_head(self, turn_deg: Mapping[str, float]) -> None:
        """The neck joints to the reference posture plus ``turn_deg`` (every other neck joint at its
        reference), the gyro sampled all the way."""
        unknown = set(turn_deg) - set(self.gyro.neck_joints)
        if unknown:
            raise ValueError(
                f"not neck joints: {', '.join(sorted(unknown))}; they are {self.gyro.neck_joints}"
            )
        reference = dict(zip(self.gyro.neck_joints, self.neck_reference_deg, strict=True))
        posture = {n: np.radians(reference[n] + turn_deg.get(n, 0.0)) for n in reference}
        c = self.config
        self.gyro.turn(posture, c.neck_speed, settle_deg=0.05, max_ticks=c.neck_settle_ticks)

    def _controller(self) -> control.ReachController:
        """One reach's controller: §4.3's blind coarse phase, then the fine phase with the hand seen
        (presets.feedback_phase at the fine step size)."""
        c = self.config
        head = control.HeadCompensationOptions(
            scheme=c.head_compensation, eye_in_imu=self.eye_in_imu, neck_reference_deg=self.neck_reference_deg
        )
        fine = control.FinePhaseOptions(
            switch_mm=c.switch_mm,
            itga=control.presets.feedback_phase().replace(
                step_size=c.fine_step,
                max_steps=c.max_ticks,
                tolerance=c.tolerance_mm,
                redistribute_at_limits=True,
            ),
        )
        controller = control.ReachController(
            self.net,
            self.net,
            self.limits,
            options=control.ReachControllerOptions(head=head, fine=fine),
            step_size=c.coarse_step,
            max_steps=c.max_ticks,
            redistribute_at_limits=True,
        )
        return controller

    def _see_target(
        self,
        target_world_m: np.ndarray,
        neck_turn_deg: Mapping[str, float] | None = None,
        controller: control.ReachController | None = None,
    ) -> tuple[np.ndarray, np.ndarray] | None:
        """Puts the target ball there and, with the arm hanging out of view and the head turned by
        ``neck_turn_deg`` from the reference posture (neck joint -> deg), looks at it at the coarse and at
        the fine resolution (the coarse sighting where the fine images miss it); then the arm goes to the
        mid-range posture, where every movement starts (§4.3). None if the coarse cameras miss the ball.
        With a reach node, ``controller``'s node starts as the look begins, to hear its gyro."""
        self.senses.place("target", np.asarray(target_world_m, float))
        self.gyro.restart()
        if controller is not None and self.link is not None:
            self.link.begin(controller, looking=True)
        if neck_turn_deg:
            self._turn_head(neck_turn_deg)
        self._move_to(np.asarray(self.body.arm_rest))
        coarse = self.perceive("target_ball", self.config.coarse_width)
        if coarse is None:
            return None
        fine = self.perceive("target_ball", self.config.fine_width)
        if self.config.remove_seen_target:
            self.senses.place("target", TARGET_AWAY_M)
        self._move_to(np.radians(self.limits.mean(axis=1)))
        return coarse, coarse if fine is None else fine

    def _settled_hand_m(self) -> np.ndarray:
        for _ in range(5):  # let the servos settle before scoring
            self.robot.tick()
        return self.senses.hand_m()

    def _tick(
        self, controller: control.ReachController, hand: np.ndarray | None, theta: np.ndarray | None = None
    ) -> control.ReachTick:
        """One control tick from ``theta`` (the encoders' θ unless given), the motors following: by the reach
        node's command when there is one (it steps from its own θ~ and takes the gyro itself)."""
        if self.link is not None:
            tick = self.link.step(hand)
            self.robot.tick()
            return tick
        tick = controller.tick(self.theta_deg() if theta is None else theta, hand)
        if tick.moved:
            command = dict(zip(self.body.arm_joints, np.radians(tick.command), strict=True))
            self.robot.command_positions(command)
        self.robot.tick()
        controller.take_imu(*self.gyro.sample())
        return tick

    def reach(self, target_world_m: np.ndarray, neck_turn_deg: Mapping[str, float] | None = None) -> dict:
        """Look at the target ball with the arm hanging out of view (the head first turned by
        ``neck_turn_deg``, neck joint -> deg, from the reference posture), move to the mid-range posture
        (where every reach starts, §4.3), reach for it; the head then turns back. Returns what happened,
        with the true final error."""
        self._check_link(pointing=False)
        controller = self._controller()
        seen = self._see_target(target_world_m, neck_turn_deg, controller)
        if seen is None:
            if self.link is not None:
                self.link.end()
            result = {"seen": False}
        else:
            result = self._reach_seen(controller, seen, target_world_m)
        if neck_turn_deg:
            self._turn_head({})
        return result

    def _reach_seen(
        self,
        controller: control.ReachController,
        seen: tuple[np.ndarray, np.ndarray],
        target_world_m: np.ndarray,
    ) -> dict:
        c = self.config
        ticks, feedback_ticks = 0, 0
        # θ~ integrates the commands (Table 4.1): stepping from the encoders instead, each step is cancelled
        # by the servos' steady-state sag under gravity and the reach creeps to a stop short of the target.
        theta = self.theta_deg()
        if self.link is None:  # no node heard the gyro's samples since the look began: they come now
            self.gyro.feed(controller)
            controller.set_target(*seen)
        else:
            self.link.set_target(seen)
        # the hand last seen [mm] and f~ there: while it is hidden, f~ carries it on from there
        sighting, fine = None, False
        while ticks < c.max_ticks:
            hand = self.perceive("hand_ball", c.fine_width) if fine and c.feedback else None
            feedback_ticks += hand is not None
            if hand is not None:
                sighting = (hand, self._predict(theta))
            elif fine and sighting is not None and c.dead_reckoning:
                hand = sighting[0] + self._predict(theta) - sighting[1]
            tick = self._tick(controller, hand, theta)
            theta = tick.command if tick.moved else theta
            fine = tick.fine_phase
            ticks += 1
            if tick.state != control.ReachState.REACHING:
                break
        if self.link is not None:
            self.link.end()
        error = 1000.0 * np.linalg.norm(self._settled_hand_m() - target_world_m)
        rotation = None if isinstance(self.link, ProcessReachNode) else controller.head_rotation
        return {
            "seen": True,
            "error_mm": float(error),
            "ticks": ticks,
            "feedback_ticks": feedback_ticks,
            "state": tick.state.name,
            "perceived_distance_mm": float(tick.distance),
            #: the gyro's rotation the controller applied; None when nico-reach is another process's
            "head_rotation_deg": None
            if rotation is None
            else float(np.degrees(np.linalg.norm(rotation_vector(rotation)))),
        }

    def point(self, target_world_m: np.ndarray) -> dict:
        """Point at an out-of-reach target ball, blind: the ReachController in pointing mode with
        pointing.point_at's settings (aimed at the line from the shoulder as f~ places it), one step per
        tick. Returns what happened, with the true angle between
        the arm line (shoulder -> hand ball) and the shoulder -> target line."""
        self._check_link(pointing=True)
        seen = self._see_target(target_world_m)
        if seen is None:
            return {"seen": False}
        controller = pointing_controller(
            self.net,
            self.limits,
            self.shoulder,
            step_size=self.config.coarse_step,
            max_steps=self.config.max_point_ticks,
        )
        if self.link is None:
            controller.set_target(seen[0])
        else:
            self.link.begin(controller)
            self.link.set_target(seen[:1])
        # Blind, θ~ integrates the commands as in Table 4.1: stepping from the encoders instead, the
        # shoulder-only phase's sub-degree steps vanish in the servos' steady-state error under gravity.
        theta = self.theta_deg()
        for _ in range(self.config.max_point_ticks):
            tick = self._tick(controller, None, theta)
            if not tick.moved:
                break
            theta = tick.command
        if self.link is not None:
            self.link.end()
        hand = self._settled_hand_m()
        angle = control.pointing_angle(self.senses.site_m(self.body.shoulder_site), hand, target_world_m)
        return {"seen": True, "angle_deg": float(angle), "ticks": tick.steps, "state": tick.state.name}


def pointing_controller(
    net: Rbfn, limits_deg: np.ndarray, shoulder_mm: np.ndarray, **fields
) -> control.ReachController:
    """The controller of ``nico point`` and ``nico-reach --point``: presets.aimed_pointing from the shoulder
    as f~ places it (pointing.shoulder_estimate), one step per tick; ``fields`` (e.g. step_size, max_steps)
    override it."""
    options = control.controller_options(control.presets.aimed_pointing(shoulder_mm))
    return control.ReachController(net, net, limits_deg, options=options, **fields)


def point_on_robot(
    reacher: RobotReacher, count: int, rng: np.random.Generator, progress=lambda k: None
) -> dict:
    """§5.2 on the robot: pointing at ``count`` out-of-reach targets it sees (pointing.pointing_targets, 30 px
    inside the 320×240 images), drawn until it has seen that many (the table hides some). Angles [deg]."""
    arm = ArmKinematics()
    rig = vision.peripheral_rig_from_model(reacher.config.coarse_width)
    simulator = reacher.robot.sim  # None over LCM: its caller knows the simulated time
    sim_before = simulator.time if simulator is not None else None
    results, unseen = [], 0
    while len(results) < count and unseen < 10 * count:
        target = pointing.pointing_targets(arm, rig, 1, rng, border_margin_px=30.0)
        result = reacher.point(world_positions(arm, target)[0])
        if result["seen"]:
            results.append(result)
            progress(len(results))
        else:
            unseen += 1
    angles = np.array([r["angle_deg"] for r in results])
    return {
        "targets": len(results),
        "unseen_skipped": unseen,
        "mean_deg": float(angles.mean()),
        "max_deg": float(angles.max()),
        "fraction_within_3deg": float(np.mean(angles <= 3.0)),
        "aligned": int(sum(r["state"] == "POINTING" for r in results)),
        "mean_ticks": float(np.mean([r["ticks"] for r in results])),
        "sim_s": simulator.time - sim_before if simulator is not None else None,
        "angles_deg": angles.tolist(),
    }


def target_positions(arm: ArmKinematics, postures_deg: np.ndarray) -> np.ndarray:
    """World positions [m] of the hand ball at arm postures (where a target is certainly reachable)."""
    out = []
    for theta in postures_deg:
        arm(theta)
        out.append(np.asarray(arm.world.site_position(arm.robot.hand_site)))
    return np.array(out)


def world_positions(arm: ArmKinematics, targets_mm: np.ndarray) -> np.ndarray:
    """World positions [m] of eye-frame points [mm] with the head as ``arm`` holds it."""
    world_from_eye = np.linalg.inv(arm.eye_from_world)
    return np.asarray(targets_mm) @ world_from_eye[:3, :3].T + world_from_eye[:3, 3]
