"""Error answers: every invalid request gets a 422 whose message names the field, unit and bound.

The body of every error is :class:`olley_shared.schemas.common.ErrorResponse`:
``{"detail": [pydantic-like items], "message": "body.vehicle.sprung_mass_kg: must be > 0 kg and
≤ 1e+06 kg (got -5)"}``. The unit and the bounds come from the schema: the handler walks the
route's body model along the error's ``loc`` to the field, reads its bounds (``gt``, ``ge``,
``lt``, ``le``) and its unit (the ``"unit"`` key that :func:`olley_shared.schemas.common.quantity`
puts in the JSON schema), and falls back to the unit in the field's name (``_kg``, ``_n_per_m``).

Handled here:

- :class:`fastapi.exceptions.RequestValidationError` (schema errors, malformed JSON) -> 422;
- :class:`olley.api.services.errors.InputError`, raised by a service for a problem the schema
  cannot see -> 422;
- :class:`ValueError` from the physics core -> 422 with the core's message;
- :class:`ArithmeticError` (a division by an underflowed zero, an overflow) and numpy's
  ``LinAlgError`` from the core, reachable only with extreme inputs such as a 5e-324 kg mass
  -> 422 saying the values are too extreme;
- FastAPI's 400 "error parsing the body" (e.g. a number with more than 4300 digits) -> 422.
"""

from __future__ import annotations

import math
import types
from collections.abc import Sequence
from inspect import isclass
from typing import Annotated, Any, Union, get_args, get_origin

import numpy as np
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.common import bounds_text
from pydantic import BaseModel, ValidationError
from pydantic.fields import FieldInfo
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from olley.api.services.errors import InputError, Loc

_UNIT_SUFFIXES = (
    # Longest first where one suffix ends another ("_kg_m" before "_m", "_m_s" before "_s").
    ("_n_s_per_m", "N·s/m"),
    ("_n_per_m", "N/m"),
    ("_m_s2_per_m", "(m/s²)/m"),
    ("_rad_per_m", "rad/m"),
    ("_cycles_per_m", "cycle/m"),
    ("_m_per_s2", "m/s²"),
    ("_per_s2", "1/s²"),
    ("_rad_s2", "rad/s²"),
    ("_m_s2", "m/s²"),
    ("_m_s1_75", "m/s^1.75"),
    ("_m2_s", "m²/Hz"),
    ("_m_s", "m/s"),
    ("_kg_m", "kg·m"),
    ("_kg", "kg"),
    ("_hz", "Hz"),
    ("_rad", "rad"),
    ("_deg", "deg"),
    ("_m3", "m³"),
    ("_m", "m"),
    ("_s", "s"),
    ("_h", "h"),
    ("_n", "N"),
    ("_w", "W"),
)
"""Unit of a field by the end of its name, for fields without a ``"unit"`` in their schema (list
items, such as ``acceleration_m_s2[3]``)."""

STUDY_VALUES_UNIT = "the unit of the chosen parameter (kg, N/m or N·s/m)"
"""The unit of the parameter study's ``values`` when the request names no known parameter."""


def _unwrap(annotation: Any) -> Any:
    """Strip ``Annotated`` and ``None`` from an annotation (``X | None`` -> ``X``)."""
    while True:
        origin = get_origin(annotation)
        if origin is Annotated:
            annotation = get_args(annotation)[0]
        elif origin in (Union, types.UnionType):
            members = [a for a in get_args(annotation) if a is not type(None)]
            if len(members) != 1:
                return annotation
            annotation = members[0]
        else:
            return annotation


def _union_member(annotation: Any, tag: str) -> Any:
    """The member of a discriminated union whose ``kind`` literal is ``tag``."""
    for member in get_args(annotation):
        member = _unwrap(member)
        if isclass(member) and issubclass(member, BaseModel):
            kind = member.model_fields.get("kind")
            if kind is not None and tag in get_args(kind.annotation):
                return member
    return None


def _union_tags(annotation: Any) -> list[str]:
    """The ``kind`` literals of a discriminated union's members, in order."""
    tags: list[str] = []
    for member in get_args(_unwrap(annotation)):
        member = _unwrap(member)
        if isclass(member) and issubclass(member, BaseModel) and "kind" in member.model_fields:
            tags.extend(str(tag) for tag in get_args(member.model_fields["kind"].annotation))
    return tags


def field_at(model: Any, loc: Loc) -> FieldInfo | None:
    """The schema field that ``loc`` (without its leading ``"body"``) points at, if any.

    List indices are skipped (the list's field is returned); a discriminated union's tag in the
    path (``("road", "bump", "height_m")``) selects its member.
    """
    current: Any = model
    info: FieldInfo | None = None
    for part in loc:
        current = _unwrap(current)
        if isinstance(part, int):
            args = get_args(current)
            current = args[0] if args else None
            continue
        if isclass(current) and issubclass(current, BaseModel):
            field = current.model_fields.get(part)
            if field is None:
                return None
            info, current = field, field.annotation
            continue
        member = _union_member(current, part)
        if member is None:
            return None
        current = member
    return info


def _unit(info: FieldInfo | None, name: str, body: Any = None) -> str:
    extra = info.json_schema_extra if info is not None else None
    if isinstance(extra, dict) and isinstance(extra.get("unit"), str):
        return str(extra["unit"])
    if name == "values":  # the parameter study: the unit of the chosen parameter
        parameter = body.get("parameter") if isinstance(body, dict) else None
        unit = _unit(None, parameter) if isinstance(parameter, str) else ""
        return unit if unit else STUDY_VALUES_UNIT
    for suffix, unit in _UNIT_SUFFIXES:
        if name.endswith(suffix):
            return unit
    return ""


def _bounds(info: FieldInfo | None, unit: str) -> str:
    if info is None:
        return ""
    limits: dict[str, float] = {}
    for item in info.metadata:
        for key in ("gt", "ge", "lt", "le"):
            value = getattr(item, key, None)
            if isinstance(value, int | float):
                limits[key] = float(value)
    return bounds_text(unit=unit, **limits)


def _got(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isnan(value):
            return "NaN"
        if math.isinf(value):
            return "Infinity" if value > 0 else "-Infinity"
        return f"{value:g}"
    if isinstance(value, int):
        text = str(value) if abs(value) < 10**30 else f"an integer of {len(str(value))} digits"
        return text
    if isinstance(value, str):
        return repr(value if len(value) <= 40 else value[:37] + "...")
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "an object"
    if value is None:
        return "null"
    return type(value).__name__


def loc_text(loc: Loc) -> str:
    """``("body", "values", 3)`` -> ``"body.values[3]"``."""
    text = ""
    for part in loc:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += f".{part}" if text else str(part)
    return text or "body"


_TYPE_ERRORS = {
    "float_type",
    "float_parsing",
    "int_type",
    "int_parsing",
    "int_from_float",
    "finite_number",
    "bool_type",
    "string_type",
}


def _values(count: int, unit: str) -> str:
    noun = "value" if count == 1 else "values"
    return f"{count} {noun}" + (f" in {unit}" if unit and unit != "-" else "")


def describe(error: dict[str, Any], model: Any, body: Any = None) -> str:
    """One human sentence for one pydantic error: the field path, its unit and its bound.

    ``body`` is the parsed request body, if any: the parameter study's ``values`` take the unit
    of its ``parameter``.
    """
    loc: Loc = tuple(error.get("loc", ()))
    kind = str(error.get("type", ""))
    where = loc_text(loc)
    if kind == "json_invalid":
        reason = (error.get("ctx") or {}).get("error", "invalid JSON")
        return f"body: malformed JSON ({reason}) at character {loc[-1] if loc else 0}"
    path = [part for part in loc[1:]] if loc and loc[0] == "body" else list(loc)
    info = field_at(model, path) if model is not None else None
    names = [part for part in path if isinstance(part, str)]
    name = names[-1] if names else ""
    unit = _unit(info, name, body)
    bounds = _bounds(info, unit)
    got = f" (got {_got(error.get('input'))})"
    in_unit = f" in {unit}" if unit and unit != "-" else ""
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        if not bounds:
            ctx = error.get("ctx") or {}
            op = {"gt": ">", "ge": "≥", "lt": "<", "le": "≤"}
            bounds = " and ".join(f"{op[k]} {v:g} {unit}".rstrip() for k, v in ctx.items())
        return f"{where}: must be {bounds}{got}"
    if kind == "missing":
        description = info.description if info is not None and info.description else ""
        alternative = (
            '; or give "preset", the key of a car of GET /api/v1/presets'
            if tuple(loc)[-1:] == ("vehicle",)
            else ""
        )
        return f"{where}: is required" + (f" ({description})" if description else "") + alternative
    if kind in _TYPE_ERRORS:
        what = "an integer" if kind.startswith("int") else "a finite number"
        return f"{where}: must be {what}{in_unit}" + (f", {bounds}" if bounds else "") + got
    if kind in ("too_short", "too_long"):
        ctx = error.get("ctx") or {}
        limit = ctx.get("min_length" if kind == "too_short" else "max_length")
        actual = ctx.get("actual_length")
        if isinstance(limit, int):
            least = "at least" if kind == "too_short" else "at most"
            got_count = f" (got {actual})" if isinstance(actual, int) else ""
            return f"{where}: must hold {least} {_values(limit, unit)}{got_count}"
    if kind == "union_tag_not_found":
        tags = _union_tags(info.annotation if info is not None else None)
        choices = ", ".join(f'"{tag}"' for tag in tags) or "see /docs"
        return f'{where}: needs a "kind" field, one of {choices}'
    if kind == "extra_forbidden":
        return f"{where}: is not a known field (a typo?)"
    if kind in ("model_attributes_type", "model_type", "dict_type"):
        if isinstance(error.get("input"), bytes):
            return f"{where}: must be a JSON object sent with Content-Type: application/json"
        return f"{where}: must be a JSON object{got}"
    message = str(error.get("msg", "invalid value"))
    message = message.removeprefix("Value error, ")
    if message.startswith("Input should be"):
        message = "must be" + message.removeprefix("Input should be")
    elif message.startswith("Input"):
        message = message[0].lower() + message[1:]
    # A check across fields (a model validator) gets the whole object as its input: its message
    # names the fields and values, "(got an object)" would add nothing.
    if "(got" in message or isinstance(error.get("input"), dict):
        return f"{where}: {message}"
    return f"{where}: {message}{got}"


def _json_safe(value: Any) -> Any:
    if value is None or isinstance(value, bool | str):
        return value if not isinstance(value, str) or len(value) <= 200 else value[:200] + "..."
    if isinstance(value, int):
        return value if abs(value) < 2**63 else str(value)[:40]
    if isinstance(value, float):
        return value if math.isfinite(value) else _got(value)
    return None


def error_item(error: dict[str, Any], message: str) -> dict[str, Any]:
    """A JSON-safe pydantic-like item (type, loc, msg, input, ctx) with our message as msg."""
    item: dict[str, Any] = {
        "type": str(error.get("type", "value_error")),
        "loc": [part if isinstance(part, int) else str(part) for part in error.get("loc", ())],
        "msg": message.split(": ", 1)[-1],
        "input": _json_safe(error.get("input")),
    }
    ctx = error.get("ctx")
    if isinstance(ctx, dict):
        item["ctx"] = {
            str(k): str(v) if _json_safe(v) is None and v is not None else _json_safe(v)
            for k, v in ctx.items()
        }
    return item


def _legacy_loc(model: Any, body: Any) -> Any:
    """For a body in the deprecated shape (the car's fields at the top level, which the model
    moves into ``vehicle``), the function that gives an error the location the client wrote:
    ``body.sprung_mass_kg``, not ``body.vehicle.sprung_mass_kg``; else None."""
    if not (isclass(model) and issubclass(model, CarRequest) and model.LEGACY_FIELDS):
        return None
    if not isinstance(body, dict) or "vehicle" in body or not model.LEGACY_FIELDS & set(body):
        return None

    def loc(where: Sequence[str | int]) -> tuple[str | int, ...]:
        where = tuple(where)
        return (where[0], *where[2:]) if where[:2] == ("body", "vehicle") else where

    return loc


def error_response(
    errors: Sequence[dict[str, Any]], model: Any, status_code: int = 422, body: Any = None
) -> JSONResponse:
    """The :class:`~olley_shared.schemas.common.ErrorResponse` of these pydantic-like errors."""
    messages = [describe(error, model, body) for error in errors]
    legacy = _legacy_loc(model, body)
    if legacy is not None:
        renamed = [{**error, "loc": legacy(error["loc"])} for error in errors]
        messages = [
            m.replace(loc_text(e["loc"]), loc_text(r["loc"]), 1)
            for m, e, r in zip(messages, errors, renamed, strict=True)
        ]
        errors = renamed
    return JSONResponse(
        status_code=status_code,
        content={
            "detail": [error_item(e, m) for e, m in zip(errors, messages, strict=True)],
            "message": "; ".join(messages) or "invalid request",
        },
    )


def _body_model(request: Request) -> Any:
    route = request.scope.get("route")
    body_field = getattr(route, "body_field", None)
    field_info = getattr(body_field, "field_info", None)
    return getattr(field_info, "annotation", None)


async def _validation_error(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    return error_response(list(exc.errors()), _body_model(request), body=exc.body)


async def _input_error(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, InputError)
    error = {"type": exc.error_type, "loc": exc.loc, "msg": exc.message}
    return JSONResponse(
        status_code=422,
        content={
            "detail": [error_item(error, exc.message)],
            "message": f"{loc_text(exc.loc)}: {exc.message}",
        },
    )


async def _value_error(request: Request, exc: Exception) -> JSONResponse:
    if isinstance(exc, ValidationError):
        errors: list[dict[str, Any]] = []
        for raw in exc.errors():
            error: dict[str, Any] = dict(raw)
            error["loc"] = ("body", *raw["loc"])
            errors.append(error)
        return error_response(errors, _body_model(request))
    message = str(exc) or type(exc).__name__
    item = {"type": "value_error", "loc": ("body",), "msg": message}
    return JSONResponse(
        status_code=422,
        content={"detail": [error_item(item, message)], "message": f"body: {message}"},
    )


async def _arithmetic_error(request: Request, exc: Exception) -> JSONResponse:
    message = (
        "the computation failed for these extreme values "
        f"({type(exc).__name__}: {exc}); use less extreme values"
    )
    item = {"type": "value_error", "loc": ("body",), "msg": message}
    return JSONResponse(
        status_code=422,
        content={"detail": [error_item(item, message)], "message": f"body: {message}"},
    )


async def _http_error(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, StarletteHTTPException)
    if exc.status_code == 400 and "parsing the body" in str(exc.detail):
        error = {"type": "json_invalid", "loc": ("body",), "msg": "body: malformed JSON"}
        message = "body: malformed or unparsable JSON (e.g. a number with too many digits)"
        return JSONResponse(
            status_code=422,
            content={"detail": [error_item(error, message)], "message": message},
        )
    message = str(exc.detail)
    headers = dict(exc.headers or {})
    if exc.status_code == 405:  # every method of the path, not only the first route's
        headers["Allow"] = ", ".join(_allowed_methods(request))
    return JSONResponse(
        status_code=exc.status_code,
        content={
            "detail": [{"type": "http_error", "loc": [], "msg": message, "input": None}],
            "message": message,
        },
        headers=headers,
    )


def _allowed_methods(request: Request) -> list[str]:
    """The methods of every route whose path matches the request's (Starlette's 405 names only
    the first route's, and ``GET`` and ``DELETE /jobs/{id}`` are two routes)."""
    methods: set[str] = set()
    for route in request.app.routes:
        match, _ = route.matches({**request.scope, "method": "__none__"})
        if match != Match.NONE:
            methods.update(getattr(route, "methods", None) or ())
    return sorted(methods)


def install_error_handlers(app: FastAPI) -> None:
    """Register Olley's error handlers on ``app`` (see the module docstring)."""
    app.add_exception_handler(RequestValidationError, _validation_error)
    app.add_exception_handler(InputError, _input_error)
    app.add_exception_handler(ValueError, _value_error)
    app.add_exception_handler(ArithmeticError, _arithmetic_error)
    app.add_exception_handler(np.linalg.LinAlgError, _arithmetic_error)
    app.add_exception_handler(StarletteHTTPException, _http_error)
