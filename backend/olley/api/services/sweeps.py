"""Design sweeps: ``POST /quarter-car/sweep``, ``POST /half-car/sweep`` and their jobs.

A sweep request becomes a plan (:class:`olley.api.jobs.plan.SweepPlan`): a grid of designs and
one evaluation of the batched random response (:mod:`olley.physics.sweeps`). The answer holds one
list per figure, the Pareto front, the feasible designs, the best design and the continuous
optimum. A foreground sweep is computed here; a background one is a job
(:mod:`olley.api.jobs.runner`), which evaluates the grid in chunks, and its answer is built here
from the saved result, so both are the same.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, cast

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
from numpy.typing import NDArray
from olley_shared.schemas.sweep import (
    HalfCarSweepRequest,
    JobAccepted,
    JobStatus,
    QuarterCarSweepRequest,
    SweepParameters,
)
from olley_shared.vocabulary import (
    HALF_CAR_FIGURES,
    QUARTER_CAR_FIGURES,
    ROAD_CLASS_PARAMETER,
    ROAD_CLASSES,
    SPEED_PARAMETER,
)

from olley.api.config import Settings
from olley.api.jobs import runner
from olley.api.jobs.plan import SweepPlan
from olley.api.services import convert
from olley.api.services.csv_text import csv_text
from olley.api.services.errors import InputError
from olley.physics import random_response as core_random
from olley.physics import sweeps as core_sweeps
from olley.physics.road_psd import RoadPsd

FloatArray = NDArray[np.float64]
SweepRequest = QuarterCarSweepRequest | HalfCarSweepRequest


def _flat_vehicle(vehicle: Any, prefix: str = "") -> dict[str, float]:
    values: dict[str, float] = {}
    for key in type(vehicle).model_fields:
        value = getattr(vehicle, key)
        if hasattr(type(value), "model_fields"):
            values.update(_flat_vehicle(value, f"{prefix}{key}."))
        else:
            values[f"{prefix}{key}"] = float(value)
    return values


def plan(body: SweepRequest) -> SweepPlan:
    """The core's view of a sweep request."""
    road = convert.psd_model(body.road)
    band = (body.n_min_cycles_per_m, body.n_max_cycles_per_m)
    base = {**_flat_vehicle(body.vehicle), SPEED_PARAMETER: float(body.speed_m_s)}
    swept = cast(SweepParameters, body.parameters).swept()
    parameters: dict[str, list[float]] = {
        name: (
            [float(ROAD_CLASSES.index(v)) for v in values]
            if name == ROAD_CLASS_PARAMETER
            else [float(v) for v in values]
        )
        for name, values in swept.items()
    }
    limits: dict[str, tuple[float | None, float | None]] = {
        str(name): (bounds.min, bounds.max) for name, bounds in body.constraints.items()
    }
    names: tuple[str, ...]
    if isinstance(body, QuarterCarSweepRequest):
        kind, names = "quarter_car", QUARTER_CAR_FIGURES

        def figures_of(designs: Mapping[str, FloatArray], r: RoadPsd) -> core_sweeps.Figures:
            return core_sweeps.quarter_car_figures(designs, r, band)

    else:
        kind, names, seat = "half_car", HALF_CAR_FIGURES, body.seat_position_m

        def figures_of(designs: Mapping[str, FloatArray], r: RoadPsd) -> core_sweeps.Figures:
            return core_sweeps.half_car_figures(designs, r, band, seat)

    return SweepPlan(
        kind=kind,
        base=base,
        parameters=parameters,
        evaluate=_refusing(core_sweeps.by_road_class(figures_of, road), swept),
        figures=tuple(names),
        comfort=core_sweeps.COMFORT_FIGURE[kind],
        objective=str(body.objective),
        limits=limits,
        optimise=body.optimize,
    )


def _refusing(evaluate: core_sweeps.Evaluate, swept: Mapping[str, Any]) -> core_sweeps.Evaluate:
    """``evaluate``, with an undamped design answered as a 422 that names the damping field."""

    def wrapped(designs: Mapping[str, FloatArray]) -> dict[str, FloatArray]:
        try:
            return evaluate(designs)
        except core_random.UndampedModeError as error:
            damping = [name for name in swept if "damping" in name]
            loc = ("body", "parameters", damping[0]) if damping else ("body", "vehicle")
            raise InputError(
                loc, f"{error} (at least one design of the grid has an undamped mode)"
            ) from None

    return wrapped


def run(sweep: SweepPlan) -> core_sweeps.SweepResult:
    """Evaluate the whole grid in process."""
    return core_sweeps.run_sweep(
        sweep.evaluate,
        sweep.base,
        sweep.parameters,
        sweep.comfort,
        sweep.objective,
        sweep.limits,
        sweep.optimise,
    )


def _design_values(name: str, values: Sequence[float]) -> list[Any]:
    if name == ROAD_CLASS_PARAMETER:
        return [ROAD_CLASSES[round(v)] for v in values]
    return [float(v) for v in values]


def _require_finite(values: NDArray[Any], name: str) -> NDArray[Any]:
    if not np.all(np.isfinite(values)):
        raise ValueError(
            f"{name}: not representable in double precision for some designs; use less extreme "
            "values"
        )
    return values


def _finite(values: FloatArray, name: str) -> list[float]:
    return [float(v) for v in _require_finite(values, name).tolist()]


def answer(figures: Sequence[str], result: core_sweeps.SweepResult) -> dict[str, Any]:
    """The JSON answer (a dict keyed by the public names, documented by the response model)."""
    designs = {
        name: _design_values(name, values.tolist()) for name, values in result.designs.items()
    }
    count = len(result.figures[figures[0]])
    out: dict[str, Any] = {"count": count, "designs": designs}
    for name in figures:
        out[name] = _finite(result.figures[name], name)
    out["pareto_front"] = result.pareto_front
    out["feasible"] = None if result.feasible is None else result.feasible.tolist()
    out["feasible_pareto_front"] = result.feasible_pareto_front
    out["best"] = (
        None
        if result.best is None
        else {
            "index": result.best,
            "design": {name: values[result.best] for name, values in designs.items()},
            "figures": {name: out[name][result.best] for name in figures},
        }
    )
    optimum = result.optimum
    out["optimum"] = (
        None
        if optimum is None
        else {
            "design": {
                name: _design_values(name, [optimum.design[name]])[0] for name in result.designs
            },
            "figures": {name: float(optimum.figures[name]) for name in figures},
            "feasible": optimum.feasible,
            "success": optimum.success,
            "message": optimum.message,
            "iterations": optimum.iterations,
        }
    )
    return out


def table(
    figures: Sequence[str],
    result: core_sweeps.SweepResult,
    fields: Sequence[str] | None = None,
    front_only: bool = False,
) -> dict[str, NDArray[Any]]:
    """The answer as a table, one row per design: the swept parameters, every figure, on the
    Pareto front (bool), and feasible (bool) when the request has constraints; numpy columns
    (ISO 8608 classes as strings).

    ``fields`` keeps those columns only, in that order (an unknown name is an InputError that
    lists the columns); ``front_only`` keeps the designs of the Pareto front only. Both cut
    the table before any column is converted, so two columns of the front cost little.
    """
    count = len(result.figures[figures[0]])
    on_front = np.zeros(count, dtype=bool)
    on_front[result.pareto_front] = True
    sources: dict[str, Any] = {**result.designs, **{name: result.figures[name] for name in figures}}
    sources["pareto_front"] = on_front
    if result.feasible is not None:
        sources["feasible"] = result.feasible
    names = list(sources) if fields is None else list(fields)
    unknown = [name for name in names if name not in sources]
    if unknown or not names:
        raise InputError(
            ("query", "fields"),
            f"{', '.join(map(repr, unknown)) or 'nothing'} is not a column; the columns are: "
            f"{', '.join(sources)}",
        )
    rows = np.asarray(sorted(result.pareto_front), dtype=np.intp) if front_only else slice(None)
    columns: dict[str, NDArray[Any]] = {}
    for name in names:
        values = np.asarray(sources[name])[rows]
        if name == ROAD_CLASS_PARAMETER:
            values = np.asarray(ROAD_CLASSES, dtype=object)[np.rint(values).astype(np.intp)]
        elif values.dtype.kind == "f":
            values = _require_finite(values, name)
        columns[name] = values
    return columns


def parquet_bytes(columns: Mapping[str, NDArray[Any]]) -> bytes:
    """An Apache Parquet file of the table's columns (numbers as float64, booleans as bool,
    ISO 8608 classes as strings), zstd-compressed."""
    sink = io.BytesIO()
    pq.write_table(pa.table(dict(columns)), sink, compression="zstd")
    return sink.getvalue()


@dataclass(frozen=True)
class SweepAnswer:
    """A finished sweep, to be written as JSON (:meth:`content`), or as a table (:meth:`csv`,
    :meth:`parquet`) of some columns or of the Pareto front alone."""

    figures: tuple[str, ...]
    result: core_sweeps.SweepResult

    def content(self) -> dict[str, Any]:
        return answer(self.figures, self.result)

    def csv(self, fields: Sequence[str] | None = None, front_only: bool = False) -> str:
        columns = table(self.figures, self.result, fields, front_only)
        return csv_text({name: values.tolist() for name, values in columns.items()})

    def parquet(self, fields: Sequence[str] | None = None, front_only: bool = False) -> bytes:
        return parquet_bytes(table(self.figures, self.result, fields, front_only))


def sweep(body: SweepRequest, settings: Settings) -> SweepAnswer | JobAccepted:
    """A sweep request's answer, or with ``"run": "background"`` the job that computes it."""
    sweep_plan = plan(body)
    if body.run == "background":
        return runner.submit(settings, sweep_plan)
    return SweepAnswer(sweep_plan.figures, run(sweep_plan))


def job_status(settings: Settings, job_id: str) -> JobStatus | None:
    """A job's status, or None if there is no such job."""
    return runner.status(runner.store_of(settings), job_id)


def job_result(settings: Settings, job_id: str) -> SweepAnswer | JobStatus | None:
    """A done job's answer; the status of a job that is not done; None if there is no job."""
    store = runner.store_of(settings)
    found = runner.status(store, job_id)
    if found is None:
        return None
    saved = store.load(job_id) if found.state == "done" else None
    return found if saved is None else SweepAnswer(*saved)


def delete_job(settings: Settings, job_id: str) -> bool:
    """Cancel a job and delete it; False if there was no such job."""
    return runner.store_of(settings).delete(job_id)
