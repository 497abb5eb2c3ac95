"""Design sweeps: grids of designs on a road PSD, the comfort–road-holding Pareto front,
constraints, the best design and a continuous optimum, for the quarter and the half car.

``POST /api/v1/quarter-car/sweep`` and ``POST /api/v1/half-car/sweep``. The names are pinned:
scripts rely on them. A swept parameter is a vehicle field (the half car's axles with dotted names,
``"front.damping_n_s_per_m"``), ``speed_m_s`` or ``road_class``; each takes the bounds of the
field it sweeps.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Self

from pydantic import (
    ConfigDict,
    Field,
    ModelWrapValidatorHandler,
    PrivateAttr,
    ValidationInfo,
    create_model,
    field_validator,
    model_validator,
)
from pydantic.config import JsonDict
from pydantic.fields import FieldInfo

from olley_shared.schemas.car_input import CarRequest
from olley_shared.schemas.common import ApiModel, quantity
from olley_shared.schemas.half_car import LECTURE_HALF_CAR, Axle, HalfCarVehicle
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR, QuarterCarVehicle
from olley_shared.schemas.random_response import (
    HalfCarRandomRequest,
    SpatialBand,
    seat_position_field,
)
from olley_shared.schemas.road import PsdModel
from olley_shared.vocabulary import (
    HALF_CAR_FIGURES,
    MAX_BACKGROUND_DESIGNS,
    MAX_FOREGROUND_DESIGNS,
    MAX_SWEEP_VALUES,
    QUARTER_CAR_FIGURES,
    HalfCarFigure,
    QuarterCarFigure,
    RoadClass,
)

SweepRun = Literal["foreground", "background"]
"""Where a sweep runs: in the request (up to the foreground limit) or as a background job."""


def _bounds(info: FieldInfo) -> dict[str, float]:
    limits: dict[str, float] = {}
    for item in info.metadata:
        for key in ("gt", "ge", "lt", "le"):
            value = getattr(item, key, None)
            if isinstance(value, int | float):
                limits[key] = float(value)
    return limits


def _unit(info: FieldInfo) -> str:
    extra = info.json_schema_extra
    return str(extra.get("unit", "")) if isinstance(extra, dict) else ""


def _values_field(description: str, unit: str, limits: dict[str, float], alias: str) -> Any:
    item = Annotated[float, Field(strict=True, allow_inf_nan=False, **limits)]
    bound_words = " and ".join(
        f"{symbol} {value:g} {unit}".rstrip()
        for key, symbol in (("gt", ">"), ("ge", "≥"), ("lt", "<"), ("le", "≤"))
        if (value := limits.get(key)) is not None
    )
    return (
        list[item] | None,
        Field(
            default=None,
            alias=alias,
            min_length=1,
            max_length=MAX_SWEEP_VALUES,
            description=f"Values of {description} [{unit}], each {bound_words}; 1 to "
            f"{MAX_SWEEP_VALUES} values.",
            json_schema_extra={"unit": unit},
        ),
    )


def _common_fields() -> dict[str, Any]:
    return {
        "speed_m_s": _values_field(
            "the forward speed V",
            "m/s",
            _bounds(HalfCarRandomRequest.model_fields["speed_m_s"]),
            "speed_m_s",
        ),
        "road_class": (
            list[RoadClass] | None,
            Field(
                default=None,
                min_length=1,
                max_length=8,
                description='ISO 8608 classes ("A" to "H"); each replaces the request\'s road by '
                "that class.",
            ),
        ),
    }


def _parameters_model(name: str, doc: str, fields: dict[str, Any]) -> type[SweepParameters]:
    model: type[SweepParameters] = create_model(
        name,
        __base__=SweepParameters,
        __doc__=doc,
        **fields,
    )
    return model


class SweepParameters(ApiModel):
    """Base of the swept parameters: each an optional list of values."""

    model_config = ConfigDict(populate_by_name=False, serialize_by_alias=True)
    _order: list[str] = PrivateAttr(default_factory=list)

    @model_validator(mode="wrap")
    @classmethod
    def _keep_order(cls, data: Any, handler: ModelWrapValidatorHandler[Self]) -> Self:
        model = handler(data)
        if isinstance(data, dict):
            model._order = [str(key) for key in data]
        return model

    @model_validator(mode="after")
    def _not_empty(self) -> Self:
        if not self.swept():
            raise ValueError("give at least one parameter to sweep, with its list of values")
        return self

    def swept(self) -> dict[str, list[Any]]:
        """The swept parameters by their public (dotted) names, in the request's order."""
        given: dict[str, list[Any]] = {}
        for key, info in type(self).model_fields.items():
            value = getattr(self, key)
            if value is not None:
                given[info.alias or key] = value
        order = [name for name in self._order if name in given]
        return {name: given[name] for name in [*order, *(n for n in given if n not in order)]}


def _vehicle_fields(model: type[ApiModel], prefix: str = "") -> dict[str, Any]:
    fields: dict[str, Any] = {}
    for key, info in model.model_fields.items():
        if info.annotation is Axle:
            fields.update(_vehicle_fields(Axle, f"{prefix}{key}."))
            continue
        public = f"{prefix}{key}"
        fields[public.replace(".", "__")] = _values_field(
            (info.description or key).split(" [")[0], _unit(info), _bounds(info), public
        )
    return fields


QuarterCarSweepParameters = _parameters_model(
    "QuarterCarSweepParameters",
    "The swept parameters of a quarter car: any field of the vehicle, speed_m_s, road_class.",
    {**_vehicle_fields(QuarterCarVehicle), **_common_fields()},
)
HalfCarSweepParameters = _parameters_model(
    "HalfCarSweepParameters",
    "The swept parameters of a half car: any field of the vehicle, the axles' with dotted names "
    '("front.damping_n_s_per_m"), speed_m_s, road_class.',
    {**_vehicle_fields(HalfCarVehicle), **_common_fields()},
)


class FigureBounds(ApiModel):
    """Bounds on a figure that make a design feasible: min ≤ figure ≤ max (in its unit)."""

    min: float | None = Field(default=None, description="Lowest value allowed; null for none.")
    max: float | None = Field(default=None, description="Highest value allowed; null for none.")

    @model_validator(mode="after")
    def _one(self) -> Self:
        if self.min is None and self.max is None:
            raise ValueError("give min, max or both")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError(f"min = {self.min:g} must be ≤ max = {self.max:g}")
        return self


def _grid_size(parameters: SweepParameters) -> int:
    size = 1
    for values in parameters.swept().values():
        size *= len(values)
    return size


class _SweepBase(SpatialBand):
    road: PsdModel = Field(description='The road PSD model, chosen by "kind".')
    speed_m_s: float = quantity("Forward speed V, unless swept", "m/s", gt=0.0, le=200.0)
    optimize: bool = Field(
        default=True,
        description="Also search the continuous optimum of the objective over the swept numeric "
        "parameters' ranges, under the constraints (scipy.optimize SLSQP, from the best design "
        "of the grid). Default true.",
    )
    run: SweepRun = Field(
        default="foreground",
        description=f'"foreground" (default): answer in the request, up to '
        f'{MAX_FOREGROUND_DESIGNS} designs. "background": a job (202 with job_id and '
        f"status_url), up to {MAX_BACKGROUND_DESIGNS} designs.",
    )

    def grid_size(self) -> int:
        """The number of designs, the product of the lengths of the swept lists."""
        parameters: SweepParameters = getattr(self, "parameters")  # noqa: B009
        return _grid_size(parameters)

    @field_validator("parameters", check_fields=False)
    @classmethod
    def _size(cls, parameters: SweepParameters, info: ValidationInfo) -> SweepParameters:
        size = _grid_size(parameters)
        run = info.data.get("run", "foreground")
        limit = MAX_FOREGROUND_DESIGNS if run == "foreground" else MAX_BACKGROUND_DESIGNS
        if size > limit:
            hint = (
                f'; send "run": "background" for up to {MAX_BACKGROUND_DESIGNS} designs'
                if run == "foreground"
                else ""
            )
            raise ValueError(
                f"the grid has {size} designs (the product of the lengths of the lists), over "
                f"the {run} limit of {limit}{hint}"
            )
        return parameters


_QUARTER_EXAMPLE: JsonDict = {
    "vehicle": {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 3000.0},
    "road": {"kind": "iso8608", "road_class": "C"},
    "speed_m_s": 20.0,
    "parameters": {
        "spring_rate_n_per_m": [40000.0, 60000.0, 88000.0, 120000.0],
        "damping_n_s_per_m": [2000.0, 4000.0, 6000.0, 8000.0],
    },
    "constraints": {"suspension_travel_rms_m": {"max": 0.015}},
}


class QuarterCarSweepRequest(CarRequest, _SweepBase):
    """Body of ``POST /api/v1/quarter-car/sweep``."""

    PRESET_MODEL = "quarter_car"

    model_config = ConfigDict(json_schema_extra={"examples": [_QUARTER_EXAMPLE]})

    vehicle: QuarterCarVehicle = Field(description="The quarter car; swept fields replace its.")
    parameters: QuarterCarSweepParameters = Field(  # type: ignore[valid-type]
        description="Swept parameters and their values; the designs are the cartesian product, "
        "the last parameter varying fastest."
    )
    constraints: dict[QuarterCarFigure, FigureBounds] = Field(
        default_factory=dict,
        description='Bounds on figures, e.g. {"suspension_travel_rms_m": {"max": 0.015}}: they '
        "mark the feasible designs, the front among them, and the best design.",
    )
    objective: QuarterCarFigure = Field(
        default="weighted_body_acceleration_rms_m_s2",
        description="The figure the best design and the optimum minimise. Default the "
        "Wk-weighted body acceleration a_w.",
    )


class HalfCarSweepRequest(CarRequest, _SweepBase):
    """Body of ``POST /api/v1/half-car/sweep``."""

    PRESET_MODEL = "half_car"

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "vehicle": LECTURE_HALF_CAR,
                    "road": {"kind": "iso8608", "road_class": "C"},
                    "speed_m_s": 20.0,
                    "parameters": {
                        "front.damping_n_s_per_m": [1000.0, 2000.0, 4000.0],
                        "rear.spring_rate_n_per_m": [20000.0, 30000.0, 40000.0],
                    },
                }
            ]
        }
    )

    vehicle: HalfCarVehicle = Field(description="The half car; swept fields replace its.")
    parameters: HalfCarSweepParameters = Field(  # type: ignore[valid-type]
        description="Swept parameters and their values; the designs are the cartesian product, "
        "the last parameter varying fastest."
    )
    seat_position_m: float = seat_position_field()
    constraints: dict[HalfCarFigure, FigureBounds] = Field(
        default_factory=dict,
        description='Bounds on figures, e.g. {"suspension_travel_rms_m": {"max": 0.015}} (the '
        "worse axle) or per axle with a prefix: they mark the feasible designs, the front among "
        "them, and the best design.",
    )
    objective: HalfCarFigure = Field(
        default="weighted_seat_acceleration_rms_m_s2",
        description="The figure the best design and the optimum minimise. Default the "
        "Wk-weighted seat acceleration a_w.",
    )


SweepValue = float | str
"""A design's value of a parameter: a number, or an ISO 8608 class."""


class SweepBest(ApiModel):
    """The feasible design of lowest objective in the grid."""

    index: int = Field(description="Its index in the designs' lists.")
    design: dict[str, SweepValue] = Field(description="Its swept parameters.")
    figures: dict[str, float] = Field(description="Its figures.")


class SweepOptimum(ApiModel):
    """The continuous optimum over the swept numeric parameters' ranges (SLSQP)."""

    design: dict[str, SweepValue] = Field(
        description="The swept parameters at the optimum (a swept road class keeps the best "
        "design's)."
    )
    figures: dict[str, float] = Field(description="The figures at the optimum.")
    feasible: bool = Field(description="Whether the optimum meets every constraint.")
    success: bool = Field(description="Whether SLSQP converged.")
    message: str = Field(description="SLSQP's message.")
    iterations: int = Field(description="SLSQP iterations.")


def _figure_lists(names: tuple[str, ...], units: dict[str, str]) -> dict[str, Any]:
    fields: dict[str, Any] = {}
    for name in names:
        leaf = name.rsplit(".", 1)[-1]
        unit = next((u for suffix, u in units.items() if leaf.endswith(suffix)), "-")
        fields[name.replace(".", "__")] = (
            list[float],
            Field(alias=name, description=f"{name} of each design [{unit}]."),
        )
    return fields


_UNITS = {"_m_s2": "m/s²", "_rad_s2": "rad/s²", "_m": "m", "_n": "N", "_w": "W"}


class _SweepResponseBase(ApiModel):
    count: int = Field(description="Number of designs N.")
    designs: dict[str, list[SweepValue]] = Field(
        description="Each swept parameter's value in every design (N values each)."
    )
    pareto_front: list[int] = Field(
        description="Indices of the designs that no other design beats in both comfort "
        "(weighted acceleration) and road holding (dynamic-to-static load ratio), by increasing "
        "comfort figure."
    )
    feasible: list[bool] | None = Field(
        default=None, description="Whether each design meets the constraints; null without."
    )
    feasible_pareto_front: list[int] | None = Field(
        default=None, description="The Pareto front among the feasible designs; null without."
    )
    best: SweepBest | None = Field(
        default=None,
        description="The feasible design of lowest objective; null when none is feasible.",
    )
    optimum: SweepOptimum | None = Field(
        default=None,
        description="The continuous optimum; null when not asked, when nothing numeric is swept "
        "or no design is feasible.",
    )


QuarterCarSweepResponse: type[_SweepResponseBase] = create_model(
    "QuarterCarSweepResponse",
    __base__=_SweepResponseBase,
    __doc__="Answer of ``POST /api/v1/quarter-car/sweep``: one list of N values per figure.",
    **_figure_lists(QUARTER_CAR_FIGURES, _UNITS),
)
HalfCarSweepResponse: type[_SweepResponseBase] = create_model(
    "HalfCarSweepResponse",
    __base__=_SweepResponseBase,
    __doc__="Answer of ``POST /api/v1/half-car/sweep``: one list of N values per figure, per "
    'axle with a prefix ("front.dynamic_to_static_load_ratio") and for the worse axle without.',
    **_figure_lists(HALF_CAR_FIGURES, _UNITS),
)


JobState = Literal["queued", "running", "done", "failed"]
"""The state of a background sweep."""


class JobAccepted(ApiModel):
    """Answer 202 of a sweep with ``"run": "background"``."""

    job_id: str = Field(description="The job's id.")
    status_url: str = Field(description="GET it for the job's state and progress.")


class JobStatus(ApiModel):
    """Answer of ``GET /api/v1/jobs/{job_id}``."""

    job_id: str = Field(description="The job's id.")
    state: JobState = Field(description='"queued", "running", "done" or "failed".')
    progress: float = Field(
        description="Share of the designs evaluated, 0 to 1; it never goes back, and is 1 when "
        "done."
    )
    count: int = Field(description="Number of designs of the sweep.")
    result_url: str | None = Field(
        default=None,
        description="GET it for the answer, as the foreground sweep's (JSON, or CSV with "
        "Accept: text/csv); null until done.",
    )
    error: str | None = Field(default=None, description="Why the job failed; null otherwise.")
