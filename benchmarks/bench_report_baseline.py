"""The report's server time against an earlier revision of Olley, in the same run.

Run by hand (not a test)::

    .venv/bin/python benchmarks/bench_report_baseline.py                  # against BASELINE_REV
    .venv/bin/python benchmarks/bench_report_baseline.py --baseline HEAD~5 --rounds 7

``POST /api/v1/half-car/report`` through the app in process (FastAPI's TestClient: parsing and
validating the body, every section, the JSON encoding), for the dashboard's requests (a slider
change and the later request, with the half car and with the full car) and the documented
"everything" example. The bodies are built once, here, and sent alike to both trees, each in a
fresh interpreter, in alternating rounds (:mod:`benchmarks.baseline`); the figure is the median
over the rounds of each round's median, and the ratio is current / baseline.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import textwrap
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.baseline import alternate, short_revision

BASELINE_REV = "1e2872b"
"""The last commit before the API's layers (the report converted the vehicle per section)."""

WORKER = textwrap.dedent(
    """
    import json, statistics, sys, time, warnings
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient
    from olley.api.config import Settings
    from olley.api.main import create_app

    bodies = json.loads(open(sys.argv[1]).read())
    client = TestClient(create_app(Settings(response_cache_bytes=0)))

    def median_us(body, seconds=1.0):
        content = json.dumps(body)
        def call():
            r = client.post("/api/v1/half-car/report", content=content,
                            headers={"content-type": "application/json"})
            assert r.status_code == 200, r.text
        call()
        times, start = [], time.perf_counter()
        while time.perf_counter() - start < seconds or len(times) < 10:
            t0 = time.perf_counter()
            call()
            times.append(time.perf_counter() - t0)
        return statistics.median(times) * 1e6

    print(json.dumps({name: median_us(body) for name, body in bodies.items()}))
    """
)


def _bodies() -> dict[str, object]:
    from olley.api.main import create_app
    from olley_ui import report_request as rq
    from olley_ui import setup as su

    half = su.Setup()
    full = su.set_value(half, "model", "full")
    spec = create_app().openapi()
    report = spec["paths"]["/api/v1/half-car/report"]["post"]["requestBody"]["content"]
    everything = report["application/json"]["examples"]["everything"]["value"]

    def body(setup: su.Setup, *sections: object) -> object:
        return rq.report_request(setup, *sections).model_dump(mode="json")  # type: ignore[arg-type]

    return {
        "half car, slider change": body(half),
        "half car, later request": body(half, rq.LATER_SECTIONS),
        "full car, slider change": body(full),
        "full car, later request": body(full, rq.LATER_SECTIONS),
        "documented example: everything": everything,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default=BASELINE_REV, help="git revision to compare with")
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds per tree")
    args = parser.parse_args()
    rev = short_revision(args.baseline)
    runs = alternate(rev, WORKER, args.rounds, _bodies())
    print(
        f"POST /half-car/report in process, {rev} (baseline) against the working tree; "
        f"{args.rounds} alternating rounds; {platform.machine()}, {os.cpu_count()} CPUs, Python "
        f"{platform.python_version()}, load average {os.getloadavg()[0]:.1f}"
    )
    print(f"{'case':<34} {'baseline':>9} {'now':>9} {'ratio':>6}")
    for case in runs["current"][0]:
        base = statistics.median(run[case] for run in runs["baseline"]) / 1e3
        now = statistics.median(run[case] for run in runs["current"]) / 1e3
        print(f"{case:<34} {base:>7.2f}ms {now:>7.2f}ms {now / base:>5.2f}x")


if __name__ == "__main__":
    main()
