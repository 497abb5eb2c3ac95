"""Human response to vibration: ISO 2631-1 weightings, Janeway limits, evaluation."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import ConfigDict, Field

from olley_shared.schemas.common import ApiModel, curve, quantity

MAX_FREQUENCIES = 10_000
"""Largest number of frequencies of a weighting or Janeway request."""
MAX_TIME_HISTORY_SAMPLES = 200_000
"""Largest number of samples of an acceleration time history."""

Criterion = Literal["jerk", "acceleration", "velocity"]
"""Which of Janeway's three laws applies at a frequency."""

ComfortWords = Literal[
    "not uncomfortable",
    "a little uncomfortable",
    "fairly uncomfortable",
    "uncomfortable",
    "very uncomfortable",
    "extremely uncomfortable",
]
"""The ISO 2631-1 Annex C comfort scale. The standard's bands overlap; a value takes the highest
band whose lower bound it reaches: < 0.315, 0.315–0.5, 0.5–0.8, 0.8–1.25, 1.25–2, ≥ 2 m/s²."""

Frequency = Annotated[float, Field(strict=True, gt=0.0, le=1e5)]
Acceleration = Annotated[float, Field(strict=True, ge=-1e4, le=1e4)]


class WeightingRequest(ApiModel):
    """Body of ``POST /api/v1/comfort/weighting``."""

    model_config = ConfigDict(
        json_schema_extra={"examples": [{"weighting": "Wk", "frequency_hz": [1.0, 4.0, 8.0]}]}
    )

    weighting: Literal["Wk", "Wd"] = Field(
        description='"Wk" (vertical, seat) or "Wd" (horizontal, seat), ISO 2631-1:1997.'
    )
    frequency_hz: list[Frequency] = Field(
        min_length=1,
        max_length=MAX_FREQUENCIES,
        description=f"Frequencies [Hz], each > 0 Hz and ≤ 1e+05 Hz; 1 to {MAX_FREQUENCIES}.",
    )


class WeightingResponse(ApiModel):
    """Answer of ``POST /api/v1/comfort/weighting``."""

    frequency_hz: list[float] = Field(description="The requested frequencies [Hz].")
    gain: list[float] = curve("Weighting magnitude |W(j2πf)|", "-")


class JanewayRequest(ApiModel):
    """Body of ``POST /api/v1/comfort/janeway``."""

    model_config = ConfigDict(json_schema_extra={"examples": [{"frequency_hz": [1.0, 6.0, 20.0]}]})

    frequency_hz: list[Frequency] = Field(
        min_length=1,
        max_length=MAX_FREQUENCIES,
        description="Frequencies [Hz], each > 0 Hz; the criterion covers 1–60 Hz (outside, the "
        "end laws are extrapolated and flagged by within_range).",
    )


class JanewayResponse(ApiModel):
    """Answer of ``POST /api/v1/comfort/janeway`` (SAE J6a; Wong Fig 7.1)."""

    frequency_hz: list[float] = Field(description="The requested frequencies [Hz].")
    max_amplitude_m: list[float] = curve("Largest comfortable displacement amplitude", "m")
    max_acceleration_m_s2: list[float] = curve(
        "The same limit as an acceleration amplitude", "m/s²"
    )
    max_acceleration_rms_m_s2: list[float] = curve(
        "The r.m.s. of that sinusoid, max_acceleration_m_s2/√2 (to set beside a band's r.m.s.)",
        "m/s²",
    )
    criterion: list[Criterion] = Field(
        description="Which law applies: jerk 12.6 m/s³ (1–6 Hz), acceleration 0.33 m/s² "
        "(6–20 Hz), velocity 2.7 mm/s (20–60 Hz)."
    )
    within_range: list[bool] = Field(description="True where 1 ≤ f ≤ 60 Hz.")


class Iso2631BoundariesRequest(ApiModel):
    """Body of ``POST /api/v1/comfort/iso2631-boundaries`` (ISO 2631:1978, vertical a_z)."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [{"frequency_hz": [1.0, 4.0, 8.0, 16.0], "exposure_time_h": 8.0}]
        }
    )

    frequency_hz: list[Annotated[float, Field(strict=True, ge=1.0, le=80.0)]] = Field(
        min_length=1,
        max_length=MAX_FREQUENCIES,
        description="Frequencies [Hz], each ≥ 1 Hz and ≤ 80 Hz (the standard's range).",
    )
    exposure_time_h: float = quantity(
        "Daily exposure time (1 min = 0.01667 h to 24 h)", "h", ge=1.0 / 60.0, le=24.0
    )


class Iso2631BoundariesResponse(ApiModel):
    """Answer of ``POST /api/v1/comfort/iso2631-boundaries``."""

    frequency_hz: list[float] = Field(description="The requested frequencies [Hz].")
    fatigue_decreased_proficiency_m_s2: list[float] = curve(
        "Fatigue-decreased proficiency boundary (r.m.s.)", "m/s²"
    )
    exposure_limit_m_s2: list[float] = curve("Exposure limit, 2 × FDP (+6 dB)", "m/s²")
    reduced_comfort_m_s2: list[float] = curve("Reduced comfort, FDP / 3.15 (−10 dB)", "m/s²")


class EvaluateRequest(ApiModel):
    """Body of ``POST /api/v1/comfort/evaluate``: a vertical seat acceleration record."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {"sample_rate_hz": 100.0, "acceleration_m_s2": [0.0, 0.3, 0.5, 0.3, 0.0, -0.3]}
            ]
        }
    )

    sample_rate_hz: float = quantity(
        "Sample rate fs. Wk/Wd and the absorbed-power filter are applied with their exact analog "
        "responses (in the frequency domain), so they hold up to fs/2.5: 20 Hz at 50 Hz; all of "
        "ISO 2631-1's 0.5–80 Hz needs fs ≥ 200 Hz",
        "Hz",
        ge=50.0,
        le=1e5,
    )
    acceleration_m_s2: list[Acceleration] = Field(
        min_length=1,
        max_length=MAX_TIME_HISTORY_SAMPLES,
        description=f"Vertical acceleration samples [m/s²], finite, 1 to "
        f"{MAX_TIME_HISTORY_SAMPLES}.",
    )
    weighting: Literal["Wk", "Wd"] = Field(
        default="Wk", description='Weighting of a_w, VDV and crest factor. Default "Wk".'
    )


class EvaluateResponse(ApiModel):
    """Answer of ``POST /api/v1/comfort/evaluate``."""

    weighted_rms_m_s2: float = Field(description="Weighted r.m.s. acceleration a_w [m/s²].")
    comfort: ComfortWords = Field(description="ISO 2631-1 Annex C words for a_w.")
    vdv_m_s1_75: float = Field(description="Vibration dose value [m/s^1.75].")
    crest_factor: float | None = Field(
        description="max|a_w| / a_w [-]; null for an all-zero record."
    )
    absorbed_power_w: float = Field(description="Absorbed power (Pradko & Lee) [W].")
