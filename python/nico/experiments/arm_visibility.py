"""§5.2, Fig. 5.10: what the right camera sees of the arm during motor babbling. The babbling postures are
rendered with the upper and the lower arm taped (``nico.body.arm_tape``), and each segment's share of the
taped pixels is counted in every frame; 25 frames drawn at random make the figure."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nico._core import sim
from nico.body.arm_tape import tape_arm
from nico.body.kinematics import ArmKinematics
from nico.core import arm_segments, vision
from nico.core.robot_description import NICO, RobotDescription
from nico.experiments.figures import pyplot, save_figure

FIGURE_FRAMES = 25  #: as the thesis shows, 5 x 5
BARELY_SEEN = 0.1  #: a segment with less than this share of the taped pixels is barely seen


def run(theta_deg: np.ndarray, width: int, seed: int, robot: RobotDescription = NICO) -> dict:
    """Every posture of ``theta_deg`` (babbling's, [deg]) rendered at ``width`` by the right camera with the
    head at the babbling posture: per frame each segment's pixels; their summary; the figure's frames."""
    arm = ArmKinematics(robot=robot)
    tape_arm(arm.world, robot)
    renderer = sim.CameraRenderer(arm.world)
    shown = set(np.random.default_rng(seed).choice(len(theta_deg), min(FIGURE_FRAMES, len(theta_deg)), False))
    pixels, frames = [], []
    for i, theta in enumerate(theta_deg):
        arm(theta)
        image = np.asarray(renderer.render(robot.right_camera, width, vision.height_of(width)))
        pixels.append(arm_segments.tape_pixels(image))
        if i in shown:
            frames.append(image)
    upper = np.array([p["upper"] for p in pixels], float)
    lower = np.array([p["lower"] for p in pixels], float)
    taped = upper + lower
    seen = taped > 0
    lower_share = lower[seen] / taped[seen]
    metrics = {
        "frames": len(theta_deg),
        "width": width,
        "arm_seen_fraction": float(seen.mean()),
        "lower_dominant_fraction": float(np.mean(lower > upper)),
        "lower_share_mean": float(lower_share.mean()) if seen.any() else None,
        "upper_share_mean": float(1.0 - lower_share.mean()) if seen.any() else None,
        "upper_barely_seen_fraction": float(np.mean(upper < BARELY_SEEN * np.maximum(taped, 1.0))),
        "image_fraction_lower_mean": float(lower.mean() / (width * vision.height_of(width))),
        "image_fraction_upper_mean": float(upper.mean() / (width * vision.height_of(width))),
    }
    shares = [
        p["lower"] / (p["upper"] + p["lower"]) if p["upper"] + p["lower"] else None
        for i, p in enumerate(pixels)
        if i in shown
    ]
    return {"metrics": metrics, "frames": frames, "frame_lower_shares": shares}


def figure(result: dict, path: Path) -> Path:
    """Fig. 5.10: the frames in a grid, each titled with the lower arm's share of the taped pixels seen."""
    plt = pyplot()
    frames = result["frames"]
    side = int(np.ceil(np.sqrt(len(frames))))
    fig, axes = plt.subplots(side, side, figsize=(2.0 * side, 1.6 * side), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for ax, image, share in zip(axes.flat, frames, result["frame_lower_shares"], strict=False):
        ax.imshow(image)
        ax.set_title("no taped arm seen" if share is None else f"lower arm {share:.0%}", fontsize=7)
    m = result["metrics"]
    fig.suptitle(
        f"Fig. 5.10: the right camera during babbling, upper arm red, lower arm pink\n"
        f"lower arm dominant in {m['lower_dominant_fraction']:.0%} of {m['frames']} frames",
        fontsize=9,
    )
    return save_figure(fig, path)
