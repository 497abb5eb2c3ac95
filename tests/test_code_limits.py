"""The code's own limits: no module over 900 lines, no function over 80 (docstrings and
decorators count), and no issue numbers in the code, its tests, benchmarks or examples (history
lives in git)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SOURCES = sorted(p for top in ("backend", "frontend", "shared") for p in (REPO / top).rglob("*.py"))
MAX_MODULE_LINES = 900
MAX_FUNCTION_LINES = 80
ISSUE_NUMBER = re.compile(r"\b[Ii]ssues? ?#?\d+|\(#\d+\)")


def _relative(path: Path) -> str:
    return str(path.relative_to(REPO))


def _function_lengths(text: str) -> list[tuple[str, int]]:
    lengths = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            assert node.end_lineno is not None
            start = min([node.lineno, *(d.lineno for d in node.decorator_list)])
            lengths.append((node.name, node.end_lineno - start + 1))
    return lengths


def test_the_walk_finds_the_three_packages() -> None:
    names = {_relative(p).split("/")[0] for p in SOURCES}
    assert names == {"backend", "frontend", "shared"} and len(SOURCES) > 100


@pytest.mark.parametrize("path", SOURCES, ids=_relative)
def test_modules_and_functions_stay_short(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    assert len(text.splitlines()) <= MAX_MODULE_LINES, f"{len(text.splitlines())} lines"
    long = [(name, n) for name, n in _function_lengths(text) if n > MAX_FUNCTION_LINES]
    assert not long, f"functions over {MAX_FUNCTION_LINES} lines: {long}"


def test_the_length_counts_decorators_and_docstrings() -> None:
    body = "\n".join(f"    x{i} = {i}" for i in range(78))
    text = f'@decorator\ndef f():\n    """Doc."""\n{body}\n'
    assert _function_lengths(text) == [("f", 81)]


def test_no_issue_numbers_in_code_tests_benchmarks_or_examples() -> None:
    roots = ("backend", "frontend", "shared", "tests", "benchmarks", "examples", "docs")
    files = [p for root in roots for p in (REPO / root).rglob("*") if p.suffix in (".py", ".md")]
    files.append(REPO / "README.md")
    found = [
        f"{_relative(p)}:{n}: {line.strip()}"
        for p in files
        for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), start=1)
        if ISSUE_NUMBER.search(line) and p != Path(__file__)
    ]
    assert not found, "\n".join(found)
