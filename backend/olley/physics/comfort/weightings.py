"""Frequency weightings: ISO 2631-1 Wk and Wd (Annex A; ISO 8041 Table 3.1) and the
absorbed-power filter (Pradko & Lee; lecture "Human response to vibrations").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import signal

from olley.physics.comfort.inputs import positive_array

FloatArray = NDArray[np.float64]
Weighting = Literal["Wk", "Wd"]


FEET_PER_METRE: Final[float] = 1.0 / 0.3048
"""ft per m (the absorbed-power filter takes ft/s²)."""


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
    f = positive_array(frequency_hz, "frequency_hz")
    z, p, k = weighting_zpk(weighting)
    _, h = signal.freqs_zpk(z, p, k, worN=2.0 * np.pi * f)
    return np.asarray(np.abs(h), dtype=np.float64)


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
    f = positive_array(frequency_hz, "frequency_hz")
    z, p, k = absorbed_power_zpk()
    _, h = signal.freqs_zpk(z, p, k, worN=2.0 * np.pi * f)
    return np.asarray(np.abs(h) ** 2 * FEET_PER_METRE**2, dtype=np.float64)
