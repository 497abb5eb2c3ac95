"""The half car on a road PSD, the rear wheel following the front one L/V later: one design
with its PSD curves, or many designs' figures at once (lecture "wheelbase filtering";
Newland ch. 7; Wong §7.2; ISO 2631-1 Annex A).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from olley.physics._checks import finite, finite_result
from olley.physics.comfort.bands import (
    ThirdOctaveBands,
    covered_third_octaves,
    with_band_mean_squares,
)
from olley.physics.comfort.limits import comfort_rating
from olley.physics.comfort.weightings import FEET_PER_METRE, absorbed_power_zpk, weighting_zpk
from olley.physics.half_car.model import (
    HALF_CAR_FIELDS,
    HalfCar,
    half_car_arrays,
    half_car_state_space_batch,
    static_axle_loads_batch_n,
)
from olley.physics.half_car.response import half_car_response
from olley.physics.random_response.band_integrals import in_chunks, mean_squares, road_segments
from olley.physics.random_response.common import (
    DEFAULT_POINTS,
    ComplexArray,
    FloatArray,
    band_grid,
    checked_designs,
    lift_off_probabilities,
    refuse_undamped,
    spatial_band,
    third_octave_rad_s,
)
from olley.physics.road_psd import (
    DEFAULT_BAND_CYCLES_PER_M,
    RoadPsd,
    temporal_psd,
)
from olley.physics.spectral import (
    state_space_pole_residue,
    weighted,
)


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


def _chunk_mean_squares(
    part: dict[str, FloatArray],
    v: FloatArray,
    x: float,
    road: RoadPsd,
    band: tuple[float, float],
    bands_rad_s: FloatArray | None,
) -> tuple[FloatArray, FloatArray | None]:
    """The mean squares of one chunk of half cars: seat acceleration (and its Wk- and
    absorbed-power-weighted forms), pitch acceleration, travels and dynamic tire loads f/r, the
    rear input delayed by τ = L/V (lecture "wheelbase filtering"; Newland ch. 7)."""
    filters = [weighting_zpk("Wk"), absorbed_power_zpk()]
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
    refuse_undamped(g.poles)
    tau = (part["front_axle_to_cg_m"] + part["rear_axle_to_cg_m"]) / v
    # and the seat acceleration weighted by Wk and by the absorbed-power filter
    front = weighted(g[:, 0], 0, filters)
    rear = dataclasses.replace(  # on the very same poles, to share the pair matrix
        weighted(g[:, 1], 0, filters), poles=front.poles, cache=front.cache
    )
    segments = road_segments(road, v, band)
    totals, _ = mean_squares(front, rear, tau, segments, None)
    if bands_rad_s is None:
        return totals, None
    # the bands of the seat acceleration alone, on the car's own poles (the weightings'
    # would double the exponential integrals at every band edge for nothing)
    seat_f, seat_r = g[0:1, 0], g[0:1, 1]
    _, in_bands = mean_squares(seat_f, seat_r, tau, segments, bands_rad_s)
    assert in_bands is not None
    full = np.zeros((*totals.shape, in_bands.shape[-1]))
    full[:, 0] = in_bands[:, 0]
    return totals, full


def _axle_figures(
    mean_square: FloatArray, travel: int, load: int, static: FloatArray
) -> AxleRandomFigures:
    """One axle's road holding from the mean squares of its travel and tire load (Wong §7.2)."""
    load_rms = np.sqrt(mean_square[:, load])
    return AxleRandomFigures(
        suspension_travel_rms_m=np.sqrt(mean_square[:, travel]),
        dynamic_tire_load_rms_n=load_rms,
        static_tire_load_n=static,
        dynamic_to_static_load_ratio=load_rms / static,
        lift_off_probability=lift_off_probabilities(load_rms, static),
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
    arrays, speed = checked_designs(vehicles, HALF_CAR_FIELDS, speed_m_s)
    x = finite("seat_position_m", seat_position_m)
    band = spatial_band(band_cycles_per_m)
    bands_rad_s = third_octave_rad_s(third_octave_hz)

    def chunk(part: dict[str, FloatArray], v: FloatArray) -> tuple[FloatArray, FloatArray | None]:
        return _chunk_mean_squares(part, v, x, road, band, bands_rad_s)

    mean_square, bands = in_chunks(chunk, arrays, speed)
    weighted_ms = mean_square[:, 6]
    power = FEET_PER_METRE**2 * mean_square[:, 7]
    static_front, static_rear = static_axle_loads_batch_n(arrays)

    return HalfCarRandomFigures(
        seat_acceleration_rms_m_s2=np.sqrt(mean_square[:, 0]),
        weighted_seat_acceleration_rms_m_s2=np.sqrt(weighted_ms),
        pitch_acceleration_rms_rad_s2=np.sqrt(mean_square[:, 1]),
        absorbed_power_w=power,
        front=_axle_figures(mean_square, 2, 4, static_front),
        rear=_axle_figures(mean_square, 3, 5, static_rear),
        third_octave_mean_square=None if bands is None else bands[:, 0],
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
    curve_f = band_grid(speed_m_s, band_cycles_per_m, points)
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
