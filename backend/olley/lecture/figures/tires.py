"""The wheels and tires figures: radial force harmonics and critical speeds (Gillespie
Fig 5.6; lecture "Tire / wheel assembly").
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from olley.lecture.figures.common import Table, new_figure
from olley.physics import tire_nonuniformity
from olley.physics.quarter_car import (
    quarter_car_modes,
)
from olley.physics.tire_nonuniformity import CriticalSpeed
from olley.vehicles.lecture import (
    lecture_quarter_car,
)

TIRE_SPEED_M_S = 100.0 / 3.6
"""Speed of the tire harmonics figure: 100 km/h [m/s]."""
ROLLING_RADIUS_M = 0.30
"""Rolling radius of the tire [m] (a passenger-car tire; 14.7 Hz at 100 km/h, in the lecture's
"typically 10–15 Hz on highway")."""
FREE_RUNOUT_M = 0.5e-3
"""Free radial runout of the tire/wheel assembly [m] (an assumed, typical value)."""
TIRE_RATE_N_PER_M = 200e3
"""Radial rate of one tire [N/m] (as the shared presets)."""
IMBALANCE_KG_M = 20e-3 * 0.2
"""Static imbalance m·r: 20 g at 0.2 m [kg·m] (an assumed value)."""
HARMONICS = 4
"""Orders of the radial force variation shown (the lecture discusses orders 1 to 4)."""


def tire_harmonics() -> tuple[Figure, Table]:
    """Radial force harmonics (−30 % per order) and the imbalance force at 100 km/h.

    References
    ----------
    Gillespie Fig. 5.6 "Tire radial force variations" (harmonics, −30 % per order typically,
    70 % of runout × tire stiffness); lecture "Wheels and tires"; core
    :func:`olley.physics.tire_nonuniformity.first_harmonic_from_runout_n`,
    :func:`~olley.physics.tire_nonuniformity.tire_nonuniformity`.
    """
    first = tire_nonuniformity.first_harmonic_from_runout_n(
        FREE_RUNOUT_M, TIRE_RATE_N_PER_M, "free"
    )
    result = tire_nonuniformity.tire_nonuniformity(
        TIRE_SPEED_M_S, ROLLING_RADIUS_M, IMBALANCE_KG_M, first, harmonics=HARMONICS
    )
    orders = np.array([h.order for h in result.harmonics], dtype=np.int64)
    frequency = np.array([h.frequency_hz for h in result.harmonics])
    force = np.array([h.force_n for h in result.harmonics])
    imbalance = np.where(orders == 1, result.imbalance_force_n, 0.0)
    fig, (ax,) = new_figure(height_in=4.8)
    ax.bar(orders - 0.18, force, width=0.36, label="radial force variation (from the runout)")
    ax.bar(orders + 0.18, imbalance, width=0.36, label="imbalance force (m r) ω², rotating")
    for k, f_hz, value in zip(orders, frequency, force, strict=True):
        ax.annotate(
            f"{value:.1f} N\n{f_hz:.1f} Hz",
            xy=(float(k) - 0.18, float(value)),
            xytext=(0, 3),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=8,
        )
    ax.set_xticks(
        orders, [f"order {k}\n{f:.1f} Hz" for k, f in zip(orders, frequency, strict=True)]
    )
    ax.set_xlabel("Harmonic of the wheel rotation (frequency at 100 km/h)")
    ax.set_ylabel("Force amplitude [N]")
    ax.set_ylim(0.0, float(max(force.max(), imbalance.max())) * 1.3)
    ax.set_title(
        f"R = {ROLLING_RADIUS_M:g} m, free runout {FREE_RUNOUT_M * 1e3:g} mm × "
        f"{TIRE_RATE_N_PER_M / 1e3:g} kN/m × 0.7 = {first:.0f} N; imbalance "
        f"{IMBALANCE_KG_M * 1e3:g} g·m; wheel turns at {result.wheel_rotation_hz:.1f} Hz",
        fontsize=10,
    )
    ax.legend(loc="upper right")
    return fig, Table.of(
        ("order [-]", orders),
        ("frequency [Hz]", frequency),
        ("radial_force_variation [N]", force),
        ("imbalance_force [N]", imbalance),
    )


def _mark_modes(ax: Axes, body_hz: float, wheel_hop_hz: float) -> None:
    """The body and wheel-hop frequencies as labelled horizontal lines."""
    for name, value in (("body", body_hz), ("wheel hop", wheel_hop_hz)):
        ax.axhline(value, color="0.35", linestyle="--", linewidth=1.0)
        ax.annotate(
            f"{name} {value:.2f} Hz",
            xy=(50.0, value),
            xytext=(-3, 3),
            textcoords="offset points",
            ha="right",
            va="bottom",
            fontsize=8,
        )


def _mark_wheel_hop_speeds(ax: Axes, rows: Sequence[CriticalSpeed]) -> None:
    """The critical speeds of the wheel hop up to 50 m/s, as numbered points."""
    hop = sorted(
        (row for row in rows if row.mode == "wheel hop" and row.speed_m_s <= 50.0),
        key=lambda row: row.order,
    )
    listing = ", ".join(f"{row.speed_m_s:.1f}" for row in hop)
    ax.plot(
        [row.speed_m_s for row in hop],
        [row.mode_frequency_hz for row in hop],
        "ko",
        markersize=5,
        label=f"critical speeds, wheel hop (orders 1, 2, …): {listing} m/s",
    )
    for row in hop:
        ax.annotate(
            str(row.order),
            xy=(row.speed_m_s, row.mode_frequency_hz),
            xytext=(4, -4),
            textcoords="offset points",
            ha="left",
            va="top",
            fontsize=8,
        )


def critical_speeds() -> tuple[Figure, Table]:
    """Speeds at which a harmonic of the wheel rotation meets the body or the wheel-hop mode.

    References
    ----------
    Gillespie §5 "Tire/wheel assembly" (Figs. 5.6–5.7: excitation at k times the rotation
    frequency); lecture "Wheels and tires" (first harmonic 10–15 Hz, second 20–30 Hz on highway);
    core :func:`olley.physics.tire_nonuniformity.critical_speeds`,
    :func:`~olley.physics.tire_nonuniformity.tire_nonuniformity` and
    :func:`olley.physics.quarter_car.quarter_car_modes` (the lecture's quarter car).
    """
    modes = quarter_car_modes(lecture_quarter_car())
    rows = tire_nonuniformity.critical_speeds(
        ROLLING_RADIUS_M,
        modes.body_frequency_hz,
        modes.wheel_hop_frequency_hz,
        harmonics=HARMONICS,
    )
    speeds = np.linspace(0.0, 50.0, 101)
    lines = np.array(
        [
            [
                h.frequency_hz
                for h in tire_nonuniformity.tire_nonuniformity(
                    float(v), ROLLING_RADIUS_M, 0.0, 1.0, harmonics=HARMONICS
                ).harmonics
            ]
            for v in speeds
        ]
    )
    fig, (ax,) = new_figure()
    for k in range(HARMONICS):
        ax.plot(speeds, lines[:, k], label=f"order {k + 1}: f = {k + 1} V/(2πR)")
    _mark_modes(ax, modes.body_frequency_hz, modes.wheel_hop_frequency_hz)
    _mark_wheel_hop_speeds(ax, rows)
    ax.set_xlim(0.0, 50.0)
    ax.set_ylim(0.0, 40.0)
    ax.set_xlabel("Vehicle speed V [m/s]")
    ax.set_ylabel("Excitation frequency [Hz]")
    ax.set_title(
        f"R = {ROLLING_RADIUS_M:g} m; modes of the lecture's quarter car (1814/181 kg, "
        "88/704 kN/m)",
        fontsize=10,
    )
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncols=2)
    top = ax.secondary_xaxis("top", functions=(_to_km_h, _to_m_s))
    top.set_xlabel("Vehicle speed [km/h]")
    return fig, Table.of(
        ("order [-]", [row.order for row in rows]),
        ("mode [-]", [row.mode for row in rows]),
        ("mode_frequency [Hz]", [row.mode_frequency_hz for row in rows]),
        ("critical_speed [m/s]", [row.speed_m_s for row in rows]),
        ("critical_speed [km/h]", [row.speed_m_s * 3.6 for row in rows]),
    )


def _to_km_h(v: ArrayLike) -> ArrayLike:
    return np.asarray(v, dtype=np.float64) * 3.6


def _to_m_s(v: ArrayLike) -> ArrayLike:
    return np.asarray(v, dtype=np.float64) / 3.6
