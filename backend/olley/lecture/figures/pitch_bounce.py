"""The pitch and bounce figures: mode shapes and oscillation centres, the bump response and
wheelbase filtering (Wong Fig 7.7; Gillespie Fig 5.29 and Fig 5.35; lecture "Pitch and bounce"
and "wheelbase filtering").
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from olley.lecture.figures.common import ColumnValues, FloatArray, Table, new_figure
from olley.physics import wheelbase
from olley.physics.grid import frequency_grid
from olley.physics.half_car.model import HalfCar
from olley.physics.half_car.modes import half_car_modes
from olley.physics.pitch_bounce import pitch_bounce_modes
from olley.physics.roads import CosineBump
from olley.physics.simulation.half_car_simulation import simulate_half_car
from olley.vehicles.lecture import (
    lecture_half_car,
    lecture_pitch_bounce,
)

US_SPEED_M_S = 55.0 * 0.44704
"""55 mph [m/s], the speed at which the lecture says Olley's bump argument holds (US driving)."""
BUMP = CosineBump(height_m=0.05, length_m=3.0, start_m=2.0)
"""The bump of figure 15: 5 cm high, 3 m long (a road hump), 2 m ahead of the front wheel."""
LIGHT_DAMPING = 1.0 / 3.0
"""Factor on the dampers of the lightly damped car of figure 15 [-]."""
WHEELBASE_SPEED_M_S = 20.0
"""Speed of the wheelbase-filtering figure [m/s] (72 km/h)."""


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
