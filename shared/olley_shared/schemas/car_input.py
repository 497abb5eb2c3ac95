"""How a request names its car: ``vehicle`` (the car's fields), or ``preset`` (a preset's key).

Every request about a car derives from :class:`CarRequest`: it holds the car in ``vehicle``, and
a client may send ``"preset": "<key>"`` instead (a key or an alias of ``GET /api/v1/presets``):
exactly one of the two. The preset is looked up before the fields are validated, so the model
always holds a ``vehicle`` and the code behind it never sees the key. The lookup is the API's
(:func:`register_preset_resolver`): these schemas hold no vehicle data.

The modes and equivalents operations once took the car's fields at the top level; a model with
``LEGACY_FIELDS`` still accepts that shape, moves the fields into ``vehicle``, and documents them
as deprecated.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, ClassVar, Literal

from pydantic import BaseModel, GetJsonSchemaHandler, model_validator
from pydantic.json_schema import JsonSchemaValue
from pydantic_core import CoreSchema

from olley_shared.schemas.common import ApiModel

PresetModel = Literal["quarter_car", "half_car", "pitch_bounce", "full_car"]
"""The car models a preset can fill, by the name of its field in ``GET /api/v1/presets``."""

PresetResolver = Callable[[str, PresetModel], dict[str, Any]]
"""(key or alias, model) -> the preset's car of that model as JSON; ValueError, whose message
lists the keys or the models the preset has, when there is none."""

_RESOLVERS: list[PresetResolver] = []


def register_preset_resolver(resolver: PresetResolver) -> None:
    """Install the function that turns a preset's key into its car (the API's presets)."""
    _RESOLVERS[:] = [resolver]


PRESET_DESCRIPTION = (
    "Instead of vehicle: the key (or an alias) of a preset of GET /api/v1/presets, e.g. "
    '"lecture-half-car" or "sedan"; exactly one of vehicle and preset.'
)


def _car_of(data: dict[str, Any], model: PresetModel, legacy: frozenset[str]) -> dict[str, Any]:
    if "preset" in data and data["preset"] is None:  # null, as a client sends an unset key
        data = {key: value for key, value in data.items() if key != "preset"}
    top_level = {key: data[key] for key in legacy if key in data}
    given = [
        name
        for name, present in (
            ("vehicle", "vehicle" in data),
            ("preset", "preset" in data),
            ("the car's fields at the top level", bool(top_level)),
        )
        if present
    ]
    if len(given) > 1:
        raise ValueError(f"give the car once: {' and '.join(given)} are both given")
    if not given:
        return data  # "vehicle" is required: the error names it, and the API's adds preset
    rest = {key: value for key, value in data.items() if key not in top_level and key != "preset"}
    if top_level:
        return {**rest, "vehicle": top_level}
    if "preset" in data:
        key = data["preset"]
        if not isinstance(key, str):
            raise ValueError("preset must be a string: a key of GET /api/v1/presets")
        if not _RESOLVERS:
            raise ValueError("a preset is resolved by the Olley API; give vehicle here")
        return {**rest, "vehicle": _RESOLVERS[0](key, model)}
    return data


class CarRequest(ApiModel):
    """A request about one car: ``vehicle``, or ``preset`` in its place (see the module)."""

    PRESET_MODEL: ClassVar[PresetModel]
    """Which car of a preset the request takes."""
    LEGACY_FIELDS: ClassVar[frozenset[str]] = frozenset()
    """The car's fields that the old shape put at the top level (none for most requests)."""

    @model_validator(mode="before")
    @classmethod
    def _resolve_car(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        return _car_of(data, cls.PRESET_MODEL, cls.LEGACY_FIELDS)

    @classmethod
    def __get_pydantic_json_schema__(
        cls, core_schema: CoreSchema, handler: GetJsonSchemaHandler
    ) -> JsonSchemaValue:
        schema = handler.resolve_ref_schema(handler(core_schema))
        properties = schema.setdefault("properties", {})
        properties["preset"] = {
            "anyOf": [{"type": "string"}, {"type": "null"}],
            "title": "Preset",
            "description": PRESET_DESCRIPTION,
        }
        schema["required"] = [name for name in schema.get("required", []) if name != "vehicle"]
        if not schema["required"]:
            del schema["required"]
        if cls.LEGACY_FIELDS:
            vehicle = cls.model_fields["vehicle"].annotation
            assert isinstance(vehicle, type) and issubclass(vehicle, BaseModel)
            car = handler.resolve_ref_schema(handler(vehicle.__pydantic_core_schema__))
            for name in sorted(cls.LEGACY_FIELDS):
                old = dict(car["properties"][name])
                old["deprecated"] = True
                old["description"] = (
                    f"Deprecated: the car's {name} at the top level, as this operation once took "
                    "it; send the car in vehicle (or preset) instead. "
                    + str(old.get("description", ""))
                ).strip()
                properties[name] = old
        return schema
