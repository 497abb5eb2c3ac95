"""Configuration of the API (pydantic-settings): environment variables prefixed ``OLLEY_``.

Build a :class:`Settings` and pass it to :func:`olley.api.main.create_app`; nothing is read at
import time, so tests pass their own settings instead of setting environment variables.
"""

from __future__ import annotations

from typing import Literal

from olley_shared.vocabulary import MAX_SIMULATION_SAMPLES
from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

DEFAULT_MAX_BODY_BYTES = 2_000_000
"""Default request-body limit [bytes]; a larger body gets 413."""


class Settings(BaseSettings):
    """Settings of the Olley API, from the environment (``OLLEY_MAX_BODY_BYTES=...``)."""

    model_config = SettingsConfigDict(env_prefix="OLLEY_", extra="ignore")

    max_body_bytes: int = Field(
        default=DEFAULT_MAX_BODY_BYTES,
        gt=0,
        description="Largest accepted request body [bytes]; larger bodies get 413.",
    )
    max_simulation_samples: int = Field(
        default=MAX_SIMULATION_SAMPLES,
        gt=1,
        le=MAX_SIMULATION_SAMPLES,
        description="Largest number of samples of a simulation (at most the core's cap).",
    )
    worker_threads: int = Field(
        default=2,
        gt=0,
        le=256,
        description="Threads per worker process that run the CPU-bound (plain def) routes. The "
        "physics holds Python's GIL, so more threads only take turns: with 32 clients on the "
        "2-core benchmark machine (benchmarks/bench_load.py, 2 workers) 1 or 2 threads served "
        "the report 170 requests/s, 8 threads 126 and anyio's default of 40 148, at a p99 of "
        "0.3-0.4 s against 0.5-0.6 s. Two, not one, so that a long request (a ride-limiting "
        "speed, a long simulation) does not hold up every other.",
    )
    response_cache_bytes: int = Field(
        default=64 * 1024 * 1024,
        ge=0,
        le=2**34,
        description="The most bytes of answers each worker process keeps to answer a repeated "
        "POST (same path, body and Accept) from memory, least recently used out first; 0: no "
        "cache. A lecture hall sends the same body many times (one preset, one step of the "
        "tour); sweeps are never cached.",
    )
    cors_allow_origins: list[str] = Field(
        default_factory=list,
        description='Origins allowed by CORS, e.g. ["http://localhost:8080"]; empty: no CORS.',
    )
    jobs_dir: str = Field(
        default="",
        description="Directory of the background sweep jobs, shared by every API worker (and "
        "every machine that serves the same jobs); empty: olley-jobs in the system's temporary "
        "directory.",
    )
    sweep_engine: Literal["dask", "local"] = Field(
        default="dask",
        description='What computes a background sweep: "dask" (chunks of designs as tasks on a '
        "Dask cluster: an embedded LocalCluster started on first use, or dask_scheduler's) or "
        '"local" (in the API process, one chunk after the other).',
    )
    dask_scheduler: str = Field(
        default="",
        description="Address of an existing Dask scheduler, e.g. tcp://10.0.0.5:8786; empty: an "
        "embedded LocalCluster.",
    )
    dask_workers: int = Field(
        default=0,
        ge=0,
        le=1024,
        description="Worker processes of the embedded LocalCluster (one thread each); 0: one per "
        "core.",
    )
    sweep_chunk_designs: int = Field(
        default=50_000,
        ge=1,
        le=1_000_000,
        description="Designs per task of a background sweep: the job's progress advances by "
        "chunks.",
    )
