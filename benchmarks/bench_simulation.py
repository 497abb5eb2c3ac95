"""Benchmark of the half-car simulation against an earlier version of Olley, in the same run.

Run by hand (not a test)::

    .venv/bin/python benchmarks/bench_simulation.py                 # against BASELINE_REV
    .venv/bin/python benchmarks/bench_simulation.py --baseline HEAD~3 --rounds 7

The simulation became exact for the continuous road (a bump, pothole, step or sine in closed
form, a sampled profile linear between its own samples), with the extremes found between the
samples; an ordinary simulation was to cost at most twice what it did. This
script checks the baseline revision out into a temporary ``git worktree``, then, in alternating
rounds so that both see the same machine, times in a fresh interpreter per tree:

- the core, ``simulate_half_car`` alone, on each case (median of many calls);
- a whole request, ``POST /api/v1/half-car/simulate`` through the app in process (FastAPI's
  TestClient: validation, the core, the conversion and the JSON encoding of every curve).

It prints the median over the rounds of each figure and the ratio current / baseline. The
cases are the dashboard's default (an 8 cm, 3.7 m speed hump at 30 km/h, until the car has
settled), the lecture half car over a 5 cm, 0.5 m bump at 10 m/s, a step, a sine, and an
ISO 8608 class D random road at 72 km/h, all at the dashboard's 5 ms time step.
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

BASELINE_REV = "6d1b478"
"""The last commit before the exact simulation."""

WORKER = textwrap.dedent(
    """
    import json, statistics, sys, time
    from fastapi.testclient import TestClient
    from olley.api.main import create_app
    from olley.physics.half_car import Axle, HalfCar
    from olley.physics.road_psd import iso8608_psd, random_sampled_profile
    from olley.physics.roads import CosineBump, Sine, Step
    from olley.physics.simulation import simulate_half_car

    AXLE = {"unsprung_mass_kg": 80.0, "damping_n_s_per_m": 4000.0,
            "tire_rate_n_per_m": 400000.0, "tire_damping_n_s_per_m": 0.0}
    VEHICLE = {"sprung_mass_kg": 2120.0, "pitch_radius_of_gyration_m": 1.33,
               "front_axle_to_cg_m": 1.267, "rear_axle_to_cg_m": 1.548,
               "front": {**AXLE, "spring_rate_n_per_m": 38356.0},
               "rear": {**AXLE, "spring_rate_n_per_m": 41989.0, "damping_n_s_per_m": 3800.0}}
    CAR = HalfCar(**{k: v for k, v in VEHICLE.items() if k not in ("front", "rear")},
                  front=Axle(**VEHICLE["front"]), rear=Axle(**VEHICLE["rear"]))
    RANDOM = {"kind": "random", "road_class": "D", "seed": 1, "length_m": 200.0,
              "step_m": 0.05, "start_m": -8.0}
    CASES = {
        "dashboard default: 8 cm x 3.7 m hump, 8.33 m/s, 4.7 s": (
            {"kind": "bump", "height_m": 0.08, "length_m": 3.7, "start_m": 3.0},
            CosineBump(0.08, 3.7, 3.0), 8.333, 4.7),
        "lecture car, 5 cm x 0.5 m bump, 10 m/s, 3 s": (
            {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 5.0},
            CosineBump(0.05, 0.5, 5.0), 10.0, 3.0),
        "3 cm step, 15 m/s, 3 s": (
            {"kind": "step", "height_m": 0.03, "start_m": 5.0},
            Step(0.03, 5.0), 15.0, 3.0),
        "1 cm sine, 8 m, 10 m/s, 6 s": (
            {"kind": "sine", "amplitude_m": 0.01, "wavelength_m": 8.0},
            Sine(0.01, 8.0), 10.0, 6.0),
        "ISO 8608 class D, 0.05 m samples, 20 m/s, 8 s": (
            RANDOM, random_sampled_profile(iso8608_psd("D"), 200.0, 0.05, 1, -8.0), 20.0, 8.0),
    }
    client = TestClient(create_app())

    def median_us(call, seconds=1.0):
        call()
        times, start = [], time.perf_counter()
        while time.perf_counter() - start < seconds or len(times) < 20:
            t0 = time.perf_counter()
            call()
            times.append(time.perf_counter() - t0)
        return statistics.median(times) * 1e6

    out = {}
    for name, (road_json, road, speed, duration) in CASES.items():
        body = json.dumps({"vehicle": VEHICLE, "road": road_json, "speed_m_s": speed,
                           "duration_s": duration, "time_step_s": 0.005})
        def request():
            r = client.post("/api/v1/half-car/simulate", content=body,
                            headers={"content-type": "application/json"})
            assert r.status_code == 200, r.text
        out[name] = {
            "core_us": median_us(lambda: simulate_half_car(CAR, road, speed, duration, 0.005)),
            "request_us": median_us(request),
        }
    print(json.dumps(out))
    """
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default=BASELINE_REV, help="git revision to compare with")
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds per tree")
    args = parser.parse_args()
    rev = short_revision(args.baseline)
    runs = alternate(rev, WORKER, args.rounds)
    print(
        f"half-car simulation, {rev} (baseline) against the working tree; {args.rounds} "
        f"alternating rounds; {platform.machine()}, {os.cpu_count()} CPUs, Python "
        f"{platform.python_version()}, load average {os.getloadavg()[0]:.1f}"
    )
    print(
        f"{'case':<52} {'core: base':>10} {'now':>8} {'ratio':>6}   {'request: base':>13} "
        f"{'now':>8} {'ratio':>6}"
    )
    for case in runs["current"][0]:
        fig = {
            (tree, what): statistics.median(run[case][what] for run in runs[tree])
            for tree in runs
            for what in ("core_us", "request_us")
        }
        base_core, now_core = fig["baseline", "core_us"] / 1e3, fig["current", "core_us"] / 1e3
        base_req, now_req = fig["baseline", "request_us"] / 1e3, fig["current", "request_us"] / 1e3
        print(
            f"{case:<52} {base_core:>8.2f}ms {now_core:>6.2f}ms {now_core / base_core:>5.2f}x   "
            f"{base_req:>11.2f}ms {now_req:>6.2f}ms {now_req / base_req:>5.2f}x"
        )


if __name__ == "__main__":
    main()
