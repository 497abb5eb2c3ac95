"""The API client's sweep and job methods against the real API app, in-process (no network):
the shared request models go out by their public (dotted) names, answers and jobs come back as
the shared models; a job is followed, fetched and deleted; sweeps are never cached."""

from __future__ import annotations

import tempfile
import time
import warnings

import pytest
from fastapi.testclient import TestClient
from olley.api.config import Settings
from olley.api.main import create_app
from olley_shared.schemas.quarter_car import QuarterCarVehicle
from olley_shared.schemas.sweep import (
    HalfCarSweepRequest,
    HalfCarSweepResponse,
    JobStatus,
    QuarterCarSweepRequest,
    QuarterCarSweepResponse,
)
from olley_ui import setup as su
from olley_ui.client import ApiRejected, OlleyApi, api_path

QUARTER = QuarterCarSweepRequest.model_validate(
    {
        "vehicle": QuarterCarVehicle(
            sprung_mass_kg=400.0,
            unsprung_mass_kg=40.0,
            spring_rate_n_per_m=20000.0,
            tire_rate_n_per_m=200000.0,
            damping_n_s_per_m=1500.0,
        ),
        "road": {"kind": "iso8608", "road_class": "C"},
        "speed_m_s": 20.0,
        "parameters": {"damping_n_s_per_m": [800.0, 1500.0, 3000.0]},
    }
)
HALF = HalfCarSweepRequest.model_validate(
    {
        "vehicle": su.Setup().vehicle,
        "road": {"kind": "iso8608", "road_class": "C"},
        "speed_m_s": 20.0,
        "parameters": {
            "front.damping_n_s_per_m": [1000.0, 2000.0, 4000.0],
            "rear.spring_rate_n_per_m": [30000.0, 45000.0],
        },
        "constraints": {"suspension_travel_rms_m": {"max": 0.015}},
    }
)


@pytest.fixture(scope="module")
def http() -> TestClient:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        settings = Settings(sweep_engine="local", jobs_dir=tempfile.mkdtemp(prefix="olley-jobs-"))
        return TestClient(create_app(settings))


def _done(api: OlleyApi, status_url: str) -> JobStatus:
    deadline = time.monotonic() + 30.0
    while True:
        status = api.job_status(status_url)
        if status.state in ("done", "failed"):
            return status
        assert time.monotonic() < deadline, status
        time.sleep(0.05)


def test_api_paths_of_the_links_the_api_gives() -> None:
    assert api_path("/jobs/abc") == "/jobs/abc"
    assert api_path("/api/v1/jobs/abc/result") == "/jobs/abc/result"
    assert api_path("http://127.0.0.1:8000/api/v1/jobs/abc") == "/jobs/abc"


def test_a_half_car_sweep_in_the_request_by_its_dotted_names(http: TestClient) -> None:
    api = OlleyApi("http://testserver", http=http)  # with its cache
    answer = api.half_car_sweep(HALF)
    assert isinstance(answer, HalfCarSweepResponse) and answer.count == 6
    assert answer.designs["front.damping_n_s_per_m"] == [1000.0] * 2 + [2000.0] * 2 + [4000.0] * 2
    direct = http.post(
        "/api/v1/half-car/sweep", json=HALF.model_dump(mode="json", by_alias=True)
    ).json()
    assert answer.model_dump(mode="json", by_alias=True) == direct
    assert answer.feasible is not None and answer.best is not None
    # A sweep is asked for every time (its answers are large): never from the cache.
    sent = api.requests_sent
    api.half_car_sweep(HALF)
    assert api.requests_sent == sent + 1 and api.cache_hits == 0
    # A request that says "background" still runs in the request with this method.
    background = HALF.model_copy(update={"run": "background"})
    assert api.half_car_sweep(background).designs == answer.designs


def test_a_half_car_job_is_followed_fetched_and_deleted(http: TestClient) -> None:
    api = OlleyApi("http://testserver", http=http)
    job = api.submit_half_car_sweep(HALF)  # "foreground" in the model: sent as a job
    assert job.status_url == f"/api/v1/jobs/{job.job_id}"
    status = _done(api, job.status_url)
    assert status.state == "done" and status.progress == 1.0 and status.count == 6
    assert status.result_url is not None
    result = api.half_car_job_result(status.result_url)
    assert result.model_dump() == api.half_car_sweep(HALF).model_dump()
    api.delete_job(job.status_url)
    for ask in (lambda: api.job_status(job.status_url), lambda: api.delete_job(job.status_url)):
        with pytest.raises(ApiRejected) as gone:
            ask()
        assert gone.value.status_code == 404
    # A second submission is a new job (a job is never taken from the cache).
    again = api.submit_half_car_sweep(HALF)
    assert again.job_id != job.job_id
    api.delete_job(again.status_url)


def test_the_quarter_car_sweep_and_its_job(http: TestClient) -> None:
    api = OlleyApi("http://testserver", http=http)
    answer = api.quarter_car_sweep(QUARTER)
    assert isinstance(answer, QuarterCarSweepResponse) and answer.count == 3
    job = api.submit_quarter_car_sweep(QUARTER)
    status = _done(api, job.status_url)
    assert status.result_url is not None
    assert api.quarter_car_job_result(status.result_url).model_dump() == answer.model_dump()
    api.delete_job(job.status_url)


def test_a_refused_sweep_says_the_api_message(http: TestClient) -> None:
    api = OlleyApi("http://testserver", http=http)
    bad = HALF.model_copy(update={"speed_m_s": 500.0})  # past the schema's 200 m/s
    with pytest.raises(ApiRejected) as refused:
        api.half_car_sweep(bad)
    assert refused.value.status_code == 422 and "speed_m_s" in refused.value.message
