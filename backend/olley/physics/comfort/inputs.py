"""Checks of the comfort functions' inputs: positive frequency arrays, time histories and
their sample rates, PSDs on strictly increasing frequencies."""

from __future__ import annotations

import math
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

MIN_SAMPLE_RATE_HZ: Final[float] = 50.0
"""Lowest sample rate of a weighted time history [Hz]: the record then holds up to 25 Hz, and the
weighting is exact up to fs/2.5 = 20 Hz, past Wk's 4–12.5 Hz plateau and its 12.5 Hz
transition (ISO 2631-1's full 0.5–80 Hz range needs fs ≥ 200 Hz)."""


def positive_array(values: ArrayLike, name: str) -> FloatArray:
    x = np.atleast_1d(np.asarray(values, dtype=np.float64))
    if x.ndim != 1 or x.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array")
    if not np.all(np.isfinite(x)) or np.any(x <= 0):
        raise ValueError(f"{name} must be finite and > 0")
    return x


def time_history_array(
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


def psd_pair(frequency_hz: ArrayLike, psd: ArrayLike) -> tuple[FloatArray, FloatArray]:
    f = positive_array(frequency_hz, "frequency_hz")
    s = np.asarray(psd, dtype=np.float64)
    if s.shape != f.shape:
        raise ValueError("the PSD must have the shape of frequency_hz")
    if np.any(np.diff(f) <= 0):
        raise ValueError("frequency_hz must be strictly increasing")
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise ValueError("the PSD must be finite and ≥ 0")
    return f, s
