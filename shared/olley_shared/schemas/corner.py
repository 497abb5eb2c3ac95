"""The nonlinear corner of any car: damper curves, stops, motion ratio, tire lift-off, and the
readouts of a corner's run (its damper-velocity histogram)."""

from __future__ import annotations

from typing import Annotated, Any, Literal, Self

from pydantic import Field, model_validator

from olley_shared.damper_rules import MAX_TABLE_POINTS, table_problem
from olley_shared.schemas.common import ApiModel, quantity


class TableDamperIn(ApiModel):
    """A damper's force against its velocity, from a dyno table: linear between the points,
    extended along the end segments' slopes."""

    kind: Literal["table"] = Field(description='"table".')
    velocity_m_s: list[Annotated[float, Field(strict=True, ge=-100.0, le=100.0)]] = Field(
        min_length=2,
        max_length=MAX_TABLE_POINTS,
        description="Damper velocities [m/s], strictly increasing, extension (rebound) "
        f"positive, one of them 0; 2 to {MAX_TABLE_POINTS} points, each in [−100, 100] m/s.",
    )
    force_n: list[Annotated[float, Field(strict=True, ge=-1e7, le=1e7)]] = Field(
        min_length=2,
        max_length=MAX_TABLE_POINTS,
        description="The forces at those velocities [N], non-decreasing, positive resisting "
        "extension, 0 at v = 0; each in [−1e7, 1e7] N.",
    )

    @model_validator(mode="after")
    def _a_damper(self) -> Self:
        problem = table_problem(self.velocity_m_s, self.force_n)
        if problem is not None:
            raise ValueError(problem)
        return self


class DigressiveDamperIn(ApiModel):
    """A damper of two slopes on each side: F = c_low |v| up to the knee, then
    c_low·knee + c_high (|v| − knee), with the sign of v."""

    kind: Literal["digressive"] = Field(description='"digressive".')
    compression_n_s_per_m: list[Annotated[float, Field(strict=True, ge=0.0, le=1e8)]] = Field(
        min_length=2, max_length=2, description="[c_low, c_high] in compression [N·s/m], ≥ 0."
    )
    rebound_n_s_per_m: list[Annotated[float, Field(strict=True, ge=0.0, le=1e8)]] = Field(
        min_length=2, max_length=2, description="[c_low, c_high] in rebound [N·s/m], ≥ 0."
    )
    compression_knee_m_s: float = quantity("Compression knee velocity", "m/s", gt=0.0, le=10.0)
    rebound_knee_m_s: float = quantity("Rebound knee velocity", "m/s", gt=0.0, le=10.0)


class PresetDamperIn(ApiModel):
    """A damper of ``GET /api/v1/presets`` (its ``dampers``), by key."""

    kind: Literal["preset"] = Field(description='"preset".')
    key: str = Field(
        min_length=1, max_length=100, description='The damper\'s key, e.g. "hmmwv-front-shock".'
    )


DamperIn = Annotated[
    TableDamperIn | DigressiveDamperIn | PresetDamperIn, Field(discriminator="kind")
]
"""A damper curve, chosen by its ``kind``."""


class BumpStopIn(ApiModel):
    """A bump stop: with δ = r (z_u − z_s) − gap > 0 it pushes apart with k δ + k₃ δ³."""

    gap_m: float = quantity("Free travel before contact, at the stop", "m", ge=0.0, le=1.0)
    rate_n_per_m: float = quantity("Rate k", "N/m", ge=0.0, le=1e9)
    cubic_rate_n_per_m3: float = quantity("Cubic rate k₃", "N/m³", default=0.0, ge=0.0, le=1e13)


class ReboundStopIn(ApiModel):
    """A rebound stop: with δ = r (z_s − z_u) − gap > 0 it pulls together with k δ."""

    gap_m: float = quantity("Free extension before contact, at the stop", "m", ge=0.0, le=1.0)
    rate_n_per_m: float = quantity("Rate k", "N/m", ge=0.0, le=1e9)


class NonlinearIn(ApiModel):
    """The nonlinear parts of one corner. Positions from static equilibrium, up positive; the
    extension x = z_s − z_u is positive in extension."""

    motion_ratio: float = quantity(
        "Motion ratio r: damper and stop travel per unit of wheel travel (the damper sees "
        "r ẋ and acts at the wheel as r F)",
        "-",
        default=1.0,
        gt=0.0,
        le=3.0,
    )
    damper: DamperIn | None = Field(
        default=None,
        description="The damper curve, at the damper; it replaces damping_n_s_per_m. Default "
        "null: the linear damping_n_s_per_m, at the wheel.",
    )
    bump_stop: BumpStopIn | None = Field(default=None, description="Default null: none.")
    rebound_stop: ReboundStopIn | None = Field(default=None, description="Default null: none.")
    tire_lift_off: bool = Field(
        default=True,
        description="The tire leaves the road (total load max(0, W + k_t (z_r − z_u) + c_t "
        "(ż_r − ż_u))) instead of pulling it down, as the linear tire does. Default true.",
    )


class DamperVelocityHistogram(ApiModel):
    """The share of time the damper spends in each velocity bin."""

    edges_m_s: list[float] = Field(
        description="The bins' edges [m/s], symmetric about 0 (compression below, rebound above)."
    )
    time_fraction: list[float] = Field(description="Share of the samples in each bin [-]; sum 1.")


def corner_fields(prefix: str) -> dict[str, Any]:
    """The per-corner answer fields of a nonlinear simulation, each with the corner's prefix
    (``front_``, ``rear_left_``...), for ``pydantic.create_model``: null for a linear run."""
    where = prefix.rstrip("_").replace("_", " ")

    def optional(kind: Any, text: str) -> tuple[Any, Any]:
        return (kind | None, Field(default=None, description=f"{text} ({where}); null for the "
                                   "linear car."))  # fmt: skip

    return {
        f"{prefix}damper_velocity_m_s": optional(list[float], "Damper velocity r ẋ [m/s]"),
        f"{prefix}damper_force_n": optional(list[float], "Damper force, at the damper [N]"),
        f"{prefix}bump_stop_force_n": optional(list[float], "Bump-stop force, at the stop [N]"),
        f"{prefix}rebound_stop_force_n": optional(list[float], "Rebound-stop force [N]"),
        f"{prefix}in_contact": optional(list[bool], "The total tire load W + F is positive"),
        f"{prefix}airborne_time_s": optional(float, "Samples airborne × time_step_s [s]"),
        f"{prefix}bump_stop_contact_time_s": optional(float, "Time on the bump stop [s]"),
        f"{prefix}rebound_stop_contact_time_s": optional(float, "Time on the rebound stop [s]"),
        f"{prefix}damper_energy_j": optional(float, "∫ F v dt at one corner's damper [J]"),
        f"{prefix}damper_velocity_histogram": optional(
            DamperVelocityHistogram, "The damper velocity's histogram"
        ),
    }
