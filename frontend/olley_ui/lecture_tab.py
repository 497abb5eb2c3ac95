"""The Lecture tab: a guided tour of the lecture, "Your turn" exercises and presenter mode.

:func:`make_lecture_gui` lays out the tab's widgets (the caller has entered the tab);
:class:`Lecture` wires them to the session's callbacks: ``apply_step`` sets the dashboard up for
a step (the preset's car, then the step's values, through the session's own path for a
change, so the sliders move and one recompute happens), ``report`` gives the API's report of
the current setup (None while it is being computed). The steps and the checks are
:mod:`olley_ui.tour` (pure); the presenter mode is :mod:`olley_ui.presenter`.

Opening a plot tab from the server: viser 1.1.1 has no public way (a tab group's and a panel's
props carry their tabs' labels, icons and container ids, the active tab is the page's own dock
state), so the tab presses the plot tab in the page with a keyboard event (Enter on the
``role="tab"`` element with that title, what a keyboard user does) through
:func:`olley_ui.viser_internals.run_javascript`; the step card names the tab in bold too.
"""

from __future__ import annotations

import contextlib
import html
import json
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Final

import viser

from olley_ui import presenter as pr
from olley_ui import readouts as ro
from olley_ui import tour as tr
from olley_ui.plots import Chart
from olley_ui.viser_internals import run_javascript

PREVIOUS: Final = "◀ Previous"
NEXT: Final = "Next ▶"
CHECK: Final = "Check"
SHOW: Final = "Show"
HIGHLIGHT: Final = "#f59e0b"
HIGHLIGHT_BG: Final = "#fef3c7"
ACCENT: Final = "#2f68a8"
INTRO_TITLE: Final = "A guided tour of the lecture"


def goto_label(index: int, step: tr.Step) -> str:
    """The "Go to" option of a step, e.g. ``"6 · Quarter car: natural frequencies"``."""
    return f"{index + 1} · {step.title}"


GOTO_START: Final = "(start)"


SCROLL_DELAY_MS: Final = 700
"""How long after opening the tab the readout is scrolled into view [ms] (the tab renders)."""


def open_tab_script(title: str, readout_id: str | None = None) -> str:
    """The page script that opens the plot tab titled ``title`` (when not open already), then
    scrolls the readout ``readout_id`` into its panel's view (the tire table lies below the
    fold of its tab)."""
    name = json.dumps(title)
    scroll = (
        f"setTimeout(function(){{var r=document.getElementById({json.dumps(readout_id)});"
        "if(r){r.scrollIntoView({block:'nearest',inline:'nearest'});}},"
        f"{SCROLL_DELAY_MS});"
        if readout_id
        else ""
    )
    return (
        "(function(){var t=Array.prototype.find.call("
        "document.querySelectorAll('[role=\"tab\"]'),"
        f"function(e){{return e.getAttribute('title')==={name};}});"
        "if(t&&t.getAttribute('aria-selected')!=='true'){"
        "t.dispatchEvent(new KeyboardEvent('keydown',{key:'Enter',bubbles:true}));}"
        f"{scroll}}})();"
    )


def highlight_css(element_id: str) -> str:
    """A stylesheet that marks the readout with ``element_id`` (an amber outline)."""
    return (
        f"<style>#{element_id}{{outline:3px solid {HIGHLIGHT};outline-offset:2px;"
        f"border-radius:3px;background:{HIGHLIGHT_BG};}}</style>"
    )


def intro_html(n: int) -> str:
    """The card before the first step."""
    return (
        f'<div id="olley-lecture-card" style="{ro.FONT}font-size:13px;color:#111827;'
        'line-height:1.45;padding:2px 4px 4px">'
        f'<div style="color:{ACCENT};font-weight:700;font-size:11px;letter-spacing:0.06em;'
        f'text-transform:uppercase">MECA0525 · Comfort and road holding</div>'
        f'<div style="font-size:15.5px;font-weight:700;margin:2px 0 5px">{INTRO_TITLE}</div>'
        f"<div>{n} steps through the lecture's chapters: road roughness, tire and wheel "
        "non-uniformities, human response, the quarter car, pitch and bounce with Olley's rules, "
        "wheelbase filtering.</div>"
        '<div style="margin-top:5px">Each step sets the dashboard up (a car, a road, a speed), '
        "opens a plot tab and marks a readout "
        f'<span style="outline:2px solid {HIGHLIGHT};background:{HIGHLIGHT_BG};'
        'border-radius:3px;padding:0 3px">like this</span>. Press <b>Next</b> to start; '
        "the sliders stay yours to move.</div></div>"
    )


def step_html(tour: tr.Tour) -> str:
    """The card of the tour's current step: where it is, its text, the slides, what to open and
    what to look at (and the stylesheet that marks that readout)."""
    step = tour.step
    if step is None:
        return intro_html(len(tour.steps))
    readout = tr.READOUTS[step.readout]
    where = (
        "in the floating <b>Readouts</b> panel"
        if readout.place == "Readouts"
        else f"in the <b>{html.escape(readout.place)}</b> tab"
    )
    return (
        f'<div id="olley-lecture-card" data-step="{tour.index + 1}" style="{ro.FONT}'
        'font-size:13px;color:#111827;line-height:1.45;padding:2px 4px 4px">'
        f'<div style="display:flex;justify-content:space-between;color:{ACCENT};'
        'font-weight:700;font-size:11px;letter-spacing:0.06em;text-transform:uppercase">'
        f'<span id="olley-lecture-step">{html.escape(tour.label)}</span>'
        f"<span>{html.escape(step.chapter)}</span></div>"
        f'<div id="olley-lecture-title" style="font-size:15.5px;font-weight:700;'
        f'margin:2px 0 5px">{html.escape(step.title)}</div>'
        f"<div>{html.escape(step.text)}</div>"
        '<div style="margin-top:7px;padding:6px 8px;background:#f3f4f6;border-radius:6px;'
        'font-size:12px;color:#374151">'
        f'<div>Slides <i id="olley-lecture-slide">“{html.escape(step.slide)}”</i></div>'
        f'<div style="margin-top:3px">Plot tab <b id="olley-lecture-tab" style="color:{ACCENT}">'
        f"{html.escape(step.plot_tab)}</b> (opened)</div>"
        '<div style="margin-top:3px">Look at <span id="olley-lecture-readout" '
        f'style="font-weight:700;outline:2px solid {HIGHLIGHT};background:{HIGHLIGHT_BG};'
        f'border-radius:3px;padding:0 3px">{html.escape(readout.label)}</span> {where}</div>'
        f"</div></div>{highlight_css(step.readout)}"
    )


def exercise_html(exercise: tr.Exercise) -> str:
    """The question of an exercise, with its hint and tolerance."""
    hint = (
        f'<div style="color:#4b5563;font-size:11.5px;margin-top:2px">Hint: '
        f"{html.escape(exercise.hint)}</div>"
        if exercise.hint
        else ""
    )
    return (
        f'<div style="{ro.FONT}font-size:12.5px;color:#111827;padding:0 2px">'
        f'<b id="olley-exercise-prompt">{html.escape(exercise.prompt)}</b>'
        f'<span style="color:#6b7280"> · checked to ±{100 * exercise.tolerance:g} % of the '
        f"API's value</span>{hint}</div>"
    )


VERDICT_COLOURS: Final[dict[str, tuple[str, str, str]]] = {
    "right": ("#f0fdf4", "#16a34a", "#14532d"),
    "wrong": ("#fef2f2", "#dc2626", "#7f1d1d"),
    "shown": ("#eff6ff", "#3b82f6", "#1e3a8a"),
    "unreadable": ("#fffbeb", "#f59e0b", "#78350f"),
    "unavailable": ("#fffbeb", "#f59e0b", "#78350f"),
}


def verdict_html(verdict: tr.Verdict | None) -> str:
    """The outcome of a check (nothing before one)."""
    if verdict is None:
        return ""
    bg, border, fg = VERDICT_COLOURS.get(verdict.kind, VERDICT_COLOURS["shown"])
    title = {"right": "Right", "wrong": "Wrong", "shown": "Computed"}.get(verdict.kind, "")
    head = f"<b>{title}.</b> " if title else ""
    text = verdict.message
    return (
        f'<div id="olley-exercise-verdict" data-verdict="{verdict.kind}" style="{ro.FONT}'
        f"font-size:12.5px;background:{bg};border:1px solid {border};border-left:5px solid "
        f'{border};color:{fg};border-radius:6px;padding:5px 8px;margin:2px 0">'
        f"{head}{html.escape(text)}</div>"
    )


PRESENTER_NOTE: Final = (
    f'<div style="{ro.FONT}font-size:11.5px;color:#6b7280;padding:2px">For a projector: '
    "larger text in every panel, chart lines twice as thick, larger axis labels (this "
    "browser tab only).</div>"
)


@dataclass
class LectureGui:
    """The handles of the Lecture tab's widgets."""

    card_html: Any
    nav: Any
    goto: Any
    exercise_folder: Any
    exercise_html: Any
    question: Any
    answer: Any
    check: Any
    verdict_html: Any
    presenter_checkbox: Any
    style_html: Any


def make_lecture_gui(gui: Any, steps: tuple[tr.Step, ...] = tr.STEPS) -> LectureGui:
    """Build the Lecture tab's widgets (the caller has entered the tab)."""
    card = gui.add_html(intro_html(len(steps)))
    nav = gui.add_button_group("Tour", (PREVIOUS, NEXT), hint="The previous or the next step.")
    goto = gui.add_dropdown(
        "Go to step",
        [GOTO_START, *(goto_label(i, s) for i, s in enumerate(steps))],
        initial_value=GOTO_START,
        hint="Jump to a step of the tour (it sets the dashboard up as Next does).",
    )
    folder = gui.add_folder("Your turn", expand_by_default=True, visible=False)
    with folder:
        question = gui.add_dropdown("Question", ["-"], initial_value="-")
        prompt = gui.add_html("")
        answer = gui.add_text(
            "Your answer",
            "",
            hint="A number, with a decimal point or comma (e.g. 1.04 or 1,04).",
        )
        check = gui.add_button_group("", (CHECK, SHOW))
        verdict = gui.add_html("")
    gui.add_divider()
    presenter_checkbox = gui.add_checkbox(
        "Presenter mode",
        False,
        hint="Larger fonts and thicker chart lines, for a projector.",
    )
    gui.add_html(PRESENTER_NOTE)
    style = gui.add_html("")
    return LectureGui(
        card_html=card,
        nav=nav,
        goto=goto,
        exercise_folder=folder,
        exercise_html=prompt,
        question=question,
        answer=answer,
        check=check,
        verdict_html=verdict,
        presenter_checkbox=presenter_checkbox,
        style_html=style,
    )


class Lecture:
    """The Lecture tab of one browser tab: the tour, the exercises and presenter mode."""

    def __init__(
        self,
        widgets: LectureGui | None,
        *,
        client: viser.ClientHandle,
        charts: Mapping[str, Chart],
        apply_step: Callable[[str | None, Mapping[str, Any]], None],
        report: Callable[[], Any],
        steps: tuple[tr.Step, ...] = tr.STEPS,
    ) -> None:
        """``apply_step(preset_key, values)`` sets the dashboard up; ``report()`` is the API's
        report of the current setup, or None while it is being computed."""
        self.widgets = widgets
        self.client = client
        self.apply_step = apply_step
        self.report = report
        self.tour = tr.Tour(steps)
        self.presenter = pr.Presenter(charts)
        self._lock = threading.Lock()
        if widgets is None:  # (a layout without the tab)
            return
        widgets.nav.on_click(self._on_nav)
        widgets.goto.on_update(self._on_goto)
        widgets.question.on_update(self._on_question)
        widgets.check.on_click(self._on_check)
        widgets.presenter_checkbox.on_update(self._on_presenter)

    # --- the tour ---------------------------------------------------------------------------

    def go(self, index: int) -> tr.Step:
        """Go to step ``index``: set the dashboard up, open its plot tab, show its card."""
        with self._lock:
            step = self.tour.go(index)
            self.apply_step(step.preset, step.setup_values)
            w = self.widgets
            if w is not None:
                w.card_html.content = step_html(self.tour)
                label = goto_label(self.tour.index, step)
                if w.goto.value != label:
                    w.goto.value = label
                self._show_exercises(step)
            run_javascript(self.client, open_tab_script(step.plot_tab, step.readout))
            return step

    def _on_nav(self, event: viser.GuiEvent[Any]) -> None:
        if event.client is None:
            return
        value = event.target.value
        if value == NEXT:
            if self.tour.at_end:
                with contextlib.suppress(Exception):
                    self.client.add_notification(
                        "End of the tour",
                        "That was the last step: Go to step jumps back to any of them.",
                        auto_close_seconds=5.0,
                    )
                return
            self.go(self.tour.index + 1)
        elif value == PREVIOUS and self.tour.index > 0:
            self.go(self.tour.index - 1)

    def restart(self) -> None:
        """Back to the tour's introduction (the setup stays as it is)."""
        with self._lock:
            self.tour.index = -1
            w = self.widgets
            if w is not None:
                w.card_html.content = step_html(self.tour)
                w.exercise_folder.visible = False

    def _on_goto(self, event: viser.GuiEvent[Any]) -> None:
        if event.client is None:  # set by the server (Next, Previous)
            return
        value = self.widgets.goto.value if self.widgets is not None else GOTO_START
        if value == GOTO_START:
            self.restart()
            return
        for i, step in enumerate(self.tour.steps):
            if goto_label(i, step) == value and i != self.tour.index:
                self.go(i)
                return

    # --- Your turn --------------------------------------------------------------------------

    def _show_exercises(self, step: tr.Step) -> None:
        w = self.widgets
        assert w is not None
        w.exercise_folder.visible = bool(step.exercises)
        if not step.exercises:
            return
        options = [e.name for e in step.exercises]
        w.question.options = options
        w.question.value = options[0]
        w.question.visible = len(options) > 1
        self._show_question(step.exercises[0])

    def _show_question(self, exercise: tr.Exercise) -> None:
        w = self.widgets
        assert w is not None
        w.exercise_html.content = exercise_html(exercise)
        unit = "" if exercise.unit in ("", "-") else f" [{exercise.unit}]"
        w.answer.label = f"Your answer{unit}"
        w.answer.value = ""
        w.verdict_html.content = ""

    def exercise(self) -> tr.Exercise | None:
        """The exercise on show (None when the step has none)."""
        step = self.tour.step
        if step is None or not step.exercises:
            return None
        value = self.widgets.question.value if self.widgets is not None else None
        return next((e for e in step.exercises if e.name == value), step.exercises[0])

    def _on_question(self, event: viser.GuiEvent[Any]) -> None:
        if event.client is None:
            return
        exercise = self.exercise()
        if exercise is not None:
            self._show_question(exercise)

    def computed(self, exercise: tr.Exercise) -> float | None:
        """The API's value of ``exercise`` for the current setup (None while computing)."""
        report = self.report()
        return None if report is None else tr.report_value(report, exercise.source)

    def _on_check(self, event: viser.GuiEvent[Any]) -> None:
        if event.client is None:
            return
        exercise = self.exercise()
        w = self.widgets
        if exercise is None or w is None:
            return
        computed = self.computed(exercise)
        if event.target.value == SHOW:
            verdict = tr.show(exercise, computed)
        else:
            verdict = tr.check(exercise, str(w.answer.value), computed)
        w.verdict_html.content = verdict_html(verdict)

    # --- presenter mode ---------------------------------------------------------------------

    def set_presenter(self, on: bool) -> None:
        """Presenter mode on or off (see :mod:`olley_ui.presenter`)."""
        w = self.widgets
        with self.client.atomic():
            if w is not None:
                w.style_html.content = pr.stylesheet(on)
            self.presenter.set(on)

    def _on_presenter(self, _event: viser.GuiEvent[Any]) -> None:
        if self.widgets is not None:
            self.set_presenter(bool(self.widgets.presenter_checkbox.value))
