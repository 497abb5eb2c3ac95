"""``GET /api/v1/presets``: the named vehicles of :mod:`olley.vehicles`, as the shared schema.

The vehicles, their values and the source of every value are built in :mod:`olley.vehicles` as
the physics core's objects; this module only converts each one to
:class:`olley_shared.schemas.presets.Preset` with the conversions of
:mod:`olley.api.services.convert` (core -> schema, every number checked finite).
"""

from __future__ import annotations

from olley_shared.schemas.presets import Preset

from olley import vehicles
from olley.api.services import convert


def preset_of(item: vehicles.Preset) -> Preset:
    """The schema's preset of the core's: every model converted, the sources in their order."""
    return Preset(
        key=item.key,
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


def preset(key: str) -> Preset:
    """The preset with this ``key`` (e.g. ``"sedan"``); raises KeyError for an unknown key."""
    for item in PRESETS:
        if item.key == key:
            return item
    raise KeyError(key)
