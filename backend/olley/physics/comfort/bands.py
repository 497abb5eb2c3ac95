"""Third-octave bands: the bands a frequency range covers whole and the exact mean square of a
PSD in each (ISO 2631-1 6.4; lecture "Human response to vibrations").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import ArrayLike
from olley_shared.vocabulary import NOMINAL_CENTRES_HZ, THIRD_OCTAVE_CENTRES_HZ

from olley.physics.comfort.inputs import psd_pair
from olley.physics.comfort.weightings import FloatArray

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
    f, s = psd_pair(frequency_hz, psd)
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
    f, s = psd_pair(frequency_hz, psd)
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
