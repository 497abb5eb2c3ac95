"""The parts of a random-response answer that the quarter car and the half car share: the
third-octave bands, the PSD curves, an axle's figures and the ride-limiting speed in words."""

from __future__ import annotations

from numpy.typing import ArrayLike
from olley_shared.schemas.random_response import (
    AxleRandomOut,
    HalfCarRandomPsdCurves,
    RandomPsdCurves,
    RideLimitingSpeedOut,
    ThirdOctaveOut,
)

from olley.api.services.convert import finite, finite_list
from olley.physics import random_response as core_random
from olley.physics.comfort import ThirdOctaveBands
from olley.physics.half_car import HalfCar
from olley.physics.quarter_car import QuarterCar
from olley.physics.road_psd import RoadPsd


def third_octave(bands: ThirdOctaveBands) -> ThirdOctaveOut:
    return ThirdOctaveOut.model_construct(
        centre_hz=finite_list(bands.centre_hz, "third-octave centre_hz"),
        nominal_centre_hz=finite_list(bands.nominal_centre_hz, "nominal_centre_hz"),
        rms_m_s2=finite_list(bands.rms, "third-octave rms_m_s2"),
    )


def curves(
    f: ArrayLike, road: ArrayLike, acc: ArrayLike, travel: ArrayLike, load: ArrayLike
) -> RandomPsdCurves:
    return RandomPsdCurves.model_construct(
        frequency_hz=finite_list(f, "frequency_hz"),
        road_psd_m2_s=finite_list(road, "road_psd_m2_s"),
        body_acceleration_psd_m2_s4_per_hz=finite_list(acc, "body_acceleration_psd"),
        suspension_travel_psd_m2_per_hz=finite_list(travel, "suspension_travel_psd"),
        dynamic_tire_load_psd_n2_per_hz=finite_list(load, "dynamic_tire_load_psd"),
    )


def half_car_curves(r: core_random.HalfCarRandomResponse) -> HalfCarRandomPsdCurves:
    front = curves(
        r.frequency_hz,
        r.road_psd_m2_s,
        r.seat_acceleration_psd,
        r.front.suspension_travel_psd,
        r.front.dynamic_tire_load_psd,
    )
    return HalfCarRandomPsdCurves.model_construct(
        frequency_hz=front.frequency_hz,
        road_psd_m2_s=front.road_psd_m2_s,
        body_acceleration_psd_m2_s4_per_hz=front.body_acceleration_psd_m2_s4_per_hz,
        suspension_travel_psd_m2_per_hz=front.suspension_travel_psd_m2_per_hz,
        dynamic_tire_load_psd_n2_per_hz=front.dynamic_tire_load_psd_n2_per_hz,
        rear_suspension_travel_psd_m2_per_hz=finite_list(
            r.rear.suspension_travel_psd, "rear_suspension_travel_psd"
        ),
        rear_dynamic_tire_load_psd_n2_per_hz=finite_list(
            r.rear.dynamic_tire_load_psd, "rear_dynamic_tire_load_psd"
        ),
    )


def _figure(value: float) -> str:
    """Three significant figures, without an exponent for everyday speeds: 23.4, 0.47, 216."""
    return f"{float(f'{value:.3g}'):g}"


def _speed_words(speed_m_s: float) -> str:
    return f"{_figure(speed_m_s)} m/s ({_figure(3.6 * speed_m_s)} km/h)"


def ride_limiting_message(r: core_random.RideLimitingSpeed) -> str:
    """One plain sentence on the ride-limiting speed, for the user."""
    power = f"{r.tolerance_w:g} W"
    searched = f"{_figure(r.search_low_m_s)}–{_figure(r.search_high_m_s)} m/s"
    if r.case == "above":
        return f"{power} is not reached up to {_speed_words(r.search_high_m_s)}."
    if r.speed_m_s is None:  # below, and below the floor too
        return (
            f"{power} is exceeded even at {_speed_words(r.floor_m_s)}, the lowest speed searched: "
            "this road is too rough to drive in comfort at any speed."
        )
    if r.case == "below":
        return (
            f"{power} is reached at {_speed_words(r.speed_m_s)}, below the searched {searched}: "
            "this road is too rough to drive in comfort even at walking pace."
        )
    return f"{power} is reached at {_speed_words(r.speed_m_s)}."


def ride_limiting_speed(
    car: QuarterCar | HalfCar, road: RoadPsd, band: tuple[float, float]
) -> RideLimitingSpeedOut:
    r = core_random.ride_limiting_speed(car, road, band_cycles_per_m=band)
    return RideLimitingSpeedOut(
        speed_m_s=None if r.speed_m_s is None else finite(r.speed_m_s, "ride_limiting_speed"),
        case=r.case,
        search_low_m_s=finite(r.search_low_m_s, "search_low_m_s"),
        search_high_m_s=finite(r.search_high_m_s, "search_high_m_s"),
        absorbed_power_w=None
        if r.absorbed_power_w is None
        else finite(r.absorbed_power_w, "ride-limiting absorbed power"),
        message=ride_limiting_message(r),
    )


def axle(axle: core_random.AxleRandomResponse) -> AxleRandomOut:
    return AxleRandomOut(
        suspension_travel_rms_m=finite(axle.suspension_travel_rms_m, "suspension_travel"),
        dynamic_tire_load_rms_n=finite(axle.dynamic_tire_load_rms_n, "dynamic_tire_load"),
        static_tire_load_n=finite(axle.static_tire_load_n, "static_tire_load_n"),
        dynamic_to_static_load_ratio=finite(axle.dynamic_to_static_load_ratio, "load ratio"),
        lift_off_probability=finite(axle.lift_off_probability, "lift_off_probability"),
    )
