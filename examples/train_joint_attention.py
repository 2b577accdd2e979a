"""Train a small policy on ``NicoJointAttention-v0``: tabular Q-learning in plain numpy.

The robot watches its caregiver (five of them, drawn per episode) and answers once, by looking at an object;
it scores when she attends to that object then. The policy's state is her perceived head pose in ``BIN_DEG``
bins of yaw and pitch, and whether it moved since the last frame (the policy remembers one frame): from it,
the agent learns to wait while her head is at rest on it or turning, and which object each resting pose
means. The values start optimistic, so that waiting, which pays nothing at first, is tried.

Prints the learning curve, the greedy policy's success rate on fixed evaluation episodes, beside a random
agent's; with ``--json`` the numbers as one JSON object on the last line. Needs the ``gym`` extra:

    python examples/train_joint_attention.py --episodes 10000
"""

from __future__ import annotations

import argparse
from collections import defaultdict

import gymnasium as gym
import nico.envs  # noqa: F401  (registers the environments)
import numpy as np
from nico.core import strict_json

BIN_DEG = 4.0  #: head-pose bins of yaw and pitch [deg]
MOVING_DEG = 1.0  #: her head moved more than this since the last frame [deg]
EVAL_SEED = 1_000_000  #: the evaluation episodes' seeds start here, apart from the training ones


def state(observation: dict, previous: dict) -> tuple:
    """The policy's state: her head pose binned, and whether it moves."""
    head = observation["head"]
    moving = bool(np.abs(head - previous["head"]).max() > MOVING_DEG)
    return (int(observation["head_seen"]), *np.floor(head / BIN_DEG).astype(int), moving)


class QPolicy:
    def __init__(self, actions: int, optimism: float = 1.0):
        self.values: defaultdict = defaultdict(lambda: np.full(actions, optimism))

    def greedy(self, s: tuple, rng: np.random.Generator) -> int:
        q = self.values[s]
        return int(rng.choice(np.flatnonzero(q == q.max())))


def run_episode(env, seed: int, act, learn=None) -> float:
    """One episode; ``act(state)`` chooses, ``learn(s, a, r, s', terminated)`` updates. Returns its reward."""
    observation, _ = env.reset(seed=seed)
    s, total = state(observation, observation), 0.0
    while True:
        a = act(s)
        following, reward, terminated, truncated, _ = env.step(a)
        s_next = state(following, observation)
        if learn:
            learn(s, a, reward, s_next, terminated)
        total += reward
        if terminated or truncated:
            return total
        observation, s = following, s_next


def success_rate(env, policy, episodes: int) -> float:
    """The share of the fixed evaluation episodes ``policy`` scores in."""
    return float(np.mean([run_episode(env, EVAL_SEED + k, policy) for k in range(episodes)]))


def train(
    episodes: int = 10000,
    eval_every: int = 1000,
    eval_episodes: int = 200,
    seed: int = 0,
    learning_rate: float = 0.2,
    discount: float = 0.97,
    epsilon: float = 0.1,
) -> dict:
    """Q-learning for ``episodes`` episodes; the greedy policy evaluated every ``eval_every``."""
    env = gym.make("NicoJointAttention-v0")
    rng = np.random.default_rng(seed)
    q = QPolicy(env.action_space.n)

    def explore(s):
        return int(rng.integers(env.action_space.n)) if rng.uniform() < epsilon else q.greedy(s, rng)

    def learn(s, a, r, s_next, terminated):
        future = 0.0 if terminated else discount * q.values[s_next].max()
        q.values[s][a] += learning_rate * (r + future - q.values[s][a])

    env.action_space.seed(seed)
    random_rate = success_rate(env, lambda s: int(env.action_space.sample()), eval_episodes)
    curve = [{"episodes": 0, "success_rate": success_rate(env, lambda s: q.greedy(s, rng), eval_episodes)}]
    print(f"random agent: {random_rate:.3f}")
    print(f"episodes {0:6d}  greedy success {curve[0]['success_rate']:.3f}")
    for k in range(1, episodes + 1):
        run_episode(env, int(rng.integers(EVAL_SEED)), explore, learn)
        if k % eval_every == 0 or k == episodes:
            rate = success_rate(env, lambda s: q.greedy(s, rng), eval_episodes)
            curve.append({"episodes": k, "success_rate": rate})
            print(f"episodes {k:6d}  greedy success {rate:.3f}")
    return {
        "random_success_rate": random_rate,
        "final_success_rate": curve[-1]["success_rate"],
        "curve": curve,
        "states": len(q.values),
        "config": {
            "episodes": episodes,
            "eval_episodes": eval_episodes,
            "seed": seed,
            "learning_rate": learning_rate,
            "discount": discount,
            "epsilon": epsilon,
            "bin_deg": BIN_DEG,
            "moving_deg": MOVING_DEG,
        },
    }


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=10000, help="training episodes")
    parser.add_argument("--eval-every", type=int, default=1000, help="evaluate the greedy policy this often")
    parser.add_argument("--eval-episodes", type=int, default=200, help="evaluation episodes (fixed seeds)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true", help="print the results as one JSON line, last")
    args = parser.parse_args(argv)
    if min(args.episodes, args.eval_every, args.eval_episodes) < 1:
        parser.error("--episodes, --eval-every and --eval-episodes must be at least 1")
    result = train(args.episodes, args.eval_every, args.eval_episodes, args.seed)
    if args.json:
        print(strict_json.dumps(result))
    return result


if __name__ == "__main__":
    main()
