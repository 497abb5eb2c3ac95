"""Random response on a road PSD against closed forms and Monte-Carlo time simulations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from olley.physics.half_car import Axle, HalfCar
from olley.physics.quarter_car import QuarterCar, quarter_car_state_space
from olley.physics.random_response import (
    UndampedModeError,
    absorbed_power_at_speed_w,
    half_car_random_response,
    lift_off_probability,
    quarter_car_random_response,
    ride_limiting_speed,
)
from olley.physics.road_psd import iso8608_psd, synthesize_profile
from olley.physics.roads import SampledProfile
from olley.physics.simulation import simulate_half_car
from olley.vehicles import PRESETS, Preset
from olley_shared.vocabulary import NOMINAL_CENTRES_HZ
from scipy import integrate, linalg, signal, stats

# Assumed vehicles (typical passenger-car corner and half car; not from a source).
CAR = QuarterCar(400.0, 40.0, 20000.0, 200000.0, 1500.0, 0.0)
HALF = HalfCar(
    1200.0, 1.2, 1.2, 1.5, Axle(80.0, 40000.0, 3000.0, 400000.0), Axle(70.0, 36000.0, 2800.0, 4e5)
)
BAND = (0.01, 2.0)  # cycle/m: at 20 m/s, 0.2–40 Hz, resolved by the simulations' time steps
SPEED = 20.0


def test_white_velocity_road_against_lyapunov() -> None:
    # Closed form: an ISO-type road S(n) = G (n/n0)^-2 has a white road *velocity* at speed V,
    # one-sided S_ż = (2πf)² G n0² V / f² = 4π² G n0² V. With x = [z1 − z2, z1', z2 − z0, z2']
    # and input w = ż0 (white, intensity W = S_ż/2), the stationary covariance solves
    # A P + P Aᵀ + B W Bᵀ = 0 (scipy.linalg.solve_continuous_lyapunov), no frequency integral:
    #   s' = v1 − v2,  m_s v1' = −k_s s − c (v1 − v2),  d' = v2 − w,
    #   m_us v2' = k_s s + c (v1 − v2) − k_t d.
    # The random response integrates 0.01–10 cycle/m (0.2–200 Hz at 20 m/s); the tails outside
    # hold < 0.5 % of each variance, so 1 % on the r.m.s. values.
    m_s, m_us, k_s, k_t, c = 400.0, 40.0, 20000.0, 200000.0, 1500.0
    g, n0, v = 256e-6, 0.1, SPEED
    a = np.array(
        [
            [0.0, 1.0, 0.0, -1.0],
            [-k_s / m_s, -c / m_s, 0.0, c / m_s],
            [0.0, 0.0, 0.0, 1.0],
            [k_s / m_us, c / m_us, -k_t / m_us, -c / m_us],
        ]
    )
    b = np.array([[0.0], [0.0], [-1.0], [0.0]])
    intensity = 4 * math.pi**2 * g * n0**2 * v / 2
    p = linalg.solve_continuous_lyapunov(a, -intensity * (b @ b.T))
    accel_row = a[1]
    expected_accel = math.sqrt(accel_row @ p @ accel_row)
    expected_travel = math.sqrt(p[0, 0])
    expected_load = k_t * math.sqrt(p[2, 2])
    result = quarter_car_random_response(CAR, iso8608_psd("C"), v, points=8000)
    np.testing.assert_allclose(result.body_acceleration_rms_m_s2, expected_accel, rtol=1e-2)
    np.testing.assert_allclose(result.suspension_travel_rms_m, expected_travel, rtol=1e-2)
    np.testing.assert_allclose(result.dynamic_tire_load_rms_n, expected_load, rtol=1e-2)


def _lyapunov_rms(car: QuarterCar, g_m3: float, speed_m_s: float) -> tuple[float, float, float]:
    """Body acceleration, suspension travel and tire load r.m.s. on an ISO road (w = 2, n0 = 0.1).

    The road velocity is white, one-sided S_ż = 4π² G n0² V, intensity W = S_ż/2; the stationary
    covariance P of x = [z1 − z2, z1', z2 − z0, z2'] solves A P + P Aᵀ + B W Bᵀ = 0.
    """
    m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
    k_s, k_t, c = car.spring_rate_n_per_m, car.tire_rate_n_per_m, car.damping_n_s_per_m
    a = np.array(
        [
            [0.0, 1.0, 0.0, -1.0],
            [-k_s / m_s, -c / m_s, 0.0, c / m_s],
            [0.0, 0.0, 0.0, 1.0],
            [k_s / m_us, c / m_us, -k_t / m_us, -c / m_us],
        ]
    )
    b = np.array([[0.0], [0.0], [-1.0], [0.0]])
    intensity = 4 * math.pi**2 * g_m3 * 0.1**2 * speed_m_s / 2
    p = linalg.solve_continuous_lyapunov(a, -intensity * (b @ b.T))
    return math.sqrt(a[1] @ p @ a[1]), math.sqrt(p[0, 0]), k_t * math.sqrt(p[2, 2])


# The lecture's quarter car (1814/181 kg, 88/704 kN/m) with light damping: 505 N·s/m gives a
# body damping ratio ζ = c/(2√(k_s m_s)) = 0.020, 50 N·s/m gives ζ = 0.002 on both modes.
@pytest.mark.parametrize("damping_n_s_per_m", [50.0, 505.0, 7580.0])
@pytest.mark.parametrize("points", [200, 5000])
def test_light_damping_against_lyapunov(damping_n_s_per_m: float, points: int) -> None:
    # Closed form (Lyapunov, no frequency integral) against the refined quadrature. With a log
    # grid only, 200 points missed the ζ = 0.002 peaks by a factor 2.2; the band 1e-4–100
    # cycle/m (2 mHz–2 kHz at 20 m/s) leaves < 0.01 % of each variance outside, and the
    # quadrature's own error is ~0.1 % (0.1 half-bandwidth steps at each peak), so 0.3 %.
    car = QuarterCar(1814.0, 181.0, 88000.0, 704000.0, damping_n_s_per_m)
    expected = _lyapunov_rms(car, 256e-6, SPEED)
    result = quarter_car_random_response(
        car, iso8608_psd("C"), SPEED, band_cycles_per_m=(1e-4, 100.0), points=points
    )
    got = (
        result.body_acceleration_rms_m_s2,
        result.suspension_travel_rms_m,
        result.dynamic_tire_load_rms_n,
    )
    np.testing.assert_allclose(got, expected, rtol=3e-3)
    assert result.frequency_hz.size == points  # the curves stay on the requested grid
    assert result.body_acceleration_psd.size == points


def _quarter_figures(car: QuarterCar, points: int) -> list[float]:
    r = quarter_car_random_response(car, iso8608_psd("C"), SPEED, points=points)
    return [
        r.body_acceleration_rms_m_s2,
        r.weighted_body_acceleration_rms_m_s2,
        r.suspension_travel_rms_m,
        r.dynamic_tire_load_rms_n,
        r.absorbed_power_w,
    ]


def _half_figures(car: HalfCar, points: int) -> list[float]:
    r = half_car_random_response(car, iso8608_psd("C"), SPEED, points=points)
    return [
        r.seat_acceleration_rms_m_s2,
        r.weighted_seat_acceleration_rms_m_s2,
        r.pitch_acceleration_rms_rad_s2,
        r.front.suspension_travel_rms_m,
        r.rear.suspension_travel_rms_m,
        r.front.dynamic_tire_load_rms_n,
        r.rear.dynamic_tire_load_rms_n,
        r.absorbed_power_w,
    ]


@pytest.mark.parametrize("item", PRESETS, ids=lambda item: item.key)
def test_presets_do_not_depend_on_points(item: Preset) -> None:
    # The r.m.s. values are integrals: they must not change with the curve grid's resolution.
    # 1 % is the reviewer's bound; the refined quadrature in fact agrees to ~0.1 %.
    quarter = item.quarter_car
    np.testing.assert_allclose(
        _quarter_figures(quarter, 200), _quarter_figures(quarter, 5000), rtol=1e-2
    )
    half = item.half_car
    np.testing.assert_allclose(_half_figures(half, 200), _half_figures(half, 5000), rtol=1e-2)


def test_light_damping_does_not_depend_on_points() -> None:
    # c = 50 N·s/m (ζ ≈ 0.002) on the lecture quarter car and on both axles of a half car: the
    # log-grid trapezoid gave values 2.2× off at 200 points; now 200 and 5000 agree to 1 %.
    quarter = QuarterCar(1814.0, 181.0, 88000.0, 704000.0, 50.0)
    np.testing.assert_allclose(
        _quarter_figures(quarter, 200), _quarter_figures(quarter, 5000), rtol=1e-2
    )
    light = HalfCar(
        1200.0, 1.2, 1.2, 1.5, Axle(80.0, 40000.0, 50.0, 400000.0), Axle(70.0, 36000.0, 50.0, 4e5)
    )
    np.testing.assert_allclose(_half_figures(light, 200), _half_figures(light, 5000), rtol=1e-2)


def test_undamped_car_is_refused() -> None:
    # No damping: |H|² has a non-integrable peak at each mode, the mean square diverges.
    undamped = QuarterCar(1814.0, 181.0, 88000.0, 704000.0)
    with pytest.raises(UndampedModeError, match=r"unbounded.*damping_n_s_per_m > 0"):
        quarter_car_random_response(undamped, iso8608_psd("C"), SPEED)
    axle = Axle(80.0, 40000.0, 0.0, 400000.0)
    with pytest.raises(ValueError, match="unbounded"):
        half_car_random_response(HalfCar(1200.0, 1.2, 1.2, 1.5, axle, axle), iso8608_psd("C"), 20.0)
    with pytest.raises(ValueError, match="unbounded"):
        ride_limiting_speed(undamped, iso8608_psd("C"))
    # tire damping alone reaches both modes of the quarter car: bounded, accepted
    tire_damped = QuarterCar(1814.0, 181.0, 88000.0, 704000.0, 0.0, 200.0)
    result = quarter_car_random_response(tire_damped, iso8608_psd("C"), SPEED)
    assert math.isfinite(result.body_acceleration_rms_m_s2)


def test_static_load_and_lift_off() -> None:
    result = quarter_car_random_response(CAR, iso8608_psd("E"), 30.0)
    np.testing.assert_allclose(result.static_tire_load_n, 440.0 * 9.80665)
    np.testing.assert_allclose(
        result.dynamic_to_static_load_ratio,
        result.dynamic_tire_load_rms_n / result.static_tire_load_n,
    )
    # Φ(−F_static/σ): σ = F_static gives Φ(−1) = 0.1587.
    np.testing.assert_allclose(lift_off_probability(100.0, 100.0), stats.norm.cdf(-1.0))
    assert lift_off_probability(0.0, 100.0) == 0.0
    assert 0.0 <= result.lift_off_probability <= 0.5


def test_rougher_and_faster_is_worse() -> None:
    # Lecture: "travelling at a higher speed has the same effect as a rougher road".
    smooth = quarter_car_random_response(CAR, iso8608_psd("B"), SPEED)
    rough = quarter_car_random_response(CAR, iso8608_psd("D"), SPEED)
    fast = quarter_car_random_response(CAR, iso8608_psd("B"), 2 * SPEED)
    # the PSD scales by 16 from B to D: every r.m.s. value scales by 4 exactly (linear model)
    np.testing.assert_allclose(
        rough.body_acceleration_rms_m_s2, 4 * smooth.body_acceleration_rms_m_s2, rtol=1e-12
    )
    assert fast.body_acceleration_rms_m_s2 > smooth.body_acceleration_rms_m_s2
    assert rough.weighted_body_acceleration_rms_m_s2 < rough.body_acceleration_rms_m_s2 * 1.06


def _periodic(profile_m: np.ndarray, step_m: float, x: np.ndarray) -> np.ndarray:
    period = profile_m.size * step_m
    grid = np.arange(profile_m.size) * step_m
    return np.interp(x, grid, profile_m, period=period)


@pytest.mark.parametrize("seed", [0, 1])
def test_quarter_car_against_lsim(seed: int) -> None:
    # Monte-Carlo check (within 5 %): drive the state space of quarter_car_state_space with
    # scipy.signal.lsim over a synthesised class-C profile, 2000 m at 20 m/s, and compare the
    # r.m.s. values over one full period of the (periodic, ifft) profile after 10 s of settling.
    road = iso8608_psd("C")
    step = 0.05
    profile = synthesize_profile(
        road, 2000.0, step, seed=seed, n_min_cycles_per_m=BAND[0], n_max_cycles_per_m=BAND[1]
    )
    period_s = profile.elevation_m.size * step / SPEED
    dt = 0.0025
    t = np.arange(0.0, period_s + 10.0, dt)
    z0 = _periodic(profile.elevation_m, step, SPEED * t)
    a, b, c, d = quarter_car_state_space(CAR)
    _, y, _ = signal.lsim(
        signal.StateSpace(a, b, c, d), np.column_stack([z0, np.gradient(z0, dt)]), t
    )
    y = y[t >= 10.0]
    measured = np.sqrt(np.mean(y**2, axis=0))
    expected = quarter_car_random_response(CAR, road, SPEED, band_cycles_per_m=BAND)
    np.testing.assert_allclose(measured[5], expected.body_acceleration_rms_m_s2, rtol=0.05)
    np.testing.assert_allclose(measured[2], expected.suspension_travel_rms_m, rtol=0.05)
    np.testing.assert_allclose(measured[4], expected.dynamic_tire_load_rms_n, rtol=0.05)


def test_half_car_against_simulation() -> None:
    # Monte-Carlo check with simulate_half_car on a SampledProfile (rear wheel L behind):
    # 1600 m of class-C road at 20 m/s, r.m.s. over one period after 10 s of settling.
    road = iso8608_psd("C")
    step = 0.05
    profile = synthesize_profile(
        road, 1600.0, step, seed=3, n_min_cycles_per_m=BAND[0], n_max_cycles_per_m=BAND[1]
    )
    period_m = profile.elevation_m.size * step
    x = np.arange(-period_m, 2 * period_m, step)
    road_input = SampledProfile(x, _periodic(profile.elevation_m, step, x))
    dt, settle = 0.005, 10.0
    sim = simulate_half_car(
        HALF, road_input, SPEED, duration_s=period_m / SPEED + settle, time_step_s=dt
    )
    first = round(settle / dt)
    window = slice(first, first + round(period_m / SPEED / dt))

    def rms(values: np.ndarray) -> float:
        return float(np.sqrt(np.mean(values[window] ** 2)))

    # seat at the CG: bounce acceleration by the central second difference (gain
    # (sin(ωh/2)/(ωh/2))² ≥ 0.99 below the 11 Hz wheel hop)
    bounce = np.asarray(sim.bounce_m)
    accel = np.zeros_like(bounce)
    accel[1:-1] = (bounce[2:] - 2 * bounce[1:-1] + bounce[:-2]) / dt**2
    expected = half_car_random_response(HALF, road, SPEED, band_cycles_per_m=BAND)
    np.testing.assert_allclose(rms(accel), expected.seat_acceleration_rms_m_s2, rtol=0.05)
    np.testing.assert_allclose(
        rms(np.asarray(sim.front_suspension_travel_m)),
        expected.front.suspension_travel_rms_m,
        rtol=0.05,
    )
    np.testing.assert_allclose(
        rms(np.asarray(sim.rear_suspension_travel_m)),
        expected.rear.suspension_travel_rms_m,
        rtol=0.05,
    )
    np.testing.assert_allclose(
        rms(np.asarray(sim.front_tire_force_n)), expected.front.dynamic_tire_load_rms_n, rtol=0.05
    )
    np.testing.assert_allclose(
        rms(np.asarray(sim.rear_tire_force_n)), expected.rear.dynamic_tire_load_rms_n, rtol=0.05
    )


def test_half_car_delay_matters() -> None:
    # A symmetric car (l_f = l_r, equal axles) on an in-phase input would not pitch at all; with
    # the rear input delayed by L/V it pitches, and at the speed where L/V is half the body
    # period the bounce at the CG is reduced (wheelbase filtering, lecture).
    axle = Axle(80.0, 40000.0, 3000.0, 400000.0)
    symmetric = HalfCar(1200.0, 1.35, 1.35, 1.35, axle, axle)
    result = half_car_random_response(symmetric, iso8608_psd("C"), SPEED)
    assert result.pitch_acceleration_rms_rad_s2 > 0.01
    np.testing.assert_allclose(result.front.static_tire_load_n, result.rear.static_tire_load_n)


def _lyapunov_absorbed_power_w(car: QuarterCar, gd_m3: float, speed_m_s: float) -> float:
    """Absorbed power of the body on an ISO 8608 road (w = 2, n0 = 0.1) over the whole band.

    No frequency integral: the road velocity is white (one-sided S_ż = 4π² Gd n0² V, intensity
    W = S_ż/2), the body acceleration a = A[1]·x drives the Pradko–Lee filter
    H(s) = 14.5 s (s + 44) / ((s + 63)(s² + 24 s + 750)) on a in ft/s² (realised by
    scipy.signal.tf2ss; the mean square of its output is the power in W), and the stationary
    covariance of the car and filter states solves A P + P Aᵀ + B W Bᵀ = 0. P is proportional
    to V, so the ride-limiting speed is 6 W / P(1 m/s).
    """
    m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
    k_s, k_t, c = car.spring_rate_n_per_m, car.tire_rate_n_per_m, car.damping_n_s_per_m
    a = np.array(
        [
            [0.0, 1.0, 0.0, -1.0],
            [-k_s / m_s, -c / m_s, 0.0, c / m_s],
            [0.0, 0.0, 0.0, 1.0],
            [k_s / m_us, c / m_us, -k_t / m_us, -c / m_us],
        ]
    )
    b = np.array([[0.0], [0.0], [-1.0], [0.0]])
    af, bf, cf, df = signal.tf2ss([14.5, 14.5 * 44.0, 0.0], np.polymul([1, 63], [1, 24, 750]))
    assert not np.any(df)  # strictly proper: the power is the filter state's variance
    n = af.shape[0]
    big_a = np.block([[a, np.zeros((4, n))], [bf @ a[1:2] / 0.3048, af]])
    big_b = np.vstack([b, np.zeros((n, 1))])
    intensity = 4 * math.pi**2 * gd_m3 * 0.1**2 * speed_m_s / 2
    p = linalg.solve_continuous_lyapunov(big_a, -intensity * (big_b @ big_b.T))
    out = np.hstack([np.zeros((1, 4)), cf])
    return float((out @ p @ out.T)[0, 0])


GD_M3 = {c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")}  # ISO 8608 Table 1 class means
WIDE_BAND = (1e-3, 1e4)  # cycle/m: at 0.15–60 m/s, virtually the whole power lies inside


@pytest.mark.parametrize("speed_m_s", [1e-3, 1e-2, 0.156, 1.0, 60.0])
def test_absorbed_power_stays_accurate_at_low_speed(speed_m_s: float) -> None:
    # At low speed the band f = nV shrinks towards 0 Hz; the log grid follows it. Against the
    # closed form, on a band of 1e-4 to 1e4 Hz at each speed (so the whole power is in it): the
    # quadrature's error stays ~2e-5 from 1 mm/s to 60 m/s.
    band = (1e-4 / speed_m_s, 1e4 / speed_m_s)
    got = absorbed_power_at_speed_w(CAR, iso8608_psd("H"), speed_m_s, band_cycles_per_m=band)
    expected = _lyapunov_absorbed_power_w(CAR, GD_M3["H"], speed_m_s)
    np.testing.assert_allclose(got, expected, rtol=1e-4)


@pytest.mark.parametrize(("road_class", "case"), [("H", "below"), ("E", "within"), ("A", "above")])
def test_ride_limiting_speed_against_lyapunov(road_class: str, case: str) -> None:
    # Closed form: P ∝ V over the whole band, V* = 6 W / P(1 m/s). Class H: V* = 0.156 m/s,
    # below the searched 1–60 m/s (the old search answered None, as for a smooth road); class E:
    # 9.97 m/s; class A: 2551 m/s, above. The quadrature is ~2e-5 off the closed form, the
    # speed's tolerance 1e-6 (the old 1e-3 m/s was 0.6 % of 0.156 m/s), so 1e-4.
    expected = 6.0 / _lyapunov_absorbed_power_w(CAR, GD_M3[road_class], 1.0)
    result = ride_limiting_speed(CAR, iso8608_psd(road_class), band_cycles_per_m=WIDE_BAND)
    assert result.case == case
    assert (result.search_low_m_s, result.search_high_m_s) == (1.0, 60.0)
    if case == "above":
        assert expected > 60.0
        assert result.speed_m_s is None and result.absorbed_power_w is None
        return
    assert result.speed_m_s is not None and result.absorbed_power_w is not None
    assert (expected < 1.0) == (case == "below")
    np.testing.assert_allclose(result.speed_m_s, expected, rtol=1e-4)
    np.testing.assert_allclose(result.absorbed_power_w, 6.0, rtol=1e-4)
    np.testing.assert_allclose(
        _lyapunov_absorbed_power_w(CAR, GD_M3[road_class], result.speed_m_s), 6.0, rtol=1e-4
    )


def test_ride_limiting_speed_below_the_floor() -> None:
    # Class H reaches 6 W at 0.156 m/s: with the search floored at 0.3 m/s there is no speed
    # (6 W exceeded at the floor already); floored at 0.1 m/s, it is found.
    road = iso8608_psd("H")
    floored = ride_limiting_speed(CAR, road, band_cycles_per_m=WIDE_BAND, floor_m_s=0.3)
    assert floored.case == "below" and floored.floor_m_s == 0.3
    assert floored.speed_m_s is None and floored.absorbed_power_w is None
    found = ride_limiting_speed(CAR, road, band_cycles_per_m=WIDE_BAND, floor_m_s=0.1)
    assert found.case == "below" and found.speed_m_s is not None
    assert 0.1 < found.speed_m_s < 0.3
    with pytest.raises(ValueError, match="floor_m_s"):
        ride_limiting_speed(CAR, road, floor_m_s=2.0)


def test_bad_input() -> None:
    with pytest.raises(ValueError):
        quarter_car_random_response(CAR, iso8608_psd("C"), 0.0)
    with pytest.raises(ValueError):
        quarter_car_random_response(CAR, iso8608_psd("C"), 10.0, band_cycles_per_m=(1.0, 0.5))


def _body_acceleration_per_road(car: QuarterCar, f: np.ndarray) -> np.ndarray:
    """|Z̈1/Z0| of the quarter car from its two equations of motion, solved per frequency here
    (lecture slide "Quarter car model"): (k_s + jωc − m_s ω²) Z1 − (k_s + jωc) Z2 = 0 and
    −(k_s + jωc) Z1 + (k_s + k_t + jω(c + c_t) − m_u ω²) Z2 = (k_t + jω c_t) Z0."""
    w = 2 * np.pi * np.atleast_1d(f)
    ks = car.spring_rate_n_per_m + 1j * w * car.damping_n_s_per_m
    kt = car.tire_rate_n_per_m + 1j * w * car.tire_damping_n_s_per_m
    a11, a12 = ks - car.sprung_mass_kg * w**2, -ks
    a22 = ks + kt - car.unsprung_mass_kg * w**2
    z1 = -a12 * kt / (a11 * a22 - a12 * a12)  # Cramer's rule for Z1 per metre of Z0
    return np.asarray(np.abs(-(w**2) * z1))


def test_third_octave_bands_against_adaptive_quadrature() -> None:
    # The third-octave band r.m.s. of the body acceleration comes from the core. Each
    # band against scipy.integrate.quad of |Z̈1/Z0|² S(f) over its edges, with the closed-form
    # transfer above and the ISO 8608 class C PSD Gd (n/n0)^-2 / V (n = f/V): within 1e-4.
    car = QuarterCar(400.0, 40.0, 20e3, 200e3, damping_n_s_per_m=1500.0)
    speed, gd = 20.0, 256e-6
    result = quarter_car_random_response(car, iso8608_psd("C"), speed)
    bands = result.third_octave
    # The band 0.01–10 cycle/m at 20 m/s is 0.2–200 Hz: the bands 0.25 … 80 Hz all lie inside,
    # as far as the third-octave list goes (0.5–80 Hz).
    assert list(bands.nominal_centre_hz) == list(NOMINAL_CENTRES_HZ)
    for centre, low, high, rms in zip(
        bands.centre_hz, bands.lower_hz, bands.upper_hz, bands.rms, strict=True
    ):

        def integrand(f: float) -> float:
            s_road = gd * (f / speed / 0.1) ** -2 / speed
            return float(_body_acceleration_per_road(car, np.array([f]))[0] ** 2 * s_road)

        expected = np.sqrt(integrate.quad(integrand, low, high, limit=200, epsabs=0)[0])
        assert rms == pytest.approx(expected, rel=1e-4), centre
