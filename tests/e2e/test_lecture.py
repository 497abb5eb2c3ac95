"""End-to-end: the Lecture tab's tour in headless Chromium.

One page walks the whole tour with the Next button. After each step the step card says
"Step k of n", the step's plot tab is the open one, and the readout the step points at shows
what the API computes for the step's setup (the preset's car from ``GET /presets``, then the
step's values; asked for here by a direct ``POST /half-car/report``). At the quarter-car step
the student's answer 1,0445 Hz is checked right. The screenshot of the Lecture tab at that step
goes to ``tests/e2e/artifacts/lecture.png`` (gitignored; ``docs/lecture.png`` is a copy). At the
end, presenter mode puts its stylesheet in the page (``lecture_presenter.png``) and takes it off.

Skips without Chromium or Playwright unless ``CI`` is set, as ``test_dashboard.py``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import httpx
import pytest
from olley_shared.schemas.presets import Preset
from olley_shared.schemas.report import HalfCarReport
from olley_ui import lecture_tab as lt
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import tour
from olley_ui.readouts import fmt_hz

from tests.e2e import harness as h

pytestmark = [pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(420)]

h.skip_module_without_browser()

SCREENSHOT = h.REPO / "tests" / "e2e" / "artifacts" / "lecture.png"
PRESENTER_SCREENSHOT = SCREENSHOT.with_name("lecture_presenter.png")
SCREENSHOT_STEP = 6
"""The quarter car: the step with "Your turn"."""
STEP_TIMEOUT_S = 45.0


def _presets(stack: tuple[h.Service, h.Service]) -> dict[str, Preset]:
    r = httpx.get(f"{h.api_url(stack[0])}/api/v1/presets", timeout=30.0)
    r.raise_for_status()
    return {p["key"]: Preset.model_validate(p) for p in r.json()["presets"]}


def _report(stack: tuple[h.Service, h.Service], setup: su.Setup) -> HalfCarReport:
    body = rq.report_request(setup).model_dump(mode="json")
    r = httpx.post(f"{h.api_url(stack[0])}/api/v1/half-car/report", json=body, timeout=60.0)
    r.raise_for_status()
    return HalfCarReport.model_validate_json(r.content)


def _expected(report: HalfCarReport, readout: str) -> tuple[str | None, str]:
    """What the readout shows for ``report``: (the attribute read, or None for the text; the
    value it must have, or contain for the tire table)."""
    q, pb, rr = report.front_quarter_car, report.pitch_bounce, report.random_response
    if readout == "olley-front-body-hz":
        assert q is not None
        return None, fmt_hz(q.modes[0].natural_frequency_hz)
    if readout == "olley-front-wheel-hz":
        assert q is not None
        return None, fmt_hz(q.modes[1].natural_frequency_hz)
    if readout == "olley-front-body-zeta":
        assert q is not None
        return None, f"{q.modes[0].damping_ratio:.2f}"
    if readout in ("olley-mode0-hz", "olley-mode1-hz"):
        assert pb is not None
        return None, fmt_hz(pb.modes[int(readout[10])].frequency_hz)
    if readout == "olley-rule1":
        assert pb is not None
        return "data-passed", str(pb.olley[0].passed).lower()
    if readout == "olley-aw":
        assert rr is not None
        return None, f"{rr.weighted_seat_acceleration_rms_m_s2:.3f}"
    if readout == "olley-absorbed-w":
        assert rr is not None
        return None, f"{rr.absorbed_power_w:.2f}"
    if readout == "olley-comfort-words":
        assert rr is not None
        return None, rr.comfort
    if readout == "olley-tire":
        assert report.front_tire is not None
        return None, f"{report.front_tire.wheel_rotation_hz:.2f} Hz"
    raise AssertionError(f"no expectation for the readout {readout}")


def _wait(check: Callable[[], Any], what: str, timeout_s: float = STEP_TIMEOUT_S) -> Any:
    deadline = time.monotonic() + timeout_s
    got = None
    while time.monotonic() < deadline:
        got = check()
        if got:
            return got
        time.sleep(0.15)
    raise AssertionError(f"timed out waiting for {what}")


def _attribute_is(loc: Any, attribute: str, value: str) -> Callable[[], bool]:
    return lambda: bool(loc.get_attribute(attribute) == value)


def _shown(page: Any, readout: str, attribute: str | None) -> str:
    loc = page.locator(f"#{readout}")
    if not loc.count():
        return ""
    value = loc.first.get_attribute(attribute) if attribute else loc.first.text_content()
    return str(value or "").strip()


def test_the_tour_sets_each_step_up_and_its_readout_follows(
    browser: Any, stack: tuple[h.Service, h.Service]
) -> None:
    presets = _presets(stack)
    n = len(tour.STEPS)
    page = h.open_dashboard(browser, h.ui_url(stack[1]), timeout_ms=120_000)
    try:
        h.close_notifications(page)
        page.get_by_role("tab", name="Lecture", exact=True).click()
        card = page.locator("#olley-lecture-card")
        _wait(lambda: lt.INTRO_TITLE in (card.text_content() or ""), "the tour's introduction")
        for k, step in enumerate(tour.STEPS, start=1):
            page.get_by_role("button", name=lt.NEXT).click()
            _wait(_attribute_is(card, "data-step", str(k)), f"step {k}'s card")
            assert f"Step {k} of {n}" in (card.text_content() or "")
            tab = page.locator(f'[role="tab"][title="{step.plot_tab}"]')
            _wait(
                _attribute_is(tab, "aria-selected", "true"),
                f"step {k}'s plot tab {step.plot_tab!r}",
            )
            preset = presets[step.preset] if step.preset else None
            setup = tour.step_setup(
                step,
                preset.half_car if preset else None,
                preset.roll_frequency_hz if preset else None,
            )
            attribute, want = _expected(_report(stack, setup), step.readout)
            contains = step.readout == "olley-tire"

            def reached(
                r: str = step.readout, a: str | None = attribute, w: str = want, c: bool = contains
            ) -> bool:
                got = _shown(page, r, a)
                return (w in got) if c else got == w

            try:
                _wait(reached, f"step {k}'s readout #{step.readout} = {want!r}")
            except AssertionError as error:
                got = _shown(page, step.readout, attribute)
                raise AssertionError(
                    f"step {k}: #{step.readout} shows {got!r}, not {want!r}"
                ) from error

            if k == SCREENSHOT_STEP:
                assert step.exercises and step.exercises[0].key == "body"
                field = h.slider_row(page, "Your answer [Hz]").locator("input")
                field.fill("1,0445")
                page.get_by_role("button", name=lt.CHECK, exact=True).click()
                verdict = page.locator("#olley-exercise-verdict")
                _wait(_attribute_is(verdict, "data-verdict", "right"), "the check of 1,0445 Hz")
                assert "1.044 Hz" in (verdict.text_content() or "")
                h.close_notifications(page)
                time.sleep(1.0)
                SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(SCREENSHOT))
                assert SCREENSHOT.stat().st_size > 50_000
        assert f"Step {n} of {n}" in (card.text_content() or "")

        # Presenter mode: the stylesheet reaches the page (viser's rem sizes grow).
        page.get_by_label("Presenter mode").check()
        root_px = "() => parseFloat(getComputedStyle(document.documentElement).fontSize)"
        _wait(lambda: page.locator("#olley-presenter-style").count() == 1, "presenter mode")
        _wait(lambda: page.evaluate(root_px) > 17.0, "the presenter's larger root font")
        time.sleep(1.0)
        page.screenshot(path=str(PRESENTER_SCREENSHOT))
        page.get_by_label("Presenter mode").uncheck()
        _wait(lambda: page.locator("#olley-presenter-style").count() == 0, "presenter mode off")
    finally:
        page.close()
