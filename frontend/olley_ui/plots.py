"""uPlot charts of the dashboard (viser's built-in ``gui.add_uplot``): log-log curves against
frequency, with vertical markers at the frequency the road excites.

uPlot in viser takes one shared x array and one y array per series, so a vertical marker is a
series on its own fixed 0..1 scale that is NaN (a gap) everywhere except two neighbouring grid
points, (f_i, 0) and (f_i+1, 1), with f_i ≤ f < f_i+1: a line across the whole plot within one
grid step of the marked frequency (1.9 % on the dashboard's 300-point grid, about one pixel).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

FRONT_COLOR = "#2563eb"
REAR_COLOR = "#dc2626"
EXCITATION_COLOR = "#16a34a"
BOUNCE_ONLY_COLOR = "#ea580c"
PITCH_ONLY_COLOR = "#9333ea"
FAMILY_COLORS = ("#1e3a8a", "#2563eb", "#111827", "#f59e0b", "#b91c1c", "#7c2d12", "#0f766e")
TEXT_COLOR = "#374151"
GRID_COLOR = "#e5e7eb"


@dataclass(frozen=True)
class Curve:
    """One plotted series."""

    label: str
    color: str
    width: float = 2.0
    dash: tuple[float, ...] | None = None


@dataclass(frozen=True)
class Marker:
    """Vertical marker lines at some frequencies [Hz]."""

    label: str
    color: str
    frequencies_hz: tuple[float, ...] = ()
    dash: tuple[float, ...] | None = None
    width: float = 2.0


@dataclass(frozen=True)
class PlotSpec:
    """A chart's fixed configuration (what changes per update is the data and the labels)."""

    title: str
    y_label: str
    log_y: bool = True
    log_x: bool = True
    x_label: str = "frequency [Hz]"
    y_range: tuple[float, float] | None = None
    curves: tuple[Curve, ...] = ()
    markers: tuple[Marker, ...] = field(default_factory=tuple)


def marker_values(frequency_hz: FloatArray, frequencies_hz: Sequence[float]) -> FloatArray:
    """The 0..1 marker series for vertical lines at ``frequencies_hz`` (NaN elsewhere).

    Frequencies outside the grid are not drawn.
    """
    f = np.asarray(frequency_hz, dtype=np.float64)
    out = np.full(f.shape, np.nan)
    for target in frequencies_hz:
        if target is None or not math.isfinite(target) or target < f[0] or target > f[-1]:
            continue
        i = int(np.searchsorted(f, target, side="right")) - 1
        i = min(max(i, 0), len(f) - 2)
        out[i] = 0.0
        out[i + 1] = 1.0
    return out


def positive_or_nan(values: Sequence[float] | FloatArray) -> FloatArray:
    """Values for a log axis: non-positive values become gaps (NaN)."""
    a = np.asarray(values, dtype=np.float64)
    return np.where(a > 0.0, a, np.nan)


def series_config(
    spec: PlotSpec,
    curve_labels: Sequence[str] | None = None,
    marker_labels: Sequence[str] | None = None,
) -> tuple[dict[str, Any], ...]:
    """uPlot series options: the x series, then the curves, then the markers."""
    series: list[dict[str, Any]] = [{"label": "f [Hz]" if spec.log_x else spec.x_label}]
    for i, c in enumerate(spec.curves):
        s: dict[str, Any] = {
            "label": curve_labels[i] if curve_labels else c.label,
            "stroke": c.color,
            "width": c.width,
            "scale": "y",
            "points": {"show": False},
        }
        if c.dash:
            s["dash"] = c.dash
        series.append(s)
    for i, m in enumerate(spec.markers):
        s = {
            "label": marker_labels[i] if marker_labels else m.label,
            "stroke": m.color,
            "width": m.width,
            "scale": "marker",
            "points": {"show": False},
        }
        if m.dash:
            s["dash"] = m.dash
        series.append(s)
    return tuple(series)


def scales_config(spec: PlotSpec, x_range: tuple[float, float] | None = None) -> dict[str, Any]:
    """uPlot scales: log (or linear) x, log or linear y, the markers' fixed 0..1 scale."""
    y: dict[str, Any] = {"distr": 3, "log": 10} if spec.log_y else {"distr": 1}
    if spec.y_range is not None:
        y["range"] = spec.y_range
    x: dict[str, Any] = {"time": False, "distr": 3, "log": 10} if spec.log_x else {"time": False}
    if x_range is not None:
        x["range"] = x_range
    return {
        "x": x,
        "y": y,
        "marker": {"range": (0.0, 1.0), "distr": 1},
    }


def axes_config(spec: PlotSpec) -> tuple[dict[str, Any], ...]:
    """uPlot axes: frequency along x, the quantity along y, no axis for the markers."""
    grid = {"show": True, "stroke": GRID_COLOR, "width": 1}
    ticks = {"show": True, "stroke": GRID_COLOR, "width": 1, "size": 4}
    font = "12px system-ui, sans-serif"
    return (
        {
            "scale": "x",
            "label": spec.x_label,
            "stroke": TEXT_COLOR,
            "grid": grid,
            "ticks": ticks,
            "font": font,
            "labelFont": font,
            "labelSize": 18,
            "size": 36,
        },
        {
            "scale": "y",
            "label": spec.y_label,
            "stroke": TEXT_COLOR,
            "grid": grid,
            "ticks": ticks,
            "font": font,
            "labelFont": font,
            "labelSize": 18,
            "size": 52,
        },
        {"scale": "marker", "show": False},
    )


def plot_data(
    frequency_hz: Sequence[float] | FloatArray,
    curves: Sequence[Sequence[float] | FloatArray],
    markers: Sequence[Sequence[float]],
    *,
    log_y: bool = True,
) -> tuple[FloatArray, ...]:
    """The data tuple of a chart: x, each curve (gaps where a log axis cannot draw), markers."""
    f = np.asarray(frequency_hz, dtype=np.float64)
    out: list[FloatArray] = [f]
    for c in curves:
        out.append(positive_or_nan(c) if log_y else np.asarray(c, dtype=np.float64))
    for m in markers:
        out.append(marker_values(f, m))
    return tuple(out)


class Chart:
    """A uPlot chart in a viser GUI container, updated in place."""

    def __init__(self, gui: Any, spec: PlotSpec, *, height: int = 230) -> None:
        self.spec = spec
        n = len(spec.curves) + len(spec.markers)
        f = np.array([0.1, 30.0])
        empty = tuple(np.full(2, np.nan) for _ in range(n))
        self._labels: tuple[tuple[str, ...], tuple[str, ...]] = (
            tuple(c.label for c in spec.curves),
            tuple(m.label for m in spec.markers),
        )
        self._x_range: tuple[float, float] | None = None
        self.handle = gui.add_uplot(
            data=(f, *empty),
            series=series_config(spec),
            scales=scales_config(spec),
            axes=axes_config(spec),
            title=spec.title,
            legend={"show": True, "live": True},
            cursor={"drag": {"x": True, "y": False, "setScale": True}},
            height=height,
            padding=(6, 14, 0, 0),
        )

    def update(
        self,
        frequency_hz: Sequence[float] | FloatArray,
        curves: Sequence[Sequence[float] | FloatArray],
        markers: Sequence[Sequence[float]] = (),
        *,
        curve_labels: Sequence[str] | None = None,
        marker_labels: Sequence[str] | None = None,
        x_range: tuple[float, float] | None = None,
    ) -> None:
        """Replace the data (and the legend labels or the x range, only when they changed).

        A changed x range rebuilds the chart in the browser, so only charts whose x span
        changes with the setup (the time response) pass one.
        """
        if x_range is not None and x_range != self._x_range:
            self._x_range = x_range
            self.handle.scales = scales_config(self.spec, x_range)
        labels = (
            tuple(curve_labels) if curve_labels else self._labels[0],
            tuple(marker_labels) if marker_labels else self._labels[1],
        )
        if labels != self._labels:
            self._labels = labels
            self.handle.series = series_config(self.spec, labels[0], labels[1])
        self.handle.data = plot_data(frequency_hz, curves, markers, log_y=self.spec.log_y)
