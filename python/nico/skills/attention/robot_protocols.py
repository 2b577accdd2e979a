"""§6.3.2's three protocols on the simulated robot (``nico.skills.attention.embodied``), scored from one
recording per caregiver, as the thesis scored them from the data it collected on each subject.

One caregiver's session with the robot is two independent tasks for a process pool, each on a robot of
its own (the same robot: the same model, calibrated the same way): ``Sessions.learning``, ``learning``
learning episodes (the robot points, she follows; her head pose 2 s after completion is the sample), and
``Sessions.evaluation``, ``tests`` evaluation episodes (the robot looks at the table and locates the objects
once; she looks at an object on her own; its input is her head pose once it holds still), after which the
robot points once at each of the six objects, which says what its answering point at each indicates.
Every foveal frame is rendered and its head pose estimated from the image. ``merge`` joins a caregiver's
two records; ``score`` trains and tests the learners:

- same subject: caregiver i's first 80 % of learning episodes (80 of 100) train, her first 20 % of
  evaluation episodes (20 of 100) test;
- across subjects: all of caregiver i's learning episodes train, all of the next caregiver's evaluation
  episodes test;
- mixed: the last 20 % of every caregiver's learning episodes train (20 each, 100 in all), the next 20 %
  of every caregiver's evaluation episodes test (20 each).

A training set holds learning episodes only and a test set evaluation episodes only, so no protocol tests on
a sample it trained on; the protocols share the recordings, as the thesis's did (its mixed test set is
"another mixed data set from the same subjects"). The same- and across-subject rates are means over the
caregivers with a 95 % interval over them (Student's t); the mixed rate is one run's, with the binomial 95 %
interval of its test trials (normal approximation). A protocol's pointed rate is the share of its trials
whose answer the robot's point at that object indicated. The test samples are §6.3.2's evaluation mode
(she looks on her own), as in the fast path (``protocols.tests``).
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np
from scipy import stats  # scikit-learn's dependency

from nico.core.learning import Rbfn
from nico.skills.attention.caregiver import OBJECTS_MM, SUBJECTS, Caregiver
from nico.skills.attention.embodied import EmbodiedConfig, EmbodiedRobot
from nico.skills.attention.protocols import (
    OBJECT_NAMES,
    AttentionConfig,
    Episode,
    fit_learner,
    training_inputs,
)

#: The thesis's split of one subject's samples (same subject: 80 of 100 train, 20 test; mixed: 20 each).
TRAIN_SHARE, TEST_SHARE = 0.8, 0.2


@dataclasses.dataclass(frozen=True)
class Sessions:
    """The caregivers' sessions with a robot pointing with the forward model saved at ``model``; each part
    of a session (``learning``, ``evaluation``) runs on a robot of its own, a task a process pool can take
    (the instance pickles)."""

    model: str
    subjects: tuple[str, ...]
    seed: int = 0
    attention: AttentionConfig | None = None
    config: EmbodiedConfig | None = None

    def _robot(self, i: int, part: int) -> EmbodiedRobot:
        net = Rbfn.load(self.model)
        return EmbodiedRobot(net, self.attention, self.config, self.seed * 100 + 10 * part + i)

    def learning(self, i: int, count: int) -> dict:
        """``count`` learning episodes of caregiver ``subjects[i]``: the episodes, the points, and what the
        robot measured."""
        start, robot = time.perf_counter(), self._robot(i, 0)
        teacher = Caregiver(SUBJECTS[self.subjects[i]], self.seed * 100 + 50 + i)
        rng = np.random.default_rng([self.seed, i])
        episodes, points = [], []
        for _ in range(count):
            episode, point = robot.learning_episode(teacher, rng)
            episodes.append(episode)
            points.append(point)
        return {
            "subject": self.subjects[i],
            "episodes": episodes,
            "points": points,
            **_measured(robot, start),
        }

    def evaluation(self, i: int, count: int) -> dict:
        """``count`` evaluation episodes of caregiver ``subjects[i]`` (the objects she looked at, the robot's
        inputs), what the robot's point at each object indicates, and what the robot measured."""
        start, robot = time.perf_counter(), self._robot(i, 1)
        tester = Caregiver(SUBJECTS[self.subjects[i]], self.seed * 100 + 20_000 + i)
        rng = np.random.default_rng([self.seed, i, 1])
        robot.look_at_table()
        trials = [robot.test_episode(tester, rng) for _ in range(count)]
        indicates = {o: robot.answer_by_pointing(o).indicated for o in OBJECT_NAMES}
        return {
            "subject": self.subjects[i],
            "looked_at": [t[0] for t in trials],
            "inputs": np.array([t[1] for t in trials]).reshape(count, -1),
            "indicates": indicates,
            **_measured(robot, start),
        }


def _measured(robot: EmbodiedRobot, start: float) -> dict:
    return {
        "face_errors": robot.face_errors,
        "face_missed": robot.face_missed,
        "object_errors_mm": [float(np.linalg.norm(robot.seen[n] - OBJECTS_MM[n])) for n in robot.seen],
        "sim_s": robot.time_s,
        "wall_s": time.perf_counter() - start,
    }


def merge(learning: dict, evaluation: dict) -> dict:
    """One caregiver's record: her learning and her evaluation record, what both robots measured joined."""
    if learning["subject"] != evaluation["subject"]:
        raise ValueError(f"records of {learning['subject']} and {evaluation['subject']}")
    joined = {k: learning[k] + evaluation[k] for k in ("face_errors", "face_missed", "object_errors_mm")}
    joined |= {k: [learning[k], evaluation[k]] for k in ("sim_s", "wall_s")}
    return learning | evaluation | joined


def _rates(train: list[Episode], test: list[tuple[dict, slice]], attention: AttentionConfig) -> dict:
    """The learner of ``train`` on the test trials (each a slice of a record's evaluation episodes): its
    recognition and pointed rates, and the run itself (inputs, objects looked at, answers, the learner)."""
    learner = fit_learner(train, attention)
    inputs = np.vstack([r["inputs"][part] for r, part in test])
    looked = [o for r, part in test for o in r["looked_at"][part]]
    indicates = [r["indicates"] for r, part in test for _ in r["looked_at"][part]]
    answers = learner.answer(inputs)
    pointed = [table[o] for table, o in zip(indicates, answers, strict=True)]
    return {
        "recognition": float(np.mean([a == o for a, o in zip(answers, looked, strict=True)])),
        "pointed": float(np.mean([p == o for p, o in zip(pointed, looked, strict=True)])),
        "trials": len(looked),
        "run": {"learner": learner, "inputs": inputs, "looked_at": looked, "answers": answers},
    }


def over_runs(values: list[float]) -> dict:
    """Mean and the half-width of its 95 % interval over runs (Student's t; NaN for one run)."""
    v = np.asarray(values, float)
    n = len(v)
    half = float(stats.t.ppf(0.975, n - 1) * v.std(ddof=1) / math.sqrt(n)) if n > 1 else math.nan
    return {"mean": float(v.mean()), "ci95": half, "runs": n}


def binomial(rate: float, trials: int) -> dict:
    """One run's rate and the half-width of its binomial 95 % interval (normal approximation)."""
    return {"mean": rate, "ci95": 1.96 * math.sqrt(rate * (1.0 - rate) / trials), "runs": 1, "trials": trials}


def score(records: list[dict], attention: AttentionConfig | None = None) -> tuple[dict, dict]:
    """The three protocols' rates from the caregivers' records (in subject order) and what the robot
    measured over all of them; and for the figures, the social delays measured (Fig. 6.7) and the mixed run
    (Figs. 6.8 and 6.9): its training inputs and objects pointed at, and its test run (``_rates``' run)."""
    a = attention or AttentionConfig()
    n = len(records)
    learning, tests = len(records[0]["episodes"]), len(records[0]["looked_at"])
    same_train, part = round(TRAIN_SHARE * learning), round(TEST_SHARE * learning)
    same_test = round(TEST_SHARE * tests)
    same = [_rates(r["episodes"][:same_train], [(r, slice(0, same_test))], a) for r in records]
    cross = [
        _rates(r["episodes"], [(records[(i + 1) % n], slice(0, tests))], a) for i, r in enumerate(records)
    ]
    mixed_train = [e for r in records for e in r["episodes"][learning - part :]]
    mixed = _rates(mixed_train, [(r, slice(same_test, 2 * same_test)) for r in records], a)
    mixed_run = mixed.pop("run") | {
        "train_inputs": training_inputs(mixed_train, a),
        "train_objects": [e.pointed_at for e in mixed_train],
    }
    episodes = [e for r in records for e in r["episodes"]]
    points = [p for r in records for p in r["points"]]
    delays = np.array([e.measured_delay_s(a.box_frames) for e in episodes])
    errors = np.concatenate([r["face_errors"] for r in records])
    frames = len(errors) + sum(r["face_missed"] for r in records)
    return {
        "same_subject": over_runs([s["recognition"] for s in same]),
        "cross_subject": over_runs([c["recognition"] for c in cross]),
        "mixed": binomial(mixed["recognition"], mixed["trials"]),
        "per_subject": {
            r["subject"]: {"same_subject": s["recognition"], "cross_subject": c["recognition"]}
            for r, s, c in zip(records, same, cross, strict=True)
        },
        "pointed": {
            "same_subject": float(np.mean([s["pointed"] for s in same])),
            "cross_subject": float(np.mean([c["pointed"] for c in cross])),
            "mixed": mixed["pointed"],
        },
        "samples": len(mixed_train),  #: the mixed protocol's training samples (Table 6.1)
        "mixed_misclassified": round(mixed["trials"] * (1.0 - mixed["recognition"])),
        "mixed_trials": mixed["trials"],
        "sizes": {
            "same_subject": [same_train, same_test],
            "cross_subject": [learning, tests],
            "mixed": [len(mixed_train), mixed["trials"]],
        },
        "subjects": [r["subject"] for r in records],
        "learning_episodes": len(episodes),
        "evaluation_episodes": n * tests,
        "delay_mean_s": float(np.nanmean(delays)),
        "delay_sd_s": float(np.nanstd(delays)),
        "true_delay_mean_s": float(np.mean([e.true_delay_s for e in episodes])),
        "head_pose_error_deg": float(np.mean(errors)) if len(errors) else math.nan,
        "head_pose_error_p95_deg": float(np.percentile(errors, 95)) if len(errors) else math.nan,
        "head_pose_found_fraction": len(errors) / frames if frames else math.nan,
        "frames": frames,
        "pointing_angle_mean_deg": float(np.mean([p.angle_deg for p in points])),
        "pointing_indicated_fraction": float(np.mean([p.indicated == p.meant for p in points])),
        "point_duration_mean_s": float(np.mean([p.duration_s for p in points])),
        "trunk_turn_mean_deg": float(np.mean([p.waist_deg for p in points])),
        "object_error_mm_mean": float(np.mean([x for r in records for x in r["object_errors_mm"]])),
        "objects_seen_min": min(len(r["object_errors_mm"]) for r in records),
        "collection_sim_minutes": float(np.mean([e.sim_s for e in episodes]) * 100 / 60),
        "sim_s": float(sum(sum(r["sim_s"]) for r in records)),
        "task_wall_s": {r["subject"]: r["wall_s"] for r in records},  #: learning, evaluation
    }, {"delays": delays, "mixed": mixed_run}
