"""``/api/v1/jobs/{job_id}``: the background sweeps' state, result and cancellation (issue 12)."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, HTTPException, Path, Request, Response
from olley_shared.schemas.common import ErrorResponse
from olley_shared.schemas.sweep import JobStatus

from olley.api import jobs, sweeps
from olley.api.deps import MediaTypeDep
from olley.api.responses import CSV, json_response, raw_json_response

router = APIRouter(prefix="/jobs", tags=["design sweeps"])

JobId = Annotated[str, Path(description="The job's id (from the 202 of a background sweep).")]

_NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": ErrorResponse, "description": "No such job (or it was deleted)."}
}


def _missing(job_id: str) -> HTTPException:
    return HTTPException(status_code=404, detail=f"no job {job_id!r} (or it was deleted)")


@router.get(
    "/{job_id}",
    response_model=JobStatus,
    responses=_NOT_FOUND,
    operation_id="job_status",
    summary="A background sweep's state and progress",
)
async def job_status(job_id: JobId, request: Request) -> Response:
    """`state` is "queued", "running", "done" or "failed"; `progress` (0 to 1, the share of the
    designs evaluated) never goes back; `result_url` once done, `error` if failed."""
    found = jobs.status(jobs.store_of(request), job_id)
    if found is None:
        raise _missing(job_id)
    return json_response(found)


@router.get(
    "/{job_id}/result",
    response_model=None,
    responses={
        200: {
            "description": "The sweep's answer, as the foreground sweep's: JSON, or CSV with "
            "`Accept: text/csv`.",
            "content": {"text/csv": {"schema": {"type": "string"}}},
        },
        409: {"model": ErrorResponse, "description": "The job is not done yet (or failed)."},
        **_NOT_FOUND,
    },
    operation_id="job_result",
    summary="A background sweep's answer",
)
def job_result(job_id: JobId, request: Request, media: MediaTypeDep) -> Response:
    """The same answer as the foreground sweep of the same request."""
    store = jobs.store_of(request)
    found = jobs.status(store, job_id)
    if found is None:
        raise _missing(job_id)
    saved = store.load(job_id) if found.state == "done" else None
    if saved is None:
        raise HTTPException(
            status_code=409, detail=f"job {job_id!r} is {found.state}, not done: no result"
        )
    figures, result = saved
    if media == CSV:
        return Response(
            content=sweeps.csv_answer(figures, result), media_type="text/csv; charset=utf-8"
        )
    return raw_json_response(sweeps.answer(figures, result))


@router.delete(
    "/{job_id}",
    status_code=204,
    responses=_NOT_FOUND,
    operation_id="job_delete",
    summary="Cancel a background sweep and delete it",
)
async def job_delete(job_id: JobId, request: Request) -> Response:
    """Stops the job at its next chunk and removes it and its result."""
    if not jobs.store_of(request).delete(job_id):
        raise _missing(job_id)
    return Response(status_code=204)
