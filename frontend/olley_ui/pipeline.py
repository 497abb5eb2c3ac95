"""The dashboard's data path: a setup in, the API's typed answers out (no viser, no threads).

One slider change is one ``POST /half-car/report``. :class:`Pipeline` keeps the last report of
its tab and asks only for the sections whose inputs the change moved
(``olley_shared.schemas.report.SECTION_INPUTS``: a tire slider asks for the tire table alone, a
spring for everything that depends on the vehicle), then merges them into what it has
(``SECTION_FIELDS``). The slow and the large parts (the ride-limiting speed, a search over
speeds; the parameter study) are a second report, asked for once the sliders rest
(:meth:`Pipeline.later`). So a change makes at most two requests, and none when it moves nothing
the API computes.

Every section of an :class:`Answer` belongs to the same setup: a report is one request, and the
merged sections did not depend on what changed.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from olley_shared.schemas.full_car import FullCarModesResponse
from olley_shared.schemas.report import (
    REPORT_SECTIONS,
    SECTION_FIELDS,
    SECTION_INPUTS,
    HalfCarReport,
    HalfCarReportRequest,
    ReportSection,
    SectionRefusal,
)
from pydantic import BaseModel, ValidationError

from olley_ui import state as st
from olley_ui.client import ApiRejected, OlleyApi

REPORT_PATH = "/half-car/report"


@dataclass(frozen=True)
class FullCarAnswer:
    """What the full-car endpoints say about one setup (its model is the full car)."""

    modes: FullCarModesResponse
    """``/full-car/modes``: the roll frequency, the roll-stiffness split, Olley's rules."""
    simulation: BaseModel
    """``/full-car/simulate`` (a ``FullCarSimulationResponse``: its signals are read by name)."""
    modes_changed: bool
    simulation_changed: bool


@dataclass(frozen=True)
class Answer:
    """What the API says about one setup."""

    setup: st.Setup
    report: HalfCarReport
    """Every section asked for so far, each of this setup (null where not asked or refused)."""
    changed: frozenset[ReportSection]
    """The sections that this answer brought or dropped (the others are those of the answer
    before)."""
    requests: int
    """How many requests it took: 1, or 0 when the setup moved nothing the API computes (with
    the full car, up to 2 more: its modes and its simulation, each when its input moved)."""
    full: FullCarAnswer | None = None
    """The full car's answers when the setup's model is the full car."""
    full_changed: bool = False
    """Whether the full car's answers differ from the previous answer's (or came or went)."""

    def refusal(self, *sections: ReportSection) -> list[SectionRefusal]:
        """The API's refusals of these sections for this setup."""
        return [r for r in self.report.refused if r.section in sections]


def section_key(request: HalfCarReportRequest, section: ReportSection) -> str:
    """The part of ``request`` that ``section``'s answer depends on, as JSON."""
    return request.model_dump_json(include=set(SECTION_INPUTS[section]))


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
        self._full_keys: tuple[str, str] | None = None
        """The full car's modes and simulation requests of the last full answer (as JSON)."""
        self._full: FullCarAnswer | None = None

    def report(self, setup: st.Setup) -> Answer:
        """The slider path's sections of ``setup`` (every one but the later ones).

        Raises
        ------
        ApiError
            ``ApiRejected`` with the API's message when it refuses the request (or the shared
            schema does, before it is sent), ``ApiUnavailable`` when it cannot be reached.
        """
        answer = self._ask(setup, st.SLIDER_SECTIONS)
        if setup.model != "full":
            changed = self._full is not None
            self._full, self._full_keys = None, None
            return dataclasses.replace(answer, full_changed=changed)
        full, requests = self._ask_full(setup)
        return dataclasses.replace(
            answer,
            full=full,
            full_changed=full.modes_changed or full.simulation_changed,
            requests=answer.requests + requests,
        )

    def _ask_full(self, setup: st.Setup) -> tuple[FullCarAnswer, int]:
        """The full car's modes and simulation of ``setup``: each asked for only when its
        request differs from the last one's."""
        try:
            vehicle = st.full_car_vehicle(setup)
            sim_request = st.full_car_simulation_request(setup)
        except ValidationError as error:
            raise _rejected(error) from None
        keys = (vehicle.model_dump_json(), sim_request.model_dump_json())
        old, old_keys = self._full, self._full_keys
        requests = 0
        if old is not None and old_keys is not None and old_keys[0] == keys[0]:
            modes = old.modes
        else:
            modes = self._api.full_car_modes(vehicle)
            requests += 1
        if old is not None and old_keys is not None and old_keys[1] == keys[1]:
            simulation = old.simulation
        else:
            simulation = self._api.full_car_simulate(sim_request)
            requests += 1
        full = FullCarAnswer(
            modes=modes,
            simulation=simulation,
            modes_changed=old is None or modes is not old.modes,
            simulation_changed=old is None or simulation is not old.simulation,
        )
        self._full, self._full_keys = full, keys
        return full, requests

    def later(self, setup: st.Setup) -> Answer:
        """The later sections of ``setup`` (the ride-limiting speed, the parameter study): the
        second request of a change, once the sliders rest."""
        return self._ask(setup, st.LATER_SECTIONS)

    def needs(self, setup: st.Setup, sections: Iterable[ReportSection]) -> list[ReportSection]:
        """The sections of ``sections`` whose answer for ``setup`` is not in hand."""
        return self._plan(setup, sections)[1]

    def _plan(
        self, setup: st.Setup, sections: Iterable[ReportSection]
    ) -> tuple[HalfCarReportRequest, list[ReportSection], dict[ReportSection, str]]:
        """The setup's whole request, the sections of ``sections`` to ask for, and every
        section's key for this setup."""
        try:
            request = st.report_request(setup, REPORT_SECTIONS)
        except ValidationError as error:
            raise _rejected(error) from None
        keys = {s: section_key(request, s) for s in request.sections}
        wanted = set(sections)
        stale = [s for s in request.sections if s in wanted and self._keys.get(s) != keys[s]]
        return request, stale, keys

    def _ask(self, setup: st.Setup, sections: Iterable[ReportSection]) -> Answer:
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
