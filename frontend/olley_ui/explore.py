"""The Explore tab: a sweep of two of the car's parameters, drawn as a carpet of comfort against
road holding (no threads, no requests: :mod:`olley_ui.explorer` runs it).

The tab picks two of the half car's slider parameters (``"vehicle.front.spring_rate_n_per_m"``,
swept by the API under the dotted name ``"front.spring_rate_n_per_m"``), each with a range and a
number of values, an ISO 8608 road and a speed (both taken from the setup, editable) and a limit on
the r.m.s. suspension travel. :func:`sweep_request` makes the one ``POST /half-car/sweep`` of the
grid and :func:`current_request` the sweep of the current design alone (its own point on the
carpet, computed as the grid's). :func:`make_carpet` turns the API's answer into the carpet
(:class:`Carpet`): one line of constant value per value of each parameter through the values of
the other, the Pareto front, the designs beyond the travel limit, the current design and the
optimum. :func:`carpet_traces` and :func:`chart_data` draw it with viser's uPlot, as the
dashboard draws its other curves; :func:`make_explore_gui` lays out the tab's widgets. Every
number drawn is the API's.
"""

from __future__ import annotations

import html
import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Final

import numpy as np
import viser
from olley_shared.schemas.road import Iso8608Model
from olley_shared.schemas.sweep import (
    FigureBounds,
    HalfCarSweepRequest,
    HalfCarSweepResponse,
)
from olley_shared.vocabulary import ROAD_CLASSES, RoadClass
from pydantic import ValidationError

from olley_ui import plots
from olley_ui import readouts as ro
from olley_ui import setup as su
from olley_ui import sliders as sl

SWEEP_PATH = "/half-car/sweep"
COMFORT: Final = "weighted_seat_acceleration_rms_m_s2"
"""The comfort figure (x): the Wk-weighted seat acceleration a_w [m/s²], the sweep's objective."""
ROAD_HOLDING: Final = "dynamic_to_static_load_ratio"
"""The road-holding figure (y): r.m.s. dynamic over static tire load of the worse axle [-]."""
TRAVEL: Final = "suspension_travel_rms_m"
"""The constrained figure: r.m.s. suspension travel of the worse axle [m]."""
N_MIN_CYCLES_PER_M = 0.01
N_MAX_CYCLES_PER_M = 10.0
"""The band of the random response, as the dashboard's report (Road & comfort tab)."""
MIN_VALUES = 2
MAX_VALUES = 25
"""Values per parameter: the carpet draws every line (2 × 25 × 25 points stay well below
uPlot's decimation threshold, four points per pixel of the chart's width)."""
DEFAULT_VALUES = 12
BACKGROUND_FROM_DESIGNS = 400
"""Grids of this many designs and more run as a background job with its progress (20 × 20 and
up); smaller ones answer in the request (a few tenths of a second)."""
DEFAULT_TRAVEL_LIMIT_MM = 20.0
TRAVEL_LIMIT_MAX_MM = 60.0
DEFAULT_PARAMETERS: Final = ("vehicle.rear.spring_rate_n_per_m", "vehicle.rear.damping_n_s_per_m")
"""The first pair: the springs and dampers of the rear axle, the default car's worse axle for
road holding (the y figure is the worse axle's: a sweep of the better axle alone moves it only
where that axle becomes the worse one)."""
PARAMETER_PATHS: Final[tuple[str, ...]] = tuple(
    s.path for s in sl.SLIDERS if s.path.startswith("vehicle.")
)
"""The sweepable parameters: every slider of the half car."""
DEFAULT_SPAN: Final[dict[str, tuple[float, float]]] = {
    "vehicle.sprung_mass_kg": (0.7, 1.4),
    "vehicle.pitch_radius_of_gyration_m": (0.8, 1.25),
    "vehicle.front_axle_to_cg_m": (0.8, 1.25),
    "vehicle.rear_axle_to_cg_m": (0.8, 1.25),
}
"""A new parameter's range, as factors of its current value (the axles' parameters: ½× to 2×)."""
AXLE_SPAN = (0.5, 2.0)

GREY = "#c7ccd4"
FRONT_COLOR = "#16a34a"
OPTIMUM_COLOR = "#f59e0b"
OPTIMUM_EDGE = "#92400e"
CURRENT_COLOR = "#111827"
SELECTED_COLOR = "#15803d"
RAMPS: Final = (("#93c5fd", "#1e3a8a"), ("#fdba74", "#9a3412"))
"""The colours of the lines of constant parameter 1 (blues) and 2 (oranges), light to dark
with the value."""
CHART_HEIGHT_PX = 380
CHART_TITLE = "Comfort vs road holding"


class SweepInputError(ValueError):
    """The tab's inputs make no sweep (the message says why, in words)."""


# --- Parameters -------------------------------------------------------------------------------


def sweep_name(path: str) -> str:
    """The sweep's name of a setup path: ``"vehicle.front.damping_n_s_per_m"`` →
    ``"front.damping_n_s_per_m"``."""
    return path.removeprefix("vehicle.")


def setup_path(name: str) -> str:
    """The setup path of a swept vehicle parameter (the inverse of :func:`sweep_name`)."""
    return f"vehicle.{name}"


def parameter_label(path: str) -> str:
    """The parameter in words with its axle, without the unit: ``"Front spring k_s"``."""
    spec = sl.SLIDER_BY_PATH[path]
    parts = path.split(".")
    return f"{parts[1].capitalize()} {spec.label.lower()}" if len(parts) == 3 else spec.label


def unit(path: str) -> str:
    """The unit the parameter is shown in (the slider's)."""
    return sl.SLIDER_BY_PATH[path].display_unit


PARAMETER_LABELS: Final[dict[str, str]] = {parameter_label(p): p for p in PARAMETER_PATHS}
"""The parameter pickers' options: the path of each label."""


def fmt_value(path: str, value_si: float) -> str:
    """A parameter's value in its slider's unit, e.g. ``"44 kN/m"``."""
    spec = sl.SLIDER_BY_PATH[path]
    return f"{value_si / spec.display_factor:.4g} {spec.display_unit}"


@dataclass(frozen=True)
class Axis:
    """One swept parameter: its range in the slider's unit and how many values."""

    path: str
    low: float
    high: float
    count: int

    def values(self) -> list[float]:
        """The values sent [SI]: ``count`` evenly spaced from ``low`` to ``high``, each on the
        slider's step (so that a design of the grid sets its slider exactly); duplicates that
        the rounding makes are dropped."""
        spec = sl.SLIDER_BY_PATH[self.path]
        shown = np.linspace(self.low, self.high, self.count)
        stepped = sorted({float(f"{round(v / spec.step) * spec.step:.10g}") for v in shown})
        return [float(f"{spec.to_si(v):.10g}") for v in stepped]


def default_axis(setup: su.Setup, path: str, count: int = DEFAULT_VALUES) -> Axis:
    """A parameter's default range around its current value (within its slider's range)."""
    spec = sl.SLIDER_BY_PATH[path]
    shown = su.get_value(setup, path) / spec.display_factor
    lo_f, hi_f = DEFAULT_SPAN.get(path, AXLE_SPAN)
    low, high = shown * lo_f, shown * hi_f
    if shown <= 0.0:  # (no damper): a quarter of the slider's range
        low, high = spec.minimum, spec.minimum + 0.25 * (spec.maximum - spec.minimum)
    return Axis(path, spec.to_display(spec.to_si(low)), spec.to_display(spec.to_si(high)), count)


@dataclass(frozen=True)
class SweepInputs:
    """What the tab's widgets ask for."""

    first: Axis
    second: Axis
    road_class: RoadClass
    speed_m_s: float
    travel_limit_m: float | None
    """The limit on the r.m.s. suspension travel of the worse axle [m]; None for none."""

    @property
    def axes(self) -> tuple[Axis, Axis]:
        return self.first, self.second


def default_inputs(setup: su.Setup) -> SweepInputs:
    """The tab's first inputs: :data:`DEFAULT_PARAMETERS` on the setup's road and speed."""
    road_class: RoadClass = setup.iso8608.road_class
    return SweepInputs(
        default_axis(setup, DEFAULT_PARAMETERS[0]),
        default_axis(setup, DEFAULT_PARAMETERS[1]),
        road_class,
        setup.speed_m_s,
        DEFAULT_TRAVEL_LIMIT_MM / 1000.0,
    )


# --- Requests ---------------------------------------------------------------------------------


def _rejected(error: ValidationError) -> SweepInputError:
    first = error.errors()[0]
    where = ".".join(str(p) for p in first["loc"])
    return SweepInputError(f"{where}: {first['msg']}")


def check_inputs(inputs: SweepInputs) -> None:
    """Raise :class:`SweepInputError` when the inputs make no sweep."""
    if inputs.first.path == inputs.second.path:
        raise SweepInputError("Pick two different parameters.")
    for i, axis in enumerate(inputs.axes, start=1):
        name = parameter_label(axis.path).lower()
        if not (math.isfinite(axis.low) and math.isfinite(axis.high)) or axis.low >= axis.high:
            raise SweepInputError(f"Parameter {i} ({name}): the range must go from low to high.")
        if not MIN_VALUES <= axis.count <= MAX_VALUES:
            raise SweepInputError(
                f"Parameter {i} ({name}): {MIN_VALUES} to {MAX_VALUES} values, not {axis.count}."
            )
        if len(axis.values()) < MIN_VALUES:
            raise SweepInputError(
                f"Parameter {i} ({name}): the range is narrower than two steps of its slider."
            )


def _constraints(inputs: SweepInputs) -> dict[str, FigureBounds]:
    limit = inputs.travel_limit_m
    return {TRAVEL: FigureBounds(max=limit)} if limit is not None else {}


def _request(
    setup: su.Setup, inputs: SweepInputs, parameters: dict[str, list[float]], *, grid: bool
) -> HalfCarSweepRequest:
    count = math.prod(len(v) for v in parameters.values())
    try:
        return HalfCarSweepRequest.model_validate(
            {
                "vehicle": setup.vehicle,
                "road": Iso8608Model(kind="iso8608", road_class=inputs.road_class),
                "speed_m_s": float(inputs.speed_m_s),
                "seat_position_m": 0.0,
                "n_min_cycles_per_m": N_MIN_CYCLES_PER_M,
                "n_max_cycles_per_m": N_MAX_CYCLES_PER_M,
                "parameters": parameters,
                "constraints": _constraints(inputs),
                "objective": COMFORT,
                "optimize": grid,
                "run": "background" if count >= BACKGROUND_FROM_DESIGNS else "foreground",
            }
        )
    except ValidationError as error:
        raise _rejected(error) from None


def sweep_request(setup: su.Setup, inputs: SweepInputs) -> HalfCarSweepRequest:
    """The sweep of the grid: the setup's half car with the two parameters swept, on the chosen
    ISO 8608 road at the chosen speed (seat over the CG, 0.01-10 cycle/m, as the dashboard's
    report), the travel limit as a constraint, the optimum of a_w asked for; in the background
    from :data:`BACKGROUND_FROM_DESIGNS` designs.

    Raises
    ------
    SweepInputError
        When the inputs make no sweep (or the shared schema refuses it), in words.
    """
    check_inputs(inputs)
    return _request(setup, inputs, {sweep_name(a.path): a.values() for a in inputs.axes}, grid=True)


def current_request(setup: su.Setup, inputs: SweepInputs) -> HalfCarSweepRequest:
    """The sweep of the setup's own design alone (its two parameters at their current values)
    on the same road, speed and limit: the current design's point, computed as the grid's."""
    parameters = {sweep_name(a.path): [float(su.get_value(setup, a.path))] for a in inputs.axes}
    return _request(setup, inputs, parameters, grid=False)


# --- The carpet -------------------------------------------------------------------------------


def figure(answer: HalfCarSweepResponse, name: str) -> list[float]:
    """One figure of every design of a sweep's answer (by its public, dotted name)."""
    values: list[float] = getattr(answer, name.replace(".", "__"))
    return values


@dataclass(frozen=True)
class Design:
    """One design on the carpet."""

    values: dict[str, float]
    """Its swept parameters, by setup path [SI]."""
    comfort: float
    road_holding: float
    travel_m: float
    feasible: bool
    index: int | None = None
    """Its index in the grid (None for the current design and the optimum)."""


@dataclass(frozen=True)
class Line:
    """A line of constant value of one parameter, through the values of the other."""

    family: int
    """0: parameter 1 held constant, 1: parameter 2."""
    value: float
    """The constant value [SI]."""
    indices: tuple[int, ...]
    """The designs along the line, by increasing value of the other parameter."""


@dataclass(frozen=True)
class Carpet:
    """A sweep's answer as the Explore tab draws it."""

    inputs: SweepInputs
    request: HalfCarSweepRequest
    designs: tuple[Design, ...]
    lines: tuple[Line, ...]
    front: tuple[int, ...]
    """The Pareto front the tab offers, by increasing a_w: among the designs within the travel
    limit when there is one, else among all."""
    best: int | None
    optimum: Design | None
    optimum_note: str
    current: Design | None = None
    seconds: float = 0.0
    """How long the sweep took, from the click to the answer [s]."""

    @property
    def paths(self) -> tuple[str, str]:
        return self.inputs.first.path, self.inputs.second.path

    @property
    def feasible_count(self) -> int:
        return sum(d.feasible for d in self.designs)

    def front_design(self, k: int) -> Design:
        """The k-th design of the front (0: the most comfortable)."""
        return self.designs[self.front[k]]


def _design(
    answer: HalfCarSweepResponse, k: int, paths: Sequence[str], *, grid: bool = True
) -> Design:
    values = {p: float(answer.designs[sweep_name(p)][k]) for p in paths}
    feasible = True if answer.feasible is None else bool(answer.feasible[k])
    return Design(
        values=values,
        comfort=figure(answer, COMFORT)[k],
        road_holding=figure(answer, ROAD_HOLDING)[k],
        travel_m=figure(answer, TRAVEL)[k],
        feasible=feasible,
        index=k if grid else None,
    )


def current_design(answer: HalfCarSweepResponse, inputs: SweepInputs) -> Design:
    """The current design's point from the answer to :func:`current_request`."""
    return _design(answer, 0, (inputs.first.path, inputs.second.path), grid=False)


def make_carpet(
    request: HalfCarSweepRequest,
    inputs: SweepInputs,
    answer: HalfCarSweepResponse,
    current: HalfCarSweepResponse | None = None,
    seconds: float = 0.0,
) -> Carpet:
    """The carpet of a sweep's answer (and the current design's, from :func:`current_request`)."""
    paths = (inputs.first.path, inputs.second.path)
    designs = tuple(_design(answer, k, paths) for k in range(answer.count))
    lines: list[Line] = []
    for family, (held, along) in enumerate((paths, paths[::-1])):
        column = [d.values[held] for d in designs]
        for value in sorted(set(column)):
            on = [k for k, v in enumerate(column) if v == value]
            on.sort(key=lambda k: designs[k].values[along])
            lines.append(Line(family, value, tuple(on)))
    constrained = bool(request.constraints)
    front = answer.feasible_pareto_front if constrained else answer.pareto_front
    optimum = answer.optimum
    optimum_design: Design | None = None
    note = "no design is within the travel limit: no optimum"
    if optimum is not None:
        optimum_design = Design(
            values={setup_path(n): float(v) for n, v in optimum.design.items()},
            comfort=optimum.figures[COMFORT],
            road_holding=optimum.figures[ROAD_HOLDING],
            travel_m=optimum.figures[TRAVEL],
            feasible=optimum.feasible,
        )
        note = (
            f"SLSQP converged in {optimum.iterations} iterations"
            if optimum.success
            else f"SLSQP did not converge: {optimum.message}"
        )
    return Carpet(
        inputs=inputs,
        request=request,
        designs=designs,
        lines=tuple(lines),
        front=tuple(front or ()),
        best=answer.best.index if answer.best is not None else None,
        optimum=optimum_design,
        optimum_note=note,
        current=current_design(current, inputs) if current is not None else None,
        seconds=seconds,
    )


def changed_parameters(carpet: Carpet, setup: su.Setup) -> list[str]:
    """The parameters, other than the two swept ones, in which ``setup``'s car differs from the
    carpet's, in words (the carpet no longer holds the current design when there are any)."""
    base = su.Setup(vehicle=carpet.request.vehicle)
    changed = [
        parameter_label(p).lower()
        for p in PARAMETER_PATHS
        if p not in carpet.paths and su.get_value(setup, p) != su.get_value(base, p)
    ]
    for axle in ("front", "rear"):
        path = f"vehicle.{axle}.tire_damping_n_s_per_m"  # (no slider: a preset's)
        if su.get_value(setup, path) != su.get_value(base, path):
            changed.append(f"{axle} tire damping")
    return changed


# --- Drawing: uPlot series --------------------------------------------------------------------


@dataclass(frozen=True)
class Trace:
    """One uPlot series of the carpet: a polyline or markers, in its own block of the data."""

    label: str
    color: str
    xs: tuple[float, ...]
    ys: tuple[float, ...]
    width: float = 1.5
    line: bool = True
    point_size: float = 0.0
    """0: no markers."""
    point_fill: str | None = None
    dash: tuple[float, ...] | None = None


def _mix(a: str, b: str, t: float) -> str:
    ca = [int(a[i : i + 2], 16) for i in (1, 3, 5)]
    cb = [int(b[i : i + 2], 16) for i in (1, 3, 5)]
    return "#" + "".join(f"{round(x + (y - x) * t):02x}" for x, y in zip(ca, cb, strict=True))


def line_color(family: int, i: int, n: int) -> str:
    """The colour of the i-th of n lines of a family (light to dark with the constant value)."""
    light, dark = RAMPS[family]
    return _mix(light, dark, i / (n - 1) if n > 1 else 1.0)


def runs(indices: Sequence[int], feasible: Sequence[bool]) -> list[tuple[bool, list[int]]]:
    """A line split into runs of segments within the limit (both ends feasible) and beyond it:
    ``(within, designs)`` with neighbouring runs sharing their end design."""
    out: list[tuple[bool, list[int]]] = []
    for a, b in itertools.pairwise(indices):
        ok = feasible[a] and feasible[b]
        if out and out[-1][0] == ok:
            out[-1][1].append(b)
        else:
            out.append((ok, [a, b]))
    return out


MARKER_TRACES = 3
"""The last traces: the picked front design, the optimum and the current design (a ring, drawn
last: it stays visible on the optimum), each empty when there is none, so that moving a marker
changes the data alone."""


def carpet_traces(carpet: Carpet, selected: int | None = None) -> list[Trace]:
    """The carpet as uPlot series, drawn in this order: the lines beyond the travel limit
    (grey), the lines within it (a colour ramp per family), the Pareto front, then the picked
    front design, the optimum and the current design (:data:`MARKER_TRACES`)."""
    d = carpet.designs
    feasible = [x.feasible for x in d]
    grey: list[Trace] = []
    coloured: list[Trace] = []
    for family in (0, 1):
        lines = [ln for ln in carpet.lines if ln.family == family]
        for i, ln in enumerate(lines):
            colour = line_color(family, i, len(lines))
            held = carpet.paths[family]
            name = f"{parameter_label(held)} {fmt_value(held, ln.value)}"
            for ok, run in runs(ln.indices, feasible):
                xs = tuple(d[k].comfort for k in run)
                ys = tuple(d[k].road_holding for k in run)
                if ok:
                    coloured.append(Trace(name, colour, xs, ys))
                else:
                    grey.append(Trace(f"{name} (beyond the limit)", GREY, xs, ys, width=1.2))
    front = [d[k] for k in carpet.front]
    traces = [
        *grey,
        *coloured,
        Trace(
            "Pareto front",
            FRONT_COLOR,
            tuple(x.comfort for x in front),
            tuple(x.road_holding for x in front),
            width=2.5,
            point_size=6.0,
            point_fill=FRONT_COLOR,
        ),
    ]
    picked = None if selected is None or not carpet.front else carpet.front_design(selected)
    clear = "rgba(0,0,0,0)"
    for label, colour, fill, size, design in (
        ("picked front design", SELECTED_COLOR, clear, 21.0, picked),
        ("optimum", OPTIMUM_EDGE, OPTIMUM_COLOR, 12.0, carpet.optimum),
        ("current design", CURRENT_COLOR, clear, 15.0, carpet.current),
    ):
        pts = () if design is None else ((design.comfort, design.road_holding),)
        traces.append(
            Trace(
                label,
                colour,
                tuple(p[0] for p in pts),
                tuple(p[1] for p in pts),
                line=False,
                point_size=size,
                point_fill=fill,
            )
        )
    return traces


def chart_data(traces: Sequence[Trace]) -> tuple[np.ndarray[Any, np.dtype[np.float64]], ...]:
    """The uPlot data of the traces: each trace has a block of its own in the shared x array
    and is NaN outside it (uPlot draws a series in the order of its points, so the lines keep
    the parameter's order; the x scale has a fixed range, see :func:`chart_scales`)."""
    n = max(1, sum(len(t.xs) for t in traces))
    x = np.full(n, np.nan)
    out = []
    start = 0
    for t in traces:
        y = np.full(n, np.nan)
        k = len(t.xs)
        x[start : start + k] = t.xs
        y[start : start + k] = t.ys
        out.append(y)
        start += k
    if start == 0:
        x[0] = 0.0
    return (x, *out)


def chart_series(traces: Sequence[Trace]) -> tuple[dict[str, Any], ...]:
    """uPlot series options: the x series, then one per trace."""
    series: list[dict[str, Any]] = [{"label": "a_w [m/s²]"}]
    for t in traces:
        s: dict[str, Any] = {
            "label": t.label,
            "stroke": t.color if t.line else "rgba(0,0,0,0)",
            "width": t.width if t.line else 1.0,
            "scale": "y",
            "points": {"show": False},
        }
        if t.point_size > 0:
            s["points"] = {
                "show": True,
                "size": t.point_size,
                "stroke": t.color,
                "fill": t.point_fill or t.color,
                "width": 2.0,
            }
        if t.dash:
            s["dash"] = t.dash
        series.append(s)
    return tuple(series)


def _padded(values: Sequence[float], share: float = 0.06) -> tuple[float, float]:
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return 0.0, 1.0
    lo, hi = min(finite), max(finite)
    pad = share * (hi - lo) if hi > lo else 0.05 * abs(hi) or 0.05
    return lo - pad, hi + pad


def chart_ranges(carpet: Carpet) -> tuple[tuple[float, float], tuple[float, float]]:
    """The x (a_w) and y (load ratio) ranges: every design, the current one and the optimum."""
    points = [*carpet.designs, *(d for d in (carpet.current, carpet.optimum) if d is not None)]
    return _padded([d.comfort for d in points]), _padded([d.road_holding for d in points])


def chart_scales(carpet: Carpet) -> dict[str, Any]:
    """Fixed linear ranges: the x array is in blocks, not sorted, so uPlot must not take the
    x range from its first and last values."""
    x, y = chart_ranges(carpet)
    return {"x": {"time": False, "range": x}, "y": {"range": y}}


AXES_SPEC = plots.PlotSpec(
    CHART_TITLE,
    "road holding: dyn./static tire load, worse axle [-]",
    log_y=False,
    log_x=False,
    x_label="comfort: weighted seat acceleration a_w [m/s²]",
)


def chart_axes() -> tuple[dict[str, Any], ...]:
    """The axes, styled as the dashboard's other charts."""
    return plots.axes_config(AXES_SPEC)[:2]


def chart_title(inputs: SweepInputs) -> str:
    return (
        f"{CHART_TITLE} · ISO 8608 class {inputs.road_class} at {inputs.speed_m_s * 3.6:.0f} km/h"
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


def make_explore_gui(
    gui: Any, tab: Any, setup: su.Setup, class_labels: Mapping[str, str]
) -> ExploreGui:
    """Build the Explore tab's widgets in ``tab`` (the caller has entered it)."""
    inputs = default_inputs(setup)
    gui.add_html(INTRO_HTML)
    parameters, ranges, counts = [], [], []
    with gui.add_folder("Sweep", expand_by_default=True):
        for i, axis in enumerate(inputs.axes, start=1):
            spec = sl.SLIDER_BY_PATH[axis.path]
            parameters.append(
                gui.add_dropdown(
                    f"Parameter {i}",
                    list(PARAMETER_LABELS),
                    initial_value=parameter_label(axis.path),
                    hint="A slider of the car to sweep; its lines of constant value are "
                    + ("blue." if i == 1 else "orange."),
                )
            )
            ranges.append(
                gui.add_vector2(
                    _range_label(i, axis.path),
                    (axis.low, axis.high),
                    step=spec.step,
                    hint="From and to, in the slider's unit.",
                )
            )
            counts.append(
                gui.add_slider(
                    f"Values {i}",
                    MIN_VALUES,
                    MAX_VALUES,
                    1,
                    axis.count,
                    hint="How many values, evenly spaced over the range.",
                )
            )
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
    return ExploreGui(
        tab=tab,
        parameters=(parameters[0], parameters[1]),
        ranges=(ranges[0], ranges[1]),
        counts=(counts[0], counts[1]),
        road=road,
        speed=speed,
        travel=travel,
        run_button=run_button,
        progress=progress,
        status_html=status,
        chart=chart,
        legend_html=legend,
        front_dropdown=front_dropdown,
        apply_button=apply_button,
        optimum_button=optimum_button,
        design_html=design,
        class_labels=dict(class_labels),
    )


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
