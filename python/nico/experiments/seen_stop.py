"""§5.2's conjecture of adult-like pointing, tested: two blind pointing movements — Eq. 5.9's and the
shoulder turn with the elbow held — stopped at the first posture at which the robot sees its lower arm
aligned with the target (``nico.skills.pointing.seen_forearm``), on the kinematic arm with both cameras
rendered at every posture and the arm taped. Scored by the true lower
arm (its geom's axis, directed towards the hand) against the line from it to the target."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from nico._core import sim
from nico.body.arm_tape import tape_arm
from nico.body.kinematics import ArmKinematics
from nico.core import control, learning, vision
from nico.skills.pointing import plan as pointing_plan
from nico.skills.pointing.adult import ELBOW_COLUMN, adult_point
from nico.skills.pointing.seen_forearm import SeenForearm, stop_when_aligned

BENT_DEG = 20.0  #: an elbow at least this far from straight (0 deg) is bent


def true_forearm_angle_deg(arm: ArmKinematics, theta_deg: np.ndarray, target_mm: np.ndarray) -> float:
    """The true lower arm, directed towards the hand, against the line from its centre to the target [deg]."""
    centre, axis = arm.lower_arm_mm(theta_deg)
    return float(control.pointing_angle(centre, centre + axis, target_mm))


def _movements(net: learning.Rbfn, arm: ArmKinematics) -> dict[str, Callable[[np.ndarray], np.ndarray]]:
    """Each movement's postures towards a target: Eq. 5.9's (the thesis's pointing, which stretches the arm)
    and adult-like pointing's (``nico.skills.pointing.adult``: the shoulder turns, the elbow held)."""

    def eq5_9(target):
        result = pointing_plan.point_at(net, arm, target)
        return np.vstack([result.theta_start, *result.path])

    def elbow_held(target):
        return np.array(adult_point(net, net.jacobian, arm.mid_range_deg, target, arm.limits_deg).path)

    return {"eq5_9": eq5_9, "elbow_held": elbow_held}


def run(net: learning.Rbfn, targets: np.ndarray, width: int) -> dict:
    """Per movement and target: the movement (blind) and where the seen lower arm stops it."""
    arm = ArmKinematics()
    tape_arm(arm.world)
    renderer = sim.CameraRenderer(arm.world)
    height = vision.height_of(width)

    def see(theta):
        arm(theta)
        return renderer.render_stereo(width, height, left=arm.robot.left_camera, right=arm.robot.right_camera)

    seen = SeenForearm(vision.peripheral_rig_from_model(width), see)
    runs: dict[str, list[dict]] = {}
    for name, movement in _movements(net, arm).items():
        runs[name] = []
        for t in targets:
            path = movement(t)
            stop = stop_when_aligned(path, t, seen)
            runs[name].append(
                {
                    "steps": len(path) - 1,
                    "stop_step": stop.step,
                    "stopped": stop.aligned,
                    "seen_angle_deg": stop.seen_angle_deg,
                    "seen_postures": stop.seen_postures,
                    "elbow_deg_at_stop": float(stop.theta[ELBOW_COLUMN]),
                    "elbow_deg_at_end": float(path[-1][ELBOW_COLUMN]),
                    "true_forearm_angle_deg_at_stop": true_forearm_angle_deg(arm, stop.theta, t),
                    "true_forearm_angle_deg_at_end": true_forearm_angle_deg(arm, path[-1], t),
                }
            )
    metrics = {name: _summary(r) for name, r in runs.items()}
    return {
        "metrics": {**metrics, "targets": len(targets), "width": width, "bent_deg": BENT_DEG},
        "runs": runs,
    }


def _summary(runs: list[dict]) -> dict:
    stopped = [r for r in runs if r["stopped"]]
    return {
        "stopped_fraction": len(stopped) / len(runs),
        # of the postures looked at (up to each stop), those at which the lower arm and the hand were seen
        "seen_fraction": sum(r["seen_postures"] for r in runs) / sum(r["stop_step"] + 1 for r in runs),
        "stopped_bent_fraction": float(
            np.mean([r["stopped"] and r["elbow_deg_at_stop"] >= BENT_DEG for r in runs])
        ),
        "bent_at_end_fraction": float(np.mean([r["elbow_deg_at_end"] >= BENT_DEG for r in runs])),
        "median_elbow_deg_at_stop": float(np.median([r["elbow_deg_at_stop"] for r in runs])),
        "median_steps_saved": float(np.median([r["steps"] - r["stop_step"] for r in runs])),
        "stopped_true_forearm_angle_deg_mean": (
            float(np.mean([r["true_forearm_angle_deg_at_stop"] for r in stopped])) if stopped else None
        ),
        "end_true_forearm_angle_deg_mean": float(np.mean([r["true_forearm_angle_deg_at_end"] for r in runs])),
    }
