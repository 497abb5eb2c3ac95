"""Benchmark of the REST API: a 400-point quarter-car frequency response over loopback.

Run by hand (not a test)::

    .venv/bin/python benchmarks/bench_api.py            # or: make bench
    .venv/bin/python benchmarks/bench_api.py --requests 500 --max-seconds 10

It starts ``olley api`` (uvicorn, one process) on a free loopback port, then measures p50/p99
latency and requests per second of ``POST /api/v1/quarter-car/frequency-response`` (the lecture's
quarter car, 400 log-spaced points, 0.1-30 Hz) with 1 client and with 32 concurrent clients
(httpx; each scenario bounded by a request count and a time limit), and with 32 clients again
on raw keep-alive sockets, whose client costs far less CPU than httpx. Then, in process, it breaks
one request down into where the time goes: request parsing and validation, the frequency grid,
the physics, the conversion to curves (magnitude, unwrapped phase, finiteness checks) and the
JSON encoding, with FastAPI's default encoding (validate the returned model again, then
``dump_json``) and the standard library's ``json.dumps`` for comparison.

The client runs on the same machine as the server, so with 32 clients the two compete for the
cores; the figures are those of the whole loopback system.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import platform
import socket
import statistics
import subprocess
import sys
import time
import timeit
from collections.abc import Callable
from typing import Any

import httpx

PATH = "/api/v1/quarter-car/frequency-response"
BODY: dict[str, Any] = {
    "vehicle": {
        "sprung_mass_kg": 1814.0,
        "unsprung_mass_kg": 181.0,
        "spring_rate_n_per_m": 88_000.0,
        "tire_rate_n_per_m": 704_000.0,
        "damping_n_s_per_m": 7580.0,
        "tire_damping_n_s_per_m": 0.0,
    },
    "f_min_hz": 0.1,
    "f_max_hz": 30.0,
    "points": 400,
    "spacing": "log",
}
RAW = json.dumps(BODY).encode()
HEADERS = {"content-type": "application/json"}


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        port: int = sock.getsockname()[1]
        return port


def _start_server(port: int) -> subprocess.Popen[bytes]:
    command = [sys.executable, "-m", "olley.cli", "api", "--host", "127.0.0.1"]
    command += ["--port", str(port), "--log-level", "warning"]
    server = subprocess.Popen(command)
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"http://127.0.0.1:{port}/api/v1/health", timeout=1.0).status_code == 200:
                return server
        except httpx.HTTPError:
            time.sleep(0.1)
    server.kill()
    raise RuntimeError("olley api did not start within 30 s")


def _cpu_s(pid: int) -> float:
    """CPU time (user + system) of a process so far [s]; NaN where /proc is not available."""
    try:
        with open(f"/proc/{pid}/stat") as stat:
            fields = stat.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return float("nan")


def _load() -> str:
    try:
        return ", ".join(f"{value:.2f}" for value in os.getloadavg())
    except OSError:
        return "n/a"


def _summary(latencies_s: list[float], wall_s: float) -> dict[str, float]:
    ordered = sorted(latencies_s)

    def pct(q: float) -> float:
        return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))] * 1e3

    return {
        "requests": len(ordered),
        "p50_ms": pct(0.50),
        "p99_ms": pct(0.99),
        "mean_ms": statistics.fmean(ordered) * 1e3,
        "req_per_s": len(ordered) / wall_s,
        "errors": 0,
    }


def _one_client(
    url: str, requests: int, max_seconds: float, *, baseline: bool = False
) -> dict[str, float]:
    """One client in a loop; ``baseline`` sends ``GET /health`` instead of the curve request."""
    latencies: list[float] = []

    def send(client: httpx.Client) -> httpx.Response:
        if baseline:
            return client.get(url)
        return client.post(url, content=RAW, headers=HEADERS)

    with httpx.Client(timeout=10.0) as client:
        for _ in range(50):  # warm-up: connection, caches, thread pool
            send(client)
        start = time.perf_counter()
        while len(latencies) < requests and time.perf_counter() - start < max_seconds:
            t0 = time.perf_counter()
            response = send(client)
            latencies.append(time.perf_counter() - t0)
            if response.status_code != 200:
                raise RuntimeError(f"{response.status_code}: {response.text[:200]}")
        wall = time.perf_counter() - start
    return _summary(latencies, wall)


async def _many_clients(
    url: str, clients: int, requests: int, max_seconds: float
) -> dict[str, float]:
    latencies: list[float] = []
    errors = 0
    limits = httpx.Limits(max_connections=clients, max_keepalive_connections=clients)
    async with httpx.AsyncClient(timeout=30.0, limits=limits) as client:
        await asyncio.gather(
            *(client.post(url, content=RAW, headers=HEADERS) for _ in range(2 * clients)),
            return_exceptions=True,
        )
        start = time.perf_counter()
        remaining = requests

        async def worker() -> None:
            nonlocal remaining, errors
            while remaining > 0 and time.perf_counter() - start < max_seconds:
                remaining -= 1
                t0 = time.perf_counter()
                try:
                    response = await client.post(url, content=RAW, headers=HEADERS)
                except httpx.TransportError:  # e.g. a keep-alive connection the server closed
                    errors += 1
                    continue
                latencies.append(time.perf_counter() - t0)
                if response.status_code != 200:
                    raise RuntimeError(f"{response.status_code}: {response.text[:200]}")

        await asyncio.gather(*(worker() for _ in range(clients)))
        wall = time.perf_counter() - start
    return _summary(latencies, wall) | {"errors": errors}


async def _raw_clients(
    port: int, clients: int, requests: int, max_seconds: float
) -> dict[str, float]:
    """Like :func:`_many_clients` with a minimal HTTP/1.1 keep-alive client on raw sockets.

    httpx costs the client more CPU per request than the server spends; on a 2-core machine
    the 32-client httpx figure is bounded by the client. This client only writes the same
    request bytes and reads the answer by its Content-Length, so the figure is the server's.
    """
    request = (
        f"POST {PATH} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
        f"Content-Type: application/json\r\nContent-Length: {len(RAW)}\r\n\r\n"
    ).encode() + RAW
    latencies: list[float] = []
    remaining = requests

    async def exchange(reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        writer.write(request)
        head = await reader.readuntil(b"\r\n\r\n")
        if not head.startswith(b"HTTP/1.1 200"):
            raise RuntimeError(head[:200].decode(errors="replace"))
        length = next(
            int(line.split(b":", 1)[1])
            for line in head.split(b"\r\n")
            if line.lower().startswith(b"content-length:")
        )
        await reader.readexactly(length)

    async def worker(start: float) -> None:
        nonlocal remaining
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        try:
            await exchange(reader, writer)  # warm-up
            while remaining > 0 and time.perf_counter() - start < max_seconds:
                remaining -= 1
                t0 = time.perf_counter()
                await exchange(reader, writer)
                latencies.append(time.perf_counter() - t0)
        finally:
            writer.close()

    start = time.perf_counter()
    await asyncio.gather(*(worker(start) for _ in range(clients)))
    wall = time.perf_counter() - start
    return _summary(latencies, wall)


def _time_us(function: Callable[[], object], number: int = 200, repeat: int = 7) -> float:
    """Median over ``repeat`` runs of the mean time of ``number`` calls [µs]."""
    runs = timeit.repeat(function, number=number, repeat=repeat)
    return statistics.median(runs) / number * 1e6


def breakdown() -> list[tuple[str, float]]:
    """Where one request's time goes, in process [µs per request]."""
    from olley.api.responses import json_bytes
    from olley.api.services import convert
    from olley.physics.quarter_car import quarter_car_response
    from olley_shared.schemas.quarter_car import (
        QuarterCarFrequencyRequest,
        QuarterCarFrequencyResponse,
    )

    request = QuarterCarFrequencyRequest.model_validate(json.loads(RAW))
    grid = convert.grid(request)
    car = convert.quarter_car(request.vehicle)
    result = quarter_car_response(car, grid)
    model = convert.quarter_car_curves(result)
    as_python = model.model_dump()
    return [
        (
            "parse JSON + validate request",
            _time_us(lambda: QuarterCarFrequencyRequest.model_validate(json.loads(RAW))),
        ),
        ("frequency grid (core)", _time_us(lambda: convert.grid(request))),
        ("physics: quarter_car_response (core)", _time_us(lambda: quarter_car_response(car, grid))),
        ("curves: magnitude, phase, finite", _time_us(lambda: convert.quarter_car_curves(result))),
        ("JSON encoding: orjson (used)", _time_us(lambda: json_bytes(model))),
        (
            "  vs FastAPI default: validate + dump_json",
            _time_us(
                lambda: QuarterCarFrequencyResponse.model_validate(as_python).model_dump_json()
            ),
        ),
        ("  vs stdlib json.dumps", _time_us(lambda: json.dumps(as_python), number=50)),
        ("response size [bytes, not µs]", float(len(json_bytes(model)))),
    ]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--requests", type=int, default=2000, help="per scenario")
    parser.add_argument("--max-seconds", type=float, default=20.0, help="per scenario")
    parser.add_argument("--clients", type=int, default=32)
    args = parser.parse_args()

    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
        f"Python {platform.python_version()}, {platform.system()} {platform.release()}"
    )
    print(f"request: POST {PATH}, 400-point quarter car, body {len(RAW)} bytes")
    port = _free_port()
    server = _start_server(port)
    try:
        url = f"http://127.0.0.1:{port}{PATH}"
        # Baseline in the same run (the machines are noisy): the cheapest route, same client.
        health = _one_client(
            f"http://127.0.0.1:{port}/api/v1/health", args.requests, args.max_seconds, baseline=True
        )
        cpu0 = _cpu_s(server.pid)
        single = _one_client(url, args.requests, args.max_seconds)
        cpu1 = _cpu_s(server.pid)
        many = asyncio.run(_many_clients(url, args.clients, args.requests, args.max_seconds))
        cpu2 = _cpu_s(server.pid)
        raw = asyncio.run(_raw_clients(port, args.clients, args.requests, args.max_seconds))
        cpu3 = _cpu_s(server.pid)
        raw["server_cpu_ms"] = (cpu3 - cpu2) / (raw["requests"] + args.clients) * 1e3
        # Server CPU per request (warm-up requests included: 50, resp. 2 × clients).
        single["server_cpu_ms"] = (cpu1 - cpu0) / (single["requests"] + 50) * 1e3
        many["server_cpu_ms"] = (cpu2 - cpu1) / (many["requests"] + 2 * args.clients) * 1e3
    finally:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
    header = f"{'scenario':<14}{'requests':>9}{'p50 ms':>9}{'p99 ms':>9}{'mean ms':>9}"
    print(f"\n{header}{'req/s':>9}{'server CPU ms/req':>19}{'errors':>8}")
    rows = (
        ("1 client", single),
        (f"{args.clients} clients", many),
        (f"{args.clients} raw", raw),
    )
    for name, row in rows:
        print(
            f"{name:<14}{row['requests']:>9.0f}{row['p50_ms']:>9.2f}{row['p99_ms']:>9.2f}"
            f"{row['mean_ms']:>9.2f}{row['req_per_s']:>9.0f}{row['server_cpu_ms']:>19.2f}"
            f"{row['errors']:>8.0f}"
        )
    print(
        f"baseline GET /health, 1 client: p50 {health['p50_ms']:.2f} ms, p99 "
        f"{health['p99_ms']:.2f} ms; the 400-point response's p50 is "
        f"{single['p50_ms'] / health['p50_ms']:.1f}× the baseline's"
    )
    print(f"load average (1, 5, 15 min) after the runs: {_load()}")
    print(
        f"'{args.clients} raw': {args.clients} clients on raw keep-alive sockets (see _raw_clients)"
    )
    print("\nin-process breakdown of one request [µs, median]:")
    for name, value in breakdown():
        print(f"  {name:<44}{value:>10.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
