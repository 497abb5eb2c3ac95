"""05: choose a quarter car's spring and damper with a design sweep through the REST API.

A carpet of 12 spring rates × 12 dampers for a passenger car's corner on an ISO 8608 class C road
at 72 km/h: every design's comfort (ISO 2631-1 weighted body acceleration a_w) and road holding
(r.m.s. dynamic tire load over the static load), the Pareto front between the two, and the most
comfortable design whose r.m.s. suspension travel stays under 15 mm, on the grid and by SLSQP
between its points. Start the API first (``olley api``, or ``make run``), then::

    python examples/05_design_sweep.py                      # http://127.0.0.1:8000
    python examples/05_design_sweep.py --api http://host:8000

Only ``httpx`` is needed, so the script runs from any Python environment.
"""

from __future__ import annotations

import argparse
import sys

import httpx

REQUEST = {
    "vehicle": {
        "sprung_mass_kg": 400.0,
        "unsprung_mass_kg": 40.0,
        "spring_rate_n_per_m": 25_000.0,
        "tire_rate_n_per_m": 200_000.0,
        "damping_n_s_per_m": 1_500.0,
    },
    "road": {"kind": "iso8608", "road_class": "C"},
    "speed_m_s": 20.0,
    "parameters": {
        "spring_rate_n_per_m": [10_000.0 + 4_000.0 * i for i in range(12)],
        "damping_n_s_per_m": [500.0 + 400.0 * i for i in range(12)],
    },
    "constraints": {"suspension_travel_rms_m": {"max": 0.015}},
}


def _design(values: dict[str, float]) -> str:
    return (
        f"k = {values['spring_rate_n_per_m'] / 1000:.1f} kN/m, "
        f"c = {values['damping_n_s_per_m']:.0f} N·s/m"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--api", default="http://127.0.0.1:8000", help="the API's base URL")
    args = parser.parse_args(argv)
    with httpx.Client(base_url=args.api, timeout=60.0) as client:
        response = client.post("/api/v1/quarter-car/sweep", json=REQUEST)
    if response.status_code != 200:
        print(f"the API said {response.status_code}: {response.json()['message']}")
        return 1
    sweep = response.json()
    comfort = sweep["weighted_body_acceleration_rms_m_s2"]
    holding = sweep["dynamic_to_static_load_ratio"]
    print(f"{sweep['count']} designs, {sum(sweep['feasible'])} with travel ≤ 15 mm r.m.s.")
    print("Pareto front (comfort a_w [m/s²], road holding σ_F/F_static):")
    for i in sweep["pareto_front"]:
        design = {name: values[i] for name, values in sweep["designs"].items()}
        print(f"  {_design(design):40s} a_w {comfort[i]:.3f}  {holding[i]:.3f}")
    best = sweep["best"]
    print(
        f"best on the grid: {_design(best['design'])}, a_w "
        f"{best['figures']['weighted_body_acceleration_rms_m_s2']:.3f} m/s², travel "
        f"{1000 * best['figures']['suspension_travel_rms_m']:.1f} mm"
    )
    optimum = sweep["optimum"]
    if optimum is not None:
        print(
            f"optimum between the points: {_design(optimum['design'])}, a_w "
            f"{optimum['figures']['weighted_body_acceleration_rms_m_s2']:.3f} m/s², travel "
            f"{1000 * optimum['figures']['suspension_travel_rms_m']:.1f} mm "
            f"({optimum['message']})"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
