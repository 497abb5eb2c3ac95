"""Golden answers: what the API answered, request by request, before a change of structure.

The requests are those the API documents: every GET without a path parameter, and every example
of every POST operation in the OpenAPI spec (``/docs`` shows the same), as JSON and, where the
operation offers it, as CSV. ``python -m tests.golden.answers`` records them, with the spec, in
``answers.json.gz``; ``tests/test_golden.py`` sends the recorded requests to today's app and
compares. The recording is made once, from the code before the change; re-recording is a
deliberate change of answers, to be said in the commit that does it.
"""

from __future__ import annotations

import csv
import gzip
import io
import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # starlette warns that httpx will be replaced by httpx2
    from fastapi.testclient import TestClient

from olley.api.config import Settings
from olley.api.main import create_app
from olley_shared.vocabulary import RENAMED_FIELDS

GOLDEN = Path(__file__).with_name("answers.json.gz")
PREFIX = "/api/v1"
RELATIVE = 1e-12


@dataclass(frozen=True)
class Case:
    """One documented request: ``name`` is ``METHOD path [example] [csv]``."""

    method: str
    path: str
    example: str | None
    body: Any
    accept: str

    @property
    def name(self) -> str:
        parts = [self.method.upper(), self.path]
        if self.example is not None:
            parts.append(self.example)
        if self.accept == "text/csv":
            parts.append("csv")
        return " ".join(parts)


def documented_cases(spec: dict[str, Any]) -> list[Case]:
    """Every GET without parameters and every example of every POST, JSON then CSV."""
    cases: list[Case] = []
    for path, operations in spec["paths"].items():
        for method, operation in operations.items():
            if operation.get("parameters") or operation.get("deprecated"):
                continue
            offers_csv = any(
                "text/csv" in answer.get("content", {})
                for answer in operation["responses"].values()
            )
            accepts = ["application/json"] + (["text/csv"] if offers_csv else [])
            if method == "get":
                cases += [Case(method, path, None, None, accept) for accept in accepts]
                continue
            content = operation.get("requestBody", {}).get("content", {})
            examples = content.get("application/json", {}).get("examples", {})
            for example, value in examples.items():
                cases += [Case(method, path, example, value["value"], a) for a in accepts]
    return cases


def call(client: TestClient, case: Case) -> tuple[int, Any]:
    """The status and the parsed answer of one request (CSV as rows of cells)."""
    headers = {"accept": case.accept}
    if case.method == "get":
        response = client.get(case.path, headers=headers)
    else:
        response = client.request(case.method, case.path, json=case.body, headers=headers)
    if response.headers.get("content-type", "").startswith("text/csv"):
        return response.status_code, list(csv.reader(io.StringIO(response.text)))
    return response.status_code, json.loads(response.content)


def app_client() -> TestClient:
    return TestClient(create_app(Settings(response_cache_bytes=0)), raise_server_exceptions=False)


def record() -> dict[str, Any]:
    with app_client() as client:
        spec = client.get(f"{PREFIX}/openapi.json").json()
        answers = []
        for case in documented_cases(spec):
            status, answer = call(client, case)
            assert status == 200, (case.name, status, answer)
            answers.append({**case.__dict__, "status": status, "answer": answer})
    golden = {"spec": spec, "answers": answers}
    text = json.dumps(golden, separators=(",", ":"))  # key order is meaning: a sweep's axes
    with open(GOLDEN, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as f:
        f.write(text.encode())
    return golden


def load() -> dict[str, Any]:
    with gzip.open(GOLDEN, "rt", encoding="utf-8") as f:
        golden: dict[str, Any] = json.load(f)
    return golden


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def csv_columns(rows: list[list[str]]) -> dict[str, list[str]]:
    """A CSV answer (rows of cells, a header first) as its columns by name, a renamed column
    (:data:`RENAMED_FIELDS`) under its new name: a CSV may gain columns, and its headers took
    their units, but no column's values may change."""
    header, *body = rows
    return {
        RENAMED_FIELDS.get(name, name): [row[i] for row in body] for i, name in enumerate(header)
    }


def differences(expected: Any, got: Any, where: str = "") -> list[str]:
    """Where ``got`` differs from ``expected``: numbers beyond :data:`RELATIVE`, other values
    at all. A key that ``expected`` lacks is allowed (an answer may grow); a missing one is not.
    CSV cells that both parse as numbers compare as numbers."""
    if isinstance(expected, dict):
        if not isinstance(got, dict):
            return [f"{where}: expected an object, got {type(got).__name__}"]
        found = []
        for key, value in expected.items():
            if key not in got:
                found.append(f"{where}.{key}: missing")
            else:
                found += differences(value, got[key], f"{where}.{key}")
        return found
    if isinstance(expected, list):
        if not isinstance(got, list) or len(got) != len(expected):
            size = len(got) if isinstance(got, list) else type(got).__name__
            return [f"{where}: expected {len(expected)} items, got {size}"]
        found = []
        for i, (a, b) in enumerate(zip(expected, got, strict=True)):
            found += differences(a, b, f"{where}[{i}]")
            if len(found) > 20:
                break
        return found
    if isinstance(expected, str) and isinstance(got, str):
        a, b = _number(expected), _number(got)
        if a is not None and b is not None and expected != got:
            return differences(a, b, where)
        return [] if expected == got else [f"{where}: {expected!r} became {got!r}"]
    if isinstance(expected, bool) or isinstance(got, bool) or expected is None or got is None:
        return (
            []
            if expected == got and type(expected) is type(got)
            else [f"{where}: {expected!r} became {got!r}"]
        )
    if isinstance(expected, int | float) and isinstance(got, int | float):
        if expected == got or (
            math.isfinite(expected)
            and abs(got - expected) <= RELATIVE * max(abs(expected), abs(got))
        ):
            return []
        return [f"{where}: {expected!r} became {got!r}"]
    return [] if expected == got else [f"{where}: {expected!r} became {got!r}"]


if __name__ == "__main__":
    recorded = record()
    print(f"{len(recorded['answers'])} answers written to {GOLDEN}")
