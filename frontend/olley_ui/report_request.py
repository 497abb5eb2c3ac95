"""The setup's report request: :func:`report_request` turns a setup into the one
``HalfCarReportRequest`` a slider change sends (or its later sections, once the sliders rest).

Pure Python (no viser, no HTTP). The road of the simulation, its duration, the random road, the
tire's first harmonic and the full car (each wheel half an axle of the half car) are derived
from the setup here; the quarter car of each axle, the pitch-bounce vehicle and every other
number come from the API.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any, Final

from olley_shared.schemas.full_car import FullCarAxle, FullCarVehicle
from olley_shared.schemas.half_car import (
    Axle,
    BumpRoad,
    PotholeRoad,
    RandomRoad,
    SineRoad,
    StepRoad,
)
from olley_shared.schemas.report import (
    FULL_CAR_SECTIONS,
    REPORT_SECTIONS,
    HalfCarReportRequest,
    ReportFullCar,
    ReportRandom,
    ReportSection,
    ReportSimulation,
    ReportStudy,
)
from olley_shared.schemas.road import PsdModel
from olley_shared.schemas.tire import TireParameters
from olley_shared.vocabulary import Tracks

from olley_ui.setup import BUMP_START_M, Setup

DRIVER_SEAT_Y_M: Final = 0.35
"""The seat of the full car's curves and random response: the driver's, 0.35 m left of the
centre line (a left-hand-drive car; half a seat's spacing of some 0.7 m), over the CG: there
the body's roll is felt as well as its bounce."""
SETTLE_TIME_S = 3.5
"""Time simulated after the rear wheel has passed the obstacle [s]."""
SINE_DURATION_S = 6.0
"""Simulated duration on a sine road [s]."""
RANDOM_DURATION_S = 8.0
"""Simulated duration on a random road [s]."""
RANDOM_SEED = 1
"""Seed of the random road of the animation (the same seed gives the same road)."""
RANDOM_STEP_M = 0.05
"""Sample spacing of the random road [m] (up to 10 cycle/m, the band of the random response)."""
RESPONSE_POINTS = 400
"""Points of the random-response grid: 0.01-10 cycle/m on a log grid (the PSD plot)."""
ISO2631_EXPOSURE_H = 1.0
"""Exposure time of the ISO 2631 (1978) boundaries drawn on the ride plot [h]."""
TIME_STEP_S = 0.005
"""Output time step of the simulation [s] (wheel hop at ~10 Hz: 20 samples per period)."""
FREQUENCY_GRID: Final[dict[str, Any]] = {
    "f_min_hz": 0.1,
    "f_max_hz": 30.0,
    "points": 300,
    "spacing": "log",
}
"""Frequency grid of every curve: 0.1 to 30 Hz covers the body (~1 Hz) and wheel-hop (~10 Hz)
modes of road vehicles (lecture: ride is 0-25 Hz)."""
STUDY_GRID: Final[dict[str, Any]] = {
    "f_min_hz": 0.1,
    "f_max_hz": 30.0,
    "points": 200,
    "spacing": "log",
}
LATER_SECTIONS: Final[tuple[ReportSection, ...]] = (
    "parameter_study",
    "ride_limit",
    "full_car_random_response",
)
"""The sections asked for in a change's later request, once the sliders rest: the
ride-limiting speed (a search over speeds, some 8 ms), the parameter study (five frequency
responses, the largest section: a quarter of the report's bytes) and the full car's random
response (two tracks and their coherence, some 12 ms: as long as the half car's whole report)."""
SLIDER_SECTIONS: Final[tuple[ReportSection, ...]] = tuple(
    s for s in REPORT_SECTIONS if s not in LATER_SECTIONS
)
"""The sections of a change's report: everything else the dashboard shows."""


def psd_model(setup: Setup) -> PsdModel:
    """The chosen road PSD model: an ISO 8608 class or the power law."""
    return setup.iso8608 if setup.psd_kind == "iso8608" else setup.power_law


def psd_label(setup: Setup) -> str:
    """The road PSD in words, e.g. ``"ISO 8608 class C"``."""
    if setup.psd_kind == "iso8608":
        return f"ISO 8608 class {setup.iso8608.road_class}"
    law = setup.power_law
    return f"power law G = {law.g_m3 * 1e6:.4g}·10⁻⁶ m³, w = {law.p1:.3g}"


def random_road_start_m(setup: Setup) -> float:
    """Where the random road begins [m]: 5 m behind the rear wheel's start (at −L)."""
    return -round(setup.wheelbase_m + 5.0, 1)


def random_road_length_m(setup: Setup) -> float:
    """Length of the random road [m]: what the front wheel covers, plus 10 m (whole metres, so
    that small speed changes keep the same road)."""
    covered = setup.speed_m_s * RANDOM_DURATION_S - random_road_start_m(setup)
    return float(math.ceil(covered + 10.0))


def road_input(setup: Setup) -> BumpRoad | PotholeRoad | StepRoad | SineRoad | RandomRoad:
    """The road of the simulation: the chosen kind's model (a random road of the chosen PSD)."""
    kind = setup.road_kind
    if kind == "random":
        return RandomRoad(
            kind="random",
            psd=psd_model(setup),
            seed=RANDOM_SEED,
            length_m=random_road_length_m(setup),
            step_m=RANDOM_STEP_M,
            start_m=random_road_start_m(setup),
        )
    road: BumpRoad | PotholeRoad | StepRoad | SineRoad = getattr(setup, kind)
    return road


def simulation_duration_s(setup: Setup) -> float:
    """How long to simulate: until the car has settled after the obstacle (or 6 s on a sine)."""
    kind = setup.road_kind
    if kind == "random":
        return RANDOM_DURATION_S
    if kind == "sine" or setup.speed_m_s <= 0.0:  # (no speed: the request is refused for it)
        return SINE_DURATION_S
    length = 0.0 if kind == "step" else getattr(setup, kind).length_m
    return (BUMP_START_M + length + setup.wheelbase_m) / setup.speed_m_s + SETTLE_TIME_S


def tire_parameters(setup: Setup) -> TireParameters:
    """The tire of the report: the setup's, its first harmonic from the chosen source."""
    if setup.tire_force_source == "force":
        t = setup.tire
        return TireParameters(
            rolling_radius_m=t.rolling_radius_m,
            imbalance_kg_m=t.imbalance_kg_m,
            first_harmonic_force_n=setup.tire_first_harmonic_force_n,
            harmonics=t.harmonics,
        )
    return setup.tire


def report_request(
    setup: Setup, sections: Iterable[ReportSection] = SLIDER_SECTIONS
) -> HalfCarReportRequest:
    """The ``HalfCarReportRequest`` of the setup: everything the dashboard shows, or the parts in
    ``sections`` (the parameter study only when one is chosen, the full car's sections only with
    the full car).

    The seat is over the CG; the random response is integrated over 0.01-10 cycle/m.
    """
    study = (
        None
        if setup.study_parameter == "none"
        else ReportStudy(parameter=setup.study_parameter, axle="front", **STUDY_GRID)
    )
    full = setup.model == "full"
    return HalfCarReportRequest(
        vehicle=setup.vehicle,
        speed_m_s=setup.speed_m_s,
        seat_position_m=0.0,
        roll_frequency_hz=setup.roll_frequency_hz if setup.roll_frequency_hz > 0.0 else None,
        road=road_input(setup),
        simulation=ReportSimulation(
            duration_s=round(simulation_duration_s(setup), 3), time_step_s=TIME_STEP_S
        ),
        psd=psd_model(setup),
        random=ReportRandom(
            n_min_cycles_per_m=0.01,
            n_max_cycles_per_m=10.0,
            points=RESPONSE_POINTS,
            include_psd=False,  # the ride plot shows the third-octave bands, not the PSD
        ),
        limits_exposure_time_h=ISO2631_EXPOSURE_H,
        study=study,
        tire=tire_parameters(setup),
        full_car=ReportFullCar(
            vehicle=full_car_vehicle(setup),
            tracks=road_tracks(setup),
            coherence=setup.full.coherence,
            seat_y_m=DRIVER_SEAT_Y_M,
        )
        if full
        else None,
        sections=[
            s
            for s in sections
            if (s != "parameter_study" or study is not None)
            and (full or s not in FULL_CAR_SECTIONS)
        ],
        **FREQUENCY_GRID,
    )


def _per_wheel(axle: Axle, anti_roll_bar_n_m_per_rad: float) -> FullCarAxle:
    return FullCarAxle(
        unsprung_mass_kg=axle.unsprung_mass_kg / 2.0,
        spring_rate_n_per_m=axle.spring_rate_n_per_m / 2.0,
        damping_n_s_per_m=axle.damping_n_s_per_m / 2.0,
        tire_rate_n_per_m=axle.tire_rate_n_per_m / 2.0,
        tire_damping_n_s_per_m=axle.tire_damping_n_s_per_m / 2.0,
        anti_roll_bar_rate_n_m_per_rad=anti_roll_bar_n_m_per_rad,
    )


def full_car_vehicle(setup: Setup) -> FullCarVehicle:
    """The full car of the setup: each axle's wheel gets half the half car's axle values (the
    half car's axles hold both wheels), so the full car on identical tracks rides as the half
    car; the tracks, the roll inertia and the anti-roll bars are the full car's own."""
    v, f = setup.vehicle, setup.full
    return FullCarVehicle(
        sprung_mass_kg=v.sprung_mass_kg,
        pitch_radius_of_gyration_m=v.pitch_radius_of_gyration_m,
        roll_radius_of_gyration_m=f.roll_radius_of_gyration_m,
        front_axle_to_cg_m=v.front_axle_to_cg_m,
        rear_axle_to_cg_m=v.rear_axle_to_cg_m,
        front_track_m=f.front_track_m,
        rear_track_m=f.rear_track_m,
        front=_per_wheel(v.front, f.front_anti_roll_bar_n_m_per_rad),
        rear=_per_wheel(v.rear, f.rear_anti_roll_bar_n_m_per_rad),
    )


def road_tracks(setup: Setup) -> Tracks:
    """The tracks the road is under: the chosen ones, both for a random road."""
    return "both" if setup.road_kind == "random" else setup.full.tracks


def same_excitation(a: Setup, b: Setup) -> bool:
    """True when two setups drive the same road at the same speed.

    The road's excitation frequency (V/λ, or V/length of a bump) depends on nothing else, so
    the API's figure for one setup holds for the other: a spring or a mass slider does not
    make the dashboard forget it while the new setup computes.
    """
    return a.speed_m_s == b.speed_m_s and road_input(a) == road_input(b)
