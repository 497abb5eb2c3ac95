"""Quarter car (2 dof): modes, frequency response and parameter studies."""

from __future__ import annotations

from typing import Annotated, cast

from pydantic import ConfigDict, Field, ValidationInfo, field_validator
from pydantic.config import JsonDict

from olley_shared import lecture_vehicles
from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.common import (
    ApiModel,
    FrequencyGrid,
    PeakOut,
    RenamedFields,
    curve,
    peaks_field,
    phase,
    quantity,
    renamed,
)
from olley_shared.vocabulary import QuarterCarParameter

MAX_STUDY_VALUES = 20
"""Largest number of values in a parameter study."""
MAX_STUDY_POINTS = 40_000
"""Largest number of values × grid points in a parameter study (bounds the answer's size)."""

LECTURE_QUARTER_CAR: JsonDict = cast(JsonDict, lecture_vehicles.LECTURE_QUARTER_CAR)
"""The lecture's quarter-car worked example (1.044 Hz body, 10.53 Hz wheel hop).

The dictionary of :mod:`olley_shared.lecture_vehicles` (plain data, no pydantic)."""


class QuarterCarVehicle(ApiModel):
    """The quarter-car object (lecture slide "Quarter car model")."""

    model_config = ConfigDict(json_schema_extra={"examples": [LECTURE_QUARTER_CAR]})

    sprung_mass_kg: float = quantity("Sprung mass m_s", "kg", gt=0.0, le=1e6)
    unsprung_mass_kg: float = quantity("Unsprung mass m_us", "kg", gt=0.0, le=1e6)
    spring_rate_n_per_m: float = quantity("Suspension spring rate k_s", "N/m", gt=0.0, le=1e10)
    tire_rate_n_per_m: float = quantity("Tire vertical rate k_tr", "N/m", gt=0.0, le=1e10)
    damping_n_s_per_m: float = quantity(
        "Suspension damping c_sh", "N·s/m", default=0.0, ge=0.0, le=1e9
    )
    tire_damping_n_s_per_m: float = quantity(
        "Tire damping c_t", "N·s/m", default=0.0, ge=0.0, le=1e9
    )


class QuarterCarModesRequest(CarRequest):
    """Body of ``POST /api/v1/quarter-car/modes``: the quarter car, or a preset's."""

    PRESET_MODEL = "quarter_car"
    LEGACY_FIELDS = frozenset(QuarterCarVehicle.model_fields)

    model_config = ConfigDict(json_schema_extra={"examples": [{"vehicle": LECTURE_QUARTER_CAR}]})

    vehicle: QuarterCarVehicle = Field(description="The quarter car.")


NATURAL_FREQUENCY = (
    "Natural frequency |λ|/2π of the eigenvalue λ [Hz]: above the damped frequency, and equal "
    "to the undamped one only for proportional damping."
)
DAMPED_FREQUENCY = (
    "Damped frequency Im(λ)/2π [Hz]: the frequency of the free oscillation, "
    "|λ|/2π·√(1 − ζ²); 0 for an overdamped mode (real λ)."
)


class ModeOut(ApiModel):
    """One damped mode: natural frequency |λ|/2π, damped frequency Im(λ)/2π and damping ratio
    −Re λ/|λ| of its eigenvalue λ."""

    natural_frequency_hz: float = Field(description=NATURAL_FREQUENCY)
    damped_frequency_hz: float = Field(description=DAMPED_FREQUENCY)
    damping_ratio: float = Field(description="Damping ratio −Re λ/|λ| [-].")


class QuarterCarModesResponse(ApiModel):
    """Answer of ``POST /api/v1/quarter-car/modes``. The first four fields are undamped."""

    body_frequency_hz: float = Field(
        description="Exact undamped body frequency [Hz], from the characteristic equation."
    )
    wheel_hop_frequency_hz: float = Field(
        description="Exact undamped wheel-hop frequency [Hz], from the characteristic equation."
    )
    body_frequency_approx_hz: float = Field(
        description="Approximate body frequency √(k*/m_s)/2π, k* = k_s k_tr/(k_s + k_tr) [Hz]."
    )
    wheel_hop_frequency_approx_hz: float = Field(
        description="Approximate wheel-hop frequency √((k_s + k_tr)/m_us)/2π [Hz]."
    )
    modes: list[ModeOut] = Field(
        description="Damped modes from the eigenvalues: the body mode first, then the wheel hop."
    )


class QuarterCarFrequencyRequest(CarRequest, FrequencyGrid):
    """Body of ``POST /api/v1/quarter-car/frequency-response``: a vehicle plus the grid."""

    PRESET_MODEL = "quarter_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 7580.0},
                    "f_min_hz": 0.1,
                    "f_max_hz": 30.0,
                    "points": 400,
                    "spacing": "log",
                }
            ]
        }
    )

    vehicle: QuarterCarVehicle = Field(description="The quarter car.")


class QuarterCarFrequencyResponse(RenamedFields):
    """Frequency response to a road displacement Z0: magnitudes per metre of road, and phases."""

    frequency_hz: list[float] = Field(description="The requested grid [Hz], ends exact.")
    body_transmissibility: list[float] = curve("Body |Z1/Z0|", "m/m")
    body_transmissibility_phase_deg: list[float] = phase("Z1/Z0")
    wheel_transmissibility: list[float] = curve("Wheel |Z2/Z0|", "m/m")
    wheel_transmissibility_phase_deg: list[float] = phase("Z2/Z0")
    suspension_travel_m_per_m: list[float] = curve("Suspension travel |Z1 − Z2|/|Z0|", "m/m")
    suspension_travel: list[float] = renamed("suspension_travel_m_per_m")
    suspension_travel_phase_deg: list[float] = phase("(Z1 − Z2)/Z0")
    tire_deflection_m_per_m: list[float] = curve("Tire deflection |Z2 − Z0|/|Z0|", "m/m")
    tire_deflection: list[float] = renamed("tire_deflection_m_per_m")
    tire_deflection_phase_deg: list[float] = phase("(Z2 − Z0)/Z0")
    body_acceleration_m_s2_per_m: list[float] = curve("Body acceleration ω²|Z1/Z0|", "(m/s²)/m")
    body_acceleration: list[float] = renamed("body_acceleration_m_s2_per_m")
    body_acceleration_phase_deg: list[float] = phase("(jω)² Z1/Z0")
    dynamic_tire_load_n_per_m: list[float] = curve(
        "Dynamic tire load |(k_tr + jω c_t)(Z0 − Z2)|/|Z0| (compression positive)", "N/m"
    )
    dynamic_tire_load_phase_deg: list[float] = phase("(k_tr + jω c_t)(Z0 − Z2)/Z0")
    peaks: dict[str, list[PeakOut]] = peaks_field()


class QuarterCarParameterStudyRequest(CarRequest, FrequencyGrid):
    """Body of ``POST /api/v1/quarter-car/parameter-study``: one response per parameter value."""

    PRESET_MODEL = "quarter_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_QUARTER_CAR,
                    "parameter": "unsprung_mass_kg",
                    "values": [90.5, 181.0, 362.0],
                    "f_min_hz": 0.5,
                    "f_max_hz": 30.0,
                    "points": 200,
                    "spacing": "log",
                }
            ]
        }
    )

    vehicle: QuarterCarVehicle = Field(description="The quarter car the study starts from.")
    parameter: QuarterCarParameter = Field(
        description='The parameter varied: "unsprung_mass_kg" [kg], "spring_rate_n_per_m" '
        '[N/m] or "damping_n_s_per_m" [N·s/m].'
    )
    values: list[Annotated[float, Field(strict=True)]] = Field(
        min_length=1,
        max_length=MAX_STUDY_VALUES,
        description=(
            "Values of the parameter, in its unit: > 0 for a mass or a rate (≤ 1e+06 kg, "
            f"≤ 1e+10 N/m), ≥ 0 for damping (≤ 1e+09 N·s/m); 1 to {MAX_STUDY_VALUES} values, "
            f"and values × points ≤ {MAX_STUDY_POINTS}."
        ),
    )

    @field_validator("values")
    @classmethod
    def _values_in_bounds(cls, values: list[float], info: ValidationInfo) -> list[float]:
        parameter = info.data.get("parameter")
        points = info.data.get("points")
        if points is not None and len(values) * points > MAX_STUDY_POINTS:
            raise ValueError(
                f"values × points = {len(values)} × {points} exceeds {MAX_STUDY_POINTS}; "
                "use fewer values or fewer points"
            )
        if parameter is None:
            return values
        unit, low_inclusive, high = {
            "unsprung_mass_kg": ("kg", False, 1e6),
            "spring_rate_n_per_m": ("N/m", False, 1e10),
            "damping_n_s_per_m": ("N·s/m", True, 1e9),
        }[parameter]
        for index, value in enumerate(values):
            if (value < 0.0 if low_inclusive else value <= 0.0) or value > high:
                low = "≥ 0" if low_inclusive else "> 0"
                raise ValueError(
                    f"values[{index}] of {parameter} must be {low} {unit} and ≤ {high:g} {unit} "
                    f"(got {value:g})"
                )
        return values


class QuarterCarStudyItem(QuarterCarFrequencyResponse):
    """One response of a parameter study: the value and its curves."""

    value: float = Field(description="The parameter's value for these curves, in its unit.")


class QuarterCarParameterStudyResponse(ApiModel):
    """Answer of ``POST /api/v1/quarter-car/parameter-study``."""

    parameter: QuarterCarParameter = Field(description="The parameter varied.")
    values: list[float] = Field(description="The values, in the parameter's unit.")
    frequency_hz: list[float] = Field(description="The requested grid [Hz], ends exact.")
    responses: list[QuarterCarStudyItem] = Field(
        description="One frequency response per value, in the order of `values`."
    )
