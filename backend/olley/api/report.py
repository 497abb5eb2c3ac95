"""``POST /api/v1/half-car/report``: every section of one design's picture, in process.

Each section is the answer (:mod:`olley.api.answers`) of a single endpoint for the request that
the report's input implies; the functions ending in ``_request`` build those requests, so a test
(or a script) can ask the single endpoints the same questions and compare. A section whose
input the core refuses (e.g. the random response of an undamped car) is listed in ``refused``
with the API's message; the other sections are answered.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal, get_args

from olley_shared.schemas.comfort import Iso2631BoundariesRequest, JanewayRequest
from olley_shared.schemas.full_car import (
    FullCarFrequencyRequest,
    FullCarRandomRequest,
    FullCarSimulationRequest,
)
from olley_shared.schemas.half_car import (
    HalfCarEquivalentsResponse,
    HalfCarFrequencyRequest,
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

from olley.api import answers
from olley.api import full_car as full_answers
from olley.api.errors import InputError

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
        **eq.pitch_bounce.model_dump(), roll_frequency_hz=body.roll_frequency_hz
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
    return HalfCarSimulationRequest(vehicle=body.vehicle, **_run(body, "simulation"))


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
        vehicle=full.vehicle,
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


def report_answer(body: HalfCarReportRequest) -> HalfCarReport:
    """The report of one design (the server's simulation cap is the route's to check)."""
    wanted = set(body.sections)
    out: dict[str, Any] = {}
    refused: list[SectionRefusal] = []
    cache: dict[str, Any] = {}

    def once(key: str, compute: Callable[[], Any]) -> Any:
        if key not in cache:
            cache[key] = compute()
        return cache[key]

    def eq() -> HalfCarEquivalentsResponse:
        result: HalfCarEquivalentsResponse = once(
            "eq", lambda: answers.half_car_equivalents_answer(body.vehicle)
        )
        return result

    def modes(axle: Axle) -> QuarterCarModesResponse:
        result: QuarterCarModesResponse = once(
            f"modes-{axle}",
            lambda: answers.quarter_car_modes_answer(quarter_car_request(eq(), axle)),
        )
        return result

    def section(name: ReportSection, fill: Callable[[], dict[str, Any]]) -> None:
        if name not in wanted:
            return
        try:
            out.update(fill())
        except (InputError, ValueError, ArithmeticError) as error:
            refused.append(_refusal(name, error))

    section("equivalents", lambda: {"equivalents": eq()})
    section(
        "quarter_cars",
        lambda: {
            "front_quarter_car": modes("front"),
            "rear_quarter_car": modes("rear"),
            "front_frequency_response": answers.quarter_car_frequency_answer(
                frequency_request(body, eq(), "front")
            ),
            "rear_frequency_response": answers.quarter_car_frequency_answer(
                frequency_request(body, eq(), "rear")
            ),
        },
    )
    section(
        "pitch_bounce",
        lambda: {"pitch_bounce": answers.pitch_bounce_answer(pitch_bounce_request(body, eq()))},
    )
    section(
        "half_car_modes",
        lambda: {"half_car_modes": answers.half_car_modes_answer(body.vehicle)},
    )
    section(
        "wheelbase_filter",
        lambda: {"wheelbase_filter": answers.wheelbase_filter_answer(wheelbase_request(body))},
    )
    section(
        "half_car_response",
        lambda: {
            "half_car_response": answers.half_car_frequency_answer(half_car_frequency_request(body))
        },
    )
    section(
        "simulation",
        lambda: {"simulation": answers.simulation_answer(simulation_request(body))},
    )
    section(
        "parameter_study",
        lambda: {"parameter_study": answers.parameter_study_answer(study_request(body, eq()))},
    )
    section(
        "random_response",
        lambda: {"random_response": answers.half_car_random_answer(random_request(body))},
    )
    section(
        "limits",
        lambda: {
            "janeway": answers.janeway_answer(janeway_request()),
            "iso2631": answers.iso2631_answer(iso2631_request(body)),
        },
    )
    section(
        "tires",
        lambda: {
            "front_tire": answers.tire_answer(tire_request(body, modes("front"))),
            "rear_tire": answers.tire_answer(tire_request(body, modes("rear"))),
        },
    )
    section(
        "ride_limit",
        lambda: {
            "ride_limiting_speed": answers.ride_limiting_speed_answer(
                random_request(body, ride_limit=True)
            )
        },
    )
    section(
        "full_car_modes",
        lambda: {"full_car_modes": full_answers.modes_answer(_full_car(body).vehicle)},
    )
    section(
        "full_car_response",
        lambda: {
            f"full_car_{inputs}": full_answers.frequency_answer(
                full_car_frequency_request(body, inputs)
            )
            for inputs in FULL_CAR_INPUTS
        },
    )
    section(
        "full_car_random_response",
        lambda: {
            "full_car_random_response": full_answers.random_answer(full_car_random_request(body))
        },
    )
    section(
        "full_car_simulation",
        lambda: {
            "full_car_simulation": full_answers.simulation_answer(full_car_simulation_request(body))
        },
    )
    return HalfCarReport.model_construct(**out, refused=refused)
