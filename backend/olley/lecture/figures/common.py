"""What every lecture figure shares: the figure and table types, the lecture's fixed inputs
(speeds, seed, tire and bump values) and the drawing helpers (no physics).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import NDArray

from olley.physics.quarter_car import (
    magnitude_and_phase,
)

FloatArray = NDArray[np.float64]
Cell = float | int | str
ColumnValues = Sequence[Cell] | NDArray[np.float64] | NDArray[np.int64]

FIGURE_WIDTH_IN = 9.0
"""Width of every figure [in]; at :data:`FIGURE_DPI` it is 900 px."""
FIGURE_DPI = 100
"""Resolution of the PNGs [dot/in]."""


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


def mark_frequencies(ax: Axes, frequencies: Sequence[tuple[str, float]]) -> None:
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


def magnitude_of(values: NDArray[np.complex128]) -> FloatArray:
    magnitude, _ = magnitude_and_phase(values)
    return magnitude
