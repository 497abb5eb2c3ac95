"""Quarter car: the lecture's worked example, an independent state-space model, invariants."""

from __future__ import annotations

import math
from dataclasses import replace
from decimal import Decimal, getcontext

import control
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray
from olley.physics.constants import GRAVITY_M_S2
from olley.physics.quarter_car import (
    QUARTER_CAR_INPUTS,
    QUARTER_CAR_OUTPUTS,
    QUARTER_CAR_STATES,
    QuarterCar,
    QuarterCarResponse,
    magnitude_and_phase,
    parameter_study,
    quarter_car_modes,
    quarter_car_response,
    quarter_car_state_space,
    static_tire_load_n,
    undamped_frequencies_rad_s2,
)

# The lecture's exercise (slide "Exercise"): 1814 kg / 181 kg, 88 kN/m / 704 kN/m, undamped.
LECTURE_CAR = QuarterCar(
    sprung_mass_kg=1814.0,
    unsprung_mass_kg=181.0,
    spring_rate_n_per_m=88e3,
    tire_rate_n_per_m=704e3,
)
# The same car with a shock absorber (ζ ≈ 0.3 on the body) and some tire damping.
DAMPED_CAR = replace(LECTURE_CAR, damping_n_s_per_m=7_000.0, tire_damping_n_s_per_m=350.0)
# Other cars for the cross-check: a light sports car, a heavy truck with large tire damping,
# a lightly damped car (sharp resonances).
OTHER_CARS = [
    QuarterCar(300.0, 45.0, 40e3, 250e3, 2_500.0, 100.0),
    QuarterCar(4_000.0, 600.0, 600e3, 3.5e6, 40_000.0, 5_000.0),
    QuarterCar(400.0, 40.0, 20e3, 200e3, 200.0, 20.0),
]
FREQUENCIES_HZ = np.geomspace(0.1, 100.0, 50)

# Two double-precision evaluations of the same rational functions differ by the conditioning
# of the 2×2 (or 4×4) solve times ε; 1e-9 relative leaves ample margin at these damping levels.
RTOL_CROSS_CHECK = 1e-9


def _half_unit(printed: float, decimals: int) -> tuple[float, float]:
    """(value, tolerance) for a value the lecture prints with ``decimals`` decimals."""
    return printed, 0.5 * 10.0**-decimals


# --- the lecture's worked example -----------------------------------------------------------


def test_lecture_exact_frequencies_to_printed_digits() -> None:
    # Lecture, '"Exact" body and wheel hop frequencies' and the "Exercise" slide:
    # f_n1 = 1.044 Hz and f_n2 = 10.53 Hz (the digits); the slide also prints 10.534 Hz
    # and ω_n2² = 4.3811e3 rad²/s².
    modes = quarter_car_modes(LECTURE_CAR)
    for computed, (printed, tol) in [
        (modes.body_frequency_hz, _half_unit(1.044, 3)),
        (modes.wheel_hop_frequency_hz, _half_unit(10.53, 2)),
        (modes.wheel_hop_frequency_hz, _half_unit(10.534, 3)),
    ]:
        np.testing.assert_allclose(computed, printed, atol=tol)
    _, w2_sq = undamped_frequencies_rad_s2(LECTURE_CAR)
    np.testing.assert_allclose(w2_sq, 4.3811e3, atol=0.05)


def test_lecture_body_frequency_1_0442_within_the_slide_rounding() -> None:
    # The slide prints f_n1 = 1.0442 Hz, computed as (B1 − ρ)/(2A1) from B1 = 1.4526e9 and
    # ρ = 1.4243e9, both rounded to 5 significant digits (±5e4). That subtraction cancels
    # 98 % of the digits, so the slide's last digit carries the rounding of B1 and ρ:
    # δ(ω²) = (5e4 + 5e4)/(2A1), δf = δ(ω²)/(8π² f). The exact value (1.04447 Hz) lies
    # within that band around 1.0442 Hz, while a 5-digit tolerance (5e-5) would not hold.
    a1 = 1814.0 * 181.0  # slide: A1 = 328.334e3 kg²
    f1 = quarter_car_modes(LECTURE_CAR).body_frequency_hz
    delta_f = (1e5 / (2 * a1)) / (8 * math.pi**2 * f1)
    np.testing.assert_allclose(f1, 1.0442, atol=delta_f)
    # (The slide is not consistent in its 5th digit: it also prints ω_n1² = 43.043 and
    # ω_n1 = 6.5008 rad/s, and √43.043/2π = 1.0442 but 6.5008/2π = 1.0346.)


def test_lecture_approximate_frequencies_to_printed_digits() -> None:
    # Lecture, "Approximate body and wheel hop frequencies": k* = 78.2222 kN/m,
    # f_Body = 1.0451 Hz (issue: 1.045 Hz), f_Wheel = 10.528 Hz (issue: 10.53 Hz).
    modes = quarter_car_modes(LECTURE_CAR)
    for computed, (printed, tol) in [
        (modes.body_frequency_approx_hz, _half_unit(1.045, 3)),
        (modes.body_frequency_approx_hz, _half_unit(1.0451, 4)),
        (modes.wheel_hop_frequency_approx_hz, _half_unit(10.53, 2)),
        (modes.wheel_hop_frequency_approx_hz, _half_unit(10.528, 3)),
    ]:
        np.testing.assert_allclose(computed, printed, atol=tol)


def test_lecture_characteristic_coefficients() -> None:
    # Lecture: A1 = 328.334e3 kg², B1 = 1.4526e9, C1 = 61.952e9 (SI: k_s k_tr = 6.1952e10 N²/m²;
    # the slide writes 88e6 · 704e6 = 61.952e9, mixing kN and N). Vieta: ω1² ω2² = C1/A1 and
    # ω1² + ω2² = B1/A1 with the slide's 5-digit values: 5e-5 relative.
    w1_sq, w2_sq = undamped_frequencies_rad_s2(LECTURE_CAR)
    np.testing.assert_allclose(w1_sq * w2_sq, 6.1952e10 / 328.334e3, rtol=5e-5)
    np.testing.assert_allclose(w1_sq + w2_sq, 1.4526e9 / 328.334e3, rtol=5e-5)


def test_undamped_modes_have_zero_damping_ratio() -> None:
    modes = quarter_car_modes(LECTURE_CAR)
    assert modes.modes[0].damping_ratio == 0.0
    assert modes.modes[1].damping_ratio == 0.0
    assert modes.modes[0].natural_frequency_hz == modes.body_frequency_hz


# --- closed forms -----------------------------------------------------------------------------


def test_undamped_responses_match_the_lecture_closed_form() -> None:
    # Lecture, "Transmissibility ratios when neglecting the damping":
    #   Z1/Z0 = k_s k_tr / (m_s m_us (ω_n1² − ω²)(ω_n2² − ω²))
    #   Z2/Z0 = k_tr (k_s − m_s ω²) / (m_s m_us (ω_n1² − ω²)(ω_n2² − ω²))
    # Same rational function in another factorisation: 1e-10 relative (the grid stays away
    # from the natural frequencies by at least 0.5 %).
    car = LECTURE_CAR
    w1_sq, w2_sq = undamped_frequencies_rad_s2(car)
    f = np.geomspace(0.1, 100.0, 50)
    w_sq = (2 * np.pi * f) ** 2
    assert np.min(np.abs(w_sq / w1_sq - 1)) > 5e-3 and np.min(np.abs(w_sq / w2_sq - 1)) > 5e-3
    denominator = car.sprung_mass_kg * car.unsprung_mass_kg * (w1_sq - w_sq) * (w2_sq - w_sq)
    k_s, k_tr = car.spring_rate_n_per_m, car.tire_rate_n_per_m
    response = quarter_car_response(car, f)
    np.testing.assert_allclose(response.body, k_s * k_tr / denominator, rtol=1e-10)
    np.testing.assert_allclose(
        response.wheel, k_tr * (k_s - car.sprung_mass_kg * w_sq) / denominator, rtol=1e-10
    )


def test_damped_modes_reproduce_the_characteristic_polynomial() -> None:
    # Expanding det(M s² + C s + K) of the equations of motion by hand gives
    #   m_s m_us s⁴ + (m_s (c + c_t) + m_us c) s³ + (m_s (k_s + k_tr) + m_us k_s + c c_t) s²
    #   + (c k_tr + c_t k_s) s + k_s k_tr.
    # The two modes must factor it as m_s m_us Π (s² + 2ζω_n s + ω_n²); eigenvalues come from
    # LAPACK on a 4×4 matrix: 1e-9 relative on the coefficients.
    for car in [DAMPED_CAR, *OTHER_CARS, replace(LECTURE_CAR, damping_n_s_per_m=2e5)]:
        m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
        k_s, k_tr = car.spring_rate_n_per_m, car.tire_rate_n_per_m
        c, c_t = car.damping_n_s_per_m, car.tire_damping_n_s_per_m
        expected = np.array(
            [
                m_s * m_us,
                m_s * (c + c_t) + m_us * c,
                m_s * (k_s + k_tr) + m_us * k_s + c * c_t,
                c * k_tr + c_t * k_s,
                k_s * k_tr,
            ]
        )
        product = np.array([m_s * m_us])
        for mode in quarter_car_modes(car).modes:
            w = 2 * math.pi * mode.natural_frequency_hz
            product = np.polymul(product, [1.0, 2 * mode.damping_ratio * w, w * w])
        np.testing.assert_allclose(product, expected, rtol=1e-9)


def test_heavy_damping_gives_an_overdamped_mode() -> None:
    # With c = 2e5 N·s/m the damper locks body and wheel: one oscillating mode of both masses
    # on the tire, near √(k_tr/(m_s + m_us))/2π = 2.99 Hz, and one overdamped mode (ζ > 1).
    modes = quarter_car_modes(replace(LECTURE_CAR, damping_n_s_per_m=2e5)).modes
    np.testing.assert_allclose(
        modes[0].natural_frequency_hz, math.sqrt(704e3 / 1995.0) / (2 * math.pi), rtol=1e-2
    )
    assert modes[0].damping_ratio < 0.1
    assert modes[1].damping_ratio > 1.0


# --- independent formulation: a state-space model in python-control ---------------------------


def _reference_system(car: QuarterCar) -> control.StateSpace:
    """The lecture's equations in relative coordinates, driven by the road velocity.

    States x = [z1 − z2, z2 − z0, z1', z2'], input w = z0', outputs
    y = [z1', z2', z1 − z2, z2 − z0, k_tr (z0 − z2) + c_t (z0' − z2'), z1''].
      x1' = x3 − x4,  x2' = x4 − w,
      m_s x3' = −k_s x1 − c (x3 − x4),
      m_us x4' = k_s x1 + c (x3 − x4) − k_tr x2 − c_t (x4 − w).
    Per metre of road displacement (Z0 = W/jω): Z1/Z0 = Y1/W, Z2/Z0 = Y2/W, and the other
    outputs are jω Y/W.
    """
    m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
    k_s, k_tr = car.spring_rate_n_per_m, car.tire_rate_n_per_m
    c, c_t = car.damping_n_s_per_m, car.tire_damping_n_s_per_m
    x3_dot = [-k_s / m_s, 0.0, -c / m_s, c / m_s]
    a = [
        [0.0, 0.0, 1.0, -1.0],
        [0.0, 0.0, 0.0, 1.0],
        x3_dot,
        [k_s / m_us, -k_tr / m_us, c / m_us, -(c + c_t) / m_us],
    ]
    b = [[0.0], [-1.0], [0.0], [c_t / m_us]]
    cc = [
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, -k_tr, 0.0, -c_t],
        x3_dot,
    ]
    d = [[0.0], [0.0], [0.0], [0.0], [c_t], [0.0]]
    return control.ss(a, b, cc, d)


def _reference_response(
    car: QuarterCar, f: NDArray[np.float64]
) -> dict[str, NDArray[np.complex128]]:
    jw = 2j * np.pi * f
    y = control.frequency_response(_reference_system(car), 2 * np.pi * f).complex[:, 0, :]
    return {
        "body": y[0],
        "wheel": y[1],
        "suspension_travel": jw * y[2],
        "tire_deflection": jw * y[3],
        "dynamic_tire_load": jw * y[4],
        "body_acceleration": jw * y[5],
    }


@pytest.mark.parametrize("car", [DAMPED_CAR, *OTHER_CARS])
def test_every_response_matches_a_python_control_state_space_model(car: QuarterCar) -> None:
    # Independent formulation of the same equations (relative coordinates, velocity input),
    # evaluated by python-control at 50 frequencies; see RTOL_CROSS_CHECK.
    response = quarter_car_response(car, FREQUENCIES_HZ)
    reference = _reference_response(car, FREQUENCIES_HZ)
    for name, expected in reference.items():
        np.testing.assert_allclose(
            getattr(response, name), expected, rtol=RTOL_CROSS_CHECK, err_msg=name
        )


@pytest.mark.parametrize("car", [DAMPED_CAR, *OTHER_CARS])
def test_state_space_matches_the_reference_model(car: QuarterCar) -> None:
    # quarter_car_state_space has inputs [z0, z0']: per metre of road, G[:, 0] + jω G[:, 1].
    a, b, c, d = quarter_car_state_space(car)
    assert a.shape == (len(QUARTER_CAR_STATES),) * 2
    assert b.shape == (len(QUARTER_CAR_STATES), len(QUARTER_CAR_INPUTS))
    assert c.shape == (len(QUARTER_CAR_OUTPUTS), len(QUARTER_CAR_STATES))
    g = control.frequency_response(control.ss(a, b, c, d), 2 * np.pi * FREQUENCIES_HZ).complex
    per_road_metre = g[:, 0, :] + 2j * np.pi * FREQUENCIES_HZ * g[:, 1, :]
    reference = _reference_response(car, FREQUENCIES_HZ)
    for row, name in enumerate(QUARTER_CAR_OUTPUTS):
        field = {
            "body_displacement_m": "body",
            "wheel_displacement_m": "wheel",
            "suspension_travel_m": "suspension_travel",
            "tire_deflection_m": "tire_deflection",
            "dynamic_tire_load_n": "dynamic_tire_load",
            "body_acceleration_m_s2": "body_acceleration",
        }[name]
        np.testing.assert_allclose(
            per_road_metre[row], reference[field], rtol=RTOL_CROSS_CHECK, err_msg=name
        )


def test_tire_load_and_acceleration_definitions() -> None:
    # Contract: dynamic_tire_load = (k_tr + jω c_t)(Z0 − Z2)/Z0, body_acceleration = −ω² Z1/Z0.
    r = quarter_car_response(DAMPED_CAR, FREQUENCIES_HZ)
    jw = 2j * np.pi * FREQUENCIES_HZ
    z_t = DAMPED_CAR.tire_rate_n_per_m + jw * DAMPED_CAR.tire_damping_n_s_per_m
    np.testing.assert_allclose(r.dynamic_tire_load, z_t * (1 - r.wheel), rtol=1e-8)
    np.testing.assert_allclose(r.body_acceleration, jw**2 * r.body, rtol=1e-12)
    np.testing.assert_allclose(r.suspension_travel, r.body - r.wheel, rtol=1e-8, atol=1e-12)


def test_magnitude_and_phase() -> None:
    # magnitude · e^{j phase} rebuilds the response (1e-12: one exp and one product), the phase
    # is continuous (no jump of π or more between neighbours) and starts at 0 since the damped
    # body follows the road at low frequency (phase O(ω) ~ 1e-3 rad at 0.01 Hz).
    r = quarter_car_response(DAMPED_CAR, np.geomspace(0.01, 200.0, 400))
    magnitude, phase = magnitude_and_phase(r.body)
    np.testing.assert_allclose(magnitude * np.exp(1j * phase), r.body, rtol=1e-12)
    assert np.max(np.abs(np.diff(phase))) < np.pi
    np.testing.assert_allclose(phase[0], 0.0, atol=1e-2)
    np.testing.assert_allclose(magnitude[0], 1.0, atol=1e-3)


# --- parameter studies ------------------------------------------------------------------------


def test_parameter_study_is_the_response_of_each_modified_car() -> None:
    values = [20.0, 40.0, 80.0]
    study = parameter_study(DAMPED_CAR, "unsprung_mass_kg", values, FREQUENCIES_HZ)
    assert len(study) == 3
    for value, response in zip(values, study, strict=True):
        expected = quarter_car_response(replace(DAMPED_CAR, unsprung_mass_kg=value), FREQUENCIES_HZ)
        np.testing.assert_array_equal(response.body, expected.body)
    with pytest.raises(ValueError):
        parameter_study(DAMPED_CAR, "tire_rate_n_per_m", values, FREQUENCIES_HZ)  # type: ignore[arg-type]
    with pytest.raises(ValueError):
        parameter_study(DAMPED_CAR, "damping_n_s_per_m", [], FREQUENCIES_HZ)


def test_parameter_studies_reproduce_the_lecture_conclusions() -> None:
    # Lecture, "Two-dof model" conclusions:
    # - lower unsprung mass: lower body transmissibility between the two natural frequencies
    #   (checked at 4 Hz, between 1 and 10 Hz);
    # - higher damping: lower suspension travel and tire load at the body resonance;
    # - softer spring: lower body transmissibility between the two natural frequencies.
    f = np.array([1.0, 4.0])
    light, heavy = parameter_study(DAMPED_CAR, "unsprung_mass_kg", [100.0, 300.0], f)
    assert abs(light.body[1]) < abs(heavy.body[1])
    soft, hard = parameter_study(DAMPED_CAR, "damping_n_s_per_m", [2_000.0, 10_000.0], f)
    assert abs(hard.suspension_travel[0]) < abs(soft.suspension_travel[0])
    assert abs(hard.dynamic_tire_load[0]) < abs(soft.dynamic_tire_load[0])
    soft_k, stiff_k = parameter_study(DAMPED_CAR, "spring_rate_n_per_m", [44e3, 176e3], f)
    assert abs(soft_k.body[1]) < abs(stiff_k.body[1])


# --- other functions and validation -----------------------------------------------------------


def test_static_tire_load() -> None:
    # (m_s + m_us) g with the standard gravity 9.80665 m/s².
    assert GRAVITY_M_S2 == 9.80665
    np.testing.assert_allclose(static_tire_load_n(LECTURE_CAR), 1995.0 * 9.80665, rtol=1e-15)
    np.testing.assert_allclose(static_tire_load_n(LECTURE_CAR, 9.81), 1995.0 * 9.81, rtol=1e-15)


@pytest.mark.parametrize(
    "changes",
    [
        {"sprung_mass_kg": 0.0},
        {"unsprung_mass_kg": -1.0},
        {"spring_rate_n_per_m": math.nan},
        {"tire_rate_n_per_m": math.inf},
        {"damping_n_s_per_m": -1.0},
        {"tire_damping_n_s_per_m": math.nan},
    ],
)
def test_invalid_car_raises(changes: dict[str, float]) -> None:
    with pytest.raises(ValueError):
        replace(DAMPED_CAR, **changes)


def test_invalid_frequencies_raise() -> None:
    for bad in ([], [-1.0], [math.nan], [[1.0, 2.0]]):
        with pytest.raises(ValueError):
            quarter_car_response(DAMPED_CAR, bad)


def test_zero_frequency_is_exact() -> None:
    # At ω = 0 the car follows the road exactly: Z1 = Z2 = Z0, no deflection, no tire load.
    r = quarter_car_response(DAMPED_CAR, [0.0])
    assert r.body[0] == 1.0 and r.wheel[0] == 1.0
    assert r.suspension_travel[0] == 0.0 and r.tire_deflection[0] == 0.0


# --- numerical robustness ---------------------------------------------------------------------


def _decimal_roots(car: QuarterCar) -> tuple[float, float]:
    """ω_n1², ω_n2² from the lecture's formula in 60-digit decimal arithmetic (no cancellation
    at that precision for the cases below)."""
    getcontext().prec = 60
    m_s, m_us = Decimal(car.sprung_mass_kg), Decimal(car.unsprung_mass_kg)
    k_s, k_tr = Decimal(car.spring_rate_n_per_m), Decimal(car.tire_rate_n_per_m)
    a1, b1, c1 = m_s * m_us, m_s * k_s + m_s * k_tr + m_us * k_s, k_s * k_tr
    rho = (b1 * b1 - 4 * a1 * c1).sqrt()
    return float((b1 - rho) / (2 * a1)), float((b1 + rho) / (2 * a1))


@pytest.mark.parametrize(
    "car",
    [
        # a 1 g body on a 1 GN/m spring, on a 1000 kg wheel and a 1 kN/m tire
        QuarterCar(1e-3, 1e3, 1e9, 1e3),
        # a 1 g wheel on a 1 GN/m tire under the lecture's body and spring
        QuarterCar(1814.0, 1e-3, 88e3, 1e9),
        QuarterCar(1e-3, 1e-3, 1e9, 1e9),
    ],
)
def test_extreme_cars_give_finite_accurate_frequencies(car: QuarterCar) -> None:
    # Reference: the lecture's root formula in 60-digit arithmetic; the stable formula must give
    # 1e-12 relative. The lecture's formula in double precision loses the body root in the
    # first case (shown, so this test can fail).
    w1_sq, w2_sq = undamped_frequencies_rad_s2(car)
    e1, e2 = _decimal_roots(car)
    np.testing.assert_allclose([w1_sq, w2_sq], [e1, e2], rtol=1e-12)
    modes = quarter_car_modes(replace(car, damping_n_s_per_m=1.0))
    assert all(math.isfinite(m.natural_frequency_hz) and m.damping_ratio >= 0 for m in modes.modes)
    response = quarter_car_response(replace(car, damping_n_s_per_m=1.0), FREQUENCIES_HZ)
    for name in QuarterCarResponse.__dataclass_fields__:
        assert np.all(np.isfinite(getattr(response, name)))


def test_naive_lecture_formula_would_lose_the_body_root() -> None:
    # Why the stable formula is needed: (B1 − √(B1² − 4A1C1))/(2A1) in double precision.
    car = QuarterCar(1e-3, 1e3, 1e9, 1e3)
    a1 = car.sprung_mass_kg * car.unsprung_mass_kg
    b1 = (
        car.sprung_mass_kg * (car.spring_rate_n_per_m + car.tire_rate_n_per_m)
        + car.unsprung_mass_kg * car.spring_rate_n_per_m
    )
    c1 = car.spring_rate_n_per_m * car.tire_rate_n_per_m
    naive = (b1 - math.sqrt(b1 * b1 - 4 * a1 * c1)) / (2 * a1)
    exact, _ = _decimal_roots(car)
    assert abs(naive / exact - 1) > 1e-6
    np.testing.assert_allclose(undamped_frequencies_rad_s2(car)[0], exact, rtol=1e-12)


# --- hypothesis invariants --------------------------------------------------------------------

physical_cars = st.builds(
    QuarterCar,
    sprung_mass_kg=st.floats(50.0, 5_000.0),
    unsprung_mass_kg=st.floats(5.0, 800.0),
    spring_rate_n_per_m=st.floats(5e3, 1e6),
    tire_rate_n_per_m=st.floats(5e4, 5e6),
    damping_n_s_per_m=st.floats(50.0, 5e4),
    tire_damping_n_s_per_m=st.floats(0.0, 5e3),
)
wide_cars = st.builds(
    QuarterCar,
    sprung_mass_kg=st.floats(1e-3, 1e5),
    unsprung_mass_kg=st.floats(1e-3, 1e5),
    spring_rate_n_per_m=st.floats(1.0, 1e10),
    tire_rate_n_per_m=st.floats(1.0, 1e10),
    damping_n_s_per_m=st.floats(0.0, 1e6),
    tire_damping_n_s_per_m=st.floats(0.0, 1e6),
)


@settings(max_examples=60, deadline=None)
@given(car=physical_cars)
def test_transmissibilities_tend_to_one_and_deflections_to_zero(car: QuarterCar) -> None:
    # Invariant: as ω → 0 body and wheel follow the road. At ω = 1e-6 ω_n1 the deviations are
    # O((ω/ω_n1)²) ~ 1e-12 (times O(1) factors): bound 1e-8.
    f = 1e-6 * quarter_car_modes(car).body_frequency_hz
    r = quarter_car_response(car, [f])
    np.testing.assert_allclose(r.body, 1.0, atol=1e-8)
    np.testing.assert_allclose(r.wheel, 1.0, atol=1e-8)
    np.testing.assert_allclose(r.suspension_travel, 0.0, atol=1e-8)
    np.testing.assert_allclose(r.tire_deflection, 0.0, atol=1e-8)


@settings(max_examples=60, deadline=None)
@given(car=physical_cars)
def test_damped_eigenvalues_have_negative_real_parts(car: QuarterCar) -> None:
    # Invariant: passive damping > 0 makes every mode decay.
    a, _, _, _ = quarter_car_state_space(car)
    assert np.all(np.linalg.eigvals(a).real < 0.0)
    assert all(mode.damping_ratio > 0.0 for mode in quarter_car_modes(car).modes)


@settings(max_examples=80, deadline=None)
@given(car=wide_cars)
def test_undamped_frequencies_satisfy_the_characteristic_equation(car: QuarterCar) -> None:
    # Closed form of A1 ω⁴ − B1 ω² + C1 = 0: ω1² ω2² = C1/A1, ω1² + ω2² = B1/A1, and each
    # root's residual is round-off relative to the largest term (1e-12 relative to each).
    m_s, m_us = car.sprung_mass_kg, car.unsprung_mass_kg
    k_s, k_tr = car.spring_rate_n_per_m, car.tire_rate_n_per_m
    a1, b1, c1 = m_s * m_us, m_s * k_s + m_s * k_tr + m_us * k_s, k_s * k_tr
    w1_sq, w2_sq = undamped_frequencies_rad_s2(car)
    assert 0.0 < w1_sq <= w2_sq and math.isfinite(w2_sq)
    np.testing.assert_allclose(w1_sq * w2_sq, c1 / a1, rtol=1e-12)
    np.testing.assert_allclose(w1_sq + w2_sq, b1 / a1, rtol=1e-12)
    for w_sq in (w1_sq, w2_sq):
        residual = a1 * w_sq**2 - b1 * w_sq + c1
        assert abs(residual) <= 1e-12 * max(a1 * w_sq**2, b1 * w_sq, c1)


@settings(max_examples=60, deadline=None)
@given(car=wide_cars)
def test_everything_is_finite_over_a_wide_range(car: QuarterCar) -> None:
    modes = quarter_car_modes(car)
    values = [
        modes.body_frequency_hz,
        modes.wheel_hop_frequency_hz,
        modes.body_frequency_approx_hz,
        modes.wheel_hop_frequency_approx_hz,
    ] + [v for m in modes.modes for v in (m.natural_frequency_hz, m.damping_ratio)]
    assert all(math.isfinite(v) for v in values)
    assert all(m.damping_ratio >= 0.0 for m in modes.modes)


def test_an_overdamped_cars_slow_root_keeps_its_digits() -> None:
    # A light wheel under a heavy damper: the slow real root (≈ −3.8e-6 1/s) lies 14 decades
    # below ‖A‖ ≈ c/m_us, where the state matrix's eigenvalues are exact only to ε‖A‖; it came
    # out as 0. Reference: the roots of D(s) = det(M s² + C s + K) by mpmath at 50 digits.
    import mpmath

    car = QuarterCar(10010.0, 0.001, 1.0, 1.0, 265890.0, 0.0)
    m_s, m_us, k_s, k_t, c = 10010.0, 0.001, 1.0, 1.0, 265890.0
    coefficients = [
        m_s * m_us,
        (m_s + m_us) * c,
        m_s * (k_s + k_t) + m_us * k_s,
        c * k_t,
        k_s * k_t,
    ]
    with mpmath.workdps(50):
        ascending = coefficients[::-1]
        roots = [
            complex(r) for r in mpmath.polyroots(ascending, maxsteps=200, extraprec=200, asc=True)
        ]
    pair = next(r for r in roots if r.imag > 0)
    slow, fast = sorted((r.real for r in roots if r.imag == 0), key=abs)
    body, other = quarter_car_modes(car).modes
    assert body.natural_frequency_hz == pytest.approx(abs(pair) / (2 * math.pi), rel=1e-9)
    assert body.damping_ratio == pytest.approx(-pair.real / abs(pair), rel=1e-9)
    assert other.natural_frequency_hz == pytest.approx(
        math.sqrt(slow * fast) / (2 * math.pi), rel=1e-9
    )
