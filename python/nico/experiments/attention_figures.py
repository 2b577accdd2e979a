"""The joint-attention figures: social delays (Fig. 6.7), head-velocity curves (Fig. 6.6), head-pose samples
(Fig. 6.8), the mixed test set as the learner places it on the table (Fig. 6.9)."""

from __future__ import annotations

import math

import numpy as np

from nico.experiments.figures import pyplot, save_figure
from nico.experiments.thesis_numbers import thesis
from nico.skills.attention.caregiver import OBJECTS_MM
from nico.skills.attention.embodied import Episode
from nico.skills.attention.protocols import OBJECT_NAMES


def delay_figure(measured: np.ndarray, path):
    """Histogram of the measured social delays beside the thesis's Gaussian (Fig. 6.7)."""
    plt = pyplot()
    values = measured[np.isfinite(measured)]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.hist(
        values, bins=25, density=True, alpha=0.7, label=f"ours {values.mean():.2f} ± {values.std():.2f} s"
    )
    t = np.linspace(0, max(5.0, values.max()), 200)
    mean, sd = thesis("fig6_7_social_delay.mean_s"), thesis("fig6_7_social_delay.sd_s")
    ax.plot(
        t,
        np.exp(-0.5 * ((t - mean) / sd) ** 2) / (sd * math.sqrt(2 * math.pi)),
        "k--",
        label=f"thesis N({mean:g}, {sd:g})",
    )
    ax.set(xlabel="social delay [s]", ylabel="density", title="Social delay (Fig. 6.7)")
    ax.legend(fontsize=8)
    return save_figure(fig, path)


def velocity_figure(episodes: list[Episode], box_frames: int, path, per_subject: int = 3):
    """Head-velocity curves around pointing completion, the first few episodes of each subject (Fig. 6.6)."""
    plt = pyplot()
    subjects = sorted({e.subject for e in episodes})
    fig, axes = plt.subplots(len(subjects), 1, figsize=(6, 2.2 * len(subjects)), squeeze=False)
    for ax, subject in zip(axes[:, 0], subjects, strict=True):
        for e in [e for e in episodes if e.subject == subject][:per_subject]:
            ax.plot(e.times_s, e.filtered_speed(box_frames), lw=1)
            ax.axvline(e.measured_delay_s(box_frames), color="0.6", lw=0.8, ls=":")
        ax.axvline(0.0, color="k", lw=1)
        ax.set(
            ylabel="head speed [deg/s]", title=f"caregiver {subject}: rendered head pose, box {box_frames}"
        )
    axes[-1, 0].set_xlabel("time since pointing completion [s] (dotted: measured social delay)")
    fig.tight_layout()
    return save_figure(fig, path)


def samples_figure(samples: dict, path):
    """The head-pose samples the robot collected (left, by the object it pointed at) and the evaluation's
    (right, by the object the caregiver looked at), as yaw and pitch (Fig. 6.8)."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(9, 4), sharex=True, sharey=True)
    train_x, train_objects = samples["train"]
    test_x, trials = samples["test"]
    colours = dict(zip(OBJECT_NAMES, plt.get_cmap("tab10").colors, strict=False))
    for ax, x, objects, title in (
        (axes[0], train_x, train_objects, "learning samples (object pointed at)"),
        (axes[1], test_x, [t[0] for t in trials], "evaluation (object looked at)"),
    ):
        for name in OBJECT_NAMES:
            rows = np.array([o == name for o in objects], bool)
            if rows.any():
                ax.scatter(x[rows, 0], x[rows, 1], s=14, color=colours[name], label=name)
        ax.set(xlabel="head yaw [deg]", title=title)
        ax.invert_yaxis()
    axes[0].set_ylabel("head pitch [deg] (down)")
    axes[0].legend(fontsize=7, title="object")
    fig.suptitle("Head poses from rendered frames (Fig. 6.8)")
    fig.tight_layout()
    return save_figure(fig, path)


def table_figure(predicted_xz: np.ndarray, answers: list[str], truth: list[str], path):
    """Fig. 6.9: each test head pose mapped by the learner onto the table's X–Z plane [mm], shaded by the
    nearest object (the answer), a diamond where that is not the object looked at; the objects as red
    crosshairs. X runs right to left, as the robot faces the table (Fig. 6.2's layout)."""
    plt = pyplot()
    palette = [c for k, c in enumerate(plt.get_cmap("tab10").colors) if k != 3]  # red marks the objects
    colours = dict(zip(OBJECT_NAMES, palette, strict=False))
    wrong = np.array([a != t for a, t in zip(answers, truth, strict=True)])
    fig, ax = plt.subplots(figsize=(6, 4.6))
    for name in OBJECT_NAMES:
        for miss, marker in ((False, "o"), (True, "D")):
            rows = np.array([a == name for a in answers]) & (wrong == miss)
            if rows.any():
                ax.scatter(
                    *predicted_xz[rows].T, s=22, marker=marker, color=colours[name], edgecolor="k", lw=0.5
                )
    for name in OBJECT_NAMES:
        x, _, z = OBJECTS_MM[name]
        ax.plot(x, z, "r+", ms=16, mew=2)
        ax.annotate(name, (x, z), textcoords="offset points", xytext=(8, 6), color="r", fontsize=9)
    ax.scatter([], [], marker="D", color="0.5", edgecolor="k", label=f"misclassified ({wrong.sum()})")
    ax.scatter([], [], marker="o", color="0.5", edgecolor="k", label=f"recognised ({(~wrong).sum()})")
    ax.invert_xaxis()
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(
        xlabel="X on the table [mm] (robot's left ←)",
        ylabel="Z, away from the robot [mm]",
        title=f"Mixed test set of {len(truth)} on the table (Fig. 6.9)",
    )
    ax.legend(fontsize=8, loc="lower right")
    return save_figure(fig, path)
