"""The quarter car figures: single-dof transmissibility, the quarter car's transmissibilities
and its parameter studies (Wong Fig 7.8 to 7.12; lecture "Quarter car model").
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from olley_shared.vocabulary import QuarterCarParameter

from olley.lecture.figures.common import (
    ColumnValues,
    FloatArray,
    Table,
    magnitude_of,
    mark_frequencies,
    new_figure,
)
from olley.physics import sdof
from olley.physics.grid import frequency_grid
from olley.physics.quarter_car import (
    QuarterCar,
    QuarterCarResponse,
    parameter_study,
    quarter_car_modes,
    quarter_car_response,
)
from olley.vehicles.lecture import (
    QUARTER_CAR_DAMPING_RATIO,
    lecture_quarter_car,
)

SDOF_DAMPING_RATIOS: tuple[float, ...] = (0.05, 0.1, 0.2, 0.3, 0.5, 1.0)
"""Damping ratios of the single-dof curves (figure 9) [-]."""


def sdof_transmissibility() -> tuple[Figure, Table]:
    """Transmissibility |X/Y| of a single dof excited through its base, for several ζ.

    References
    ----------
    Wong Fig. 7.8 "Transmissibility ratio as a function of the frequency ratio for a single dof
    system"; lecture, quarter car; core :func:`olley.physics.sdof.transmissibility`.
    """
    r = np.arange(0, 801, dtype=np.float64) / 200.0  # 0 to 4 in steps of 1/200: r = 1 exactly
    fig, (ax,) = new_figure()
    columns: list[tuple[str, ColumnValues]] = [("frequency_ratio [-]", r)]
    for zeta in SDOF_DAMPING_RATIOS:
        t = sdof.transmissibility(r, zeta)
        ax.semilogy(r, t, label=f"ζ = {zeta:g}")
        columns.append((f"transmissibility (zeta = {zeta:g}) [m/m]", t))
    ax.axvline(np.sqrt(2.0), color="0.3", linestyle="--", linewidth=1.0)
    ax.annotate(
        "r = √2: |X/Y| = 1 for every ζ;\nabove it, more damping transmits more",
        xy=(np.sqrt(2.0), 0.05),
        xytext=(6, 0),
        textcoords="offset points",
        fontsize=9,
    )
    ax.set_xlim(0.0, 4.0)
    ax.set_ylim(0.03, 20.0)
    ax.set_xlabel("Frequency ratio r = ω/ω_n [-]")
    ax.set_ylabel("Transmissibility |X/Y| [m/m]")
    ax.set_title("Mass on a spring and a damper, base excitation y = Y sin ωt", fontsize=10)
    ax.legend(loc="upper right")
    return fig, Table.of(*columns)


QC_GRID_HZ = (0.3, 30.0, 481)
"""Frequency grid of the quarter-car figures: first, last [Hz], points (log spacing)."""


def quarter_car_transmissibility() -> tuple[Figure, Table]:
    """Body and wheel transmissibility of the lecture's quarter car, undamped and ζ = 0.3.

    References
    ----------
    Lecture, quarter car: "Transmissibility ratio between the road profile and the magnitude of
    the motion of the suspended mass / of the non suspended mass", "Transmissibility ratios when
    neglecting the damping"; Wong §7.2, Fig. 7.6; core
    :func:`olley.physics.quarter_car.quarter_car_response`,
    :func:`~olley.physics.quarter_car.quarter_car_modes`.
    """
    f = frequency_grid(*QC_GRID_HZ)
    undamped = quarter_car_response(lecture_quarter_car(), f)
    car = lecture_quarter_car(QUARTER_CAR_DAMPING_RATIO)
    damped = quarter_car_response(car, f)
    modes = quarter_car_modes(car)
    fig, (ax,) = new_figure()
    ax.loglog(f, magnitude_of(undamped.body), color="C0", linewidth=0.9, linestyle="--")
    ax.loglog(f, magnitude_of(undamped.wheel), color="C1", linewidth=0.9, linestyle="--")
    ax.loglog(f, magnitude_of(damped.body), color="C0", label="body |Z1/Z0|")
    ax.loglog(f, magnitude_of(damped.wheel), color="C1", label="wheel |Z2/Z0|")
    ax.plot([], [], color="0.3", linestyle="--", linewidth=0.9, label="undamped (c_sh = 0)")
    mark_frequencies(
        ax, (("f_n1", modes.body_frequency_hz), ("f_n2", modes.wheel_hop_frequency_hz))
    )
    ax.set_ylim(1e-3, 30.0)
    ax.set_xlim(QC_GRID_HZ[0], QC_GRID_HZ[1])
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Transmissibility [m/m]")
    ax.set_title(
        f"m_s = 1814 kg, m_us = 181 kg, k_s = 88 kN/m, k_tr = 704 kN/m; solid: c_sh = "
        f"{car.damping_n_s_per_m:.0f} N·s/m (ζ = {QUARTER_CAR_DAMPING_RATIO:g})",
        fontsize=10,
    )
    ax.legend(loc="lower left")
    return fig, Table.of(
        ("frequency [Hz]", f),
        ("body_transmissibility_undamped [m/m]", magnitude_of(undamped.body)),
        ("wheel_transmissibility_undamped [m/m]", magnitude_of(undamped.wheel)),
        (
            f"body_transmissibility (zeta = {QUARTER_CAR_DAMPING_RATIO:g}) [m/m]",
            magnitude_of(damped.body),
        ),
        (
            f"wheel_transmissibility (zeta = {QUARTER_CAR_DAMPING_RATIO:g}) [m/m]",
            magnitude_of(damped.wheel),
        ),
    )


@dataclass(frozen=True)
class _Study:
    parameter: QuarterCarParameter
    values: tuple[float, ...]
    labels: tuple[str, ...]
    symbol: str
    unit: str
    subtitle: str


def _study_figure(study: _Study) -> tuple[Figure, Table]:
    f = frequency_grid(*QC_GRID_HZ)
    car = lecture_quarter_car(QUARTER_CAR_DAMPING_RATIO)
    responses = parameter_study(car, study.parameter, study.values, f)
    fig, (ax1, ax2, ax3) = new_figure(rows=3, height_in=10.0)
    columns: list[tuple[str, ColumnValues]] = [("frequency [Hz]", f)]
    panels: tuple[tuple[Axes, str, str, str, Callable[[QuarterCarResponse], FloatArray]], ...] = (
        (ax1, "body_transmissibility", "m/m", "Body |Z1/Z0| [m/m]", lambda r: magnitude_of(r.body)),
        (
            ax2,
            "suspension_travel",
            "m/m",
            "Travel |Z1 − Z2|/|Z0| [m/m]",
            lambda r: magnitude_of(r.suspension_travel),
        ),
        (
            ax3,
            "dynamic_tire_load",
            "N/m",
            "Tire load |k_tr (Z2 − Z0)|/|Z0| [kN/m]",
            lambda r: magnitude_of(r.dynamic_tire_load),
        ),
    )
    for ax, name, unit, ylabel, curve in panels:
        scale = 1e-3 if unit == "N/m" else 1.0
        for response, label, value in zip(responses, study.labels, study.values, strict=True):
            values = curve(response)
            ax.loglog(f, values * scale, label=label)
            columns.append((f"{name} ({study.symbol} = {value:g} {study.unit}) [{unit}]", values))
        ax.set_ylabel(ylabel)
    ax1.set_title(study.subtitle, fontsize=10)
    ax1.legend(loc="lower left")
    ax3.set_xlabel("Frequency [Hz]")
    ax3.set_xlim(QC_GRID_HZ[0], QC_GRID_HZ[1])
    return fig, Table.of(*columns)


def _reference_car() -> QuarterCar:
    return lecture_quarter_car(QUARTER_CAR_DAMPING_RATIO)


def study_unsprung_mass() -> tuple[Figure, Table]:
    """Effect of the unsprung mass m_us (90.5, 181, 362 kg) on comfort, travel and road holding.

    References
    ----------
    Lecture, "Two-dof model: Transmissibility Ratio / Suspension travel Z1-Z2 / Road Holding
    k_t (Z2-Z0)", effect of the non suspended mass; core
    :func:`olley.physics.quarter_car.parameter_study`.
    """
    values = (90.5, 181.0, 362.0)
    return _study_figure(
        _Study(
            "unsprung_mass_kg",
            values,
            tuple(f"m_us = {v:g} kg" + (" (lecture)" if v == 181.0 else "") for v in values),
            "m_us",
            "kg",
            "Lecture quarter car, ζ = 0.3; unsprung mass halved and doubled",
        )
    )


def study_stiffness() -> tuple[Figure, Table]:
    """Effect of the suspension stiffness k_s (k_tr/k_s = 4, 8, 16) at fixed damping.

    References
    ----------
    Lecture, "Two-dof model", effect of the suspension stiffness ("the tire stiffness k_tr is
    assumed to be given and is our reference"); core
    :func:`olley.physics.quarter_car.parameter_study`.
    """
    car = _reference_car()
    ratios = (4.0, 8.0, 16.0)
    values = tuple(car.tire_rate_n_per_m / ratio for ratio in ratios)
    return _study_figure(
        _Study(
            "spring_rate_n_per_m",
            values,
            tuple(
                f"k_s = {v / 1e3:g} kN/m (k_tr/k_s = {ratio:g})"
                + (", lecture" if ratio == 8 else "")
                for v, ratio in zip(values, ratios, strict=True)
            ),
            "k_s",
            "N/m",
            f"Lecture quarter car, c_sh = {car.damping_n_s_per_m:.0f} N·s/m held; "
            "k_tr = 704 kN/m the reference",
        )
    )


def study_damping() -> tuple[Figure, Table]:
    """Effect of the suspension damping (ζ = 0.1, 0.2, 0.4, 0.8) on comfort, travel, road holding.

    References
    ----------
    Lecture, "Two-dof model", effect of the suspension damping ratio (conclusion: ζ between 0.2
    and 0.4); core :func:`olley.physics.quarter_car.parameter_study` and
    :func:`olley.physics.sdof.damping_for_ratio_n_s_per_m`.
    """
    car = _reference_car()
    ratios = (0.1, 0.2, 0.4, 0.8)
    values = tuple(
        sdof.damping_for_ratio_n_s_per_m(z, car.spring_rate_n_per_m, car.sprung_mass_kg)
        for z in ratios
    )
    return _study_figure(
        _Study(
            "damping_n_s_per_m",
            values,
            tuple(f"c_sh = {v:.0f} N·s/m (ζ = {z:g})" for v, z in zip(values, ratios, strict=True)),
            "c_sh",
            "N s/m",
            "Lecture quarter car; ζ = c_sh/(2√(k_s m_s))",
        )
    )
