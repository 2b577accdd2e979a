"""``NicoJointAttention-v0``: the caregiver loop of thesis Ch. 6 as a Gymnasium environment.

One step is one frame of the joint-attention module (``AttentionConfig.frame_rate``, 10 frames/s). The robot
chooses where to look: at its caregiver's face, where it sees her head pose, or at one of the six objects on
the table (§6.2, ``caregiver.OBJECTS_MM``), where it does not. ``initiator`` sets who starts the trial:

- "caregiver" (the default; §6.3.2's evaluation trial): she looks at an object of her own choosing, her head
  starting to turn 0-1 s after the reset.
- "robot" (§6.2's learning episode): the robot may also point at an object, once per episode. The point takes
  ``point_s`` and she follows it after her social delay (``Caregiver.respond``), to the object the robot
  meant or, with a ``pointing_model``, to the one its arm line passes closest to.

She attends to the object she looks at while her eyes rest on it (within ``ATTEND_DEG``); her head turns
only part of the way there, and not at all along an axis where the object lies within her eye-only range
(``caregiver``, ``gaze_shift``). ``reward``:

- "answer" (the default; the thesis's evaluation): the robot's first look at an object ends the episode and
  pays 1 when she attends to that object then, else 0.
- "shared": 1 for every frame in which both attend to the same object; the robot may look back and forth.

The episode ends when she has turned back to the robot; it is cut at 100 frames. Each episode's caregiver is
drawn from ``subjects`` (all five of ``caregiver.SUBJECTS`` by default).

Observed: her head pose as the robot perceives it, (yaw, pitch) [deg] from the reference pose
(``protocols.pose_angles``), only while the robot looks at her (zeros and ``head_seen`` 0 otherwise); by the
noisy-truth estimator by default (``protocols.noisy`` with ``pose_noise_deg``: the fast path), or with
``head_pose="rendered"`` estimated from the foveal camera's image of her rendered head
(``head_pose.HeadPoseCamera``). Also the robot's own gaze; with ``cue="head+eyes"`` her eye direction (the
noisy-truth one, as in the protocols); with the robot initiating, what it pointed at and the seconds since
the point completed.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from nico.core import vision
from nico.skills.attention.caregiver import REFERENCE_POSE, SUBJECTS, Caregiver, Response
from nico.skills.attention.protocols import (
    OBJECT_NAMES,
    AttentionConfig,
    indicated_object,
    noisy,
    pose_angles,
)

INITIATORS = ("caregiver", "robot")
REWARDS = ("answer", "shared")
HEAD_POSES = ("noisy", "rendered")
FACE = 0  #: the gaze (and the look action) at the caregiver's face; 1..6 are the objects of OBJECT_NAMES
ATTEND_DEG = 3.0  #: her eyes within this of her object: she attends to it (the objects lie >= 12 deg apart)
ANGLE_BOUND_DEG = 90.0  #: the observation space's bound on a perceived angle
SINCE_POINT_BOUND_S = 60.0  #: ... and on the seconds since the point
ONSET_S = (0.0, 1.0)  #: the caregiver initiating: her head starts to turn this long after the reset [s]


class NicoJointAttentionEnv(gym.Env):
    """Look where the caregiver looks; see the module docstring.

    Parameters
    ----------
    initiator : "caregiver" (she looks on her own) or "robot" (the robot may point, she follows).
    reward : "answer" (the first look at an object ends the episode: 1 if she attends to it) or "shared"
        (1 per frame of shared attention).
    subjects : the caregivers drawn from, names of ``caregiver.SUBJECTS`` (default all five).
    head_pose : "noisy" (noisy truth) or "rendered" (estimated from the rendered foveal image).
    attention : the frame rate, the estimators' errors, the cue, point duration and pointing model.
    face_width : foveal camera width [px] (4:3) of ``head_pose="rendered"`` and of ``render()``.
    render_mode : "rgb_array": ``render()`` returns the foveal camera's image of her head.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        initiator: str = "caregiver",
        reward: str = "answer",
        subjects: list[str] | tuple[str, ...] | None = None,
        head_pose: str = "noisy",
        attention: AttentionConfig | None = None,
        face_width: int = 320,
        render_mode: str | None = None,
    ):
        for name, value, allowed in (
            ("initiator", initiator, INITIATORS),
            ("reward", reward, REWARDS),
            ("head_pose", head_pose, HEAD_POSES),
        ):
            if value not in allowed:
                raise ValueError(f"{name} must be one of {', '.join(allowed)}, got {value!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.subjects = tuple(subjects or SUBJECTS)
        unknown = [s for s in self.subjects if s not in SUBJECTS]
        if unknown:
            raise ValueError(f"unknown subjects {unknown}; the caregivers are {', '.join(SUBJECTS)}")
        self.initiator, self.reward_kind, self.head_pose = initiator, reward, head_pose
        self.config = attention or AttentionConfig()
        self.render_mode, self.face_width = render_mode, face_width
        self.dt = 1.0 / self.config.frame_rate
        self.camera = (
            None  #: the foveal camera on her rendered head (head_pose.HeadPoseCamera), made when used
        )
        self.caregiver: Caregiver | None = None
        self.response: Response | None = None  #: her look; None while the robot has yet to point
        self.offset_s = 0.0  #: the clock when her response's time is 0
        self.clock_s, self.gaze, self.pointed = 0.0, FACE, 0
        self.last_estimate = np.zeros(2)  #: rendered: the last head pose whose features were all found
        self.head_now, self.eyes_now = REFERENCE_POSE, REFERENCE_POSE  #: her true head and eye directions now
        self.attended_now = 0  #: the object she attends to now (1..6), 0 when none
        objects = len(OBJECT_NAMES)
        angles = spaces.Box(-ANGLE_BOUND_DEG, ANGLE_BOUND_DEG, (2,), np.float64)
        observed = {"head": angles, "head_seen": spaces.Discrete(2), "gaze": spaces.Discrete(1 + objects)}
        if self.config.cue == "head+eyes":
            observed["eyes"] = angles
        if initiator == "robot":
            observed["pointed"] = spaces.Discrete(1 + objects)  # 0: not yet
            observed["since_point_s"] = spaces.Box(-1.0, SINCE_POINT_BOUND_S, (1,), np.float64)  # -1: not yet
        self.observation_space = spaces.Dict(observed)
        #: look at her (0), look at object k (1..6), and with the robot initiating point at object k (7..12)
        self.action_space = spaces.Discrete(1 + objects * (2 if initiator == "robot" else 1))

    # ---- gymnasium API -----------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """A caregiver drawn from ``subjects``, with her own random stream drawn from the environment's; the
        robot looks at her."""
        super().reset(seed=seed)
        rng = self.np_random
        subject = SUBJECTS[self.subjects[int(rng.integers(len(self.subjects)))]]
        self.caregiver = Caregiver(subject, int(rng.integers(2**32)))
        self.clock_s, self.gaze, self.pointed, self.last_estimate = 0.0, FACE, 0, np.zeros(2)
        self.response = None
        if self.initiator == "caregiver":
            self.response = self.caregiver.respond(str(rng.choice(OBJECT_NAMES)), self.config.point_s)
            self.offset_s = rng.uniform(*ONSET_S) - (self.response.settle_s - self.response.turn_s)
        self._update()
        return self._observation(), self._info()

    def step(self, action):
        if not self.action_space.contains(action):
            points = ", 7-12: point at them" if self.initiator == "robot" else ""
            raise ValueError(
                f"action must be an integer in 0..{self.action_space.n - 1} (0: look at the caregiver, "
                f"1-6: look at {', '.join(OBJECT_NAMES)}{points}), got {action!r}"
            )
        action, objects = int(action), len(OBJECT_NAMES)
        if action > objects:  # a point; the robot looks back at her while it points
            if not self.pointed:
                self._point(action - objects)
            self.gaze = FACE
        else:
            self.gaze = action
        self.clock_s += self.dt
        self._update()
        reward = float(self.gaze != FACE and self.gaze == self.attended_now)
        answered = self.reward_kind == "answer" and self.gaze != FACE
        return self._observation(), reward, answered or self._look_over(), False, self._info()

    def render(self):
        if self.render_mode == "rgb_array":
            camera = self._camera()
            camera.set_head(self.head_now)
            return camera.render()
        return None

    # ---- the caregiver -------------------------------------------------------------------------------
    def _point(self, target: int) -> None:
        """The robot points at object ``target`` (1..6); she responds from the point's completion."""
        self.pointed = target
        self.offset_s = self.clock_s + self.config.point_s
        meant = OBJECT_NAMES[target - 1]
        self.response = self.caregiver.respond(indicated_object(meant, self.config), self.config.point_s)

    def _her_time(self) -> float:
        return self.clock_s - self.offset_s

    def _update(self) -> None:
        """Her head and eyes at the clock, and what she attends to: the object she looks at while her eyes
        rest on it."""
        r = self.response
        if r is None:
            self.head_now, self.eyes_now, self.attended_now = REFERENCE_POSE, REFERENCE_POSE, 0
            return
        t = self._her_time()
        self.head_now, self.eyes_now = r.head(t)[0], r.gaze(t)[0]
        on = float(self.eyes_now @ r.gaze_target) >= math.cos(math.radians(ATTEND_DEG))
        self.attended_now = 1 + OBJECT_NAMES.index(r.looked_at) if on else 0

    def _look_over(self) -> bool:
        """She has turned back to the robot."""
        r = self.response
        return r is not None and self._her_time() >= r.settle_s + r.dwell_s + r.turn_s

    # ---- the robot's perception ----------------------------------------------------------------------
    def _camera(self):
        if self.camera is None:
            from nico.skills.attention.head_pose import HeadPoseCamera  # renders: only when asked

            self.camera = HeadPoseCamera(self.face_width, vision.height_of(self.face_width))
        return self.camera

    def _perceived_head(self) -> np.ndarray:
        """Her head pose (yaw, pitch) [deg] as the robot's estimator has it now."""
        direction = self.head_now
        if self.head_pose == "noisy":
            return pose_angles(noisy(direction, self.config.pose_noise_deg, self.np_random))[0]
        camera = self._camera()
        camera.set_head(direction)
        pose = camera.estimate()
        if pose.found:
            self.last_estimate = pose_angles(np.asarray(pose.direction))[0]
        return self.last_estimate

    def _observation(self) -> dict:
        seen = self.gaze == FACE
        bound = ANGLE_BOUND_DEG
        observation = {
            "head": np.clip(self._perceived_head(), -bound, bound) if seen else np.zeros(2),
            "head_seen": int(seen),
            "gaze": self.gaze,
        }
        if self.config.cue == "head+eyes":
            perceived = pose_angles(noisy(self.eyes_now, self.config.eye_noise_deg, self.np_random))[0]
            observation["eyes"] = np.clip(perceived, -bound, bound) if seen else np.zeros(2)
        if self.initiator == "robot":
            since = self._her_time() if self.pointed and self._her_time() >= 0.0 else -1.0
            observation["pointed"] = self.pointed
            observation["since_point_s"] = np.array([min(since, SINCE_POINT_BOUND_S)])
        return observation

    def _info(self) -> dict:
        """The truth, for scoring and tests: never part of the observation."""
        r, attended = self.response, self.attended_now
        return {
            "subject": self.caregiver.subject.name,
            "looked_at": "" if r is None else r.looked_at,
            "attended": OBJECT_NAMES[attended - 1] if attended else "",
            "time_s": self.clock_s,
            "head_true_deg": pose_angles(self.head_now)[0],
        }
