"""Batched random response (quarter_car_random_figures, half_car_random_figures) against an
independent reference.

The reference is written here from the equations of motion, not from the core's matrices or its
pole–residue machinery: the frequency response solves (K − ω²M + jωC) Q = (K₀ + jωC₀) Z₀ with
numpy.linalg.solve (the half car's rear input delayed by e^{−jωL/V}), the road PSD is the
lecture's S(n) = G (n/n0)^−p with a cut-off, seen at speed V as S(f) = S(n)/V with f = nV, and each
mean square σ² = ∫ |H|² S(f) df (and ∫ |Wk|² |H_a|² S df, ∫ K(f) |H_a|² S df) is integrated by
adaptive Gauss–Kronrod quadrature (scipy.integrate.quad, QUADPACK) over ln f, split at the
resonances and at the road's break points. Wk is the ISO 2631-1 Annex A product of its four
factors and K(f) the Pradko–Lee absorbed-power filter, both written out here and checked against
olley.physics.comfort (whose Wk is tested against ISO 2631-1 elsewhere).

References
----------
Lecture MECA0525 "Comfort and road holding" (quarter car, pitch and bounce, road profile, S(f) =
S(n)/V); Newland, *Random Vibrations*, ch. 7 (S_y = |H|² S_x; S_y = |H_f + H_r e^{−jωL/V}|² S_x);
ISO 2631-1:1997 Annex A; Pradko & Lee (1966); Wong §7.2 (lift-off: Gaussian tire load).
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable, Mapping

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import ArrayLike, NDArray
from olley.physics.comfort import (
    absorbed_power_gain_w_per_m2_s4,
    covered_third_octaves,
    weighting_gain,
)
from olley.physics.half_car import HALF_CAR_FIELDS, Axle, HalfCar
from olley.physics.quarter_car import QuarterCar
from olley.physics.random_response import (
    CHUNK_DESIGNS,
    UndampedModeError,
    band_integrals,
    half_car_random_figures,
    half_car_random_response,
    quarter_car_random_figures,
    quarter_car_random_response,
)
from olley.physics.road_psd import RoadPsd, iso8608_psd, spatial_psd_m3
from scipy import integrate, stats

FloatArray = NDArray[np.float64]
Design = dict[str, float]

TWO_PI = 2.0 * math.pi
GRAVITY_M_S2 = 9.80665  # standard gravity (SI brochure), as the core
FEET_PER_METRE = 1.0 / 0.3048
BAND = (0.01, 10.0)  # cycle/m, the default band
SPEEDS = (1.0, 20.0, 60.0)

EXACT_RTOL = 1e-6
"""Roads with slopes p = 0 and 2 only: the core is exact (closed forms), so 1e-6 relative."""

QUADRATURE_RTOL = 1e-3
"""Roads with a slope p = 2.5: the core falls back to the trapezoid rule on a refined grid, so
1e-3 relative (the brief's tolerance for the fallback)."""

REFERENCE_RTOL = 1e-11
"""Requested relative accuracy of the reference quadratures."""

# --------------------------------------------------------------------------------------------
# The reference: weightings, road, equations of motion, quadrature
# --------------------------------------------------------------------------------------------


def wk_squared(f: float) -> float:
    """|Wk(j2πf)|², ISO 2631-1:1997 Annex A: H_h H_l H_t H_s with f1 = 0.4, f2 = 100,
    f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91,
    Q1 = Q2 = 1/√2."""
    s = 1j * TWO_PI * f
    w1, w2, w3, w4, w5, w6 = (TWO_PI * x for x in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    q = 1.0 / math.sqrt(2.0)
    high_pass = s * s / (s * s + w1 * s / q + w1 * w1)
    low_pass = w2 * w2 / (s * s + w2 * s / q + w2 * w2)
    transition = (1.0 + s / w3) / (1.0 + s / (0.63 * w4) + s * s / w4**2)
    step = (s * s + w5 * s / 0.91 + w5 * w5) / (s * s + w6 * s / 0.91 + w6 * w6)
    return abs(high_pass * low_pass * transition * step) ** 2


def absorbed_power_gain(f: float) -> float:
    """K(f) = |H_ap(j2πf)|² (1/0.3048)², H_ap(s) = 14.5 s (s + 44)/((s + 63)(s² + 24 s + 750))
    on the acceleration in ft/s² (Pradko & Lee; Lins 1972) [W/(m/s²)²]."""
    s = 1j * TWO_PI * f
    h = 14.5 * s * (s + 44.0) / ((s + 63.0) * (s * s + 24.0 * s + 750.0))
    return abs(h) ** 2 * FEET_PER_METRE**2


def road_psd_m3(road: RoadPsd, n: float) -> float:
    """S(n) = G (n/n0)^−p1 (n ≤ n0) or G (n/n0)^−p2 (n > n0), n replaced by max(n, n_co)
    (lecture "Road profile")."""
    n = max(n, road.cutoff_cycles_per_m or 0.0)
    p2 = road.p1 if road.p2 is None else road.p2
    p = road.p1 if n <= road.n0_cycles_per_m else p2
    return float(road.g_m3 * (n / road.n0_cycles_per_m) ** (-p))


def mean_squares(
    integrands: Callable[[float], tuple[float, ...]],
    road: RoadPsd,
    speed_m_s: float,
    resonances_hz: list[float],
    band: tuple[float, float] = BAND,
) -> list[float]:
    """∫ integrands(f) S(f) df over f = nV, n in the band, S(f) = S(n = f/V)/V, for each
    output of ``integrands`` (|H|² and its weighted forms at f). Integrated over u = ln f
    (df = f du) by scipy.integrate.quad, split at the resonances and at n0 V and n_co V."""

    @functools.cache
    def values(u: float) -> tuple[float, ...]:
        f = math.exp(u)
        psd_df = road_psd_m3(road, f / speed_m_s) / speed_m_s * f
        return tuple(value * psd_df for value in integrands(f))

    low, high = band[0] * speed_m_s, band[1] * speed_m_s
    breaks = [road.n0_cycles_per_m * speed_m_s]
    if road.cutoff_cycles_per_m is not None:
        breaks.append(road.cutoff_cycles_per_m * speed_m_s)
    points = sorted(math.log(f) for f in [*resonances_hz, *breaks] if low < f < high)
    count = len(values(math.log(low)))
    results = []
    for i in range(count):
        value, _ = integrate.quad(
            lambda u, i=i: values(u)[i],
            math.log(low),
            math.log(high),
            points=points or None,
            epsabs=0.0,
            epsrel=REFERENCE_RTOL,
            limit=4000,
        )
        results.append(float(value))
    return results


def damped_frequencies_hz(
    mass: FloatArray, damping: FloatArray, stiffness: FloatArray
) -> list[float]:
    """|Im λ|/2π of the eigenvalues λ of [[0, I], [−M⁻¹K, −M⁻¹C]]: the resonances."""
    n = mass.shape[0]
    a = np.block(
        [
            [np.zeros((n, n)), np.eye(n)],
            [-np.linalg.solve(mass, stiffness), -np.linalg.solve(mass, damping)],
        ]
    )
    return [abs(lam.imag) / TWO_PI for lam in np.linalg.eigvals(a) if lam.imag > 0]


def lift_off(load_rms_n: float, static_n: float) -> float:
    """P(F_dyn < −F_static) = Φ(−F_static/σ) for a zero-mean Gaussian dynamic load."""
    return float(stats.norm.cdf(-static_n / load_rms_n))


QUARTER_FIELDS = (
    "sprung_mass_kg",
    "unsprung_mass_kg",
    "spring_rate_n_per_m",
    "tire_rate_n_per_m",
    "damping_n_s_per_m",
    "tire_damping_n_s_per_m",
)


def quarter_car_matrices(car: Design) -> tuple[FloatArray, ...]:
    """M, C, K and the road's K₀, C₀ of q = (z1, z2) (lecture, slide "Quarter car model: dynamic
    equations of the two dof system")::

        m_s z1'' + c (z1' − z2') + k_s (z1 − z2) = 0
        m_us z2'' + c (z2' − z1') + k_s (z2 − z1) + c_t z2' + k_t z2 = c_t z0' + k_t z0
    """
    m_s, m_us = car["sprung_mass_kg"], car["unsprung_mass_kg"]
    k_s, k_t = car["spring_rate_n_per_m"], car["tire_rate_n_per_m"]
    c, c_t = car["damping_n_s_per_m"], car["tire_damping_n_s_per_m"]
    mass = np.diag([m_s, m_us])
    damping = np.array([[c, -c], [-c, c + c_t]])
    stiffness = np.array([[k_s, -k_s], [-k_s, k_s + k_t]])
    return mass, damping, stiffness, np.array([0.0, k_t]), np.array([0.0, c_t])


def quarter_car_mean_squares(
    car: Design, road: RoadPsd, speed_m_s: float, band: tuple[float, float] = BAND
) -> list[float]:
    """Mean squares of the body acceleration, its Wk-weighted form, the absorbed power, the
    suspension travel and the dynamic tire load over ``band`` [cycle/m], by quadrature."""
    mass, damping, stiffness, road_k, road_c = quarter_car_matrices(car)
    k_t, c_t = car["tire_rate_n_per_m"], car["tire_damping_n_s_per_m"]

    def integrands(f: float) -> tuple[float, ...]:
        w = TWO_PI * f
        z1, z2 = np.linalg.solve(
            stiffness - w * w * mass + 1j * w * damping, road_k + 1j * w * road_c
        )
        acceleration = abs(-w * w * z1) ** 2
        travel = abs(z1 - z2) ** 2
        load = abs((k_t + 1j * w * c_t) * (1.0 - z2)) ** 2
        return (
            acceleration,
            wk_squared(f) * acceleration,
            absorbed_power_gain(f) * acceleration,
            travel,
            load,
        )

    resonances = damped_frequencies_hz(mass, damping, stiffness)
    return mean_squares(integrands, road, speed_m_s, resonances, band)


def quarter_car_reference(car: Design, road: RoadPsd, speed_m_s: float) -> dict[str, float]:
    """Every figure of quarter_car_random_figures, from the equations of motion by quadrature."""
    a2, aw2, power, travel2, load2 = quarter_car_mean_squares(car, road, speed_m_s)
    static = (car["sprung_mass_kg"] + car["unsprung_mass_kg"]) * GRAVITY_M_S2
    load = math.sqrt(load2)
    return {
        "body_acceleration_rms_m_s2": math.sqrt(a2),
        "weighted_body_acceleration_rms_m_s2": math.sqrt(aw2),
        "suspension_travel_rms_m": math.sqrt(travel2),
        "dynamic_tire_load_rms_n": load,
        "static_tire_load_n": static,
        "dynamic_to_static_load_ratio": load / static,
        "lift_off_probability": lift_off(load, static),
        "absorbed_power_w": power,
    }


def half_car_matrices(car: Design) -> tuple[FloatArray, ...]:
    """M, C, K of q = (z, θ, z_wf, z_wr) from the suspension deflections d_f = e_f·q =
    z − l_f θ − z_wf and d_r = e_r·q = z + l_r θ − z_wr (lecture, "Pitch and bounce" and "Quarter
    car model"): the springs' potential energy ½ k_f d_f² + ½ k_r d_r² + ½ k_tf z_wf² + ... gives
    K = k_f e_f e_fᵀ + k_r e_r e_rᵀ + diag(0, 0, k_tf, k_tr), C likewise, M = diag(m_s, m_s r_y²,
    m_uf, m_ur)."""
    l_f, l_r = car["front_axle_to_cg_m"], car["rear_axle_to_cg_m"]
    e_f, e_r = np.array([1.0, -l_f, -1.0, 0.0]), np.array([1.0, l_r, 0.0, -1.0])
    m_s = car["sprung_mass_kg"]
    mass = np.diag(
        [
            m_s,
            m_s * car["pitch_radius_of_gyration_m"] ** 2,
            car["front.unsprung_mass_kg"],
            car["rear.unsprung_mass_kg"],
        ]
    )

    def assemble(suspension: str, tire: str) -> FloatArray:
        """Σ (suspension value) e eᵀ over the axles, plus the tires on the wheels' diagonal."""
        matrix: FloatArray = (
            car[f"front.{suspension}"] * np.outer(e_f, e_f)
            + car[f"rear.{suspension}"] * np.outer(e_r, e_r)
            + np.diag([0.0, 0.0, car[f"front.{tire}"], car[f"rear.{tire}"]])
        )
        return matrix

    stiffness = assemble("spring_rate_n_per_m", "tire_rate_n_per_m")
    damping = assemble("damping_n_s_per_m", "tire_damping_n_s_per_m")
    return mass, damping, stiffness, e_f, e_r


def half_car_mean_squares(
    car: Design, road: RoadPsd, speed_m_s: float, seat_m: float, band: tuple[float, float] = BAND
) -> list[float]:
    """Mean squares of the seat acceleration, its Wk-weighted form, the absorbed power, the pitch
    acceleration, the suspension travels and the dynamic tire loads (front, rear) over ``band``
    [cycle/m], by quadrature; the rear wheel meets the front wheel's road L/V later,
    Z0r = Z0f e^{−jωL/V}."""
    mass, damping, stiffness, e_f, e_r = half_car_matrices(car)
    k_tf, c_tf = car["front.tire_rate_n_per_m"], car["front.tire_damping_n_s_per_m"]
    k_tr, c_tr = car["rear.tire_rate_n_per_m"], car["rear.tire_damping_n_s_per_m"]
    l_f, l_r = car["front_axle_to_cg_m"], car["rear_axle_to_cg_m"]
    delay = (l_f + l_r) / speed_m_s

    def integrands(f: float) -> tuple[float, ...]:
        w = TWO_PI * f
        z0f, z0r = 1.0, complex(math.cos(w * delay), -math.sin(w * delay))
        tire_f, tire_r = k_tf + 1j * w * c_tf, k_tr + 1j * w * c_tr
        forcing = np.array([0.0, 0.0, tire_f * z0f, tire_r * z0r])
        q = np.linalg.solve(stiffness - w * w * mass + 1j * w * damping, forcing)
        seat = abs(-w * w * (q[0] - seat_m * q[1])) ** 2
        return (
            seat,
            wk_squared(f) * seat,
            absorbed_power_gain(f) * seat,
            abs(-w * w * q[1]) ** 2,
            float(abs(e_f @ q) ** 2),
            float(abs(e_r @ q) ** 2),
            abs(tire_f * (z0f - q[2])) ** 2,
            abs(tire_r * (z0r - q[3])) ** 2,
        )

    resonances = damped_frequencies_hz(mass, damping, stiffness)
    return mean_squares(integrands, road, speed_m_s, resonances, band)


def half_car_reference(
    car: Design, road: RoadPsd, speed_m_s: float, seat_m: float
) -> dict[str, float]:
    """Every figure of half_car_random_figures, from the equations of motion by quadrature."""
    seat2, seat_w2, power, pitch2, travel_f2, travel_r2, load_f2, load_r2 = half_car_mean_squares(
        car, road, speed_m_s, seat_m
    )
    m_s, l_f, l_r = car["sprung_mass_kg"], car["front_axle_to_cg_m"], car["rear_axle_to_cg_m"]
    length = l_f + l_r
    static_f = (m_s * l_r / length + car["front.unsprung_mass_kg"]) * GRAVITY_M_S2
    static_r = (m_s * l_f / length + car["rear.unsprung_mass_kg"]) * GRAVITY_M_S2
    figures = {
        "seat_acceleration_rms_m_s2": math.sqrt(seat2),
        "weighted_seat_acceleration_rms_m_s2": math.sqrt(seat_w2),
        "pitch_acceleration_rms_rad_s2": math.sqrt(pitch2),
        "absorbed_power_w": power,
    }
    for axle, travel2, load2, static in (
        ("front", travel_f2, load_f2, static_f),
        ("rear", travel_r2, load_r2, static_r),
    ):
        load = math.sqrt(load2)
        figures[f"{axle}.suspension_travel_rms_m"] = math.sqrt(travel2)
        figures[f"{axle}.dynamic_tire_load_rms_n"] = load
        figures[f"{axle}.static_tire_load_n"] = static
        figures[f"{axle}.dynamic_to_static_load_ratio"] = load / static
        figures[f"{axle}.lift_off_probability"] = lift_off(load, static)
    return figures


def value_of(result: object, name: str) -> FloatArray:
    """A dotted field ("front.lift_off_probability") of a result dataclass, as an array."""
    value = result
    for part in name.split("."):
        value = getattr(value, part)
    return np.asarray(value, dtype=np.float64)


def figure(result: object, name: str, row: int = 0) -> float:
    """Design ``row`` of a dotted field of a batch's figures."""
    return float(value_of(result, name)[row])


def assert_figures(result: object, reference: Mapping[str, float], rtol: float) -> None:
    """Each figure within rtol of the reference. With rtol > 1e-6 (the quadrature fallback) the
    lift-off probability Φ(−z), z = static/σ, is checked through z: the tail of Φ magnifies a
    relative error δ of σ to about z² δ (z ≈ 15 turns 1e-5 on σ into 2e-3 on P)."""
    for name, expected in reference.items():
        got = figure(result, name)
        if name.endswith("lift_off_probability") and rtol > EXACT_RTOL:
            axle = name.rpartition(".")[0]
            prefix = f"{axle}." if axle else ""
            static = reference[f"{prefix}static_tire_load_n"]
            sigma = figure(result, f"{prefix}dynamic_tire_load_rms_n")
            assert got == pytest.approx(lift_off(sigma, static), rel=1e-12, abs=1e-300), name
            continue
        assert got == pytest.approx(expected, rel=rtol, abs=1e-300), name


def assert_same(got: ArrayLike, expected: ArrayLike, name: str, rtol: float = 1e-12) -> None:
    """Two computations of one figure agree within rtol (round-off). A lift-off probability
    P = Φ(−z) gets rtol × z²: the tail of Φ turns a relative difference δ of σ into ≈ z² δ on P
    (z = 25, P = 1e-137, turns 1e-14 on σ into 6e-12 on P)."""
    got, expected = np.asarray(got, dtype=np.float64), np.asarray(expected, dtype=np.float64)
    if not name.endswith("lift_off_probability"):
        np.testing.assert_allclose(got, expected, rtol=rtol, atol=0, err_msg=name)
        return
    z = stats.norm.isf(np.maximum(expected, 1e-300))
    tolerance = rtol * np.maximum(1.0, z**2) * expected
    assert np.all(np.abs(got - expected) <= tolerance), (name, got, expected)


# --------------------------------------------------------------------------------------------
# Vehicles and roads
# --------------------------------------------------------------------------------------------


def quarter_car(m_s: float, m_us: float, k_s: float, k_t: float, c: float, c_t: float) -> Design:
    return dict(zip(QUARTER_FIELDS, (m_s, m_us, k_s, k_t, c, c_t), strict=True))


# Assumed vehicles (typical corners, not from a source); ζ of the body ≈ c/(2√(k_s m_s)).
QUARTER_CARS = {
    "passenger": quarter_car(400.0, 40.0, 20e3, 200e3, 1500.0, 0.0),
    "passenger, tire damping": quarter_car(400.0, 40.0, 20e3, 200e3, 1500.0, 300.0),
    "light damping ζ=0.05": quarter_car(
        300.0, 35.0, 15e3, 180e3, 0.1 * math.sqrt(15e3 * 300.0), 0.0
    ),
    "heavy damping ζ≈1, tire damping": quarter_car(500.0, 60.0, 30e3, 250e3, 8000.0, 200.0),
}


def half_car(
    body: tuple[float, float, float, float], front: tuple[float, ...], rear: tuple[float, ...]
) -> Design:
    names = (
        "unsprung_mass_kg",
        "spring_rate_n_per_m",
        "damping_n_s_per_m",
        "tire_rate_n_per_m",
        "tire_damping_n_s_per_m",
    )
    design = dict(
        zip(
            (
                "sprung_mass_kg",
                "pitch_radius_of_gyration_m",
                "front_axle_to_cg_m",
                "rear_axle_to_cg_m",
            ),
            body,
            strict=True,
        )
    )
    for axle, values in (("front", front), ("rear", rear)):
        design.update({f"{axle}.{name}": value for name, value in zip(names, values, strict=True)})
    assert set(design) == set(HALF_CAR_FIELDS)
    return design


HALF_CARS = {
    # the lecture's pitch-bounce body (slide "Pitch and bounce": 2120 kg, r_y 1.33 m, l_f 1.267 m,
    # l_r 1.548 m) on assumed passenger-car axles with tire damping (tests/physics/vehicles.py)
    "lecture body, tire damping": half_car(
        (2120.0, 1.33, 1.267, 1.548),
        (90.0, 40e3, 3500.0, 350e3, 150.0),
        (100.0, 45e3, 3800.0, 330e3, 120.0),
    ),
    "passenger": half_car(
        (1200.0, 1.2, 1.2, 1.5), (80.0, 40e3, 3000.0, 400e3, 0.0), (70.0, 36e3, 2800.0, 400e3, 0.0)
    ),
    "light damping ζ≈0.06": half_car(
        (1500.0, 1.1, 1.1, 1.6), (60.0, 30e3, 600.0, 250e3, 0.0), (60.0, 30e3, 600.0, 250e3, 0.0)
    ),
    "heavy damping ζ≈1.3": half_car(
        (1000.0, 1.3, 1.0, 1.4), (50.0, 25e3, 9000.0, 200e3, 0.0), (55.0, 28e3, 9500.0, 220e3, 0.0)
    ),
}

G_64 = 64e-6  # m³, Gd(n0) of ISO 8608 class B
EXACT_ROADS = {
    "ISO 8608 C": iso8608_psd("C"),
    "p=2 with a cut-off at 0.05 cycle/m": RoadPsd(G_64, 0.1, 2.0, 2.0, cutoff_cycles_per_m=0.05),
    "p=0 below n0, p=2 above": RoadPsd(G_64, 0.1, 0.0, 2.0),
}
QUADRATURE_ROADS = {
    "p=2.5": RoadPsd(G_64, 0.1, 2.5, 2.5),
    "p=2.5 below n0, p=2 above": RoadPsd(G_64, 0.1, 2.5, 2.0),
    "cut-off at 0.03, p=2.5 below n0, p=2 above": RoadPsd(G_64, 0.1, 2.5, 2.0, 0.03),
}
SEAT_M = 0.3


# --------------------------------------------------------------------------------------------
# The reference's ingredients
# --------------------------------------------------------------------------------------------


def test_reference_weightings_and_road_equal_the_cores() -> None:
    """The reference's Wk (ISO 2631-1 Annex A, written out) and absorbed-power gain equal
    olley.physics.comfort's, whose Wk is tested against the standard's tables elsewhere; the
    reference's S(n) equals spatial_psd_m3 (lecture "Road profile")."""
    f = np.geomspace(0.01, 1000.0, 200)
    np.testing.assert_allclose([wk_squared(x) for x in f], weighting_gain("Wk", f) ** 2, rtol=1e-12)
    np.testing.assert_allclose(
        [absorbed_power_gain(x) for x in f], absorbed_power_gain_w_per_m2_s4(f), rtol=1e-12
    )
    n = np.geomspace(1e-3, 100.0, 200)
    for road in [*EXACT_ROADS.values(), *QUADRATURE_ROADS.values()]:
        np.testing.assert_allclose(
            [road_psd_m3(road, x) for x in n], spatial_psd_m3(road, n), rtol=1e-14
        )


# --------------------------------------------------------------------------------------------
# Against the reference
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("speed", SPEEDS)
@pytest.mark.parametrize("road_name", EXACT_ROADS)
@pytest.mark.parametrize("car_name", QUARTER_CARS)
def test_quarter_car_figures_against_quadrature(
    car_name: str, road_name: str, speed: float
) -> None:
    """Every figure of quarter_car_random_figures within 1e-6 of the quadrature reference (from
    the equations of motion, see the module docstring), on roads of slopes 0 and 2."""
    car, road = QUARTER_CARS[car_name], EXACT_ROADS[road_name]
    result = quarter_car_random_figures(car, road, speed)
    assert_figures(result, quarter_car_reference(car, road, speed), EXACT_RTOL)


@pytest.mark.parametrize("speed", SPEEDS)
@pytest.mark.parametrize("road_name", QUADRATURE_ROADS)
@pytest.mark.parametrize("car_name", QUARTER_CARS)
def test_quarter_car_figures_on_other_slopes(car_name: str, road_name: str, speed: float) -> None:
    """The same on roads with a slope p = 2.5 (one also with a flat part below a cut-off), which
    the core integrates by its trapezoid fallback: within 1e-3 of the quadrature reference (the
    lift-off probability through its argument static/σ, see assert_figures)."""
    car, road = QUARTER_CARS[car_name], QUADRATURE_ROADS[road_name]
    result = quarter_car_random_figures(car, road, speed)
    assert_figures(result, quarter_car_reference(car, road, speed), QUADRATURE_RTOL)


@pytest.mark.parametrize("speed", SPEEDS)
@pytest.mark.parametrize("road_name", EXACT_ROADS)
@pytest.mark.parametrize("car_name", HALF_CARS)
def test_half_car_figures_against_quadrature(car_name: str, road_name: str, speed: float) -> None:
    """Every figure of half_car_random_figures (seat 0.3 m ahead of the CG) within 1e-6 of the
    quadrature reference, the rear input delayed by L/V (from the equations of motion, see the
    module docstring), on roads of slopes 0 and 2."""
    car, road = HALF_CARS[car_name], EXACT_ROADS[road_name]
    result = half_car_random_figures(car, road, speed, seat_position_m=SEAT_M)
    assert_figures(result, half_car_reference(car, road, speed, SEAT_M), EXACT_RTOL)


@pytest.mark.parametrize("speed", SPEEDS)
@pytest.mark.parametrize("road_name", QUADRATURE_ROADS)
@pytest.mark.parametrize("car_name", HALF_CARS)
def test_half_car_figures_on_other_slopes(car_name: str, road_name: str, speed: float) -> None:
    """The same on roads with a slope p = 2.5 (the core's trapezoid fallback): within 1e-3 of
    the quadrature reference."""
    car, road = HALF_CARS[car_name], QUADRATURE_ROADS[road_name]
    result = half_car_random_figures(car, road, speed, seat_position_m=SEAT_M)
    assert_figures(result, half_car_reference(car, road, speed, SEAT_M), QUADRATURE_RTOL)


UNCOUPLED_AXLE = (40.0, 40e3, 3000.0, 400e3, 0.0)
UNCOUPLED_HALF_CARS = {
    "identical axles": half_car((1200.0, 1.3, 1.3, 1.3), UNCOUPLED_AXLE, UNCOUPLED_AXLE),
    "rear tire damping 1": half_car(
        (1200.0, 1.3, 1.3, 1.3), UNCOUPLED_AXLE, (*UNCOUPLED_AXLE[:4], 1.0)
    ),
    "rear tire damping 150": half_car(
        (1200.0, 1.3, 1.3, 1.3), UNCOUPLED_AXLE, (*UNCOUPLED_AXLE[:4], 150.0)
    ),
    "50 kg, rear tire damping 1": half_car(
        (50.0, 1.0, 1.0, 1.0), (5.0, 2000.0, 100.0, 2e4, 0.0), (5.0, 2000.0, 100.0, 2e4, 1.0)
    ),
}
"""Half cars with r_y² = l_f l_r (assumed values)."""


@pytest.mark.parametrize("road_name", EXACT_ROADS)
@pytest.mark.parametrize("car_name", UNCOUPLED_HALF_CARS)
def test_uncoupled_half_car_against_quadrature(car_name: str, road_name: str) -> None:
    """A half car with r_y² = l_f l_r (dynamic index 1: the axles are uncoupled, the front road
    moves nothing at the rear; lecture "Pitch and bounce", Gillespie ch. 5) and identical or
    nearly identical axles (repeated or nearly repeated poles), at 20 m/s: every figure within
    1e-6 of the quadrature reference. The 50 kg car was found by hypothesis (it raised "G(0) ≠ 0:
    G(s)/s has a pole at s = 0" at commit c9822fd)."""
    car, road = UNCOUPLED_HALF_CARS[car_name], EXACT_ROADS[road_name]
    result = half_car_random_figures(car, road, 20.0, seat_position_m=SEAT_M)
    assert_figures(result, half_car_reference(car, road, 20.0, SEAT_M), EXACT_RTOL)


def test_third_octave_mean_squares_against_quadrature() -> None:
    """The mean-square body (seat) acceleration in each band of third_octave_hz against the
    reference quadrature of |H_a|² S(f) over that band (1e-6), quarter and half car (with tire
    damping) on ISO C and on the road with a cut-off, at 20 m/s."""
    speed = 20.0
    bands_hz = [(0.891, 1.12), (1.12, 1.41), (8.91, 11.2), (0.5, 30.0)]
    car = QUARTER_CARS["passenger, tire damping"]
    body = HALF_CARS["lecture body, tire damping"]
    for road in (iso8608_psd("C"), EXACT_ROADS["p=2 with a cut-off at 0.05 cycle/m"]):
        quarter = quarter_car_random_figures(car, road, speed, third_octave_hz=bands_hz)
        half = half_car_random_figures(body, road, speed, SEAT_M, third_octave_hz=bands_hz)
        for k, (low, high) in enumerate(bands_hz):
            band = (low / speed, high / speed)
            expected_quarter = quarter_car_mean_squares(car, road, speed, band)[0]
            expected_half = half_car_mean_squares(body, road, speed, SEAT_M, band)[0]
            got_quarter = value_of(quarter, "third_octave_mean_square")[0, k]
            got_half = value_of(half, "third_octave_mean_square")[0, k]
            assert got_quarter == pytest.approx(expected_quarter, rel=EXACT_RTOL), (road, k)
            assert got_half == pytest.approx(expected_half, rel=EXACT_RTOL), (road, k)


# --------------------------------------------------------------------------------------------
# Batch against single designs, and chunking
# --------------------------------------------------------------------------------------------

QUARTER_NAMES = (
    "body_acceleration_rms_m_s2",
    "weighted_body_acceleration_rms_m_s2",
    "suspension_travel_rms_m",
    "dynamic_tire_load_rms_n",
    "static_tire_load_n",
    "dynamic_to_static_load_ratio",
    "lift_off_probability",
    "absorbed_power_w",
)
HALF_NAMES = (
    "seat_acceleration_rms_m_s2",
    "weighted_seat_acceleration_rms_m_s2",
    "pitch_acceleration_rms_rad_s2",
    "absorbed_power_w",
    *(
        f"{axle}.{name}"
        for axle in ("front", "rear")
        for name in (
            "suspension_travel_rms_m",
            "dynamic_tire_load_rms_n",
            "static_tire_load_n",
            "dynamic_to_static_load_ratio",
            "lift_off_probability",
        )
    ),
)

BOUNDS = {
    "sprung_mass_kg": (200.0, 2500.0),
    "pitch_radius_of_gyration_m": (0.9, 1.5),
    "front_axle_to_cg_m": (0.9, 1.6),
    "rear_axle_to_cg_m": (1.0, 1.8),
    "unsprung_mass_kg": (25.0, 120.0),
    "spring_rate_n_per_m": (1e4, 6e4),
    "damping_n_s_per_m": (300.0, 6000.0),
    "tire_rate_n_per_m": (1.5e5, 4e5),
    "tire_damping_n_s_per_m": (0.0, 300.0),
}
"""Ranges of the random designs (assumed: small cars to vans)."""

SAME_RTOL = 1e-11
"""A single-design call also evaluates the antiderivatives at its third-octave band edges; the
longer arrays change numpy's matmul kernels and so the round-off (~1e-16 of |F|), which
F(b) − F(a) magnifies by |F|/σ²: up to 4e-12 seen (a_w of a 2400 kg car at 1.4 m/s on the road
with a cut-off). Equal to 1e-11, not bit for bit."""

SWEEP_ROADS = {
    "ISO C": iso8608_psd("C"),
    "p=2 with a cut-off": RoadPsd(G_64, 0.1, 2.0, 2.0, 0.05),
    "p=2.5/2": RoadPsd(G_64, 0.1, 2.5, 2.0),
}


def random_designs(
    rng: np.random.Generator, fields: tuple[str, ...], n: int
) -> dict[str, FloatArray]:
    return {name: rng.uniform(*BOUNDS[name.rpartition(".")[2]], n) for name in fields}


@pytest.mark.parametrize("road", SWEEP_ROADS.values(), ids=SWEEP_ROADS.keys())
def test_quarter_car_batch_equals_single_designs(road: RoadPsd) -> None:
    """quarter_car_random_figures on 10 designs at 10 speeds equals quarter_car_random_response
    design by design (1e-11, see SAME_RTOL and assert_same): the batch is the single-design
    computation, row by row, on roads with and without a flat part and with a slope 2.5."""
    rng = np.random.default_rng(1)
    arrays = random_designs(rng, QUARTER_FIELDS, 10)
    speeds = rng.uniform(1.0, 60.0, 10)
    batch = quarter_car_random_figures(arrays, road, speeds)
    singles = [
        quarter_car_random_response(
            QuarterCar(**{name: float(values[i]) for name, values in arrays.items()}),
            road,
            float(speeds[i]),
        )
        for i in range(10)
    ]
    for name in QUARTER_NAMES:
        assert_same(
            value_of(batch, name), [float(value_of(r, name)) for r in singles], name, SAME_RTOL
        )


@pytest.mark.parametrize("road", SWEEP_ROADS.values(), ids=SWEEP_ROADS.keys())
def test_half_car_batch_equals_single_designs(road: RoadPsd) -> None:
    """half_car_random_figures on 10 designs at 10 speeds equals half_car_random_response design
    by design (1e-11, see SAME_RTOL)."""
    rng = np.random.default_rng(2)
    arrays = random_designs(rng, HALF_CAR_FIELDS, 10)
    speeds = rng.uniform(1.0, 60.0, 10)
    batch = half_car_random_figures(arrays, road, speeds, seat_position_m=-0.4)
    singles = []
    for i in range(10):
        value = {name: float(values[i]) for name, values in arrays.items()}
        axles = {
            axle: Axle(
                **{k.partition(".")[2]: v for k, v in value.items() if k.startswith(f"{axle}.")}
            )
            for axle in ("front", "rear")
        }
        car = HalfCar(
            sprung_mass_kg=value["sprung_mass_kg"],
            pitch_radius_of_gyration_m=value["pitch_radius_of_gyration_m"],
            front_axle_to_cg_m=value["front_axle_to_cg_m"],
            rear_axle_to_cg_m=value["rear_axle_to_cg_m"],
            front=axles["front"],
            rear=axles["rear"],
        )
        singles.append(half_car_random_response(car, road, float(speeds[i]), seat_position_m=-0.4))
    for name in HALF_NAMES:
        assert_same(
            value_of(batch, name), [float(value_of(r, name)) for r in singles], name, SAME_RTOL
        )


def test_quarter_car_results_do_not_depend_on_chunking() -> None:
    """A batch of CHUNK_DESIGNS + 37 quarter cars (two chunks inside the core) equals the same
    designs computed in groups of 300, every figure and the third-octave mean squares (1e-12),
    on ISO C."""
    rng = np.random.default_rng(3)
    n = CHUNK_DESIGNS + 37
    arrays, speeds = random_designs(rng, QUARTER_FIELDS, n), rng.uniform(1.0, 60.0, n)
    bands = [(0.891, 1.12), (8.91, 11.2)]
    road = iso8608_psd("C")
    whole = quarter_car_random_figures(arrays, road, speeds, third_octave_hz=bands)
    groups = [
        quarter_car_random_figures(
            {k: v[i : i + 300] for k, v in arrays.items()},
            road,
            speeds[i : i + 300],
            third_octave_hz=bands,
        )
        for i in range(0, n, 300)
    ]
    for name in (*QUARTER_NAMES, "third_octave_mean_square"):
        joined = np.concatenate([value_of(group, name) for group in groups])
        assert_same(value_of(whole, name), joined, name)


def test_half_car_results_do_not_depend_on_chunking(monkeypatch: pytest.MonkeyPatch) -> None:
    """The same for the half car, with the core's chunk size patched down to 16 designs (so that
    40 designs make 3 chunks, the last one partial, at a fraction of the cost of 4133 half cars):
    equal to the designs computed in groups of 5, on ISO C and on the p = 2.5/2 road (1e-12)."""
    rng = np.random.default_rng(4)
    n = 40
    arrays, speeds = random_designs(rng, HALF_CAR_FIELDS, n), rng.uniform(1.0, 60.0, n)
    bands = [(0.891, 1.12), (8.91, 11.2)]
    for road in (iso8608_psd("C"), RoadPsd(G_64, 0.1, 2.5, 2.0)):
        groups = [
            half_car_random_figures(
                {k: v[i : i + 5] for k, v in arrays.items()},
                road,
                speeds[i : i + 5],
                0.2,
                third_octave_hz=bands,
            )
            for i in range(0, n, 5)
        ]
        with monkeypatch.context() as patch:
            patch.setattr(band_integrals, "CHUNK_DESIGNS", 16)
            whole = half_car_random_figures(arrays, road, speeds, 0.2, third_octave_hz=bands)
        for name in (*HALF_NAMES, "third_octave_mean_square"):
            joined = np.concatenate([value_of(group, name) for group in groups])
            assert_same(value_of(whole, name), joined, name)


@pytest.mark.parametrize("road", SWEEP_ROADS.values(), ids=SWEEP_ROADS.keys())
def test_figures_do_not_depend_on_the_third_octave_bands_asked_for(road: RoadPsd) -> None:
    """Asking for third-octave mean squares adds band edges at which the antiderivatives are
    evaluated; the whole-band figures must not change with them (to round-off, SAME_RTOL; a
    consistency property, no reference). The single-design functions always ask for the bands
    that cover the band, the batch call of a sweep usually asks for none."""
    car = QUARTER_CARS["passenger"]
    bands = covered_third_octaves(BAND[0] * 20.0, BAND[1] * 20.0)
    plain = quarter_car_random_figures(car, road, 20.0)
    with_bands = quarter_car_random_figures(
        car, road, 20.0, third_octave_hz=np.column_stack([bands.lower_hz, bands.upper_hz])
    )
    for name in QUARTER_NAMES:
        assert_same(value_of(with_bands, name), value_of(plain, name), name, SAME_RTOL)


# --------------------------------------------------------------------------------------------
# Properties
# --------------------------------------------------------------------------------------------


@st.composite
def _axle(draw: st.DrawFn, prefix: str, sprung_kg: float) -> Design:
    """One corner or axle carrying ``sprung_kg``, drawn by its physics so that every mode keeps
    some damping (a mode with ζ ≤ 1e-9 is refused, see below): body frequency 0.5–3 Hz, body
    damping ratio ζ 0.05–1.5, unsprung mass 1–25 % of the sprung, tire 3–30 × the spring, tire
    damping 0–20 % of the damper."""
    k_s = sprung_kg * (TWO_PI * draw(st.floats(0.5, 3.0))) ** 2
    c = 2.0 * draw(st.floats(0.05, 1.5)) * math.sqrt(k_s * sprung_kg)
    return {
        f"{prefix}unsprung_mass_kg": sprung_kg * draw(st.floats(0.01, 0.25)),
        f"{prefix}spring_rate_n_per_m": k_s,
        f"{prefix}damping_n_s_per_m": c,
        f"{prefix}tire_rate_n_per_m": k_s * draw(st.floats(3.0, 30.0)),
        f"{prefix}tire_damping_n_s_per_m": c * draw(st.sampled_from([0.0, 0.01, 0.2])),
    }


@st.composite
def _design(draw: st.DrawFn, model: str) -> Design:
    """A quarter car or a half car from 50 kg to 20 t (half car: r_y, l_f, l_r 0.3–3 m)."""
    m_s = draw(st.floats(50.0, 20_000.0))
    if model == "quarter":
        return {"sprung_mass_kg": m_s, **draw(_axle("", m_s))}
    l_f, l_r = draw(st.floats(0.3, 3.0)), draw(st.floats(0.3, 3.0))
    return {
        "sprung_mass_kg": m_s,
        "pitch_radius_of_gyration_m": draw(st.floats(0.3, 3.0)),
        "front_axle_to_cg_m": l_f,
        "rear_axle_to_cg_m": l_r,
        **draw(_axle("front.", m_s * l_r / (l_f + l_r))),
        **draw(_axle("rear.", m_s * l_f / (l_f + l_r))),
    }


def _designs(model: str) -> st.SearchStrategy[dict[str, list[float]]]:
    """1 to 3 designs of one model, as the lists of a batch."""
    return st.lists(_design(model), min_size=1, max_size=3).map(
        lambda designs: {name: [d[name] for d in designs] for name in designs[0]}
    )


roads = st.builds(
    RoadPsd,
    g_m3=st.floats(1e-7, 1e-2),
    n0_cycles_per_m=st.floats(0.05, 0.5),
    p1=st.sampled_from([2.0, 2.5]),
    p2=st.sampled_from([2.0, 2.5]),
)
"""Roads without flat parts (slopes 2 and 2.5): flat parts are covered against the reference."""


def _run(model: str, designs: dict[str, list[float]], road: RoadPsd, speed: float) -> object:
    arrays = {k: np.array(v) for k, v in designs.items()}
    if model == "quarter":
        return quarter_car_random_figures(arrays, road, speed)
    return half_car_random_figures(arrays, road, speed, seat_position_m=0.25)


def _mean_squares(model: str, result: object) -> dict[str, FloatArray]:
    """The figures that are mean squares (r.m.s.², absorbed power) of one result."""
    names = QUARTER_NAMES if model == "quarter" else HALF_NAMES
    values = {name: value_of(result, name) ** 2 for name in names if "_rms_" in name}
    values["absorbed_power_w"] = value_of(result, "absorbed_power_w")
    return values


@settings(max_examples=40, deadline=None)
@given(
    model=st.sampled_from(["quarter", "half"]),
    data=st.data(),
    road=roads,
    speed=st.floats(0.5, 80.0),
    factor=st.floats(1e-3, 1e3),
)
def test_mean_squares_scale_with_the_road_roughness(
    model: str, data: st.DataObject, road: RoadPsd, speed: float, factor: float
) -> None:
    """Every mean square (r.m.s.², absorbed power) is linear in the road's G: S_y = |H|² S(f)
    with S ∝ G (Newland ch. 7). Relative 1e-10."""
    designs = data.draw(_designs(model))
    scaled_road = RoadPsd(road.g_m3 * factor, road.n0_cycles_per_m, road.p1, road.p2)
    base = _mean_squares(model, _run(model, designs, road, speed))
    scaled = _mean_squares(model, _run(model, designs, scaled_road, speed))
    for name, value in base.items():
        np.testing.assert_allclose(scaled[name], factor * value, rtol=1e-10, atol=0, err_msg=name)


@settings(max_examples=40, deadline=None)
@given(
    model=st.sampled_from(["quarter", "half"]),
    data=st.data(),
    road=roads,
    speed=st.floats(0.5, 80.0),
)
def test_figures_are_finite_and_bounded(
    model: str, data: st.DataObject, road: RoadPsd, speed: float
) -> None:
    """R.m.s. values and the absorbed power are finite and ≥ 0; the lift-off probability
    Φ(−static/σ) of a zero-mean Gaussian load lies within [0, 0.5] (Wong §7.2)."""
    designs = data.draw(_designs(model))
    result = _run(model, designs, road, speed)
    for name in QUARTER_NAMES if model == "quarter" else HALF_NAMES:
        array = value_of(result, name)
        assert np.all(np.isfinite(array)) and np.all(array >= 0.0), name
        if name.endswith("lift_off_probability"):
            assert np.all(array <= 0.5), name


# --------------------------------------------------------------------------------------------
# Refusals
# --------------------------------------------------------------------------------------------


def test_undamped_quarter_car_is_refused() -> None:
    """No damping (c = c_t = 0): σ² = ∫ |H|² S df diverges at the resonances, so
    UndampedModeError (a ValueError) names one of the undamped natural frequencies √eig(M⁻¹K)/2π
    (of the equations of motion above), also when only one design of a batch is undamped."""
    car = {**QUARTER_CARS["passenger"], "damping_n_s_per_m": 0.0, "tire_damping_n_s_per_m": 0.0}
    mass, _, stiffness, _, _ = quarter_car_matrices(car)
    natural = np.sqrt(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real) / TWO_PI
    with pytest.raises(UndampedModeError) as raised:
        quarter_car_random_figures(car, iso8608_psd("C"), 20.0)
    assert isinstance(raised.value, ValueError)
    assert np.min(np.abs(natural / raised.value.frequency_hz - 1.0)) < 1e-6
    batch = {
        name: [QUARTER_CARS["passenger"][name], car[name], QUARTER_CARS["passenger"][name]]
        for name in car
    }
    with pytest.raises(UndampedModeError):
        quarter_car_random_figures(batch, iso8608_psd("C"), [10.0, 20.0, 30.0])


def test_undamped_half_car_is_refused() -> None:
    """The half car without any damper or tire damping: UndampedModeError at one of its
    undamped natural frequencies √eig(M⁻¹K)/2π."""
    car = {
        **HALF_CARS["passenger"],
        **{
            f"{axle}.{name}": 0.0
            for axle in ("front", "rear")
            for name in ("damping_n_s_per_m", "tire_damping_n_s_per_m")
        },
    }
    mass, _, stiffness, _, _ = half_car_matrices(car)
    natural = np.sqrt(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real) / TWO_PI
    with pytest.raises(UndampedModeError) as raised:
        half_car_random_figures(car, iso8608_psd("C"), 20.0)
    assert np.min(np.abs(natural / raised.value.frequency_hz - 1.0)) < 1e-6


@pytest.mark.parametrize(
    ("model", "field", "value"),
    [
        ("quarter", "sprung_mass_kg", -400.0),
        ("quarter", "unsprung_mass_kg", 0.0),
        ("quarter", "damping_n_s_per_m", -1.0),
        ("quarter", "tire_rate_n_per_m", math.nan),
        ("half", "sprung_mass_kg", -1200.0),
        ("half", "front.unsprung_mass_kg", -80.0),
        ("half", "rear.damping_n_s_per_m", -5.0),
        ("half", "pitch_radius_of_gyration_m", math.inf),
    ],
)
def test_out_of_range_values_are_refused_by_name(model: str, field: str, value: float) -> None:
    """A negative (or zero, or non-finite) mass, rate or damping raises a ValueError that names
    the field, not an UndampedModeError or a NaN result."""
    base = QUARTER_CARS["passenger"] if model == "quarter" else HALF_CARS["passenger"]
    compute = quarter_car_random_figures if model == "quarter" else half_car_random_figures
    with pytest.raises(ValueError, match=re.escape(field)) as raised:
        compute({**base, field: value}, iso8608_psd("C"), 20.0)
    assert not isinstance(raised.value, UndampedModeError)
