"""Test caregivers beyond the drawn population."""

from nico.skills.attention.caregiver import SUBJECTS, Subject


def head_pointer(name: str = "dan") -> Subject:
    """The caregiver ``name`` with a head that makes the whole gaze shift, steadily, and rests past the
    sampling moment: what the learners can learn almost perfectly."""
    return SUBJECTS[name].replace(
        eye_only_range_yaw_deg=0.0,
        eye_only_range_pitch_deg=0.0,
        head_gain_yaw=1.0,
        head_gain_pitch=1.0,
        dwell_median_s=3.5,
        dwell_log_sd=0.1,
        head_amplitude_cv=0.05,
    )
