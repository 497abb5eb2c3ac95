"""Every documented request gets the answer it got when the golden file was recorded.

The reference is ``tests/golden/answers.json.gz`` (see :mod:`tests.golden.answers`): each GET
and each POST example of the OpenAPI spec, answered by the code before a change of structure.
Numbers must agree to 1e-12 relative; an answer may gain fields but not lose or change any;
the spec may gain operations, schemas and properties, but keeps every one it had.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from tests.golden import answers as g

GOLDEN = g.load()


@pytest.fixture(scope="module")
def client() -> Iterator[Any]:
    with g.app_client() as test_client:
        yield test_client


@pytest.mark.parametrize("recorded", GOLDEN["answers"], ids=lambda r: g.Case(**{
    k: r[k] for k in ("method", "path", "example", "body", "accept")}).name)  # fmt: skip
def test_the_answer_is_the_recorded_one(client: Any, recorded: dict[str, Any]) -> None:
    case = g.Case(**{k: recorded[k] for k in ("method", "path", "example", "body", "accept")})
    status, answer = g.call(client, case)
    assert status == recorded["status"], answer
    expected = recorded["answer"]
    if case.accept == "text/csv":
        expected, answer = g.csv_columns(expected), g.csv_columns(answer)
    found = g.differences(expected, answer)
    assert not found, "\n".join(found[:20])


def test_every_documented_request_has_a_golden_answer() -> None:
    """A new example or operation is recorded too, so the file stays the whole documented API
    (a new one is added by recording it on the code before the next change)."""
    from olley.api.main import create_app

    names = {g.Case(**{k: r[k] for k in ("method", "path", "example", "body", "accept")}).name
             for r in GOLDEN["answers"]}  # fmt: skip
    current = {case.name for case in g.documented_cases(create_app().openapi())}
    assert not names - current, f"documented once, no longer: {sorted(names - current)}"


def _properties(schema: dict[str, Any]) -> set[str]:
    found = set(schema.get("properties", {}))
    for key in ("allOf", "anyOf", "oneOf"):
        for part in schema.get(key, []):
            found |= _properties(part)
    return found


RETIRED_SCHEMAS = {"HTTPValidationError": "FastAPI's 422 body, which the job operations once "
                   "documented; every operation's 422 is Olley's ErrorResponse",
                   "ValidationError": "an item of HTTPValidationError"}  # fmt: skip
"""Schemas the spec dropped on purpose, with why: no answer of the API ever had them."""


def test_the_spec_only_grows() -> None:
    from olley.api.main import create_app

    before, now = GOLDEN["spec"], create_app().openapi()
    for path, operations in before["paths"].items():
        assert path in now["paths"], f"{path} is gone"
        for method, operation in operations.items():
            assert method in now["paths"][path], f"{method.upper()} {path} is gone"
            assert now["paths"][path][method]["operationId"] == operation["operationId"]
    schemas_before, schemas_now = before["components"]["schemas"], now["components"]["schemas"]
    for name, schema in schemas_before.items():
        if name in RETIRED_SCHEMAS:
            continue
        assert name in schemas_now, f"schema {name} is gone"
        lost = _properties(schema) - _properties(schemas_now[name])
        assert not lost, f"schema {name} lost {sorted(lost)}"
