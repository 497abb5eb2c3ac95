"""End-to-end: the Explore tab in headless Chromium against the real API and dashboard.

The tab runs the default sweep (rear spring × rear damper, 12 × 12) on ISO 8608 class D at
40 km/h, where the default 20 mm travel limit binds inside the grid; the carpet in the browser's
chart is compared with the API's answer to the same request (a direct HTTP call), then "Apply
optimum" must put the optimum on the sliders (within their steps) and the readouts must follow.

Skips without Chromium or Playwright, unless ``CI`` is set (as ``test_dashboard.py``). The
screenshot of the tab goes to ``tests/e2e/artifacts/explore.png`` (gitignored).
"""

from __future__ import annotations

import time
from typing import Any

import httpx
import pytest
from olley_shared.schemas.half_car import HalfCarEquivalentsResponse
from olley_shared.schemas.quarter_car import QuarterCarModesResponse
from olley_shared.schemas.sweep import HalfCarSweepResponse
from olley_ui import setup as su
from olley_ui import share_link
from olley_ui.explore import carpet as xc
from olley_ui.explore import inputs as xi
from olley_ui.readouts import fmt_hz

from tests.e2e import harness as h

pytestmark = [pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(180)]


h.skip_module_without_browser()

SCREENSHOT = h.REPO / "tests" / "e2e" / "artifacts" / "explore.png"
SETUP = su.set_values(su.Setup(), {"speed_m_s": 40 / 3.6, "iso8608.road_class": "D"})

READ_CHART = """() => {
    const charts = Object.values(window.__viserTestpoints?.uplots ?? {});
    const u = charts.find((c) => (c.chart.root.querySelector('.u-title')?.textContent ?? '')
        .startsWith('Comfort vs road holding'));
    if (!u) return null;
    const finite = (a) => Array.from(a).filter((v) => Number.isFinite(v));
    return {
        labels: u.chart.series.map((s) => s.label),
        x: finite(u.chart.data[0]),
        ys: u.chart.data.slice(1).map(finite),
    };
}"""


def _api(stack: tuple[h.Service, h.Service]) -> str:
    return h.api_url(stack[0])


def _sweep(stack: tuple[h.Service, h.Service], request: Any) -> HalfCarSweepResponse:
    """The API's answer to the tab's request, from a direct HTTP call."""
    body = request.model_dump(mode="json", by_alias=True)
    r = httpx.post(f"{_api(stack)}/api/v1/half-car/sweep", json=body, timeout=60.0)
    r.raise_for_status()
    return HalfCarSweepResponse.model_validate_json(r.content)


def _rear_body_hz(stack: tuple[h.Service, h.Service], setup: su.Setup) -> float:
    """The rear body frequency as a script gets it: the API's equivalents, then its modes."""
    r = httpx.post(
        f"{_api(stack)}/api/v1/half-car/equivalents", json=setup.vehicle.model_dump(mode="json")
    )
    r.raise_for_status()
    car = HalfCarEquivalentsResponse.model_validate_json(r.content).rear_quarter_car
    r = httpx.post(f"{_api(stack)}/api/v1/quarter-car/modes", json=car.model_dump(mode="json"))
    r.raise_for_status()
    return QuarterCarModesResponse.model_validate_json(r.content).modes[0].natural_frequency_hz


def _wait(check: Any, what: str, timeout_s: float = 30.0) -> Any:
    deadline = time.monotonic() + timeout_s
    while True:
        got = check()
        if got:
            return got
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.1)


def test_explore_runs_a_sweep_and_applies_the_optimum(
    browser: Any, stack: tuple[h.Service, h.Service]
) -> None:
    inputs = xi.default_inputs(SETUP)
    request = xi.sweep_request(SETUP, inputs)
    answer = _sweep(stack, request)
    optimum = answer.optimum
    assert optimum is not None and optimum.feasible
    spring = optimum.design["rear.spring_rate_n_per_m"]
    damper = optimum.design["rear.damping_n_s_per_m"]
    assert isinstance(spring, float) and isinstance(damper, float)
    current = _sweep(stack, xi.current_request(SETUP, inputs))
    carpet = xc.make_carpet(request, inputs, answer, current)
    traces = xc.carpet_traces(carpet, 0)

    pg = h.open_dashboard(browser, h.ui_url(stack[1]) + "?" + share_link.setup_to_query(SETUP))
    try:
        h.close_notifications(pg)
        pg.get_by_role("tab", name="Explore", exact=True).click()
        pg.get_by_role("button", name="Run sweep").click()
        pg.wait_for_selector('#olley-explore-status[data-state="done"]', timeout=60_000)
        status = h.text(pg, "#olley-explore-status")
        assert status.startswith("144 designs") and f"{carpet.feasible_count} within" in status

        # The plot: one series per trace of the carpet, holding the API's numbers.
        def chart() -> Any:
            got = pg.evaluate(READ_CHART)
            return got if got and len(got["labels"]) == len(traces) + 1 else None

        shown = _wait(chart, "the carpet in the browser's chart")
        assert shown["labels"][1:] == [t.label for t in traces]
        for t, ys in zip(traces, shown["ys"], strict=True):
            assert ys == pytest.approx(list(t.ys), rel=1e-12), t.label
        assert sorted(shown["x"]) == pytest.approx(sorted(x for t in traces for x in t.xs))
        assert shown["ys"][-2] == pytest.approx([optimum.figures[xi.ROAD_HOLDING]])  # optimum
        assert any(label.endswith("(beyond the limit)") for label in shown["labels"])

        before = h.text(pg, "#olley-rear-body-hz")
        pg.get_by_role("button", name="Apply optimum").click()
        # The rear sliders hold the optimum, each within its step (nth=1: the rear axle's).
        _wait(
            lambda: abs(h.slider_value(pg, "Spring k_s [kN/m]", nth=1) - spring / 1000.0) <= 0.25,
            "the rear spring slider to hold the optimum",
        )
        assert h.slider_value(pg, "Damper c_sh [N·s/m]", nth=1) == pytest.approx(damper, abs=25.0)
        assert h.slider_value(pg, "Spring k_s [kN/m]") == 44.0  # the front stays
        assert h.slider_value(pg, "Damper c_sh [N·s/m]") == 3200.0
        # And the readouts follow the optimum's exact values.
        applied = su.set_values(
            SETUP,
            {"vehicle.rear.spring_rate_n_per_m": spring, "vehicle.rear.damping_n_s_per_m": damper},
        )
        expected = fmt_hz(_rear_body_hz(stack, applied))
        assert expected != before
        _wait(
            lambda: h.text(pg, "#olley-rear-body-hz") == expected,
            f"the rear body readout to become {expected} Hz",
        )
        # The current design's point (the last series) moves onto the optimum.
        _wait(
            lambda: (
                (pg.evaluate(READ_CHART) or {"ys": [[]]})["ys"][-1]
                == pytest.approx([optimum.figures[xi.ROAD_HOLDING]], rel=1e-9)
            ),
            "the current design's point to reach the optimum",
        )
        assert "Optimum:" in h.text(pg, "#olley-explore-optimum")

        # The screenshot: the whole tab, its inputs and the carpet (a taller window).
        pg.set_viewport_size({"width": 1440, "height": 1300})
        pg.evaluate(
            "() => document.querySelector('#olley-explore-status')"
            ".closest('.mantine-ScrollArea-viewport').scrollTo(0, 0)"
        )
        time.sleep(1.5)
        h.close_notifications(pg)
        SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
        pg.screenshot(path=str(SCREENSHOT))
        assert SCREENSHOT.stat().st_size > 50_000
    finally:
        pg.close()
