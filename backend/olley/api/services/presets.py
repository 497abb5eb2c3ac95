"""``GET /api/v1/presets``: the named vehicles of :mod:`olley.vehicles`, as the shared schema.

The vehicles, their values and the source of every value are built in :mod:`olley.vehicles` as
the physics core's objects; this module only converts each one to
:class:`olley_shared.schemas.presets.Preset` with the conversions of
:mod:`olley.api.services.convert` (core -> schema, every number checked finite).
"""

from __future__ import annotations

from typing import Any, cast

from olley_shared.schemas.car_input import PresetModel, register_preset_resolver
from olley_shared.schemas.corner import TableDamperIn
from olley_shared.schemas.presets import DamperPresetOut, Preset, PresetsResponse

from olley import vehicles
from olley.api.services import convert


def preset_of(item: vehicles.Preset) -> Preset:
    """The schema's preset of the core's: every model converted, the sources in their order."""
    return Preset(
        key=item.key,
        aliases=list(item.aliases),
        models=cast(list[PresetModel], list(item.models)),
        name=item.name,
        description=item.description,
        quarter_car=convert.quarter_car_vehicle(item.quarter_car),
        half_car=convert.half_car_vehicle(item.half_car),
        pitch_bounce=convert.pitch_bounce_vehicle_out(item.pitch_bounce),
        full_car=None if item.full_car is None else convert.full_car_vehicle(item.full_car),
        roll_frequency_hz=item.roll_frequency_hz,
        sources=dict(item.sources),
    )


PRESETS: tuple[Preset, ...] = tuple(preset_of(item) for item in vehicles.PRESETS)
"""Every preset, the lecture's examples first."""

DAMPERS: tuple[DamperPresetOut, ...] = tuple(
    DamperPresetOut(
        key=item.key,
        name=item.name,
        description=item.description,
        damper=TableDamperIn(
            kind="table",
            velocity_m_s=list(item.damper.velocity_m_s),
            force_n=list(item.damper.force_n),
        ),
        source=item.source,
    )
    for item in vehicles.DAMPERS
)
"""Every damper preset."""


def presets() -> PresetsResponse:
    """``GET /presets``: the vehicles and the dampers."""
    return PresetsResponse(presets=list(PRESETS), dampers=list(DAMPERS))


def preset(key: str) -> Preset:
    """The preset with this key or alias (e.g. ``"sedan"``); raises KeyError for another."""
    for item in PRESETS:
        if key == item.key or key in item.aliases:
            return item
    raise KeyError(key)


def _names(item: Preset) -> str:
    return item.key + (f" (or {', '.join(item.aliases)})" if item.aliases else "")


def car_of(key: str, model: PresetModel) -> dict[str, Any]:
    """The car of a model of the preset with this key or alias, as the request's ``vehicle``;
    ValueError that lists the keys, or the models the preset has (a 422 naming ``preset``)."""
    try:
        found = preset(key)
    except KeyError:
        keys = "; ".join(_names(item) for item in PRESETS)
        raise ValueError(f"preset {key!r} is not a preset; the presets are: {keys}") from None
    car = getattr(found, model)
    if car is None:
        raise ValueError(f"preset {key!r} has no {model} model; it has {', '.join(found.models)}")
    data: dict[str, Any] = car.model_dump()
    return data


register_preset_resolver(car_of)
