"""The engine shared by the half car and the full car: checks, the inner grid, the run over
an analytic road or a sampled profile, the outputs and their extremes (Gillespie Fig 5.29 and
Fig 5.35; Wong Fig 7.3 and Fig 7.7; Van Loan 1978).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from olley_shared.vocabulary import (
    MAX_SIMULATION_SAMPLES,
)

from olley.physics._checks import finite, positive
from olley.physics.roads import (
    ImpulsiveStepError,
    Road,
    RoadPiece,
    SampledProfile,
    Step,
    road_elevation_m,
    road_pieces,
)
from olley.physics.simulation.analytic_road import analytic_run
from olley.physics.simulation.extremes import SignalExtremes, search_extremes
from olley.physics.simulation.sampled_road import sampled_run
from olley.physics.simulation.stepping import BoolArray, FloatArray, LinearModel, Run

MAX_INNER_STEPS = 100_000
"""Most steps of the inner grid; above it the grid is coarsened (the samples stay exact, the
extremes between them are then found on fewer points)."""
_POINTS_PER_PERIOD = 8  # inner grid: points per period of the fastest mode and of the road


def _inner_grid(
    model: LinearModel,
    pieces: tuple[RoadPiece, ...] | None,
    speed_m_s: float,
    samples: int,
    time_step_s: float,
) -> int:
    """Inner steps per time step: at least 8 per period of the fastest mode and of an analytic
    road (V/ℓ, V/λ); at most MAX_INNER_STEPS in all. (A sampled profile needs no finer grid:
    its kinks are integrated exactly wherever they fall, :func:`sampled_run`.)"""
    with np.errstate(over="ignore", invalid="ignore"):
        fastest = float(np.max(np.abs(np.linalg.eigvals(model.a))))
    shortest = 2.0 * math.pi / fastest if fastest > 0.0 else math.inf
    if pieces is not None:
        wavenumber = max(piece.wavenumber_rad_per_m for piece in pieces)
        if wavenumber > 0.0:
            shortest = min(shortest, 2.0 * math.pi / (wavenumber * speed_m_s))
    target = shortest / _POINTS_PER_PERIOD
    cap = max(1, MAX_INNER_STEPS // (samples - 1))
    if not math.isfinite(target) or target <= 0.0:
        return cap
    return max(1, min(cap, math.ceil(time_step_s / target - 1e-9)))


@dataclass(frozen=True)
class Simulated:
    """What :func:`simulate` gives: the samples, the road, the outputs and their extremes."""

    time_s: FloatArray
    front_distance_m: FloatArray
    road_inputs_m: FloatArray
    outputs: FloatArray
    lowest: FloatArray
    highest: FloatArray
    t_low: FloatArray
    t_high: FloatArray
    flags: BoolArray
    lift_off: list[float | None]


def sample_count(duration_s: float, time_step_s: float) -> int:
    """floor(T/h) + 1 samples, checked against :data:`MAX_SIMULATION_SAMPLES`."""
    steps = duration_s / time_step_s
    if steps < 1.0 - 1e-9:
        raise ValueError("duration_s must be at least one time_step_s")
    if not steps + 1e-9 < MAX_SIMULATION_SAMPLES:
        raise ValueError(
            f"duration_s/time_step_s + 1 = {math.floor(steps + 1e-9) + 1} samples exceeds the "
            f"limit of {MAX_SIMULATION_SAMPLES}; use a longer time step or a shorter duration"
        )
    return math.floor(steps + 1e-9) + 1


def _road_pieces_checked(
    roads: list[Road], tire_damped: bool
) -> list[tuple[RoadPiece, ...] | None]:
    """The analytic pieces of each road (None for a sampled profile), refusing a step with no
    rise on a damped tire and two different roads of which one is sampled."""
    pieces = [road_pieces(road) for road in roads]
    for road, road_piece_list in zip(roads, pieces, strict=True):
        zero_rise = road_piece_list is not None and len(road_piece_list) == 2
        if isinstance(road, Step) and tire_damped and zero_rise:
            raise ImpulsiveStepError()
    sampled = [p is None for p in pieces]
    if any(sampled) and not all(road is roads[0] for road in roads):
        raise ValueError(
            "a sampled or random profile must be the road under every wheel (one profile); "
            "two different roads must both be analytic (bump, pothole, step, sine)"
        )
    return pieces


def _run(
    model: LinearModel,
    roads: list[Road],
    pieces: list[tuple[RoadPiece, ...] | None],
    wheels: list[float],
    speed_m_s: float,
    x0: FloatArray,
    samples: int,
    time_step_s: float,
) -> Run:
    """The exact run over a sampled profile or over the analytic pieces of the roads."""
    sampled = any(p is None for p in pieces)
    every_piece = None if sampled else tuple(p for wheel in pieces if wheel for p in wheel)
    per_sample = _inner_grid(model, every_piece, speed_m_s, samples, time_step_s)
    inner_step = time_step_s / per_sample
    if sampled:
        road = roads[0]
        assert isinstance(road, SampledProfile)
        return sampled_run(model, road, wheels, speed_m_s, x0, samples, inner_step, per_sample)
    analytic = [p for p in pieces if p is not None]
    return analytic_run(model, analytic, wheels, speed_m_s, x0, samples, inner_step, per_sample)


def simulate(
    model: LinearModel,
    static_state: Callable[[FloatArray], FloatArray],
    roads: list[Road],
    offsets_m: list[float],
    tire_damped: bool,
    speed_m_s: float,
    duration_s: float,
    time_step_s: float,
    start_distance_m: float,
    floors: FloatArray,
) -> Simulated:
    """Drive a model whose inputs are roads under its wheels, exactly: the engine of
    :func:`simulate_half_car` and :func:`simulate_full_car` (Gillespie Fig 5.29 and Fig 5.35).

    Input w of the model is ``roads[w]`` at x_f + ``offsets_m[w]`` (the rear wheels L behind).
    ``static_state`` maps the inputs at t = 0 to the static displacements q (the first half of
    the state); ``floors`` are the outputs' lift-off bounds. A sampled profile must be the road of
    every input (one profile, the wheels L apart).
    """
    positive("speed_m_s", speed_m_s)
    positive("duration_s", duration_s)
    positive("time_step_s", time_step_s)
    finite("start_distance_m", start_distance_m)
    samples = sample_count(duration_s, time_step_s)
    pieces = _road_pieces_checked(roads, tire_damped)
    time_s = np.arange(samples, dtype=np.float64) * time_step_s
    front_distance = start_distance_m + speed_m_s * time_s
    elevations = np.stack(
        [
            road_elevation_m(road, front_distance + o)
            for road, o in zip(roads, offsets_m, strict=True)
        ],
        axis=1,
    )
    wheels = [start_distance_m + o for o in offsets_m]
    n = model.a.shape[0] // 2
    with np.errstate(over="ignore", invalid="ignore"):  # checked below
        x0 = np.zeros(2 * n)
        x0[:n] = static_state(elevations[0])
        run = _run(model, roads, pieces, wheels, speed_m_s, x0, samples, time_step_s)
        inputs = np.concatenate([elevations, run.road_velocity], axis=1)
        outputs = run.states @ model.c.T + inputs @ model.d.T
        lowest, highest, t_low, t_high, flags, lift_off = search_extremes(
            model, run, floors, samples
        )
    if not (
        np.all(np.isfinite(run.states))
        and np.all(np.isfinite(outputs))
        and np.all(np.isfinite(lowest))
        and np.all(np.isfinite(highest))
    ):
        raise ValueError("the simulated response overflows a float; use less extreme values")
    flags[0] = outputs[0] < floors  # the first sample: the state itself, no step before it
    return Simulated(
        time_s,
        front_distance,
        elevations,
        outputs,
        lowest,
        highest,
        t_low,
        t_high,
        flags,
        lift_off,
    )


def signal_extremes(run: Simulated, names: Sequence[str]) -> dict[str, SignalExtremes]:
    """The extremes of the first ``len(names)`` outputs of a run, by name."""
    return {
        name: SignalExtremes(
            float(run.lowest[k]), float(run.highest[k]), float(run.t_low[k]), float(run.t_high[k])
        )
        for k, name in enumerate(names)
    }
