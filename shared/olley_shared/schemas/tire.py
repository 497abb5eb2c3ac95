"""Tire and wheel non-uniformities (lecture "Wheels and tires")."""

from __future__ import annotations

from typing import Literal, Self

from pydantic import ConfigDict, Field, ValidationInfo, field_validator, model_validator

from olley_shared.schemas.common import ApiModel, quantity
from olley_shared.vocabulary import RunoutKind

MAX_HARMONICS = 32
"""Largest number of radial-force harmonics."""

RUNOUT_KIND_CHOICES = (
    '"free" for a free (dimensional) runout, F1 = 0.7 × runout × tire rate (lecture: "in '
    'practice it is only about 70%"), or "loaded" for a loaded radial runout, F1 = runout × tire '
    'rate (lecture: "simply multiplying by the radial spring rate")'
)
"""The two choices of ``radial_runout_kind`` and their rules, in plain words."""


class TireParameters(ApiModel):
    """One wheel's non-uniformities (what ``/tire/nonuniformity`` needs besides the speed and
    the mode frequencies; the tire part of ``/half-car/report``).

    Give the first radial-force harmonic either directly (``first_harmonic_force_n``) or as a
    radial runout with the tire rate (``radial_runout_m``, ``tire_rate_n_per_m``) and which
    runout it is (``radial_runout_kind``, required with a runout). The lecture ("Wheels and
    tires", Gillespie Fig 5.6) gives one rule for each:

    - ``"free"``: the free (dimensional) runout. "Intuitively the force variation could be
      expected to be the runout times the tire stiffness. In practice it is only about 70% of
      this magnitude": F1 = 0.7 × runout × tire rate.
    - ``"loaded"``: the loaded radial runout, which one can "transform to radial force variations
      by simply multiplying by the radial spring rate of the tire": F1 = runout × tire rate.
    """

    rolling_radius_m: float = quantity("Rolling radius R", "m", gt=0.0, le=5.0)
    imbalance_kg_m: float = quantity(
        "Static imbalance m·r (mass times radius)", "kg·m", default=0.0, ge=0.0, le=10.0
    )
    first_harmonic_force_n: float | None = quantity(
        "First-harmonic radial force variation F1", "N", default=None, ge=0.0, le=1e6
    )
    radial_runout_m: float | None = quantity(
        "Radial runout amplitude, free or loaded as radial_runout_kind says (with "
        "tire_rate_n_per_m)",
        "m",
        default=None,
        ge=0.0,
        le=0.1,
    )
    radial_runout_kind: RunoutKind | None = Field(
        default=None,
        validate_default=True,
        description='Which runout radial_runout_m is, required with it: "free", the free '
        '(dimensional) runout, F1 = 0.7 × runout × tire rate (lecture, Gillespie Fig 5.6: "in '
        'practice it is only about 70%"); "loaded", the loaded radial runout, F1 = runout × '
        'tire rate ("simply multiplying by the radial spring rate of the tire"). Null without '
        "a runout.",
    )
    tire_rate_n_per_m: float | None = quantity(
        "Tire radial rate (with radial_runout_m)", "N/m", default=None, gt=0.0, le=1e8
    )
    harmonics: int = Field(
        default=4,
        ge=1,
        le=MAX_HARMONICS,
        strict=True,
        description=f"Number of radial-force orders [-]; 1 to {MAX_HARMONICS}. Default 4.",
        json_schema_extra={"unit": "-"},
    )
    higher_harmonic_forces_n: list[float | None] = Field(
        default_factory=list,
        max_length=MAX_HARMONICS - 1,
        description="Forces of orders 2, 3, … given directly [N]; null or missing: 30 % below "
        "the previous order (lecture).",
    )

    @field_validator("radial_runout_kind")
    @classmethod
    def _kind_with_runout(cls, value: RunoutKind | None, info: ValidationInfo) -> RunoutKind | None:
        if "radial_runout_m" not in info.data:  # radial_runout_m is invalid: reported there
            return value
        runout = info.data["radial_runout_m"]
        if runout is not None and value is None:
            raise ValueError(
                f"is required with radial_runout_m; say which runout it is: {RUNOUT_KIND_CHOICES}"
            )
        if runout is None and value is not None:
            raise ValueError(
                "is given without radial_runout_m: it says which runout radial_runout_m is, so "
                "give radial_runout_m and tire_rate_n_per_m with it, or leave it out"
            )
        return value

    @model_validator(mode="after")
    def _one_source(self) -> Self:
        direct = self.first_harmonic_force_n is not None
        runout = self.radial_runout_m is not None or self.tire_rate_n_per_m is not None
        if direct == runout:
            raise ValueError(
                "give either first_harmonic_force_n, or radial_runout_m with tire_rate_n_per_m "
                "and radial_runout_kind"
            )
        if runout and (self.radial_runout_m is None or self.tire_rate_n_per_m is None):
            raise ValueError("radial_runout_m and tire_rate_n_per_m go together")
        if len(self.higher_harmonic_forces_n) > self.harmonics - 1:
            raise ValueError("higher_harmonic_forces_n has more entries than harmonics − 1")
        for value in self.higher_harmonic_forces_n:
            if value is not None and not 0.0 <= value <= 1e6:
                raise ValueError("higher_harmonic_forces_n must be ≥ 0 N and ≤ 1e+06 N")
        return self


class TireNonuniformityRequest(TireParameters):
    """Body of ``POST /api/v1/tire/nonuniformity``: one wheel's non-uniformities (see
    :class:`TireParameters`: the first harmonic directly, or a free or loaded runout with the
    tire rate) at a speed, with the mode frequencies of the critical-speed table."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "speed_m_s": 30.0,
                    "rolling_radius_m": 0.3,
                    "imbalance_kg_m": 0.004,
                    "radial_runout_m": 0.0005,
                    "radial_runout_kind": "free",
                    "tire_rate_n_per_m": 704000.0,
                    "harmonics": 4,
                    "body_frequency_hz": 1.044,
                    "wheel_hop_frequency_hz": 10.53,
                },
                {
                    "speed_m_s": 30.0,
                    "rolling_radius_m": 0.3,
                    "radial_runout_m": 0.0005,
                    "radial_runout_kind": "loaded",
                    "tire_rate_n_per_m": 704000.0,
                },
            ]
        }
    )

    speed_m_s: float = quantity("Vehicle speed V", "m/s", ge=0.0, le=200.0)
    body_frequency_hz: float | None = quantity(
        "Body frequency for the critical-speed table", "Hz", default=None, gt=0.0, le=1000.0
    )
    wheel_hop_frequency_hz: float | None = quantity(
        "Wheel-hop frequency for the critical-speed table", "Hz", default=None, gt=0.0, le=1000.0
    )


class ForceHarmonicOut(ApiModel):
    """One order of the radial force variation."""

    order: int = Field(description="Order k [-].")
    frequency_hz: float = Field(description="k × wheel rotation frequency [Hz].")
    force_n: float = Field(description="Amplitude [N].")


class CriticalSpeedOut(ApiModel):
    """A speed at which harmonic k meets a mode: V = 2πR f_mode / k."""

    order: int = Field(description="Order k [-].")
    mode: Literal["body", "wheel hop"] = Field(description="The mode excited.")
    mode_frequency_hz: float = Field(description="The mode's frequency [Hz].")
    speed_m_s: float = Field(description="Critical speed [m/s].")


class TireNonuniformityResponse(ApiModel):
    """Answer of ``POST /api/v1/tire/nonuniformity``."""

    wheel_rotation_hz: float = Field(description="V/(2πR) [Hz].")
    imbalance_force_n: float = Field(description="(m r) ω², ω = V/R [N].")
    harmonics: list[ForceHarmonicOut] = Field(description="Radial force harmonics, order 1 first.")
    critical_speeds: list[CriticalSpeedOut] = Field(
        description="Speeds at which a harmonic meets the body or wheel-hop frequency, by speed; "
        "empty without mode frequencies."
    )
