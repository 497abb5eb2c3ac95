"""``/api/v1/full-car/...``: each answer is the core's for the same input (the core is checked in
tests/physics/test_full_car.py against an M-K model written there and the half car), and every bad
input is a 422 that names the field, its unit and its bound."""

from __future__ import annotations

import numpy as np
import pytest
from fastapi.testclient import TestClient
from olley.api.main import create_app
from olley.physics.full_car import FullCar, FullCarAxle, full_car_modes, full_car_response
from olley_shared.schemas.full_car import LECTURE_FULL_CAR


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(create_app())


def _core() -> FullCar:
    body = dict(LECTURE_FULL_CAR)
    front, rear = body.pop("front"), body.pop("rear")
    return FullCar(**body, front=FullCarAxle(**front), rear=FullCarAxle(**rear))  # type: ignore[arg-type]


def test_modes_are_the_cores(client: TestClient) -> None:
    data = client.post("/api/v1/full-car/modes", json=LECTURE_FULL_CAR).json()
    core = full_car_modes(_core())
    assert [m["name"] for m in data["modes"]] == [m.name for m in core.modes]
    np.testing.assert_allclose(
        [m["undamped_frequency_hz"] for m in data["modes"]],
        [m.undamped_frequency_hz for m in core.modes],
        rtol=1e-12,
    )
    assert data["roll_frequency_hz"] == pytest.approx(core.roll_frequency_hz, rel=1e-12)
    assert data["front_roll_stiffness_share"] == pytest.approx(core.front_roll_stiffness_share)
    assert [r["rule"] for r in data["olley_rules"]] == [1, 2, 3, 4]
    assert data["olley_rules"][3]["passed"] is not None  # judged on the computed roll frequency


def test_equivalents_double_each_wheel(client: TestClient) -> None:
    data = client.post("/api/v1/full-car/equivalents", json=LECTURE_FULL_CAR).json()
    front = LECTURE_FULL_CAR["front"]
    assert data["half_car"]["front"]["spring_rate_n_per_m"] == 2 * front["spring_rate_n_per_m"]  # type: ignore[index]
    assert set(data["corners"]) == {"front_left", "front_right", "rear_left", "rear_right"}


@pytest.mark.parametrize("inputs", ["in_phase", "anti_phase"])
def test_frequency_response_is_the_cores_and_has_a_csv(client: TestClient, inputs: str) -> None:
    body = {
        "vehicle": LECTURE_FULL_CAR,
        "speed_m_s": 20.0,
        "inputs": inputs,
        "seat_x_m": 0.3,
        "seat_y_m": 0.4,
        "f_min_hz": 0.2,
        "f_max_hz": 25.0,
        "points": 60,
    }
    data = client.post("/api/v1/full-car/frequency-response", json=body).json()
    core = full_car_response(_core(), 20.0, np.array(data["frequency_hz"]), inputs, (0.3, 0.4))  # type: ignore[arg-type]
    np.testing.assert_allclose(data["roll_rad_per_m"], np.abs(core.roll), rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose(
        data["rear_right_dynamic_tire_load_n_per_m"], np.abs(core.dynamic_tire_load[3]), rtol=1e-12
    )
    csv = client.post(
        "/api/v1/full-car/frequency-response", json=body, headers={"Accept": "text/csv"}
    ).text
    assert csv.splitlines()[0].startswith("frequency_hz,bounce_transmissibility")
    assert len(csv.splitlines()) == 61


@pytest.mark.parametrize(
    ("change", "field", "words"),
    [
        ({"front_track_m": 0.0}, "body.front_track_m", "must be > 0 m"),
        ({"roll_radius_of_gyration_m": 0.0}, "body.roll_radius_of_gyration_m", "must be > 0 m"),
        (
            {"rear": {**LECTURE_FULL_CAR["rear"], "anti_roll_bar_rate_n_m_per_rad": -5.0}},  # type: ignore[dict-item]
            "body.rear.anti_roll_bar_rate_n_m_per_rad",
            "must be ≥ 0 N·m/rad",
        ),
    ],
)
def test_bad_input_names_the_field_its_unit_and_bound(
    client: TestClient, change: dict[str, object], field: str, words: str
) -> None:
    response = client.post("/api/v1/full-car/modes", json={**LECTURE_FULL_CAR, **change})
    assert response.status_code == 422
    assert response.json()["message"].startswith(f"{field}: {words}")


def test_operation_ids(client: TestClient) -> None:
    paths = client.get("/api/v1/openapi.json").json()["paths"]
    ids = {
        op["operationId"]
        for p, ops in paths.items()
        if p.startswith("/api/v1/full-car")
        for op in ops.values()
    }
    assert ids == {
        "full_car_modes",
        "full_car_equivalents",
        "full_car_frequency_response",
        "full_car_random_response",
        "full_car_simulate",
    }


def test_random_response_is_the_cores(client: TestClient) -> None:
    """The answer is the core's (itself checked against the half car and brute force)."""
    from olley.physics.full_car import full_car_random_response
    from olley.physics.road_psd import iso8608_psd

    body = {
        "vehicle": LECTURE_FULL_CAR,
        "road": {"kind": "iso8608", "road_class": "D"},
        "speed_m_s": 15.0,
        "coherence": "isotropic",
        "seat_x_m": 0.2,
        "seat_y_m": 0.35,
    }
    data = client.post("/api/v1/full-car/random-response", json=body).json()
    core = full_car_random_response(_core(), iso8608_psd("D"), 15.0, "isotropic", (0.2, 0.35))
    assert data["roll_acceleration_rms_rad_s2"] == pytest.approx(
        core.roll_acceleration_rms_rad_s2, rel=1e-12
    )
    assert data["dynamic_tire_load_rms_n"]["rear_left"] == pytest.approx(
        core.dynamic_tire_load_rms_n[2], rel=1e-12
    )
    assert data["comfort"]


def test_the_isotropic_model_on_another_road_is_a_422_naming_coherence(client: TestClient) -> None:
    body = {
        "vehicle": LECTURE_FULL_CAR,
        "speed_m_s": 15.0,
        "coherence": "isotropic",
        "road": {"kind": "power_law", "g_m3": 1e-6, "n0_cycles_per_m": 1.0, "p1": 2.5},
    }
    response = client.post("/api/v1/full-car/random-response", json=body)
    assert response.status_code == 422
    assert response.json()["message"].startswith("body.coherence:")
    body["coherence"] = "independent"
    assert client.post("/api/v1/full-car/random-response", json=body).status_code == 200


def test_simulate_is_the_cores_with_csv_and_caps(client: TestClient) -> None:
    """A left-only bump: the answer is the core's (itself checked against solve_ivp and the half
    car), fits its schema, has a CSV of the per-sample columns, and the sample cap is a 422."""
    from olley.physics.roads import CosineBump
    from olley.physics.simulation import simulate_full_car
    from olley_shared.schemas.full_car import FullCarSimulationResponse

    body = {
        "vehicle": LECTURE_FULL_CAR,
        "tracks": "left",
        "speed_m_s": 10.0,
        "duration_s": 1.5,
        "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 2.0},
    }
    data = client.post("/api/v1/full-car/simulate", json=body).json()
    FullCarSimulationResponse.model_validate(data)
    core = simulate_full_car(_core(), CosineBump(0.05, 0.5, 2.0), 10.0, 1.5, "left")
    np.testing.assert_allclose(data["roll_rad"], core.signals["roll_rad"], rtol=1e-12, atol=1e-300)
    assert data["extremes"]["roll_rad"]["maximum"] == pytest.approx(
        core.extremes["roll_rad"].maximum
    )
    lines = client.post(
        "/api/v1/full-car/simulate", json=body, headers={"Accept": "text/csv"}
    ).text.splitlines()
    assert lines[0].split(",")[:7] == [
        "time_s",
        "front_distance_m",
        "road_front_m",
        "road_rear_m",
        "bounce_m",
        "pitch_rad",
        "roll_rad",
    ]
    assert len(lines) == 1 + len(data["time_s"])
    over = client.post(
        "/api/v1/full-car/simulate", json={**body, "duration_s": 100.0, "time_step_s": 0.001}
    )
    assert over.status_code == 422 and over.json()["message"].startswith("body.duration_s:")


def test_typical_presets_carry_a_full_car_whose_roll_mode_is_their_roll_frequency(
    client: TestClient,
) -> None:
    """Each typical preset's full car has the half car's axles per wheel, bars ≥ 0 and a roll
    mode (from /full-car/modes) at the preset's roll_frequency_hz (rounded to 0.01 Hz); the
    lecture's examples, without roll data, have none."""
    presets = client.get("/api/v1/presets").json()["presets"]
    for item in presets:
        full = item["full_car"]
        if item["key"].startswith("lecture"):
            assert full is None
            continue
        assert (
            full["front"]["spring_rate_n_per_m"]
            == item["half_car"]["front"]["spring_rate_n_per_m"] / 2
        )
        assert full["rear"]["anti_roll_bar_rate_n_m_per_rad"] >= 0.0
        modes = client.post("/api/v1/full-car/modes", json=full).json()
        assert modes["roll_frequency_hz"] == pytest.approx(item["roll_frequency_hz"], abs=0.005)
        assert "Gillespie" in item["sources"]["full_car.front.anti_roll_bar_rate_n_m_per_rad"]


def test_a_road_per_track_and_its_refusals(client: TestClient) -> None:
    """A bump left and a pothole right: the core's answer (itself checked against solve_ivp);
    a right_road with tracks "left", or with a sampled road, is a 422 that says why."""
    from olley.physics.roads import CosineBump, Pothole
    from olley.physics.simulation import simulate_full_car

    body = {
        "vehicle": LECTURE_FULL_CAR,
        "speed_m_s": 10.0,
        "duration_s": 1.5,
        "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 2.0},
        "right_road": {"kind": "pothole", "depth_m": 0.04, "length_m": 0.8, "start_m": 3.0},
    }
    data = client.post("/api/v1/full-car/simulate", json=body).json()
    core = simulate_full_car(
        _core(), CosineBump(0.05, 0.5, 2.0), 10.0, 1.5, right_road=Pothole(0.04, 0.8, 3.0)
    )
    np.testing.assert_allclose(data["roll_rad"], core.signals["roll_rad"], rtol=1e-12, atol=1e-300)
    left = client.post("/api/v1/full-car/simulate", json={**body, "tracks": "left"})
    assert left.status_code == 422 and 'tracks "both"' in left.json()["message"]
    sampled = {**body, "right_road": {"kind": "random", "road_class": "C", "seed": 1}}
    refused = client.post("/api/v1/full-car/simulate", json=sampled)
    assert refused.status_code == 422 and "must be analytic" in refused.json()["message"]


def test_nonlinear_axles_simulate_the_full_car_with_each_corners_fields(
    client: TestClient,
) -> None:
    """A front block on the sedan's full car: every corner's fields filled, the left-only
    pothole flies the front left wheel and not the front right; the core's answer for the same
    car; without a block the fields are null."""
    import numpy as np
    from olley.api.services import convert
    from olley.physics.nonlinear import BumpStop, Nonlinear
    from olley.physics.nonlinear.full_car import simulate_full_car_nonlinear
    from olley.physics.roads import Pothole
    from olley_shared.schemas.full_car import FullCarVehicle

    presets = client.get("/api/v1/presets").json()["presets"]
    car = next(p for p in presets if p["key"] == "sedan")["full_car"]
    vehicle = {**car, "front": {**car["front"], "nonlinear": {
        "bump_stop": {"gap_m": 0.02, "rate_n_per_m": 2e5}}}}  # fmt: skip
    road = {"kind": "pothole", "depth_m": 0.1, "length_m": 0.8, "start_m": 3.0}
    body = {"vehicle": vehicle, "road": road, "tracks": "left", "speed_m_s": 15.0,
            "duration_s": 1.5, "time_step_s": 0.001}  # fmt: skip
    answer = client.post("/api/v1/full-car/simulate", json=body).json()
    assert answer["sub_steps"] >= 1
    assert answer["front_left_airborne_time_s"] > 0 == answer["front_right_airborne_time_s"]
    assert answer["lift_off_time_s"]["front_left"] is not None
    core, corners = simulate_full_car_nonlinear(
        convert.full_car(FullCarVehicle.model_validate(car)), Pothole(0.1, 0.8, 3.0), 15.0, 1.5,
        "left", 0.001, front=Nonlinear(bump_stop=BumpStop(0.02, 2e5)),
    )  # fmt: skip
    np.testing.assert_array_equal(answer["roll_rad"], core.signals["roll_rad"])
    assert answer["rear_left_damper_energy_j"] == corners["rear_left"].readouts.damper_energy_j
    linear = client.post("/api/v1/full-car/simulate", json={**body, "vehicle": car}).json()
    assert linear["sub_steps"] == 0 and linear["front_left_damper_force_n"] is None
