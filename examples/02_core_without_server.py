"""02: the lecture's quarter car and pitch-bounce exercise from the physics core, no server.

The numbers of ``01_quarter_car_api.py`` (the quarter car's exact and approximate body and
wheel-hop frequencies, its damped modes, the peak of its body transmissibility) and those of the
lecture's pitch-bounce exercise (D1, D2, D3, the two coupled frequencies and their oscillation
centres), computed by calling ``olley.physics`` directly, as in a notebook or a script: plain
numpy, no API, no network. Run it with Olley installed (the project's venv)::

    .venv/bin/python examples/02_core_without_server.py

In a notebook, the imports and the body of ``main`` can be pasted cell by cell.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
from olley.physics.grid import frequency_grid
from olley.physics.pitch_bounce import PitchBounceVehicle, pitch_bounce_modes
from olley.physics.quarter_car import QuarterCar, quarter_car_modes, quarter_car_response

# MECA0525, quarter-car worked example; 7580 N·s/m is the API's "lecture-damped" damper.
QUARTER_CAR = QuarterCar(
    sprung_mass_kg=1814.0,
    unsprung_mass_kg=181.0,
    spring_rate_n_per_m=88_000.0,
    tire_rate_n_per_m=704_000.0,
    damping_n_s_per_m=7580.0,
)
# MECA0525, pitch-bounce exercise (ride rates: both wheels of an axle, spring and tire in series).
PITCH_BOUNCE = PitchBounceVehicle(
    sprung_mass_kg=2120.0,
    pitch_radius_of_gyration_m=1.33,
    front_axle_to_cg_m=1.267,
    rear_axle_to_cg_m=1.548,
    front_ride_rate_n_per_m=35_000.0,
    rear_ride_rate_n_per_m=38_000.0,
)


def main(argv: list[str] | None = None) -> int:
    argparse.ArgumentParser(description=__doc__.split("\n\n")[0]).parse_args(argv)

    modes = quarter_car_modes(QUARTER_CAR)
    print("Lecture quarter car: 1814 kg / 181 kg, k_s 88 kN/m, k_tr 704 kN/m")
    print("undamped frequencies        exact      approximate")
    print(
        f"  body                  {modes.body_frequency_hz:9.4f} Hz "
        f"{modes.body_frequency_approx_hz:9.4f} Hz"
    )
    print(
        f"  wheel hop             {modes.wheel_hop_frequency_hz:9.4f} Hz "
        f"{modes.wheel_hop_frequency_approx_hz:9.4f} Hz"
    )
    print(f"damped modes with c = {QUARTER_CAR.damping_n_s_per_m:.0f} N·s/m:")
    for name, mode in zip(("body", "wheel hop"), modes.modes, strict=True):
        print(
            f"  {name:10s} {mode.natural_frequency_hz:8.4f} Hz, "
            f"damping ratio {mode.damping_ratio:.3f}"
        )
    f = frequency_grid(0.1, 30.0, 4000, "log")
    body = np.abs(quarter_car_response(QUARTER_CAR, f).body)  # |Z1/Z0|
    peak = int(np.argmax(body))
    print(
        f"peak body transmissibility |Z1/Z0| = {body[peak]:.4f} at {f[peak]:.4f} Hz "
        "(4000 log-spaced points, 0.1-30.0 Hz)"
    )

    pb = pitch_bounce_modes(PITCH_BOUNCE)
    print()
    print("Lecture pitch-bounce exercise: 2120 kg, r_y 1.33 m, l_f 1.267 m, l_r 1.548 m,")
    print("k_f 35 kN/m, k_r 38 kN/m")
    print(
        f"  D1 = {pb.d1_per_s2:.2f} 1/s², D2 = {pb.d2_m_per_s2:.2f} m/s², "
        f"D3 = {pb.d3_per_s2:.2f} 1/s²"
    )
    for number, coupled in enumerate(pb.modes, start=1):
        centre = coupled.oscillation_centre_m
        where = "at infinity" if centre is None else f"{centre:+.3f} m from the CG (+ forward)"
        print(
            f"  mode {number}: {coupled.frequency_hz:.4f} Hz, {coupled.character}, "
            f"oscillation centre {where}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
