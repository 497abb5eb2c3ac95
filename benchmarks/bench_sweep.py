"""Benchmark of the batched random response beside the one-by-one loop it replaces.

Run by hand (not a test)::

    .venv/bin/python benchmarks/bench_sweep.py              # core rates, then 10^6 designs via jobs
    .venv/bin/python benchmarks/bench_sweep.py --rounds 5 --no-job

In alternating rounds, each in a fresh interpreter with one BLAS thread, it times on one core:

- the baseline, ``BASELINE_REV`` (the last commit before the sweeps) checked out in a temporary
  ``git worktree``: a loop of ``quarter_car_random_response`` / ``half_car_random_response``, one
  design per call (quadrature on the 4000-point grid refined at each resonance), as a script did
  before;
- the current tree: the same loop (one design per call, now exact), and the batched
  ``quarter_car_random_figures`` on 10⁵ quarter cars and ``half_car_random_figures`` on 10⁴ half
  cars (random spring rates and dampers around a passenger car, ISO 8608 class C, 20 m/s).

It prints the median rates [designs/s] and the ratios. Then (unless ``--no-job``) it posts a
background sweep of 10⁶ quarter-car designs (1000 spring rates × 1000 dampers) to the app in
process with the Dask engine (an embedded LocalCluster, one worker per core, started by the
job) and reports the time from the POST to the result, and the size of the answer.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import tempfile
import textwrap
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.baseline import alternate, short_revision

BASELINE_REV = "79ed200"
"""The last commit before the batched random response."""

WORKER = textwrap.dedent(
    """
    import json, sys, time
    import numpy as np
    from olley.physics import random_response as rr
    from olley.physics.half_car import Axle, HalfCar
    from olley.physics.quarter_car import QuarterCar
    from olley.physics.road_psd import iso8608_psd

    mode = sys.argv[2]
    road = iso8608_psd("C")
    rng = np.random.default_rng(0)

    def best_rate(run, count, repeats=3):
        best = 0.0
        for _ in range(repeats):
            start = time.perf_counter()
            run()
            best = max(best, count / (time.perf_counter() - start))
        return best

    out = {}
    loop_qc, loop_hc = 150, 60
    ks = rng.uniform(1.5e4, 3e4, loop_qc)
    cs = rng.uniform(800.0, 3000.0, loop_qc)
    out["quarter_loop"] = best_rate(
        lambda: [
            rr.quarter_car_random_response(QuarterCar(400.0, 40.0, k, 2e5, c), road, 20.0)
            for k, c in zip(ks, cs)
        ],
        loop_qc,
    )
    def half(k, c):
        axle = Axle(80.0, k, c, 4e5)
        return HalfCar(1200.0, 1.2, 1.2, 1.5, axle, Axle(80.0, 1.2 * k, c, 4e5))
    out["half_loop"] = best_rate(
        lambda: [
            rr.half_car_random_response(half(3e4 + k, c), road, 20.0)
            for k, c in zip(ks[:loop_hc], cs[:loop_hc])
        ],
        loop_hc,
    )
    if mode == "current":
        n = 100_000
        designs = {
            "sprung_mass_kg": 400.0, "unsprung_mass_kg": 40.0,
            "spring_rate_n_per_m": rng.uniform(1e4, 4e4, n), "tire_rate_n_per_m": 2e5,
            "damping_n_s_per_m": rng.uniform(500.0, 3000.0, n), "tire_damping_n_s_per_m": 0.0,
        }
        out["quarter_batch"] = best_rate(
            lambda: rr.quarter_car_random_figures(designs, road, 20.0), n, repeats=2
        )
        m = 10_000
        h = {"sprung_mass_kg": 1200.0, "pitch_radius_of_gyration_m": 1.2,
             "front_axle_to_cg_m": 1.2, "rear_axle_to_cg_m": 1.5}
        for axle in ("front", "rear"):
            h[f"{axle}.unsprung_mass_kg"] = 80.0
            h[f"{axle}.spring_rate_n_per_m"] = rng.uniform(3e4, 6e4, m)
            h[f"{axle}.damping_n_s_per_m"] = rng.uniform(1500.0, 5000.0, m)
            h[f"{axle}.tire_rate_n_per_m"] = 4e5
            h[f"{axle}.tire_damping_n_s_per_m"] = 0.0
        out["half_batch"] = best_rate(
            lambda: rr.half_car_random_figures(h, road, 20.0), m, repeats=2
        )
    print(json.dumps(out))
    """
)


def _job(designs_per_side: int) -> dict[str, float]:
    import numpy as np
    from fastapi.testclient import TestClient
    from olley.api.config import Settings
    from olley.api.jobs import runner as jobs
    from olley.api.main import create_app

    with tempfile.TemporaryDirectory() as directory:
        app = create_app(Settings(sweep_engine="dask", jobs_dir=directory))
        client = TestClient(app)
        body = {
            "vehicle": {
                "sprung_mass_kg": 400.0,
                "unsprung_mass_kg": 40.0,
                "spring_rate_n_per_m": 2e4,
                "tire_rate_n_per_m": 2e5,
                "damping_n_s_per_m": 1500.0,
            },
            "road": {"kind": "iso8608", "road_class": "C"},
            "speed_m_s": 20.0,
            "parameters": {
                "spring_rate_n_per_m": np.linspace(1e4, 5e4, designs_per_side).tolist(),
                "damping_n_s_per_m": np.linspace(300.0, 6000.0, designs_per_side).tolist(),
            },
            "constraints": {"suspension_travel_rms_m": {"max": 0.015}},
            "run": "background",
        }
        start = time.perf_counter()
        accepted = client.post("/api/v1/quarter-car/sweep", json=body)
        url = accepted.json()["status_url"]
        progress = []
        while True:
            state = client.get(url).json()
            progress.append(state["progress"])
            if state["state"] in ("done", "failed"):
                break
            time.sleep(0.2)
        computed = time.perf_counter() - start
        answer = client.get(state["result_url"])
        total = time.perf_counter() - start
        for _, engine in list(jobs._SHARED.values()):
            close = getattr(engine, "close", None)
            if close is not None:
                close()
        return {
            "designs": designs_per_side**2,
            "state_done_s": computed,
            "with_result_s": total,
            "answer_mb": len(answer.content) / 1e6,
            "progress_steps": len(set(progress)),
        }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline", default=BASELINE_REV)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--no-job", action="store_true", help="skip the 10^6-design job")
    args = parser.parse_args()

    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"Python {platform.python_version()}"
    )
    rows = alternate(short_revision(args.baseline), WORKER, args.rounds)

    def median(tree: str, key: str) -> float:
        return statistics.median(r[key] for r in rows[tree])

    base_qc, base_hc = median("baseline", "quarter_loop"), median("baseline", "half_loop")
    print(f"\none core, median of {args.rounds} rounds [designs/s]:")
    print(f"  quarter car, one call per design, {args.baseline}: {base_qc:10.0f}")
    print(
        f"  quarter car, one call per design, current:  {median('current', 'quarter_loop'):10.0f}"
        f"  ({median('current', 'quarter_loop') / base_qc:.1f}x)"
    )
    print(
        f"  quarter car, batched (10^5 designs):        {median('current', 'quarter_batch'):10.0f}"
        f"  ({median('current', 'quarter_batch') / base_qc:.0f}x the baseline loop)"
    )
    print(f"  half car, one call per design, {args.baseline}:    {base_hc:10.0f}")
    print(
        f"  half car, one call per design, current:     {median('current', 'half_loop'):10.0f}"
        f"  ({median('current', 'half_loop') / base_hc:.1f}x)"
    )
    print(
        f"  half car, batched (10^4 designs):           {median('current', 'half_batch'):10.0f}"
        f"  ({median('current', 'half_batch') / base_hc:.0f}x the baseline loop)"
    )
    if not args.no_job:
        job = _job(1000)
        print(
            f"\n10^6 quarter-car designs through the job API (Dask LocalCluster, "
            f"{os.cpu_count()} workers, cluster start included):"
        )
        print(
            f"  done after {job['state_done_s']:.1f} s; with the JSON result fetched "
            f"{job['with_result_s']:.1f} s ({job['answer_mb']:.0f} MB); "
            f"{job['progress_steps']} distinct progress values seen"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
