"""The Explore tab's runs, for one browser tab: its callbacks, its sweeps and the current
design's point.

:func:`run_sweep` is the sweep's data path: one ``POST /half-car/sweep`` answered in the request,
or, for a large grid, a background job that it follows (``GET`` its status for the progress bar,
then its result) and deletes at the end, also when a newer sweep makes it stale. The
:class:`Explorer` wires the widgets of :mod:`olley_ui.explore.panel` and runs two latest-wins
workers: one for the sweeps (a new sweep makes the old one stale: its job is deleted, a late
answer is dropped) and one for the current design's point, asked for once the sliders rest. Its
sliders are the session's: "Apply" hands a design to the session, which sets them as a preset
does.
"""

from __future__ import annotations

import contextlib
import html
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any

from olley_shared.schemas.sweep import HalfCarSweepRequest, HalfCarSweepResponse

from olley_ui import setup as su
from olley_ui import sliders as sl
from olley_ui.client import ApiError, OlleyApi
from olley_ui.explore.carpet import (
    CHART_HEIGHT_PX,
    Carpet,
    carpet_traces,
    changed_parameters,
    chart_axes,
    chart_data,
    chart_scales,
    chart_series,
    chart_title,
    current_design,
    make_carpet,
)
from olley_ui.explore.inputs import (
    PARAMETER_LABELS,
    SweepInputError,
    SweepInputs,
    current_request,
    default_axis,
    sweep_request,
)
from olley_ui.explore.panel import (
    ExploreGui,
    design_html,
    front_options,
    legend_html,
    read_inputs,
    show_axis,
    status_html,
    summary_text,
)
from olley_ui.worker import LatestWinsWorker

POLL_S = 0.2
"""How often a background job's progress is asked for [s]."""
REST_S = 0.25
"""The current design's point is asked for once the sliders have rested this long [s]."""


class SweepFailed(ApiError):
    """A background sweep failed in the API (the message is the API's)."""


def run_sweep(
    api: OlleyApi,
    request: HalfCarSweepRequest,
    is_stale: Callable[[], bool] = lambda: False,
    on_progress: Callable[[float], None] | None = None,
) -> HalfCarSweepResponse | None:
    """The API's answer to ``request``; None when ``is_stale()`` turned true meanwhile.

    ``request.run == "foreground"``: one request (a late answer is dropped). ``"background"``:
    the job is submitted and its status polled every :data:`POLL_S`, ``on_progress`` getting
    its progress (0 to 1); the job is deleted at the end, done (its result fetched), failed or
    stale (cancelled).

    Raises
    ------
    ApiError
        ``ApiRejected``/``ApiUnavailable`` as any request; :class:`SweepFailed` when the job
        failed in the API.
    """
    if is_stale():
        return None
    if request.run == "foreground":
        answer = api.half_car_sweep(request)
        return None if is_stale() else answer
    job = api.submit_half_car_sweep(request)
    try:
        while True:
            if is_stale():
                return None
            status = api.job_status(job.status_url)
            if on_progress is not None:
                on_progress(status.progress)
            if status.state == "failed":
                raise SweepFailed(f"The API's sweep failed: {status.error or 'no reason given'}")
            if status.state == "done" and status.result_url is not None:
                result = api.half_car_job_result(status.result_url)
                return None if is_stale() else result
            time.sleep(POLL_S)
    finally:
        with contextlib.suppress(ApiError):
            api.delete_job(job.status_url)


# --- One tab's explorer -----------------------------------------------------------------------


@dataclass(frozen=True)
class SweepJob:
    """One click of Run: the grid's request and the current design's."""

    inputs: SweepInputs
    request: HalfCarSweepRequest
    current: HalfCarSweepRequest
    clicked_at: float


class Explorer:
    """The Explore tab of one browser tab: its widgets' callbacks and its two workers.

    ``client`` gives ``atomic()`` and ``flush()`` (a viser ClientHandle); ``get_setup`` the
    tab's setup; ``apply`` sets the sliders to a design (its values by setup path).
    """

    def __init__(
        self,
        widgets: ExploreGui,
        *,
        api: OlleyApi,
        client: Any,
        get_setup: Callable[[], su.Setup],
        apply: Callable[[Mapping[str, float]], None],
        name: str = "olley-explore",
    ) -> None:
        self.w = widgets
        self.api = api
        self.client = client
        self._get_setup = get_setup
        self._apply = apply
        self._lock = threading.RLock()
        self.carpet: Carpet | None = None
        self.selected: int | None = None
        self.sweeps_drawn = 0
        """How many sweeps were drawn (for tests)."""
        self._running = False
        """A sweep is on its way: its "Sweeping…" line stays until it is drawn."""
        setup = get_setup()
        self._mirrored = (setup.speed_m_s, setup.iso8608.road_class)
        self.worker: LatestWinsWorker[SweepJob] = LatestWinsWorker(self._sweep, name=name)
        self.marker_worker: LatestWinsWorker[su.Setup] = LatestWinsWorker(
            self._follow, name=f"{name}-current"
        )
        w = widgets
        for i in (0, 1):
            w.parameters[i].on_update(self._parameter_callback(i))
        w.run_button.on_click(lambda _e: self.run())
        w.front_dropdown.on_update(self._on_pick)
        w.apply_button.on_click(lambda _e: self.apply_front(self.selected))
        w.optimum_button.on_click(lambda _e: self.apply_optimum())

    def close(self) -> None:
        """Stop the workers (a running background job is deleted)."""
        self.worker.stop()
        self.marker_worker.stop()

    # --- the widgets ---

    def _parameter_callback(self, i: int) -> Callable[[Any], None]:
        def on_update(event: Any) -> None:
            if getattr(event, "client", None) is None:
                return
            path = PARAMETER_LABELS[self.w.parameters[i].value]
            count = int(self.w.counts[i].value)
            show_axis(self.w, i, default_axis(self._get_setup(), path, count))

        return on_update

    def setup_changed(self, setup: su.Setup) -> None:
        """The tab's setup changed: follow its road and speed, and move the current design's
        point once the sliders rest."""
        speed, road_class = setup.speed_m_s, setup.iso8608.road_class
        with self._lock:
            if speed != self._mirrored[0]:
                self.w.speed.value = sl.SLIDER_BY_PATH["speed_m_s"].to_display(speed)
            if road_class != self._mirrored[1] and setup.psd_kind == "iso8608":
                self.w.road.value = self.w.class_labels[road_class]
            self._mirrored = (speed, road_class)
        if self.carpet is not None:
            self.marker_worker.submit(setup)

    def run(self) -> None:
        """Start a sweep of the widgets' inputs (the older one, if any, is dropped)."""
        setup = self._get_setup()
        try:
            inputs = read_inputs(self.w)
            job = SweepJob(
                inputs,
                sweep_request(setup, inputs),
                current_request(setup, inputs),
                time.perf_counter(),
            )
        except SweepInputError as error:
            self.w.status_html.content = status_html("error", html.escape(str(error)))
            return
        with self._lock:
            self._running = True
            self.w.progress.value = 100.0  # animated: indeterminate until a job says its share
            self.w.progress.visible = True
            self.w.status_html.content = status_html(
                "running", f"Sweeping {job.request.grid_size()} designs…"
            )
        self.worker.submit(job)

    def _on_pick(self, event: Any) -> None:
        if getattr(event, "client", None) is None:  # the options of a new sweep
            return
        carpet = self.carpet
        if carpet is None or not carpet.front:
            return
        options = front_options(carpet)
        value = self.w.front_dropdown.value
        if value in options:
            with self._lock:
                self.selected = options.index(value)
                self._draw_markers(carpet)

    def apply_front(self, k: int | None) -> None:
        """Set the sliders to the k-th design of the front."""
        carpet = self.carpet
        if carpet is not None and carpet.front and k is not None:
            self._apply(dict(carpet.front_design(k).values))

    def apply_optimum(self) -> None:
        """Set the sliders to the optimum."""
        carpet = self.carpet
        if carpet is not None and carpet.optimum is not None:
            self._apply(dict(carpet.optimum.values))

    # --- the sweeps (the worker's thread) ---

    def _progress(self, job: SweepJob, share: float, is_stale: Callable[[], bool]) -> None:
        if is_stale():
            return
        n = job.request.grid_size()
        with self._lock:
            if share <= 0.0:  # (the API counts whole chunks: none is done yet)
                self.w.progress.value = 100.0
                text = f"Background job: {n} designs, started…"
            else:
                self.w.progress.value = min(100.0, max(2.0, 100.0 * share))
                text = f"Background job: {100 * share:.0f} % of {n} designs…"
            self.w.status_html.content = status_html("running", text)

    def _sweep(self, job: SweepJob, is_stale: Callable[[], bool]) -> None:
        try:
            answer = run_sweep(
                self.api, job.request, is_stale, lambda p: self._progress(job, p, is_stale)
            )
            if answer is None:
                return  # a newer sweep: it shows its own progress
            current = self.api.half_car_sweep(job.current)
        except ApiError as error:
            if not is_stale():
                with self._lock:
                    self._running = False
                    self.w.progress.visible = False
                    self.w.status_html.content = status_html(
                        "error", html.escape(str(error)), "The carpet keeps the last sweep."
                    )
            return
        if is_stale():
            return
        carpet = make_carpet(
            job.request, job.inputs, answer, current, time.perf_counter() - job.clicked_at
        )
        with self._lock, self.client.atomic():
            self.carpet = carpet
            self.selected = 0 if carpet.front else None
            self._draw(carpet)
            self._running = False
            self.w.progress.visible = False
            self.sweeps_drawn += 1
        self.client.flush()
        self.marker_worker.submit(self._get_setup())  # (the sliders may have moved meanwhile)

    def _draw(self, carpet: Carpet) -> None:
        """Draw a new sweep: the chart is made again (its series are new), the rest updated."""
        w = self.w
        traces = carpet_traces(carpet, self.selected)
        old = w.chart
        order = old.order
        with w.tab:
            w.chart = self.client.gui.add_uplot(
                data=chart_data(traces),
                series=chart_series(traces),
                scales=chart_scales(carpet),
                axes=chart_axes(),
                title=chart_title(carpet.inputs),
                legend={"show": False},
                cursor={"show": False},
                height=CHART_HEIGHT_PX,
                padding=(6, 14, 0, 0),
                order=order,
            )
        old.remove()
        w.legend_html.content = legend_html(carpet)
        text, detail = summary_text(carpet)
        w.status_html.content = status_html("done", text, detail)
        options = front_options(carpet)
        w.front_dropdown.options = options
        w.front_dropdown.value = options[0]
        w.apply_button.disabled = not carpet.front
        w.optimum_button.disabled = carpet.optimum is None
        w.design_html.content = design_html(carpet, self.selected)

    def _draw_markers(self, carpet: Carpet) -> None:
        """Move the markers (the same series: the data alone changes)."""
        self.w.chart.data = chart_data(carpet_traces(carpet, self.selected))
        self.w.design_html.content = design_html(carpet, self.selected)

    # --- the current design's point (the marker worker's thread) ---

    def _follow(self, setup: su.Setup, is_stale: Callable[[], bool]) -> None:
        carpet = self.carpet
        if carpet is None:
            return
        changed = changed_parameters(carpet, setup)
        if changed:
            with self._lock:
                if self.carpet is carpet and carpet.current is not None:
                    self.carpet = replace(carpet, current=None)
                    self._draw_markers(self.carpet)
                    words = ", ".join(changed)
                    if self._running:
                        return
                    self.w.status_html.content = status_html(
                        "stale",
                        f"The car changed since this sweep ({html.escape(words)}): run the "
                        "sweep again to see the current design on it.",
                    )
            return
        request = current_request(setup, carpet.inputs)
        if carpet.current is not None and all(
            carpet.current.values[p] == su.get_value(setup, p) for p in carpet.paths
        ):
            return
        deadline = time.perf_counter() + REST_S
        while time.perf_counter() < deadline:
            if is_stale():
                return
            time.sleep(0.01)
        try:
            answer = self.api.half_car_sweep(request)
        except ApiError:
            return  # (the status banner says when the API is down)
        if is_stale():
            return
        with self._lock, self.client.atomic():
            if self.carpet is not carpet:
                return  # a newer sweep came meanwhile
            self.carpet = replace(carpet, current=current_design(answer, carpet.inputs))
            self._draw_markers(self.carpet)
            if not self._running:
                text, detail = summary_text(self.carpet)
                self.w.status_html.content = status_html("done", text, detail)
        self.client.flush()
