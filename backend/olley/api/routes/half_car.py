"""``/api/v1/half-car/...``: the 4-dof half car (bounce, pitch, front and rear wheel hop).

- ``/modes``: the 4 modes (frequency, damping ratio, shape, character);
- ``/equivalents``: the quarter car of each axle and the pitch-bounce vehicle of the half car;
- ``/frequency-response``: the response at speed V, the rear input delayed by L/V;
- ``/simulate``: the exact time-domain response over a road input (bump, pothole, step, sine or
  samples), capped at ``Settings.max_simulation_samples`` samples.
"""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from olley_shared.schemas.half_car import (
    LECTURE_HALF_CAR,
    HalfCarEquivalentsResponse,
    HalfCarFrequencyRequest,
    HalfCarFrequencyResponse,
    HalfCarModesResponse,
    HalfCarSimulationRequest,
    HalfCarSimulationResponse,
    HalfCarVehicleRequest,
)
from olley_shared.schemas.random_response import HalfCarRandomRequest, HalfCarRandomResponse
from olley_shared.schemas.report import HalfCarReport, HalfCarReportRequest

from olley.api.deps import MediaTypeDep, SettingsDep
from olley.api.responses import CURVE_RESPONSES, ERROR_RESPONSES, curve_response, json_response
from olley.api.services import half_car
from olley.api.services import report as reports

router = APIRouter(prefix="/half-car", tags=["half car"])


@router.post(
    "/modes",
    response_model=HalfCarModesResponse,
    responses=ERROR_RESPONSES,
    summary="The four modes of the half car",
)
def modes(
    body: Annotated[
        HalfCarVehicleRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "Lecture pitch-bounce car completed into a half car",
                    "value": {"vehicle": LECTURE_HALF_CAR},
                },
                "preset": {
                    "summary": "The same car by its preset key",
                    "value": {"preset": "lecture-half-car"},
                },
            }
        ),
    ],
) -> Response:
    """Bounce, pitch, front and rear wheel hop: damped frequency, damping ratio, undamped
    frequency, normalised shape, character and oscillation centre, by increasing frequency."""
    return json_response(half_car.modes(body))


@router.post(
    "/equivalents",
    response_model=HalfCarEquivalentsResponse,
    responses=ERROR_RESPONSES,
    summary="The quarter car of each axle and the pitch-bounce vehicle of the half car",
)
def equivalents(
    body: Annotated[
        HalfCarVehicleRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "Lecture half car: ride rates 35 and 38 kN/m",
                    "value": {"vehicle": LECTURE_HALF_CAR},
                }
            }
        ),
    ],
) -> Response:
    """Per-axle quarter cars (sprung mass m_s l_r/L at the front, m_s l_f/L at the rear, the
    axle's unsprung mass, spring, damper and tire, both wheels together) and the pitch-bounce
    body on the ride rates k_s k_tr/(k_s + k_tr). A corner has the same frequencies as its axle's
    quarter car but half its loads."""
    return json_response(half_car.equivalents(body))


@router.post(
    "/frequency-response",
    response_model=HalfCarFrequencyResponse,
    responses=CURVE_RESPONSES,
    summary="Frequency response at speed V with the wheelbase delay (JSON or CSV)",
)
def frequency_response(
    body: Annotated[
        HalfCarFrequencyRequest,
        Body(
            openapi_examples={
                "lecture": {
                    "summary": "Lecture half car at 20 m/s, seat at the CG",
                    "value": {
                        "vehicle": LECTURE_HALF_CAR,
                        "speed_m_s": 20.0,
                        "seat_position_m": 0.0,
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
    """Bounce, pitch, seat acceleration, wheel hops, suspension travels and dynamic tire loads
    per metre of road at the front wheel (the rear wheel sees it L/V later), as magnitude and
    phase [deg]. ``Accept: text/csv`` gives one row per frequency."""
    return curve_response(half_car.frequency_response(body), media)


_SIMULATE_EXAMPLES = {
    "bump": {
        "summary": "Lecture half car over a 5 cm, 0.5 m bump at 10 m/s",
        "value": {
            "vehicle": LECTURE_HALF_CAR,
            "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 5.0},
            "speed_m_s": 10.0,
            "duration_s": 3.0,
            "time_step_s": 0.005,
        },
    },
    "step": {
        "summary": "Lecture half car up a 3 cm step at 15 m/s, rising over a tire's "
        "contact length (0.1 m)",
        "value": {
            "vehicle": LECTURE_HALF_CAR,
            "road": {
                "kind": "step",
                "height_m": 0.03,
                "start_m": 5.0,
                "rise_length_m": 0.1,
            },
            "speed_m_s": 15.0,
            "duration_s": 3.0,
            "time_step_s": 0.005,
        },
    },
    "sine": {
        "summary": "Lecture half car on a 10 m sine road at 10 m/s (1 Hz)",
        "value": {
            "vehicle": LECTURE_HALF_CAR,
            "road": {"kind": "sine", "amplitude_m": 0.01, "wavelength_m": 10.0},
            "speed_m_s": 10.0,
            "duration_s": 5.0,
            "time_step_s": 0.005,
        },
    },
    "samples": {
        "summary": "A sampled profile: a 2 cm ramp up then down",
        "value": {
            "vehicle": LECTURE_HALF_CAR,
            "road": {
                "kind": "samples",
                "distance_m": [0.0, 5.0, 6.0, 7.0],
                "elevation_m": [0.0, 0.0, 0.02, 0.0],
            },
            "speed_m_s": 10.0,
            "duration_s": 2.0,
            "time_step_s": 0.005,
        },
    },
}
"""The /docs examples of ``/half-car/simulate``: a bump, a step, a sine and a sampled profile."""


@router.post(
    "/simulate",
    response_model=HalfCarSimulationResponse,
    responses=CURVE_RESPONSES,
    summary="Time-domain response over a road input (JSON or CSV)",
)
def simulate(
    body: Annotated[
        HalfCarSimulationRequest,
        Body(openapi_examples=_SIMULATE_EXAMPLES),
    ],
    settings: SettingsDep,
    media: MediaTypeDep,
) -> Response:
    """Road under each wheel, bounce, pitch, wheel hops, suspension travels, dynamic tire forces,
    static loads and lift-off flags, one value per time step; ``excitation_frequency_hz`` is V/λ
    (sine) or V/ℓ (bump, pothole), null otherwise.

    The values at each time are those of the continuous road, whatever ``time_step_s``: a bump,
    pothole, step or sine is integrated in closed form (a bump shorter than a time step still
    moves the car), and a sampled or random profile is the line between its own samples, not
    between the time samples. ``extremes`` (each signal's smallest and largest value, and when)
    and the lift-off times are found between the samples too, so they do not depend on
    ``time_step_s``; a lift-off flag says the tire left the ground during the step that ends at
    its sample. A step rises over ``rise_length_m`` (default 0.1 m, a tire's contact length);
    a zero rise on a tire with damping has no finite tire force: 422. Over the sample cap: 422.
    CSV (``Accept: text/csv``) holds the per-time-step columns, lift-off as 1/0."""
    return curve_response(half_car.simulate(body, settings.max_simulation_samples), media)


_REPORT_TIRE = {
    "rolling_radius_m": 0.3,
    "imbalance_kg_m": 0.004,
    "radial_runout_m": 0.0005,
    "radial_runout_kind": "free",
    "tire_rate_n_per_m": 200_000.0,
    "harmonics": 4,
}


@router.post(
    "/report",
    response_model=HalfCarReport,
    responses=ERROR_RESPONSES,
    summary="Everything of one design in one request: modes, curves, simulation, comfort",
)
def report(
    body: Annotated[
        HalfCarReportRequest,
        Body(
            openapi_examples={
                "everything": {
                    "summary": "Lecture half car at 20 m/s: every section, over a 5 cm bump, on "
                    "an ISO 8608 class C road, studying the front unsprung mass",
                    "value": {
                        "vehicle": LECTURE_HALF_CAR,
                        "speed_m_s": 20.0,
                        "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5},
                        "simulation": {"duration_s": 3.0, "time_step_s": 0.005},
                        "psd": {"kind": "iso8608", "road_class": "C"},
                        "random": {"points": 400},
                        "study": {"parameter": "unsprung_mass_kg", "points": 200},
                        "tire": _REPORT_TIRE,
                        "f_min_hz": 0.1,
                        "f_max_hz": 30.0,
                        "points": 300,
                    },
                },
                "readouts": {
                    "summary": "Only the modes: equivalents, quarter cars, pitch-bounce with "
                    "Olley's rules, half-car modes",
                    "value": {
                        "vehicle": LECTURE_HALF_CAR,
                        "speed_m_s": 20.0,
                        "roll_frequency_hz": 1.1,
                        "sections": [
                            "equivalents",
                            "quarter_cars",
                            "pitch_bounce",
                            "half_car_modes",
                        ],
                    },
                },
                "ride-limit": {
                    "summary": "The ride-limiting speed alone, on a class E road",
                    "value": {
                        "vehicle": LECTURE_HALF_CAR,
                        "speed_m_s": 20.0,
                        "psd": {"kind": "iso8608", "road_class": "E"},
                        "sections": ["ride_limit"],
                    },
                },
            }
        ),
    ],
    settings: SettingsDep,
) -> Response:
    """Every section asked for in ``sections`` (default all): the equivalents; each axle's
    quarter car, its modes and curves; pitch-bounce with Olley's rules; the half-car modes; the
    wheelbase-filter and half-car curves; the simulation over ``road``; the parameter study;
    the random response on ``psd`` with its third-octave band r.m.s.; the Janeway and ISO 2631
    limits at the third-octave centres; the tire table of each axle; the ride-limiting speed.
    With ``full_car``, also the full car's modes (roll frequency, roll-stiffness split, Olley's
    rule 4 computed), its in-phase and anti-phase responses, its random response on two tracks
    and its simulation over the road under the tracks it names.

    Each section is exactly the answer of its single endpoint for the same input (the field
    descriptions say which), computed in one process. A section this input does not allow (the
    random response of an undamped car, say) is listed in ``refused`` with the API's message,
    and the others are answered. ``ride_limit`` (a search over speeds) takes the longest: the
    dashboard asks for it in a second request once the sliders rest."""
    return json_response(reports.report(body, settings.max_simulation_samples))


@router.post(
    "/random-response",
    tags=["random response"],
    response_model=HalfCarRandomResponse,
    responses=ERROR_RESPONSES,
    summary="Half car on a road PSD, rear input delayed by L/V",
)
def random_response(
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
