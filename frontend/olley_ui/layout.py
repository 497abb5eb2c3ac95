"""The dashboard's widgets: :func:`make_gui` builds one tab's GUI and returns its handles.

Layout only: no callbacks (the session wires them), no requests, no drawing of answers (the
views do). :func:`show_setup` shows a setup on the widgets (after a preset or a share link)
and :func:`show_road_widgets` shows the widgets that the chosen road, PSD and tire source use.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Final

import viser
from olley_shared.schemas.report import STUDY_FACTORS

from olley_ui import lecture_tab, share_link
from olley_ui import readouts as ro
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import sliders as sl
from olley_ui.explore import panel as explore_panel
from olley_ui.plots import (
    BOUNCE_ONLY_COLOR,
    EXCITATION_COLOR,
    FAMILY_COLORS,
    FRONT_COLOR,
    PITCH_ONLY_COLOR,
    REAR_COLOR,
    Chart,
    Curve,
    Marker,
    PlotSpec,
)
from olley_ui.scene import RenderMode

PLAYBACK_SPEEDS: Final[dict[str, float]] = {
    "1× (real time)": 1.0,
    "0.5×": 0.5,
    "0.25×": 0.25,
    "0.1×": 0.1,
}
CURVE_KINDS: Final[dict[str, str]] = {
    "Body transmissibility |Z1/Z0|": "body_transmissibility",
    "Wheel transmissibility |Z2/Z0|": "wheel_transmissibility",
    "Suspension travel |Z1−Z2|/|Z0|": "suspension_travel_m_per_m",
    "Dynamic tire load [kN/m]": "dynamic_tire_load_n_per_m",
}
CLASS_LABELS: Final[dict[str, str]] = {
    "A": "A · very good",
    "B": "B · good",
    "C": "C · average",
    "D": "D · poor",
    "E": "E · very poor",
    "F": "F",
    "G": "G",
    "H": "H · roughest",
}
"""ISO 8608 classes in the picker (the usual words for A-E)."""
PSD_LABELS: Final[dict[str, str]] = {
    "iso8608": "ISO 8608 class",
    "power_law": "Power law G·(n/n0)^-w",
}
TIRE_SOURCE_LABELS: Final[dict[str, str]] = {
    "free_runout": "Free runout: 0.7 × runout × rate",
    "loaded_runout": "Loaded runout: runout × rate",
    "force": "Force given directly",
}
CHOICE_LABELS: Final[dict[str, dict[str, str]]] = {
    "model": {str(k): v for k, v in su.MODEL_LABELS.items()},
    "full.tracks": {str(k): v for k, v in su.TRACK_LABELS.items()},
    "full.coherence": {str(k): v for k, v in su.COHERENCE_LABELS.items()},
    "road_kind": {str(k): v for k, v in su.ROAD_LABELS.items()},
    "psd_kind": PSD_LABELS,
    "iso8608.road_class": CLASS_LABELS,
    "study_parameter": {str(k): v for k, v in su.STUDY_LABELS.items()},
    "tire_force_source": TIRE_SOURCE_LABELS,
}
"""The label of each value of each choice (dropdown), by the choice's path in the setup."""
JANEWAY_COLOR = "#9333ea"
ISO_COMFORT_COLOR = "#ea580c"
ISO_FDP_COLOR = "#b91c1c"
LEFT_WIDTH_PX = 330
RIGHT_WIDTH_PX = 500
READOUTS_WIDTH_PX = 590
PLOT_HEIGHT_PX = 320
STUDY_HINT_HTML = (
    f'<div style="{ro.FONT}font-size:12px;color:#6b7280">Pick a parameter to '
    "draw the lecture's family of curves.</div>"
)


TIME_LABELS: Final[tuple[str, ...]] = (
    "road under front wheel",
    "body bounce (CG)",
    "front wheel",
    "rear wheel",
)
"""The Time chart's curves with the half car (the full car relabels them)."""
FULL_CAR_HINT_HTML = (
    f'<div style="{ro.FONT}font-size:12px;color:#6b7280">Choose the full car (Vehicle tab, '
    "Model) to see its roll: the in-phase and anti-phase responses, and the figures of each "
    "corner on two random tracks.</div>"
)


def choice_value(path: str, label: str) -> str:
    """The value of the choice at ``path`` that the dropdown shows as ``label``."""
    return next(k for k, v in CHOICE_LABELS[path].items() if v == label)


def _note(text: str, colour: str = "#6b7280") -> str:
    return f'<div style="{ro.FONT}font-size:11.5px;color:{colour};padding:2px">{text}</div>'


@dataclass
class Gui:
    """The handles of one tab's widgets."""

    status_html: Any
    preset_dropdown: Any
    preset_html: Any
    sliders: dict[str, Any]
    """By the path of the setup field each drives."""
    choices: dict[str, Any]
    """The dropdowns, by the path of the setup choice each sets."""
    speed_html: Any
    class_html: Any
    random_button: Any
    playback_dropdown: Any
    pause_checkbox: Any
    motion_slider: Any
    light_checkbox: Any
    share_button: Any
    share_text: Any
    readouts_html: Any
    charts: dict[str, Chart]
    ride_note_html: Any
    comfort_html: Any
    tire_html: Any
    study_curve_dropdown: Any
    study_html: Any
    time_html: Any
    explore: explore_panel.ExploreGui
    """The Explore tab's widgets (the design sweep)."""
    full_folder: Any = None
    """The full car's sliders (shown with the full car only)."""
    full_note_html: Any = None
    """Says, with the full car, where the roll frequency comes from."""
    lecture: lecture_tab.LectureGui | None = None
    """The Lecture tab's widgets (the tour, Your turn, presenter mode)."""
    full_random_html: Any = None
    """The Full car tab's figures per corner on two random tracks (or a hint: choose it)."""


_EXCITATION = Marker("road excitation", EXCITATION_COLOR, dash=(6, 4))
"""The road's excitation frequency, marked on every frequency chart."""


def _transmissibility_specs() -> dict[str, tuple[str, PlotSpec, int]]:
    """The Comfort and Road holding tabs: each axle's quarter car, front and rear."""
    fr = (Curve("front", FRONT_COLOR), Curve("rear", REAR_COLOR))
    h = PLOT_HEIGHT_PX
    return {
        "body": (
            "Comfort",
            PlotSpec(
                "Body transmissibility (quarter car of each axle)",
                "|Z1/Z0| [m/m]",
                curves=fr,
                markers=(_EXCITATION,),
            ),
            h,
        ),
        "wheel": (
            "Comfort",
            PlotSpec("Wheel transmissibility", "|Z2/Z0| [m/m]", curves=fr, markers=(_EXCITATION,)),
            h,
        ),
        "travel": (
            "Road holding",
            PlotSpec("Suspension travel", "|Z1−Z2|/|Z0| [m/m]", curves=fr, markers=(_EXCITATION,)),
            h,
        ),
        "load": (
            "Road holding",
            PlotSpec(
                "Dynamic tire load per axle (both tires)",
                "load per road [kN/m]",
                curves=fr,
                markers=(_EXCITATION,),
            ),
            h,
        ),
    }


def _wheelbase_specs() -> dict[str, tuple[str, PlotSpec, int]]:
    """The Wheelbase tab: the wheelbase filter and the half car at the current speed."""
    h = PLOT_HEIGHT_PX
    return {
        "wheelbase": (
            "Wheelbase",
            PlotSpec(
                "Wheelbase filtering at the current speed",
                "gain [-]",
                log_y=False,
                y_range=(0.0, 1.05),
                curves=(
                    Curve("bounce gain |cos(πL/λ)|", BOUNCE_ONLY_COLOR),
                    Curve("pitch gain |sin(πL/λ)|", PITCH_ONLY_COLOR),
                ),
                markers=(
                    Marker("bounce only (λ = L/k)", BOUNCE_ONLY_COLOR, dash=(2, 3)),
                    Marker("pitch only (λ = 2L/(2k+1))", PITCH_ONLY_COLOR, dash=(2, 3)),
                    _EXCITATION,
                ),
            ),
            h,
        ),
        "halfcar": (
            "Wheelbase",
            PlotSpec(
                "Half car at the current speed (rear input delayed by L/V)",
                "per metre of road",
                curves=(
                    Curve("bounce |Z/Z0| [m/m]", BOUNCE_ONLY_COLOR),
                    Curve("pitch |Θ/Z0| [rad/m]", PITCH_ONLY_COLOR),
                ),
                markers=(_EXCITATION,),
            ),
            h,
        ),
    }


def _ride_specs() -> dict[str, tuple[str, PlotSpec, int]]:
    """The Road & comfort tab: the seat's third-octave bands against the comfort limits."""
    h = PLOT_HEIGHT_PX
    return {
        "ride": (
            "Road & comfort",
            PlotSpec(
                "Seat acceleration per third-octave band vs limits (r.m.s., 1–50 Hz)",
                "r.m.s. acceleration [m/s²]",
                curves=(
                    Curve("seat, r.m.s. in the band", FRONT_COLOR, width=2.5),
                    Curve("Janeway (SAE J6a) amplitude/√2", JANEWAY_COLOR, dash=(6, 3)),
                    Curve(
                        f"ISO 2631 reduced comfort, {rq.ISO2631_EXPOSURE_H:g} h",
                        ISO_COMFORT_COLOR,
                    ),
                    Curve(
                        f"ISO 2631 fatigue-decreased proficiency, {rq.ISO2631_EXPOSURE_H:g} h",
                        ISO_FDP_COLOR,
                        width=1.5,
                        dash=(3, 3),
                    ),
                ),
            ),
            h,
        ),
    }


def _study_specs() -> dict[str, tuple[str, PlotSpec, int]]:
    """The Study tab: the lecture's family of curves of one parameter."""
    h = PLOT_HEIGHT_PX
    return {
        "study": (
            "Study",
            PlotSpec(
                "Parameter study (quarter car of the front axle)",
                "per metre of road",
                curves=tuple(
                    Curve(f"{k:g}×", FAMILY_COLORS[i], width=3.0 if k == 1.0 else 1.6)
                    for i, k in enumerate(STUDY_FACTORS)
                ),
                markers=(_EXCITATION,),
            ),
            h + 40,
        ),
    }


def _full_car_specs() -> dict[str, tuple[str, PlotSpec, int]]:
    """The Full car tab: the in-phase and anti-phase responses of the full car."""
    h = PLOT_HEIGHT_PX
    return {
        "full_seat": (
            "Full car",
            PlotSpec(
                "Driver's seat acceleration per metre of road (full car)",
                "(m/s²)/m",
                curves=(
                    Curve("in-phase roads: bounce and pitch", BOUNCE_ONLY_COLOR),
                    Curve("anti-phase roads: roll", PITCH_ONLY_COLOR),
                ),
                markers=(_EXCITATION,),
            ),
            h - 40,
        ),
        "full_load": (
            "Full car",
            PlotSpec(
                "Dynamic tire load of one wheel per metre of road (full car)",
                "load per road [kN/m]",
                curves=(
                    Curve("front, in-phase", FRONT_COLOR),
                    Curve("front, anti-phase", FRONT_COLOR, dash=(5, 3)),
                    Curve("rear, in-phase", REAR_COLOR),
                    Curve("rear, anti-phase", REAR_COLOR, dash=(5, 3)),
                ),
                markers=(_EXCITATION,),
            ),
            h - 40,
        ),
    }


def _time_specs() -> dict[str, tuple[str, PlotSpec, int]]:
    """The Time tab: the simulation the animation plays."""
    h = PLOT_HEIGHT_PX
    return {
        "time": (
            "Time",
            PlotSpec(
                "What the animation plays: the API's simulation (true scale)",
                "displacement [mm]",
                log_y=False,
                log_x=False,
                x_label="time [s]",
                curves=(
                    Curve(TIME_LABELS[0], "#6b7280", width=1.5, dash=(4, 3)),
                    Curve(TIME_LABELS[1], BOUNCE_ONLY_COLOR),
                    Curve(TIME_LABELS[2], FRONT_COLOR, width=1.5),
                    Curve(TIME_LABELS[3], REAR_COLOR, width=1.5),
                ),
                markers=(Marker("front lift-off", "#111827", dash=(3, 3)),),
            ),
            h + 60,
        ),
    }


def _chart_specs() -> dict[str, tuple[str, PlotSpec, int]]:
    """Every chart: its tab, its spec and its height [px], in the order of the tabs."""
    return {
        **_transmissibility_specs(),
        **_wheelbase_specs(),
        **_ride_specs(),
        **_study_specs(),
        **_full_car_specs(),
        **_time_specs(),
    }


@dataclass
class _Widgets:
    """One tab's GUI as the panel builders fill it: the sliders and dropdowns by the path of the
    setup field each drives, showing ``setup``."""

    gui: Any
    setup: su.Setup
    sliders: dict[str, Any] = field(default_factory=dict)
    choices: dict[str, Any] = field(default_factory=dict)

    def slider(self, path: str) -> None:
        """Add the slider of the setup field at ``path``."""
        spec = sl.SLIDER_BY_PATH[path]
        value = spec.to_display(su.get_value(self.setup, path))
        self.sliders[path] = self.gui.add_slider(
            spec.gui_label, spec.minimum, spec.maximum, spec.step, value, hint=spec.hint
        )

    def choice(self, path: str, label: str, hint: str | None = None) -> None:
        """Add the dropdown of the setup choice at ``path``."""
        labels = CHOICE_LABELS[path]
        allowed = su.CHOICES[path]
        self.choices[path] = self.gui.add_dropdown(
            label,
            [labels[k] for k in allowed],
            initial_value=labels[su.get_value(self.setup, path)],
            hint=hint,
        )


def _configure_page(gui: Any) -> None:
    """The theme, the title and the control panel docked on the left."""
    gui.configure_theme(
        control_width="large",
        show_logo=False,
        show_share_button=False,
        brand_color=(47, 104, 168),
    )
    gui.set_panel_label("Olley · ride & road holding")
    main = gui.main_panel
    main.dock_left()
    main.set_width(LEFT_WIDTH_PX)


def _vehicle_tab(w: _Widgets) -> dict[str, Any]:
    """The Vehicle tab: the preset, the model, the body, the full car's extras, both axles."""
    gui = w.gui
    preset_dropdown = gui.add_dropdown(
        "Preset",
        ["(loading presets…)"],
        initial_value="(loading presets…)",
        hint="Fills every slider with a named vehicle from GET /api/v1/presets.",
    )
    preset_html = gui.add_html("")
    w.choice(
        "model",
        "Model",
        "Half car: the side view (bounce and pitch). Full car: 7 dof with roll, its wheels "
        "each half an axle of the half car, plus the tracks, roll inertia and anti-roll bars.",
    )
    with gui.add_folder("Body"):
        for name in (
            "sprung_mass_kg",
            "pitch_radius_of_gyration_m",
            "front_axle_to_cg_m",
            "rear_axle_to_cg_m",
        ):
            w.slider(f"vehicle.{name}")
        w.slider("roll_frequency_hz")
        full_note_html = gui.add_html(
            _note("Full car: the roll frequency of Olley's rule 4 is the computed one (readouts).")
        )
    full_folder = gui.add_folder("Full car (roll)")
    with full_folder:
        for path in sl.FULL_CAR_SLIDERS:
            w.slider(path)
    for axle in ("front", "rear"):
        with gui.add_folder(f"{axle.capitalize()} axle (both wheels)"):
            for name in (
                "spring_rate_n_per_m",
                "damping_n_s_per_m",
                "unsprung_mass_kg",
                "tire_rate_n_per_m",
            ):
                w.slider(f"vehicle.{axle}.{name}")
    return {
        "preset_dropdown": preset_dropdown,
        "preset_html": preset_html,
        "full_note_html": full_note_html,
        "full_folder": full_folder,
    }


def _road_tab(w: _Widgets) -> dict[str, Any]:
    """The Road tab: the road, its tracks, the speed, each road's sliders and the road PSD."""
    gui = w.gui
    w.choice("road_kind", "Road")
    w.choice(
        "full.tracks",
        "Road under",
        "Full car: the road under both tracks, or the left or right wheels only (the "
        "other track flat): a one-sided bump rolls the body.",
    )
    w.slider("speed_m_s")
    speed_html = gui.add_html("")
    for paths in sl.ROAD_SLIDERS.values():
        for path in paths:
            w.slider(path)
    gui.add_html(
        _note(
            "The car drives over the road again and again. Bumps, potholes and steps "
            f"start {su.BUMP_START_M:g} m ahead of the front wheel."
        )
    )
    with gui.add_folder("Road roughness (PSD)"):
        w.choice(
            "psd_kind",
            "Road PSD",
            "The road of the random response (Road & comfort plots) and of the random "
            "road of the animation.",
        )
        w.choice(
            "iso8608.road_class",
            "ISO 8608 class",
            "Gd(n0 = 0.1 cycle/m) = 16·4^k × 10⁻⁶ m³ for A..H (k = 0..7), w = 2.",
        )
        class_html = gui.add_html("")
        w.choice(
            "full.coherence",
            "Left / right",
            "Full car: how its two random tracks relate (its random response): the same "
            "road, unrelated roads of the same PSD, or the two tracks of an isotropic "
            "surface (Dodds & Robson 1973: ISO 8608 classes only).",
        )
        w.slider("power_law.g_m3")
        w.slider("power_law.p1")
        random_button = gui.add_button("Drive on this random road", icon=viser.Icon.ROAD)
    return {
        "speed_html": speed_html,
        "class_html": class_html,
        "random_button": random_button,
    }


def _tires_tab(w: _Widgets) -> None:
    """The Tires tab: one wheel's imbalance and radial force variation."""
    gui = w.gui
    gui.add_html(
        _note(
            "One wheel's non-uniformities: imbalance and radial force variation. The table "
            "is in the plots panel, Road &amp; comfort tab.",
            "#4b5563",
        )
    )
    w.slider("tire.rolling_radius_m")
    w.slider("tire.imbalance_kg_m")
    w.choice("tire_force_source", "First harmonic")
    w.slider("tire.radial_runout_m")
    w.slider("tire.tire_rate_n_per_m")
    w.slider("tire_first_harmonic_force_n")


def _view_tab(gui: Any, render_mode: RenderMode, motion_scale: float) -> dict[str, Any]:
    """The View tab: playback, the drawing-only motion scale, rendering and the share link."""
    playback_dropdown = gui.add_dropdown(
        "Playback speed",
        list(PLAYBACK_SPEEDS),
        initial_value=next(iter(PLAYBACK_SPEEDS)),
        hint="Slow motion: the animation plays the simulation slower than real time.",
    )
    pause_checkbox = gui.add_checkbox("Pause", False)
    motion_slider = gui.add_slider(
        "Motion scale (drawing only) [×]",
        share_link.MOTION_SCALE_RANGE[0],
        share_link.MOTION_SCALE_RANGE[1],
        0.5,
        motion_scale,
        hint="Magnifies every vertical motion in the 3D view only; every number and "
        "curve stays true. 1× draws the true motion.",
    )
    light_checkbox = gui.add_checkbox(
        "Light rendering",
        render_mode == "light",
        hint="No environment lighting and no shadows: much faster on computers "
        "without a graphics card.",
    )
    gui.add_divider()
    share_button = gui.add_button("Share this setup", icon=viser.Icon.LINK)
    share_text = gui.add_text("Link", "", hint="Opens this exact setup.")
    gui.add_html(
        _note(
            "The link encodes every slider in its query string; opening it on the same "
            "dashboard restores the setup in a new tab."
        )
    )
    return {
        "playback_dropdown": playback_dropdown,
        "pause_checkbox": pause_checkbox,
        "motion_slider": motion_slider,
        "light_checkbox": light_checkbox,
        "share_button": share_button,
        "share_text": share_text,
    }


def _readouts_panel(gui: Any) -> Any:
    """The floating Readouts panel; returns its HTML."""
    readouts = gui.add_panel()
    with readouts.add_tab("Readouts", viser.Icon.GAUGE):
        readouts_html = gui.add_html(ro.waiting_html())
    readouts.float(x=10, y=10, width=READOUTS_WIDTH_PX)
    return readouts_html


PLOT_TAB_ICONS: Final[dict[str, str]] = {
    "Comfort": viser.Icon.ARMCHAIR,
    "Road holding": viser.Icon.STEERING_WHEEL,
    "Wheelbase": viser.Icon.ARROWS_HORIZONTAL,
    "Road & comfort": viser.Icon.ARMCHAIR_2,
    "Study": viser.Icon.CHART_LINE,
    "Full car": viser.Icon.CAR_CRASH,
    "Time": viser.Icon.WAVE_SINE,
    "Explore": viser.Icon.CHART_DOTS,
}
"""The plot panel's tabs, in order, with their icons."""


def _study_pickers(w: _Widgets) -> Any:
    """Above the Study tab's chart: the parameter to vary and the curve; returns the curve's."""
    w.choice(
        "study_parameter",
        "Vary",
        "The lecture's parameter study on the front axle: ½×, ¾×, 1×, 1.5×, 2×.",
    )
    return w.gui.add_dropdown("Curve", list(CURVE_KINDS), initial_value=next(iter(CURVE_KINDS)))


def _below_charts(gui: Any, tab: str) -> dict[str, Any]:
    """The widgets under a plot tab's charts, by their field of :class:`Gui`."""
    if tab == "Road & comfort":
        out = {
            "ride_note_html": gui.add_html(ro.ride_note_html([], [])),
            "comfort_html": gui.add_html(ro.waiting_html()),
        }
        with gui.add_folder("Tire critical speeds", expand_by_default=True):
            out["tire_html"] = gui.add_html(ro.waiting_html())
        return out
    if tab == "Study":
        return {"study_html": gui.add_html(STUDY_HINT_HTML)}
    if tab == "Time":
        return {"time_html": gui.add_html("")}
    if tab == "Full car":
        return {"full_random_html": gui.add_html(FULL_CAR_HINT_HTML)}
    return {}


def _plot_tabs(w: _Widgets, plots: Any) -> tuple[dict[str, Chart], dict[str, Any]]:
    """The plot panel's tabs: their charts by key, and the other widgets by their field of
    :class:`Gui` (the Explore tab's as ``explore``)."""
    specs = _chart_specs()
    charts: dict[str, Chart] = {}
    widgets: dict[str, Any] = {}
    for tab, icon in PLOT_TAB_ICONS.items():
        with plots.add_tab(tab, icon) as tab_handle:
            if tab == "Explore":
                widgets["explore"] = explore_panel.make_explore_gui(
                    w.gui, tab_handle, w.setup, CLASS_LABELS
                )
                continue
            if tab == "Study":
                widgets["study_curve_dropdown"] = _study_pickers(w)
            for key, (chart_tab, spec, height) in specs.items():
                if chart_tab == tab:
                    charts[key] = Chart(w.gui, spec, height=height)
            widgets.update(_below_charts(w.gui, tab))
    return charts, widgets


def make_gui(
    client: viser.ClientHandle, setup: su.Setup, render_mode: RenderMode, motion_scale: float
) -> Gui:
    """Build one tab's GUI for ``setup`` and return its handles."""
    gui = client.gui
    _configure_page(gui)
    w = _Widgets(gui, setup)
    status_html = gui.add_html(ro.status_html("connecting", "Connecting to the API…"))
    gui.add_html(ro.PAGE_STYLE_HTML)
    tabs = gui.add_tab_group()
    with tabs.add_tab("Vehicle", viser.Icon.CAR):
        vehicle = _vehicle_tab(w)
    with tabs.add_tab("Road", viser.Icon.ROAD):
        road = _road_tab(w)
    with tabs.add_tab("Tires", viser.Icon.CIRCLE):
        _tires_tab(w)
    with tabs.add_tab("View", viser.Icon.EYE):
        view = _view_tab(gui, render_mode, motion_scale)
    with tabs.add_tab("Lecture", viser.Icon.SCHOOL):
        lecture_gui = lecture_tab.make_lecture_gui(gui)

    plots = gui.add_panel()
    plots.dock_right()
    plots.set_width(RIGHT_WIDTH_PX)
    readouts_html = _readouts_panel(gui)
    charts, plot_widgets = _plot_tabs(w, plots)
    handles = Gui(
        status_html=status_html,
        sliders=w.sliders,
        choices=w.choices,
        readouts_html=readouts_html,
        charts=charts,
        lecture=lecture_gui,
        **vehicle,
        **road,
        **view,
        **plot_widgets,
    )
    show_road_widgets(handles, setup)
    return handles


def show_road_widgets(gui: Gui, setup: su.Setup) -> None:
    """Show the sliders and pickers that the chosen road, road PSD and tire source use."""
    for kind, paths in sl.ROAD_SLIDERS.items():
        for path in paths:
            gui.sliders[path].visible = kind == setup.road_kind
    power_law = setup.psd_kind == "power_law"
    gui.choices["iso8608.road_class"].visible = not power_law
    gui.class_html.visible = not power_law
    gui.sliders["power_law.g_m3"].visible = power_law
    gui.sliders["power_law.p1"].visible = power_law
    gui.random_button.visible = setup.road_kind != "random"
    runout = setup.tire_force_source != "force"
    gui.sliders["tire.radial_runout_m"].visible = runout
    gui.sliders["tire.tire_rate_n_per_m"].visible = runout
    gui.sliders["tire_first_harmonic_force_n"].visible = not runout
    full = setup.model == "full"
    gui.sliders["roll_frequency_hz"].visible = not full
    gui.choices["full.tracks"].visible = full and setup.road_kind != "random"
    gui.choices["full.coherence"].visible = full
    if gui.full_folder is not None:
        gui.full_folder.visible = full
        gui.full_note_html.visible = full


def show_setup(gui: Gui, setup: su.Setup) -> None:
    """Show ``setup`` on every slider and picker (widening a range when a value lies outside)."""
    for path, handle in gui.sliders.items():
        spec = sl.SLIDER_BY_PATH[path]
        shown = su.get_value(setup, path) / spec.display_factor
        if shown > handle.max:
            handle.max = float(f"{shown * 1.2:.3g}")
        if shown < handle.min:
            handle.min = float(f"{shown / 1.2:.3g}")
        handle.value = float(f"{round(shown / spec.step) * spec.step:.10g}")
    for path, dropdown in gui.choices.items():
        dropdown.value = CHOICE_LABELS[path][su.get_value(setup, path)]
    show_road_widgets(gui, setup)
