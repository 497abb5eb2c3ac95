"""Every script of ``examples/`` runs, as a user runs it (``python examples/NN_*.py``), and prints
numbers that agree with independent references: the lecture's worked values, closed forms and
equations of motion written out here."""

from __future__ import annotations

import math
import os
import re
import socket
import struct
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import numpy as np
import pytest
from scipy.optimize import minimize_scalar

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


# --- 01 to 04 ----------------------------------------------------------------------------------

# MECA0525 "Comfort and road holding", quarter-car worked example, and the damper of the API's
# "lecture-damped" example that the scripts use.
M_S, M_US, K_S, K_TR, C_SH = 1814.0, 181.0, 88_000.0, 704_000.0, 7580.0
NUMBER = r"([-+]?[0-9]+(?:\.[0-9]+)?)"


def _run(script: str, *args: str, cwd: Path | None = None) -> str:
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / script), *args],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
        cwd=cwd,
    )
    return done.stdout


def _numbers(pattern: str, out: str) -> list[float]:
    match = re.search(pattern, out)
    assert match, f"{pattern!r} not in:\n{out}"
    return [float(group) for group in match.groups()]


def _printed_path(out: str) -> str:
    match = re.search(r"^wrote (.+)$", out, flags=re.MULTILINE)
    assert match, out
    return match.group(1)


def _body_transmissibility(f_hz: float) -> float:
    """|Z1/Z0| of the damped quarter car, solved here from its two equations of motion:
    m_s z1'' + c (z1' − z2') + k_s (z1 − z2) = 0 and
    m_us z2'' − c (z1' − z2') − k_s (z1 − z2) + k_tr (z2 − z0) = 0."""
    w = 2.0 * math.pi * f_hz
    k = K_S + 1j * w * C_SH
    return abs(K_TR * k / ((k - M_S * w**2) * (k + K_TR - M_US * w**2) - k**2))


def _check_quarter_car(out: str) -> None:
    """The quarter-car block printed by 01 and 02, against the lecture and the equations of
    motion."""
    body, body_approx = _numbers(rf"body\s+{NUMBER} Hz\s+{NUMBER} Hz", out)
    hop, hop_approx = _numbers(rf"wheel hop\s+{NUMBER} Hz\s+{NUMBER} Hz", out)
    # Lecture: "exact" 1.0445 Hz and 10.534 Hz (the slide's 1.0442 Hz follows from its rounded
    # ω² = 43.043; the exact root is 43.069 s⁻²).
    assert abs(body - 1.0445) <= 5e-4 and abs(hop - 10.534) <= 5e-4
    # Lecture: approximate f_Body = 1,0451 Hz and f_Wheel = 10,528 Hz (1.045 and 10.53 Hz).
    assert abs(body_approx - 1.0451) <= 5e-4 and abs(hop_approx - 10.528) <= 5e-4
    assert round(body_approx, 3) == 1.045 and round(hop_approx, 2) == 10.53
    # Damped modes: eigenvalues of the state matrix of the same equations of motion.
    mass = np.diag([M_S, M_US])
    stiffness = np.array([[K_S, -K_S], [-K_S, K_S + K_TR]])
    damping = np.array([[C_SH, -C_SH], [-C_SH, C_SH]])
    inv = np.linalg.inv(mass)
    state = np.block([[np.zeros((2, 2)), np.eye(2)], [-inv @ stiffness, -inv @ damping]])
    poles = sorted((p for p in np.linalg.eigvals(state) if p.imag > 0), key=abs)
    for name, pole in zip(("body", "wheel hop"), poles, strict=True):
        f, zeta = _numbers(rf"  {name}\s+{NUMBER} Hz, damping ratio {NUMBER}", out)
        assert abs(f - abs(pole) / (2 * math.pi)) <= 1e-4
        assert abs(zeta + pole.real / abs(pole)) <= 1e-3
    # Peak of |Z1/Z0|: the script's is on a 4000-point log grid 0.1-30 Hz (steps of 0.14 %);
    # the reference maximises the closed form above.
    peak_value, peak_hz = _numbers(rf"\|Z1/Z0\| = {NUMBER} at {NUMBER} Hz", out)
    best = minimize_scalar(
        lambda f: -_body_transmissibility(f),
        bounds=(0.5, 2.0),
        method="bounded",
        options={"xatol": 1e-7},
    )
    assert abs(peak_hz - best.x) <= 2e-3
    assert abs(peak_value + best.fun) <= 1e-3


def test_the_quarter_car_api_example_prints_the_lecture_frequencies(api_url: str) -> None:
    """01_quarter_car_api.py: exact and approximate body and wheel-hop frequencies as the
    lecture's worked example gives them (MECA0525, quarter car: 1.0445/10.534 Hz exact,
    1.0451/10.528 Hz approximate), damped modes as the eigenvalues of the equations of motion,
    and the peak body transmissibility as the maximum of the closed-form |Z1/Z0|."""
    _check_quarter_car(_run("01_quarter_car_api.py", "--api", api_url))


def test_the_core_example_prints_the_api_numbers_and_the_pitch_bounce_exercise(
    api_url: str,
) -> None:
    """02_core_without_server.py: the quarter car as 01 (same references, and the same printed
    lines as through the API), and the lecture's pitch-bounce exercise (MECA0525, "Exercise"
    slide: D1 = 34.43 s⁻², D2 = 6.83 m/s², D3 = 39.26 s⁻²; ω² = 31.17 and 42.52 s⁻², i.e.
    0.889 Hz and 1.038 Hz; oscillation centres −2.09 m and +0.84 m)."""
    out = _run("02_core_without_server.py")
    _check_quarter_car(out)
    through_api = _run("01_quarter_car_api.py", "--api", api_url)
    assert through_api.strip() in out
    assert "D1 = 34.43 1/s², D2 = 6.83 m/s², D3 = 39.26 1/s²" in out
    f1, l1 = _numbers(rf"mode 1: {NUMBER} Hz, bounce, oscillation centre {NUMBER} m", out)
    f2, l2 = _numbers(rf"mode 2: {NUMBER} Hz, pitch, oscillation centre {NUMBER} m", out)
    assert abs(f1 - 0.889) <= 5e-4 and abs(f2 - 1.038) <= 5e-4
    # The slide's centres come from the rounded ω² (l0 = D2/(ω² − D1)): 1e-2 m.
    assert abs(l1 + 2.09) <= 1e-2 and abs(l2 - 0.84) <= 1e-2


def test_the_wheelbase_filter_example_prints_the_closed_forms(api_url: str) -> None:
    """03_wheelbase_filter.py: for L = 2.815 m (lecture pitch-bounce car) at 10, 20, 30 m/s,
    bounce is filtered out where λ = 2L/(2k+1), i.e. f = V(k + ½)/L, k = 0, 1, ..., and pitch
    where λ = L/k, f = kV/L, k = 1, 2, ... (lecture MECA0525, wheelbase filtering: pitch input
    only at λ_s = 2L and 2L/k, k = 3, 5 ...; bounce input only at λ_s = L and L/k), every one
    between 0.5 and 20 Hz; the gains are |cos(πLf/V)| and |sin(πLf/V)| (Gillespie Fig 5.29)."""
    out = _run("03_wheelbase_filter.py", "--api", api_url)
    wheelbase = 2.815
    blocks = re.split(r"^V = ", out, flags=re.MULTILINE)[1:]
    assert len(blocks) == 3, out
    for speed, block in zip((10.0, 20.0, 30.0), blocks, strict=True):
        assert block.startswith(f"{speed:.0f} m/s")
        lines = dict(re.findall(r"(bounce|pitch) filtered out .* at \[Hz\]: (.*)", block))
        no_bounce = [float(x) for x in lines["bounce"].split()]
        no_pitch = [float(x) for x in lines["pitch"].split()]
        base = speed / wheelbase
        expected_no_bounce = [f for k in range(100) if 0.5 <= (f := base * (k + 0.5)) <= 20.0]
        expected_no_pitch = [f for k in range(1, 100) if 0.5 <= (f := base * k) <= 20.0]
        np.testing.assert_allclose(no_bounce, expected_no_bounce, atol=5e-4 + 1e-9)
        np.testing.assert_allclose(no_pitch, expected_no_pitch, atol=5e-4 + 1e-9)
    rows = re.findall(r"^\s+([0-9.]+)((?:\s+[0-9.]+ / [0-9.]+){3})$", out, flags=re.MULTILINE)
    assert [float(f) for f, _ in rows] == [1.0, 2.0, 5.0, 10.0, 15.0, 20.0], out
    for f, cells in rows:
        gains = re.findall(r"([0-9.]+) / ([0-9.]+)", cells)
        for speed, (bounce, pitch) in zip((10.0, 20.0, 30.0), gains, strict=True):
            phase = math.pi * wheelbase * float(f) / speed
            assert abs(float(bounce) - abs(math.cos(phase))) <= 5e-4 + 1e-9
            assert abs(float(pitch) - abs(math.sin(phase))) <= 5e-4 + 1e-9


@pytest.mark.parametrize("out_name", [None, "figure.png"])
def test_the_figure_example_writes_a_png(tmp_path: Path, out_name: str | None) -> None:
    """04_lecture_figure_by_hand.py: a PNG (signature and IHDR per the PNG specification, W3C
    PNG 2nd ed. §5.2 and §11.2.2) of at least 600 × 350 pixels, at --out or by default in the
    current directory; the printed peaks are those of Wong's single-dof transmissibility
    √[(1 + (2ζr)²)/((1 − r²)² + (2ζr)²)], at r = √(√(1 + 8ζ²) − 1)/(2ζ)."""
    args = [] if out_name is None else ["--out", out_name]
    out = _run("04_lecture_figure_by_hand.py", *args, cwd=tmp_path)
    path = Path(_printed_path(out))
    assert path == tmp_path / (out_name or "wong_fig_7_8.png")
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    length, kind, width, height = struct.unpack(">I4sII", data[8:24])
    assert (length, kind) == (13, b"IHDR")
    assert width >= 600 and height >= 350
    peaks = re.findall(rf"ζ =\s*{NUMBER}: peak \|X/Y\| = {NUMBER} at r = {NUMBER}", out)
    assert [float(z) for z, _, _ in peaks] == [0.1, 0.25, 0.5, 1.0]
    for zeta_text, value, ratio in peaks:
        zeta = float(zeta_text)
        r = math.sqrt(math.sqrt(1.0 + 8.0 * zeta**2) - 1.0) / (2.0 * zeta)
        t = math.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r**2) ** 2 + (2 * zeta * r) ** 2))
        assert abs(float(ratio) - r) <= 2e-3 and abs(float(value) - t) <= 2e-3


# --- 06: the typed client ------------------------------------------------------------------


def _quarter_car_transmissibility(car: dict[str, float], f_hz: float) -> float:
    """|Z1/Z0| of a quarter car from its two equations of motion (as :func:`_body_transmissibility`,
    with the car's own values and a tire damper c_t)."""
    w = 2.0 * math.pi * f_hz
    k = car["spring_rate_n_per_m"] + 1j * w * car["damping_n_s_per_m"]
    kt = car["tire_rate_n_per_m"] + 1j * w * car.get("tire_damping_n_s_per_m", 0.0)
    m_s, m_us = car["sprung_mass_kg"], car["unsprung_mass_kg"]
    return abs(kt * k / ((k - m_s * w**2) * (k + kt - m_us * w**2) - k**2))


@pytest.mark.slow  # generating the client takes a few seconds
def test_the_typed_client_example_runs_the_four_tasks(api_url: str) -> None:
    """06_typed_client.py, with a client it generates from the running API's spec:
    1. the peak against the closed-form |Z1/Z0| of the preset's quarter car, maximised here;
    2. the best damper of the sweep is within the travel limit, and every softer-riding damper
       of the grid breaks it (each checked through /quarter-car/random-response);
    3. the body's peak acceleration against the second difference of the bounce that the API
       gives at a 0.5 ms step (central differences, accurate to ~1e-4 of the peak);
    4. the 422 names the field, its unit and its bound."""
    generator = Path(sys.executable).parent / "openapi-python-client"
    if not generator.exists():
        pytest.skip("openapi-python-client is not installed (a test extra)")
    env = {**os.environ, "PATH": f"{generator.parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    done = subprocess.run(
        [
            sys.executable,
            str(ROOT / "examples" / "06_typed_client.py"),
            "--api",
            api_url,
            "--generate",
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
        env=env,
    )
    out = done.stdout
    presets = httpx.get(f"{api_url}/api/v1/presets").json()["presets"]
    car = next(p for p in presets if p["key"] == "lecture-quarter-car")["quarter_car"]
    value, hz = _numbers(rf"1\. body transmissibility peak: {NUMBER} at {NUMBER} Hz", out)
    best = minimize_scalar(
        lambda f: -_quarter_car_transmissibility(car, f),
        bounds=(0.5, 2.0),
        method="bounded",
        options={"xatol": 1e-9},
    )
    assert abs(hz - best.x) <= 1e-4 and abs(value + best.fun) <= 1e-4

    damping, comfort, travel_mm = _numbers(
        rf"2\. best damper of 12: {NUMBER} N·s/m, a_w {NUMBER} m/s², travel {NUMBER} mm", out
    )
    assert travel_mm <= 15.0
    sedan = next(p for p in presets if p["key"] == "sedan")["quarter_car"]
    for c in (500.0 * k for k in range(1, 13)):
        r = httpx.post(
            f"{api_url}/api/v1/quarter-car/random-response",
            json={
                "vehicle": {**sedan, "damping_n_s_per_m": c},
                "road": {"kind": "iso8608", "road_class": "C"},
                "speed_m_s": 20.0,
            },
        ).json()
        if r["weighted_body_acceleration_rms_m_s2"] < comfort - 5e-4:
            assert r["suspension_travel_rms_m"] > 0.015, c
    assert damping in [500.0 * k for k in range(1, 13)]

    peak, when, _seat = _numbers(
        rf"3\. bump: body acceleration {NUMBER} m/s² at {NUMBER} s, seat {NUMBER} m/s²", out
    )
    fine = httpx.post(
        f"{api_url}/api/v1/half-car/simulate",
        json={
            "preset": "lecture-half-car",
            "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 5.0},
            "speed_m_s": 10.0,
            "duration_s": 3.0,
            "time_step_s": 0.0005,
        },
    ).json()
    z, h = np.asarray(fine["bounce_m"]), 0.0005
    second = (z[2:] - 2 * z[1:-1] + z[:-2]) / h**2
    assert abs(peak - second.max()) <= 2e-3 * peak
    assert abs(when - h * (1 + int(np.argmax(second)))) <= 2 * h

    message = re.search(r"4\. HTTP 422: (.*)", out)
    assert message, out
    assert "spring_rate_n_per_m" in message.group(1) and "N/m" in message.group(1)
    assert "> 0" in message.group(1)


def test_the_nonlinear_damper_example_prints_the_cores_numbers(
    api_url: str, tmp_path: Path
) -> None:
    """07_nonlinear_damper.py: each case's peak body acceleration, airborne time and damper
    energy as the core computes them for the same cars (itself checked against DOP853 and the
    energy balance in tests/physics/test_nonlinear.py), and the plot written."""
    from olley.physics.nonlinear import BumpStop, Nonlinear, TableDamper
    from olley.physics.nonlinear.quarter_car import simulate_quarter_car
    from olley.physics.quarter_car import QuarterCar
    from olley.physics.roads import Pothole

    out = tmp_path / "plot.png"
    printed = _run("07_nonlinear_damper.py", "--api", api_url, "--out", str(out))
    assert out.stat().st_size > 10_000
    car = QuarterCar(400.0, 40.0, 25_000.0, 200_000.0, 1500.0)
    table = TableDamper(
        (-1.0, -0.3, -0.05, 0.0, 0.05, 0.3, 1.0),
        (-1300.0, -800.0, -250.0, 0.0, 400.0, 1500.0, 2600.0),
    )
    corner = Nonlinear(motion_ratio=0.8, damper=table, bump_stop=BumpStop(0.03, 1.5e5, 5e7))
    road = Pothole(0.08, 0.6, 3.0)
    for label, block in (("linear damper", None), ("damper table", corner)):
        run = simulate_quarter_car(car, road, 15.0, 1.5, nonlinear=block)
        e = run.extremes["body_acceleration_m_s2"]
        peak, airborne, energy = _numbers(
            rf"{label}.*peak body acceleration {NUMBER} m/s², airborne {NUMBER} ms, .* damper "
            rf"energy {NUMBER} J",
            printed,
        )
        assert peak == pytest.approx(max(-e.minimum, e.maximum), abs=0.006)
        assert airborne == pytest.approx(1e3 * run.airborne_time_s, abs=0.6)
        assert energy == pytest.approx(run.damper_energy_j, abs=0.6)
