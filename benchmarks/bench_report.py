"""The report of a slider change, in process: the half car beside the full car, by section.

Run by hand (not a test)::

    .venv/bin/python benchmarks/bench_report.py [--rounds 7] [--number 20]

It times ``olley.api.services.report.report`` and the JSON encoding of its answer (what the API
does for ``POST /half-car/report`` once the request is parsed) for the dashboard's default
setup: the sections of a slider change (``olley_ui.report_request.SLIDER_SECTIONS``), then the
later request's, with the half car and with the full car, then each section alone. The cases
alternate within each round, so that a noisy machine slows them alike; the figure is the median
over the rounds of each round's median.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from olley.api.responses import json_bytes
from olley.api.services.report import report
from olley_shared.schemas.report import HalfCarReportRequest
from olley_shared.vocabulary import MAX_SIMULATION_SAMPLES
from olley_ui import report_request as rq
from olley_ui import setup as su


def _case(request: HalfCarReportRequest) -> Callable[[], int]:
    def run() -> int:
        return len(json_bytes(report(request, MAX_SIMULATION_SAMPLES)))

    return run


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--number", type=int, default=20, help="calls per case per round")
    args = parser.parse_args()
    half = su.Setup()
    full = su.set_value(half, "model", "full")
    cases: dict[str, Callable[[], int]] = {
        "half car, slider change": _case(rq.report_request(half)),
        "half car, later request": _case(rq.report_request(half, rq.LATER_SECTIONS)),
        "full car, slider change": _case(rq.report_request(full)),
        "full car, later request": _case(rq.report_request(full, rq.LATER_SECTIONS)),
    }
    for section in rq.report_request(full, [*rq.SLIDER_SECTIONS, *rq.LATER_SECTIONS]).sections:
        cases[f"  {section}"] = _case(rq.report_request(full, [section]))
    sizes = {name: run() for name, run in cases.items()}  # (warm-up)
    medians: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(args.rounds):
        for name, run in cases.items():
            times = []
            for _ in range(args.number):
                t0 = time.perf_counter()
                run()
                times.append(time.perf_counter() - t0)
            medians[name].append(statistics.median(times))
    print(
        f"{platform.machine()}, {os.cpu_count()} CPUs, Python {platform.python_version()}, "
        f"{args.rounds} rounds of {args.number}, load average "
        + ", ".join(f"{v:.2f}" for v in os.getloadavg())
    )
    print(f"{'case':<34} {'median':>9} {'answer':>9}")
    for name, values in medians.items():
        print(f"{name:<34} {1000 * statistics.median(values):7.2f}ms {sizes[name] / 1e3:7.0f}kB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
