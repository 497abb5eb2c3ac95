"""The Explore tab's carpet: a sweep's answer as comfort against road holding, and its drawing.

:func:`make_carpet` turns the API's answer into the carpet (:class:`Carpet`): one line of
constant value per value of each parameter through the values of the other, the Pareto front,
the designs beyond the travel limit, the current design and the optimum. :func:`carpet_traces`
and the ``chart_*`` functions draw it with viser's uPlot, as the dashboard draws its other
curves. Every number drawn is the API's.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Final

import numpy as np
from olley_shared.schemas.sweep import (
    HalfCarSweepRequest,
    HalfCarSweepResponse,
)

from olley_ui import plots
from olley_ui import setup as su
from olley_ui.explore.inputs import (
    COMFORT,
    PARAMETER_PATHS,
    ROAD_HOLDING,
    TRAVEL,
    SweepInputs,
    fmt_value,
    parameter_label,
    setup_path,
    sweep_name,
)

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
