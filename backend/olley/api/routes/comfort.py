"""``/api/v1/comfort/...``: ISO 2631-1 weightings, Janeway limits, evaluation of a record."""

from __future__ import annotations

import math
from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.comfort import (
    EvaluateRequest,
    EvaluateResponse,
    Iso2631BoundariesRequest,
    Iso2631BoundariesResponse,
    JanewayRequest,
    JanewayResponse,
    WeightingRequest,
    WeightingResponse,
)

from olley.api.deps import MediaTypeDep
from olley.api.responses import CURVE_RESPONSES, ERROR_RESPONSES, curve_response, json_response
from olley.api.services import comfort

router = APIRouter(prefix="/comfort", tags=["comfort"])

THIRD_OCTAVES_HZ = [0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0,
                    12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0]  # fmt: skip
"""One-third-octave centre frequencies of ISO 2631-1 Table 3 [Hz] (the examples' grid)."""


def _example_record() -> list[float]:
    """2 s at 100 Hz of the lecture quarter car's body bounce: 0.5 m/s² at 1.04 Hz plus
    0.1 m/s² of wheel hop at 10.5 Hz (the /docs example of /comfort/evaluate)."""
    return [
        round(
            0.5 * math.sin(2 * math.pi * 1.044 * k / 100.0)
            + 0.1 * math.sin(2 * math.pi * 10.53 * k / 100.0),
            4,
        )
        for k in range(200)
    ]


@router.post(
    "/weighting",
    response_model=WeightingResponse,
    responses=CURVE_RESPONSES,
    summary="ISO 2631-1 weighting magnitude Wk or Wd (JSON or CSV)",
)
def weighting(
    body: Annotated[
        WeightingRequest,
        Body(
            openapi_examples={
                "wk": {
                    "summary": "Wk (vertical) at the one-third-octave centres of Table 3",
                    "value": {"weighting": "Wk", "frequency_hz": THIRD_OCTAVES_HZ},
                },
                "wd": {
                    "summary": "Wd (horizontal) at 0.5, 1, 2, 4 and 8 Hz",
                    "value": {"weighting": "Wd", "frequency_hz": [0.5, 1.0, 2.0, 4.0, 8.0]},
                },
            }
        ),
    ],
    media: MediaTypeDep,
) -> Response:
    """|W(j2πf)| of the band-limiting × a–v transition × upward-step filter (ISO 2631-1:1997
    Annex A)."""
    return curve_response(comfort.weighting(body), media)


@router.post(
    "/janeway",
    response_model=JanewayResponse,
    responses=CURVE_RESPONSES,
    summary="Janeway (SAE J6a) comfort limits (JSON or CSV)",
)
def janeway(
    body: Annotated[
        JanewayRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "1 Hz (0.0508 m, lecture), the lecture car's 1.04 Hz body and "
                    "10.5 Hz wheel hop, 20 and 60 Hz",
                    "value": {"frequency_hz": [1.0, 1.044, 6.0, 10.53, 20.0, 60.0]},
                }
            }
        ),
    ],
    media: MediaTypeDep,
) -> Response:
    """Largest comfortable amplitude and acceleration: jerk 12.6 m/s³ (1–6 Hz), acceleration
    0.33 m/s² (6–20 Hz), velocity 2.7 mm/s (20–60 Hz); 0.0508 m at 1 Hz."""
    return curve_response(comfort.janeway(body), media)


@router.post(
    "/iso2631-boundaries",
    response_model=Iso2631BoundariesResponse,
    responses=CURVE_RESPONSES,
    summary="ISO 2631:1978 fatigue-decreased proficiency, exposure limit, reduced comfort",
)
def iso2631_boundaries(
    body: Annotated[
        Iso2631BoundariesRequest,
        Body(
            openapi_examples={
                "8h": {
                    "summary": "8 h exposure (FDP 0.315 m/s² at 4-8 Hz), 1-80 Hz",
                    "value": {
                        "frequency_hz": [f for f in THIRD_OCTAVES_HZ if f >= 1.0],
                        "exposure_time_h": 8.0,
                    },
                },
                "1h": {
                    "summary": "1 h exposure at 1, 4, 8 and 16 Hz",
                    "value": {"frequency_hz": [1.0, 4.0, 8.0, 16.0], "exposure_time_h": 1.0},
                },
            }
        ),
    ],
    media: MediaTypeDep,
) -> Response:
    """Vertical (a_z) boundaries of the older ISO 2631 for an exposure time: FDP from the
    standard's 4–8 Hz levels and frequency shape, exposure limit ×2, reduced comfort ÷3.15."""
    return curve_response(comfort.iso2631_boundaries(body), media)


@router.post(
    "/evaluate",
    response_model=EvaluateResponse,
    responses=ERROR_RESPONSES,
    summary="a_w, comfort words, VDV, crest factor and absorbed power of a record",
)
def evaluate(
    body: Annotated[
        EvaluateRequest,
        Body(
            openapi_examples={
                "lecture-car": {
                    "summary": "2 s of body bounce (1.04 Hz) and wheel hop (10.5 Hz) of the "
                    "lecture quarter car, 100 Hz",
                    "value": {"sample_rate_hz": 100.0, "acceleration_m_s2": _example_record()},
                }
            }
        ),
    ],
) -> Response:
    """The record is weighted with the exact analog ISO 2631-1 Annex A filter (Wk or Wd), applied
    in the frequency domain to the zero-padded record, so the weighting holds at every accepted
    rate up to fs/2.5; then a_w, VDV, crest factor, the Annex C words and the absorbed power
    (Pradko & Lee, its filter applied the same way) are computed."""
    return json_response(comfort.evaluate(body))
