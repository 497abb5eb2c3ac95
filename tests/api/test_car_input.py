"""One request shape: every operation about a car takes ``vehicle``, or ``preset`` in its place.

References: ``GET /api/v1/presets`` (a request naming a preset gets the answer of the same
request with that preset's car of its own model written out), and the deprecated top-level shape
of the modes and equivalents operations (the golden answers hold what it answered).
"""

from __future__ import annotations

import copy
from typing import Any

import pytest
from olley.api.main import create_app

from tests.api.conftest import TestClient, post_ok, strict_json
from tests.golden.answers import documented_cases

SPEC = create_app().openapi()
MODEL_OF = {  # the request schemas' car model, by the vehicle schema they hold
    "QuarterCarVehicle": "quarter_car",
    "QuarterCarNonlinearVehicle": "quarter_car",
    "HalfCarVehicle": "half_car",
    "HalfCarNonlinearVehicle": "half_car",
    "PitchBounceVehicle": "pitch_bounce",
    "FullCarVehicle": "full_car",
    "FullCarNonlinearVehicle": "full_car",
}


def _body_schema(path: str) -> dict[str, Any]:
    content = SPEC["paths"][path]["post"]["requestBody"]["content"]["application/json"]
    ref = content["schema"]["$ref"].rsplit("/", 1)[-1]
    schema: dict[str, Any] = SPEC["components"]["schemas"][ref]
    return schema


CAR_CASES = [
    case
    for case in documented_cases(SPEC)
    if case.method == "post"
    and case.accept == "application/json"
    and "vehicle" in _body_schema(case.path).get("properties", {})
    and isinstance(case.body, dict)
    and "vehicle" in case.body
]


def _model(path: str) -> str:
    ref = _body_schema(path)["properties"]["vehicle"]["$ref"].rsplit("/", 1)[-1]
    return MODEL_OF[ref]


@pytest.fixture(scope="module")
def presets(client: TestClient) -> list[dict[str, Any]]:
    response = client.get("/api/v1/presets")
    found: list[dict[str, Any]] = strict_json(response.content)["presets"]
    return found


def test_every_operation_about_a_car_offers_preset() -> None:
    paths = {case.path for case in CAR_CASES}
    assert len(paths) >= 18  # modes, equivalents, curves, simulations, random, sweeps, report
    for path in paths:
        schema = _body_schema(path)
        assert "preset" in schema["properties"], path
        assert "vehicle" not in schema.get("required", []), path


@pytest.mark.parametrize("case", CAR_CASES, ids=lambda c: c.name)
def test_a_preset_answers_as_its_car_written_out(
    client: TestClient, presets: list[dict[str, Any]], case: Any
) -> None:
    model = _model(case.path)
    item = next(p for p in presets if p[model] is not None and p["key"] == "sedan")
    written = {**copy.deepcopy(case.body), "vehicle": item[model]}
    by_key = {k: v for k, v in copy.deepcopy(case.body).items() if k != "vehicle"}
    by_alias = {**by_key, "preset": item["aliases"][0]}
    by_key["preset"] = item["key"]
    expected = post_ok(client, case.path, written)
    assert post_ok(client, case.path, by_key) == expected
    assert post_ok(client, case.path, by_alias) == expected


TOP_LEVEL_PATHS = ["/api/v1/quarter-car/modes", "/api/v1/half-car/modes",
                   "/api/v1/half-car/equivalents", "/api/v1/full-car/modes",
                   "/api/v1/full-car/equivalents", "/api/v1/pitch-bounce/modes"]  # fmt: skip


@pytest.mark.parametrize("path", TOP_LEVEL_PATHS)
def test_the_top_level_shape_still_answers_the_same(client: TestClient, path: str) -> None:
    example = next(c for c in CAR_CASES if c.path == path).body
    old = {**example["vehicle"], **{k: v for k, v in example.items() if k != "vehicle"}}
    assert post_ok(client, path, old) == post_ok(client, path, example)
    properties = _body_schema(path)["properties"]
    deprecated = {name for name, field in properties.items() if field.get("deprecated")}
    assert deprecated == set(example["vehicle"])


def _message(client: TestClient, path: str, body: dict[str, Any]) -> str:
    response = client.post(path, json=body)
    assert response.status_code == 422, response.text
    return str(strict_json(response.content)["message"])


def test_both_or_neither_is_a_422_that_says_so(client: TestClient) -> None:
    path = "/api/v1/quarter-car/frequency-response"
    vehicle = next(c for c in CAR_CASES if c.path == path).body["vehicle"]
    assert "vehicle and preset are both given" in _message(
        client, path, {"vehicle": vehicle, "preset": "sedan"}
    )
    neither = _message(client, path, {})
    assert "body.vehicle: is required" in neither and '"preset"' in neither


def test_an_unknown_key_lists_every_key_and_alias(
    client: TestClient, presets: list[dict[str, Any]]
) -> None:
    message = _message(client, "/api/v1/half-car/modes", {"preset": "lecture-halfcar"})
    assert "'lecture-halfcar' is not a preset" in message
    for item in presets:
        assert item["key"] in message
        assert all(alias in message for alias in item["aliases"])


def test_a_preset_without_the_model_names_the_models_it_has(client: TestClient) -> None:
    message = _message(client, "/api/v1/full-car/modes", {"preset": "lecture-half-car"})
    assert "no full_car model" in message
    assert "quarter_car, half_car, pitch_bounce" in message


def test_the_presets_say_their_aliases_and_models(presets: list[dict[str, Any]]) -> None:
    by_key = {p["key"]: p for p in presets}
    assert "lecture-half-car" in by_key["lecture-pitch-bounce"]["aliases"]
    every_name = [p["key"] for p in presets] + [a for p in presets for a in p["aliases"]]
    assert len(every_name) == len(set(every_name))  # a name means one preset
    for item in presets:
        expected = [m for m in ("quarter_car", "half_car", "pitch_bounce", "full_car") if item[m]]
        assert item["models"] == expected


def test_a_null_preset_is_an_absent_one(client: TestClient) -> None:
    path = "/api/v1/quarter-car/frequency-response"
    vehicle = next(c for c in CAR_CASES if c.path == path).body["vehicle"]
    written = post_ok(client, path, {"vehicle": vehicle})
    assert post_ok(client, path, {"vehicle": vehicle, "preset": None}) == written
    assert client.post(path, json={"vehicle": None, "preset": "sedan"}).status_code == 422
