"""The hand ball located in rendered peripheral images by each of ``vision.BALL_METHODS``, on the same
frames: the kinematic arm (no motors) set to each posture, both cameras rendered once per resolution and
every method's pipeline run on that pair. Scored against the true ball centre in the eye frame."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from nico._core import sim
from nico.body.kinematics import PERIPHERAL_CAMERAS, ArmKinematics
from nico.core import vision


def ball_errors(
    theta_deg: np.ndarray,
    truth_mm: np.ndarray,
    widths: Sequence[int],
    methods: Sequence[str] = vision.BALL_METHODS,
    progress: Callable[[int, int], None] = lambda done, total: None,
) -> dict[int, dict[str, np.ndarray]]:
    """Per width and method, the error [mm] at each posture (NaN where that method did not see the ball)."""
    arm = ArmKinematics()
    renderer = sim.CameraRenderer(arm.world)
    pipelines = {
        w: {m: vision.ball_pipeline(vision.peripheral_rig_from_model(w), method=m) for m in methods}
        for w in widths
    }
    errors = {w: {m: np.full(len(theta_deg), np.nan) for m in methods} for w in widths}
    for i, (theta, truth) in enumerate(zip(theta_deg, truth_mm, strict=True)):
        arm(theta)
        for w in widths:
            left, right = (renderer.render(c, w, vision.height_of(w)) for c in PERIPHERAL_CAMERAS)
            for m, pipeline in pipelines[w].items():
                o = pipeline.locate(left, right, "hand_ball")
                if o.visible:
                    errors[w][m][i] = np.linalg.norm(np.asarray(o.position_mm) - truth)
        progress(i + 1, len(theta_deg))
    return errors
