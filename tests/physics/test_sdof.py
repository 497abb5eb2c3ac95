"""Single-dof natural frequency, damping ratio and transmissibility (Wong Fig 7.8)."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from olley.physics.sdof import (
    damping_for_ratio_n_s_per_m,
    damping_ratio,
    natural_frequency_hz,
    series_rate_n_per_m,
    spring_for_series_rate_n_per_m,
    transmissibility,
)

# Tolerance for closed forms evaluated in double precision: a few ulps of the operations done.
RTOL_CLOSED_FORM = 1e-13


def test_natural_frequency_of_k_equal_4pi2_m_is_one_hertz() -> None:
    # Closed form: f = √(k/m)/2π, so k = 4π² m gives exactly 1 Hz.
    np.testing.assert_allclose(
        natural_frequency_hz(4.0 * math.pi**2 * 250.0, 250.0), 1.0, rtol=RTOL_CLOSED_FORM
    )


def test_series_rate_of_the_lecture_car() -> None:
    # Lecture, "Approximate body frequency": k_s = 88 kN/m and k_tr = 704 kN/m in series give
    # k* = 88·704/792 kN/m = 78.2222... kN/m exactly (= 704/9 kN/m); a few ulps.
    np.testing.assert_allclose(series_rate_n_per_m(88e3, 704e3), 704e3 / 9.0, rtol=RTOL_CLOSED_FORM)
    assert series_rate_n_per_m(704e3, 88e3) == series_rate_n_per_m(88e3, 704e3)


@settings(max_examples=100, deadline=None)
@given(
    st.floats(min_value=1e-300, max_value=1e300),
    st.floats(min_value=1e-300, max_value=1e300),
)
def test_series_rate_is_finite_and_below_both_rates(k_1: float, k_2: float) -> None:
    # k* = k_1 k_2/(k_1 + k_2) <= min(k_1, k_2) and >= min/2 (closed form), even where the
    # product k_1 k_2 overflows or underflows.
    k = series_rate_n_per_m(k_1, k_2)
    assert math.isfinite(k)
    assert 0.5 * min(k_1, k_2) * (1.0 - 1e-15) <= k <= min(k_1, k_2)


def test_series_rate_refuses_non_positive_rates() -> None:
    with pytest.raises(ValueError, match="second_rate_n_per_m must be finite and > 0"):
        series_rate_n_per_m(1.0, 0.0)


def test_natural_frequency_of_lecture_series_rate() -> None:
    # Lecture, "Approximate body frequency": k* = 78.2222 kN/m on 1814 kg gives 1.0451 Hz
    # (printed with 5 significant digits: tolerance half a unit of the last digit).
    np.testing.assert_allclose(natural_frequency_hz(78.2222e3, 1814.0), 1.0451, atol=5e-5)


def test_critical_damping_has_ratio_one() -> None:
    # Closed form: ζ = c / (2√(km)); c = 2√(km) is critical damping.
    k, m = 88e3, 453.5
    np.testing.assert_allclose(
        damping_ratio(2.0 * math.sqrt(k * m), k, m), 1.0, rtol=RTOL_CLOSED_FORM
    )
    assert damping_ratio(0.0, k, m) == 0.0


@pytest.mark.parametrize("zeta", [0.05, 0.1, 0.25, 0.5, 1.0, 2.0])
def test_transmissibility_at_resonance(zeta: float) -> None:
    # Closed form at r = 1: |X/Y| = √(1 + 4ζ²)/(2ζ) (Wong Fig 7.8, peak region).
    np.testing.assert_allclose(
        transmissibility(1.0, zeta), math.sqrt(1 + 4 * zeta**2) / (2 * zeta), rtol=RTOL_CLOSED_FORM
    )


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.3, 1.0, 5.0])
def test_every_curve_crosses_one_at_root_two(zeta: float) -> None:
    # Closed form: at r = √2, (1 − r²)² = 1, so |X/Y| = 1 whatever ζ (Wong Fig 7.8 crossing).
    np.testing.assert_allclose(transmissibility(math.sqrt(2.0), zeta), 1.0, rtol=RTOL_CLOSED_FORM)


def test_undamped_transmissibility_is_one_over_one_minus_r2() -> None:
    # Closed form for ζ = 0: |X/Y| = 1/|1 − r²|.
    r = np.array([0.0, 0.3, 0.9, 1.1, 3.0, 10.0])
    np.testing.assert_allclose(
        transmissibility(r, 0.0), 1.0 / np.abs(1.0 - r**2), rtol=RTOL_CLOSED_FORM
    )


def test_transmissibility_matches_python_control_transfer_function() -> None:
    # Independent formulation: X/Y = (2ζω_n s + ω_n²)/(s² + 2ζω_n s + ω_n²) built as a
    # python-control transfer function and evaluated at s = jω. Both are double-precision
    # evaluations of the same rational function: 1e-10 relative.
    omega_n, zeta = 2.0 * math.pi * 1.3, 0.27
    system = control.tf([2 * zeta * omega_n, omega_n**2], [1.0, 2 * zeta * omega_n, omega_n**2])
    r = np.geomspace(0.01, 100.0, 50)
    expected = np.abs(np.asarray(system(1j * omega_n * r)))
    np.testing.assert_allclose(transmissibility(r, zeta), expected, rtol=1e-10)


@settings(max_examples=80, deadline=None)
@given(zeta=st.floats(0.0, 10.0))
def test_transmissibility_tends_to_one_at_low_frequency(zeta: float) -> None:
    # Invariant: as ω → 0 the mass follows the base. At r = 1e-6 the deviation is O(r²).
    np.testing.assert_allclose(transmissibility(1e-6, zeta), 1.0, atol=1e-9)


@settings(max_examples=80, deadline=None)
@given(zeta=st.floats(1e-3, 10.0), r=st.floats(0.0, 1e3))
def test_transmissibility_is_finite_and_above_one_below_root_two(zeta: float, r: float) -> None:
    # Wong Fig 7.8: |X/Y| >= 1 for r <= √2 and <= 1 beyond, for every ζ.
    value = float(transmissibility(r, zeta))
    assert math.isfinite(value)
    if r <= math.sqrt(2.0) * (1 - 1e-9):
        assert value >= 1.0 - 1e-12
    elif r >= math.sqrt(2.0) * (1 + 1e-9):
        assert value <= 1.0 + 1e-12


def test_invalid_inputs_raise() -> None:
    with pytest.raises(ValueError):
        natural_frequency_hz(-1.0, 1.0)
    with pytest.raises(ValueError):
        natural_frequency_hz(1.0, 0.0)
    with pytest.raises(ValueError):
        damping_ratio(-1.0, 1.0, 1.0)
    with pytest.raises(ValueError):
        transmissibility([0.5, -1.0], 0.1)
    with pytest.raises(ValueError):
        transmissibility(0.5, math.nan)
    with pytest.raises(ValueError):  # infinite response: undamped at resonance
        transmissibility(1.0, 0.0)


@given(
    spring=st.floats(1e3, 1e7),
    tire=st.floats(1e3, 1e8),
)
def test_spring_for_a_series_rate_inverts_the_series_rate(spring: float, tire: float) -> None:
    # 1/k* = 1/k_s + 1/k_t, so the spring of k* and k_t is k_s again (the presets'
    # springs come from their target ride rates through this inverse).
    ride = series_rate_n_per_m(spring, tire)
    assert spring_for_series_rate_n_per_m(ride, tire) == pytest.approx(spring, rel=1e-9)


def test_spring_for_a_series_rate_refuses_a_rate_above_the_other() -> None:
    with pytest.raises(ValueError, match="softer than either"):
        spring_for_series_rate_n_per_m(2e5, 1e5)


@given(
    zeta=st.one_of(st.just(0.0), st.floats(1e-12, 2.0)),
    k=st.floats(1e2, 1e7),
    m=st.floats(1.0, 1e4),
)
def test_damping_for_a_ratio_inverts_the_damping_ratio(zeta: float, k: float, m: float) -> None:
    # c = 2 ζ √(k m) and ζ = c / (2 √(k m)) (Wong §7.2).
    c = damping_for_ratio_n_s_per_m(zeta, k, m)
    assert damping_ratio(c, k, m) == pytest.approx(zeta, rel=1e-12, abs=1e-15)
    np.testing.assert_allclose(c, 2 * zeta * math.sqrt(k * m), rtol=1e-12)
