"""Figures 1–2, the road profile: the ISO 8608 classes and a synthesised class-C road
(ISO 8608:2016; lecture "Road profile").
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from olley.lecture.figures.common import ColumnValues, Table, new_figure
from olley.physics import road_psd
from olley.physics.grid import frequency_grid

PROFILE_SEED = 8608
"""Seed of the synthesised road profile (figure 2): the same profile on every run."""
PROFILE_CLASS = "C"
"""ISO 8608 class of the synthesised profile."""


def road_psd_classes() -> tuple[Figure, Table]:
    """ISO 8608 road classes A–H: Gd(n) = Gd(n0) (n/n0)^-2 over 0.01–10 cycle/m.

    References
    ----------
    ISO 8608:2016 (classes, n0 = 0.1 cycle/m, waviness 2); lecture "Road profile" (S(n) = G n^-p,
    "for all roads, the PSD curve decreases monotonically with the frequency"); core
    :func:`olley.physics.road_psd.iso8608_psd`, :func:`~olley.physics.road_psd.spatial_psd_m3`.
    """
    n = frequency_grid(0.01, 10.0, 241)  # a log grid (of spatial frequencies here)
    fig, (ax,) = new_figure()
    columns: list[tuple[str, ColumnValues]] = [("spatial_frequency [cycle/m]", n)]
    for item in road_psd.iso8608_classes():
        psd = road_psd.spatial_psd_m3(road_psd.iso8608_psd(item.road_class), n)
        ax.loglog(n, psd, label=f"{item.road_class}: Gd(n0) = {item.gd_n0_m3 * 1e6:g}·10⁻⁶ m³")
        columns.append((f"psd_class_{item.road_class} [m^3]", psd))
    ax.axvline(
        road_psd.ISO8608_REFERENCE_SPATIAL_FREQUENCY_CYCLES_PER_M,
        color="0.3",
        linestyle="--",
        linewidth=1.0,
        label="n0 = 0.1 cycle/m",
    )
    ax.set_xlabel("Spatial frequency n [cycle/m]")
    ax.set_ylabel("Displacement PSD Gd(n) [m³]")
    ax.set_title("Classes A (smoothest) to H; slope −2 (waviness w = 2)", fontsize=10)
    ax.legend(ncols=2, loc="lower left")
    top = ax.secondary_xaxis("top", functions=(_reciprocal, _reciprocal))
    top.set_xlabel("Wavelength 1/n [m]")
    return fig, Table.of(*columns)


def _reciprocal(x: ArrayLike) -> ArrayLike:
    with np.errstate(divide="ignore"):
        return 1.0 / np.asarray(x, dtype=np.float64)


def synthesised_profile() -> tuple[Figure, Table]:
    """A seeded class-C profile, 200 m at 5 cm, synthesised from its PSD by inverse FFT.

    References
    ----------
    Lecture "Road profile" ("for non linear models, it is generally necessary to resort to
    time-domain and to recreate a road profile on which one drives"); ISO 8608:2016; core
    :func:`olley.physics.road_psd.synthesize_profile` and
    :func:`~olley.physics.road_psd.estimate_profile_psd` (the class found back from the samples).
    """
    model = road_psd.iso8608_psd(PROFILE_CLASS)
    profile = road_psd.synthesize_profile(model, length_m=200.0, step_m=0.05, seed=PROFILE_SEED)
    estimate = road_psd.estimate_profile_psd(profile.distance_m, profile.elevation_m)
    fig, (ax,) = new_figure(height_in=4.6)
    rms_mm = float(np.sqrt(np.mean(profile.elevation_m**2))) * 1e3
    ax.plot(
        profile.distance_m,
        profile.elevation_m * 1e3,
        linewidth=0.9,
        label=f"class {PROFILE_CLASS}, seed {PROFILE_SEED}: r.m.s. {rms_mm:.1f} mm",
    )
    ax.plot(
        [],
        [],
        " ",
        label=f"PSD of the samples: G(n0) = {estimate.g_m3 * 1e6:.0f}·10⁻⁶ m³, "
        f"slope {estimate.exponent:.2f} → class {estimate.road_class}",
    )
    ax.set_xlabel("Distance along the wheel path x [m]")
    ax.set_ylabel("Elevation z(x) [mm]")
    ax.set_xlim(0.0, 200.0)
    ax.set_title(
        f"Sum of harmonics with random phases, 0.01–10 cycle/m, target Gd(n0) = "
        f"{model.g_m3 * 1e6:g}·10⁻⁶ m³",
        fontsize=10,
    )
    ax.legend(loc="upper right")
    return fig, Table.of(
        ("distance [m]", profile.distance_m), ("elevation [m]", profile.elevation_m)
    )
