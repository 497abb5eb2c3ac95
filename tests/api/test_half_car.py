"""``/api/v1/half-car/...``: modes, frequency response with the wheelbase delay, simulation."""

from __future__ import annotations

import csv
import dataclasses
import io
from typing import Any

import numpy as np
import pytest
from olley.api.config import Settings
from olley.api.main import create_app
from olley.api.services import convert
from olley.physics.grid import frequency_grid
from olley.physics.half_car import half_car_equivalents, half_car_response
from olley.physics.roads import CosineBump
from olley.physics.simulation import simulate_half_car
from olley_shared.schemas.half_car import (
    LECTURE_HALF_CAR,
    HalfCarEquivalentsResponse,
    HalfCarFrequencyResponse,
    HalfCarModesResponse,
    HalfCarSimulationResponse,
    HalfCarVehicle,
)
from olley_shared.schemas.pitch_bounce import LECTURE_PITCH_BOUNCE

from tests.api.conftest import TestClient, post_ok, strict_json


def test_modes(client: TestClient) -> None:
    data = HalfCarModesResponse.model_validate(
        post_ok(client, "/api/v1/half-car/modes", LECTURE_HALF_CAR)
    )
    assert len(data.modes) == 4
    assert {m.character for m in data.modes} == {
        "bounce",
        "pitch",
        "front wheel hop",
        "rear wheel hop",
    }
    # With stiff tires the body modes are near the lecture's pitch-bounce modes, computed on the
    # same ride rates: 0.89 Hz and 1.04 Hz (undamped; the wheels add ~0.5 %: atol 0.01 Hz).
    np.testing.assert_allclose(
        [m.undamped_frequency_hz for m in data.modes[:2]], [0.89, 1.04], atol=0.01
    )
    frequencies = [m.undamped_frequency_hz for m in data.modes]
    assert frequencies == sorted(frequencies)


def test_frequency_response_matches_the_core(client: TestClient) -> None:
    request = {"vehicle": LECTURE_HALF_CAR, "speed_m_s": 15.0, "seat_position_m": 0.6}
    data = HalfCarFrequencyResponse.model_validate(
        post_ok(client, "/api/v1/half-car/frequency-response", {**request, "points": 40})
    )
    grid = frequency_grid(0.1, 30.0, 40)
    assert data.frequency_hz == grid.tolist()
    core = half_car_response(
        convert.half_car(HalfCarVehicle.model_validate(LECTURE_HALF_CAR)), 15.0, grid, 0.6
    )
    # Same numbers as the core call: rtol 1e-12.
    np.testing.assert_allclose(data.bounce_transmissibility, np.abs(core.bounce), rtol=1e-12)
    np.testing.assert_allclose(data.pitch_rad_per_m, np.abs(core.pitch), rtol=1e-12)
    np.testing.assert_allclose(
        data.seat_acceleration_m_s2_per_m, np.abs(core.seat_acceleration), rtol=1e-12
    )
    np.testing.assert_allclose(
        data.rear_dynamic_tire_load_n_per_m, np.abs(core.rear_dynamic_tire_load), rtol=1e-12
    )
    assert data.speed_m_s == 15.0 and data.seat_position_m == 0.6


def test_frequency_response_csv(client: TestClient) -> None:
    response = client.post(
        "/api/v1/half-car/frequency-response",
        json={"vehicle": LECTURE_HALF_CAR, "speed_m_s": 15.0, "points": 9},
        headers={"accept": "text/csv"},
    )
    rows = list(csv.DictReader(io.StringIO(response.text)))
    assert len(rows) == 9 and "seat_acceleration_m_s2_per_m" in rows[0]
    assert "speed_m_s" not in rows[0]  # scalars are in the JSON only


ROADS: list[dict[str, Any]] = [
    {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 2.0},
    {"kind": "pothole", "depth_m": 0.05, "length_m": 0.5},
    {"kind": "step", "height_m": -0.03, "start_m": 1.0},
    {"kind": "sine", "amplitude_m": 0.01, "wavelength_m": 10.0},
    {"kind": "samples", "distance_m": [0.0, 5.0, 6.0, 7.0], "elevation_m": [0, 0, 0.02, 0]},
]


@pytest.mark.parametrize("road", ROADS, ids=lambda r: r["kind"])
def test_simulation(client: TestClient, road: dict[str, Any]) -> None:
    request = {
        "vehicle": LECTURE_HALF_CAR,
        "road": road,
        "speed_m_s": 10.0,
        "duration_s": 2.0,
        "time_step_s": 0.01,
    }
    data = HalfCarSimulationResponse.model_validate(
        post_ok(client, "/api/v1/half-car/simulate", request)
    )
    assert len(data.time_s) == 201  # floor(T/h) + 1 samples
    np.testing.assert_allclose(data.time_s[-1], 2.0, rtol=1e-12)
    np.testing.assert_allclose(data.front_distance_m, 10.0 * np.asarray(data.time_s), rtol=1e-12)
    assert np.max(np.abs(data.bounce_m)) > 0.0
    assert len(data.front_lift_off) == 201
    # Static loads: the car's weight (sprung + unsprung) on the two tires.
    total_kg = 2120.0 + 80.0 + 80.0
    np.testing.assert_allclose(
        data.front_static_load_n + data.rear_static_load_n, total_kg * 9.80665, rtol=1e-12
    )
    expected = {"bump": 20.0, "pothole": 20.0, "sine": 1.0}.get(road["kind"])
    if expected is None:
        assert data.excitation_frequency_hz is None
    else:  # V/ℓ for a bump or pothole, V/λ for a sine
        np.testing.assert_allclose(data.excitation_frequency_hz, expected, rtol=1e-12)


def test_simulation_csv(client: TestClient) -> None:
    request = {
        "vehicle": LECTURE_HALF_CAR,
        "road": ROADS[0],
        "speed_m_s": 10.0,
        "duration_s": 0.1,
        "time_step_s": 0.01,
    }
    response = client.post(
        "/api/v1/half-car/simulate", json=request, headers={"accept": "text/csv"}
    )
    rows = list(csv.DictReader(io.StringIO(response.text)))
    assert len(rows) == 11
    assert rows[0]["time_s"] == "0.0" and rows[0]["front_lift_off"] in ("0", "1")


def test_simulation_is_the_cores_with_its_extremes(client: TestClient) -> None:
    # The API answers the core's exact response (here a 5 cm × 0.1 m bump at 50 m/s,
    # 2 ms long, shorter than the 5 ms step) with the extremes and lift-off times between the
    # samples; the physics tests check the core against solve_ivp on the continuous road.
    road = {"kind": "bump", "height_m": 0.05, "length_m": 0.1, "start_m": 2.0}
    request = {
        "vehicle": LECTURE_HALF_CAR,
        "road": road,
        "speed_m_s": 50.0,
        "duration_s": 0.4,
        "time_step_s": 0.005,
    }
    data = HalfCarSimulationResponse.model_validate(
        post_ok(client, "/api/v1/half-car/simulate", request)
    )
    vehicle = HalfCarVehicle.model_validate(LECTURE_HALF_CAR)
    core = simulate_half_car(
        convert.half_car(vehicle), CosineBump(0.05, 0.1, 2.0), 50.0, 0.4, 0.005
    )
    np.testing.assert_allclose(data.front_wheel_m, core.front_wheel_m, rtol=1e-15)
    assert 1.5e-3 < data.extremes.front_wheel_m.maximum < 2.5e-3
    for name, extremes in core.extremes.items():
        got = getattr(data.extremes, name)
        assert (got.minimum, got.maximum) == (extremes.minimum, extremes.maximum)
        assert (got.time_of_minimum_s, got.time_of_maximum_s) == (
            extremes.time_of_minimum_s,
            extremes.time_of_maximum_s,
        )
    assert data.front_lift_off_time_s == core.front_lift_off_time_s
    assert data.front_lift_off == core.front_lift_off.tolist()


def test_a_step_rises_over_its_rise_length(client: TestClient) -> None:
    # Default 0.1 m (a tire's contact length): starting 6 cm ahead, at 15 m/s the front wheel
    # climbs the 2 cm from 4 ms to 10.7 ms, so the samples 5 ms apart see 0, 0.15 h, 0.9 h, h.
    request = {
        "vehicle": LECTURE_HALF_CAR,
        "road": {"kind": "step", "height_m": 0.02, "start_m": 0.06},
        "speed_m_s": 15.0,
        "duration_s": 0.02,
        "time_step_s": 0.005,
    }
    data = post_ok(client, "/api/v1/half-car/simulate", request)
    np.testing.assert_allclose(
        data["road_front_m"], [0.0, 0.003, 0.018, 0.02, 0.02], rtol=1e-12, atol=1e-15
    )
    # A zero rise on a damped tire has no finite tire force: 422 at the rise, saying why.
    damped = {
        **LECTURE_HALF_CAR,
        "front": {**LECTURE_HALF_CAR["front"], "tire_damping_n_s_per_m": 100.0},  # type: ignore[dict-item]
    }
    jump = {**request, "vehicle": damped, "road": {**request["road"], "rise_length_m": 0.0}}
    response = client.post("/api/v1/half-car/simulate", json=jump)
    assert response.status_code == 422
    message = strict_json(response.content)["message"]
    assert "body.road.rise_length_m" in message and "impulse" in message
    # Without tire damping (the lecture car) the exact jump is fine.
    ok = client.post("/api/v1/half-car/simulate", json={**jump, "vehicle": LECTURE_HALF_CAR})
    assert ok.status_code == 200
    assert ok.json()["road_front_m"][:3] == [0.0, 0.02, 0.02]


def test_big_bump_lifts_a_wheel(client: TestClient) -> None:
    request = {
        "vehicle": LECTURE_HALF_CAR,
        "road": {"kind": "bump", "height_m": 0.2, "length_m": 0.3, "start_m": 1.0},
        "speed_m_s": 20.0,
        "duration_s": 1.0,
    }
    data = post_ok(client, "/api/v1/half-car/simulate", request)
    assert any(data["front_lift_off"])


def test_settings_cap_is_enforced() -> None:
    with TestClient(create_app(Settings(max_simulation_samples=100))) as small:
        request = {
            "vehicle": LECTURE_HALF_CAR,
            "road": ROADS[3],
            "speed_m_s": 10.0,
            "duration_s": 1.0,
            "time_step_s": 0.005,
        }
        response = small.post("/api/v1/half-car/simulate", json=request)
        assert response.status_code == 422
        message = strict_json(response.content)["message"]
        assert "body.duration_s" in message and "100 samples" in message
        ok = small.post("/api/v1/half-car/simulate", json={**request, "duration_s": 0.4})
        assert ok.status_code == 200


def test_equivalents_match_the_core_and_closed_forms(client: TestClient) -> None:
    data = HalfCarEquivalentsResponse.model_validate(
        post_ok(client, "/api/v1/half-car/equivalents", LECTURE_HALF_CAR)
    )
    core = half_car_equivalents(convert.half_car(HalfCarVehicle.model_validate(LECTURE_HALF_CAR)))
    # The route converts the core's dataclasses field by field: exact equality.
    assert data.front_quarter_car.model_dump() == dataclasses.asdict(core.front_quarter_car)
    assert data.rear_quarter_car.model_dump() == dataclasses.asdict(core.rear_quarter_car)
    pb = data.pitch_bounce
    # The lecture preset's springs were chosen so that spring and tire in series give the
    # lecture's ride rates 35 and 38 kN/m (LECTURE_PITCH_BOUNCE); the springs are rounded to
    # 1 N/m, hence rtol 1e-4.
    np.testing.assert_allclose(
        [pb.front_ride_rate_n_per_m, pb.rear_ride_rate_n_per_m],
        [
            LECTURE_PITCH_BOUNCE["front_ride_rate_n_per_m"],
            LECTURE_PITCH_BOUNCE["rear_ride_rate_n_per_m"],
        ],
        rtol=1e-4,
    )
    # Closed forms: sprung-mass shares m_s l_r/L and m_s l_f/L (moment balance; they add up to
    # m_s), series rate k_s k_tr/(k_s + k_tr); float rounding only: rtol 1e-12.
    m, lf, lr = 2120.0, 1.267, 1.548
    front_share = data.front_quarter_car.sprung_mass_kg
    rear_share = data.rear_quarter_car.sprung_mass_kg
    np.testing.assert_allclose(
        [front_share, rear_share, front_share + rear_share],
        [m * lr / (lf + lr), m * lf / (lf + lr), m],
        rtol=1e-12,
    )
    ks, kt = 38_356.0, 400_000.0
    np.testing.assert_allclose(pb.front_ride_rate_n_per_m, ks * kt / (ks + kt), rtol=1e-12)
    # The axle's parts pass unchanged (axle totals, not halved per wheel).
    assert data.front_quarter_car.spring_rate_n_per_m == ks
    assert data.rear_quarter_car.damping_n_s_per_m == 3_800.0
    assert (pb.sprung_mass_kg, pb.front_axle_to_cg_m, pb.rear_axle_to_cg_m) == (m, lf, lr)


def test_equivalents_reject_a_bad_vehicle(client: TestClient) -> None:
    bad = {**LECTURE_HALF_CAR, "sprung_mass_kg": -1.0}
    response = client.post("/api/v1/half-car/equivalents", json=bad)
    assert response.status_code == 422
    assert "sprung_mass_kg" in response.text


def test_a_random_road_of_a_psd_model(client: TestClient) -> None:
    # A random road can be of any road PSD model, so the dashboard's power-law road
    # is one request. The same class as a model gives the same road as its letter (same seed).
    base = {"vehicle": LECTURE_HALF_CAR, "speed_m_s": 15.0, "duration_s": 1.0}
    by_class = {"kind": "random", "road_class": "D", "seed": 4, "length_m": 60.0}
    by_model = {**by_class, "road_class": None, "psd": {"kind": "iso8608", "road_class": "D"}}
    a = post_ok(client, "/api/v1/half-car/simulate", {**base, "road": by_class})
    b = post_ok(client, "/api/v1/half-car/simulate", {**base, "road": by_model})
    assert a["road_front_m"] == b["road_front_m"] and a["bounce_m"] == b["bounce_m"]
    power = {"kind": "power_law", "g_m3": 1e-5, "n0_cycles_per_m": 0.1, "p1": 2.5}
    c = post_ok(client, "/api/v1/half-car/simulate", {**base, "road": {**by_model, "psd": power}})
    assert c["road_front_m"] != a["road_front_m"]
    for road in ({**by_class, "psd": power}, {**by_class, "road_class": None}):
        response = client.post("/api/v1/half-car/simulate", json={**base, "road": road})
        assert response.status_code == 422
        assert "give either road_class or psd" in strict_json(response.content)["message"]


def test_a_nonlinear_axle_simulates_with_its_corner_fields(client: TestClient) -> None:
    """An axle's block makes the run nonlinear: each axle's corner fields are filled (the rear,
    linear, too), a bump stop is hit and the front wheel flies in an 8 cm pothole at 15 m/s;
    without a block the fields are null and the answer is the exact linear one."""
    from olley_shared.schemas.half_car import LECTURE_HALF_CAR

    vehicle = {**LECTURE_HALF_CAR}
    vehicle["front"] = {**vehicle["front"], "nonlinear": {  # type: ignore[dict-item]
        "motion_ratio": 0.8, "bump_stop": {"gap_m": 0.02, "rate_n_per_m": 2e5}}}  # fmt: skip
    road = {"kind": "pothole", "depth_m": 0.1, "length_m": 0.8, "start_m": 3.0}
    body = {"vehicle": vehicle, "road": road, "speed_m_s": 15.0, "duration_s": 2.0,
            "time_step_s": 0.001}  # fmt: skip
    answer = post_ok(client, "/api/v1/half-car/simulate", body)
    assert answer["sub_steps"] >= 1
    assert answer["front_bump_stop_contact_time_s"] > 0 and answer["front_airborne_time_s"] > 0
    assert answer["front_lift_off_time_s"] == pytest.approx(
        answer["time_s"][answer["front_in_contact"].index(False)]
    )
    assert answer["rear_bump_stop_force_n"] == [0.0] * len(answer["time_s"])
    assert sum(answer["rear_damper_velocity_histogram"]["time_fraction"]) == pytest.approx(1.0)
    linear = post_ok(client, "/api/v1/half-car/simulate", {**body, "vehicle": LECTURE_HALF_CAR})
    assert linear["sub_steps"] == 0 and linear["front_damper_force_n"] is None
    bad = {**body, "vehicle": {**vehicle, "front": {**vehicle["front"], "nonlinear": {
        "motion_ratio": -1.0}}}}  # fmt: skip
    response = client.post("/api/v1/half-car/simulate", json=bad)
    assert response.status_code == 422
    assert response.json()["message"].startswith("body.vehicle.front.nonlinear.motion_ratio")
