"""Every invalid request gets a 422 whose message names the field, unit and bound.

Each case posts a body (as raw bytes where Python's JSON encoder would refuse it) and checks the
status, that the answer is strict JSON (no NaN/Infinity) in the ErrorResponse shape, and that
the message contains the field path and the expected fragments (unit, bound).
"""

from __future__ import annotations

import copy
import importlib
import json
import pkgutil
from collections.abc import Iterator
from typing import Any

import olley_shared.schemas as schemas_package
import pytest
from olley.api.config import Settings
from olley.api.main import create_app
from olley.api.middleware.errors import _UNIT_SUFFIXES, _unit
from olley_shared.schemas.common import ErrorResponse
from olley_shared.schemas.half_car import LECTURE_HALF_CAR
from olley_shared.schemas.pitch_bounce import LECTURE_PITCH_BOUNCE
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR
from pydantic import BaseModel

from tests.api.conftest import TestClient, strict_json

QC = "/api/v1/quarter-car/modes"
QC_FR = "/api/v1/quarter-car/frequency-response"
QC_STUDY = "/api/v1/quarter-car/parameter-study"
PB = "/api/v1/pitch-bounce/modes"
WB = "/api/v1/wheelbase-filter"
HC = "/api/v1/half-car/modes"
HC_FR = "/api/v1/half-car/frequency-response"
SIM = "/api/v1/half-car/simulate"

SIM_BODY: dict[str, Any] = {
    "vehicle": LECTURE_HALF_CAR,
    "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5},
    "speed_m_s": 10.0,
    "duration_s": 2.0,
}


def _with(base: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    """A deep copy of ``base`` with the dotted ``path`` set to ``value`` (or deleted: ...)."""
    body = copy.deepcopy(base)
    *parents, last = path.split(".")
    node = body
    for key in parents:
        node = node[key]
    if value is ...:
        del node[last]
    else:
        node[last] = value
    return body


def _qc_fr(path: str, value: Any) -> dict[str, Any]:
    return _with({"vehicle": LECTURE_QUARTER_CAR}, path, value)


# (url, body, field path in the message, fragments the message must contain)
CASES: list[tuple[str, dict[str, Any], str, list[str]]] = [
    # masses or rates zero or negative, negative damping
    (QC, _with(LECTURE_QUARTER_CAR, "sprung_mass_kg", -5), "body.sprung_mass_kg", ["> 0 kg", "-5"]),
    (QC, _with(LECTURE_QUARTER_CAR, "unsprung_mass_kg", 0), "body.unsprung_mass_kg", ["> 0 kg"]),
    (
        QC,
        _with(LECTURE_QUARTER_CAR, "spring_rate_n_per_m", 0.0),
        "spring_rate_n_per_m",
        ["> 0 N/m"],
    ),
    (QC, _with(LECTURE_QUARTER_CAR, "tire_rate_n_per_m", -1.0), "tire_rate_n_per_m", ["> 0 N/m"]),
    (QC, _with(LECTURE_QUARTER_CAR, "damping_n_s_per_m", -1.0), "damping_n_s_per_m", ["≥ 0 N·s/m"]),
    (QC, _with(LECTURE_QUARTER_CAR, "tire_damping_n_s_per_m", -2), "tire_damping", ["≥ 0 N·s/m"]),
    (QC, _with(LECTURE_QUARTER_CAR, "sprung_mass_kg", 2e6), "body.sprung_mass_kg", ["≤ 1e+06 kg"]),
    (QC_FR, _qc_fr("vehicle.sprung_mass_kg", -5), "body.vehicle.sprung_mass_kg", ["> 0 kg"]),
    (PB, _with(LECTURE_PITCH_BOUNCE, "sprung_mass_kg", 0), "body.sprung_mass_kg", ["> 0 kg"]),
    (PB, _with(LECTURE_PITCH_BOUNCE, "front_ride_rate_n_per_m", -3), "front_ride", ["> 0 N/m"]),
    (HC, _with(LECTURE_HALF_CAR, "front.unsprung_mass_kg", 0), "body.front.unsprung", ["> 0 kg"]),
    (HC, _with(LECTURE_HALF_CAR, "rear.damping_n_s_per_m", -1), "body.rear.damping", ["≥ 0"]),
    # strings, lists, booleans, null where a number belongs
    (QC, _with(LECTURE_QUARTER_CAR, "sprung_mass_kg", "1814"), "sprung_mass_kg", ["number", "kg"]),
    (QC, _with(LECTURE_QUARTER_CAR, "sprung_mass_kg", [1814]), "sprung_mass_kg", ["a list"]),
    (QC, _with(LECTURE_QUARTER_CAR, "sprung_mass_kg", True), "sprung_mass_kg", ["number"]),
    (QC, _with(LECTURE_QUARTER_CAR, "sprung_mass_kg", None), "sprung_mass_kg", ["number"]),
    (QC_FR, _qc_fr("points", 2.5), "body.points", ["integer", "≥ 2"]),
    (QC_FR, _qc_fr("points", "400"), "body.points", ["integer"]),
    (QC_FR, _with({"vehicle": LECTURE_QUARTER_CAR}, "vehicle", [1, 2]), "body.vehicle", ["object"]),
    # missing fields, unknown fields
    (
        QC,
        _with(LECTURE_QUARTER_CAR, "sprung_mass_kg", ...),
        "body.sprung_mass_kg",
        ["required", "[kg]"],
    ),
    (QC_FR, _qc_fr("vehicle", ...), "body.vehicle", ["required"]),
    (QC, _with(LECTURE_QUARTER_CAR, "sprung_mas_kg", 1814), "body.sprung_mas_kg", ["not a known"]),
    # the frequency grid
    (QC_FR, _qc_fr("f_min_hz", 0), "body.f_min_hz", ["> 0 Hz"]),
    (QC_FR, _qc_fr("f_min_hz", -1), "body.f_min_hz", ["> 0 Hz"]),
    (
        QC_FR,
        _with(_qc_fr("f_min_hz", 10.0), "f_max_hz", 10.0),
        "body.f_max_hz",
        ["> f_min_hz", "Hz"],
    ),
    (QC_FR, _qc_fr("f_min_hz", 50.0), "body.f_max_hz", ["> f_min_hz = 50 Hz"]),
    (QC_FR, _qc_fr("points", 1), "body.points", ["≥ 2", "≤ 10000"]),
    (QC_FR, _qc_fr("points", 10_001), "body.points", ["≤ 10000"]),
    (QC_FR, _qc_fr("spacing", "cubic"), "body.spacing", ["'log' or 'linear'", "cubic"]),
    (WB, {"wheelbase_m": 2.8, "speed_m_s": 20.0, "spacing": "LOG"}, "body.spacing", ["'log'"]),
    # l_f, l_r, r_y <= 0, speed <= 0
    (PB, _with(LECTURE_PITCH_BOUNCE, "front_axle_to_cg_m", 0), "front_axle_to_cg_m", ["> 0 m"]),
    (PB, _with(LECTURE_PITCH_BOUNCE, "rear_axle_to_cg_m", -1.5), "rear_axle_to_cg_m", ["> 0 m"]),
    (PB, _with(LECTURE_PITCH_BOUNCE, "pitch_radius_of_gyration_m", 0), "radius", ["> 0 m"]),
    (PB, _with(LECTURE_PITCH_BOUNCE, "roll_frequency_hz", 0), "roll_frequency_hz", ["> 0 Hz"]),
    (HC, _with(LECTURE_HALF_CAR, "front_axle_to_cg_m", -1), "body.front_axle_to_cg_m", ["> 0 m"]),
    (HC, _with(LECTURE_HALF_CAR, "pitch_radius_of_gyration_m", 0), "radius", ["> 0 m"]),
    (WB, {"wheelbase_m": 0.0, "speed_m_s": 20.0}, "body.wheelbase_m", ["> 0 m"]),
    (WB, {"wheelbase_m": 2.8, "speed_m_s": 0.0}, "body.speed_m_s", ["> 0 m/s"]),
    (HC_FR, {"vehicle": LECTURE_HALF_CAR, "speed_m_s": -1.0}, "body.speed_m_s", ["> 0 m/s"]),
    (SIM, _with(SIM_BODY, "speed_m_s", 0), "body.speed_m_s", ["> 0 m/s"]),
    # the simulation cap and the road union
    (SIM, _with(SIM_BODY, "duration_s", 1000.0), "body.duration_s", ["20000 samples"]),
    (SIM, {**SIM_BODY, "duration_s": 10.0, "time_step_s": 1e-4}, "body.duration_s", ["cap"]),
    (SIM, _with(SIM_BODY, "road.kind", "ramp"), "body.road", ["'bump'", "'samples'"]),
    (SIM, _with(SIM_BODY, "road.kind", ...), "body.road", ['"kind"', '"bump"', '"samples"']),
    (SIM, _with(SIM_BODY, "road.height_m", -0.05), "body.road.bump.height_m", ["> 0 m"]),
    (SIM, _with(SIM_BODY, "road", {"kind": "step", "height_m": 0}), "height_m", ["non-zero"]),
    (
        SIM,
        _with(SIM_BODY, "road", {"kind": "step", "height_m": 0.02, "rise_length_m": -0.1}),
        "body.road.step.rise_length_m",
        ["≥ 0 m", "≤ 100 m"],
    ),
    (
        SIM,
        _with(SIM_BODY, "road", {"kind": "sine", "amplitude_m": 0.01, "wavelength_m": 0}),
        "body.road.sine.wavelength_m",
        ["> 0 m"],
    ),
    (
        SIM,
        _with(
            SIM_BODY, "road", {"kind": "samples", "distance_m": [0, 1, 1], "elevation_m": [0, 0, 0]}
        ),
        "body.road.samples.distance_m",
        ["strictly increasing"],
    ),
    (
        SIM,
        _with(
            SIM_BODY, "road", {"kind": "samples", "distance_m": [0, 1, 2], "elevation_m": [0, 0]}
        ),
        "body.road.samples",
        ["same length"],
    ),
    (SIM, _with(SIM_BODY, "time_step_s", 0), "body.time_step_s", ["> 0 s"]),
    # parameter study values
    (
        QC_STUDY,
        {"vehicle": LECTURE_QUARTER_CAR, "parameter": "unsprung_mass_kg", "values": [181.0, -1.0]},
        "body.values",
        ["values[1]", "> 0 kg"],
    ),
    (
        QC_STUDY,
        {"vehicle": LECTURE_QUARTER_CAR, "parameter": "damping_n_s_per_m", "values": [-1.0]},
        "body.values",
        ["≥ 0 N·s/m"],
    ),
    (
        QC_STUDY,
        {"vehicle": LECTURE_QUARTER_CAR, "parameter": "tire_rate_n_per_m", "values": [1.0]},
        "body.parameter",
        ["unsprung_mass_kg"],
    ),
    (
        QC_STUDY,
        {"vehicle": LECTURE_QUARTER_CAR, "parameter": "unsprung_mass_kg", "values": []},
        "body.values",
        ["at least 1"],
    ),
    (
        QC_STUDY,
        {"vehicle": LECTURE_QUARTER_CAR, "parameter": "unsprung_mass_kg", "values": ["a"]},
        "body.values[0]",
        ["number"],
    ),
]


def _check_error(response: Any, status: int = 422) -> str:
    assert response.status_code == status, response.text
    data = strict_json(response.content)
    ErrorResponse.model_validate(data)
    assert data["detail"] and isinstance(data["message"], str)
    return str(data["message"])


@pytest.mark.parametrize(
    ("url", "body", "where", "fragments"), CASES, ids=[f"{c[2]}-{i}" for i, c in enumerate(CASES)]
)
def test_invalid_input_is_422_naming_field_unit_and_bound(
    client: TestClient, url: str, body: dict[str, Any], where: str, fragments: list[str]
) -> None:
    message = _check_error(client.post(url, json=body))
    assert where in message, message
    for fragment in fragments:
        assert fragment in message, (fragment, message)


# Bodies Python's json.dumps would refuse or change: sent as raw bytes.
RAW_CASES = [
    ('{"sprung_mass_kg": NaN}', "body.sprung_mass_kg", "finite number in kg"),
    ('{"sprung_mass_kg": Infinity}', "body.sprung_mass_kg", "Infinity"),
    ('{"sprung_mass_kg": -Infinity}', "body.sprung_mass_kg", "-Infinity"),
    ('{"sprung_mass_kg": 1e999}', "body.sprung_mass_kg", "finite number"),
    ('{"sprung_mass_kg": -1e999}', "body.sprung_mass_kg", "finite number"),
    ('{"sprung_mass_kg": 1' + "0" * 400 + "}", "body.sprung_mass_kg", "digits"),
]


@pytest.mark.parametrize(("override", "where", "fragment"), RAW_CASES)
def test_non_finite_literals_are_422(
    client: TestClient, override: str, where: str, fragment: str
) -> None:
    base = json.dumps({k: v for k, v in LECTURE_QUARTER_CAR.items() if k != "sprung_mass_kg"})
    raw = base[:-1] + ", " + override[1:]
    response = client.post(QC, content=raw, headers={"content-type": "application/json"})
    message = _check_error(response)
    assert where in message and fragment in message, message
    assert "> 0 kg" in message


def test_non_finite_inside_nested_vehicle_and_grid(client: TestClient) -> None:
    raw = (
        '{"vehicle": {"sprung_mass_kg": NaN, "unsprung_mass_kg": 181, "spring_rate_n_per_m":'
        ' 88000, "tire_rate_n_per_m": 704000}, "f_max_hz": Infinity}'
    )
    response = client.post(QC_FR, content=raw, headers={"content-type": "application/json"})
    message = _check_error(response)
    assert "body.vehicle.sprung_mass_kg" in message and "body.f_max_hz" in message


@pytest.mark.parametrize(
    "raw",
    [
        b'{"sprung_mass_kg": 1814,',
        b"{'sprung_mass_kg': 1814}",
        b"not json",
        b'{"sprung_mass_kg": 1814} trailing',
        "\u00e9".encode("latin-1"),
        b"[1, 2, 3]",
        b"1814",
        b'"a string"',
    ],
)
def test_malformed_or_non_object_json_is_422(client: TestClient, raw: bytes) -> None:
    response = client.post(QC, content=raw, headers={"content-type": "application/json"})
    message = _check_error(response)
    assert message.startswith("body")


def test_very_long_number_is_422(client: TestClient) -> None:
    # More than 4300 digits: Python's int parser refuses it (ValueError, not a JSON error).
    raw = '{"sprung_mass_kg": ' + "1" * 5000 + "}"
    response = client.post(QC, content=raw, headers={"content-type": "application/json"})
    assert "malformed" in _check_error(response)


def test_missing_body_is_422(client: TestClient) -> None:
    message = _check_error(client.post(QC))
    assert "body" in message and "required" in message


def test_body_without_json_content_type_is_422(client: TestClient) -> None:
    response = client.post(QC, content=json.dumps(LECTURE_QUARTER_CAR))  # no Content-Type
    assert "Content-Type: application/json" in _check_error(response)


def test_value_error_from_the_core_is_422(client: TestClient) -> None:
    # The core refuses a simulation shorter than one time step; the schema lets it through.
    response = client.post(SIM, json={**SIM_BODY, "duration_s": 0.001, "time_step_s": 0.005})
    assert "time_step_s" in _check_error(response)


@pytest.fixture(scope="module")
def small_limit_client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(max_body_bytes=1000))) as small:
        yield small


def test_oversize_body_by_content_length_is_413(small_limit_client: TestClient) -> None:
    body = json.dumps({**LECTURE_QUARTER_CAR, "padding": "x" * 2000})
    response = small_limit_client.post(
        QC, content=body, headers={"content-type": "application/json"}
    )
    assert "1000 bytes" in _check_error(response, 413)


def test_oversize_streamed_body_is_413(small_limit_client: TestClient) -> None:
    def chunks() -> Iterator[bytes]:  # no Content-Length: chunked transfer
        yield b'{"sprung_mass_kg": 1814, "padding": "'
        for _ in range(10):
            yield b"x" * 200
        yield b'"}'

    response = small_limit_client.post(
        QC, content=chunks(), headers={"content-type": "application/json"}
    )
    assert "1000 bytes" in _check_error(response, 413)


def test_streamed_body_under_the_limit_passes(small_limit_client: TestClient) -> None:
    def chunks() -> Iterator[bytes]:
        text = json.dumps(LECTURE_QUARTER_CAR).encode()
        yield text[:10]
        yield text[10:]

    response = small_limit_client.post(
        QC, content=chunks(), headers={"content-type": "application/json"}
    )
    assert response.status_code == 200


def test_default_limit_is_2_mb(client: TestClient) -> None:
    big = b'{"padding": "' + b"x" * 2_100_000 + b'"}'
    response = client.post(QC, content=big, headers={"content-type": "application/json"})
    _check_error(response, 413)


def test_unknown_route_is_404_json(client: TestClient) -> None:
    response = client.get("/api/v1/nowhere")
    assert response.status_code == 404
    ErrorResponse.model_validate(strict_json(response.content))


# Issue-5 endpoints and list fields: the unit of list items, list lengths, cross-field checks.
LECTURE_DAMPED = {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 7580.0}
CLASSIFY = "/api/v1/road/classify"
TIRE_RUNOUT = {"speed_m_s": 10.0, "rolling_radius_m": 0.3, "tire_rate_n_per_m": 200_000.0}
LIST_CASES: list[tuple[str, bytes | dict[str, Any], str]] = [
    (
        "/api/v1/comfort/evaluate",
        b'{"sample_rate_hz": 100.0, "acceleration_m_s2": [0.0, NaN, 1.0]}',
        "body.acceleration_m_s2[1]: must be a finite number in m/s² (got NaN)",
    ),
    (
        "/api/v1/comfort/evaluate",
        {"sample_rate_hz": 100.0, "acceleration_m_s2": []},
        "body.acceleration_m_s2: must hold at least 1 value in m/s² (got 0)",
    ),
    (
        "/api/v1/comfort/weighting",
        {"weighting": "Wk", "frequency_hz": [1.0] * 10_001},
        "body.frequency_hz: must hold at most 10000 values in Hz (got 10001)",
    ),
    (
        "/api/v1/tire/nonuniformity",
        {
            "speed_m_s": 10.0,
            "rolling_radius_m": 0.3,
            "first_harmonic_force_n": 1.0,
            "higher_harmonic_forces_n": [1.0] * 40,
        },
        "body.higher_harmonic_forces_n: must hold at most 31 values in N (got 40)",
    ),
    (
        CLASSIFY,
        {"distance_m": [0.0, 1.0], "elevation_m": [0.0, 1.0]},
        "body.distance_m: must hold at least 16 values in m (got 2)",
    ),
    (
        QC_STUDY,
        {"vehicle": LECTURE_DAMPED, "parameter": "spring_rate_n_per_m", "values": ["stiff"]},
        "body.values[0]: must be a finite number in N/m (got 'stiff')",
    ),
    (
        QC_STUDY,
        {"vehicle": LECTURE_DAMPED, "parameter": "damping_n_s_per_m", "values": []},
        "body.values: must hold at least 1 value in N·s/m (got 0)",
    ),
    (
        QC_STUDY,
        {"vehicle": LECTURE_DAMPED, "parameter": "tyre", "values": [True]},
        "body.values[0]: must be a finite number in the unit of the chosen parameter "
        "(kg, N/m or N·s/m) (got true)",
    ),
    (
        "/api/v1/road/profile",
        {"model": {"kind": "iso8608", "road_class": "C"}, "length_m": 1e6, "step_m": 0.01},
        "body: length_m / step_m + 1 = 100000001 samples exceeds the cap of 100000; shorten "
        "length_m or lengthen step_m",
    ),
    (
        "/api/v1/tire/nonuniformity",
        {"speed_m_s": 10.0, "rolling_radius_m": 0.3},
        "body: give either first_harmonic_force_n, or radial_runout_m with tire_rate_n_per_m",
    ),
    # A runout needs its kind, each kind with the lecture's rule (Gillespie Fig 5.6), and a kind
    # needs a runout.
    (
        "/api/v1/tire/nonuniformity",
        {**TIRE_RUNOUT, "radial_runout_m": 0.0005},
        'body.radial_runout_kind: is required with radial_runout_m; say which runout it is: "free" '
        'for a free (dimensional) runout, F1 = 0.7 × runout × tire rate (lecture: "in practice it '
        'is only about 70%"), or "loaded" for a loaded radial runout, F1 = runout × tire rate',
    ),
    (
        "/api/v1/tire/nonuniformity",
        {**TIRE_RUNOUT, "radial_runout_m": 0.0005, "radial_runout_kind": None},
        "body.radial_runout_kind: is required with radial_runout_m",
    ),
    (
        "/api/v1/tire/nonuniformity",
        {**TIRE_RUNOUT, "radial_runout_m": 0.0005, "radial_runout_kind": "Loaded"},
        "body.radial_runout_kind: must be 'free' or 'loaded' (got 'Loaded')",
    ),
    (
        "/api/v1/tire/nonuniformity",
        {**TIRE_RUNOUT, "radial_runout_m": 0.0005, "radial_runout_kind": 1},
        "body.radial_runout_kind: must be 'free' or 'loaded' (got 1)",
    ),
    (
        "/api/v1/tire/nonuniformity",
        {
            "speed_m_s": 10.0,
            "rolling_radius_m": 0.3,
            "first_harmonic_force_n": 50.0,
            "radial_runout_kind": "free",
        },
        "body.radial_runout_kind: is given without radial_runout_m",
    ),
    (
        "/api/v1/tire/nonuniformity",
        {**TIRE_RUNOUT, "radial_runout_m": -0.001, "radial_runout_kind": "free"},
        "body.radial_runout_m: must be ≥ 0 m and ≤ 0.1 m (got -0.001)",
    ),
    (
        "/api/v1/quarter-car/random-response",
        {
            "vehicle": LECTURE_DAMPED,
            "road": {"kind": "iso8608", "road_class": "C"},
            "speed_m_s": 20.0,
            "n_min_cycles_per_m": 1.0,
            "n_max_cycles_per_m": 0.5,
        },
        "body: n_max_cycles_per_m must be > n_min_cycles_per_m = 1 cycle/m (got 0.5 cycle/m)",
    ),
    (
        CLASSIFY,
        {"csv": "distance_m,elevation_m\n0,0\n1\n"},
        "body.csv: cannot read the profile (line 3 has 1 column); expected two columns: "
        "distance_m, elevation_m",
    ),
    (
        CLASSIFY,
        {"csv": "distance_m,elevation_m\n0,0\n1,x\n"},
        "body.csv: cannot read the profile (line 3 holds 'x', not a number); expected two "
        "columns: distance_m, elevation_m",
    ),
    (CLASSIFY, {"csv": "0,0\n1,nan\n"}, "body.csv: line 2 is not finite"),
]


@pytest.mark.parametrize(("url", "body", "expected"), LIST_CASES)
def test_list_and_cross_field_messages(
    client: TestClient, url: str, body: bytes | dict[str, Any], expected: str
) -> None:
    if isinstance(body, bytes):
        response = client.post(url, content=body, headers={"content-type": "application/json"})
    else:
        response = client.post(url, json=body)
    assert response.status_code == 422, response.text
    message = ErrorResponse.model_validate(strict_json(response.content)).message
    assert expected in message, message
    # never pydantic's own wording, never numpy's, never "(got an object)"
    for raw in ("List should have", "after validation", "(got an object)", "usecols", "Input "):
        assert raw not in message, message


def test_every_unit_suffix_of_the_schemas_maps_to_a_unit() -> None:
    # Every field of every schema whose name ends in a unit suffix gets that unit in error
    # messages, even without a "unit" in its JSON schema (list items); a name that ends in what
    # looks like a unit ("_m", "_s2", ...) but is not in the table fails.
    units = dict(_UNIT_SUFFIXES)
    checked = 0
    for info in pkgutil.iter_modules(schemas_package.__path__):
        module = importlib.import_module(f"olley_shared.schemas.{info.name}")
        for value in vars(module).values():
            if not (isinstance(value, type) and issubclass(value, BaseModel)):
                continue
            for name in value.model_fields:
                if any(name.endswith(suffix) for suffix in units):
                    assert _unit(None, name), name
                    checked += 1
                else:
                    last = name.rsplit("_", 1)[-1]
                    assert last not in {"m", "kg", "hz", "s", "n", "w", "h", "m2", "m3", "s2"}, (
                        f"{value.__name__}.{name}: unit suffix not in _UNIT_SUFFIXES"
                    )
    assert checked > 50
    # the suffix table picks the longest match
    assert _unit(None, "imbalance_kg_m") == "kg·m"
    assert _unit(None, "n_min_cycles_per_m") == "cycle/m"
    assert _unit(None, "vdv_m_s1_75") == "m/s^1.75"
    assert _unit(None, "psd_m2_s") == "m²/Hz"
    assert _unit(None, "pitch_acceleration_rms_rad_s2") == "rad/s²"
    assert _unit(None, "exposure_time_h") == "h"
    assert _unit(None, "absorbed_power_w") == "W"
