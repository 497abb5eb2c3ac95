"""The half car: ``/half-car/modes``, ``/equivalents``, ``/frequency-response``, ``/simulate``
and ``/random-response``. Each answer has a ``*_of`` twin that takes the core's car, which the
report calls with the car it converted once."""

from __future__ import annotations

import math
from typing import cast

from olley_shared.schemas.comfort import ComfortWords
from olley_shared.schemas.half_car import (
    HalfCarEquivalentsResponse,
    HalfCarFrequencyRequest,
    HalfCarFrequencyResponse,
    HalfCarModesResponse,
    HalfCarSimulationRequest,
    HalfCarSimulationResponse,
    HalfCarVehicleRequest,
)
from olley_shared.schemas.random_response import (
    HalfCarRandomRequest,
    HalfCarRandomResponse,
    RideLimitingSpeedOut,
)

from olley.api.services import convert
from olley.api.services import random_answers as parts
from olley.api.services.convert import finite
from olley.api.services.errors import InputError
from olley.physics import random_response as core_random
from olley.physics.half_car import (
    HalfCar,
    HalfCarEquivalents,
    half_car_equivalents,
    half_car_magnitudes,
    half_car_modes,
    half_car_response,
)
from olley.physics.nonlinear import Nonlinear
from olley.physics.nonlinear.half_car import simulate_half_car_nonlinear
from olley.physics.roads import ImpulsiveStepError, excitation_frequency_hz
from olley.physics.simulation import simulate_half_car


def modes(body: HalfCarVehicleRequest) -> HalfCarModesResponse:
    """``POST /half-car/modes``."""
    return modes_of(convert.half_car(body.vehicle))


def modes_of(car: HalfCar) -> HalfCarModesResponse:
    return convert.half_car_modes(half_car_modes(car))


def equivalents(body: HalfCarVehicleRequest) -> HalfCarEquivalentsResponse:
    """``POST /half-car/equivalents``."""
    return convert.half_car_equivalents(half_car_equivalents(convert.half_car(body.vehicle)))


def equivalents_of(car: HalfCar) -> HalfCarEquivalents:
    """The core's equivalents (each axle's quarter car, the pitch-bounce vehicle)."""
    return half_car_equivalents(car)


def frequency_response(body: HalfCarFrequencyRequest) -> HalfCarFrequencyResponse:
    """``POST /half-car/frequency-response``."""
    return frequency_response_of(convert.half_car(body.vehicle), body)


def frequency_response_of(car: HalfCar, body: HalfCarFrequencyRequest) -> HalfCarFrequencyResponse:
    grid = convert.grid(body)
    result = half_car_response(car, body.speed_m_s, grid, body.seat_position_m)
    table = convert.HALF_CAR_CURVES
    magnitudes = half_car_magnitudes(
        car, body.speed_m_s, body.seat_position_m, [curve for _, _, curve in table]
    )
    peaks = convert.peaks_out([name for name, _, _ in table], magnitudes, grid)
    return convert.half_car_curves(result, body.speed_m_s, peaks)


def check_samples(duration_s: float, time_step_s: float, cap: int, loc: tuple[str, ...]) -> None:
    """Refuse (422) a simulation over this server's sample cap (the schemas check the
    absolute one)."""
    samples = math.floor(duration_s / time_step_s + 1e-9) + 1
    if samples > cap:
        raise InputError(
            loc,
            f"duration_s / time_step_s + 1 = {samples} samples exceeds this server's cap of "
            f"{cap} samples; shorten duration_s or lengthen time_step_s",
        )


def simulate(body: HalfCarSimulationRequest, max_samples: int) -> HalfCarSimulationResponse:
    """``POST /half-car/simulate``, within this server's sample cap."""
    check_samples(body.duration_s, body.time_step_s, max_samples, ("body", "duration_s"))
    return simulate_of(convert.half_car(body.vehicle), body)


def simulate_of(car: HalfCar, body: HalfCarSimulationRequest) -> HalfCarSimulationResponse:
    blocks = {
        name: None
        if axle.nonlinear is None
        else convert.nonlinear(axle.nonlinear, ("body", "vehicle", name, "nonlinear"))
        for name, axle in (("front", body.vehicle.front), ("rear", body.vehicle.rear))
    }
    if any(block is not None for block in blocks.values()):
        return _nonlinear_simulation(car, body, blocks["front"], blocks["rear"])
    road = convert.road(body.road)
    try:
        result = simulate_half_car(
            car,
            road,
            body.speed_m_s,
            body.duration_s,
            body.time_step_s,
            body.start_distance_m,
            body.seat_position_m,
        )
    except ImpulsiveStepError as error:
        raise InputError(("body", "road", "rise_length_m"), str(error)) from None
    return convert.half_car_simulation(result, excitation_frequency_hz(road, body.speed_m_s))


_UNDAMPED_LOC = ("body", "vehicle", "front", "damping_n_s_per_m")


def ride_limiting_speed(body: HalfCarRandomRequest) -> RideLimitingSpeedOut:
    """The ``ride_limiting_speed`` of ``/half-car/random-response`` for ``body``, alone."""
    return ride_limiting_speed_of(convert.half_car(body.vehicle), body)


def ride_limiting_speed_of(car: HalfCar, body: HalfCarRandomRequest) -> RideLimitingSpeedOut:
    road = convert.psd_model(body.road)
    try:
        return parts.ride_limiting_speed(
            car, road, (body.n_min_cycles_per_m, body.n_max_cycles_per_m)
        )
    except core_random.UndampedModeError as error:
        raise InputError(_UNDAMPED_LOC, f"{error} (on the front or the rear axle)") from None


def random_response(body: HalfCarRandomRequest) -> HalfCarRandomResponse:
    """``POST /half-car/random-response``."""
    return random_response_of(convert.half_car(body.vehicle), body)


def random_response_of(car: HalfCar, body: HalfCarRandomRequest) -> HalfCarRandomResponse:
    band = (body.n_min_cycles_per_m, body.n_max_cycles_per_m)
    try:
        r = core_random.half_car_random_response(
            car,
            convert.psd_model(body.road),
            body.speed_m_s,
            seat_position_m=body.seat_position_m,
            band_cycles_per_m=band,
            points=body.points,
        )
    except core_random.UndampedModeError as error:
        raise InputError(_UNDAMPED_LOC, f"{error} (on the front or the rear axle)") from None
    return HalfCarRandomResponse.model_construct(
        seat_acceleration_rms_m_s2=finite(r.seat_acceleration_rms_m_s2, "seat_acceleration"),
        weighted_seat_acceleration_rms_m_s2=finite(
            r.weighted_seat_acceleration_rms_m_s2, "weighted_seat_acceleration"
        ),
        pitch_acceleration_rms_rad_s2=finite(r.pitch_acceleration_rms_rad_s2, "pitch"),
        front=parts.axle(r.front),
        rear=parts.axle(r.rear),
        comfort=cast(ComfortWords, r.comfort),
        absorbed_power_w=finite(r.absorbed_power_w, "absorbed_power_w"),
        third_octave=parts.third_octave(r.third_octave),
        psd=parts.half_car_curves(r) if body.include_psd else None,
        ride_limiting_speed=ride_limiting_speed_of(car, body)
        if body.include_ride_limiting_speed
        else None,
    )


def _nonlinear_simulation(
    car: HalfCar,
    body: HalfCarSimulationRequest,
    front: Nonlinear | None,
    rear: Nonlinear | None,
) -> HalfCarSimulationResponse:
    """The half car with nonlinear axles, by the batched RK4 engine, with each axle's corner
    fields."""
    road = convert.road(body.road)
    result, corners = simulate_half_car_nonlinear(
        car, road, body.speed_m_s, body.duration_s, body.time_step_s, body.start_distance_m,
        front, rear, body.seat_position_m,
    )  # fmt: skip
    answer = convert.half_car_simulation(result, excitation_frequency_hz(road, body.speed_m_s))
    fields = {
        f"{name}_{key}": value
        for name, run in corners.items()
        for key, value in convert.corner_answer(run).items()
    }
    return answer.model_copy(update={**fields, "sub_steps": corners["front"].sub_steps})
