"""The 7-dof full car against references written here: its own M-K model from the
corner geometry, the half car it must equal on identical tracks, and the rigid-tire roll formula."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
import scipy.linalg
from olley.physics.full_car import (
    FullCar,
    FullCarAxle,
    full_car_equivalents,
    full_car_matrices,
    full_car_modes,
    full_car_random_response,
    full_car_response,
    isotropic_coherency,
    roll_stiffness_n_m_per_rad,
    static_corner_loads_n,
)
from olley.physics.half_car import half_car_response, static_axle_loads_n
from olley.physics.random_response import half_car_random_response
from olley.physics.road_psd import RoadPsd, iso8608_psd
from olley.physics.roads import CosineBump, Pothole
from olley.physics.simulation import simulate_full_car, simulate_half_car
from scipy.integrate import solve_ivp

FRONT = FullCarAxle(40.0, 22_000.0, 1_500.0, 200_000.0, 50.0, 15_000.0)
REAR = FullCarAxle(38.0, 26_000.0, 1_400.0, 210_000.0, 40.0, 5_000.0)
CAR = FullCar(1200.0, 1.2, 0.55, 1.15, 1.45, 1.50, 1.48, FRONT, REAR)
FREQUENCIES = np.geomspace(0.1, 40.0, 120)


def _reference_mk(car: FullCar) -> tuple[np.ndarray, np.ndarray]:
    """M and K from the potential energy written out by hand, term by term (Wong Fig 7.3): each
    corner's spring on z − x θ + y φ − z_w, each bar (K_arb/t²) on d_L − d_R, each tire on z_w."""
    m_s, l_f, l_r = car.sprung_mass_kg, car.front_axle_to_cg_m, car.rear_axle_to_cg_m
    corners = [
        (l_f, car.front_track_m / 2, car.front),
        (l_f, -car.front_track_m / 2, car.front),
        (-l_r, car.rear_track_m / 2, car.rear),
        (-l_r, -car.rear_track_m / 2, car.rear),
    ]
    k = np.zeros((7, 7))
    for i, (x, y, axle) in enumerate(corners):
        row = np.zeros(7)
        row[0], row[1], row[2], row[3 + i] = 1.0, -x, y, -1.0
        k += axle.spring_rate_n_per_m * np.outer(row, row)
        k[3 + i, 3 + i] += axle.tire_rate_n_per_m
    for left, right, axle, track in (
        (0, 1, car.front, car.front_track_m),
        (2, 3, car.rear, car.rear_track_m),
    ):
        # d_L − d_R = (y_L − y_R) φ − z_wL + z_wR = t φ − z_wL + z_wR
        row = np.zeros(7)
        row[2], row[3 + left], row[3 + right] = track, -1.0, 1.0
        k += axle.anti_roll_bar_rate_n_m_per_rad / track**2 * np.outer(row, row)
    m = np.diag(
        [
            m_s,
            m_s * car.pitch_radius_of_gyration_m**2,
            m_s * car.roll_radius_of_gyration_m**2,
            car.front.unsprung_mass_kg,
            car.front.unsprung_mass_kg,
            car.rear.unsprung_mass_kg,
            car.rear.unsprung_mass_kg,
        ]
    )
    return m, k


def _reference_c(car: FullCar) -> np.ndarray:
    """C written as _reference_mk's K with the dampers (no damping in the bars) and the tires'
    damping."""
    corners = [
        (car.front_axle_to_cg_m, car.front_track_m / 2, car.front),
        (car.front_axle_to_cg_m, -car.front_track_m / 2, car.front),
        (-car.rear_axle_to_cg_m, car.rear_track_m / 2, car.rear),
        (-car.rear_axle_to_cg_m, -car.rear_track_m / 2, car.rear),
    ]
    c = np.zeros((7, 7))
    for i, (x, y, axle) in enumerate(corners):
        row = np.zeros(7)
        row[0], row[1], row[2], row[3 + i] = 1.0, -x, y, -1.0
        c += axle.damping_n_s_per_m * np.outer(row, row)
        c[3 + i, 3 + i] += axle.tire_damping_n_s_per_m
    return c


def test_undamped_modes_equal_an_m_k_model_written_here() -> None:
    """The seven undamped frequencies equal those of the hand-written M-K model to 1e-9."""
    m, k = _reference_mk(CAR)
    expected = np.sqrt(scipy.linalg.eigh(k, m, eigvals_only=True)) / (2 * math.pi)
    got = sorted(mode.undamped_frequency_hz for mode in full_car_modes(CAR).modes)
    np.testing.assert_allclose(got, expected, rtol=1e-9)
    mats = full_car_matrices(CAR)
    np.testing.assert_allclose(mats.stiffness, k, rtol=1e-12, atol=1e-6)


def test_each_mode_has_its_own_name_and_the_symmetric_car_splits() -> None:
    """Seven different names; the roll and the anti-phase hops are antisymmetric (no bounce, no
    pitch), the others symmetric (no roll), as a left-right symmetric car must be."""
    modes = full_car_modes(CAR).modes
    assert len({m.name for m in modes}) == 7
    for mode in modes:
        bounce, pitch, roll, fl, fr, rl, rr = mode.shape
        if mode.name == "roll" or "anti-phase" in mode.name:
            assert abs(bounce) < 1e-9 and abs(pitch) < 1e-9
            assert abs(fl + fr) < 1e-9 and abs(rl + rr) < 1e-9
        else:
            assert abs(roll) < 1e-9
            assert abs(fl - fr) < 1e-9 and abs(rl - rr) < 1e-9


def test_rigid_tires_give_the_roll_frequency_of_springs_and_bars() -> None:
    """With rigid tires the roll mode is the body on K_φ = Σ (k t²/2 + K_arb):
    f = √(K_φ/I_x)/2π (Gillespie ch. 8), to 1e-7 (tires of 10¹³ N/m)."""
    stiff = FullCar(
        1200.0,
        1.2,
        0.55,
        1.15,
        1.45,
        1.50,
        1.48,
        FullCarAxle(40.0, 22_000.0, 1_500.0, 1e13, 0.0, 15_000.0),
        FullCarAxle(38.0, 26_000.0, 1_400.0, 1e13, 0.0, 5_000.0),
    )
    k_phi = 22_000.0 * 1.50**2 / 2 + 15_000.0 + 26_000.0 * 1.48**2 / 2 + 5_000.0
    expected = math.sqrt(k_phi / (1200.0 * 0.55**2)) / (2 * math.pi)
    assert full_car_modes(stiff).roll_frequency_hz == pytest.approx(expected, rel=1e-7)
    assert sum(roll_stiffness_n_m_per_rad(stiff)) == pytest.approx(k_phi, rel=1e-15)


def test_the_roll_stiffness_share_and_rule_4_follow_the_bars() -> None:
    """A stiffer front bar raises the front's share and the roll frequency; rule 4 (roll within
    ±20 % of bounce and pitch) is judged on that computed frequency."""
    soft = FullCar(
        1200.0,
        1.2,
        0.70,
        1.15,
        1.45,
        1.50,
        1.48,
        FullCarAxle(40.0, 22_000.0, 1_500.0, 200_000.0, 0.0, 0.0),
        FullCarAxle(38.0, 26_000.0, 1_400.0, 200_000.0, 0.0, 0.0),
    )
    hard = FullCar(
        1200.0,
        1.2,
        0.70,
        1.15,
        1.45,
        1.50,
        1.48,
        FullCarAxle(40.0, 22_000.0, 1_500.0, 200_000.0, 0.0, 40_000.0),
        FullCarAxle(38.0, 26_000.0, 1_400.0, 200_000.0, 0.0, 0.0),
    )
    a, b = full_car_modes(soft), full_car_modes(hard)
    assert b.front_roll_stiffness_share > a.front_roll_stiffness_share
    assert b.roll_frequency_hz > a.roll_frequency_hz
    assert a.olley_rules[3].passed is True  # no bars: 1.43 Hz, within 20 % of 1.26 and 1.55 Hz
    assert b.olley_rules[3].passed is False
    assert f"{b.roll_frequency_hz:.3f}" in b.olley_rules[3].message


def test_identical_tracks_give_the_half_car_of_the_equivalents() -> None:
    """In-phase roads: bounce, pitch, seat acceleration, travel and tire loads (both wheels of an
    axle together) equal those of /equivalents' half car to 1e-9, and the body does not roll."""
    half = full_car_equivalents(CAR).half_car
    full = full_car_response(CAR, 20.0, FREQUENCIES, "in_phase", (0.4, 0.0))
    ref = half_car_response(half, 20.0, FREQUENCIES, seat_position_m=0.4)
    scale = lambda a: np.max(np.abs(a))  # noqa: E731
    for got, expected in (
        (full.bounce, ref.bounce),
        (full.pitch, ref.pitch),
        (full.seat_acceleration, ref.seat_acceleration),
        (full.suspension_travel[0], ref.front_suspension_travel),
        (full.suspension_travel[3], ref.rear_suspension_travel),
        (full.dynamic_tire_load[0] + full.dynamic_tire_load[1], ref.front_dynamic_tire_load),
        (full.dynamic_tire_load[2] + full.dynamic_tire_load[3], ref.rear_dynamic_tire_load),
    ):
        assert np.max(np.abs(got - expected)) <= 1e-9 * scale(expected)
    assert np.max(np.abs(full.roll)) <= 1e-12
    np.testing.assert_allclose(
        static_corner_loads_n(CAR)[[0, 2]] * 2, static_axle_loads_n(half), rtol=1e-12
    )


def test_opposite_tracks_roll_the_body_without_bouncing_it() -> None:
    """Anti-phase roads: no bounce or pitch (a symmetric car); opposite left and right travels;
    at low frequency the body follows the road's roll, ±1 m under a track t being a roll 2/t (the
    two tracks differ by 1 %, so within 2 %)."""
    full = full_car_response(CAR, 20.0, FREQUENCIES, "anti_phase")
    assert np.max(np.abs(full.bounce)) <= 1e-12 and np.max(np.abs(full.pitch)) <= 1e-12
    np.testing.assert_allclose(full.suspension_travel[0], -full.suspension_travel[1], atol=1e-12)
    assert abs(full.roll[0]) == pytest.approx(2 / 1.49, rel=0.02)


def test_the_corner_quarter_cars_hold_the_static_share_of_the_body() -> None:
    """Each corner's quarter car: m_s l_r/(2L) at the front, m_s l_f/(2L) at the rear, on that
    wheel's spring, damper and tire; the four add up to the body."""
    corners = full_car_equivalents(CAR).corners
    assert corners[0].sprung_mass_kg == pytest.approx(1200.0 * 1.45 / 2.6 / 2)
    assert corners[2].sprung_mass_kg == pytest.approx(1200.0 * 1.15 / 2.6 / 2)
    assert sum(c.sprung_mass_kg for c in corners) == pytest.approx(1200.0)
    assert corners[3].spring_rate_n_per_m == REAR.spring_rate_n_per_m


@pytest.mark.parametrize(
    ("field", "value"),
    [("front_track_m", 0.0), ("roll_radius_of_gyration_m", -1.0), ("rear_track_m", float("nan"))],
)
def test_invalid_bodies_are_refused_naming_the_field(field: str, value: float) -> None:
    args = dict(
        sprung_mass_kg=1200.0,
        pitch_radius_of_gyration_m=1.2,
        roll_radius_of_gyration_m=0.55,
        front_axle_to_cg_m=1.15,
        rear_axle_to_cg_m=1.45,
        front_track_m=1.5,
        rear_track_m=1.48,
        front=FRONT,
        rear=REAR,
    )
    args[field] = value
    with pytest.raises(ValueError, match=field):
        FullCar(**args)  # type: ignore[arg-type]


def test_a_negative_bar_is_refused() -> None:
    with pytest.raises(ValueError, match="anti_roll_bar_rate_n_m_per_rad"):
        FullCarAxle(40.0, 22_000.0, 1_500.0, 200_000.0, 0.0, -1.0)


# --- random response on two tracks ------------------------------------------------------------

ROAD = iso8608_psd("C")


def test_identical_tracks_give_the_half_cars_random_response() -> None:
    """γ = 1: the seat's r.m.s. and a_w, the absorbed power and each corner's load (half its
    axle's) equal the half car of /equivalents on the same road to 1e-9."""
    full = full_car_random_response(CAR, ROAD, 20.0, "identical", (0.3, 0.0))
    half = half_car_random_response(full_car_equivalents(CAR).half_car, ROAD, 20.0, 0.3)
    assert full.seat_acceleration_rms_m_s2 == pytest.approx(
        half.seat_acceleration_rms_m_s2, rel=1e-9
    )
    assert full.weighted_seat_acceleration_rms_m_s2 == pytest.approx(
        half.weighted_seat_acceleration_rms_m_s2, rel=1e-9
    )
    assert full.absorbed_power_w == pytest.approx(half.absorbed_power_w, rel=1e-9)
    assert full.dynamic_tire_load_rms_n[0] == pytest.approx(
        half.front.dynamic_tire_load_rms_n / 2, rel=1e-9
    )
    assert full.dynamic_tire_load_rms_n[3] == pytest.approx(
        half.rear.dynamic_tire_load_rms_n / 2, rel=1e-9
    )
    assert full.suspension_travel_rms_m[2] == pytest.approx(
        half.rear.suspension_travel_rms_m, rel=1e-9
    )
    assert full.roll_acceleration_rms_rad_s2 < 1e-9


def _track_reference(car: FullCar, speed: float, seat: tuple[float, float]) -> dict[str, float]:
    """Independent tracks by brute force: each track driven alone (its front wheel, and its rear
    wheel L/V later), the response solved from M, C, K written here (as _reference_mk, with the
    dampers and the tires' damping) at 200 000 log-spaced frequencies, S_y = (|H_L|² + |H_R|²) S
    integrated by the trapezoid rule over 0.01–10 cycle/m (Newland ch. 7: uncorrelated inputs
    add their spectra)."""
    m, k = _reference_mk(car)
    c = np.zeros((7, 7))
    xs = [
        (car.front_axle_to_cg_m, car.front_track_m / 2, car.front),
        (car.front_axle_to_cg_m, -car.front_track_m / 2, car.front),
        (-car.rear_axle_to_cg_m, car.rear_track_m / 2, car.rear),
        (-car.rear_axle_to_cg_m, -car.rear_track_m / 2, car.rear),
    ]
    rows = []
    for i, (x, y, axle) in enumerate(xs):
        row = np.zeros(7)
        row[0], row[1], row[2], row[3 + i] = 1.0, -x, y, -1.0
        rows.append(row)
        c += axle.damping_n_s_per_m * np.outer(row, row)
        c[3 + i, 3 + i] += axle.tire_damping_n_s_per_m
    f = np.geomspace(0.01 * speed, 10.0 * speed, 200_000)
    w = 2 * np.pi * f
    s_road = ROAD.g_m3 * 0.1**2 * speed / f**2  # S(n) = G (n/n0)^-2, S(f) = S(n)/V
    dyn = k[None] + 1j * w[:, None, None] * c[None] - w[:, None, None] ** 2 * m[None]
    delay = np.exp(-1j * w * car.wheelbase_m / speed)
    totals = {"seat": 0.0, "roll": 0.0, "load_fl": 0.0}
    for left in (True, False):
        z0 = np.zeros((w.size, 4), dtype=complex)
        z0[:, 0 if left else 1] = 1.0
        z0[:, 2 if left else 3] = delay
        kt = np.array([a.tire_rate_n_per_m for _, _, a in xs])
        ct = np.array([a.tire_damping_n_s_per_m for _, _, a in xs])
        force = np.zeros((w.size, 7), dtype=complex)
        force[:, 3:] = (kt + 1j * w[:, None] * ct) * z0
        q = np.linalg.solve(dyn, force[:, :, None])[:, :, 0]
        x_s, y_s = seat
        acc = -(w**2) * (q[:, 0] - x_s * q[:, 1] + y_s * q[:, 2])
        totals["seat"] += np.trapezoid(np.abs(acc) ** 2 * s_road, f)
        totals["roll"] += np.trapezoid(np.abs(w**2 * q[:, 2]) ** 2 * s_road, f)
        load = (kt[0] + 1j * w * ct[0]) * (z0[:, 0] - q[:, 3])
        totals["load_fl"] += np.trapezoid(np.abs(load) ** 2 * s_road, f)
    return {name: math.sqrt(value) for name, value in totals.items()}


def test_independent_tracks_against_brute_force() -> None:
    """γ = 0 against the brute-force sum over the two tracks, within 1e-3 (the trapezoid rule on
    both sides)."""
    got = full_car_random_response(CAR, ROAD, 20.0, "independent", (0.3, 0.4))
    ref = _track_reference(CAR, 20.0, (0.3, 0.4))
    assert got.seat_acceleration_rms_m_s2 == pytest.approx(ref["seat"], rel=1e-3)
    assert got.roll_acceleration_rms_rad_s2 == pytest.approx(ref["roll"], rel=1e-3)
    assert got.dynamic_tire_load_rms_n[0] == pytest.approx(ref["load_fl"], rel=1e-3)


def test_isotropic_coherency_against_the_bessel_table() -> None:
    """γ = x K₁(x): K₁(1) = 0.6019072302 and K₁(2) = 0.1398658818 (Abramowitz & Stegun Table
    9.8); γ → 1 at long wavelengths."""
    b = 1.5
    n = np.array([1.0, 2.0]) / (2 * math.pi * b)
    np.testing.assert_allclose(
        isotropic_coherency(n, b), [0.6019072302, 2 * 0.1398658818], rtol=1e-9
    )
    assert isotropic_coherency(np.array([1e-9]), b)[0] == pytest.approx(1.0, abs=1e-12)


def test_isotropic_tracks_lie_between_independent_and_identical() -> None:
    """The roll acceleration grows from identical (none) to isotropic to independent tracks, and
    isotropic tracks under a tiny track tend to identical ones."""
    roll = [
        full_car_random_response(CAR, ROAD, 20.0, c).roll_acceleration_rms_rad_s2
        for c in ("identical", "isotropic", "independent")
    ]
    assert roll[0] < roll[1] < roll[2]
    narrow = FullCar(1200.0, 1.2, 0.55, 1.15, 1.45, 1e-4, 1e-4, FRONT, REAR)
    a = full_car_random_response(narrow, ROAD, 20.0, "isotropic").seat_acceleration_rms_m_s2
    b = full_car_random_response(narrow, ROAD, 20.0, "identical").seat_acceleration_rms_m_s2
    assert a == pytest.approx(b, rel=2e-3)


def test_the_isotropic_model_needs_an_iso_road() -> None:
    with pytest.raises(ValueError, match="waviness 2"):
        full_car_random_response(CAR, RoadPsd(1e-6, 1.0, 2.5, 2.5), 20.0, "isotropic")


# --- time response --------------------------------------------------------------------------

BUMP = CosineBump(0.05, 0.5, 2.0)


def test_a_road_under_both_tracks_is_the_half_cars_simulation() -> None:
    """Both tracks: every signal equals the half car of /equivalents (a corner's tire force half
    its axle's) to 1e-9 of its peak, and the body does not roll."""
    full = simulate_full_car(CAR, BUMP, 10.0, 2.0, "both")
    half = simulate_half_car(full_car_equivalents(CAR).half_car, BUMP, 10.0, 2.0)
    pairs = [
        (full.signals["bounce_m"], half.bounce_m),
        (full.signals["pitch_rad"], half.pitch_rad),
        (full.signals["front_right_suspension_travel_m"], half.front_suspension_travel_m),
        (2 * full.signals["rear_left_tire_force_n"], half.rear_tire_force_n),
        (full.signals["body_acceleration_m_s2"], half.body_acceleration_m_s2),
        (full.signals["front_right_body_acceleration_m_s2"], half.front_body_acceleration_m_s2),
        (full.signals["rear_body_acceleration_m_s2"], half.rear_body_acceleration_m_s2),
    ]
    for got, expected in pairs:
        assert np.max(np.abs(got - expected)) <= 1e-9 * np.max(np.abs(expected))
    assert np.max(np.abs(full.signals["roll_rad"])) < 1e-12


def test_left_and_right_add_up_to_both_and_a_left_bump_rolls_left_up() -> None:
    """Linearity: the left-only and right-only runs add up to the both-tracks run (1e-12 of its
    peak); a bump under the left wheels lifts the left side first (φ > 0) and by symmetry the
    right-only run rolls the other way."""
    both = simulate_full_car(CAR, BUMP, 10.0, 2.0, "both")
    left = simulate_full_car(CAR, BUMP, 10.0, 2.0, "left")
    right = simulate_full_car(CAR, BUMP, 10.0, 2.0, "right")
    for name in ("bounce_m", "front_left_tire_force_n", "rear_right_suspension_travel_m"):
        total = left.signals[name] + right.signals[name]
        assert np.max(np.abs(total - both.signals[name])) <= 1e-12 * np.max(
            np.abs(both.signals[name])
        )
    np.testing.assert_allclose(left.signals["roll_rad"], -right.signals["roll_rad"], atol=1e-15)
    assert left.extremes["roll_rad"].maximum > 1e-3
    roll = left.signals["roll_rad"]
    first = int(np.argmax(np.abs(roll) > 1e-5))
    assert roll[first] > 0.0


Profile = Callable[[float], tuple[float, float]]
"""A continuous road: x [m] → (elevation [m], slope dz/dx [-])."""


def _cosine(start: float, length: float, amplitude: float) -> Profile:
    """A 1 − cos bump (amplitude > 0) or pothole (< 0) of peak 2·amplitude, written here."""

    def road(x: float) -> tuple[float, float]:
        if start <= x <= start + length:
            phase = 2 * math.pi * (x - start) / length
            return amplitude * (1 - math.cos(phase)), amplitude * 2 * math.pi / length * math.sin(
                phase
            )
        return 0.0, 0.0

    return road


def _flat(x: float) -> tuple[float, float]:
    return 0.0, 0.0


def _reference_drive(left: Profile, right: Profile, speed: float, step: float) -> np.ndarray:
    """``scipy.integrate.solve_ivp`` (max step 20 µs) of M q̈ + C q̇ + K q = K_0 z_0 + C_0 ż_0 with
    M, C, K written in this module, the roads continuous under each track, the rear wheels L
    behind: q, q̇ and q̈ (rows 0-6, 7-13 and 14-20) at t = 0, step, ... 2 s, from rest."""
    m, k = _reference_mk(CAR)
    c = _reference_c(CAR)
    kt = np.array([CAR.front.tire_rate_n_per_m] * 2 + [CAR.rear.tire_rate_n_per_m] * 2)
    ct = np.array([CAR.front.tire_damping_n_s_per_m] * 2 + [CAR.rear.tire_damping_n_s_per_m] * 2)
    length = CAR.wheelbase_m

    def rhs(t: float, state: np.ndarray) -> np.ndarray:
        q, v = state[:7], state[7:]
        x = speed * t
        roads = [left(x), right(x), left(x - length), right(x - length)]
        z0 = np.array([r[0] for r in roads])
        dz0 = np.array([r[1] for r in roads]) * speed
        force = np.zeros(7)
        force[3:] = kt * z0 + ct * dz0
        return np.concatenate([v, np.linalg.solve(m, force - c @ v - k @ q)])

    times = np.arange(0, 2.0 + 1e-9, step)
    solution = solve_ivp(
        rhs, (0, 2.0), np.zeros(14), t_eval=times, max_step=2e-5, rtol=1e-10, atol=1e-12
    )
    accelerations = np.array(
        [rhs(t, y)[7:] for t, y in zip(solution.t, solution.y.T, strict=True)]
    ).T
    result: np.ndarray = np.concatenate([solution.y, accelerations])
    return result


@pytest.mark.slow
def test_a_left_bump_against_solve_ivp_on_the_continuous_road() -> None:
    """The left-only run at 20 ms samples against :func:`_reference_drive` with the bump under the
    left wheels: within 1e-6 of each signal's peak at every sample."""
    reference = _reference_drive(_cosine(2.0, 0.5, 0.025), _flat, 10.0, 0.02)
    got = simulate_full_car(CAR, BUMP, 10.0, 2.0, "left", time_step_s=0.02)
    for index, name in ((2, "roll_rad"), (0, "bounce_m"), (3, "front_left_wheel_m")):
        expected = reference[index]
        assert np.max(np.abs(got.signals[name] - expected)) <= 1e-6 * np.max(np.abs(expected))


@pytest.mark.slow
def test_body_accelerations_against_solve_ivp() -> None:
    """A left bump: the body's vertical acceleration at the CG, over each axle, over each wheel
    and at a seat, z̈ − x θ̈ + y φ̈ with (x, y) the points written here and z̈, θ̈, φ̈ the
    right-hand side of :func:`_reference_drive`, within 1e-6 of each signal's peak."""
    reference = _reference_drive(_cosine(2.0, 0.5, 0.025), _flat, 10.0, 0.02)
    seat = (0.3, 0.4)
    got = simulate_full_car(CAR, BUMP, 10.0, 2.0, "left", time_step_s=0.02, seat_position_m=seat)
    l_f, l_r = CAR.front_axle_to_cg_m, CAR.rear_axle_to_cg_m
    t_f, t_r = CAR.front_track_m / 2, CAR.rear_track_m / 2
    points = {
        "body_acceleration_m_s2": (0.0, 0.0),
        "front_body_acceleration_m_s2": (l_f, 0.0),
        "rear_body_acceleration_m_s2": (-l_r, 0.0),
        "front_left_body_acceleration_m_s2": (l_f, t_f),
        "front_right_body_acceleration_m_s2": (l_f, -t_f),
        "rear_left_body_acceleration_m_s2": (-l_r, t_r),
        "rear_right_body_acceleration_m_s2": (-l_r, -t_r),
        "seat_acceleration_m_s2": seat,
    }
    for name, (x, y) in points.items():
        expected = reference[14] - x * reference[15] + y * reference[16]
        assert np.max(np.abs(got.signals[name] - expected)) <= 1e-6 * np.max(np.abs(expected))
        assert got.extremes[name].maximum >= np.max(expected) - 1e-9, name


@pytest.mark.slow
def test_a_road_per_track_against_solve_ivp() -> None:
    """A bump under the left wheels and a pothole under the right ones, each its own road: at
    20 ms samples within 1e-6 of each signal's peak of :func:`_reference_drive`; the same road on
    both tracks equals the one-road run (1e-12)."""
    pothole = Pothole(0.04, 0.8, 3.0)
    speed = 10.0
    reference = _reference_drive(_cosine(2.0, 0.5, 0.025), _cosine(3.0, 0.8, -0.02), speed, 0.02)
    got = simulate_full_car(CAR, BUMP, speed, 2.0, time_step_s=0.02, right_road=pothole)
    for index, name in ((2, "roll_rad"), (1, "pitch_rad"), (4, "front_right_wheel_m")):
        expected = reference[index]
        assert np.max(np.abs(got.signals[name] - expected)) <= 1e-6 * np.max(np.abs(expected))
    same = simulate_full_car(CAR, BUMP, speed, 2.0, right_road=BUMP)
    one = simulate_full_car(CAR, BUMP, speed, 2.0)
    for name in ("bounce_m", "rear_left_tire_force_n"):
        scale = np.max(np.abs(one.signals[name]))
        assert np.max(np.abs(same.signals[name] - one.signals[name])) <= 1e-12 * scale
    with pytest.raises(ValueError, match="right_road"):
        simulate_full_car(CAR, BUMP, speed, 2.0, "left", right_road=pothole)
