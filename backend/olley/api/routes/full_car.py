"""``/api/v1/full-car/...``: the 7-dof full car with roll: modes, equivalents, curves, runs."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.full_car import (
    LECTURE_FULL_CAR,
    FullCarEquivalentsResponse,
    FullCarFrequencyRequest,
    FullCarFrequencyResponse,
    FullCarModesResponse,
    FullCarRandomRequest,
    FullCarRandomResponse,
    FullCarSimulationRequest,
    FullCarSimulationResponse,
    FullCarVehicleRequest,
)
from pydantic import BaseModel

from olley.api.deps import MediaTypeDep, SettingsDep
from olley.api.responses import (
    CSV,
    CURVE_RESPONSES,
    ERROR_RESPONSES,
    csv_response,
    curve_response,
    json_response,
    raw_json_response,
)
from olley.api.services import full_car

router = APIRouter(prefix="/full-car", tags=["full car"])

_EXAMPLES = {
    "sedan": {"summary": "A compact sedan, per wheel", "value": {"vehicle": LECTURE_FULL_CAR}},
    "preset": {"summary": "The typical SUV, by its preset key", "value": {"preset": "suv"}},
}


def _examples(model: type[BaseModel], name: str) -> dict[str, Any]:
    """The request model's own example, for /docs."""
    extra = model.model_config.get("json_schema_extra")
    value = extra["examples"][0] if isinstance(extra, dict) else {}  # type: ignore[index]
    return {name: {"summary": (model.__doc__ or name).split("\n")[0], "value": value}}


@router.post(
    "/modes",
    response_model=FullCarModesResponse,
    responses=ERROR_RESPONSES,
    summary="The seven modes, the roll frequency, the roll-stiffness split, Olley's rules",
)
def modes(body: Annotated[FullCarVehicleRequest, Body(openapi_examples=_EXAMPLES)]) -> Response:
    """Bounce, pitch, roll and the in-phase and anti-phase wheel hops of each axle (damped and
    undamped frequencies, damping ratios, shapes); the roll frequency from the springs, tracks,
    bars and roll inertia; the front's share of the roll stiffness (k t²/2 + K_arb per axle);
    Olley's rules with rule 4 judged on the computed roll frequency."""
    return json_response(full_car.modes(body))


@router.post(
    "/equivalents",
    response_model=FullCarEquivalentsResponse,
    responses=ERROR_RESPONSES,
    summary="The half car of a full car, and each corner's quarter car",
)
def equivalents(
    body: Annotated[FullCarVehicleRequest, Body(openapi_examples=_EXAMPLES)],
) -> Response:
    """The half car (both wheels of each axle: per-wheel values doubled), which the full car
    equals on identical left and right roads; each corner's quarter car (its static share of the
    body on its wheel)."""
    return json_response(full_car.equivalents(body))


@router.post(
    "/frequency-response",
    response_model=FullCarFrequencyResponse,
    responses=CURVE_RESPONSES,
    summary="Responses to in-phase (bounce) or anti-phase (roll) roads at speed V (JSON or CSV)",
)
def frequency_response(
    body: Annotated[
        FullCarFrequencyRequest, Body(openapi_examples=_examples(FullCarFrequencyRequest, "roll"))
    ],
    media: MediaTypeDep,
) -> Response:
    """(K − ω²M + jωC) Q = (K0 + jωC0) Z0 with Z0 = (1, ±1, e, ±e) per metre of left front road,
    e = e^{−jωL/V}: bounce, pitch, roll, the acceleration at the seat (x, y), and each corner's
    suspension travel and dynamic tire load."""
    return curve_response(full_car.frequency_response(body), media)


@router.post(
    "/random-response",
    response_model=FullCarRandomResponse,
    responses=ERROR_RESPONSES,
    summary="Two parallel random tracks: comfort at the seat, roll, road holding per corner",
)
def random_response(
    body: Annotated[
        FullCarRandomRequest, Body(openapi_examples=_examples(FullCarRandomRequest, "isotropic"))
    ],
) -> Response:
    """The tracks split into their half sum and half difference, S_s = S (1 + γ)/2 and
    S_a = S (1 − γ)/2 with γ the tracks' coherency ("identical" 1: exactly the half car,
    "independent" 0, or "isotropic", Dodds & Robson 1973); S_y = |H_s|² S_s + |H_a|² S_a with
    the rear wheels delayed by L/V. The seat's a_w and absorbed power, the pitch and roll
    accelerations, and each corner's travel, dynamic tire load and lift-off probability."""
    return json_response(full_car.random_response(body))


@router.post(
    "/simulate",
    response_model=FullCarSimulationResponse,
    responses=CURVE_RESPONSES,
    summary="Time response over a road under one or both tracks (JSON or CSV)",
)
def simulate(
    body: Annotated[
        FullCarSimulationRequest,
        Body(openapi_examples=_examples(FullCarSimulationRequest, "left-bump")),
    ],
    media: MediaTypeDep,
    settings: SettingsDep,
) -> Response:
    """The road (bump, pothole, step, sine, samples or random, as for the half car) under both
    tracks or under the left or the right wheels only: exact at every sample for an analytic road
    whatever ``time_step_s`` (the half car's engine), each signal's extremes and each tire's
    lift-off found between the samples. Under both tracks a symmetric car equals the half car of
    ``/full-car/equivalents``; a one-sided bump rolls it. CSV holds the per-sample columns."""
    answer = full_car.simulate(body, settings.max_simulation_samples)
    if media == CSV:
        columns = {k: v for k, v in answer.items() if isinstance(v, list)}
        return csv_response(columns)
    return raw_json_response(answer)
