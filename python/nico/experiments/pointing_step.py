"""§5.2, Fig. 5.9: the arm oscillates about the shoulder–target line when pointing's step size keeps its
initial value, and settles on it when the steps shorten near the line. Both start where the C++ ``point``
(aimed at the shoulder as f̃ places it) drops the elbow; the adaptive run is that controller's own shoulder
phase (held where it stops), the fixed one ``nico.skills.pointing.fixed_step``. The shoulder phase of
Eq. 5.9 as the thesis writes it (``aim=False``, whose step toward the far target is never shortened) is
counted too. Scored on the true hand against the true shoulder–target line."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import control, learning
from nico.experiments.figures import pyplot, save_figure
from nico.skills.pointing import fixed_step
from nico.skills.pointing import plan as pointing_plan

HOLD_STEPS = 40  #: shoulder steps compared (4 s of the robot's 10 Hz control)
OSCILLATING = 4  #: sign changes of the offset that count as oscillating (two swings across the line)


def signed_offsets(arm: ArmKinematics, postures: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The true hand's offset from the shoulder–target line [mm], signed along its direction at the first
    posture (a sign change is a crossing of the line)."""
    shoulder = arm.shoulder_mm()
    axis = (target - shoulder) / np.linalg.norm(target - shoulder)
    d = np.array([arm(q) for q in postures]) - shoulder
    across = d - np.outer(d @ axis, axis)
    reference = across[0] / max(np.linalg.norm(across[0]), 1e-12)
    return across @ reference


def sign_changes(offsets: np.ndarray) -> int:
    s = np.sign(offsets)
    return int(np.sum(s[1:] * s[:-1] < 0))


def _phase(result: control.ReachResult, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """(the posture before the first shoulder step, the shoulder phase held at its end to ``steps``)."""
    path = np.asarray(result.path)
    truncated = np.asarray(result.truncated, bool)
    k = int(np.argmax(truncated)) if truncated.any() else len(path)
    start = path[k - 1] if k > 0 else np.asarray(result.theta_start)
    phase = path[k : k + steps] if k < len(path) else start[None]
    held = np.vstack([phase, np.repeat(phase[-1:], steps - len(phase), axis=0)])
    return start, held


def _score(arm: ArmKinematics, start: np.ndarray, phase: np.ndarray, target: np.ndarray) -> dict:
    offsets = signed_offsets(arm, np.vstack([start, phase]), target)
    return {"offsets_mm": offsets, "sign_changes": sign_changes(offsets)}


def run(net: learning.Rbfn, arm: ArmKinematics, targets: np.ndarray, steps: int = HOLD_STEPS) -> dict:
    """Per target the three shoulder phases' offsets and sign changes, and their summary."""
    estimate = pointing_plan.shoulder_estimate(net)
    limits = control.JointLimits(lower=arm.limits_deg[:, 0], upper=arm.limits_deg[:, 1])
    options = control.presets.aimed_pointing(estimate).replace(limits=limits)
    runs: dict[str, list] = {"adaptive": [], "fixed": [], "eq5_9": []}
    for t in targets:
        aimed = pointing_plan.point_at(net, arm, t, aim=True, shoulder_estimate=estimate)
        start, adaptive = _phase(aimed, steps)
        runs["adaptive"].append(_score(arm, start, adaptive, t))
        runs["fixed"].append(_score(arm, start, fixed_step.hold_step_size(net, start, t, options, steps), t))
        start, unaimed = _phase(pointing_plan.point_at(net, arm, t, aim=False), steps)
        runs["eq5_9"].append(_score(arm, start, unaimed, t))
    summary = {name: _summary(scored) for name, scored in runs.items()}
    metrics = {**summary, "steps": steps, "step_mm": options.step_size, "targets": len(targets)}
    return {"metrics": metrics, "runs": runs}


def _summary(scored: list[dict]) -> dict:
    changes = np.array([s["sign_changes"] for s in scored])
    # the swing about the line once settled: the offsets' RMS over the second half of the phase
    rms = [float(np.sqrt(np.mean(s["offsets_mm"][len(s["offsets_mm"]) // 2 :] ** 2))) for s in scored]
    return {
        "sign_changes_median": float(np.median(changes)),
        "oscillating_fraction": float(np.mean(changes >= OSCILLATING)),
        "late_rms_offset_mm_median": float(np.median(rms)),
    }


def figure(result: dict, path: Path) -> Path:
    """Fig. 5.9: the hand's signed offset from the shoulder–target line along the shoulder phase, every
    target (thin) and the first (bold), step size held and shortened."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    held = f"step size held at {result['metrics']['step_mm']:g} mm"
    titles = {"fixed": held, "adaptive": "step shortened near the line (controller)"}
    for ax, (name, title) in zip(axes, titles.items(), strict=True):
        m = result["metrics"][name]
        for k, s in enumerate(result["runs"][name]):
            ax.plot(s["offsets_mm"], color="C3" if name == "fixed" else "C0", lw=2 if k == 0 else 0.5)
        ax.axhline(0.0, color="k", lw=1)
        ax.set(
            xlabel="shoulder step",
            title=f"{title}\nmedian {m['sign_changes_median']:g} crossings, "
            f"{m['oscillating_fraction']:.0%} oscillate",
        )
        ax.set_yscale("symlog", linthresh=1.0)
    axes[0].set_ylabel("hand's offset from the shoulder–target line [mm]")
    fig.suptitle("Fig. 5.9: pointing about the shoulder–target line", fontsize=10)
    return save_figure(fig, path)
