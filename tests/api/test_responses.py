"""Answer-format helpers: Accept negotiation and the CSV writer."""

from __future__ import annotations

import pytest
from olley.api.responses import preferred_media_type
from olley.api.services.csv_text import csv_text


@pytest.mark.parametrize(
    ("accept", "expected"),
    [
        (None, "application/json"),
        ("", "application/json"),
        ("*/*", "application/json"),
        ("application/json", "application/json"),
        ("text/csv", "text/csv"),
        ("TEXT/CSV", "text/csv"),
        ("text/csv; charset=utf-8", "text/csv"),
        ("text/csv, application/json", "application/json"),  # tie: JSON
        ("text/csv;q=1, application/json;q=0.9", "text/csv"),
        ("application/json;q=0.2, text/*", "text/csv"),
        ("text/html", "application/json"),
        ("text/csv;q=nan", "application/json"),
        ("text/csv;q=abc, */*;q=0.1", "application/json"),
        (";;;,,,", "application/json"),
    ],
)
def test_preferred_media_type(accept: str | None, expected: str) -> None:
    assert preferred_media_type(accept) == expected


def test_csv_text() -> None:
    text = csv_text({"a_m": [0.1, 2.0], "flag": [True, False], "n": [None, 3]})
    assert text == "a_m,flag,n\n0.1,1,\n2.0,0,3\n"


def test_csv_columns_must_have_one_length() -> None:
    with pytest.raises(ValueError, match="different lengths"):
        csv_text({"a": [1.0], "b": [1.0, 2.0]})
