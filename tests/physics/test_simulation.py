"""Time-domain half car: the response to the continuous road against solve_ivp (whatever the
time step), against scipy.signal.lsim on a profile, steady states, the extremes and
lift-off between the samples, and the sine response against the frequency response."""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest
import scipy.signal
from numpy.typing import NDArray
from olley.physics.half_car import (
    HalfCar,
    half_car_matrices,
    half_car_response,
    half_car_state_space,
    static_axle_loads_n,
)
from olley.physics.roads import (
    CosineBump,
    ImpulsiveStepError,
    Pothole,
    Road,
    SampledProfile,
    Sine,
    Step,
    road_elevation_m,
)
from olley.physics.simulation import HalfCarSimulation, simulate_half_car
from olley.physics.simulation.stepping import propagate
from olley_shared.vocabulary import MAX_SIMULATION_SAMPLES, STEP_RISE_LENGTH_M
from scipy.integrate import solve_ivp

# The lecture's pitch-bounce body (2120 kg, r_y 1.33 m, l_f 1.267 m, l_r 1.548 m; slide
# "Pitch and bounce", Wong Fig 7.7) on representative axles with shock-absorber and tire
# damping, so that every term of the model is exercised.
from tests.physics.vehicles import LECTURE_HALF_CAR as CAR

SIGNALS = (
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


# --- An independent reference: DOP853 on the continuous road -----------------------------
# The road's elevation and slope are written here from their definitions (not from the core's
# road pieces), and the integrator never steps over a point where the road's slope jumps: the
# time axis is cut at every such point under each wheel.


def _road_and_slope(road: Road, x: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
    """z(x) and dz/dx (the slope just after x) of a road, from the closed forms."""
    if isinstance(road, CosineBump | Pothole):
        h = road.height_m if isinstance(road, CosineBump) else -road.depth_m
        u = (x - road.start_m) / road.length_m
        inside = (u >= 0.0) & (u < 1.0)
        z = np.where(inside, 0.5 * h * (1.0 - np.cos(2 * np.pi * u)), 0.0)
        dz = np.where(inside, np.pi * h / road.length_m * np.sin(2 * np.pi * u), 0.0)
        return z, dz
    if isinstance(road, Step):
        if road.rise_length_m == 0.0:
            return np.where(x >= road.start_m, road.height_m, 0.0), np.zeros_like(x)
        u = (x - road.start_m) / road.rise_length_m
        slope = road.height_m / road.rise_length_m
        return road.height_m * np.clip(u, 0.0, 1.0), np.where((u >= 0) & (u < 1), slope, 0.0)
    if isinstance(road, Sine):
        k = 2 * np.pi / road.wavelength_m
        return road.amplitude_m * np.sin(k * x), road.amplitude_m * k * np.cos(k * x)
    assert isinstance(road, SampledProfile)
    d, e = np.asarray(road.distance_m), np.asarray(road.elevation_m)
    i = np.clip(np.searchsorted(d, x, side="right") - 1, 0, d.size - 2)
    slope = np.where((x >= d[0]) & (x < d[-1]), (e[i + 1] - e[i]) / (d[i + 1] - d[i]), 0.0)
    return np.interp(x, d, e), slope


def _kinks(road: Road) -> list[float]:
    """The distances where the road's slope jumps."""
    if isinstance(road, CosineBump | Pothole):
        return [road.start_m, road.start_m + road.length_m]
    if isinstance(road, Step):
        return [road.start_m, road.start_m + road.rise_length_m]
    if isinstance(road, Sine):
        return []
    return list(road.distance_m)


def _reference(
    car: HalfCar,
    road: Road,
    speed: float,
    times: NDArray[np.float64],
    start: float = 0.0,
) -> dict[str, NDArray[np.float64]]:
    """Every signal at ``times`` (the road's velocity as its left limit), by DOP853 at rtol
    1e-12 on ẋ = A x + B (z0, ż0) with the continuous road under both wheels; the body's
    accelerations are the right-hand side's z̈ and θ̈, taken to the CG, the front axle
    (z̈ − l_f θ̈) and the rear axle (z̈ + l_r θ̈)."""
    a, b, c, d = half_car_state_space(car)
    points = np.array([[1.0, 0.0], [1.0, -car.front_axle_to_cg_m], [1.0, car.rear_axle_to_cg_m]])

    def signals(state: NDArray[np.float64], road_in: NDArray[np.float64]) -> NDArray[np.float64]:
        rates = a @ state + b @ road_in
        return np.concatenate([c[:8] @ state + d[:8] @ road_in, points @ rates[4:6]])

    wheels = np.array([start, start - car.wheelbase_m])
    t_end = float(times[-1])
    cuts = {float((k - w) / speed) for w in wheels for k in _kinks(road)}
    edges = sorted({0.0, t_end, *(t for t in cuts if 0.0 < t < t_end)})

    def u(t: float, side: float) -> NDArray[np.float64]:
        z, dz = _road_and_slope(road, wheels + speed * t + side)
        return np.concatenate([z, speed * dz])

    x = _equilibrium(car, _road_and_slope(road, wheels)[0])
    out = np.empty((times.size, len(SIGNALS)))
    for lo, hi in itertools.pairwise(edges):
        mid = 0.5 * (lo + hi)
        inside = times[(times > lo) & (times <= hi)]

        def rhs(t: float, state: NDArray[np.float64], mid: float = mid) -> NDArray[np.float64]:
            # The road on (lo, hi) is smooth: its slope is that of the open interval's middle
            # piece, so evaluate just inside the interval when t sits on an edge.
            side = 1e-12 if t < mid else -1e-12
            return a @ state + b @ u(t, side)  # type: ignore[no-any-return]

        sol = solve_ivp(
            rhs,
            (lo, hi),
            x,
            method="DOP853",
            rtol=1e-12,
            atol=1e-15,
            max_step=(hi - lo) / 8,
            t_eval=inside if inside.size and inside[-1] == hi else np.append(inside, hi),
        )
        assert sol.success
        for t, state in zip(sol.t, sol.y.T, strict=True):
            where = np.flatnonzero(times == t)
            if where.size:  # the road as sampled, its velocity just before t
                z, dz = _road_and_slope(road, wheels + speed * t)[0], u(t, -1e-9)[2:]
                out[where] = signals(state, np.concatenate([z, dz]))
        x = sol.y[:, -1]
    z0 = _road_and_slope(road, wheels)[0]
    out[times == 0.0] = signals(_equilibrium(car, z0), np.concatenate([z0, [0.0, 0.0]]))
    return {name: out[:, k] for k, name in enumerate(SIGNALS)}


def _equilibrium(car: HalfCar, r0: NDArray[np.float64]) -> NDArray[np.float64]:
    # At rest on the initial road: K q = K_0 z0(0), q̇ = 0.
    mats = half_car_matrices(car)
    return np.concatenate([np.linalg.solve(mats.stiffness, mats.road_stiffness @ r0), np.zeros(4)])


def _profile() -> SampledProfile:
    # A deterministic rough profile: 0.25 m spacing, seeded random walk, 30 m long.
    rng = np.random.default_rng(20260514)
    distance = np.arange(0.0, 30.0, 0.25)
    elevation = np.cumsum(rng.normal(0.0, 2e-3, distance.size))
    return SampledProfile(distance_m=distance, elevation_m=elevation - elevation[0])


CASES: dict[str, tuple[Road, float, float, float]] = {
    # road, speed [m/s], duration [s], start [m]
    "bump": (CosineBump(height_m=0.05, length_m=1.0, start_m=2.0), 10.0, 2.0, 0.0),
    "pothole": (Pothole(depth_m=0.04, length_m=0.6, start_m=1.5), 15.0, 1.5, 0.0),
    "sine": (Sine(amplitude_m=0.01, wavelength_m=4.0), 12.0, 1.5, 0.0),
    "step": (Step(height_m=0.03, start_m=1.0), 13.0, 1.0, 0.0),
    # the profile's samples fall between the time samples under both wheels
    "profile": (_profile(), 10.0, 2.0, 3.05),
}


@pytest.mark.parametrize("time_step", [0.005, 0.02])
@pytest.mark.parametrize("case", sorted(CASES))
def test_agrees_with_solve_ivp_on_the_continuous_road(case: str, time_step: float) -> None:
    # Whatever the time step, the values at t_k are those of the continuous
    # road (a sampled profile: linear between its own samples). DOP853 at rtol 1e-12 is
    # accurate to ~1e-10 of each signal's peak, so 1e-6 of the peak checks with margin.
    road, speed, duration, start = CASES[case]
    sim = simulate_half_car(CAR, road, speed, duration, time_step, start_distance_m=start)
    ref = _reference(CAR, road, speed, sim.time_s, start)
    for name in SIGNALS:
        peak = np.max(np.abs(ref[name]))
        assert peak > 0.0, name
        np.testing.assert_allclose(
            getattr(sim, name), ref[name], rtol=0, atol=1e-6 * peak, err_msg=name
        )


def test_a_bump_shorter_than_a_time_step_still_moves_the_car() -> None:
    # A 5 cm × 0.1 m bump at 50 m/s lasts 2 ms; sampled every 5 ms and joined
    # linearly it vanished (every output 0). On the continuous road the front wheel rises about
    # 2 mm; every sample within 1 % of the peak, and the extremes too.
    road = CosineBump(height_m=0.05, length_m=0.1, start_m=2.0)
    sim = simulate_half_car(CAR, road, 50.0, 0.4, 0.005)
    ref = _reference(CAR, road, 50.0, sim.time_s)
    peak = np.max(np.abs(ref["front_wheel_m"]))
    assert 1.5e-3 < peak < 2.5e-3
    for name in SIGNALS:
        scale = np.max(np.abs(ref[name]))
        np.testing.assert_allclose(getattr(sim, name), ref[name], atol=1e-2 * scale, err_msg=name)
    fine = _reference(CAR, road, 50.0, np.arange(0.0, 0.4 + 1e-12, 2e-5))
    for name in SIGNALS:
        scale = np.max(np.abs(fine[name]))
        assert sim.extremes[name].maximum == pytest.approx(fine[name].max(), abs=1e-2 * scale)
        assert sim.extremes[name].minimum == pytest.approx(fine[name].min(), abs=1e-2 * scale)


def test_a_sine_that_the_samples_hide_still_drives_the_car() -> None:
    # λ = 0.5 m at 50 m/s is 100 Hz, and sampling at 200 Hz hits its zeros: the
    # sampled road was 0, so was the response. The car's wheels do feel it.
    road = Sine(amplitude_m=0.002, wavelength_m=0.5)
    sim = simulate_half_car(CAR, road, 50.0, 0.3, 0.005)
    assert np.max(np.abs(sim.road_front_m)) < 1e-15  # the samples see nothing
    ref = _reference(CAR, road, 50.0, sim.time_s)
    assert np.max(np.abs(ref["front_wheel_m"])) > 1e-5
    for name in SIGNALS:
        scale = np.max(np.abs(ref[name]))
        np.testing.assert_allclose(getattr(sim, name), ref[name], atol=1e-2 * scale, err_msg=name)


@pytest.mark.parametrize("case", ["bump", "step", "profile"])
def test_the_answer_does_not_depend_on_the_time_step(case: str) -> None:
    # The same instants from h = 5, 1 and 0.5 ms agree to round-off (1e-9 of the peak), and
    # the extremes, found between the samples, agree within 0.5 % of each signal's range.
    road, speed, duration, start = CASES[case]
    runs = [
        simulate_half_car(CAR, road, speed, duration, h, start_distance_m=start)
        for h in (0.005, 0.001, 0.0005)
    ]
    for run, every in zip(runs[1:], (5, 10), strict=True):
        for name in SIGNALS:
            coarse, fine = getattr(runs[0], name), getattr(run, name)[::every]
            peak = np.max(np.abs(coarse))
            np.testing.assert_allclose(fine, coarse, rtol=0, atol=1e-9 * peak, err_msg=name)
    for name in SIGNALS:
        span = runs[-1].extremes[name].maximum - runs[-1].extremes[name].minimum
        for run in runs[:-1]:
            for field in ("maximum", "minimum"):
                got, fine = (
                    getattr(run.extremes[name], field),
                    getattr(runs[-1].extremes[name], field),
                )
                assert got == pytest.approx(fine, abs=5e-3 * span), (name, field)


@pytest.mark.slow
def test_a_step_has_a_finite_tire_force_peak_whatever_the_time_step() -> None:
    # With tire damping, a zero-length step's road velocity is an impulse
    # (the peak grew with 1/h: 18.6, 24.9, 32.5 kN at 5, 1, 0.5 ms). A step rises over a
    # tire's contact length, so c_t ż0 = c_t h V/ℓ_r is finite: the extreme, from a fine
    # reference, within 1 % at every h.
    road = Step(height_m=0.05, start_m=2.0)
    assert road.rise_length_m == STEP_RISE_LENGTH_M
    fine = _reference(CAR, road, 20.0, np.arange(0.0, 1.0 + 1e-12, 1e-5))
    peak = fine["front_tire_force_n"].max()
    for h in (0.005, 0.001, 0.0005):
        sim = simulate_half_car(CAR, road, 20.0, 1.0, h)
        assert sim.extremes["front_tire_force_n"].maximum == pytest.approx(peak, rel=1e-2)
        assert sim.front_lift_off_time_s is None or sim.front_lift_off_time_s > 0.1


def test_a_zero_length_step_on_a_damped_tire_is_refused() -> None:
    # An exact jump on a tire with damping gives the tire an impulse c_t h δ(t): no finite peak.
    with pytest.raises(ImpulsiveStepError, match="rise_length_m"):
        simulate_half_car(CAR, Step(0.05, 2.0, rise_length_m=0.0), 10.0, 1.0)
    # Without tire damping the jump is fine: the displacement jumps, no force is infinite.
    undamped = replace(
        CAR,
        front=replace(CAR.front, tire_damping_n_s_per_m=0.0),
        rear=replace(CAR.rear, tire_damping_n_s_per_m=0.0),
    )
    road = Step(0.05, 2.0, rise_length_m=0.0)
    sim = simulate_half_car(undamped, road, 10.0, 1.0)
    ref = _reference(undamped, road, 10.0, sim.time_s)
    for name in SIGNALS:
        scale = np.max(np.abs(ref[name]))
        np.testing.assert_allclose(getattr(sim, name), ref[name], atol=1e-6 * scale, err_msg=name)


def test_matches_scipy_lsim_on_a_profile_sampled_at_the_time_step() -> None:
    # With c_t = 0 the model is ẋ = A x + B0 z0. On a profile whose samples fall on the time
    # samples under both wheels (spacing V h, wheelbase a multiple of it) the road is linear
    # between time samples, which scipy.signal.lsim(interp=True) integrates exactly with its own
    # first-order hold: an independent implementation; both agree to 1e-9 of each peak.
    car = replace(
        CAR,
        front_axle_to_cg_m=1.25,
        rear_axle_to_cg_m=1.55,  # L = 2.8 m = 56 × 0.05 m
        front=replace(CAR.front, tire_damping_n_s_per_m=0.0),
        rear=replace(CAR.rear, tire_damping_n_s_per_m=0.0),
    )
    h, speed = 0.005, 10.0
    distance = np.arange(-4.0, 40.0, speed * h)
    rng = np.random.default_rng(7)
    road = SampledProfile(distance, np.cumsum(rng.normal(0.0, 1e-3, distance.size)))
    sim = simulate_half_car(car, road, speed, 3.0, time_step_s=h)
    a, b, _, _ = half_car_state_space(car)
    u = np.stack([sim.road_front_m, sim.road_rear_m], axis=1)
    x0 = _equilibrium(car, u[0])
    _, _, x = scipy.signal.lsim(
        (a, b[:, :2], np.eye(8), np.zeros((8, 2))), u, sim.time_s, X0=x0, interp=True
    )
    ref = {
        "bounce_m": x[:, 0],
        "front_wheel_m": x[:, 2],
        "rear_suspension_travel_m": x[:, 0] + car.rear_axle_to_cg_m * x[:, 1] - x[:, 3],
        "front_tire_force_n": car.front.tire_rate_n_per_m * (u[:, 0] - x[:, 2]),
    }
    for name, expected in ref.items():
        peak = np.max(np.abs(expected))
        np.testing.assert_allclose(
            getattr(sim, name), expected, rtol=0, atol=1e-9 * peak, err_msg=name
        )


def test_step_settles_to_rigid_translation() -> None:
    # After a step of height h under both wheels the static equilibrium is K q = K_0 (h, h),
    # solved by the rigid translation q = (h, 0, h, h): no spring is deflected (closed form).
    # The slowest mode decays like e^{−ζω t} with ζω ≈ 1.1 1/s; after 20 s that is ~1e-9, so
    # the final values match to 1e-6 of h (tire force: 1e-6 of k_t h).
    h = 0.05
    sim = simulate_half_car(CAR, Step(height_m=h, start_m=2.0), 10.0, 20.0)
    np.testing.assert_allclose(sim.road_front_m[-1], h, rtol=0, atol=0)
    np.testing.assert_allclose(sim.road_rear_m[-1], h, rtol=0, atol=0)
    for name in ("bounce_m", "front_wheel_m", "rear_wheel_m"):
        np.testing.assert_allclose(getattr(sim, name)[-1], h, rtol=0, atol=1e-6 * h)
    for name in ("pitch_rad", "front_suspension_travel_m", "rear_suspension_travel_m"):
        np.testing.assert_allclose(getattr(sim, name)[-1], 0.0, rtol=0, atol=1e-6 * h)
    k_t = CAR.front.tire_rate_n_per_m
    np.testing.assert_allclose(sim.front_tire_force_n[-1], 0.0, rtol=0, atol=1e-6 * k_t * h)
    np.testing.assert_allclose(sim.rear_tire_force_n[-1], 0.0, rtol=0, atol=1e-6 * k_t * h)
    # Before the step reaches the front wheel (t < 0.2 s) nothing moves: zero deviations.
    before = sim.time_s < 0.2 - 1e-9
    assert np.all(sim.bounce_m[before] == 0.0)
    assert np.all(sim.front_tire_force_n[before] == 0.0)


def test_starts_in_equilibrium_on_a_raised_road() -> None:
    # A flat road 0.1 m up everywhere: the car starts at rest in its equilibrium there (rigid
    # translation by 0.1 m), so nothing moves (equilibrium solve: round-off ~1e-15 m).
    road = SampledProfile(distance_m=[0.0, 100.0], elevation_m=[0.1, 0.1])
    sim = simulate_half_car(CAR, road, 10.0, 2.0)
    np.testing.assert_allclose(sim.bounce_m, 0.1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(sim.pitch_rad, 0.0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(sim.front_tire_force_n, 0.0, rtol=0, atol=1e-6)


@pytest.mark.slow
def test_lift_off_flags_and_time_follow_the_continuous_road() -> None:
    front_static, rear_static = static_axle_loads_n(CAR)
    # A 0.2 m bump only 0.5 m long at 30 m/s (108 km/h) hits the wheels at 60 Hz, far above wheel
    # hop: the tire is compressed hard, then the wheel flies up past its static deflection
    # (m g/k_t ≈ 3.4 cm front) and the dynamic load falls below −static: lift-off.
    road = CosineBump(0.2, 0.5, start_m=2.0)
    h = 0.005
    big = simulate_half_car(CAR, road, 30.0, 1.5, h)
    assert big.front_static_load_n == front_static
    assert big.rear_static_load_n == rear_static
    # A flag says the tire left the ground at some time of the step that ends at the sample
    # (t_{k−1}, t_k]; the reference on a 20 µs grid says when.
    fine_t = np.arange(0.0, 1.5 + 1e-12, 2e-5)
    fine = _reference(CAR, road, 30.0, fine_t)
    for side, static, flags, first in (
        ("front", front_static, big.front_lift_off, big.front_lift_off_time_s),
        ("rear", rear_static, big.rear_lift_off, big.rear_lift_off_time_s),
    ):
        off = fine[f"{side}_tire_force_n"] < -static
        assert off.any() and first is not None
        assert first == pytest.approx(fine_t[np.argmax(off)], abs=4e-5)
        step = np.ceil(fine_t[off] / h - 1e-9).astype(int)  # the sample that ends each step
        expected = np.zeros_like(flags)
        expected[step] = True
        np.testing.assert_array_equal(flags, expected)
        # Every sample below −static is flagged; the flags catch the lift-offs between too.
        assert np.all(flags[getattr(big, f"{side}_tire_force_n") < -static])
    # A 1 cm, 2 m long bump at 10 m/s (5 Hz): dynamic loads of a few hundred N, far from the
    # ~12 kN static loads.
    small = simulate_half_car(CAR, CosineBump(0.01, 2.0, start_m=2.0), 10.0, 2.0)
    assert not small.front_lift_off.any()
    assert not small.rear_lift_off.any()
    assert small.front_lift_off_time_s is None and small.rear_lift_off_time_s is None
    assert np.max(np.abs(small.front_tire_force_n)) < 0.2 * front_static


@pytest.mark.slow
def test_extremes_are_those_of_the_continuous_response() -> None:
    # Samples 50 ms apart (4.5 per period of the ~11 Hz wheel hop) miss the peaks; the extremes,
    # found between them, match the reference on a 20 µs grid within 0.5 % of each signal's
    # range, and say when.
    road, speed, duration, start = CASES["bump"]
    sim = simulate_half_car(CAR, road, speed, duration, 0.05, start)
    fine_t = np.arange(0.0, duration + 1e-12, 2e-5)
    fine = _reference(CAR, road, speed, fine_t, start)
    for name in SIGNALS:
        span = fine[name].max() - fine[name].min()
        got = sim.extremes[name]
        assert got.maximum == pytest.approx(fine[name].max(), abs=5e-3 * span), name
        assert got.minimum == pytest.approx(fine[name].min(), abs=5e-3 * span), name
        assert got.time_of_maximum_s == pytest.approx(fine_t[np.argmax(fine[name])], abs=2e-3)
        assert got.time_of_minimum_s == pytest.approx(fine_t[np.argmin(fine[name])], abs=2e-3)


def test_sine_steady_state_matches_frequency_response() -> None:
    # A sine road a sin(2πx/λ) at speed V is the input a sin(ωt), ω = 2πV/λ, at the front wheel
    # and the same delayed by L/V at the rear: in steady state each output is
    # Re(H(ω) a e^{j(ωt − π/2)}) with H from half_car_response. Transients decay like
    # e^{−1.1 t} (slowest mode), ~3e-7 after 14 s; the road is integrated as the sine itself
    # exactly, so amplitude and phase agree to 1e-5. The body's accelerations are −ω² times its
    # points' displacements Z − x Θ; the seat's is the response's own seat acceleration.
    amplitude, wavelength, speed = 0.01, 15.0, 19.5  # 1.3 Hz, near the body modes
    omega = 2 * np.pi * speed / wavelength
    seat = 0.4
    sim = simulate_half_car(CAR, Sine(amplitude, wavelength), speed, 20.0, seat_position_m=seat)
    h = half_car_response(CAR, speed, np.array([omega / (2 * np.pi)]), seat)
    front, rear = CAR.front_axle_to_cg_m, -CAR.rear_axle_to_cg_m
    late = sim.time_s >= 14.0
    t = sim.time_s[late]
    basis = np.stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)], axis=1)
    for name, gain in (
        ("bounce_m", h.bounce[0]),
        ("pitch_rad", h.pitch[0]),
        ("front_wheel_m", h.front_wheel[0]),
        ("rear_suspension_travel_m", h.rear_suspension_travel[0]),
        # the accelerations: −ω² times the body point's displacement Z − x Θ
        ("body_acceleration_m_s2", -(omega**2) * h.bounce[0]),
        ("front_body_acceleration_m_s2", -(omega**2) * (h.bounce[0] - front * h.pitch[0])),
        ("rear_body_acceleration_m_s2", -(omega**2) * (h.bounce[0] - rear * h.pitch[0])),
        ("seat_acceleration_m_s2", h.seat_acceleration[0]),
    ):
        coef, *_ = np.linalg.lstsq(basis, getattr(sim, name)[late], rcond=None)
        measured = complex(coef[1], -coef[2])  # c cos + s sin = Re((c − j s) e^{jωt})
        expected = gain * amplitude * -1j  # a sin(ωt) = Re(−j a e^{jωt})
        assert abs(measured) == pytest.approx(abs(expected), rel=1e-5), name
        assert abs(measured - expected) <= 1e-5 * abs(expected), name  # phase too
        assert abs(coef[0]) <= 1e-5 * abs(expected), name  # no offset


def test_time_axis_and_wheel_positions() -> None:
    road = Step(height_m=0.02, start_m=5.0)
    sim: HalfCarSimulation = simulate_half_car(
        CAR, road, 8.0, 1.0, time_step_s=0.01, start_distance_m=1.0
    )
    assert sim.time_s.size == 101  # floor(1.0/0.01) + 1
    np.testing.assert_allclose(sim.time_s, np.arange(101) * 0.01, rtol=0, atol=1e-15)
    np.testing.assert_allclose(sim.front_distance_m, 1.0 + 8.0 * sim.time_s, rtol=1e-15)
    np.testing.assert_array_equal(
        sim.road_rear_m, road_elevation_m(road, sim.front_distance_m - CAR.wheelbase_m)
    )
    np.testing.assert_array_equal(sim.road_front_m, road_elevation_m(road, sim.front_distance_m))


def test_sample_limit() -> None:
    dt = 0.005
    ok = simulate_half_car(CAR, Sine(0.01, 5.0), 10.0, (MAX_SIMULATION_SAMPLES - 1) * dt, dt)
    assert ok.time_s.size == MAX_SIMULATION_SAMPLES
    with pytest.raises(ValueError, match="exceeds the limit"):
        simulate_half_car(CAR, Sine(0.01, 5.0), 10.0, MAX_SIMULATION_SAMPLES * dt, dt)


def test_single_step() -> None:
    sim = simulate_half_car(CAR, Sine(0.01, 5.0), 10.0, 0.005)
    assert sim.time_s.size == 2


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"speed_m_s": 0.0}, "speed_m_s"),
        ({"speed_m_s": math.inf}, "speed_m_s"),
        ({"duration_s": -1.0}, "duration_s"),
        ({"duration_s": 0.001}, "at least one time_step_s"),
        ({"time_step_s": 0.0}, "time_step_s"),
        ({"start_distance_m": math.nan}, "start_distance_m"),
    ],
)
def test_invalid_arguments_raise(kwargs: dict[str, float], message: str) -> None:
    arguments = {"speed_m_s": 10.0, "duration_s": 1.0, "time_step_s": 0.005}
    arguments.update(kwargs)
    with pytest.raises(ValueError, match=message):
        simulate_half_car(CAR, Sine(0.01, 5.0), **arguments)


@pytest.mark.parametrize("steps", [1, 2, 15, 16, 17, 33, 2000])
def test_blocked_recursion_equals_plain_loop(steps: int) -> None:
    # The blocked recursion is the plain loop x_{k+1} = Φ x_k + f_k summed in another order:
    # equal to round-off (1e-13 of the largest state for a stable Φ with spectral radius 0.9).
    rng = np.random.default_rng(steps)
    phi = rng.normal(size=(8, 8))
    phi *= 0.9 / np.max(np.abs(np.linalg.eigvals(phi)))
    forced = rng.normal(size=(steps, 8))
    x0 = rng.normal(size=8)
    expected = np.empty((steps, 8))
    x = x0
    for k in range(steps):
        x = phi @ x + forced[k]
        expected[k] = x
    got = propagate(phi, x0, forced)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13 * np.max(np.abs(expected)))
