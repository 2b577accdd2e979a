"""The arm's taped segments: found by colour, each one's axis in an image, and the arm taped in the
rendered scene."""

import numpy as np
import pytest
from nico._core import sim
from nico._core.vision import CameraModel
from nico.body.arm_tape import tape_arm
from nico.body.kinematics import ArmKinematics
from nico.core import arm_segments, vision

GREY = (120, 120, 120)


def _image(*boxes):
    """A grey 240x320 RGB image with each (rgb in [0, 1], rows, cols) box painted."""
    image = np.full((240, 320, 3), GREY, np.uint8)
    for rgb, rows, cols in boxes:
        image[rows, cols] = np.round(np.array(rgb) * 255)
    return image


def _bar(angle_deg, length=120, width=16, centre=(160.0, 120.0)):
    """(H, W) bool: a bar of ``length`` x ``width`` px through ``centre`` (u, v) at ``angle_deg``."""
    v, u = np.mgrid[0:240, 0:320]
    a = np.radians(angle_deg)
    du, dv = u - centre[0], v - centre[1]
    along, across = du * np.cos(a) + dv * np.sin(a), -du * np.sin(a) + dv * np.cos(a)
    return (np.abs(along) <= length / 2) & (np.abs(across) <= width / 2)


PINHOLE = CameraModel.from_fovy(320, 240, 65.0)  # no lens distortion: pixels are their own ideal


def test_each_tape_is_found_by_its_colour_and_nothing_grey_is():
    tape = arm_segments.TAPE_RGB
    image = _image(
        (tape["upper"], slice(10, 30), slice(10, 60)), (tape["lower"], slice(100, 140), slice(200, 220))
    )
    masks = {s: arm_segments.colour_mask(image, rgb) for s, rgb in tape.items()}
    assert masks["upper"].sum() == 20 * 50 and masks["upper"][10:30, 10:60].all()
    assert masks["lower"].sum() == 40 * 20 and masks["lower"][100:140, 200:220].all()
    assert arm_segments.tape_pixels(image) == {"upper": 1000, "lower": 800}


@pytest.mark.parametrize("angle", [0.0, 30.0, 75.0, 120.0])
def test_the_axis_of_a_bar_is_its_direction(angle):
    axis = arm_segments.image_axis(PINHOLE, _bar(angle))
    expected = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
    assert abs(axis.direction @ expected) == pytest.approx(1.0, abs=1e-4)
    assert axis.centre_px == pytest.approx([160.0, 120.0], abs=0.5)


def test_a_blob_that_shows_no_direction_has_no_axis():
    assert arm_segments.image_axis(PINHOLE, _bar(20.0, length=30, width=30)) is None  # as wide as long
    assert arm_segments.image_axis(PINHOLE, _bar(20.0, length=8, width=2)) is None  # too few pixels
    stub = _bar(0.0, length=200, width=40, centre=(160.0, 235.0))  # a bar cut lengthwise by the bottom edge
    assert arm_segments.image_axis(PINHOLE, stub) is None
    cut = _bar(80.0, length=200, width=16, centre=(160.0, 220.0))  # cut across: its direction is still seen
    assert arm_segments.image_axis(PINHOLE, cut) is not None


def test_the_angle_to_a_target_is_measured_along_the_axis_towards_the_hand():
    axis = arm_segments.ImageAxis(np.array([100.0, 100.0]), np.array([1.0, 0.0]))
    hand_right, hand_left = [150.0, 100.0], [50.0, 100.0]
    target = [200.0, 200.0]  # 45 deg below the axis, ahead of the hand on the right
    assert arm_segments.angle_to_deg(axis, hand_right, target) == pytest.approx(45.0)
    assert arm_segments.angle_to_deg(axis, hand_left, target) == pytest.approx(135.0)


def test_the_taped_arm_renders_in_its_colours_and_the_untaped_one_has_none():
    arm = ArmKinematics()
    renderer = sim.CameraRenderer(arm.world)
    rig = vision.peripheral_rig_from_model(320)
    rng = np.random.default_rng(2)
    postures = [t for t in arm.random_posture_deg(rng, 200) if vision.perceive_point(rig, arm(t)).visible][:5]

    def pixels():
        counts = []
        for theta in postures:
            arm(theta)
            counts.append(arm_segments.tape_pixels(np.asarray(renderer.render(arm.robot.right_camera))))
        return counts

    assert all(c == {"upper": 0, "lower": 0} for c in pixels())
    tape_arm(arm.world)
    taped = pixels()
    assert sum(c["lower"] for c in taped) > 1000  # the hand is in view: so is most of the lower arm
