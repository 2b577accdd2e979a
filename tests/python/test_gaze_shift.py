"""The caregivers' population model: every parameter drawn within its stated range, Stahl's eye-only range,
head turns with a bell-shaped velocity whose peak lies on the head's main sequence, and seeds that repeat."""

import numpy as np
import pytest
from nico.skills.attention import caregiver as cg
from nico.skills.attention import gaze_shift as gs

#: The head's main sequence over 10-60 deg (Zangemeister et al. 1981; Guitton & Volle 1987): peak velocity
#: about 2-8 deg/s per degree of amplitude.
MAIN_SEQUENCE_PER_S = (2.0, 8.0)


def test_every_parameter_has_a_source_and_is_drawn_within_its_range():
    rng = np.random.default_rng(0)
    people = [gs.draw_parameters(rng) for _ in range(400)]
    for name, spread in gs.POPULATION.items():
        assert spread.source and spread.low <= spread.mean <= spread.high, name
        values = np.array([p[name] for p in people])
        assert values.min() >= spread.low and values.max() <= spread.high, name
        assert values.std() > 0.2 * min(spread.sd, (spread.high - spread.low) / 4), name  # people differ
    for subject in cg.SUBJECTS.values():
        assert set(subject.parameters) == set(gs.POPULATION)
        assert all(gs.POPULATION[k].low <= v <= gs.POPULATION[k].high for k, v in subject.parameters.items())


def test_the_head_stays_still_within_the_eye_only_range_and_grows_linearly_beyond():
    eye_only, gain = np.array([15.0, 10.0]), np.array([0.8, 0.6])
    assert gs.head_angles(np.array([14.0, -9.0]), eye_only, gain) == pytest.approx([0.0, 0.0])
    assert gs.head_angles(np.array([-35.0, 30.0]), eye_only, gain) == pytest.approx([-16.0, 12.0])


def _speed(response, t):
    angles = gs.pose_angles(response.head(t))
    return np.linalg.norm(np.gradient(angles, t, axis=0), axis=1)


@pytest.mark.parametrize("name", list(cg.SUBJECTS))
def test_a_head_turn_is_bell_shaped_with_its_peak_on_the_main_sequence(name):
    response = cg.Caregiver(cg.SUBJECTS[name], seed=3).respond("LL")
    start = response.settle_s - response.turn_s
    t = np.linspace(start - 0.3, response.settle_s + 0.3, 601)
    speed = _speed(response, t)
    amplitude = float(np.linalg.norm(gs.pose_angles(response.head_target)))
    assert amplitude >= 10.0  # LL lies beyond every caregiver's eye-only range
    peak = int(np.argmax(speed))
    # One hump, peaking near mid-turn, rising through the turn's first part and falling through its last.
    assert abs(t[peak] - (start + response.turn_s / 2)) < 0.15 * response.turn_s
    turning = (t > start) & (t < response.settle_s)
    rising, falling = np.diff(speed[turning & (t <= t[peak])]), np.diff(speed[turning & (t >= t[peak])])
    assert np.mean(rising > 0) > 0.9 and np.mean(falling < 0) > 0.9
    low, high = MAIN_SEQUENCE_PER_S
    assert low * amplitude < speed[peak] < high * amplitude
    # At rest before and after the turn, the head only sways: slowly.
    assert speed[t < start - 0.05].max() < 5.0 and speed[t > response.settle_s + 0.05].max() < 5.0


def test_the_eyes_lead_and_rest_on_a_point_of_the_object():
    response = cg.Caregiver(cg.SUBJECTS["ben"], seed=4).respond("R")
    onset = response.settle_s - response.turn_s
    assert np.allclose(response.gaze(onset - response.eye_lead_s - 0.01)[0], cg.REFERENCE_POSE)
    assert np.allclose(response.gaze(onset + response.saccade_s)[0], response.gaze_target)
    centre = cg.direction_to(cg.OBJECTS_MM["R"])
    off = np.degrees(np.arccos(np.clip(response.gaze_target @ centre, -1, 1)))
    assert 0.0 < off < 3.0  # a point on the 35-mm cube, not its centre


def test_seeds_repeat_and_differ():
    def draw(seed):
        r = cg.Caregiver(cg.SUBJECTS["cleo"], seed).respond("M")
        return np.concatenate([[r.settle_s, r.turn_s, r.dwell_s], r.head(np.linspace(-2, 5, 50)).ravel()])

    assert np.array_equal(draw(5), draw(5))
    assert not np.allclose(draw(5), draw(6))
    assert cg.draw_subjects(("a", "b")) == cg.draw_subjects(("a", "b"))
    assert cg.draw_subjects(("a",), seed=1)["a"] != cg.draw_subjects(("a",), seed=2)["a"]


def test_replacing_a_parameter_checks_its_name():
    subject = cg.SUBJECTS["dan"].replace(wrong_object_p=0.0)
    assert subject.parameters["wrong_object_p"] == 0.0 and subject.name == "dan"
    with pytest.raises(ValueError, match="head_share"):
        cg.SUBJECTS["dan"].replace(head_share=0.5)
