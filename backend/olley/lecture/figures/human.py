"""The human response figures: Janeway, the ISO 2631-1 weightings, the ISO 2631 (1978)
boundaries and the absorbed power (Wong Figs 7.1 and 7.2; ISO 2631-1:1997 Annex A; lecture
"Human response to vibrations").
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter

from olley.lecture.figures.common import ColumnValues, Table, new_figure
from olley.physics.comfort.limits import (
    ABSORBED_POWER_TOLERANCE_W,
    FDP_EXPOSURE_TIMES_H,
    iso2631_1978_boundaries,
    janeway_limits,
)
from olley.physics.comfort.weightings import absorbed_power_gain_w_per_m2_s4, weighting_gain
from olley.physics.grid import frequency_grid


def janeway() -> tuple[Figure, Table]:
    """Janeway's comfort limits: jerk 12.6 m/s³ (1–6 Hz), 0.33 m/s² (6–20 Hz), 2.7 mm/s (20–60 Hz).

    References
    ----------
    SAE J6a Ride and Vibration Data Manual (Janeway); Wong Fig. 7.1; lecture "Human response to
    vibrations" (the three laws, 0.0508 m at 1 Hz); core
    :func:`olley.physics.comfort.limits.janeway_limits`.
    """
    f = np.union1d(frequency_grid(1.0, 60.0, 300), [6.0, 20.0])
    limits = janeway_limits(f)
    fig, (ax,) = new_figure()
    ax.loglog(f, limits.max_amplitude_m * 1e3, color="C0", linewidth=2.0, label="comfort limit")
    for low, high, text, colour in (
        (1.0, 6.0, "jerk A ω³ ≤ 12.6 m/s³", "C1"),
        (6.0, 20.0, "acceleration A ω² ≤ 0.33 m/s²", "C2"),
        (20.0, 60.0, "velocity A ω ≤ 2.7 mm/s", "C4"),
    ):
        ax.axvspan(low, high, color=colour, alpha=0.12, label=f"{low:g}–{high:g} Hz: {text}")
    at_1_hz = float(limits.max_amplitude_m[0])
    ax.plot([1.0], [at_1_hz * 1e3], "ko", markersize=5)
    ax.annotate(
        f"{at_1_hz * 1e3:.1f} mm at 1 Hz",
        xy=(1.0, at_1_hz * 1e3),
        xytext=(10, -8),
        textcoords="offset points",
        va="top",
        fontsize=9,
    )
    ax.set_xlim(1.0, 60.0)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Largest comfortable amplitude [mm]")
    ax.set_title("Vertical sinusoidal vibration, one frequency at a time", fontsize=10)
    ax.legend(loc="lower left")
    return fig, Table.of(
        ("frequency [Hz]", f),
        ("max_amplitude [m]", limits.max_amplitude_m),
        ("max_acceleration [m/s^2]", limits.max_acceleration_m_s2),
        ("max_acceleration_rms [m/s^2]", limits.max_acceleration_rms_m_s2),
        ("criterion [-]", limits.criterion),
    )


def weightings() -> tuple[Figure, Table]:
    """The ISO 2631-1 frequency weightings Wk (vertical) and Wd (horizontal).

    References
    ----------
    ISO 2631-1:1997 Annex A (transfer functions), Table 3; core
    :func:`olley.physics.comfort.weightings.weighting_gain`.
    """
    f = frequency_grid(0.1, 400.0, 361)
    wk = weighting_gain("Wk", f)
    wd = weighting_gain("Wd", f)
    fig, (ax,) = new_figure()
    ax.loglog(f, wk, label="Wk: vertical (z), seated, standing, lying")
    ax.loglog(f, wd, label="Wd: horizontal (x, y)")
    ax.axvspan(0.5, 80.0, color="0.5", alpha=0.08, label="0.5–80 Hz: range for health and comfort")
    ax.set_xlim(0.1, 400.0)
    ax.set_ylim(1e-2, 2.0)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Weighting gain |W(j2πf)| [-]")
    ax.set_title(
        "Band limits 0.4 and 100 Hz; Wk: a–v transition 12.5 Hz, upward step 2.37–3.35 Hz; "
        "Wd: transition 2 Hz",
        fontsize=10,
    )
    ax.legend(loc="lower center")
    return fig, Table.of(("frequency [Hz]", f), ("wk_gain [-]", wk), ("wd_gain [-]", wd))


def iso2631_1978() -> tuple[Figure, Table]:
    """ISO 2631:1978 fatigue-decreased proficiency boundaries (a_z) for nine exposure times.

    References
    ----------
    ISO 2631:1978; Wong Fig. 7.2(a); lecture "Human response to vibrations" (exposure limit ×2,
    +6 dB; reduced comfort ÷3.15, −10 dB); core
    :func:`olley.physics.comfort.limits.iso2631_1978_boundaries`.
    """
    f = np.union1d(frequency_grid(1.0, 80.0, 241), [4.0, 8.0])
    fig, (ax,) = new_figure(height_in=5.6)
    columns: list[tuple[str, ColumnValues]] = [("frequency [Hz]", f)]
    for time_h in FDP_EXPOSURE_TIMES_H:
        label = _duration(float(time_h))
        bounds = iso2631_1978_boundaries(f, float(time_h))
        ax.loglog(f, bounds.fatigue_decreased_proficiency_m_s2, label=label)
        columns.append(
            (f"fdp_{label.replace(' ', '_')} [m/s^2]", bounds.fatigue_decreased_proficiency_m_s2)
        )
    eight = iso2631_1978_boundaries(f, 8.0)
    ax.loglog(f, eight.exposure_limit_m_s2, "k--", linewidth=1.2, label="8 h exposure limit (×2)")
    ax.loglog(
        f, eight.reduced_comfort_m_s2, "k:", linewidth=1.4, label="8 h reduced comfort (÷3.15)"
    )
    columns += [
        ("exposure_limit_8_h [m/s^2]", eight.exposure_limit_m_s2),
        ("reduced_comfort_8_h [m/s^2]", eight.reduced_comfort_m_s2),
    ]
    ax.set_xlim(1.0, 80.0)
    ax.set_xlabel("Frequency (centre of a third-octave band) [Hz]")
    ax.set_ylabel("R.m.s. acceleration a_z [m/s²]")
    ax.set_title("Fatigue-decreased proficiency boundary per exposure time", fontsize=10)
    ax.legend(ncols=3, loc="upper left", fontsize=8)
    return fig, Table.of(*columns)


def _duration(time_h: float) -> str:
    minutes = time_h * 60.0
    if minutes < 59.5:
        return f"{minutes:.0f} min"
    return f"{time_h:g} h"


def absorbed_power() -> tuple[Figure, Table]:
    """The absorbed-power weighting K(f) of a vertical seat acceleration (6 W tolerance).

    References
    ----------
    Pradko & Lee (1966), SAE 660139; lecture "Human response to vibrations" (absorbed power,
    6 W at the driver's position, US Army AMM-75, NATO Reference Mobility Model); core
    :func:`olley.physics.comfort.weightings.absorbed_power_gain_w_per_m2_s4`.
    """
    f = frequency_grid(0.5, 80.0, 301)
    gain = absorbed_power_gain_w_per_m2_s4(f)
    peak = int(np.argmax(gain))
    rms_for_tolerance = np.sqrt(ABSORBED_POWER_TOLERANCE_W / gain)
    fig, (ax, ax2) = new_figure(rows=2, height_in=7.0)
    ax.loglog(f, gain, label="K(f) = |H_ap(j2πf)|²")
    ax.plot([f[peak]], [gain[peak]], "ko", markersize=4)
    ax.annotate(
        f"maximum {gain[peak]:.2f} W/(m/s²)² at {f[peak]:.1f} Hz",
        xy=(float(f[peak]), float(gain[peak])),
        xytext=(8, -2),
        textcoords="offset points",
        va="top",
        fontsize=9,
    )
    ax.set_ylabel("K(f) [W per (m/s² r.m.s.)²]")
    ax.set_title(
        "Power absorbed by a seated person per squared r.m.s. seat acceleration", fontsize=10
    )
    ax.legend(loc="lower center")
    ax2.loglog(
        f,
        rms_for_tolerance,
        color="C3",
        label="r.m.s. of a sinusoid that absorbs the 6 W tolerance",
    )
    ax2.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax2.yaxis.set_major_formatter(ScalarFormatter())
    ax2.yaxis.set_minor_formatter(NullFormatter())
    ax2.set_xlabel("Frequency [Hz]")
    ax2.set_ylabel("R.m.s. acceleration [m/s²]")
    ax2.set_xlim(0.5, 80.0)
    ax2.legend(loc="upper center")
    return fig, Table.of(
        ("frequency [Hz]", f),
        ("absorbed_power_gain [W/(m/s^2)^2]", gain),
        ("rms_acceleration_for_6_W [m/s^2]", rms_for_tolerance),
    )
