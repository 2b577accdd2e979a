"""A simulated caregiver who follows the robot's point (thesis Ch. 6): she watches part of the point, chooses
the object, and shifts her gaze there: the eyes jump to a point on the object, the head turns part of the
way with a bell-shaped velocity, rests for a dwell time while swaying slightly, and turns back to the robot.
Each caregiver is a person drawn from a population stated in ``gaze_shift`` (how much of a gaze shift the
head makes, how fast it moves, when she reacts, how long she looks, where on the object); the robot's side
never reads these parameters, it only sees the head.

Geometry is in the eye frame of Fig. 6.5 [mm] (X toward the right camera, Y down, Z toward the caregiver);
directions are unit vectors, the reference head pose [0, 0, -1] looks straight at the robot.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from nico.skills.attention import gaze_shift

#: The six objects of §6.2 on the table, (X, Y, Z) [mm]; Y is the table height below the eyes.
TABLE_Y_MM = 369.5
OBJECTS_MM = {
    "LL": np.array([324.0, TABLE_Y_MM, 640.0]),
    "M": np.array([54.0, TABLE_Y_MM, 640.0]),
    "RR": np.array([-236.0, TABLE_Y_MM, 640.0]),
    "L": np.array([194.0, TABLE_Y_MM, 460.0]),
    "R": np.array([-126.0, TABLE_Y_MM, 460.0]),
    "B": np.array([54.0, TABLE_Y_MM, 280.0]),
}
#: The caregiver's head centre, across the table at eye level (scene_joint_attention.xml) [mm].
HEAD_MM = np.array([22.5, 0.0, 1100.0])
REFERENCE_POSE = np.array([0.0, 0.0, -1.0])


@dataclasses.dataclass(frozen=True)
class Subject:
    """One caregiver: a person drawn from the population of ``gaze_shift.POPULATION`` (``parameters``, by
    the population's names). The robot's side never reads them; it only sees the head."""

    name: str
    parameters: dict[str, float]

    def replace(self, **changes: float) -> Subject:
        """This subject with some parameters changed (e.g. ``wrong_object_p=0.0``)."""
        unknown = set(changes) - set(self.parameters)
        if unknown:
            raise ValueError(f"unknown caregiver parameters {sorted(unknown)}")
        return Subject(self.name, self.parameters | changes)


#: The population seed of the five caregivers: fixed, so every run meets the same five people (the first
#: seed, not one searched for).
POPULATION_SEED = 0


def draw_subjects(names: tuple[str, ...], seed: int = POPULATION_SEED) -> dict[str, Subject]:
    """Caregivers ``names``, each drawn from the population with a stream of its own."""
    return {
        n: Subject(n, gaze_shift.draw_parameters(np.random.default_rng([seed, i])))
        for i, n in enumerate(names)
    }


SUBJECTS: dict[str, Subject] = draw_subjects(("ada", "ben", "cleo", "dan", "eve"))


def unit(v: np.ndarray) -> np.ndarray:
    return np.asarray(v, float) / np.linalg.norm(v)


def slerp(a: np.ndarray, b: np.ndarray, s: float) -> np.ndarray:
    """The unit vector a share ``s`` of the way from unit a to unit b along the great circle."""
    return slerps(a, b, np.array([s]))[0]


def slerps(a: np.ndarray, b: np.ndarray, shares: np.ndarray) -> np.ndarray:
    """``slerp`` for each of ``shares``: (len(shares), 3)."""
    shares = np.asarray(shares, float)[:, None]
    angle = math.acos(float(np.clip(a @ b, -1.0, 1.0)))
    if angle < 1e-12:
        return np.repeat(np.asarray(a, float)[None], len(shares), axis=0)
    return (np.sin((1 - shares) * angle) * a + np.sin(shares * angle) * b) / math.sin(angle)


def direction_to(point_mm: np.ndarray) -> np.ndarray:
    """Unit gaze direction from the caregiver's head to a point."""
    return unit(np.asarray(point_mm) - HEAD_MM)


@dataclasses.dataclass
class Response:
    """One episode's gaze response, a function of time since pointing completion [s]: the head turns by
    minimum jerk from the robot to ``head_target`` and back, swaying all along; the eyes jump to the
    fixation point a little before the head starts and back as it turns back."""

    looked_at: str  #: the object the caregiver looked at
    settle_s: float  #: time the head comes to rest on it (the true social delay)
    turn_s: float  #: duration of the head turn, out and back
    dwell_s: float  #: time the head rests on the object before turning back
    head_target: np.ndarray  #: head direction while resting on the object (without the sway)
    gaze_target: np.ndarray  #: gaze (eye) direction while resting on it: the fixation point
    eye_lead_s: float  #: the eyes start this long before the head
    saccade_s: float  #: duration of the eyes' jump
    sway: gaze_shift.Sway

    def head(self, t: np.ndarray) -> np.ndarray:
        """Head direction at times t [s since completion]: (len(t), 3)."""
        t = np.atleast_1d(np.asarray(t, float))
        share = self._share(t, self.settle_s - self.turn_s, self.turn_s)
        angles = share[:, None] * gaze_shift.pose_angles(self.head_target) + self.sway.at(t)
        return gaze_shift.direction_of(angles)

    def gaze(self, t: np.ndarray) -> np.ndarray:
        """Eye direction (in space; the eyes hold it while the head sways): (len(t), 3)."""
        t = np.atleast_1d(np.asarray(t, float))
        share = self._share(t, self.settle_s - self.turn_s - self.eye_lead_s, self.saccade_s)
        return slerps(REFERENCE_POSE, self.gaze_target, share)

    def _share(self, t: np.ndarray, start_s: float, duration_s: float) -> np.ndarray:
        """Share of the way to the object of a movement out at ``start_s`` and back as long after the
        turn's start as the head rests there."""
        back = start_s + self.turn_s + self.dwell_s
        return gaze_shift.minimum_jerk((t - start_s) / duration_s) - gaze_shift.minimum_jerk(
            (t - back) / duration_s
        )


class Caregiver:
    """A subject with its own random stream: ``respond(pointed_at)`` draws one episode's response."""

    def __init__(self, subject: Subject, seed: int):
        self.subject = subject
        self.rng = np.random.default_rng(seed)

    def respond(self, pointed_at: str, point_s: float = 1.5) -> Response:
        """One episode's response to a point that took ``point_s`` and completed at time 0: she watches a
        share of the point, chooses among the objects (Hick-Hyman reaction time), and turns."""
        p, rng = self.subject.parameters, self.rng
        looked_at = pointed_at
        if rng.uniform() < p["wrong_object_p"]:
            looked_at = str(rng.choice([n for n in OBJECTS_MM if n != pointed_at]))
        scatter = rng.normal(0.0, p["fixation_sd_of_size"] * gaze_shift.OBJECT_SIZE_MM, size=2)
        fixation = OBJECTS_MM[looked_at] + np.array([scatter[0], 0.0, scatter[1]])
        gaze = direction_to(fixation)
        gaze_deg = gaze_shift.pose_angles(gaze)[0]
        head_deg = gaze_shift.head_angles(
            gaze_deg,
            np.array([p["eye_only_range_yaw_deg"], p["eye_only_range_pitch_deg"]]),
            np.array([p["head_gain_yaw"], p["head_gain_pitch"]]),
        ) * np.maximum(rng.normal(1.0, p["head_amplitude_cv"], size=2), 0.0)
        amplitude = float(np.linalg.norm(head_deg))
        turn = gaze_shift.head_duration_s(amplitude, p["head_duration_base_s"], p["head_duration_per_deg_s"])
        turn *= float(np.clip(rng.normal(1.0, p["head_duration_cv"]), 0.5, 1.5))
        choice_s = p["simple_reaction_s"] + p["choice_s_per_bit"] * math.log2(len(OBJECTS_MM) + 1)
        reaction = choice_s * float(np.exp(rng.normal(0.0, p["reaction_log_sd"])))
        onset = -point_s * (1.0 - p["wait_share"]) + reaction
        dwell = p["dwell_median_s"] * float(np.exp(rng.normal(0.0, p["dwell_log_sd"])))
        return Response(
            looked_at,
            onset + turn,
            turn,
            dwell,
            gaze_shift.direction_of(head_deg)[0],
            gaze,
            p["eye_lead_s"],
            gaze_shift.saccade_duration_s(float(np.linalg.norm(gaze_deg))),
            gaze_shift.Sway.draw(p["sway_sd_deg"], rng),
        )
