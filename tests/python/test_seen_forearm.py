"""Pointing stopped on the lower arm the robot sees (§5.2's conjecture of adult-like pointing): the seen
angle against the true lower arm in rendered stereo pairs, and the stopping rule on a path."""

import numpy as np
import pytest
from nico._core import sim
from nico.body.arm_tape import tape_arm
from nico.body.kinematics import ArmKinematics
from nico.core import vision
from nico.skills.pointing.seen_forearm import TOLERANCE_DEG, SeenForearm, stop_when_aligned

AHEAD_MM = 500.0  #: the targets lie this far beyond the lower arm's centre, as pointing's do


@pytest.fixture(scope="module")
def arm():
    arm = ArmKinematics()
    tape_arm(arm.world)
    return arm


@pytest.fixture(scope="module")
def seen(arm):
    renderer = sim.CameraRenderer(arm.world)

    def see(theta):
        arm(theta)
        return renderer.render_stereo(320, 240, left=arm.robot.left_camera, right=arm.robot.right_camera)

    return SeenForearm(vision.peripheral_rig_from_model(320), see)


def _on_the_line(arm, theta):
    centre, axis = arm.lower_arm_mm(theta)
    return centre + AHEAD_MM * axis


def _off_the_line(arm, theta, degrees):
    """A target ``degrees`` off the lower arm's line, turned across the camera's view of it."""
    centre, axis = arm.lower_arm_mm(theta)
    across = np.cross(axis, centre)
    across /= np.linalg.norm(across)
    a = np.radians(degrees)
    return centre + AHEAD_MM * (np.cos(a) * axis + np.sin(a) * across)


@pytest.fixture(scope="module")
def seen_postures(arm, seen):
    """20 random postures at which the robot sees its lower arm and hand in both images."""
    rng = np.random.default_rng(4)
    found = []
    while len(found) < 20:
        theta = arm.random_posture_deg(rng)
        if seen.angle_deg(theta, _on_the_line(arm, theta)) is not None:
            found.append(theta)
    return found


def test_the_seen_lower_arm_points_where_the_true_one_does(arm, seen, seen_postures):
    aligned = np.array([seen.angle_deg(q, _on_the_line(arm, q)) for q in seen_postures])
    off = np.array([seen.angle_deg(q, _off_the_line(arm, q, 15.0)) for q in seen_postures], dtype=float)
    assert np.median(aligned) < 5.0
    assert np.mean(aligned < TOLERANCE_DEG) >= 0.3  # the thick, foreshortened lower arm is seen a few deg off
    assert np.nanmedian(off) > 2.0 * np.median(aligned)
    assert np.mean(off[np.isfinite(off)] < TOLERANCE_DEG) < 0.1


def test_pointing_stops_at_the_first_posture_seen_aligned(arm, seen, seen_postures):
    at = next(q for q in seen_postures if seen.angle_deg(q, _on_the_line(arm, q)) < TOLERANCE_DEG)
    target = _on_the_line(arm, at)
    away = next(q for q in seen_postures if (seen.angle_deg(q, target) or 0.0) > 10.0)  # seen, not aligned
    stop = stop_when_aligned([away, at, away], target, seen)
    assert (stop.step, stop.aligned) == (1, True)
    assert stop.theta == pytest.approx(at)
    assert stop.seen_angle_deg < TOLERANCE_DEG and stop.seen_postures == 2
    never = stop_when_aligned([away, away], target, seen)
    assert (never.step, never.aligned, never.seen_postures) == (1, False, 2)


def test_a_bad_target_or_path_is_refused(seen, seen_postures):
    with pytest.raises(ValueError, match="finite"):
        stop_when_aligned(seen_postures[:1], np.array([np.nan, 0.0, 500.0]), seen)
    with pytest.raises(ValueError, match="empty"):
        stop_when_aligned([], np.array([0.0, 0.0, 500.0]), seen)
