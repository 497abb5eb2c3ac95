"""The ride-limiting speed: where the driver's absorbed power reaches 6 W on a road PSD
(lecture "Absorbed power"; Pradko & Lee 1966; US Army AMM-75 / NATO Reference Mobility Model).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final, Literal

import numpy as np
from numpy.typing import ArrayLike
from scipy import optimize

from olley.physics._checks import positive
from olley.physics.comfort.limits import ABSORBED_POWER_TOLERANCE_W
from olley.physics.half_car.model import HalfCar, half_car_arrays
from olley.physics.quarter_car import (
    QUARTER_CAR_FIELDS,
    QuarterCar,
)
from olley.physics.random_response.common import FloatArray
from olley.physics.random_response.half_car_random import half_car_random_figures
from olley.physics.random_response.quarter_car_random import quarter_car_random_figures
from olley.physics.road_psd import (
    DEFAULT_BAND_CYCLES_PER_M,
    RoadPsd,
)

RIDE_LIMITING_SPEED_RANGE_M_S: Final[tuple[float, float]] = (1.0, 60.0)
"""Nominal search range of the ride-limiting speed, walking pace to 216 km/h [m/s]."""

RIDE_LIMITING_SPEED_FLOOR_M_S: Final[float] = 1e-3
"""Lowest speed searched when 6 W is already exceeded at the range's low end [m/s].

1 mm/s (3.6 m/h) is no driving speed: a road that still makes the driver absorb 6 W there is
too rough to drive in comfort at any speed, and the search gives up."""

RIDE_LIMITING_SPEED_RTOL: Final[float] = 1e-6
"""Relative speed tolerance of Brent's method on the ride-limiting speed [-]."""

RIDE_LIMITING_GRID_POINTS_PER_DECADE: Final[int] = 6
"""Density of the log speed grid that brackets the 6 W crossing [points/decade]; the nominal
1–60 m/s range gets 12 points as before (ratio 1.45 between neighbours)."""

RideLimitingCase = Literal["below", "within", "above"]
"""Where the ride-limiting speed lies relative to the nominal search range."""


@dataclass(frozen=True)
class RideLimitingSpeed:
    """Ride-limiting speed on a road: where the driver's absorbed power reaches the tolerance.

    Attributes
    ----------
    speed_m_s : float | None
        The lowest speed at which the absorbed power reaches the tolerance [m/s]; None when it is
        not reached up to ``search_high_m_s`` (case "above") or is already exceeded at
        ``floor_m_s`` (case "below").
    case : {"below", "within", "above"}
        "below": the tolerance is already exceeded at ``search_low_m_s``, so the speed (if any)
        lies below the nominal range; "within": it is reached inside the range; "above": it is
        not reached up to ``search_high_m_s``.
    search_low_m_s, search_high_m_s : float
        The nominal search range [m/s].
    floor_m_s : float
        Lowest speed searched in the case "below" [m/s].
    absorbed_power_w : float | None
        Absorbed power at ``speed_m_s`` [W] (the tolerance within the root finder's accuracy);
        None when there is no speed.
    tolerance_w : float
        Absorbed-power tolerance [W], 6 W by default.
    """

    speed_m_s: float | None
    case: RideLimitingCase
    search_low_m_s: float
    search_high_m_s: float
    floor_m_s: float
    absorbed_power_w: float | None
    tolerance_w: float


def absorbed_power_at_speed_w(
    car: QuarterCar | HalfCar,
    road: RoadPsd,
    speed_m_s: float,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
) -> float:
    """Return the absorbed power at the body (quarter car) or seat (half car, at the CG) [W].

    Parameters
    ----------
    car : QuarterCar | HalfCar
        The vehicle (quarter car: body acceleration; half car: seat at the CG).
    road : RoadPsd
        Road PSD, e.g. an ISO 8608 class.
    speed_m_s : float
        Vehicle speed V [m/s], > 0.
    band_cycles_per_m : (float, float)
        Spatial-frequency band of the road [cycle/m], 0 < n_min < n_max.

    Returns
    -------
    float
        Average absorbed power P [W].

    Notes
    -----
    P = ∫ K(f) |H_a(jω)|² S_road(f) df over f = V n, with H_a the body (seat) acceleration
    response per metre of road, S_road the temporal road PSD at speed V and K(f) the
    absorbed-power gain of :func:`olley.physics.comfort.absorbed_power_gain_w_per_m2_s4`; the
    ``absorbed_power_w`` of :func:`quarter_car_random_response` or
    :func:`half_car_random_response` on 1500 points.

    References
    ----------
    Pradko & Lee (1966); lecture "Absorbed power"; see :mod:`olley.physics.comfort`.
    """
    positive("speed_m_s", speed_m_s)
    return float(absorbed_power_at_speeds_w(car, road, [speed_m_s], band_cycles_per_m)[0])


def absorbed_power_at_speeds_w(
    car: QuarterCar | HalfCar,
    road: RoadPsd,
    speeds_m_s: ArrayLike,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
) -> FloatArray:
    """Return :func:`absorbed_power_at_speed_w` at several speeds at once [W].

    Parameters
    ----------
    car : QuarterCar | HalfCar
        The vehicle (quarter car: body acceleration; half car: seat at the CG).
    road : RoadPsd
        Road PSD.
    speeds_m_s : array_like
        Speeds V [m/s], > 0.
    band_cycles_per_m : (float, float)
        Spatial-frequency band [cycle/m].

    Returns
    -------
    ndarray
        The absorbed power at each speed [W].

    References
    ----------
    Pradko & Lee (1966); lecture "Absorbed power"; :func:`quarter_car_random_figures`.
    """
    speeds = np.atleast_1d(np.asarray(speeds_m_s, dtype=np.float64))
    if isinstance(car, QuarterCar):
        values = {name: getattr(car, name) for name in QUARTER_CAR_FIELDS}
        return quarter_car_random_figures(values, road, speeds, band_cycles_per_m).absorbed_power_w
    return half_car_random_figures(
        half_car_arrays(car), road, speeds, band_cycles_per_m=band_cycles_per_m
    ).absorbed_power_w


def _speed_grid(low_m_s: float, high_m_s: float) -> list[float]:
    """Log speed grid from low to high, both included, ≥ 2 points, ~6 points per decade."""
    decades = float(np.log10(high_m_s / low_m_s))
    points = max(2, int(np.ceil(RIDE_LIMITING_GRID_POINTS_PER_DECADE * decades)) + 1)
    return [float(v) for v in np.geomspace(low_m_s, high_m_s, points)]


@dataclass(frozen=True)
class _PowerSearch:
    """The absorbed power of one car on one road less the tolerance, P(V) − 6 W, and the search
    for its lowest crossing (lecture "Absorbed power")."""

    car: QuarterCar | HalfCar
    road: RoadPsd
    band_cycles_per_m: tuple[float, float]
    tolerance_w: float
    floor_m_s: float

    def excess(self, speed: float) -> float:
        power = absorbed_power_at_speed_w(self.car, self.road, speed, self.band_cycles_per_m)
        return power - self.tolerance_w

    def excesses(self, speeds: list[float]) -> list[float]:
        power = absorbed_power_at_speeds_w(self.car, self.road, speeds, self.band_cycles_per_m)
        return [float(p) - self.tolerance_w for p in power]

    def lowest_crossing(self, speeds: list[float], values: list[float]) -> float | None:
        """Brent's method on the lowest grid interval where P − 6 W goes from < 0 to ≥ 0."""
        for i in range(len(speeds) - 1):
            if values[i] < 0 <= values[i + 1]:
                root = optimize.brentq(
                    self.excess,
                    speeds[i],
                    speeds[i + 1],
                    xtol=RIDE_LIMITING_SPEED_RTOL * self.floor_m_s,
                    rtol=RIDE_LIMITING_SPEED_RTOL,
                )
                return float(root)
        return None

    def result(
        self, speed: float | None, case: RideLimitingCase, low: float, high: float
    ) -> RideLimitingSpeed:
        power = (
            None
            if speed is None
            else absorbed_power_at_speed_w(self.car, self.road, speed, self.band_cycles_per_m)
        )
        return RideLimitingSpeed(
            speed_m_s=speed,
            case=case,
            search_low_m_s=float(low),
            search_high_m_s=float(high),
            floor_m_s=float(self.floor_m_s),
            absorbed_power_w=power,
            tolerance_w=float(self.tolerance_w),
        )


def ride_limiting_speed(
    car: QuarterCar | HalfCar,
    road: RoadPsd,
    speed_range_m_s: tuple[float, float] = RIDE_LIMITING_SPEED_RANGE_M_S,
    tolerance_w: float = ABSORBED_POWER_TOLERANCE_W,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
    floor_m_s: float = RIDE_LIMITING_SPEED_FLOOR_M_S,
) -> RideLimitingSpeed:
    """Return the ride-limiting speed: the speed at which the absorbed power reaches 6 W.

    Parameters
    ----------
    car : QuarterCar | HalfCar
        The vehicle (quarter car: body acceleration; half car: seat at the CG).
    road : RoadPsd
        Road PSD, e.g. an ISO 8608 class.
    speed_range_m_s : (float, float)
        Nominal search range [m/s], 0 < low < high; default 1–60 m/s.
    tolerance_w : float
        Absorbed-power tolerance [W], default 6 W.
    band_cycles_per_m : (float, float)
        Spatial-frequency band [cycle/m].
    floor_m_s : float
        Lowest speed searched below the range [m/s], 0 < floor ≤ low; default 1 mm/s.

    Returns
    -------
    RideLimitingSpeed
        The speed, which case applies ("below", "within" or "above" the range), the range and the
        absorbed power at the speed.

    Raises
    ------
    UndampedModeError
        (a ValueError) if a mode has no damping: the absorbed power is then unbounded.

    Notes
    -----
    The absorbed power P(V) is evaluated on a log speed grid (12 points over 1–60 m/s); the
    lowest interval over which P − 6 W changes sign from negative to non-negative brackets the
    speed, which Brent's method refines to a relative tolerance of 1e-6 (d ln P / d ln V is 1 to
    ~6 on ISO 8608 roads, so P is then 6 W within ~1e-5). If P ≥ 6 W already at the low end, the
    same search runs on a log grid (6 points per decade) from ``floor_m_s`` up to the low end
    (case "below"); if P ≥ 6 W even at the floor, there is no speed.

    At low speed the band f = nV shrinks towards 0 Hz, but the integral of
    :func:`absorbed_power_at_speed_w` is on a log grid that follows the band, so it keeps its
    accuracy (within ~1e-4 of adaptive quadrature and of a Lyapunov closed form, 1 mm/s to
    60 m/s). The answer then depends on the band's upper end: with the default 10 cycle/m the
    band stops at 10 V Hz, below the wheel hop at walking pace (a 400/40 kg, 20/200 kN/m,
    1500 N·s/m quarter car on class H: 0.470 m/s over 0.01–10 cycle/m, 0.156 m/s over the
    whole band).

    References
    ----------
    Lecture "Absorbed power" (ride-limiting speed: the driver's average absorbed power reaches
    6 W); US Army AMM-75 / NATO Reference Mobility Model; ``scipy.optimize.brentq``.
    """
    low, high = speed_range_m_s
    if not (np.isfinite(low) and np.isfinite(high) and 0 < low < high):
        raise ValueError("need 0 < low < high for speed_range_m_s")
    positive("tolerance_w", tolerance_w)
    if not (np.isfinite(floor_m_s) and 0 < floor_m_s <= low):
        raise ValueError("need 0 < floor_m_s ≤ the low end of speed_range_m_s")
    search = _PowerSearch(car, road, band_cycles_per_m, tolerance_w, floor_m_s)
    speeds = _speed_grid(low, high)
    values = search.excesses(speeds)
    if values[0] < 0:
        speed = search.lowest_crossing(speeds, values)
        return search.result(speed, "above" if speed is None else "within", low, high)
    # P ≥ 6 W at the low end already: search from the floor up to the low end
    below = [*_speed_grid(floor_m_s, low)[:-1], speeds[0]]
    below_values = [*search.excesses(below[:-1]), values[0]]
    return search.result(search.lowest_crossing(below, below_values), "below", low, high)
