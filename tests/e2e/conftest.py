"""Fixtures of the browser tests: the Olley stack, a headless Chromium and a dashboard page.

``stack`` and ``browser`` are module-scoped: each test module gets its own API, dashboard and
browser (light render mode: software WebGL draws the default environment map and shadows at
well under 1 frame/s), as a module may stop its API or rely on a dashboard that has seen no
other module's setups. The modules skip without the browser outside CI
(``harness.skip_module_without_browser``); in CI, ``stack`` fails instead.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from tests.e2e import harness as h


@pytest.fixture(scope="module")
def stack() -> Iterator[tuple[h.Service, h.Service]]:
    """The API and the dashboard of the module: (api, ui)."""
    if h.MISSING is not None:
        pytest.fail(f"CI is set and the browser tests cannot run: {h.MISSING}", pytrace=False)
    with h.olley_stack(render="light") as services:
        yield services


@pytest.fixture(scope="module")
def browser(stack: tuple[h.Service, h.Service]) -> Iterator[Any]:
    """Debian's Chromium, headless, for the module."""
    from playwright import sync_api

    with sync_api.sync_playwright() as p:
        b = h.launch_browser(p)
        yield b
        b.close()


@pytest.fixture()
def page(browser: Any, stack: tuple[h.Service, h.Service]) -> Iterator[Any]:
    """A new page on the module's dashboard, once its first readouts are in."""
    pg = h.open_dashboard(browser, h.ui_url(stack[1]))
    yield pg
    pg.close()
