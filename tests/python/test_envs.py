"""The Gymnasium environments: Gymnasium's own checker, seeding, a random agent, bad input; the
joint-attention training example learns."""

import importlib.util
from pathlib import Path

import gymnasium as gym
import nico.envs  # noqa: F401  (registers the environments)
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from nico.envs.joint_attention import NicoJointAttentionEnv
from nico.envs.reach import NicoReachEnv
from nico.skills.attention import caregiver as cg
from nico.skills.attention import protocols as ja
from nico.skills.attention.protocols import OBJECT_NAMES, AttentionConfig


def test_nico_reach_passes_gymnasiums_environment_checker():
    check_env(gym.make("NicoReach-v0").unwrapped)


def test_a_seed_reproduces_an_episode():
    env = gym.make("NicoReach-v0")
    actions = np.random.default_rng(0).uniform(-0.3, 0.3, (5, 6))

    def episode():
        observations = [env.reset(seed=5)[0]]
        rewards = []
        for action in actions:
            observation, reward, *_ = env.step(action)
            observations.append(observation)
            rewards.append(reward)
        return observations, rewards

    first, again = episode(), episode()
    assert again[1] == first[1]
    for a, b in zip(first[0], again[0], strict=True):
        assert all(np.array_equal(a[key], b[key]) for key in a)
    env.reset(seed=6)
    assert not np.array_equal(env.unwrapped.target_seen_mm, first[0][0]["target_mm"])  # another target


def test_a_random_agent_runs_until_the_time_limit_within_the_spaces():
    env = gym.make("NicoReach-v0")
    env.action_space.seed(1)
    observation, info = env.reset(seed=1)
    assert observation["hand_seen"] == 1  # at the mid-range posture both cameras see the hand
    # the target as seen: the analytic stereo error of a point ~0.2-0.4 m away is millimetres
    assert np.linalg.norm(observation["target_mm"] - info["target_true_mm"]) < 10.0
    steps = 0
    while steps < 200:
        steps += 1
        observation, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(observation)
        assert reward == pytest.approx(-info["distance_mm"] / 1000.0)
        if terminated or truncated:
            break
    assert truncated and steps == 100


def test_the_targets_posture_reaches_it_and_rendered_perception_sees_the_hand_there():
    rendered = NicoReachEnv(perception="rendered", images=True, render_mode="rgb_array")
    observation, info = rendered.reset(seed=2)
    assert observation["left"].shape == (240, 320, 3) and observation["left"].dtype == np.uint8
    assert np.linalg.norm(observation["target_mm"] - info["target_true_mm"]) < 15.0
    start, goal, seen_errors = info["distance_mm"], info["target_action"], []
    for k in range(1, 31):  # from the mid-range posture (action 0) to the target's, then holding there
        observation, reward, terminated, _, info = rendered.step(min(k / 20, 1.0) * goal)
        if observation["hand_seen"]:
            seen_errors.append(np.linalg.norm(observation["hand_mm"] - info["hand_true_mm"]))
    assert info["distance_mm"] < min(10.0, start / 3)  # what is left is the servos' sag under gravity
    # on the way the hand is seen, where it is; at the target the target ball hides it
    assert seen_errors and max(seen_errors) < 15.0
    assert np.array_equal(rendered.render(), observation["left"])


def test_bad_actions_and_settings_are_refused_clearly():
    env = NicoReachEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="finite"):
        env.step(np.full(6, np.nan))
    with pytest.raises(ValueError, match="6 finite"):
        env.step(np.zeros(5))
    for bad in ({"perception": "telepathy"}, {"reward": "money"}, {"render_mode": "human"}):
        with pytest.raises(ValueError):
            NicoReachEnv(**bad)


# ---- NicoJointAttention-v0 -------------------------------------------------------------------------------
def test_nico_joint_attention_passes_gymnasiums_environment_checker_in_every_setting():
    for settings in (
        {},
        {"initiator": "robot"},
        {"reward": "shared"},
        {"attention": AttentionConfig(cue="head+eyes")},
    ):
        check_env(gym.make("NicoJointAttention-v0", **settings).unwrapped)


def joint_attention_episode(env, seed: int, actions) -> tuple[list, list]:
    observations, rewards = [env.reset(seed=seed)[0]], []
    for action in actions:
        observation, reward, terminated, truncated, _ = env.step(action)
        observations.append(observation)
        rewards.append(reward)
        if terminated or truncated:
            break
    return observations, rewards


def test_a_seed_reproduces_a_joint_attention_episode():
    env = gym.make("NicoJointAttention-v0", initiator="robot", reward="shared")
    actions = [8, *[0] * 20, *[2] * 15, 0, 2]  # point at M, watch her, look at M
    first, again = (joint_attention_episode(env, 3, actions) for _ in range(2))
    assert again[1] == first[1] and sum(first[1]) > 0
    for a, b in zip(first[0], again[0], strict=True):
        assert all(np.array_equal(a[key], b[key]) for key in a)
    other = joint_attention_episode(env, 4, actions)[0]
    assert not np.array_equal(other[5]["head"], first[0][5]["head"])  # her head pose differs


def test_a_random_agent_ends_its_episodes_within_the_spaces():
    env = gym.make("NicoJointAttention-v0", reward="shared")
    env.action_space.seed(0)
    lengths, rewards = [], 0.0
    for episode in range(20):
        env.reset(seed=episode)
        for step in range(1, 101):  # noqa: B007  (its last value is the episode's length)
            observation, reward, terminated, truncated, info = env.step(env.action_space.sample())
            assert env.observation_space.contains(observation) and reward in (0.0, 1.0)
            assert observation["head_seen"] == (
                observation["gaze"] == 0
            )  # her head is seen only when looked at
            rewards += reward
            if terminated or truncated:
                break
        lengths.append(step)
        assert terminated and info["looked_at"] in OBJECT_NAMES  # she has turned back to the robot
    assert 10 < np.mean(lengths) < 100 and rewards > 0  # a random gaze now and then shares her attention


def test_the_answer_pays_when_she_attends_to_the_object_looked_at():
    env = gym.make("NicoJointAttention-v0")
    observation, info = env.reset(seed=1)
    early = env.step(1 + OBJECT_NAMES.index(info["looked_at"]))  # before her eyes reach it
    assert early[1] == 0.0 and early[2]
    _, info = env.reset(seed=1)
    while not info["attended"]:
        observation, reward, terminated, _, info = env.step(0)
        assert reward == 0.0 and not terminated
    right = 1 + OBJECT_NAMES.index(info["attended"])
    wrong = 1 + (right % len(OBJECT_NAMES))
    for action, paid in ((right, 1.0), (wrong, 0.0)):
        _, info = env.reset(seed=1)
        while not info["attended"]:
            _, _, _, _, info = env.step(0)
        _, reward, terminated, _, _ = env.step(action)
        assert reward == paid and terminated


def test_she_follows_the_robots_point_after_her_social_delay():
    env = NicoJointAttentionEnv(initiator="robot", subjects=["dan"])
    observation, info = env.reset(seed=2)
    assert info["looked_at"] == "" and observation["since_point_s"][0] == -1.0
    observation, *_, info = env.step(7 + OBJECT_NAMES.index("R"))  # point at R
    assert observation["pointed"] == 1 + OBJECT_NAMES.index("R") and info["looked_at"] == "R"
    seen, her_time = [], []
    for _ in range(100):
        observation, _, terminated, _, info = env.step(0)
        if info["attended"] == "R":
            seen.append(observation["head"])
            her_time.append(info["time_s"] - env.offset_s)
        if terminated:
            break
    # his eyes reach R a saccade after they start, just before his head does; they leave R just before his
    # head turns back, at his social delay after completion plus his dwell
    r = env.response
    assert her_time[0] == pytest.approx(r.settle_s - r.turn_s - r.eye_lead_s + r.saccade_s, abs=0.1)
    assert her_time[-1] == pytest.approx(r.settle_s + r.dwell_s - r.eye_lead_s, abs=0.1) and terminated
    # his eyes look well aside, his head turns down toward R but barely sideways: R lies about at the edge
    # of his eye-only range of yaw
    eye_yaw = ja.pose_angles(r.gaze_target)[0, 0]
    assert eye_yaw < -10.0 and abs(eye_yaw) - cg.SUBJECTS["dan"].parameters["eye_only_range_yaw_deg"] < 2.0
    assert abs(seen[-1][0]) < 2.0 and seen[-1][1] > 8.0


def test_the_rendered_head_pose_is_close_to_the_truth():
    env = NicoJointAttentionEnv(head_pose="rendered", render_mode="rgb_array")
    env.reset(seed=3)
    errors = []
    for _ in range(30):
        observation, _, _, _, info = env.step(0)
        errors.append(np.abs(observation["head"] - info["head_true_deg"]).max())
    assert info["attended"] and max(errors) < 1.5  # the estimator's error at 320x240 is ~0.4 deg
    assert env.render().shape == (240, 320, 3)


def test_bad_joint_attention_actions_and_settings_are_refused_clearly():
    env = NicoJointAttentionEnv()
    env.reset(seed=0)
    for bad in (np.nan, 7, -1, 2.0, "M"):
        with pytest.raises(ValueError, match="integer in 0..6"):
            env.step(bad)
    for bad in (
        {"initiator": "nobody"},
        {"reward": "money"},
        {"head_pose": "telepathy"},
        {"subjects": ["zoe"]},
    ):
        with pytest.raises(ValueError):
            NicoJointAttentionEnv(**bad)


def test_the_training_example_learns_joint_attention():
    path = Path(__file__).parents[2] / "examples" / "train_joint_attention.py"
    spec = importlib.util.spec_from_file_location("train_joint_attention", path)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    result = example.main(["--episodes", "1000", "--eval-every", "500", "--eval-episodes", "100"])
    assert [p["episodes"] for p in result["curve"]] == [0, 500, 1000]
    # better than random (which answers before she looks), and than twice guessing the object (1/6) once she
    # does: her head alone cannot tell objects within her eye-only range apart, so no policy of it nears 1
    assert result["final_success_rate"] > max(2 / 6, result["random_success_rate"] + 0.3)
