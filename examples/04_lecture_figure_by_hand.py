"""04: a lecture figure drawn by hand: single-dof transmissibility (after Wong Fig 7.8).

The lecture shows Wong's Fig 7.8, the transmissibility |X/Y| of a mass on a spring and a damper
excited through its base, against the frequency ratio r = ω/ω_n, one curve per damping ratio ζ.
This script computes the curves with the physics core (``olley.physics.sdof.transmissibility``)
and draws them with matplotlib's Agg backend (no display needed) into a PNG file; it prints each
curve's resonance peak and the file's path. Every curve passes through 1 at r = √2: above it,
damping makes the isolation worse. Run it with Olley installed (the project's venv)::

    .venv/bin/python examples/04_lecture_figure_by_hand.py                 # ./wong_fig_7_8.png
    .venv/bin/python examples/04_lecture_figure_by_hand.py --out fig.png
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # draw to a file: no window, no display server

import matplotlib.pyplot as plt
import numpy as np
from olley.physics.sdof import transmissibility

DAMPING_RATIOS = (0.0, 0.1, 0.25, 0.5, 1.0)
# 2000 log-spaced ratios: an even count, so r = 1 (infinite for ζ = 0) is not on the grid.
RATIOS = np.geomspace(0.1, 10.0, 2000)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--out", type=Path, default=Path("wong_fig_7_8.png"), help="the PNG file to write"
    )
    args = parser.parse_args(argv)

    fig, ax = plt.subplots(figsize=(8.0, 5.0), dpi=120)
    for zeta in DAMPING_RATIOS:
        curve = transmissibility(RATIOS, zeta)
        ax.loglog(RATIOS, curve, label=f"ζ = {zeta:g}")
        if zeta > 0.0:
            peak = int(np.argmax(curve))
            print(f"ζ = {zeta:4g}: peak |X/Y| = {curve[peak]:.3f} at r = {RATIOS[peak]:.3f}")
    ax.axvline(np.sqrt(2.0), color="grey", linestyle="--", linewidth=1.0)
    ax.annotate(
        "every curve crosses 1 at r = √2",
        (np.sqrt(2.0), 0.015),
        xytext=(-6, 0),
        textcoords="offset points",
        ha="right",
    )
    ticks = [0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0]
    ax.set_xticks(ticks, labels=[f"{tick:g}" for tick in ticks])
    ax.set_yticks([0.01, 0.1, 1.0, 10.0], labels=["0.01", "0.1", "1", "10"])
    ax.set_ylim(0.01, 20.0)
    ax.set_xlabel("frequency ratio r = ω/ω_n [-]")
    ax.set_ylabel("transmissibility |X/Y| [-]")
    ax.set_title("Single-dof transmissibility (after Wong, Theory of Ground Vehicles, Fig 7.8)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(title="damping ratio")
    fig.tight_layout()
    fig.savefig(args.out)
    plt.close(fig)
    print(f"wrote {args.out.resolve()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
