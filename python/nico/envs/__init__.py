"""Gymnasium environments of the simulated Nico (the optional extra ``gym``): importing this package
registers them.

- ``NicoReach-v0`` (``nico.envs.reach.NicoReachEnv``): joint-position actions at 10 Hz, the perceived hand
  and target observed, reward minus the true distance; 100 steps at most.
- ``NicoJointAttention-v0`` (``nico.envs.joint_attention.NicoJointAttentionEnv``): the caregiver loop of
  Ch. 6 at 10 frames/s; the robot looks at her face or at an object (or points at one), her head pose
  observed while it looks at her, reward when both attend to the same object; 100 frames at most.
"""

from gymnasium.envs.registration import register

register(id="NicoReach-v0", entry_point="nico.envs.reach:NicoReachEnv", max_episode_steps=100)
register(
    id="NicoJointAttention-v0",
    entry_point="nico.envs.joint_attention:NicoJointAttentionEnv",
    max_episode_steps=100,
)
