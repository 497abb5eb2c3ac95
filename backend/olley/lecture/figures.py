"""The lecture's figures, each drawn from the physics core's own functions.

Every figure is a :class:`LectureFigure`: its title, a short note, the textbook or standard figure
it reproduces, the lecture slide it belongs to, and a function that computes the data with
:mod:`olley.physics` and draws it on a matplotlib :class:`~matplotlib.figure.Figure` (no pyplot,
so no backend is chosen and nothing needs a display). :data:`FIGURES` lists them in the order of
the lecture.

Nothing here re-derives the physics: the numbers are the core's, this module only samples,
labels and plots them (and converts units for the axes: mm, kN/m, km/h).

References
----------
Lecture MECA0525 "Comfort and road holding" (after J.Y. Wong, *Theory of Ground Vehicles*, and
T.D. Gillespie, *Fundamentals of Vehicle Dynamics*), in its order: road profile, wheels and tires,
human response to vibrations, quarter car, pitch and bounce, Olley's rules, wheelbase filtering.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter
from numpy.typing import ArrayLike, NDArray
from olley_shared.vocabulary import QuarterCarParameter

from olley.lecture.vehicles import (
    QUARTER_CAR_DAMPING_RATIO,
    lecture_half_car,
    lecture_pitch_bounce,
    lecture_quarter_car,
)
from olley.physics import comfort, road_psd, sdof, tire_nonuniformity, wheelbase
from olley.physics.grid import frequency_grid
from olley.physics.half_car.model import HalfCar
from olley.physics.half_car.modes import half_car_modes
from olley.physics.pitch_bounce import pitch_bounce_modes
from olley.physics.quarter_car import (
    QuarterCar,
    QuarterCarResponse,
    magnitude_and_phase,
    parameter_study,
    quarter_car_modes,
    quarter_car_response,
)
from olley.physics.roads import CosineBump
from olley.physics.simulation.half_car_simulation import simulate_half_car

FloatArray = NDArray[np.float64]
Cell = float | int | str
ColumnValues = Sequence[Cell] | NDArray[np.float64] | NDArray[np.int64]

FIGURE_WIDTH_IN = 9.0
"""Width of every figure [in]; at :data:`FIGURE_DPI` it is 900 px."""
FIGURE_DPI = 100
"""Resolution of the PNGs [dot/in]."""

PROFILE_SEED = 8608
"""Seed of the synthesised road profile (figure 2): the same profile on every run."""
PROFILE_CLASS = "C"
"""ISO 8608 class of the synthesised profile."""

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

US_SPEED_M_S = 55.0 * 0.44704
"""55 mph [m/s], the speed at which the lecture says Olley's bump argument holds (US driving)."""
BUMP = CosineBump(height_m=0.05, length_m=3.0, start_m=2.0)
"""The bump of figure 15: 5 cm high, 3 m long (a road hump), 2 m ahead of the front wheel."""
LIGHT_DAMPING = 1.0 / 3.0
"""Factor on the dampers of the lightly damped car of figure 15 [-]."""
WHEELBASE_SPEED_M_S = 20.0
"""Speed of the wheelbase-filtering figure [m/s] (72 km/h)."""


@dataclass(frozen=True)
class Table:
    """The data of one figure, written as its CSV.

    Attributes
    ----------
    headers : tuple of str
        Column headers, each ``"name [unit]"`` ("[-]" for a pure number).
    columns : tuple of sequences
        The columns, all of the same length, in the order of ``headers``.
    """

    headers: tuple[str, ...]
    columns: tuple[ColumnValues, ...]

    def __post_init__(self) -> None:
        if len(self.headers) != len(self.columns):
            raise ValueError("one header per column")
        lengths = {len(column) for column in self.columns}
        if len(lengths) != 1:
            raise ValueError(f"columns of different lengths: {sorted(lengths)}")

    @classmethod
    def of(cls, *columns: tuple[str, ColumnValues]) -> Table:
        """A table from (header, values) pairs."""
        return cls(tuple(h for h, _ in columns), tuple(v for _, v in columns))


@dataclass(frozen=True)
class LectureFigure:
    """One lecture figure: what it shows, where it comes from, and how to compute it.

    Attributes
    ----------
    slug : str
        File stem of its PNG and CSV (after the figure number).
    title : str
        The slide's title.
    note : str
        One or two sentences on what the figure shows.
    source : str
        The textbook figure or standard it reproduces ("Wong Fig. 7.8", "ISO 8608:2016", …).
    slide : str
        The lecture slide (or part) it belongs to.
    build : callable
        Computes the data with the core and draws it: returns the figure and its table.
    """

    slug: str
    title: str
    note: str
    source: str
    slide: str
    build: Callable[[], tuple[Figure, Table]]


# --------------------------------------------------------------------------------------------
# Drawing helpers (no physics)
# --------------------------------------------------------------------------------------------


def new_figure(
    rows: int = 1, height_in: float = 5.2, sharex: bool = True
) -> tuple[Figure, list[Axes]]:
    """A figure of ``rows`` stacked axes, 9 in wide, with a constrained layout."""
    fig = Figure(figsize=(FIGURE_WIDTH_IN, height_in), dpi=FIGURE_DPI, layout="constrained")
    axes: list[Axes] = []
    for row in range(rows):
        share = axes[0] if (sharex and axes) else None
        axes.append(fig.add_subplot(rows, 1, row + 1, sharex=share))
    if sharex:
        for ax in axes[:-1]:
            ax.tick_params(labelbottom=False)
    return fig, axes


def _mark_frequencies(ax: Axes, frequencies: Sequence[tuple[str, float]]) -> None:
    for label, value in frequencies:
        ax.axvline(value, color="0.45", linestyle=":", linewidth=1.0)
        ax.annotate(
            f"{label} = {value:.3g} Hz",
            xy=(value, 0.0),
            xycoords=("data", "axes fraction"),
            xytext=(3, 4),
            textcoords="offset points",
            ha="left",
            va="bottom",
            fontsize=8,
            color="0.3",
            rotation=90,
        )


def _magnitude(values: NDArray[np.complex128]) -> FloatArray:
    magnitude, _ = magnitude_and_phase(values)
    return magnitude


# --------------------------------------------------------------------------------------------
# 1–2. Road profile
# --------------------------------------------------------------------------------------------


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


# --------------------------------------------------------------------------------------------
# 3–4. Wheels and tires
# --------------------------------------------------------------------------------------------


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
    for name, value in (
        ("body", modes.body_frequency_hz),
        ("wheel hop", modes.wheel_hop_frequency_hz),
    ):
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


# --------------------------------------------------------------------------------------------
# 5–8. Human response to vibrations
# --------------------------------------------------------------------------------------------


def janeway() -> tuple[Figure, Table]:
    """Janeway's comfort limits: jerk 12.6 m/s³ (1–6 Hz), 0.33 m/s² (6–20 Hz), 2.7 mm/s (20–60 Hz).

    References
    ----------
    SAE J6a Ride and Vibration Data Manual (Janeway); Wong Fig. 7.1; lecture "Human response to
    vibrations" (the three laws, 0.0508 m at 1 Hz); core
    :func:`olley.physics.comfort.janeway_limits`.
    """
    f = np.union1d(frequency_grid(1.0, 60.0, 300), [6.0, 20.0])
    limits = comfort.janeway_limits(f)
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
    :func:`olley.physics.comfort.weighting_gain`.
    """
    f = frequency_grid(0.1, 400.0, 361)
    wk = comfort.weighting_gain("Wk", f)
    wd = comfort.weighting_gain("Wd", f)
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
    :func:`olley.physics.comfort.iso2631_1978_boundaries`.
    """
    f = np.union1d(frequency_grid(1.0, 80.0, 241), [4.0, 8.0])
    fig, (ax,) = new_figure(height_in=5.6)
    columns: list[tuple[str, ColumnValues]] = [("frequency [Hz]", f)]
    for time_h in comfort.FDP_EXPOSURE_TIMES_H:
        label = _duration(float(time_h))
        bounds = comfort.iso2631_1978_boundaries(f, float(time_h))
        ax.loglog(f, bounds.fatigue_decreased_proficiency_m_s2, label=label)
        columns.append(
            (f"fdp_{label.replace(' ', '_')} [m/s^2]", bounds.fatigue_decreased_proficiency_m_s2)
        )
    eight = comfort.iso2631_1978_boundaries(f, 8.0)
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
    :func:`olley.physics.comfort.absorbed_power_gain_w_per_m2_s4`.
    """
    f = frequency_grid(0.5, 80.0, 301)
    gain = comfort.absorbed_power_gain_w_per_m2_s4(f)
    peak = int(np.argmax(gain))
    rms_for_tolerance = np.sqrt(comfort.ABSORBED_POWER_TOLERANCE_W / gain)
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


# --------------------------------------------------------------------------------------------
# 9–13. Quarter car
# --------------------------------------------------------------------------------------------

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
    ax.loglog(f, _magnitude(undamped.body), color="C0", linewidth=0.9, linestyle="--")
    ax.loglog(f, _magnitude(undamped.wheel), color="C1", linewidth=0.9, linestyle="--")
    ax.loglog(f, _magnitude(damped.body), color="C0", label="body |Z1/Z0|")
    ax.loglog(f, _magnitude(damped.wheel), color="C1", label="wheel |Z2/Z0|")
    ax.plot([], [], color="0.3", linestyle="--", linewidth=0.9, label="undamped (c_sh = 0)")
    _mark_frequencies(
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
        ("body_transmissibility_undamped [m/m]", _magnitude(undamped.body)),
        ("wheel_transmissibility_undamped [m/m]", _magnitude(undamped.wheel)),
        (
            f"body_transmissibility (zeta = {QUARTER_CAR_DAMPING_RATIO:g}) [m/m]",
            _magnitude(damped.body),
        ),
        (
            f"wheel_transmissibility (zeta = {QUARTER_CAR_DAMPING_RATIO:g}) [m/m]",
            _magnitude(damped.wheel),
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
        (ax1, "body_transmissibility", "m/m", "Body |Z1/Z0| [m/m]", lambda r: _magnitude(r.body)),
        (
            ax2,
            "suspension_travel",
            "m/m",
            "Travel |Z1 − Z2|/|Z0| [m/m]",
            lambda r: _magnitude(r.suspension_travel),
        ),
        (
            ax3,
            "dynamic_tire_load",
            "N/m",
            "Tire load |k_tr (Z2 − Z0)|/|Z0| [kN/m]",
            lambda r: _magnitude(r.dynamic_tire_load),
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


# --------------------------------------------------------------------------------------------
# 14–16. Pitch and bounce, Olley, wheelbase filtering
# --------------------------------------------------------------------------------------------


def pitch_bounce_mode_shapes() -> tuple[Figure, Table]:
    """The two coupled pitch-bounce modes of the exercise car and their oscillation centres.

    A body point at x (from the CG, positive towards the front) moves z − x θ, and the mode has
    Z/Θ = l0 (the core's oscillation centre), so the mode shape along the body is ∝ (l0 − x);
    it is scaled here so that the axle that moves most moves by 1.

    References
    ----------
    Wong Fig. 7.19 (oscillation centres); lecture, pitch-bounce exercise (0.89 and 1.04 Hz,
    l01 = −2.09 m, l02 = +0.84 m); core :func:`olley.physics.pitch_bounce.pitch_bounce_modes`.
    """
    vehicle = lecture_pitch_bounce()
    result = pitch_bounce_modes(vehicle)
    l_f, l_r = vehicle.front_axle_to_cg_m, vehicle.rear_axle_to_cg_m
    x = np.round(np.linspace(-2.6, 1.7, 87), 12)
    fig, axes = new_figure(rows=2, height_in=7.0)
    columns: list[tuple[str, ColumnValues]] = [("position_from_cg [m]", x)]
    for index, (ax, mode) in enumerate(zip(axes, result.modes, strict=True), start=1):
        centre = mode.oscillation_centre_m
        if centre is None:  # pure bounce: every point moves alike
            shape = np.ones_like(x)
        else:
            at_axles = np.array([centre - l_f, centre + l_r])
            scale = float(at_axles[np.argmax(np.abs(at_axles))])
            shape = (centre - x) / scale
        ax.plot(
            [-l_r, l_f],
            [0.0, 0.0],
            color="0.6",
            linewidth=6,
            solid_capstyle="butt",
            label="body at rest",
        )
        ax.plot(x, shape, color=f"C{index - 1}", linewidth=2.0, label="body, displaced")
        ax.plot([-l_r, l_f], [0.0, 0.0], "k^", markersize=9, label="axles")
        ax.plot([0.0], [0.0], "ks", markersize=6, label="CG")
        if centre is not None:
            ax.plot([centre], [0.0], "o", color="C3", markersize=8, label="oscillation centre")
            ax.annotate(
                f"l0{index} = {centre:+.3f} m",
                xy=(centre, 0.0),
                xytext=(0, -14),
                textcoords="offset points",
                ha="center",
                va="top",
                fontsize=9,
                color="C3",
            )
        where = (
            "at infinity"
            if centre is None
            else "inside the wheelbase"
            if -l_r < centre < l_f
            else "outside the wheelbase"
        )
        ax.set_title(
            f"Mode {index}: {mode.character}-like, f = {mode.frequency_hz:.3f} Hz; "
            f"oscillation centre {where}",
            fontsize=10,
        )
        ax.set_ylabel("Vertical motion [-]")
        ax.set_ylim(-1.6, 1.6)
        ax.legend(loc="lower right", ncols=2, fontsize=8)
        columns.append((f"mode_{index}_shape (f = {mode.frequency_hz:.4f} Hz) [-]", shape))
    axes[-1].set_xlabel("Position along the body from the CG, rear ← → front [m]")
    axes[-1].set_xlim(-2.6, 1.7)
    return fig, Table.of(*columns)


def _light_damping(car: HalfCar) -> HalfCar:
    return replace(
        car,
        front=replace(car.front, damping_n_s_per_m=car.front.damping_n_s_per_m * LIGHT_DAMPING),
        rear=replace(car.rear, damping_n_s_per_m=car.rear.damping_n_s_per_m * LIGHT_DAMPING),
    )


def _on_bump(ax: Axes, time_s: FloatArray, road_m: FloatArray, colour: str, label: str) -> None:
    on = np.flatnonzero(road_m > 0.0)
    if on.size:
        ax.axvspan(
            float(time_s[on[0]]), float(time_s[on[-1]]), color=colour, alpha=0.12, label=label
        )


def bump_response() -> tuple[Figure, Table]:
    """The half car over a 5 cm × 3 m bump at 55 mph: body motion above the front and rear axles.

    The body moves z − l_f θ above the front axle; the core gives it as the front suspension
    travel plus the front wheel motion (and likewise at the rear). Top: the lecture's half car
    (the shared preset's dampers); bottom: the same car with a third of the damping, the "small
    pitch damping" for which the lecture says Olley's argument holds.

    References
    ----------
    Gillespie Fig. 5.35 "Oscillations of a vehicle passing over a road bump"; lecture, Olley's
    rules (t = L/V; "after 1.5 oscillations of the rear suspension, both ends of the car are
    moving in phase"; "cars with a small pitch damping"); core
    :func:`olley.physics.simulation.simulate_half_car` (exact time-domain response).
    """
    car = lecture_half_car()
    fig, axes = new_figure(rows=2, height_in=7.4)
    columns: list[tuple[str, ColumnValues]] = []
    delay = car.wheelbase_m / US_SPEED_M_S
    for ax, vehicle, tag, words in (
        (axes[0], car, "", "Lecture half car, the preset's dampers"),
        (axes[1], _light_damping(car), " (light damping)", "The same car, a third of the damping"),
    ):
        zeta = {m.character: m.damping_ratio for m in half_car_modes(vehicle).modes}
        words = f"{words}: ζ = {zeta['bounce']:.2f} in bounce, {zeta['pitch']:.2f} in pitch"
        run = simulate_half_car(vehicle, BUMP, US_SPEED_M_S, duration_s=4.0, time_step_s=0.005)
        front = run.front_suspension_travel_m + run.front_wheel_m
        rear = run.rear_suspension_travel_m + run.rear_wheel_m
        _on_bump(ax, run.time_s, run.road_front_m, "C0", "front wheel on the bump")
        _on_bump(ax, run.time_s, run.road_rear_m, "C3", "rear wheel on the bump")
        ax.plot(run.time_s, front * 1e3, color="C0", label="body above the front axle")
        ax.plot(run.time_s, rear * 1e3, color="C3", label="body above the rear axle")
        ax.set_ylabel("Vertical motion [mm]")
        ax.set_title(words, fontsize=10)
        ax.legend(loc="upper right", ncols=2)
        if not columns:
            columns += [
                ("time [s]", run.time_s),
                ("road_front [m]", run.road_front_m),
                ("road_rear [m]", run.road_rear_m),
            ]
        columns += [
            (f"body_at_front_axle{tag} [m]", front),
            (f"body_at_rear_axle{tag} [m]", rear),
        ]
    axes[0].annotate(
        f"{US_SPEED_M_S:.1f} m/s (55 mph); bump {BUMP.height_m * 1e2:g} cm × {BUMP.length_m:g} m; "
        f"the rear wheel meets it L/V = {delay:.3f} s later",
        xy=(0.99, 0.04),
        xycoords="axes fraction",
        ha="right",
        va="bottom",
        fontsize=8.5,
    )
    axes[-1].set_xlabel("Time [s]")
    axes[-1].set_xlim(0.0, 4.0)
    return fig, Table.of(*columns)


def wheelbase_filtering() -> tuple[Figure, Table]:
    """Bounce and pitch excitation gains of the wheelbase, |cos(πL/λ)| and |sin(πL/λ)|.

    References
    ----------
    Gillespie Fig. 5.29 "The wheelbase filtering mechanism"; lecture, wheelbase filtering
    (Δt = L/V; bounce only at λ = L/k, pitch only at λ = 2L/(2k+1)); core
    :func:`olley.physics.wheelbase.wheelbase_filter`.
    """
    length = lecture_pitch_bounce().wheelbase_m
    v = WHEELBASE_SPEED_M_S
    f = np.union1d(frequency_grid(0.05, 20.0, 800, "linear"), [v / length, v / (2.0 * length)])
    result = wheelbase.wheelbase_filter(length, v, f)
    fig, (ax,) = new_figure()
    ax.plot(f, result.bounce_gain, label="bounce input |cos(πL/λ)|")
    ax.plot(f, result.pitch_gain, label="pitch input |sin(πL/λ)|")
    for wavelengths, colour, word, base in (
        (result.bounce_only_wavelengths_m, "C0", "bounce only", "L"),
        (result.pitch_only_wavelengths_m, "C1", "pitch only", "2L"),
    ):
        for wavelength in wavelengths:
            frequency = v / wavelength
            parts = round((length if base == "L" else 2.0 * length) / wavelength)
            fraction = base if parts == 1 else f"{base}/{parts}"
            ax.axvline(frequency, color=colour, linestyle=":", linewidth=1.0)
            ax.annotate(
                f"{word}\nλ = {fraction} = {wavelength:.2f} m",
                xy=(frequency, 1.04),
                ha="center",
                va="bottom",
                fontsize=7.5,
                color=colour,
                bbox={"boxstyle": "round,pad=0.2", "facecolor": "white", "edgecolor": "none"},
            )
    ax.set_xlim(0.0, 20.0)
    ax.set_ylim(0.0, 1.25)
    ax.set_xlabel(f"Excitation frequency f = V/λ at V = {v:g} m/s [Hz]")
    ax.set_ylabel("Input per unit road amplitude [-]")
    ax.set_title(
        f"Wheelbase L = {length:.3f} m (lecture pitch-bounce car): the rear axle sees the front "
        f"road {length / v:.3f} s later",
        fontsize=10,
    )
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncols=2)
    return fig, Table.of(
        ("frequency [Hz]", result.frequency_hz),
        ("wavelength [m]", result.wavelength_m),
        ("bounce_gain [-]", result.bounce_gain),
        ("pitch_gain [-]", result.pitch_gain),
    )


# --------------------------------------------------------------------------------------------
# The list, in lecture order
# --------------------------------------------------------------------------------------------

FIGURES: tuple[LectureFigure, ...] = (
    LectureFigure(
        "road_psd_iso8608",
        "Road profile: PSD of the ISO 8608 classes",
        "The displacement PSD of the eight ISO 8608 road classes, Gd(n) = Gd(n0)·(n/n0)^−2 with "
        "n0 = 0.1 cycle/m; each class is four times rougher than the one before.",
        "ISO 8608:2016",
        "Road profile (S(n) = G n^−p)",
        road_psd_classes,
    ),
    LectureFigure(
        "road_profile_class_c",
        "Road profile: a synthesised class-C road",
        "A 200 m road of class C synthesised from its PSD with random phases (seed 8608, the same "
        "road on every run); the class is found back from the samples' own PSD.",
        "ISO 8608:2016",
        "Road profile (recreate a road profile on which one drives)",
        synthesised_profile,
    ),
    LectureFigure(
        "tire_radial_force_harmonics",
        "Wheels and tires: radial force harmonics",
        "The radial force variation of a tire with 0.5 mm free runout, falling 30 % per order, "
        "and an imbalance force at 100 km/h; order k excites at k times the wheel rotation.",
        "Gillespie Fig. 5.6",
        "Tire / wheel assembly: radial forces",
        tire_harmonics,
    ),
    LectureFigure(
        "tire_critical_speeds",
        "Wheels and tires: critical speeds",
        "The excitation frequency of each harmonic grows with speed; where it meets the wheel hop "
        "(or body) frequency of the lecture's quarter car, that speed is critical.",
        "Gillespie Fig. 5.6 (harmonics of the rotation)",
        "Tire / wheel assembly: eccentricity, ovality, higher orders",
        critical_speeds,
    ),
    LectureFigure(
        "janeway_limits",
        "Human response: Janeway comfort criterion",
        "The largest comfortable amplitude of a vertical sinusoid: a jerk limit from 1 to 6 Hz, an "
        "acceleration limit from 6 to 20 Hz and a velocity limit from 20 to 60 Hz.",
        "SAE J6a (Janeway); Wong Fig. 7.1",
        "Ride simulator tests: Janeway comfort criterion",
        janeway,
    ),
    LectureFigure(
        "iso2631_weightings",
        "Human response: ISO 2631-1 frequency weightings Wk and Wd",
        "The weightings applied to a seat acceleration before its r.m.s. is taken: Wk (vertical) "
        "favours 4–12.5 Hz, Wd (horizontal) the frequencies below 2 Hz.",
        "ISO 2631-1:1997 Annex A",
        "Human response to vibrations: ISO 2631",
        weightings,
    ),
    LectureFigure(
        "iso2631_1978_boundaries",
        "Human response: ISO 2631 fatigue-decreased proficiency boundaries",
        "The older ISO 2631 boundaries for vertical vibration, lowest at 4–8 Hz, for exposures "
        "from 1 min to 24 h; the exposure limit is twice and reduced comfort 1/3.15 of them.",
        "ISO 2631:1978; Wong Fig. 7.2(a)",
        "Human response to vibrations: ISO 2631 limits",
        iso2631_1978,
    ),
    LectureFigure(
        "absorbed_power_weighting",
        "Human response: absorbed power",
        "The power a seated person absorbs per squared r.m.s. vertical acceleration, most around "
        "4–5 Hz, and the acceleration that reaches the 6 W tolerance at each frequency.",
        "Pradko & Lee (1966), SAE 660139",
        "Human response to vibrations: absorbed power (6 W tolerance)",
        absorbed_power,
    ),
    LectureFigure(
        "sdof_transmissibility",
        "Single dof: transmissibility ratio",
        "The ratio of the mass's amplitude to the base's: resonance at r = 1, every curve through "
        "1 at r = √2, and above √2 an isolation that improves with less damping.",
        "Wong Fig. 7.8",
        "Quarter car model (Wong Fig 7.8)",
        sdof_transmissibility,
    ),
    LectureFigure(
        "quarter_car_transmissibility",
        "Quarter car: transmissibility of the sprung and unsprung masses",
        "Body and wheel responses of the lecture's quarter car to a sinusoidal road, with the body "
        "and wheel-hop resonances, undamped and with a damper of ζ = 0.3.",
        "Wong §7.2 (Fig. 7.6 model)",
        "Quarter car: transmissibility ratios",
        quarter_car_transmissibility,
    ),
    LectureFigure(
        "study_unsprung_mass",
        "Two-dof model: effect of the unsprung mass",
        "A lighter unsprung mass lowers body transmissibility, suspension travel and dynamic tire "
        "load below wheel hop, with a small penalty above it.",
        "Wong §7.2 (parameter study)",
        "Two-dof model: effect of the non suspended mass",
        study_unsprung_mass,
    ),
    LectureFigure(
        "study_stiffness",
        "Two-dof model: effect of the suspension stiffness",
        "A softer spring (k_tr/k_s high) isolates the body between the two resonances; a stiffer "
        "one holds the road better around wheel hop.",
        "Wong §7.2 (parameter study)",
        "Two-dof model: effect of the suspension stiffness",
        study_stiffness,
    ),
    LectureFigure(
        "study_damping",
        "Two-dof model: effect of the suspension damping",
        "More damping tames both resonances and the suspension travel but transmits more between "
        "them: the compromise is ζ between 0.2 and 0.4.",
        "Wong §7.2 (parameter study)",
        "Two-dof model: effect of the suspension damping",
        study_damping,
    ),
    LectureFigure(
        "pitch_bounce_modes",
        "Pitch and bounce: mode shapes and oscillation centres",
        "The exercise car's two coupled modes: in the lower, bounce-like one the body turns about "
        "a point behind the rear axle, in the higher, pitch-like one about a point between the "
        "axles.",
        "Wong Fig. 7.19",
        "Pitch and bounce: oscillation center, exercise",
        pitch_bounce_mode_shapes,
    ),
    LectureFigure(
        "bump_response_half_car",
        "Olley: a vehicle passing over a road bump",
        "The body above each axle after a bump at 55 mph: the rear, with the higher ride "
        "frequency, catches up with the front, and the body then bounces more than it pitches.",
        "Gillespie Fig. 5.35",
        "Olley's rules: oscillations of a vehicle passing over a road bump",
        bump_response,
    ),
    LectureFigure(
        "wheelbase_filtering",
        "Wheelbase filtering",
        "The rear wheels see the front's road L/V later: at λ = L/k the road excites only bounce, "
        "at λ = 2L/(2k+1) only pitch.",
        "Gillespie Fig. 5.29",
        "Wheelbase filtering (Δt = L/V)",
        wheelbase_filtering,
    ),
)
"""Every figure, in the order of the lecture."""
