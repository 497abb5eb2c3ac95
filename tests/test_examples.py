"""Every script of ``examples/`` runs, as a user runs it, against a live API (issue 12 item 5)."""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


@pytest.fixture(scope="module")
def api_url() -> Iterator[str]:
    port = _free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "olley.cli", "api", "--port", str(port)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            try:
                if httpx.get(f"{url}/api/v1/health", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                time.sleep(0.2)
        yield url
    finally:
        proc.terminate()
        proc.wait(timeout=20)


def test_the_design_sweep_example_prints_the_best_design(api_url: str) -> None:
    """05_design_sweep.py: the grid's best design and the optimum are printed, the optimum no
    worse than the grid's best and within the travel limit (the numbers the sweep API gives,
    themselves checked against /random-response in tests/api/test_sweep_api.py)."""
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "05_design_sweep.py"), "--api", api_url],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    out = done.stdout
    assert "144 designs" in out
    best = re.search(r"best on the grid: .*a_w ([0-9.]+) m/s², travel ([0-9.]+) mm", out)
    optimum = re.search(r"optimum between the points: .*a_w ([0-9.]+) m/s², travel ([0-9.]+)", out)
    assert best and optimum, out
    assert float(optimum.group(1)) <= float(best.group(1)) + 1e-3
    assert float(best.group(2)) <= 15.0 and float(optimum.group(2)) <= 15.0 + 0.05
