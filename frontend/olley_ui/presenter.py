"""Presenter mode: larger fonts and thicker chart lines for a projector (one browser tab).

viser 1.1.1 has no font-size option (``configure_theme`` sets the layout, the control width,
dark mode, the logo, the share button and the brand colour, nothing of the text), so the mode
is made of what the page and the charts do allow:

- a stylesheet, sent as the content of one HTML element of the tab (as
  :data:`olley_ui.readouts.PAGE_STYLE_HTML` is), :data:`PRESENTER_CSS`: the root font size
  from viser's 92.5 % to 115 % (viser's widgets are sized in rem: labels, inputs, tabs,
  buttons, chart titles and legends grow by a quarter), and the dashboard's own HTML blocks
  (readouts, tables, the step card; each starts with the ``system-ui`` font of
  :data:`olley_ui.readouts.FONT`) zoomed by :data:`HTML_ZOOM`;
- each chart's series again with :data:`LINE_FACTOR` × the line widths (curves and the
  excitation markers; the chart's spec is swapped too, so that a later legend update keeps
  them), and its axes with :data:`AXIS_FONT_PX` px tick labels and wider gutters (uPlot draws
  them on its canvas, where no stylesheet reaches).

The panels keep their widths: a wider left panel would push the floating Readouts panel over
the plots panel.

Off puts everything back (the stylesheet is emptied, the charts get their specs again).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any, Final

from olley_ui import plots
from olley_ui.plots import Chart, PlotSpec

LINE_FACTOR: Final = 2.0
"""Line widths × this in presenter mode."""
AXIS_FONT_PX: Final = 16
"""Tick-label font of the charts' axes in presenter mode [px] (12 px otherwise)."""
HTML_ZOOM: Final = 1.2
ROOT_FONT: Final = "115%"
PRESENTER_CSS: Final = (
    '<style id="olley-presenter-style">'
    f"html{{font-size:{ROOT_FONT} !important}}"
    'div[style*="system-ui"]:not(div[style*="system-ui"] div)'
    f"{{zoom:{HTML_ZOOM};padding-right:8px !important}}"
    ".uplot .u-title{font-weight:600 !important}"
    ".uplot .u-legend{font-size:0.8em !important}"
    "</style>"
)
"""The presenter stylesheet (an HTML element's content). The zoom skips blocks inside a block
already zoomed (the readouts' nested tables); the right padding keeps a block's last column
clear of a panel's scroll bar."""


def thick_spec(spec: PlotSpec, factor: float = LINE_FACTOR) -> PlotSpec:
    """``spec`` with every curve and marker ``factor`` × as wide."""
    return dataclasses.replace(
        spec,
        curves=tuple(dataclasses.replace(c, width=c.width * factor) for c in spec.curves),
        markers=tuple(dataclasses.replace(m, width=m.width * factor) for m in spec.markers),
    )


def presenter_axes(spec: PlotSpec, on: bool) -> tuple[dict[str, Any], ...]:
    """The chart's uPlot axes: the dashboard's, or with larger fonts and gutters."""
    axes = plots.axes_config(spec)
    if not on:
        return axes
    font = f"{AXIS_FONT_PX}px system-ui, sans-serif"
    out: list[dict[str, Any]] = []
    for axis in axes:
        if axis.get("show", True) is False:
            out.append(axis)
            continue
        out.append(
            {
                **axis,
                "font": font,
                "labelFont": font,
                "labelSize": 24,
                "size": round(float(axis.get("size", 40)) * 1.35),
            }
        )
    return tuple(out)


class Presenter:
    """Presenter mode of one tab's charts (their own specs are kept to switch it off)."""

    def __init__(self, charts: Mapping[str, Chart]) -> None:
        self.charts = dict(charts)
        self.base = {key: chart.spec for key, chart in self.charts.items()}
        self.on = False

    def set(self, on: bool) -> None:
        """Thicker lines and larger axis fonts on every chart (or the dashboard's again)."""
        if on == self.on:
            return
        self.on = on
        for key, chart in self.charts.items():
            base = self.base[key]
            chart.spec = thick_spec(base) if on else base
            labels = [str(s.get("label", "")) for s in tuple(chart.handle.series)[1:]]
            n, m = len(base.curves), len(base.markers)
            if len(labels) != n + m:  # (not the chart's series: its spec's labels)
                labels = [c.label for c in base.curves] + [k.label for k in base.markers]
            chart.handle.series = plots.series_config(
                chart.spec, labels[:n] or None, labels[n:] or None
            )
            chart.handle.axes = presenter_axes(base, on)


def stylesheet(on: bool) -> str:
    """The HTML element's content: the presenter stylesheet, or nothing."""
    return PRESENTER_CSS if on else ""
