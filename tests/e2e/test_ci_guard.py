"""Without a browser, the e2e module skips with its reason, except under CI=true where it fails.

Runs the e2e module in a pytest subprocess with ``OLLEY_CHROMIUM`` pointing at nothing; no
browser is started, so this is quick.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests.e2e import harness as h

pytestmark = pytest.mark.slow  # each test runs pytest in a subprocess: about 3 s


def _run(ci: str | None) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["OLLEY_CHROMIUM"] = "/nonexistent/chromium"
    if ci is not None:
        env["CI"] = ci
    return subprocess.run(
        [sys.executable, "-m", "pytest", "tests/e2e/test_dashboard.py", "-q", "-rs", "-p",
         "no:cacheprovider"],
        cwd=h.REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )  # fmt: skip


@pytest.mark.parametrize("ci", [None, "false"])
def test_missing_browser_skips_with_a_reason_outside_ci(ci: str | None) -> None:
    result = _run(ci)
    # pytest exits with 5 ("no tests collected") when the only module skips whole: no failure.
    assert result.returncode == 5, result.stdout + result.stderr
    assert "skipped" in result.stdout and "no Chromium at /nonexistent/chromium" in result.stdout


def test_missing_browser_fails_under_ci() -> None:
    result = _run("true")
    assert result.returncode == 1, result.stdout + result.stderr
    assert "CI is set and the browser tests cannot run" in result.stdout
    assert "no Chromium at /nonexistent/chromium" in result.stdout
