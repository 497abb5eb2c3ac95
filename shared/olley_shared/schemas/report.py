"""``POST /api/v1/half-car/report``: the whole picture of one design in one request.

Each section of the answer is the answer of a single endpoint for the request that the report's
input implies (e.g. ``front_quarter_car`` is ``/quarter-car/modes`` of the front axle's quarter
car from ``/half-car/equivalents``); ``sections`` picks the parts.
"""

from __future__ import annotations

from typing import Any, Final, Literal, Self, get_args

from pydantic import ConfigDict, Field, field_validator, model_validator

from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.comfort import Iso2631BoundariesResponse, JanewayResponse
from olley_shared.schemas.common import ApiModel, FrequencyGrid, quantity
from olley_shared.schemas.full_car import (
    FullCarFrequencyResponse,
    FullCarModesResponse,
    FullCarRandomResponse,
    FullCarSimulationResponse,
    FullCarVehicle,
    check_track_roads,
)
from olley_shared.schemas.half_car import (
    LECTURE_HALF_CAR,
    HalfCarEquivalentsResponse,
    HalfCarFrequencyResponse,
    HalfCarModesResponse,
    HalfCarSimulationResponse,
    HalfCarVehicle,
    RoadInput,
)
from olley_shared.schemas.pitch_bounce import PitchBounceModesResponse
from olley_shared.schemas.quarter_car import (
    QuarterCarFrequencyResponse,
    QuarterCarModesResponse,
    QuarterCarParameterStudyResponse,
)
from olley_shared.schemas.random_response import (
    HalfCarRandomResponse,
    RandomBand,
    RideLimitingSpeedOut,
)
from olley_shared.schemas.road import Iso8608Model, PsdModel
from olley_shared.schemas.tire import TireNonuniformityResponse, TireParameters
from olley_shared.schemas.wheelbase import WheelbaseFilterResponse
from olley_shared.vocabulary import (
    MAX_SIMULATION_SAMPLES,
    QuarterCarParameter,
    TrackCoherence,
    Tracks,
)

ReportSection = Literal[
    "equivalents",
    "quarter_cars",
    "pitch_bounce",
    "half_car_modes",
    "wheelbase_filter",
    "half_car_response",
    "simulation",
    "parameter_study",
    "random_response",
    "limits",
    "tires",
    "ride_limit",
    "full_car_modes",
    "full_car_response",
    "full_car_random_response",
    "full_car_simulation",
]
"""A part of a report (see :class:`HalfCarReport` for what each holds)."""
REPORT_SECTIONS: Final[tuple[ReportSection, ...]] = get_args(ReportSection)
FULL_CAR_SECTIONS: Final[tuple[ReportSection, ...]] = tuple(
    s for s in REPORT_SECTIONS if s.startswith("full_car_")
)
"""The sections of the full car: they need the request's ``full_car``."""
HALF_CAR_SECTIONS: Final[tuple[ReportSection, ...]] = tuple(
    s for s in REPORT_SECTIONS if s not in FULL_CAR_SECTIONS
)
"""The sections of the half car: a report's default without ``full_car``."""

_GRID: Final = ("f_min_hz", "f_max_hz", "points", "spacing")
SECTION_INPUTS: Final[dict[ReportSection, tuple[str, ...]]] = {
    "equivalents": ("vehicle",),
    "quarter_cars": ("vehicle", *_GRID),
    "pitch_bounce": ("vehicle", "roll_frequency_hz"),
    "half_car_modes": ("vehicle",),
    "wheelbase_filter": ("vehicle", "speed_m_s", *_GRID),
    "half_car_response": ("vehicle", "speed_m_s", "seat_position_m", *_GRID),
    "simulation": ("vehicle", "road", "speed_m_s", "simulation"),
    "parameter_study": ("vehicle", "study"),
    "random_response": ("vehicle", "psd", "speed_m_s", "seat_position_m", "random"),
    "limits": ("limits_exposure_time_h",),
    "tires": ("vehicle", "tire", "speed_m_s"),
    "ride_limit": ("vehicle", "psd", "random"),
    "full_car_modes": ("full_car.vehicle",),
    "full_car_response": (
        "full_car.vehicle",
        "full_car.seat_y_m",
        "speed_m_s",
        "seat_position_m",
        *_GRID,
    ),
    "full_car_random_response": (
        "full_car.vehicle",
        "full_car.coherence",
        "full_car.seat_y_m",
        "psd",
        "speed_m_s",
        "seat_position_m",
        "random",
    ),
    "full_car_simulation": (
        "full_car.vehicle",
        "full_car.tracks",
        "full_car.right_road",
        "road",
        "speed_m_s",
        "simulation",
    ),
}
"""The fields of :class:`HalfCarReportRequest` that each section's answer depends on (a dotted
name is a field of a field): a client that changed none of them keeps the section it has, and
asks only for the others (the ride-limiting speed is searched over speeds, so it does not depend
on ``speed_m_s``)."""


def section_include(section: ReportSection) -> dict[str, Any]:
    """The request fields that ``section`` depends on, as pydantic's ``include`` of
    ``model_dump`` (a dotted name of :data:`SECTION_INPUTS` becomes a nested set)."""
    include: dict[str, Any] = {}
    for name in SECTION_INPUTS[section]:
        top, _, sub = name.partition(".")
        if sub:
            nested = include.setdefault(top, set())
            if isinstance(nested, set):
                nested.add(sub)
        else:
            include[top] = True
    return include


SECTION_FIELDS: Final[dict[ReportSection, tuple[str, ...]]] = {
    "equivalents": ("equivalents",),
    "quarter_cars": (
        "front_quarter_car",
        "rear_quarter_car",
        "front_frequency_response",
        "rear_frequency_response",
    ),
    "pitch_bounce": ("pitch_bounce",),
    "half_car_modes": ("half_car_modes",),
    "wheelbase_filter": ("wheelbase_filter",),
    "half_car_response": ("half_car_response",),
    "simulation": ("simulation",),
    "parameter_study": ("parameter_study",),
    "random_response": ("random_response",),
    "limits": ("janeway", "iso2631"),
    "tires": ("front_tire", "rear_tire"),
    "ride_limit": ("ride_limiting_speed",),
    "full_car_modes": ("full_car_modes",),
    "full_car_response": ("full_car_in_phase", "full_car_anti_phase"),
    "full_car_random_response": ("full_car_random_response",),
    "full_car_simulation": ("full_car_simulation",),
}
"""The fields of :class:`HalfCarReport` that each section fills."""

STUDY_FACTORS: Final[tuple[float, ...]] = (0.5, 0.75, 1.0, 1.5, 2.0)
"""The parameter study's default values: these multiples of the axle's own value (the lecture's
slides vary each parameter around the nominal car)."""
UNDAMPED_STUDY_DAMPINGS_N_S_PER_M: Final[tuple[float, ...]] = (0.0, 1000.0, 2000.0, 4000.0, 8000.0)
"""The damping study's default values when the axle has no damping (from undamped to well
damped; multiples of 0 would all be 0) [N·s/m]."""
LIMIT_CENTRES_HZ: Final[tuple[float, ...]] = tuple(10.0 ** (k / 10.0) for k in range(0, 18))
"""The third-octave centres 1–50 Hz at which the report gives the comfort limits: where both the
Janeway limit (1–60 Hz) and the ISO 2631 (1978) boundaries (1–80 Hz) are defined; the same
floats as the random response's band centres."""


class ReportSimulation(ApiModel):
    """The time simulation of a report (the road is the report's ``road``)."""

    duration_s: float = quantity(
        f"Simulated duration; duration_s / time_step_s ≤ {MAX_SIMULATION_SAMPLES}",
        "s",
        default=5.0,
        gt=0.0,
        le=3600.0,
    )
    time_step_s: float = quantity("Output time step", "s", default=0.005, gt=0.0, le=1.0)
    start_distance_m: float = quantity(
        "Distance of the front wheel along the road at t = 0", "m", default=0.0, ge=-1e4, le=1e4
    )

    @model_validator(mode="after")
    def _under_cap(self) -> Self:
        if self.duration_s / self.time_step_s > MAX_SIMULATION_SAMPLES:
            raise ValueError(
                f"duration_s / time_step_s = {self.duration_s:g} s / {self.time_step_s:g} s = "
                f"{self.duration_s / self.time_step_s:.0f} samples exceeds the cap of "
                f"{MAX_SIMULATION_SAMPLES} samples; shorten duration_s or lengthen time_step_s"
            )
        return self


class ReportStudy(FrequencyGrid):
    """The lecture's parameter study on one axle's quarter car."""

    parameter: QuarterCarParameter = Field(description="The quarter-car parameter varied.")
    axle: Literal["front", "rear"] = Field(
        default="front", description='Whose quarter car: "front" or "rear" axle.'
    )
    values: list[float] | None = Field(
        default=None,
        min_length=1,
        max_length=20,
        description="Values of the parameter [its unit]; null: 0.5, 0.75, 1, 1.5 and 2 times the "
        "axle's own value (a damping of 0 is studied at 0, 1000, 2000, 4000, 8000 N·s/m).",
    )


class ReportRandom(RandomBand):
    """The random response of a report (the road PSD is the report's ``psd``)."""

    include_psd: bool = Field(default=True, description="Also return the PSD curves.")


class ReportFullCar(CarRequest):
    """The full car of a report: its own vehicle, and what only it has (the tracks a
    road is under, the coherence of two random tracks, a seat off the centre line)."""

    PRESET_MODEL = "full_car"

    vehicle: FullCarVehicle = Field(
        description="The full car, per wheel. The half-car sections are those of the report's "
        "`vehicle`: give there the full car's half car (/full-car/equivalents) for the two to "
        "agree."
    )
    tracks: Tracks = Field(
        default="both",
        description='The wheels the report\'s road is under in "full_car_simulation": "both", '
        '"left" or "right" (the other track flat).',
    )
    right_road: RoadInput | None = Field(
        default=None,
        description="A road of its own under the right wheels (the report's road is then under "
        'the left ones; both analytic, tracks "both").',
    )
    coherence: TrackCoherence = Field(
        default="isotropic",
        description='The two random tracks of "full_car_random_response": "identical", '
        '"independent", or "isotropic" (Dodds & Robson 1973; ISO 8608 roads only).',
    )
    seat_y_m: float = quantity(
        "Seat position from the CG, positive to the left (the report's seat_position_m is x)",
        "m",
        default=0.0,
        ge=-10.0,
        le=10.0,
    )


def _half_car_sections() -> list[ReportSection]:
    return list(HALF_CAR_SECTIONS)


class HalfCarReportRequest(CarRequest, FrequencyGrid):
    """Body of ``POST /api/v1/half-car/report``: one design, and which parts of its picture.

    The frequency grid (``f_min_hz`` … ``spacing``) is that of the quarter-car, wheelbase and
    half-car curves.
    """

    PRESET_MODEL = "half_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_HALF_CAR,
                    "speed_m_s": 20.0,
                    "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 5.0},
                    "psd": {"kind": "iso8608", "road_class": "C"},
                    "f_min_hz": 0.1,
                    "f_max_hz": 30.0,
                    "points": 300,
                }
            ]
        }
    )

    vehicle: HalfCarVehicle = Field(description="The half car.")
    speed_m_s: float = quantity("Forward speed V", "m/s", gt=0.0, le=200.0)
    seat_position_m: float = quantity(
        "Seat position x along the body from the CG, positive towards the front (half-car "
        "curves and random response)",
        "m",
        default=0.0,
        ge=-20.0,
        le=20.0,
    )
    roll_frequency_hz: float | None = quantity(
        "Roll frequency for Olley's rule 4 (null: rule 4 not assessed)",
        "Hz",
        default=None,
        gt=0.0,
        le=100.0,
    )
    road: RoadInput | None = Field(
        default=None,
        description='The road of the simulation, chosen by "kind"; needed by the "simulation" '
        "section.",
    )
    simulation: ReportSimulation = Field(
        default_factory=ReportSimulation, description="The time simulation's settings."
    )
    psd: PsdModel = Field(
        default_factory=lambda: Iso8608Model(kind="iso8608", road_class="C"),
        description="The road PSD of the random response and the ride-limiting speed (default "
        "ISO 8608 class C).",
    )
    random: ReportRandom = Field(
        default_factory=ReportRandom, description="The random response's settings."
    )
    limits_exposure_time_h: float = quantity(
        "Exposure time of the ISO 2631 (1978) boundaries of the limits section",
        "h",
        default=1.0,
        gt=0.0,
        le=24.0,
    )
    study: ReportStudy | None = Field(
        default=None, description='The parameter study; needed by "parameter_study".'
    )
    tire: TireParameters | None = Field(
        default=None, description='One wheel\'s non-uniformities; needed by "tires".'
    )
    full_car: ReportFullCar | None = Field(
        default=None,
        description='The full car, for the "full_car_..." sections (then the default sections '
        "are all of them).",
    )
    sections: list[ReportSection] = Field(
        default_factory=_half_car_sections,
        min_length=1,
        description="The parts to compute [-]; default all of them (the full car's only with "
        "full_car). "
        + ", ".join(f'"{s}"' for s in REPORT_SECTIONS)
        + '. "ride_limit" (a search of the speed at which the absorbed power reaches 6 W) '
        "takes the longest.",
    )

    @field_validator("sections")
    @classmethod
    def _once_each(cls, value: list[ReportSection]) -> list[ReportSection]:
        if len(set(value)) != len(value):
            raise ValueError("lists a section twice")
        return value

    @model_validator(mode="after")
    def _inputs_for_sections(self) -> Self:
        if self.full_car is not None and "sections" not in self.model_fields_set:
            self.__dict__["sections"] = list(REPORT_SECTIONS)
        needs_full = [s for s in self.sections if s in FULL_CAR_SECTIONS]
        if needs_full and self.full_car is None:
            raise ValueError(
                f'the "{needs_full[0]}" section needs full_car; give it, or leave the section out'
            )
        if "full_car_simulation" in self.sections and self.full_car is not None:
            check_track_roads(self.full_car.tracks, self.road, self.full_car.right_road)
        for section, given, name in (
            ("simulation", self.road, "road"),
            ("full_car_simulation", self.road, "road"),
            ("parameter_study", self.study, "study"),
            ("tires", self.tire, "tire"),
        ):
            if section in self.sections and given is None:
                raise ValueError(
                    f'the "{section}" section needs {name}; give it, or leave the section out'
                )
        return self


class SectionRefusal(ApiModel):
    """A section that could not be computed for this input, and why."""

    section: ReportSection = Field(description="The section.")
    loc: list[str | int] = Field(description="Where in the request the cause lies.")
    message: str = Field(description="What is wrong, in words, with the unit and the bound.")


class HalfCarReport(ApiModel):
    """Answer of ``POST /api/v1/half-car/report``: one field per section (null if not asked for
    or refused), each the answer of its single endpoint for the same input."""

    equivalents: HalfCarEquivalentsResponse | None = Field(
        default=None, description='"equivalents": /half-car/equivalents of the vehicle.'
    )
    front_quarter_car: QuarterCarModesResponse | None = Field(
        default=None,
        description='"quarter_cars": /quarter-car/modes of the front axle\'s quarter car.',
    )
    rear_quarter_car: QuarterCarModesResponse | None = Field(
        default=None, description='"quarter_cars": the same of the rear axle.'
    )
    front_frequency_response: QuarterCarFrequencyResponse | None = Field(
        default=None,
        description='"quarter_cars": /quarter-car/frequency-response of the front axle\'s '
        "quarter car on the report's grid.",
    )
    rear_frequency_response: QuarterCarFrequencyResponse | None = Field(
        default=None, description='"quarter_cars": the same of the rear axle.'
    )
    pitch_bounce: PitchBounceModesResponse | None = Field(
        default=None,
        description='"pitch_bounce": /pitch-bounce/modes of the pitch-bounce equivalent, with '
        "roll_frequency_hz.",
    )
    half_car_modes: HalfCarModesResponse | None = Field(
        default=None, description='"half_car_modes": /half-car/modes of the vehicle.'
    )
    wheelbase_filter: WheelbaseFilterResponse | None = Field(
        default=None,
        description='"wheelbase_filter": /wheelbase-filter at the wheelbase and speed, on the '
        "report's grid.",
    )
    half_car_response: HalfCarFrequencyResponse | None = Field(
        default=None,
        description='"half_car_response": /half-car/frequency-response at the speed and seat.',
    )
    simulation: HalfCarSimulationResponse | None = Field(
        default=None, description='"simulation": /half-car/simulate over the report\'s road.'
    )
    parameter_study: QuarterCarParameterStudyResponse | None = Field(
        default=None,
        description='"parameter_study": /quarter-car/parameter-study of the study\'s axle.',
    )
    random_response: HalfCarRandomResponse | None = Field(
        default=None,
        description='"random_response": /half-car/random-response on the report\'s psd (with '
        "the third-octave band r.m.s.).",
    )
    janeway: JanewayResponse | None = Field(
        default=None,
        description='"limits": /comfort/janeway at the third-octave centres 1–50 Hz.',
    )
    iso2631: Iso2631BoundariesResponse | None = Field(
        default=None,
        description='"limits": /comfort/iso2631-boundaries at the same centres for '
        "limits_exposure_time_h.",
    )
    front_tire: TireNonuniformityResponse | None = Field(
        default=None,
        description='"tires": /tire/nonuniformity of the tire at the speed, with the front '
        "axle's body and wheel-hop frequencies (of front_quarter_car's damped modes).",
    )
    rear_tire: TireNonuniformityResponse | None = Field(
        default=None, description='"tires": the same with the rear axle\'s frequencies.'
    )
    ride_limiting_speed: RideLimitingSpeedOut | None = Field(
        default=None,
        description='"ride_limit": the ride_limiting_speed of /half-car/random-response on the '
        "report's psd.",
    )
    full_car_modes: FullCarModesResponse | None = Field(
        default=None, description='"full_car_modes": /full-car/modes of full_car.vehicle.'
    )
    full_car_in_phase: FullCarFrequencyResponse | None = Field(
        default=None,
        description='"full_car_response": /full-car/frequency-response with inputs "in_phase" at '
        "the speed and seat (seat_position_m, full_car.seat_y_m), on the report's grid.",
    )
    full_car_anti_phase: FullCarFrequencyResponse | None = Field(
        default=None, description='"full_car_response": the same with inputs "anti_phase".'
    )
    full_car_random_response: FullCarRandomResponse | None = Field(
        default=None,
        description='"full_car_random_response": /full-car/random-response on the report\'s psd, '
        "with full_car.coherence.",
    )
    full_car_simulation: FullCarSimulationResponse | None = Field(
        default=None,
        description='"full_car_simulation": /full-car/simulate over the report\'s road under '
        "full_car.tracks (and full_car.right_road).",
    )
    refused: list[SectionRefusal] = Field(
        default_factory=list,
        description="Sections asked for that this input does not allow (e.g. the random "
        "response of an undamped car), each with the API's message; the others are answered.",
    )
