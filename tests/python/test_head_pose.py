"""Head pose from rendered foveal images of the caregiver: the error against the
simulator's truth, the reference pose, a face turned away, bad input."""

import numpy as np
import pytest
from nico.core import vision
from nico.skills.attention import head_pose
from nico.skills.attention.caregiver import REFERENCE_POSE


@pytest.fixture(scope="module")
def camera():
    return head_pose.HeadPoseCamera(640, 480)


def test_features_come_from_the_model():
    features, facing = head_pose.head_model()
    assert [f.name for f in features] == list(head_pose.FEATURE_GEOMS)
    assert facing == pytest.approx([1.0, 0.0, 0.0])
    right, left = features[0].position_mm, features[1].position_mm
    assert right[1] < 0 < left[1]  # the caregiver's right eye is on its -y side


def test_reference_pose_is_minus_z(camera):
    camera.set_head(REFERENCE_POSE)
    assert camera.true_direction() == pytest.approx(REFERENCE_POSE, abs=1e-9)
    pose = camera.estimate()
    assert pose.found, pose.reason
    assert head_pose.angle_deg(pose.direction, REFERENCE_POSE) < 3.0
    assert pose.position_mm[2] == pytest.approx(1100.0, abs=30.0)  # the head 1.1 m away


def test_mean_error_over_caregiver_poses_is_within_the_target():
    result = head_pose.measure_error(n_poses=12, seed=1)
    assert result["found_fraction"] == 1.0
    assert result["mean_deg"] <= 3.0, result


def _looking_aside(neck_pan_deg: float, head_pitch_deg: float) -> head_pose.HeadPoseCamera:
    simulator = head_pose.HeadPoseCamera().simulator
    world = simulator.world
    q = world.joint_positions.copy()
    q[world.joint_index("neck_pan")] = np.radians(neck_pan_deg)
    q[world.joint_index("head_pitch")] = np.radians(head_pitch_deg)
    world.joint_positions = q
    world.forward_kinematics()
    return head_pose.HeadPoseCamera(simulator=simulator)


def test_directions_stay_in_the_home_eye_frame_when_the_robot_looks_elsewhere():
    camera = _looking_aside(3.0, -2.0)
    camera.set_head([0.3, 0.2, -0.93])
    pose = camera.estimate()
    assert pose.found, pose.reason
    assert head_pose.angle_deg(pose.direction, camera.true_direction()) < 1.0


def test_a_face_out_of_view_is_not_found():
    pose = _looking_aside(20.0, 0.0).estimate()
    assert not pose.found
    assert "absent" in pose.reason or "cut" in pose.reason


def test_a_face_turned_away_is_not_found(camera):
    camera.set_head([0.0, 0.0, 1.0])  # the back of the head toward the robot
    pose = camera.estimate()
    assert not pose.found
    assert "caregiver_right_eye absent" in pose.reason
    assert np.isnan(pose.direction).all()


def test_bad_images_are_rejected(camera):
    with pytest.raises(ValueError, match="shape"):
        camera.estimate(np.zeros((480, 640), np.uint8))
    with pytest.raises(ValueError, match="empty"):
        camera.estimate(np.zeros((0, 640, 3), np.uint8))
    with pytest.raises(vision.VisionError, match="640x480"):
        camera.estimate(np.zeros((240, 320, 3), np.uint8))


def test_the_caregivers_view_estimates_every_pose_as_the_whole_scene_does():
    """The view leaves out only what the estimator does not look at: the same pose from each frame, a
    different image only off her (the floor at the horizon, the sky)."""
    whole, view = head_pose.HeadPoseCamera(320, 240), head_pose.HeadPoseCamera(320, 240, view=True)
    for direction in head_pose.random_head_directions(12, np.random.default_rng(3)):
        whole.set_head(direction)
        view.set_head(direction)
        a, b = whole.estimate(), view.estimate()
        assert a.found and b.found
        assert np.array_equal(np.asarray(a.direction), np.asarray(b.direction))
    differ = np.any(whole.render() != view.render(), axis=2)
    assert 0.0 < differ.mean() < 0.5  # the background, not her
