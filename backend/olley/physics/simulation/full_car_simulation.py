"""The full car driving with a road under one or both tracks: the public entry point and its
result (Wong Fig 7.3; lecture "Pitch and bounce", Gillespie Fig 5.35).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from olley_shared.vocabulary import (
    FULL_CAR_CORNERS,
    FULL_CAR_SIGNAL_NAMES,
    Tracks,
)

from olley.physics._checks import finite
from olley.physics.full_car.model import (
    FullCar,
    FullCarMatrices,
    corner_outputs,
    full_car_matrices,
    full_car_state_space,
    static_corner_loads_n,
)
from olley.physics.roads import (
    Road,
)
from olley.physics.simulation.engine import signal_extremes, simulate
from olley.physics.simulation.extremes import SignalExtremes
from olley.physics.simulation.stepping import BoolArray, FloatArray, LinearModel

SEAT = "seat_acceleration_m_s2"
"""The seat's signal, simulated after :data:`FULL_CAR_SIGNAL_NAMES` when a seat is given."""


@dataclass(frozen=True)
class FullCarSimulation:
    """Time history of the full car driving with a road under one or both tracks.

    Attributes
    ----------
    time_s, front_distance_m : ndarray
        As :class:`HalfCarSimulation`'s.
    road_front_m, road_rear_m : ndarray
        The road under the front wheels (x_f) and the rear wheels (x_f − L) of its track(s), the
        left track's when each track has its own road [m].
    tracks : {"both", "left", "right"}
        Which wheels the road is under.
    signals : dict of str to ndarray
        Each signal of :data:`FULL_CAR_SIGNAL_NAMES` at the samples, and the seat's
        (``seat_acceleration_m_s2``) when a seat is given.
    static_loads_n : tuple of 4 float
        Each corner's static tire load [N].
    lift_off : dict of str to ndarray of bool
        Per corner: the tire left the ground in the step that ends at the sample.
    lift_off_time_s : dict of str to float or None
        Per corner: when the tire first leaves the ground [s].
    extremes : dict of str to SignalExtremes
        Each signal's extremes over the continuous time.
    """

    time_s: FloatArray
    front_distance_m: FloatArray
    road_front_m: FloatArray
    road_rear_m: FloatArray
    tracks: Tracks
    signals: dict[str, FloatArray]
    static_loads_n: tuple[float, float, float, float]
    lift_off: dict[str, BoolArray]
    lift_off_time_s: dict[str, float | None]
    extremes: dict[str, SignalExtremes]


TRACK_INPUTS: dict[str, tuple[tuple[float, float], ...]] = {
    "both": ((1.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.0, 1.0)),
    "left": ((1.0, 0.0), (0.0, 0.0), (0.0, 1.0), (0.0, 0.0)),
    "right": ((0.0, 0.0), (1.0, 0.0), (0.0, 0.0), (0.0, 1.0)),
}
"""For each choice of tracks, the corners' roads from the (front, rear) road inputs."""


def _track_roads(
    road: Road, right_road: Road | None, tracks: Tracks, wheelbase_m: float
) -> tuple[FloatArray, list[Road], list[float]]:
    """The corners' roads from the model's inputs (corner × input), the inputs' roads and their
    offsets behind the front wheels (the rear wheels L behind, Gillespie Fig 5.29)."""
    if tracks not in TRACK_INPUTS:
        raise ValueError('tracks must be "both", "left" or "right"')
    if right_road is None:  # one road: the (front, rear) inputs to the corners of the tracks
        combo = np.array(TRACK_INPUTS[tracks])  # (corner, input)
        return combo, [road, road], [0.0, -wheelbase_m]
    if tracks != "both":  # a road per track: each corner its own input
        raise ValueError('a right_road goes with tracks "both" (road left, right_road right)')
    length = wheelbase_m
    return np.eye(4), [road, right_road, road, right_road], [0.0, 0.0, -length, -length]


def corner_roads(
    road: Road, right_road: Road | None, tracks: Tracks, wheelbase_m: float
) -> tuple[list[Road | None], list[float]]:
    """Each corner's road (None: flat) and its offset behind the front wheels, in
    :data:`FULL_CAR_CORNERS` order: :func:`_track_roads` read corner by corner."""
    combo, roads, offsets = _track_roads(road, right_road, tracks, wheelbase_m)
    per_corner: list[Road | None] = []
    behind: list[float] = []
    for c, row in enumerate(combo):
        k = int(np.argmax(row))
        per_corner.append(roads[k] if row[k] else None)
        behind.append(offsets[k] if row[k] else (0.0 if c < 2 else -wheelbase_m))
    return per_corner, behind


def body_points(car: FullCar, seat_m: tuple[float, float] | None) -> FloatArray:
    """(x, y) of the body points whose acceleration is simulated: the CG, the middle of the
    front and of the rear axle, the four corners (:data:`FULL_CAR_CORNERS`), then the seat."""
    if seat_m is not None:
        seat_m = (finite("seat_x_m", seat_m[0]), finite("seat_y_m", seat_m[1]))
    points = [
        (0.0, 0.0),
        (car.front_axle_to_cg_m, 0.0),
        (-car.rear_axle_to_cg_m, 0.0),
        *((x, y) for x, y, _, _ in car.corners()),
    ]
    return np.array(points if seat_m is None else [*points, seat_m], dtype=np.float64)


def _full_car_model(
    car: FullCar, combo: FloatArray, seat_m: tuple[float, float] | None
) -> tuple[LinearModel, FullCarMatrices]:
    """The full car's state space (Wong Fig 7.3) with its 7 displacements, the corner outputs
    and the body points' accelerations, its road input columns combined by ``combo``.

    The accelerations are rows of the equations of motion q̈ = −M⁻¹(K q + C q̇) + M⁻¹(K_0 z_0 +
    C_0 ż_0): a body point at (x forward, y left) accelerates z̈ − x θ̈ + y φ̈."""
    a, b = full_car_state_space(car)
    mats = full_car_matrices(car)
    points = body_points(car, seat_m)
    at = np.column_stack([np.ones(len(points)), -points[:, 0], points[:, 1]])  # (z̈, θ̈, φ̈)
    c = np.zeros((15 + len(points), 14))
    d = np.zeros((15 + len(points), 8))
    c[:7, :7] = np.eye(7)
    c[7:15], d[7:15] = corner_outputs(mats)
    c[15:], d[15:] = at @ a[7:10], at @ b[7:10]
    model = LinearModel(
        a,
        np.concatenate([b[:, :4] @ combo, b[:, 4:] @ combo], axis=1),
        c,
        np.concatenate([d[:, :4] @ combo, d[:, 4:] @ combo], axis=1),
    )
    return model, mats


def simulate_full_car(
    car: FullCar,
    road: Road,
    speed_m_s: float,
    duration_s: float,
    tracks: Tracks = "both",
    time_step_s: float = 0.005,
    start_distance_m: float = 0.0,
    right_road: Road | None = None,
    seat_position_m: tuple[float, float] | None = None,
) -> FullCarSimulation:
    """Simulate the full car driving over a road under both tracks, or one (the other flat).

    Parameters
    ----------
    car : FullCar
        The vehicle.
    road : Road
        Bump, pothole, step, sine or sampled profile (as :func:`simulate_half_car`).
    speed_m_s, duration_s, time_step_s, start_distance_m : float
        As :func:`simulate_half_car`.
    tracks : {"both", "left", "right"}
        The wheels the road is under; "left" puts a bump under the left wheels only.
    right_road : Road, optional
        A road of its own under the right wheels (``road`` then under the left ones, ``tracks``
        "both"); both must be analytic (bump, pothole, step, sine).
    seat_position_m : (float, float), optional
        A seat (x forward, y left) from the CG [m]: its ``seat_acceleration_m_s2`` is simulated.

    Returns
    -------
    FullCarSimulation

    Notes
    -----
    The front wheels meet the road at x_f, the rear wheels L later; each corner's road is the
    front or the rear input or nothing (:data:`TRACK_INPUTS`), so the full car's state space
    ẋ = A x + B u (:func:`olley.physics.full_car.full_car_state_space`) with its input columns
    combined is driven by the same two inputs as the half car, by the same exact engine as
    :func:`simulate_half_car`. With the road under both tracks a symmetric car does not roll
    and equals the half car of :func:`olley.physics.full_car.full_car_equivalents`.

    References
    ----------
    Wong Fig 7.3; lecture "Pitch and bounce" (a vehicle passing over a bump, Gillespie Fig 5.35);
    Van Loan (1978).
    """
    combo, roads, offsets = _track_roads(road, right_road, tracks, car.wheelbase_m)
    model, mats = _full_car_model(car, combo, seat_position_m)
    static = static_corner_loads_n(car)
    floors = np.full(model.c.shape[0], -np.inf)
    floors[11:15] = -static
    damped = bool(np.any(mats.road_damping > 0.0))

    def static_state(z0: FloatArray) -> FloatArray:
        q = np.linalg.solve(mats.stiffness, mats.road_stiffness @ (combo @ z0))
        return np.asarray(q, dtype=np.float64)

    timing = (speed_m_s, duration_s, time_step_s, start_distance_m)
    run = simulate(model, static_state, roads, offsets, damped, *timing, floors)
    corners = FULL_CAR_CORNERS
    names = FULL_CAR_SIGNAL_NAMES if seat_position_m is None else (*FULL_CAR_SIGNAL_NAMES, SEAT)
    return FullCarSimulation(
        time_s=run.time_s,
        front_distance_m=run.front_distance_m,
        road_front_m=run.road_inputs_m[:, 0].copy(),
        road_rear_m=run.road_inputs_m[:, -2 if right_road is not None else 1].copy(),
        tracks=tracks,
        signals={name: run.outputs[:, k].copy() for k, name in enumerate(names)},
        static_loads_n=(float(static[0]), float(static[1]), float(static[2]), float(static[3])),
        lift_off={corner: run.flags[:, 11 + i].copy() for i, corner in enumerate(corners)},
        lift_off_time_s={corner: run.lift_off[11 + i] for i, corner in enumerate(corners)},
        extremes=signal_extremes(run, names),
    )
