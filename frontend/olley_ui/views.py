"""Drawing the API's answers: one function per panel of the dashboard.

Each panel names the report sections it shows (:data:`PANELS`); :func:`draw` redraws the panels
whose sections an answer changed, so a tire slider redraws the tire table alone. Every number
drawn is the API's (``olley_ui.pipeline.Answer``); the functions here only pick, scale and
format them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from olley_shared.schemas.report import ReportSection
from olley_shared.schemas.road import Iso8608ClassOut

from olley_ui import readouts as ro
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui.layout import CURVE_KINDS, FULL_CAR_HINT_HTML, STUDY_HINT_HTML, TIME_LABELS, Gui
from olley_ui.pipeline import Answer

STUDY_UNITS: dict[str, tuple[str, float]] = {
    "unsprung_mass_kg": ("kg", 1.0),
    "spring_rate_n_per_m": ("kN/m", 1e3),
    "damping_n_s_per_m": ("N·s/m", 1.0),
}
"""The unit in which the study's legend gives each parameter, and its factor to SI."""


def excitation_hz(answer: Answer | None) -> float | None:
    """The frequency that the road excites at the speed, from the API's simulation (None for a
    step or a random road, which excite a band, or before the simulation is in)."""
    sim = answer.report.simulation if answer is not None else None
    return sim.excitation_frequency_hz if sim is not None else None


def excitation_label(exc_hz: float | None, road_kind: str) -> str:
    """The legend of the excitation marker."""
    if exc_hz is None:
        if road_kind == "random":
            return "random road: a band of frequencies"
        return "road excitation: a step (all frequencies)"
    return f"road excites {ro.fmt_hz(exc_hz)} Hz"


def exceedances(
    band_values: Sequence[float], limit: Sequence[float], centres_hz: Sequence[float]
) -> list[float]:
    """The (nominal) band centres where a band value lies above the limit [Hz]."""
    return [c for c, v, lim in zip(centres_hz, band_values, limit, strict=True) if v > lim]


def _marker(answer: Answer) -> tuple[list[float], str]:
    exc = excitation_hz(answer)
    return ([exc] if exc is not None else []), excitation_label(exc, answer.setup.road_kind)


# --- The panels ---------------------------------------------------------------------------------


def draw_readouts(gui: Gui, answer: Answer) -> None:
    """The floating readouts: each axle's modes, pitch-bounce and Olley's rules, half-car modes."""
    r = answer.report
    if r.front_quarter_car is None or r.rear_quarter_car is None or r.pitch_bounce is None:
        return
    gui.readouts_html.content = ro.readouts_html(
        ro.Readouts(
            front=r.front_quarter_car,
            rear=r.rear_quarter_car,
            pitch_bounce=r.pitch_bounce,
            wheelbase_m=answer.setup.wheelbase_m,
            half_car=r.half_car_modes,
            full_car=r.full_car_modes,
        )
    )


def draw_frequency(gui: Gui, answer: Answer) -> None:
    """The quarter cars' curves (Comfort and Road holding tabs), with the excitation marker."""
    ff, fr = answer.report.front_frequency_response, answer.report.rear_frequency_response
    if ff is None or fr is None:
        return
    marks, label = _marker(answer)
    for key, attr in (
        ("body", "body_transmissibility"),
        ("wheel", "wheel_transmissibility"),
        ("travel", "suspension_travel_m_per_m"),
    ):
        gui.charts[key].update(
            ff.frequency_hz,
            [getattr(ff, attr), getattr(fr, attr)],
            [marks],
            marker_labels=[label],
        )
    gui.charts["load"].update(
        ff.frequency_hz,
        [
            np.asarray(ff.dynamic_tire_load_n_per_m) / 1000.0,
            np.asarray(fr.dynamic_tire_load_n_per_m) / 1000.0,
        ],
        [marks],
        marker_labels=[label],
    )


def draw_wheelbase(gui: Gui, answer: Answer) -> None:
    """The wheelbase-filter gains and the half car's curves at the speed (Wheelbase tab)."""
    wb, hc = answer.report.wheelbase_filter, answer.report.half_car_response
    if wb is None or hc is None:
        return
    marks, label = _marker(answer)
    v = answer.setup.speed_m_s
    bounce_f = [v / lam for lam in wb.bounce_only_wavelengths_m if lam > 0]
    pitch_f = [v / lam for lam in wb.pitch_only_wavelengths_m if lam > 0]
    gui.charts["wheelbase"].update(
        wb.frequency_hz,
        [wb.bounce_gain, wb.pitch_gain],
        [bounce_f, pitch_f, marks],
        marker_labels=[
            f"bounce only (λ = L/k, {len(bounce_f)})",
            f"pitch only (λ = 2L/(2k+1), {len(pitch_f)})",
            label,
        ],
    )
    gui.charts["halfcar"].update(
        hc.frequency_hz,
        [hc.bounce_transmissibility, hc.pitch_rad_per_m],
        [marks],
        marker_labels=[label],
    )


def draw_study(gui: Gui, answer: Answer) -> None:
    """The parameter study's family of curves (Study tab), as the Curve picker says."""
    study = answer.report.parameter_study
    if answer.setup.study_parameter == "none":
        gui.study_html.content = STUDY_HINT_HTML
        return
    if study is None:  # asked for once the sliders rest
        gui.study_html.content = ro.waiting_html("Computing the family of this setup…")
        return
    kind = CURVE_KINDS.get(gui.study_curve_dropdown.value, "body_transmissibility")
    unit, factor = STUDY_UNITS[study.parameter]
    scale = 1e-3 if kind == "dynamic_tire_load_n_per_m" else 1.0
    marks, label = _marker(answer)
    gui.charts["study"].update(
        study.frequency_hz,
        [np.asarray(getattr(r, kind)) * scale for r in study.responses],
        [marks],
        curve_labels=[f"{r.value / factor:.4g} {unit}" for r in study.responses],
        marker_labels=[label],
    )
    name = su.STUDY_LABELS[study.parameter].lower()
    values = ", ".join(f"{r.value / factor:.4g}" for r in study.responses)
    gui.study_html.content = (
        f'<div style="{ro.FONT}font-size:12px;color:#374151">Front axle, {name} = {values} '
        f"{unit} (thick: the current car). The lecture's conclusions: low unsprung mass, "
        "soft springs for comfort, medium damping (ζ ≈ 0.2–0.4).</div>"
    )


def draw_ride(gui: Gui, answer: Answer) -> None:
    """The seat's third-octave band r.m.s. against the Janeway and ISO 2631 limits."""
    r = answer.report
    rr, jw, iso = r.random_response, r.janeway, r.iso2631
    if rr is None or jw is None or iso is None:
        return
    # The API gives the limits at the band centres 1-50 Hz, the same floats as the random
    # response's bands; only the bands that the response covers are drawn.
    t = rr.third_octave
    band = {
        round(c, 9): (n, v)
        for c, n, v in zip(t.centre_hz, t.nominal_centre_hz, t.rms_m_s2, strict=True)
    }
    keep = [i for i, c in enumerate(jw.frequency_hz) if round(c, 9) in band]
    centres = [jw.frequency_hz[i] for i in keep]
    nominal = [band[round(c, 9)][0] for c in centres]
    seat = [band[round(c, 9)][1] for c in centres]
    janeway = [jw.max_acceleration_rms_m_s2[i] for i in keep]
    comfort = [iso.reduced_comfort_m_s2[i] for i in keep]
    fdp = [iso.fatigue_decreased_proficiency_m_s2[i] for i in keep]
    gui.charts["ride"].update(centres, [seat, janeway, comfort, fdp])
    gui.ride_note_html.content = ro.ride_note_html(
        exceedances(seat, comfort, nominal), exceedances(seat, janeway, nominal)
    )


def draw_comfort(gui: Gui, answer: Answer) -> None:
    """The comfort verdict, absorbed power, ride-limiting speed and road holding."""
    refused = answer.refusal("random_response", "limits")
    if refused:
        note = ro.comfort_rejected_html(sorted({x.message for x in refused}))
        gui.comfort_html.content = note
        gui.ride_note_html.content = note
        return
    rr = answer.report.random_response
    if rr is None:
        return
    s = answer.setup
    gui.comfort_html.content = ro.comfort_html(
        rr, rq.psd_label(s), s.speed_m_s, answer.report.ride_limiting_speed
    )


def draw_tires(gui: Gui, answer: Answer) -> None:
    """The tire table: forces at the speed and each axle's critical speeds."""
    refused = answer.refusal("tires")
    if refused:
        gui.tire_html.content = ro.comfort_rejected_html(sorted({x.message for x in refused}))
        return
    front, rear = answer.report.front_tire, answer.report.rear_tire
    if front is None or rear is None:
        return
    gui.tire_html.content = ro.tire_html([("front", front), ("rear", rear)], answer.setup.speed_m_s)


def draw_full_car(gui: Gui, answer: Answer) -> None:
    """The full car's in-phase and anti-phase curves and its figures per corner on two random
    tracks (Full car tab); a hint with the half car."""
    r = answer.report
    if answer.setup.model != "full":
        gui.full_random_html.content = FULL_CAR_HINT_HTML
        return
    inp, anti = r.full_car_in_phase, r.full_car_anti_phase
    if inp is not None and anti is not None:
        marks, label = _marker(answer)
        gui.charts["full_seat"].update(
            inp.frequency_hz,
            [inp.seat_acceleration_m_s2_per_m, anti.seat_acceleration_m_s2_per_m],
            [marks],
            marker_labels=[label],
        )
        gui.charts["full_load"].update(
            inp.frequency_hz,
            [
                np.asarray(getattr(curves, f"{axle}_left_dynamic_tire_load_n_per_m")) / 1000.0
                for axle in ("front", "rear")
                for curves in (inp, anti)
            ],
            [marks],
            marker_labels=[label],
        )
    refused = answer.refusal("full_car_random_response")
    if refused:
        gui.full_random_html.content = ro.comfort_rejected_html(
            sorted({x.message for x in refused})
        )
        return
    rr = r.full_car_random_response
    if rr is None:  # asked for once the sliders rest
        gui.full_random_html.content = ro.waiting_html("Computing the random response…")
    else:
        s = answer.setup
        gui.full_random_html.content = ro.full_car_random_html(
            rr, rq.psd_label(s), su.COHERENCE_LABELS[s.full.coherence], s.speed_m_s
        )


def lift_off_starts(time_s: Sequence[float], lift_off: Sequence[bool]) -> list[float]:
    """The sample times at which each lift-off of a tire begins."""
    return [
        time_s[i] for i in range(len(lift_off)) if lift_off[i] and (i == 0 or not lift_off[i - 1])
    ]


def draw_time(gui: Gui, answer: Answer) -> None:
    """The time response that the animation plays, and the run's extremes."""
    full = answer.report.full_car_simulation
    if answer.setup.model == "full" and full is not None:
        _draw_full_time(gui, answer, full)
        return
    sim = answer.report.simulation
    if sim is None:
        return
    starts = lift_off_starts(sim.time_s, sim.front_lift_off)  # (the first: the API's exact time)
    if sim.front_lift_off_time_s is not None and starts:
        starts[0] = sim.front_lift_off_time_s
    gui.charts["time"].update(
        sim.time_s,
        [
            1000.0 * np.asarray(sim.road_front_m),
            1000.0 * np.asarray(sim.bounce_m),
            1000.0 * np.asarray(sim.front_wheel_m),
            1000.0 * np.asarray(sim.rear_wheel_m),
        ],
        [starts],
        x_range=(0.0, sim.time_s[-1]),
        curve_labels=list(TIME_LABELS),
        marker_labels=[
            f"front tire leaves the ground at {sim.front_lift_off_time_s:.3f} s"
            if sim.front_lift_off_time_s is not None
            else "no front lift-off"
        ],
    )
    gui.time_html.content = ro.extremes_html(sim)


def _draw_full_time(gui: Gui, answer: Answer, sim: Any) -> None:
    """The full car's run (a ``FullCarSimulationResponse``): the road under the front wheels
    of its track, the bounce, the roll as the motion of a side at half the front track, and
    the front wheels."""
    tracks = sim.tracks
    lift = sorted(
        t
        for c in ("front_left", "front_right")
        for t in lift_off_starts(sim.time_s, getattr(sim, f"{c}_lift_off"))
    )
    half_track = 0.5 * answer.setup.full.front_track_m
    road = "both tracks" if tracks == "both" else f"{tracks} wheels"
    gui.charts["time"].update(
        sim.time_s,
        [
            1000.0 * np.asarray(sim.road_front_m),
            1000.0 * np.asarray(sim.bounce_m),
            1000.0 * half_track * np.asarray(sim.roll_rad),
            1000.0 * np.asarray(sim.front_left_wheel_m),
        ],
        [lift],
        x_range=(0.0, sim.time_s[-1]),
        curve_labels=[
            f"road under the front ({road})",
            "body bounce (CG)",
            f"roll × t_f/2 (left side, {half_track:.2f} m)",
            "front left wheel",
        ],
        marker_labels=["a front tire leaves the ground" if lift else "no front lift-off"],
    )
    gui.time_html.content = ro.full_extremes_html(sim)


def draw_speed_line(gui: Gui, setup: su.Setup, answer: Answer | None) -> None:
    """The line under the speed slider; the excited frequency once the API has said it for
    this road and speed (``answer``: the last one drawn)."""
    known = answer is not None and rq.same_excitation(answer.setup, setup)
    gui.speed_html.content = ro.speed_html(
        setup.speed_m_s,
        setup.wheelbase_m,
        excitation_hz(answer) if known else None,
        random=setup.road_kind == "random",
        known=known,
    )


def draw_class_line(gui: Gui, classes: list[Iso8608ClassOut], setup: su.Setup) -> None:
    """The chosen ISO 8608 class's Gd(n0) and bounds, from the API."""
    gui.class_html.content = ro.road_class_html(classes, setup.iso8608.road_class)


@dataclass(frozen=True)
class Panel:
    """A panel: what draws it, and the report sections it shows."""

    draw: Callable[[Gui, Answer], None]
    sections: frozenset[ReportSection]


PANELS: tuple[Panel, ...] = (
    Panel(
        draw_readouts,
        frozenset({"quarter_cars", "pitch_bounce", "half_car_modes", "full_car_modes"}),
    ),
    # The curves' markers are the simulation's excitation frequency.
    Panel(draw_frequency, frozenset({"quarter_cars", "simulation"})),
    Panel(draw_wheelbase, frozenset({"wheelbase_filter", "half_car_response", "simulation"})),
    Panel(draw_study, frozenset({"parameter_study", "simulation"})),
    Panel(draw_ride, frozenset({"random_response", "limits"})),
    Panel(draw_comfort, frozenset({"random_response", "limits", "ride_limit"})),
    Panel(draw_tires, frozenset({"tires"})),
    Panel(draw_time, frozenset({"simulation", "full_car_simulation"})),
    Panel(
        draw_full_car,
        frozenset({"full_car_response", "full_car_random_response", "simulation"}),
    ),
)


def draw(gui: Gui, answer: Answer) -> None:
    """Redraw every panel whose sections ``answer`` changed."""
    for panel in PANELS:
        if panel.sections & answer.changed:
            panel.draw(gui, answer)
