"""``GET /api/v1/presets``: named vehicles (the lecture's examples and typical cars)."""

from __future__ import annotations

from fastapi import APIRouter, Response
from olley_shared.schemas.presets import PresetsResponse

from olley.api.responses import json_response
from olley.api.services import presets as service

router = APIRouter(tags=["presets"])

_PRESETS = service.presets()


@router.get("/presets", response_model=PresetsResponse, summary="Named vehicles")
def presets() -> Response:
    """The lecture's two worked examples, then a typical small car, sedan, sports car, SUV and
    light truck. Each preset holds the quarter-car, half-car and pitch-bounce parameters, a roll
    frequency where known, and in ``sources`` the origin of or the assumption behind every value.
    ``dampers`` holds real damper tables with their sources, for a nonlinear corner.
    """
    return json_response(_PRESETS)
