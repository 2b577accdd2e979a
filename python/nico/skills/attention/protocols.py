"""Active learning of joint attention (thesis Ch. 6): the robot points at a random object, the caregiver
follows the point, and the robot pairs the caregiver's head pose, taken a fixed time after pointing
completes, with the object's position; an RBFN (the learning core) maps head pose to position and the
nearest object is the answer. Evaluation follows §6.3.2: the caregiver looks at an object on its own, the
robot waits until the head holds still, then answers.

Head pose comes from the noisy-truth estimator, the fast path for sweeps: the true direction turned by
independent angles of ``pose_noise_deg`` per axis, set to the error of the image-based estimator
(``nico.skills.attention.head_pose``: facial features in the robot's foveal camera, solvePnP), which
``experiment`` measures on rendered images and reports beside the rates. Episodes run on the caregiver
model's timeline at 10 frames/s; the robot's pointing movement takes ``point_s`` and its arm is not simulated
in them.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np

from nico.core import learning
from nico.robot import pointing_events
from nico.robot.pointing_events import PointingEvents
from nico.skills.attention.caregiver import OBJECTS_MM, SUBJECTS, Caregiver, Response
from nico.skills.attention.gaze_shift import direction_of, pose_angles
from nico.skills.attention.robot_pointer import pointer

OBJECT_NAMES = tuple(OBJECTS_MM)


@dataclasses.dataclass
class AttentionConfig:
    frame_rate: float = 10.0  #: head-pose measurements per second
    #: The noisy-truth estimator's error, one sigma per axis [deg]: the image-based estimator's at 320x240
    #: (mean angular error 0.40 deg = sigma * sqrt(pi / 2) for two independent axes).
    pose_noise_deg: float = 0.32
    #: The head pose of a sample is the mean of this many frames ending at the sampling moment. 1: one frame,
    #: as the thesis took it; a noisy estimator gains from a few (its noise averages out while the head holds
    #: still), an accurate one loses (the window reaches back into the turn).
    pose_frames: int = 1
    sample_delay_s: float = 2.0  #: head pose taken this long after pointing completes (§6.3.1)
    box_frames: int = 20  #: box filter of the head-velocity curve (§6.3.1)
    engage_s: float = 1.0  #: look at the caregiver
    look_down_s: float = 1.5  #: look down, pick an object
    look_back_s: float = 1.0
    point_s: float = 1.5  #: the pointing movement
    retract_s: float = 1.0
    still_deg_s: float = 4.0  #: evaluation: the head holds still below this speed...
    still_s: float = 0.5  #: ...for this long
    #: RBF spread on the head-pose angles [deg] and OLS margin [mm] tried; the pair is chosen by 5-fold
    #: cross-validation on the training samples (§6.3.2: "a simultaneous optimization procedure").
    spreads_deg: tuple[float, ...] = (10.0, 15.0, 20.0, 30.0, 45.0)
    margins_mm: tuple[float, ...] = (10.0, 30.0, 60.0)
    window: str = "fixed"  #: "fixed": sample_delay_s; "learned": the median measured delay of the subject
    cue: str = "head"  #: "head", or "head+eyes" (the caregiver's eye direction as a second cue)
    eye_noise_deg: float = 3.0  #: error of the eye-direction estimate, one sigma per axis
    #: A saved forward model (.rbfn) the robot points with (nico.skills.attention.robot_pointer); the
    #: caregiver follows the arm to the object it passes closest to. None: every point indicates its object
    #: exactly.
    pointing_model: str | None = None


def noisy(directions: np.ndarray, sigma_deg: float, rng: np.random.Generator) -> np.ndarray:
    """The noisy-truth estimator: each direction turned by independent small angles (sigma per axis)."""
    d = np.atleast_2d(directions)
    return direction_of(pose_angles(d) + rng.normal(0.0, sigma_deg, size=(len(d), 2)))


@dataclasses.dataclass
class Episode:
    subject: str
    pointed_at: str
    looked_at: str
    times_s: np.ndarray  #: frame times since pointing completion [s]
    head: np.ndarray  #: measured head directions per frame
    eyes: np.ndarray  #: measured eye directions per frame
    true_delay_s: float
    sim_s: float  #: simulated duration of the whole episode
    true_dwell_s: float  #: how long the head truly rests on the object before turning back

    def at_rest(self, delay_s: float) -> bool:
        """The head truly rests on the object ``delay_s`` after completion."""
        return self.true_delay_s <= delay_s <= self.true_delay_s + self.true_dwell_s

    def filtered_velocity(self, box_frames: int) -> np.ndarray:
        """Head-pose velocity (yaw, pitch) [deg/s] box-filtered over ``box_frames``: the pose change across
        the window divided by its length (0 where the window leaves the record)."""
        angles = pose_angles(self.head)
        half = box_frames // 2
        out = np.zeros_like(angles)
        dt = self.times_s[1] - self.times_s[0]
        out[half:-half] = (angles[2 * half :] - angles[: -2 * half]) / (2 * half * dt)
        return out

    def filtered_speed(self, box_frames: int) -> np.ndarray:
        return np.linalg.norm(self.filtered_velocity(box_frames), axis=1)

    def measured_delay_s(self, box_frames: int, onset_deg_s: float = 4.0, slack_deg_s: float = 1.0) -> float:
        """The social delay as §6.3.1 reads it: on the box-filtered head-velocity curve, the time after
        pointing completion at which the response first shows its minimum of head movement: the first frame
        after the turn's hump (the first run above ``onset_deg_s``) within ``slack_deg_s`` of the lowest
        speed before the turn back."""
        speed = self.filtered_speed(box_frames)
        above = speed > onset_deg_s
        start = int(np.argmax(above))
        if not above[start]:
            return float("nan")
        hump_end = start + int(np.argmin(above[start:])) if not above[start:].all() else len(speed)
        rest = above[hump_end:]
        gap_end = hump_end + (int(np.argmax(rest)) if rest.any() else len(rest))
        if gap_end <= hump_end:
            return float("nan")
        gap = speed[hump_end:gap_end]
        first = int(np.argmax(gap <= gap.min() + slack_deg_s))
        return float(self.times_s[hump_end + first])

    def sample(self, delay_s: float, cue: str, frames: int = 1) -> np.ndarray:
        """The learning input ``delay_s`` after completion: head angles (with the eye cue, eye angles too),
        averaged over the ``frames`` frames ending there."""
        i = int(np.argmin(np.abs(self.times_s - delay_s)))
        window = slice(max(0, i - frames + 1), i + 1)
        x = pose_angles(self.head[window]).mean(axis=0)
        return np.concatenate([x, pose_angles(self.eyes[window]).mean(axis=0)]) if cue == "head+eyes" else x


def _frames(
    response: Response, config: AttentionConfig, rng: np.random.Generator, start_s: float, end_s: float
):
    times = np.arange(start_s, end_s, 1.0 / config.frame_rate)
    return (
        times,
        noisy(response.head(times), config.pose_noise_deg, rng),
        noisy(response.gaze(times), config.eye_noise_deg, rng),
    )


def indicated_object(target: str, config: AttentionConfig) -> str:
    """The object the caregiver sees the robot point at when it means ``target``: that one, or with a
    ``pointing_model`` the one its arm line passes closest to."""
    return pointer(config.pointing_model).point(target)[0] if config.pointing_model else target


def learning_episode(
    caregiver: Caregiver,
    config: AttentionConfig,
    rng: np.random.Generator,
    events: PointingEvents,
    number: int = 0,
    start_s: float = 0.0,
) -> Episode:
    """Engage, look down and pick an object, look back and point, hold until the caregiver has looked back,
    retract; the episode starts ``start_s`` into the session. The point's start, completion and retraction
    go out on ``events``; the frames (from the start of the point until the caregiver's head is back) are
    timed from the completion the joint-attention side receives."""
    target = str(rng.choice(OBJECT_NAMES))
    response = caregiver.respond(indicated_object(target, config), config.point_s)
    hold = max(config.sample_delay_s, response.settle_s + response.dwell_s + response.turn_s) + 0.5
    point_start = start_s + config.engage_s + config.look_down_s + config.look_back_s
    completion = point_start + config.point_s
    name, position = f"obj_{target}", OBJECTS_MM[target]
    events.publish(pointing_events.START, number, name, position, point_start)
    events.publish(pointing_events.COMPLETE, number, name, position, completion)
    events.publish(pointing_events.RETRACT, number, name, position, completion + hold)
    times, head, eyes = _frames(response, config, rng, -config.point_s - 1.0, hold)
    times = times + completion - events.completion_s(number)  # the same instants, on the received clock
    sim_s = completion + hold + config.retract_s - start_s
    return Episode(
        caregiver.subject.name,
        target,
        response.looked_at,
        times,
        head,
        eyes,
        response.settle_s,
        sim_s,
        response.dwell_s,
    )


def own_look_episode(caregiver: Caregiver, config: AttentionConfig, rng: np.random.Generator) -> Episode:
    """The caregiver looks at a random object on her own (no point), from the turn until the end of her
    dwell; the episode's ``pointed_at`` is empty."""
    response = caregiver.respond(str(rng.choice(OBJECT_NAMES)), config.point_s)
    end = response.settle_s + response.dwell_s
    times, head, eyes = _frames(response, config, rng, 0.0, end)
    return Episode(
        caregiver.subject.name,
        "",
        response.looked_at,
        times,
        head,
        eyes,
        response.settle_s,
        end,
        response.dwell_s,
    )


def still_input(episode: Episode, config: AttentionConfig) -> np.ndarray:
    """The input the robot takes from an own-look episode: at the moment the head holds still."""
    return episode.sample(episode.times_s[still_moment(episode, config)], config.cue, config.pose_frames)


def test_episode(
    caregiver: Caregiver, config: AttentionConfig, rng: np.random.Generator
) -> tuple[str, np.ndarray]:
    """The caregiver looks at an object on its own; the robot waits until the head holds still (below
    still_deg_s for still_s after moving) and returns (the object looked at, the input at that moment)."""
    episode = own_look_episode(caregiver, config, rng)
    return episode.looked_at, still_input(episode, config)


def still_moment(episode: Episode, config: AttentionConfig) -> int:
    """The frame at which the robot answers in evaluation: the head has moved, then held still (below
    still_deg_s) for still_s; the last frame if it never does."""
    speed = episode.filtered_speed(4)
    moved = np.cumsum(speed > 3 * config.still_deg_s) > 0
    still = (speed < config.still_deg_s) & moved
    need = int(round(config.still_s * config.frame_rate))
    run = 0
    for i, s in enumerate(still):
        run = run + 1 if s else 0
        if run >= need:
            return i
    return len(still) - 1


_KNOWN = np.array([OBJECTS_MM[o][[0, 2]] for o in OBJECT_NAMES])


def _nearest(predicted: np.ndarray) -> np.ndarray:
    distances = np.linalg.norm(predicted[:, None, :] - _KNOWN[None], axis=2)
    return np.array(OBJECT_NAMES)[np.argmin(distances, axis=1)]


class AttentionLearner:
    """RBFN from the caregiver's head pose (angles, deg) to the object position (X, Z) [mm]; spread and
    margin by 5-fold cross-validated accuracy on the training samples."""

    def __init__(self, inputs: np.ndarray, objects: list[str], config: AttentionConfig, folds: int = 5):
        x = np.asarray(inputs, float)
        names = np.array(objects)
        y = np.array([OBJECTS_MM[o][[0, 2]] for o in objects])
        fold = np.arange(len(x)) % folds
        best = (-1.0, 0.0, 0.0)
        for spread in config.spreads_deg:
            for margin in config.margins_mm:
                right = 0
                for k in range(folds):
                    train, held = fold != k, fold == k
                    net = learning.Rbfn.fit_ols(x[train], y[train], spread, margin)
                    right += int(np.sum(_nearest(net.predict(x[held])) == names[held]))
                best = max(best, (right / len(x), spread, margin))
        self.cv_accuracy, self.spread, self.margin = best
        self.net = learning.Rbfn.fit_ols(x, y, self.spread, self.margin)

    def answer(self, inputs: np.ndarray) -> list[str]:
        """The nearest object to each predicted position."""
        return list(_nearest(self.net.predict(np.atleast_2d(inputs))))


def training_inputs(episodes: list[Episode], config: AttentionConfig) -> np.ndarray:
    """Each episode's learning input at the fixed window, or at the subject's learned window."""
    windows = {}
    for subject in {e.subject for e in episodes}:
        delays = [e.measured_delay_s(config.box_frames) for e in episodes if e.subject == subject]
        learned = float(np.nanmedian(delays)) if config.window == "learned" else config.sample_delay_s
        windows[subject] = learned
    return np.array([e.sample(windows[e.subject], config.cue, config.pose_frames) for e in episodes])


def collect(
    subject: str, count: int, config: AttentionConfig, seed: int, robot_points: bool = True
) -> list[Episode]:
    """``count`` learning episodes with one caregiver, one after another; the pointing events go over an
    in-process LCM bus. With ``robot_points`` False, the same caregiver looks at objects on her own
    (``own_look_episode``): the learning episodes of a learner that does not point."""
    caregiver = Caregiver(SUBJECTS[subject], seed)
    rng = np.random.default_rng(seed + 10_000)
    if not robot_points:
        return [own_look_episode(caregiver, config, rng) for _ in range(count)]
    events = PointingEvents()
    episodes, clock = [], 0.0
    for number in range(count):
        episodes.append(learning_episode(caregiver, config, rng, events, number, clock))
        clock += episodes[-1].sim_s
    return episodes


def tests(subject: str, count: int, config: AttentionConfig, seed: int) -> tuple[list[str], np.ndarray]:
    caregiver = Caregiver(SUBJECTS[subject], seed + 20_000)
    rng = np.random.default_rng(seed + 30_000)
    pairs = [test_episode(caregiver, config, rng) for _ in range(count)]
    return [p[0] for p in pairs], np.array([p[1] for p in pairs])


def recognition_rate(
    train: list[Episode], test: tuple[list[str], np.ndarray], config: AttentionConfig
) -> float:
    """Share of test gazes whose object the learner names. Training pairs the pose with the pointed-at
    object: the robot knows what it pointed at, not what the caregiver looked at."""
    learner = fit_learner(train, config)
    truth, inputs = test
    return float(np.mean([a == t for a, t in zip(learner.answer(inputs), truth, strict=True)]))


def fit_learner(train: list[Episode], config: AttentionConfig) -> AttentionLearner:
    """The learner of the training episodes: each one's input paired with the object pointed at."""
    return AttentionLearner(training_inputs(train, config), [e.pointed_at for e in train], config)


#: How a protocol scores a learner: (training episodes, test (objects, inputs), config) -> recognition rate.
Rate = Callable[[list[Episode], tuple[list[str], np.ndarray], AttentionConfig], float]


def same_subject_rate(
    config: AttentionConfig,
    seed: int,
    i: int,
    names: list[str],
    train: int = 80,
    rate: Rate = recognition_rate,
    robot_points: bool = True,
) -> float:
    """Same subject: ``train`` learning episodes of subject ``names[i]``, tested on 20 more of the same."""
    name = names[i]
    episodes = collect(name, train, config, seed * 100 + i, robot_points)
    return rate(episodes, tests(name, 20, config, seed * 100 + i), config)


def cross_subject_rate(
    config: AttentionConfig,
    seed: int,
    i: int,
    names: list[str],
    train: int = 100,
    rate: Rate = recognition_rate,
    robot_points: bool = True,
) -> float:
    """Across subjects: ``train`` learning episodes of subject ``names[i]``, tested on 100 of the next."""
    episodes = collect(names[i], train, config, seed * 100 + 50 + i, robot_points)
    return rate(episodes, tests(names[(i + 1) % len(names)], 100, config, seed * 100 + i), config)


def subject_rates(config: AttentionConfig, seed: int, i: int, names: list[str]) -> tuple[float, float]:
    """One run of subject ``names[i]``: the same-subject rate (80 train / 20 test) and the across-subject rate
    (100 of this subject, tested on 100 of the next)."""
    return same_subject_rate(config, seed, i, names), cross_subject_rate(config, seed, i, names)


def mixed_rate(
    config: AttentionConfig,
    seed: int,
    names: list[str],
    train: int = 100,
    rate: Rate = recognition_rate,
    robot_points: bool = True,
) -> float:
    """One run of the mixed protocol: ``train`` learning episodes, an equal share from each subject, tested
    on a mixed 100."""
    return rate(*mixed_sets(config, seed, names, train, robot_points), config)


def mixed_sets(
    config: AttentionConfig, seed: int, names: list[str], train: int = 100, robot_points: bool = True
) -> tuple[list[Episode], tuple[list[str], np.ndarray]]:
    """The mixed protocol's ``train`` learning episodes (an equal share from each subject) and its mixed
    test set of 100 (the objects looked at, the inputs)."""
    per, per_test = train // len(names), 100 // len(names)
    episodes = [
        e for i, n in enumerate(names) for e in collect(n, per, config, seed * 100 + 70 + i, robot_points)
    ]
    parts = [tests(n, per_test, config, seed * 100 + 80 + i) for i, n in enumerate(names)]
    return episodes, ([o for p in parts for o in p[0]], np.vstack([p[1] for p in parts]))


def protocols(config: AttentionConfig, seeds: list[int], subjects: list[str] | None = None) -> dict:
    """§6.3.2 over seeds: same subject, across subjects, mixed. Means with 95 % intervals."""
    names = subjects or list(SUBJECTS)
    rates: dict[str, list[float]] = {"same_subject": [], "cross_subject": [], "mixed": []}
    for seed in seeds:
        for i in range(len(names)):
            same, cross = subject_rates(config, seed, i, names)
            rates["same_subject"].append(same)
            rates["cross_subject"].append(cross)
        rates["mixed"].append(mixed_rate(config, seed, names))
    return {k: interval(v) for k, v in rates.items()}


def interval(values: list[float]) -> dict:
    """Mean and the half-width of its 95 % interval (normal approximation) over runs."""
    v = np.asarray(values)
    half = 1.96 * v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
    return {"mean": float(v.mean()), "ci95": float(half), "runs": len(v)}


def social_delays(config: AttentionConfig, seed: int, per_subject: int = 100) -> dict:
    """Measured social delays over every subject's learning episodes (Fig. 6.7), and the time to collect."""
    episodes = [e for i, n in enumerate(SUBJECTS) for e in collect(n, per_subject, config, seed + i)]
    measured = np.array([e.measured_delay_s(config.box_frames) for e in episodes])
    true = np.array([e.true_delay_s for e in episodes])
    return {
        "mean_s": float(np.nanmean(measured)),
        "sd_s": float(np.nanstd(measured)),
        "true_mean_s": float(true.mean()),
        "true_sd_s": float(true.std()),
        "measurement_error_s_mean": float(np.nanmean(np.abs(measured - true))),
        #: the learning samples (at ``sample_delay_s``) taken while the head truly rests on the object
        "sampled_at_rest": float(np.mean([e.at_rest(config.sample_delay_s) for e in episodes])),
        "sim_minutes_per_100": float(np.mean([e.sim_s for e in episodes]) * 100 / 60),
        "measured": measured,
    }


#: The variants run by ``experiment``: §6.3's protocol, then the two extensions beyond the thesis.
LEARNER_VARIANTS = {
    "thesis": {"window": "fixed", "cue": "head"},
    "noisy_pose": {"window": "fixed", "cue": "head", "pose_noise_deg": 1.5},  # a 5x worse estimator
    "noisy_pose_averaged": {"window": "fixed", "cue": "head", "pose_noise_deg": 1.5, "pose_frames": 5},
    "learned_window": {"window": "learned", "cue": "head"},
    "eye_cue": {"window": "fixed", "cue": "head+eyes"},
    "learned_window_eye_cue": {"window": "learned", "cue": "head+eyes"},
}


def experiment(
    seeds: list[int],
    variants: list[str] | None = None,
    config: AttentionConfig | None = None,
    image_poses: int = 30,
    pointing_model: str | None = None,
) -> dict:
    """Social delays and the three recognition protocols for each variant; metrics plus the delays. With
    ``image_poses`` > 0, the image-based head-pose estimator's error on that many rendered 320x240 frames of
    random caregiver poses too (``head_pose_image_error_deg``, the mean angular error). With a saved forward
    model ``pointing_model``, the variant ``robot_pointing`` too: the thesis's protocol with the robot
    pointing by that model and the caregiver following its arm (``pointing_*`` metrics: how it points)."""
    base = config or AttentionConfig()
    delays = social_delays(base, seeds[0])
    results = {
        name: protocols(dataclasses.replace(base, **LEARNER_VARIANTS[name]), seeds)
        for name in (variants or list(LEARNER_VARIANTS))
    }
    if pointing_model:
        robot = dataclasses.replace(base, **LEARNER_VARIANTS["thesis"], pointing_model=pointing_model)
        results["robot_pointing"] = protocols(robot, seeds)
    metrics = experiment_metrics(results, delays, base, len(seeds))
    if pointing_model:
        points = {name: pointer(pointing_model).point(name) for name in OBJECT_NAMES}
        metrics["pointing_angle_mean_deg"] = float(np.mean([angle for _, angle in points.values()]))
        metrics["pointing_indicated_fraction"] = float(np.mean([o == n for n, (o, _) in points.items()]))
        metrics["robot_pointing_mixed_rate"] = results["robot_pointing"]["mixed"]["mean"]
    if image_poses > 0:
        from nico.skills.attention import head_pose  # renders: only when asked

        image = head_pose.measure_error(image_poses, seed=seeds[0], width=320, height=240)
        metrics["head_pose_image_error_deg"] = image["mean_deg"]
        metrics["head_pose_image"] = image
    return {"metrics": metrics, "delays": delays["measured"]}


def experiment_metrics(variants: dict, delays: dict, config: AttentionConfig, seeds: int) -> dict:
    """The named metrics of a run: the first variant's rates (the thesis's protocol when run), the social
    delays (``social_delays``' result), every variant's rates."""
    first = variants["thesis"] if "thesis" in variants else next(iter(variants.values()))
    metrics = {
        "same_subject_rate": first["same_subject"]["mean"],
        "cross_subject_rate": first["cross_subject"]["mean"],
        "mixed_rate": first["mixed"]["mean"],
        "social_delay_mean_s": delays["mean_s"],
        "social_delay_sd_s": delays["sd_s"],
        "social_delay_true_mean_s": delays["true_mean_s"],  #: when the head truly comes to rest
        "sampled_at_rest": delays["sampled_at_rest"],
        "sim_minutes_per_100_samples": delays["sim_minutes_per_100"],
        "pose_noise_deg": config.pose_noise_deg,
        "seeds": seeds,
        "variants": variants,
    }
    if "eye_cue" in variants:
        metrics["eye_cue_cross_subject_rate"] = variants["eye_cue"]["cross_subject"]["mean"]
    return metrics
