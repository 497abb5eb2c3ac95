"""Pitch-bounce model (2 dof, Wong Fig 7.7) and Olley's rules."""

from __future__ import annotations

from typing import Literal, cast

from pydantic import ConfigDict, Field
from pydantic.config import JsonDict

from olley_shared import lecture_vehicles
from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.common import ApiModel, quantity

LECTURE_PITCH_BOUNCE: JsonDict = cast(JsonDict, lecture_vehicles.LECTURE_PITCH_BOUNCE)
"""The lecture's pitch-bounce worked example (0.89 Hz and 1.04 Hz; l0 −2.095 m and +0.844 m).

The dictionary of :mod:`olley_shared.lecture_vehicles` (plain data, no pydantic)."""


class PitchBounceVehicle(ApiModel):
    """The pitch-bounce vehicle: the sprung body on its front and rear ride rates."""

    model_config = ConfigDict(json_schema_extra={"examples": [LECTURE_PITCH_BOUNCE]})

    sprung_mass_kg: float = quantity("Sprung mass m", "kg", gt=0.0, le=1e6)
    pitch_radius_of_gyration_m: float = quantity(
        "Pitch radius of gyration r_y (I_y = m r_y²)", "m", gt=0.0, le=20.0
    )
    front_axle_to_cg_m: float = quantity(
        "Distance l_f from the front axle to the CG", "m", gt=0.0, le=20.0
    )
    rear_axle_to_cg_m: float = quantity(
        "Distance l_r from the rear axle to the CG", "m", gt=0.0, le=20.0
    )
    front_ride_rate_n_per_m: float = quantity(
        "Front ride rate k_f, both wheels, spring and tire in series", "N/m", gt=0.0, le=1e10
    )
    rear_ride_rate_n_per_m: float = quantity(
        "Rear ride rate k_r, both wheels, spring and tire in series", "N/m", gt=0.0, le=1e10
    )


class PitchBounceModesRequest(CarRequest):
    """Body of ``POST /api/v1/pitch-bounce/modes``: the vehicle (or a preset's pitch-bounce
    model), optionally its roll frequency."""

    PRESET_MODEL = "pitch_bounce"
    LEGACY_FIELDS = frozenset(PitchBounceVehicle.model_fields)

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {"vehicle": LECTURE_PITCH_BOUNCE},
                {"vehicle": LECTURE_PITCH_BOUNCE, "roll_frequency_hz": 1.0},
            ]
        }
    )

    vehicle: PitchBounceVehicle = Field(description="The pitch-bounce vehicle.")
    roll_frequency_hz: float | None = quantity(
        "Roll natural frequency, for Olley's rule 4 (null: rule 4 is not assessed)",
        "Hz",
        default=None,
        gt=0.0,
        le=100.0,
    )


class PitchBounceModeOut(ApiModel):
    """One coupled pitch-bounce mode."""

    frequency_hz: float = Field(description="Natural frequency [Hz].")
    oscillation_centre_m: float | None = Field(
        description=(
            "Oscillation centre l0 = D2/(ω² − D1) [m]: signed distance of the node from the CG, "
            "positive towards the front axle; null where undefined (pure bounce, node at infinity)."
        )
    )
    character: Literal["bounce", "pitch"] = Field(
        description='"bounce" if the centre lies outside the wheelbase (or at infinity), '
        '"pitch" if inside.'
    )


class OlleyRuleOut(ApiModel):
    """One of Olley's four rules checked on the vehicle."""

    rule: int = Field(ge=1, le=4, description="Rule number, 1 to 4.")
    passed: bool | None = Field(description="true or false; null when not assessed.")
    message: str = Field(description="Why the rule passes, fails or is not assessed.")


class PitchBounceModesResponse(ApiModel):
    """Answer of ``POST /api/v1/pitch-bounce/modes``.

    The ride-frequency fields are the numbers behind Olley's rule 1 (lecture slide "Olley's
    rules": the rear ride frequency above the front one, the stiffness centre at least 6.5 % of
    the wheelbase behind the CG).
    """

    d1_per_s2: float = Field(description="D1 = (k_f + k_r)/m [1/s²].")
    d2_m_per_s2: float = Field(description="D2 = (k_r l_r − k_f l_f)/m [m/s²].")
    d3_per_s2: float = Field(description="D3 = (k_f l_f² + k_r l_r²)/(m r_y²) [1/s²].")
    uncoupled_bounce_frequency_hz: float = Field(description="√D1/2π [Hz].")
    uncoupled_pitch_frequency_hz: float = Field(description="√D3/2π [Hz].")
    modes: list[PitchBounceModeOut] = Field(description="The two coupled modes, lowest first.")
    olley: list[OlleyRuleOut] = Field(description="Olley's rules 1 to 4, in order.")
    front_ride_frequency_hz: float = Field(
        description="Front ride frequency f_f = √(k_f/m_f)/2π, m_f = m l_r/L the front axle's "
        "static share of the body [Hz] (Olley's rule 1).",
    )
    rear_ride_frequency_hz: float = Field(
        description="Rear ride frequency f_r = √(k_r/m_r)/2π, m_r = m l_f/L [Hz]; Olley's rule 1 "
        "asks for it above the front one.",
    )
    rear_to_front_ride_frequency_ratio: float = Field(
        description="f_r/f_f = √(k_r l_r/(k_f l_f)) [-]; > 1 exactly when the "
        "stiffness centre is behind the CG.",
    )
    stiffness_centre_behind_cg_m: float = Field(
        description="Stiffness centre e = (k_r l_r − k_f l_f)/(k_f + k_r) = D2/D1 [m]: signed "
        "distance behind the CG, positive towards the rear axle (opposite to "
        "oscillation_centre_m); 0 when k_f l_f = k_r l_r.",
    )
    stiffness_centre_behind_cg_fraction: float = Field(
        description="e/L, the stiffness centre's distance behind the CG as a fraction of the "
        "wheelbase [-]; Olley's rule 1 asks for at least 0.065.",
    )
