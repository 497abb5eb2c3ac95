"""The nonlinear quarter car against independent references: scipy's DOP853 on the equations of
the model written out here (a table damper, both stops, a motion ratio of 1.3 and a wheel that
flies over a bump), the exact linear engine (a straight table, no stops, no lift-off), and the
energy balance (the road's work against the mechanical energy and the damper's dissipation).
Random valid dampers and stops never give a non-finite answer."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.nonlinear import (
    BumpStop,
    DigressiveDamper,
    Nonlinear,
    ReboundStop,
    TableDamper,
    run_batch,
    sub_steps,
)
from olley.physics.nonlinear.quarter_car import batch_model, simulate_quarter_car
from olley.physics.quarter_car import QuarterCar
from olley.physics.roads import CosineBump, Pothole, Sine
from scipy.integrate import solve_ivp

CAR = QuarterCar(
    sprung_mass_kg=400.0,
    unsprung_mass_kg=40.0,
    spring_rate_n_per_m=25_000.0,
    tire_rate_n_per_m=200_000.0,
    damping_n_s_per_m=0.0,
)
VELOCITY = (-1.0, -0.1, 0.0, 0.1, 1.0)
FORCE = (-900.0, -250.0, 0.0, 500.0, 1800.0)
BLOCK = Nonlinear(
    motion_ratio=1.3,
    damper=TableDamper(VELOCITY, FORCE),
    bump_stop=BumpStop(gap_m=0.03, rate_n_per_m=2e5, cubic_rate_n_per_m3=5e7),
    rebound_stop=ReboundStop(gap_m=0.04, rate_n_per_m=1e5),
)
BUMP = CosineBump(height_m=0.1, length_m=0.5, start_m=2.0)  # 10 cm at 12 m/s: the wheel flies
SPEED, DURATION = 12.0, 1.5


def _table(v: float) -> float:
    """The damper curve written here: linear between the points, the end slopes beyond."""
    if v < VELOCITY[0]:
        slope = (FORCE[1] - FORCE[0]) / (VELOCITY[1] - VELOCITY[0])
        return FORCE[0] + slope * (v - VELOCITY[0])
    if v > VELOCITY[-1]:
        slope = (FORCE[-1] - FORCE[-2]) / (VELOCITY[-1] - VELOCITY[-2])
        return FORCE[-1] + slope * (v - VELOCITY[-1])
    return float(np.interp(v, VELOCITY, FORCE))


def _bump(x: float) -> tuple[float, float]:
    u = (x - BUMP.start_m) / BUMP.length_m
    if 0.0 <= u < 1.0:
        phase = 2 * math.pi * u
        return 0.5 * BUMP.height_m * (1 - math.cos(phase)), math.pi * BUMP.height_m / (
            BUMP.length_m
        ) * math.sin(phase)
    return 0.0, 0.0


def _reference(times: np.ndarray) -> dict[str, np.ndarray]:
    """DOP853 (rtol 1e-10, steps ≤ 20 µs) of m_s z̈_s = S, m_u z̈_u = −S + F − ... as the issue
    writes the model: S = −k x + r (F_bump − F_d(r ẋ) − F_rebound), F = max(−W, k_t (z_r − z_u))."""
    r, ms, mu = BLOCK.motion_ratio, CAR.sprung_mass_kg, CAR.unsprung_mass_kg
    weight = (ms + mu) * GRAVITY_M_S2
    bump, rebound = BLOCK.bump_stop, BLOCK.rebound_stop
    assert bump is not None and rebound is not None

    def forces(t: float, y: np.ndarray) -> tuple[float, ...]:
        zs, zu, vs, vu = y
        x, xd = zs - zu, vs - vu
        fd = _table(r * xd)
        db = -r * x - bump.gap_m
        fb = bump.rate_n_per_m * db + bump.cubic_rate_n_per_m3 * db**3 if db > 0 else 0.0
        dr = r * x - rebound.gap_m
        fr = rebound.rate_n_per_m * dr if dr > 0 else 0.0
        s = -CAR.spring_rate_n_per_m * x + r * (fb - fd - fr)
        zr, _ = _bump(SPEED * t)
        tire = max(-weight, CAR.tire_rate_n_per_m * (zr - zu))
        return s, tire, fd, fb, fr

    def rhs(t: float, y: np.ndarray) -> list[float]:
        s, tire, *_ = forces(t, y)
        return [y[2], y[3], s / ms, (-s + tire) / mu]

    sol = solve_ivp(
        rhs, (0, times[-1]), [0, 0, 0, 0], method="DOP853", t_eval=times, rtol=1e-10,
        atol=1e-12, max_step=2e-5,
    )  # fmt: skip
    assert sol.success
    parts = np.array([forces(t, y) for t, y in zip(sol.t, sol.y.T, strict=True)])
    return {
        "body_m": sol.y[0],
        "wheel_m": sol.y[1],
        "suspension_travel_m": sol.y[0] - sol.y[1],
        "tire_force_n": parts[:, 1],
        "damper_force_n": parts[:, 2],
        "bump_stop_force_n": parts[:, 3],
        "rebound_stop_force_n": parts[:, 4],
        "airborne": parts[:, 1] <= -weight,
    }


@pytest.mark.slow  # the reference takes some 20 s
def test_a_flying_wheel_with_both_stops_against_dop853() -> None:
    got = simulate_quarter_car(CAR, BUMP, SPEED, DURATION, nonlinear=BLOCK)
    fine_t = np.arange(0.0, DURATION + 1e-12, 1e-4)
    ref = _reference(fine_t)
    at_samples = np.arange(got.time_s.size) * 10  # 1 ms samples on the 0.1 ms grid
    for name in ("body_m", "wheel_m", "suspension_travel_m", "tire_force_n", "damper_force_n"):
        expected = ref[name][at_samples]
        span = np.ptp(expected)
        assert np.max(np.abs(got.signals[name] - expected)) <= 0.01 * span, name
    # contact and airborne times within 3 ms (the reference's on its 0.1 ms grid)
    assert ref["airborne"].any() and got.airborne_time_s > 0.01
    assert got.airborne_time_s == pytest.approx(1e-4 * ref["airborne"].sum(), abs=3e-3)
    bump_time = 1e-4 * np.count_nonzero(ref["bump_stop_force_n"] > 0)
    rebound_time = 1e-4 * np.count_nonzero(ref["rebound_stop_force_n"] > 0)
    assert bump_time > 0.01 and rebound_time > 0.01
    assert got.bump_stop_contact_time_s == pytest.approx(bump_time, abs=3e-3)
    assert got.rebound_stop_contact_time_s == pytest.approx(rebound_time, abs=3e-3)
    first = fine_t[np.argmax(ref["airborne"])]
    assert got.first_lift_off_time_s == pytest.approx(first, abs=3e-3)


@pytest.mark.parametrize(
    "road", [BUMP, Pothole(depth_m=0.05, length_m=0.8, start_m=1.0), Sine(0.01, 5.0)]
)
def test_a_straight_table_without_stops_is_the_linear_car(road: object) -> None:
    # The linear car integrated exactly (Van Loan) against the engine's RK4 with the same
    # damper as a table, no stops, the tire glued: within 1e-4 of each signal's range.
    linear = QuarterCar(
        **{**CAR.__dict__, "damping_n_s_per_m": 1500.0, "tire_damping_n_s_per_m": 50.0}
    )
    straight = Nonlinear(
        damper=TableDamper((-1.0, 0.0, 2.0), (-1500.0, 0.0, 3000.0)), tire_lift_off=False
    )
    exact = simulate_quarter_car(linear, road, 15.0, 2.0)  # type: ignore[arg-type]
    stepped = simulate_quarter_car(linear, road, 15.0, 2.0, nonlinear=straight)  # type: ignore[arg-type]
    assert exact.sub_steps == 0 and stepped.sub_steps >= 1
    for name, values in exact.signals.items():
        span = np.ptp(values)
        if span > 0:
            assert np.max(np.abs(stepped.signals[name] - values)) <= 1e-4 * span, name
    assert stepped.damper_energy_j == pytest.approx(exact.damper_energy_j, rel=1e-3)


def test_the_road_work_is_the_energy_stored_and_dissipated() -> None:
    # With c_t = 0: ∫ F ż_r dt = Δ(½ m_s ż_s² + ½ m_u ż_u² + ½ k x² + U_bump + U_rebound + V_t)
    # + ∫ F_d v_d dt, F the dynamic tire force, V_t = ½ k_t δ² in contact and −W δ − W²/(2 k_t)
    # in the air (δ = z_r − z_u), U_bump = k δ²/2 + k₃ δ⁴/4, U_rebound = k δ²/2 at the stops.
    h, steps = 1e-4, 15_000
    model = batch_model([CAR], [BLOCK])
    sub = sub_steps(model, h)
    t = np.arange(2 * steps * sub + 1) * (h / (2 * sub))
    road = np.array([_bump(SPEED * ti) for ti in t])
    start = np.zeros((1, 4))
    run = run_batch(
        model, start, road[None, :, :1], SPEED * road[None, :, 1:], np.zeros(1, np.int64), h,
        steps, sub,
    )  # fmt: skip
    zs, zu, vs, vu = run.state[0].T
    zr, slope = road[:: 2 * sub, 0], road[:: 2 * sub, 1]
    tire = run.tire[0, :, 0]
    power = tire * SPEED * slope
    work = float(np.sum(0.5 * (power[1:] + power[:-1])) * h)
    r, x = BLOCK.motion_ratio, zs - zu
    bump, rebound = BLOCK.bump_stop, BLOCK.rebound_stop
    assert bump is not None and rebound is not None
    db = np.maximum(0.0, -r * x - bump.gap_m)
    dr = np.maximum(0.0, r * x - rebound.gap_m)
    weight = (CAR.sprung_mass_kg + CAR.unsprung_mass_kg) * GRAVITY_M_S2
    delta = zr - zu
    kt = CAR.tire_rate_n_per_m
    tire_energy = np.where(
        delta >= -weight / kt, 0.5 * kt * delta**2, -weight * delta - weight**2 / (2 * kt)
    )
    energy = (
        0.5 * CAR.sprung_mass_kg * vs**2
        + 0.5 * CAR.unsprung_mass_kg * vu**2
        + 0.5 * CAR.spring_rate_n_per_m * x**2
        + 0.5 * bump.rate_n_per_m * db**2
        + 0.25 * bump.cubic_rate_n_per_m3 * db**4
        + 0.5 * rebound.rate_n_per_m * dr**2
        + tire_energy
    )
    dissipated = float(run.damper_energy_j[0, -1, 0])
    assert dissipated > 100.0 and float(np.max(-tire)) >= weight - 1e-6  # it flew
    assert work == pytest.approx(energy[-1] - energy[0] + dissipated, rel=5e-3)


def test_the_digressive_damper_is_its_two_slopes() -> None:
    damper = DigressiveDamper((1000.0, 300.0), (2500.0, 800.0), 0.1, 0.15)
    v = np.array([-0.5, -0.1, -0.05, 0.0, 0.05, 0.15, 0.6])
    expected = [
        -(1000 * 0.1 + 300 * 0.4), -100.0, -50.0, 0.0, 125.0, 375.0, 2500 * 0.15 + 800 * 0.45,
    ]  # fmt: skip
    np.testing.assert_allclose(damper.force(v), expected, rtol=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"velocity_m_s": (0.0, 1.0, 0.5), "force_n": (0.0, 1.0, 2.0)}, "increase strictly"),
        ({"velocity_m_s": (-1.0, 0.0, 1.0), "force_n": (0.0, 0.0, -1.0)}, "not decrease"),
        ({"velocity_m_s": (-1.0, 1.0), "force_n": (-1.0, 1.0)}, "needs the point"),
        ({"velocity_m_s": (-1.0, 0.0, 1.0), "force_n": (-1.0, 0.0)}, "one force per"),
    ],
)
def test_a_bad_table_is_refused(kwargs: dict[str, tuple[float, ...]], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        TableDamper(**kwargs)


_slopes = st.floats(0.0, 2e4)


@settings(max_examples=25, deadline=None)
@given(
    compression=st.lists(_slopes, min_size=1, max_size=4),
    rebound=st.lists(_slopes, min_size=1, max_size=4),
    gaps=st.tuples(st.floats(0.0, 0.1), st.floats(0.0, 0.1)),
    rates=st.tuples(st.floats(0.0, 1e7), st.floats(0.0, 1e10), st.floats(0.0, 1e7)),
    ratio=st.floats(0.1, 3.0),
    lift_off=st.booleans(),
)
def test_random_valid_corners_stay_finite(
    compression: list[float],
    rebound: list[float],
    gaps: tuple[float, float],
    rates: tuple[float, float, float],
    ratio: float,
    lift_off: bool,
) -> None:
    # Any monotone table (slopes ≥ 0 in 0.1 m/s steps), any stops and ratio: finite answers.
    velocity = [-0.1 * (len(compression) - i) for i in range(len(compression))] + [0.0]
    velocity += [0.1 * (i + 1) for i in range(len(rebound))]
    force = [*(-np.cumsum(np.array(compression[::-1]) * 0.1)[::-1]), 0.0]
    force += list(np.cumsum(np.array(rebound) * 0.1))
    block = Nonlinear(
        motion_ratio=ratio,
        damper=TableDamper(tuple(velocity), tuple(float(f) for f in force)),
        bump_stop=BumpStop(gaps[0], rates[0], rates[1]),
        rebound_stop=ReboundStop(gaps[1], rates[2]),
        tire_lift_off=lift_off,
    )
    run = simulate_quarter_car(CAR, BUMP, SPEED, 0.5, 0.002, nonlinear=block)
    for values in run.signals.values():
        assert np.all(np.isfinite(values))
    assert math.isclose(float(run.histogram_time_fraction.sum()), 1.0)


# --- Monte Carlo ---------------------------------------------------------------------------


@pytest.mark.slow  # 6 × 20 realisations of 1000 m
@pytest.mark.parametrize("road_class", ["B", "C", "D"])
@pytest.mark.parametrize("speed", [10.0, 25.0])
def test_the_linear_cars_confidence_interval_holds_the_closed_form(
    road_class: str, speed: float
) -> None:
    # The closed form: quarter_car_random_response's exact band integrals of |H|² S (checked
    # against quad and a Lyapunov equation in test_random_response.py); 20 roads of 1000 m.
    from olley.physics.nonlinear.monte_carlo import quarter_car_monte_carlo
    from olley.physics.random_response import quarter_car_random_response
    from olley.physics.road_psd import iso8608_psd

    car = QuarterCar(**{**CAR.__dict__, "damping_n_s_per_m": 1500.0})
    road = iso8608_psd(road_class)
    mc = quarter_car_monte_carlo(car, road, speed, (0.01, 10.0))
    exact = quarter_car_random_response(car, road, speed, band_cycles_per_m=(0.01, 10.0))
    for name in (
        "body_acceleration_rms_m_s2",
        "weighted_body_acceleration_rms_m_s2",
        "suspension_travel_rms_m",
        "dynamic_tire_load_rms_n",
    ):
        estimate = mc.metrics[name]
        assert estimate.ci95_low <= getattr(exact, name) <= estimate.ci95_high, name
        assert estimate.ci95_high - estimate.ci95_low < 0.05 * estimate.mean, name


def test_the_same_seed_gives_the_same_roads_and_answer() -> None:
    from olley.physics.nonlinear.monte_carlo import quarter_car_monte_carlo, road_seeds
    from olley.physics.road_psd import iso8608_psd

    car = QuarterCar(**{**CAR.__dict__, "damping_n_s_per_m": 1500.0})
    run = (car, iso8608_psd("C"), 20.0, (0.01, 10.0))
    a = quarter_car_monte_carlo(*run, realizations=3, length_m=200.0, seed=7)
    b = quarter_car_monte_carlo(*run, realizations=3, length_m=200.0, seed=7)
    c = quarter_car_monte_carlo(*run, realizations=2, length_m=200.0, seed=7)
    assert a.metrics == b.metrics
    np.testing.assert_array_equal(
        a.per_realization["dynamic_tire_load_rms_n"][:2],
        c.per_realization["dynamic_tire_load_rms_n"],
    )
    assert road_seeds(7, 2) == road_seeds(7, 3)[:2] and len(set(road_seeds(7, 50))) == 50


@pytest.mark.slow  # 8 roads of 300 m
def test_a_rough_road_flies_the_wheel_and_hits_the_stop() -> None:
    # Class F at 25 m/s with a 1 cm bump-stop gap: some time airborne and on the stop, and the
    # lift-off lowers the dynamic load's r.m.s. below the glued linear tire's (whose "airborne"
    # share is the time its load would be negative, the lift-off it only flags).
    from olley.physics.nonlinear.monte_carlo import quarter_car_monte_carlo
    from olley.physics.road_psd import iso8608_psd

    car = QuarterCar(**{**CAR.__dict__, "damping_n_s_per_m": 1500.0})
    run = (car, iso8608_psd("F"), 25.0, (0.01, 10.0))
    corner = Nonlinear(bump_stop=BumpStop(0.01, 1e5))
    rough = quarter_car_monte_carlo(*run, realizations=4, length_m=300.0, nonlinear=corner)
    linear = quarter_car_monte_carlo(*run, realizations=4, length_m=300.0)
    assert rough.metrics["airborne_fraction"].mean > 0.01
    assert rough.metrics["bump_stop_fraction"].mean > 0.01
    assert linear.metrics["bump_stop_fraction"].mean == 0.0
    tire = "dynamic_tire_load_rms_n"
    assert rough.metrics[tire].mean < linear.metrics[tire].mean


# --- The half car ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "road", [CosineBump(0.05, 0.5, 2.0), Pothole(0.04, 0.8, 1.0), Sine(0.01, 7.0)]
)
def test_straight_tables_on_the_half_car_are_the_linear_half_car(road: object) -> None:
    # Each axle's damper as a table of one corner's share (c/2), no stops, the tires glued:
    # within 1e-4 of each signal's range of the exact linear half car (Van Loan).
    from olley.physics.nonlinear.half_car import simulate_half_car_nonlinear
    from olley.physics.simulation import SIGNAL_NAMES, simulate_half_car

    from tests.physics.vehicles import LECTURE_HALF_CAR as HALF

    exact = simulate_half_car(HALF, road, 12.0, 2.0, 0.001, seat_position_m=0.3)  # type: ignore[arg-type]
    f, r = HALF.front.damping_n_s_per_m / 2, HALF.rear.damping_n_s_per_m / 2
    front = Nonlinear(damper=TableDamper((-1.0, 0.0, 1.0), (-f, 0.0, f)), tire_lift_off=False)
    rear = Nonlinear(damper=TableDamper((-1.0, 0.0, 1.0), (-r, 0.0, r)), tire_lift_off=False)
    stepped, corners = simulate_half_car_nonlinear(
        HALF,
        road,
        12.0,
        2.0,
        0.001,
        front=front,
        rear=rear,
        seat_position_m=0.3,  # type: ignore[arg-type]
    )
    for name in (*SIGNAL_NAMES, "seat_acceleration_m_s2"):
        expected = getattr(exact, name)
        assert np.max(np.abs(getattr(stepped, name) - expected)) <= 1e-4 * np.ptp(expected), name
    # the corner's damper force is one corner's: half the axle's c ẋ
    travel_rate = corners["front"].damper_velocity_m_s
    np.testing.assert_allclose(
        corners["front"].damper_force_n, f * travel_rate, rtol=0, atol=1e-9 * f
    )


# --- The full car ---------------------------------------------------------------------------


@pytest.mark.parametrize("tracks", ["left", "both"])
def test_straight_tables_on_the_full_car_are_the_linear_full_car(tracks: str) -> None:
    # Each wheel's damper as a table, no stops, the tires glued: within 1e-4 of each signal's
    # range of the exact linear full car, a bump under the left wheels (and a pothole under the
    # right ones for "both").
    from olley.physics.nonlinear.full_car import simulate_full_car_nonlinear
    from olley.physics.simulation import simulate_full_car
    from olley.vehicles import PRESETS

    car = next(p for p in PRESETS if p.key == "sedan").full_car
    assert car is not None
    f, r = car.front.damping_n_s_per_m, car.rear.damping_n_s_per_m
    front = Nonlinear(damper=TableDamper((-1.0, 0.0, 1.0), (-f, 0.0, f)), tire_lift_off=False)
    rear = Nonlinear(damper=TableDamper((-1.0, 0.0, 1.0), (-r, 0.0, r)), tire_lift_off=False)
    right = Pothole(0.04, 0.8, 3.0) if tracks == "both" else None
    run = (car, CosineBump(0.05, 0.5, 2.0), 10.0, 2.0, tracks, 0.001, 0.0, right, (0.3, 0.4))
    exact = simulate_full_car(*run)  # type: ignore[arg-type]
    stepped, _ = simulate_full_car_nonlinear(*run, front=front, rear=rear)  # type: ignore[arg-type]
    for name, expected in exact.signals.items():
        span = np.ptp(expected)
        if span > 1e-9:
            assert np.max(np.abs(stepped.signals[name] - expected)) <= 1e-4 * span, name
