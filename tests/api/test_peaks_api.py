"""Every frequency-response answer carries ``peaks``: for each magnitude curve its maxima,
refined on the model, the same whatever ``points`` (to 1e-9), each one a maximum of the model
that scipy's Brent search confirms (half car), and no higher than the curve allows."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from olley.api.services import convert
from olley.physics.half_car import half_car_response
from olley_shared.schemas.half_car import LECTURE_HALF_CAR, HalfCarVehicle
from olley_shared.vocabulary import RENAMED_FIELDS
from scipy.optimize import minimize_scalar

from tests.api.conftest import TestClient, post_ok

OPERATIONS: dict[str, dict[str, Any]] = {
    "/api/v1/quarter-car/frequency-response": {"preset": "sedan"},
    "/api/v1/half-car/frequency-response": {"preset": "sedan", "speed_m_s": 20.0},
    "/api/v1/full-car/frequency-response": {"preset": "sedan", "speed_m_s": 20.0},
    "/api/v1/wheelbase-filter": {"wheelbase_m": 2.7, "speed_m_s": 20.0},
}


def _magnitude_curves(answer: dict[str, Any]) -> set[str]:
    """The answer's magnitude curves: the lists as long as the grid, but the grid itself, the
    phases, the wavelengths and the deprecated old names."""
    n = len(answer["frequency_hz"])
    return {
        name
        for name, value in answer.items()
        if isinstance(value, list)
        and len(value) == n
        and name not in {"frequency_hz", "wavelength_m", *RENAMED_FIELDS}
        and not name.endswith("_deg")
    }


@pytest.mark.parametrize("path", sorted(OPERATIONS))
def test_every_magnitude_curve_has_its_peaks_whatever_the_points(
    client: TestClient, path: str
) -> None:
    coarse = post_ok(client, path, {**OPERATIONS[path], "points": 20})
    fine = post_ok(client, path, {**OPERATIONS[path], "points": 2000})
    assert set(coarse["peaks"]) == _magnitude_curves(coarse)
    for name, peaks in fine["peaks"].items():
        assert len(coarse["peaks"][name]) == len(peaks), name
        for a, b in zip(coarse["peaks"][name], peaks, strict=True):
            assert a["frequency_hz"] == pytest.approx(b["frequency_hz"], rel=1e-7), name
            assert a["value"] == pytest.approx(b["value"], rel=1e-9), name
        # No sample of the 2000-point curve lies above its highest peak (by more than rounding),
        # unless the curve is highest at an end of the range.
        curve = np.asarray(fine[name])
        if peaks and np.argmax(curve) not in (0, curve.size - 1):
            assert max(p["value"] for p in peaks) >= curve.max() * (1 - 1e-12), name


def test_the_half_cars_peaks_are_brents_maxima_of_the_model(client: TestClient) -> None:
    car = convert.half_car(HalfCarVehicle.model_validate(LECTURE_HALF_CAR))
    answer = post_ok(
        client,
        "/api/v1/half-car/frequency-response",
        {"vehicle": LECTURE_HALF_CAR, "speed_m_s": 15.0, "seat_position_m": 0.3},
    )
    for name, attribute in (
        ("bounce_transmissibility", "bounce"),
        ("seat_acceleration_m_s2_per_m", "seat_acceleration"),
        ("rear_suspension_travel_m_per_m", "rear_suspension_travel"),
    ):
        assert answer["peaks"][name], name
        for peak in answer["peaks"][name]:
            f0 = peak["frequency_hz"]

            def minus(f: float, attribute: str = attribute) -> float:
                r = half_car_response(car, 15.0, np.array([f]), 0.3)
                return -float(abs(getattr(r, attribute)[0]))

            best = minimize_scalar(minus, bracket=(0.995 * f0, f0, 1.005 * f0), tol=1e-12)
            assert f0 == pytest.approx(best.x, rel=1e-6), name
            assert peak["value"] == pytest.approx(-best.fun, rel=1e-10), name


def test_a_parameter_studys_every_response_has_peaks(client: TestClient) -> None:
    body = {
        "vehicle": {
            "sprung_mass_kg": 400.0,
            "unsprung_mass_kg": 40.0,
            "spring_rate_n_per_m": 25_000.0,
            "tire_rate_n_per_m": 200_000.0,
            "damping_n_s_per_m": 1_500.0,
        },
        "parameter": "damping_n_s_per_m",
        "values": [1000.0, 3000.0],
    }
    study = post_ok(client, "/api/v1/quarter-car/parameter-study", body)
    for value, item in zip(body["values"], study["responses"], strict=True):
        single = post_ok(
            client,
            "/api/v1/quarter-car/frequency-response",
            {"vehicle": {**body["vehicle"], "damping_n_s_per_m": value}},
        )
        assert item["peaks"] == single["peaks"]
    # More damping lowers the body's resonance peak.
    low, high = (item["peaks"]["body_transmissibility"][0]["value"] for item in study["responses"])
    assert high < low
