"""``/api/v1/jobs/{job_id}``: the background sweeps' state, result and cancellation."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, HTTPException, Path, Query, Request, Response
from olley_shared.schemas.common import ErrorResponse
from olley_shared.schemas.sweep import HalfCarSweepResponse, JobStatus, QuarterCarSweepResponse

from olley.api.deps import SettingsDep
from olley.api.responses import (
    CSV,
    JSON,
    PARQUET,
    json_response,
    preferred_of,
    raw_json_response,
)
from olley.api.services import sweeps
from olley.api.services.errors import InputError

router = APIRouter(prefix="/jobs", tags=["design sweeps"])

JobId = Annotated[str, Path(description="The job's id (from the 202 of a background sweep).")]

_NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": ErrorResponse, "description": "No such job (or it was deleted)."},
    422: {"model": ErrorResponse, "description": "Invalid input: the message names the field."},
}

POLL_AFTER_S = 1
"""The ``Retry-After`` of a queued or running job's status [s]: how soon to ask again."""


def _missing(job_id: str) -> HTTPException:
    return HTTPException(status_code=404, detail=f"no job {job_id!r} (or it was deleted)")


@router.get(
    "/{job_id}",
    response_model=JobStatus,
    responses=_NOT_FOUND,
    operation_id="job_status",
    summary="A background sweep's state and progress",
)
async def job_status(job_id: JobId, settings: SettingsDep) -> Response:
    """`state` is "queued", "running", "done" or "failed"; `progress` (0 to 1 in steps of 1e-4,
    the share of the designs evaluated) never goes back; `result_url` once done, `error` if
    failed. While the job is queued or running, the `Retry-After` header says how many seconds
    to wait before asking again."""
    found = sweeps.job_status(settings, job_id)
    if found is None:
        raise _missing(job_id)
    waiting = found.state in ("queued", "running")
    return json_response(found, headers={"Retry-After": str(POLL_AFTER_S)} if waiting else None)


@router.get(
    "/{job_id}/result",
    response_model=QuarterCarSweepResponse | HalfCarSweepResponse,
    responses={
        200: {
            "description": "The sweep's answer, as the foreground sweep's: JSON; or a table, one "
            "row per design, as CSV (`Accept: text/csv`) or Apache Parquet (`Accept: "
            "application/vnd.apache.parquet`), of the columns in `fields` and of the Pareto "
            "front alone with `front_only`.",
            "content": {
                "text/csv": {"schema": {"type": "string"}},
                PARQUET: {"schema": {"type": "string", "format": "binary"}},
            },
        },
        409: {"model": ErrorResponse, "description": "The job is not done yet (or failed)."},
        **_NOT_FOUND,
    },
    operation_id="job_result",
    summary="A background sweep's answer",
)
def job_result(
    job_id: JobId,
    settings: SettingsDep,
    request: Request,
    fields: Annotated[
        str | None,
        Query(
            description="Comma-separated columns of the CSV or Parquet table (swept parameters, "
            "figures, pareto_front, feasible), in that order; default all.",
            examples=["damping_n_s_per_m,weighted_body_acceleration_rms_m_s2"],
        ),
    ] = None,
    front_only: Annotated[
        bool, Query(description="Only the designs of the Pareto front (CSV or Parquet).")
    ] = False,
) -> Response:
    """The same answer as the foreground sweep of the same request; a table (CSV, Parquet) can
    hold some columns only, or the Pareto front only."""
    media = preferred_of(request.headers.get("accept"), (JSON, CSV, PARQUET))
    if media == JSON and (fields is not None or front_only):
        raise InputError(
            ("query", "fields" if fields is not None else "front_only"),
            "fields and front_only cut the CSV or Parquet table; ask for it with Accept: "
            f"text/csv or Accept: {PARQUET}",
        )
    found = sweeps.job_result(settings, job_id)
    if found is None:
        raise _missing(job_id)
    if isinstance(found, JobStatus):
        waiting = found.state in ("queued", "running")
        raise HTTPException(
            status_code=409,
            detail=f"job {job_id!r} is {found.state}, not done: no result",
            headers={"Retry-After": str(POLL_AFTER_S)} if waiting else None,
        )
    columns = None if fields is None else [name.strip() for name in fields.split(",")]
    if media == CSV:
        return Response(
            content=found.csv(columns, front_only), media_type="text/csv; charset=utf-8"
        )
    if media == PARQUET:
        return Response(content=found.parquet(columns, front_only), media_type=PARQUET)
    return raw_json_response(found.content())


@router.delete(
    "/{job_id}",
    status_code=204,
    responses=_NOT_FOUND,
    operation_id="job_delete",
    summary="Cancel a background sweep and delete it",
)
async def job_delete(job_id: JobId, settings: SettingsDep) -> Response:
    """Stops the job at its next chunk and removes it and its result."""
    if not sweeps.delete_job(settings, job_id):
        raise _missing(job_id)
    return Response(status_code=204)
