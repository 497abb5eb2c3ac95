"""``/api/v1/quarter-car/sweep`` and ``/api/v1/half-car/sweep``: design sweeps.

A grid of designs (the cartesian product of the swept parameters' values) on a road PSD: every
figure of the random response per design, the comfort–road-holding Pareto front, the designs that
meet the constraints, the best design and a continuous optimum; JSON, or CSV with
``Accept: text/csv``. Up to the foreground limit the request answers itself; a larger sweep needs
``"run": "background"`` and answers 202 with a job (see :mod:`olley.api.routes.jobs`).
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.sweep import (
    HalfCarSweepRequest,
    HalfCarSweepResponse,
    JobAccepted,
    QuarterCarSweepRequest,
    QuarterCarSweepResponse,
)
from olley_shared.vocabulary import MAX_BACKGROUND_DESIGNS, MAX_FOREGROUND_DESIGNS

from olley.api.config import Settings
from olley.api.deps import MediaTypeDep, SettingsDep
from olley.api.responses import CSV, ERROR_RESPONSES, raw_json_response
from olley.api.services import sweeps

router = APIRouter(tags=["design sweeps"])

SWEEP_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {
        "description": "The sweep as JSON, or as CSV (one row per design) with `Accept: text/csv`.",
        "content": {"text/csv": {"schema": {"type": "string"}}},
    },
    202: {
        "model": JobAccepted,
        "description": 'With "run": "background": the job, and where to follow it.',
    },
    **ERROR_RESPONSES,
}

_LIMITS = (
    f"Up to {MAX_FOREGROUND_DESIGNS} designs the request answers itself; up to "
    f'{MAX_BACKGROUND_DESIGNS} with "run": "background" (202 and a job); a larger grid is a 422 '
    "that names the limit."
)

QUARTER_DESCRIPTION = (
    """Every design of the grid on the road PSD at its speed: the figures of
    `/quarter-car/random-response` (one list of N values each), computed exactly and at once
    (pole–residue form, closed-form band integrals for ISO 8608 roads). `pareto_front`: the
    designs not dominated in (`weighted_body_acceleration_rms_m_s2`,
    `dynamic_to_static_load_ratio`). With `constraints`: `feasible`, the front among the feasible
    designs, and `best`, the feasible design of lowest `objective`; `optimum`: SLSQP over the
    swept numeric ranges from the best design.
"""
    + _LIMITS
)

HALF_DESCRIPTION = (
    """The quarter-car sweep's answer for the half car, with the figures of
    `/half-car/random-response`: per axle with a prefix (`front.suspension_travel_rms_m`), and
    the worse axle's travel, load ratio and lift-off probability without. The Pareto front is in
    (`weighted_seat_acceleration_rms_m_s2`, `dynamic_to_static_load_ratio` of the worse axle).
"""
    + _LIMITS
)


def _answer(body: sweeps.SweepRequest, settings: Settings, media: str) -> Response:
    answered = sweeps.sweep(body, settings)
    if isinstance(answered, JobAccepted):
        return Response(
            content=answered.model_dump_json(),
            status_code=202,
            media_type="application/json",
            headers={"Location": answered.status_url},
        )
    if media == CSV:
        return Response(content=answered.csv(), media_type="text/csv; charset=utf-8")
    return raw_json_response(answered.content())


@router.post(
    "/quarter-car/sweep",
    response_model=QuarterCarSweepResponse,
    responses=SWEEP_RESPONSES,
    summary="Sweep quarter-car designs: figures, Pareto front, best design, optimum",
    description=QUARTER_DESCRIPTION,
)
def quarter_car_sweep(
    body: Annotated[
        QuarterCarSweepRequest,
        Body(
            openapi_examples={
                "carpet": {
                    "summary": "Spring rate × damping on class C at 20 m/s, travel ≤ 15 mm r.m.s.",
                    "value": QuarterCarSweepRequest.model_config["json_schema_extra"]["examples"][
                        0
                    ],
                },
                "road-and-speed": {
                    "summary": "Damping × road class × speed",
                    "value": {
                        "vehicle": {
                            "sprung_mass_kg": 400.0,
                            "unsprung_mass_kg": 40.0,
                            "spring_rate_n_per_m": 20000.0,
                            "tire_rate_n_per_m": 200000.0,
                            "damping_n_s_per_m": 1500.0,
                        },
                        "road": {"kind": "iso8608", "road_class": "C"},
                        "speed_m_s": 20.0,
                        "parameters": {
                            "damping_n_s_per_m": [800.0, 1500.0, 3000.0],
                            "road_class": ["B", "C", "D"],
                            "speed_m_s": [10.0, 20.0, 30.0],
                        },
                    },
                },
            }
        ),
    ],
    settings: SettingsDep,
    media: MediaTypeDep,
) -> Response:
    """The designs of the grid on the road PSD (see the description)."""
    return _answer(body, settings, media)


@router.post(
    "/half-car/sweep",
    response_model=HalfCarSweepResponse,
    responses=SWEEP_RESPONSES,
    summary="Sweep half-car designs: figures per axle, Pareto front, best design, optimum",
    description=HALF_DESCRIPTION,
)
def half_car_sweep(
    body: Annotated[
        HalfCarSweepRequest,
        Body(
            openapi_examples={
                "dampers": {
                    "summary": "Front damping × rear spring rate, lecture half car, class C",
                    "value": HalfCarSweepRequest.model_config["json_schema_extra"]["examples"][0],
                },
            }
        ),
    ],
    settings: SettingsDep,
    media: MediaTypeDep,
) -> Response:
    """The half-car designs of the grid on the road PSD (see the description)."""
    return _answer(body, settings, media)
