"""Named vehicles (``GET /api/v1/presets``): quarter-car, pitch-bounce and half-car parameters."""

from __future__ import annotations

from pydantic import Field

from olley_shared.schemas.car_input import PresetModel
from olley_shared.schemas.common import ApiModel, quantity
from olley_shared.schemas.corner import TableDamperIn
from olley_shared.schemas.full_car import FullCarVehicle
from olley_shared.schemas.half_car import HalfCarVehicle
from olley_shared.schemas.pitch_bounce import PitchBounceVehicle
from olley_shared.schemas.quarter_car import QuarterCarVehicle


class Preset(ApiModel):
    """A named vehicle with every model's parameters and the source of every value."""

    key: str = Field(description='Stable identifier, e.g. "lecture-pitch-bounce".')
    aliases: list[str] = Field(
        default_factory=list,
        description='Other keys that say what the preset is, e.g. "lecture-half-car"; a request '
        'may give any of them as "preset".',
    )
    models: list[PresetModel] = Field(
        default_factory=list,
        description='The car models the preset fills: "quarter_car", "half_car", "pitch_bounce" '
        'and, where it has roll data, "full_car"; a request takes the preset\'s car of its own '
        "model.",
    )
    name: str = Field(description="Human name.")
    description: str = Field(description="What the vehicle is and where it comes from.")
    quarter_car: QuarterCarVehicle = Field(
        description="Quarter car: one front corner (half the front axle, its share of the body)."
    )
    half_car: HalfCarVehicle = Field(description="Half car: the body on its two axles.")
    pitch_bounce: PitchBounceVehicle = Field(
        description="Pitch-bounce model: the body on the axles' ride rates (spring and tire in "
        "series)."
    )
    full_car: FullCarVehicle | None = Field(
        default=None,
        description="Full car with roll (per-wheel values, tracks, roll inertia, anti-roll bars); "
        "null for the lecture's examples, which give no roll data.",
    )
    roll_frequency_hz: float | None = quantity(
        "Roll natural frequency where known (for Olley's rule 4), else null",
        "Hz",
        default=None,
        gt=0.0,
        le=100.0,
    )
    sources: dict[str, str] = Field(
        description="Source of, or assumption behind, every value, keyed by its path, e.g. "
        '"half_car.front.spring_rate_n_per_m".'
    )


class DamperPresetOut(ApiModel):
    """A real damper's curve, with its source: a request names it as
    ``{"kind": "preset", "key": ...}``."""

    key: str = Field(description='Stable identifier, e.g. "hmmwv-front-shock".')
    name: str = Field(description="Human name.")
    description: str = Field(description="What the damper is.")
    damper: TableDamperIn = Field(description="Its force–velocity table, at the damper.")
    source: str = Field(description="Where the table comes from.")


class PresetsResponse(ApiModel):
    """Answer of ``GET /api/v1/presets``."""

    presets: list[Preset] = Field(description="The named vehicles.")
    dampers: list[DamperPresetOut] = Field(
        description="Real dampers as tables, for a nonlinear corner's damper."
    )
