"""Fig. 5.10: the right camera's babbling frames with the arm taped, and each segment's share."""

import numpy as np
import pytest
from nico.body.kinematics import ArmKinematics
from nico.core import vision
from nico.experiments import arm_visibility


def test_the_frames_count_each_segment_and_the_figure_shows_them(tmp_path):
    arm = ArmKinematics()
    rig = vision.peripheral_rig_from_model(320)
    rng = np.random.default_rng(5)
    seen = [t for t in arm.random_posture_deg(rng, 300) if vision.perceive_point(rig, arm(t)).visible][:30]
    hidden = arm.random_posture_deg(rng)
    hidden[:] = np.degrees(arm.robot.arm_rest)  # hanging: out of both cameras' view
    result = arm_visibility.run(np.array([*seen, hidden]), 160, seed=1)
    m = result["metrics"]
    assert m["frames"] == 31 and m["width"] == 160
    assert len(result["frames"]) == arm_visibility.FIGURE_FRAMES
    assert result["frames"][0].shape == (120, 160, 3)
    assert m["arm_seen_fraction"] < 1.0  # the hanging arm
    assert m["lower_share_mean"] + m["upper_share_mean"] == pytest.approx(1.0)
    assert 0.0 <= m["lower_dominant_fraction"] <= 1.0 and m["image_fraction_lower_mean"] > 0.0
    path = arm_visibility.figure(result, tmp_path / "fig5_10.png")
    assert path.stat().st_size > 10_000
