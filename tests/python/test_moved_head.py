"""Reaching after the head turned: the targets every turned head sees, the eyes' translation that the gyro
cannot undo, and the summary's headline."""

import numpy as np
from nico.core import vision
from nico.experiments.thesis import moved_head


def test_every_target_is_seen_with_the_head_fixed_and_at_every_turn():
    config = moved_head.MovedHeadConfig(targets=5, angles_deg=(5.0, 30.0), seed=1)
    world, directions = moved_head.targets(config)
    assert world.shape == (5, 3) and directions.shape == (5,)
    head = moved_head.TurnedHead()
    rig = vision.peripheral_rig_from_model(320)
    options = vision.AnalyticOptions(quantise=False, border_margin_px=config.border_margin_px)
    for target, direction in zip(world, directions, strict=True):
        for turn in ({}, moved_head.turn(5.0, direction), moved_head.turn(30.0, direction)):
            x = moved_head.to_eye_mm(head.eye_from_world(turn), target)
            assert vision.perceive_point(rig, x, options).visible
    again, _ = moved_head.targets(config)
    assert np.array_equal(world, again)  # seeded


def test_the_eyes_translate_with_the_turn_since_they_sit_off_the_necks_axes():
    head = moved_head.TurnedHead()
    assert head.eye_translation_mm({}) < 1e-6
    small, large = (head.eye_translation_mm(moved_head.turn(a, 0.7)) for a in (5.0, 30.0))
    assert 0.0 < small < large
    assert 4.0 < large / small < 7.0  # about proportional to the angle


def test_the_headline_reads_the_15_degree_blind_reaches():
    config = moved_head.MovedHeadConfig(targets=1, angles_deg=(15.0, 30.0), feedback_angles_deg=(15.0,))
    rows = [
        {
            "target": 0,
            "arm": arm,
            "angle_deg": angle,
            "feedback": feedback,
            "seen": True,
            "error_mm": error,
            "feedback_ticks": int(feedback),
            "head_rotation_deg": 15.0,
        }
        for arm, angle, feedback, error in [
            ("reference", 0.0, False, 2.0),
            ("reference", 0.0, True, 1.0),
            ("compensated", 15.0, False, 20.0),
            ("uncompensated", 15.0, False, 60.0),
            ("compensated", 30.0, False, 70.0),
            ("uncompensated", 30.0, False, 65.0),
            ("compensated", 15.0, True, 1.2),
            ("uncompensated", 15.0, True, 3.0),
        ]
    ]
    h = moved_head.headline(moved_head.summary(rows, config, np.array([0.0])))
    assert h["moved_head_compensated_mean_mm"] == 20.0
    assert h["moved_head_uncompensated_mean_mm"] == 60.0
    assert h["moved_head_reference_mean_mm"] == 2.0
    assert h["moved_head_feedback_compensated_mean_mm"] == 1.2
    assert abs(h["moved_head_compensated_over_uncompensated"] - 1 / 3) < 1e-12
    assert h["moved_head_compensated_below_uncompensated_every_angle"] is False  # 30°: 70 > 65
