"""03: the wheelbase filter at several speeds, through the REST API.

The rear axle meets the road's profile L/V after the front axle, so a sinusoidal road of
wavelength λ excites bounce by |cos(πL/λ)| and pitch by |sin(πL/λ)| (lecture MECA0525,
"wheelbase filtering"; Gillespie Fig 5.29). For the lecture's pitch-bounce car (L = 2.815 m) at
10, 20 and 30 m/s, ``POST /api/v1/wheelbase-filter`` gives the wavelengths that excite bounce
only (λ = L/k: pitch is filtered out) and pitch only (λ = 2L/(2k+1): bounce is filtered out);
the script prints them as excitation frequencies f = V/λ between 0.5 and 20 Hz, then a table of
the bounce and pitch gains. Start the API first (``olley api``, or ``make run``), then::

    python examples/03_wheelbase_filter.py                      # http://127.0.0.1:8000
    python examples/03_wheelbase_filter.py --api http://host:8000

Only ``httpx`` is needed, so the script runs from any Python environment.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

import httpx

WHEELBASE_M = 2.815  # lecture pitch-bounce exercise: l_f + l_r = 1.267 m + 1.548 m
SPEEDS_M_S = (10.0, 20.0, 30.0)
GRID = {"f_min_hz": 0.5, "f_max_hz": 20.0, "points": 40, "spacing": "linear"}  # 0.5 Hz steps
TABLE_HZ = (1.0, 2.0, 5.0, 10.0, 15.0, 20.0)


def _frequencies(speed_m_s: float, wavelengths_m: list[float]) -> str:
    return "  ".join(f"{speed_m_s / wavelength:.3f}" for wavelength in wavelengths_m)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--api", default="http://127.0.0.1:8000", help="the API's base URL")
    args = parser.parse_args(argv)
    filters: dict[float, dict[str, Any]] = {}
    with httpx.Client(base_url=args.api, timeout=60.0) as client:
        for speed in SPEEDS_M_S:
            body = {"wheelbase_m": WHEELBASE_M, "speed_m_s": speed, **GRID}
            response = client.post("/api/v1/wheelbase-filter", json=body)
            if response.status_code != 200:
                print(f"the API said {response.status_code}: {response.json()['message']}")
                return 1
            filters[speed] = response.json()
    print(f"Wheelbase L = {WHEELBASE_M} m, excitation frequencies f = V/λ from 0.5 to 20 Hz")
    for speed, answer in filters.items():
        print(
            f"V = {speed:.0f} m/s ({3.6 * speed:.0f} km/h), delay L/V = {WHEELBASE_M / speed:.4f} s"
        )
        pitch_only = _frequencies(speed, answer["pitch_only_wavelengths_m"])
        bounce_only = _frequencies(speed, answer["bounce_only_wavelengths_m"])
        print(f"  bounce filtered out (pitch only) at [Hz]: {pitch_only}")
        print(f"  pitch filtered out (bounce only) at [Hz]: {bounce_only}")
    print()
    print("bounce gain |cos(πLf/V)| / pitch gain |sin(πLf/V)|")
    print("  f [Hz]" + "".join(f"{f'{speed:.0f} m/s':>16s}" for speed in SPEEDS_M_S))
    for f in TABLE_HZ:
        cells = []
        for answer in filters.values():
            grid = answer["frequency_hz"]
            i = min(range(len(grid)), key=lambda j: abs(grid[j] - f))
            cells.append(f"{answer['bounce_gain'][i]:.3f} / {answer['pitch_gain'][i]:.3f}")
        print(f"  {f:6.1f}" + "".join(f"{cell:>16s}" for cell in cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
