"""CSV text of named columns: what every CSV answer is written with (no web import)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import orjson


def _cells(column: Sequence[Any]) -> list[str]:
    """The CSV cells of one column: numbers in shortest round-trip form, booleans 1/0,
    None or non-finite as empty cells."""
    if not column:
        return []
    if isinstance(column[0], bool):
        return ["" if value is None else "1" if value else "0" for value in column]
    # orjson writes a list of numbers in C ("[1.0,2.5,null]"): split it rather than repr each.
    try:
        cells = orjson.dumps(list(column))[1:-1].decode().split(",")
    except TypeError:
        cells = []
    if len(cells) != len(column) or any('"' in cell for cell in cells[:1]):
        return [str(value) if value is not None else "" for value in column]
    return [cell if cell != "null" else "" for cell in cells]


def csv_text(columns: Mapping[str, Sequence[Any]]) -> str:
    """CSV text: a header line of the column names, then one row per index.

    Numbers are written in their shortest round-trip form, booleans as 1/0, None (and any
    non-finite number) as an empty cell. Every column must have the same length.
    """
    names = list(columns)
    lengths = {len(column) for column in columns.values()}
    if len(lengths) > 1:
        raise ValueError(f"CSV columns of different lengths: {sorted(lengths)}")
    cells = [_cells(column) for column in columns.values()]
    lines = [",".join(names)]
    lines.extend(map(",".join, zip(*cells, strict=True)))
    return "\n".join(lines) + "\n"
