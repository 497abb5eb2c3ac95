"""Start the Olley API and dashboard as subprocesses and drive them with Playwright.

Used by the end-to-end tests and by ``benchmarks/bench_dashboard.py``. The browser is Debian's
Chromium (``/usr/bin/chromium`` or ``$OLLEY_CHROMIUM``), never a downloaded one.

Without Chromium (or Playwright) the browser test modules skip, saying why
(``skip_module_without_browser``), unless the environment variable ``CI`` is set (``CI=true``):
in CI the browser tests must run, so they fail instead (the ``stack`` fixture of
``conftest.py``).
"""

from __future__ import annotations

import contextlib
import os
import re
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx

REPO = Path(__file__).resolve().parents[2]
CHROMIUM = os.environ.get("OLLEY_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]
VIEWPORT = {"width": 1440, "height": 900}


def in_ci() -> bool:
    """True when the environment variable CI is set to anything but "", 0, false or no."""
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def _missing() -> str | None:
    """Why the browser tests cannot run (no Chromium, no Playwright), or None if they can."""
    if not Path(CHROMIUM).exists():
        return (
            f"no Chromium at {CHROMIUM}: install Debian's chromium package "
            "(apt-get install chromium) or point OLLEY_CHROMIUM at one"
        )
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return (
            "Playwright for Python is not installed (pip install playwright; no browser download)"
        )
    return None


MISSING = _missing()


def skip_module_without_browser() -> None:
    """Skip the calling test module, saying why, when the browser is missing outside CI.

    Call it at module level; in CI the module runs and its ``stack`` fixture fails instead.
    """
    __tracebackhide__ = True  # the skip is reported at the caller's line
    if MISSING is not None and not in_ci():
        import pytest

        pytest.skip(f"browser tests skipped: {MISSING}", allow_module_level=True)


def free_port() -> int:
    """A TCP port that was free a moment ago on 127.0.0.1."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait_http(
    url: str, timeout_s: float = 30.0, proc: subprocess.Popen[bytes] | None = None
) -> None:
    """Wait until ``url`` answers 200 (raise if the process died or on timeout)."""
    deadline = time.monotonic() + timeout_s
    last: Exception | None = None
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"process exited with {proc.returncode} before {url} answered")
        try:
            if httpx.get(url, timeout=1.0).status_code == 200:
                return
        except httpx.HTTPError as exc:
            last = exc
        time.sleep(0.2)
    raise TimeoutError(f"{url} did not answer within {timeout_s} s ({last})")


class Service:
    """One ``olley`` subprocess (api or ui) that can be stopped and started again."""

    def __init__(self, args: list[str], ready_url: str, env: dict[str, str] | None = None) -> None:
        self.args = args
        self.ready_url = ready_url
        self.env = {**os.environ, **(env or {})}
        self.proc: subprocess.Popen[bytes] | None = None
        self.log = REPO / ".pytest_cache" / f"olley-{args[0]}-{os.getpid()}.log"

    def start(self, timeout_s: float = 40.0) -> None:
        self.log.parent.mkdir(parents=True, exist_ok=True)
        out = self.log.open("ab")
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "olley.cli", *self.args],
            cwd=REPO,
            env=self.env,
            stdout=out,
            stderr=subprocess.STDOUT,
        )
        wait_http(self.ready_url, timeout_s, self.proc)

    def stop(self) -> None:
        if self.proc is None:
            return
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.proc = None


@contextmanager
def olley_stack(render: str = "light") -> Iterator[tuple[Service, Service]]:
    """The API and the dashboard on free ports; yields (api, ui)."""
    api_port, ui_port = free_port(), free_port()
    api = Service(  # with its access log, which api_requests reads
        ["api", "--port", str(api_port), "--log-level", "info"],
        f"http://127.0.0.1:{api_port}/api/v1/health",
    )
    ui = Service(
        ["ui", "--port", str(ui_port), "--api-url", f"http://127.0.0.1:{api_port}"],
        f"http://127.0.0.1:{ui_port}/",
        env={"OLLEY_UI_RENDER": render},
    )
    api.start()
    try:
        ui.start()
        try:
            yield api, ui
        finally:
            ui.stop()
    finally:
        api.stop()


ACCESS_LINE = re.compile(r'"(GET|POST) (/api/v1/[^ ?"]*)[^"]*" (\d{3})')


def log_size(service: Service) -> int:
    """The length of a service's log so far (to read what it logs after this)."""
    return service.log.stat().st_size if service.log.exists() else 0


def api_requests(api: Service, since: int) -> list[tuple[str, str, int]]:
    """The API's requests (method, path, status) in its access log after byte ``since``: what
    the dashboard really sent, counted by the server (the health checks are not logged)."""
    with api.log.open("rb") as f:
        f.seek(since)
        text = f.read().decode(errors="replace")
    return [(m[1], m[2], int(m[3])) for m in ACCESS_LINE.finditer(text)]


def api_url(api: Service) -> str:
    return api.ready_url.removesuffix("/api/v1/health")


def ui_url(ui: Service) -> str:
    return ui.ready_url


def launch_browser(playwright: Any) -> Any:
    return playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)


def open_dashboard(browser: Any, url: str, timeout_ms: float = 60_000) -> Any:
    """A new 1440×900 page on the dashboard, once the first readouts are in."""
    page = browser.new_page(viewport=VIEWPORT)
    page.goto(url)
    page.wait_for_selector("#olley-front-body-hz", timeout=timeout_ms)
    return page


def close_notifications(page: Any) -> None:
    """Close viser's notifications (e.g. "Software WebGL rendering detected")."""
    for button in page.locator(".mantine-Notification-root button").all():
        with contextlib.suppress(Exception):  # already gone
            button.click(timeout=1000)


def set_paused(page: Any, paused: bool) -> None:
    """Pause (or play) the animation with the View tab's checkbox, then show the Vehicle tab."""
    page.get_by_role("tab", name="View").click()
    box = page.get_by_label("Pause")
    box.check() if paused else box.uncheck()
    page.get_by_role("tab", name="Vehicle").click()


def slider_row(page: Any, label: str, nth: int = 0) -> Any:
    """The GUI row of the slider labelled exactly ``label`` (the nth one with that label)."""
    pattern = re.compile("^" + re.escape(label) + "$")
    return (
        page.locator("label", has_text=pattern)
        .nth(nth)
        .locator("xpath=ancestor::div[contains(@class,'mantine-Flex-root')][1]")
    )


def slider_value(page: Any, label: str, nth: int = 0) -> float:
    """The number shown beside a slider."""
    return float(
        slider_row(page, label, nth).locator("input.mantine-NumberInput-input").input_value()
    )


def press_slider(
    page: Any, label: str, key: str = "ArrowRight", times: int = 1, nth: int = 0
) -> None:
    """Move a slider by keyboard, as a user does (one step per key press)."""
    thumb = slider_row(page, label, nth).locator("[role=slider]")
    for _ in range(times):
        thumb.press(key)


def text(page: Any, selector: str) -> str:
    return str(page.inner_text(selector)).strip()


def node_pose(page: Any, name: str) -> dict[str, Any] | None:
    """Position and orientation of a scene node as the browser holds it."""
    pose: dict[str, Any] | None = page.evaluate(
        "(n) => { const p = window.__viserMutable && window.__viserMutable.nodePoseData[n];"
        " return p ? {position: p.position, wxyz: p.wxyz} : null; }",
        name,
    )
    return pose


def scene_nodes(page: Any) -> list[str]:
    return list(page.evaluate("() => Object.keys(window.__viserSceneTree.getState())"))
