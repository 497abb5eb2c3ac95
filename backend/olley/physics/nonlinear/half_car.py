"""The half car with nonlinear axles, driving over a road (lecture slides "Pitch and bounce" and
"wheelbase filtering"; Wong Fig 7.7; Gillespie ch. 5).

The same answer as :func:`olley.physics.simulation.simulate_half_car` (its
:class:`~olley.physics.simulation.HalfCarSimulation`), by the batched RK4 engine, with each
axle's corner readouts. An axle's block describes one of its two corners: the half car's values
are axle totals, so the block's forces count twice.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from olley.physics._checks import finite, positive
from olley.physics.half_car.model import HalfCar, half_car_matrices, static_axle_loads_n
from olley.physics.nonlinear.corners import (
    CornerReadouts,
    corner_readouts,
    drive,
    sampled_extremes,
)
from olley.physics.nonlinear.elements import Nonlinear
from olley.physics.nonlinear.engine import BatchRun
from olley.physics.nonlinear.model import LINEAR_CORNER, half_car_spec
from olley.physics.roads import Road, road_elevation_m
from olley.physics.simulation import SIGNAL_NAMES, HalfCarSimulation
from olley.physics.simulation.engine import sample_count

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class CornerRun:
    """One axle's corner: its damper, stops and tire over the samples, and what a tuner reads.

    Attributes
    ----------
    damper_velocity_m_s, damper_force_n : ndarray
        At the damper: r ẋ [m/s] and F(r ẋ) [N] (the linear damper's c ẋ at the wheel).
    bump_stop_force_n, rebound_stop_force_n : ndarray
        At the stops [N], ≥ 0.
    readouts : CornerReadouts
        Contact and stop times, damper energy, the velocity histogram.
    sub_steps : int
        RK4 steps per sample of the run.
    """

    damper_velocity_m_s: FloatArray
    damper_force_n: FloatArray
    bump_stop_force_n: FloatArray
    rebound_stop_force_n: FloatArray
    readouts: CornerReadouts
    sub_steps: int


def simulate_half_car_nonlinear(
    car: HalfCar,
    road: Road,
    speed_m_s: float,
    duration_s: float,
    time_step_s: float = 0.001,
    start_distance_m: float = 0.0,
    front: Nonlinear | None = None,
    rear: Nonlinear | None = None,
    seat_position_m: float | None = None,
) -> tuple[HalfCarSimulation, dict[str, CornerRun]]:
    """Simulate the half car with nonlinear axles over a road at constant speed.

    Parameters
    ----------
    car, road, speed_m_s, duration_s, time_step_s, start_distance_m, seat_position_m
        As :func:`olley.physics.simulation.simulate_half_car`.
    front, rear : Nonlinear, optional
        Each axle's corner; None: a linear one (its damping, no stops, the tire glued).

    Returns
    -------
    (HalfCarSimulation, dict of str to CornerRun)
        The signals of the linear simulation (extremes and lift-off over the samples) and the
        ``"front"`` and ``"rear"`` corners.

    References
    ----------
    Lecture slides "Pitch and bounce" and "wheelbase filtering"; Wong Fig 7.7; Gillespie ch. 5.
    """
    positive("speed_m_s", speed_m_s)
    finite("start_distance_m", start_distance_m)
    positive("duration_s", duration_s)
    positive("time_step_s", time_step_s)
    samples = sample_count(duration_s, time_step_s)
    corners = (front or LINEAR_CORNER, rear or LINEAR_CORNER)
    spec = half_car_spec(car, *corners)
    mats = half_car_matrices(car)
    length = car.wheelbase_m
    z0 = road_elevation_m(road, np.array([start_distance_m, start_distance_m - length]))
    q0 = np.asarray(np.linalg.solve(mats.stiffness, mats.road_stiffness @ z0), np.float64)
    run = drive(
        spec, [road, road], [0.0, -length], speed_m_s, samples, time_step_s, start_distance_m, q0
    )
    time_s = np.arange(samples, dtype=np.float64) * time_step_s
    distance = start_distance_m + speed_m_s * time_s
    signals = _signals(car, run)
    acc = run.acceleration[0]
    seat = None
    if seat_position_m is not None:
        seat = acc[:, 0] - finite("seat_position_m", seat_position_m) * acc[:, 1]
    static = spec.static_load_n
    runs = _corner_runs(car, corners, run, time_s, time_step_s)
    for values in (*signals.values(), *(() if seat is None else (seat,))):
        if not np.all(np.isfinite(values)):
            raise ValueError("the simulated response overflows a float; use less extreme values")
    extremes = {name: sampled_extremes(time_s, signals[name]) for name in SIGNAL_NAMES}
    if seat is not None:
        extremes["seat_acceleration_m_s2"] = sampled_extremes(time_s, seat)
    front_air, rear_air = (~runs[n].readouts.in_contact for n in ("front", "rear"))
    simulation = HalfCarSimulation(
        time_s=time_s,
        front_distance_m=distance,
        road_front_m=road_elevation_m(road, distance),
        road_rear_m=road_elevation_m(road, distance - length),
        **{name: signals[name].copy() for name in SIGNAL_NAMES},
        seat_acceleration_m_s2=seat,
        front_static_load_n=float(static[0]),
        rear_static_load_n=float(static[1]),
        front_lift_off=front_air,
        rear_lift_off=rear_air,
        extremes=extremes,
        front_lift_off_time_s=runs["front"].readouts.first_lift_off_time_s,
        rear_lift_off_time_s=runs["rear"].readouts.first_lift_off_time_s,
    )
    return simulation, runs


def _corner_runs(
    car: HalfCar,
    corners: tuple[Nonlinear, Nonlinear],
    run: BatchRun,
    time_s: FloatArray,
    time_step_s: float,
) -> dict[str, CornerRun]:
    """Each axle's corner of a half-car run (a corner's linear damping: half the axle's)."""
    loads = static_axle_loads_n(car)
    return {
        name: corner_run(run, c, corners[c], 0.5 * axle.damping_n_s_per_m, loads[c], time_s)
        for c, (name, axle) in enumerate((("front", car.front), ("rear", car.rear)))
    }


def corner_run(
    run: BatchRun,
    c: int,
    block: Nonlinear,
    damping_n_s_per_m: float,
    static_load_n: float,
    time_s: FloatArray,
) -> CornerRun:
    """Corner c of a one-design run: its damper (the curve's, or the linear damping c ẋ at
    the wheel, c v_d / r² at the damper), its stops and its readouts."""
    corner, tire = run.corner[0], run.tire[0]
    velocity = corner[:, c, 0]
    force = corner[:, c, 1]
    if block.damper is None:
        force = damping_n_s_per_m * velocity / block.motion_ratio**2
    power = force * velocity
    h = float(time_s[1] - time_s[0])
    energy = (
        float(run.damper_energy_j[0, -1, c])
        if block.damper is not None
        else float(np.sum(0.5 * (power[1:] + power[:-1])) * h)
    )
    readouts = corner_readouts(
        time_s, velocity, corner[:, c, 2], corner[:, c, 3], tire[:, c], static_load_n, energy
    )
    return CornerRun(velocity, force, corner[:, c, 2], corner[:, c, 3], readouts, run.sub_steps)


def _signals(car: HalfCar, run: BatchRun) -> dict[str, FloatArray]:
    """The half car's :data:`SIGNAL_NAMES` of a run: the coordinates, the corners' travels and
    tire forces, the body's accelerations at the CG and over each axle (z̈ ∓ l θ̈)."""
    state, acc, corner, tire = run.state[0], run.acceleration[0], run.corner[0], run.tire[0]
    l_f, l_r = car.front_axle_to_cg_m, car.rear_axle_to_cg_m
    return {
        "bounce_m": state[:, 0],
        "pitch_rad": state[:, 1],
        "front_wheel_m": state[:, 2],
        "rear_wheel_m": state[:, 3],
        "front_suspension_travel_m": corner[:, 0, 4],
        "rear_suspension_travel_m": corner[:, 1, 4],
        "front_tire_force_n": tire[:, 0],
        "rear_tire_force_n": tire[:, 1],
        "body_acceleration_m_s2": acc[:, 0],
        "front_body_acceleration_m_s2": acc[:, 0] - l_f * acc[:, 1],
        "rear_body_acceleration_m_s2": acc[:, 0] + l_r * acc[:, 1],
    }
