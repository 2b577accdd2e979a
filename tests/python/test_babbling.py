"""Motor babbling on the simulated Nico: what is kept, how it is perceived, the gyro-derived
head rotation, and the dataset file."""

import zipfile

import numpy as np
import pytest
from nico.body.kinematics import ARM_JOINTS
from nico.core import vision
from nico.core.geometry import rotation_matrices, rotation_vector
from nico.skills.babbling import (
    BabbleConfig,
    BabbleDataset,
    DatasetError,
    babble,
)


@pytest.fixture(scope="module")
def analytic():
    return babble(BabbleConfig(samples=40, perception="analytic", seed=3))


def test_analytic_samples_are_seen_and_within_the_quantisation_bound(analytic):
    assert len(analytic) == 40
    assert analytic.theta_deg.shape == (40, len(ARM_JOINTS))
    rig = vision.peripheral_rig_from_model(320, 240)
    bounds = vision.perception_errors(rig, analytic.truth_mm)["bound_mm"]
    assert np.all(analytic.perception_error_mm <= bounds + 1e-9)
    # About a third of random arm postures show the ball to both cameras from the babble keyframe.
    assert 0.15 < analytic.stats["visible_fraction"] < 0.6
    # Head fixed: nothing integrated; the eye frame only gives a little under the arm's swings (the neck
    # servos are stiff, not rigid), a millimetre or two at the ball.
    assert np.allclose(analytic.head_rotation, 0.0)
    assert np.allclose(analytic.truth_start_frame_mm, analytic.truth_mm, atol=3.0)


def test_theta_is_what_the_encoders_read_within_joint_ranges(analytic):
    limits = np.degrees([[-0.2618, 1.5708], [-0.5236, 2.618], [0, 2.3562], [-1.5708, 1.5708]])
    assert np.all(analytic.theta_deg[:, :4] >= limits[:, 0] - 1.0)
    assert np.all(analytic.theta_deg[:, :4] <= limits[:, 1] + 1.0)
    assert np.ptp(analytic.theta_deg, axis=0).min() > 20.0  # every joint babbles


def test_rendered_samples_by_outline_reject_partly_hidden_balls_the_centroid_keeps():
    d = babble(BabbleConfig(samples=12, perception="rendered", seed=4, ball_method="outline"))
    assert len(d) == 12
    # Fitted outlines of whole balls: a few mm at most (hidden ones would be off by up to ~30 mm).
    assert d.perception_error_mm.max() < 6.0
    assert np.median(d.perception_error_mm) < 2.5
    # The thesis's centroid (the default) cannot tell a partly hidden ball: from the same postures it keeps
    # the samples sooner, and its worst is worse.
    centroid = babble(BabbleConfig(samples=12, perception="rendered", seed=4))
    assert centroid.config["ball_method"] == "centroid"
    assert centroid.stats["attempts"] < d.stats["attempts"]
    assert centroid.perception_error_mm.max() > d.perception_error_mm.max()


def test_neck_babbling_gyro_rotation_matches_the_true_head_rotation():
    # An ideal gyro: what is left is the integration of the reports alone.
    d = babble(
        BabbleConfig(samples=25, perception="analytic", neck=True, neck_range=0.2, seed=5, ideal_gyro=True)
    )
    true_angle = np.degrees(np.linalg.norm(d.true_head_rotation, axis=1))
    assert true_angle.max() > 3.0  # the head did turn
    error = np.degrees(np.linalg.norm(d.head_rotation - d.true_head_rotation, axis=1))
    assert error.max() < 0.5
    # x' = R x undoes the rotation; what remains is the neck's translation, much less than the rotation did.
    rotated = np.linalg.norm(d.x_start_frame_mm - d.truth_start_frame_mm, axis=1)
    unrotated = np.linalg.norm(d.x_mm - d.truth_start_frame_mm, axis=1)
    assert np.mean(rotated) < 0.7 * np.mean(unrotated)
    assert (
        d.stats["gyro_error_deg_max"] == pytest.approx(d.gyro_error_deg.max())
        and d.gyro_error_deg.max() < 0.5
    )


def test_neck_babbling_with_the_default_adxrs150_gyro_reports_its_error():
    d = babble(BabbleConfig(samples=25, perception="analytic", neck=True, neck_range=0.2, seed=5))
    true_angle = np.degrees(np.linalg.norm(d.true_head_rotation, axis=1))
    error = d.gyro_error_deg
    assert d.stats["gyro_error_deg_mean"] == pytest.approx(error.mean())
    # The part's scale factors (within 8 %) and noise: worse than the ideal gyro, a small part of the turn.
    assert error.max() > 0.05
    assert error.mean() < 0.2 * true_angle.mean()


def test_dataset_round_trips_and_rejects_bad_files(analytic, tmp_path):
    path = analytic.save(tmp_path / "babble.npz")
    loaded = BabbleDataset.load(path)
    assert np.array_equal(loaded.theta_deg, analytic.theta_deg)
    assert loaded.config["perception"] == "analytic"
    assert loaded.stats == analytic.stats
    with pytest.raises(DatasetError, match="no such dataset"):
        BabbleDataset.load(tmp_path / "missing.npz")
    corrupt = tmp_path / "corrupt.npz"
    corrupt.write_bytes(path.read_bytes()[:200])
    with pytest.raises(DatasetError, match="not a readable"):
        BabbleDataset.load(corrupt)
    bad = tmp_path / "nan.npz"
    broken = BabbleDataset(**{**analytic.__dict__, "x_mm": np.full_like(analytic.x_mm, np.nan)})
    broken.save(bad)
    with pytest.raises(DatasetError, match="x_mm"):
        BabbleDataset.load(bad)
    raw = tmp_path / "raw.npz"  # a member that is not a .npy array: np.load gives back its bytes
    with zipfile.ZipFile(path) as source, zipfile.ZipFile(raw, "w") as target:
        for item in source.namelist():
            target.writestr(item, b"plain bytes" if item == "theta_deg.npy" else source.read(item))
    with pytest.raises(DatasetError, match="theta_deg"):
        BabbleDataset.load(raw)


def test_bad_configuration_is_refused():
    with pytest.raises(ValueError, match="perception"):
        babble(BabbleConfig(perception="telepathy"))
    with pytest.raises(ValueError, match="width"):
        babble(BabbleConfig(width=300))
    with pytest.raises(ValueError, match="ball_method"):
        babble(BabbleConfig(ball_method="hough"))


def test_rotation_helpers_are_inverse():
    rng = np.random.default_rng(0)
    for v in rng.normal(size=(20, 3)):
        v *= 2.5 / np.linalg.norm(v) * rng.uniform()
        assert np.allclose(rotation_vector(rotation_matrices(v[None])[0]), v, atol=1e-9)
