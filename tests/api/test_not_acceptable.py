"""An ``Accept`` header that admits none of an operation's answer types gets a 406 naming them.

Every documented request (the golden cases: each GET and each POST example) is sent with
headers an operation cannot serve, and with headers it can. The reference is RFC 9110 §12.5.1:
a type takes the quality of the most specific range that matches it, and q=0 means "not
acceptable"; no header accepts anything.
"""

from __future__ import annotations

from typing import Any

import pytest
from olley.api.main import create_app
from olley.api.responses import acceptable

from tests.golden.answers import Case, documented_cases

CASES = {
    (case.method, case.path): case
    for case in documented_cases(create_app().openapi())
    if case.accept == "application/json"
}
CSV_OPERATIONS = {
    (c.method, c.path) for c in documented_cases(create_app().openapi()) if c.accept == "text/csv"
}


def _send(client: Any, case: Case, accept: str) -> Any:
    return client.request(case.method, case.path, json=case.body, headers={"accept": accept})


@pytest.mark.parametrize("key", sorted(CASES), ids=lambda k: f"{k[0].upper()} {k[1]}")
def test_xml_is_refused_with_the_types_offered(client: Any, key: tuple[str, str]) -> None:
    response = _send(client, CASES[key], "application/xml")
    assert response.status_code == 406, response.text
    message = response.json()["message"]
    assert "application/json" in message
    assert ("text/csv" in message) == (key in CSV_OPERATIONS)


@pytest.mark.parametrize("key", sorted(CASES), ids=lambda k: f"{k[0].upper()} {k[1]}")
def test_csv_is_served_where_offered_and_refused_elsewhere(
    client: Any, key: tuple[str, str]
) -> None:
    response = _send(client, CASES[key], "text/csv")
    if key in CSV_OPERATIONS:
        assert response.status_code == 200 and response.headers["content-type"].startswith(
            "text/csv"
        )
    else:
        assert response.status_code == 406, response.text


@pytest.mark.parametrize(
    "accept",
    ["*/*", "application/*", "application/json", "text/html,application/xhtml+xml,*/*;q=0.8"],
)
def test_what_a_browser_or_a_script_sends_is_answered(client: Any, accept: str) -> None:
    case = CASES["post", "/api/v1/quarter-car/modes"]
    assert _send(client, case, accept).status_code == 200


def test_q_zero_on_the_type_itself_wins_over_a_wildcard(client: Any) -> None:
    case = CASES["post", "/api/v1/quarter-car/modes"]
    assert _send(client, case, "application/json;q=0, */*").status_code == 406


@pytest.mark.parametrize(
    ("accept", "offered", "expected"),
    [
        (None, ["application/json"], True),
        ("", ["application/json"], True),
        ("text/*", ["application/json", "text/csv"], True),
        ("text/*", ["application/json"], False),
        ("application/json;q=0", ["application/json"], False),
        ("application/json;q=0, application/*;q=0.5", ["application/json"], False),
        ("application/*;q=0, application/json", ["application/json"], True),
        ("*/*;q=0", ["application/json"], False),
        ("image/png, text/csv;q=0.1", ["application/json", "text/csv"], True),
    ],
)
def test_acceptable_follows_rfc_9110(
    accept: str | None, offered: list[str], expected: bool
) -> None:
    assert acceptable(accept, offered) is expected


def test_the_406_is_documented_on_every_operation() -> None:
    for path, operations in create_app().openapi()["paths"].items():
        for method, operation in operations.items():
            assert "406" in operation["responses"], f"{method.upper()} {path}"
