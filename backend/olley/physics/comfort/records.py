"""Evaluation of vibration records and PSDs: the weighted time history, a_w, VDV, crest factor
and absorbed power (ISO 2631-1:1997 6.1, 6.2.1, 6.3.2; Pradko & Lee 1966; lecture "Human
response to vibrations").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import ArrayLike
from scipy import fft

from olley.physics.comfort.inputs import (
    psd_pair,
    time_history_array,
)
from olley.physics.comfort.limits import comfort_rating
from olley.physics.comfort.weightings import (
    FEET_PER_METRE,
    FloatArray,
    ZeroPoleGain,
    absorbed_power_gain_w_per_m2_s4,
    absorbed_power_zpk,
    weighting_gain,
    weighting_zpk,
)

MAX_SAMPLE_RATE_HZ: Final[float] = 1e5
"""Highest sample rate of a weighted time history [Hz] (as the API): it bounds the zero pad of
the frequency-domain weighting, a fixed duration of the filter's impulse response."""
IMPULSE_RESPONSE_DECAY: Final[float] = 1e-6
"""Envelope e^(−σ_min t) to which the slowest mode of a weighting's impulse response has decayed
at the end of the zero pad [-] (see :func:`_analog_filter_response`)."""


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
    x = time_history_array(values, sample_rate_hz, maximum_rate_hz=MAX_SAMPLE_RATE_HZ)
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
    f, s = psd_pair(frequency_hz, acceleration_psd_m2_s4_per_hz)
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
    a = time_history_array(weighted_acceleration_m_s2, sample_rate_hz, minimum_rate_hz=0.0)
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
    f, s = psd_pair(frequency_hz, acceleration_psd_m2_s4_per_hz)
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
