"""The quarter car on a road PSD: one design with its PSD curves, or many designs' figures at
once (lecture "Road profile" and "Comfort and road holding"; Wong §7.2, Fig 7.14; ISO 2631-1
Annex A).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from olley.physics._checks import finite_result
from olley.physics.comfort.bands import (
    ThirdOctaveBands,
    covered_third_octaves,
    with_band_mean_squares,
)
from olley.physics.comfort.limits import comfort_rating
from olley.physics.comfort.weightings import FEET_PER_METRE, absorbed_power_zpk, weighting_zpk
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.quarter_car import (
    QUARTER_CAR_FIELDS,
    QuarterCar,
    quarter_car_pole_residue,
    quarter_car_response,
)
from olley.physics.random_response.band_integrals import in_chunks, mean_squares, road_segments
from olley.physics.random_response.common import (
    DEFAULT_POINTS,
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
    weighted,
)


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
    arrays, speed = checked_designs(vehicles, QUARTER_CAR_FIELDS, speed_m_s)
    band = spatial_band(band_cycles_per_m)
    bands_rad_s = third_octave_rad_s(third_octave_hz)

    def chunk(part: dict[str, FloatArray], v: FloatArray) -> tuple[FloatArray, FloatArray | None]:
        # suspension travel, dynamic tire load, body acceleration
        g = quarter_car_pole_residue(*(part[name] for name in QUARTER_CAR_FIELDS))
        refuse_undamped(g.poles)
        # outputs: travel, load, acceleration, its Wk- and absorbed-power-weighted forms
        g = weighted(g, 2, [weighting_zpk("Wk"), absorbed_power_zpk()])
        return mean_squares(g, None, None, road_segments(road, v, band), bands_rad_s)

    mean_square, bands = in_chunks(chunk, arrays, speed)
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
        lift_off_probability=lift_off_probabilities(load_rms, static),
        absorbed_power_w=power,
        third_octave_mean_square=None if bands is None else bands[:, 2],
    )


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
    curve_f = band_grid(speed_m_s, band_cycles_per_m, points)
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
