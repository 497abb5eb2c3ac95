"""The jobs' directory: each background sweep's state and result on disk.

``<jobs_dir>/<job_id>/state.json`` holds the state and progress (replaced atomically, so a
reader never sees half a file); a finished job adds ``result.npz`` and ``meta.json``. Every API
worker, and every machine that shares the directory, reads the same files.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
import uuid
from pathlib import Path
from typing import Any

import numpy as np

from olley.physics import sweeps as core_sweeps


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
