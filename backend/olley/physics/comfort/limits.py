"""Limits of human exposure to vibration: Janeway (SAE J6a, Wong Fig 7.1), the ISO 2631
(1978) boundaries (Wong Fig 7.2), the ISO 2631-1 Annex C comfort scale and the 6 W
absorbed-power tolerance (lecture "Human response to vibrations").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

from olley.physics.comfort.inputs import positive_array
from olley.physics.comfort.weightings import FloatArray

JANEWAY_JERK_M_S3: Final[float] = 12.6
"""Janeway limit on jerk, 1–6 Hz [m/s³] (lecture; Wong Fig 7.1)."""
JANEWAY_ACCELERATION_M_S2: Final[float] = 0.33
"""Janeway limit on acceleration, 6–20 Hz [m/s²]."""
JANEWAY_VELOCITY_M_S: Final[float] = 2.7e-3
"""Janeway limit on velocity, 20–60 Hz [m/s]."""

ABSORBED_POWER_TOLERANCE_W: Final[float] = 6.0
"""Absorbed-power tolerance at the driver's seat [W] (lecture; NATO Reference Mobility Model)."""


@dataclass(frozen=True)
class JanewayLimits:
    """Janeway comfort limits against frequency.

    Attributes
    ----------
    frequency_hz : ndarray
        Frequencies [Hz].
    max_amplitude_m : ndarray
        Largest comfortable displacement amplitude [m].
    max_acceleration_m_s2 : ndarray
        The same limit as an acceleration amplitude, amplitude·ω² [m/s²].
    max_acceleration_rms_m_s2 : ndarray
        The r.m.s. of that sinusoid, amplitude·ω²/√2 [m/s²]: the limit to set beside a band's
        r.m.s. acceleration.
    criterion : tuple of str
        "jerk" (f < 6 Hz), "acceleration" (6–20 Hz) or "velocity" (≥ 20 Hz), per frequency.
    within_range : ndarray of bool
        True where 1 ≤ f ≤ 60 Hz (outside, the end laws are extrapolated).
    """

    frequency_hz: FloatArray
    max_amplitude_m: FloatArray
    max_acceleration_m_s2: FloatArray
    max_acceleration_rms_m_s2: FloatArray
    criterion: tuple[str, ...]
    within_range: NDArray[np.bool_]


@dataclass(frozen=True)
class JanewayCheck:
    """A sinusoidal response checked against Janeway.

    Attributes
    ----------
    ratio : ndarray
        amplitude / Janeway amplitude [-] per frequency (> 1 is uncomfortable).
    passed : bool
        All ratios ≤ 1.
    worst_frequency_hz : float
        Frequency of the largest ratio [Hz].
    worst_ratio : float
        The largest ratio [-].
    """

    ratio: FloatArray
    passed: bool
    worst_frequency_hz: float
    worst_ratio: float


def janeway_limits(frequency_hz: ArrayLike) -> JanewayLimits:
    """Return the Janeway (SAE J6a) vertical comfort limits.

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz], > 0. The criterion covers 1–60 Hz; outside it the jerk law (below
        1 Hz) and the velocity law (above 60 Hz) are extrapolated and flagged.

    Returns
    -------
    JanewayLimits
        Amplitude and acceleration limits.

    Notes
    -----
    With ω = 2πf: 1–6 Hz, A ω³ ≤ 12.6 m/s³; 6–20 Hz, A ω² ≤ 0.33 m/s²; 20–60 Hz,
    A ω ≤ 2.7 mm/s. At 1 Hz: 12.6/(2π)³ = 0.0508 m (lecture's example). Janeway rates a single
    sinusoid; a sinusoid of peak A ω² has the r.m.s. A ω²/√2, the value to compare with the
    r.m.s. of a third-octave band (:func:`third_octave_bands`).

    References
    ----------
    Lecture "Human response to vibrations" (Janeway comfort criterion); SAE J6a Ride and Vibration
    Data Manual; Wong Fig 7.1.
    """
    f = positive_array(frequency_hz, "frequency_hz")
    omega = 2.0 * np.pi * f
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):  # inf for f → 0
        amplitude = np.where(
            f < 6.0,
            JANEWAY_JERK_M_S3 / omega**3,
            np.where(f < 20.0, JANEWAY_ACCELERATION_M_S2 / omega**2, JANEWAY_VELOCITY_M_S / omega),
        )
        acceleration = amplitude * omega**2
    criterion = tuple("jerk" if x < 6.0 else "acceleration" if x < 20.0 else "velocity" for x in f)
    return JanewayLimits(
        frequency_hz=f,
        max_amplitude_m=amplitude,
        max_acceleration_m_s2=acceleration,
        max_acceleration_rms_m_s2=acceleration / np.sqrt(2.0),
        criterion=criterion,
        within_range=(f >= 1.0) & (f <= 60.0),
    )


def janeway_check(frequency_hz: ArrayLike, amplitude_m: ArrayLike) -> JanewayCheck:
    """Check sinusoidal displacement amplitudes against the Janeway limits.

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz], > 0.
    amplitude_m : array_like
        Displacement amplitude at each frequency [m], ≥ 0.

    Returns
    -------
    JanewayCheck
        Ratios to the limit and the verdict.

    Notes
    -----
    ratio = A / A_Janeway(f); Janeway rates single sinusoids, so with several frequencies the
    worst one is taken to govern (lecture, "Comments").

    References
    ----------
    Lecture "Human response to vibrations" (Janeway, comments); Wong Fig 7.1.
    """
    limits = janeway_limits(frequency_hz)
    amplitude = np.asarray(amplitude_m, dtype=np.float64)
    if amplitude.shape != limits.frequency_hz.shape:
        raise ValueError("amplitude_m must have the shape of frequency_hz")
    if not np.all(np.isfinite(amplitude)) or np.any(amplitude < 0):
        raise ValueError("amplitude_m must be finite and ≥ 0")
    ratio = amplitude / limits.max_amplitude_m
    worst = int(np.argmax(ratio))
    return JanewayCheck(
        ratio=ratio,
        passed=bool(np.all(ratio <= 1.0)),
        worst_frequency_hz=float(limits.frequency_hz[worst]),
        worst_ratio=float(ratio[worst]),
    )


COMFORT_SCALE: Final[tuple[tuple[float, str], ...]] = (
    (0.315, "not uncomfortable"),
    (0.5, "a little uncomfortable"),
    (0.8, "fairly uncomfortable"),
    (1.25, "uncomfortable"),
    (2.0, "very uncomfortable"),
)
"""(upper bound [m/s²], words) of the unambiguous comfort scale; from the last: extremely.

Each upper bound is the lower bound of the next band of ISO 2631-1:1997 Annex C."""


def comfort_rating(weighted_rms_m_s2: float) -> str:
    """Return the words of the ISO 2631-1 Annex C comfort scale for a_w.

    Parameters
    ----------
    weighted_rms_m_s2 : float
        Overall weighted r.m.s. acceleration a_w [m/s²], ≥ 0.

    Returns
    -------
    str
        "not uncomfortable", "a little uncomfortable", "fairly uncomfortable", "uncomfortable",
        "very uncomfortable" or "extremely uncomfortable".

    Notes
    -----
    Annex C gives overlapping bands: less than 0.315 m/s² not uncomfortable; 0.315–0.63 a little
    uncomfortable; 0.5–1 fairly uncomfortable; 0.8–1.6 uncomfortable; 1.25–2.5 very
    uncomfortable; greater than 2 m/s² extremely uncomfortable. To make the answer unambiguous a
    value belongs to the highest band whose lower bound it has reached (lower bound inclusive):

        a_w < 0.315 not uncomfortable; 0.315 ≤ a_w < 0.5 a little uncomfortable;
        0.5 ≤ a_w < 0.8 fairly uncomfortable; 0.8 ≤ a_w < 1.25 uncomfortable;
        1.25 ≤ a_w < 2 very uncomfortable; a_w ≥ 2 extremely uncomfortable,

    so the scale runs from "not uncomfortable" below 0.315 m/s² to "extremely uncomfortable"
    from 2 m/s² on, as the standard's first and last bands say.

    References
    ----------
    ISO 2631-1:1997 Annex C, C.2.3 (approximate indications of likely reactions in public
    transport).
    """
    if not (np.isfinite(weighted_rms_m_s2) and weighted_rms_m_s2 >= 0):
        raise ValueError("weighted_rms_m_s2 must be finite and ≥ 0")
    for upper, words in COMFORT_SCALE:
        if weighted_rms_m_s2 < upper:
            return words
    return "extremely uncomfortable"


FDP_EXPOSURE_TIMES_H: Final[FloatArray] = np.array(
    [1.0 / 60.0, 16.0 / 60.0, 25.0 / 60.0, 1.0, 2.5, 4.0, 8.0, 16.0, 24.0]
)
"""Exposure times of the ISO 2631:1978 fatigue-decreased proficiency curves [h]."""

FDP_LEVEL_4_TO_8_HZ_M_S2: Final[FloatArray] = np.array(
    [2.8, 2.12, 1.8, 1.18, 0.71, 0.53, 0.315, 0.21, 0.14]
)
"""Vertical (a_z) FDP boundary in the most sensitive 4–8 Hz range [m/s² r.m.s.], per time."""


@dataclass(frozen=True)
class Iso2631Boundaries:
    """The older ISO 2631 boundaries for vertical vibration at one exposure time.

    Attributes
    ----------
    frequency_hz : ndarray
        Centre frequencies [Hz], 1–80 Hz.
    exposure_time_h : float
        Daily exposure [h], 1 min … 24 h.
    fatigue_decreased_proficiency_m_s2 : ndarray
        Fatigue-decreased proficiency boundary [m/s² r.m.s.].
    exposure_limit_m_s2 : ndarray
        Exposure limit = 2 × FDP (+6 dB) [m/s² r.m.s.].
    reduced_comfort_m_s2 : ndarray
        Reduced-comfort boundary = FDP / 3.15 (−10 dB) [m/s² r.m.s.].
    """

    frequency_hz: FloatArray
    exposure_time_h: float
    fatigue_decreased_proficiency_m_s2: FloatArray
    exposure_limit_m_s2: FloatArray
    reduced_comfort_m_s2: FloatArray


def iso2631_1978_boundaries(frequency_hz: ArrayLike, exposure_time_h: float) -> Iso2631Boundaries:
    """Return the ISO 2631:1978 boundaries for vertical (a_z) whole-body vibration.

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz] within 1–80 Hz.
    exposure_time_h : float
        Exposure time [h] within 1/60 (1 min) … 24 h.

    Returns
    -------
    Iso2631Boundaries
        FDP, exposure limit (×2) and reduced comfort (÷3.15).

    Notes
    -----
    The 4–8 Hz level a48(T) is the standard's tabulated value at T = 1 min, 16 min, 25 min, 1, 2.5,
    4, 8, 16, 24 h (2.8, 2.12, 1.8, 1.18, 0.71, 0.53, 0.315, 0.21, 0.14 m/s²), interpolated
    linearly in log a against log T between them. The frequency shape is the standard's:
    a(f) = a48 (4/f)^½ for 1 ≤ f < 4 Hz, a48 for 4–8 Hz, a48 f/8 for 8–80 Hz.

    References
    ----------
    ISO 2631:1978 (= ISO 2631-1974 with Amendment 1), "Guide for the evaluation of human
    exposure to whole-body vibration": its tabulated and plotted longitudinal (a_z) FDP
    boundary; reproduced in Wong, Theory of Ground Vehicles, Fig 7.2(a) and in the lecture.
    The 1 h (≈1.2 m/s²) and 1 min (2.8 m/s²) levels at 4–8 Hz are confirmed by Wilkinson,
    Mallin & Rowlands, RAE Technical Report 76011 (1976), and the 8 h level 0.315 m/s² by the
    INSHT chart "Vibraciones (II)" (ISO 2631 fatigue-decreased proficiency limits). Exposure
    limit ×2 (+6 dB), reduced comfort ÷3.15 (−10 dB): lecture and ISO 2631:1978. The other
    tabulated levels are quoted from the standard as reproduced in the textbooks; no open copy
    of the table itself was found.
    """
    f = positive_array(frequency_hz, "frequency_hz")
    if np.any(f < 1.0) or np.any(f > 80.0):
        raise ValueError("the ISO 2631:1978 boundaries cover 1–80 Hz")
    if not (np.isfinite(exposure_time_h) and FDP_EXPOSURE_TIMES_H[0] <= exposure_time_h <= 24.0):
        raise ValueError("exposure_time_h must be within 1 min (1/60 h) and 24 h")
    level = float(
        10.0
        ** np.interp(
            np.log10(exposure_time_h),
            np.log10(FDP_EXPOSURE_TIMES_H),
            np.log10(FDP_LEVEL_4_TO_8_HZ_M_S2),
        )
    )
    shape = np.where(f < 4.0, np.sqrt(4.0 / f), np.where(f <= 8.0, 1.0, f / 8.0))
    fdp = level * shape
    return Iso2631Boundaries(
        frequency_hz=f,
        exposure_time_h=float(exposure_time_h),
        fatigue_decreased_proficiency_m_s2=fdp,
        exposure_limit_m_s2=2.0 * fdp,
        reduced_comfort_m_s2=fdp / 3.15,
    )
