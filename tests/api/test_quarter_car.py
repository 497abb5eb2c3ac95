"""``/api/v1/quarter-car/...`` against the lecture's worked example and the core itself."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest
from olley.physics.grid import frequency_grid
from olley.physics.quarter_car import QuarterCar, quarter_car_response
from olley_shared.schemas.quarter_car import (
    LECTURE_QUARTER_CAR,
    QuarterCarFrequencyResponse,
    QuarterCarModesResponse,
    QuarterCarParameterStudyResponse,
)

from tests.api.conftest import TestClient, post_ok

DAMPED = {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 7580.0, "tire_damping_n_s_per_m": 50.0}
CURVES = (
    "body_transmissibility",
    "wheel_transmissibility",
    "suspension_travel_m_per_m",
    "tire_deflection_m_per_m",
    "body_acceleration_m_s2_per_m",
)
OLD_NAMES = ("suspension_travel", "tire_deflection", "body_acceleration")  # deprecated aliases


def test_modes_reproduce_the_lecture(client: TestClient) -> None:
    data = QuarterCarModesResponse.model_validate(
        post_ok(client, "/api/v1/quarter-car/modes", LECTURE_QUARTER_CAR)
    )
    # Lecture worked example (1814/181 kg, 88/704 kN/m): exact 1.0442 Hz and 10.534 Hz,
    # approximate 1.0451 Hz and 10.528 Hz. The lecture prints 4-5 digits: rtol 5e-4.
    np.testing.assert_allclose(
        [data.body_frequency_hz, data.wheel_hop_frequency_hz],
        [1.0442, 10.534],
        rtol=5e-4,
    )
    np.testing.assert_allclose(
        [data.body_frequency_approx_hz, data.wheel_hop_frequency_approx_hz],
        [1.0451, 10.528],
        rtol=5e-4,
    )
    # Undamped: the damped modes are the exact frequencies with zero damping ratio.
    assert [m.damping_ratio for m in data.modes] == [0.0, 0.0]
    np.testing.assert_allclose(
        [m.natural_frequency_hz for m in data.modes],
        [data.body_frequency_hz, data.wheel_hop_frequency_hz],
        rtol=1e-9,
    )


def test_damped_modes_body_first(client: TestClient) -> None:
    data = post_ok(client, "/api/v1/quarter-car/modes", DAMPED)
    body, wheel = data["modes"]
    assert body["natural_frequency_hz"] < wheel["natural_frequency_hz"]
    assert 0.0 < body["damping_ratio"] < 1.0


@pytest.mark.parametrize("spacing", ["log", "linear"])
def test_frequency_response_matches_the_core(client: TestClient, spacing: str) -> None:
    request = {"vehicle": DAMPED, "f_min_hz": 0.3, "f_max_hz": 25.0, "points": 57}
    data = QuarterCarFrequencyResponse.model_validate(
        post_ok(client, "/api/v1/quarter-car/frequency-response", {**request, "spacing": spacing})
    )
    grid = frequency_grid(0.3, 25.0, 57, spacing)  # type: ignore[arg-type]
    # The returned grid is exactly the requested one, end points included.
    assert data.frequency_hz == grid.tolist()
    assert data.frequency_hz[0] == 0.3 and data.frequency_hz[-1] == 25.0
    core = quarter_car_response(QuarterCar(**DAMPED), grid)
    # Same numbers as the core (JSON round-trips float64 exactly): rtol 1e-12.
    for name, phase, values in (
        ("body_transmissibility", "body_transmissibility", core.body),
        ("wheel_transmissibility", "wheel_transmissibility", core.wheel),
        ("suspension_travel_m_per_m", "suspension_travel", core.suspension_travel),
        ("tire_deflection_m_per_m", "tire_deflection", core.tire_deflection),
        ("body_acceleration_m_s2_per_m", "body_acceleration", core.body_acceleration),
    ):
        np.testing.assert_allclose(getattr(data, name), np.abs(values), rtol=1e-12)
        np.testing.assert_allclose(
            getattr(data, f"{phase}_phase_deg"), np.degrees(np.unwrap(np.angle(values))), atol=1e-9
        )
    np.testing.assert_allclose(
        data.dynamic_tire_load_n_per_m, np.abs(core.dynamic_tire_load), rtol=1e-12
    )


def test_low_frequency_transmissibility_tends_to_one(client: TestClient) -> None:
    # Closed form: as ω -> 0 the body follows the road, |Z1/Z0| -> 1 and the travel -> 0.
    data = post_ok(
        client,
        "/api/v1/quarter-car/frequency-response",
        {"vehicle": DAMPED, "f_min_hz": 1e-4, "f_max_hz": 1e-3, "points": 2},
    )
    np.testing.assert_allclose(data["body_transmissibility"][0], 1.0, rtol=1e-6)
    assert data["suspension_travel"][0] < 1e-6


def test_frequency_response_csv(client: TestClient) -> None:
    response = client.post(
        "/api/v1/quarter-car/frequency-response",
        json={"vehicle": DAMPED, "points": 11},
        headers={"accept": "text/csv"},
    )
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(response.text)))
    assert len(rows) == 11
    header = response.text.splitlines()[0].split(",")
    assert header[0] == "frequency_hz"
    assert {*CURVES, "dynamic_tire_load_n_per_m", "dynamic_tire_load_phase_deg"} <= set(header)
    assert not set(OLD_NAMES) & set(header)  # CSV headers carry the unit-bearing names only
    json_data = post_ok(
        client, "/api/v1/quarter-car/frequency-response", {"vehicle": DAMPED, "points": 11}
    )
    for old, new in zip(OLD_NAMES, CURVES[2:], strict=True):  # JSON keeps the old names
        assert json_data[old] == json_data[new]
    np.testing.assert_array_equal(
        [float(r["body_transmissibility"]) for r in rows], json_data["body_transmissibility"]
    )


def test_json_is_preferred_unless_csv_ranks_first(client: TestClient) -> None:
    body = {"vehicle": DAMPED, "points": 3}
    for accept, expected in (
        ("*/*", "application/json"),
        ("application/json, text/csv;q=0.5", "application/json"),
        ("application/json;q=0.5, text/csv", "text/csv"),
    ):
        response = client.post(
            "/api/v1/quarter-car/frequency-response", json=body, headers={"accept": accept}
        )
        assert response.headers["content-type"].startswith(expected), accept


@pytest.mark.parametrize(
    ("parameter", "values"),
    [
        ("unsprung_mass_kg", [90.5, 181.0, 362.0]),
        ("spring_rate_n_per_m", [44_000.0, 88_000.0]),
        ("damping_n_s_per_m", [0.0, 3000.0, 7580.0]),
    ],
)
def test_parameter_study(client: TestClient, parameter: str, values: list[float]) -> None:
    request = {"vehicle": DAMPED, "parameter": parameter, "values": values, "points": 20}
    data = QuarterCarParameterStudyResponse.model_validate(
        post_ok(client, "/api/v1/quarter-car/parameter-study", request)
    )
    assert data.values == values and [r.value for r in data.responses] == values
    grid = frequency_grid(0.1, 30.0, 20)
    for value, item in zip(values, data.responses, strict=True):
        core = quarter_car_response(QuarterCar(**{**DAMPED, parameter: value}), grid)
        np.testing.assert_allclose(item.body_transmissibility, np.abs(core.body), rtol=1e-12)
        assert item.frequency_hz == data.frequency_hz == grid.tolist()


def test_parameter_study_csv_long_format(client: TestClient) -> None:
    request = {
        "vehicle": DAMPED,
        "parameter": "unsprung_mass_kg",
        "values": [90.5, 181.0],
        "points": 5,
    }
    response = client.post(
        "/api/v1/quarter-car/parameter-study", json=request, headers={"accept": "text/csv"}
    )
    assert response.status_code == 200
    rows = list(csv.DictReader(io.StringIO(response.text)))
    assert len(rows) == 10
    assert [r["value_index"] for r in rows] == ["0"] * 5 + ["1"] * 5
    assert [float(r["value"]) for r in rows] == [90.5] * 5 + [181.0] * 5
    assert response.text.splitlines()[0].startswith("value_index,value,frequency_hz,")


def test_extreme_but_valid_values_are_finite(client: TestClient) -> None:
    # 1 g on 1 GN/m springs: ω ≈ 1e6 rad/s, still a finite answer.
    tiny = {
        "sprung_mass_kg": 1e-3,
        "unsprung_mass_kg": 1e-3,
        "spring_rate_n_per_m": 1e9,
        "tire_rate_n_per_m": 1e9,
        "damping_n_s_per_m": 1e9,
        "tire_damping_n_s_per_m": 1e9,
    }
    post_ok(client, "/api/v1/quarter-car/modes", tiny)
    data = post_ok(
        client,
        "/api/v1/quarter-car/frequency-response",
        {"vehicle": tiny, "f_min_hz": 1e-3, "f_max_hz": 1e5, "points": 10_000},
    )
    assert all(np.isfinite(data["body_acceleration"]))
    heavy = {**tiny, "sprung_mass_kg": 1e6, "unsprung_mass_kg": 1e6, "spring_rate_n_per_m": 1e-3}
    post_ok(client, "/api/v1/quarter-car/modes", heavy)
