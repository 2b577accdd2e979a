"""How people differ when they shift their gaze: the population the simulated caregivers are drawn from.

Each parameter of a caregiver is one draw from a truncated normal whose centre, spread and bounds are the
typical figures of the human gaze-shift literature named beside it, as we recall them (no paper was at hand
to check). None is set to make an experiment's rate or delay come out. Where the literature gives no number
for this setting (a seated adult looking down at objects on a table a robot points at), or we are unsure of
it, the centre is our estimate and says so; the spreads across people are our estimates throughout.

Angles are (yaw, pitch) [deg] from the reference pose (``pose_angles``: yaw atan2(x, -z), pitch atan2(y, -z)
in the eye frame of Fig. 6.5; pitch positive looks down).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np


@dataclasses.dataclass(frozen=True)
class Spread:
    """A population distribution: normal (mean, sd) truncated to [low, high], and where it comes from."""

    mean: float
    sd: float
    low: float
    high: float
    source: str
    estimate: bool = False  #: the centre is ours: no figure of the source's for this setting, or unsure

    def draw(self, rng: np.random.Generator) -> float:
        """One draw within [low, high] (rejection: the normal's shape inside the bounds is kept)."""
        while True:
            value = float(rng.normal(self.mean, self.sd))
            if self.low <= value <= self.high:
                return value


#: The population. Head amplitude per axis follows Stahl's eye-only-range model: within the eye-only range
#: the eyes make the gaze shift alone; beyond it the head turns by ``gain`` times the excess.
POPULATION: dict[str, Spread] = {
    "eye_only_range_yaw_deg": Spread(
        mean=16.0,
        sd=5.0,
        low=6.0,
        high=28.0,
        source=(
            "Stahl 1999 (Exp Brain Res 126:41): horizontal saccades need no head movement within an eye-only"
            " range that differs among subjects, typically ±10-20 deg; Fuller 1992's head movers and "
            "non-movers"
        ),
        estimate=True,
    ),
    "head_gain_yaw": Spread(
        mean=0.8,
        sd=0.1,
        low=0.55,
        high=1.0,
        source=(
            "Stahl 1999; Guitton & Volle 1987 (J Neurophysiol 58:427): beyond the eye-only range head "
            "amplitude grows about linearly with gaze amplitude, slope below 1 (the eyes still contribute)"
        ),
        estimate=True,
    ),
    "eye_only_range_pitch_deg": Spread(
        mean=10.0,
        sd=4.0,
        low=3.0,
        high=20.0,
        source=(
            "Freedman & Sparks 1997 (J Neurophysiol 77:2328): the head's share of vertical gaze shifts "
            "differs from the horizontal; no human figure for looking down at a table"
        ),
        estimate=True,
    ),
    "head_gain_pitch": Spread(
        mean=0.7,
        sd=0.12,
        low=0.35,
        high=0.9,
        source=(
            "Freedman & Sparks 1997: the head contributes less to the vertical component than to the "
            "horizontal"
        ),
        estimate=True,
    ),
    "head_amplitude_cv": Spread(
        mean=0.12,
        sd=0.03,
        low=0.05,
        high=0.2,
        source=(
            "trial-to-trial scatter of head amplitude about the eye-only-range line (Stahl 1999); "
            "signal-dependent motor noise, sd proportional to amplitude (Harris & Wolpert 1998)"
        ),
        estimate=True,
    ),
    "head_duration_base_s": Spread(
        mean=0.28,
        sd=0.05,
        low=0.2,
        high=0.45,
        source=(
            "head movement duration grows about linearly with amplitude (Zangemeister, Lehman & Stark 1981, "
            "Biol Cybern 41:19, the head's main sequence); intercept"
        ),
        estimate=True,
    ),
    "head_duration_per_deg_s": Spread(
        mean=0.008,
        sd=0.002,
        low=0.004,
        high=0.012,
        source=(
            "Zangemeister et al. 1981; Guitton & Volle 1987: slope of head duration on amplitude, which puts"
            " the peak velocity of a 30 deg head turn near 100-200 deg/s"
        ),
        estimate=True,
    ),
    "head_duration_cv": Spread(
        mean=0.1,
        sd=0.03,
        low=0.03,
        high=0.2,
        source="trial-to-trial scatter of movement duration (Zangemeister et al. 1981)",
        estimate=True,
    ),
    "eye_lead_s": Spread(
        mean=0.04,
        sd=0.02,
        low=0.0,
        high=0.1,
        source=(
            "gaze (the eyes) starts before the head in visually triggered gaze shifts, by tens of ms "
            "(Guitton & Volle 1987; Zangemeister & Stark 1982)"
        ),
    ),
    "simple_reaction_s": Spread(
        mean=0.22,
        sd=0.03,
        low=0.15,
        high=0.3,
        source="simple visual reaction time, about 0.2 s (Luce 1986): the Hick-Hyman intercept",
    ),
    "choice_s_per_bit": Spread(
        mean=0.15,
        sd=0.03,
        low=0.09,
        high=0.22,
        source=(
            "Hick 1952 and Hyman 1953: choice reaction time grows by about 0.13-0.2 s per bit, log2(n + 1) "
            "bits for n alternatives (here the six objects)"
        ),
    ),
    "reaction_log_sd": Spread(
        mean=0.25,
        sd=0.05,
        low=0.15,
        high=0.35,
        source=(
            "reaction times are right-skewed with a coefficient of variation about 0.2-0.3 (Luce 1986): a "
            "lognormal's log-sd"
        ),
    ),
    "wait_share": Spread(
        mean=0.5,
        sd=0.35,
        low=0.0,
        high=1.0,
        source=(
            "the share of the robot's point a subject watches before choosing the object: thesis §6.3.1, "
            "Fig. 6.6 (M follows the arm and is done before it is, L waits for the point to complete)"
        ),
        estimate=True,
    ),
    "dwell_median_s": Spread(
        mean=2.0,
        sd=0.6,
        low=0.8,
        high=3.5,
        source=(
            "how long the head rests on the object before turning back to the robot: thesis §6.3.1 (M often "
            "longer than two seconds, L back quickly)"
        ),
        estimate=True,
    ),
    "dwell_log_sd": Spread(
        mean=0.3, sd=0.08, low=0.1, high=0.5, source="episode-to-episode scatter of the dwell", estimate=True
    ),
    "fixation_sd_of_size": Spread(
        mean=0.25,
        sd=0.05,
        low=0.15,
        high=0.35,
        source=(
            "where on an object people look: near its centre, scattered by about a quarter of its size "
            "(Nuthmann & Henderson 2010, J Vis 10(8):20, the preferred viewing location)"
        ),
        estimate=True,
    ),
    "wrong_object_p": Spread(
        mean=0.02,
        sd=0.015,
        low=0.0,
        high=0.05,
        source=(
            "looking at another object than the pointed-at one: thesis §6.2, 'the chance of these events "
            "occurring is small'"
        ),
        estimate=True,
    ),
    "sway_sd_deg": Spread(
        mean=0.3,
        sd=0.1,
        low=0.1,
        high=0.6,
        source=(
            "the seated head is never still: slow sway of a few tenths of a degree, mostly below 1 Hz (head "
            "stability during fixation)"
        ),
        estimate=True,
    ),
}

OBJECT_SIZE_MM = 35.0  #: edge of the cubes on the table (scene_joint_attention.xml)
SWAY_BAND_HZ = (0.1, 1.0)  #: head sway's frequencies (postural sway is mostly below 1 Hz)
SWAY_COMPONENTS = 6  #: sinusoids per axis making up the sway


def draw_parameters(rng: np.random.Generator) -> dict[str, float]:
    """One person: every parameter of ``POPULATION`` drawn once, in the population's order."""
    return {name: spread.draw(rng) for name, spread in POPULATION.items()}


def head_angles(gaze_deg: np.ndarray, eye_only_deg: np.ndarray, gain: np.ndarray) -> np.ndarray:
    """Head (yaw, pitch) of a gaze shift of ``gaze_deg`` from the reference pose: per axis, ``gain`` times
    the part of the shift beyond the eye-only range, with the shift's sign (Stahl 1999)."""
    excess = np.maximum(np.abs(gaze_deg) - eye_only_deg, 0.0)
    return np.sign(gaze_deg) * gain * excess


def head_duration_s(amplitude_deg: float, base_s: float, per_deg_s: float) -> float:
    """Duration of a head movement of ``amplitude_deg`` (the head's main sequence, Zangemeister 1981)."""
    return base_s + per_deg_s * amplitude_deg


def saccade_duration_s(amplitude_deg: float) -> float:
    """Duration of the gaze shift itself: the saccadic main sequence, 21 ms + 2.2 ms/deg (Carpenter 1988)."""
    return 0.021 + 0.0022 * amplitude_deg


def minimum_jerk(s: np.ndarray) -> np.ndarray:
    """Share of the way at normalised time ``s`` of a minimum-jerk movement: a bell-shaped velocity whose
    peak, 1.875 amplitude / duration at mid-movement, is the head's (Zangemeister et al. 1981)."""
    s = np.clip(s, 0.0, 1.0)
    return s**3 * (10 - 15 * s + 6 * s**2)


@dataclasses.dataclass(frozen=True)
class Sway:
    """Band-limited head sway per axis: a sum of sinusoids [deg] of random frequency and phase."""

    amplitude_deg: float
    frequency_hz: np.ndarray  #: (2, SWAY_COMPONENTS)
    phase: np.ndarray  #: (2, SWAY_COMPONENTS)

    @classmethod
    def draw(cls, sd_deg: float, rng: np.random.Generator) -> Sway:
        shape = (2, SWAY_COMPONENTS)
        # Each sinusoid of amplitude a has variance a^2 / 2: the sum has sd_deg.
        return cls(
            sd_deg * math.sqrt(2.0 / SWAY_COMPONENTS),
            rng.uniform(*SWAY_BAND_HZ, size=shape),
            rng.uniform(0.0, 2 * math.pi, size=shape),
        )

    def at(self, t: np.ndarray) -> np.ndarray:
        """(len(t), 2) sway angles [deg] at times t [s]."""
        arg = 2 * math.pi * self.frequency_hz[None] * np.asarray(t, float)[:, None, None] + self.phase[None]
        return self.amplitude_deg * np.sin(arg).sum(axis=2)


def pose_angles(direction: np.ndarray) -> np.ndarray:
    """(yaw, pitch) [deg] of unit directions relative to the reference pose [0, 0, -1]: the two independent
    components of the head pose."""
    d = np.atleast_2d(direction)
    return np.degrees(np.column_stack([np.arctan2(d[:, 0], -d[:, 2]), np.arctan2(d[:, 1], -d[:, 2])]))


def direction_of(angles_deg: np.ndarray) -> np.ndarray:
    """Unit directions of (yaw, pitch) angles [deg]: the inverse of ``pose_angles``."""
    yaw, pitch = np.radians(np.atleast_2d(angles_deg)).T
    v = np.column_stack([np.tan(yaw), np.tan(pitch), -np.ones(len(yaw))])
    return v / np.linalg.norm(v, axis=1, keepdims=True)
