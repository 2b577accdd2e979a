"""The two MuJoCo engines side by side: Debian's 2.2 inside nico._core, and PyPI's ``mujoco``.

The C++ core simulates; the PyPI engine is the viewer's and an independent cross-check that
the MJCF means the same to both.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nico._core import sim as core_sim
from nico.core.robot_description import NICO

CONTROL_PERIOD_S = 0.1  # random controls are held for one 10 Hz tick


def load_core(path: str | Path) -> core_sim.World:
    """The scene in the C++ engine (MuJoCo 2.2)."""
    return core_sim.World(str(path))


def load_pypi(path: str | Path):
    """The scene in the PyPI engine, as (MjModel, MjData)."""
    import mujoco

    model = mujoco.MjModel.from_xml_path(str(path))
    return model, mujoco.MjData(model)


def joint_ranges(world: core_sim.World) -> np.ndarray:
    """(n_joints, 2) position ranges [rad or m], in joint order."""
    return np.array([(j.range_min, j.range_max) for j in world.joints])


def random_postures(ranges: np.ndarray, count: int, rng: np.random.Generator) -> np.ndarray:
    """(count, n_joints) postures drawn uniformly within the joint ranges."""
    return rng.uniform(ranges[:, 0], ranges[:, 1], size=(count, len(ranges)))


def site_positions_core(world: core_sim.World, postures: np.ndarray, site: str) -> np.ndarray:
    """World position [m] of `site` at each posture, by the C++ engine's kinematics."""
    out = np.empty((len(postures), 3))
    for i, q in enumerate(postures):
        world.joint_positions = q
        world.forward_kinematics()
        out[i] = world.site_position(site)
    return out


def site_positions_pypi(model, data, postures: np.ndarray, site: str) -> np.ndarray:
    """World position [m] of `site` at each posture, by the PyPI engine's kinematics."""
    import mujoco

    qpos_index = model.jnt_qposadr[: postures.shape[1]]
    site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site)
    if site_id < 0:
        raise KeyError(f"model has no site '{site}'")
    out = np.empty((len(postures), 3))
    for i, q in enumerate(postures):
        data.qpos[qpos_index] = q
        mujoco.mj_kinematics(model, data)
        out[i] = data.site_xpos[site_id]
    return out


def random_control_sequence(ctrl_range: np.ndarray, seconds: float, rng: np.random.Generator) -> np.ndarray:
    """(ticks, n_actuators) controls uniform within each ctrlrange, one row per 10 Hz tick."""
    ticks = int(round(seconds / CONTROL_PERIOD_S))
    return rng.uniform(ctrl_range[:, 0], ctrl_range[:, 1], size=(ticks, len(ctrl_range)))


def run_controls_core(world: core_sim.World, controls: np.ndarray) -> int:
    """Steps the C++ engine through `controls` from Nico's power-on keyframe; returns its warning count."""
    world.reset_to_keyframe(NICO.power_on_keyframe)
    for ctrl in controls:
        world.set_controls(ctrl)
        world.step(CONTROL_PERIOD_S)
    return world.warning_count


def run_controls_pypi(model, data, controls: np.ndarray) -> int:
    """Steps the PyPI engine through `controls` from Nico's power-on keyframe; returns its warning count."""
    import mujoco

    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, NICO.power_on_keyframe)
    mujoco.mj_resetDataKeyframe(model, data, key)
    steps_per_tick = int(round(CONTROL_PERIOD_S / model.opt.timestep))
    for ctrl in controls:
        data.ctrl[:] = ctrl
        mujoco.mj_step(model, data, nstep=steps_per_tick)
    return int(sum(w.number for w in data.warning))
