"""Road roughness as a power spectral density: models, ISO 8608 classes, synthesis, estimation.

The lecture's "Road profile" part: the elevation of the road along the wheel path is a wide-band
random signal described by its one-sided displacement PSD S(n) [m³ = m²/(cycle/m)] against the
spatial frequency n [cycle/m]. All PSDs here are one-sided: the variance of the elevation is
σ² = ∫₀^∞ S(n) dn.

References
----------
- Lecture MECA0525 "Comfort and road holding", part "Road profile": S(n) = G n^-p, the two-slope
  law around n0, the cut-off n_co, and the temporal form S(f) = S(n)/V with f = nV.
- ISO 8608:1995 / 2016, "Mechanical vibration — Road surface profiles — Reporting of measured data":
  classes A–H, waviness w = 2, Gd(n0 = 0.1 cycle/m) = 16·4^k × 10⁻⁶ m³ (k = 0..7), class bounds at
  half and twice that value (geometric mean of the bounds).
- Wong, Theory of Ground Vehicles, §7.1 (road surface PSD and its conversion with speed).
- Shinozuka, M. & Jan, C.-M. (1972), "Digital simulation of random processes and its
  applications", J. Sound Vib. 25(1): the sum of harmonics with random phases.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Final, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from olley_shared.vocabulary import MAX_PROFILE_SAMPLES, ROAD_CLASSES
from scipy import signal

from olley.physics._checks import finite, positive
from olley.physics.roads import SampledProfile

FloatArray = NDArray[np.float64]

ISO8608_REFERENCE_SPATIAL_FREQUENCY_CYCLES_PER_M: Final[float] = 0.1
"""ISO 8608 reference spatial frequency n0 [cycle/m]."""

ISO8608_WAVINESS: Final[float] = 2.0
"""ISO 8608 waviness w (the slope p of the log-log PSD) [-]."""

ISO8608_CLASSES: Final[tuple[str, ...]] = ROAD_CLASSES
"""ISO 8608 road classes, smoothest first (the shared vocabulary's)."""

MAX_HARMONIC_EVALUATIONS: Final[int] = 50_000_000
"""Largest harmonics × samples product of the "harmonics" synthesis (bounds its run time)."""

DEFAULT_MAX_HARMONICS: Final[int] = 5000
"""Default upper limit on the number of harmonics of the "harmonics" synthesis."""

DEFAULT_BAND_CYCLES_PER_M: Final[tuple[float, float]] = (0.01, 10.0)
"""Default spatial-frequency band [cycle/m] for synthesis and random response."""

SynthesisMethod = Literal["ifft", "harmonics"]


@dataclass(frozen=True)
class RoadPsd:
    """A road displacement PSD model (lecture, "Road profile").

    S(n) = G (n/n0)^-p1 for n ≤ n0 and G (n/n0)^-p2 for n > n0; below the optional cut-off n_co,
    S(n) = S(n_co). The plain power law S = G' n^-p is the case n0 = 1 cycle/m, p1 = p2 = p, G = G'.

    Attributes
    ----------
    g_m3 : float
        G, the PSD at n0 [m³], > 0.
    n0_cycles_per_m : float
        Break (reference) spatial frequency n0 [cycle/m], > 0.
    p1 : float
        Slope below n0 [-].
    p2 : float | None
        Slope above n0 [-]; None means p1 (a single slope).
    cutoff_cycles_per_m : float | None
        n_co [cycle/m]: S is constant below it; None for no cut-off.
    """

    g_m3: float
    n0_cycles_per_m: float = ISO8608_REFERENCE_SPATIAL_FREQUENCY_CYCLES_PER_M
    p1: float = ISO8608_WAVINESS
    p2: float | None = None
    cutoff_cycles_per_m: float | None = None

    def __post_init__(self) -> None:
        positive("g_m3", self.g_m3)
        positive("n0_cycles_per_m", self.n0_cycles_per_m)
        for name, value in (("p1", self.p1), ("p2", self.p2)):
            if value is not None and not (np.isfinite(value) and 0 <= value <= 10):
                raise ValueError(f"{name} must be within [0, 10]")
        if self.cutoff_cycles_per_m is not None:
            positive("cutoff_cycles_per_m", self.cutoff_cycles_per_m)


@dataclass(frozen=True)
class Iso8608Class:
    """One ISO 8608 road class.

    Attributes
    ----------
    road_class : str
        "A" … "H".
    gd_n0_m3 : float
        Gd(n0 = 0.1 cycle/m), the geometric mean of the class [m³].
    lower_m3, upper_m3 : float
        Class bounds, half and twice ``gd_n0_m3`` [m³].
    """

    road_class: str
    gd_n0_m3: float
    lower_m3: float
    upper_m3: float


@dataclass(frozen=True)
class TemporalPsd:
    """A road PSD seen at speed V.

    Attributes
    ----------
    frequency_hz : ndarray
        f = n V [Hz].
    psd_m2_s : ndarray
        S(f) = S(n)/V [m²/Hz = m²·s].
    """

    frequency_hz: FloatArray
    psd_m2_s: FloatArray


@dataclass(frozen=True)
class RoadProfile:
    """A sampled road profile.

    Attributes
    ----------
    distance_m : ndarray
        Distance along the wheel path [m], uniform step.
    elevation_m : ndarray
        Elevation [m], zero mean by construction.
    """

    distance_m: FloatArray
    elevation_m: FloatArray


@dataclass(frozen=True)
class ProfilePsdEstimate:
    """The PSD of a measured profile with its power-law fit and ISO 8608 class.

    Attributes
    ----------
    spatial_frequency_cycles_per_m : ndarray
        Welch frequencies n [cycle/m] (the zero frequency dropped).
    psd_m3 : ndarray
        One-sided Welch PSD S(n) [m³].
    g_m3 : float
        Fitted G = S(n0 = 0.1 cycle/m) [m³].
    exponent : float
        Fitted slope p (S ∝ n^-p) [-].
    road_class : str
        ISO 8608 class of ``g_m3``.
    fit_min_cycles_per_m, fit_max_cycles_per_m : float
        Band actually used for the fit [cycle/m].
    """

    spatial_frequency_cycles_per_m: FloatArray
    psd_m3: FloatArray
    g_m3: float
    exponent: float
    road_class: str
    fit_min_cycles_per_m: float
    fit_max_cycles_per_m: float


def iso8608_classes() -> tuple[Iso8608Class, ...]:
    """Return the ISO 8608 classes A–H.

    Returns
    -------
    tuple of Iso8608Class
        Gd(n0) = 16·4^k × 10⁻⁶ m³ for k = 0..7, bounds half and twice [m³].

    Notes
    -----
    Gd(n0) = 16·4^k·10⁻⁶ m³, lower = Gd/2, upper = 2 Gd, so that the class value is the geometric
    mean of its bounds and consecutive classes share a bound.

    References
    ----------
    ISO 8608:1995 (classes of degree of roughness Gd(n0), n0 = 0.1 cycle/m); lecture "Road profile".
    """
    classes = []
    for k, name in enumerate(ISO8608_CLASSES):
        gd = 16.0 * 4.0**k * 1e-6
        classes.append(Iso8608Class(name, gd, gd / 2.0, gd * 2.0))
    return tuple(classes)


def iso8608_psd(road_class: str) -> RoadPsd:
    """Return the ISO 8608 PSD model of a class: Gd(n) = Gd(n0) (n/n0)^-2.

    Parameters
    ----------
    road_class : str
        "A" … "H" (case-insensitive).

    Returns
    -------
    RoadPsd
        G = Gd(n0) [m³], n0 = 0.1 cycle/m, p1 = p2 = w = 2.

    Notes
    -----
    Gd(n) = Gd(n0) (n/n0)^−w with w = 2 and Gd(n0) the geometric mean of the class limits
    (:func:`iso8608_classes`).

    References
    ----------
    ISO 8608:1995 (road classes, waviness w = 2).
    """
    key = road_class.strip().upper()
    for item in iso8608_classes():
        if item.road_class == key:
            return RoadPsd(g_m3=item.gd_n0_m3, p1=ISO8608_WAVINESS, p2=ISO8608_WAVINESS)
    raise ValueError(f"unknown ISO 8608 class {road_class!r}; expected one of A-H")


def power_law_psd(g_m3: float, exponent: float) -> RoadPsd:
    """Return the plain power law S(n) = G n^-p (lecture "Road profile").

    Parameters
    ----------
    g_m3 : float
        G [m²/(cycle/m)^(1-p)], i.e. S at n = 1 cycle/m.
    exponent : float
        p [-], typically 2 to 3 (lecture: average 2.5).

    Returns
    -------
    RoadPsd
        With n0 = 1 cycle/m and p1 = p2 = p.

    Notes
    -----
    S(n) = G n^−p is the two-slope model G (n/n0)^−p1,2 with n0 = 1 cycle/m and p1 = p2 = p.

    References
    ----------
    Lecture "Road profile", S(n) = G n^-p.
    """
    return RoadPsd(g_m3=g_m3, n0_cycles_per_m=1.0, p1=exponent, p2=exponent)


def iso8608_class_of(gd_n0_m3: float) -> str:
    """Return the ISO 8608 class whose bounds contain Gd(n0).

    Parameters
    ----------
    gd_n0_m3 : float
        Gd(n0 = 0.1 cycle/m) [m³], > 0.

    Returns
    -------
    str
        The class k with lower_k ≤ Gd < upper_k; values below A's lower bound are "A", values at or
        above H's upper bound are "H".

    References
    ----------
    ISO 8608:1995 (class limits).
    """
    positive("gd_n0_m3", gd_n0_m3)
    for item in iso8608_classes():
        if gd_n0_m3 < item.upper_m3:
            return item.road_class
    return ISO8608_CLASSES[-1]


def spatial_psd_m3(model: RoadPsd, spatial_frequency_cycles_per_m: ArrayLike) -> FloatArray:
    """Evaluate S(n) of a PSD model.

    Parameters
    ----------
    model : RoadPsd
        The PSD model.
    spatial_frequency_cycles_per_m : array_like
        n [cycle/m], all > 0.

    Returns
    -------
    ndarray
        S(n) [m³].

    Notes
    -----
    S(n) = G (n/n0)^-p1 (n ≤ n0), G (n/n0)^-p2 (n > n0), with n replaced by max(n, n_co).

    References
    ----------
    Lecture "Road profile" (two slopes around n0, cut-off n_co); ISO 8608:1995 (fitted PSD forms).
    """
    n = np.asarray(spatial_frequency_cycles_per_m, dtype=np.float64)
    if not np.all(np.isfinite(n)) or np.any(n <= 0):
        raise ValueError("spatial frequencies must be finite and > 0")
    if model.cutoff_cycles_per_m is not None:
        n = np.maximum(n, model.cutoff_cycles_per_m)
    p2 = model.p1 if model.p2 is None else model.p2
    with np.errstate(over="ignore", divide="ignore"):  # checked just below
        ratio = n / model.n0_cycles_per_m
        exponent = np.where(ratio <= 1.0, model.p1, p2)
        psd = np.asarray(model.g_m3 * ratio ** (-exponent), dtype=np.float64)
    if not np.all(np.isfinite(psd)):
        raise ValueError(
            "S(n) overflows a float at these spatial frequencies; use larger n or a cutoff"
        )
    return psd


def temporal_psd(model: RoadPsd, speed_m_s: float, frequency_hz: ArrayLike) -> TemporalPsd:
    """Convert a spatial PSD to the temporal PSD seen at speed V.

    Parameters
    ----------
    model : RoadPsd
        The PSD model.
    speed_m_s : float
        V [m/s], > 0.
    frequency_hz : array_like
        f [Hz], > 0.

    Returns
    -------
    TemporalPsd
        S(f) = S(n = f/V)/V [m²/Hz].

    Notes
    -----
    f = n V, and energy is conserved: S(f) df = S(n) dn with df = V dn, so S(f) = S(n)/V; for the
    power law, S(f) = G V^(p-1) / f^p.

    References
    ----------
    Lecture "Road profile", S(f) = S(n)/V = G V^(p-1)/f^p; Wong §7.1.
    """
    _check_speed(speed_m_s)
    f = np.asarray(frequency_hz, dtype=np.float64)
    if not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ValueError("frequency_hz must be finite and > 0")
    with np.errstate(over="ignore"):  # checked just below
        n = f / speed_m_s
        if not np.all(np.isfinite(n)):
            raise ValueError("n = f/V overflows a float at this speed; use a higher speed_m_s")
        psd = spatial_psd_m3(model, n) / speed_m_s
    if not np.all(np.isfinite(psd)):
        raise ValueError("S(f) = S(n)/V overflows a float at this speed; use a higher speed_m_s")
    return TemporalPsd(frequency_hz=f, psd_m2_s=psd)


def _profile_samples(length_m: float, step_m: float) -> int:
    """N = floor(length/step) + 1 samples, 4 ≤ N ≤ :data:`MAX_PROFILE_SAMPLES`."""
    positive("length_m", length_m)
    positive("step_m", step_m)
    samples = int(np.floor(length_m / step_m + 1e-9)) + 1
    if samples < 4:
        raise ValueError("the profile needs at least 4 samples (length_m ≥ 3 step_m)")
    if samples > MAX_PROFILE_SAMPLES:
        raise ValueError(
            f"the profile would have {samples} samples, more than {MAX_PROFILE_SAMPLES}"
        )
    return samples


def _upper_band(
    step_m: float, n_min_cycles_per_m: float, n_max_cycles_per_m: float | None
) -> float:
    """The highest spatial frequency synthesised, checked against n_min and the Nyquist
    frequency 1/(2 step) [cycle/m]."""
    nyquist = 0.5 / step_m
    n_max = (
        min(DEFAULT_BAND_CYCLES_PER_M[1], nyquist)
        if n_max_cycles_per_m is None
        else (n_max_cycles_per_m)
    )
    positive("n_min_cycles_per_m", n_min_cycles_per_m)
    if not (np.isfinite(n_max) and n_min_cycles_per_m < n_max <= nyquist * (1 + 1e-12)):
        raise ValueError("need n_min < n_max ≤ 1/(2 step_m) (the Nyquist spatial frequency)")
    return n_max


def _ifft_elevation(
    model: RoadPsd,
    samples: int,
    step_m: float,
    n_min_cycles_per_m: float,
    n_max: float,
    rng: np.random.Generator,
) -> FloatArray:
    """The "ifft" method: X_k = (M A_k / 2) e^{jφ_k} on the FFT grid, inverted by irfft
    (Shinozuka & Jan 1972; see :func:`synthesize_profile`)."""
    m = samples
    dn = 1.0 / (m * step_m)
    k = np.arange(m // 2 + 1)
    n_k = k * dn
    inside = (n_k >= n_min_cycles_per_m) & (n_k <= n_max) & (k > 0)
    if m % 2 == 0:
        inside &= k < m // 2  # the Nyquist bin of an even record carries no phase
    amplitude = np.zeros(k.size)
    amplitude[inside] = np.sqrt(2.0 * spatial_psd_m3(model, n_k[inside]) * dn)
    phase = rng.uniform(0.0, 2.0 * np.pi, k.size)
    spectrum = 0.5 * m * amplitude * np.exp(1j * phase)
    elevation: FloatArray = np.fft.irfft(spectrum, n=m)
    return elevation


def _harmonics_elevation(
    model: RoadPsd,
    distance: FloatArray,
    length_m: float,
    band: tuple[float, float],
    harmonics: int | None,
    rng: np.random.Generator,
) -> FloatArray:
    """The "harmonics" method: Σ_k A_k cos(2π n_k x + φ_k) summed directly, n_k randomly offset
    in each of K equal bands (Shinozuka & Jan 1972; see :func:`synthesize_profile`)."""
    n_min_cycles_per_m, n_max = band
    samples = distance.size
    count = (
        int(
            min(
                np.ceil((n_max - n_min_cycles_per_m) * length_m),
                MAX_HARMONIC_EVALUATIONS // samples,
                DEFAULT_MAX_HARMONICS,
            )
        )
        if harmonics is None
        else harmonics
    )
    if count < 1:
        raise ValueError("harmonics must be ≥ 1")
    if count * samples > MAX_HARMONIC_EVALUATIONS:
        raise ValueError(
            f"harmonics × samples = {count * samples} exceeds {MAX_HARMONIC_EVALUATIONS}"
        )
    dn = (n_max - n_min_cycles_per_m) / count
    n_k = n_min_cycles_per_m + (np.arange(count) + rng.uniform(0.0, 1.0, count)) * dn
    amplitude = np.sqrt(2.0 * spatial_psd_m3(model, n_k) * dn)
    phase = rng.uniform(0.0, 2.0 * np.pi, count)
    elevation = np.zeros(samples)
    chunk = max(1, 4_000_000 // samples)  # bound the temporary (chunk × samples) array
    for start in range(0, count, chunk):
        sl = slice(start, start + chunk)
        arg = 2.0 * np.pi * np.outer(n_k[sl], distance) + phase[sl, None]
        elevation += amplitude[sl] @ np.cos(arg)
    return elevation


def synthesize_profile(
    model: RoadPsd,
    length_m: float,
    step_m: float,
    seed: int,
    method: SynthesisMethod = "ifft",
    n_min_cycles_per_m: float = DEFAULT_BAND_CYCLES_PER_M[0],
    n_max_cycles_per_m: float | None = None,
    harmonics: int | None = None,
) -> RoadProfile:
    """Synthesise a random road profile with a given PSD (seeded, reproducible).

    Parameters
    ----------
    model : RoadPsd
        Target PSD.
    length_m : float
        Profile length [m], > 0.
    step_m : float
        Sample spacing [m], > 0.
    seed : int
        Seed of the numpy Generator: the same seed gives the same profile.
    method : {"ifft", "harmonics"}
        Inverse FFT of a spectrum with random phases, or a direct sum of harmonics.
    n_min_cycles_per_m : float
        Lowest spatial frequency synthesised [cycle/m].
    n_max_cycles_per_m : float | None
        Highest spatial frequency [cycle/m]; default min(10 cycle/m, Nyquist 1/(2 step)).
    harmonics : int | None
        Number of harmonics of the "harmonics" method (ignored by "ifft"). Default: enough for a
        spacing Δn = 1/length (harmonics resolved by the record), at most DEFAULT_MAX_HARMONICS
        and MAX_HARMONIC_EVALUATIONS / samples.

    Returns
    -------
    RoadProfile
        Samples at x_m = m·step, m = 0..N-1, N = floor(length/step) + 1 ≤ MAX_PROFILE_SAMPLES.

    Notes
    -----
    Both methods build z(x) = Σ_k A_k cos(2π n_k x + φ_k) with φ_k uniform on [0, 2π) and
    A_k = sqrt(2 S(n_k) Δn_k), so that the variance Σ A_k²/2 = Σ S(n_k) Δn_k ≈ ∫ S dn.

    - "ifft": n_k = k/(M·step) on the FFT grid of M = N samples (Δn = 1/(M step)); the spectrum
      X_k = (M A_k / 2) e^{jφ_k} is inverted with ``numpy.fft.irfft`` (x = (1/M) Σ X_k e^{...}).
      The profile is periodic with period M·step.
    - "harmonics": K = ``harmonics`` frequencies n_k = n_min + (k + u_k) Δn, Δn = (n_max − n_min)/K,
      u_k uniform on [0, 1) (the random offset keeps the record from being periodic), summed
      directly. With Δn ≥ 1/length the harmonics are resolved by the record and its PSD estimate
      matches the model; a coarser Δn under-resolves the lowest octaves.

    References
    ----------
    Lecture "Road profile" ("recreate a road profile on which one drives"); Shinozuka & Jan (1972)
    (spectral representation with random phases).
    """
    samples = _profile_samples(length_m, step_m)
    n_max = _upper_band(step_m, n_min_cycles_per_m, n_max_cycles_per_m)
    rng = np.random.default_rng(seed)
    distance = np.arange(samples, dtype=np.float64) * step_m
    if method == "ifft":
        elevation = _ifft_elevation(model, samples, step_m, n_min_cycles_per_m, n_max, rng)
    elif method == "harmonics":
        band = (n_min_cycles_per_m, n_max)
        elevation = _harmonics_elevation(model, distance, length_m, band, harmonics, rng)
    else:
        raise ValueError(f"unknown synthesis method {method!r}")
    elevation = elevation - elevation.mean()
    return RoadProfile(distance_m=distance, elevation_m=np.asarray(elevation, dtype=np.float64))


def random_sampled_profile(
    model: RoadPsd,
    length_m: float,
    step_m: float,
    seed: int,
    start_m: float = 0.0,
) -> SampledProfile:
    """Return a synthesised random road as a :class:`~olley.physics.roads.SampledProfile`.

    Parameters
    ----------
    model : RoadPsd
        Target PSD (e.g. :func:`iso8608_psd`).
    length_m, step_m : float
        Length and sample spacing [m] (see :func:`synthesize_profile`).
    seed : int
        Seed: the same seed gives the same road.
    start_m : float
        Distance of the first sample [m]; the profile covers [start, start + length].

    Returns
    -------
    SampledProfile
        For the time simulation (held at its end values outside the covered distance).

    References
    ----------
    Lecture "Road profile" ("for non linear models … recreate a road profile on which one
    drives"); :func:`synthesize_profile` (inverse FFT, random phases).
    """
    finite("start_m", start_m)
    profile = synthesize_profile(model, length_m, step_m, seed)
    return SampledProfile(profile.distance_m + start_m, profile.elevation_m)


def _uniform_profile(distance_m: ArrayLike, elevation_m: ArrayLike) -> tuple[float, FloatArray]:
    """The profile's step and elevations, checked, resampled linearly onto a uniform grid of the
    median step when its spacing is not uniform."""
    x = np.asarray(distance_m, dtype=np.float64)
    z = np.asarray(elevation_m, dtype=np.float64)
    if x.ndim != 1 or z.ndim != 1 or x.size != z.size:
        raise ValueError("distance_m and elevation_m must be 1-D arrays of the same length")
    if x.size < 16:
        raise ValueError("need at least 16 samples")
    if x.size > MAX_PROFILE_SAMPLES:
        raise ValueError(f"more than {MAX_PROFILE_SAMPLES} samples")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(z))):
        raise ValueError("distance_m and elevation_m must be finite")
    dx = np.diff(x)
    if np.any(dx <= 0):
        raise ValueError("distance_m must be strictly increasing")
    step = float(np.median(dx))
    if np.max(np.abs(dx - step)) > 1e-6 * step:
        samples = int(np.floor((x[-1] - x[0]) / step)) + 1
        grid = x[0] + np.arange(samples) * step
        z = np.interp(grid, x, z)
    return step, z


def _welch_segment(n_samples: int, segment_samples: int | None) -> int:
    """Welch's segment length: the power of two nearest N/4 by default, within [16, N]."""
    if segment_samples is None:
        segment = int(2 ** np.round(np.log2(n_samples / 4.0)))
        segment = max(16, min(segment, n_samples))
    else:
        segment = int(segment_samples)
        if not 8 <= segment <= n_samples:
            raise ValueError("segment_samples must be within [8, number of samples]")
    return segment


def _fit_power_law(
    n: FloatArray, psd: FloatArray, low: float, high: float
) -> tuple[FloatArray, float, float]:
    """The third-octave band edges over [low, high] and the least-squares line
    log10 S = log10 G − p log10(n/n0) through the band averages: (edges, −p, log10 G)
    (ISO 8608 fitted approximation)."""
    # Third-octave band averages (energy / width) before the log-log fit: each band weighs the
    # same, and a line spectrum (sum of harmonics) with empty Welch bins is not biased low.
    edges = low * 2.0 ** (np.arange(0.0, np.log2(high / low) + 1e-9, 1.0 / 3.0))
    centres, levels = [], []
    for lo, hi in itertools.pairwise(edges):
        inside = (n >= lo) & (n < hi)
        if np.count_nonzero(inside) >= 1:
            centres.append(np.sqrt(lo * hi))
            levels.append(float(np.mean(psd[inside])))
    level_array = np.asarray(levels)
    if np.count_nonzero(level_array > 0) < 3:
        raise ValueError("too few PSD points inside the fit band; give a longer profile")
    positive = level_array > 0
    slope, intercept = np.polyfit(
        np.log10(np.asarray(centres)[positive] / ISO8608_REFERENCE_SPATIAL_FREQUENCY_CYCLES_PER_M),
        np.log10(level_array[positive]),
        1,
    )
    return edges, slope, intercept


def estimate_profile_psd(
    distance_m: ArrayLike,
    elevation_m: ArrayLike,
    fit_min_cycles_per_m: float = 0.02,
    fit_max_cycles_per_m: float = 2.0,
    segment_samples: int | None = None,
) -> ProfilePsdEstimate:
    """Estimate the PSD of a measured profile, fit G and p, and classify it (ISO 8608).

    Parameters
    ----------
    distance_m : array_like
        Distances [m], strictly increasing. A non-uniform spacing is resampled linearly onto a
        uniform grid with the median step.
    elevation_m : array_like
        Elevations [m], finite, same length, at least 16 samples.
    fit_min_cycles_per_m, fit_max_cycles_per_m : float
        Requested fit band [cycle/m]; clipped to [2 Δn_Welch, 0.8 × Nyquist].
    segment_samples : int | None
        Welch segment length; default the power of two nearest N/4 (about 7 averages with 50 %
        overlap), at most N.

    Returns
    -------
    ProfilePsdEstimate
        Welch PSD, fitted G at n0 = 0.1 cycle/m and p, and the ISO 8608 class of G.

    Notes
    -----
    Welch (Hann window, 50 % overlap, linear detrend per segment, one-sided density) gives
    S(n) [m³]. The PSD is averaged in third-octave bands over the fit band, and the fit is the
    least-squares line log10 S = log10 G − p log10(n/n0) through the band averages.

    References
    ----------
    Lecture "Road profile" (PSD by FFT of the measured profile); ISO 8608:1995 (PSD
    estimation and fitted approximation); Welch (1967), IEEE Trans. Audio Electroacoust. 15(2)
    (``scipy.signal.welch``).
    """
    step, z = _uniform_profile(distance_m, elevation_m)
    segment = _welch_segment(z.size, segment_samples)
    n, psd = signal.welch(
        z, fs=1.0 / step, window="hann", nperseg=segment, detrend="linear", scaling="density"
    )
    n = np.asarray(n[1:], dtype=np.float64)
    psd = np.asarray(psd[1:], dtype=np.float64)
    low = max(fit_min_cycles_per_m, 2.0 * n[0])
    high = min(fit_max_cycles_per_m, 0.8 * 0.5 / step)
    if not low < high:
        raise ValueError("the fit band is empty for this profile; give a longer profile")
    edges, slope, intercept = _fit_power_law(n, psd, low, high)
    g = float(10.0**intercept)
    band = (n >= edges[0]) & (n < edges[-1])
    return ProfilePsdEstimate(
        spatial_frequency_cycles_per_m=n,
        psd_m3=psd,
        g_m3=g,
        exponent=float(-slope),
        road_class=iso8608_class_of(g),
        fit_min_cycles_per_m=float(n[band][0]),
        fit_max_cycles_per_m=float(n[band][-1]),
    )


def _check_speed(speed_m_s: float) -> None:
    positive("speed_m_s", speed_m_s)
