"""``/api/v1/quarter-car/...``: the 2-dof quarter car (lecture slides "Quarter car model").

This module is the pattern for every router: schema in, one core call, schema out.
"""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.nonlinear import (
    QuarterCarMonteCarloRequest,
    QuarterCarMonteCarloResponse,
    QuarterCarSimulationRequest,
    QuarterCarSimulationResponse,
)
from olley_shared.schemas.quarter_car import (
    LECTURE_QUARTER_CAR,
    QuarterCarFrequencyRequest,
    QuarterCarFrequencyResponse,
    QuarterCarModesRequest,
    QuarterCarModesResponse,
    QuarterCarParameterStudyRequest,
    QuarterCarParameterStudyResponse,
)
from olley_shared.schemas.random_response import QuarterCarRandomRequest, QuarterCarRandomResponse

from olley.api.deps import MediaTypeDep, SettingsDep
from olley.api.responses import (
    CURVE_RESPONSES,
    ERROR_RESPONSES,
    curve_columns,
    curve_response,
    json_response,
)
from olley.api.services import quarter_car

router = APIRouter(prefix="/quarter-car", tags=["quarter car"])

_LECTURE_DAMPED = {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 7580.0}


@router.post(
    "/modes",
    response_model=QuarterCarModesResponse,
    responses=ERROR_RESPONSES,
    summary="Body and wheel-hop frequencies, damped modes",
)
def modes(
    body: Annotated[
        QuarterCarModesRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "Lecture example: 1.044 Hz body, 10.53 Hz wheel hop",
                    "value": {"vehicle": LECTURE_QUARTER_CAR},
                },
                "lecture-damped": {
                    "summary": "Lecture example with ζ ≈ 0.3 damping",
                    "value": _LECTURE_DAMPED,
                },
            }
        ),
    ],
) -> Response:
    """Undamped body and wheel-hop frequencies, exact (characteristic equation) and approximate
    (k*/m_s and (k_s + k_tr)/m_us), and the damped modes from the eigenvalues, body first."""
    return json_response(quarter_car.modes(body))


@router.post(
    "/frequency-response",
    response_model=QuarterCarFrequencyResponse,
    responses=CURVE_RESPONSES,
    summary="Frequency response to a road displacement (JSON or CSV)",
)
def frequency_response(
    body: Annotated[
        QuarterCarFrequencyRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "Lecture quarter car, 400 log-spaced points 0.1-30 Hz",
                    "value": {
                        "vehicle": _LECTURE_DAMPED,
                        "f_min_hz": 0.1,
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
    """Body, wheel, suspension travel, tire deflection, body acceleration and dynamic tire load
    per metre of road, each as magnitude and phase [deg]. ``Accept: text/csv`` gives one row per
    frequency with the same column names."""
    return curve_response(quarter_car.frequency_response(body), media)


@router.post(
    "/parameter-study",
    response_model=QuarterCarParameterStudyResponse,
    responses=CURVE_RESPONSES,
    summary="The frequency response for each value of one parameter (JSON or CSV)",
)
def study(
    body: Annotated[
        QuarterCarParameterStudyRequest,
        Body(
            openapi_examples={
                "unsprung-mass": {
                    "summary": "Lecture: effect of the unsprung mass",
                    "value": {
                        "vehicle": _LECTURE_DAMPED,
                        "parameter": "unsprung_mass_kg",
                        "values": [90.5, 181.0, 362.0],
                        "f_min_hz": 0.5,
                        "f_max_hz": 30.0,
                        "points": 200,
                        "spacing": "log",
                    },
                },
                "damping": {
                    "summary": "Lecture: effect of the damping",
                    "value": {
                        "vehicle": LECTURE_QUARTER_CAR,
                        "parameter": "damping_n_s_per_m",
                        "values": [0.0, 2500.0, 7580.0, 15000.0],
                        "f_min_hz": 0.5,
                        "f_max_hz": 30.0,
                        "points": 200,
                        "spacing": "log",
                    },
                },
            }
        ),
    ],
    media: MediaTypeDep,
) -> Response:
    """One quarter-car frequency response per value of ``parameter`` (the others unchanged).

    CSV (``Accept: text/csv``) is in long format: columns ``value_index``, ``value``, then the
    columns of the frequency response; one row per value and frequency."""
    response = quarter_car.parameter_study_answer(body)
    return curve_response(response, media, csv_columns=lambda: _long_format(response))


def _long_format(response: QuarterCarParameterStudyResponse) -> dict[str, list[object]]:
    columns: dict[str, list[object]] = {"value_index": [], "value": []}
    for index, item in enumerate(response.responses):
        curves = curve_columns(item)
        n = len(item.frequency_hz)
        columns["value_index"].extend([index] * n)
        columns["value"].extend([item.value] * n)
        for name, values in curves.items():
            columns.setdefault(name, []).extend(values)
    return columns


@router.post(
    "/random-response",
    tags=["random response"],
    response_model=QuarterCarRandomResponse,
    responses=ERROR_RESPONSES,
    summary="Quarter car on a road PSD: r.m.s. comfort and road-holding figures",
)
def random_response(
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


_SIMULATE_EXAMPLES = {
    "linear": {
        "summary": "The sedan's quarter car over a 5 cm bump at 10 m/s: the linear car, exact",
        "value": {
            "preset": "sedan",
            "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 2.0},
            "speed_m_s": 10.0,
            "duration_s": 2.0,
        },
    },
    "nonlinear": {
        "summary": "A digressive damper, both stops and a motion ratio of 1.3 through an 8 cm "
        "pothole at 12 m/s",
        "value": {
            "vehicle": {
                "sprung_mass_kg": 400.0,
                "unsprung_mass_kg": 40.0,
                "spring_rate_n_per_m": 25000.0,
                "tire_rate_n_per_m": 200000.0,
                "nonlinear": {
                    "motion_ratio": 1.3,
                    "damper": {
                        "kind": "digressive",
                        "compression_n_s_per_m": [2500.0, 600.0],
                        "rebound_n_s_per_m": [5000.0, 1500.0],
                        "compression_knee_m_s": 0.1,
                        "rebound_knee_m_s": 0.1,
                    },
                    "bump_stop": {"gap_m": 0.03, "rate_n_per_m": 200000.0},
                    "rebound_stop": {"gap_m": 0.04, "rate_n_per_m": 100000.0},
                },
            },
            "road": {"kind": "pothole", "depth_m": 0.08, "length_m": 0.6, "start_m": 2.0},
            "speed_m_s": 12.0,
            "duration_s": 1.5,
        },
    },
    "hmmwv": {
        "summary": "Chrono's HMMWV front shock (a damper preset) on a heavier corner over a "
        "10 cm bump at 15 m/s",
        "value": {
            "vehicle": {
                "sprung_mass_kg": 600.0,
                "unsprung_mass_kg": 80.0,
                "spring_rate_n_per_m": 60000.0,
                "tire_rate_n_per_m": 400000.0,
                "nonlinear": {
                    "motion_ratio": 0.6,
                    "damper": {"kind": "preset", "key": "hmmwv-front-shock"},
                    "bump_stop": {
                        "gap_m": 0.05,
                        "rate_n_per_m": 300000.0,
                        "cubic_rate_n_per_m3": 1e8,
                    },
                },
            },
            "road": {"kind": "bump", "height_m": 0.1, "length_m": 0.8, "start_m": 2.0},
            "speed_m_s": 15.0,
            "duration_s": 1.5,
        },
    },
}


@router.post(
    "/simulate",
    response_model=QuarterCarSimulationResponse,
    responses=CURVE_RESPONSES,
    summary="Time-domain response over a road, linear or with a nonlinear corner (JSON or CSV)",
)
def simulate(
    body: Annotated[QuarterCarSimulationRequest, Body(openapi_examples=_SIMULATE_EXAMPLES)],
    settings: SettingsDep,
    media: MediaTypeDep,
) -> Response:
    """The quarter car driving over a road at constant speed, one value per ``time_step_s``
    (default 1 ms): body, wheel, travel, the body's acceleration, the damper's velocity and
    force, the stops' forces, the dynamic tire force and whether the tire is on the road; the
    airborne and stop-contact times, the damper's energy and its velocity histogram.

    Without ``vehicle.nonlinear`` the car is the linear one, integrated exactly (extremes found
    between the samples). With it: a damper curve (a table, a digressive law or a damper preset
    of ``GET /presets``), bump and rebound stops, a motion ratio and a tire that leaves the road,
    by fourth-order Runge–Kutta at the time step, cut finer where a stop or the damper is stiff
    (``sub_steps``). CSV (``Accept: text/csv``) holds the per-sample columns."""
    return curve_response(quarter_car.simulate(body, settings.max_simulation_samples), media)


_MONTE_CARLO_EXAMPLES = {
    "linear": {
        "summary": "The sedan's linear quarter car on class C at 20 m/s: 4 roads of 200 m",
        "value": {
            "preset": "sedan",
            "road": {"kind": "iso8608", "road_class": "C"},
            "speed_m_s": 20.0,
            "realizations": 4,
            "length_m": 200.0,
        },
    },
    "stops": {
        "summary": "A corner with a 1 cm bump-stop gap and lift-off on class F at 25 m/s",
        "value": {
            "vehicle": {**_LECTURE_DAMPED, "nonlinear": {
                "bump_stop": {"gap_m": 0.01, "rate_n_per_m": 500000.0}}},
            "road": {"kind": "iso8608", "road_class": "F"},
            "speed_m_s": 25.0,
            "realizations": 4,
            "length_m": 200.0,
            "seed": 1,
        },
    },
}  # fmt: skip


@router.post(
    "/monte-carlo",
    response_model=QuarterCarMonteCarloResponse,
    responses=ERROR_RESPONSES,
    summary="Monte Carlo over realizations of a road PSD: the nonlinear car's random figures",
)
def monte_carlo(
    body: Annotated[QuarterCarMonteCarloRequest, Body(openapi_examples=_MONTE_CARLO_EXAMPLES)],
) -> Response:
    """The quarter car, linear or with its nonlinear corner, driven over ``realizations`` roads
    synthesised from the PSD in the band [n_min, n_max] (random phases, each road its own seed
    drawn from ``seed``: the same seed, the same answer). Each road gives time averages after a
    2 s run-in; ``metrics`` holds each figure's mean and 95 % confidence interval (Student's t).
    For a linear car the interval holds ``/quarter-car/random-response``'s closed form. The
    realizations run as one batch of the compiled engine."""
    return json_response(quarter_car.monte_carlo(body))
