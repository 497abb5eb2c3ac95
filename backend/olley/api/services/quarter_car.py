"""The quarter car: ``/quarter-car/modes``, ``/frequency-response``, ``/parameter-study`` and
``/random-response``. Each answer has a ``*_of`` twin that takes the core's car, which the report
calls with the car it converted once."""

from __future__ import annotations

import threading
from dataclasses import replace
from typing import cast

from olley_shared.schemas.comfort import ComfortWords
from olley_shared.schemas.corner import DamperVelocityHistogram
from olley_shared.schemas.half_car import SignalExtremesOut
from olley_shared.schemas.nonlinear import (
    EstimateOut,
    MonteCarloMetrics,
    QuarterCarMonteCarloRequest,
    QuarterCarMonteCarloResponse,
    QuarterCarSimulationRequest,
    QuarterCarSimulationResponse,
)
from olley_shared.schemas.quarter_car import (
    QuarterCarFrequencyRequest,
    QuarterCarFrequencyResponse,
    QuarterCarModesRequest,
    QuarterCarModesResponse,
    QuarterCarParameterStudyRequest,
    QuarterCarParameterStudyResponse,
)
from olley_shared.schemas.random_response import QuarterCarRandomRequest, QuarterCarRandomResponse

from olley.api.services import convert
from olley.api.services import random_answers as parts
from olley.api.services.convert import FloatArray, finite, finite_list
from olley.api.services.errors import InputError
from olley.api.services.half_car import check_samples
from olley.physics import random_response as core_random
from olley.physics.nonlinear.monte_carlo import quarter_car_monte_carlo
from olley.physics.nonlinear.quarter_car import (
    QuarterCarRun,
    compile_engine,
    simulate_quarter_car,
)
from olley.physics.quarter_car import (
    QuarterCar,
    parameter_study,
    quarter_car_magnitudes,
    quarter_car_modes,
    quarter_car_response,
)
from olley.physics.roads import ImpulsiveStepError


def modes(body: QuarterCarModesRequest) -> QuarterCarModesResponse:
    """``POST /quarter-car/modes``."""
    return modes_of(convert.quarter_car(body.vehicle))


def modes_of(car: QuarterCar) -> QuarterCarModesResponse:
    return convert.quarter_car_modes(quarter_car_modes(car))


def frequency_response(body: QuarterCarFrequencyRequest) -> QuarterCarFrequencyResponse:
    """``POST /quarter-car/frequency-response``."""
    return frequency_response_of(convert.quarter_car(body.vehicle), body)


def frequency_response_of(
    car: QuarterCar, body: QuarterCarFrequencyRequest
) -> QuarterCarFrequencyResponse:
    grid = convert.grid(body)
    return convert.quarter_car_curves(quarter_car_response(car, grid), peaks_of(car, grid))


def peaks_of(car: QuarterCar, frequency_hz: FloatArray) -> convert.Peaks:
    """The maxima of the quarter car's magnitude curves over the grid's range, on the model."""
    table = convert.QUARTER_CAR_CURVES
    magnitudes = quarter_car_magnitudes(car, [curve for _, _, curve in table])
    return convert.peaks_out([name for name, _, _ in table], magnitudes, frequency_hz)


def parameter_study_answer(
    body: QuarterCarParameterStudyRequest,
) -> QuarterCarParameterStudyResponse:
    """``POST /quarter-car/parameter-study``."""
    return parameter_study_of(convert.quarter_car(body.vehicle), body)


def parameter_study_of(
    car: QuarterCar, body: QuarterCarParameterStudyRequest
) -> QuarterCarParameterStudyResponse:
    grid = convert.grid(body)
    results = parameter_study(car, body.parameter, body.values, grid)
    peaks = [peaks_of(replace(car, **{body.parameter: float(v)}), grid) for v in body.values]
    return convert.quarter_car_study(body.parameter, body.values, results, peaks)


def random_response(body: QuarterCarRandomRequest) -> QuarterCarRandomResponse:
    """``POST /quarter-car/random-response``."""
    car, road = convert.quarter_car(body.vehicle), convert.psd_model(body.road)
    band = (body.n_min_cycles_per_m, body.n_max_cycles_per_m)
    try:
        r = core_random.quarter_car_random_response(
            car, road, body.speed_m_s, band_cycles_per_m=band, points=body.points
        )
    except core_random.UndampedModeError as error:
        raise InputError(("body", "vehicle", "damping_n_s_per_m"), str(error)) from None
    curves = (
        parts.curves(
            r.frequency_hz,
            r.road_psd_m2_s,
            r.body_acceleration_psd,
            r.suspension_travel_psd,
            r.dynamic_tire_load_psd,
        )
        if body.include_psd
        else None
    )
    return QuarterCarRandomResponse.model_construct(
        body_acceleration_rms_m_s2=finite(r.body_acceleration_rms_m_s2, "body_acceleration"),
        weighted_body_acceleration_rms_m_s2=finite(
            r.weighted_body_acceleration_rms_m_s2, "weighted_body_acceleration"
        ),
        suspension_travel_rms_m=finite(r.suspension_travel_rms_m, "suspension_travel"),
        dynamic_tire_load_rms_n=finite(r.dynamic_tire_load_rms_n, "dynamic_tire_load"),
        static_tire_load_n=finite(r.static_tire_load_n, "static_tire_load_n"),
        dynamic_to_static_load_ratio=finite(r.dynamic_to_static_load_ratio, "load ratio"),
        lift_off_probability=finite(r.lift_off_probability, "lift_off_probability"),
        comfort=cast(ComfortWords, r.comfort),
        absorbed_power_w=finite(r.absorbed_power_w, "absorbed_power_w"),
        third_octave=parts.third_octave(r.third_octave),
        psd=curves,
        ride_limiting_speed=parts.ride_limiting_speed(car, road, band)
        if body.include_ride_limiting_speed
        else None,
    )


def simulate(body: QuarterCarSimulationRequest, max_samples: int) -> QuarterCarSimulationResponse:
    """``POST /quarter-car/simulate``, within this server's sample cap."""
    check_samples(body.duration_s, body.time_step_s, max_samples, ("body", "duration_s"))
    car = convert.quarter_car(body.vehicle)
    block = body.vehicle.nonlinear
    corner = None if block is None else convert.nonlinear(block, ("body", "vehicle", "nonlinear"))
    try:
        run = simulate_quarter_car(
            car,
            convert.road(body.road),
            body.speed_m_s,
            body.duration_s,
            body.time_step_s,
            body.start_distance_m,
            corner,
        )
    except ImpulsiveStepError as error:
        raise InputError(("body", "road", "rise_length_m"), str(error)) from None
    return simulation_answer(run)


def simulation_answer(run: QuarterCarRun) -> QuarterCarSimulationResponse:
    """The answer of a quarter-car run (every number checked finite)."""
    curves = {name: finite_list(values, name) for name, values in run.signals.items()}
    return QuarterCarSimulationResponse.model_construct(
        None,
        time_s=finite_list(run.time_s, "time_s"),
        distance_m=finite_list(run.distance_m, "distance_m"),
        road_m=finite_list(run.road_m, "road_m"),
        **curves,
        in_contact=run.in_contact.tolist(),
        static_tire_load_n=finite(run.static_tire_load_n, "static_tire_load_n"),
        airborne_time_s=run.airborne_time_s,
        first_lift_off_time_s=run.first_lift_off_time_s,
        bump_stop_contact_time_s=run.bump_stop_contact_time_s,
        rebound_stop_contact_time_s=run.rebound_stop_contact_time_s,
        damper_energy_j=finite(run.damper_energy_j, "damper_energy_j"),
        damper_velocity_histogram=DamperVelocityHistogram.model_construct(
            None, **convert.histogram(run.histogram_edges_m_s, run.histogram_time_fraction)
        ),
        extremes={
            name: SignalExtremesOut.model_construct(
                minimum=finite(e.minimum, name),
                maximum=finite(e.maximum, name),
                time_of_minimum_s=finite(e.time_of_minimum_s, name),
                time_of_maximum_s=finite(e.time_of_maximum_s, name),
            )
            for name, e in run.extremes.items()
        },
        sub_steps=run.sub_steps,
    )


_COMPILING: list[threading.Thread] = []


def compile_in_background() -> None:
    """Compile the nonlinear engine in a thread of its own, once per process."""
    if not _COMPILING:
        thread = threading.Thread(target=compile_engine, name="olley-compile", daemon=True)
        _COMPILING.append(thread)
        thread.start()


def monte_carlo(body: QuarterCarMonteCarloRequest) -> QuarterCarMonteCarloResponse:
    """``POST /quarter-car/monte-carlo``: the car over ``realizations`` roads of the PSD."""
    block = body.vehicle.nonlinear
    corner = None if block is None else convert.nonlinear(block, ("body", "vehicle", "nonlinear"))
    result = quarter_car_monte_carlo(
        convert.quarter_car(body.vehicle),
        convert.psd_model(body.road),
        body.speed_m_s,
        (body.n_min_cycles_per_m, body.n_max_cycles_per_m),
        body.realizations,
        body.length_m,
        body.time_step_s,
        body.seed,
        corner,
    )
    metrics = {
        name: EstimateOut.model_construct(
            mean=finite(e.mean, name),
            ci95_low=finite(e.ci95_low, name),
            ci95_high=finite(e.ci95_high, name),
        )
        for name, e in result.metrics.items()
    }
    return QuarterCarMonteCarloResponse.model_construct(
        method=f"Monte Carlo: {body.realizations} realisations",
        realizations=body.realizations,
        metrics=MonteCarloMetrics.model_construct(None, **metrics),
        per_realization={
            name: finite_list(values, name) for name, values in result.per_realization.items()
        },
        seeds=list(result.seeds),
        sub_steps=result.sub_steps,
    )
