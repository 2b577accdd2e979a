"""§5.1, Fig. 5.4: the head-fixed forward model's feedback reach (straight) beside the neck-babbled model's
(curved, the gyro substituting for the neck's proprioception): both reach the same targets from the
mid-range posture with visual feedback at 1 mm steps (Eq. 5.5); the true hand paths are scored by their
curvature and drawn in the trunk-fixed world frame."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import learning, vision
from nico.experiments.figures import pyplot, save_figure
from nico.experiments.path_shape import more_curved, path_length_ratio
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.robot_reacher import world_positions

STEP_MM = 1.0  #: Fig. 5.4's step size
MAX_STEPS = 1000
ARROWS = 4  #: points of the curved path marked with the correct reaching direction


def feedback_paths(net: learning.Rbfn, arm: ArmKinematics, rig: vision.StereoRig, targets) -> dict:
    """Feedback reaches (Eq. 5.5, 1 mm steps) of ``net`` at every target: the true hand paths [mm, eye
    frame] from the start posture, their curvature (largest deviation from the chord over its length) and
    path-over-chord length."""
    feedback = reaching.analytic_feedback(arm, rig)
    results = [
        reaching.reach(net, arm, t, "f~J~", STEP_MM, feedback=feedback, max_steps=MAX_STEPS) for t in targets
    ]
    paths = [np.array([arm(arm.mid_range_deg), *(arm(th) for th in r.path)]) for r in results]
    return {
        "paths": paths,
        "curvature": [reaching.path_curvature(p) for p in paths],
        "length_ratio": [path_length_ratio(p) for p in paths],
        "errors_mm": reaching.final_errors(arm, results, np.asarray(targets)).tolist(),
    }


def compare(head_fixed: dict, neck: dict) -> dict:
    """Fig. 5.4's metrics: both models' median curvature and path-over-chord, their ratios (neck over head
    fixed) and how many targets the neck model's path is more curved on (sign test)."""
    c_fixed, c_neck = float(np.median(head_fixed["curvature"])), float(np.median(neck["curvature"]))
    l_fixed, l_neck = float(np.median(head_fixed["length_ratio"])), float(np.median(neck["length_ratio"]))
    return {
        "curvature_median_head_fixed": c_fixed,
        "curvature_median_neck": c_neck,
        "curvature_ratio": c_neck / c_fixed if c_fixed > 0 else None,
        "length_ratio_median_head_fixed": l_fixed,
        "length_ratio_median_neck": l_neck,
        "final_error_mean_mm_head_fixed": float(np.mean(head_fixed["errors_mm"])),
        "final_error_mean_mm_neck": float(np.mean(neck["errors_mm"])),
        "more_curved": more_curved(head_fixed, neck),
    }


def representative(head_fixed: dict, neck: dict) -> int:
    """The target whose curvature difference (neck minus head fixed) is the median one."""
    difference = np.asarray(neck["curvature"]) - np.asarray(head_fixed["curvature"])
    return int(np.argsort(difference)[len(difference) // 2])


def _chord_offsets(path: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each point's distance along the path's start-to-end chord and from it [mm]."""
    d = path - path[0]
    along = (path[-1] - path[0]) / np.linalg.norm(path[-1] - path[0])
    distance = d @ along
    return distance, np.linalg.norm(d - np.outer(distance, along), axis=1)


def figure(head_fixed: dict, neck: dict, arm: ArmKinematics, target: np.ndarray, i: int, path: Path) -> Path:
    """Fig. 5.4: target ``i``'s two hand paths in the world frame (3-D), beside both curvature
    distributions over all targets."""
    plt = pyplot()
    fig = plt.figure(figsize=(14, 4.4))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    middle = fig.add_subplot(1, 3, 2)
    for label, task, colour in (("head fixed (6 arm DOFs)", head_fixed, "C0"), ("neck, gyro", neck, "C3")):
        world = world_positions(arm, task["paths"][i]) * 1000.0
        c = task["curvature"][i]
        ax.plot(*world.T, "-", color=colour, lw=1.5)
        middle.plot(*_chord_offsets(world), "-", color=colour, lw=1.5, label=f"{label}: curvature {c:.3f}")
    start = world_positions(arm, head_fixed["paths"][i][:1])[0] * 1000.0
    goal = world_positions(arm, target[None])[0] * 1000.0
    # As the thesis marks them: the correct reaching direction (to the target) at points of the curved path
    curved = world_positions(arm, neck["paths"][i]) * 1000.0
    along, _ = _chord_offsets(curved)  # marked at equal shares of the way along the chord
    shares = np.arange(1, ARROWS + 1) / (ARROWS + 1)
    marked = curved[[int(np.argmax(along >= share * along[-1])) for share in shares]]
    towards = goal - marked
    length = 0.15 * np.linalg.norm(goal - start)
    towards *= length / np.maximum(np.linalg.norm(towards, axis=1, keepdims=True), 1e-9)
    ax.quiver(*marked.T, *towards.T, color="k", lw=0.8, arrow_length_ratio=0.3)
    ax.plot(*np.array([start, goal]).T, "k:", lw=1)
    ax.scatter(*start, color="k", s=12)
    ax.scatter(*goal, color="k", marker="*", s=60)
    ax.set(
        xlabel="x [mm]", ylabel="y [mm]", zlabel="z [mm]", title="one target, world frame (dotted: straight)"
    )
    ax.set_aspect("equal")
    middle.set(
        xlabel="along the start → end chord [mm]",
        ylabel="distance from the chord [mm]",
        title="the same paths",
    )
    middle.legend(fontsize=8)
    right = fig.add_subplot(1, 3, 3)
    right.boxplot([head_fixed["curvature"], neck["curvature"]], showfliers=True)
    right.set_xticks([1, 2], ["head fixed", "neck (gyro)"])
    right.set_yscale("log")
    count = len(neck["curvature"])
    right.set(ylabel="curvature (max deviation / chord)", title=f"all {count} targets")
    c_fixed, c_neck = np.median(head_fixed["curvature"]), np.median(neck["curvature"])
    fig.suptitle(
        f"Fig. 5.4: feedback reaching at {STEP_MM:g} mm steps, head-fixed and neck-babbled models\n"
        f"median curvature {c_fixed:.3f} and {c_neck:.3f}: ratio {c_neck / c_fixed:.1f} "
        "(arrows: the correct reaching direction)"
    )
    return save_figure(fig, path)
