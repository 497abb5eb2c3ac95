"""Background sweeps: ``"run": "background"``, ``/api/v1/jobs/{id}`` and its result.

The reference of a background job's answer is the foreground answer of the same request (the
in-process numpy path, itself checked design by design against the single-design random-response
endpoints in ``test_sweep_api.py``), and ``olley.physics.sweeps`` evaluated in process for the
Dask engine. The job store lives on disk, so a second app on the same ``jobs_dir`` stands for
another API worker.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from olley.api.config import Settings
from olley.api.jobs import runner as jobs
from olley.api.jobs.engine import DaskEngine
from olley.api.main import create_app
from olley.api.services import sweeps as api_sweeps
from olley.physics import sweeps as core_sweeps
from olley_shared.schemas.sweep import QuarterCarSweepRequest
from olley_shared.vocabulary import MAX_BACKGROUND_DESIGNS, QUARTER_CAR_FIGURES

from tests.api.conftest import TestClient, strict_json

QUARTER: dict[str, Any] = {
    "sprung_mass_kg": 400.0,
    "unsprung_mass_kg": 40.0,
    "spring_rate_n_per_m": 20000.0,
    "tire_rate_n_per_m": 200000.0,
    "damping_n_s_per_m": 1500.0,
}  # an assumed passenger-car corner
BODY: dict[str, Any] = {
    "vehicle": QUARTER,
    "road": {"kind": "iso8608", "road_class": "C"},
    "speed_m_s": 20.0,
    "parameters": {
        "spring_rate_n_per_m": [15000.0, 22000.0, 32000.0, 45000.0],
        "damping_n_s_per_m": [800.0, 1500.0, 2500.0, 4000.0, 6000.0],
        "speed_m_s": [15.0, 25.0],
    },
    "constraints": {"suspension_travel_rms_m": {"max": 0.012}},
}  # 40 designs
POLL_TIMEOUT_S = 30.0


@pytest.fixture(autouse=True)
def _shared_engines() -> Iterator[None]:
    """Forget (and close) the stores and engines the test's apps cached in ``jobs._SHARED``."""
    before = set(jobs._SHARED)
    yield
    for key in set(jobs._SHARED) - before:
        _, engine = jobs._SHARED.pop(key)
        if isinstance(engine, DaskEngine):
            engine.close()


def app_client(jobs_dir: Path, **settings: Any) -> TestClient:
    options: dict[str, Any] = {"sweep_engine": "local", **settings}
    app = create_app(Settings(jobs_dir=str(jobs_dir), **options))
    return TestClient(app, raise_server_exceptions=False)


def submit(client: TestClient, body: dict[str, Any]) -> str:
    response = client.post("/api/v1/quarter-car/sweep", json={**body, "run": "background"})
    assert response.status_code == 202, response.text
    accepted = strict_json(response.content)
    job_id = accepted["job_id"]
    assert accepted["status_url"] == f"/api/v1/jobs/{job_id}"
    assert response.headers["location"] == accepted["status_url"]
    return str(job_id)


def poll(client: TestClient, job_id: str) -> list[dict[str, Any]]:
    """Every status seen until the job is done or failed."""
    seen: list[dict[str, Any]] = []
    deadline = time.monotonic() + POLL_TIMEOUT_S
    while time.monotonic() < deadline:
        response = client.get(f"/api/v1/jobs/{job_id}")
        assert response.status_code == 200, response.text
        seen.append(strict_json(response.content))
        if seen[-1]["state"] in ("done", "failed"):
            return seen
        time.sleep(0.01)
    raise AssertionError(f"job {job_id} not finished after {POLL_TIMEOUT_S} s: {seen[-1]}")


def job_thread(job_id: str) -> threading.Thread | None:
    return next((t for t in threading.enumerate() if t.name == f"olley-sweep-{job_id[:8]}"), None)


def foreground(client: TestClient, body: dict[str, Any], csv: bool = False) -> Any:
    headers = {"accept": "text/csv"} if csv else {}
    response = client.post("/api/v1/quarter-car/sweep", json=body, headers=headers)
    assert response.status_code == 200, response.text
    return response.text if csv else strict_json(response.content)


# --- local engine -------------------------------------------------------------------------------


def test_background_job_gives_the_foreground_answer(tmp_path: Path) -> None:
    client = app_client(tmp_path, sweep_chunk_designs=3)  # 14 chunks
    job_id = submit(client, BODY)
    seen = poll(client, job_id)
    states = [s["state"] for s in seen]
    assert set(states) <= {"queued", "running", "done"}
    assert states[-1] == "done"
    progress = [s["progress"] for s in seen]
    assert progress == sorted(progress)  # never goes back
    assert all(0.0 <= p <= 1.0 for p in progress)
    final = seen[-1]
    assert final["progress"] == 1.0
    assert final["count"] == 40
    assert final["error"] is None
    assert final["result_url"] == f"/api/v1/jobs/{job_id}/result"
    assert all(s["result_url"] is None for s in seen[:-1])

    result = client.get(final["result_url"])
    assert result.status_code == 200, result.text
    assert result.headers["content-type"].startswith("application/json")
    answer = strict_json(result.content)
    assert answer == foreground(client, BODY)  # exactly, optimum included
    assert answer["optimum"] is not None and answer["best"] is not None
    csv = client.get(final["result_url"], headers={"accept": "text/csv"})
    assert csv.status_code == 200
    assert csv.headers["content-type"].startswith("text/csv")
    assert csv.text == foreground(client, BODY, csv=True)

    # another worker on the same jobs directory (its own store: other settings, same directory)
    other = app_client(tmp_path, sweep_engine="dask", sweep_chunk_designs=7)
    status = other.get(f"/api/v1/jobs/{job_id}")
    assert status.status_code == 200
    assert strict_json(status.content) == {k: final[k] for k in strict_json(status.content)}
    assert strict_json(other.get(final["result_url"]).content) == answer
    assert other.get(final["result_url"], headers={"accept": "text/csv"}).text == csv.text

    # delete (from the other worker): gone for both
    assert other.delete(f"/api/v1/jobs/{job_id}").status_code == 204
    assert not (tmp_path / job_id).exists()
    for c in (client, other):
        assert c.get(f"/api/v1/jobs/{job_id}").status_code == 404
        assert c.get(f"/api/v1/jobs/{job_id}/result").status_code == 404
        assert c.delete(f"/api/v1/jobs/{job_id}").status_code == 404


def test_half_car_background_job_gives_the_foreground_answer(tmp_path: Path) -> None:
    client = app_client(tmp_path, sweep_chunk_designs=2)
    half = {
        "vehicle": {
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
        },
        "road": {"kind": "iso8608", "road_class": "D"},
        "speed_m_s": 20.0,
        "parameters": {
            "front.damping_n_s_per_m": [1500.0, 3000.0, 6000.0],
            "road_class": ["B", "D"],
        },
    }
    response = client.post("/api/v1/half-car/sweep", json={**half, "run": "background"})
    assert response.status_code == 202, response.text
    job_id = strict_json(response.content)["job_id"]
    assert poll(client, job_id)[-1]["state"] == "done"
    answer = strict_json(client.get(f"/api/v1/jobs/{job_id}/result").content)
    expected = client.post("/api/v1/half-car/sweep", json=half)
    assert answer == strict_json(expected.content)


def test_unknown_jobs_are_404(tmp_path: Path) -> None:
    client = app_client(tmp_path)
    for job_id in ("0123456789abcdef0123456789abcdef", "not-a-job", "..%2F..%2Fetc"):
        assert client.get(f"/api/v1/jobs/{job_id}").status_code == 404
        assert client.get(f"/api/v1/jobs/{job_id}/result").status_code == 404
        assert client.delete(f"/api/v1/jobs/{job_id}").status_code == 404
    response = client.delete("/api/v1/jobs/0123456789abcdef0123456789abcdef")
    assert "0123456789abcdef0123456789abcdef" in strict_json(response.content)["message"]


def slow_body(designs: int) -> dict[str, Any]:
    """A sweep of ``designs`` damping values (with one design per chunk: a few ms each)."""
    return {
        **BODY,
        "parameters": {"damping_n_s_per_m": np.linspace(500.0, 6000.0, designs).tolist()},
        "constraints": {},
        "optimize": False,
    }


def test_result_of_a_running_job_is_409_then_200(tmp_path: Path) -> None:
    client = app_client(tmp_path, sweep_chunk_designs=1)
    job_id = submit(client, slow_body(300))
    early = client.get(f"/api/v1/jobs/{job_id}/result")
    assert early.status_code == 409, early.text
    message = strict_json(early.content)["message"]
    assert "not done" in message
    status = strict_json(client.get(f"/api/v1/jobs/{job_id}").content)
    assert status["state"] in ("queued", "running")
    assert status["result_url"] is None
    assert status["progress"] < 1.0
    seen = poll(client, job_id)
    progress = [s["progress"] for s in seen]
    assert progress == sorted(progress)
    assert len(set(progress)) > 3  # it advanced chunk by chunk
    assert seen[-1]["state"] == "done"
    late = client.get(f"/api/v1/jobs/{job_id}/result")
    assert late.status_code == 200
    # one design per chunk: the batched arithmetic rounds differently with the batch's size
    # (to an ulp for a_w, more for the lift-off tail); the rest is the foreground's exactly
    answer, expected = strict_json(late.content), foreground(client, slow_body(300))
    for name in QUARTER_CAR_FIGURES:
        np.testing.assert_allclose(answer.pop(name), expected.pop(name), rtol=1e-12, err_msg=name)
    assert answer == expected


def test_deleting_a_running_job_stops_it(tmp_path: Path) -> None:
    """DELETE of a running job: 204, then 404, its thread stops at the next chunk and no result
    (nor any file of the job) appears. Done a few times: it must hold however the DELETE falls
    between the job's writes of its progress."""
    client = app_client(tmp_path, sweep_chunk_designs=1)
    for attempt in range(6):
        job_id = submit(client, slow_body(400))
        time.sleep(0.02 + 0.01 * attempt)
        status = client.get(f"/api/v1/jobs/{job_id}")
        assert status.status_code == 200
        assert strict_json(status.content)["state"] in ("queued", "running")
        assert client.delete(f"/api/v1/jobs/{job_id}").status_code == 204
        thread = job_thread(job_id)
        if thread is not None:
            thread.join(timeout=0.5)  # the next chunk is a few ms away; the job ~1.5 s
            assert not thread.is_alive(), f"attempt {attempt}: the job goes on after DELETE"
        assert not (tmp_path / job_id).exists(), (
            f"attempt {attempt}: {sorted(p.name for p in (tmp_path / job_id).iterdir())} "
            "left after DELETE"
        )
        response = client.get(f"/api/v1/jobs/{job_id}")
        assert response.status_code == 404, f"attempt {attempt}: {response.status_code}"
        assert client.get(f"/api/v1/jobs/{job_id}/result").status_code == 404
    assert not list(tmp_path.rglob("result.npz"))


def test_failing_job_names_the_damping_field(tmp_path: Path) -> None:
    client = app_client(tmp_path, sweep_chunk_designs=2)
    body = {
        **BODY,
        "vehicle": {**QUARTER, "damping_n_s_per_m": 0.0},
        "parameters": {
            "spring_rate_n_per_m": [20000.0, 30000.0],
            "damping_n_s_per_m": [1000.0, 0.0, 2000.0],
            "tire_damping_n_s_per_m": [0.0],
        },
    }
    job_id = submit(client, body)
    seen = poll(client, job_id)
    final = seen[-1]
    assert final["state"] == "failed"
    assert final["result_url"] is None
    assert "damping_n_s_per_m" in final["error"]
    assert "undamped" in final["error"]
    assert [s["progress"] for s in seen] == sorted(s["progress"] for s in seen)
    result = client.get(f"/api/v1/jobs/{job_id}/result")
    assert result.status_code == 409
    assert "failed" in strict_json(result.content)["message"]
    # the same request in the foreground: the 422 that names the field
    response = client.post("/api/v1/quarter-car/sweep", json=body)
    assert response.status_code == 422
    assert strict_json(response.content)["detail"][0]["loc"] == [
        "body",
        "parameters",
        "damping_n_s_per_m",
    ]
    assert client.delete(f"/api/v1/jobs/{job_id}").status_code == 204


def test_background_grid_over_its_limit_is_422(tmp_path: Path) -> None:
    client = app_client(tmp_path)
    body = {
        **BODY,
        "run": "background",
        "parameters": {
            "spring_rate_n_per_m": np.linspace(1e4, 5e4, 2001).tolist(),
            "damping_n_s_per_m": np.linspace(500.0, 6000.0, 1000).tolist(),
        },
    }
    response = client.post("/api/v1/quarter-car/sweep", json=body)
    assert response.status_code == 422, response.text
    data = strict_json(response.content)
    assert data["detail"][0]["loc"] == ["body", "parameters"]
    assert str(MAX_BACKGROUND_DESIGNS) in data["message"]
    assert "2001000" in data["message"]
    assert not any(tmp_path.iterdir())  # no job was created


# --- Dask -------------------------------------------------------------------------------------


@pytest.mark.slow
def test_dask_engine_matches_the_numpy_path(tmp_path: Path) -> None:
    """A background sweep on a real LocalCluster of two worker processes: the same figures as the
    in-process numpy path (``olley.physics.sweeps.run_sweep`` and the foreground endpoint) to
    1e-12, and progress advancing chunk by chunk."""
    chunk = 6
    client = app_client(tmp_path, sweep_engine="dask", dask_workers=2, sweep_chunk_designs=chunk)
    job_id = submit(client, BODY)  # 40 designs: 7 chunks
    seen = poll(client, job_id)
    assert seen[-1]["state"] == "done", seen[-1]
    progress = [s["progress"] for s in seen]
    assert progress == sorted(progress) and progress[-1] == 1.0
    answer = strict_json(client.get(f"/api/v1/jobs/{job_id}/result").content)

    engines = [e for _, e in jobs._SHARED.values() if isinstance(e, DaskEngine) and e.workers]
    assert len(engines) == 1
    engine = engines[0]
    assert engine.workers == 2
    assert len(engine.client().scheduler_info()["workers"]) == 2

    # the in-process numpy path
    plan = api_sweeps.plan(QuarterCarSweepRequest.model_validate(BODY))
    reference = core_sweeps.run_sweep(
        plan.evaluate,
        plan.base,
        plan.parameters,
        plan.comfort,
        plan.objective,
        plan.limits,
        plan.optimise,
    )
    for name in QUARTER_CAR_FIGURES:
        np.testing.assert_allclose(answer[name], reference.figures[name], rtol=1e-12, err_msg=name)
    assert answer["pareto_front"] == reference.pareto_front
    assert answer["feasible"] == reference.feasible.tolist()
    assert answer["feasible_pareto_front"] == reference.feasible_pareto_front
    assert answer["best"]["index"] == reference.best
    assert reference.optimum is not None
    for name, value in reference.optimum.design.items():
        if name in answer["optimum"]["design"]:
            np.testing.assert_allclose(answer["optimum"]["design"][name], value, rtol=1e-12)
    fore = foreground(client, BODY)
    for name in QUARTER_CAR_FIGURES:
        np.testing.assert_allclose(answer[name], fore[name], rtol=1e-12, err_msg=name)

    # the engine itself: every chunk a task, joined in order, progress after each
    designs = core_sweeps.grid_designs(plan.base, plan.parameters)
    calls: list[tuple[int, int]] = []
    figures = engine.evaluate(
        plan.evaluate,
        designs,
        chunk,
        lambda done, total: calls.append((done, total)),
        lambda: False,
    )
    assert calls == [(i, 7) for i in range(1, 8)]
    local = plan.evaluate(designs)
    for name in QUARTER_CAR_FIGURES:
        np.testing.assert_allclose(figures[name], local[name], rtol=1e-12, err_msg=name)


# --- what a script meets ------------------------------------------------------------------------


def test_a_waiting_job_says_when_to_ask_again_and_a_done_one_does_not(tmp_path: Path) -> None:
    client = app_client(tmp_path, sweep_chunk_designs=1)
    job_id = submit(client, slow_body(300))
    running = client.get(f"/api/v1/jobs/{job_id}")
    assert strict_json(running.content)["state"] in ("queued", "running")
    assert running.headers["retry-after"] == "1"
    early = client.get(f"/api/v1/jobs/{job_id}/result")
    assert early.status_code == 409 and early.headers["retry-after"] == "1"
    seen = poll(client, job_id)
    # at most 4 decimals: 0.245, never 0.24500000000000002
    assert all(round(s["progress"], 4) == s["progress"] for s in seen)
    assert "retry-after" not in client.get(f"/api/v1/jobs/{job_id}").headers


def test_the_result_validates_against_its_documented_schema(tmp_path: Path) -> None:
    from olley_shared.schemas.sweep import QuarterCarSweepResponse

    spec = create_app().openapi()
    content = spec["paths"]["/api/v1/jobs/{job_id}/result"]["get"]["responses"]["200"]["content"]
    refs = {
        item["$ref"].rsplit("/", 1)[-1] for item in content["application/json"]["schema"]["anyOf"]
    }
    assert refs == {"QuarterCarSweepResponse", "HalfCarSweepResponse"}
    client = app_client(tmp_path)
    job_id = submit(client, BODY)
    assert poll(client, job_id)[-1]["state"] == "done"
    result = client.get(f"/api/v1/jobs/{job_id}/result")
    QuarterCarSweepResponse.model_validate_json(result.content)


def test_every_422_is_olleys_own_error_body() -> None:
    spec = create_app().openapi()
    assert "HTTPValidationError" not in spec["components"]["schemas"]
    for path, operations in spec["paths"].items():
        for method, operation in operations.items():
            error = operation["responses"].get("422")
            if error is not None:
                schema = error["content"]["application/json"]["schema"]
                assert schema == {"$ref": "#/components/schemas/ErrorResponse"}, (method, path)


def _done_job(tmp_path: Path) -> tuple[TestClient, str, dict[str, Any]]:
    client = app_client(tmp_path)
    job_id = submit(client, BODY)
    assert poll(client, job_id)[-1]["state"] == "done"
    answer = strict_json(client.get(f"/api/v1/jobs/{job_id}/result").content)
    return client, job_id, answer


def test_the_result_as_parquet_is_the_json_answer_as_a_table(tmp_path: Path) -> None:
    """Reference: the JSON answer of the same job, read back with pyarrow's own reader."""
    import io

    import pyarrow.parquet as pq

    client, job_id, answer = _done_job(tmp_path)
    response = client.get(
        f"/api/v1/jobs/{job_id}/result", headers={"accept": "application/vnd.apache.parquet"}
    )
    assert response.status_code == 200
    assert response.headers["content-type"] == "application/vnd.apache.parquet"
    table = pq.read_table(io.BytesIO(response.content)).to_pydict()
    for name, values in answer["designs"].items():
        assert table[name] == values
    for name in QUARTER_CAR_FIGURES:
        assert table[name] == answer[name]  # float64 both ways: equal to the bit
    front = set(answer["pareto_front"])
    assert table["pareto_front"] == [i in front for i in range(answer["count"])]
    assert table["feasible"] == answer["feasible"]


def test_a_table_of_two_columns_of_the_front_only(tmp_path: Path) -> None:
    client, job_id, answer = _done_job(tmp_path)
    fields = "damping_n_s_per_m,weighted_body_acceleration_rms_m_s2"
    response = client.get(
        f"/api/v1/jobs/{job_id}/result?fields={fields}&front_only=true",
        headers={"accept": "text/csv"},
    )
    assert response.status_code == 200, response.text
    lines = response.text.strip().splitlines()
    assert lines[0] == fields
    front = sorted(answer["pareto_front"])
    assert len(lines) == 1 + len(front)
    for line, i in zip(lines[1:], front, strict=True):
        damping, comfort = map(float, line.split(","))
        assert damping == answer["designs"]["damping_n_s_per_m"][i]
        assert comfort == answer["weighted_body_acceleration_rms_m_s2"][i]


def test_table_options_are_refused_where_they_cannot_apply(tmp_path: Path) -> None:
    client, job_id, _ = _done_job(tmp_path)
    url = f"/api/v1/jobs/{job_id}/result"
    unknown = client.get(f"{url}?fields=nope", headers={"accept": "text/csv"})
    assert unknown.status_code == 422
    message = strict_json(unknown.content)["message"]
    assert message.startswith("query.fields: 'nope' is not a column")
    assert "weighted_body_acceleration_rms_m_s2" in message and "pareto_front" in message
    json_front = client.get(f"{url}?front_only=true")
    assert json_front.status_code == 422
    assert "text/csv" in strict_json(json_front.content)["message"]


def test_the_result_documents_its_three_formats() -> None:
    spec = create_app().openapi()
    content = spec["paths"]["/api/v1/jobs/{job_id}/result"]["get"]["responses"]["200"]["content"]
    assert set(content) == {"application/json", "text/csv", "application/vnd.apache.parquet"}
