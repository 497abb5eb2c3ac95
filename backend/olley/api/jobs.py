"""Background sweeps: jobs on disk, where every API worker sees them (issue 12).

A sweep with ``"run": "background"`` gets ``202 {"job_id", "status_url"}``. The worker that took
it evaluates the grid in chunks on the engine (:mod:`olley.api.engine`) in a thread, writing its
state and progress to ``<jobs_dir>/<job_id>/state.json`` (replaced atomically, so a reader never
sees half a file) and, when done, the result to ``result.npz`` and ``meta.json``; any worker
answers ``GET /jobs/{id}`` and ``GET /jobs/{id}/result`` from those files. ``DELETE`` removes the
job's directory; the computing thread sees it between chunks and stops.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import threading
import time
import uuid
from pathlib import Path
from typing import Any

import numpy as np
from fastapi import Request, Response
from olley_shared.schemas.sweep import JobAccepted, JobState, JobStatus

from olley.api import sweeps
from olley.api.config import Settings
from olley.api.engine import Cancelled, Engine, engine_for
from olley.api.errors import InputError
from olley.physics import sweeps as core_sweeps

API_PREFIX = "/api/v1"

PROGRESS_STEPS = 20
"""A job of fewer than ``PROGRESS_STEPS × sweep_chunk_designs`` designs is cut into about this many
chunks, so its progress moves in steps even for a dashboard's grid."""

MIN_CHUNK_DESIGNS = 256
"""The smallest chunk: below it a task's overhead outweighs its computation."""

ANALYSIS_SHARE = 0.02
"""Share of the progress kept for the front, the best design and the optimum after the chunks."""


class JobStore:
    """The jobs' directory."""

    def __init__(self, root: Path) -> None:
        self.root = root
        root.mkdir(parents=True, exist_ok=True)

    def path(self, job_id: str) -> Path | None:
        """The job's directory, or None for an id that is not one."""
        try:
            uuid.UUID(hex=job_id)
        except ValueError:
            return None
        return self.root / job_id

    def create(self, count: int) -> str:
        """A new queued job of ``count`` designs; its id."""
        job_id = uuid.uuid4().hex
        path = self.root / job_id
        path.mkdir()
        state = {"state": "queued", "progress": 0.0, "count": count, "error": None}
        (path / "state.json").write_text(json.dumps({**state, "updated": time.time()}))
        return job_id

    def read(self, job_id: str) -> dict[str, Any] | None:
        """The job's state, or None if there is no such job."""
        path = self.path(job_id)
        if path is None:
            return None
        try:
            state: dict[str, Any] = json.loads((path / "state.json").read_text())
        except (FileNotFoundError, NotADirectoryError, json.JSONDecodeError):
            return None
        return state

    def write(self, job_id: str, **fields: Any) -> None:
        """Update the job's state (a no-op once the job is deleted); progress never goes back."""
        path = self.root / job_id
        state = self.read(job_id)
        if state is None:
            return
        if "progress" in fields:
            fields["progress"] = max(float(fields["progress"]), float(state.get("progress", 0)))
        state.update(fields, updated=time.time())
        try:
            handle, temporary = tempfile.mkstemp(dir=path, suffix=".tmp")
            with os.fdopen(handle, "w") as file:
                json.dump(state, file)
            os.replace(temporary, path / "state.json")
        except FileNotFoundError:  # deleted meanwhile (its directory renamed away)
            pass

    def exists(self, job_id: str) -> bool:
        """Whether the job still exists (not deleted)."""
        return (self.root / job_id).is_dir()

    def delete(self, job_id: str) -> bool:
        """Remove the job; False if there was none.

        The directory is first renamed away in one step, so the job's thread, which writes into
        it by its name, finds it gone at once (and stops at its next chunk) rather than racing
        the removal of its files.
        """
        path = self.path(job_id)
        if path is None:
            return False
        trash = self.root / f".deleted-{job_id}-{uuid.uuid4().hex[:8]}"
        try:
            os.rename(path, trash)
        except (FileNotFoundError, NotADirectoryError):
            return False
        shutil.rmtree(trash, ignore_errors=True)
        return True

    def save(self, job_id: str, figures: tuple[str, ...], result: core_sweeps.SweepResult) -> None:
        """Write the result's arrays and its small parts."""
        path = self.root / job_id
        arrays: dict[str, np.ndarray[Any, Any]] = {
            f"design:{k}": v for k, v in result.designs.items()
        }
        arrays.update({f"figure:{k}": result.figures[k] for k in figures})
        if result.feasible is not None:
            arrays["feasible"] = result.feasible
        np.savez(path / "result.npz", **arrays)  # type: ignore[arg-type]
        optimum = result.optimum
        meta = {
            "figures": list(figures),
            "designs": list(result.designs),
            "pareto_front": result.pareto_front,
            "feasible_pareto_front": result.feasible_pareto_front,
            "best": result.best,
            "optimum": None if optimum is None else optimum.__dict__,
        }
        (path / "meta.json").write_text(json.dumps(meta))

    def load(self, job_id: str) -> tuple[tuple[str, ...], core_sweeps.SweepResult] | None:
        """The saved result, or None if there is none (yet)."""
        path = self.path(job_id)
        if path is None:
            return None
        try:
            meta = json.loads((path / "meta.json").read_text())
            with np.load(path / "result.npz") as data:
                arrays = {k: np.array(data[k]) for k in data.files}
        except (FileNotFoundError, NotADirectoryError, json.JSONDecodeError):
            return None
        optimum = meta["optimum"]
        result = core_sweeps.SweepResult(
            designs={k: arrays[f"design:{k}"] for k in meta["designs"]},
            figures={k: arrays[f"figure:{k}"] for k in meta["figures"]},
            pareto_front=meta["pareto_front"],
            feasible=arrays.get("feasible"),
            feasible_pareto_front=meta["feasible_pareto_front"],
            best=meta["best"],
            optimum=None if optimum is None else core_sweeps.Optimum(**optimum),
        )
        return tuple(meta["figures"]), result


_SHARED: dict[str, tuple[JobStore, Engine]] = {}
_SHARED_LOCK = threading.Lock()


def _store_and_engine(settings: Settings) -> tuple[JobStore, Engine]:
    """One store and one engine per jobs directory in a process (the engine's cluster is
    started once)."""
    root = settings.jobs_dir or str(Path(tempfile.gettempdir()) / "olley-jobs")
    key = f"{root}|{settings.sweep_engine}|{settings.dask_scheduler}"
    with _SHARED_LOCK:
        if key not in _SHARED:
            _SHARED[key] = (JobStore(Path(root)), engine_for(settings))
        return _SHARED[key]


def store_of(request: Request) -> JobStore:
    """The job store of the app's settings."""
    return _store_and_engine(request.app.state.settings)[0]


def status_url(job_id: str) -> str:
    """Where to follow a job."""
    return f"{API_PREFIX}/jobs/{job_id}"


def submit(request: Request, plan: sweeps.SweepPlan) -> Response:
    """Start a background sweep; answer 202 with its id and status URL."""
    settings: Settings = request.app.state.settings
    store, engine = _store_and_engine(settings)
    job_id = store.create(plan.count)
    thread = threading.Thread(
        target=execute,
        args=(store, engine, job_id, plan, settings.sweep_chunk_designs),
        name=f"olley-sweep-{job_id[:8]}",
        daemon=True,
    )
    thread.start()
    body = JobAccepted(job_id=job_id, status_url=status_url(job_id))
    return Response(
        content=body.model_dump_json(),
        status_code=202,
        media_type="application/json",
        headers={"Location": body.status_url},
    )


def execute(
    store: JobStore, engine: Engine, job_id: str, plan: sweeps.SweepPlan, chunk_designs: int
) -> None:
    """Run a job to its end: done, failed, or stopped because it was deleted."""
    try:
        store.write(job_id, state="running", progress=0.0)
        designs = core_sweeps.grid_designs(plan.base, plan.parameters)

        def progress(done: int, total: int) -> None:
            store.write(job_id, progress=(1.0 - ANALYSIS_SHARE) * done / total)

        # about 20 chunks (a progress bar that moves) for a job of fewer designs than that
        chunk = min(chunk_designs, max(MIN_CHUNK_DESIGNS, -(-plan.count // PROGRESS_STEPS)))
        figures = engine.evaluate(
            plan.evaluate, designs, chunk, progress, lambda: not store.exists(job_id)
        )
        result = core_sweeps.analyse(
            designs,
            list(plan.parameters),
            figures,
            plan.evaluate,
            plan.comfort,
            plan.objective,
            plan.limits,
            plan.optimise,
        )
        if not store.exists(job_id):
            return
        store.save(job_id, plan.figures, result)
        store.write(job_id, state="done", progress=1.0)
    except Cancelled:
        return
    except InputError as error:
        store.write(job_id, state="failed", error=f"{'.'.join(map(str, error.loc))}: {error}")
    except Exception as error:  # the job fails, the server goes on; the error says why
        store.write(job_id, state="failed", error=f"{type(error).__name__}: {error}")


def status(store: JobStore, job_id: str) -> JobStatus | None:
    """The job's status, or None if there is no such job."""
    state = store.read(job_id)
    if state is None or "state" not in state:
        return None
    job_state: JobState = state["state"]
    return JobStatus(
        job_id=job_id,
        state=job_state,
        progress=float(state["progress"]),
        count=int(state["count"]),
        result_url=f"{status_url(job_id)}/result" if job_state == "done" else None,
        error=state.get("error"),
    )
