"""The one error a service raises on purpose: an input the schema allows but the answer cannot.

It is plain Python (no web import): :mod:`olley.api.middleware.errors` turns it into a 422 whose
message names the field, and a Dask worker's task can raise it (it pickles with its location).
"""

from __future__ import annotations

from collections.abc import Sequence

Loc = Sequence[str | int]


class InputError(Exception):
    """An invalid request the schema cannot see (e.g. a cap from the settings): answered 422.

    Parameters
    ----------
    loc : sequence of str or int
        Where, e.g. ``("body", "duration_s")``.
    message : str
        What is wrong, naming the unit and the bound, e.g. ``"must be ≤ 10 s (got 20)"``.
    error_type : str
        A short machine-readable type, default ``"value_error"``.
    """

    def __init__(self, loc: Loc, message: str, error_type: str = "value_error") -> None:
        super().__init__(message)
        self.loc = tuple(loc)
        self.message = message
        self.error_type = error_type

    def __reduce__(self) -> tuple[type[InputError], tuple[Loc, str, str]]:
        # picklable with its location, so it crosses from a Dask worker's task intact
        return (InputError, (self.loc, self.message, self.error_type))
