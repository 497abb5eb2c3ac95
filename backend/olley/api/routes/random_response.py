"""``/api/v1/quarter-car/random-response`` and ``/api/v1/half-car/random-response``.

The vehicle on a road PSD at speed V: response PSDs |H|² S(f), r.m.s. values, the Wk-weighted
a_w with its comfort words, and the tire lift-off probability (see
:mod:`olley.physics.random_response`).
"""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.half_car import LECTURE_HALF_CAR
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR
from olley_shared.schemas.random_response import (
    HalfCarRandomRequest,
    HalfCarRandomResponse,
    QuarterCarRandomRequest,
    QuarterCarRandomResponse,
)

from olley.api.responses import ERROR_RESPONSES, json_response
from olley.api.services import half_car, quarter_car

router = APIRouter(tags=["random response"])

_LECTURE_DAMPED = {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 7580.0}
"""The lecture's quarter car with ζ ≈ 0.3 body damping (an undamped car has no r.m.s.)."""


@router.post(
    "/quarter-car/random-response",
    response_model=QuarterCarRandomResponse,
    responses=ERROR_RESPONSES,
    summary="Quarter car on a road PSD: r.m.s. comfort and road-holding figures",
)
def quarter_car_random(
    body: Annotated[
        QuarterCarRandomRequest,
        Body(
            openapi_examples={
                "lecture-class-c": {
                    "summary": "Lecture quarter car (ζ ≈ 0.3), ISO 8608 class C road, 20 m/s",
                    "value": {
                        "vehicle": _LECTURE_DAMPED,
                        "road": {"kind": "iso8608", "road_class": "C"},
                        "speed_m_s": 20.0,
                    },
                },
                "lecture-class-e-psd": {
                    "summary": "Class E road: PSDs and the ride-limiting speed (6 W) too",
                    "value": {
                        "vehicle": _LECTURE_DAMPED,
                        "road": {"kind": "iso8608", "road_class": "E"},
                        "speed_m_s": 15.0,
                        "points": 400,
                        "include_psd": True,
                        "include_ride_limiting_speed": True,
                    },
                },
            }
        ),
    ],
) -> Response:
    """S_y = |H_y|² S(f), S(f) = S(n = f/V)/V, integrated over the band (default 0.01–10
    cycle/m) in closed form on ISO 8608 roads and flat parts (a trapezoid rule refined at each
    resonance for other slopes), so the r.m.s. values do not depend on ``points`` and equal a
    sweep's (`/quarter-car/sweep`) for the same design; lift-off probability Φ(−F_static/σ_F)
    for a Gaussian tire load. An undamped car (damping 0, the default) has an unbounded r.m.s.
    response: 422."""
    return json_response(quarter_car.random_response(body))


@router.post(
    "/half-car/random-response",
    response_model=HalfCarRandomResponse,
    responses=ERROR_RESPONSES,
    summary="Half car on a road PSD, rear input delayed by L/V",
)
def half_car_random(
    body: Annotated[
        HalfCarRandomRequest,
        Body(
            openapi_examples={
                "lecture-class-c": {
                    "summary": "Lecture half car on an ISO 8608 class C road at 20 m/s, seat at "
                    "the CG",
                    "value": {
                        "vehicle": LECTURE_HALF_CAR,
                        "road": {"kind": "iso8608", "road_class": "C"},
                        "speed_m_s": 20.0,
                        "seat_position_m": 0.0,
                    },
                },
                "power-law-psd": {
                    "summary": "Power-law road (G = 1e-6 m³ at n0 = 1, p = 2.5), driver 0.3 m "
                    "ahead of the CG, PSDs of both axles",
                    "value": {
                        "vehicle": LECTURE_HALF_CAR,
                        "road": {
                            "kind": "power_law",
                            "g_m3": 1e-6,
                            "n0_cycles_per_m": 1.0,
                            "p1": 2.5,
                        },
                        "speed_m_s": 25.0,
                        "seat_position_m": 0.3,
                        "points": 400,
                        "include_psd": True,
                    },
                },
            }
        ),
    ],
) -> Response:
    """S_y = |H_f + H_r e^{−jωL/V}|² S(f) (the rear wheel follows the front one); seat comfort
    and road holding per axle."""
    return json_response(half_car.random_response(body))
