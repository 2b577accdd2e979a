"""Reaching and pointing: ITGA (thesis Table 4.1) and pointing at the singularity (§5.2).

The controller is C++ (``nico._core``, Eigen only); this module only shapes the arguments. Units follow
the thesis: joint angles in degrees, positions in mm.

``forward`` and ``jacobian`` may each be an ``Rbfn`` (its ``predict`` / ``jacobian`` then run in C++
with no Python round-trip), the Rbfn's bound ``predict`` / ``jacobian`` method (same fast path), or any
Python callable θ (d,) -> x (3,) / J (3, d). So the four variants of Eq. 4.9-4.12 are
``itga(net, net, ...)``, ``itga(net, J, ...)``, ``itga(f, net, ...)`` and ``itga(f, J, ...)``.

Settings are the C++ option classes — :class:`ItgaOptions`, :class:`PointOptions` (a
:class:`TruncationOptions`), :class:`ReachControllerOptions` — whose defaults are the C++ ones, and the
named settings of :mod:`presets` (C++ control/presets.hpp). Each function takes ``options=`` and any of
their fields as a keyword, which overrides it.

``ReachController`` is the same algorithm one iteration per control tick (what ``nico-reach`` runs at
10 Hz); batch and tick-wise forms share their step functions in C++.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from nico._core import (
    FinePhaseOptions,
    HeadCompensation,
    HeadCompensationOptions,
    ItgaOptions,
    JointLimits,
    PointOptions,
    ReachControllerOptions,
    ReachResult,
    ReachState,
    ReachTick,
    StopReason,
    TruncationOptions,
    condition_number,
    controller_options,
    pointing_angle,
    presets,
    shoulder_from_model,
)
from nico._core import ReachController as _CoreReachController
from nico._core import itga as _core_itga
from nico._core import point as _core_point

__all__ = [
    "FinePhaseOptions",
    "HeadCompensation",
    "HeadCompensationOptions",
    "ItgaOptions",
    "JointLimits",
    "PointOptions",
    "ReachController",
    "ReachControllerOptions",
    "ReachResult",
    "ReachState",
    "ReachTick",
    "StopReason",
    "TruncationOptions",
    "condition_number",
    "controller_options",
    "itga",
    "point",
    "pointing_angle",
    "presets",
    "shoulder_from_model",
]

Feedback = Callable[[np.ndarray], "np.ndarray | None"]


def _limits(joint_limits, d: int | None) -> JointLimits:
    """JointLimits from a (d, 2) array or a pair of length-d sequences (None entries: unlimited)."""
    if isinstance(joint_limits, np.ndarray) and joint_limits.ndim == 2:
        if joint_limits.shape != (d, 2):
            raise ValueError(f"joint_limits must have shape ({d}, 2), got {joint_limits.shape}")
        return JointLimits(lower=joint_limits[:, 0], upper=joint_limits[:, 1])
    bounds = zip(("lower", "upper"), joint_limits, strict=True)
    return JointLimits(**{k: np.asarray(v, float).ravel() for k, v in bounds if v is not None})


def _with(options, fields: dict, joint_limits=None, d: int | None = None, step_size=None, max_steps=None):
    """A copy of ``options`` with ``fields`` changed and, when given, ``joint_limits``, ``step_size`` and
    ``max_steps`` (None: the options' own)."""
    given = {"limits": None if joint_limits is None else _limits(joint_limits, d)}
    given.update(step_size=step_size, max_steps=max_steps)
    return options.replace(**fields, **{k: v for k, v in given.items() if v is not None})


def _vector(x, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, got shape {a.shape}")
    return a


def itga(
    forward,
    jacobian,
    theta0: Sequence[float] | np.ndarray,
    target: Sequence[float] | np.ndarray,
    step_size: float | None = None,
    max_steps: int | None = None,
    feedback: Feedback | None = None,
    joint_limits=None,
    *,
    options: ItgaOptions | None = None,
    **fields,
) -> ReachResult:
    """Reach ``target`` (mm) from ``theta0`` (deg) with the Incremental Trajectory Generation Algorithm.

    Table 4.1: each step moves the estimate x~ by at most ``step_size`` mm towards the target via
    Δθ = J#Δx, J# = Jᵀ(JJᵀ + damping²I)⁻¹; θ is clamped into ``joint_limits`` ((d, 2) array or
    ``(lower, upper)``); x~ is ``feedback(θ)`` when that returns a position (Eq. 4.13/5.5), else
    ``forward(θ)``. Stops after the first step with α = 1 (``converged``) or after ``max_steps``
    (``converged`` False). ``options`` (an :class:`ItgaOptions`, e.g. ``presets.feedback_phase()``) and
    ``fields`` (any of its fields) set the rest, and the options' own ``step_size`` and ``max_steps`` hold
    unless given: ``tolerance`` > 0 keeps taking α = 1 steps until
    ‖target − x~‖ ≤ tolerance; ``null_space(θ)`` adds (I − J#J)·z (Eq. 4.6; fold gain and sign into z);
    ``redistribute_at_limits`` (beyond the thesis) holds a joint the step would push past its limit at the
    limit and re-solves the rest of Δx over the other joints, so a pinned joint cannot stall the reach;
    ``confirm_arrival`` (beyond the thesis) ends the reach after the α = 1 step only if the new x~ lies
    within ``step_size`` of the target, else goes on; ``max_joint_step`` > 0 (deg) scales a step down until
    no joint moves more than that, and its α with it (so it is no arrival). Non-finite θ0 or target raise
    ValueError; a model returning NaN raises RuntimeError.
    """
    theta0 = _vector(theta0, "theta0")
    options = _with(options or ItgaOptions(), fields, joint_limits, theta0.size, step_size, max_steps)
    return _core_itga(forward, jacobian, theta0, _vector(target, "target"), options, feedback)


def point(
    forward,
    jacobian,
    theta0: Sequence[float] | np.ndarray,
    target: Sequence[float] | np.ndarray,
    step_size: float | None = None,
    max_steps: int | None = None,
    feedback: Feedback | None = None,
    joint_limits=None,
    *,
    shoulder: Sequence[float] | np.ndarray | None = None,
    options: PointOptions | None = None,
    **fields,
) -> ReachResult:
    """Reach for ``target``, pointing at it when it is out of reach (§5.2, Eq. 5.8/5.9).

    ITGA as in :func:`itga` while κ(J) ≤ ``kappa_threshold``; above it the ``elbow_columns``
    (0-based) are dropped and the other joints follow Δθ' = (J'ᵀJ')⁻¹J'ᵀΔx with the elbow frozen
    (``latch``: for the rest of the movement). ``options`` (a :class:`PointOptions`, e.g.
    ``presets.aimed_pointing(shoulder_estimate)``; ``step_size``, ``max_steps`` as for :func:`itga`) and
    ``fields`` (any of its fields) set the rest: beyond
    the thesis, ``stall_steps`` > 0 also starts pointing when the distance to the target shrank by less
    than ``stall_mm`` over the last ``stall_steps`` steps (a failed reach), ``damping`` damps J'# as well
    as J#, and ``shoulder_estimate`` (mm, the robot's own estimate, e.g. :func:`shoulder_from_model`) aims
    the pointing steps at the hand's place on the estimate→target line instead of at the target (C++
    shoulder_aim.hpp). ``stop_reason`` is a :class:`StopReason`: CONVERGED (reachable after all), ALIGNED,
    SINGULAR or MAX_STEPS; ``truncated`` marks the pointing steps. With ``shoulder`` (mm, evaluation only
    — the controller never uses it) the result gets ``pointing_angle``: degrees between
    shoulder→x~(final) and shoulder→target.
    """
    theta0 = _vector(theta0, "theta0")
    target = _vector(target, "target")
    options = _with(options or PointOptions(), fields, joint_limits, theta0.size, step_size, max_steps)
    result = _core_point(forward, jacobian, theta0, target, options, feedback)
    if shoulder is not None:
        hand = result.positions[-1] if result.steps else result.position_start
        result.pointing_angle = pointing_angle(_vector(shoulder, "shoulder"), hand, target)
    return result


class ReachController(_CoreReachController):
    """The streaming form of :func:`itga` / :func:`point`: one Table 4.1 iteration per control tick.

    ``set_target(x)`` (mm; NaN/inf raise ValueError and leave the controller ``REJECTED``, idle), then
    each ``tick(theta, perceived_hand=None)`` steps once from the measured ``theta`` (deg) — x~ is the
    perceived hand when given (Eq. 4.13), else ``forward(theta)`` — and returns a :class:`ReachTick`:
    ``command`` (deg, clamped into ``joint_limits``), ``moved``, ``state`` (:class:`ReachState`),
    ``steps``, ``predicted`` (mm), ``distance``, ``condition_number``, ``visual_feedback``, ``error``.
    A NaN joint state holds the last command. Feeding each command back as the next ``theta`` gives
    the path of ``itga`` (or of ``point`` with ``pointing=True``) with the same arguments.
    ``forward`` / ``jacobian`` as for :func:`itga`; ``num_joints`` is needed only when neither the
    limits nor an Rbfn tell it. ``options`` is a :class:`ReachControllerOptions` (e.g.
    ``controller_options(presets.aimed_pointing(s))``); ``pointing`` turns pointing on (default
    :class:`TruncationOptions`) or off; ``fields`` are fields of :class:`ItgaOptions` or, with pointing,
    of :class:`TruncationOptions`. With a ``tolerance`` or ``confirm_arrival``, whether a step arrived is
    decided on the next tick's x~, which then holds (``CONVERGED``, ``moved`` False) or steps on.
    With ``options.fine`` (a :class:`FinePhaseOptions`) every reach runs §4.3's two phases: blind on
    ``options.itga`` until f~ predicts the hand within ``switch_mm``, then the fine steps with the perceived
    hand towards ``set_target``'s ``fine_target``; ``tick.fine_phase`` says when to perceive the hand.
    ``take_imu(utime, rate, neck_deg)`` feeds head gyro samples: targets and the seen hand are then rotated
    into the frame the model learned (thesis Eq. 5.4, ``options.head``: :class:`HeadCompensationOptions`).
    """

    def __init__(
        self,
        forward,
        jacobian,
        joint_limits=None,
        step_size: float | None = None,
        max_steps: int | None = None,
        *,
        num_joints: int | None = None,
        options: ReachControllerOptions | None = None,
        pointing: bool | None = None,
        **fields,
    ) -> None:
        options = (options or ReachControllerOptions()).replace()
        if pointing is not None:
            options.pointing = (options.pointing or TruncationOptions()) if pointing else None
        truncation = {k: fields.pop(k) for k in list(fields) if k in TruncationOptions.fields}
        if truncation:
            if options.pointing is None:
                raise TypeError(f"{', '.join(truncation)}: settings of pointing, which is off")
            options.pointing = options.pointing.replace(**truncation)
        rows = None if joint_limits is None else len(joint_limits)
        options.itga = _with(options.itga, fields, joint_limits, rows, step_size, max_steps)
        super().__init__(forward, jacobian, options, num_joints)
