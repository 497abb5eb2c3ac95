"""Answer formats: fast JSON and CSV, chosen by the request's ``Accept`` header.

Every curve endpoint answers JSON by default and CSV (a header line, then one row per grid point)
when the request's ``Accept`` header prefers ``text/csv``. A route builds its response model and
hands it to :func:`curve_response`:

.. code-block:: python

    @router.post("/frequency-response", response_model=QuarterCarFrequencyResponse,
                 responses=CURVE_RESPONSES)
    def frequency_response(body: QuarterCarFrequencyRequest, media: MediaTypeDep) -> Response:
        return curve_response(quarter_car.frequency_response(body), media)

JSON is written by orjson straight to bytes (:func:`json_bytes`), without FastAPI's second
validation of the returned model (the service builds the model from the core's arrays
itself; :mod:`olley.api.services.convert` refuses non-finite numbers). ``response_model``
still documents the schema in ``/docs``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Literal

import orjson
from fastapi import Response
from olley_shared.schemas.common import ErrorResponse
from pydantic import BaseModel

from olley.api.services.csv_text import csv_text

MediaType = Literal["application/json", "text/csv"]
JSON: MediaType = "application/json"
CSV: MediaType = "text/csv"
PARQUET = "application/vnd.apache.parquet"
"""Apache Parquet's media type (IANA), for a background sweep's result."""


def preferred_media_type(accept: str | None) -> MediaType:
    """The answer format an ``Accept`` header prefers: CSV only when it ranks ``text/csv`` first.

    Parameters
    ----------
    accept : str or None
        The header, e.g. ``"text/csv"``, ``"text/csv;q=0.9, application/json"``, ``"*/*"``.

    Returns
    -------
    {"application/json", "text/csv"}
        JSON unless ``text/csv`` has a strictly higher quality than ``application/json``, each
        taking the quality of the most specific range that matches it (``text/csv``,
        ``text/*``, ``*/*``). No header, or a malformed one: JSON.
    """
    if not accept:
        return JSON
    items = _accept_items(accept)
    return CSV if _quality(items, CSV) > _quality(items, JSON) else JSON


def _accept_items(accept: str) -> list[tuple[str, float]]:
    """(media range, quality) of each item of an ``Accept`` header, lower-cased."""
    items = []
    for item in accept.split(","):
        media, *params = (part.strip() for part in item.split(";"))
        quality = 1.0
        for param in params:
            key, _, value = param.partition("=")
            if key.strip().lower() == "q":
                try:
                    quality = float(value)
                except ValueError:
                    quality = 0.0
                if not math.isfinite(quality):
                    quality = 0.0
        if media:
            items.append((media.lower(), quality))
    return items


def _specificity(media_range: str, media_type: str) -> int:
    """How specifically a media range names a type: 2 exactly, 1 as ``type/*``, 0 as ``*/*``;
    -1 when it does not match."""
    if media_range == media_type:
        return 2
    kind, _, subtype = media_range.partition("/")
    if subtype == "*" and media_type.startswith(kind + "/"):
        return 1
    return 0 if media_range in ("*/*", "*") else -1


def _quality(items: Sequence[tuple[str, float]], media_type: str) -> float:
    """The quality an ``Accept`` header gives a media type: that of the most specific range
    that matches it (RFC 9110 §12.5.1), 0 when none does."""
    ranked = [(_specificity(media, media_type), quality) for media, quality in items]
    matching = [item for item in ranked if item[0] >= 0]
    return max(matching)[1] if matching else 0.0


def preferred_of(accept: str | None, offered: Sequence[str]) -> str:
    """The offered type of highest quality for this ``Accept`` header, the first offered on a
    tie (JSON, the default)."""
    if not accept or not accept.strip():
        return offered[0]
    items = _accept_items(accept)
    return max(offered, key=lambda media_type: _quality(items, media_type))


def acceptable(accept: str | None, offered: Sequence[str]) -> bool:
    """Whether an ``Accept`` header admits one of the ``offered`` media types (a quality above
    0); no header admits anything."""
    if not accept or not accept.strip():
        return True
    items = _accept_items(accept)
    return any(_quality(items, media_type) > 0.0 for media_type in offered)


def offered_media_types(responses: Mapping[int | str, Mapping[str, Any]]) -> tuple[str, ...]:
    """What an operation can answer with: JSON, and the other types of its 200's ``content``."""
    content = responses.get(200, {}).get("content", {})
    return (JSON, *(media for media in content if media != JSON))


def _fields(value: Any) -> Any:
    if isinstance(value, BaseModel):
        return value.__dict__  # the field values (extra fields are forbidden in our schemas)
    raise TypeError(f"cannot serialise {type(value).__name__}")


def json_bytes(model: BaseModel) -> bytes:
    """The model as JSON bytes, by orjson (half the time of ``model_dump_json`` on curves).

    Models are serialised field by field (their ``__dict__``): our schemas have no aliases and no
    custom serialisers. orjson writes a NaN or infinite float as ``null``; the conversions of
    :mod:`olley.api.services.convert` make sure there is none.
    """
    return orjson.dumps(model, default=_fields)


def json_response(
    model: BaseModel, status_code: int = 200, headers: Mapping[str, str] | None = None
) -> Response:
    """A JSON answer of the model (see :func:`json_bytes`)."""
    return Response(
        content=json_bytes(model), status_code=status_code, media_type=JSON, headers=headers
    )


def raw_json_response(content: Any, status_code: int = 200) -> Response:
    """A JSON answer of plain data (dicts, lists, numbers; numpy arrays too), by orjson, for the
    answers too large to build as a model first (a sweep's lists of N values)."""
    return Response(
        content=orjson.dumps(content, option=orjson.OPT_SERIALIZE_NUMPY),
        status_code=status_code,
        media_type=JSON,
    )


def csv_response(columns: Mapping[str, Sequence[Any]]) -> Response:
    """A ``text/csv`` answer of these columns (see :func:`csv_text`)."""
    return Response(content=csv_text(columns), media_type="text/csv; charset=utf-8")


def curve_columns(model: BaseModel) -> dict[str, Sequence[Any]]:
    """The model's curves: every list field as long as its first list field, in field order.

    Scalars (e.g. ``speed_m_s``) and lists of another length (e.g. the wheelbase filter's
    ``bounce_only_wavelengths_m``) are left out of the CSV; the JSON answer carries them. So are
    the deprecated old names of renamed fields: CSV headers carry the unit-bearing names.
    """
    columns: dict[str, Sequence[Any]] = {}
    length: int | None = None
    for name, field in type(model).model_fields.items():
        if field.deprecated:
            continue
        value = model.__dict__[name]
        if isinstance(value, list) and not (value and isinstance(value[0], BaseModel)):
            if length is None:
                length = len(value)
            if len(value) == length:
                columns[name] = value
    return columns


def curve_response(
    model: BaseModel,
    media: MediaType,
    csv_columns: Callable[[], Mapping[str, Sequence[Any]]] | None = None,
) -> Response:
    """Answer a curve endpoint: the model as JSON, or its curves as CSV.

    Parameters
    ----------
    model : BaseModel
        The response model (documented by the route's ``response_model``).
    media : {"application/json", "text/csv"}
        The negotiated format (``MediaTypeDep``).
    csv_columns : callable, optional
        Builds the CSV columns (called only for CSV); default :func:`curve_columns` of the model.
    """
    if media == CSV:
        return csv_response(curve_columns(model) if csv_columns is None else csv_columns())
    return json_response(model)


NOT_ACCEPTABLE: dict[int | str, dict[str, Any]] = {
    406: {
        "model": ErrorResponse,
        "description": "The `Accept` header admits none of the types the operation answers "
        "with; the message names them.",
    }
}
"""OpenAPI ``responses=`` of every operation (the router-wide Accept check)."""

ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    413: {"model": ErrorResponse, "description": "Request body larger than the limit."},
    422: {
        "model": ErrorResponse,
        "description": "Invalid input: the message names each field, its unit and its bound.",
    },
}
"""OpenAPI ``responses=`` of every route with a body."""

CURVE_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {
        "description": "The curves as JSON, or as CSV (header line, one row per grid point) "
        "when the request says `Accept: text/csv`.",
        "content": {"text/csv": {"schema": {"type": "string"}}},
    },
    **ERROR_RESPONSES,
}
"""OpenAPI ``responses=`` of every curve endpoint (JSON or CSV)."""
