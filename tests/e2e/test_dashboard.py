"""End-to-end: the real API and dashboard as subprocesses, driven in headless Chromium.

One API, one dashboard and one browser are shared by the module (light render mode: software
WebGL draws the default environment map and shadows at well under 1 frame/s). Expected numbers
come from direct HTTP calls to the same API.

Without Chromium (or Playwright) the module skips, saying why, unless the environment variable
``CI`` is set (``CI=true``): in CI the browser tests must run, so they fail instead.

The screenshot goes to ``tests/e2e/artifacts/dashboard.png`` (gitignored); with
``OLLEY_UPDATE_SCREENSHOT=1`` it replaces the README's ``docs/screenshot.png``.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

import httpx
import pytest
from olley_shared.schemas.half_car import HalfCarEquivalentsResponse
from olley_shared.schemas.presets import PresetsResponse
from olley_shared.schemas.quarter_car import (
    QuarterCarModesResponse,
    QuarterCarParameterStudyResponse,
)
from olley_shared.schemas.random_response import HalfCarRandomResponse
from olley_shared.schemas.report import STUDY_FACTORS
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import share_link
from olley_ui.readouts import fmt_hz

from tests.e2e import harness as h

pytestmark = [pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(180)]


h.skip_module_without_browser()

ARTIFACT_SCREENSHOT = h.REPO / "tests" / "e2e" / "artifacts" / "dashboard.png"
README_SCREENSHOT = h.REPO / "docs" / "screenshot.png"


def screenshot_path() -> Path:
    """Where the screenshot goes: the README's with OLLEY_UPDATE_SCREENSHOT=1, else artifacts."""
    if os.environ.get("OLLEY_UPDATE_SCREENSHOT") == "1":
        return README_SCREENSHOT
    return ARTIFACT_SCREENSHOT


def _api(stack: tuple[h.Service, h.Service]) -> str:
    return h.api_url(stack[0])


def _front_quarter_car(stack: tuple[h.Service, h.Service], setup: su.Setup) -> dict[str, Any]:
    """The front quarter car of the setup, from the API's half-car equivalents."""
    body = setup.vehicle.model_dump(mode="json")
    r = httpx.post(f"{_api(stack)}/api/v1/half-car/equivalents", json=body)
    r.raise_for_status()
    return HalfCarEquivalentsResponse.model_validate_json(r.content).front_quarter_car.model_dump()


def _front_body_hz(stack: tuple[h.Service, h.Service], setup: su.Setup) -> float:
    """The front body frequency as a script gets it: the API's equivalents, then its modes."""
    quarter_car = _front_quarter_car(stack, setup)
    r = httpx.post(f"{_api(stack)}/api/v1/quarter-car/modes", json=quarter_car)
    r.raise_for_status()
    return QuarterCarModesResponse.model_validate_json(r.content).modes[0].natural_frequency_hz


def _weighted_rms(stack: tuple[h.Service, h.Service], setup: su.Setup) -> float:
    """a_w of the half car on the setup's road PSD, from a direct call to the API's
    random-response endpoint (seat over the CG, 0.01-10 cycle/m, as the dashboard says)."""
    body = {
        "vehicle": setup.vehicle.model_dump(mode="json"),
        "road": rq.psd_model(setup).model_dump(mode="json"),
        "speed_m_s": setup.speed_m_s,
        "seat_position_m": 0.0,
        "n_min_cycles_per_m": 0.01,
        "n_max_cycles_per_m": 10.0,
        "points": rq.RESPONSE_POINTS,
        "include_psd": False,
    }
    r = httpx.post(f"{_api(stack)}/api/v1/half-car/random-response", json=body)
    r.raise_for_status()
    return HalfCarRandomResponse.model_validate_json(r.content).weighted_seat_acceleration_rms_m_s2


def _front_spring(k_n_per_m: float) -> su.Setup:
    return su.set_value(su.Setup(), "vehicle.front.spring_rate_n_per_m", k_n_per_m)


def _wait_text(page: Any, selector: str, expected: str, timeout_s: float = 20.0) -> str:
    deadline = time.monotonic() + timeout_s
    got = ""
    while time.monotonic() < deadline:
        got = h.text(page, selector)
        if got == expected:
            return got
        time.sleep(0.1)
    return got


def test_scene_holds_the_car(page: Any) -> None:
    nodes = set(h.scene_nodes(page))
    for name in (
        "/car/body",
        "/car/body/shell",
        "/car/front_wheel/tire",
        "/car/rear_wheel/tire",
        "/car/front_strut/coil",
        "/car/rear_strut/damper",
        "/car/body/centre0",
        "/car/body/centre1",
        "/road/surface",
    ):
        assert name in nodes, f"{name} missing from the scene"


def test_the_left_panel_is_a_compositing_layer_of_its_own(page: Any) -> None:
    """The page's stylesheet (``readouts.PAGE_STYLE_HTML``) matches viser's DOM: the scroll
    area of the left panel, which holds the status line and the sliders, and only that one,
    asks for a layer of its own (``benchmarks/bench_frame_cost.py`` says why)."""
    got = page.evaluate(
        """() => {
            const status = document.querySelector('#olley-status');
            return [...document.querySelectorAll('.mantine-ScrollArea-viewport')].map(
                (v) => [v.contains(status), getComputedStyle(v).willChange]);
        }"""
    )
    assert [will for has_status, will in got if has_status] == ["transform"]
    assert all(will == "auto" for has_status, will in got if not has_status)


def test_the_car_drives_and_the_body_moves(page: Any) -> None:
    # Sample the body and road poses for 1.5 loops over the default speed hump (8 cm over
    # 3.7 m at 30 km/h, ~5.2 s per loop); the browser updates poses only when it draws.
    bodies, roads = [], []
    deadline = time.monotonic() + 8.0
    while time.monotonic() < deadline:
        body = h.node_pose(page, "/car/body")
        road = h.node_pose(page, "/road")
        assert body is not None and road is not None
        bodies.append(body["position"][2])
        roads.append(road["position"][0])
        time.sleep(0.1)
    assert max(roads) - min(roads) > 2.0, f"the road does not move under the car: {roads}"
    # The hump excites the body near 2 Hz and moves it by centimetres; 5 mm is far above
    # round-off and far below the motion.
    assert max(bodies) - min(bodies) > 5e-3, f"the body does not bounce: {bodies}"


def test_a_tire_that_leaves_the_ground_turns_red(
    browser: Any, stack: tuple[h.Service, h.Service]
) -> None:
    # A sharp 10 cm bump at 72 km/h: the API flags lift-off on both axles for a few
    # milliseconds; the dashboard holds the red long enough to be seen.
    setup = su.set_values(
        su.Setup(), {"bump.height_m": 0.10, "bump.length_m": 0.4, "speed_m_s": 20.0}
    )
    pg = h.open_dashboard(browser, h.ui_url(stack[1]) + "?" + share_link.setup_to_query(setup))
    try:
        pg.get_by_role("tab", name="Road", exact=True).click()
        assert h.slider_value(pg, "Bump height [cm]") == 10.0  # the link's setup is in use
        # Record the tire's colour at every change of the browser's scene store.
        pg.evaluate(
            "() => { window.__tireColours = new Set(); const get = () => window.__viserSceneTree"
            ".getState()['/car/front_wheel/tire'].message.props.color.join(',');"
            " window.__viserSceneTree.subscribe(() => window.__tireColours.add(get())); }"
        )
        colours: set[tuple[int, ...]] = set()
        deadline = time.monotonic() + 12.0
        while time.monotonic() < deadline and (220, 38, 38) not in colours:
            seen = pg.evaluate("() => Array.from(window.__tireColours)")
            colours |= {tuple(int(c) for c in v.split(",")) for v in seen}
            time.sleep(0.1)
        assert (220, 38, 38) in colours, f"the front tire never turned red: {colours}"
    finally:
        pg.close()


def test_sliders_are_there_with_their_units(page: Any) -> None:
    for label in (
        "Sprung mass [kg]",
        "Pitch gyration r_y [m]",
        "CG→front axle l_f [m]",
        "CG→rear axle l_r [m]",
        "Spring k_s [kN/m]",
        "Damper c_sh [N·s/m]",
        "Unsprung m_us [kg]",
        "Tire k_tr [kN/m]",
    ):
        assert h.slider_row(page, label).count() == 1, label
    assert h.slider_row(page, "Spring k_s [kN/m]", nth=1).count() == 1  # rear axle
    page.get_by_role("tab", name="Road", exact=True).click()
    assert h.slider_row(page, "Speed V [km/h]").count() == 1
    assert h.slider_row(page, "Bump height [cm]").count() == 1
    km_h = h.slider_value(page, "Speed V [km/h]")
    m_s = float(h.text(page, "#olley-speed-m-s"))
    assert abs(m_s - km_h / 3.6) < 0.006  # km/h shown beside m/s (2 decimals)


def test_moving_a_slider_updates_the_readout_to_the_api_value(
    page: Any, stack: tuple[h.Service, h.Service]
) -> None:
    before = h.text(page, "#olley-front-body-hz")
    h.press_slider(page, "Spring k_s [kN/m]", times=4)  # front springs: 4 steps of 0.5 kN/m
    k_kn = h.slider_value(page, "Spring k_s [kN/m]")
    assert k_kn == pytest.approx(46.0)
    expected = fmt_hz(_front_body_hz(stack, _front_spring(k_kn * 1000.0)))
    assert expected != before
    assert _wait_text(page, "#olley-front-body-hz", expected) == expected


def _front_damper(c_n_s_per_m: float) -> su.Setup:
    return su.set_value(su.Setup(), "vehicle.front.damping_n_s_per_m", c_n_s_per_m)


def test_a_change_makes_at_most_two_requests(page: Any, stack: tuple[h.Service, h.Service]) -> None:
    """One slider change: the report, then (once the sliders rest) the ride-limiting speed,
    counted in the API's own access log; a burst of changes makes no more than two each (the
    newest wins), and the page ends on the newest value. The front damper moves here and in
    no other test, so the dashboard's cache of earlier answers holds none of these setups."""
    api = stack[0]
    damper = "Damper c_sh [N·s/m]"
    one_step = fmt_hz(_front_body_hz(stack, _front_damper(3250.0)))
    six_more = fmt_hz(_front_body_hz(stack, _front_damper(3550.0)))
    page.get_by_role("tab", name="Road & comfort", exact=True).click()
    page.wait_for_selector("#olley-ride-limit-words", timeout=20_000)  # the first setup rests
    time.sleep(1.0)
    since = h.log_size(api)
    h.press_slider(page, damper, times=1)
    assert _wait_text(page, "#olley-front-body-hz", one_step) == one_step
    page.wait_for_selector("#olley-ride-limit-words", timeout=20_000)
    time.sleep(1.5)  # anything later would be in the log by now
    one = h.api_requests(api, since)
    assert one == [("POST", "/api/v1/half-car/report", 200)] * 2, one
    since = h.log_size(api)
    h.press_slider(page, damper, times=6)
    assert _wait_text(page, "#olley-front-body-hz", six_more) == six_more
    time.sleep(1.5)
    burst = h.api_requests(api, since)
    assert 2 <= len(burst) <= 2 * 6, burst
    assert set(burst) == {("POST", "/api/v1/half-car/report", 200)}


def test_the_study_tab_draws_the_api_family_of_the_new_setup(
    page: Any, stack: tuple[h.Service, h.Service]
) -> None:
    """After a slider change, the Study chart holds the API's parameter study of the new
    front quarter car (by default over the unsprung mass), curve by curve."""
    page.get_by_role("tab", name="Study").click()
    h.press_slider(page, "Spring k_s [kN/m]", times=3)
    k_kn = h.slider_value(page, "Spring k_s [kN/m]")
    assert k_kn == pytest.approx(45.5)
    car = _front_quarter_car(stack, _front_spring(k_kn * 1000.0))
    body = {  # the lecture's study: the front axle's unsprung mass × 0.5 … 2
        "vehicle": car,
        "parameter": "unsprung_mass_kg",
        "values": [k * car["unsprung_mass_kg"] for k in STUDY_FACTORS],
        **rq.STUDY_GRID,
    }
    r = httpx.post(f"{_api(stack)}/api/v1/quarter-car/parameter-study", json=body)
    r.raise_for_status()
    study = QuarterCarParameterStudyResponse.model_validate_json(r.content)
    assert study.parameter == "unsprung_mass_kg"
    expected = [item.body_transmissibility for item in study.responses]
    read = """() => {
        const charts = Object.values(window.__viserTestpoints?.uplots ?? {});
        const u = charts.find((c) => (c.chart.root.querySelector('.u-title')?.textContent ?? '')
            .startsWith('Parameter study'));
        return u ? u.chart.data.slice(1, 6).map((y) => Array.from(y)) : null;
    }"""
    deadline = time.monotonic() + 20.0
    while True:
        shown = page.evaluate(read)
        if shown is not None and len(shown[0]) == len(expected[0]):
            diff = max(
                abs(a - b) / abs(b)
                for ys, zs in zip(shown, expected, strict=True)
                for a, b in zip(ys, zs, strict=True)
            )
            if diff < 1e-5:
                break
        assert time.monotonic() < deadline, "the Study chart never showed the API's family"
        time.sleep(0.2)


def test_a_preset_fills_the_sliders(page: Any, stack: tuple[h.Service, h.Service]) -> None:
    presets = PresetsResponse.model_validate_json(
        httpx.get(f"{_api(stack)}/api/v1/presets").content
    ).presets
    preset = next(
        p for p in presets if p.half_car.sprung_mass_kg != su.Setup().vehicle.sprung_mass_kg
    )
    page.locator("label", has_text="Preset").click()
    page.get_by_role("option", name=preset.name, exact=True).click()
    hc = preset.half_car
    deadline = time.monotonic() + 15.0
    while time.monotonic() < deadline:
        if h.slider_value(page, "Sprung mass [kg]") == pytest.approx(hc.sprung_mass_kg, abs=5):
            break
        time.sleep(0.1)
    assert h.slider_value(page, "Sprung mass [kg]") == pytest.approx(hc.sprung_mass_kg, abs=5)
    assert h.slider_value(page, "CG→front axle l_f [m]") == pytest.approx(
        hc.front_axle_to_cg_m, abs=0.005
    )
    assert h.slider_value(page, "Spring k_s [kN/m]") == pytest.approx(
        hc.front.spring_rate_n_per_m / 1000.0, abs=0.25
    )
    assert h.slider_value(page, "Tire k_tr [kN/m]", nth=1) == pytest.approx(
        hc.rear.tire_rate_n_per_m / 1000.0, abs=2.5
    )
    # And the readout follows the preset's exact values (not the slider's rounding).
    setup = su.setup_from_half_car(hc, preset.roll_frequency_hz, su.Setup())
    expected = fmt_hz(_front_body_hz(stack, setup))
    assert _wait_text(page, "#olley-front-body-hz", expected) == expected


def test_two_tabs_keep_separate_setups(browser: Any, stack: tuple[h.Service, h.Service]) -> None:
    a = h.open_dashboard(browser, h.ui_url(stack[1]))
    b = h.open_dashboard(browser, h.ui_url(stack[1]))
    try:
        b_before = h.text(b, "#olley-front-body-hz")
        h.press_slider(a, "Sprung mass [kg]", times=10)  # +100 kg in tab A only
        expected = fmt_hz(
            _front_body_hz(stack, su.set_value(su.Setup(), "vehicle.sprung_mass_kg", 1500.0))
        )
        assert _wait_text(a, "#olley-front-body-hz", expected) == expected
        time.sleep(1.0)
        assert h.slider_value(a, "Sprung mass [kg]") == 1500.0
        assert h.slider_value(b, "Sprung mass [kg]") == 1400.0
        assert h.text(b, "#olley-front-body-hz") == b_before
    finally:
        a.close()
        b.close()


def test_share_link_reopens_the_setup_and_screenshot(
    browser: Any, stack: tuple[h.Service, h.Service]
) -> None:
    setup = su.set_values(
        su.Setup(),
        {
            "road_kind": "sine",
            "sine.amplitude_m": 0.03,
            "sine.wavelength_m": 9.0,
            "speed_m_s": 50 / 3.6,
        },
    )
    url = h.ui_url(stack[1]) + "?" + share_link.setup_to_query(setup, motion_scale=4.0)
    pg = h.open_dashboard(browser, url)
    try:
        pg.get_by_role("tab", name="Road", exact=True).click()
        assert h.slider_value(pg, "Wavelength λ [m]") == 9.0
        assert h.slider_value(pg, "Amplitude [cm]") == 3.0
        assert h.slider_value(pg, "Speed V [km/h]") == 50.0
        assert "/motion_note" in h.scene_nodes(pg)  # "vertical motion drawn ×4" is said
        # The Share button writes the same link (the page URL carries the query already).
        pg.get_by_role("tab", name="View", exact=True).click()
        pg.get_by_role("button", name="Share this setup").click()
        link = pg.locator("label", has_text="Link").locator(
            "xpath=ancestor::div[contains(@class,'mantine-Flex-root')][1]//input"
        )
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and not link.input_value():
            time.sleep(0.1)
        shared = link.input_value()
        assert "road_kind=sine" in shared and "sine.wavelength_m=9" in shared
        assert "motion_scale=4" in shared
    finally:
        pg.close()
    # A link made before the setup held the shared models opens the same setup.
    old = "road_kind=sine&road_height_m=0.03&road_wavelength_m=9&speed_m_s=13.8889"
    pg = h.open_dashboard(browser, h.ui_url(stack[1]) + "?" + old)
    try:
        pg.get_by_role("tab", name="Road", exact=True).click()
        assert h.slider_value(pg, "Wavelength λ [m]") == 9.0
        assert h.slider_value(pg, "Amplitude [cm]") == 3.0
        assert h.slider_value(pg, "Speed V [km/h]") == 50.0
    finally:
        pg.close()


def test_picking_a_road_class_gives_the_api_a_w(
    browser: Any, stack: tuple[h.Service, h.Service]
) -> None:
    # The default road PSD is ISO 8608 class C; pick class D and the a_w readout must become
    # the API's a_w for class D (formatted as shown, 3 decimals). Then the screenshot: the car on
    # that random road, the sliders, the readouts and the Road & comfort plot (light mode).
    setup = su.set_value(su.Setup(), "speed_m_s", 60 / 3.6)
    pg = h.open_dashboard(browser, h.ui_url(stack[1]) + "?" + share_link.setup_to_query(setup))
    try:
        pg.get_by_role("tab", name="Road & comfort", exact=True).click()
        pg.wait_for_selector("#olley-aw", timeout=20_000)
        class_c = f"{_weighted_rms(stack, setup):.3f}"
        assert _wait_text(pg, "#olley-aw", class_c) == class_c
        pg.get_by_role("tab", name="Road", exact=True).click()
        pg.get_by_role("button", name="Drive on this random road").click()
        pg.locator("label", has_text="ISO 8608 class").click()
        pg.get_by_role("option", name="D · poor", exact=True).click()
        class_d = su.set_value(setup, "iso8608.road_class", "D")
        expected = f"{_weighted_rms(stack, class_d):.3f}"
        assert expected != class_c
        assert _wait_text(pg, "#olley-aw", expected) == expected
        pg.get_by_role("tab", name="Vehicle", exact=True).click()
        h.close_notifications(pg)
        time.sleep(2.5)
        h.close_notifications(pg)
        path = screenshot_path()
        path.parent.mkdir(parents=True, exist_ok=True)
        pg.screenshot(path=str(path))
        assert path.stat().st_size > 50_000
    finally:
        pg.close()


def test_api_down_is_said_and_recovers(page: Any, stack: tuple[h.Service, h.Service]) -> None:
    api, _ = stack
    shown = h.text(page, "#olley-front-body-hz")
    api.stop()
    page.wait_for_selector('#olley-status[data-status="down"]', timeout=20_000)
    message = h.text(page, "#olley-status")
    assert "API not reachable" in message and "127.0.0.1" in message
    assert h.text(page, "#olley-front-body-hz") == shown  # the last valid setup stays
    api.start()
    page.wait_for_selector('#olley-status[data-status="ok"]', timeout=30_000)
    # Back to work: a slider move is computed again.
    h.press_slider(page, "Sprung mass [kg]", times=5)
    expected = fmt_hz(
        _front_body_hz(stack, su.set_value(su.Setup(), "vehicle.sprung_mass_kg", 1450.0))
    )
    assert _wait_text(page, "#olley-front-body-hz", expected) == expected
