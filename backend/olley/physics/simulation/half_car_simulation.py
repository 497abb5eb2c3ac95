"""The half car driving over a road: the public entry point and its result (lecture slides
"Pitch and bounce" and "wheelbase filtering"; Gillespie Fig 5.29 and Fig 5.35; Wong Fig 7.7).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from olley.physics._checks import finite
from olley.physics.half_car.model import (
    HalfCar,
    half_car_matrices,
    half_car_state_space,
    static_axle_loads_n,
)
from olley.physics.roads import (
    Road,
)
from olley.physics.simulation.engine import signal_extremes, simulate
from olley.physics.simulation.extremes import SignalExtremes
from olley.physics.simulation.stepping import BoolArray, FloatArray, LinearModel

SIGNAL_NAMES: tuple[str, ...] = (
    "bounce_m",
    "pitch_rad",
    "front_wheel_m",
    "rear_wheel_m",
    "front_suspension_travel_m",
    "rear_suspension_travel_m",
    "front_tire_force_n",
    "rear_tire_force_n",
    "body_acceleration_m_s2",
    "front_body_acceleration_m_s2",
    "rear_body_acceleration_m_s2",
)
"""The simulated signals: the first 8 outputs of
:func:`olley.physics.half_car.half_car_state_space`, then the body's vertical acceleration at the
CG, over the front axle and over the rear axle."""

SEAT_SIGNAL = "seat_acceleration_m_s2"
"""The seat's signal, simulated after :data:`SIGNAL_NAMES` when a seat position is given."""


@dataclass(frozen=True)
class HalfCarSimulation:
    """Time history of the half car driving over a road (deviations from static equilibrium).

    Attributes
    ----------
    time_s : ndarray
        Time t [s], from 0 in steps of the time step.
    front_distance_m : ndarray
        Position of the front wheel along the road x_f = x_start + V t [m].
    road_front_m, road_rear_m : ndarray
        Road elevation under the front wheel (at x_f) and the rear wheel (at x_f − L) [m].
    bounce_m : ndarray
        Bounce of the CG z [m], up positive.
    pitch_rad : ndarray
        Pitch θ [rad]; a body point at x (positive towards the front) moves z − x θ.
    front_wheel_m, rear_wheel_m : ndarray
        Wheel hop z_wf, z_wr [m], up positive.
    front_suspension_travel_m, rear_suspension_travel_m : ndarray
        z − l_f θ − z_wf and z + l_r θ − z_wr [m] (positive = extension).
    body_acceleration_m_s2 : ndarray
        Vertical acceleration of the body at the CG z̈ [m/s²], from the equations of motion.
    front_body_acceleration_m_s2, rear_body_acceleration_m_s2 : ndarray
        Vertical acceleration of the body over the front axle z̈ − l_f θ̈ and over the rear axle
        z̈ + l_r θ̈ [m/s²].
    seat_acceleration_m_s2 : ndarray or None
        Vertical acceleration of the seat at x from the CG z̈ − x θ̈ [m/s²]; None without a seat.
    front_tire_force_n, rear_tire_force_n : ndarray
        Dynamic tire force k_t (z0 − z_w) + c_t (ż0 − ż_w) [N], compression positive. ż0 is the
        road's velocity just before the sample (its left limit, where a step's rise begins or
        ends); at t = 0 it is 0, the road being taken as held at its initial height before the
        start, where the car is at rest.
    front_static_load_n, rear_static_load_n : float
        Static tire loads [N] (:func:`olley.physics.half_car.static_axle_loads_n`).
    front_lift_off, rear_lift_off : ndarray of bool
        True for a sample when, at some time in the step that ends there, (t_{k−1}, t_k], the
        dynamic tire force was below minus the static load: the total tire load would be
        negative, the tire would leave the ground. A lift-off shorter than a step is not missed.
        (The linear model keeps the tire in contact; the flag marks where that assumption fails.)
    extremes : dict of str to SignalExtremes
        The extremes of each signal of :data:`SIGNAL_NAMES` (and of the seat's, with a seat)
        over the continuous time.
    front_lift_off_time_s, rear_lift_off_time_s : float or None
        When the tire first leaves the ground [s]; None if it never does.
    """

    time_s: FloatArray
    front_distance_m: FloatArray
    road_front_m: FloatArray
    road_rear_m: FloatArray
    bounce_m: FloatArray
    pitch_rad: FloatArray
    front_wheel_m: FloatArray
    rear_wheel_m: FloatArray
    front_suspension_travel_m: FloatArray
    rear_suspension_travel_m: FloatArray
    front_tire_force_n: FloatArray
    rear_tire_force_n: FloatArray
    body_acceleration_m_s2: FloatArray
    front_body_acceleration_m_s2: FloatArray
    rear_body_acceleration_m_s2: FloatArray
    seat_acceleration_m_s2: FloatArray | None
    front_static_load_n: float
    rear_static_load_n: float
    front_lift_off: BoolArray
    rear_lift_off: BoolArray
    extremes: dict[str, SignalExtremes]
    front_lift_off_time_s: float | None
    rear_lift_off_time_s: float | None


def _half_car_model(
    car: HalfCar, seat_position_m: float | None
) -> tuple[LinearModel, Callable[[FloatArray], FloatArray], tuple[float, float], FloatArray]:
    """The half car's state space with its :data:`SIGNAL_NAMES` outputs (and the seat's
    acceleration last, with a seat), its static state on the road q = K⁻¹ K_0 z_0, the static
    tire loads and the lift-off floors (−static load on the tire forces, Wong Fig 7.7).

    The accelerations are rows of the equations of motion, q̈ = −M⁻¹(K q + C q̇) + M⁻¹(K_0 z_0 +
    C_0 ż_0): a body point at x (forward of the CG) accelerates z̈ − x θ̈ (lecture slide "Pitch
    and bounce")."""
    a, b, c, d = half_car_state_space(car)
    points = [0.0, car.front_axle_to_cg_m, -car.rear_axle_to_cg_m]
    if seat_position_m is not None:
        points.append(finite("seat_position_m", seat_position_m))
    at = np.array([[1.0, -x] for x in points])  # (z̈, θ̈) → the point's acceleration
    model = LinearModel(a, b, np.vstack([c[:8], at @ c[8:10]]), np.vstack([d[:8], at @ d[8:10]]))
    mats = half_car_matrices(car)

    def static_state(z0: FloatArray) -> FloatArray:
        return np.asarray(np.linalg.solve(mats.stiffness, mats.road_stiffness @ z0), np.float64)

    front_static, rear_static = static_axle_loads_n(car)
    floors = np.full(model.c.shape[0], -np.inf)
    floors[6], floors[7] = -front_static, -rear_static
    return model, static_state, (front_static, rear_static), floors


def simulate_half_car(
    car: HalfCar,
    road: Road,
    speed_m_s: float,
    duration_s: float,
    time_step_s: float = 0.005,
    start_distance_m: float = 0.0,
    seat_position_m: float | None = None,
) -> HalfCarSimulation:
    """Simulate the half car driving over a road at constant speed.

    Parameters
    ----------
    car, road : HalfCar, Road
        The vehicle and the road (:mod:`olley.physics.roads`).
    speed_m_s, duration_s : float
        Speed V [m/s] and simulated time T [s], > 0.
    time_step_s : float
        Time step h [s], > 0; floor(T/h) + 1 samples, at most :data:`MAX_SIMULATION_SAMPLES`.
    start_distance_m : float
        Position of the front wheel at t = 0 [m]; the rear wheel starts at start − L.
    seat_position_m : float, optional
        A seat x from the CG, forward positive [m]: its acceleration z̈ − x θ̈ is simulated too.

    Returns
    -------
    HalfCarSimulation
        Time histories sampled at t_k = k h, and the extremes over the continuous time.

    Raises
    ------
    ImpulsiveStepError
        For a step with no rise length on a tire with damping (no finite tire force).

    Notes
    -----
    Model: M q̈ + C q̇ + K q = K_0 z_0 + C_0 ż_0 of :func:`olley.physics.half_car.half_car_matrices`
    with z_0 = (z(x_f), z(x_f − L)), x_f = x_start + V t, as the state space ẋ = A x + B u of
    :func:`olley.physics.half_car.half_car_state_space`, u = (z_0, ż_0).

    Bump, pothole, step and sine: on each analytic piece of the road u = D g(τ) with ġ = S g, and
    x(τ0 + ℓ) = Φ x(τ0) + Ψ g(τ0), Φ and Ψ the top blocks of expm([[A, B D], [0, S]] ℓ) (Van
    Loan), exact at every t_k whatever h. Sampled profile: linear between its samples,
    first-order hold (:func:`first_order_hold_matrices`) plus the exact response to its kinks.
    Extremes: on an inner grid of at least 8 points per period of the fastest mode and of the
    road, y and ẏ are exact; between them each output is the cubic Hermite interpolant (error
    ~ (ω δ)⁴/384 of the amplitude), whose stationary points give the extremes and whose first
    crossing of −static load the lift-off time. The car starts at rest in its static equilibrium
    on the road under its wheels (q = K⁻¹ K_0 z_0(0), q̇ = 0).

    References
    ----------
    Lecture slides "Pitch and bounce" (a road bump, Gillespie Fig 5.35) and "wheelbase
    filtering" (rear input delayed by L/V, Gillespie Fig 5.29); Wong Fig 7.3, Fig 7.7; Van Loan.
    """
    model, static_state, (front_static, rear_static), floors = _half_car_model(car, seat_position_m)
    damped = car.front.tire_damping_n_s_per_m > 0.0 or car.rear.tire_damping_n_s_per_m > 0.0
    timing = (speed_m_s, duration_s, time_step_s, start_distance_m)
    run = simulate(
        model, static_state, [road, road], [0.0, -car.wheelbase_m], damped, *timing, floors
    )
    return HalfCarSimulation(
        time_s=run.time_s,
        front_distance_m=run.front_distance_m,
        road_front_m=run.road_inputs_m[:, 0].copy(),
        road_rear_m=run.road_inputs_m[:, 1].copy(),
        **{name: run.outputs[:, k].copy() for k, name in enumerate(SIGNAL_NAMES)},
        seat_acceleration_m_s2=None if seat_position_m is None else run.outputs[:, -1].copy(),
        front_static_load_n=front_static,
        rear_static_load_n=rear_static,
        front_lift_off=run.flags[:, 6].copy(),
        rear_lift_off=run.flags[:, 7].copy(),
        extremes=signal_extremes(
            run, SIGNAL_NAMES if seat_position_m is None else (*SIGNAL_NAMES, SEAT_SIGNAL)
        ),
        front_lift_off_time_s=run.lift_off[6],
        rear_lift_off_time_s=run.lift_off[7],
    )
