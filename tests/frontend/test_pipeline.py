"""The dashboard's data path against the API app in-process (no browser, no network).

The reference of every merged answer is an independent one: a fresh, whole report of the same
setup from the API (a pipeline that merged a section of another setup, or forgot one, differs
from it).
"""

from __future__ import annotations

import json
from typing import Any

import pytest
from fastapi.testclient import TestClient
from hypothesis import given, settings
from hypothesis import strategies as hs
from olley.api.main import create_app
from olley_shared.schemas.report import FULL_CAR_SECTIONS, REPORT_SECTIONS, SECTION_FIELDS
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui.client import ApiRejected, OlleyApi
from olley_ui.pipeline import Answer, Pipeline


@pytest.fixture(scope="module")
def http() -> TestClient:
    return TestClient(create_app())


def _api(http: TestClient) -> OlleyApi:
    return OlleyApi("http://testserver", http=http, cache_size=0)


def _fresh(http: TestClient, setup: su.Setup) -> dict[str, Any]:
    """The API's whole report of ``setup``, asked for directly."""
    body = rq.report_request(setup, REPORT_SECTIONS).model_dump(mode="json")
    response = http.post("/api/v1/half-car/report", json=body)
    assert response.status_code == 200, response.text
    return dict(response.json())


def _same_as_fresh(answer: Answer, fresh: dict[str, Any], sections: Any) -> None:
    got = json.loads(answer.report.model_dump_json())
    for section in sections:
        for name in SECTION_FIELDS[section]:
            assert got[name] == fresh[name], f"{name} is not the API's for this setup"


def test_one_request_answers_every_slider_section(http: TestClient) -> None:
    api = _api(http)
    answer = Pipeline(api).report(su.Setup())
    assert api.requests_sent == 1 and answer.requests == 1
    assert answer.changed == set(rq.SLIDER_SECTIONS) - set(FULL_CAR_SECTIONS)
    fresh = _fresh(http, su.Setup())
    _same_as_fresh(answer, fresh, rq.SLIDER_SECTIONS)
    # The later request's: the ride-limiting speed and the parameter study.
    assert answer.report.ride_limiting_speed is None and answer.report.parameter_study is None
    # The full car: the same one request, with its sections too.
    full = su.set_value(su.Setup(), "model", "full")
    answer = Pipeline(api).report(full)
    assert api.requests_sent == 2 and answer.changed == set(rq.SLIDER_SECTIONS)
    _same_as_fresh(answer, _fresh(http, full), rq.SLIDER_SECTIONS)


def test_a_change_asks_only_for_what_it_moves(http: TestClient) -> None:
    api = _api(http)
    pipeline = Pipeline(api)
    pipeline.report(su.Setup())
    tire = su.set_value(su.Setup(), "tire.rolling_radius_m", 0.32)
    answer = pipeline.report(tire)
    assert api.requests_sent == 2 and answer.changed == {"tires"}
    _same_as_fresh(answer, _fresh(http, tire), rq.SLIDER_SECTIONS)
    # A choice the API does not see (none here) or the same setup again: no request at all.
    again = pipeline.report(tire)
    assert again.requests == 0 and again.changed == set() and api.requests_sent == 2
    speed = su.set_value(tire, "speed_m_s", 15.0)
    answer = pipeline.report(speed)
    assert answer.changed == {
        "wheelbase_filter",
        "half_car_response",
        "simulation",
        "random_response",
        "tires",
    }
    _same_as_fresh(answer, _fresh(http, speed), rq.SLIDER_SECTIONS)


def test_the_later_sections_are_the_second_request_and_never_stale(http: TestClient) -> None:
    api = _api(http)
    pipeline = Pipeline(api)
    pipeline.report(su.Setup())
    half_later = ["parameter_study", "ride_limit"]  # (the full car's random response: its own)
    assert pipeline.needs(su.Setup(), rq.LATER_SECTIONS) == half_later
    later = pipeline.later(su.Setup())
    assert later.changed == set(half_later) and api.requests_sent == 2
    _same_as_fresh(later, _fresh(http, su.Setup()), [*rq.SLIDER_SECTIONS, *rq.LATER_SECTIONS])
    # The speed does not move it (it is searched over speeds); the vehicle does, and then the
    # report leaves it out instead of showing the old car's.
    faster = su.set_value(su.Setup(), "speed_m_s", 20.0)
    assert pipeline.report(faster).report.ride_limiting_speed is not None
    assert pipeline.needs(faster, ["ride_limit"]) == []
    softer = su.set_value(faster, "vehicle.front.spring_rate_n_per_m", 30_000.0)
    answer = pipeline.report(softer)
    assert answer.report.ride_limiting_speed is None and "ride_limit" in answer.changed
    assert pipeline.needs(softer, ["ride_limit"]) == ["ride_limit"]


def test_turning_the_study_off_drops_it(http: TestClient) -> None:
    pipeline = Pipeline(_api(http))
    pipeline.report(su.Setup())
    pipeline.later(su.Setup())
    answer = pipeline.report(su.set_value(su.Setup(), "study_parameter", "none"))
    assert answer.requests == 0 and answer.changed == {"parameter_study"}
    assert answer.report.parameter_study is None


def test_refusals_are_per_section_and_rejections_name_the_field(http: TestClient) -> None:
    pipeline = Pipeline(_api(http))
    undamped = su.set_values(
        su.Setup(), {"vehicle.front.damping_n_s_per_m": 0.0, "vehicle.rear.damping_n_s_per_m": 0.0}
    )
    answer = pipeline.report(undamped)
    assert [r.section for r in answer.refusal("random_response")] == ["random_response"]
    assert answer.report.random_response is None and answer.report.simulation is not None
    # A value the shared schema refuses before it is sent, and one only the API refuses (the
    # setup's models are copied, not validated): each an ApiRejected that names the field.
    with pytest.raises(ApiRejected, match=r"body\.speed_m_s"):
        pipeline.report(su.set_value(su.Setup(), "speed_m_s", 0.0))
    with pytest.raises(ApiRejected, match=r"body\.vehicle\.sprung_mass_kg"):
        pipeline.report(su.set_value(su.Setup(), "vehicle.sprung_mass_kg", -1.0))


_CHANGES = hs.sampled_from(
    [
        ("vehicle.front.spring_rate_n_per_m", hs.floats(20_000.0, 80_000.0)),
        ("vehicle.rear.damping_n_s_per_m", hs.floats(500.0, 6_000.0)),
        ("vehicle.sprung_mass_kg", hs.floats(900.0, 2_000.0)),
        ("speed_m_s", hs.floats(5.0, 40.0)),
        ("roll_frequency_hz", hs.floats(0.0, 2.0)),
        ("bump.height_m", hs.floats(0.01, 0.1)),
        ("sine.wavelength_m", hs.floats(2.0, 20.0)),
        ("road_kind", hs.sampled_from(su.DASHBOARD_ROAD_KINDS)),
        ("psd_kind", hs.sampled_from(("iso8608", "power_law"))),
        ("iso8608.road_class", hs.sampled_from(("B", "C", "D"))),
        ("tire.imbalance_kg_m", hs.floats(0.0, 0.02)),
        ("study_parameter", hs.sampled_from(su.STUDY_PARAMETERS)),
    ]
).flatmap(lambda pair: hs.tuples(hs.just(pair[0]), pair[1]))


@settings(max_examples=8, deadline=None)
@given(changes=hs.lists(_CHANGES, min_size=1, max_size=4))
def test_every_merged_answer_is_the_apis_for_its_setup(
    http: TestClient, changes: list[tuple[str, Any]]
) -> None:
    # Any sequence of changes: each costs at most one request, and the merged answer equals a
    # fresh report of the setup, section by section.
    api = _api(http)
    pipeline = Pipeline(api)
    setup = su.Setup()
    pipeline.report(setup)
    for path, value in changes:
        setup = su.set_value(setup, path, value)
        before = api.requests_sent
        answer = pipeline.report(setup)
        assert api.requests_sent - before == answer.requests <= 1
        sections = [s for s in rq.report_request(setup).sections]
        _same_as_fresh(answer, _fresh(http, setup), sections)
