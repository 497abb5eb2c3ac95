"""Issue-5 endpoints: road PSD and profiles, tire non-uniformity, comfort, random response."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient
from olley.api.config import Settings
from olley.api.main import create_app
from olley.api.services.random_answers import ride_limiting_message
from olley.physics.comfort import weighting_gain
from olley.physics.half_car import Axle, HalfCar
from olley.physics.quarter_car import QuarterCar
from olley.physics.random_response import (
    RideLimitingSpeed,
    half_car_random_response,
    quarter_car_random_response,
)
from olley.physics.road_psd import iso8608_psd, synthesize_profile
from olley_shared.vocabulary import MAX_PROFILE_SAMPLES
from scipy import integrate, stats

QUARTER = {
    "sprung_mass_kg": 400.0,
    "unsprung_mass_kg": 40.0,
    "spring_rate_n_per_m": 20000.0,
    "tire_rate_n_per_m": 200000.0,
    "damping_n_s_per_m": 1500.0,
}  # an assumed passenger-car corner
HALF = {
    "sprung_mass_kg": 1200.0,
    "pitch_radius_of_gyration_m": 1.2,
    "front_axle_to_cg_m": 1.2,
    "rear_axle_to_cg_m": 1.5,
    "front": {
        "unsprung_mass_kg": 80.0,
        "spring_rate_n_per_m": 40000.0,
        "damping_n_s_per_m": 3000.0,
        "tire_rate_n_per_m": 400000.0,
    },
    "rear": {
        "unsprung_mass_kg": 70.0,
        "spring_rate_n_per_m": 36000.0,
        "damping_n_s_per_m": 2800.0,
        "tire_rate_n_per_m": 400000.0,
    },
}


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(create_app(Settings(max_body_bytes=10_000_000)))


def post(client: TestClient, path: str, body: dict[str, Any], status: int = 200) -> Any:
    response = client.post(f"/api/v1{path}", json=body)
    assert response.status_code == status, response.text
    return response.json()


def test_iso8608_classes(client: TestClient) -> None:
    # ISO 8608:1995 Table 1: class C is 256e-6 m³, bounds 128e-6 and 512e-6.
    classes = client.get("/api/v1/road/iso8608-classes").json()
    assert [c["road_class"] for c in classes] == list("ABCDEFGH")
    c = classes[2]
    np.testing.assert_allclose(
        [c["gd_n0_m3"], c["lower_m3"], c["upper_m3"]], [256e-6, 128e-6, 512e-6]
    )


def test_psd_spatial_and_temporal(client: TestClient) -> None:
    body = {"model": {"kind": "iso8608", "road_class": "C"}, "points": 5, "speed_m_s": 20.0}
    data = post(client, "/road/psd", body)
    n = np.array(data["spatial_frequency_cycles_per_m"])
    np.testing.assert_allclose(n[[0, -1]], [0.01, 10.0])
    np.testing.assert_allclose(data["psd_m3"], 256e-6 * (n / 0.1) ** -2, rtol=1e-12)
    np.testing.assert_allclose(data["frequency_hz"], 20.0 * n)
    np.testing.assert_allclose(data["psd_m2_s"], np.array(data["psd_m3"]) / 20.0)
    plain = post(client, "/road/psd", {"model": {"kind": "power_law", "g_m3": 1e-6, "p1": 2.5}})
    assert plain["frequency_hz"] is None


def test_psd_csv(client: TestClient) -> None:
    response = client.post(
        "/api/v1/road/psd",
        json={"model": {"kind": "iso8608", "road_class": "A"}, "points": 3},
        headers={"accept": "text/csv"},
    )
    assert response.status_code == 200
    lines = response.text.strip().splitlines()
    assert lines[0].startswith("spatial_frequency_cycles_per_m,psd_m3")
    assert len(lines) == 4


@pytest.mark.parametrize(
    ("path", "body", "columns"),
    [
        (
            "/road/profile",
            {"model": {"kind": "iso8608", "road_class": "C"}, "length_m": 20.0, "step_m": 0.5},
            ["distance_m", "elevation_m"],
        ),
        (
            "/comfort/weighting",
            {"weighting": "Wk", "frequency_hz": [0.5, 1.0, 4.0, 6.3, 16.0, 80.0]},
            ["frequency_hz", "gain"],
        ),
        (
            "/comfort/janeway",
            {"frequency_hz": [0.5, 1.0, 6.0, 10.0, 20.0, 70.0]},
            [
                "frequency_hz",
                "max_amplitude_m",
                "max_acceleration_m_s2",
                "max_acceleration_rms_m_s2",
                "criterion",
                "within_range",
            ],
        ),
        (
            "/comfort/iso2631-boundaries",
            {"frequency_hz": [1.0, 2.0, 4.0, 8.0, 16.0, 80.0], "exposure_time_h": 2.5},
            [
                "frequency_hz",
                "fatigue_decreased_proficiency_m_s2",
                "exposure_limit_m_s2",
                "reduced_comfort_m_s2",
            ],
        ),
    ],
)
def test_curve_endpoints_answer_csv_equal_to_json(
    client: TestClient, path: str, body: dict[str, Any], columns: list[str]
) -> None:
    data = post(client, path, body)
    response = client.post(f"/api/v1{path}", json=body, headers={"accept": "text/csv"})
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("text/csv")
    header, *lines = response.text.strip().splitlines()
    assert header.split(",") == columns  # a header line naming the curves
    rows = [line.split(",") for line in lines]
    assert len(rows) == len(data[columns[0]])  # then one row per point
    assert {len(row) for row in rows} == {len(columns)}
    for i, name in enumerate(columns):
        cells = [row[i] for row in rows]
        values = data[name]
        if isinstance(values[0], bool):
            assert cells == ["1" if v else "0" for v in values], name
        elif isinstance(values[0], str):
            assert cells == values, name
        else:  # numbers in shortest round-trip form: exactly the JSON's
            np.testing.assert_array_equal([float(c) for c in cells], values)


def test_profile_is_seeded_and_classifies_back(client: TestClient) -> None:
    body = {"model": {"kind": "iso8608", "road_class": "D"}, "length_m": 2000.0, "step_m": 0.1}
    a = post(client, "/road/profile", {**body, "seed": 5})
    b = post(client, "/road/profile", {**body, "seed": 5})
    assert a == b
    core = synthesize_profile(iso8608_psd("D"), 2000.0, 0.1, seed=5)
    np.testing.assert_allclose(a["elevation_m"], core.elevation_m)
    result = post(
        client, "/road/classify", {"distance_m": a["distance_m"], "elevation_m": a["elevation_m"]}
    )
    assert result["road_class"] == "D"
    np.testing.assert_allclose(result["exponent"], 2.0, atol=0.15)


def test_classify_csv_upload(client: TestClient) -> None:
    profile = synthesize_profile(iso8608_psd("B"), 1000.0, 0.1, seed=2)
    text = "distance_m,elevation_m\n" + "\n".join(
        f"{x!r},{z!r}"
        for x, z in zip(profile.distance_m.tolist(), profile.elevation_m.tolist(), strict=True)
    )
    result = post(client, "/road/classify", {"csv": text})
    assert result["road_class"] == "B"


@pytest.mark.parametrize(
    ("kind", "first_n"),
    [
        # Lecture (Gillespie Fig 5.6): a free runout gives "only about 70%" of runout × tire
        # stiffness, F1 = 0.7 × 0.5 mm × 200 kN/m = 70 N; a loaded radial runout is "simply"
        # multiplied by the radial spring rate, F1 = 0.5 mm × 200 kN/m = 100 N.
        ("free", 70.0),
        ("loaded", 100.0),
    ],
)
def test_tire_nonuniformity(client: TestClient, kind: str, first_n: float) -> None:
    body = {
        "speed_m_s": 30.0,
        "rolling_radius_m": 0.3,
        "imbalance_kg_m": 0.004,
        "radial_runout_m": 0.0005,
        "radial_runout_kind": kind,
        "tire_rate_n_per_m": 200000.0,
        "harmonics": 3,
        "wheel_hop_frequency_hz": 12.0,
    }
    data = post(client, "/tire/nonuniformity", body)
    # F = (m r)(V/R)² = 0.004 × 100² = 40 N; F1 by the runout's rule, then −30 % per order.
    np.testing.assert_allclose(data["imbalance_force_n"], 40.0)
    np.testing.assert_allclose(
        [h["force_n"] for h in data["harmonics"]], [first_n, 0.7 * first_n, 0.49 * first_n]
    )
    np.testing.assert_allclose(data["wheel_rotation_hz"], 30.0 / (0.6 * math.pi))
    speeds = sorted(s["speed_m_s"] for s in data["critical_speeds"])
    np.testing.assert_allclose(speeds, 2 * math.pi * 0.3 * 12.0 / np.array([3.0, 2.0, 1.0]))


def test_weighting_and_janeway(client: TestClient) -> None:
    data = post(client, "/comfort/weighting", {"weighting": "Wk", "frequency_hz": [1.0, 6.3]})
    np.testing.assert_allclose(data["gain"], [0.482, 1.054], rtol=4e-3)  # ISO 2631-1 Table 3
    limits = post(client, "/comfort/janeway", {"frequency_hz": [1.0, 10.0]})
    np.testing.assert_allclose(limits["max_amplitude_m"][0], 0.0508, rtol=1e-3)  # lecture
    np.testing.assert_allclose(limits["max_acceleration_m_s2"][1], 0.33)


def test_iso2631_boundaries(client: TestClient) -> None:
    # ISO 2631:1978 Table 1 / Wong Fig 7.2a: 8 h FDP 0.315 m/s² at 4–8 Hz, 0.63 at 1 Hz.
    body = {"frequency_hz": [1.0, 5.0], "exposure_time_h": 8.0}
    data = post(client, "/comfort/iso2631-boundaries", body)
    np.testing.assert_allclose(data["fatigue_decreased_proficiency_m_s2"], [0.63, 0.315])
    np.testing.assert_allclose(data["exposure_limit_m_s2"], [1.26, 0.63])
    post(client, "/comfort/iso2631-boundaries", {**body, "exposure_time_h": 48.0}, status=422)


def test_evaluate(client: TestClient) -> None:
    fs = 200.0
    t = np.arange(0.0, 60.0, 1 / fs)
    a = 0.5 * np.sin(2 * math.pi * 4.0 * t)
    data = post(
        client, "/comfort/evaluate", {"sample_rate_hz": fs, "acceleration_m_s2": a.tolist()}
    )
    # steady-state a_w = A/√2 |Wk(4 Hz)|; the 1 s transient of 60 s changes it < 1 %
    expected = 0.5 / math.sqrt(2) * weighting_gain("Wk", [4.0])[0]
    np.testing.assert_allclose(data["weighted_rms_m_s2"], expected, rtol=0.01)
    assert data["comfort"] == "a little uncomfortable"
    assert data["vdv_m_s1_75"] > 0 and data["absorbed_power_w"] > 0


def test_quarter_car_random_response(client: TestClient) -> None:
    body = {"vehicle": QUARTER, "road": {"kind": "iso8608", "road_class": "C"}, "speed_m_s": 20.0}
    data = post(
        client,
        "/quarter-car/random-response",
        {**body, "include_psd": True, "include_ride_limiting_speed": True},
    )
    core = quarter_car_random_response(QuarterCar(**QUARTER), iso8608_psd("C"), 20.0, points=2000)
    # the route is one core call: every figure is the core's
    for key in (
        "body_acceleration_rms_m_s2",
        "weighted_body_acceleration_rms_m_s2",
        "suspension_travel_rms_m",
        "dynamic_tire_load_rms_n",
        "static_tire_load_n",
        "dynamic_to_static_load_ratio",
        "lift_off_probability",
        "absorbed_power_w",
    ):
        np.testing.assert_allclose(data[key], getattr(core, key), rtol=1e-12, atol=1e-300)
    # closed forms: static load (m_s + m_us) g; the ratio; Φ(−F_static/σ) for a Gaussian load;
    # the Annex C words of a_w (0.315–0.5 a little, 0.5–0.8 fairly uncomfortable, ...)
    np.testing.assert_allclose(data["static_tire_load_n"], 440.0 * 9.80665)
    np.testing.assert_allclose(
        data["dynamic_to_static_load_ratio"],
        data["dynamic_tire_load_rms_n"] / data["static_tire_load_n"],
    )
    np.testing.assert_allclose(
        data["lift_off_probability"],
        stats.norm.cdf(-data["static_tire_load_n"] / data["dynamic_tire_load_rms_n"]),
    )
    bounds = [0.315, 0.5, 0.8, 1.25, 2.0]
    words = ["not uncomfortable", "a little uncomfortable", "fairly uncomfortable"]
    words += ["uncomfortable", "very uncomfortable", "extremely uncomfortable"]
    aw = data["weighted_body_acceleration_rms_m_s2"]
    assert data["comfort"] == words[int(np.searchsorted(bounds, aw, side="right"))]
    # a_w ≤ unweighted r.m.s.·max|Wk| (Wk ≤ 1.054, Table 3)
    assert aw <= 1.06 * data["body_acceleration_rms_m_s2"]
    # the curves: the requested grid and the core's PSDs; S(f) = S(n)/V with n = f/V
    psd = data["psd"]
    assert len(psd["frequency_hz"]) == 2000
    np.testing.assert_allclose(psd["body_acceleration_psd"], core.body_acceleration_psd)
    f = np.array(psd["frequency_hz"])
    np.testing.assert_allclose(psd["road_psd_m2_s"], 256e-6 * (f / 20.0 / 0.1) ** -2 / 20.0)
    # class C: this car stays below the 6 W absorbed-power limit up to 60 m/s
    assert data["ride_limiting_speed"] == {
        "speed_m_s": None,
        "case": "above",
        "search_low_m_s": 1.0,
        "search_high_m_s": 60.0,
        "absorbed_power_w": None,
        "message": "6 W is not reached up to 60 m/s (216 km/h).",
    }
    assert _absorbed_power_w(QUARTER, 256e-6, 60.0) < 6.0
    # not asked for: null
    plain = post(client, "/quarter-car/random-response", body)
    assert plain["ride_limiting_speed"] is None


def _absorbed_power_w(car: dict[str, float], gd_m3: float, speed_m_s: float) -> float:
    """Absorbed power of the quarter car's body on an ISO 8608 road (w = 2), computed here.

    Independent of the core: the body acceleration per metre of road from the two equations of
    motion, (m_s s² + c s + k_s) Z1 = (c s + k_s) Z2 and
    (m_us s² + c s + k_s + k_t) Z2 − (c s + k_s) Z1 = k_t Z0, so
    A/Z0 = s² k_t (c s + k_s) / [(m_s s² + c s + k_s)(m_us s² + c s + k_s + k_t) − (c s + k_s)²];
    the road S(f) = Gd (f/(V n0))^−2 / V; the absorbed-power filter of Pradko & Lee,
    K(f) = |14.5 s (s + 44) / ((s + 63)(s² + 24 s + 750))|² / 0.3048² W per (m/s²)²; and
    P = ∫ K |A/Z0|² S df over 0.01–10 cycle/m by adaptive quadrature (scipy.integrate.quad).
    """
    m_s, m_us = car["sprung_mass_kg"], car["unsprung_mass_kg"]
    k_s, k_t, c = car["spring_rate_n_per_m"], car["tire_rate_n_per_m"], car["damping_n_s_per_m"]

    def integrand(f: float) -> float:
        s = 2j * math.pi * f
        h = s**2 * k_t * (c * s + k_s)
        h /= (m_s * s**2 + c * s + k_s) * (m_us * s**2 + c * s + k_s + k_t) - (c * s + k_s) ** 2
        k = abs(14.5 * s * (s + 44) / ((s + 63) * (s**2 + 24 * s + 750))) ** 2 / 0.3048**2
        road = gd_m3 * (f / (speed_m_s * 0.1)) ** -2 / speed_m_s
        return float(k * abs(h) ** 2 * road)

    f_body = math.sqrt(k_s * k_t / (k_s + k_t) / m_s) / (2 * math.pi)
    f_wheel = math.sqrt((k_s + k_t) / m_us) / (2 * math.pi)
    value, _ = integrate.quad(
        integrand, 0.01 * speed_m_s, 10 * speed_m_s, points=[f_body, f_wheel], limit=400
    )
    return float(value)


GD_M3 = {c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")}  # ISO 8608 Table 1 class means


def _check_ride_limiting_speed(
    answer: dict[str, Any], case: str, power_w: Callable[[float], float]
) -> None:
    """The answer against ``power_w``, an absorbed power computed independently in this file.

    At the returned speed the power is 6 W: 0.1 % (the quadratures agree to ~1e-4, the speed's
    tolerance is 1e-6 relative; the old 1e-3 m/s allowed 0.6 % of power at 0.47 m/s). It is
    the lowest crossing: 10 % slower, the power is below 6 W. "below": above 6 W at 1 m/s
    already; "within": below 6 W at 1 m/s and above at 60 m/s; "above": below 6 W at 60 m/s.
    """
    assert set(answer) == {
        "speed_m_s",
        "case",
        "search_low_m_s",
        "search_high_m_s",
        "absorbed_power_w",
        "message",
    }
    assert answer["case"] == case
    assert (answer["search_low_m_s"], answer["search_high_m_s"]) == (1.0, 60.0)
    speed = answer["speed_m_s"]
    if case == "above":
        assert speed is None and answer["absorbed_power_w"] is None
        assert power_w(60.0) < 6.0
        assert answer["message"] == "6 W is not reached up to 60 m/s (216 km/h)."
        return
    assert speed is not None
    np.testing.assert_allclose(power_w(speed), 6.0, rtol=1e-3)
    np.testing.assert_allclose(answer["absorbed_power_w"], 6.0, rtol=1e-3)
    assert power_w(0.9 * speed) < 6.0
    words = f"6 W is reached at {speed:.3g} m/s ({3.6 * speed:.3g} km/h)"
    if case == "below":
        assert speed < 1.0 and power_w(1.0) > 6.0
        assert answer["message"] == (
            f"{words}, below the searched 1–60 m/s: this road is too rough to drive in comfort "
            "even at walking pace."
        )
    else:
        assert 1.0 < speed < 60.0 and power_w(1.0) < 6.0 < power_w(60.0)
        assert answer["message"] == f"{words}."


@pytest.mark.parametrize(("road_class", "case"), [("H", "below"), ("E", "within"), ("A", "above")])
def test_ride_limiting_speed_against_a_direct_absorbed_power(
    client: TestClient, road_class: str, case: str
) -> None:
    # Class H: 30.6 W at 1 m/s already; 6 W at 0.470 m/s (the old answer: null, as for a smooth
    # road). Class E: 9.97 m/s. Class A: 0.14 W at 60 m/s.
    body = {
        "vehicle": QUARTER,
        "road": {"kind": "iso8608", "road_class": road_class},
        "speed_m_s": 20.0,
        "include_ride_limiting_speed": True,
    }
    answer = post(client, "/quarter-car/random-response", body)["ride_limiting_speed"]
    gd = GD_M3[road_class]
    _check_ride_limiting_speed(answer, case, lambda v: _absorbed_power_w(QUARTER, gd, v))


def _half_car_absorbed_power_w(car: dict[str, Any], gd_m3: float, speed_m_s: float) -> float:
    """Absorbed power at a seat at the half car's CG on an ISO 8608 road (w = 2), computed here.

    Independent of the core: bounce z (up), pitch θ (front up), unsprung z_f, z_r; suspension
    forces on the body F_i = (k_i + c_i s)(z_i − z − x_i θ) with x_f = a, x_r = −b, so
    M s² z = F_f + F_r, M r² s² θ = a F_f − b F_r, m_i s² z_i = −F_i + k_ti (u_i − z_i), the
    rear road u_r = u_f e^{−s L/V}, L = a + b; solved per frequency (numpy.linalg.solve), seat
    acceleration s² z per metre of front road; the Pradko–Lee K(f) and the road S(f) as in
    :func:`_absorbed_power_w`; P by scipy.integrate.quad over 40 log slices of 0.01–10 cycle/m
    (the delay makes |s² z|² ripple ~27 times over the band).
    """
    m = car["sprung_mass_kg"]
    inertia = m * car["pitch_radius_of_gyration_m"] ** 2
    a, b = car["front_axle_to_cg_m"], car["rear_axle_to_cg_m"]
    front, rear = car["front"], car["rear"]

    def integrand(f: float) -> float:
        s = 2j * math.pi * f
        sf = front["spring_rate_n_per_m"] + front["damping_n_s_per_m"] * s
        sr = rear["spring_rate_n_per_m"] + rear["damping_n_s_per_m"] * s
        tf, tr = front["tire_rate_n_per_m"], rear["tire_rate_n_per_m"]
        matrix = np.array(
            [
                [m * s**2 + sf + sr, a * sf - b * sr, -sf, -sr],
                [a * sf - b * sr, inertia * s**2 + a * a * sf + b * b * sr, -a * sf, b * sr],
                [-sf, -a * sf, front["unsprung_mass_kg"] * s**2 + sf + tf, 0.0],
                [-sr, b * sr, 0.0, rear["unsprung_mass_kg"] * s**2 + sr + tr],
            ]
        )
        road_input = np.array([0.0, 0.0, tf, tr * np.exp(-s * (a + b) / speed_m_s)])
        bounce = np.linalg.solve(matrix, road_input)[0]
        k = abs(14.5 * s * (s + 44) / ((s + 63) * (s**2 + 24 * s + 750))) ** 2 / 0.3048**2
        road = gd_m3 * (f / (speed_m_s * 0.1)) ** -2 / speed_m_s
        return float(k * abs(s**2 * bounce) ** 2 * road)

    edges = np.geomspace(0.01 * speed_m_s, 10 * speed_m_s, 41)
    return float(
        sum(
            integrate.quad(integrand, lo, hi, limit=200, epsrel=1e-9)[0]
            for lo, hi in itertools.pairwise(edges)
        )
    )


@pytest.mark.parametrize(("road_class", "case"), [("H", "below"), ("E", "within"), ("A", "above")])
def test_half_car_ride_limiting_speed_against_a_direct_absorbed_power(
    client: TestClient, road_class: str, case: str
) -> None:
    # Seat at the CG whatever seat_position_m. Class H: 25.5 W at 1 m/s, 6 W at 0.500 m/s (the
    # old answer: null); class E: 11.7 m/s; class A: 0.11 W at 60 m/s.
    body = {
        "vehicle": HALF,
        "road": {"kind": "iso8608", "road_class": road_class},
        "speed_m_s": 20.0,
        "seat_position_m": 0.5,
        "include_ride_limiting_speed": True,
    }
    answer = post(client, "/half-car/random-response", body)["ride_limiting_speed"]
    gd = GD_M3[road_class]
    _check_ride_limiting_speed(answer, case, lambda v: _half_car_absorbed_power_w(HALF, gd, v))


def test_ride_limiting_message_below_the_floor() -> None:
    # Not reachable through the API's road bounds (class H absorbs ~1e-14 W at 1 mm/s): the
    # sentence when 6 W is exceeded even at the floor of the search.
    result = RideLimitingSpeed(None, "below", 1.0, 60.0, 1e-3, None, 6.0)
    assert ride_limiting_message(result) == (
        "6 W is exceeded even at 0.001 m/s (0.0036 km/h), the lowest speed searched: this road "
        "is too rough to drive in comfort at any speed."
    )


def _core_half() -> HalfCar:
    body = {k: v for k, v in HALF.items() if k not in ("front", "rear")}
    return HalfCar(**body, front=Axle(**HALF["front"]), rear=Axle(**HALF["rear"]))  # type: ignore[arg-type]


def test_half_car_random_response(client: TestClient) -> None:
    body = {"vehicle": HALF, "road": {"kind": "iso8608", "road_class": "D"}, "speed_m_s": 25.0}
    data = post(client, "/half-car/random-response", body)
    assert data["psd"] is None
    core = half_car_random_response(_core_half(), iso8608_psd("D"), 25.0, points=2000)
    # the route is one core call: the same numbers
    np.testing.assert_allclose(data["seat_acceleration_rms_m_s2"], core.seat_acceleration_rms_m_s2)
    for axle in ("front", "rear"):
        ours, theirs = data[axle], getattr(core, axle)
        for key in (
            "suspension_travel_rms_m",
            "dynamic_tire_load_rms_n",
            "static_tire_load_n",
            "lift_off_probability",
        ):
            np.testing.assert_allclose(ours[key], getattr(theirs, key), rtol=1e-12, atol=1e-300)
    # static loads (m_s share + m_us) g: front m_s l_r/L + 80 kg, rear m_s l_f/L + 70 kg
    np.testing.assert_allclose(
        [data["front"]["static_tire_load_n"], data["rear"]["static_tire_load_n"]],
        [(1200 * 1.5 / 2.7 + 80) * 9.80665, (1200 * 1.2 / 2.7 + 70) * 9.80665],
    )


def test_half_car_random_response_psd_of_both_axles(client: TestClient) -> None:
    body = {
        "vehicle": HALF,
        "road": {"kind": "iso8608", "road_class": "D"},
        "speed_m_s": 25.0,
        "points": 300,
        "include_psd": True,
    }
    psd = post(client, "/half-car/random-response", body)["psd"]
    core = half_car_random_response(_core_half(), iso8608_psd("D"), 25.0, points=300)
    np.testing.assert_allclose(psd["frequency_hz"], core.frequency_hz)
    np.testing.assert_allclose(psd["body_acceleration_psd"], core.seat_acceleration_psd)
    np.testing.assert_allclose(psd["suspension_travel_psd"], core.front.suspension_travel_psd)
    np.testing.assert_allclose(psd["dynamic_tire_load_psd"], core.front.dynamic_tire_load_psd)
    np.testing.assert_allclose(psd["rear_suspension_travel_psd"], core.rear.suspension_travel_psd)
    np.testing.assert_allclose(psd["rear_dynamic_tire_load_psd"], core.rear.dynamic_tire_load_psd)
    # the axles differ (rear springs, masses and the L/V delay): not the front curve twice
    assert not np.allclose(psd["rear_suspension_travel_psd"], psd["suspension_travel_psd"])


PROFILE = {"model": {"kind": "iso8608", "road_class": "C"}, "length_m": 100.0, "step_m": 0.1}


@pytest.mark.parametrize(
    ("path", "body"),
    [
        ("/road/psd", {"model": {"kind": "iso8608", "road_class": "Z"}}),
        ("/road/psd", {"model": {"kind": "fractal"}}),
        ("/road/profile", {**PROFILE, "length_m": -5.0}),
        ("/road/profile", {**PROFILE, "step_m": -0.1}),
        ("/road/profile", {**PROFILE, "length_m": 1e6, "step_m": 0.01}),  # over the cap
        ("/road/classify", {"distance_m": [0.0, 1.0], "elevation_m": [0.0, 1.0]}),
        ("/road/classify", {"csv": "a,b\nx,y\n"}),
        ("/comfort/evaluate", {"sample_rate_hz": 100.0, "acceleration_m_s2": []}),
        ("/comfort/weighting", {"weighting": "Wz", "frequency_hz": [1.0]}),
        ("/comfort/weighting", {"weighting": "Wk", "frequency_hz": [-1.0]}),
        ("/tire/nonuniformity", {"speed_m_s": 10.0, "rolling_radius_m": 0.3}),
        (
            "/quarter-car/random-response",
            {"vehicle": QUARTER, "road": {"kind": "iso8608", "road_class": "I"}, "speed_m_s": 1},
        ),
    ],
)
def test_bad_input_gets_422(client: TestClient, path: str, body: dict[str, Any]) -> None:
    response = client.post(f"/api/v1{path}", json=body)
    assert response.status_code == 422, response.text
    assert response.json()["message"]


def test_non_finite_time_history_gets_422(client: TestClient) -> None:
    response = client.post(
        "/api/v1/comfort/evaluate",
        content=b'{"sample_rate_hz": 100.0, "acceleration_m_s2": [0.0, NaN, 1.0]}',
        headers={"content-type": "application/json"},
    )
    assert response.status_code == 422


def test_half_car_simulation_on_a_random_road(client: TestClient) -> None:
    # The "random" road kind of the half-car simulation: an ISO 8608 class with a seed, fed to
    # the simulation as a sampled profile; same seed, same answer; a rougher class moves more.
    def run(road_class: str, seed: int) -> Any:
        body = {
            "vehicle": HALF,
            "road": {"kind": "random", "road_class": road_class, "seed": seed, "length_m": 300.0},
            "speed_m_s": 20.0,
            "duration_s": 5.0,
            "time_step_s": 0.005,
        }
        return post(client, "/half-car/simulate", body)

    a, b = run("C", 1), run("C", 1)
    assert a == b
    rough = run("E", 1)
    np.testing.assert_allclose(
        np.std(rough["bounce_m"]), 4.0 * np.std(a["bounce_m"]), rtol=1e-6
    )  # PSD ×16 from C to E with the same phases: every response ×4 (linear model)
    assert a["road_front_m"][0] != 0.0


def test_classify_csv_has_the_same_cap_as_the_lists(client: TestClient) -> None:
    # The lists are capped at MAX_PROFILE_SAMPLES by the schema; a CSV upload of one row more
    # (short rows, so the body stays under the 2 MB limit) gets the same answer: 422.
    rows = MAX_PROFILE_SAMPLES + 1
    csv = "\n".join(f"{i},0" for i in range(rows))
    response = client.post("/api/v1/road/classify", json={"csv": csv})
    assert response.status_code == 422
    assert (
        f"{rows} samples, more than the cap of {MAX_PROFILE_SAMPLES}" in response.json()["message"]
    )


def test_random_road_over_the_cap_gets_422(client: TestClient) -> None:
    body = {
        "vehicle": HALF,
        "road": {"kind": "random", "road_class": "C", "length_m": 1e5, "step_m": 0.01},
        "speed_m_s": 20.0,
        "duration_s": 5.0,
    }
    response = client.post("/api/v1/half-car/simulate", json=body)
    assert response.status_code == 422


@pytest.mark.parametrize("damping", [{}, {"damping_n_s_per_m": 0.0}])
def test_undamped_quarter_car_random_response_gets_422(
    client: TestClient, damping: dict[str, float]
) -> None:
    # Without damping the r.m.s. integral over a road PSD diverges at the resonances: the API
    # refuses it instead of answering numbers that depend on "points".
    vehicle = {k: v for k, v in QUARTER.items() if k != "damping_n_s_per_m"} | damping
    body = {"vehicle": vehicle, "road": {"kind": "iso8608", "road_class": "C"}, "speed_m_s": 20.0}
    response = client.post("/api/v1/quarter-car/random-response", json=body)
    assert response.status_code == 422, response.text
    data = response.json()
    assert data["detail"][0]["loc"] == ["body", "vehicle", "damping_n_s_per_m"]
    assert data["message"].startswith("body.vehicle.damping_n_s_per_m: ")
    assert "unbounded" in data["message"] and "damping_n_s_per_m > 0" in data["message"]


def test_undamped_half_car_random_response_gets_422(client: TestClient) -> None:
    undamped = {
        **HALF,
        "front": {**HALF["front"], "damping_n_s_per_m": 0.0},
        "rear": {**HALF["rear"], "damping_n_s_per_m": 0.0},
    }
    body = {"vehicle": undamped, "road": {"kind": "iso8608", "road_class": "C"}, "speed_m_s": 20.0}
    response = client.post("/api/v1/half-car/random-response", json=body)
    assert response.status_code == 422, response.text
    assert "damping_n_s_per_m" in response.json()["message"]


def test_random_response_does_not_depend_on_points(client: TestClient) -> None:
    # Light damping (50 N·s/m, ζ ≈ 0.002 on the lecture quarter car): 200 and 5000 points agree.
    vehicle = {
        "sprung_mass_kg": 1814.0,
        "unsprung_mass_kg": 181.0,
        "spring_rate_n_per_m": 88000.0,
        "tire_rate_n_per_m": 704000.0,
        "damping_n_s_per_m": 50.0,
    }
    body = {"vehicle": vehicle, "road": {"kind": "iso8608", "road_class": "C"}, "speed_m_s": 20.0}
    coarse = post(client, "/quarter-car/random-response", {**body, "points": 200})
    fine = post(client, "/quarter-car/random-response", {**body, "points": 5000})
    for key in ("body_acceleration_rms_m_s2", "suspension_travel_rms_m", "dynamic_tire_load_rms_n"):
        np.testing.assert_allclose(coarse[key], fine[key], rtol=1e-2)
