"""What the random responses share: the undamped-mode refusal, the Gaussian lift-off
probability, the checks of the designs, the band and the speed (Wong §7.2; Newland ch. 5;
lecture "Road profile").
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import stats

from olley.physics._checks import non_negative, positive
from olley.physics.grid import frequency_grid
from olley.physics.spectral import (
    undamped_frequency_hz,
)

ComplexArray = NDArray[np.complex128]
FloatArray = NDArray[np.float64]

DEFAULT_POINTS: Final[int] = 4000
"""Points of the logarithmic frequency grid of the returned PSD curves."""

UNDAMPED_DAMPING_RATIO: Final[float] = 1e-9
"""A mode whose damping ratio is at most this is taken as undamped (its r.m.s. is unbounded)."""


class UndampedModeError(ValueError):
    """A mode of the model has no damping, so its r.m.s. response to a random road is unbounded.

    Attributes
    ----------
    frequency_hz : float
        Natural frequency of the undamped mode [Hz].
    """

    def __init__(self, frequency_hz: float) -> None:
        super().__init__(
            "the r.m.s. response of an undamped suspension to a random road is unbounded "
            f"(the mode at {frequency_hz:.4g} Hz has no damping): give damping_n_s_per_m > 0"
        )
        self.frequency_hz = frequency_hz

    def __reduce__(self) -> tuple[type[UndampedModeError], tuple[float]]:
        # rebuilt from the frequency (the default would pass the message), so the error crosses
        # process boundaries (a Dask worker's task) intact
        return (UndampedModeError, (self.frequency_hz,))


def lift_off_probability(dynamic_tire_load_rms_n: float, static_tire_load_n: float) -> float:
    """Return P(F_dyn < −F_static) for a zero-mean Gaussian dynamic tire load.

    Parameters
    ----------
    dynamic_tire_load_rms_n : float
        σ of the dynamic load [N], ≥ 0.
    static_tire_load_n : float
        Static load [N], > 0.

    Returns
    -------
    float
        Φ(−F_static/σ) [-]; 0 when σ = 0.

    References
    ----------
    Wong §7.2 (road holding: dynamic tire load relative to static); Newland ch. 5 (a linear system
    driven by a Gaussian process responds with a Gaussian process); ``scipy.stats.norm``.
    """
    non_negative("dynamic_tire_load_rms_n", dynamic_tire_load_rms_n)
    positive("static_tire_load_n", static_tire_load_n)
    if dynamic_tire_load_rms_n == 0.0:
        return 0.0
    return float(stats.norm.cdf(-static_tire_load_n / dynamic_tire_load_rms_n))


def band_grid(speed_m_s: float, band_cycles_per_m: tuple[float, float], points: int) -> FloatArray:
    n_min, n_max = band_cycles_per_m
    positive("speed_m_s", speed_m_s)
    if not (np.isfinite(n_min) and np.isfinite(n_max) and 0 < n_min < n_max):
        raise ValueError("need 0 < n_min < n_max for the spatial-frequency band")
    if points < 16:
        raise ValueError("points must be ≥ 16")
    return frequency_grid(n_min * speed_m_s, n_max * speed_m_s, points, "log")


def checked_designs(
    values: Mapping[str, ArrayLike], names: tuple[str, ...], speed_m_s: ArrayLike
) -> tuple[dict[str, FloatArray], FloatArray]:
    """The arrays of ``values`` and the speeds broadcast to one shape (N,), each checked as its
    field asks."""
    *arrays, speed = np.broadcast_arrays(
        *(np.atleast_1d(np.asarray(values[name], dtype=np.float64)) for name in names),
        np.atleast_1d(np.asarray(speed_m_s, dtype=np.float64)),
    )
    if not (np.all(np.isfinite(speed)) and np.all(speed > 0)):
        raise ValueError("speed_m_s must be finite and > 0")
    checked: dict[str, FloatArray] = {}
    for name, array in zip(names, arrays, strict=True):
        if array.ndim != 1:
            raise ValueError(f"{name} must be a number or a 1-D array")
        leaf = name.rsplit(".", 1)[-1]
        low_ok = array >= 0.0 if leaf.startswith(("damping", "tire_damping")) else array > 0.0
        if not (np.all(np.isfinite(array)) and np.all(low_ok)):
            bound = ">= 0" if leaf.startswith(("damping", "tire_damping")) else "> 0"
            raise ValueError(f"{name} must be finite and {bound}")
        checked[name] = np.array(array)
    return checked, np.array(speed)


def spatial_band(band_cycles_per_m: tuple[float, float]) -> tuple[float, float]:
    n_min, n_max = (float(v) for v in band_cycles_per_m)
    if not (np.isfinite(n_min) and np.isfinite(n_max) and 0 < n_min < n_max):
        raise ValueError("need 0 < n_min < n_max for the spatial-frequency band")
    return n_min, n_max


def refuse_undamped(poles: ComplexArray) -> None:
    frequency = undamped_frequency_hz(poles, UNDAMPED_DAMPING_RATIO)
    undamped = np.flatnonzero(np.isfinite(frequency))
    if undamped.size:
        raise UndampedModeError(float(frequency[undamped[0]]))


def third_octave_rad_s(third_octave_hz: ArrayLike | None) -> FloatArray | None:
    if third_octave_hz is None:
        return None
    bands = np.asarray(third_octave_hz, dtype=np.float64).reshape(-1, 2)
    return 2.0 * np.pi * bands


def lift_off_probabilities(load_rms: FloatArray, static: FloatArray) -> FloatArray:
    with np.errstate(divide="ignore"):
        probability = stats.norm.cdf(-static / load_rms)
    result: FloatArray = np.where(load_rms > 0, probability, 0.0)
    return result
