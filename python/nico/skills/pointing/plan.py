"""Pointing at what is out of reach (thesis §5.2, Eq. 5.8/5.9, Fig. 5.9): the controller's settings, the
targets of the experiments, the shoulder estimate the aimed steps use, and the score (the arm line's angle).
"""

from __future__ import annotations

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import control, learning, vision


def pointing_targets(
    arm: ArmKinematics,
    rig: vision.StereoRig,
    count: int,
    rng: np.random.Generator,
    border_margin_px: float = 0.0,
) -> np.ndarray:
    """Out-of-reach targets the arm can point at [mm]: on the line from the shoulder through the hand of a
    random near-straight arm (shoulder joints anywhere in their ranges), 400–700 mm from the shoulder, and
    seen by both cameras (as the objects across a table of Ch. 6 are), as is that arm's hand: the pointing
    posture lies where babbling, which keeps only seen hands, taught the forward model. The target's centre
    lies ``border_margin_px`` inside both images."""
    shoulder = arm.shoulder_mm()
    targets = []
    for _ in range(10000 * count):
        theta = arm.random_posture_deg(rng)
        theta[2:] = [rng.uniform(0.0, 20.0), 0.0, 0.0, 0.0]  # elbow nearly straight, wrist neutral
        direction = arm(theta) - shoulder
        target = shoulder + rng.uniform(400.0, 700.0) * direction / np.linalg.norm(direction)
        if _seen(rig, target, border_margin_px) and _seen(rig, arm(theta)):
            targets.append(target)
            if len(targets) == count:
                return np.array(targets)
    raise RuntimeError(f"found only {len(targets)} pointing targets of {count}")


def _seen(rig: vision.StereoRig, point_mm: np.ndarray, border_margin_px: float = 0.0) -> bool:
    options = vision.AnalyticOptions(quantise=False, border_margin_px=border_margin_px)
    return vision.perceive_point(rig, point_mm, options).visible


def shoulder_estimate(net: learning.Rbfn) -> np.ndarray:
    """The shoulder centre [mm] as the robot finds it in its forward model (control.shoulder_from_model),
    for pointing's aim (``control.presets.aimed_pointing``)."""
    return control.shoulder_from_model(net)


def point_at(
    net: learning.Rbfn,
    arm: ArmKinematics,
    target: np.ndarray,
    step_size: float = 10.0,
    aim: bool = False,
    **fields,
) -> control.ReachResult:
    """§5.2: ITGA(f̃,J̃) that, once κ(J̃) passes the threshold or the reach stalls, drives the two shoulder
    joints alone (J' is 3×2 as in the thesis): the elbow and — on Nico's six-joint arm — the wrist columns
    are dropped; damped in both phases (``control.presets.damped_pointing``). By default J̃'#(xt − x̃) as in
    Eq. 5.9. With ``aim`` (beyond the thesis; ``presets.aimed_pointing``) the shoulder steps aim the hand at
    its place on the line from the shoulder — as f̃ places it (shoulder_estimate, unless given) — through
    the target, so the arm ends on that line although J̃'s columns point a few degrees off near the
    stretched arm. ``fields``: of :func:`control.point`."""
    estimate = fields.pop("shoulder_estimate", None)
    if aim and estimate is None:
        estimate = shoulder_estimate(net)
    presets = control.presets
    preset = presets.damped_pointing() if estimate is None else presets.aimed_pointing(estimate)
    return control.point(
        net,
        net,
        arm.mid_range_deg,
        target,
        options=preset,
        step_size=step_size,
        joint_limits=arm.limits_deg,
        **fields,
    )


def pointing_angle_deg(arm: ArmKinematics, theta_deg: np.ndarray, target: np.ndarray) -> float:
    """Angle between the true arm line (shoulder -> hand ball) and the shoulder -> target line [deg]."""
    return float(control.pointing_angle(arm.shoulder_mm(), arm(theta_deg), target))
