"""Pointing's shoulder phase with the step size held at its initial value (thesis §5.2, Fig. 5.9): every step
moves f̃'s hand by the full step size towards its place on the shoulder–target line, however near the line
it already is. The controller (C++ ``point`` with ``presets.aimed_pointing``) shortens the last steps to
the remaining distance instead; this variant is what the thesis saw oscillate on Nico."""

from __future__ import annotations

import numpy as np

from nico.core import control, learning


def hold_step_size(
    net: learning.Rbfn,
    theta_deg: np.ndarray,
    target: np.ndarray,
    options: control.PointOptions,
    steps: int,
) -> np.ndarray:
    """``steps`` shoulder steps from ``theta_deg`` (the elbow and wrist frozen, ``options.elbow_columns``):
    Δx = step_size · (a − x̃)/‖a − x̃‖ with a the point of the line from ``options.shoulder_estimate``
    through ``target`` at x̃'s distance from it, and Δθ' = (J̃'ᵀJ̃' + λ²I)⁻¹J̃'ᵀΔx (λ = options.damping),
    clamped into ``options.limits``. Returns the postures after each step, (steps, d) [deg]."""
    shoulder = np.asarray(options.shoulder_estimate, float)
    towards = (np.asarray(target, float) - shoulder) / np.linalg.norm(np.asarray(target) - shoulder)
    theta = np.asarray(theta_deg, float).copy()
    kept = [i for i in range(theta.size) if i not in set(options.elbow_columns)]
    damping = options.damping**2 * np.eye(len(kept))
    postures = []
    for _ in range(steps):
        x = net.predict(theta)
        miss = shoulder + np.linalg.norm(x - shoulder) * towards - x
        dx = options.step_size * miss / max(np.linalg.norm(miss), 1e-12)
        jp = net.jacobian(theta)[:, kept]
        theta[kept] += np.linalg.solve(jp.T @ jp + damping, jp.T @ dx)
        theta = np.clip(theta, options.limits.lower, options.limits.upper)
        postures.append(theta.copy())
    return np.array(postures)
