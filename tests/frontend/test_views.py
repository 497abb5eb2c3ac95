"""The views draw the API's numbers: each panel into stand-in widgets, from a report of the API
app in-process, against the single endpoints' answers asked for directly."""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient
from olley.api.main import create_app
from olley_shared.schemas.comfort import JanewayResponse
from olley_shared.schemas.report import LIMIT_CENTRES_HZ, REPORT_SECTIONS
from olley_ui import layout, views
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui.client import OlleyApi
from olley_ui.pipeline import Answer, Pipeline
from olley_ui.readouts import fmt_hz


class Chart:
    def __init__(self) -> None:
        self.calls: list[tuple[Any, ...]] = []

    def update(self, x: Any, ys: Any, markers: Any = (), **kw: Any) -> None:
        self.calls.append((list(x), [list(map(float, y)) for y in ys], markers, kw))


def _gui() -> layout.Gui:
    values: dict[str, Any] = {}
    for f in dataclasses.fields(layout.Gui):
        if f.name == "charts":
            values[f.name] = {k: Chart() for k in layout._chart_specs()}
        elif f.name in ("sliders", "choices"):
            values[f.name] = {}
        else:
            values[f.name] = SimpleNamespace(content=None, value=None, visible=True)
    values["study_curve_dropdown"].value = next(iter(layout.CURVE_KINDS))
    return layout.Gui(**values)


@pytest.fixture(scope="module")
def http() -> TestClient:
    return TestClient(create_app())


@pytest.fixture(scope="module")
def answer(http: TestClient) -> Answer:
    pipeline = Pipeline(OlleyApi("http://testserver", http=http))
    pipeline.report(su.Setup())
    return pipeline.later(su.Setup())  # its report holds every section of the setup


def test_every_panel_draws_the_apis_numbers(http: TestClient, answer: Answer) -> None:
    gui = _gui()
    views.draw(gui, dataclasses.replace(answer, changed=frozenset(REPORT_SECTIONS)))
    r = answer.report
    assert r.front_quarter_car is not None and r.simulation is not None
    assert fmt_hz(r.front_quarter_car.modes[0].natural_frequency_hz) in gui.readouts_html.content
    # The curves are the API's, each with the simulation's excitation frequency as marker.
    x, ys, markers, _ = gui.charts["body"].calls[-1]
    assert r.front_frequency_response is not None
    assert ys[0] == r.front_frequency_response.body_transmissibility
    assert markers == [[r.simulation.excitation_frequency_hz]]
    # The ride plot: the limits from /comfort/janeway asked for directly, the seat's band r.m.s.
    # of the random response, at the centres 1-50 Hz.
    janeway = JanewayResponse.model_validate(
        http.post("/api/v1/comfort/janeway", json={"frequency_hz": list(LIMIT_CENTRES_HZ)}).json()
    )
    x, ys, _, _ = gui.charts["ride"].calls[-1]
    assert x == janeway.frequency_hz
    assert ys[1] == janeway.max_acceleration_rms_m_s2
    rr = r.random_response
    assert rr is not None
    bands = dict(zip(rr.third_octave.centre_hz, rr.third_octave.rms_m_s2, strict=True))
    assert ys[0] == [bands[c] for c in x]
    np.testing.assert_allclose(  # Janeway's amplitude A as an r.m.s. A/√2 (a sinusoid)
        ys[1], np.asarray(janeway.max_acceleration_m_s2) / np.sqrt(2.0), rtol=1e-12
    )
    assert f"{rr.weighted_seat_acceleration_rms_m_s2:.3f}" in gui.comfort_html.content
    assert "computing" not in gui.comfort_html.content  # the ride limit is in
    assert "Critical speeds" in gui.tire_html.content
    assert gui.charts["time"].calls[-1][0] == r.simulation.time_s
    assert gui.charts["study"].calls and "Front axle" in gui.study_html.content


def test_a_panel_is_drawn_only_when_its_sections_changed(answer: Answer) -> None:
    gui = _gui()
    views.draw(gui, dataclasses.replace(answer, changed=frozenset({"tires"})))
    assert gui.tire_html.content is not None
    assert gui.readouts_html.content is None and gui.comfort_html.content is None
    assert all(not chart.calls for chart in gui.charts.values())  # type: ignore[attr-defined]


def test_the_ride_note_names_the_bands_above_a_limit() -> None:
    assert views.exceedances([0.1, 0.5, 0.2], [0.3, 0.3, 0.3], [1.0, 1.25, 1.6]) == [1.25]
    assert views.exceedances([0.1], [0.3], [1.0]) == []


def test_the_full_car_tab_draws_the_full_cars_curves_and_corners(http: TestClient) -> None:
    # The Full car tab's curves are /full-car/frequency-response's at the driver's seat, in
    # phase and anti-phase; its table is /full-car/random-response's, per corner; the Time tab
    # plays /full-car/simulate's run. The half car shows a hint instead.
    full = su.set_values(su.Setup(), {"model": "full", "full.front_anti_roll_bar_n_m_per_rad": 8e3})
    pipeline = Pipeline(OlleyApi("http://testserver", http=http))
    pipeline.report(full)
    answer = pipeline.later(full)
    gui = _gui()
    views.draw(gui, dataclasses.replace(answer, changed=frozenset(REPORT_SECTIONS)))
    vehicle = rq.full_car_vehicle(full).model_dump(mode="json")
    curves = {}
    for inputs in ("in_phase", "anti_phase"):
        response = http.post(
            "/api/v1/full-car/frequency-response",
            json={
                "vehicle": vehicle,
                "speed_m_s": full.speed_m_s,
                "inputs": inputs,
                "seat_x_m": 0.0,
                "seat_y_m": rq.DRIVER_SEAT_Y_M,
                **rq.FREQUENCY_GRID,
            },
        )
        assert response.status_code == 200, response.text
        curves[inputs] = response.json()
    x, ys, _, _ = gui.charts["full_seat"].calls[-1]
    assert x == curves["in_phase"]["frequency_hz"]
    assert ys == [curves[i]["seat_acceleration_m_s2_per_m"] for i in ("in_phase", "anti_phase")]
    _, loads, _, _ = gui.charts["full_load"].calls[-1]
    expected = [
        np.asarray(curves[i][f"{axle}_left_dynamic_tire_load_n_per_m"]) / 1000.0
        for axle in ("front", "rear")
        for i in ("in_phase", "anti_phase")
    ]
    for got, want in zip(loads, expected, strict=True):
        assert got == pytest.approx(want, rel=1e-15)
    # The driver sits off the centre line: anti-phase roads (roll) reach the seat.
    assert max(ys[1]) > 0.1 * max(ys[0])
    random = http.post(
        "/api/v1/full-car/random-response",
        json={
            "vehicle": vehicle,
            "road": full.iso8608.model_dump(mode="json"),
            "speed_m_s": full.speed_m_s,
            "coherence": full.full.coherence,
            "seat_x_m": 0.0,
            "seat_y_m": rq.DRIVER_SEAT_Y_M,
            "n_min_cycles_per_m": 0.01,
            "n_max_cycles_per_m": 10.0,
        },
    ).json()
    table = gui.full_random_html.content
    a_w = random["weighted_seat_acceleration_rms_m_s2"]
    assert f'id="olley-full-aw" style="font-size:15px">{a_w:.3f}<' in table
    travel = random["suspension_travel_rms_m"]["rear_right"]
    assert f'id="olley-full-travel-rear_right">{1000 * travel:.1f}<' in table
    # The Time tab: the full car's run, its roll drawn as the motion of the left side.
    sim = answer.report.full_car_simulation
    assert sim is not None
    t, signals, _, kw = gui.charts["time"].calls[-1]
    half_track = 0.5 * full.full.front_track_m
    assert t == sim.time_s
    assert signals[2] == pytest.approx(1000.0 * half_track * np.asarray(sim.roll_rad))
    assert "roll" in kw["curve_labels"][2]
    assert "olley-full-max-roll-deg" in gui.time_html.content
    half = _gui()
    views.draw_full_car(half, dataclasses.replace(answer, setup=su.Setup()))
    assert half.full_random_html.content == layout.FULL_CAR_HINT_HTML


def test_each_lift_off_is_marked_where_it_begins() -> None:
    flags = [True, True, False, True, False, False, True]
    assert views.lift_off_starts([0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6], flags) == [0.0, 0.3, 0.6]
    assert views.lift_off_starts([0.0, 0.1], [False, False]) == []
