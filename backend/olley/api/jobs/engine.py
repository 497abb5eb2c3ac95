"""What evaluates a background sweep's chunks of designs: Dask, or the API process itself.

Dask (the default): each chunk of designs is a task on a Dask cluster, the embedded
``LocalCluster`` that the first background sweep of an API process starts (one single-threaded
worker process per core), or an existing cluster's scheduler (``olley api --dask-scheduler
tcp://HOST:8786``, or ``OLLEY_DASK_SCHEDULER``). The job's progress is the share of finished
chunks. "local": the chunks one after the other in the job's thread, for a machine without
room for worker processes.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable, Mapping
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from olley.api.config import Settings
from olley.physics import sweeps as core_sweeps

FloatArray = NDArray[np.float64]
Progress = Callable[[int, int], None]
"""Called with (finished chunks, all chunks) after each chunk."""


class Cancelled(Exception):
    """The job was deleted while its chunks ran."""


class Engine(Protocol):
    """Evaluates designs in chunks."""

    def evaluate(
        self,
        evaluate: core_sweeps.Evaluate,
        designs: Mapping[str, FloatArray],
        chunk_designs: int,
        progress: Progress,
        cancelled: Callable[[], bool],
    ) -> core_sweeps.Figures:
        """Every design's figures, joined in order."""
        ...


def _slices(designs: Mapping[str, FloatArray], chunk: int) -> list[tuple[int, int]]:
    n = len(next(iter(designs.values())))
    return core_sweeps.chunks(n, chunk)


def _join(parts: list[core_sweeps.Figures]) -> core_sweeps.Figures:
    return {name: np.concatenate([p[name] for p in parts]) for name in parts[0]}


class LocalEngine:
    """The chunks one after the other, in the calling thread."""

    def evaluate(
        self,
        evaluate: core_sweeps.Evaluate,
        designs: Mapping[str, FloatArray],
        chunk_designs: int,
        progress: Progress,
        cancelled: Callable[[], bool],
    ) -> core_sweeps.Figures:
        """Every design's figures, joined in order."""
        slices = _slices(designs, chunk_designs)
        parts = []
        for done, (start, stop) in enumerate(slices, start=1):
            if cancelled():
                raise Cancelled
            parts.append(evaluate({k: v[start:stop] for k, v in designs.items()}))
            progress(done, len(slices))
        return _join(parts)


class DaskEngine:
    """Each chunk a task on a Dask cluster (embedded, started on first use, or at an address)."""

    def __init__(self, scheduler: str = "", workers: int = 0) -> None:
        self.scheduler = scheduler
        self.workers = workers
        self._client: Any = None
        self._lock = threading.Lock()

    def client(self) -> Any:
        """The ``distributed.Client``, connected (and the LocalCluster started) on first use."""
        with self._lock:
            if self._client is None:
                from distributed import Client, LocalCluster

                if self.scheduler:
                    self._client = Client(self.scheduler)
                else:
                    cluster = LocalCluster(
                        n_workers=self.workers or os.cpu_count() or 1,
                        threads_per_worker=1,
                        processes=True,
                        dashboard_address=None,
                        env={"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"},
                    )
                    self._client = Client(cluster)
            return self._client

    def evaluate(
        self,
        evaluate: core_sweeps.Evaluate,
        designs: Mapping[str, FloatArray],
        chunk_designs: int,
        progress: Progress,
        cancelled: Callable[[], bool],
    ) -> core_sweeps.Figures:
        """Every design's figures, joined in order; a failed task's error is raised here."""
        from distributed import as_completed

        client = self.client()
        slices = _slices(designs, chunk_designs)
        remote = client.scatter(evaluate, broadcast=True) if len(slices) > 1 else evaluate
        futures = [
            client.submit(_call, remote, {k: v[start:stop] for k, v in designs.items()}, pure=False)
            for start, stop in slices
        ]
        index = {future.key: i for i, future in enumerate(futures)}
        parts: list[core_sweeps.Figures | None] = [None] * len(futures)
        try:
            for done, future in enumerate(as_completed(futures), start=1):
                if cancelled():
                    raise Cancelled
                parts[index[future.key]] = future.result()
                progress(done, len(futures))
        except BaseException:
            client.cancel(futures)
            raise
        return _join([p for p in parts if p is not None])

    def close(self) -> None:
        """Close the client (and the embedded cluster)."""
        with self._lock:
            if self._client is not None:
                cluster = self._client.cluster
                self._client.close()
                if cluster is not None:
                    cluster.close()
                self._client = None


def _call(evaluate: core_sweeps.Evaluate, designs: Mapping[str, FloatArray]) -> core_sweeps.Figures:
    return evaluate(designs)


def engine_for(settings: Settings) -> Engine:
    """The engine the settings ask for."""
    if settings.sweep_engine == "local":
        return LocalEngine()
    return DaskEngine(settings.dask_scheduler, settings.dask_workers)
