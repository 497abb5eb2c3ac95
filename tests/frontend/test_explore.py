"""The Explore tab against the API app in-process (no browser, no network): the sweep request the
tab builds, the carpet it draws (lines of constant parameter, the Pareto front, the designs
beyond the travel limit, the current design and the optimum), the background path with its
progress and its cancellation, and the tab's explorer on a real viser GUI.

The references are independent: the API's own answer to the request, and for single designs the
API's ``/half-car/random-response`` of the same car.
"""

from __future__ import annotations

import contextlib
import dataclasses
import itertools
import tempfile
import time
import warnings
from collections.abc import Iterator, Mapping
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
import viser
from fastapi.testclient import TestClient
from olley.api.config import Settings
from olley.api.main import create_app
from olley_shared.schemas.random_response import HalfCarRandomResponse
from olley_shared.schemas.sweep import HalfCarSweepResponse, JobAccepted
from olley_ui import layout
from olley_ui import setup as su
from olley_ui.client import ApiRejected, OlleyApi
from olley_ui.explore import carpet as xc
from olley_ui.explore import inputs as xi
from olley_ui.explore import panel as xp
from olley_ui.explore import runs as xr

from tests.e2e.harness import free_port

LIMITED = su.set_values(su.Setup(), {"speed_m_s": 40 / 3.6, "iso8608.road_class": "D"})
"""Class D at 40 km/h: the default 20 mm travel limit binds inside the default grid (rear
spring × rear damper), so some designs are beyond it and the optimum lies on it."""


@pytest.fixture(scope="module")
def http() -> TestClient:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        # background sweeps in the API's own process, in a directory of their own
        settings = Settings(sweep_engine="local", jobs_dir=tempfile.mkdtemp(prefix="olley-jobs-"))
        return TestClient(create_app(settings))


@pytest.fixture(scope="module")
def api(http: TestClient) -> OlleyApi:
    return OlleyApi("http://testserver", http=http, cache_size=0)


def _direct(http: TestClient, request: Any) -> HalfCarSweepResponse:
    """The API's answer to a sweep request, posted as a script would (JSON by the public names)."""
    body = request.model_dump(mode="json", by_alias=True)
    response = http.post("/api/v1/half-car/sweep", json=body)
    assert response.status_code == 200, response.text
    return HalfCarSweepResponse.model_validate_json(response.content)


def _random_response(
    http: TestClient, setup: su.Setup, inputs: xi.SweepInputs
) -> HalfCarRandomResponse:
    """One design's figures from the API's random response (seat over the CG, 0.01-10 cycle/m)."""
    body = {
        "vehicle": setup.vehicle.model_dump(mode="json"),
        "road": {"kind": "iso8608", "road_class": inputs.road_class},
        "speed_m_s": inputs.speed_m_s,
        "seat_position_m": 0.0,
        "n_min_cycles_per_m": 0.01,
        "n_max_cycles_per_m": 10.0,
        "include_psd": False,
    }
    response = http.post("/api/v1/half-car/random-response", json=body)
    assert response.status_code == 200, response.text
    return HalfCarRandomResponse.model_validate_json(response.content)


def _assert_figures_of(http: TestClient, design: xc.Design, setup: su.Setup, inputs: Any) -> None:
    """The design's point is the random response of the setup's car with its values."""
    rr = _random_response(http, su.set_values(setup, design.values), inputs)
    worse_load = max(rr.front.dynamic_to_static_load_ratio, rr.rear.dynamic_to_static_load_ratio)
    worse_travel = max(rr.front.suspension_travel_rms_m, rr.rear.suspension_travel_rms_m)
    np.testing.assert_allclose(design.comfort, rr.weighted_seat_acceleration_rms_m_s2, rtol=1e-9)
    np.testing.assert_allclose(design.road_holding, worse_load, rtol=1e-9)
    np.testing.assert_allclose(design.travel_m, worse_travel, rtol=1e-9)


# --- The request ---------------------------------------------------------------------------------


def test_the_request_sweeps_two_sliders_by_their_dotted_names(
    http: TestClient, api: OlleyApi
) -> None:
    setup = su.Setup()
    inputs = xi.default_inputs(setup)
    assert (inputs.first.path, inputs.second.path) == xi.DEFAULT_PARAMETERS
    request = xi.sweep_request(setup, inputs)
    swept = request.parameters.swept()
    assert list(swept) == ["rear.spring_rate_n_per_m", "rear.damping_n_s_per_m"]
    # ½× to 2× the current 46 kN/m and 2800 N·s/m, 12 values each, on the sliders' steps, in SI.
    springs, dampers = swept["rear.spring_rate_n_per_m"], swept["rear.damping_n_s_per_m"]
    assert len(springs) == 12 and springs[0] == 23000.0 and springs[-1] == 92000.0
    assert len(dampers) == 12 and dampers[0] == 1400.0 and dampers[-1] == 5600.0
    assert all(k % 500.0 == 0.0 for k in springs) and all(c % 50.0 == 0.0 for c in dampers)
    assert np.ptp(np.diff(springs)) <= 500.0 and np.ptp(np.diff(dampers)) <= 50.0  # even
    assert request.vehicle == setup.vehicle
    assert request.road.model_dump() == {"kind": "iso8608", "road_class": "C"}
    assert request.speed_m_s == setup.speed_m_s and request.seat_position_m == 0.0
    assert (request.n_min_cycles_per_m, request.n_max_cycles_per_m) == (0.01, 10.0)
    assert {k: v.model_dump() for k, v in request.constraints.items()} == {
        "suspension_travel_rms_m": {"min": None, "max": 0.02}
    }
    assert request.objective == "weighted_seat_acceleration_rms_m_s2"
    assert request.optimize and request.run == "foreground"
    answer = api.half_car_sweep(request)  # by the public names: the API takes it as sent
    assert answer.count == 144
    assert answer.designs["rear.spring_rate_n_per_m"][:13] == [23000.0] * 12 + [springs[1]]
    # The current design alone: the two parameters at the setup's values, no optimum.
    current = xi.current_request(setup, inputs)
    assert current.parameters.swept() == {
        "rear.spring_rate_n_per_m": [46000.0],
        "rear.damping_n_s_per_m": [2800.0],
    }
    assert not current.optimize and current.run == "foreground"


def test_every_slider_of_the_car_can_be_swept(api: OlleyApi) -> None:
    assert len(xi.PARAMETER_PATHS) == 12  # the body's four, each axle's four
    assert set(xi.PARAMETER_LABELS.values()) == set(xi.PARAMETER_PATHS)
    assert xi.parameter_label("vehicle.rear.tire_rate_n_per_m") == "Rear tire k_tr"
    setup = su.Setup()
    paths = xi.PARAMETER_PATHS
    for first, second in zip(paths, paths[1:] + paths[:1], strict=True):
        inputs = xi.SweepInputs(
            xi.default_axis(setup, first, 2),
            xi.default_axis(setup, second, 2),
            "C",
            setup.speed_m_s,
            None,
        )
        answer = api.half_car_sweep(xi.sweep_request(setup, inputs))
        assert answer.count == 4
        assert set(answer.designs) == {xi.sweep_name(first), xi.sweep_name(second)}
        assert xi.setup_path(xi.sweep_name(first)) == first


def test_inputs_that_make_no_sweep_are_said_in_words() -> None:
    setup = su.Setup()
    good = xi.default_inputs(setup)
    spring = good.first
    cases = {
        "two different parameters": dataclasses.replace(good, second=spring),
        "from low to high": dataclasses.replace(
            good, first=dataclasses.replace(spring, low=50.0, high=40.0)
        ),
        "2 to 25 values, not 26": dataclasses.replace(
            good, first=dataclasses.replace(spring, count=26)
        ),
        "narrower than two steps": dataclasses.replace(
            good, first=dataclasses.replace(spring, low=40.0, high=40.2)
        ),
        "greater than 0": dataclasses.replace(  # the shared schema's bound, before sending
            good, first=dataclasses.replace(spring, low=-10.0, high=40.0)
        ),
    }
    for words, inputs in cases.items():
        with pytest.raises(xi.SweepInputError, match=words):
            xi.sweep_request(setup, inputs)


def test_no_travel_limit_is_no_constraint_and_the_front_of_all_designs(api: OlleyApi) -> None:
    inputs = dataclasses.replace(xi.default_inputs(LIMITED), travel_limit_m=None)
    request = xi.sweep_request(LIMITED, inputs)
    assert request.constraints == {}
    answer = api.half_car_sweep(request)
    carpet = xc.make_carpet(request, inputs, answer)
    assert carpet.front == tuple(answer.pareto_front)
    assert all(d.feasible for d in carpet.designs)
    assert not [t for t in xc.carpet_traces(carpet) if t.color == xc.GREY]


# --- The carpet ----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def limited(http: TestClient, api: OlleyApi) -> tuple[xc.Carpet, HalfCarSweepResponse]:
    inputs = xi.default_inputs(LIMITED)
    request = xi.sweep_request(LIMITED, inputs)
    answer = api.half_car_sweep(request)
    current = api.half_car_sweep(xi.current_request(LIMITED, inputs))
    return xc.make_carpet(request, inputs, answer, current), _direct(http, request)


def test_lines_of_constant_value_of_each_parameter(
    http: TestClient, limited: tuple[xc.Carpet, HalfCarSweepResponse]
) -> None:
    carpet, direct = limited
    springs, dampers = (direct.designs[xi.sweep_name(p)] for p in carpet.paths)
    comfort, holding = xc.figure(direct, xi.COMFORT), xc.figure(direct, xi.ROAD_HOLDING)
    for family, (held, along) in enumerate(((springs, dampers), (dampers, springs))):
        lines = [ln for ln in carpet.lines if ln.family == family]
        assert len(lines) == 12  # one line per value of the parameter held
        assert [ln.value for ln in lines] == sorted(set(held))
        covered = sorted(k for ln in lines for k in ln.indices)
        assert covered == list(range(direct.count))  # each design once per family
        for ln in lines:
            assert len(ln.indices) == 12
            assert {held[k] for k in ln.indices} == {ln.value}
            assert [along[k] for k in ln.indices] == sorted(set(along))  # increasing
    for k, d in enumerate(carpet.designs):
        assert (d.comfort, d.road_holding) == (comfort[k], holding[k])
        assert d.values == {carpet.paths[0]: springs[k], carpet.paths[1]: dampers[k]}
    # A design's point is its own car's random response (the designs' order is not mixed up).
    for k in (0, 37, direct.count - 1):
        _assert_figures_of(http, carpet.designs[k], LIMITED, carpet.inputs)


def test_the_front_and_the_designs_beyond_the_limit(
    limited: tuple[xc.Carpet, HalfCarSweepResponse],
) -> None:
    carpet, direct = limited
    limit = carpet.inputs.travel_limit_m
    assert limit == 0.02
    beyond = {k for k, d in enumerate(carpet.designs) if not d.feasible}
    assert beyond == {k for k, t in enumerate(xc.figure(direct, xi.TRAVEL)) if t > limit}
    assert 0 < len(beyond) < direct.count  # the limit binds inside the grid
    assert carpet.front == tuple(direct.feasible_pareto_front or ())
    assert len(carpet.front) >= 2 and all(carpet.designs[k].feasible for k in carpet.front)
    comfort = [carpet.designs[k].comfort for k in carpet.front]
    assert comfort == sorted(comfort)  # from the most comfortable on
    traces = xc.carpet_traces(carpet, selected=1)
    point = {(d.comfort, d.road_holding): d for d in carpet.designs}
    grey = [t for t in traces if t.color == xc.GREY]
    lines = [t for t in traces[: -xc.MARKER_TRACES - 1] if t.color != xc.GREY]
    assert grey and lines
    for t in grey:  # every grey segment has an end beyond the limit
        ends = [point[p].feasible for p in zip(t.xs, t.ys, strict=True)]
        assert all(not (a and b) for a, b in itertools.pairwise(ends))
    for t in lines:  # every coloured segment is within it
        assert all(point[p].feasible for p in zip(t.xs, t.ys, strict=True))
    front_trace = traces[-xc.MARKER_TRACES - 1]
    assert front_trace.label == "Pareto front" and front_trace.point_size > 0
    assert list(zip(front_trace.xs, front_trace.ys, strict=True)) == [
        (carpet.designs[k].comfort, carpet.designs[k].road_holding) for k in carpet.front
    ]
    # The lines of a family shade from light to dark with the value held.
    family0 = {t.color for t in lines if t.label.startswith("Rear spring")}
    assert xc.line_color(0, 0, 12) in family0 and xc.line_color(0, 11, 12) in family0


def test_the_current_design_and_the_optimum_are_marked(
    http: TestClient, limited: tuple[xc.Carpet, HalfCarSweepResponse]
) -> None:
    carpet, direct = limited
    assert carpet.current is not None and carpet.optimum is not None
    assert carpet.current.values == {
        "vehicle.rear.spring_rate_n_per_m": 46000.0,
        "vehicle.rear.damping_n_s_per_m": 2800.0,
    }
    _assert_figures_of(http, carpet.current, LIMITED, carpet.inputs)
    opt = direct.optimum
    assert opt is not None and opt.success and opt.feasible
    assert carpet.optimum.values == {xi.setup_path(k): v for k, v in opt.design.items()}
    assert (carpet.optimum.comfort, carpet.optimum.road_holding) == (
        opt.figures[xi.COMFORT],
        opt.figures[xi.ROAD_HOLDING],
    )
    _assert_figures_of(http, carpet.optimum, LIMITED, carpet.inputs)
    # The optimum beats every design of the grid within the limit, and lies on the limit.
    assert carpet.optimum.comfort <= min(d.comfort for d in carpet.designs if d.feasible)
    np.testing.assert_allclose(carpet.optimum.travel_m, 0.02, rtol=1e-6)
    picked, optimum, current = xc.carpet_traces(carpet, selected=2)[-xc.MARKER_TRACES :]
    chosen = carpet.front_design(2)
    assert (picked.xs, picked.ys) == ((chosen.comfort,), (chosen.road_holding,))
    assert (current.xs, current.ys) == ((carpet.current.comfort,), (carpet.current.road_holding,))
    assert (optimum.xs, optimum.ys) == ((carpet.optimum.comfort,), (carpet.optimum.road_holding,))
    assert not (picked.line or current.line or optimum.line)
    # Without a current design or a pick, the markers are there but empty (the same series).
    bare = dataclasses.replace(carpet, current=None)
    assert [len(t.xs) for t in xc.carpet_traces(bare)[-xc.MARKER_TRACES :]] == [0, 1, 0]


def test_the_chart_data_gives_each_trace_its_own_block(
    limited: tuple[xc.Carpet, HalfCarSweepResponse],
) -> None:
    carpet, _ = limited
    traces = xc.carpet_traces(carpet, selected=0)
    data = xc.chart_data(traces)
    series = xc.chart_series(traces)
    assert len(data) == len(series) == len(traces) + 1
    n = sum(len(t.xs) for t in traces)
    assert all(a.shape == (n,) for a in data)
    # 2 × 144 points of lines (a run shares its end with the next), the front and the markers:
    # well below uPlot's decimation threshold (4 points per pixel of a 400-pixel plot).
    assert n < 4 * 400
    start = 0
    for t, y in zip(traces, data[1:], strict=True):
        k = len(t.xs)
        assert list(data[0][start : start + k]) == list(t.xs)
        assert list(y[start : start + k]) == list(t.ys)
        assert np.isnan(np.delete(y, range(start, start + k))).all()
        start += k
    (x_lo, x_hi), (y_lo, y_hi) = xc.chart_ranges(carpet)
    assert x_lo < np.nanmin(data[0]) and np.nanmax(data[0]) < x_hi
    assert y_lo < np.nanmin(data[1:]) and np.nanmax(data[1:]) < y_hi
    assert xc.chart_scales(carpet)["x"]["range"] == (x_lo, x_hi)  # fixed: x is in blocks
    assert [a["label"] for a in xc.chart_axes()] == [
        "comfort: weighted seat acceleration a_w [m/s²]",
        "road holding: dyn./static tire load, worse axle [-]",
    ]


def test_the_setup_moving_off_the_carpet_is_noticed(
    limited: tuple[xc.Carpet, HalfCarSweepResponse],
) -> None:
    carpet, _ = limited
    swept_only = su.set_values(LIMITED, {"vehicle.rear.spring_rate_n_per_m": 30000.0})
    assert xc.changed_parameters(carpet, swept_only) == []
    heavier = su.set_value(LIMITED, "vehicle.sprung_mass_kg", 1500.0)
    assert xc.changed_parameters(carpet, heavier) == ["sprung mass"]


# --- Running: foreground, background, cancelled -------------------------------------------------


class _RecordingApi(OlleyApi):
    """The client, noting the jobs it submits."""

    def __init__(self, http: TestClient) -> None:
        super().__init__("http://testserver", http=http, cache_size=0)
        self.jobs: list[JobAccepted] = []

    def submit_half_car_sweep(self, body: Any) -> JobAccepted:
        job = super().submit_half_car_sweep(body)
        self.jobs.append(job)
        return job


def _big(setup: su.Setup) -> xi.SweepInputs:
    inputs = xi.default_inputs(setup)
    return dataclasses.replace(
        inputs,
        first=dataclasses.replace(inputs.first, count=20),
        second=dataclasses.replace(inputs.second, count=20),
    )


def test_a_large_grid_runs_as_a_background_job_with_its_progress(http: TestClient) -> None:
    api = _RecordingApi(http)
    inputs = _big(LIMITED)
    request = xi.sweep_request(LIMITED, inputs)
    assert request.grid_size() == 400 >= xi.BACKGROUND_FROM_DESIGNS
    assert request.run == "background"
    progress: list[float] = []
    answer = xr.run_sweep(api, request, on_progress=progress.append)
    assert answer is not None and answer.count == 400
    assert progress and progress == sorted(progress) and 0.0 <= progress[0] <= progress[-1] == 1.0
    # The same answer as the sweep in the request.
    direct = _direct(http, request.model_copy(update={"run": "foreground"}))
    assert answer.designs == direct.designs and answer.pareto_front == direct.pareto_front
    assert answer.feasible == direct.feasible
    for name in (xi.COMFORT, xi.ROAD_HOLDING, xi.TRAVEL):
        assert xc.figure(answer, name) == xc.figure(direct, name)
    # Fetched, the job is deleted.
    (job,) = api.jobs
    with pytest.raises(ApiRejected) as gone:
        api.job_status(job.status_url)
    assert gone.value.status_code == 404


def test_a_stale_background_sweep_is_cancelled(http: TestClient) -> None:
    api = _RecordingApi(http)
    request = xi.sweep_request(LIMITED, _big(LIMITED))
    polls: list[float] = []
    got = xr.run_sweep(api, request, is_stale=lambda: bool(polls), on_progress=polls.append)
    assert got is None and len(polls) == 1  # stale after the first poll
    (job,) = api.jobs
    with pytest.raises(ApiRejected) as gone:
        api.job_status(job.status_url)
    assert gone.value.status_code == 404


def test_a_late_answer_in_the_request_is_dropped(api: OlleyApi) -> None:
    request = xi.sweep_request(su.Setup(), xi.default_inputs(su.Setup()))
    assert request.run == "foreground"
    calls = iter([False, True])  # fresh when asked, stale when answered
    assert xr.run_sweep(api, request, is_stale=lambda: next(calls)) is None
    assert xr.run_sweep(api, request, is_stale=lambda: True) is None


# --- The explorer on a real viser GUI ----------------------------------------------------------


@pytest.fixture()
def gui_server() -> Iterator[viser.ViserServer]:
    server = viser.ViserServer(host="127.0.0.1", port=free_port(), verbose=False)
    try:
        yield server
    finally:
        server.stop()


def _wait(condition: Any, timeout_s: float = 30.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.02)


def test_the_explorer_draws_a_sweep_and_applies_its_designs(
    gui_server: viser.ViserServer, api: OlleyApi
) -> None:
    client: Any = SimpleNamespace(
        gui=gui_server.gui, atomic=contextlib.nullcontext, flush=lambda: None
    )
    gui = layout.make_gui(client, LIMITED, "light", 1.0)
    w = gui.explore
    assert xi.PARAMETER_LABELS[w.parameters[0].value] == "vehicle.rear.spring_rate_n_per_m"
    assert w.road.value == layout.CLASS_LABELS["D"] and w.speed.value == 40.0
    assert w.optimum_button.disabled and w.apply_button.disabled and not w.chart.visible
    setup = [LIMITED]
    applied: list[Mapping[str, float]] = []

    def apply(values: Mapping[str, float]) -> None:
        applied.append(values)
        setup[0] = su.set_values(setup[0], values)
        explorer.setup_changed(setup[0])

    explorer = xr.Explorer(w, api=api, client=client, get_setup=lambda: setup[0], apply=apply)
    try:
        explorer.run()
        assert w.progress.visible
        _wait(lambda: explorer.sweeps_drawn == 1)
        carpet = explorer.carpet
        assert carpet is not None and not w.progress.visible
        assert w.chart.visible and w.chart.title.startswith("Comfort vs road holding")
        traces = xc.carpet_traces(carpet, 0)
        assert len(w.chart.series) == len(traces) + 1
        np.testing.assert_array_equal(w.chart.data[0], xc.chart_data(traces)[0])
        assert w.front_dropdown.options == tuple(xp.front_options(carpet))
        assert not w.optimum_button.disabled and not w.apply_button.disabled
        assert 'data-state="done"' in w.status_html.content
        # Apply the optimum: the session gets its values, and the current design's point
        # follows onto it (once the sliders rest).
        explorer.apply_optimum()
        optimum = carpet.optimum
        assert optimum is not None and applied == [optimum.values]

        def on_optimum() -> bool:
            current = explorer.carpet.current if explorer.carpet else None
            return current is not None and current.values == optimum.values

        _wait(on_optimum)
        current = explorer.carpet.current  # type: ignore[union-attr]
        assert current is not None
        np.testing.assert_allclose(current.comfort, optimum.comfort, rtol=1e-9)
        # Apply the second design of the front.
        explorer.apply_front(1)
        assert applied[-1] == carpet.front_design(1).values
        # A change off the carpet (the sprung mass) is said; the current point goes.
        setup[0] = su.set_value(setup[0], "vehicle.sprung_mass_kg", 1500.0)
        explorer.setup_changed(setup[0])
        _wait(lambda: 'data-state="stale"' in w.status_html.content)
        assert explorer.carpet is not None and explorer.carpet.current is None
        assert "sprung mass" in w.status_html.content
        # The speed follows the setup's.
        explorer.setup_changed(su.set_value(setup[0], "speed_m_s", 50 / 3.6))
        assert w.speed.value == 50.0
    finally:
        explorer.close()


def test_a_new_sweep_replaces_the_one_running(
    gui_server: viser.ViserServer, http: TestClient
) -> None:
    client: Any = SimpleNamespace(
        gui=gui_server.gui, atomic=contextlib.nullcontext, flush=lambda: None
    )
    gui = layout.make_gui(client, LIMITED, "light", 1.0)
    w = gui.explore
    api = _RecordingApi(http)
    explorer = xr.Explorer(w, api=api, client=client, get_setup=lambda: LIMITED, apply=print)
    try:
        w.counts[0].value = 20
        w.counts[1].value = 20  # 400 designs: a background job
        explorer.run()
        _wait(lambda: len(api.jobs) == 1)
        w.counts[1].value = 5  # the newer sweep: 100 designs, in the request
        explorer.run()
        _wait(lambda: explorer.sweeps_drawn >= 1 and explorer.worker.wait_idle(0.0))
        assert explorer.carpet is not None and len(explorer.carpet.designs) == 100
        with pytest.raises(ApiRejected):  # the older job is gone (cancelled, or fetched)
            api.job_status(api.jobs[0].status_url)
    finally:
        explorer.close()
