"""Building blocks shared by every schema: the base model, quantities, the frequency grid, errors.

Every dimensioned field is declared with :func:`quantity`, which

- rejects strings, booleans and lists where a number belongs (``strict=True``; an int is still
  accepted for a float),
- puts the unit and the bounds into the field's description, so ``/docs`` is the reference,
- records the unit under the JSON-schema key ``"unit"``, so the API's error handler can name it.

Every model derives from :class:`ApiModel`: types are strict, unknown fields are rejected (a typo
such as ``sprung_mas_kg`` is an error, not a silently ignored key), NaN or infinite numbers are
refused (``allow_inf_nan=False``), including the bare ``NaN``/``Infinity`` literals and
``1e999`` that Python's JSON parser accepts.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Self

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator, model_validator

from olley_shared.vocabulary import MAX_PROFILE_SAMPLES, RENAMED_FIELDS

MAX_GRID_POINTS = 10_000
"""Largest number of points of a frequency grid."""


def check_profile_samples(length_m: float, step_m: float) -> None:
    """Refuse a synthesised profile of more than :data:`MAX_PROFILE_SAMPLES` samples.

    Raises
    ------
    ValueError
        If ``length_m / step_m + 1`` exceeds the cap (the message gives the arithmetic).
    """
    samples = int(length_m / step_m + 1e-9) + 1
    if samples > MAX_PROFILE_SAMPLES:
        raise ValueError(
            f"length_m / step_m + 1 = {samples} samples exceeds the cap of "
            f"{MAX_PROFILE_SAMPLES}; shorten length_m or lengthen step_m"
        )


class ApiModel(BaseModel):
    """Base of every Olley schema: strict types, extra fields forbidden, no NaN or infinity.

    ``strict=True`` applies to every field of every schema, so a boolean is ``true``/``false``
    (not ``0``), an integer is not ``2.0`` and a number is not ``"1814"``; an int is still a
    valid float, and nested objects are still plain JSON objects.
    """

    model_config = ConfigDict(allow_inf_nan=False, extra="forbid", strict=True)


def with_renamed(model: type[BaseModel], values: dict[str, Any]) -> dict[str, Any]:
    """``values`` with each renamed field of ``model`` (:data:`RENAMED_FIELDS`) under both its
    names, the one given filling the other: the same list object, serialised twice."""
    for old, new in RENAMED_FIELDS.items():
        if old in model.model_fields:
            if new in values and old not in values:
                values[old] = values[new]
            elif old in values and new not in values:
                values[new] = values[old]
    return values


class RenamedFields(ApiModel):
    """An answer some of whose fields were renamed to carry their unit: each old name of
    :data:`RENAMED_FIELDS` stays, deprecated, with the new name's values. Built with either
    name (validated or by ``model_construct``), the model holds both."""

    @model_validator(mode="before")
    @classmethod
    def _both_names(cls, data: Any) -> Any:
        return with_renamed(cls, dict(data)) if isinstance(data, dict) else data

    def model_post_init(self, context: Any, /) -> None:
        with_renamed(type(self), self.__dict__)  # model_construct skips the validator


def renamed(new_name: str) -> Any:
    """The field of an old name that now goes by ``new_name`` (see :class:`RenamedFields`)."""
    return Field(
        deprecated=f"renamed {new_name}, the same values; this name goes in the next release",
        description=f"Deprecated: the old name of {new_name}, with the same values.",
    )


class PeakOut(ApiModel):
    """A local maximum of a magnitude curve, located on the model between the grid's points."""

    frequency_hz: float = Field(description="Frequency of the maximum [Hz].")
    value: float = Field(description="The curve's value there [the curve's unit].")


def peaks_field() -> Any:
    """The ``peaks`` of a frequency-response answer."""
    return Field(
        description="For each magnitude curve (by its name), its local maxima in increasing "
        "frequency: found on a search grid of 512 log-spaced points over the requested range "
        "and refined on the model, so that they do not depend on `points` (values exact to "
        "1e-6 relative). A maximum at an end of the range is not a peak and is left out; a "
        "curve without a peak has an empty list."
    )


def _fmt(value: float) -> str:
    return f"{value:g}"


def bounds_text(
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    unit: str = "",
) -> str:
    """Human text for a field's bounds, e.g. ``"> 0 kg and ≤ 1e+06 kg"``."""
    suffix = f" {unit}" if unit and unit != "-" else ""
    parts = []
    if gt is not None:
        parts.append(f"> {_fmt(gt)}{suffix}")
    if ge is not None:
        parts.append(f"≥ {_fmt(ge)}{suffix}")
    if lt is not None:
        parts.append(f"< {_fmt(lt)}{suffix}")
    if le is not None:
        parts.append(f"≤ {_fmt(le)}{suffix}")
    return " and ".join(parts)


def quantity(
    description: str,
    unit: str,
    *,
    default: Any = ...,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    examples: list[Any] | None = None,
    validate_default: bool | None = None,
) -> Any:
    """A strict numeric field with its unit and bounds in the description.

    Parameters
    ----------
    description : str
        What the value is, e.g. ``"Sprung mass m_s"``.
    unit : str
        SI unit, e.g. ``"kg"``, ``"N/m"``; ``"-"`` for a dimensionless value.
    default
        Default value; ``...`` (the default) makes the field required.
    gt, ge, lt, le : float, optional
        Bounds (greater than, greater or equal, less than, less or equal).
    examples : list, optional
        Examples for the OpenAPI schema.
    validate_default : bool, optional
        Run the validators on the default too (for a default checked against another field).

    Returns
    -------
    pydantic.fields.FieldInfo
        To be assigned as the field's default: ``mass_kg: float = quantity("Mass", "kg", gt=0)``.
    """
    bounds = bounds_text(gt=gt, ge=ge, lt=lt, le=le, unit=unit)
    text = f"{description} [{unit}]" + (f"; {bounds}" if bounds else "") + "."
    if default is not ... and default is not None:
        text += f" Default {_fmt(default)}."
    return Field(
        default,
        strict=True,
        gt=gt,
        ge=ge,
        lt=lt,
        le=le,
        description=text,
        examples=examples,
        validate_default=validate_default,
        json_schema_extra={"unit": unit},
    )


Spacing = Literal["log", "linear"]


class FrequencyGrid(ApiModel):
    """The frequency grid of every curve endpoint (flattened into its request body).

    The response's ``frequency_hz`` is exactly this grid: it starts at ``f_min_hz`` and ends at
    ``f_max_hz`` (``olley.physics.grid.frequency_grid``).
    """

    f_min_hz: float = quantity(
        "First frequency of the grid", "Hz", default=0.1, gt=0.0, le=1e5, examples=[0.1]
    )
    f_max_hz: float = quantity(
        "Last frequency of the grid, greater than f_min_hz",
        "Hz",
        default=30.0,
        gt=0.0,
        le=1e5,
        examples=[30.0],
        validate_default=True,
    )
    points: Annotated[int, Field(strict=True)] = Field(
        default=400,
        ge=2,
        le=MAX_GRID_POINTS,
        description=f"Number of grid points [-]; ≥ 2 and ≤ {MAX_GRID_POINTS}. Default 400.",
        json_schema_extra={"unit": "-"},
    )
    spacing: Spacing = Field(
        default="log",
        description='Grid spacing: "log" (geometric) or "linear". Default "log".',
    )

    @field_validator("f_max_hz")
    @classmethod
    def _f_max_above_f_min(cls, value: float, info: ValidationInfo) -> float:
        f_min = info.data.get("f_min_hz")
        if f_min is not None and value <= f_min:
            raise ValueError(
                f"must be > f_min_hz = {_fmt(f_min)} Hz (got f_max_hz = {_fmt(value)} Hz)"
            )
        return value

    def grid_fields(self) -> dict[str, Any]:
        """The grid's four fields, e.g. to build a request of another endpoint."""
        return {
            "f_min_hz": self.f_min_hz,
            "f_max_hz": self.f_max_hz,
            "points": self.points,
            "spacing": self.spacing,
        }

    def with_grid(self, grid: FrequencyGrid) -> Self:
        """A copy of this request with the grid fields of ``grid``."""
        return self.model_copy(update=grid.grid_fields())


class HealthResponse(ApiModel):
    """Answer of ``GET /api/v1/health``."""

    status: Literal["ok"] = Field(description='Always "ok" when the API answers.')
    version: str = Field(description="Version of the olley package.")


class ErrorItem(BaseModel):
    """One problem with a request, in the shape of pydantic's validation errors."""

    model_config = ConfigDict(extra="allow")

    type: str = Field(description='Error type, e.g. "greater_than", "missing", "json_invalid".')
    loc: list[str | int] = Field(description='Where: e.g. ["body", "vehicle", "sprung_mass_kg"].')
    msg: str = Field(description="What is wrong, naming the unit and bound where there is one.")
    input: Any = Field(default=None, description="The offending value, when it is JSON-safe.")


class ErrorResponse(BaseModel):
    """Body of every 4xx answer (422 invalid input, 413 body too large)."""

    detail: list[ErrorItem] = Field(description="Every problem found, pydantic-style.")
    message: str = Field(
        description=(
            "One human sentence naming each field path, its unit and its bound, e.g. "
            '"body.vehicle.sprung_mass_kg: must be > 0 kg (got -5)".'
        )
    )


def curve(description: str, unit: str) -> Any:
    """A response curve: one value per entry of ``frequency_hz`` (or ``time_s``)."""
    return Field(description=f"{description} [{unit}]; one value per grid point.")


def phase(of: str) -> Any:
    """The phase curve of ``of`` in degrees, unwrapped along the frequency axis."""
    return Field(
        description=f"Phase of {of} [deg], unwrapped along the frequency axis (continuous, "
        "numpy.unwrap); one value per grid point."
    )
