"""The Lecture tab's tour and "Your turn" checks, without a browser.

Every step names a preset the API serves, sets only valid setup paths to values the sliders
hold, opens a plot tab that exists and points at a readout the tab knows. The checker accepts
the API's value ±tolerance and refuses beyond it; the lecture's own figures (1.0445/10.534 Hz,
0.889/1.038 Hz, −2.095/+0.844 m), independent of the API, pass the check against what the API
computes for the step. The tab itself is built on a real viser server's GUI and driven through
its callbacks.
"""

from __future__ import annotations

import contextlib
import json
import math
import warnings
from collections.abc import Iterator
from types import SimpleNamespace
from typing import Any

import pytest
import viser
from olley.api.main import create_app
from olley.api.services.presets import PRESETS, preset
from olley_shared.schemas.report import HalfCarReport
from olley_ui import layout, presenter, tour
from olley_ui import lecture_tab as lt
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import sliders as sl

from tests.e2e.harness import free_port

with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # starlette warns that httpx will be replaced by httpx2
    from fastapi.testclient import TestClient

STEP_IDS = [f"{i + 1}-{s.title}" for i, s in enumerate(tour.STEPS)]


@pytest.fixture(scope="module")
def http() -> TestClient:
    return TestClient(create_app())


def _setup(step: tour.Step) -> su.Setup:
    p = preset(step.preset) if step.preset is not None else None
    return tour.step_setup(
        step,
        p.half_car if p is not None else None,
        p.roll_frequency_hz if p is not None else None,
    )


def _report(http: TestClient, setup: su.Setup) -> HalfCarReport:
    body = rq.report_request(setup).model_dump(mode="json")
    response = http.post("/api/v1/half-car/report", json=body)
    assert response.status_code == 200, response.text
    return HalfCarReport.model_validate(response.json())


def _step_with(key: str) -> tuple[tour.Step, tour.Exercise]:
    for step in tour.STEPS:
        for exercise in step.exercises:
            if exercise.key == key:
                return step, exercise
    raise KeyError(key)


# --- the steps ------------------------------------------------------------------------------


def test_the_tour_has_8_to_12_steps_in_the_lectures_order() -> None:
    assert 8 <= len(tour.STEPS) <= 12
    chapters = list(dict.fromkeys(s.chapter for s in tour.STEPS))
    assert chapters == [
        "Road roughness",
        "Tires and wheels",
        "Human response",
        "Quarter car",
        "Pitch and bounce",
        "Wheelbase filtering",
    ]


@pytest.mark.parametrize("step", tour.STEPS, ids=STEP_IDS)
def test_each_step_names_a_preset_that_exists(step: tour.Step) -> None:
    assert step.preset in {p.key for p in PRESETS}


@pytest.mark.parametrize("step", tour.STEPS, ids=STEP_IDS)
def test_each_step_sets_valid_paths_to_values_the_sliders_hold(step: tour.Step) -> None:
    for path, value in step.values:
        if path in su.CHOICES:
            assert value in su.CHOICES[path], (path, value)
        else:
            assert path in sl.SLIDER_BY_PATH, f"{path} is not a slider's path"
            low, high = sl.SLIDER_BY_PATH[path].range_si
            assert low <= value <= high, (path, value, (low, high))
    setup = su.set_values(su.Setup(), step.setup_values)  # every path is the setup's
    for path, value in step.values:
        assert su.get_value(setup, path) == value
    rq.report_request(_setup(step))  # and the request of the step validates


@pytest.mark.parametrize("step", tour.STEPS, ids=STEP_IDS)
def test_each_step_opens_a_plot_tab_and_names_a_readout_and_a_slide(step: tour.Step) -> None:
    assert step.plot_tab in tour.PLOT_TABS
    assert step.readout in tour.READOUTS
    assert len({e.name for e in step.exercises}) == len(step.exercises)  # the picker's names
    assert step.slide and step.text.count(". ") + 1 <= 4  # two to four sentences
    card = lt.step_html(tour.Tour(tour.STEPS, tour.STEPS.index(step)))
    assert step.plot_tab.replace("&", "&amp;") in card and "Slides" in card
    assert f"#{step.readout}{{outline" in card  # the readout is marked


def test_a_steps_setup_does_not_depend_on_the_steps_before() -> None:
    after_all = su.Setup()
    for step in tour.STEPS:
        p = preset(step.preset) if step.preset else None
        after_all = tour.step_setup(
            step, p.half_car if p else None, p.roll_frequency_hz if p else None, after_all
        )
    last = tour.STEPS[-1]
    assert after_all == _setup(last)


@pytest.mark.parametrize("step", tour.STEPS, ids=STEP_IDS)
def test_each_step_is_computed_by_the_api(http: TestClient, step: tour.Step) -> None:
    report = _report(http, _setup(step))
    core = {"quarter_cars", "pitch_bounce", "simulation"}
    assert not [r for r in report.refused if r.section in core], report.refused
    for exercise in step.exercises:
        assert tour.report_value(report, exercise.source) is not None, exercise.source


def test_the_tours_plot_tabs_are_the_dashboards() -> None:
    server = viser.ViserServer(host="127.0.0.1", port=free_port(), verbose=False)
    try:
        layout.make_gui(SimpleNamespace(gui=server.gui), su.Setup(), "light", 1.0)  # type: ignore[arg-type]
        labels = {
            label
            for panel in server.gui._panel_handle_from_uuid.values()
            for label in panel._tab_labels
        }
    finally:
        server.stop()
    assert set(tour.PLOT_TABS) <= labels


# --- navigation -----------------------------------------------------------------------------


def test_next_and_previous_stay_in_the_tour() -> None:
    t = tour.Tour()
    assert t.step is None and t.label == f"{len(tour.STEPS)} steps"
    assert t.previous() is tour.STEPS[0]
    assert t.next() is tour.STEPS[1] and t.label == f"Step 2 of {len(tour.STEPS)}"
    for _ in range(50):
        t.next()
    assert t.at_end and t.step is tour.STEPS[-1]
    assert t.go(-7) is tour.STEPS[0]


# --- Your turn ------------------------------------------------------------------------------

LECTURE_FIGURES = [
    ("body", 1.0445),
    ("body", 1.0442),  # the slide's "exact" figure
    ("body", 1.0451),  # the slide's approximate figure
    ("wheel", 10.534),
    ("wheel", 10.528),
    ("f1", 0.889),
    ("f1", 0.89),
    ("f2", 1.038),
    ("f2", 1.04),
    ("l01", -2.095),
    ("l01", -2.09),
    ("l02", 0.844),
    ("l02", 0.84),
    ("ratio", math.sqrt(38.0 * 1.548 / (35.0 * 1.267))),
]


@pytest.mark.parametrize(("key", "figure"), LECTURE_FIGURES)
def test_the_lectures_figures_pass_against_the_apis_value(
    http: TestClient, key: str, figure: float
) -> None:
    step, exercise = _step_with(key)
    computed = tour.report_value(_report(http, _setup(step)), exercise.source)
    assert computed is not None
    verdict = tour.check(exercise, f"{figure}", computed)
    assert verdict.right, verdict.message
    assert verdict.computed == computed


@pytest.mark.parametrize("key", ["body", "wheel", "f1", "f2", "l01", "l02", "ratio"])
def test_the_check_accepts_within_the_tolerance_and_refuses_beyond(
    http: TestClient, key: str
) -> None:
    step, exercise = _step_with(key)
    computed = tour.report_value(_report(http, _setup(step)), exercise.source)
    assert computed is not None
    tol = exercise.tolerance
    assert tol == pytest.approx(0.02)
    for factor in (1.0, 1.0 + 0.99 * tol, 1.0 - 0.99 * tol):
        assert tour.check(exercise, repr(computed * factor), computed).right
    for factor in (1.0 + 1.01 * tol, 1.0 - 1.01 * tol, 1.1, -1.0):
        verdict = tour.check(exercise, repr(computed * factor), computed)
        assert verdict.kind == "wrong"
        assert tour.fmt_value(computed, exercise.unit) in verdict.message  # says the value


def test_the_quarter_car_readout_shows_the_lectures_frequencies(http: TestClient) -> None:
    step, _ = _step_with("body")
    report = _report(http, _setup(step))
    q = report.front_quarter_car
    assert q is not None
    # undamped, as the lecture's example: the readout's modes are the exact frequencies
    assert q.modes[0].natural_frequency_hz == pytest.approx(1.0445, abs=5e-4)
    assert q.modes[1].natural_frequency_hz == pytest.approx(10.534, abs=5e-4)


def test_answers_are_read_with_a_decimal_comma_a_minus_sign_and_a_unit() -> None:
    assert tour.parse_answer("1,0445") == 1.0445
    assert tour.parse_answer(" −2.09 ") == -2.09
    assert tour.parse_answer("10.53 Hz", "Hz") == 10.53
    assert tour.parse_answer("-0,84m", "m") == -0.84
    assert tour.parse_answer("1e1") == 10.0
    for bad in ("", "abc", "1.2.3", "1 2", "nan", "inf", "--1"):
        assert tour.parse_answer(bad) is None, bad
    _, exercise = _step_with("body")
    assert tour.check(exercise, "one", 1.0).kind == "unreadable"
    assert tour.check(exercise, "1.04", None).kind == "unavailable"
    shown = tour.show(exercise, 1.04447)
    assert shown.kind == "shown" and "1.044 Hz" in shown.message and "1.0442" in shown.message


def test_report_values_are_found_by_path_or_none() -> None:
    report = SimpleNamespace(a=SimpleNamespace(modes=[SimpleNamespace(f=1.5)], b=None, s="x"))
    assert tour.report_value(report, "a.modes.0.f") == 1.5
    assert tour.report_value(report, "a.modes.3.f") is None
    assert tour.report_value(report, "a.b.c") is None
    assert tour.report_value(report, "a.s") is None
    assert tour.report_value(None, "a") is None


# --- the tab --------------------------------------------------------------------------------


class _Recorder:
    def __init__(self) -> None:
        self.messages: list[Any] = []

    def queue_message(self, message: Any) -> None:
        self.messages.append(message)


@pytest.fixture(scope="module")
def tab() -> Iterator[tuple[layout.Gui, Any]]:
    server = viser.ViserServer(host="127.0.0.1", port=free_port(), verbose=False)
    client: Any = SimpleNamespace(
        gui=server.gui, _websock_connection=_Recorder(), atomic=contextlib.nullcontext
    )
    try:
        yield layout.make_gui(client, su.Setup(), "light", 1.0), client
    finally:
        server.stop()


def _click(handle: Any, value: str) -> None:
    """What a click in the page does: the value comes from a client, the callbacks run."""
    handle._impl.value = value
    for cb in handle._impl.update_cb:
        cb(SimpleNamespace(client=object(), target=handle))


def test_the_tab_walks_the_tour_and_checks_an_answer(
    http: TestClient, tab: tuple[layout.Gui, Any]
) -> None:
    gui, client = tab
    assert gui.lecture is not None
    applied: list[tuple[str | None, dict[str, Any]]] = []
    report: list[HalfCarReport | None] = [None]
    lecture = lt.Lecture(
        gui.lecture,
        client=client,
        charts=gui.charts,
        apply_step=lambda key, values: applied.append((key, dict(values))),
        report=lambda: report[0],
    )
    w = gui.lecture
    assert lt.INTRO_TITLE in w.card_html.content
    for i in range(6):
        _click(w.nav, lt.NEXT)
        assert lecture.tour.index == i
    step = tour.STEPS[5]
    assert applied[-1] == (step.preset, step.setup_values)
    assert f"Step 6 of {len(tour.STEPS)}" in w.card_html.content
    assert w.goto.value == lt.goto_label(5, step)
    script = client._websock_connection.messages[-1].source
    assert json.dumps(step.plot_tab) in script  # the plot tab is opened in the page
    assert w.exercise_folder.visible and w.question.visible
    assert list(w.question.options) == [e.name for e in step.exercises]

    # Check before the answer is in, then right, then wrong, then Show.
    w.answer.value = "1,0445"
    _click(w.check, lt.CHECK)
    assert 'data-verdict="unavailable"' in w.verdict_html.content
    report[0] = _report(http, _setup(step))
    _click(w.check, lt.CHECK)
    assert 'data-verdict="right"' in w.verdict_html.content
    w.answer.value = "1.2"
    _click(w.check, lt.CHECK)
    assert 'data-verdict="wrong"' in w.verdict_html.content
    assert "1.044 Hz" in w.verdict_html.content
    _click(w.question, step.exercises[1].name)
    assert w.answer.value == "" and w.verdict_html.content == ""
    _click(w.check, lt.SHOW)
    assert "10.53 Hz" in w.verdict_html.content

    _click(w.nav, lt.PREVIOUS)
    assert lecture.tour.index == 4 and not w.exercise_folder.visible
    _click(w.goto, lt.goto_label(8, tour.STEPS[8]))
    assert lecture.tour.index == 8 and applied[-1][0] == "lecture-pitch-bounce"
    _click(w.goto, lt.goto_label(len(tour.STEPS) - 1, tour.STEPS[-1]))
    count = len(applied)
    _click(w.nav, lt.NEXT)  # the end: nothing is set up again
    assert lecture.tour.at_end and len(applied) == count
    _click(w.goto, lt.GOTO_START)
    assert lecture.tour.step is None and lt.INTRO_TITLE in w.card_html.content
    _click(w.nav, lt.PREVIOUS)  # before the first step: nothing
    assert lecture.tour.step is None and len(applied) == count
    _click(w.nav, lt.NEXT)
    assert lecture.tour.index == 0 and applied[-1][0] == tour.STEPS[0].preset


def test_presenter_mode_thickens_the_lines_and_comes_back(tab: tuple[layout.Gui, Any]) -> None:
    gui, client = tab
    assert gui.lecture is not None
    lecture = lt.Lecture(
        gui.lecture, client=client, charts=gui.charts, apply_step=lambda *_: None,
        report=lambda: None,
    )  # fmt: skip
    body = gui.charts["body"]
    widths = [s.get("width") for s in body.handle.series[1:]]
    lecture.set_presenter(True)
    assert gui.lecture.style_html.content == presenter.PRESENTER_CSS
    assert [s.get("width") for s in body.handle.series[1:]] == [
        w * presenter.LINE_FACTOR for w in widths
    ]
    assert body.handle.axes[0]["font"].startswith(f"{presenter.AXIS_FONT_PX}px")
    body.update([1.0, 2.0], [[1.0, 1.0], [1.0, 1.0]], [[1.5]], marker_labels=["new label"])
    assert body.handle.series[-1]["width"] == 2.0 * presenter.LINE_FACTOR  # kept on an update
    lecture.set_presenter(False)
    assert gui.lecture.style_html.content == ""
    assert [s.get("width") for s in body.handle.series[1:]] == widths
    assert body.handle.axes[0]["font"].startswith("12px")
