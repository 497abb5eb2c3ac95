"""Foreground design sweeps: ``POST /api/v1/quarter-car/sweep`` and ``/half-car/sweep``.

The reference values come from the app's own single-design endpoints,
``/quarter-car/random-response`` and ``/half-car/random-response`` (themselves tested against
independent quadratures in ``test_road_comfort_api.py``): every design of a sweep must have that
design's figures ("one method everywhere"). The Pareto fronts, the feasible designs and the best
design are checked against brute-force O(N²) non-domination and plain loops written here; the
continuous optimum against the single-design endpoint at its design and against a dense 1-D scan
done through the sweep endpoint itself.
"""

from __future__ import annotations

import copy
import csv
import io
import itertools
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pytest
from olley.api.config import Settings
from olley.api.main import create_app
from olley_shared.vocabulary import (
    HALF_CAR_FIGURES,
    MAX_FOREGROUND_DESIGNS,
    QUARTER_CAR_FIGURES,
)

from tests.api.conftest import TestClient, strict_json

RTOL = 1e-6

QUARTER: dict[str, Any] = {
    "sprung_mass_kg": 400.0,
    "unsprung_mass_kg": 40.0,
    "spring_rate_n_per_m": 20000.0,
    "tire_rate_n_per_m": 200000.0,
    "damping_n_s_per_m": 1500.0,
}  # an assumed passenger-car corner
HALF: dict[str, Any] = {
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
ROAD_C = {"kind": "iso8608", "road_class": "C"}
BROKEN_POWER_LAW = {"kind": "power_law", "g_m3": 1e-4, "p1": 2.2, "p2": 1.6}
QUARTER_BASE: dict[str, Any] = {"vehicle": QUARTER, "road": ROAD_C, "speed_m_s": 20.0}
HALF_BASE: dict[str, Any] = {"vehicle": HALF, "road": ROAD_C, "speed_m_s": 20.0}
COMFORT = {
    "quarter": "weighted_body_acceleration_rms_m_s2",
    "half": "weighted_seat_acceleration_rms_m_s2",
}
ROAD_HOLDING = "dynamic_to_static_load_ratio"


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> TestClient:
    settings = Settings(sweep_engine="local", jobs_dir=str(tmp_path_factory.mktemp("jobs")))
    return TestClient(create_app(settings), raise_server_exceptions=False)


def sweep(client: TestClient, kind: str, body: Mapping[str, Any]) -> Any:
    """POST a sweep, assert 200 and strict JSON (no NaN), return it parsed."""
    response = client.post(f"/api/v1/{kind}-car/sweep", json=body)
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("application/json")
    return strict_json(response.content)


def random_response(client: TestClient, kind: str, body: Mapping[str, Any]) -> Any:
    response = client.post(f"/api/v1/{kind}-car/random-response", json=body)
    assert response.status_code == 200, response.text
    return strict_json(response.content)


def design_at(designs: Mapping[str, Sequence[Any]], i: int) -> dict[str, Any]:
    return {name: values[i] for name, values in designs.items()}


def single_request(base: Mapping[str, Any], design: Mapping[str, Any]) -> dict[str, Any]:
    """The random-response request of one design: the sweep's base with the swept values."""
    body = copy.deepcopy(
        {k: v for k, v in base.items() if k not in ("parameters", "constraints", "objective")}
    )
    body.pop("optimize", None)
    body.pop("run", None)
    for name, value in design.items():
        if name == "speed_m_s":
            body["speed_m_s"] = value
        elif name == "road_class":
            body["road"] = {"kind": "iso8608", "road_class": value}
        else:
            *axle, field = name.split(".")
            target = body["vehicle"]
            for part in axle:
                target = target[part]
            target[field] = value
    return body


def flat_figures(kind: str, answer: Mapping[str, Any]) -> dict[str, float]:
    """A random-response answer's figures by the sweep's names (per axle with a prefix, and
    the worse axle's travel, load ratio and lift-off probability without)."""
    if kind == "quarter":
        return {name: answer[name] for name in QUARTER_CAR_FIGURES}
    out: dict[str, float] = {}
    for name in HALF_CAR_FIGURES:
        if "." in name:
            axle, leaf = name.split(".")
            out[name] = answer[axle][leaf]
        elif name in answer:
            out[name] = answer[name]
        else:
            out[name] = max(answer["front"][name], answer["rear"][name])
    return out


def assert_designs_match_random_response(
    client: TestClient, kind: str, body: Mapping[str, Any], data: Mapping[str, Any]
) -> None:
    names = QUARTER_CAR_FIGURES if kind == "quarter" else HALF_CAR_FIGURES
    for i in range(data["count"]):
        design = design_at(data["designs"], i)
        reference = flat_figures(kind, random_response(client, kind, single_request(body, design)))
        assert_figures_close({name: data[name][i] for name in names}, reference, f"design {i}")


def assert_figures_close(
    got: Mapping[str, float], reference: Mapping[str, float], where: str
) -> None:
    """Every figure within 1e-6 relative; a lift-off probability P = Φ(−z), z = static/dynamic
    load, within 1e-6·z² (the Gaussian tail turns a relative error e of the load into about
    z²·e of P: on a road whose slope is not 0 or 2 both answers come from a quadrature)."""
    for name, value in got.items():
        rtol = RTOL
        if name.endswith("lift_off_probability"):
            ratio = got[name.replace("lift_off_probability", "dynamic_to_static_load_ratio")]
            rtol = RTOL * max(1.0, ratio**-2)
        np.testing.assert_allclose(value, reference[name], rtol=rtol, err_msg=f"{name} of {where}")


def brute_force_front(f1: Sequence[float], f2: Sequence[float], mask: Sequence[bool]) -> list[int]:
    """O(N²) non-domination, both minimised: i is on the front unless some j is ≤ in both and
    < in one (or, with both equal, j comes first), by increasing f1."""
    candidates = [i for i in range(len(f1)) if mask[i]]
    front = []
    for i in candidates:
        dominated = any(
            (f1[j] <= f1[i] and f2[j] <= f2[i] and (f1[j] < f1[i] or f2[j] < f2[i]))
            or (f1[j] == f1[i] and f2[j] == f2[i] and j < i)
            for j in candidates
            if j != i
        )
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: (f1[i], f2[i], i))


def meets(value: float, bounds: Mapping[str, float | None]) -> bool:
    low, high = bounds.get("min"), bounds.get("max")
    return (low is None or value >= low) and (high is None or value <= high)


# --- one method everywhere --------------------------------------------------------------------


def test_quarter_car_designs_equal_random_response(client: TestClient) -> None:
    body = {
        **QUARTER_BASE,
        "road": BROKEN_POWER_LAW,
        "n_min_cycles_per_m": 0.05,
        "n_max_cycles_per_m": 5.0,
        "parameters": {
            "spring_rate_n_per_m": [18000.0, 30000.0],
            "damping_n_s_per_m": [900.0, 1800.0, 3500.0],
            "speed_m_s": [12.0, 27.0],
        },
        "optimize": False,
    }
    data = sweep(client, "quarter", body)
    assert data["count"] == 12
    assert_designs_match_random_response(client, "quarter", body, data)


def test_half_car_designs_equal_random_response(client: TestClient) -> None:
    body = {
        **HALF_BASE,
        "speed_m_s": 22.0,
        "seat_position_m": 0.4,
        "parameters": {
            "front.damping_n_s_per_m": [1500.0, 4000.0],
            "rear.spring_rate_n_per_m": [25000.0, 45000.0],
            "sprung_mass_kg": [1000.0, 1400.0],
        },
        "optimize": False,
    }
    data = sweep(client, "half", body)
    assert data["count"] == 8
    assert_designs_match_random_response(client, "half", body, data)
    for name in ("suspension_travel_rms_m", "dynamic_to_static_load_ratio", "lift_off_probability"):
        np.testing.assert_array_equal(
            data[name], np.maximum(data[f"front.{name}"], data[f"rear.{name}"])
        )


@pytest.mark.parametrize("kind", ["quarter", "half"])
def test_road_class_sweep_uses_each_class_road(client: TestClient, kind: str) -> None:
    base = QUARTER_BASE if kind == "quarter" else HALF_BASE
    damping = "damping_n_s_per_m" if kind == "quarter" else "rear.damping_n_s_per_m"
    body = {
        **base,
        "road": BROKEN_POWER_LAW,  # replaced by each class
        "parameters": {damping: [1200.0, 2500.0], "road_class": ["A", "D", "H"]},
        "optimize": False,
    }
    data = sweep(client, kind, body)
    assert data["designs"]["road_class"] == ["A", "D", "H", "A", "D", "H"]
    assert_designs_match_random_response(client, kind, body, data)
    comfort = data[COMFORT[kind]]
    assert comfort[0] < comfort[1] < comfort[2]  # rougher class, more acceleration
    # A linear model on roads that differ by Gd only: r.m.s. ∝ √Gd, 3 classes = √(4³) = 8
    np.testing.assert_allclose(comfort[1] / comfort[0], 8.0, rtol=1e-9)


# --- the grid ---------------------------------------------------------------------------------


def assert_cartesian(data: Mapping[str, Any], parameters: Mapping[str, list[Any]]) -> None:
    assert data["count"] == math.prod(len(v) for v in parameters.values())
    assert list(data["designs"]) == list(parameters)
    product = list(itertools.product(*parameters.values()))
    for j, name in enumerate(parameters):
        assert data["designs"][name] == [row[j] for row in product], name
    for name in QUARTER_CAR_FIGURES:
        assert len(data[name]) == data["count"]


def test_designs_are_the_cartesian_product_last_fastest(client: TestClient) -> None:
    parameters: dict[str, list[Any]] = {  # in the schema's order of the fields
        "unsprung_mass_kg": [30.0, 45.0],
        "damping_n_s_per_m": [1000.0, 2000.0, 3000.0, 4000.0],
        "speed_m_s": [15.0, 25.0],
        "road_class": ["B", "C", "E"],
    }
    data = sweep(client, "quarter", {**QUARTER_BASE, "parameters": parameters, "optimize": False})
    assert data["count"] == 48
    assert_cartesian(data, parameters)
    assert data["feasible"] is None
    assert data["feasible_pareto_front"] is None
    assert data["optimum"] is None  # optimize false


@pytest.mark.parametrize("kind", ["quarter", "half"])
def test_designs_follow_the_request_order_of_the_parameters(client: TestClient, kind: str) -> None:
    """The last parameter of the request varies fastest, whatever the schema's field order
    (``SweepParameters.swept``: "in the request's order"); the CSV's columns follow it too."""
    if kind == "quarter":
        body: dict[str, Any] = {**QUARTER_BASE}
        parameters: dict[str, list[Any]] = {
            "road_class": ["B", "E"],
            "speed_m_s": [15.0, 25.0, 35.0],
            "damping_n_s_per_m": [1000.0, 2000.0],
            "unsprung_mass_kg": [30.0, 45.0],
        }
    else:
        body = {**HALF_BASE}
        parameters = {
            "rear.damping_n_s_per_m": [1500.0, 3000.0],
            "front.damping_n_s_per_m": [1000.0, 2000.0, 4000.0],
            "sprung_mass_kg": [1000.0, 1300.0],
        }
    body.update(parameters=parameters, optimize=False)
    data = sweep(client, kind, body)
    assert data["count"] == math.prod(len(v) for v in parameters.values())
    assert list(data["designs"]) == list(parameters)
    product = list(itertools.product(*parameters.values()))
    for j, name in enumerate(parameters):
        assert data["designs"][name] == [row[j] for row in product], name
    response = client.post(f"/api/v1/{kind}-car/sweep", json=body, headers={"accept": "text/csv"})
    header = next(csv.reader(io.StringIO(response.text)))
    assert header[: len(parameters)] == list(parameters)


# --- Pareto front, constraints, best design -----------------------------------------------------


PARETO_PARAMETERS = {
    "spring_rate_n_per_m": [12000.0, 18000.0, 26000.0, 38000.0, 55000.0],
    "damping_n_s_per_m": [500.0, 900.0, 1400.0, 2200.0, 3500.0, 5500.0],
    "unsprung_mass_kg": [30.0, 50.0],
}


def test_pareto_front_is_the_brute_force_front(client: TestClient) -> None:
    data = sweep(
        client, "quarter", {**QUARTER_BASE, "parameters": PARETO_PARAMETERS, "optimize": False}
    )
    f1, f2 = data[COMFORT["quarter"]], data[ROAD_HOLDING]
    front = data["pareto_front"]
    assert front == brute_force_front(f1, f2, [True] * data["count"])
    assert 1 < len(front) < data["count"]
    assert [f1[i] for i in front] == sorted(f1[i] for i in front)
    best = data["best"]  # no constraints: every design is feasible
    assert best["index"] == int(np.argmin(f1))
    assert best["design"] == design_at(data["designs"], best["index"])


def test_pareto_front_keeps_the_first_of_equal_designs(client: TestClient) -> None:
    body = {
        **QUARTER_BASE,
        "parameters": {"damping_n_s_per_m": [1500.0, 800.0, 1500.0, 3000.0, 800.0]},
        "optimize": False,
    }
    data = sweep(client, "quarter", body)
    f1, f2 = data[COMFORT["quarter"]], data[ROAD_HOLDING]
    assert f1[0] == f1[2] and f1[1] == f1[4]
    assert data["pareto_front"] == brute_force_front(f1, f2, [True] * 5)
    assert 2 not in data["pareto_front"] and 4 not in data["pareto_front"]


def test_half_car_pareto_front_uses_seat_and_worse_axle(client: TestClient) -> None:
    body = {
        **HALF_BASE,
        "parameters": {
            "front.spring_rate_n_per_m": [25000.0, 40000.0, 60000.0],
            "rear.damping_n_s_per_m": [1000.0, 2000.0, 4000.0, 7000.0],
        },
        "constraints": {"front.suspension_travel_rms_m": {"max": 0.0105}},
        "optimize": False,
    }
    data = sweep(client, "half", body)
    f1, f2 = data[COMFORT["half"]], data[ROAD_HOLDING]
    assert data["pareto_front"] == brute_force_front(f1, f2, [True] * data["count"])
    ok = [v <= 0.0105 for v in data["front.suspension_travel_rms_m"]]
    assert data["feasible"] == ok
    assert 0 < sum(ok) < len(ok)
    assert data["feasible_pareto_front"] == brute_force_front(f1, f2, ok)


@pytest.mark.parametrize(
    ("objective", "constraints"),
    [
        ("weighted_body_acceleration_rms_m_s2", {"suspension_travel_rms_m": {"max": 0.011}}),
        (
            "dynamic_to_static_load_ratio",
            {
                "suspension_travel_rms_m": {"max": 0.013},
                "weighted_body_acceleration_rms_m_s2": {"min": 0.8, "max": 1.1},
            },
        ),
        ("absorbed_power_w", {"lift_off_probability": {"max": 1e-6}}),
    ],
)
def test_constraints_feasible_front_and_best(
    client: TestClient, objective: str, constraints: dict[str, dict[str, float]]
) -> None:
    body = {
        **QUARTER_BASE,
        "parameters": PARETO_PARAMETERS,
        "constraints": constraints,
        "objective": objective,
        "optimize": False,
    }
    data = sweep(client, "quarter", body)
    n = data["count"]
    ok = [all(meets(data[name][i], b) for name, b in constraints.items()) for i in range(n)]
    assert data["feasible"] == ok
    assert 0 < sum(ok) < n  # the constraints bite
    f1, f2 = data[COMFORT["quarter"]], data[ROAD_HOLDING]
    assert data["feasible_pareto_front"] == brute_force_front(f1, f2, ok)
    assert data["pareto_front"] == brute_force_front(f1, f2, [True] * n)
    index = min((i for i in range(n) if ok[i]), key=lambda i: data[objective][i])
    best = data["best"]
    assert best["index"] == index
    assert best["design"] == design_at(data["designs"], index)
    assert best["figures"] == {name: data[name][index] for name in QUARTER_CAR_FIGURES}


def test_no_feasible_design_gives_no_best_and_no_optimum(client: TestClient) -> None:
    body = {
        **QUARTER_BASE,
        "parameters": {"damping_n_s_per_m": [1000.0, 2000.0], "speed_m_s": [10.0, 20.0]},
        "constraints": {"suspension_travel_rms_m": {"max": 1e-6}},
    }
    data = sweep(client, "quarter", body)
    assert data["feasible"] == [False] * 4
    assert data["feasible_pareto_front"] == []
    assert data["best"] is None
    assert data["optimum"] is None
    assert len(data["pareto_front"]) >= 1


# --- the continuous optimum -------------------------------------------------------------------


def test_optimum_is_feasible_better_than_the_grid_and_consistent(client: TestClient) -> None:
    limit = 0.012
    body = {
        **QUARTER_BASE,
        "parameters": {
            "spring_rate_n_per_m": [15000.0, 22000.0, 32000.0, 45000.0],
            "damping_n_s_per_m": [800.0, 1500.0, 2500.0, 4000.0],
        },
        "constraints": {"suspension_travel_rms_m": {"max": limit}},
    }
    data = sweep(client, "quarter", body)
    objective = COMFORT["quarter"]
    best, optimum = data["best"], data["optimum"]
    assert best is not None and optimum is not None
    assert optimum["feasible"] is True
    assert optimum["figures"]["suspension_travel_rms_m"] <= limit * (1 + RTOL)
    assert optimum["figures"][objective] <= best["figures"][objective] * (1 + 1e-12)
    assert set(optimum["design"]) == set(body["parameters"])
    for name, values in body["parameters"].items():
        assert min(values) <= optimum["design"][name] <= max(values), name
    reference = random_response(client, "quarter", single_request(body, optimum["design"]))
    assert_figures_close(optimum["figures"], reference, "the optimum")
    assert isinstance(optimum["success"], bool)
    assert isinstance(optimum["iterations"], int)
    assert isinstance(optimum["message"], str)


def test_optimum_of_half_car_matches_random_response(client: TestClient) -> None:
    body = {
        **HALF_BASE,
        "parameters": {
            "front.damping_n_s_per_m": [1000.0, 2500.0, 5000.0],
            "rear.damping_n_s_per_m": [1000.0, 2500.0, 5000.0],
        },
        "constraints": {"suspension_travel_rms_m": {"max": 0.012}},
    }
    data = sweep(client, "half", body)
    optimum = data["optimum"]
    assert optimum is not None and optimum["feasible"] is True
    assert optimum["figures"]["suspension_travel_rms_m"] <= 0.012 * (1 + RTOL)
    objective = COMFORT["half"]
    assert optimum["figures"][objective] <= data["best"]["figures"][objective] * (1 + 1e-12)
    reference = flat_figures(
        "half", random_response(client, "half", single_request(body, optimum["design"]))
    )
    assert_figures_close(optimum["figures"], reference, "the optimum")


def test_optimum_with_a_swept_road_class_keeps_the_best_design_class(
    client: TestClient,
) -> None:
    body = {
        **QUARTER_BASE,
        "parameters": {"damping_n_s_per_m": [800.0, 1500.0, 3000.0], "road_class": ["C", "D"]},
        "constraints": {"suspension_travel_rms_m": {"max": 0.02}},
    }
    data = sweep(client, "quarter", body)
    optimum, best = data["optimum"], data["best"]
    assert optimum["design"]["road_class"] == best["design"]["road_class"]
    assert 800.0 <= optimum["design"]["damping_n_s_per_m"] <= 3000.0
    assert optimum["feasible"] is True
    assert optimum["figures"][COMFORT["quarter"]] <= best["figures"][COMFORT["quarter"]]
    reference = random_response(client, "quarter", single_request(body, optimum["design"]))
    assert_figures_close(optimum["figures"], reference, "the optimum")


@pytest.mark.parametrize("limit", [0.0125, None])
def test_optimum_is_bracketed_by_a_dense_scan(client: TestClient, limit: float | None) -> None:
    """A 1-parameter sweep's optimum against 400 values of damping through the same endpoint:
    the scan's best design lies within one scan step of the optimum, and no scanned feasible
    design beats the optimum."""
    low, high = 500.0, 6000.0
    constraints = {} if limit is None else {"suspension_travel_rms_m": {"max": limit}}
    coarse = sweep(
        client,
        "quarter",
        {
            **QUARTER_BASE,
            "parameters": {"damping_n_s_per_m": [low, 2000.0, 3500.0, high]},
            "constraints": constraints,
        },
    )
    optimum = coarse["optimum"]
    assert optimum is not None and optimum["feasible"] is True
    scan_values = np.linspace(low, high, 400).tolist()
    step = scan_values[1] - scan_values[0]
    scan = sweep(
        client,
        "quarter",
        {
            **QUARTER_BASE,
            "parameters": {"damping_n_s_per_m": scan_values},
            "constraints": constraints,
            "optimize": False,
        },
    )
    objective = COMFORT["quarter"]
    found = optimum["design"]["damping_n_s_per_m"]
    assert low < found < high  # an interior optimum: the constraint or the a_w minimum
    best = scan["best"]
    assert abs(best["design"]["damping_n_s_per_m"] - found) <= step * (1 + 1e-9)
    assert optimum["figures"][objective] <= best["figures"][objective] * (1 + 1e-9)
    # and the optimum is not far below the scan's best (the scan resolves it)
    assert optimum["figures"][objective] >= best["figures"][objective] * (1 - 1e-3)
    if limit is not None:  # the travel limit is active: travel falls with damping
        np.testing.assert_allclose(optimum["figures"]["suspension_travel_rms_m"], limit, rtol=1e-5)


# --- CSV --------------------------------------------------------------------------------------


@pytest.mark.parametrize("with_constraints", [False, True])
def test_csv_rows_equal_the_json(client: TestClient, with_constraints: bool) -> None:
    body: dict[str, Any] = {
        **QUARTER_BASE,
        "parameters": {
            "spring_rate_n_per_m": [20000.0, 35000.0],
            "damping_n_s_per_m": [1000.0, 2000.0, 4000.0],
            "road_class": ["B", "D"],
        },
        "optimize": False,
    }
    if with_constraints:
        body["constraints"] = {"suspension_travel_rms_m": {"max": 0.015}}
    data = sweep(client, "quarter", body)
    response = client.post("/api/v1/quarter-car/sweep", json=body, headers={"accept": "text/csv"})
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("text/csv")
    header, *rows = list(csv.reader(io.StringIO(response.text)))
    expected = [*body["parameters"], *QUARTER_CAR_FIGURES, "pareto_front"]
    if with_constraints:
        expected.append("feasible")
    assert header == expected
    assert len(rows) == data["count"] == 12
    columns = {name: [row[j] for row in rows] for j, name in enumerate(header)}
    assert columns["road_class"] == data["designs"]["road_class"]
    for name in ("damping_n_s_per_m", "spring_rate_n_per_m"):
        assert [float(c) for c in columns[name]] == data["designs"][name]
    for name in QUARTER_CAR_FIGURES:
        assert [float(c) for c in columns[name]] == data[name], name  # shortest round trip
    front = set(data["pareto_front"])
    assert columns["pareto_front"] == ["1" if i in front else "0" for i in range(12)]
    if with_constraints:
        assert columns["feasible"] == ["1" if ok else "0" for ok in data["feasible"]]


def test_half_car_csv_has_dotted_columns(client: TestClient) -> None:
    body = {
        **HALF_BASE,
        "parameters": {"front.damping_n_s_per_m": [1500.0, 3000.0]},
        "optimize": False,
    }
    data = sweep(client, "half", body)
    response = client.post("/api/v1/half-car/sweep", json=body, headers={"accept": "text/csv"})
    assert response.status_code == 200
    header, *rows = list(csv.reader(io.StringIO(response.text)))
    assert header == ["front.damping_n_s_per_m", *HALF_CAR_FIGURES, "pareto_front"]
    for j, name in enumerate(HALF_CAR_FIGURES, start=1):
        assert [float(row[j]) for row in rows] == data[name]


# --- 422s that name the field ---------------------------------------------------------------


def _quarter(parameters: Any, **extra: Any) -> dict[str, Any]:
    return {**QUARTER_BASE, "parameters": parameters, **extra}


@pytest.mark.parametrize(
    ("body", "loc", "words"),
    [
        (_quarter({"bogus": [1.0]}), ["body", "parameters", "bogus"], ["not a known field"]),
        (_quarter({}), ["body", "parameters"], ["at least one parameter"]),
        (
            _quarter({"damping_n_s_per_m": []}),
            ["body", "parameters", "damping_n_s_per_m"],
            ["at least 1"],
        ),
        (
            _quarter({"spring_rate_n_per_m": [20000.0, -5.0]}),
            ["body", "parameters", "spring_rate_n_per_m", 1],
            ["> 0", "N/m"],
        ),
        (
            _quarter({"damping_n_s_per_m": [-1.0]}),
            ["body", "parameters", "damping_n_s_per_m", 0],
            ["≥ 0", "N·s/m"],
        ),
        (
            _quarter({"speed_m_s": [0.0]}),
            ["body", "parameters", "speed_m_s", 0],
            ["> 0", "m/s"],
        ),
        (
            _quarter({"damping_n_s_per_m": [1000.0]}, constraints={"bogus_figure": {"max": 1}}),
            ["body", "constraints", "bogus_figure"],
            ["suspension_travel_rms_m"],
        ),
        (
            _quarter({"damping_n_s_per_m": [1000.0]}, constraints={"suspension_travel_rms_m": {}}),
            ["body", "constraints", "suspension_travel_rms_m"],
            ["min", "max"],
        ),
        (
            _quarter(
                {"damping_n_s_per_m": [1000.0]},
                constraints={"suspension_travel_rms_m": {"min": 0.02, "max": 0.01}},
            ),
            ["body", "constraints", "suspension_travel_rms_m"],
            ["min", "max", "0.02", "0.01"],
        ),
        (
            _quarter({"damping_n_s_per_m": [1000.0]}, objective="bogus"),
            ["body", "objective"],
            ["weighted_body_acceleration_rms_m_s2"],
        ),
        (
            _quarter(
                {
                    "damping_n_s_per_m": np.linspace(1000.0, 3000.0, 401).tolist(),
                    "spring_rate_n_per_m": np.linspace(1e4, 5e4, 250).tolist(),
                }
            ),
            ["body", "parameters"],
            [str(MAX_FOREGROUND_DESIGNS), "100250", '"run": "background"'],
        ),
        (
            _quarter(
                {"damping_n_s_per_m": [0.0, 1500.0], "tire_damping_n_s_per_m": [0.0]},
                vehicle={**QUARTER, "damping_n_s_per_m": 0.0},
            ),
            ["body", "parameters", "damping_n_s_per_m"],
            ["damping_n_s_per_m", "undamped"],
        ),
    ],
    ids=[
        "unknown-parameter",
        "no-parameter",
        "empty-list",
        "negative-spring-rate",
        "negative-damping",
        "zero-speed",
        "unknown-constraint",
        "constraint-without-bounds",
        "min-over-max",
        "unknown-objective",
        "grid-over-foreground-limit",
        "undamped-design",
    ],
)
def test_bad_sweeps_get_422_naming_the_field(
    client: TestClient, body: dict[str, Any], loc: list[Any], words: list[str]
) -> None:
    response = client.post("/api/v1/quarter-car/sweep", json=body)
    assert response.status_code == 422, response.text
    data = strict_json(response.content)
    detail = data["detail"][0]
    assert detail["loc"][: len(loc)] == loc, detail
    for word in words:
        assert word in data["message"], (word, data["message"])


@pytest.mark.parametrize(
    ("parameters", "vehicle", "loc"),
    [
        (
            {"bogus.damping_n_s_per_m": [1.0]},
            HALF,
            ["body", "parameters", "bogus.damping_n_s_per_m"],
        ),
        (
            {"front.spring_rate_n_per_m": [-1.0]},
            HALF,
            ["body", "parameters", "front.spring_rate_n_per_m", 0],
        ),
        (  # both dampers 0 in the first design (a rear damper alone 0 is still damped)
            {"front.damping_n_s_per_m": [0.0, 1000.0]},
            {**HALF, "rear": {**HALF["rear"], "damping_n_s_per_m": 0.0}},
            ["body", "parameters", "front.damping_n_s_per_m"],
        ),
    ],
)
def test_bad_half_car_sweeps_get_422_naming_the_field(
    client: TestClient, parameters: dict[str, Any], vehicle: dict[str, Any], loc: list[Any]
) -> None:
    body = {**HALF_BASE, "vehicle": vehicle, "parameters": parameters}
    response = client.post("/api/v1/half-car/sweep", json=body)
    assert response.status_code == 422, response.text
    detail = strict_json(response.content)["detail"][0]
    assert detail["loc"][: len(loc)] == loc, detail


def test_extreme_values_are_a_422_not_a_500_or_nan(client: TestClient) -> None:
    body = _quarter(
        {
            "sprung_mass_kg": [1e-300, 400.0],
            "spring_rate_n_per_m": [1e10],
            "damping_n_s_per_m": [1e9],
        }
    )
    response = client.post("/api/v1/quarter-car/sweep", json=body)
    assert response.status_code in (200, 422), response.text
    strict_json(response.content)  # no NaN/Infinity either way


# --- OpenAPI ----------------------------------------------------------------------------------


def test_operation_ids(client: TestClient) -> None:
    spec = strict_json(client.get("/api/v1/openapi.json").content)
    ids = {
        (method, path): operation.get("operationId")
        for path, methods in spec["paths"].items()
        for method, operation in methods.items()
    }
    assert ids[("post", "/api/v1/quarter-car/sweep")] == "quarter_car_sweep"
    assert ids[("post", "/api/v1/half-car/sweep")] == "half_car_sweep"
    assert ids[("get", "/api/v1/jobs/{job_id}")] == "job_status"
    assert ids[("get", "/api/v1/jobs/{job_id}/result")] == "job_result"
    assert ids[("delete", "/api/v1/jobs/{job_id}")] == "job_delete"
