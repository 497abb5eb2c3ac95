"""``olley lecture``: every lecture figure Olley can compute, as PNG and CSV, with an index page.

:func:`write_lecture` writes, into one directory,

- for each figure of :data:`olley.lecture.figures.FIGURES`, in the lecture's order,
  ``NN_slug.png`` (matplotlib, Agg, 900 px wide) and ``NN_slug.csv`` (its data, a header
  ``name [unit]`` per column, full float precision);
- ``worked_examples.csv`` and ``worked_examples.json``: the lecture's worked examples with its
  printed numbers beside Olley's, and Olley's rules on the exercise car;
- ``index.html``: the figures in order (title, note, source, links), then the worked examples.

The output is byte-identical from run to run: matplotlib's defaults are restored and fixed for
the duration (DejaVu Sans, which matplotlib bundles), the PNGs carry no "Software" text chunk, the
road profile is seeded, and nothing depends on the time or the machine. Nothing is downloaded.
The figures are drawn on :class:`matplotlib.figure.Figure` objects and saved with the Agg
renderer, without pyplot, so no display is needed and the global backend is left alone.

References
----------
Lecture MECA0525 "Comfort and road holding" (J.Y. Wong, *Theory of Ground Vehicles*; T.D.
Gillespie, *Fundamentals of Vehicle Dynamics*); ISO 8608:2016; ISO 2631-1:1997; ISO 2631:1978;
SAE J6a.
"""

from __future__ import annotations

import csv
import io
import json
import os
import struct
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib
import matplotlib.style
import numpy as np
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine

from olley.lecture.figures.catalogue import FIGURES
from olley.lecture.figures.common import LectureFigure, Table
from olley.lecture.page import Entry, render_index
from olley.lecture.worked import (
    WORKED_CSV_HEADERS,
    olley_rule_verdicts,
    pitch_bounce_values,
    quarter_car_values,
    worked_csv_rows,
    worked_examples_json,
)

__all__ = ["FIGURES", "INDEX_HTML", "Entry", "write_lecture"]

WORKED_CSV = "worked_examples.csv"
WORKED_JSON = "worked_examples.json"
INDEX_HTML = "index.html"

STYLE: dict[str, Any] = {
    "font.family": "sans-serif",
    "font.sans-serif": ["DejaVu Sans"],
    "mathtext.fontset": "dejavusans",
    "font.size": 10.0,
    "axes.titlesize": 10.0,
    "axes.labelsize": 10.0,
    "axes.grid": True,
    "axes.grid.which": "both",
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "legend.fontsize": 8.5,
    "legend.framealpha": 0.92,
    "lines.linewidth": 1.6,
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "figure.facecolor": "white",
    "savefig.facecolor": "white",
    "svg.hashsalt": "olley-lecture",
    "path.simplify": True,
}
"""matplotlib settings of every figure, on top of matplotlib's own defaults (the user's
matplotlibrc is ignored, so the files do not depend on the machine)."""


def _cell(value: object) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    raise TypeError(f"cannot write {value!r} to a CSV")


def _csv_text(headers: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(headers)
    writer.writerows([_cell(value) for value in row] for row in rows)
    return buffer.getvalue()


def table_csv(table: Table) -> str:
    """The CSV text of a figure's table: the header row, then one row per sample."""
    rows = [list(row) for row in zip(*table.columns, strict=True)]
    return _csv_text(table.headers, rows)


def _write_text(path: Path, text: str) -> None:
    path.write_text(text, encoding="utf-8", newline="\n")


def _png_size(path: Path) -> tuple[int, int]:
    with path.open("rb") as f:
        header = f.read(24)
    if header[:8] != b"\x89PNG\r\n\x1a\n" or header[12:16] != b"IHDR":
        raise ValueError(f"{path} is not a PNG")
    width, height = struct.unpack(">II", header[16:24])
    return int(width), int(height)


def _save_png(fig: Figure, path: Path, title: str, source: str) -> None:
    fig.suptitle(title, fontsize=12.5, fontweight="bold")
    fig.text(
        0.995,
        0.004,
        f"{source} · computed with Olley",
        ha="right",
        va="bottom",
        fontsize=7.5,
        color="0.4",
    )
    engine = fig.get_layout_engine()
    if isinstance(engine, ConstrainedLayoutEngine):  # room at the bottom for the source line
        engine.set(rect=(0.0, 0.025, 1.0, 0.975))
    _freeze_layout(fig)
    fig.savefig(path, format="png", metadata={"Software": None})


def _freeze_layout(fig: Figure) -> None:
    """Run the layout engine once, then fix every axes at its position rounded to whole pixels.

    The constrained layout solves its constraints with kiwisolver, whose result varies in the
    last bits from one process to the next (measured: 1 run in 10 or 20 moved an axes by
    2e-16 of the figure, which changed the antialiasing of a few pixels of a line). Rounded to
    pixels, the positions are the same on every run, and so are the PNGs.
    """
    fig.draw_without_rendering()
    width_px, height_px = (float(v) for v in fig.get_size_inches() * fig.dpi)
    boxes = [(ax, ax.get_position()) for ax in fig.axes]
    fig.set_layout_engine("none")
    for ax, box in boxes:
        x0, x1 = (round(v * width_px) / width_px for v in (box.x0, box.x1))
        y0, y1 = (round(v * height_px) / height_px for v in (box.y0, box.y1))
        ax.set_position((x0, y0, x1 - x0, y1 - y0))


def _write_figure(number: int, figure: LectureFigure, out: Path) -> Entry:
    stem = f"{number:02d}_{figure.slug}"
    fig, table = figure.build()
    png = out / f"{stem}.png"
    _save_png(fig, png, f"{number}. {figure.title}", figure.source)
    _write_text(out / f"{stem}.csv", table_csv(table))
    width, height = _png_size(png)
    return Entry(
        number=number,
        slug=figure.slug,
        title=figure.title,
        note=figure.note,
        source=figure.source,
        slide=figure.slide,
        png=png.name,
        csv=f"{stem}.csv",
        width_px=width,
        height_px=height,
    )


def write_lecture(
    out_dir: str | os.PathLike[str], figures: Sequence[LectureFigure] = FIGURES
) -> list[Entry]:
    """Write every lecture figure (PNG and CSV), the worked examples and ``index.html``.

    Parameters
    ----------
    out_dir : path
        Output directory; created if needed. Files of the same names are overwritten, others
        are left alone.
    figures : sequence of LectureFigure
        The figures, in order (default: all of :data:`olley.lecture.figures.FIGURES`).

    Returns
    -------
    list of Entry
        The figures written, in order.

    Notes
    -----
    matplotlib's defaults plus :data:`STYLE` apply while the figures are drawn and saved
    (``matplotlib.style.context(..., after_reset=True)``); the caller's settings are restored
    afterwards.

    References
    ----------
    Lecture MECA0525 "Comfort and road holding"; see :mod:`olley.lecture.figures` for the slide
    and the textbook figure behind each figure.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    with matplotlib.style.context(STYLE, after_reset=True):
        entries = [
            _write_figure(number, figure, out) for number, figure in enumerate(figures, start=1)
        ]
    quarter_car, pitch_bounce, rules = (
        quarter_car_values(),
        pitch_bounce_values(),
        olley_rule_verdicts(),
    )
    _write_text(
        out / WORKED_CSV,
        _csv_text(WORKED_CSV_HEADERS, worked_csv_rows((*quarter_car, *pitch_bounce))),
    )
    worked = worked_examples_json(quarter_car, pitch_bounce, rules)
    _write_text(out / WORKED_JSON, json.dumps(worked, indent=2, ensure_ascii=False) + "\n")
    _write_text(
        out / INDEX_HTML,
        render_index(entries, quarter_car, pitch_bounce, rules, WORKED_CSV, WORKED_JSON),
    )
    return entries
