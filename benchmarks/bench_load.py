"""Load benchmark: a lecture hall of clients against ``olley api`` and a FastAPI hello world.

Run by hand (not a test)::

    .venv/bin/python benchmarks/bench_load.py [--seconds 60] [--clients 32] [--workers 1 2]

For each worker count it starts ``olley api --workers N`` and FastAPI's hello world
(``benchmarks/hello_app.py``) under uvicorn with the same ``--workers N``, one after the other on
free loopback ports, and drives each with ``--clients`` concurrent keep-alive connections for
``--seconds``:

- hello world: ``GET /``, each client sending its next request as soon as the answer is in;
- frequency response: ``POST /api/v1/quarter-car/frequency-response``, the lecture's quarter
  car on 400 log-spaced points, the same way: the same body each time (a room on one preset:
  after the first, every answer comes from the API's response cache), then a new body each time
  (a spring rate of its own: every answer computed);
- report: ``POST /api/v1/half-car/report`` of the dashboard's default setup, the sections of a
  slider change (everything but the parameter study and the ride-limiting speed), the same way
  (the same body, then every body new);
- report, paced: new reports, each client sending one every ``--pace`` seconds (a room of
  students, each changing a slider that often), so the figures are latencies, not a queue.

The client is a minimal HTTP/1.1 client on raw sockets (asyncio, one process): it writes the
request bytes and reads each answer by its Content-Length, so that it costs the shared cores
far less than the servers do. Every answer that is not a 200, and every broken connection, is
counted as an error.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import platform
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import httpx
from olley_ui import report_request as rq
from olley_ui import setup as su

from benchmarks.bench_api import BODY as FREQUENCY_BODY
from benchmarks.bench_api import PATH as FREQUENCY_PATH
from tests.e2e.harness import free_port

HERE = Path(__file__).resolve().parent
REPORT_BODY = rq.report_request(su.Setup()).model_dump_json().encode()


@dataclass
class Result:
    latencies_s: list[float]
    errors: int
    wall_s: float

    def pct_ms(self, q: float) -> float:
        ordered = sorted(self.latencies_s)
        if not ordered:
            return float("nan")
        return 1e3 * ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]

    @property
    def rps(self) -> float:
        return len(self.latencies_s) / self.wall_s


def _request(method: str, path: str, port: int, body: bytes = b"") -> bytes:
    head = f"{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
    if body:
        head += f"Content-Type: application/json\r\nContent-Length: {len(body)}\r\n"
    return (head + "\r\n").encode() + body


async def _drive(
    requests: list[bytes], port: int, clients: int, seconds: float, pace_s: float
) -> Result:
    """Drive the server with the requests in turn (one: the same request again and again)."""
    latencies: list[float] = []
    errors = 0
    sent = 0

    async def exchange(reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> bool:
        nonlocal sent
        writer.write(requests[sent % len(requests)])
        sent += 1
        head = await reader.readuntil(b"\r\n\r\n")
        length = next(
            int(line.split(b":", 1)[1])
            for line in head.split(b"\r\n")
            if line.lower().startswith(b"content-length:")
        )
        await reader.readexactly(length)
        return head.startswith(b"HTTP/1.1 200")

    async def client(start: float, offset_s: float) -> None:
        nonlocal errors
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        try:
            await exchange(reader, writer)  # warm-up
            await asyncio.sleep(offset_s)
            next_at = time.perf_counter()
            while time.perf_counter() - start < seconds:
                t0 = time.perf_counter()
                try:
                    ok = await exchange(reader, writer)
                except (OSError, asyncio.IncompleteReadError, StopIteration):
                    errors += 1
                    writer.close()
                    reader, writer = await asyncio.open_connection("127.0.0.1", port)
                    continue
                latencies.append(time.perf_counter() - t0)
                errors += not ok
                if pace_s > 0.0:
                    next_at += pace_s
                    await asyncio.sleep(max(0.0, next_at - time.perf_counter()))
        finally:
            writer.close()

    start = time.perf_counter()
    # Paced clients start spread over one period, as a room's do.
    offsets = [pace_s * i / clients for i in range(clients)] if pace_s > 0.0 else [0.0] * clients
    await asyncio.gather(*(client(start, o) for o in offsets))
    return Result(latencies, errors, time.perf_counter() - start)


DISTINCT = 40_000
"""Distinct frequency-response bodies (a quarter as many reports): more than a run sends, and
far more than the response cache keeps."""


def _distinct_frequency_bodies(n: int) -> list[dict[str, object]]:
    vehicle = FREQUENCY_BODY["vehicle"]
    return [
        {**FREQUENCY_BODY, "vehicle": {**vehicle, "spring_rate_n_per_m": 60_000.0 + 0.5 * k}}
        for k in range(n)
    ]


def _distinct_report_bodies(n: int) -> list[bytes]:
    return [
        rq.report_request(
            su.set_value(su.Setup(), "vehicle.front.spring_rate_n_per_m", 30_000.0 + 0.5 * k)
        )
        .model_dump_json()
        .encode()
        for k in range(n)
    ]


def _start(command: list[str], ready_url: str) -> subprocess.Popen[bytes]:
    server = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60.0
    while time.monotonic() < deadline:
        try:
            if httpx.get(ready_url, timeout=1.0).status_code == 200:
                time.sleep(1.0)  # every worker up
                return server
        except httpx.HTTPError:
            time.sleep(0.2)
    server.kill()
    raise RuntimeError(f"{command} did not answer within 60 s")


def _stop(server: subprocess.Popen[bytes]) -> None:
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0, help="per scenario")
    parser.add_argument("--clients", type=int, default=32)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--pace", type=float, default=0.5, help="paced report: s per client")
    args = parser.parse_args()
    print(
        f"{platform.machine()}, {os.cpu_count()} CPUs, Python {platform.python_version()}, "
        f"{args.clients} clients, {args.seconds:g} s per scenario, load average "
        + ", ".join(f"{v:.2f}" for v in os.getloadavg())
    )
    rows: list[tuple[int, str, Result]] = []
    for workers in args.workers:
        port = free_port()
        hello = _start(
            [
                *(sys.executable, "-m", "uvicorn", "hello_app:app", "--app-dir", str(HERE)),
                *("--port", str(port), "--workers", str(workers), "--log-level", "warning"),
            ],
            f"http://127.0.0.1:{port}/",
        )
        try:
            got = asyncio.run(
                _drive([_request("GET", "/", port)], port, args.clients, args.seconds, 0.0)
            )
            rows.append((workers, "hello world", got))
        finally:
            _stop(hello)
        port = free_port()
        olley = _start(
            [
                *(sys.executable, "-m", "olley.cli", "api", "--port", str(port)),
                *("--workers", str(workers), "--log-level", "warning"),
            ],
            f"http://127.0.0.1:{port}/api/v1/health",
        )
        try:
            frequency = [
                _request("POST", FREQUENCY_PATH, port, json.dumps(FREQUENCY_BODY).encode())
            ]
            report = [_request("POST", "/api/v1/half-car/report", port, REPORT_BODY)]
            # Every request a new design (a spring rate of its own): none is in the API's
            # response cache, so these figures are those of computing every answer.
            frequencies = [
                _request("POST", FREQUENCY_PATH, port, json.dumps(body).encode())
                for body in _distinct_frequency_bodies(DISTINCT)
            ]
            reports = [
                _request("POST", "/api/v1/half-car/report", port, body)
                for body in _distinct_report_bodies(DISTINCT // 4)
            ]
            for name, request, pace in (
                ("frequency response, the same body", frequency, 0.0),
                ("frequency response, every body new", frequencies, 0.0),
                ("report, the same body", report, 0.0),
                ("report, every body new", reports, 0.0),
                (f"report, new, one per {args.pace:g} s per client", reports, args.pace),
            ):
                got = asyncio.run(_drive(request, port, args.clients, args.seconds, pace))
                rows.append((workers, name, got))
        finally:
            _stop(olley)

    print(f"{'workers':>7}  {'scenario':<36} {'req/s':>7} {'p50':>8} {'p99':>8} {'errors':>6}")
    hello_rps = {w: r.rps for w, name, r in rows if name == "hello world"}
    for workers, name, r in rows:
        share = f"  ({100 * r.rps / hello_rps[workers]:.0f} % of hello world)"
        print(
            f"{workers:>7}  {name:<36} {r.rps:7.0f} {r.pct_ms(0.5):6.1f}ms {r.pct_ms(0.99):6.1f}ms "
            f"{r.errors:>6}" + (share if name != "hello world" else "")
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
