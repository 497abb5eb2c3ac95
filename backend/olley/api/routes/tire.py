"""``/api/v1/tire/...``: tire and wheel non-uniformities (lecture "Wheels and tires")."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.tire import (
    TireNonuniformityRequest,
    TireNonuniformityResponse,
)

from olley.api.responses import ERROR_RESPONSES, json_response
from olley.api.services import tire

router = APIRouter(prefix="/tire", tags=["tire"])


@router.post(
    "/nonuniformity",
    response_model=TireNonuniformityResponse,
    responses=ERROR_RESPONSES,
    summary="Imbalance force, radial force harmonics and critical speeds",
)
def nonuniformity(
    body: Annotated[
        TireNonuniformityRequest,
        Body(
            openapi_examples={
                "free-runout": {
                    "summary": "Free (dimensional) runout 0.5 mm on the lecture quarter car's "
                    "tire (704 kN/m): F1 = 0.7 × runout × rate = 246.4 N; 30 m/s, critical "
                    "speeds for its 1.04 Hz body and 10.5 Hz wheel hop",
                    "value": {
                        "speed_m_s": 30.0,
                        "rolling_radius_m": 0.3,
                        "imbalance_kg_m": 0.004,
                        "radial_runout_m": 0.0005,
                        "radial_runout_kind": "free",
                        "tire_rate_n_per_m": 704_000.0,
                        "harmonics": 4,
                        "body_frequency_hz": 1.044,
                        "wheel_hop_frequency_hz": 10.53,
                    },
                },
                "loaded-runout": {
                    "summary": "Loaded radial runout 0.5 mm on the same tire: F1 = runout × rate "
                    "= 352 N",
                    "value": {
                        "speed_m_s": 30.0,
                        "rolling_radius_m": 0.3,
                        "imbalance_kg_m": 0.004,
                        "radial_runout_m": 0.0005,
                        "radial_runout_kind": "loaded",
                        "tire_rate_n_per_m": 704_000.0,
                        "harmonics": 4,
                        "body_frequency_hz": 1.044,
                        "wheel_hop_frequency_hz": 10.53,
                    },
                },
                "direct": {
                    "summary": "First harmonic given directly (100 N), orders 2 and 3 given",
                    "value": {
                        "speed_m_s": 25.0,
                        "rolling_radius_m": 0.31,
                        "first_harmonic_force_n": 100.0,
                        "harmonics": 3,
                        "higher_harmonic_forces_n": [60.0, 30.0],
                        "wheel_hop_frequency_hz": 10.53,
                    },
                },
            }
        ),
    ],
) -> Response:
    """F = (m r) ω² at V/(2πR); harmonics at k V/(2πR), each further order 30 % lower unless
    given; speeds V = 2πR f_mode / k where a harmonic meets the body or wheel-hop frequency.

    F1 is given, or comes from a radial runout by the lecture's rule for its kind ("Wheels and
    tires", Gillespie Fig 5.6): a free runout gives F1 = 0.7 × runout × tire rate ("In practice it
    is only about 70% of this magnitude"), a loaded radial runout F1 = runout × tire rate ("simply
    multiplying by the radial spring rate of the tire")."""
    return json_response(tire.nonuniformity(body))
