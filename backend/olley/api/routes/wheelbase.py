"""``/api/v1/wheelbase-filter``: bounce and pitch excitation by wavelength (Gillespie Fig 5.29)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.wheelbase import WheelbaseFilterRequest, WheelbaseFilterResponse

from olley.api.deps import MediaTypeDep
from olley.api.responses import CURVE_RESPONSES, curve_response
from olley.api.services import pitch_bounce

router = APIRouter(tags=["wheelbase filter"])


@router.post(
    "/wheelbase-filter",
    response_model=WheelbaseFilterResponse,
    responses=CURVE_RESPONSES,
    summary="Wheelbase filtering: bounce and pitch gains (JSON or CSV)",
)
def filter_gains(
    body: Annotated[
        WheelbaseFilterRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "Lecture pitch-bounce car (L = 2.815 m) at 20 m/s",
                    "value": {
                        "wheelbase_m": 2.815,
                        "speed_m_s": 20.0,
                        "f_min_hz": 0.5,
                        "f_max_hz": 30.0,
                        "points": 400,
                        "spacing": "log",
                    },
                }
            }
        ),
    ],
    media: MediaTypeDep,
) -> Response:
    """Bounce gain |cos(πL/λ)| and pitch gain |sin(πL/λ)| over the grid, with the wavelengths
    that excite only bounce (λ = L/k) or only pitch (λ = 2L/(2k+1)) in the grid's range. The CSV
    (``Accept: text/csv``) holds the per-frequency columns only; the JSON carries the lists of
    wavelengths too."""
    return curve_response(pitch_bounce.wheelbase_filter_answer(body), media)
