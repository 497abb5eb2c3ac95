"""``POST /api/v1/half-car/report``: each section equals its single endpoint's answer
for the same input, section by section; sections pick the parts; refusals are per section."""

from __future__ import annotations

import json
from typing import Any

import pytest
from olley.api.config import Settings
from olley.api.main import create_app
from olley.api.services import report as r
from olley_shared.schemas.full_car import LECTURE_FULL_CAR
from olley_shared.schemas.half_car import LECTURE_HALF_CAR, HalfCarEquivalentsResponse
from olley_shared.schemas.quarter_car import QuarterCarModesResponse
from olley_shared.schemas.report import (
    HALF_CAR_SECTIONS,
    REPORT_SECTIONS,
    SECTION_FIELDS,
    SECTION_INPUTS,
    HalfCarReportRequest,
    ReportFullCar,
)

from tests.api.conftest import TestClient, post_ok, strict_json

REPORT = "/api/v1/half-car/report"
DAMPED = {
    **LECTURE_HALF_CAR,
    "front": {**LECTURE_HALF_CAR["front"], "tire_damping_n_s_per_m": 120.0},  # type: ignore[dict-item]
}
BODY: dict[str, Any] = {
    "vehicle": DAMPED,
    "speed_m_s": 17.0,
    "seat_position_m": 0.4,
    "roll_frequency_hz": 1.05,
    "road": {"kind": "step", "height_m": 0.03, "start_m": 4.0},
    "simulation": {"duration_s": 2.5, "time_step_s": 0.01},
    "psd": {"kind": "power_law", "g_m3": 2e-5, "n0_cycles_per_m": 0.1, "p1": 2.3},
    "random": {"points": 300},
    "study": {"parameter": "spring_rate_n_per_m", "axle": "rear", "points": 120},
    "tire": {
        "rolling_radius_m": 0.31,
        "imbalance_kg_m": 0.003,
        "radial_runout_m": 0.0004,
        "radial_runout_kind": "loaded",
        "tire_rate_n_per_m": 220_000.0,
    },
    "full_car": {
        "vehicle": LECTURE_FULL_CAR,
        "tracks": "both",
        "right_road": {"kind": "bump", "height_m": 0.04, "length_m": 0.4, "start_m": 3.0},
        "coherence": "independent",  # (the isotropic model takes ISO 8608 roads only)
        "seat_y_m": 0.35,
    },
    "f_min_hz": 0.2,
    "f_max_hz": 25.0,
    "points": 150,
    "spacing": "log",
}


def _json(model: Any) -> Any:
    return json.loads(model.model_dump_json())


def _single(client: TestClient, path: str, request: Any) -> Any:
    return post_ok(client, f"/api/v1{path}", _json(request))


@pytest.fixture(scope="module")
def report(client: TestClient) -> dict[str, Any]:
    return post_ok(client, REPORT, BODY)


def test_every_section_is_its_single_endpoints_answer(
    client: TestClient, report: dict[str, Any]
) -> None:
    # The single endpoints asked the questions that the report's input implies (the builders of
    # olley.api.services.report, e.g. the quarter cars from /half-car/equivalents): the same JSON.
    body = HalfCarReportRequest.model_validate(BODY)
    assert report["refused"] == []
    eq = post_ok(client, "/api/v1/half-car/equivalents", BODY["vehicle"])
    assert report["equivalents"] == eq
    equivalents = HalfCarEquivalentsResponse.model_validate(eq)
    for axle in ("front", "rear"):
        car = r.quarter_car_request(equivalents, axle)
        modes = _single(client, "/quarter-car/modes", car)
        assert report[f"{axle}_quarter_car"] == modes
        assert report[f"{axle}_frequency_response"] == _single(
            client, "/quarter-car/frequency-response", r.frequency_request(body, equivalents, axle)
        )
        assert report[f"{axle}_tire"] == _single(
            client,
            "/tire/nonuniformity",
            r.tire_request(body, QuarterCarModesResponse.model_validate(modes)),
        )
    assert report["pitch_bounce"] == _single(
        client, "/pitch-bounce/modes", r.pitch_bounce_request(body, equivalents)
    )
    assert report["half_car_modes"] == post_ok(client, "/api/v1/half-car/modes", BODY["vehicle"])
    assert report["wheelbase_filter"] == _single(
        client, "/wheelbase-filter", r.wheelbase_request(body)
    )
    assert report["half_car_response"] == _single(
        client, "/half-car/frequency-response", r.half_car_frequency_request(body)
    )
    assert report["simulation"] == _single(client, "/half-car/simulate", r.simulation_request(body))
    assert report["parameter_study"] == _single(
        client, "/quarter-car/parameter-study", r.study_request(body, equivalents)
    )
    assert report["random_response"] == _single(
        client, "/half-car/random-response", r.random_request(body)
    )
    assert report["janeway"] == _single(client, "/comfort/janeway", r.janeway_request())
    assert report["iso2631"] == _single(
        client, "/comfort/iso2631-boundaries", r.iso2631_request(body)
    )
    ride_limit = _single(
        client, "/half-car/random-response", r.random_request(body, ride_limit=True)
    )
    assert report["ride_limiting_speed"] == ride_limit["ride_limiting_speed"]
    assert report["full_car_modes"] == post_ok(client, "/api/v1/full-car/modes", LECTURE_FULL_CAR)
    for inputs in ("in_phase", "anti_phase"):
        assert report[f"full_car_{inputs}"] == _single(
            client, "/full-car/frequency-response", r.full_car_frequency_request(body, inputs)
        )
    assert report["full_car_random_response"] == _single(
        client, "/full-car/random-response", r.full_car_random_request(body)
    )
    assert report["full_car_simulation"] == _single(
        client, "/full-car/simulate", r.full_car_simulation_request(body)
    )


def test_the_builders_ask_what_the_report_says(report: dict[str, Any]) -> None:
    # Not only equal to the endpoints: the questions are the report's own. The rear study
    # varies the rear quarter car's spring around its value (0.5 … 2 ×), the limits sit at the
    # random response's own band centres 1–50 Hz, the tire table at the front axle's modes.
    rear_spring = report["equivalents"]["rear_quarter_car"]["spring_rate_n_per_m"]
    values = [v["value"] for v in report["parameter_study"]["responses"]]
    assert values == pytest.approx([k * rear_spring for k in (0.5, 0.75, 1.0, 1.5, 2.0)])
    centres = report["random_response"]["third_octave"]["centre_hz"]
    assert report["janeway"]["frequency_hz"] == [c for c in centres if 0.99 < c < 51.0]
    speeds = {s["mode_frequency_hz"] for s in report["front_tire"]["critical_speeds"]}
    front = report["front_quarter_car"]["modes"]
    assert speeds == {front[0]["natural_frequency_hz"], front[1]["natural_frequency_hz"]}
    assert report["simulation"]["time_s"][-1] == pytest.approx(2.5)
    assert report["pitch_bounce"]["olley"][3]["passed"] is not None  # roll frequency given
    anti = report["full_car_anti_phase"]
    assert (
        anti["inputs"] == "anti_phase"
        and anti["frequency_hz"] == report["wheelbase_filter"]["frequency_hz"]
    )
    assert max(anti["bounce_transmissibility"]) < 1e-9 < max(anti["roll_rad_per_m"])
    assert report["full_car_simulation"]["time_s"][-1] == pytest.approx(2.5)
    assert max(report["full_car_simulation"]["roll_rad"]) > 0.0  # a bump under the right only


def test_the_full_cars_sections_need_the_full_car(client: TestClient) -> None:
    # Without full_car the default is the half car's sections; a full-car section asked for
    # without it is a 422 that says so.
    half = {k: v for k, v in BODY.items() if k != "full_car"}
    answer = post_ok(client, REPORT, {**half, "sections": ["equivalents"]})
    assert answer["full_car_modes"] is None
    assert HalfCarReportRequest.model_validate(half).sections == list(HALF_CAR_SECTIONS)
    response = client.post(REPORT, json={**half, "sections": ["full_car_modes"]})
    assert response.status_code == 422
    assert 'the "full_car_modes" section needs full_car' in strict_json(response.content)["message"]


def test_sections_pick_the_parts(client: TestClient) -> None:
    answer = post_ok(client, REPORT, {**BODY, "sections": ["pitch_bounce", "simulation"]})
    present = {k for k, v in answer.items() if v not in (None, [])}
    assert present == {"pitch_bounce", "simulation"}
    assert set(REPORT_SECTIONS) >= {"ride_limit", "limits", "tires"}


def test_a_section_the_input_does_not_allow_is_refused_alone(client: TestClient) -> None:
    # An undamped car has no r.m.s. response: the random response and the ride-limiting speed
    # are refused with the API's message naming the damping; the rest is answered.
    undamped = {
        **LECTURE_HALF_CAR,
        "front": {**LECTURE_HALF_CAR["front"], "damping_n_s_per_m": 0.0},  # type: ignore[dict-item]
    }
    answer = post_ok(client, REPORT, {**BODY, "vehicle": undamped})
    refused = {item["section"]: item for item in answer["refused"]}
    assert set(refused) == {"random_response", "ride_limit"}
    assert refused["random_response"]["loc"] == ["body", "vehicle", "front", "damping_n_s_per_m"]
    assert (
        "undamped" in refused["random_response"]["message"]
        or "damping" in (refused["random_response"]["message"])
    )
    assert answer["random_response"] is None and answer["simulation"] is not None


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        ({"road": None}, 'the "simulation" section needs road'),
        ({"study": None}, 'the "parameter_study" section needs study'),
        ({"sections": ["limits", "limits"]}, "lists a section twice"),
        ({"sections": ["modes"]}, "body.sections[0]"),
        ({"simulation": {"duration_s": 500.0, "time_step_s": 0.001}}, "20000 samples"),
    ],
)
def test_bad_reports_are_422_naming_the_field(
    client: TestClient, change: dict[str, Any], fragment: str
) -> None:
    response = client.post(REPORT, json={**BODY, **change})
    assert response.status_code == 422
    assert fragment in strict_json(response.content)["message"]


def test_the_servers_sample_cap_holds_for_reports() -> None:
    with TestClient(create_app(Settings(max_simulation_samples=100))) as small:
        response = small.post(REPORT, json=BODY)
        assert response.status_code == 422
        message = strict_json(response.content)["message"]
        assert "body.simulation.duration_s" in message and "100 samples" in message


def _filled(answer: dict[str, Any]) -> set[str]:
    return {k for k, v in answer.items() if v not in (None, [])}


@pytest.mark.parametrize("section", REPORT_SECTIONS)
def test_each_section_fills_its_fields(client: TestClient, section: str) -> None:
    # SECTION_FIELDS says which answer fields a section fills; a client merges by it.
    answer = post_ok(client, REPORT, {**BODY, "sections": [section]})
    assert _filled(answer) == set(SECTION_FIELDS[section])  # type: ignore[index]


PERTURBED: dict[str, Any] = {
    "vehicle": {**DAMPED, "rear": {**DAMPED["rear"], "spring_rate_n_per_m": 45_000.0}},
    "speed_m_s": 21.0,
    "seat_position_m": -0.3,
    "roll_frequency_hz": 1.4,
    "road": {"kind": "step", "height_m": 0.05, "start_m": 4.0},
    "simulation": {"duration_s": 2.0, "time_step_s": 0.01},
    "psd": {"kind": "power_law", "g_m3": 2e-5, "n0_cycles_per_m": 0.1, "p1": 2.0},
    "random": {"points": 200, "n_max_cycles_per_m": 8.0},
    "limits_exposure_time_h": 2.0,
    "study": {"parameter": "spring_rate_n_per_m", "axle": "front", "points": 120},
    "tire": {**BODY["tire"], "rolling_radius_m": 0.3},
    "full_car.vehicle": {**LECTURE_FULL_CAR, "roll_radius_of_gyration_m": 0.6},
    "full_car.tracks": "left",
    "full_car.right_road": None,
    "full_car.coherence": "identical",
    "full_car.seat_y_m": -0.2,
    "f_min_hz": 0.3,
    "f_max_hz": 20.0,
    "points": 120,
    "spacing": "linear",
}


def test_section_inputs_cover_every_request_field() -> None:
    fields = set(HalfCarReportRequest.model_fields) - {"sections", "full_car"}
    fields |= {f"full_car.{name}" for name in ReportFullCar.model_fields}
    assert set(PERTURBED) == fields
    assert set().union(*SECTION_INPUTS.values()) == fields


def _perturbed(field: str) -> dict[str, Any]:
    """BODY with one field, or one field of full_car, changed (right_road goes with tracks
    "both": a change of tracks drops it)."""
    _, _, sub = field.partition(".")
    if not sub:
        return {**BODY, field: PERTURBED[field]}
    full = {**BODY["full_car"], sub: PERTURBED[field]}
    if sub == "tracks":
        full["right_road"] = None
    return {**BODY, "full_car": full}


@pytest.mark.parametrize("field", sorted(PERTURBED))
def test_a_section_depends_only_on_its_inputs(
    client: TestClient, report: dict[str, Any], field: str
) -> None:
    # Change one request field: every section that does not list it in SECTION_INPUTS keeps
    # exactly its answer (so a client may keep it), and some section that lists it changes
    # (so the change was a real one).
    changed = post_ok(client, REPORT, _perturbed(field))
    assert changed["refused"] == []
    moved = set()
    for section, inputs in SECTION_INPUTS.items():
        same = all(changed[f] == report[f] for f in SECTION_FIELDS[section])
        if field not in inputs:
            assert same, f"{section} changed with {field}, which it does not list"
        elif not same:
            moved.add(section)
    assert moved, f"no section changed with {field}"
