"""The full car with nonlinear axles, driving with a road under one or both tracks (Wong
Fig 7.3; lecture "Pitch and bounce"; Gillespie ch. 5).

The same answer as :func:`olley.physics.simulation.simulate_full_car` (its
:class:`~olley.physics.simulation.FullCarSimulation`), by the batched RK4 engine, with each
corner's readouts. An axle's block applies to both of its corners (per-wheel values).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from olley_shared.vocabulary import FULL_CAR_CORNERS, FULL_CAR_SIGNAL_NAMES, Tracks

from olley.physics._checks import finite, positive
from olley.physics.full_car.model import FullCar, full_car_matrices
from olley.physics.nonlinear.corners import drive, sampled_extremes
from olley.physics.nonlinear.elements import Nonlinear
from olley.physics.nonlinear.engine import BatchRun
from olley.physics.nonlinear.half_car import CornerRun, corner_run
from olley.physics.nonlinear.model import LINEAR_CORNER, full_car_spec
from olley.physics.roads import Road, road_elevation_m
from olley.physics.simulation import FullCarSimulation
from olley.physics.simulation.engine import sample_count
from olley.physics.simulation.full_car_simulation import body_points, corner_roads

FloatArray = NDArray[np.float64]


def simulate_full_car_nonlinear(
    car: FullCar,
    road: Road,
    speed_m_s: float,
    duration_s: float,
    tracks: Tracks = "both",
    time_step_s: float = 0.001,
    start_distance_m: float = 0.0,
    right_road: Road | None = None,
    seat_position_m: tuple[float, float] | None = None,
    front: Nonlinear | None = None,
    rear: Nonlinear | None = None,
) -> tuple[FullCarSimulation, dict[str, CornerRun]]:
    """Simulate the full car with nonlinear axles (each block on both corners of its axle).

    Parameters
    ----------
    car, road, speed_m_s, duration_s, tracks, time_step_s, start_distance_m, right_road,
    seat_position_m
        As :func:`olley.physics.simulation.simulate_full_car`.
    front, rear : Nonlinear, optional
        Each axle's corners; None: linear ones.

    Returns
    -------
    (FullCarSimulation, dict of str to CornerRun)
        The signals (extremes and lift-off over the samples) and each corner of
        :data:`FULL_CAR_CORNERS`.

    References
    ----------
    Wong Fig 7.3; lecture "Pitch and bounce"; Gillespie ch. 5.
    """
    positive("speed_m_s", speed_m_s)
    finite("start_distance_m", start_distance_m)
    positive("duration_s", duration_s)
    positive("time_step_s", time_step_s)
    samples = sample_count(duration_s, time_step_s)
    roads, offsets = corner_roads(road, right_road, tracks, car.wheelbase_m)
    length = car.wheelbase_m
    spec = full_car_spec(car, front or LINEAR_CORNER, rear or LINEAR_CORNER)
    mats = full_car_matrices(car)
    z0 = np.array(
        [
            0.0 if r is None else float(road_elevation_m(r, np.array([start_distance_m + o]))[0])
            for r, o in zip(roads, offsets, strict=True)
        ]
    )
    q0 = np.asarray(np.linalg.solve(mats.stiffness, mats.road_stiffness @ z0), np.float64)
    run = drive(spec, roads, offsets, speed_m_s, samples, time_step_s, start_distance_m, q0)
    time_s = np.arange(samples, dtype=np.float64) * time_step_s
    signals = _signals(car, run, seat_position_m)
    blocks = (front or LINEAR_CORNER,) * 2 + (rear or LINEAR_CORNER,) * 2
    axles = [axle for _, _, axle, _ in car.corners()]
    runs = {
        name: corner_run(
            run, c, blocks[c], axles[c].damping_n_s_per_m, float(spec.static_load_n[c]), time_s
        )
        for c, name in enumerate(FULL_CAR_CORNERS)
    }
    distance = start_distance_m + speed_m_s * time_s
    simulation = FullCarSimulation(
        time_s=time_s,
        front_distance_m=distance,
        road_front_m=road_elevation_m(road, distance),
        road_rear_m=road_elevation_m(road, distance - length),
        tracks=tracks,
        signals=signals,
        static_loads_n=tuple(float(w) for w in spec.static_load_n),  # type: ignore[arg-type]
        lift_off={name: ~runs[name].readouts.in_contact for name in FULL_CAR_CORNERS},
        lift_off_time_s={
            name: runs[name].readouts.first_lift_off_time_s for name in FULL_CAR_CORNERS
        },
        extremes={name: sampled_extremes(time_s, v) for name, v in signals.items()},
    )
    return simulation, runs


def _signals(
    car: FullCar, run: BatchRun, seat_position_m: tuple[float, float] | None
) -> dict[str, FloatArray]:
    """:data:`FULL_CAR_SIGNAL_NAMES` of a run (and the seat's acceleration with a seat): the
    coordinates, the corners' travels and tire forces, the body points' z̈ − x θ̈ + y φ̈."""
    state, acc, corner, tire = run.state[0], run.acceleration[0], run.corner[0], run.tire[0]
    points = body_points(car, seat_position_m)
    at = np.column_stack([np.ones(len(points)), -points[:, 0], points[:, 1]])
    accelerations = acc[:, :3] @ at.T  # (samples, points): z̈ − x θ̈ + y φ̈
    names = FULL_CAR_SIGNAL_NAMES
    values = np.column_stack([state[:, :7], corner[:, :, 4], tire, accelerations])
    if not np.all(np.isfinite(values)):
        raise ValueError("the simulated response overflows a float; use less extreme values")
    signals = {name: values[:, k].copy() for k, name in enumerate(names)}
    if seat_position_m is not None:
        signals["seat_acceleration_m_s2"] = values[:, len(names)].copy()
    return signals
