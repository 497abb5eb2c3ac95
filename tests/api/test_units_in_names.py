"""Every numeric field of the OpenAPI schema, request or answer, and every numeric query
parameter, carries its unit in its name (``spring_rate_n_per_m``, ``body_acceleration_m_s2``), or
is in the documented lists of dimensionless names and names whose unit comes from their
context (:mod:`olley_shared.vocabulary`). A deprecated old name is exempt: its new name has the
unit. The renamed fields keep their old names, deprecated, with the same values."""

from __future__ import annotations

from typing import Any

import pytest
from olley.api.main import create_app
from olley_shared.vocabulary import (
    DIMENSIONLESS_NAMES,
    DIMENSIONLESS_SUFFIXES,
    RENAMED_FIELDS,
    UNIT_BY_CONTEXT,
    UNIT_SUFFIXES,
)

SPEC = create_app().openapi()


def _numeric(schema: Any) -> bool:
    """Whether a property's schema holds numbers: itself, its items, its values or a branch."""
    if not isinstance(schema, dict) or "$ref" in schema:
        return False
    if schema.get("type") in ("number", "integer"):
        return True
    if schema.get("type") == "array":
        return _numeric(schema.get("items"))
    branches = schema.get("anyOf", []) + schema.get("oneOf", [])
    return any(_numeric(b) for b in branches) or _numeric(schema.get("additionalProperties"))


def _numeric_names() -> dict[str, set[str]]:
    """Every numeric field's name, with where it stands (schema or operation)."""
    found: dict[str, set[str]] = {}
    for name, component in SPEC["components"]["schemas"].items():
        for field, schema in component.get("properties", {}).items():
            if _numeric(schema) and not schema.get("deprecated"):
                found.setdefault(field, set()).add(name)
    for path, operations in SPEC["paths"].items():
        for operation in operations.values():
            for parameter in operation.get("parameters", []):
                if _numeric(parameter.get("schema")):
                    found.setdefault(parameter["name"], set()).add(path)
    return found


def _named_well(name: str) -> bool:
    last = name.split(".")[-1]  # a sweep's per-axle figure, "front.lift_off_probability"
    return (
        any(last == unit or last.endswith(f"_{unit}") for unit in UNIT_SUFFIXES)
        or any(last.endswith(suffix) for suffix in DIMENSIONLESS_SUFFIXES)
        or last in DIMENSIONLESS_NAMES
        or last in UNIT_BY_CONTEXT
    )


def test_the_walk_sees_the_schemas_numbers() -> None:
    names = _numeric_names()
    assert len(names) > 150  # the whole API, requests and answers
    assert {"sprung_mass_kg", "body_acceleration_m_s2", "seed", "damping_ratio"} <= set(names)


def test_every_numeric_name_carries_its_unit_or_is_listed() -> None:
    names = _numeric_names()
    badly = {name: sorted(where)[:3] for name, where in names.items() if not _named_well(name)}
    assert not badly, badly


@pytest.mark.parametrize("name", ["body_acceleration", "spring_rate", "damping", "travel"])
def test_a_name_without_a_unit_is_caught(name: str) -> None:
    assert not _named_well(name)


def test_the_renamed_fields_keep_their_old_names_deprecated() -> None:
    schemas = SPEC["components"]["schemas"]
    seen = set()
    for component in schemas.values():
        properties = component.get("properties", {})
        for old, new in RENAMED_FIELDS.items():
            if old in properties:
                seen.add(old)
                assert properties[old].get("deprecated") is True, old
                assert new in properties and not properties[new].get("deprecated"), new
                assert _named_well(new)
    assert seen == set(RENAMED_FIELDS)
