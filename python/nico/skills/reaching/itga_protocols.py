"""Reaching on the simulated Nico (thesis §4.2.3–§5.1, Figs. 4.8–4.10, 5.4): the forward model, ITGA's
variants, the §4.3 protocol.

A forward model f̃ is learned from babbling (``nico.skills.babbling``) with the knee-chosen margin; reaches are
scored by where the true arm ends: the exact kinematics (``nico.body.kinematics``) of the final θ against the
target, in mm. Controllers are the C++ ``nico.itga`` / ``nico.point``; this module only sets up and scores.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import control, learning, vision

#: Margins tried by the knee heuristic [mm] (the size-versus-margin curve of Fig. 4.5).
DEFAULT_MARGINS_MM = np.round(np.arange(0.5, 12.01, 0.25), 2)
#: ITGA's four variants (Eq. 4.9–4.12): which of f and J are learned (~) or exact.
ITGA_VARIANTS = ("f~J~", "f~J", "fJ~", "fJ")


@dataclasses.dataclass
class ForwardModel:
    net: learning.Rbfn
    margin_mm: float
    knee: learning.KneeResult | None
    spread: float
    margins: np.ndarray | None = None  #: the margins tried [mm]
    sizes: np.ndarray | None = None  #: hidden units OLS needs for each (-1: never reached)


#: The margin grid's step when it spans the whole training curve [mm].
CURVE_MARGIN_STEP_MM = 0.5


def train_forward_model(
    theta_deg: np.ndarray,
    x_mm: np.ndarray,
    spread: float = 130.0,
    margins: np.ndarray | None = DEFAULT_MARGINS_MM,
    max_centers: int | None = None,
) -> ForwardModel:
    """f̃: θ -> x by OLS with the margin the knee heuristic picks (no ground truth involved). ``margins=None``
    tries every CURVE_MARGIN_STEP_MM up to the bias-only training RMSE: the whole curve, for samples whose
    noise no margin of DEFAULT_MARGINS_MM reaches (the neck-babbled ones, carrying the head's translation)."""
    if margins is None:
        curve = learning.Rbfn.fit_ols(theta_deg, x_mm, spread, 0.0, max_centers=max_centers).training_curve
        margins = np.arange(CURVE_MARGIN_STEP_MM, curve[0], CURVE_MARGIN_STEP_MM)
    margins = np.asarray(margins, dtype=float)
    sizes = learning.size_margin_curve(theta_deg, x_mm, spread, margins, max_centers=max_centers)
    knee = learning.knee_of_curve(margins, sizes)
    net = learning.Rbfn.fit_ols(theta_deg, x_mm, spread, knee.margin, max_centers=max_centers)
    return ForwardModel(
        net=net, margin_mm=float(knee.margin), knee=knee, spread=spread, margins=margins, sizes=sizes
    )


def variant_functions(name: str, net, arm: ArmKinematics) -> tuple[Callable, Callable]:
    """(forward, jacobian) of one ITGA variant: '~' marks the learned one. ``net`` is an ``Rbfn`` (its bound
    methods keep :func:`nico.itga`'s C++ fast path) or any model with ``predict(θ)`` -> (3,) and
    ``jacobian(θ)`` -> (3, 6) (``nico.skills.forward_models``)."""
    if name not in ITGA_VARIANTS:
        raise ValueError(f"unknown ITGA variant '{name}'; one of {ITGA_VARIANTS}")
    forward = net.predict if name.startswith("f~") else arm
    jacobian = net.jacobian if name.endswith("J~") else arm.jacobian
    return forward, jacobian


def visible_targets(
    arm: ArmKinematics,
    rig: vision.StereoRig,
    count: int,
    rng: np.random.Generator,
    border_margin_px: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """``count`` reachable targets [mm]: the ball at random postures in the joint ranges, kept when both
    cameras would see its centre at least ``border_margin_px`` inside the image (so they lie where babbling
    could learn). Returns (targets, postures [deg])."""
    targets, postures = [], []
    for _ in range(1000 * count):
        theta = arm.random_posture_deg(rng)
        x = arm(theta)
        options = vision.AnalyticOptions(quantise=False, border_margin_px=border_margin_px)
        if vision.perceive_point(rig, x, options).visible:
            targets.append(x)
            postures.append(theta)
            if len(targets) == count:
                return np.array(targets), np.array(postures)
    raise RuntimeError(f"found only {len(targets)} visible targets of {count}")


def reach(
    net,
    arm: ArmKinematics,
    target: np.ndarray,
    variant: str = "f~J~",
    step_size: float = 10.0,
    feedback: Callable | None = None,
    tolerance: float = 0.0,
    max_steps: int = 300,
    redistribute_at_limits: bool = True,
    confirm_arrival: bool = False,
    max_joint_step: float = 0.0,
) -> control.ReachResult:
    """One ITGA reach from the mid-range posture with ``net``'s f̃ and J̃ where ``variant`` learns them
    (``net``: see :func:`variant_functions`). A joint the step would push past its limit is held there
    and the others take up the rest of the step (``redistribute_at_limits``, beyond Table 4.1's plain
    clamp, which let one of 100 targets stall 87 mm short). ``confirm_arrival``, ``max_joint_step``: see
    :func:`nico.itga`."""
    forward, jacobian = variant_functions(variant, net, arm)
    return control.itga(
        forward,
        jacobian,
        arm.mid_range_deg,
        target,
        step_size=step_size,
        max_steps=max_steps,
        feedback=feedback,
        joint_limits=arm.limits_deg,
        tolerance=tolerance,
        redistribute_at_limits=redistribute_at_limits,
        confirm_arrival=confirm_arrival,
        max_joint_step=max_joint_step,
    )


def analytic_feedback(arm: ArmKinematics, rig: vision.StereoRig) -> Callable[[np.ndarray], np.ndarray | None]:
    """Visual feedback (Eq. 4.13): the hand at θ as the stereo cameras would perceive it, or None."""

    def perceived(theta: np.ndarray) -> np.ndarray | None:
        o = vision.perceive_point(rig, arm(theta))
        return np.asarray(o.estimate.position_mm) if o.visible else None

    return perceived


def final_errors(arm: ArmKinematics, results: list[control.ReachResult], targets: np.ndarray) -> np.ndarray:
    """Where the true arm ends against each target [mm]."""
    return np.array([np.linalg.norm(arm(r.theta) - t) for r, t in zip(results, targets, strict=True)])


def protocol_4_3(
    net: learning.Rbfn,
    arm: ArmKinematics,
    target: np.ndarray,
    fine_rig: vision.StereoRig,
    switch_mm: float = 50.0,
    coarse_step: float = 10.0,
    fine_step: float = 5.0,
    tolerance: float = 0.0,
) -> tuple[control.ReachResult, control.ReachResult]:
    """§4.3: blind 10 mm steps until the predicted distance is below 50 mm, then 5 mm steps with the hand
    perceived at 640×480 whenever visible, with ``control.presets.feedback_phase``'s arrival check and
    joint-step bound.
    Returns the (coarse, fine) phases."""
    coarse = reach(net, arm, target, "f~J~", coarse_step)
    path = np.asarray(coarse.path) if len(coarse.path) else arm.mid_range_deg[None]
    predicted = np.linalg.norm(net.predict(path) - target, axis=1)
    near = np.flatnonzero(predicted < switch_mm)
    theta_switch = path[near[0]] if near.size else np.asarray(coarse.theta)
    fine = control.itga(
        net,
        net,
        theta_switch,
        target,
        options=control.presets.feedback_phase(),
        step_size=fine_step,
        max_steps=300,
        feedback=analytic_feedback(arm, fine_rig),
        joint_limits=arm.limits_deg,
        tolerance=tolerance,
        redistribute_at_limits=True,
    )
    return coarse, fine


def path_curvature(path_mm: np.ndarray) -> float:
    """Largest distance of a path from its start-to-end chord, over the chord's length (0: straight)."""
    path = np.asarray(path_mm, dtype=float)
    if len(path) < 3:
        return 0.0
    chord = path[-1] - path[0]
    length = np.linalg.norm(chord)
    if length < 1e-9:
        return 0.0
    offsets = path - path[0]
    along = offsets @ chord / length
    deviation = np.linalg.norm(offsets - np.outer(along, chord / length), axis=1)
    return float(deviation.max() / length)
