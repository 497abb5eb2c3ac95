"""Human response to vibration: Janeway, ISO 2631 weightings and boundaries, absorbed power.

References
----------
- Lecture MECA0525, "Human response to vibrations": Janeway (SAE J6a) limits, the ISO 2631
  boundaries (fatigue-decreased proficiency, exposure limit ×2, reduced comfort ÷3.15), absorbed
  power and the 6 W tolerance (US Army AMM-75, NATO Reference Mobility Model).
- Wong, Theory of Ground Vehicles, §7.2, Figs 7.1 (Janeway) and 7.2 (ISO 2631).
- ISO 2631-1:1997, Annex A (weighting transfer functions), Table 3 (Wk, Wd values), 6.2.1 (crest
  factor), 6.3.2 (VDV), Annex C (comfort reactions).
- ISO 8041:2005, Table 3.1 as reproduced in the Larson Davis HVM200 Reference Manual
  (parameters f1…f6, Q1…Q6 of Wk and Wd).

Time histories are weighted in the frequency domain with the analog transfer functions (see
:func:`weight_time_history`), so the weighting is the standard's at every sample rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from olley_shared.vocabulary import NOMINAL_CENTRES_HZ, THIRD_OCTAVE_CENTRES_HZ
from scipy import fft, signal

FloatArray = NDArray[np.float64]
Weighting = Literal["Wk", "Wd"]

# --------------------------------------------------------------------------------------------
# Janeway (SAE J6a)
# --------------------------------------------------------------------------------------------

JANEWAY_JERK_M_S3: Final[float] = 12.6
"""Janeway limit on jerk, 1–6 Hz [m/s³] (lecture; Wong Fig 7.1)."""
JANEWAY_ACCELERATION_M_S2: Final[float] = 0.33
"""Janeway limit on acceleration, 6–20 Hz [m/s²]."""
JANEWAY_VELOCITY_M_S: Final[float] = 2.7e-3
"""Janeway limit on velocity, 20–60 Hz [m/s]."""

ABSORBED_POWER_TOLERANCE_W: Final[float] = 6.0
"""Absorbed-power tolerance at the driver's seat [W] (lecture; NATO Reference Mobility Model)."""

FEET_PER_METRE: Final[float] = 1.0 / 0.3048
"""ft per m (the absorbed-power filter takes ft/s²)."""

MIN_SAMPLE_RATE_HZ: Final[float] = 50.0
"""Lowest sample rate of a weighted time history [Hz]: the record then holds up to 25 Hz, and the
weighting is exact up to fs/2.5 = 20 Hz, past Wk's 4–12.5 Hz plateau and its 12.5 Hz
transition (ISO 2631-1's full 0.5–80 Hz range needs fs ≥ 200 Hz)."""
MAX_SAMPLE_RATE_HZ: Final[float] = 1e5
"""Highest sample rate of a weighted time history [Hz] (as the API): it bounds the zero pad of
the frequency-domain weighting, a fixed duration of the filter's impulse response."""
IMPULSE_RESPONSE_DECAY: Final[float] = 1e-6
"""Envelope e^(−σ_min t) to which the slowest mode of a weighting's impulse response has decayed
at the end of the zero pad [-] (see :func:`_analog_filter_response`)."""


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
    f = _positive_array(frequency_hz, "frequency_hz")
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


# --------------------------------------------------------------------------------------------
# Third-octave bands
# --------------------------------------------------------------------------------------------


BAND_HALF_WIDTH: Final[float] = 10.0 ** (1.0 / 20.0)
"""A third-octave band spans [f_c / 10^(1/20), f_c · 10^(1/20)] (a third of a base-10 octave)."""


@dataclass(frozen=True)
class ThirdOctaveBands:
    """The r.m.s. of a PSD in each third-octave band that its frequency range covers whole.

    Attributes
    ----------
    centre_hz : ndarray
        Exact band centres f_c = 10^(k/10) [Hz].
    nominal_centre_hz : ndarray
        Their nominal names (IEC 61260: 1, 1.25, 1.6, ... Hz) [Hz].
    lower_hz, upper_hz : ndarray
        Band edges f_c / 10^(1/20) and f_c · 10^(1/20) [Hz].
    rms : ndarray
        √(∫ S df) over each band [the unit of the PSD's square root].
    """

    centre_hz: FloatArray
    nominal_centre_hz: FloatArray
    lower_hz: FloatArray
    upper_hz: FloatArray
    rms: FloatArray


def band_integrals(
    frequency_hz: ArrayLike, psd: ArrayLike, lower_hz: ArrayLike, upper_hz: ArrayLike
) -> FloatArray:
    """Return ∫ S(f) df over each [lower, upper] of a PSD taken as linear between its points.

    Parameters
    ----------
    frequency_hz : array_like
        Increasing frequencies [Hz], > 0.
    psd : array_like
        One-sided PSD at those frequencies [unit²/Hz], ≥ 0.
    lower_hz, upper_hz : array_like
        Band edges [Hz], within the PSD's range, lower < upper.

    Returns
    -------
    ndarray
        The integrals [unit²]: the trapezoid rule of the PSD with the band edges inserted as
        points (their values interpolated), so a band edge between two points is exact for the
        piecewise-linear PSD.

    References
    ----------
    Press et al., *Numerical Recipes*, §4.1 (trapezoid rule).
    """
    f, s = _psd_pair(frequency_hz, psd)
    lo, hi = np.asarray(lower_hz, dtype=np.float64), np.asarray(upper_hz, dtype=np.float64)
    edges = np.concatenate([lo, hi])
    if np.any(edges < f[0]) or np.any(edges > f[-1]) or np.any(lo >= hi):
        raise ValueError("the band edges must lie within the PSD's frequencies, lower < upper")
    grid = np.union1d(f, edges)
    values = np.interp(grid, f, s)
    cumulative = np.concatenate(
        [[0.0], np.cumsum(0.5 * (values[1:] + values[:-1]) * np.diff(grid))]
    )
    at = np.interp(edges, grid, cumulative)  # edges are points of the grid: exact
    return np.asarray(at[lo.size :] - at[: lo.size], dtype=np.float64)


def third_octave_bands(frequency_hz: ArrayLike, psd: ArrayLike) -> ThirdOctaveBands:
    """Return the r.m.s. of a PSD in the third-octave bands 0.5–80 Hz that it covers whole.

    Parameters
    ----------
    frequency_hz : array_like
        Increasing frequencies [Hz], > 0.
    psd : array_like
        One-sided PSD [unit²/Hz], e.g. the seat acceleration's [(m/s²)²/Hz].

    Returns
    -------
    ThirdOctaveBands
        Centres, edges and r.m.s. values of the covered bands.

    Notes
    -----
    a_band = √(∫ S_a(f) df) over [f_c 10^(−1/20), f_c 10^(1/20)] (:func:`band_integrals`). The
    ISO 2631 (1978) boundaries are r.m.s. accelerations in third-octave bands (clause 4), so a
    band's r.m.s. is the value to set beside them; the Janeway limit as an r.m.s. value is
    ``max_acceleration_rms_m_s2`` of :func:`janeway_limits`. Integrate on a grid that resolves
    the PSD's peaks (the random response integrates its bands exactly instead).

    References
    ----------
    ISO 2631:1978, clause 4 (r.m.s. per third-octave band); IEC 61260 (third-octave bands,
    base-10 centres f_c = 10^(k/10) Hz, nominal names Annex E); lecture MECA0525, "Human
    response to vibrations".
    """
    f, s = _psd_pair(frequency_hz, psd)
    bands = covered_third_octaves(float(f[0]), float(f[-1]))
    mean_square = (
        band_integrals(f, s, bands.lower_hz, bands.upper_hz)
        if bands.centre_hz.size
        else np.zeros(0)
    )
    return with_band_mean_squares(bands, mean_square)


def covered_third_octaves(low_hz: float, high_hz: float) -> ThirdOctaveBands:
    """The third-octave bands 0.5–80 Hz that lie whole within [low, high], with zero r.m.s.

    Parameters
    ----------
    low_hz, high_hz : float
        The range covered [Hz], 0 < low < high.

    Returns
    -------
    ThirdOctaveBands
        Centres and edges of the covered bands (edges clipped to the range within 1e-12); ``rms``
        is zero, for :func:`with_band_mean_squares` to fill.

    References
    ----------
    IEC 61260 (base-10 third-octave bands); ISO 2631:1978 clause 4.
    """
    centres = np.asarray(THIRD_OCTAVE_CENTRES_HZ)
    lower, upper = centres / BAND_HALF_WIDTH, centres * BAND_HALF_WIDTH
    covered = (lower >= low_hz * (1.0 - 1e-12)) & (upper <= high_hz * (1.0 + 1e-12))
    return ThirdOctaveBands(
        centre_hz=centres[covered],
        nominal_centre_hz=np.asarray(NOMINAL_CENTRES_HZ)[covered],
        lower_hz=np.maximum(lower[covered], low_hz),
        upper_hz=np.minimum(upper[covered], high_hz),
        rms=np.zeros(int(covered.sum())),
    )


def with_band_mean_squares(bands: ThirdOctaveBands, mean_square: ArrayLike) -> ThirdOctaveBands:
    """``bands`` with ``rms`` = √(mean square) of each band (negative round-off taken as 0)."""
    ms = np.asarray(mean_square, dtype=np.float64)
    return ThirdOctaveBands(
        centre_hz=bands.centre_hz,
        nominal_centre_hz=bands.nominal_centre_hz,
        lower_hz=bands.lower_hz,
        upper_hz=bands.upper_hz,
        rms=np.sqrt(np.maximum(ms, 0.0)),
    )


# --------------------------------------------------------------------------------------------
# ISO 2631-1:1997 frequency weightings
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WeightingParameters:
    """Parameters of an ISO 2631-1 weighting (Annex A; ISO 8041 parameter table).

    Attributes
    ----------
    f1_hz, f2_hz : float
        Band-limiting high-pass and low-pass corners [Hz] (Q1 = Q2 = 1/√2).
    f3_hz, f4_hz : float
        Acceleration–velocity transition [Hz].
    q4 : float
        Its quality factor [-].
    f5_hz, f6_hz : float | None
        Upward step [Hz]; None for no step.
    q5, q6 : float
        Quality factors of the step [-].
    """

    f1_hz: float
    f2_hz: float
    f3_hz: float
    f4_hz: float
    q4: float
    f5_hz: float | None = None
    q5: float = 1.0
    f6_hz: float | None = None
    q6: float = 1.0


WEIGHTINGS: Final[dict[str, WeightingParameters]] = {
    # ISO 2631-1:1997 Annex A; ISO 8041:2005 as printed in the Larson Davis HVM200 manual,
    # Table 3.1 "Parameters and transfer functions of the frequency weightings"
    "Wk": WeightingParameters(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
    "Wd": WeightingParameters(0.4, 100.0, 2.0, 2.0, 0.63),
}
Q_BAND_LIMIT: Final[float] = 1.0 / np.sqrt(2.0)


ZeroPoleGain = tuple[NDArray[np.complex128], NDArray[np.complex128], float]
"""Analog zeros [rad/s], poles [rad/s] and gain of a transfer function H(s)."""


def weighting_zpk(name: str) -> ZeroPoleGain:
    """Analog zeros, poles and gain of a weighting (ISO 2631-1 Annex A).

    H(s) = H_h H_l H_t H_s with (ω_i = 2π f_i)
      H_h = s² / (s² + ω1 s/Q1 + ω1²)                 band-limiting high-pass
      H_l = ω2² / (s² + ω2 s/Q2 + ω2²)                band-limiting low-pass
      H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²)     acceleration–velocity transition
      H_s = (s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²)   upward step (unity at high frequency)
    """
    try:
        par = WEIGHTINGS[name]
    except KeyError:
        raise ValueError(
            f"unknown weighting {name!r}; expected one of {sorted(WEIGHTINGS)}"
        ) from None

    def w(f_hz: float) -> float:  # angular frequency [rad/s]
        return 2.0 * np.pi * f_hz

    def quad(omega: float, q: float) -> NDArray[np.complex128]:
        return np.roots([1.0, omega / q, omega**2]).astype(np.complex128)

    zeros: list[NDArray[np.complex128]] = [np.zeros(2, dtype=np.complex128)]
    poles: list[NDArray[np.complex128]] = [quad(w(par.f1_hz), Q_BAND_LIMIT)]
    w2 = w(par.f2_hz)
    poles.append(quad(w2, Q_BAND_LIMIT))
    gain = w2**2
    w3, w4 = w(par.f3_hz), w(par.f4_hz)
    zeros.append(np.array([-w3], dtype=np.complex128))
    poles.append(quad(w4, par.q4))
    gain *= w4**2 / w3
    if par.f5_hz is not None and par.f6_hz is not None:
        zeros.append(quad(w(par.f5_hz), par.q5))
        poles.append(quad(w(par.f6_hz), par.q6))
    return np.concatenate(zeros), np.concatenate(poles), gain


def weighting_gain(weighting: str, frequency_hz: ArrayLike) -> FloatArray:
    """Return the magnitude |W(j2πf)| of an ISO 2631-1 weighting.

    Parameters
    ----------
    weighting : {"Wk", "Wd"}
        Wk (vertical, z-axis, seat) or Wd (horizontal, x/y-axes, seat).
    frequency_hz : array_like
        Frequencies [Hz], > 0.

    Returns
    -------
    ndarray
        Gain [-] (Wk ≈ 1.054 at 6.3 Hz, Wd ≈ 1.011 at 1 Hz).

    Notes
    -----
    The product of band-limiting, acceleration–velocity transition and upward-step terms:
    Wk: f1 = 0.4, f2 = 100, f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz, Q5 = 0.91,
    f6 = 3.35 Hz, Q6 = 0.91; Wd: f3 = f4 = 2 Hz, Q4 = 0.63, no step; Q1 = Q2 = 1/√2.

    References
    ----------
    ISO 2631-1:1997 Annex A (transfer functions and their parameters); Table 3 for the
    tabulated values; ISO 8041:2005 Table 3.1 (Larson Davis HVM200 Reference Manual, p. 3-14).
    """
    f = _positive_array(frequency_hz, "frequency_hz")
    z, p, k = weighting_zpk(weighting)
    _, h = signal.freqs_zpk(z, p, k, worN=2.0 * np.pi * f)
    return np.asarray(np.abs(h), dtype=np.float64)


def weight_time_history(
    acceleration_m_s2: ArrayLike, sample_rate_hz: float, weighting: str
) -> FloatArray:
    """Filter an acceleration time history with an ISO 2631-1 weighting.

    Parameters
    ----------
    acceleration_m_s2 : array_like
        Uniformly sampled acceleration [m/s²], finite, not empty.
    sample_rate_hz : float
        fs [Hz], 50 ≤ fs ≤ 1e5 (:data:`MIN_SAMPLE_RATE_HZ`, :data:`MAX_SAMPLE_RATE_HZ`).
    weighting : {"Wk", "Wd"}
        The weighting.

    Returns
    -------
    ndarray
        Weighted acceleration a_w(t) [m/s²], same length: the response from rest of the analog
        weighting H(s) = H_h H_l H_t H_s to the record.

    Notes
    -----
    ISO 2631-1 Annex A defines the weightings by analog transfer functions, and ISO 8041
    specifies instruments by the same functions with tolerances, not by a particular digital
    realisation. A bilinear-transform filter compresses the frequency axis towards fs/2:
    even with pre-warped section frequencies it was, at fs = 50 Hz, 16 % low at 16 Hz and 48 %
    low at 20 Hz for Wk and 13 % low at 10 Hz for Wd, and still 8 % low at 20 Hz for Wk at
    100 Hz. Here the exact analog response H(j2πf) multiplies the spectrum of the zero-padded
    record instead (:func:`_analog_filter_response`): the weighting is the standard's at every
    frequency below fs/2 at every rate, and the output is a time history, so the VDV and the
    crest factor are computed on it as before. (Oversampling, i.e. interpolating the record and
    running the bilinear filter at a higher rate, would need an interpolation filter of its own
    and a factor to choose, and would still warp a little.) Measured on sines at 50, 100, 200
    and 1000 Hz after the start transient, a_w is within 0.02 % of A/√2·|W(f)| from 0.5 Hz up to
    the lower of ISO 2631-1's 80 Hz upper band edge and fs/2.5.

    The record is read as the band-limited signal its samples define (content above fs/2 is
    not in it: that is the anti-aliasing filter's task, before sampling). That reading is not
    causal: a_w(t) depends slightly on the samples after t, and the end of the record, where the
    signal stops, rings over its last samples. A jump of H at ±fs/2 also leaves a slowly decaying
    ripple at fs/2 in the band-limited impulse response, whose part beyond the pad wraps: on
    white noise it moves a_w(t) by up to about 1 % of its r.m.s. at 50 Hz (0.5 % at 100 Hz,
    0.02 % at 200 Hz), and the r.m.s. itself by less than 1e-4.

    References
    ----------
    ISO 2631-1:1997 Annex A (transfer functions); ISO 8041:2005 (frequency weightings of
    human-vibration instruments, realised by the same transfer functions); Rimell & Mansfield
    (2007), Industrial Health 45, "Design of digital filters for frequency weightings required
    for risk assessments of workers exposed to vibration" (the bilinear realisation and its
    error near fs/2).
    """
    return _analog_filter_response(acceleration_m_s2, sample_rate_hz, weighting_zpk(weighting))


def _analog_filter_response(
    values: ArrayLike, sample_rate_hz: float, zpk: ZeroPoleGain
) -> FloatArray:
    """Response from rest of the analog filter ``zpk`` to a sampled record (frequency domain).

    Parameters
    ----------
    values : array_like
        x_n = x(n/fs) [any unit], finite, not empty.
    sample_rate_hz : float
        fs [Hz], :data:`MIN_SAMPLE_RATE_HZ` ≤ fs ≤ :data:`MAX_SAMPLE_RATE_HZ`.
    zpk : tuple
        Zeros, poles [rad/s] (stable, not at 0) and gain of the analog H(s).

    Returns
    -------
    ndarray
        y_n, n = 0 … N−1 [unit of x times that of H]: the first N samples of the inverse FFT of
        H(j2πf_k)·X_k, X the FFT of the record followed by L zeros.

    Notes
    -----
    With M = N + L points, the product is a circular convolution of the record with the
    band-limited impulse response h_n of H (the samples of the inverse transform of H over
    |f| < fs/2). It equals the linear convolution, i.e. the analog filter's causal response
    from rest to the band-limited record, when h has died out within the L padded samples
    (otherwise its tail wraps onto the start of the record). The slowest mode of h decays as
    e^(−σ_min t), σ_min = min −Re(p), so L = fs·ln(1/ε)/σ_min with ε =
    :data:`IMPULSE_RESPONSE_DECAY`: 7.8 s for Wk and Wd (0.4 Hz band-limiting high-pass,
    σ_min = 1.78 s⁻¹), 1.2 s for the absorbed-power filter (σ_min = 12 s⁻¹). The pad is a fixed
    duration, so in samples it grows with fs: at most 7.8e5 at the 1e5 Hz cap, whatever N.
    M is rounded up to a fast FFT length. The record is scaled by its peak first (the filter is
    linear) so that the transform can neither overflow nor lose a tiny record to underflow.
    Shared by the ISO 2631-1 weightings and the absorbed power.

    References
    ----------
    ISO 2631-1:1997 Annex A; ISO 8041:2005; Oppenheim & Schafer, Discrete-Time Signal
    Processing, §8.7 "Linear convolution using the DFT" (enough zero padding that the circular
    convolution does not wrap).
    """
    x = _time_history(values, sample_rate_hz, maximum_rate_hz=MAX_SAMPLE_RATE_HZ)
    peak = float(np.max(np.abs(x)))
    if peak == 0.0:
        return np.zeros_like(x)
    zeros, poles, gain = zpk
    slowest_decay_rate_per_s = float(np.min(-poles.real))
    pad = math.ceil(
        sample_rate_hz * math.log(1.0 / IMPULSE_RESPONSE_DECAY) / slowest_decay_rate_per_s
    )
    n_fft = fft.next_fast_len(x.size + pad, real=True)
    spectrum = fft.rfft(x / peak, n_fft)
    # H(jω) = k Π(jω − z)/Π(jω − p) at the FFT frequencies, factor by factor in place (the
    # same values as scipy.signal.freqs_zpk, with a third of its temporaries at 1e6 points)
    s = 2j * np.pi * fft.rfftfreq(n_fft, 1.0 / sample_rate_hz)
    spectrum *= gain
    factor = np.empty_like(s)
    for root, is_zero in [(z, True) for z in zeros] + [(p, False) for p in poles]:
        np.subtract(s, root, out=factor)
        if is_zero:
            spectrum *= factor
        else:
            spectrum /= factor
    y = fft.irfft(spectrum, n_fft)[: x.size]
    return np.asarray(peak * y, dtype=np.float64)


def weighted_rms_from_psd(
    frequency_hz: ArrayLike, acceleration_psd_m2_s4_per_hz: ArrayLike, weighting: str = "Wk"
) -> float:
    """Return a_w = sqrt(∫ |W(f)|² S_a(f) df) of a one-sided acceleration PSD.

    Parameters
    ----------
    frequency_hz : array_like
        Increasing frequencies [Hz], > 0.
    acceleration_psd_m2_s4_per_hz : array_like
        One-sided acceleration PSD [(m/s²)²/Hz], ≥ 0.
    weighting : {"Wk", "Wd"}
        The weighting.

    Returns
    -------
    float
        Weighted r.m.s. acceleration [m/s²] (trapezoidal integration).

    References
    ----------
    ISO 2631-1:1997 6.4.2 (a_w = [Σ (W_i a_i)²]^½, here in the continuous form); Wong §7.2.
    """
    f, s = _psd_pair(frequency_hz, acceleration_psd_m2_s4_per_hz)
    gain = weighting_gain(weighting, f)
    return float(np.sqrt(np.trapezoid(gain**2 * s, f)))


def rms(values: ArrayLike) -> float:
    """Return the root mean square of a non-empty finite array.

    Parameters
    ----------
    values : array_like
        Samples x_i [any unit], finite, at least one.

    Returns
    -------
    float
        x_rms = sqrt((1/N) Σ x_i²) [the unit of the samples].

    Notes
    -----
    The discrete form of the r.m.s. of ISO 2631-1 equation (1), a_w = [(1/T) ∫ a_w²(t) dt]^½,
    for samples equally spaced in time.

    References
    ----------
    ISO 2631-1:1997 6.1, equation (1).
    """
    x = np.asarray(values, dtype=np.float64)
    if x.size == 0 or not np.all(np.isfinite(x)):
        raise ValueError("need a non-empty finite array")
    # Scaled by the peak so that x² can neither overflow (|x| > 1e154) nor underflow to 0 (a
    # tiny non-zero signal would have a zero r.m.s. and no crest factor).
    peak = float(np.max(np.abs(x)))
    if peak == 0.0:
        return 0.0
    return peak * float(np.sqrt(np.mean((x / peak) ** 2)))


def weighted_rms(
    acceleration_m_s2: ArrayLike,
    sample_rate_hz: float,
    weighting: str = "Wk",
    settling_time_s: float = 0.0,
) -> float:
    """Return the weighted r.m.s. acceleration a_w of a time history.

    Parameters
    ----------
    acceleration_m_s2 : array_like
        Acceleration [m/s²].
    sample_rate_hz : float
        fs [Hz], 50 ≤ fs ≤ 1e5.
    weighting : {"Wk", "Wd"}
        The weighting (applied by :func:`weight_time_history`).
    settling_time_s : float
        Initial filter transient left out of the average [s], ≥ 0, shorter than the record.

    Returns
    -------
    float
        a_w = [ (1/T) ∫ a_w²(t) dt ]^½ [m/s²].

    References
    ----------
    ISO 2631-1:1997 6.1, equation (1).
    """
    aw = weight_time_history(acceleration_m_s2, sample_rate_hz, weighting)
    skip = round(settling_time_s * sample_rate_hz)
    if settling_time_s < 0 or skip >= aw.size:
        raise ValueError("settling_time_s must be ≥ 0 and shorter than the record")
    return rms(aw[skip:])


def vibration_dose_value(weighted_acceleration_m_s2: ArrayLike, sample_rate_hz: float) -> float:
    """Return the vibration dose value VDV = [∫ a_w⁴(t) dt]^¼ [m/s^1.75].

    Parameters
    ----------
    weighted_acceleration_m_s2 : array_like
        Frequency-weighted acceleration a_w(t) [m/s²].
    sample_rate_hz : float
        fs [Hz], > 0.

    Returns
    -------
    float
        VDV [m/s^1.75] (rectangle rule, dt = 1/fs).

    References
    ----------
    ISO 2631-1:1997 6.3.2, equation (4).
    """
    a = _time_history(weighted_acceleration_m_s2, sample_rate_hz, minimum_rate_hz=0.0)
    # Scaled by the peak so that a⁴ can neither overflow nor underflow to 0.
    peak = float(np.max(np.abs(a)))
    if peak == 0.0:
        return 0.0
    vdv = float(peak * np.sum((a / peak) ** 4) ** 0.25 / np.float64(sample_rate_hz) ** 0.25)
    if not np.isfinite(vdv):
        raise ValueError("the VDV overflows a float; use less extreme values")
    return vdv


def crest_factor(weighted_acceleration_m_s2: ArrayLike) -> float | None:
    """Return the crest factor of a frequency-weighted acceleration record.

    Parameters
    ----------
    weighted_acceleration_m_s2 : array_like
        Frequency-weighted acceleration a_w(t) [m/s²], finite, not empty.

    Returns
    -------
    float or None
        Crest factor max|a_w(t)| / a_w,rms [-]; None for an all-zero record (0/0, undefined).

    Notes
    -----
    CF = max|a_w(t)| / [(1/T) ∫ a_w²(t) dt]^½, with the r.m.s. of :func:`rms`.

    References
    ----------
    ISO 2631-1:1997 6.2.1 (crest factor; the basic method is normally sufficient up to 9).
    """
    if rms(weighted_acceleration_m_s2) == 0.0:  # also checks the record
        return None
    # max|a| / rms(a) = 1 / rms(a / max|a|): no subnormal r.m.s. for a tiny record.
    a = np.asarray(weighted_acceleration_m_s2, dtype=np.float64)
    return 1.0 / rms(a / np.max(np.abs(a)))


# --------------------------------------------------------------------------------------------
# Comfort scale (ISO 2631-1 Annex C)
# --------------------------------------------------------------------------------------------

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


# --------------------------------------------------------------------------------------------
# ISO 2631 (1974/1978/1985) boundaries
# --------------------------------------------------------------------------------------------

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
    f = _positive_array(frequency_hz, "frequency_hz")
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


# --------------------------------------------------------------------------------------------
# Absorbed power (Pradko & Lee; US Army AMM-75, NATO Reference Mobility Model)
# --------------------------------------------------------------------------------------------


def absorbed_power_zpk() -> ZeroPoleGain:
    """H_ap(s) = 14.5 s (s + 44) / ((s + 63)(s² + 24 s + 750)), input [ft/s²], output² [W]."""
    zeros = np.array([0.0, -44.0], dtype=np.complex128)
    poles = np.concatenate(
        [np.array([-63.0], dtype=np.complex128), np.roots([1.0, 24.0, 750.0]).astype(np.complex128)]
    )
    return zeros, poles, 14.5


def absorbed_power_gain_w_per_m2_s4(frequency_hz: ArrayLike) -> FloatArray:
    """Return the absorbed-power weighting K(f) = |H_ap|² for a vertical seat acceleration.

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz], > 0.

    Returns
    -------
    ndarray
        K(f) [W/(m/s²)²]: a sinusoid of r.m.s. acceleration a at f absorbs K(f) a² watts.

    Notes
    -----
    The filter H_ap(s) = 14.5 s (s + 44) / ((s + 63)(s² + 24 s + 750)) acts on the acceleration in
    ft/s² and the mean square of its output is the absorbed power in W; in SI,
    K(f) = |H_ap(j2πf)|² × (1/0.3048)². This third-order filter is the documented approximation of
    Pradko and Lee's vertical absorbed-power coefficients used in vehicle-dynamics software; the
    coefficient table of Pradko & Lee itself could not be found to check it.

    References
    ----------
    Pradko, F. & Lee, R. A. (1966), "Vibration comfort criteria", SAE Technical Paper 660139; Lins,
    W. F. (1972), "Human vibration response measurement", US Army TACOM Technical Report 11551;
    Project Chrono, src/chrono/utils/ChFilters.cpp, class ``ChAbsorbed_Power_Vertical`` (the
    bilinear coefficients of which this analog H_ap is the inverse); lecture "Absorbed power".
    """
    f = _positive_array(frequency_hz, "frequency_hz")
    z, p, k = absorbed_power_zpk()
    _, h = signal.freqs_zpk(z, p, k, worN=2.0 * np.pi * f)
    return np.asarray(np.abs(h) ** 2 * FEET_PER_METRE**2, dtype=np.float64)


def absorbed_power_from_psd_w(
    frequency_hz: ArrayLike, acceleration_psd_m2_s4_per_hz: ArrayLike
) -> float:
    """Return the absorbed power P = ∫ K(f) S_a(f) df of a vertical seat acceleration PSD.

    Parameters
    ----------
    frequency_hz : array_like
        Increasing frequencies [Hz], > 0.
    acceleration_psd_m2_s4_per_hz : array_like
        One-sided vertical acceleration PSD [(m/s²)²/Hz].

    Returns
    -------
    float
        Average absorbed power [W] (trapezoidal integration).

    References
    ----------
    Pradko & Lee (1966); Wong §7.2 (absorbed power); see :func:`absorbed_power_gain_w_per_m2_s4`.
    """
    f, s = _psd_pair(frequency_hz, acceleration_psd_m2_s4_per_hz)
    return float(np.trapezoid(absorbed_power_gain_w_per_m2_s4(f) * s, f))


def absorbed_power_w(acceleration_m_s2: ArrayLike, sample_rate_hz: float) -> float:
    """Return the average absorbed power of a vertical seat acceleration time history.

    Parameters
    ----------
    acceleration_m_s2 : array_like
        Vertical acceleration [m/s²], finite, not empty.
    sample_rate_hz : float
        fs [Hz], 50 ≤ fs ≤ 1e5.

    Returns
    -------
    float
        mean(y²) [W], y the response from rest of H_ap(s) to the record in ft/s².

    Notes
    -----
    The filter H_ap (:func:`absorbed_power_gain_w_per_m2_s4`) is applied in the frequency domain
    with its analog response, by the code path of the ISO 2631-1 weightings
    (:func:`_analog_filter_response`). The plain bilinear filter of the same H_ap used before
    (Project Chrono's, no pre-warping) was, at fs = 50 Hz, 25 % low at 10 Hz and 58 % low at
    16 Hz; here the power of a 70 s sine, start transient included, is within 0.3 % of
    |H_ap(j2πf)|²·a_rms² from 0.5 Hz up to the lower of 80 Hz and fs/2.5 (at 50, 100, 200 and
    1000 Hz). The band limit of 80 Hz is taken from ISO 2631-1 (the upper edge of its 0.5–80 Hz
    range for seated persons), as the absorbed power rates the same seat vibration: |H_ap| has
    fallen there to 6 % of its 4.4 Hz maximum (0.4 % in power), and the Pradko & Lee
    coefficients behind H_ap could not be found to say over which band they were measured.

    References
    ----------
    Pradko & Lee (1966); Lins (1972); Project Chrono ``ChAbsorbed_Power_Vertical`` (the same
    H_ap, there by the bilinear transform); ISO 2631-1:1997 clause 1 (scope: 0.5–80 Hz for
    health, comfort and perception).
    """
    zeros, poles, gain = absorbed_power_zpk()  # ft/s² in: the gain takes m/s²
    y = _analog_filter_response(
        acceleration_m_s2, sample_rate_hz, (zeros, poles, gain * FEET_PER_METRE)
    )
    y_rms = rms(y)  # [√W], scaled by its peak inside: y² cannot overflow on the way
    if y_rms > math.sqrt(np.finfo(np.float64).max):
        raise ValueError("the absorbed power overflows a float; use less extreme values")
    return y_rms**2


# --------------------------------------------------------------------------------------------
# One-call evaluation of a time history
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TimeHistoryEvaluation:
    """Comfort figures of a vertical seat acceleration record.

    Attributes
    ----------
    weighted_rms_m_s2 : float
        a_w (Wk) [m/s²].
    comfort : str
        Words of the ISO 2631-1 Annex C scale.
    vdv_m_s1_75 : float
        Vibration dose value [m/s^1.75].
    crest_factor : float | None
        max|a_w|/a_w [-]; None for an all-zero record.
    absorbed_power_w : float
        Absorbed power [W].
    """

    weighted_rms_m_s2: float
    comfort: str
    vdv_m_s1_75: float
    crest_factor: float | None
    absorbed_power_w: float


def evaluate_time_history(
    acceleration_m_s2: ArrayLike, sample_rate_hz: float, weighting: str = "Wk"
) -> TimeHistoryEvaluation:
    """Evaluate a seat acceleration record: a_w, comfort words, VDV, crest factor, absorbed power.

    Parameters
    ----------
    acceleration_m_s2 : array_like
        Acceleration [m/s²], finite, not empty.
    sample_rate_hz : float
        fs [Hz], 50 ≤ fs ≤ 1e5.
    weighting : {"Wk", "Wd"}
        The weighting of a_w, VDV and crest factor.

    Returns
    -------
    TimeHistoryEvaluation
        The figures.

    References
    ----------
    ISO 2631-1:1997 6.1, 6.2.1, 6.3.2, Annex C; Pradko & Lee (1966).
    """
    aw = weight_time_history(acceleration_m_s2, sample_rate_hz, weighting)
    value = rms(aw)
    return TimeHistoryEvaluation(
        weighted_rms_m_s2=value,
        comfort=comfort_rating(value),
        vdv_m_s1_75=vibration_dose_value(aw, sample_rate_hz),
        crest_factor=crest_factor(aw),
        absorbed_power_w=absorbed_power_w(acceleration_m_s2, sample_rate_hz),
    )


# --------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------


def _positive_array(values: ArrayLike, name: str) -> FloatArray:
    x = np.atleast_1d(np.asarray(values, dtype=np.float64))
    if x.ndim != 1 or x.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array")
    if not np.all(np.isfinite(x)) or np.any(x <= 0):
        raise ValueError(f"{name} must be finite and > 0")
    return x


def _time_history(
    values: ArrayLike,
    sample_rate_hz: float,
    minimum_rate_hz: float = MIN_SAMPLE_RATE_HZ,
    maximum_rate_hz: float = math.inf,
) -> FloatArray:
    x = np.asarray(values, dtype=np.float64)
    if x.ndim != 1 or x.size == 0:
        raise ValueError("the time history must be a non-empty 1-D array")
    if not np.all(np.isfinite(x)):
        raise ValueError("the time history must be finite")
    if not (np.isfinite(sample_rate_hz) and sample_rate_hz > 0):
        raise ValueError("sample_rate_hz must be finite and > 0")
    if sample_rate_hz < minimum_rate_hz:
        raise ValueError(f"sample_rate_hz must be ≥ {minimum_rate_hz} Hz")
    if sample_rate_hz > maximum_rate_hz:
        raise ValueError(f"sample_rate_hz must be ≤ {maximum_rate_hz:g} Hz")
    return x


def _psd_pair(frequency_hz: ArrayLike, psd: ArrayLike) -> tuple[FloatArray, FloatArray]:
    f = _positive_array(frequency_hz, "frequency_hz")
    s = np.asarray(psd, dtype=np.float64)
    if s.shape != f.shape:
        raise ValueError("the PSD must have the shape of frequency_hz")
    if np.any(np.diff(f) <= 0):
        raise ValueError("frequency_hz must be strictly increasing")
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise ValueError("the PSD must be finite and ≥ 0")
    return f, s
