"""The nonlinear engine's throughput against a per-design solve_ivp loop, in the same run.

Run by hand (not a test)::

    .venv/bin/python benchmarks/bench_nonlinear.py                 # 2000 designs, 5000 steps
    .venv/bin/python benchmarks/bench_nonlinear.py --designs 4000 --baseline 8

Each design is a quarter car with a table damper (5 points, its forces scaled per design) and
both stops (the bump stop's gap per design), driven over the same ISO 8608 class C road at
20 m/s for 5 s, 5000 steps of 1 ms. The engine runs every design in one call on one thread
(``numba.set_num_threads(1)``: designs per second per core), keeping the summaries only; the
baseline integrates a few of the same designs one by one with ``scipy.integrate.solve_ivp``
(RK45, rtol 1e-6, steps ≤ 1 ms, the road interpolated), its right-hand side the same equations
in numpy. The figures are the best of ``--rounds`` runs; the engine is compiled (or loaded from
numba's cache) before timing.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> None:
    import numba
    from olley.physics.constants import GRAVITY_M_S2
    from olley.physics.nonlinear import BumpStop, Nonlinear, ReboundStop, TableDamper
    from olley.physics.nonlinear.engine import run_batch, sub_steps
    from olley.physics.nonlinear.quarter_car import batch_model
    from olley.physics.quarter_car import QuarterCar
    from olley.physics.road_psd import iso8608_psd, random_sampled_profile
    from olley.physics.roads import road_elevation_m, road_slope
    from scipy.integrate import solve_ivp

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--designs", type=int, default=2000)
    parser.add_argument("--baseline", type=int, default=4, help="designs through solve_ivp")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()

    numba.set_num_threads(1)
    car = QuarterCar(
        sprung_mass_kg=400.0,
        unsprung_mass_kg=40.0,
        spring_rate_n_per_m=25_000.0,
        tire_rate_n_per_m=200_000.0,
    )
    velocity = (-1.0, -0.1, 0.0, 0.1, 1.0)
    force = np.array([-900.0, -250.0, 0.0, 500.0, 1800.0])
    scales = np.linspace(0.5, 2.0, args.designs)
    gaps = np.linspace(0.01, 0.04, args.designs)
    blocks = [
        Nonlinear(
            motion_ratio=1.2,
            damper=TableDamper(velocity, tuple(force * s)),
            bump_stop=BumpStop(float(g), 2e5, 5e7),
            rebound_stop=ReboundStop(0.05, 1e5),
        )
        for s, g in zip(scales, gaps, strict=True)
    ]
    steps, h, speed = 5000, 1e-3, 20.0
    profile = random_sampled_profile(iso8608_psd("C"), 120.0, 0.05, seed=1)
    model = batch_model([car] * args.designs, blocks)
    sub = sub_steps(model, h)
    fine = np.arange(2 * steps * sub + 1) * (h / (2 * sub))
    x = speed * fine
    z, zd = road_elevation_m(profile, x), speed * road_slope(profile, x)
    x0 = np.zeros((args.designs, 4))
    x0[:, :2] = z[0]
    index = np.zeros(args.designs, np.int64)

    def engine() -> None:
        run_batch(model, x0, z[None, :, None], zd[None, :, None], index, h, steps, sub, False)

    run_batch(model, x0, z[None, :, None], zd[None, :, None], index, h, 1, sub, False)  # compile
    best = min(_timed(engine) for _ in range(args.rounds))
    per_core = args.designs / best

    weight = (car.sprung_mass_kg + car.unsprung_mass_kg) * GRAVITY_M_S2

    def one(block: Nonlinear) -> None:
        assert block.damper is not None and block.bump_stop and block.rebound_stop
        tv, tf = (np.asarray(a) for a in block.damper.table())
        r, b, rb = block.motion_ratio, block.bump_stop, block.rebound_stop

        def rhs(t: float, y: np.ndarray) -> list[float]:
            zs, zu, vs, vu = y
            xx, vd = zs - zu, r * (vs - vu)
            fd = float(np.interp(vd, tv, tf))
            db = -r * xx - b.gap_m
            fb = b.rate_n_per_m * db + b.cubic_rate_n_per_m3 * db**3 if db > 0 else 0.0
            dr = r * xx - rb.gap_m
            fr = rb.rate_n_per_m * dr if dr > 0 else 0.0
            s = -car.spring_rate_n_per_m * xx + r * (fb - fd - fr)
            zr = float(np.interp(speed * t, x, z))
            tire = max(-weight, car.tire_rate_n_per_m * (zr - zu))
            return [vs, vu, s / car.sprung_mass_kg, (-s + tire) / car.unsprung_mass_kg]

        solve_ivp(rhs, (0.0, steps * h), [z[0], z[0], 0.0, 0.0], rtol=1e-6, max_step=h)

    baseline = min(
        _timed(lambda: [one(b) for b in blocks[: args.baseline]]) for _ in range(args.rounds)
    )
    per_design = args.baseline / baseline
    load = os.getloadavg()[0]
    print(
        f"nonlinear quarter car, {steps} steps of {h * 1e3:g} ms ({sub} RK4 step per sample), "
        f"table damper and both stops; {platform.machine()}, {os.cpu_count()} CPUs, Python "
        f"{platform.python_version()}, numba {numba.__version__}, load average {load:.1f}"
    )
    print(f"engine, one thread: {per_core:10.0f} designs/s ({args.designs} in {best:.2f} s)")
    print(f"solve_ivp loop:     {per_design:10.2f} designs/s ({args.baseline} in {baseline:.2f} s)")
    print(f"ratio:               {per_core / per_design:10.0f}x")


def _timed(work: object) -> float:
    start = time.perf_counter()
    work()  # type: ignore[operator]
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
