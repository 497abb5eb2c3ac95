"""The dashboard's data path: a setup in, the API's typed answers out (no viser, no threads).

One slider change is one ``POST /half-car/report``. :class:`Pipeline` keeps the last report of
its tab and asks only for the sections whose inputs the change moved
(``olley_shared.schemas.report.SECTION_INPUTS``: a tire slider asks for the tire table alone, a
spring for everything that depends on the vehicle), then merges them into what it has
(``SECTION_FIELDS``). The slow and the large parts (the ride-limiting speed, a search over
speeds; the parameter study) are a second report, asked for once the sliders rest
(:meth:`Pipeline.later`). So a change makes at most two requests, and none when it moves nothing
the API computes. With the full car the same report carries its sections too (its modes, curves,
random response and simulation), so the full car keeps to the same two requests.

Every section of an :class:`Answer` belongs to the same setup: a report is one request, and the
merged sections did not depend on what changed.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from olley_shared.schemas.report import (
    REPORT_SECTIONS,
    SECTION_FIELDS,
    HalfCarReport,
    HalfCarReportRequest,
    ReportSection,
    SectionRefusal,
    section_include,
)
from pydantic import ValidationError

from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui.client import ApiRejected, OlleyApi

REPORT_PATH = "/half-car/report"


@dataclass(frozen=True)
class Answer:
    """What the API says about one setup."""

    setup: su.Setup
    report: HalfCarReport
    """Every section asked for so far, each of this setup (null where not asked or refused)."""
    changed: frozenset[ReportSection]
    """The sections that this answer brought or dropped (the others are those of the answer
    before)."""
    requests: int
    """How many requests it took: 1, or 0 when the setup moved nothing the API computes."""

    def refusal(self, *sections: ReportSection) -> list[SectionRefusal]:
        """The API's refusals of these sections for this setup."""
        return [r for r in self.report.refused if r.section in sections]


def section_key(request: HalfCarReportRequest, section: ReportSection) -> str:
    """The part of ``request`` that ``section``'s answer depends on, as JSON."""
    return request.model_dump_json(include=section_include(section))


def _rejected(error: ValidationError) -> ApiRejected:
    """A request that the shared schema refuses before it is sent, said as the API says it."""
    first = error.errors()[0]
    where = ".".join(str(p) for p in ("body", *first["loc"]))
    return ApiRejected(422, f"{where}: {first['msg']}", REPORT_PATH)


class Pipeline:
    """The report of one tab's setup, section by section, from one API.

    Not thread-safe: one tab's worker thread calls it.
    """

    def __init__(self, api: OlleyApi) -> None:
        self._api = api
        self._keys: dict[ReportSection, str] = {}
        """For each section in hand, the inputs it was computed for (:func:`section_key`)."""
        self._fields: dict[str, Any] = {}
        self._refused: dict[ReportSection, SectionRefusal] = {}
        self._valid: frozenset[ReportSection] = frozenset()
        """The sections of the last answer."""

    def report(self, setup: su.Setup) -> Answer:
        """The slider path's sections of ``setup`` (every one but the later ones).

        Raises
        ------
        ApiError
            ``ApiRejected`` with the API's message when it refuses the request (or the shared
            schema does, before it is sent), ``ApiUnavailable`` when it cannot be reached.
        """
        return self._ask(setup, rq.SLIDER_SECTIONS)

    def later(self, setup: su.Setup) -> Answer:
        """The later sections of ``setup`` (the ride-limiting speed, the parameter study): the
        second request of a change, once the sliders rest."""
        return self._ask(setup, rq.LATER_SECTIONS)

    def needs(self, setup: su.Setup, sections: Iterable[ReportSection]) -> list[ReportSection]:
        """The sections of ``sections`` whose answer for ``setup`` is not in hand."""
        return self._plan(setup, sections)[1]

    def _plan(
        self, setup: su.Setup, sections: Iterable[ReportSection]
    ) -> tuple[HalfCarReportRequest, list[ReportSection], dict[ReportSection, str]]:
        """The setup's whole request, the sections of ``sections`` to ask for, and every
        section's key for this setup."""
        try:
            request = rq.report_request(setup, REPORT_SECTIONS)
        except ValidationError as error:
            raise _rejected(error) from None
        keys = {s: section_key(request, s) for s in request.sections}
        wanted = set(sections)
        stale = [s for s in request.sections if s in wanted and self._keys.get(s) != keys[s]]
        return request, stale, keys

    def _ask(self, setup: su.Setup, sections: Iterable[ReportSection]) -> Answer:
        request, stale, keys = self._plan(setup, sections)
        if stale:
            got = self._api.report(request.model_copy(update={"sections": stale}))
            refused = {r.section: r for r in got.refused}
            for section in stale:
                self._keys[section] = keys[section]
                for name in SECTION_FIELDS[section]:
                    self._fields[name] = getattr(got, name)
                if section in refused:
                    self._refused[section] = refused[section]
                else:
                    self._refused.pop(section, None)
        # Only the sections computed for this very setup: the others wait for their request.
        valid = frozenset(s for s, key in keys.items() if self._keys.get(s) == key)
        report = HalfCarReport.model_construct(
            **{name: self._fields.get(name) for s in valid for name in SECTION_FIELDS[s]},
            refused=[r for s, r in self._refused.items() if s in valid],
        )
        changed = frozenset(stale) | (valid ^ self._valid)
        self._valid = valid
        return Answer(setup=setup, report=report, changed=changed, requests=1 if stale else 0)
