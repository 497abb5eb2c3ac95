"""Wheelbase filtering (Gillespie Fig 5.29): bounce and pitch excitation gains."""

from __future__ import annotations

from pydantic import ConfigDict, Field

from olley_shared.schemas.common import (
    ApiModel,
    FrequencyGrid,
    PeakOut,
    curve,
    peaks_field,
    quantity,
)


class WheelbaseFilterRequest(FrequencyGrid):
    """Body of ``POST /api/v1/wheelbase-filter``: wheelbase, speed and the frequency grid."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "wheelbase_m": 2.815,
                    "speed_m_s": 20.0,
                    "f_min_hz": 0.5,
                    "f_max_hz": 30.0,
                    "points": 400,
                    "spacing": "log",
                }
            ]
        }
    )

    wheelbase_m: float = quantity("Wheelbase L", "m", gt=0.0, le=50.0)
    speed_m_s: float = quantity("Forward speed V", "m/s", gt=0.0, le=200.0)


class WheelbaseFilterResponse(ApiModel):
    """Answer of ``POST /api/v1/wheelbase-filter``."""

    frequency_hz: list[float] = Field(description="The requested grid [Hz], ends exact.")
    wavelength_m: list[float] = curve("Road wavelength λ = V/f", "m")
    bounce_gain: list[float] = curve("Bounce excitation gain |cos(πL/λ)|", "-")
    pitch_gain: list[float] = curve("Pitch excitation gain |sin(πL/λ)|", "-")
    bounce_only_wavelengths_m: list[float] = Field(
        description="Wavelengths λ = L/k [m] in the grid's range that excite bounce only."
    )
    pitch_only_wavelengths_m: list[float] = Field(
        description="Wavelengths λ = 2L/(2k+1) [m] in the grid's range that excite pitch only."
    )
    peaks: dict[str, list[PeakOut]] = peaks_field()
