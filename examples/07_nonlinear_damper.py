"""07: a linear damper against a real damper table, over a pothole, through the REST API.

The same quarter car (400 kg corner, 25 kN/m wheel rate, 200 kN/m tire) with, first, its linear
damper of 1500 N·s/m, then a dyno-style table (digressive in compression, stiffer in rebound) at
a motion ratio of 0.8 with a bump stop 30 mm from contact: ``POST /api/v1/quarter-car/simulate``
drives both through an 8 cm, 0.6 m pothole at 15 m/s. The script prints what a tuner reads (peak
body acceleration, time airborne, time on the bump stop, the damper's energy) and plots the
body's acceleration and the dynamic tire force of both. Start the API first (``olley api`` or
``make run``), then::

    python examples/07_nonlinear_damper.py                        # writes nonlinear_damper.png
    python examples/07_nonlinear_damper.py --api http://host:8000 --out pothole.png
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import httpx

CAR = {
    "sprung_mass_kg": 400.0,
    "unsprung_mass_kg": 40.0,
    "spring_rate_n_per_m": 25_000.0,
    "tire_rate_n_per_m": 200_000.0,
    "damping_n_s_per_m": 1500.0,
}
TABLE = {
    "kind": "table",
    "velocity_m_s": [-1.0, -0.3, -0.05, 0.0, 0.05, 0.3, 1.0],
    "force_n": [-1300.0, -800.0, -250.0, 0.0, 400.0, 1500.0, 2600.0],
}
ROAD = {"kind": "pothole", "depth_m": 0.08, "length_m": 0.6, "start_m": 3.0}
RUN = {"road": ROAD, "speed_m_s": 15.0, "duration_s": 1.5}
CASES = {
    "linear damper, 1500 N·s/m": {**CAR},
    "damper table, r = 0.8, bump stop": {
        **CAR,
        "nonlinear": {
            "motion_ratio": 0.8,
            "damper": TABLE,
            "bump_stop": {"gap_m": 0.03, "rate_n_per_m": 150_000.0, "cubic_rate_n_per_m3": 5e7},
        },
    },
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--api", default="http://127.0.0.1:8000", help="the API's base URL")
    parser.add_argument("--out", default="nonlinear_damper.png", help="the plot's file")
    args = parser.parse_args(argv)
    answers: dict[str, Any] = {}
    with httpx.Client(base_url=args.api, timeout=60.0) as client:
        for name, vehicle in CASES.items():
            response = client.post("/api/v1/quarter-car/simulate", json={**RUN, "vehicle": vehicle})
            if response.status_code != 200:
                print(f"the API said {response.status_code}: {response.json()['message']}")
                return 1
            answers[name] = response.json()
    print("8 cm pothole at 15 m/s")
    for name, a in answers.items():
        peak = max(-a["extremes"]["body_acceleration_m_s2"]["minimum"],
                   a["extremes"]["body_acceleration_m_s2"]["maximum"])  # fmt: skip
        airborne, on_stop = 1e3 * a["airborne_time_s"], 1e3 * a["bump_stop_contact_time_s"]
        print(
            f"{name}: peak body acceleration {peak:.2f} m/s², airborne {airborne:.0f} ms, "
            f"bump stop {on_stop:.0f} ms, damper energy {a['damper_energy_j']:.0f} J"
        )
    _plot(answers, Path(args.out))
    print(f"wrote {args.out}")
    return 0


def _plot(answers: dict[str, Any], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name, a in answers.items():
        top.plot(a["time_s"], a["body_acceleration_m_s2"], label=name)
        bottom.plot(a["time_s"], [f / 1000 for f in a["tire_force_n"]], label=name)
    top.set_ylabel("body acceleration [m/s²]")
    bottom.set_ylabel("dynamic tire force [kN]")
    bottom.set_xlabel("time [s]")
    static = answers[next(iter(answers))]["static_tire_load_n"] / 1000
    bottom.axhline(-static, color="grey", linestyle=":", label="−W: the wheel flies")
    for axis in (top, bottom):
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=8)
    top.set_title("Quarter car through an 8 cm pothole at 15 m/s")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    sys.exit(main())
