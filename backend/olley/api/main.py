"""The FastAPI app of Olley: :func:`create_app` builds it, ``olley api`` serves it.

Every capability is one ``APIRouter`` in :mod:`olley.api.routes`; :data:`ROUTERS` is the single
registry that mounts them under :data:`API_PREFIX` (``/api/v1``).
"""

from __future__ import annotations

import re
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

import anyio.to_thread
from fastapi import APIRouter, Depends, FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.routing import APIRoute

from olley import __version__
from olley.api.config import Settings
from olley.api.deps import check_acceptable
from olley.api.docs import install_offline_docs
from olley.api.middleware.cache import ResponseCacheMiddleware
from olley.api.middleware.errors import install_error_handlers
from olley.api.middleware.limits import BodySizeLimitMiddleware
from olley.api.responses import NOT_ACCEPTABLE
from olley.api.routes import (
    comfort,
    full_car,
    half_car,
    health,
    jobs,
    pitch_bounce,
    presets,
    quarter_car,
    road,
    sweeps,
    tire,
    wheelbase,
)
from olley.api.services.quarter_car import compile_in_background

API_PREFIX = "/api/v1"

ROUTERS: list[APIRouter] = [
    health.router,
    presets.router,
    quarter_car.router,
    pitch_bounce.router,
    wheelbase.router,
    half_car.router,
    full_car.router,
    road.router,
    tire.router,
    comfort.router,
    sweeps.router,
    jobs.router,
]
"""The router registry: one router per capability, mounted under /api/v1 in this order."""

DESCRIPTION = """\
Olley computes ride comfort and road holding of a car's suspension, after the lecture MECA0525
"Comfort and road holding" (Wong, *Theory of Ground Vehicles*; Gillespie, *Fundamentals of
Vehicle Dynamics*).

- JSON in SI units; every dimensioned field carries its unit in its name.
- Responses never carry NaN or Infinity: an undefined value is `null`.
- Every curve endpoint also answers `text/csv` (a header line, one row per grid point) when the
  request says `Accept: text/csv`.
- An invalid request gets 422 with a `message` naming the field, its unit and its bound; a body
  over the size limit gets 413.
"""


def operation_id(route: APIRoute) -> str:
    """The operation id of a route: its path under ``/api/v1`` in snake case.

    Short and stable (``half_car_report``, ``quarter_car_frequency_response``, ``health``), so
    the functions of a client generated from ``/api/v1/openapi.json`` (openapi-python-client)
    keep their names; one method per path, so the path alone is unique.
    """
    path = route.path_format.removeprefix(API_PREFIX).strip("/")
    return re.sub(r"[^0-9A-Za-z]+", "_", path).lower()


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the Olley API.

    Parameters
    ----------
    settings : Settings, optional
        Configuration; default ``Settings()`` (from ``OLLEY_*`` environment variables).

    Returns
    -------
    FastAPI
        The app, with the routers of :data:`ROUTERS` under ``/api/v1``, Olley's error handlers,
        the body-size limit and, if configured, CORS.
    """
    settings = settings if settings is not None else Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        # Size the thread pool of the plain-def routes (per event loop, so set at startup).
        anyio.to_thread.current_default_thread_limiter().total_tokens = settings.worker_threads
        compile_in_background()  # the nonlinear engine, before its first request
        yield

    app = FastAPI(
        lifespan=lifespan,
        title="Olley",
        version=__version__,
        description=DESCRIPTION,
        openapi_url=f"{API_PREFIX}/openapi.json",
        generate_unique_id_function=operation_id,
        docs_url=None,  # served from local files by install_offline_docs, not from a CDN
        redoc_url=None,
    )
    install_offline_docs(app)
    app.state.settings = settings
    for router in ROUTERS:
        app.include_router(
            router,
            prefix=API_PREFIX,
            dependencies=[Depends(check_acceptable)],
            responses=NOT_ACCEPTABLE,
        )
    install_error_handlers(app)
    if settings.cors_allow_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.cors_allow_origins,
            allow_methods=["GET", "POST"],
            allow_headers=["*"],
        )
    # The size limit outermost: the cache reads only bodies within it.
    app.add_middleware(ResponseCacheMiddleware, max_bytes=settings.response_cache_bytes)
    app.add_middleware(BodySizeLimitMiddleware, max_body_bytes=settings.max_body_bytes)
    return app
