"""The maxima of frequency-response curves (olley.physics.peaks) against closed forms and an
independent optimiser: the single-dof transmissibility's resonance peak in closed form, the
quarter car's peaks by scipy's Brent search on the same model, the wheelbase filter's maxima
f = kV/L; the peaks do not depend on the grid's points."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from olley.physics.peaks import curve_peaks
from olley.physics.quarter_car import QuarterCar, quarter_car_response
from olley.physics.wheelbase import wheelbase_filter
from scipy.optimize import minimize_scalar

CAR = QuarterCar(
    sprung_mass_kg=400.0,
    unsprung_mass_kg=40.0,
    spring_rate_n_per_m=25_000.0,
    tire_rate_n_per_m=200_000.0,
    damping_n_s_per_m=1_500.0,
)
NAMES = ("body", "wheel", "suspension_travel", "body_acceleration", "dynamic_tire_load")


def _sdof(f_n: float, zeta: float):  # type: ignore[no-untyped-def]
    """|X/Y| of a base-excited single-dof oscillator, written here (Wong Eq. 7.x, Gillespie
    Fig 5.12): √((1 + (2ζr)²)/((1 − r²)² + (2ζr)²)), r = f/f_n."""

    def magnitudes(f: np.ndarray) -> np.ndarray:
        r = f / f_n
        return np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r**2) ** 2 + (2 * zeta * r) ** 2))[None]

    return magnitudes


def _quarter_car(f: np.ndarray) -> np.ndarray:
    r = quarter_car_response(CAR, f)
    return np.abs(np.stack([getattr(r, name) for name in NAMES]))


@pytest.mark.parametrize("zeta", [0.05, 0.2, 0.4])
def test_the_single_dof_peak_is_the_closed_form(zeta: float) -> None:
    # d|H|²/dr = 0 at r* = √(√(1 + 8ζ²) − 1)/(2ζ), the classic result for base excitation.
    f_n = 1.3
    r_star = math.sqrt(math.sqrt(1 + 8 * zeta**2) - 1) / (2 * zeta)
    value = float(_sdof(f_n, zeta)(np.array([r_star * f_n]))[0, 0])
    (peaks,) = curve_peaks(_sdof(f_n, zeta), np.geomspace(0.1, 30.0, 50))
    assert len(peaks) == 1
    assert peaks[0].frequency_hz == pytest.approx(r_star * f_n, rel=1e-7)
    assert peaks[0].value == pytest.approx(value, rel=1e-12)


def test_the_quarter_cars_peaks_are_brents_maxima() -> None:
    # Each peak against scipy.optimize.minimize_scalar (Brent) of the same curve, started from
    # a bracket around it, to 1e-6 in frequency and 1e-10 in value.
    found = curve_peaks(_quarter_car, np.geomspace(0.1, 30.0, 400))
    assert [len(p) for p in found] == [1, 2, 2, 2, 2]
    for k, peaks in enumerate(found):
        for peak in peaks:
            f0 = peak.frequency_hz
            best = minimize_scalar(
                lambda f, k=k: -_quarter_car(np.array([f]))[k, 0],
                bracket=(0.95 * f0, f0 * 1.0001, 1.05 * f0),
                tol=1e-12,
            )
            assert peak.frequency_hz == pytest.approx(best.x, rel=1e-6), NAMES[k]
            assert peak.value == pytest.approx(-best.fun, rel=1e-10), NAMES[k]


@settings(max_examples=25, deadline=None)
@given(points=st.integers(2, 3000), spacing=st.sampled_from(["log", "linear"]))
def test_the_peaks_do_not_depend_on_the_grid(points: int, spacing: str) -> None:
    reference = curve_peaks(_quarter_car, np.geomspace(0.1, 30.0, 400))
    grid = np.geomspace(0.1, 30.0, points) if spacing == "log" else np.linspace(0.1, 30, points)
    found = curve_peaks(_quarter_car, grid)
    for got, expected in zip(found, reference, strict=True):
        assert len(got) == len(expected)
        for a, b in zip(got, expected, strict=True):
            assert a.frequency_hz == pytest.approx(b.frequency_hz, rel=1e-6)
            assert a.value == pytest.approx(b.value, rel=1e-9)


def test_the_wheelbase_filters_maxima_are_k_v_over_l() -> None:
    # |cos(πfL/V)| peaks at f = kV/L and |sin(πfL/V)| at (k + ½)V/L, both at 1 (lecture,
    # "wheelbase filtering"); f = 0 is an end of the range, not a peak.
    length, speed = 2.5, 20.0

    def gains(f: np.ndarray) -> np.ndarray:
        w = wheelbase_filter(length, speed, f)
        return np.stack([w.bounce_gain, w.pitch_gain])

    bounce, pitch = curve_peaks(gains, np.linspace(0.1, 30.0, 7))
    np.testing.assert_allclose([p.frequency_hz for p in bounce], [8.0, 16.0, 24.0], rtol=1e-8)
    np.testing.assert_allclose([p.frequency_hz for p in pitch], [4.0, 12.0, 20.0, 28.0], rtol=1e-8)
    np.testing.assert_allclose([p.value for p in bounce + pitch], 1.0, rtol=1e-12)


def test_a_curve_without_an_inner_maximum_has_no_peak() -> None:
    # Rising to the end, falling from the start, or zero below the given floor: no peak.
    def curves(f: np.ndarray) -> np.ndarray:
        noise = 1e-17 * (1 + np.sin(50 * f))
        return np.stack([f**2, 1 / (1 + f), noise])

    assert curve_peaks(curves, np.geomspace(0.1, 30.0, 40), zero_below=[0, 0, 1e-12]) == [
        [],
        [],
        [],
    ]
    assert curve_peaks(curves, np.array([1.0])) == []


def test_the_state_space_magnitudes_are_the_frequency_responses() -> None:
    # Two ways to the same numbers: the eigenvectors of A (the peaks' evaluator) against the
    # direct solve of (K − ω²M + jωC) Q = F (the answers' curves), to 1e-9 of each curve's peak.
    from olley.physics.full_car import full_car_magnitudes, full_car_response
    from olley.physics.half_car import half_car_magnitudes, half_car_response
    from olley.physics.quarter_car import quarter_car_magnitudes
    from olley.vehicles import PRESETS

    sedan = next(p for p in PRESETS if p.key == "sedan")
    f = np.geomspace(0.1, 40.0, 300)

    def close(got: np.ndarray, expected: np.ndarray) -> None:
        # (+1e-12: a curve that vanishes by symmetry, the in-phase roll, is rounding noise)
        scale = 1e-9 * np.abs(expected).max() + 1e-12
        np.testing.assert_allclose(got, np.abs(expected), rtol=0, atol=scale)

    qc = quarter_car_magnitudes(CAR, NAMES)(f)
    direct = quarter_car_response(CAR, f)
    for k, name in enumerate(NAMES):
        close(qc[k], getattr(direct, name))
    names = ("bounce", "pitch", "seat_acceleration", "front_wheel", "rear_suspension_travel",
             "rear_dynamic_tire_load")  # fmt: skip
    hc = half_car_magnitudes(sedan.half_car, 17.0, 0.4, names)(f)
    direct_hc = half_car_response(sedan.half_car, 17.0, f, 0.4)
    for k, name in enumerate(names):
        close(hc[k], getattr(direct_hc, name))
    for inputs in ("in_phase", "anti_phase"):
        curves = ("roll", "seat_acceleration", "suspension_travel", "dynamic_tire_load")
        fc = full_car_magnitudes(sedan.full_car, 17.0, inputs, (0.4, 0.3), curves)(f)
        direct_fc = full_car_response(sedan.full_car, 17.0, f, inputs, (0.4, 0.3))
        close(fc[0], direct_fc.roll)
        close(fc[1], direct_fc.seat_acceleration)
        for corner in range(4):
            close(fc[2 + corner], direct_fc.suspension_travel[corner])
            close(fc[6 + corner], direct_fc.dynamic_tire_load[corner])


def test_a_nearly_defective_model_is_solved_directly() -> None:
    # A double pole (a critically damped oscillator written as two states): its eigenvectors
    # are parallel, so each frequency is solved; |1/(jω + 1)²| in closed form.
    from olley.physics.peaks import state_space_magnitudes

    a = np.array([[0.0, 1.0], [-1.0, -2.0]])
    b, c, d = np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]), np.zeros((1, 1))
    f = np.geomspace(0.01, 10.0, 50)
    got = state_space_magnitudes(a, b, c, d, lambda w: np.ones((1, w.size), complex))(f)
    np.testing.assert_allclose(got[0], 1.0 / (1.0 + (2 * np.pi * f) ** 2), rtol=1e-12)
