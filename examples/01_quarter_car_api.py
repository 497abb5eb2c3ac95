"""01: the lecture's quarter car through the REST API.

The worked example of MECA0525 "Comfort and road holding" (sprung 1814 kg, unsprung 181 kg,
spring 88 kN/m, tire 704 kN/m): ``POST /api/v1/quarter-car/modes`` gives the body and wheel-hop
frequencies, exact (the characteristic equation) and approximate (k*/m_s and (k_s + k_tr)/m_us),
and the damped modes; ``POST /api/v1/quarter-car/frequency-response`` gives the body
transmissibility |Z1/Z0|, whose peak and its frequency are printed. The car gets the damper of
the API's "lecture-damped" example, 7580 N·s/m (ζ ≈ 0.3 of the body on its spring), so that the
peak is finite; damping does not change the undamped frequencies. Start the API first
(``olley api``, or ``make run``), then::

    python examples/01_quarter_car_api.py                      # http://127.0.0.1:8000
    python examples/01_quarter_car_api.py --api http://host:8000

Only ``httpx`` is needed, so the script runs from any Python environment.
"""

from __future__ import annotations

import argparse
import sys

import httpx

LECTURE_CAR = {
    "sprung_mass_kg": 1814.0,
    "unsprung_mass_kg": 181.0,
    "spring_rate_n_per_m": 88_000.0,
    "tire_rate_n_per_m": 704_000.0,
    "damping_n_s_per_m": 7580.0,
    "tire_damping_n_s_per_m": 0.0,
}
GRID = {"f_min_hz": 0.1, "f_max_hz": 30.0, "points": 4000, "spacing": "log"}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--api", default="http://127.0.0.1:8000", help="the API's base URL")
    args = parser.parse_args(argv)
    with httpx.Client(base_url=args.api, timeout=60.0) as client:
        modes = client.post("/api/v1/quarter-car/modes", json=LECTURE_CAR)
        curves = client.post(
            "/api/v1/quarter-car/frequency-response", json={"vehicle": LECTURE_CAR, **GRID}
        )
    for response in (modes, curves):
        if response.status_code != 200:
            print(f"the API said {response.status_code}: {response.json()['message']}")
            return 1
    m = modes.json()
    print("Lecture quarter car: 1814 kg / 181 kg, k_s 88 kN/m, k_tr 704 kN/m")
    print("undamped frequencies        exact      approximate")
    print(
        f"  body                  {m['body_frequency_hz']:9.4f} Hz "
        f"{m['body_frequency_approx_hz']:9.4f} Hz"
    )
    print(
        f"  wheel hop             {m['wheel_hop_frequency_hz']:9.4f} Hz "
        f"{m['wheel_hop_frequency_approx_hz']:9.4f} Hz"
    )
    print(f"damped modes with c = {LECTURE_CAR['damping_n_s_per_m']:.0f} N·s/m:")
    for name, mode in zip(("body", "wheel hop"), m["modes"], strict=True):
        print(
            f"  {name:10s} {mode['natural_frequency_hz']:8.4f} Hz, "
            f"damping ratio {mode['damping_ratio']:.3f}"
        )
    answer = curves.json()
    f, body = answer["frequency_hz"], answer["body_transmissibility"]  # body: |Z1/Z0|
    peak = max(range(len(body)), key=body.__getitem__)
    print(
        f"peak body transmissibility |Z1/Z0| = {body[peak]:.4f} at {f[peak]:.4f} Hz "
        f"({GRID['points']} log-spaced points, {GRID['f_min_hz']}-{GRID['f_max_hz']} Hz)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
