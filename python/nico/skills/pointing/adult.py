"""Adult-like pointing, the extension §5.2 proposes: the elbow stays bent and the shoulder turns until the
lower arm — not the whole, stretched arm — lies on the line to the target, and the movement stops there.

The robot has no model of its elbow. It finds it from the forward model f̃ alone: turning only the elbow joint
moves the hand on a circle about the elbow's axis, so the centre of the circle through f̃ at three elbow angles
δ apart is the elbow, and hand minus elbow is the forearm. The controller then steps the shoulder joints
(damped J̃'#, as pointing does) to put the hand where the line from the elbow to the target crosses the
forearm's length.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from nico.core import control

ELBOW_COLUMN = 2  #: θ3, the elbow pitch (its axis is parallel to the shoulder pitch's)
SHOULDER_COLUMNS = (0, 1)  #: θ1, θ2: the joints that turn the forearm


@dataclasses.dataclass
class AdultPointing:
    theta: np.ndarray  #: final posture [deg]
    steps: int
    aligned: bool  #: the forearm angle, as f̃ sees it, fell below the tolerance
    forearm_angle_deg: float  #: the angle at the end between elbow -> hand and elbow -> target, as f̃ sees it
    path: list[np.ndarray]  #: the postures the movement passed, from theta0 to theta [deg]


def circumcentre(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Centre of the circle through three points (3-D)."""
    ab, ac = b - a, c - a
    normal = np.cross(ab, ac)
    return a + (np.cross(normal, ab) * (ac @ ac) + np.cross(ac, normal) * (ab @ ab)) / (2.0 * normal @ normal)


def elbow_from_model(
    forward: Callable[[np.ndarray], np.ndarray],
    theta: np.ndarray,
    elbow_range: tuple[float, float],
    delta=20.0,
) -> np.ndarray:
    """The elbow [mm] as the centre of the circle f̃ traces when only the elbow turns, ±``delta`` deg about
    θ3 (shifted to stay inside ``elbow_range``)."""
    centre = float(np.clip(theta[ELBOW_COLUMN], elbow_range[0] + delta, elbow_range[1] - delta))
    points = []
    for offset in (-delta, 0.0, delta):
        q = np.array(theta, dtype=float)
        q[ELBOW_COLUMN] = centre + offset
        points.append(np.asarray(forward(q), dtype=float))
    return circumcentre(*points)


def adult_point(
    forward: Callable[[np.ndarray], np.ndarray],
    jacobian: Callable[[np.ndarray], np.ndarray],
    theta0: np.ndarray,
    target: np.ndarray,
    limits_deg: np.ndarray,
    step_size: float = 10.0,
    max_steps: int = 200,
    tolerance_deg: float = 3.0,
    damping: float = 0.5,
) -> AdultPointing:
    """Turn the shoulder from ``theta0`` (elbow held) until f̃'s forearm points at ``target`` within
    ``tolerance_deg``. ``limits_deg``: (d, 2) joint limits; a step moves the hand at most ``step_size`` mm."""
    target = np.asarray(target, dtype=float)
    if not np.all(np.isfinite(target)):
        raise ValueError("adult_point: the target must be finite")
    limits = np.asarray(limits_deg, dtype=float)
    elbow_range = tuple(limits[ELBOW_COLUMN])
    columns = list(SHOULDER_COLUMNS)
    theta = np.array(theta0, dtype=float)
    path = [theta.copy()]
    for step in range(max_steps):
        hand = np.asarray(forward(theta), dtype=float)
        elbow = elbow_from_model(forward, theta, elbow_range)
        angle = control.pointing_angle(elbow, hand, target)
        if angle < tolerance_deg:
            return AdultPointing(theta, step, True, angle, path)
        to_target = target - elbow
        aim = elbow + np.linalg.norm(hand - elbow) * to_target / np.linalg.norm(to_target)
        dx = aim - hand
        dx *= min(1.0, step_size / np.linalg.norm(dx))
        j = np.asarray(jacobian(theta), dtype=float)[:, columns]
        theta[columns] += j.T @ np.linalg.solve(j @ j.T + damping**2 * np.eye(3), dx)
        theta = np.clip(theta, limits[:, 0], limits[:, 1])
        path.append(theta.copy())
    angle = control.pointing_angle(elbow_from_model(forward, theta, elbow_range), forward(theta), target)
    return AdultPointing(theta, max_steps, angle < tolerance_deg, angle, path)
