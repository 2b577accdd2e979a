"""The joint-attention learners side by side (nico.skills.attention.learners, nico.experiments.peers):
the pointing learner is the thesis's, each peer shows the property its paper reports, and the experiment's
result is strict JSON with the summary it promises."""

import functools
import json

import numpy as np
import pytest
from nico.experiments.peers import attention_learners as al
from nico.experiments.sweeps import SerialExecutor
from nico.experiments.thesis_numbers import thesis
from nico.skills.attention import protocols as ja
from nico.skills.attention.learners import LEARNERS, PassiveFollowingLearner, PointingLearner, TdLearner
from nico.skills.attention.learners.base import AttentionLearnerPeer, peer_rate

CONFIG = ja.AttentionConfig()
NAMES = list(ja.SUBJECTS)
CHANCE = 1 / len(ja.OBJECT_NAMES)


@pytest.fixture
def heads_that_point(monkeypatch):
    """Caregivers like the peers' papers assume, whose heads turn toward what they look at (part of the way,
    by the population's gains): the eye-only ranges closed."""
    for name, subject in list(ja.SUBJECTS.items()):
        pointing = subject.replace(eye_only_range_yaw_deg=0.0, eye_only_range_pitch_deg=0.0)
        monkeypatch.setitem(ja.SUBJECTS, name, pointing)


def mixed(peer: type[AttentionLearnerPeer], episodes: int, seed: int = 0) -> float:
    return ja.mixed_rate(
        CONFIG, seed, NAMES, episodes, functools.partial(peer_rate, peer, seed), peer.robot_points
    )


def test_every_learner_implements_the_interface():
    for name, peer in LEARNERS.items():
        assert issubclass(peer, AttentionLearnerPeer) and peer.name == name
        assert not getattr(peer, "__abstractmethods__", None)


def test_the_pointing_learner_gives_the_protocols_rates_exactly():
    rate = functools.partial(peer_rate, PointingLearner, 0)
    assert ja.same_subject_rate(CONFIG, 0, 1, NAMES, 80, rate) == ja.subject_rates(CONFIG, 0, 1, NAMES)[0]
    assert mixed(PointingLearner, 100) == ja.mixed_rate(CONFIG, 0, NAMES)


def test_passive_self_labels_are_noisy_but_informative(heads_that_point):
    # Nagai et al. 2003: the robot's own early guesses are often wrong; the learning has to outvote them.
    learner = PassiveFollowingLearner(CONFIG, 0)
    episodes = [e for i, n in enumerate(NAMES) for e in ja.collect(n, 40, CONFIG, 7 + i, robot_points=False)]
    right = sum(learner.label(e) == e.looked_at for e in episodes) / len(episodes)
    assert CHANCE + 0.2 < right < 0.9


def test_self_labelled_following_needs_far_more_episodes_than_pointing(heads_that_point):
    # Thesis Table 6.1: Nagai et al.'s self-labelled learning took 45-48e4 samples, pointing 100. Here the
    # passive learner, with ten times the pointing learner's episodes, stays below it, yet above chance.
    assert str(thesis("table6_1.nagai.samples")).startswith("45")
    passive, pointing = mixed(PassiveFollowingLearner, 300), mixed(PointingLearner, 30)
    assert CHANCE + 0.2 < passive < pointing - 0.1


class WithoutHabituation(TdLearner):
    habituation = 0.0


def test_td_gaze_following_needs_habituation(heads_that_point):
    # Triesch et al. 2006: habituation belongs to the basic set of mechanisms; without it the model infant
    # keeps looking at the (more attractive) caregiver and seldom learns where her head points.
    seeds = (0, 1, 2)
    learned = np.array([mixed(TdLearner, 300, seed) for seed in seeds])
    stuck = np.array([mixed(WithoutHabituation, 300, seed) for seed in seeds])
    assert learned.min() > CHANCE + 0.3
    assert (learned > stuck).all() and (learned - stuck).mean() > 0.1


def test_td_learns_with_more_episodes(heads_that_point):
    # Triesch et al. 2006: gaze following emerges gradually over the time steps of learning.
    assert mixed(TdLearner, 300) > mixed(TdLearner, 20) + 0.1


def test_the_experiment_reports_strict_json_rates_episodes_to_target_and_ratios():
    config = al.AttentionLearnersConfig(episodes=(10, 50), seeds=(0,), subjects=("ada", "dan"))
    data = al.run(config, SerialExecutor())["attention_learners"]
    json.dumps(data, allow_nan=False)
    assert set(data["rates"]) == set(LEARNERS)
    assert set(data["rates"]["td"]) == set(al.PROTOCOLS)
    point = data["rates"]["pointing"]["mixed"]["50"]
    assert 0.0 <= point["mean"] <= 1.0 and point["ci95"] is None  # one run: no interval
    assert data["rates"]["pointing"]["same_subject"]["50"]["runs"] == 2
    assert set(data["episodes_to_target_mixed"]) == set(LEARNERS)
    assert all(k.startswith("episodes to 80 % mixed: pointing / ") for k in data["ratios"])


@pytest.mark.parametrize(
    ("curve", "reach"),
    [({"10": {"mean": 0.5}, "50": {"mean": 0.81}, "100": {"mean": 0.79}}, 50), ({"10": {"mean": 0.1}}, None)],
)
def test_episodes_to_reach(curve, reach):
    assert al.episodes_to_reach(curve, 0.8) == reach
    assert al.ratios({"pointing": 50, "td": reach}, 0.8)["episodes to 80 % mixed: pointing / td"] == (
        50 / reach if reach else None
    )
