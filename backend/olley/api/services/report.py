"""``POST /api/v1/half-car/report``: every section of one design's picture, in process.

Each section is the answer of a single endpoint for the request that the report's input implies;
the functions ending in ``_request`` build those requests, so a test (or a script) can ask the
single endpoints the same questions and compare. The report converts the vehicle to the core's
half car once (and the full car once), and computes every section from those objects with the
services' ``*_of`` functions, which the single endpoints call too. A section whose input the
core refuses (e.g. the random response of an undamped car) is listed in ``refused`` with the
API's message; the other sections are answered.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cached_property
from typing import Any, Literal, get_args

from olley_shared.schemas.comfort import Iso2631BoundariesRequest, JanewayRequest
from olley_shared.schemas.full_car import (
    FullCarFrequencyRequest,
    FullCarNonlinearVehicle,
    FullCarRandomRequest,
    FullCarSimulationRequest,
)
from olley_shared.schemas.half_car import (
    HalfCarEquivalentsResponse,
    HalfCarFrequencyRequest,
    HalfCarNonlinearVehicle,
    HalfCarSimulationRequest,
)
from olley_shared.schemas.pitch_bounce import PitchBounceModesRequest
from olley_shared.schemas.quarter_car import (
    QuarterCarFrequencyRequest,
    QuarterCarModesResponse,
    QuarterCarParameterStudyRequest,
    QuarterCarVehicle,
)
from olley_shared.schemas.random_response import HalfCarRandomRequest
from olley_shared.schemas.report import (
    LIMIT_CENTRES_HZ,
    STUDY_FACTORS,
    UNDAMPED_STUDY_DAMPINGS_N_S_PER_M,
    HalfCarReport,
    HalfCarReportRequest,
    ReportFullCar,
    ReportSection,
    SectionRefusal,
)
from olley_shared.schemas.tire import TireNonuniformityRequest
from olley_shared.schemas.wheelbase import WheelbaseFilterRequest
from olley_shared.vocabulary import FullCarInputs
from pydantic import ValidationError

from olley.api.services import (
    comfort,
    convert,
    full_car,
    half_car,
    pitch_bounce,
    quarter_car,
    tire,
)
from olley.api.services.errors import InputError
from olley.physics.full_car import FullCar
from olley.physics.half_car import HalfCar, HalfCarEquivalents
from olley.physics.quarter_car import QuarterCar

FULL_CAR_INPUTS: tuple[FullCarInputs, ...] = get_args(FullCarInputs)

Axle = Literal["front", "rear"]


def _grid(body: HalfCarReportRequest) -> dict[str, Any]:
    return {
        "f_min_hz": body.f_min_hz,
        "f_max_hz": body.f_max_hz,
        "points": body.points,
        "spacing": body.spacing,
    }


def quarter_car_request(eq: HalfCarEquivalentsResponse, axle: Axle) -> QuarterCarVehicle:
    """The quarter car of an axle (``/quarter-car/modes``), from ``/half-car/equivalents``."""
    return eq.front_quarter_car if axle == "front" else eq.rear_quarter_car


def frequency_request(
    body: HalfCarReportRequest, eq: HalfCarEquivalentsResponse, axle: Axle
) -> QuarterCarFrequencyRequest:
    """The ``/quarter-car/frequency-response`` of an axle's quarter car on the report's grid."""
    return QuarterCarFrequencyRequest(vehicle=quarter_car_request(eq, axle), **_grid(body))


def pitch_bounce_request(
    body: HalfCarReportRequest, eq: HalfCarEquivalentsResponse
) -> PitchBounceModesRequest:
    """The ``/pitch-bounce/modes`` of the pitch-bounce equivalent, with the roll frequency."""
    return PitchBounceModesRequest(
        vehicle=eq.pitch_bounce, roll_frequency_hz=body.roll_frequency_hz
    )


def wheelbase_request(body: HalfCarReportRequest) -> WheelbaseFilterRequest:
    """The ``/wheelbase-filter`` at the vehicle's wheelbase and the speed."""
    v = body.vehicle
    return WheelbaseFilterRequest(
        wheelbase_m=v.front_axle_to_cg_m + v.rear_axle_to_cg_m,
        speed_m_s=body.speed_m_s,
        **_grid(body),
    )


def half_car_frequency_request(body: HalfCarReportRequest) -> HalfCarFrequencyRequest:
    """The ``/half-car/frequency-response`` at the speed and seat."""
    return HalfCarFrequencyRequest(
        vehicle=body.vehicle,
        speed_m_s=body.speed_m_s,
        seat_position_m=body.seat_position_m,
        **_grid(body),
    )


def _run(body: HalfCarReportRequest, section: ReportSection) -> dict[str, Any]:
    """The road, speed and time settings of the report's simulations."""
    if body.road is None:  # the request refuses the section without a road
        raise ValueError(f'the "{section}" section needs road')
    return {
        "road": body.road,
        "speed_m_s": body.speed_m_s,
        "time_step_s": body.simulation.time_step_s,
        "duration_s": body.simulation.duration_s,
        "start_distance_m": body.simulation.start_distance_m,
    }


def simulation_request(body: HalfCarReportRequest) -> HalfCarSimulationRequest:
    """The ``/half-car/simulate`` over the report's road."""
    vehicle = HalfCarNonlinearVehicle.model_validate(body.vehicle.model_dump())
    return HalfCarSimulationRequest(vehicle=vehicle, **_run(body, "simulation"))


def study_values(study_value: float, parameter: str) -> list[float]:
    """The default values of a parameter study around an axle's own value."""
    if parameter == "damping_n_s_per_m" and study_value == 0.0:
        return list(UNDAMPED_STUDY_DAMPINGS_N_S_PER_M)
    return [study_value * k for k in STUDY_FACTORS]


def study_request(
    body: HalfCarReportRequest, eq: HalfCarEquivalentsResponse
) -> QuarterCarParameterStudyRequest:
    """The ``/quarter-car/parameter-study`` of the study's axle."""
    study = body.study
    if study is None:  # the request refuses the section without a study
        raise ValueError('the "parameter_study" section needs study')
    car = quarter_car_request(eq, study.axle)
    values = (
        study.values
        if study.values is not None
        else study_values(getattr(car, study.parameter), study.parameter)
    )
    return QuarterCarParameterStudyRequest(
        vehicle=car,
        parameter=study.parameter,
        values=values,
        f_min_hz=study.f_min_hz,
        f_max_hz=study.f_max_hz,
        points=study.points,
        spacing=study.spacing,
    )


def random_request(body: HalfCarReportRequest, *, ride_limit: bool = False) -> HalfCarRandomRequest:
    """The ``/half-car/random-response`` on the report's road PSD; with ``ride_limit``, the
    request whose ``ride_limiting_speed`` is the report's (without the PSD curves)."""
    r = body.random
    return HalfCarRandomRequest(
        vehicle=body.vehicle,
        road=body.psd,
        speed_m_s=body.speed_m_s,
        seat_position_m=body.seat_position_m,
        n_min_cycles_per_m=r.n_min_cycles_per_m,
        n_max_cycles_per_m=r.n_max_cycles_per_m,
        points=r.points,
        include_psd=r.include_psd and not ride_limit,
        include_ride_limiting_speed=ride_limit,
    )


def janeway_request() -> JanewayRequest:
    """The ``/comfort/janeway`` at the third-octave centres 1–50 Hz."""
    return JanewayRequest(frequency_hz=list(LIMIT_CENTRES_HZ))


def iso2631_request(body: HalfCarReportRequest) -> Iso2631BoundariesRequest:
    """The ``/comfort/iso2631-boundaries`` at the same centres for the exposure time."""
    return Iso2631BoundariesRequest(
        frequency_hz=list(LIMIT_CENTRES_HZ), exposure_time_h=body.limits_exposure_time_h
    )


def tire_request(
    body: HalfCarReportRequest, modes: QuarterCarModesResponse
) -> TireNonuniformityRequest:
    """The ``/tire/nonuniformity`` at the speed with an axle's body and wheel-hop frequencies
    (the damped natural frequencies of its quarter car's modes, as the readouts show them)."""
    if body.tire is None:  # the request refuses the section without a tire
        raise ValueError('the "tires" section needs tire')
    return TireNonuniformityRequest(
        **body.tire.model_dump(),
        speed_m_s=body.speed_m_s,
        body_frequency_hz=modes.modes[0].natural_frequency_hz,
        wheel_hop_frequency_hz=modes.modes[1].natural_frequency_hz,
    )


def _full_car(body: HalfCarReportRequest) -> ReportFullCar:
    if body.full_car is None:  # the request refuses the full car's sections without it
        raise ValueError("the full car's sections need full_car")
    return body.full_car


def full_car_frequency_request(
    body: HalfCarReportRequest, inputs: FullCarInputs
) -> FullCarFrequencyRequest:
    """The ``/full-car/frequency-response`` for ``inputs`` at the speed and seat, on the
    report's grid."""
    full = _full_car(body)
    return FullCarFrequencyRequest(
        vehicle=full.vehicle,
        speed_m_s=body.speed_m_s,
        inputs=inputs,
        seat_x_m=body.seat_position_m,
        seat_y_m=full.seat_y_m,
        **_grid(body),
    )


def full_car_random_request(body: HalfCarReportRequest) -> FullCarRandomRequest:
    """The ``/full-car/random-response`` on the report's PSD with the full car's coherence."""
    full = _full_car(body)
    return FullCarRandomRequest(
        vehicle=full.vehicle,
        road=body.psd,
        speed_m_s=body.speed_m_s,
        coherence=full.coherence,
        seat_x_m=body.seat_position_m,
        seat_y_m=full.seat_y_m,
        n_min_cycles_per_m=body.random.n_min_cycles_per_m,
        n_max_cycles_per_m=body.random.n_max_cycles_per_m,
    )


def full_car_simulation_request(body: HalfCarReportRequest) -> FullCarSimulationRequest:
    """The ``/full-car/simulate`` over the report's road under the full car's tracks."""
    full = _full_car(body)
    return FullCarSimulationRequest(
        vehicle=FullCarNonlinearVehicle.model_validate(full.vehicle.model_dump()),
        tracks=full.tracks,
        right_road=full.right_road,
        **_run(body, "full_car_simulation"),
    )


def _refusal(section: ReportSection, error: Exception) -> SectionRefusal:
    if isinstance(error, InputError):
        return SectionRefusal(section=section, loc=list(error.loc), message=error.message)
    if isinstance(error, ValidationError):
        first = error.errors()[0]
        return SectionRefusal(section=section, loc=["body"], message=str(first["msg"]))
    return SectionRefusal(section=section, loc=["body"], message=str(error))


class _Design:
    """One report's design: its core objects, each converted or computed once."""

    def __init__(self, body: HalfCarReportRequest) -> None:
        self.body = body

    @cached_property
    def car(self) -> HalfCar:
        return convert.half_car(self.body.vehicle)

    @cached_property
    def equivalents(self) -> HalfCarEquivalents:
        return half_car.equivalents_of(self.car)

    @cached_property
    def equivalents_answer(self) -> HalfCarEquivalentsResponse:
        return convert.half_car_equivalents(self.equivalents)

    def quarter_car(self, axle: Axle) -> QuarterCar:
        eq = self.equivalents
        return eq.front_quarter_car if axle == "front" else eq.rear_quarter_car

    @cached_property
    def front_modes(self) -> QuarterCarModesResponse:
        return quarter_car.modes_of(self.quarter_car("front"))

    @cached_property
    def rear_modes(self) -> QuarterCarModesResponse:
        return quarter_car.modes_of(self.quarter_car("rear"))

    def modes(self, axle: Axle) -> QuarterCarModesResponse:
        return self.front_modes if axle == "front" else self.rear_modes

    @cached_property
    def full_car(self) -> FullCar:
        return convert.full_car(_full_car(self.body).vehicle)


def _quarter_cars(d: _Design) -> dict[str, Any]:
    body, eq = d.body, d.equivalents_answer
    return {
        "front_quarter_car": d.modes("front"),
        "rear_quarter_car": d.modes("rear"),
        "front_frequency_response": quarter_car.frequency_response_of(
            d.quarter_car("front"), frequency_request(body, eq, "front")
        ),
        "rear_frequency_response": quarter_car.frequency_response_of(
            d.quarter_car("rear"), frequency_request(body, eq, "rear")
        ),
    }


def _parameter_study(d: _Design) -> dict[str, Any]:
    request = study_request(d.body, d.equivalents_answer)  # refuses a report without a study
    assert d.body.study is not None
    car = d.quarter_car(d.body.study.axle)
    return {"parameter_study": quarter_car.parameter_study_of(car, request)}


def _pitch_bounce(d: _Design) -> dict[str, Any]:
    vehicle = d.equivalents.pitch_bounce
    return {"pitch_bounce": pitch_bounce.modes_of(vehicle, d.body.roll_frequency_hz)}


_SECTIONS: dict[ReportSection, Callable[[_Design], dict[str, Any]]] = {
    "equivalents": lambda d: {"equivalents": d.equivalents_answer},
    "quarter_cars": _quarter_cars,
    "pitch_bounce": _pitch_bounce,
    "half_car_modes": lambda d: {"half_car_modes": half_car.modes_of(d.car)},
    "wheelbase_filter": lambda d: {
        "wheelbase_filter": pitch_bounce.wheelbase_filter_answer(wheelbase_request(d.body))
    },
    "half_car_response": lambda d: {
        "half_car_response": half_car.frequency_response_of(
            d.car, half_car_frequency_request(d.body)
        )
    },
    "simulation": lambda d: {"simulation": half_car.simulate_of(d.car, simulation_request(d.body))},
    "parameter_study": _parameter_study,
    "random_response": lambda d: {
        "random_response": half_car.random_response_of(d.car, random_request(d.body))
    },
    "limits": lambda d: {
        "janeway": comfort.janeway(janeway_request()),
        "iso2631": comfort.iso2631_boundaries(iso2631_request(d.body)),
    },
    "tires": lambda d: {
        "front_tire": tire.nonuniformity(tire_request(d.body, d.modes("front"))),
        "rear_tire": tire.nonuniformity(tire_request(d.body, d.modes("rear"))),
    },
    "ride_limit": lambda d: {
        "ride_limiting_speed": half_car.ride_limiting_speed_of(
            d.car, random_request(d.body, ride_limit=True)
        )
    },
    "full_car_modes": lambda d: {"full_car_modes": full_car.modes_of(d.full_car)},
    "full_car_response": lambda d: {
        f"full_car_{inputs}": full_car.frequency_response_of(
            d.full_car, full_car_frequency_request(d.body, inputs)
        )
        for inputs in FULL_CAR_INPUTS
    },
    "full_car_random_response": lambda d: {
        "full_car_random_response": full_car.random_response_of(
            d.full_car, full_car_random_request(d.body)
        )
    },
    "full_car_simulation": lambda d: {
        "full_car_simulation": full_car.simulate_of(d.full_car, full_car_simulation_request(d.body))
    },
}
"""Each section's builder, in the report's order."""


def report(body: HalfCarReportRequest, max_samples: int) -> HalfCarReport:
    """The report of one design, within this server's simulation sample cap."""
    if "simulation" in body.sections or "full_car_simulation" in body.sections:
        half_car.check_samples(
            body.simulation.duration_s,
            body.simulation.time_step_s,
            max_samples,
            ("body", "simulation", "duration_s"),
        )
    design = _Design(body)
    wanted = set(body.sections)
    out: dict[str, Any] = {}
    refused: list[SectionRefusal] = []
    for name, build in _SECTIONS.items():
        if name not in wanted:
            continue
        try:
            out.update(build(design))
        except (InputError, ValueError, ArithmeticError) as error:
            refused.append(_refusal(name, error))
    return HalfCarReport.model_construct(**out, refused=refused)
