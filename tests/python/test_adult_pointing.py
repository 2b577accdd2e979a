"""Adult-like pointing (§5.2's proposal): the elbow found from the forward model alone, the forearm turned
onto the line to the target with the elbow held bent."""

import numpy as np
import pytest
from nico.body.kinematics import ArmKinematics
from nico.core import control, vision
from nico.skills.pointing import plan as pointing
from nico.skills.pointing.adult import ELBOW_COLUMN, adult_point, circumcentre, elbow_from_model


@pytest.fixture(scope="module")
def arm():
    return ArmKinematics()


def test_circumcentre_of_three_points_on_a_circle():
    centre = np.array([1.0, -2.0, 3.0])
    u, v = np.array([1.0, 1.0, 0.0]) / np.sqrt(2), np.array([0.0, 0.0, 1.0])
    points = [centre + 5.0 * (np.cos(a) * u + np.sin(a) * v) for a in (0.3, 1.1, 2.9)]
    assert circumcentre(*points) == pytest.approx(centre, abs=1e-9)


def test_the_elbow_of_the_exact_forward_model_lies_on_the_true_elbow_axis(arm):
    rng = np.random.default_rng(3)
    for _ in range(5):
        theta = arm.random_posture_deg(rng)
        theta[ELBOW_COLUMN] = rng.uniform(30.0, 110.0)  # bent: the two pitch columns are not parallel
        found = elbow_from_model(arm, theta, tuple(arm.limits_deg[ELBOW_COLUMN]))
        j = arm.jacobian(theta)
        axis = np.cross(j[:, 1], j[:, 2])  # the shoulder and elbow pitch axes are parallel
        axis /= np.linalg.norm(axis)
        off = found - arm.elbow_mm(theta)
        # The hand ball's offset along the axis (wrist roll) stays; across the axis the centre is exact.
        assert np.linalg.norm(off - (off @ axis) * axis) < 1.0


def test_adult_pointing_turns_the_forearm_onto_the_target_line_with_the_elbow_bent(arm):
    far = pointing.pointing_targets(
        arm, vision.peripheral_rig_from_model(640, 480), 8, np.random.default_rng(1)
    )
    results = [adult_point(arm, arm.jacobian, arm.mid_range_deg, t, arm.limits_deg) for t in far]
    angles = [
        control.pointing_angle(arm.elbow_mm(r.theta), arm(r.theta), t)
        for r, t in zip(results, far, strict=True)
    ]
    assert np.mean([r.aligned for r in results]) >= 0.75
    assert np.median(angles) < 3.0
    for r in results:
        assert r.theta[ELBOW_COLUMN] == pytest.approx(arm.mid_range_deg[ELBOW_COLUMN])  # held bent
        assert len(r.path) == r.steps + 1  # every posture passed, from the start to the end
        assert r.path[0] == pytest.approx(arm.mid_range_deg) and r.path[-1] == pytest.approx(r.theta)
        assert np.all(r.theta >= arm.limits_deg[:, 0]) and np.all(r.theta <= arm.limits_deg[:, 1])
    infant = [  # pointing.point_at's pointing, with the exact f and J
        control.point(
            arm,
            arm.jacobian,
            arm.mid_range_deg,
            t,
            options=control.presets.damped_pointing(),
            joint_limits=arm.limits_deg,
        ).steps
        for t in far
    ]
    assert np.median([r.steps for r in results]) < np.median(infant)


def test_a_non_finite_target_is_refused(arm):
    with pytest.raises(ValueError, match="finite"):
        adult_point(arm, arm.jacobian, arm.mid_range_deg, np.array([np.nan, 0, 0]), arm.limits_deg)
