"""The Explore tab's widgets and the words they show.

:func:`make_explore_gui` lays out the tab (the sweep's inputs, the Run button and its status
line, the chart, its legend, the Pareto-design picker and the Apply buttons) and returns their
handles (:class:`ExploreGui`); :func:`read_inputs` reads the sweep's inputs back. The ``*_html``
functions write the status line, the legend and the picked design in words.
"""

from __future__ import annotations

import html
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import viser
from olley_shared.vocabulary import ROAD_CLASSES

from olley_ui import readouts as ro
from olley_ui import setup as su
from olley_ui import sliders as sl
from olley_ui.explore.carpet import (
    CHART_HEIGHT_PX,
    CURRENT_COLOR,
    FRONT_COLOR,
    GREY,
    OPTIMUM_COLOR,
    OPTIMUM_EDGE,
    RAMPS,
    SELECTED_COLOR,
    Carpet,
    Design,
)
from olley_ui.explore.inputs import (
    DEFAULT_TRAVEL_LIMIT_MM,
    MAX_VALUES,
    MIN_VALUES,
    PARAMETER_LABELS,
    TRAVEL_LIMIT_MAX_MM,
    Axis,
    SweepInputs,
    default_inputs,
    fmt_value,
    parameter_label,
    unit,
)

# --- Words ------------------------------------------------------------------------------------

NOTE_STYLE = f"{ro.FONT}font-size:12px;color:#374151;line-height:1.4;padding:2px"
INTRO_HTML = (
    f'<div style="{NOTE_STYLE}">Sweep two of the car\'s parameters on a random road. Lower is '
    "better on both axes; the Pareto front holds the designs that no other beats on both.</div>"
)


def status_html(state: str, text: str, detail: str = "") -> str:
    """The line under the Run button; ``state`` is idle, running, done, stale or error."""
    colour = {"error": "#b91c1c", "stale": "#b45309"}.get(state, "#374151")
    extra = f'<div style="color:#6b7280">{detail}</div>' if detail else ""
    return (
        f'<div id="olley-explore-status" data-state="{state}" style="{NOTE_STYLE};'
        f'color:{colour}">{text}{extra}</div>'
    )


def _swatch(css: str, *, dot: bool = False) -> str:
    shape = "width:10px;height:10px;border-radius:50%;" if dot else "width:20px;height:3px;"
    return (
        f'<span style="display:inline-block;{shape}{css};vertical-align:middle;'
        'margin-right:4px"></span>'
    )


def legend_html(carpet: Carpet) -> str:
    """The carpet's legend: the two families of lines with their ranges, and the markers."""
    items = []
    for family, path in enumerate(carpet.paths):
        values = sorted({ln.value for ln in carpet.lines if ln.family == family})
        light, dark = RAMPS[family]
        items.append(
            _swatch(f"background:linear-gradient(90deg,{light},{dark})")
            + f"{html.escape(parameter_label(path))} = {fmt_value(path, values[0])} … "
            f"{fmt_value(path, values[-1])} (light → dark)"
        )
    limit = carpet.inputs.travel_limit_m
    if limit is not None:
        items.append(_swatch(f"background:{GREY}") + f"travel &gt; {1000 * limit:.3g} mm")
    items.append(_swatch(f"background:{FRONT_COLOR}") + "Pareto front")
    items.append(
        _swatch(f"background:{OPTIMUM_COLOR};border:2px solid {OPTIMUM_EDGE}", dot=True) + "optimum"
    )
    items.append(_swatch(f"border:2px solid {CURRENT_COLOR}", dot=True) + "current")
    items.append(_swatch(f"border:2px solid {SELECTED_COLOR}", dot=True) + "picked")
    body = "".join(f'<span style="white-space:nowrap">{i}</span>' for i in items)
    return (
        f'<div id="olley-explore-legend" style="{ro.FONT}font-size:11.5px;color:#374151;'
        f'display:flex;flex-wrap:wrap;gap:3px 14px;padding:0 2px 4px">{body}</div>'
    )


def fmt_design(carpet: Carpet, d: Design) -> str:
    """A design's parameters and figures in words."""
    values = ", ".join(
        f"{html.escape(parameter_label(p).lower())} <b>{fmt_value(p, d.values[p])}</b>"
        for p in carpet.paths
    )
    return (
        f"{values} → a_w <b>{d.comfort:.3f}</b> m/s², load ratio <b>{d.road_holding:.3f}</b>, "
        f"travel {1000 * d.travel_m:.1f} mm r.m.s."
    )


def summary_text(carpet: Carpet) -> tuple[str, str]:
    """The status line of a drawn carpet and its detail."""
    n = len(carpet.designs)
    limit = carpet.inputs.travel_limit_m
    within = (
        f" · <b>{carpet.feasible_count}</b> within {1000 * limit:.3g} mm of travel"
        if limit is not None
        else " · no travel limit"
    )
    front = len(carpet.front)
    text = f"<b>{n}</b> designs in {carpet.seconds:.2f} s{within} · <b>{front}</b> on the front"
    return text, f"Optimum: {carpet.optimum_note}."


def front_options(carpet: Carpet | None) -> list[str]:
    """The Pareto-design picker's options, from the most comfortable to the best road holding."""
    if carpet is None:
        return ["(run a sweep first)"]
    if not carpet.front:
        return ["(no design within the travel limit)"]
    n = len(carpet.front)
    return [
        f"{k + 1} of {n}: a_w {d.comfort:.3f} m/s², load {d.road_holding:.3f}"
        for k, d in enumerate(carpet.designs[i] for i in carpet.front)
    ]


def design_html(carpet: Carpet, selected: int | None) -> str:
    """The picked front design and the optimum, in words."""
    rows = []
    if selected is not None and carpet.front:
        rows.append(
            f'<div id="olley-explore-picked"><b style="color:{SELECTED_COLOR}">Picked:</b> '
            f"{fmt_design(carpet, carpet.front_design(selected))}</div>"
        )
    if carpet.optimum is not None:
        rows.append(
            f'<div id="olley-explore-optimum"><b style="color:#b45309">Optimum:</b> '
            f"{fmt_design(carpet, carpet.optimum)}</div>"
        )
    if carpet.current is not None:
        rows.append(
            f'<div id="olley-explore-current"><b>Current:</b> '
            f"{fmt_design(carpet, carpet.current)}</div>"
        )
    return f'<div style="{NOTE_STYLE}">{"".join(rows)}</div>'


# --- Widgets ----------------------------------------------------------------------------------


@dataclass
class ExploreGui:
    """The handles of the Explore tab's widgets."""

    tab: Any
    """The tab (a container: the chart is made again in it for each sweep)."""
    parameters: tuple[Any, Any]
    ranges: tuple[Any, Any]
    counts: tuple[Any, Any]
    road: Any
    speed: Any
    travel: Any
    run_button: Any
    progress: Any
    status_html: Any
    chart: Any
    legend_html: Any
    front_dropdown: Any
    apply_button: Any
    optimum_button: Any
    design_html: Any
    class_labels: dict[str, str] = field(default_factory=dict)


def _range_label(i: int, path: str) -> str:
    return f"Range {i} [{unit(path)}]"


def _axis_widgets(gui: Any, i: int, axis: Axis) -> tuple[Any, Any, Any]:
    """Parameter ``i``'s picker, range and number of values."""
    spec = sl.SLIDER_BY_PATH[axis.path]
    parameter = gui.add_dropdown(
        f"Parameter {i}",
        list(PARAMETER_LABELS),
        initial_value=parameter_label(axis.path),
        hint="A slider of the car to sweep; its lines of constant value are "
        + ("blue." if i == 1 else "orange."),
    )
    value_range = gui.add_vector2(
        _range_label(i, axis.path),
        (axis.low, axis.high),
        step=spec.step,
        hint="From and to, in the slider's unit.",
    )
    count = gui.add_slider(
        f"Values {i}",
        MIN_VALUES,
        MAX_VALUES,
        1,
        axis.count,
        hint="How many values, evenly spaced over the range.",
    )
    return parameter, value_range, count


def _sweep_folder(gui: Any, inputs: SweepInputs, class_labels: Mapping[str, str]) -> dict[str, Any]:
    """The Sweep folder: both parameters, the road, the speed, the travel limit and the Run
    button with its progress bar, by their field of :class:`ExploreGui`."""
    with gui.add_folder("Sweep", expand_by_default=True):
        first, second = (_axis_widgets(gui, i, a) for i, a in enumerate(inputs.axes, start=1))
        road = gui.add_dropdown(
            "Sweep road",
            [class_labels[c] for c in ROAD_CLASSES],
            initial_value=class_labels[inputs.road_class],
            hint="The ISO 8608 class of the random road (from the setup's, editable).",
        )
        speed_spec = sl.SLIDER_BY_PATH["speed_m_s"]
        speed = gui.add_number(
            "Sweep speed [km/h]",
            speed_spec.to_display(inputs.speed_m_s),
            min=speed_spec.minimum,
            max=speed_spec.maximum,
            step=speed_spec.step,
            hint="The forward speed of the sweep (from the setup's, editable).",
        )
        travel = gui.add_slider(
            "Travel limit [mm]",
            0.0,
            TRAVEL_LIMIT_MAX_MM,
            0.5,
            DEFAULT_TRAVEL_LIMIT_MM,
            hint="Largest r.m.s. suspension travel of the worse axle; designs beyond it are "
            "grey and left out of the front and the optimum. 0: no limit.",
        )
        run_button = gui.add_button("Run sweep", icon=viser.Icon.PLAYER_PLAY)
        progress = gui.add_progress_bar(0.0, visible=False, animated=True)
    return {
        "parameters": (first[0], second[0]),
        "ranges": (first[1], second[1]),
        "counts": (first[2], second[2]),
        "road": road,
        "speed": speed,
        "travel": travel,
        "run_button": run_button,
        "progress": progress,
    }


def _result_widgets(gui: Any) -> dict[str, Any]:
    """Under the Sweep folder: the status line, the chart, its legend, the Pareto-design picker,
    the Apply buttons and the designs in words, by their field of :class:`ExploreGui`."""
    status = gui.add_html(status_html("idle", "Pick two parameters and run the sweep."))
    chart = gui.add_uplot(
        data=(np.array([0.0, 1.0]), np.full(2, np.nan)),
        series=({"label": "a_w [m/s²]"}, {"label": "-", "stroke": GREY}),
        visible=False,
        height=CHART_HEIGHT_PX,
    )
    legend = gui.add_html("")
    front_dropdown = gui.add_dropdown(
        "Pareto design",
        front_options(None),
        initial_value=front_options(None)[0],
        hint="The designs of the front, from the most comfortable to the best road holding.",
    )
    apply_button = gui.add_button("Apply this design", disabled=True, icon=viser.Icon.CHECK)
    optimum_button = gui.add_button(
        "Apply optimum",
        disabled=True,
        icon=viser.Icon.TARGET,
        hint="The continuous optimum of a_w over the ranges, within the travel limit.",
    )
    design = gui.add_html("")
    return {
        "status_html": status,
        "chart": chart,
        "legend_html": legend,
        "front_dropdown": front_dropdown,
        "apply_button": apply_button,
        "optimum_button": optimum_button,
        "design_html": design,
    }


def make_explore_gui(
    gui: Any, tab: Any, setup: su.Setup, class_labels: Mapping[str, str]
) -> ExploreGui:
    """Build the Explore tab's widgets in ``tab`` (the caller has entered it)."""
    inputs = default_inputs(setup)
    gui.add_html(INTRO_HTML)
    sweep = _sweep_folder(gui, inputs, class_labels)
    return ExploreGui(tab=tab, **sweep, **_result_widgets(gui), class_labels=dict(class_labels))


def read_inputs(w: ExploreGui) -> SweepInputs:
    """The inputs the widgets show."""
    axes = []
    for i in (0, 1):
        path = PARAMETER_LABELS[w.parameters[i].value]
        low, high = (float(v) for v in w.ranges[i].value)
        axes.append(Axis(path, low, high, int(w.counts[i].value)))
    road_class = next(c for c, label in w.class_labels.items() if label == w.road.value)
    limit_mm = float(w.travel.value)
    return SweepInputs(
        axes[0],
        axes[1],
        road_class,  # type: ignore[arg-type]
        sl.SLIDER_BY_PATH["speed_m_s"].to_si(float(w.speed.value)),
        limit_mm / 1000.0 if limit_mm > 0 else None,
    )


def show_axis(w: ExploreGui, i: int, axis: Axis) -> None:
    """Show a parameter's range (after a new pick) on its widgets."""
    spec = sl.SLIDER_BY_PATH[axis.path]
    handle = w.ranges[i]
    handle.label = _range_label(i + 1, axis.path)
    handle.step = spec.step
    handle.value = (axis.low, axis.high)
