"""The runner of background sweeps: one thread per job, its chunks on the engine.

A sweep with ``"run": "background"`` gets a job id (:func:`submit`); the thread evaluates the
grid in chunks on the engine (:mod:`olley.api.jobs.engine`), writing progress to the store
(:mod:`olley.api.jobs.store`), then the analysis (front, best design, optimum) and the result.
Deleting a job removes its directory; the thread sees that between chunks and stops.
"""

from __future__ import annotations

import tempfile
import threading
from pathlib import Path

from olley_shared.schemas.sweep import JobAccepted, JobState, JobStatus

from olley.api.config import Settings
from olley.api.jobs.engine import Cancelled, Engine, engine_for
from olley.api.jobs.plan import SweepPlan
from olley.api.jobs.store import JobStore
from olley.api.services.errors import InputError
from olley.physics import sweeps as core_sweeps

API_PREFIX = "/api/v1"

PROGRESS_STEPS = 20
"""A job of fewer than ``PROGRESS_STEPS × sweep_chunk_designs`` designs is cut into about this many
chunks, so its progress moves in steps even for a dashboard's grid."""

PROGRESS_DIGITS = 4
"""A status gives the progress to 1e-4 (0.245, not 0.24500000000000002)."""

MIN_CHUNK_DESIGNS = 256
"""The smallest chunk: below it a task's overhead outweighs its computation."""

ANALYSIS_SHARE = 0.02
"""Share of the progress kept for the front, the best design and the optimum after the chunks."""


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


def store_of(settings: Settings) -> JobStore:
    """The job store of these settings."""
    return _store_and_engine(settings)[0]


def status_url(job_id: str) -> str:
    """Where to follow a job."""
    return f"{API_PREFIX}/jobs/{job_id}"


def submit(settings: Settings, plan: SweepPlan) -> JobAccepted:
    """Start a background sweep in a thread of this process; its id and status URL."""
    store, engine = _store_and_engine(settings)
    job_id = store.create(plan.count)
    thread = threading.Thread(
        target=execute,
        args=(store, engine, job_id, plan, settings.sweep_chunk_designs),
        name=f"olley-sweep-{job_id[:8]}",
        daemon=True,
    )
    thread.start()
    return JobAccepted(job_id=job_id, status_url=status_url(job_id))


def execute(
    store: JobStore, engine: Engine, job_id: str, plan: SweepPlan, chunk_designs: int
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
        progress=round(float(state["progress"]), PROGRESS_DIGITS),
        count=int(state["count"]),
        result_url=f"{status_url(job_id)}/result" if job_state == "done" else None,
        error=state.get("error"),
    )
