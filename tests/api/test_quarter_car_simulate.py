"""``POST /api/v1/quarter-car/simulate`` and ``/monte-carlo``: the linear car against the
closed-form steady state of a sine road, the nonlinear car and the Monte Carlo as the core
computes them, a damper preset as its table, the CSV, and a 422 naming the field for every bad
corner or run."""

from __future__ import annotations

import csv
import io
import math
from typing import Any

import numpy as np
import pytest
from olley.physics.nonlinear import BumpStop, Nonlinear, ReboundStop, TableDamper
from olley.physics.nonlinear.quarter_car import simulate_quarter_car
from olley.physics.quarter_car import QuarterCar
from olley.physics.roads import Pothole

from tests.api.conftest import TestClient, post_ok

PATH = "/api/v1/quarter-car/simulate"
CAR = {
    "sprung_mass_kg": 400.0,
    "unsprung_mass_kg": 40.0,
    "spring_rate_n_per_m": 25_000.0,
    "tire_rate_n_per_m": 200_000.0,
    "damping_n_s_per_m": 1500.0,
}
POTHOLE = {"kind": "pothole", "depth_m": 0.08, "length_m": 0.6, "start_m": 2.0}
CORNER = {
    "motion_ratio": 1.3,
    "damper": {
        "kind": "table",
        "velocity_m_s": [-1.0, -0.1, 0.0, 0.1, 1.0],
        "force_n": [-900.0, -250.0, 0.0, 500.0, 1800.0],
    },
    "bump_stop": {"gap_m": 0.03, "rate_n_per_m": 2e5, "cubic_rate_n_per_m3": 5e7},
    "rebound_stop": {"gap_m": 0.04, "rate_n_per_m": 1e5},
}


def test_the_linear_car_on_a_sine_reaches_the_closed_form_steady_state(
    client: TestClient,
) -> None:
    # |Z1/Z0| of the two equations of motion, written here; transients gone after 8 s.
    speed, wavelength, amplitude = 10.0, 8.0, 0.01
    answer = post_ok(
        client,
        PATH,
        {
            "vehicle": CAR,
            "road": {"kind": "sine", "amplitude_m": amplitude, "wavelength_m": wavelength},
            "speed_m_s": speed,
            "duration_s": 12.0,
            "time_step_s": 0.002,
        },
    )
    assert answer["sub_steps"] == 0  # the exact linear engine
    w = 2 * math.pi * speed / wavelength
    k = CAR["spring_rate_n_per_m"] + 1j * w * CAR["damping_n_s_per_m"]
    kt, ms, mu = CAR["tire_rate_n_per_m"], CAR["sprung_mass_kg"], CAR["unsprung_mass_kg"]
    gain = abs(kt * k / ((k - ms * w**2) * (k + kt - mu * w**2) - k**2))
    t, body = np.asarray(answer["time_s"]), np.asarray(answer["body_m"])
    late = t >= 8.0
    assert np.max(np.abs(body[late])) == pytest.approx(gain * amplitude, rel=1e-3)
    accel = np.asarray(answer["body_acceleration_m_s2"])[late]
    assert np.max(np.abs(accel)) == pytest.approx(w**2 * gain * amplitude, rel=1e-3)
    assert math.isclose(sum(answer["damper_velocity_histogram"]["time_fraction"]), 1.0)


def test_the_nonlinear_car_is_the_cores(client: TestClient) -> None:
    answer = post_ok(
        client,
        PATH,
        {"vehicle": {**CAR, "nonlinear": CORNER}, "road": POTHOLE, "speed_m_s": 12.0,
         "duration_s": 1.5},
    )  # fmt: skip
    corner = Nonlinear(
        motion_ratio=1.3,
        damper=TableDamper((-1.0, -0.1, 0.0, 0.1, 1.0), (-900.0, -250.0, 0.0, 500.0, 1800.0)),
        bump_stop=BumpStop(0.03, 2e5, 5e7),
        rebound_stop=ReboundStop(0.04, 1e5),
    )
    run = simulate_quarter_car(
        QuarterCar(**CAR), Pothole(0.08, 0.6, 2.0), 12.0, 1.5, nonlinear=corner
    )
    for name, values in run.signals.items():
        np.testing.assert_array_equal(answer[name], values)
    assert answer["airborne_time_s"] == run.airborne_time_s > 0
    assert answer["bump_stop_contact_time_s"] == run.bump_stop_contact_time_s > 0
    assert answer["damper_energy_j"] == run.damper_energy_j > 0
    assert answer["in_contact"] == run.in_contact.tolist()
    assert set(answer["extremes"]) == set(run.signals)


def test_a_damper_preset_is_its_table(client: TestClient) -> None:
    presets = client.get("/api/v1/presets").json()["dampers"]
    hmmwv = next(d for d in presets if d["key"] == "hmmwv-front-shock")
    assert hmmwv["damper"]["force_n"] == [-3931.01, -1965.51, 0.0, 20022.8, 40045.7]
    body: dict[str, Any] = {"road": POTHOLE, "speed_m_s": 12.0, "duration_s": 1.0}
    heavy = {**CAR, "sprung_mass_kg": 600.0, "unsprung_mass_kg": 80.0}
    by_key = post_ok(
        client, PATH, {**body, "vehicle": {**heavy, "nonlinear": {
            "motion_ratio": 0.6, "damper": {"kind": "preset", "key": "hmmwv-front-shock"}}}},
    )  # fmt: skip
    by_table = post_ok(
        client, PATH, {**body, "vehicle": {**heavy, "nonlinear": {
            "motion_ratio": 0.6, "damper": hmmwv["damper"]}}},
    )  # fmt: skip
    assert by_key == by_table


def test_the_csv_has_one_row_per_sample(client: TestClient) -> None:
    body = {"vehicle": {**CAR, "nonlinear": CORNER}, "road": POTHOLE, "speed_m_s": 12.0,
            "duration_s": 0.5}  # fmt: skip
    response = client.post(PATH, json=body, headers={"accept": "text/csv"})
    assert response.status_code == 200
    rows = list(csv.DictReader(io.StringIO(response.text)))
    assert len(rows) == 501
    assert {"time_s", "damper_force_n", "bump_stop_force_n", "in_contact"} <= set(rows[0])


@pytest.mark.parametrize(
    ("corner", "where"),
    [
        ({"damper": {"kind": "table", "velocity_m_s": [-1, 0, 1], "force_n": [1, 0, 2]}},
         "body.vehicle.nonlinear.damper.table"),
        ({"damper": {"kind": "table", "velocity_m_s": [-1, 0, 1], "force_n": [-1, 0]}},
         "body.vehicle.nonlinear.damper.table"),
        ({"damper": {"kind": "table", "velocity_m_s": [-1, 1], "force_n": [-1, 1]}},
         "body.vehicle.nonlinear.damper.table"),
        ({"motion_ratio": 0.0}, "body.vehicle.nonlinear.motion_ratio"),
        ({"motion_ratio": 3.5}, "body.vehicle.nonlinear.motion_ratio"),
        ({"bump_stop": {"gap_m": -0.01, "rate_n_per_m": 1e5}},
         "body.vehicle.nonlinear.bump_stop.gap_m"),
        ({"damper": {"kind": "preset", "key": "no-such-damper"}},
         "body.vehicle.nonlinear.damper.key"),
        ({"rebound_stop": {"gap_m": 0.01, "rate_n_per_m": 1e5, "spare": 1}},
         "body.vehicle.nonlinear.rebound_stop.spare"),
    ],
)  # fmt: skip
def test_a_bad_corner_gets_a_422_naming_the_field(
    client: TestClient, corner: dict[str, Any], where: str
) -> None:
    body = {"vehicle": {**CAR, "nonlinear": corner}, "road": POTHOLE, "speed_m_s": 12.0,
            "duration_s": 0.5}  # fmt: skip
    response = client.post(PATH, json=body)
    assert response.status_code == 422, response.text
    assert response.json()["message"].startswith(where), response.json()["message"]


MONTE_CARLO = "/api/v1/quarter-car/monte-carlo"


def test_monte_carlo_is_the_cores_and_the_same_seed_the_same_answer(client: TestClient) -> None:
    from olley.physics.nonlinear.monte_carlo import quarter_car_monte_carlo
    from olley.physics.road_psd import iso8608_psd

    body = {"vehicle": {**CAR, "nonlinear": CORNER}, "road": {"kind": "iso8608", "road_class": "E"},
            "speed_m_s": 20.0, "realizations": 3, "length_m": 200.0, "seed": 5}  # fmt: skip
    first, again = post_ok(client, MONTE_CARLO, body), post_ok(client, MONTE_CARLO, body)
    assert first == again and first["method"] == "Monte Carlo: 3 realisations"
    corner = Nonlinear(
        motion_ratio=1.3,
        damper=TableDamper((-1.0, -0.1, 0.0, 0.1, 1.0), (-900.0, -250.0, 0.0, 500.0, 1800.0)),
        bump_stop=BumpStop(0.03, 2e5, 5e7),
        rebound_stop=ReboundStop(0.04, 1e5),
    )
    core = quarter_car_monte_carlo(
        QuarterCar(**CAR), iso8608_psd("E"), 20.0, (0.01, 10.0), 3, 200.0, 0.001, 5, corner
    )
    for name, estimate in core.metrics.items():
        assert first["metrics"][name] == {
            "mean": estimate.mean, "ci95_low": estimate.ci95_low, "ci95_high": estimate.ci95_high
        }  # fmt: skip
    assert first["seeds"] == list(core.seeds)


@pytest.mark.parametrize(
    ("change", "where"),
    [
        ({"realizations": 0}, "body.realizations"),
        ({"realizations": 1000, "length_m": 1e5}, "body"),
        ({"n_max_cycles_per_m": 0.001}, "body"),
        ({"time_step_s": 0.1}, "body.time_step_s"),
    ],
)
def test_a_bad_monte_carlo_gets_a_422(
    client: TestClient, change: dict[str, Any], where: str
) -> None:
    body = {"vehicle": CAR, "road": {"kind": "iso8608", "road_class": "C"}, "speed_m_s": 20.0,
            **change}  # fmt: skip
    response = client.post(MONTE_CARLO, json=body)
    assert response.status_code == 422, response.text
    assert response.json()["message"].startswith(where)


def test_a_corner_too_stiff_for_its_masses_is_refused_not_run(client: TestClient) -> None:
    # 1 g masses on 1 GN/m stops need some 27 000 RK4 steps per millisecond: a 422 at once,
    # not minutes of stepping nor gigabytes of road.
    body = {
        "vehicle": {"sprung_mass_kg": 1e-3, "unsprung_mass_kg": 1e-3, "spring_rate_n_per_m": 1e10,
                    "tire_rate_n_per_m": 1e10, "nonlinear": {"motion_ratio": 3.0, "bump_stop": {
                        "gap_m": 0.0, "rate_n_per_m": 1e9, "cubic_rate_n_per_m3": 1e13}}},
        "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5},
        "speed_m_s": 10.0,
        "duration_s": 19.0,
    }  # fmt: skip
    response = client.post(PATH, json=body)
    assert response.status_code == 422
    assert "too stiff" in response.json()["message"]
    body["realizations"], body["length_m"] = 2, 100.0
    for key in ("duration_s",):
        body.pop(key)
    body["road"] = {"kind": "iso8608", "road_class": "C"}
    response = client.post(MONTE_CARLO, json=body)
    assert response.status_code == 422 and "too stiff" in response.json()["message"]
