"""The quarter car driving over a road, linear or with its nonlinear corner (lecture slide
"Quarter car model"; Wong §7.2; Gillespie ch. 5).

Without a :class:`~olley.physics.nonlinear.Nonlinear` block the car is today's linear model,
integrated exactly (:func:`olley.physics.simulation.engine.simulate`, Van Loan). With one it goes
through the batched RK4 engine (:mod:`olley.physics.nonlinear.engine`):

    m_s z̈_s = S,   m_u z̈_u = −S + F_t − W

S = −k x − r F(r ẋ) + r F_bump − r F_rebound (x = z_s − z_u; the linear damping c ẋ instead of
the curve when the block has no damper), F_t = max(0, W + k_t (z_r − z_u) + c_t (ż_r − ż_u))
the total tire load (or its linear form without lift-off), W = (m_s + m_u) g.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from olley.physics._checks import finite, positive
from olley.physics.nonlinear.corners import corner_readouts, drive, sampled_extremes
from olley.physics.nonlinear.elements import (
    Nonlinear,
    TableDamper,
)
from olley.physics.nonlinear.engine import BatchModel
from olley.physics.nonlinear.model import quarter_car_spec, stack
from olley.physics.quarter_car import QuarterCar, quarter_car_state_space, static_tire_load_n
from olley.physics.roads import (
    ImpulsiveStepError,
    Road,
    Sine,
    Step,
    road_elevation_m,
)
from olley.physics.simulation.engine import sample_count, simulate
from olley.physics.simulation.extremes import SignalExtremes
from olley.physics.simulation.stepping import LinearModel

FloatArray = NDArray[np.float64]

SIGNALS: tuple[str, ...] = (
    "body_m",
    "wheel_m",
    "suspension_travel_m",
    "body_acceleration_m_s2",
    "damper_velocity_m_s",
    "damper_force_n",
    "bump_stop_force_n",
    "rebound_stop_force_n",
    "tire_force_n",
)
"""The simulated signals, in the order of :attr:`QuarterCarRun.signals`."""


@dataclass(frozen=True)
class QuarterCarRun:
    """The quarter car's time histories at t_k = k h, and what a tuner reads from them.

    Attributes
    ----------
    time_s, distance_m, road_m : ndarray
        t, the wheel's position x_0 + V t [m] and the road under it [m].
    signals : dict of str to ndarray
        Each of :data:`SIGNALS`: body and wheel [m], travel x [m], body acceleration [m/s²],
        damper velocity v_d and force F(v_d) at the damper [m/s, N], the stops' forces at the
        stops [N], the dynamic tire force [N] (compression positive; −W while airborne).
    static_tire_load_n : float
        W [N].
    in_contact : ndarray of bool
        The total tire load W + F is positive.
    airborne_time_s, bump_stop_contact_time_s, rebound_stop_contact_time_s : float
        Samples airborne (in contact with the stop) times h [s].
    first_lift_off_time_s : float or None
        The first sample airborne [s].
    damper_energy_j : float
        ∫ F v_d dt at the damper [J].
    histogram_edges_m_s, histogram_time_fraction : ndarray
        The damper velocity's histogram (:func:`~olley.physics.nonlinear.corners.corner_readouts`):
        the fraction of the samples in each bin (they sum to 1).
    extremes : dict of str to SignalExtremes
        Each signal's extremes over the samples.
    sub_steps : int
        RK4 steps per sample (0: the exact linear engine).
    """

    time_s: FloatArray
    distance_m: FloatArray
    road_m: FloatArray
    signals: dict[str, FloatArray]
    static_tire_load_n: float
    in_contact: NDArray[np.bool_]
    airborne_time_s: float
    first_lift_off_time_s: float | None
    bump_stop_contact_time_s: float
    rebound_stop_contact_time_s: float
    damper_energy_j: float
    histogram_edges_m_s: FloatArray
    histogram_time_fraction: FloatArray
    extremes: dict[str, SignalExtremes]
    sub_steps: int


def batch_model(cars: Sequence[QuarterCar], blocks: Sequence[Nonlinear]) -> BatchModel:
    """N quarter cars with their nonlinear corners as the engine's arrays (coordinates
    (z_s, z_u), one corner x = z_s − z_u, one tire on z_u)."""
    return stack([quarter_car_spec(c, b) for c, b in zip(cars, blocks, strict=True)])


def _linear(
    car: QuarterCar, road: Road, speed_m_s: float, samples: int, time_step_s: float, start_m: float
) -> tuple[dict[str, FloatArray], dict[str, SignalExtremes], float]:
    """Today's linear quarter car, exact (Van Loan): the signals, their extremes between the
    samples, and the damper's energy (the trapezoid of c ẋ² over the samples)."""
    a, b, c, d = quarter_car_state_space(car)
    rate = np.array([[0.0, 0.0, 1.0, -1.0]])  # ẋ = ż_s − ż_u
    rows = [0, 1, 2, 5]  # body, wheel, travel, body acceleration
    model = LinearModel(
        a,
        b,
        np.vstack([c[rows], rate, c[4:5]]),
        np.vstack([d[rows], np.zeros((1, 2)), d[4:5]]),
    )
    floors = np.full(6, -np.inf)
    floors[5] = -static_tire_load_n(car)
    run = simulate(
        model,
        lambda z0: np.array([z0[0], z0[0]]),
        [road],
        [0.0],
        car.tire_damping_n_s_per_m > 0.0,
        speed_m_s,
        (samples - 1) * time_step_s,
        time_step_s,
        start_m,
        floors,
    )
    damping = car.damping_n_s_per_m
    names = ("body_m", "wheel_m", "suspension_travel_m", "body_acceleration_m_s2",
             "damper_velocity_m_s", "tire_force_n")  # fmt: skip
    signals = {name: run.outputs[:, k].copy() for k, name in enumerate(names)}
    signals["damper_force_n"] = damping * signals["damper_velocity_m_s"]
    signals["bump_stop_force_n"] = np.zeros(samples)
    signals["rebound_stop_force_n"] = np.zeros(samples)
    extremes = {
        name: SignalExtremes(
            float(run.lowest[k]), float(run.highest[k]), float(run.t_low[k]), float(run.t_high[k])
        )
        for k, name in enumerate(names)
    }
    v = extremes["damper_velocity_m_s"]
    extremes["damper_force_n"] = SignalExtremes(
        damping * v.minimum, damping * v.maximum, v.time_of_minimum_s, v.time_of_maximum_s
    )
    for name in ("bump_stop_force_n", "rebound_stop_force_n"):
        extremes[name] = SignalExtremes(0.0, 0.0, 0.0, 0.0)
    power = signals["damper_force_n"] * signals["damper_velocity_m_s"]
    energy = float(np.sum(0.5 * (power[1:] + power[:-1])) * time_step_s)
    return signals, extremes, energy


def _nonlinear(
    car: QuarterCar,
    block: Nonlinear,
    road: Road,
    speed_m_s: float,
    samples: int,
    time_step_s: float,
    start_m: float,
) -> tuple[dict[str, FloatArray], dict[str, SignalExtremes], float, int]:
    """The nonlinear quarter car by the batched RK4 engine (one design)."""
    z0 = float(road_elevation_m(road, np.array([start_m]))[0])
    spec = quarter_car_spec(car, block)
    run = drive(spec, [road], [0.0], speed_m_s, samples, time_step_s, start_m, np.array([z0, z0]))
    sub = run.sub_steps
    corner = run.corner[0, :, 0]
    signals = {
        "body_m": run.state[0, :, 0],
        "wheel_m": run.state[0, :, 1],
        "suspension_travel_m": corner[:, 4],
        "body_acceleration_m_s2": run.acceleration[0, :, 0],
        "damper_velocity_m_s": corner[:, 0],
        "damper_force_n": corner[:, 1],
        "bump_stop_force_n": corner[:, 2],
        "rebound_stop_force_n": corner[:, 3],
        "tire_force_n": run.tire[0, :, 0],
    }
    if block.damper is None:  # the linear damper c ẋ at the wheel: c v_d / r² at the damper
        signals["damper_force_n"] = car.damping_n_s_per_m * corner[:, 0] / block.motion_ratio**2
    time_s = np.arange(samples, dtype=np.float64) * time_step_s
    extremes = {name: sampled_extremes(time_s, values) for name, values in signals.items()}
    energy = float(run.damper_energy_j[0, -1, 0])
    if block.damper is None:
        power = signals["damper_force_n"] * signals["damper_velocity_m_s"]
        energy = float(np.sum(0.5 * (power[1:] + power[:-1])) * time_step_s)
    return signals, extremes, energy, sub


def simulate_quarter_car(
    car: QuarterCar,
    road: Road,
    speed_m_s: float,
    duration_s: float,
    time_step_s: float = 0.001,
    start_distance_m: float = 0.0,
    nonlinear: Nonlinear | None = None,
) -> QuarterCarRun:
    """Simulate the quarter car driving over a road at constant speed.

    Parameters
    ----------
    car : QuarterCar
        The linear car (wheel rates, masses, its damping at the wheel).
    road : Road
        Bump, pothole, step, sine or sampled profile (:mod:`olley.physics.roads`).
    speed_m_s, duration_s, time_step_s, start_distance_m : float
        V [m/s], T [s], the output step h [s] (floor(T/h) + 1 samples) and the wheel's position
        at t = 0 [m].
    nonlinear : Nonlinear, optional
        The corner's damper curve, stops, motion ratio and tire lift-off; None: today's linear
        car, integrated exactly.

    Returns
    -------
    QuarterCarRun

    Notes
    -----
    The car starts at rest in its static equilibrium on the road under its wheel. See the
    module's notes for the equations, :mod:`olley.physics.nonlinear.engine` for the scheme.

    References
    ----------
    Lecture slide "Quarter car model"; Wong §7.2; Gillespie ch. 5.
    """
    positive("speed_m_s", speed_m_s)
    finite("start_distance_m", start_distance_m)
    positive("duration_s", duration_s)
    positive("time_step_s", time_step_s)
    samples = sample_count(duration_s, time_step_s)
    if isinstance(road, Step) and road.rise_length_m == 0.0 and car.tire_damping_n_s_per_m > 0:
        raise ImpulsiveStepError()
    if nonlinear is None:
        signals, extremes, energy = _linear(
            car, road, speed_m_s, samples, time_step_s, start_distance_m
        )
        sub = 0
    else:
        signals, extremes, energy, sub = _nonlinear(
            car, nonlinear, road, speed_m_s, samples, time_step_s, start_distance_m
        )
    for name, values in signals.items():
        if not np.all(np.isfinite(values)):
            raise ValueError(f"{name}: the response overflows a float; use less extreme values")
    time_s = np.arange(samples, dtype=np.float64) * time_step_s
    distance = start_distance_m + speed_m_s * time_s
    return _readouts(
        time_s, distance, road_elevation_m(road, distance), signals, static_tire_load_n(car),
        energy, extremes, sub,
    )  # fmt: skip


def _readouts(
    time_s: FloatArray,
    distance_m: FloatArray,
    road_m: FloatArray,
    signals: dict[str, FloatArray],
    static_n: float,
    energy_j: float,
    extremes: dict[str, SignalExtremes],
    sub: int,
) -> QuarterCarRun:
    """The run with what a tuner reads: contact, airborne and stop times, the histogram."""
    corner = corner_readouts(
        time_s,
        signals["damper_velocity_m_s"],
        signals["bump_stop_force_n"],
        signals["rebound_stop_force_n"],
        signals["tire_force_n"],
        static_n,
        energy_j,
    )
    return QuarterCarRun(
        time_s=time_s,
        distance_m=distance_m,
        road_m=road_m,
        signals=signals,
        static_tire_load_n=static_n,
        in_contact=corner.in_contact,
        airborne_time_s=corner.airborne_time_s,
        first_lift_off_time_s=corner.first_lift_off_time_s,
        bump_stop_contact_time_s=corner.bump_stop_contact_time_s,
        rebound_stop_contact_time_s=corner.rebound_stop_contact_time_s,
        damper_energy_j=energy_j,
        histogram_edges_m_s=corner.histogram_edges_m_s,
        histogram_time_fraction=corner.histogram_time_fraction,
        extremes=extremes,
        sub_steps=sub,
    )


def compile_engine() -> None:
    """Compile the engine's loop (numba), or load it from numba's cache: a 2-step run of a
    nonlinear quarter car, so that the first request does not wait for the compiler (some 30 s
    without a cache, 0.2 s with one)."""
    car = QuarterCar(
        sprung_mass_kg=400.0,
        unsprung_mass_kg=40.0,
        spring_rate_n_per_m=25_000.0,
        tire_rate_n_per_m=200_000.0,
    )
    block = Nonlinear(damper=TableDamper((-1.0, 0.0, 1.0), (-1.0, 0.0, 1.0)))
    simulate_quarter_car(car, Sine(0.01, 5.0), 10.0, 0.002, nonlinear=block)
