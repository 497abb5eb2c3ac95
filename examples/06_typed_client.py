"""06: a script's four tasks through a typed client generated from the API's OpenAPI spec.

The client comes from ``openapi-python-client`` (a test extra; ``make test`` installs it), run
on the API's own spec: each operation is a module named by its operation id, each body and
answer a typed class. With the API running (``olley api`` or ``make run``)::

    openapi-python-client generate --url http://127.0.0.1:8000/api/v1/openapi.json \\
        --meta none --output-path olley_client
    python examples/06_typed_client.py                   # imports olley_client from here
    python examples/06_typed_client.py --generate        # generates it into a temporary folder

The tasks:

1. the body transmissibility peak of the lecture's quarter car (``preset``, ``peaks``);
2. a damping sweep under a suspension-travel limit (the best feasible design);
3. the lecture's half car over a 5 cm bump: the body's peak acceleration and when;
4. a wrong request, and the 422 that names the field, its unit and its bound.
"""

from __future__ import annotations

import argparse
import importlib
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from types import ModuleType
from typing import Any


def _generate(api: str, folder: Path) -> None:
    """The client of the running API, into ``folder/olley_client``."""
    generator = shutil.which("openapi-python-client") or str(
        Path(sys.executable).parent / "openapi-python-client"
    )
    command = [generator, "generate", "--url", f"{api}/api/v1/openapi.json", "--meta", "none"]
    subprocess.run([*command, "--output-path", str(folder / "olley_client")], check=True)


def _module(name: str) -> ModuleType:
    return importlib.import_module(f"olley_client.{name}")


def peak(client: Any) -> None:
    """Task 1: the lecture quarter car's body resonance, located on the model."""
    models = _module("models")
    operation = _module("api.quarter_car.quarter_car_frequency_response")
    body = models.QuarterCarFrequencyRequest(preset="lecture-quarter-car")
    answer = operation.sync(client=client, body=body)
    top = answer.peaks["body_transmissibility"][0]
    print(f"1. body transmissibility peak: {top.value:.4f} at {top.frequency_hz:.4f} Hz")


def damping_sweep(client: Any) -> None:
    """Task 2: the softest-riding damper of the grid with an r.m.s. travel under 15 mm."""
    models = _module("models")
    operation = _module("api.design_sweeps.quarter_car_sweep")
    body = models.QuarterCarSweepRequest.from_dict(
        {
            "preset": "sedan",
            "road": {"kind": "iso8608", "road_class": "C"},
            "speed_m_s": 20.0,
            "parameters": {"damping_n_s_per_m": [500.0 * k for k in range(1, 13)]},
            "constraints": {"suspension_travel_rms_m": {"max": 0.015}},
            "optimize": False,
        }
    )
    answer = operation.sync(client=client, body=body)
    best = answer.best
    damping = best.design["damping_n_s_per_m"]
    travel_mm = 1e3 * best.figures["suspension_travel_rms_m"]
    comfort = best.figures["weighted_body_acceleration_rms_m_s2"]
    print(
        f"2. best damper of {answer.count}: {damping:.0f} N·s/m, a_w {comfort:.3f} m/s², "
        f"travel {travel_mm:.2f} mm r.m.s."
    )


def bump(client: Any) -> None:
    """Task 3: the lecture half car over a 5 cm, 0.5 m bump at 10 m/s."""
    models = _module("models")
    operation = _module("api.half_car.half_car_simulate")
    body = models.HalfCarSimulationRequest.from_dict(
        {
            "preset": "lecture-half-car",
            "road": {"kind": "bump", "height_m": 0.05, "length_m": 0.5, "start_m": 5.0},
            "speed_m_s": 10.0,
            "duration_s": 3.0,
            "seat_position_m": 0.3,
        }
    )
    answer = operation.sync(client=client, body=body)
    body_peak = answer.extremes.body_acceleration_m_s2
    seat_peak = answer.extremes.seat_acceleration_m_s2
    print(
        f"3. bump: body acceleration {body_peak.maximum:.3f} m/s² at "
        f"{body_peak.time_of_maximum_s:.4f} s, seat {seat_peak.maximum:.3f} m/s²"
    )


def wrong_request(client: Any) -> None:
    """Task 4: a negative spring: the 422 names the field, the unit and the bound."""
    models = _module("models")
    operation = _module("api.quarter_car.quarter_car_frequency_response")
    body = models.QuarterCarFrequencyRequest.from_dict(
        {
            "vehicle": {
                "sprung_mass_kg": 400.0,
                "unsprung_mass_kg": 40.0,
                "spring_rate_n_per_m": -25_000.0,
                "tire_rate_n_per_m": 200_000.0,
            }
        }
    )
    response = operation.sync_detailed(client=client, body=body)
    error = response.parsed
    print(f"4. HTTP {int(response.status_code)}: {error.message}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--api", default="http://127.0.0.1:8000", help="the API's base URL")
    parser.add_argument("--generate", action="store_true", help="generate the client first")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        if args.generate:
            _generate(args.api, Path(folder))
            sys.path.insert(0, folder)
        package = importlib.import_module("olley_client")
        with package.Client(base_url=args.api, timeout=60.0) as client:  # type: ignore[attr-defined]
            for task in (peak, damping_sweep, bump, wrong_request):
                task(client)
    return 0


if __name__ == "__main__":
    sys.exit(main())
