"""End-to-end: the full car in the dashboard, in headless Chromium.

Switch the model to the full car, put the bump under the left wheels only: the body node of the
scene must roll (its orientation turns about the car's x axis), the four wheels are drawn, and
the readouts show the API's roll frequency. Then the front anti-roll bar from 0 to its maximum
flips Olley's rule 4 badge as ``/full-car/modes`` says. The screenshot of the full-car view goes
to ``tests/e2e/artifacts/full_car.png`` (gitignored).

Skips without Chromium or Playwright unless ``CI`` is set, as ``test_dashboard.py``.
"""

from __future__ import annotations

import math
import re
import time
from typing import Any

import httpx
import pytest
from olley.api.services.report import full_car_simulation_request
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import sliders as sl
from olley_ui.readouts import fmt_hz

from tests.e2e import harness as h

pytestmark = [pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(180)]

h.skip_module_without_browser()

SCREENSHOT = h.REPO / "tests" / "e2e" / "artifacts" / "full_car.png"
BAR_LABEL = "Front anti-roll bar [kN·m/rad]"


def _modes(stack: tuple[h.Service, h.Service], setup: su.Setup) -> dict[str, Any]:
    """``/full-car/modes`` of the setup's full car, asked for directly."""
    body = rq.full_car_vehicle(setup).model_dump(mode="json")
    r = httpx.post(f"{h.api_url(stack[0])}/api/v1/full-car/modes", json=body)
    r.raise_for_status()
    return dict(r.json())


def _pick(page: Any, label: str, option: str) -> None:
    page.locator("label", has_text=re.compile("^" + re.escape(label) + "$")).click()
    page.get_by_role("option", name=option, exact=True).click()


def _wait(page: Any, selector: str, attribute: str | None, expected: str) -> str:
    deadline = time.monotonic() + 20.0
    got = ""
    while time.monotonic() < deadline:
        loc = page.locator(selector)
        if loc.count():
            got = str(loc.get_attribute(attribute) if attribute else loc.inner_text()).strip()
            if got == expected:
                return got
        time.sleep(0.1)
    return got


def _roll_angle(wxyz: list[float]) -> float:
    """The roll of a body orientation q = q_pitch ⊗ q_roll: the angle by which it lifts the
    body's y axis (its left side) [rad]."""
    w, x, y, z = wxyz
    # z component of the rotated unit y vector: 2 (y z + w x).
    return math.asin(max(-1.0, min(1.0, 2.0 * (y * z + w * x))))


def test_full_car_rolls_on_a_left_bump_and_its_bar_moves_rule_4(
    browser: Any, stack: tuple[h.Service, h.Service]
) -> None:
    page = h.open_dashboard(browser, h.ui_url(stack[1]))
    try:
        h.close_notifications(page)
        assert "/car/front_left_wheel" in h.scene_nodes(page)  # built, hidden for the half car
        _pick(page, "Model", su.MODEL_LABELS["full"])
        full = su.set_value(su.Setup(), "model", "full")
        modes = _modes(stack, full)
        roll_hz = fmt_hz(modes["roll_frequency_hz"])
        assert _wait(page, "#olley-roll-hz", None, roll_hz) == roll_hz
        share = f"{100 * modes['front_roll_stiffness_share']:.1f}"
        assert _wait(page, "#olley-roll-share", None, share) == share

        # A bump under the left wheels only: the body rolls (left side up), not just pitches.
        page.get_by_role("tab", name="Road", exact=True).click()
        _pick(page, "Road under", su.TRACK_LABELS["left"])
        page.get_by_role("tab", name="Vehicle", exact=True).click()
        rolls: list[float] = []
        left_wheel_z: list[float] = []
        deadline = time.monotonic() + 15.0
        while time.monotonic() < deadline and max((abs(r) for r in rolls), default=0.0) < 2e-3:
            pose = h.node_pose(page, "/car/body")
            wheel = h.node_pose(page, "/car/front_left_wheel")
            if pose is not None and pose["wxyz"] is not None:
                rolls.append(_roll_angle(pose["wxyz"]))
            if wheel is not None and wheel["position"] is not None:
                left_wheel_z.append(float(wheel["position"][2]))
                assert wheel["position"][1] == pytest.approx(0.75)  # at +t_f/2
            time.sleep(0.05)
        assert max(abs(r) for r in rolls) >= 2e-3, f"the body never rolled: {rolls[-5:]}"

        # Rule 4: the default full car (no bars) passes; a stiff front bar makes it fail.
        passed0 = str(modes["olley_rules"][3]["passed"]).lower()
        assert _wait(page, "#olley-rule4", "data-passed", passed0) == passed0
        h.press_slider(page, BAR_LABEL, key="End")
        assert h.slider_value(page, BAR_LABEL) == 100.0
        stiff = su.set_value(full, "full.front_anti_roll_bar_n_m_per_rad", 100_000.0)
        stiff_modes = _modes(stack, stiff)
        passed1 = str(stiff_modes["olley_rules"][3]["passed"]).lower()
        assert (passed0, passed1) == ("true", "false")
        assert _wait(page, "#olley-rule4", "data-passed", passed1) == passed1
        stiff_hz = fmt_hz(stiff_modes["roll_frequency_hz"])
        assert _wait(page, "#olley-roll-hz", None, stiff_hz) == stiff_hz

        # One change of the full car makes two requests, as the half car's: the report, then
        # once it rests the later one (the full car's random response), in the API's own log.
        spec = sl.SLIDER_BY_PATH["full.rear_anti_roll_bar_n_m_per_rad"]
        rear = su.set_value(stiff, spec.path, spec.to_si(spec.step))  # one step up from 0
        rear_hz = fmt_hz(_modes(stack, rear)["roll_frequency_hz"])  # (before the count)
        time.sleep(1.5)
        since = h.log_size(stack[0])
        h.press_slider(page, spec.gui_label, times=1)
        assert _wait(page, "#olley-roll-hz", None, rear_hz) == rear_hz
        time.sleep(1.5)  # the later request is in the log by now
        one = h.api_requests(stack[0], since)
        assert one == [("POST", "/api/v1/half-car/report", 200)] * 2, one

        # The Full car tab: the driver's a_w on two random tracks (isotropic), the API's.
        page.get_by_role("tab", name="Full car", exact=True).click()
        stiff_left = su.set_value(stiff, "full.tracks", "left")
        body = rq.report_request(stiff_left, ["full_car_random_response"]).model_dump(mode="json")
        r = httpx.post(f"{h.api_url(stack[0])}/api/v1/half-car/report", json=body)
        a_w = f"{r.json()['full_car_random_response']['weighted_seat_acceleration_rms_m_s2']:.3f}"
        assert _wait(page, "#olley-full-aw", None, a_w) == a_w

        # The screenshot: the full car in its three-quarter view, caught rolling over the left
        # bump (slow motion, the motion drawn 4× larger, paused at a large roll).
        page.get_by_role("tab", name="View", exact=True).click()
        _pick(page, "Playback speed", "0.25×")
        h.press_slider(page, "Motion scale (drawing only) [×]", times=6)
        page.get_by_role("tab", name="Vehicle", exact=True).click()
        h.close_notifications(page)
        left = su.set_value(full, "full.tracks", "left")
        sim = httpx.post(
            f"{h.api_url(stack[0])}/api/v1/full-car/simulate",
            json=full_car_simulation_request(
                rq.report_request(
                    su.set_value(left, "full.front_anti_roll_bar_n_m_per_rad", 100_000.0)
                )
            ).model_dump(mode="json"),
        ).json()
        peak = max(abs(r) for r in sim["roll_rad"])  # the true roll's largest
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            pose = h.node_pose(page, "/car/body")
            if pose is not None and abs(_roll_angle(pose["wxyz"])) > 4 * 0.8 * peak:
                break
            time.sleep(0.02)
        h.set_paused(page, True)
        time.sleep(1.5)
        SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOT))
        assert SCREENSHOT.stat().st_size > 50_000
    finally:
        page.close()
