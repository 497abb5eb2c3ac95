"""Random response of the quarter car and the half car to a road PSD at constant speed.

A linear model with frequency response H(f) per metre of road, driven at speed V over a road of
spatial PSD S(n), responds with the PSD |H(f)|² S(f), S(f) = S(n = f/V)/V. Integrating over the
band gives the mean squares; the tire load is Gaussian (linear model, Gaussian road), so the
probability that the dynamic load falls below minus the static load (the tire leaves the
ground) follows from its r.m.s. value.

References
----------
- Lecture MECA0525, "Road profile" (S(f) = S(n)/V; "for linear models the considered loading
  can be used as input for the frequency analysis") and "Comfort and road holding".
- Wong, Theory of Ground Vehicles, §7.1–7.2 (response PSD = |H|² × input PSD, Fig 7.14).
- Newland, An Introduction to Random Vibrations, Spectral and Wavelet Analysis, ch. 7
  (S_y = |H|² S_x; correlated inputs with a delay: S_y = |H_f + H_r e^{−jωL/V}|² S_x).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Final, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize, stats

from olley.physics._checks import finite, finite_result, non_negative, positive
from olley.physics.comfort import (
    ABSORBED_POWER_TOLERANCE_W,
    FEET_PER_METRE,
    ThirdOctaveBands,
    absorbed_power_zpk,
    comfort_rating,
    covered_third_octaves,
    weighting_zpk,
    with_band_mean_squares,
)
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.grid import frequency_grid
from olley.physics.half_car import (
    HALF_CAR_FIELDS,
    HalfCar,
    half_car_arrays,
    half_car_response,
    half_car_state_space_batch,
    static_axle_loads_batch_n,
)
from olley.physics.quarter_car import (
    QUARTER_CAR_FIELDS,
    QuarterCar,
    quarter_car_pole_residue,
    quarter_car_response,
)
from olley.physics.road_psd import (
    DEFAULT_BAND_CYCLES_PER_M,
    RoadPsd,
    spatial_psd_m3,
    temporal_psd,
)
from olley.physics.spectral import (
    PoleResidue,
    delayed_cross_antiderivative,
    over_s,
    power_antiderivative,
    state_space_pole_residue,
    undamped_frequency_hz,
    weighted,
)

ComplexArray = NDArray[np.complex128]
FloatArray = NDArray[np.float64]

DEFAULT_POINTS: Final[int] = 4000
"""Points of the logarithmic frequency grid of the returned PSD curves."""

UNDAMPED_DAMPING_RATIO: Final[float] = 1e-9
"""A mode whose damping ratio is at most this is taken as undamped (its r.m.s. is unbounded)."""

REFINEMENT_REACH: Final[float] = 0.5
"""The refinement grid reaches ± this fraction of the damped frequency on each side [-]."""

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


@dataclass(frozen=True)
class QuarterCarRandomResponse:
    """Random response of a quarter car.

    Attributes
    ----------
    frequency_hz : ndarray
        Frequency grid f = nV over the band [Hz].
    road_psd_m2_s : ndarray
        Road PSD S(f) [m²/Hz].
    body_acceleration_psd : ndarray
        Body acceleration PSD [(m/s²)²/Hz].
    suspension_travel_psd : ndarray
        Suspension travel PSD [m²/Hz].
    dynamic_tire_load_psd : ndarray
        Dynamic tire load PSD [N²/Hz].
    body_acceleration_rms_m_s2 : float
        Unweighted r.m.s. body acceleration [m/s²].
    weighted_body_acceleration_rms_m_s2 : float
        ISO 2631-1 Wk-weighted r.m.s. body acceleration a_w [m/s²].
    suspension_travel_rms_m : float
        R.m.s. suspension travel [m].
    dynamic_tire_load_rms_n : float
        R.m.s. dynamic tire load [N].
    static_tire_load_n : float
        (m_s + m_us) g [N].
    dynamic_to_static_load_ratio : float
        dynamic r.m.s. / static [-].
    lift_off_probability : float
        P(dynamic load < −static load) for a zero-mean Gaussian load [-].
    comfort : str
        ISO 2631-1 Annex C words for a_w.
    absorbed_power_w : float
        Absorbed power of the body acceleration [W].
    third_octave : ThirdOctaveBands
        R.m.s. body acceleration per third-octave band [m/s²], integrated exactly over each band.
    """

    frequency_hz: FloatArray
    road_psd_m2_s: FloatArray
    body_acceleration_psd: FloatArray
    suspension_travel_psd: FloatArray
    dynamic_tire_load_psd: FloatArray
    body_acceleration_rms_m_s2: float
    weighted_body_acceleration_rms_m_s2: float
    suspension_travel_rms_m: float
    dynamic_tire_load_rms_n: float
    static_tire_load_n: float
    dynamic_to_static_load_ratio: float
    lift_off_probability: float
    comfort: str
    absorbed_power_w: float
    third_octave: ThirdOctaveBands


@dataclass(frozen=True)
class AxleRandomResponse:
    """Road-holding figures of one axle of the half car.

    Attributes
    ----------
    suspension_travel_psd : ndarray
        [m²/Hz].
    dynamic_tire_load_psd : ndarray
        [N²/Hz].
    suspension_travel_rms_m : float
        [m].
    dynamic_tire_load_rms_n : float
        [N].
    static_tire_load_n : float
        [N].
    dynamic_to_static_load_ratio : float
        [-].
    lift_off_probability : float
        P(dynamic < −static) [-].
    """

    suspension_travel_psd: FloatArray
    dynamic_tire_load_psd: FloatArray
    suspension_travel_rms_m: float
    dynamic_tire_load_rms_n: float
    static_tire_load_n: float
    dynamic_to_static_load_ratio: float
    lift_off_probability: float


@dataclass(frozen=True)
class HalfCarRandomResponse:
    """Random response of the half car (rear input delayed by L/V).

    Attributes
    ----------
    frequency_hz : ndarray
        [Hz].
    road_psd_m2_s : ndarray
        Road PSD S(f) under each wheel [m²/Hz].
    seat_acceleration_psd : ndarray
        Vertical acceleration PSD at the seat [(m/s²)²/Hz].
    seat_acceleration_rms_m_s2 : float
        Unweighted r.m.s. seat acceleration [m/s²].
    weighted_seat_acceleration_rms_m_s2 : float
        Wk-weighted a_w [m/s²].
    pitch_acceleration_rms_rad_s2 : float
        R.m.s. pitch acceleration [rad/s²].
    front, rear : AxleRandomResponse
        Road holding per axle.
    comfort : str
        ISO 2631-1 Annex C words for a_w.
    absorbed_power_w : float
        Absorbed power at the seat [W].
    seat_position_m : float
        Seat position from the CG, positive forward [m].
    third_octave : ThirdOctaveBands
        R.m.s. seat acceleration per third-octave band [m/s²], integrated exactly over each band.
    """

    frequency_hz: FloatArray
    road_psd_m2_s: FloatArray
    seat_acceleration_psd: FloatArray
    seat_acceleration_rms_m_s2: float
    weighted_seat_acceleration_rms_m_s2: float
    pitch_acceleration_rms_rad_s2: float
    front: AxleRandomResponse
    rear: AxleRandomResponse
    comfort: str
    absorbed_power_w: float
    seat_position_m: float
    third_octave: ThirdOctaveBands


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


def _band_grid(speed_m_s: float, band_cycles_per_m: tuple[float, float], points: int) -> FloatArray:
    n_min, n_max = band_cycles_per_m
    positive("speed_m_s", speed_m_s)
    if not (np.isfinite(n_min) and np.isfinite(n_max) and 0 < n_min < n_max):
        raise ValueError("need 0 < n_min < n_max for the spatial-frequency band")
    if points < 16:
        raise ValueError("points must be ≥ 16")
    return frequency_grid(n_min * speed_m_s, n_max * speed_m_s, points, "log")


def quarter_car_random_response(
    car: QuarterCar,
    road: RoadPsd,
    speed_m_s: float,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
    points: int = DEFAULT_POINTS,
) -> QuarterCarRandomResponse:
    """Return the random response of a quarter car on a road PSD at speed V.

    Parameters
    ----------
    car : QuarterCar
        The vehicle.
    road : RoadPsd
        Road PSD model.
    speed_m_s : float
        V [m/s], > 0.
    band_cycles_per_m : (float, float)
        Spatial-frequency band integrated [cycle/m], default 0.01–10.
    points : int
        Points of the logarithmic frequency grid (f = nV).

    Returns
    -------
    QuarterCarRandomResponse
        Response PSDs and r.m.s. values.

    Raises
    ------
    UndampedModeError
        (a ValueError) if a mode has no damping (c = c_t = 0): σ² = ∫ |H|² S df then diverges
        at the resonance.

    Notes
    -----
    S_y(f) = |H_y(f)|² S(f) with H_y from :func:`olley.physics.quarter_car.quarter_car_response`;
    σ_y² = ∫ S_y df and a_w² = ∫ |W_k|² S_a df, each third-octave band's too, by
    :func:`quarter_car_random_figures` (exact for ISO 8608 roads, the same code as a sweep's), so
    the values do not depend on ``points``. The returned PSD curves are on the log grid of
    ``points`` points.

    References
    ----------
    Lecture "Road profile" (S(f) = S(n)/V); Wong §7.2, Fig 7.14; ISO 2631-1:1997 Annex A (Wk).
    """
    curve_f = _band_grid(speed_m_s, band_cycles_per_m, points)
    bands = covered_third_octaves(float(curve_f[0]), float(curve_f[-1]))
    figures = quarter_car_random_figures(
        {name: getattr(car, name) for name in QUARTER_CAR_FIELDS},
        road,
        speed_m_s,
        band_cycles_per_m,
        third_octave_hz=np.column_stack([bands.lower_hz, bands.upper_hz]),
    )
    s_road = temporal_psd(road, speed_m_s, curve_f).psd_m2_s
    h = quarter_car_response(car, curve_f)
    weighted = float(figures.weighted_body_acceleration_rms_m_s2[0])
    assert figures.third_octave_mean_square is not None
    return QuarterCarRandomResponse(
        frequency_hz=curve_f,
        road_psd_m2_s=s_road,
        body_acceleration_psd=np.abs(h.body_acceleration) ** 2 * s_road,
        suspension_travel_psd=np.abs(h.suspension_travel) ** 2 * s_road,
        dynamic_tire_load_psd=np.abs(h.dynamic_tire_load) ** 2 * s_road,
        body_acceleration_rms_m_s2=float(figures.body_acceleration_rms_m_s2[0]),
        weighted_body_acceleration_rms_m_s2=weighted,
        suspension_travel_rms_m=float(figures.suspension_travel_rms_m[0]),
        dynamic_tire_load_rms_n=float(figures.dynamic_tire_load_rms_n[0]),
        static_tire_load_n=float(figures.static_tire_load_n[0]),
        dynamic_to_static_load_ratio=float(figures.dynamic_to_static_load_ratio[0]),
        lift_off_probability=float(figures.lift_off_probability[0]),
        comfort=comfort_rating(weighted),
        absorbed_power_w=float(figures.absorbed_power_w[0]),
        third_octave=with_band_mean_squares(bands, figures.third_octave_mean_square[0]),
    )


def _axle(
    figures: AxleRandomFigures, travel: ComplexArray, load: ComplexArray, s_road: FloatArray
) -> AxleRandomResponse:
    return AxleRandomResponse(
        suspension_travel_psd=np.abs(travel) ** 2 * s_road,
        dynamic_tire_load_psd=np.abs(load) ** 2 * s_road,
        suspension_travel_rms_m=float(figures.suspension_travel_rms_m[0]),
        dynamic_tire_load_rms_n=float(figures.dynamic_tire_load_rms_n[0]),
        static_tire_load_n=float(figures.static_tire_load_n[0]),
        dynamic_to_static_load_ratio=float(figures.dynamic_to_static_load_ratio[0]),
        lift_off_probability=float(figures.lift_off_probability[0]),
    )


def half_car_random_response(
    car: HalfCar,
    road: RoadPsd,
    speed_m_s: float,
    seat_position_m: float = 0.0,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
    points: int = DEFAULT_POINTS,
) -> HalfCarRandomResponse:
    """Return the random response of the half car, the rear wheel following the front one.

    Parameters
    ----------
    car : HalfCar
        The vehicle.
    road : RoadPsd
        Road PSD model (same track under both wheels).
    speed_m_s : float
        V [m/s], > 0.
    seat_position_m : float
        Seat position from the CG, positive forward [m].
    band_cycles_per_m : (float, float)
        Spatial-frequency band [cycle/m], default 0.01–10.
    points : int
        Frequency grid points.

    Returns
    -------
    HalfCarRandomResponse
        Seat comfort and per-axle road holding.

    Raises
    ------
    UndampedModeError
        (a ValueError) if a mode has no damping: its r.m.s. response is unbounded.

    Notes
    -----
    The rear input is the front input delayed by τ = L/V, so the two inputs are fully correlated
    and S_y = |H_f + H_r e^{−jωL/V}|² S(f). :func:`olley.physics.half_car.half_car_response`
    already returns the combined H = H_f + H_r e^{−jωL/V} per metre of front road, hence
    S_y = |H|² S(f). The integrals come from :func:`half_car_random_figures` (exact for ISO 8608
    roads, the same code as a sweep's); the PSD curves are returned on the log grid.

    References
    ----------
    Lecture "wheelbase filtering" (Δt = L/V); Newland ch. 7 (response to correlated inputs);
    Wong §7.2; ISO 2631-1:1997 Annex A.
    """
    curve_f = _band_grid(speed_m_s, band_cycles_per_m, points)
    bands = covered_third_octaves(float(curve_f[0]), float(curve_f[-1]))
    figures = half_car_random_figures(
        half_car_arrays(car),
        road,
        speed_m_s,
        seat_position_m,
        band_cycles_per_m,
        third_octave_hz=np.column_stack([bands.lower_hz, bands.upper_hz]),
    )
    s_road = temporal_psd(road, speed_m_s, curve_f).psd_m2_s
    h = half_car_response(car, speed_m_s, curve_f, seat_position_m=seat_position_m)
    weighted = float(figures.weighted_seat_acceleration_rms_m_s2[0])
    assert figures.third_octave_mean_square is not None
    return HalfCarRandomResponse(
        frequency_hz=curve_f,
        road_psd_m2_s=s_road,
        seat_acceleration_psd=np.abs(h.seat_acceleration) ** 2 * s_road,
        seat_acceleration_rms_m_s2=float(figures.seat_acceleration_rms_m_s2[0]),
        weighted_seat_acceleration_rms_m_s2=weighted,
        pitch_acceleration_rms_rad_s2=float(figures.pitch_acceleration_rms_rad_s2[0]),
        front=_axle(figures.front, h.front_suspension_travel, h.front_dynamic_tire_load, s_road),
        rear=_axle(figures.rear, h.rear_suspension_travel, h.rear_dynamic_tire_load, s_road),
        comfort=comfort_rating(weighted),
        absorbed_power_w=float(figures.absorbed_power_w[0]),
        seat_position_m=float(seat_position_m),
        third_octave=with_band_mean_squares(bands, figures.third_octave_mean_square[0]),
    )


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

    def excess(speed: float) -> float:
        return absorbed_power_at_speed_w(car, road, speed, band_cycles_per_m) - tolerance_w

    def result(speed: float | None, case: RideLimitingCase) -> RideLimitingSpeed:
        power = (
            None
            if speed is None
            else absorbed_power_at_speed_w(car, road, speed, band_cycles_per_m)
        )
        return RideLimitingSpeed(
            speed_m_s=speed,
            case=case,
            search_low_m_s=float(low),
            search_high_m_s=float(high),
            floor_m_s=float(floor_m_s),
            absorbed_power_w=power,
            tolerance_w=float(tolerance_w),
        )

    def lowest_crossing(speeds: list[float], values: list[float]) -> float | None:
        for i in range(len(speeds) - 1):
            if values[i] < 0 <= values[i + 1]:
                root = optimize.brentq(
                    excess,
                    speeds[i],
                    speeds[i + 1],
                    xtol=RIDE_LIMITING_SPEED_RTOL * floor_m_s,
                    rtol=RIDE_LIMITING_SPEED_RTOL,
                )
                return float(root)
        return None

    def excesses(speeds: list[float]) -> list[float]:
        power = absorbed_power_at_speeds_w(car, road, speeds, band_cycles_per_m)
        return [float(p) - tolerance_w for p in power]

    speeds = _speed_grid(low, high)
    values = excesses(speeds)
    if values[0] < 0:
        speed = lowest_crossing(speeds, values)
        return result(speed, "above" if speed is None else "within")
    # P ≥ 6 W at the low end already: search from the floor up to the low end
    below = [*_speed_grid(floor_m_s, low)[:-1], speeds[0]]
    below_values = [*excesses(below[:-1]), values[0]]
    return result(lowest_crossing(below, below_values), "below")


# --------------------------------------------------------------------------------------------
# Batched random response: many designs at once, exact band integrals (issue 12)
# --------------------------------------------------------------------------------------------

EXACT_EXPONENTS: Final[tuple[float, ...]] = (0.0, 2.0)
"""Road PSD slopes p (S ∝ n^−p) integrated in closed form; other slopes use the quadrature."""

CHUNK_DESIGNS: Final[int] = 4096
"""Designs computed together; larger batches run slower here (they leave the cache)."""

QUADRATURE_LOG_POINTS: Final[int] = 600
"""Log-grid points of the quadrature used for the other slopes, per design."""

QUADRATURE_POINTS_PER_POLE: Final[int] = 121
"""Points of the sinh grid at each resonance of the quadrature (spacing ≤ 0.12 half-power
half-bandwidths for ζ ≥ 0.001)."""


@dataclass(frozen=True)
class QuarterCarRandomFigures:
    """The random-response figures of N quarter cars, one array entry per design.

    Attributes
    ----------
    body_acceleration_rms_m_s2, weighted_body_acceleration_rms_m_s2 : ndarray
        Unweighted and Wk-weighted r.m.s. body acceleration [m/s²].
    suspension_travel_rms_m : ndarray
        [m].
    dynamic_tire_load_rms_n, static_tire_load_n : ndarray
        [N].
    dynamic_to_static_load_ratio, lift_off_probability : ndarray
        [-].
    absorbed_power_w : ndarray
        [W].
    third_octave_mean_square : ndarray, shape (N, B), or None
        Mean-square body acceleration in each third-octave band asked for [(m/s²)²].
    """

    body_acceleration_rms_m_s2: FloatArray
    weighted_body_acceleration_rms_m_s2: FloatArray
    suspension_travel_rms_m: FloatArray
    dynamic_tire_load_rms_n: FloatArray
    static_tire_load_n: FloatArray
    dynamic_to_static_load_ratio: FloatArray
    lift_off_probability: FloatArray
    absorbed_power_w: FloatArray
    third_octave_mean_square: FloatArray | None = None


@dataclass(frozen=True)
class AxleRandomFigures:
    """Road-holding figures of one axle of N half cars (see :class:`AxleRandomResponse`)."""

    suspension_travel_rms_m: FloatArray
    dynamic_tire_load_rms_n: FloatArray
    static_tire_load_n: FloatArray
    dynamic_to_static_load_ratio: FloatArray
    lift_off_probability: FloatArray


@dataclass(frozen=True)
class HalfCarRandomFigures:
    """The random-response figures of N half cars, one array entry per design.

    Attributes
    ----------
    seat_acceleration_rms_m_s2, weighted_seat_acceleration_rms_m_s2 : ndarray
        [m/s²].
    pitch_acceleration_rms_rad_s2 : ndarray
        [rad/s²].
    absorbed_power_w : ndarray
        [W].
    front, rear : AxleRandomFigures
        Road holding per axle.
    third_octave_mean_square : ndarray, shape (N, B), or None
        Mean-square seat acceleration per third-octave band asked for [(m/s²)²].
    """

    seat_acceleration_rms_m_s2: FloatArray
    weighted_seat_acceleration_rms_m_s2: FloatArray
    pitch_acceleration_rms_rad_s2: FloatArray
    absorbed_power_w: FloatArray
    front: AxleRandomFigures
    rear: AxleRandomFigures
    third_octave_mean_square: FloatArray | None = None


@dataclass(frozen=True)
class _Segment:
    """Part of the band where S(f) df = coef ω^−p dω (ω = 2πf) [m²/Hz · Hz]."""

    low_rad_s: FloatArray
    high_rad_s: FloatArray
    exponent: float
    coefficient: FloatArray


def _segments(
    road: RoadPsd, speed_m_s: FloatArray, band_cycles_per_m: tuple[float, float]
) -> list[_Segment]:
    """The band [n_min V, n_max V] cut where the road's slope changes (cut-off, n0).

    S(n) = c n^−p on a segment gives S(f) = S(n)/V = c V^{p−1} f^{−p}, hence
    S(f) df = c V^{p−1} (2π)^{p−1} ω^{−p} dω (lecture "Road profile", S(f) = S(n)/V, f = nV).
    """
    n_min, n_max = band_cycles_per_m
    p2 = road.p1 if road.p2 is None else road.p2
    n0, cutoff = road.n0_cycles_per_m, road.cutoff_cycles_per_m
    pieces: list[tuple[float, float, float, float]] = []  # n_lo, n_hi, p, c (S = c n^-p)
    lowest = n_min
    if cutoff is not None and cutoff > n_min:
        flat = float(spatial_psd_m3(road, np.array([cutoff]))[0])
        pieces.append((n_min, min(cutoff, n_max), 0.0, flat))
        lowest = cutoff
    if lowest < min(n0, n_max):
        pieces.append((lowest, min(n0, n_max), road.p1, road.g_m3 * n0**road.p1))
    if max(lowest, n0) < n_max:
        pieces.append((max(lowest, n0), n_max, p2, road.g_m3 * n0**p2))
    merged: list[tuple[float, float, float, float]] = []
    for piece in pieces:  # one segment where the slope and the law go on (ISO 8608 at n0)
        if merged and merged[-1][2:] == piece[2:] and merged[-1][1] == piece[0]:
            merged[-1] = (merged[-1][0], piece[1], piece[2], piece[3])
        else:
            merged.append(piece)
    two_pi = 2.0 * np.pi
    return [
        _Segment(
            low_rad_s=two_pi * lo * speed_m_s,
            high_rad_s=two_pi * hi * speed_m_s,
            exponent=p,
            coefficient=c * speed_m_s ** (p - 1.0) * two_pi ** (p - 1.0),
        )
        for lo, hi, p, c in merged
        if hi > lo
    ]


def _quadrature_antiderivative(
    integrand: Callable[[FloatArray], FloatArray],
    poles: ComplexArray,
    low: FloatArray,
    high: FloatArray,
    points: FloatArray,
) -> FloatArray:
    """∫_low^x integrand dω at x = ``points`` (N, E), by the trapezoid rule per design on a log
    grid merged with a sinh grid at each pole (spacing ~0.1 half-power half-bandwidth at the
    peak, reaching ±50 % of the damped frequency) and the points; ``integrand`` maps ω (N, F)
    to (N, *outputs, F)."""
    base = low[:, None] * (high / low)[:, None] ** np.linspace(0.0, 1.0, QUADRATURE_LOG_POINTS)
    omega_d = np.abs(poles.imag)
    width = np.maximum(-poles.real, 1e-300)
    reach = np.arcsinh(REFINEMENT_REACH * np.maximum(omega_d, width) / width)
    t = np.linspace(-1.0, 1.0, QUADRATURE_POINTS_PER_POLE)
    local = omega_d[..., None] + width[..., None] * np.sinh(reach[..., None] * t)
    grid = np.sort(
        np.clip(
            np.concatenate([base, local.reshape(local.shape[0], -1)], axis=1),
            low[:, None],
            high[:, None],
        ),
        axis=1,
    )
    values = integrand(grid)  # (N, *outputs, F)
    extra = (1,) * (values.ndim - 2)
    steps = np.diff(grid, axis=1).reshape(grid.shape[0], *extra, -1)
    cumulative = np.concatenate(
        [
            np.zeros((*values.shape[:-1], 1)),
            np.cumsum(0.5 * (values[..., 1:] + values[..., :-1]) * steps, axis=-1),
        ],
        axis=-1,
    )
    # each point's interval, by one search over the rows laid end to end (row i shifted by i·L)
    n, f = grid.shape
    span = float(np.max(high) * 4.0 + 1.0)
    shift = span * np.arange(n)[:, None]
    x = np.clip(points, low[:, None], high[:, None])
    flat = np.searchsorted((grid + shift).ravel(), (x + shift).ravel(), side="right")
    i = np.clip(flat.reshape(x.shape) - 1 - f * np.arange(n)[:, None], 0, f - 2)
    g0 = np.take_along_axis(grid, i, axis=1)
    g1 = np.take_along_axis(grid, i + 1, axis=1)
    t = np.where(g1 > g0, (x - g0) / np.where(g1 > g0, g1 - g0, 1.0), 0.0)
    index = np.broadcast_to(i.reshape(n, *extra, -1), (*values.shape[:-1], i.shape[1]))
    v0 = np.take_along_axis(values, index, axis=-1)
    v1 = np.take_along_axis(values, index + 1, axis=-1)
    c0 = np.take_along_axis(cumulative, index, axis=-1)
    h = (x - g0).reshape(n, *extra, -1)
    tt = t.reshape(n, *extra, -1)
    # the trapezoid from the interval's start to x, the integrand linear in between
    at: FloatArray = c0 + h * (v0 + 0.5 * tt * (v1 - v0))
    return at


def _segment_power(
    front: PoleResidue,
    rear: PoleResidue | None,
    tau_s: FloatArray | None,
    segment: _Segment,
    points: FloatArray,
) -> FloatArray:
    """∫^x |G_f + G_r e^{−jωτ}|² ω^−p dω at x = points (N, E) clipped to the segment, for each
    output: an array (N, *outputs, E), up to a constant per design and output."""
    x = np.clip(points, segment.low_rad_s[:, None], segment.high_rad_s[:, None])
    p = segment.exponent
    if p in EXACT_EXPONENTS:
        gf = front if p == 0.0 else over_s(front)
        total = power_antiderivative(gf, x)
        if rear is not None and tau_s is not None:
            gr = rear if p == 0.0 else over_s(rear)
            total = (
                total + power_antiderivative(gr, x) + delayed_cross_antiderivative(gf, gr, tau_s, x)
            )
        return total

    def integrand(omega: FloatArray) -> FloatArray:
        h = front.at(1j * omega)
        if rear is not None and tau_s is not None:
            h = h + rear.at(1j * omega) * front.expanded(np.exp(-1j * omega * tau_s[:, None]))
        value: FloatArray = np.abs(h) ** 2 * front.expanded(omega**-p)
        return value

    return _quadrature_antiderivative(
        integrand, front.poles, segment.low_rad_s, segment.high_rad_s, x
    )


def _mean_squares(
    front: PoleResidue,
    rear: PoleResidue | None,
    tau_s: FloatArray | None,
    segments: list[_Segment],
    bands_rad_s: FloatArray | None,
) -> tuple[FloatArray, FloatArray | None]:
    """Mean squares (N, *outputs) over the whole band, and (N, *outputs, B) over each [lower,
    upper] of ``bands_rad_s`` (B, 2)."""
    n = front.poles.shape[0]
    total = np.zeros(front.direct.shape)
    b = 0 if bands_rad_s is None else bands_rad_s.shape[0]
    in_bands = np.zeros((*front.direct.shape, b))
    # adjacent bands share an edge: evaluate each edge once
    edges, where = (
        (np.zeros(0), np.zeros((0, 2), dtype=np.intp))
        if bands_rad_s is None
        else np.unique(bands_rad_s, return_inverse=True)
    )
    where = where.reshape(-1, 2)
    for segment in segments:
        points = np.column_stack([segment.low_rad_s, segment.high_rad_s])
        if edges.size:
            points = np.concatenate([points, np.broadcast_to(edges, (n, edges.size))], axis=1)
        f = _segment_power(front, rear, tau_s, segment, points)
        coefficient = segment.coefficient.reshape(n, *(1,) * len(front.outputs))
        total += coefficient * (f[..., 1] - f[..., 0])
        at_edges = f[..., 2:]
        in_bands += coefficient[..., None] * (
            at_edges[..., where[:, 1]] - at_edges[..., where[:, 0]]
        )
    return np.maximum(total, 0.0), None if bands_rad_s is None else np.maximum(in_bands, 0.0)


def _in_chunks(
    compute: Callable[[dict[str, FloatArray], FloatArray], tuple[FloatArray, FloatArray | None]],
    arrays: dict[str, FloatArray],
    speed: FloatArray,
) -> tuple[FloatArray, FloatArray | None]:
    """``compute`` on slices of :data:`CHUNK_DESIGNS` designs, the results joined: the arrays of
    a slice stay in the processor's cache, where one pass over 10⁵ designs would not."""
    n = speed.shape[0]
    parts = [
        compute(
            {k: v[i : i + CHUNK_DESIGNS] for k, v in arrays.items()}, speed[i : i + CHUNK_DESIGNS]
        )
        for i in range(0, n, CHUNK_DESIGNS)
    ]
    totals = np.concatenate([total for total, _ in parts], axis=0)
    bands = [band for _, band in parts]
    joined = None if bands[0] is None else np.concatenate([b for b in bands if b is not None])
    return totals, joined


def _checked(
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


def _band(band_cycles_per_m: tuple[float, float]) -> tuple[float, float]:
    n_min, n_max = (float(v) for v in band_cycles_per_m)
    if not (np.isfinite(n_min) and np.isfinite(n_max) and 0 < n_min < n_max):
        raise ValueError("need 0 < n_min < n_max for the spatial-frequency band")
    return n_min, n_max


def _refuse_undamped(poles: ComplexArray) -> None:
    frequency = undamped_frequency_hz(poles, UNDAMPED_DAMPING_RATIO)
    undamped = np.flatnonzero(np.isfinite(frequency))
    if undamped.size:
        raise UndampedModeError(float(frequency[undamped[0]]))


def _third_octave_rad_s(third_octave_hz: ArrayLike | None) -> FloatArray | None:
    if third_octave_hz is None:
        return None
    bands = np.asarray(third_octave_hz, dtype=np.float64).reshape(-1, 2)
    return 2.0 * np.pi * bands


def _lift_off(load_rms: FloatArray, static: FloatArray) -> FloatArray:
    with np.errstate(divide="ignore"):
        probability = stats.norm.cdf(-static / load_rms)
    result: FloatArray = np.where(load_rms > 0, probability, 0.0)
    return result


@finite_result("the quarter cars' random response")
def quarter_car_random_figures(
    vehicles: Mapping[str, ArrayLike],
    road: RoadPsd,
    speed_m_s: ArrayLike,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
    third_octave_hz: ArrayLike | None = None,
) -> QuarterCarRandomFigures:
    """Return the random-response figures of N quarter cars at once.

    Parameters
    ----------
    vehicles : mapping of str to array_like
        Each field of :class:`~olley.physics.quarter_car.QuarterCar` (:data:`QUARTER_CAR_FIELDS`),
        a number or an array of N values (broadcast together).
    road : RoadPsd
        Road PSD model.
    speed_m_s : array_like
        V [m/s], > 0: one speed or one per design.
    band_cycles_per_m : (float, float)
        Spatial-frequency band [cycle/m], default 0.01–10.
    third_octave_hz : array_like, shape (B, 2), optional
        Bands [lower, upper] [Hz] in which to give the mean-square body acceleration too.

    Returns
    -------
    QuarterCarRandomFigures
        Arrays of N values.

    Raises
    ------
    UndampedModeError
        If a design has a mode without damping (its r.m.s. values are unbounded).
    ValueError
        If a value is out of its range.

    Notes
    -----
    σ_y² = ∫ |H_y(f)|² S(f) df over f = nV, n in the band, and a_w² and P with H_y weighted by Wk
    and by the absorbed-power filter (ISO 2631-1 Annex A; Pradko & Lee). Each H_y is written in
    pole–residue form from the state-space model (:mod:`olley.physics.spectral`), and the
    integral over each part of the band where S(f) ∝ f^−p has a closed form for p = 0 and p = 2
    (ISO 8608's w = 2; a cut-off's flat part): no frequency grid, exact to round-off. Other slopes
    use the trapezoid rule on a log grid merged with a sinh grid at each resonance.

    References
    ----------
    Lecture "Road profile" (S(f) = S(n)/V) and "Comfort and road holding"; Wong §7.2, Fig 7.14;
    ISO 2631-1:1997 Annex A; Newland ch. 7 and Appendix 1.
    """
    arrays, speed = _checked(vehicles, QUARTER_CAR_FIELDS, speed_m_s)
    band = _band(band_cycles_per_m)
    bands_rad_s = _third_octave_rad_s(third_octave_hz)

    def chunk(part: dict[str, FloatArray], v: FloatArray) -> tuple[FloatArray, FloatArray | None]:
        # suspension travel, dynamic tire load, body acceleration
        g = quarter_car_pole_residue(*(part[name] for name in QUARTER_CAR_FIELDS))
        _refuse_undamped(g.poles)
        # outputs: travel, load, acceleration, its Wk- and absorbed-power-weighted forms
        g = weighted(g, 2, [weighting_zpk("Wk"), absorbed_power_zpk()])
        return _mean_squares(g, None, None, _segments(road, v, band), bands_rad_s)

    mean_square, bands = _in_chunks(chunk, arrays, speed)
    weighted_ms = mean_square[:, 3]
    power = FEET_PER_METRE**2 * mean_square[:, 4]
    load_rms = np.sqrt(mean_square[:, 1])
    static = (arrays["sprung_mass_kg"] + arrays["unsprung_mass_kg"]) * GRAVITY_M_S2
    return QuarterCarRandomFigures(
        body_acceleration_rms_m_s2=np.sqrt(mean_square[:, 2]),
        weighted_body_acceleration_rms_m_s2=np.sqrt(weighted_ms),
        suspension_travel_rms_m=np.sqrt(mean_square[:, 0]),
        dynamic_tire_load_rms_n=load_rms,
        static_tire_load_n=static,
        dynamic_to_static_load_ratio=load_rms / static,
        lift_off_probability=_lift_off(load_rms, static),
        absorbed_power_w=power,
        third_octave_mean_square=None if bands is None else bands[:, 2],
    )


@finite_result("the half cars' random response")
def half_car_random_figures(
    vehicles: Mapping[str, ArrayLike],
    road: RoadPsd,
    speed_m_s: ArrayLike,
    seat_position_m: float = 0.0,
    band_cycles_per_m: tuple[float, float] = DEFAULT_BAND_CYCLES_PER_M,
    third_octave_hz: ArrayLike | None = None,
) -> HalfCarRandomFigures:
    """Return the random-response figures of N half cars at once, the rear wheel following the
    front one on the same track.

    Parameters
    ----------
    vehicles : mapping of str to array_like
        Each name of :data:`~olley.physics.half_car.HALF_CAR_FIELDS` ("sprung_mass_kg",
        "front.spring_rate_n_per_m", ...), a number or an array of N values.
    road : RoadPsd
        Road PSD model (same track under both wheels).
    speed_m_s : array_like
        V [m/s], > 0: one speed or one per design.
    seat_position_m : float
        Seat position from the CG, positive forward [m].
    band_cycles_per_m : (float, float)
        Spatial-frequency band [cycle/m], default 0.01–10.
    third_octave_hz : array_like, shape (B, 2), optional
        Bands [lower, upper] [Hz] in which to give the mean-square seat acceleration too.

    Returns
    -------
    HalfCarRandomFigures
        Arrays of N values.

    Raises
    ------
    UndampedModeError
        If a design has a mode without damping.
    ValueError
        If a value is out of its range.

    Notes
    -----
    The rear input is the front one delayed by τ = L/V, so S_y = |H_f + H_r e^{−jωτ}|² S(f): the
    two direct terms integrate as for the quarter car, and the cross term 2 Re(H_f H̄_r e^{jωτ})
    to exponential integrals (:func:`olley.physics.spectral.delayed_cross_antiderivative`),
    exact for p = 0 and p = 2 like the quarter car's (see :func:`quarter_car_random_figures`).

    References
    ----------
    Lecture "wheelbase filtering" (Δt = L/V); Newland ch. 7 (response to correlated inputs) and
    Appendix 1; Wong §7.2; ISO 2631-1:1997 Annex A.
    """
    arrays, speed = _checked(vehicles, HALF_CAR_FIELDS, speed_m_s)
    x = finite("seat_position_m", seat_position_m)
    band = _band(band_cycles_per_m)
    bands_rad_s = _third_octave_rad_s(third_octave_hz)
    filters = [weighting_zpk("Wk"), absorbed_power_zpk()]

    def chunk(part: dict[str, FloatArray], v: FloatArray) -> tuple[FloatArray, FloatArray | None]:
        a, b, c, d = half_car_state_space_batch(part)
        seat_c = c[:, 8] - x * c[:, 9]
        seat_d = d[:, 8] - x * d[:, 9]
        # outputs: seat acceleration, pitch acceleration, travel f/r, dynamic tire load f/r
        c_out = np.concatenate([seat_c[:, None], c[:, [9, 4, 5, 6, 7]]], axis=1)
        d_out = np.concatenate([seat_d[:, None], d[:, [9, 4, 5, 6, 7]]], axis=1)
        # inputs: (z0f, ż0f) and (z0r, ż0r)
        g = state_space_pole_residue(
            a, b[:, :, [0, 1]], b[:, :, [2, 3]], c_out, d_out[:, :, [0, 1]], d_out[:, :, [2, 3]]
        )
        _refuse_undamped(g.poles)
        tau = (part["front_axle_to_cg_m"] + part["rear_axle_to_cg_m"]) / v
        # and the seat acceleration weighted by Wk and by the absorbed-power filter
        front = weighted(g[:, 0], 0, filters)
        rear = dataclasses.replace(  # on the very same poles, to share the pair matrix
            weighted(g[:, 1], 0, filters), poles=front.poles, cache=front.cache
        )
        segments = _segments(road, v, band)
        totals, _ = _mean_squares(front, rear, tau, segments, None)
        if bands_rad_s is None:
            return totals, None
        # the bands of the seat acceleration alone, on the car's own poles (the weightings'
        # would double the exponential integrals at every band edge for nothing)
        seat_f, seat_r = g[0:1, 0], g[0:1, 1]
        _, in_bands = _mean_squares(seat_f, seat_r, tau, segments, bands_rad_s)
        assert in_bands is not None
        full = np.zeros((*totals.shape, in_bands.shape[-1]))
        full[:, 0] = in_bands[:, 0]
        return totals, full

    mean_square, bands = _in_chunks(chunk, arrays, speed)
    weighted_ms = mean_square[:, 6]
    power = FEET_PER_METRE**2 * mean_square[:, 7]
    static_front, static_rear = static_axle_loads_batch_n(arrays)

    def axle(travel: int, load: int, static: FloatArray) -> AxleRandomFigures:
        load_rms = np.sqrt(mean_square[:, load])
        return AxleRandomFigures(
            suspension_travel_rms_m=np.sqrt(mean_square[:, travel]),
            dynamic_tire_load_rms_n=load_rms,
            static_tire_load_n=static,
            dynamic_to_static_load_ratio=load_rms / static,
            lift_off_probability=_lift_off(load_rms, static),
        )

    return HalfCarRandomFigures(
        seat_acceleration_rms_m_s2=np.sqrt(mean_square[:, 0]),
        weighted_seat_acceleration_rms_m_s2=np.sqrt(weighted_ms),
        pitch_acceleration_rms_rad_s2=np.sqrt(mean_square[:, 1]),
        absorbed_power_w=power,
        front=axle(2, 4, static_front),
        rear=axle(3, 5, static_rear),
        third_octave_mean_square=None if bands is None else bands[:, 0],
    )
