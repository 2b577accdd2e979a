"""Joint attention on the simulated robot itself (thesis §6.2, Figs. 6.3 and 6.4): every piece that the
fast path of ``nico.skills.attention.protocols`` stands in for runs here. The motors move the head and the
arm lock-step at 10 Hz, the objects are found in the peripheral images, and the caregiver's head is rendered
in the foveal camera every frame and its pose estimated from the image (``nico.skills.attention.head_pose``).

A learning episode as the thesis ran it: engage (look at the caregiver), look down at the table and locate
the objects (colour blobs at 640x480, triangulated), pick a random one, look back, point at it blind (the
forward model's plan, ``pointing.point_at``, executed by the motors with every joint arriving together),
hold, retract; start, completion and retraction go out as pointing events. The caregiver follows the arm to
the object its true line passes closest to, as a person watching it would, after her social delay.

The robot and its learner speak over the robot's bus (``Robot.bus``; with the direct transport, an
in-process ``memq://`` one): the head-pose node (``head_pose_node``) publishes every foveal frame's estimate
on ``NICO_HEAD_POSE``, stamped with the frame's time on the robot's clock, and the pointing events go out on
``NICO_POINTING`` on the same clock. The learner's episodes are made of what it receives
(``received_frames``): the caregiver's head trajectory, timed from the completion received. Made on a
nico-sim of another process (``EmbodiedRobot(..., world=SimOverLcm(...))``, nico.experiments.
attention_processes), the same robot speaks over that LCM: nico-sim renders the frames on request, a head-pose
node of another process estimates them, and the stamps are nico-sim's simulated clock.

The caregiver's response depends on where the arm ends, so it is drawn when the point completes and the
frames of the arm's movement are rendered then (stamped with their ticks' times), from where the camera has
come to rest: the arm is outside the foveal camera's view and the neck turns back as the trunk turns, so the
camera ends within half a degree of where it looked before (a test checks it), and the estimator takes the
camera's pose into account.

The right arm alone cannot point at the objects far to the robot's left (its shoulder limits leave 10-14 deg
to the line at best), so the robot turns its trunk toward the object until it lies where babbling saw the
hand, its neck turning back to keep the caregiver in view, and points in the frame the forward model was
babbled in, turned with the trunk. Object positions and those frames come from the robot's model of its own
body (``nico.body.frames``: the scene's kinematics at its encoders' angles), not the simulator's truth.
The caregiver's eye direction has no image estimator yet: the eye cue stays the noisy-truth one. The
foveal frames render the caregiver's view (``head_pose.caregiver_view_scene``: what the estimator looks at,
faster than the whole scene: bench/bench_attention.py), the peripheral pair the whole scene.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np

from nico._core import sim
from nico.body.frames import BodyFrames, transform
from nico.body.kinematics import (
    ARM_JOINTS,
    SHOULDER_SITE,
    ArmKinematics,
)
from nico.core import control, vision
from nico.core.learning import Rbfn
from nico.core.paths import scene_path
from nico.core.robot_description import NICO
from nico.robot import pointing_events
from nico.robot.handle import Robot
from nico.robot.pointing_events import PointingEvents
from nico.robot.sim_over_lcm import SimOverLcm
from nico.robot.sim_senses import SimSenses
from nico.skills.attention.caregiver import OBJECTS_MM, REFERENCE_POSE, SUBJECTS, Caregiver
from nico.skills.attention.head_pose import CAMERA as FACE_CAMERA
from nico.skills.attention.head_pose import HEAD_BODY, HeadPoseCamera, angle_deg
from nico.skills.attention.head_pose_node import HeadPoseNode
from nico.skills.attention.protocols import (
    OBJECT_NAMES,
    AttentionConfig,
    AttentionLearner,
    Episode,
    noisy,
    still_moment,
    training_inputs,
)
from nico.skills.attention.received_frames import ReceivedFrames
from nico.skills.pointing.trunk_turn import familiar_place, turned_point

SCENE = "joint_attention"
#: The joints a point moves: the arm, the trunk, and the neck turning back.
TRUNK, PAN = NICO.trunk_joint, NICO.pan_joint
POINT_JOINTS = (*ARM_JOINTS, TRUNK, PAN)
#: The joints that aim the cameras.
HEAD_JOINTS = (*NICO.neck_joints, *NICO.eye_joints)


@dataclasses.dataclass
class EmbodiedConfig:
    face_width: int = 320  #: foveal camera width for the head pose [px] (4:3)
    table_width: int = 640  #: peripheral pair width for locating the objects [px] (4:3)
    point_s: float = 1.5  #: duration of the pointing movement the robot plans (every joint arrives together)
    settle_ticks: int = 20  #: at most this many ticks waiting for the arm to come to rest after a move
    settle_deg: float = 0.2  #: at rest: no arm joint moves more than this in one tick
    #: Re-commands after the movement against the servos' shortfall under gravity, read off the encoders...
    correction_rounds: int = 2
    correction_deg: float = 0.3  #: ...while some joint is further than this from the plan
    trunk_turn: bool = True  #: turn the trunk toward the object (the right arm alone cannot point far left)
    #: Aim the shoulder steps at the line from the shoulder as f~ places it (beyond the thesis); else Eq. 5.9.
    aimed_pointing: bool = False
    #: the robot's stereo calibration it locates the objects with; default: the model's cameras
    camera_yaml: str | None = None
    #: render the foveal frames in the caregiver's view (head_pose.caregiver_view_scene: the scene drawing
    #: only her, the floor at the horizon behind her and the sky left out); else the whole scene
    caregiver_view: bool = True


@dataclasses.dataclass
class PointRecord:
    """One point of the robot's: what it meant, what the caregiver saw, how it went."""

    meant: str  #: the object it pointed at
    indicated: str  #: the object the true arm line passes closest to
    angle_deg: float  #: between the true arm line and the shoulder -> meant-object line
    duration_s: float  #: start to completion
    waist_deg: float  #: how far it turned its trunk


class EmbodiedRobot:
    """The calibrated simulated robot in the joint-attention scene, pointing with a learned forward model and
    watching its caregiver through the foveal camera."""

    def __init__(
        self,
        net: Rbfn,
        attention: AttentionConfig | None = None,
        config: EmbodiedConfig | None = None,
        seed: int = 0,
        world: SimOverLcm | None = None,
    ):
        self.net = net
        self.attention = attention or AttentionConfig()
        self.config = config or EmbodiedConfig()
        self.rng = np.random.default_rng(seed + 40_000)  # the eye-cue estimator's noise
        self.arm = ArmKinematics(
            SCENE, keyframe=NICO.babble_keyframe
        )  # the arm's limits and mid-range posture
        self.frames = BodyFrames(SCENE)
        self.familiar = familiar_place(net)
        w = self.config.face_width
        if world is None:
            self.robot = Robot.simulated(SCENE, seed)
            self.robot.calibrate()
            self.senses: SimSenses | SimOverLcm = SimSenses(self.robot)
            view = self.config.caregiver_view
            self.camera = HeadPoseCamera(w, vision.height_of(w), SCENE, self.robot.sim, view)
            # on the robot's bus; with the direct transport, on an in-process one of the events' own
            self.events = PointingEvents(bus=self.robot.bus)
            self.node: HeadPoseNode | None = HeadPoseNode(self.camera, self.events.bus)
        else:  # nico-sim renders the frames, a head-pose node of another process estimates them
            self.robot, self.senses = world.robot, world
            self.camera = HeadPoseCamera(w, vision.height_of(w), SCENE)  # for her head's geometry alone
            self.events = PointingEvents(bus=world.lc)
            self.node = None
        t = self.config.table_width
        colours = vision.object_colours_from_model([scene_path(SCENE)])
        self.table = vision.StereoPipeline(vision.robot_rig(t, self.config.camera_yaml), colours)
        self.received = ReceivedFrames(self.events, self._score)  #: the learner's side of the bus
        self.episodes = 0
        self.seen: dict[str, np.ndarray] = {}  #: where it saw the objects last [mm, Fig. 6.5 frame]
        self.face_errors: list[float] = []  #: per rendered frame: estimated vs true head direction [deg]
        self.face_missed = 0  #: frames whose facial features were not all found
        self._true: dict[int, np.ndarray] = {}  # frame stamp -> the head's true direction, until it is scored
        self._last_pose: np.ndarray | None = None
        self._asked = 0  # frames rendered since the last take
        self._home_posture = head_posture(NICO.power_on_keyframe)
        self._look_posture = head_posture(NICO.look_keyframe)
        self.robot.command_positions(self._home_posture | dict(zip(ARM_JOINTS, NICO.arm_rest, strict=True)))
        self.robot.tick(20)

    @property
    def head_estimate(self) -> np.ndarray | None:
        """The caregiver's head direction as last estimated from the foveal image (eye frame), or None; over
        LCM, as last received."""
        return self._last_pose

    @property
    def time_s(self) -> float:
        return self.senses.sim_time

    @property
    def clock_utime(self) -> int:
        """The robot's clock now [us]: what the learner's messages are stamped with (the simulated time)."""
        return self.senses.sim_utime

    @property
    def clock_s(self) -> float:
        return self.clock_utime / 1e6

    def look(self, posture: dict[str, float], seconds: float) -> None:
        self.robot.command_positions(posture)
        self.robot.tick(max(1, round(seconds * self.attention.frame_rate)))

    def locate_objects(self) -> dict[str, np.ndarray]:
        """The objects the peripheral pair sees now, in the Fig. 6.5 frame [mm] (through the neck's model at
        the encoders' angles)."""
        left, right = self.senses.stereo(self.config.table_width)
        to_home = self.frames.home_from_eye_at(self.robot.joint_names, self.robot.joint_positions())
        seen = {}
        for name in OBJECT_NAMES:
            found = self.table.locate(left, right, f"obj_{name}")
            if found.visible:
                seen[name] = transform(to_home, found.position_mm)
        return seen

    def look_at_table(self) -> dict[str, np.ndarray]:
        """Looks down at the table, locates the objects (kept as ``seen``) and looks back at the caregiver;
        returns where it saw them."""
        a = self.attention
        self.look(self._look_posture, a.look_down_s)
        seen = self.seen = self.locate_objects()
        self.look(self._home_posture, a.look_back_s)
        if not seen:
            raise RuntimeError("the robot sees none of the objects on the table")
        return seen

    def _deg(self, joints: tuple[str, ...]) -> np.ndarray:
        q = self.robot.joint_positions()
        return np.degrees([q[self.robot.driver.joint_index(n)] for n in joints])

    def point(
        self, name: str, target_mm: np.ndarray, on_tick: Callable[[], None] = lambda: None
    ) -> PointRecord:
        """Points at ``target_mm`` (the Fig. 6.5 frame): turns the trunk toward it (BodyFrames.trunk_turn, the
        neck turning back to keep the caregiver in view) and plans the point blind in the model's frame at
        that turn; one movement in which every joint arrives at once, then up to ``correction_rounds``
        re-commands that take out what the encoders say the servos fell short under gravity; complete when
        the arm has come to rest."""
        c, start = self.config, self.time_s
        waist, arm = turned_point(
            self.net, self.arm, self.frames, target_mm, self.familiar, c.trunk_turn, c.aimed_pointing
        )
        pan = self._home_posture[PAN] - waist
        plan = np.concatenate([arm, np.degrees([waist, pan])])
        speeds = np.radians(np.abs(plan - self._deg(POINT_JOINTS))) / c.point_s
        command = plan.copy()
        self._move(command, np.maximum(speeds, 0.05), round(c.point_s * self.attention.frame_rate), on_tick)
        for _ in range(c.correction_rounds):
            short = plan - self._deg(POINT_JOINTS)
            if np.abs(short).max() <= c.correction_deg:
                break
            command = command + short
            self._move(command, np.full(len(plan), 0.5), 1, on_tick)
        indicated, angles = self.arm_line()
        return PointRecord(name, indicated, angles[name], self.time_s - start, float(np.degrees(waist)))

    def _move(
        self, command_deg: np.ndarray, speeds: np.ndarray, min_ticks: int, on_tick: Callable[[], None]
    ) -> None:
        """Commands the pointing joints (each at its own speed [rad/s]) and ticks until they rest after
        ``min_ticks``, at most settle_ticks more."""
        for joint, goal, speed in zip(POINT_JOINTS, np.radians(command_deg), speeds, strict=True):
            self.robot.command_positions({joint: goal}, max_velocity=float(speed))
        self.robot.tick_until_still(
            self.config.settle_deg, min_ticks + self.config.settle_ticks, min_ticks, POINT_JOINTS, on_tick
        )

    def arm_line(self) -> tuple[str, dict[str, float]]:
        """What a person watching the arm sees: the object its true line (shoulder -> hand) passes closest to,
        and the angle [deg] between that line and the line to each object."""
        frame, true = self.camera.eye_from_world, (self.senses.site_m(SHOULDER_SITE), self.senses.hand_m())
        shoulder, hand = (frame[:3, :3] @ p + frame[:3, 3] for p in true)
        angles = {o: float(control.pointing_angle(shoulder, hand, p)) for o, p in OBJECTS_MM.items()}
        return min(angles, key=angles.get), angles

    def retract(self) -> None:
        """The arm back to rest, the trunk and the neck back to face the caregiver."""
        rest = dict(zip(ARM_JOINTS, NICO.arm_rest, strict=True))
        self.look(rest | {TRUNK: 0.0, PAN: self._home_posture[PAN]}, self.attention.retract_s)

    def turn_caregiver(self, direction: np.ndarray) -> np.ndarray:
        """The caregiver's head turned to face ``direction`` (eye frame); returns where it truly faces."""
        position, quaternion = self.camera.head_pose(direction)
        self.senses.place(HEAD_BODY, position, quaternion)
        return self.camera.facing_direction(quaternion)

    def watch(self, direction: np.ndarray, utime: int) -> None:
        """The caregiver's head turned to ``direction`` in the frame of ``utime`` [us, the robot's clock]:
        rendered, estimated and published by the head-pose node, the camera where the body model puts it at
        the encoders' angles (over LCM: nico-sim renders it, the node in another process estimates it)."""
        self._true[utime] = self.turn_caregiver(direction)
        self._asked += 1
        if self.node is None:
            self.senses.request_image(FACE_CAMERA, self.config.face_width, utime)
            return
        camera = self.frames.camera_pose_at(FACE_CAMERA, self.robot.joint_names, self.robot.joint_positions())
        pose = self.node.frame(utime, camera)
        if pose.found:
            self._last_pose = np.asarray(pose.direction)

    def _score(self, utime: int, direction: np.ndarray | None) -> None:
        """A frame's estimate as the learner received it, against the head's true direction."""
        truth = self._true.pop(utime)
        if direction is None:
            self.face_missed += 1
        else:
            self.face_errors.append(angle_deg(direction, truth))
            self._last_pose = direction

    def _frames(self) -> int:
        """The frames rendered since the last take (the learner waits for their estimates)."""
        asked, self._asked = self._asked, 0
        return asked

    def _eyes(self, gaze: np.ndarray) -> np.ndarray:
        return noisy(gaze, self.attention.eye_noise_deg, self.rng)

    def learning_episode(self, caregiver: Caregiver, rng: np.random.Generator) -> tuple[Episode, PointRecord]:
        """Engage, look down and locate the objects, pick one, look back and point, hold until the caregiver
        has looked back, retract. The learner's frames: the head poses received from the start of the point,
        timed from the completion received."""
        a, number, begin = self.attention, self.episodes, self.time_s
        self.episodes += 1
        self.look(self._home_posture, a.engage_s)
        seen = self.look_at_table()
        target = str(rng.choice(sorted(seen)))
        name = f"obj_{target}"
        self.events.publish(pointing_events.START, number, name, seen[target], self.clock_s)
        moving: list[tuple[float, int]] = []  # the point's ticks: (simulated time [s], robot's clock [us])
        record = self.point(target, seen[target], lambda: moving.append((self.time_s, self.clock_utime)))
        completion = self.time_s
        self.events.publish(pointing_events.COMPLETE, number, name, seen[target], self.clock_s)
        response = caregiver.respond(record.indicated, record.duration_s)
        hold = max(a.sample_delay_s, response.settle_s + response.dwell_s + response.turn_s) + 0.5
        times = [t - completion for t, _ in moving]
        for (_, utime), direction in zip(moving, response.head(np.array(times)), strict=True):
            self.watch(direction, utime)
        for _ in range(round(hold * a.frame_rate)):
            self.robot.tick()
            times.append(self.time_s - completion)
            self.watch(response.head(times[-1])[0], self.clock_utime)
        self.events.publish(pointing_events.RETRACT, number, name, seen[target], self.clock_s)
        self.retract()
        self.turn_caregiver(REFERENCE_POSE)
        frame_times, head = self.received.since_completion(number, self._frames())
        episode = Episode(
            caregiver.subject.name,
            target,
            response.looked_at,
            frame_times,
            head,
            self._eyes(response.gaze(np.array(times))),
            response.settle_s,
            self.time_s - begin,
            response.dwell_s,
        )
        return episode, record

    def test_episode(self, caregiver: Caregiver, rng: np.random.Generator) -> tuple[str, np.ndarray, float]:
        """The caregiver looks at an object on her own while the robot watches; the robot's input at the
        moment her head has held still (joint_attention.still_moment). Returns (the object she looked at,
        the input, the simulated seconds it took)."""
        a, begin = self.attention, self.time_s
        response = caregiver.respond(str(rng.choice(OBJECT_NAMES)), a.point_s)
        times = np.arange(0.0, response.settle_s + response.dwell_s, 1.0 / a.frame_rate)
        for t in times:
            self.robot.tick()
            self.watch(response.head(t)[0], self.clock_utime)
        frame_times, head = self.received.since_first(self._frames())
        episode = Episode(
            caregiver.subject.name,
            "",
            response.looked_at,
            frame_times,
            head,
            self._eyes(response.gaze(times)),
            response.settle_s,
            times[-1],
            response.dwell_s,
        )
        i = still_moment(episode, a)
        return response.looked_at, episode.sample(frame_times[i], a.cue, a.pose_frames), self.time_s - begin

    def answer_by_pointing(self, answer: str) -> PointRecord:
        """Evaluation's answer: point at the object named where it was last seen, then retract; the record
        says what the arm indicated."""
        record = self.point(answer, self.seen[answer])
        self.robot.tick(5)
        self.retract()
        self.turn_caregiver(REFERENCE_POSE)
        return record


def head_posture(name: str) -> dict[str, float]:
    """The head joints' positions in one of the scene's keyframes [rad]."""
    world = sim.World(str(scene_path(SCENE)))
    world.reset_to_keyframe(name)
    return {n: float(world.joint_positions[world.joint_index(n)]) for n in HEAD_JOINTS}


def session(
    net: Rbfn,
    subjects: list[str],
    train: int,
    test: int,
    seed: int = 0,
    test_subjects: list[str] | None = None,
    attention: AttentionConfig | None = None,
    config: EmbodiedConfig | None = None,
    progress: Callable[[str, int, int], None] = lambda what, done, total: None,
    robot: EmbodiedRobot | None = None,
) -> dict:
    """``train`` learning episodes shared equally among the caregivers ``subjects`` (in turn), the learner,
    then ``test`` evaluation trials with ``test_subjects`` (default the same): a caregiver looks at an object,
    the robot answers by pointing. One subject: §6.3.2's same-subject protocol; another test subject: across
    subjects; all five for both: mixed. ``robot``: the robot it runs on (default: a new in-process one of
    ``seed``). Returns the metrics and the learning episodes."""
    robot = robot or EmbodiedRobot(net, attention, config, seed)
    a = robot.attention
    rng = np.random.default_rng(seed + 10_000)
    teachers = [Caregiver(SUBJECTS[s], seed + i) for i, s in enumerate(subjects)]
    episodes, points = [], []
    for k in range(train):
        episode, record = robot.learning_episode(teachers[k % len(teachers)], rng)
        episodes.append(episode)
        points.append(record)
        progress("learning", k + 1, train)
    inputs = training_inputs(episodes, a)
    learner = AttentionLearner(inputs, [e.pointed_at for e in episodes], a)
    testers = [Caregiver(SUBJECTS[s], seed + 20_000 + i) for i, s in enumerate(test_subjects or subjects)]
    trials, test_inputs = [], []
    for k in range(test):
        looked_at, x, _ = robot.test_episode(testers[k % len(testers)], rng)
        answer = learner.answer(x)[0]
        trials.append((looked_at, answer, robot.answer_by_pointing(answer).indicated))
        test_inputs.append(x)
        progress("evaluation", k + 1, test)
    delays = np.array([e.measured_delay_s(a.box_frames) for e in episodes])
    frames = len(robot.face_errors) + robot.face_missed
    metrics = {
        "recognition_rate": float(np.mean([looked == answer for looked, answer, _ in trials])),
        "pointed_rate": float(np.mean([looked == indicated for looked, _, indicated in trials])),
        "samples": train,
        "trials": test,
        "subjects": list(subjects),
        "test_subjects": list(test_subjects or subjects),
        "delay_mean_s": float(np.nanmean(delays)),
        "delay_sd_s": float(np.nanstd(delays)),
        "true_delay_mean_s": float(np.mean([e.true_delay_s for e in episodes])),
        "head_pose_error_deg": float(np.mean(robot.face_errors)) if robot.face_errors else math.nan,
        "head_pose_error_p95_deg": float(np.percentile(robot.face_errors, 95))
        if robot.face_errors
        else math.nan,
        "head_pose_found_fraction": len(robot.face_errors) / frames if frames else math.nan,
        "frames": frames,
        "pointing_angle_mean_deg": float(np.mean([p.angle_deg for p in points])),
        "pointing_indicated_fraction": float(np.mean([p.indicated == p.meant for p in points])),
        "point_duration_mean_s": float(np.mean([p.duration_s for p in points])),
        "trunk_turn_mean_deg": float(np.mean([p.waist_deg for p in points])),
        "object_error_mm_mean": float(
            np.mean([np.linalg.norm(robot.seen[n] - OBJECTS_MM[n]) for n in robot.seen])
        ),
        "objects_seen": len(robot.seen),
        "collection_sim_minutes": float(np.mean([e.sim_s for e in episodes]) * 100 / 60),
        "sim_s": robot.time_s,
        "cv_accuracy": learner.cv_accuracy,
    }
    samples = {"train": (inputs, [e.pointed_at for e in episodes]), "test": (np.array(test_inputs), trials)}
    return {"metrics": metrics, "episodes": episodes, "samples": samples}
