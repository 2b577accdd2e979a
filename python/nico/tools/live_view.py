"""The simulated robot babbling live in MuJoCo's passive viewer (``nico view``).

The C++ core simulates; the viewer is the PyPI engine's (``nico.tools.engines``), so every 10 Hz tick the
core's joint positions and mocap bodies are copied into the PyPI model's data and the window is synced. The
robot is powered on and calibrated first (lock-step, before the run is shown), then babbles: random postures
of the right arm, each held until the encoders settle, as ``nico babble`` moves it.
"""

from __future__ import annotations

import os
import threading
import time
import warnings
from collections.abc import Callable

import numpy as np

from nico.body.kinematics import ARM_JOINTS
from nico.core.paths import scene_path
from nico.robot.handle import Robot
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.tools import engines

#: The viewer's camera: docs/robot.png's (azimuth, elevation [deg], distance [m], look-at point [m]), a little
#: further back so that the whole arm's workspace is in view.
CAMERA = (150.0, -18.0, 1.0, (0.08, -0.05, 0.95))
NO_DISPLAY_HINT = (
    "To see a run without a display, record it instead: nico develop, reach, point or attend with --video."
)


class NoDisplay(RuntimeError):
    """The viewer cannot open here; the message says why and what to do instead."""


def display_problem() -> str | None:
    """Why no window can open here, or None: neither DISPLAY nor WAYLAND_DISPLAY is set, or GLFW (the
    viewer's windows) cannot initialise on it. Asked first because the viewer ends the process when GLFW
    fails."""
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return "no display: neither DISPLAY nor WAYLAND_DISPLAY is set"
    import glfw

    with warnings.catch_warnings(record=True) as errors:
        warnings.simplefilter("always")
        opened = glfw.init()
    if not opened:
        why = "; ".join(str(e.message) for e in errors) or "glfwInit failed"
        return f"the viewer cannot open a window: {why}"
    glfw.terminate()
    return None


class Mirror:
    """Copies the core simulator's state (joint positions, mocap poses) into a PyPI (MjModel, MjData) of the
    same scene, whose kinematics then place every body as the core has it."""

    def __init__(self, robot: Robot, model, data):
        import mujoco

        world = robot.sim.world
        self.robot, self.model, self.data = robot, model, data
        self.qpos = [
            model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n)]
            for n in world.joint_names
        ]
        self.mocap = {
            model.body(b).name: model.body_mocapid[b]
            for b in range(model.nbody)
            if model.body_mocapid[b] >= 0
        }

    def __call__(self) -> None:
        import mujoco

        self.data.qpos[self.qpos] = self.robot.sim.world.joint_positions
        for name, index in self.mocap.items():
            pose = self.robot.sim.truth.body_pose(name)
            self.data.mocap_pos[index] = pose.position
            self.data.mocap_quat[index] = pose.quaternion
        mujoco.mj_kinematics(self.model, self.data)


def babble(
    robot: Robot,
    on_tick: Callable[[], None],
    running: Callable[[], bool],
    seed: int,
    seconds: float,
) -> int:
    """Random right-arm postures, each held until the encoders settle (``BabbleConfig``'s settling), while
    ``running()`` and for at most ``seconds`` of simulated time (0: no limit); ``on_tick`` after every tick.
    Returns the postures reached."""
    config = BabbleConfig(seed=seed)
    rng = np.random.default_rng(seed)
    world = robot.sim.world
    ranges = {j.name: (j.range_min, j.range_max) for j in world.joints}
    start, postures = world.time, 0
    while running() and (seconds <= 0 or world.time - start < seconds):
        robot.command_positions({n: rng.uniform(*ranges[n]) for n in ARM_JOINTS})
        robot.tick_until_still(config.settle_deg, config.settle_ticks, min_ticks=2, on_tick=on_tick)
        postures += 1
    return postures


def view(scene: str = "reach", seed: int = 0, seconds: float = 0.0, speed: float = 1.0) -> dict:
    """Opens the viewer on ``scene`` (raises NoDisplay when it cannot), readies the robot and babbles at
    ``speed`` simulated seconds per second until the window closes or ``seconds`` have been simulated."""
    problem = display_problem()
    if problem:
        raise NoDisplay(problem)
    import mujoco.viewer

    model, data = engines.load_pypi(scene_path(scene))
    before = set(threading.enumerate())
    window = mujoco.viewer.launch_passive(model, data, show_left_ui=False, show_right_ui=False)
    viewer_threads = set(threading.enumerate()) - before
    with window.lock():
        window.cam.azimuth, window.cam.elevation, window.cam.distance, window.cam.lookat[:] = CAMERA
    try:
        robot = ready_robot(BabbleConfig(seed=seed, scene=scene))
        mirror = Mirror(robot, model, data)
        clock = {"wall": time.perf_counter(), "sim": robot.sim.world.time}

        def show() -> None:
            mirror()
            window.sync()
            ahead = (robot.sim.world.time - clock["sim"]) / speed - (time.perf_counter() - clock["wall"])
            if ahead > 0:
                time.sleep(ahead)

        show()
        postures = babble(robot, show, window.is_running, seed, seconds)
    finally:
        window.close()
        # The viewer's thread is a daemon: killed at exit while it tears its window down, it can crash.
        for thread in viewer_threads:
            thread.join(timeout=10.0)
    return {"postures": postures, "sim_s": robot.sim.world.time - clock["sim"]}
