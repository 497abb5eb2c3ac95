"""Dependencies of the routes, as ``Annotated`` aliases (``SettingsDep``, ``MediaTypeDep``)."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, HTTPException, Request
from fastapi.routing import APIRoute

from olley.api.config import Settings
from olley.api.responses import (
    MediaType,
    acceptable,
    offered_media_types,
    preferred_media_type,
)

# The dependencies are ``async def``: they do no blocking work, and FastAPI would otherwise run
# each one in the thread pool, a thread hop per dependency per request.


async def get_settings(request: Request) -> Settings:
    """The settings the app was built with (:func:`olley.api.main.create_app`)."""
    settings: Settings = request.app.state.settings
    return settings


async def get_media_type(request: Request) -> MediaType:
    """``"text/csv"`` when the request's Accept header prefers CSV, else ``"application/json"``."""
    return preferred_media_type(request.headers.get("accept"))


async def check_acceptable(request: Request) -> None:
    """406 when the ``Accept`` header admits none of the types the operation can answer with
    (JSON, and CSV where it offers CSV), naming those types; a router-wide dependency."""
    route = request.scope.get("route")
    offered = (
        offered_media_types(route.responses)
        if isinstance(route, APIRoute)
        else ("application/json",)
    )
    accept = request.headers.get("accept")
    if not acceptable(accept, offered):
        raise HTTPException(
            status_code=406,
            detail=f"Accept: {accept!r} admits none of the types this operation answers with: "
            f"{', '.join(offered)}",
        )


SettingsDep = Annotated[Settings, Depends(get_settings)]
"""The app's :class:`~olley.api.config.Settings`."""
MediaTypeDep = Annotated[MediaType, Depends(get_media_type)]
"""The negotiated answer format of a curve endpoint: JSON (default) or CSV."""
