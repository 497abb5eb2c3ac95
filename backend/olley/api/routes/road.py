"""``/api/v1/road/...``: road roughness PSDs, ISO 8608 classes, synthetic and measured profiles.

References: lecture "Road profile"; ISO 8608:1995 (see :mod:`olley.physics.road_psd`).
"""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.road import (
    Iso8608ClassOut,
    RoadClassifyRequest,
    RoadClassifyResponse,
    RoadProfileRequest,
    RoadProfileResponse,
    RoadPsdRequest,
    RoadPsdResponse,
)

from olley.api.deps import MediaTypeDep
from olley.api.responses import CURVE_RESPONSES, ERROR_RESPONSES, curve_response, json_response
from olley.api.services import road

router = APIRouter(prefix="/road", tags=["road"])


@router.get(
    "/iso8608-classes",
    response_model=list[Iso8608ClassOut],
    summary="ISO 8608 road classes A–H with their bounds",
)
def iso8608_classes() -> list[Iso8608ClassOut]:
    """Gd(n0 = 0.1 cycle/m) = 16·4^k × 10⁻⁶ m³ (k = 0..7), bounds half and twice."""
    return road.iso8608_classes()


@router.post(
    "/psd",
    response_model=RoadPsdResponse,
    responses=CURVE_RESPONSES,
    summary="Road PSD S(n), and S(f) at a speed (JSON or CSV)",
)
def psd(
    body: Annotated[
        RoadPsdRequest,
        Body(
            openapi_examples={
                "class-c": {
                    "summary": "ISO 8608 class C at 20 m/s",
                    "value": {
                        "model": {"kind": "iso8608", "road_class": "C"},
                        "speed_m_s": 20.0,
                    },
                }
            }
        ),
    ],
    media: MediaTypeDep,
) -> Response:
    """S(n) on a log grid of spatial frequencies; with ``speed_m_s``, also f = nV and
    S(f) = S(n)/V (lecture: S(f) = G V^(p−1)/f^p)."""
    return curve_response(road.psd(body), media)


@router.post(
    "/profile",
    response_model=RoadProfileResponse,
    responses=CURVE_RESPONSES,
    summary="A seeded random profile with a given PSD (JSON or CSV)",
)
def profile(
    body: Annotated[
        RoadProfileRequest,
        Body(
            openapi_examples={
                "class-c": {
                    "summary": "200 m of ISO 8608 class C road, 0.1 m steps, seed 1",
                    "value": {
                        "model": {"kind": "iso8608", "road_class": "C"},
                        "length_m": 200.0,
                        "step_m": 0.1,
                        "seed": 1,
                        "method": "ifft",
                    },
                },
                "power-law": {
                    "summary": "Two-slope power law (p1 = 2, p2 = 1.5) by a sum of harmonics",
                    "value": {
                        "model": {
                            "kind": "power_law",
                            "g_m3": 64e-6,
                            "n0_cycles_per_m": 0.1,
                            "p1": 2.0,
                            "p2": 1.5,
                        },
                        "length_m": 100.0,
                        "step_m": 0.25,
                        "seed": 7,
                        "method": "harmonics",
                    },
                },
            }
        ),
    ],
    media: MediaTypeDep,
) -> Response:
    """A profile synthesised by inverse FFT or by a sum of harmonics with random phases; the same
    seed gives the same profile. At most ``MAX_PROFILE_SAMPLES`` samples."""
    return curve_response(road.profile(body), media)


_EXAMPLE_DISTANCE_M, _EXAMPLE_ELEVATION_M = road.example_profile()
_EXAMPLE_CSV = "distance_m,elevation_m\n" + "\n".join(
    f"{x:g},{z:g}" for x, z in zip(_EXAMPLE_DISTANCE_M, _EXAMPLE_ELEVATION_M, strict=True)
)


@router.post(
    "/classify",
    response_model=RoadClassifyResponse,
    responses=ERROR_RESPONSES,
    summary="PSD of a measured profile, fitted G and p, ISO 8608 class",
)
def classify(
    body: Annotated[
        RoadClassifyRequest,
        Body(
            openapi_examples={
                "csv": {
                    "summary": "A measured profile as CSV text (distance_m, elevation_m)",
                    "value": {"csv": _EXAMPLE_CSV},
                },
                "lists": {
                    "summary": "The same profile as two lists",
                    "value": {
                        "distance_m": _EXAMPLE_DISTANCE_M,
                        "elevation_m": _EXAMPLE_ELEVATION_M,
                    },
                },
            }
        ),
    ],
) -> Response:
    """Welch PSD of the profile, least-squares log-log fit of G (at n0 = 0.1 cycle/m) and p
    over the fit band, and the ISO 8608 class of G."""
    return json_response(road.classify(body))
