"""Deterministic road inputs: elevation as a function of the distance along the road.

Each road is a frozen dataclass; :func:`road_elevation_m` evaluates any of them on an array of
distances. The time-domain half car (:mod:`olley.physics.simulation`) samples the road under the
front wheel at x and under the rear wheel at x − L, which reproduces the wheelbase delay L/V of
the lecture (slide "wheelbase filtering"; Gillespie Fig 5.29, Fig 5.35).

References
----------
MECA0525 "Comfort and road holding", slides "Pitch and bounce" (vehicle passing over a road bump,
Gillespie Fig 5.35) and "wheelbase filtering" (sinusoidal road of wavelength λ, Gillespie Fig 5.29).
T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, 1992, ch. 5 (ride).
J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, 2001, ch. 7 (vehicle ride).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from olley_shared.vocabulary import STEP_RISE_LENGTH_M

from olley.physics._checks import finite, non_negative, positive, store_floats


@dataclass(frozen=True)
class CosineBump:
    """A single cosine-shaped bump (one full period of 1 − cos).

    Attributes
    ----------
    height_m : float
        Bump height h [m], > 0.
    length_m : float
        Bump length ℓ along the road [m], > 0.
    start_m : float
        Distance x0 where the bump begins [m].

    Notes
    -----
    z(x) = h/2 · (1 − cos(2π (x − x0)/ℓ)) for x0 ≤ x ≤ x0 + ℓ, else 0. The profile and its slope are
    continuous, so the bump excites the car around the frequency V/ℓ.

    References
    ----------
    Lecture slide "Pitch and bounce", vehicle passing over a road bump (Gillespie Fig 5.35).
    """

    height_m: float
    length_m: float
    start_m: float = 5.0

    def __post_init__(self) -> None:
        store_floats(self, "height_m", "length_m", "start_m")
        positive("bump height_m", self.height_m)
        positive("bump length_m", self.length_m)
        finite("bump start_m", self.start_m)


@dataclass(frozen=True)
class Pothole:
    """A single cosine-shaped dip: the negative of a :class:`CosineBump`.

    Attributes
    ----------
    depth_m : float
        Pothole depth d [m], > 0 (the road goes down by d at the middle).
    length_m : float
        Pothole length ℓ along the road [m], > 0.
    start_m : float
        Distance x0 where the pothole begins [m].

    Notes
    -----
    z(x) = −d/2 · (1 − cos(2π (x − x0)/ℓ)) for x0 ≤ x ≤ x0 + ℓ, else 0.

    References
    ----------
    Lecture slide "Pitch and bounce" (isolated road excitation, Gillespie Fig 5.35).
    """

    depth_m: float
    length_m: float
    start_m: float = 5.0

    def __post_init__(self) -> None:
        store_floats(self, "depth_m", "length_m", "start_m")
        positive("pothole depth_m", self.depth_m)
        positive("pothole length_m", self.length_m)
        finite("pothole start_m", self.start_m)


class ImpulsiveStepError(ValueError):
    """A step that rises over zero length, driven on a tire with damping.

    The road velocity of a jump is a Dirac impulse h·δ(t), so the tire damper's force c_t·ż0 is an
    impulse too: the tire force has no finite peak, and any sampled value of it grows without bound
    as the time step shrinks. Give the step a rise length > 0 (a tire envelops a step over its
    contact length, :data:`STEP_RISE_LENGTH_M`), or set the tire damping to 0.
    """

    def __init__(self) -> None:
        super().__init__(
            "a step that rises over zero length (rise_length_m = 0) on a tire with damping has "
            "no finite tire force: the road velocity of a jump is an impulse, and so is the tire "
            "damper's force c_t·ż0. Give the step a rise length > 0 (a tire envelops a step over "
            f"its contact length, about {STEP_RISE_LENGTH_M:g} m for a car), or set "
            "tire_damping_n_s_per_m to 0"
        )


@dataclass(frozen=True)
class Step:
    """A step in the road elevation, rising linearly over a short length.

    Attributes
    ----------
    height_m : float
        Step height h [m], non-zero; negative for a step down.
    start_m : float
        Distance x0 where the step begins to rise [m].
    rise_length_m : float
        Length ℓ_r over which the road rises from 0 to h [m], ≥ 0; default
        :data:`STEP_RISE_LENGTH_M`, a tire's contact length. 0 is an exact jump, which a tire
        with damping cannot take (:class:`ImpulsiveStepError`).

    Notes
    -----
    z(x) = 0 for x < x0, h (x − x0)/ℓ_r on [x0, x0 + ℓ_r), and h for x ≥ x0 + ℓ_r. The linear
    rise is what a tire with a uniform contact pressure makes of a sharp step: its effective road
    is the road averaged over the contact length (Pacejka ch. 10), so the road velocity under the
    tire is h V/ℓ_r for ℓ_r/V seconds instead of an impulse.

    References
    ----------
    Lecture slide "Pitch and bounce" (isolated road excitation); Wong §7.2 (vehicle ride models);
    Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., 2012, ch. 10 (tire enveloping of short road
    unevennesses).
    """

    height_m: float
    start_m: float = 5.0
    rise_length_m: float = STEP_RISE_LENGTH_M

    def __post_init__(self) -> None:
        store_floats(self, "height_m", "start_m", "rise_length_m")
        finite("step height_m", self.height_m)
        if self.height_m == 0.0:
            raise ValueError("step height_m must be non-zero")
        finite("step start_m", self.start_m)
        non_negative("step rise_length_m", self.rise_length_m)


@dataclass(frozen=True)
class Sine:
    """A sinusoidal road of one wavelength.

    Attributes
    ----------
    amplitude_m : float
        Amplitude a [m] (half the peak-to-peak height), > 0.
    wavelength_m : float
        Wavelength λ [m], > 0.

    Notes
    -----
    z(x) = a · sin(2π x/λ) for every x. Travelled at speed V it excites the car at f = V/λ; the
    rear wheel sees it delayed by L/V (wheelbase filtering).

    References
    ----------
    Lecture slide "wheelbase filtering": two-axle vehicle on a sinusoidal road (Gillespie Fig 5.29).
    """

    amplitude_m: float
    wavelength_m: float

    def __post_init__(self) -> None:
        store_floats(self, "amplitude_m", "wavelength_m")
        positive("sine amplitude_m", self.amplitude_m)
        positive("sine wavelength_m", self.wavelength_m)


@dataclass(frozen=True)
class SampledProfile:
    """A measured or synthetic profile given as samples (distance, elevation).

    Attributes
    ----------
    distance_m : tuple of float
        Distances along the road [m], strictly increasing, at least 2 samples. A sequence or an
        array may be passed; it is stored as a tuple of floats (so the road is immutable).
    elevation_m : tuple of float
        Elevation at each distance [m], same length as ``distance_m``.

    Notes
    -----
    Between samples the elevation is interpolated linearly; before the first and after the last
    sample it is held at the end value (zero-order extension).

    References
    ----------
    Wong §7.1 (road surface profile as the ride excitation); lecture slide "Pitch and bounce".
    """

    distance_m: Sequence[float] | NDArray[np.float64]
    elevation_m: Sequence[float] | NDArray[np.float64]

    def __post_init__(self) -> None:
        distance = np.asarray(self.distance_m, dtype=np.float64)
        elevation = np.asarray(self.elevation_m, dtype=np.float64)
        if distance.ndim != 1 or elevation.ndim != 1:
            raise ValueError("profile distance_m and elevation_m must be one-dimensional")
        if distance.size != elevation.size:
            raise ValueError(
                f"profile distance_m ({distance.size} samples) and elevation_m "
                f"({elevation.size} samples) must have the same length"
            )
        if distance.size < 2:
            raise ValueError("profile needs at least 2 samples")
        if not (np.all(np.isfinite(distance)) and np.all(np.isfinite(elevation))):
            raise ValueError("profile distance_m and elevation_m must be finite")
        if not np.all(np.diff(distance) > 0.0):
            raise ValueError("profile distance_m must be strictly increasing")
        object.__setattr__(self, "distance_m", tuple(float(v) for v in distance))
        object.__setattr__(self, "elevation_m", tuple(float(v) for v in elevation))
        # Read-only arrays of the same samples, so that evaluating the road (many times per
        # simulation) does not convert the tuples again.
        for name, values in (("_distance", distance), ("_elevation", elevation)):
            array = np.array(values, dtype=np.float64)
            array.flags.writeable = False
            object.__setattr__(self, name, array)

    @property
    def distance_array_m(self) -> NDArray[np.float64]:
        """``distance_m`` as a read-only array [m]."""
        return self._distance  # type: ignore[attr-defined,no-any-return]

    @property
    def elevation_array_m(self) -> NDArray[np.float64]:
        """``elevation_m`` as a read-only array [m]."""
        return self._elevation  # type: ignore[attr-defined,no-any-return]


Road = CosineBump | Pothole | Step | Sine | SampledProfile
"""Any deterministic road input of this module."""


def _cosine_pulse(
    x: NDArray[np.float64], height_m: float, length_m: float, start_m: float
) -> NDArray[np.float64]:
    with np.errstate(over="ignore", invalid="ignore"):  # u = ±inf lies outside: elevation 0
        u = (x - start_m) / length_m
        inside = (u >= 0.0) & (u <= 1.0)
        return np.where(inside, 0.5 * height_m * (1.0 - np.cos(2.0 * np.pi * u)), 0.0)


def road_elevation_m(road: Road, distance_m: ArrayLike) -> NDArray[np.float64]:
    """Evaluate a road's elevation at given distances.

    Parameters
    ----------
    road : Road
        A :class:`CosineBump`, :class:`Pothole`, :class:`Step`, :class:`Sine` or
        :class:`SampledProfile`.
    distance_m : array_like
        Distances along the road [m], any shape, finite.

    Returns
    -------
    ndarray
        Elevation z(x) [m], same shape as ``distance_m``.

    Notes
    -----
    Bump z = h/2 (1 − cos(2π(x − x0)/ℓ)) on [x0, x0 + ℓ]; pothole the negative of it; step
    z = h min(1, (x − x0)/ℓ_r) for x ≥ x0 (z = h for x ≥ x0 when ℓ_r = 0); sine
    z = a sin(2πx/λ); samples: linear interpolation, held at the ends.

    References
    ----------
    Lecture slides "Pitch and bounce" (road bump, Gillespie Fig 5.35) and "wheelbase filtering"
    (sinusoidal road, Gillespie Fig 5.29).
    """
    x = np.asarray(distance_m, dtype=np.float64)
    if not np.all(np.isfinite(x)):
        raise ValueError("distance_m must be finite")
    if isinstance(road, CosineBump):
        return _cosine_pulse(x, road.height_m, road.length_m, road.start_m)
    if isinstance(road, Pothole):
        return _cosine_pulse(x, -road.depth_m, road.length_m, road.start_m)
    if isinstance(road, Step):
        if road.rise_length_m == 0.0:
            return np.where(x >= road.start_m, road.height_m, 0.0)
        with np.errstate(over="ignore", invalid="ignore"):  # u = ±inf: clipped to 0 or 1
            u = np.clip((x - road.start_m) / road.rise_length_m, 0.0, 1.0)
        return np.asarray(road.height_m * u, dtype=np.float64)
    if isinstance(road, Sine):
        with np.errstate(over="ignore"):  # checked just below
            phase = 2.0 * np.pi * x / road.wavelength_m
        if not np.all(np.isfinite(phase)):
            raise ValueError("distance_m/wavelength_m overflows a float; use less extreme values")
        return np.asarray(road.amplitude_m * np.sin(phase), dtype=np.float64)
    if isinstance(road, SampledProfile):
        return np.asarray(
            np.interp(x, road.distance_array_m, road.elevation_array_m), dtype=np.float64
        )
    raise ValueError(f"unknown road type {type(road).__name__}")


def road_slope(road: Road, distance_m: ArrayLike) -> NDArray[np.float64]:
    """The road's slope dz/dx [-] at given distances: the derivative of
    :func:`road_elevation_m`, the one just after x where it jumps (a bump's ends, a sampled
    profile's samples); 0 on a step of no rise, whose jump has no slope.

    Notes
    -----
    Bump dz/dx = (π h/ℓ) sin(2π(x − x0)/ℓ) on [x0, x0 + ℓ); step h/ℓ_r on [x0, x0 + ℓ_r); sine
    (2π a/λ) cos(2πx/λ); samples: each segment's slope.

    References
    ----------
    Lecture slides "Pitch and bounce" (road bump) and "wheelbase filtering" (sinusoidal road).
    """
    x = np.asarray(distance_m, dtype=np.float64)
    if not np.all(np.isfinite(x)):
        raise ValueError("distance_m must be finite")
    if isinstance(road, CosineBump | Pothole):
        height = road.height_m if isinstance(road, CosineBump) else -road.depth_m
        u = (x - road.start_m) / road.length_m
        inside = (u >= 0.0) & (u < 1.0)
        slope = np.pi * height / road.length_m * np.sin(2.0 * np.pi * u)
        return np.asarray(np.where(inside, slope, 0.0), dtype=np.float64)
    if isinstance(road, Step):
        if road.rise_length_m == 0.0:
            return np.zeros_like(x)
        inside = (x >= road.start_m) & (x < road.start_m + road.rise_length_m)
        return np.where(inside, road.height_m / road.rise_length_m, 0.0)
    if isinstance(road, Sine):
        k = 2.0 * np.pi / road.wavelength_m
        return np.asarray(road.amplitude_m * k * np.cos(k * x), dtype=np.float64)
    if isinstance(road, SampledProfile):
        d, e = road.distance_array_m, road.elevation_array_m
        i = np.clip(np.searchsorted(d, x, side="right") - 1, 0, d.size - 2)
        slope = (e[i + 1] - e[i]) / (d[i + 1] - d[i])
        return np.asarray(np.where((x >= d[0]) & (x < d[-1]), slope, 0.0), dtype=np.float64)
    raise ValueError(f"unknown road type {type(road).__name__}")


def excitation_frequency_hz(road: Road, speed_m_s: float) -> float | None:
    """Return the characteristic excitation frequency of a road driven at a speed.

    Parameters
    ----------
    road : Road
        The road input.
    speed_m_s : float
        Vehicle speed V [m/s], finite and ≥ 0.

    Returns
    -------
    float or None
        f = V/λ [Hz] for a :class:`Sine`; f = V/ℓ [Hz] for a :class:`CosineBump` or
        :class:`Pothole` (the frequency of its 1 − cos shape); None for a :class:`Step` or a
        :class:`SampledProfile`, which have no single frequency.

    Notes
    -----
    A spatial wavelength λ travelled at V is a temporal period λ/V (lecture slide "wheelbase
    filtering": f = V/λ).

    References
    ----------
    Lecture slide "wheelbase filtering" (Gillespie Fig 5.29); Wong §7.1 (f = V/λ).
    """
    non_negative("speed_m_s", speed_m_s)
    if isinstance(road, Sine | CosineBump | Pothole):
        length = road.wavelength_m if isinstance(road, Sine) else road.length_m
        frequency = speed_m_s / length
        if not math.isfinite(frequency):
            raise ValueError("speed_m_s/length overflows a float; use less extreme values")
        return frequency
    if isinstance(road, Step | SampledProfile):
        return None
    raise ValueError(f"unknown road type {type(road).__name__}")


@dataclass(frozen=True)
class RoadPiece:
    """One analytic piece of a road: z(x) on [start_m, end_m) in closed form.

    Attributes
    ----------
    start_m, end_m : float
        The piece's extent along the road [m]; −inf and +inf for the unbounded ends.
    origin_m : float
        Local origin x_r of the closed form [m] (the piece's start, or 0 when it is unbounded).
    constant_m : float
        c0 [m].
    slope : float
        c1 [m/m].
    cosine_m, sine_m : float
        cc, cs [m].
    wavenumber_rad_per_m : float
        κ [rad/m]; 0 where the piece has no oscillating part.

    Notes
    -----
    z(x) = c0 + c1 (x − x_r) + cc cos(κ (x − x_r)) + cs sin(κ (x − x_r)). Bump, pothole, step and
    sine are each a few such pieces, so a wheel driving at V sees, on each piece, an input
    r(t) = c0' + c1' τ + cc' cos(κVτ) + cs' sin(κVτ): the output of a small linear generator,
    which :mod:`olley.physics.simulation` integrates exactly with the car.
    """

    start_m: float
    end_m: float
    origin_m: float
    constant_m: float = 0.0
    slope: float = 0.0
    cosine_m: float = 0.0
    sine_m: float = 0.0
    wavenumber_rad_per_m: float = 0.0


def road_pieces(road: Road) -> tuple[RoadPiece, ...] | None:
    """Return a bump, pothole, step or sine road as analytic pieces; None for samples.

    Parameters
    ----------
    road : Road
        The road input.

    Returns
    -------
    tuple of RoadPiece or None
        Pieces in order of distance, covering (−inf, +inf); None for a :class:`SampledProfile`,
        which is linear between its own samples.

    Notes
    -----
    Bump of height h and length ℓ from x0: 0, then h/2 − h/2 cos(2π(x − x0)/ℓ) on [x0, x0 + ℓ),
    then 0 (a pothole is the same with −d). Step: 0, then h (x − x0)/ℓ_r on [x0, x0 + ℓ_r), then
    h. Sine: a sin(2πx/λ) everywhere. Each piece evaluates as :func:`road_elevation_m` does.

    References
    ----------
    Lecture slides "Pitch and bounce" (road bump, Gillespie Fig 5.35) and "wheelbase filtering"
    (sinusoidal road, Gillespie Fig 5.29).
    """
    inf = math.inf
    if isinstance(road, CosineBump | Pothole):
        height = road.height_m if isinstance(road, CosineBump) else -road.depth_m
        x0, x1 = road.start_m, road.start_m + road.length_m
        return (
            RoadPiece(-inf, x0, 0.0),
            RoadPiece(
                x0,
                x1,
                x0,
                constant_m=0.5 * height,
                cosine_m=-0.5 * height,
                wavenumber_rad_per_m=2.0 * math.pi / road.length_m,
            ),
            RoadPiece(x1, inf, 0.0),
        )
    if isinstance(road, Step):
        x0, x1 = road.start_m, road.start_m + road.rise_length_m
        rise = (RoadPiece(x0, x1, x0, slope=road.height_m / road.rise_length_m),) if x1 > x0 else ()
        return (RoadPiece(-inf, x0, 0.0), *rise, RoadPiece(x1, inf, 0.0, road.height_m))
    if isinstance(road, Sine):
        return (
            RoadPiece(
                -inf,
                inf,
                0.0,
                sine_m=road.amplitude_m,
                wavenumber_rad_per_m=2.0 * math.pi / road.wavelength_m,
            ),
        )
    if isinstance(road, SampledProfile):
        return None
    raise ValueError(f"unknown road type {type(road).__name__}")
