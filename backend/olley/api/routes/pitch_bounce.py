"""``/api/v1/pitch-bounce/...``: the 2-dof pitch-bounce model (Wong Fig 7.7), Olley's rules."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.pitch_bounce import (
    LECTURE_PITCH_BOUNCE,
    PitchBounceModesRequest,
    PitchBounceModesResponse,
)

from olley.api.responses import ERROR_RESPONSES, json_response
from olley.api.services import pitch_bounce

router = APIRouter(prefix="/pitch-bounce", tags=["pitch-bounce"])


@router.post(
    "/modes",
    response_model=PitchBounceModesResponse,
    responses=ERROR_RESPONSES,
    summary="Pitch and bounce frequencies, oscillation centres and Olley's rules",
)
def modes(
    body: Annotated[
        PitchBounceModesRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "Lecture example: 0.89 Hz and 1.04 Hz, l0 −2.095 m and +0.844 m",
                    "value": {"vehicle": LECTURE_PITCH_BOUNCE},
                },
                "lecture-with-roll": {
                    "summary": "Lecture example with a 1.0 Hz roll frequency (rule 4 assessed)",
                    "value": {"vehicle": LECTURE_PITCH_BOUNCE, "roll_frequency_hz": 1.0},
                },
                "preset": {
                    "summary": "The sedan preset's pitch-bounce model, by its key",
                    "value": {"preset": "sedan", "roll_frequency_hz": 1.2},
                },
            }
        ),
    ],
) -> Response:
    """D1, D2, D3; the uncoupled bounce and pitch frequencies; the two coupled modes (lowest
    first) with their oscillation centres (null where undefined) and character; Olley's four
    rules (rule 4 "not assessed", ``passed: null``, without ``roll_frequency_hz``); and the
    numbers of rule 1 (lecture slide "Olley's rules": "rear suspension frequency must be greater
    than the front one", the stiffness centre "at least 6,5% of the wheelbase behind the CG"):
    the front and rear ride frequencies, their ratio and the stiffness centre's position."""
    return json_response(pitch_bounce.modes(body))
