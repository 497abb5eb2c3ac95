"""One browser tab: the thin layer that wires its widgets, data path, views and animation.

A slider change sets one field of the tab's :class:`~olley_ui.setup.Setup` (by the path the
slider names) and submits the setup to the tab's latest-wins worker. The worker asks the
:class:`~olley_ui.pipeline.Pipeline` for the report (one request), draws the panels it changed
and the new animation in one batch of messages, and, once the setup has rested, asks for the
later sections (a second request: the ride-limiting speed and the parameter study). A newer
setup skips whatever is left of an older one. The Explore tab
(:class:`~olley_ui.explore.runs.Explorer`) runs its sweeps on workers of its own, follows the
setup and hands back a design to apply.
"""

from __future__ import annotations

import contextlib
import html
import threading
import time
import uuid
from collections.abc import Callable, Mapping
from typing import Any, Final

import viser
from olley_shared.schemas.presets import Preset
from olley_shared.schemas.report import REPORT_SECTIONS, ReportSection
from olley_shared.schemas.road import Iso8608ClassOut

from olley_ui import geometry as geo
from olley_ui import layout, share_link, views
from olley_ui import readouts as ro
from olley_ui import report_request as rq
from olley_ui import setup as su
from olley_ui import sliders as sl
from olley_ui.animation import Animation
from olley_ui.client import ApiError, ApiRejected, OlleyApi
from olley_ui.explore.runs import Explorer
from olley_ui.health import HEALTH_INTERVAL_S, HealthMonitor
from olley_ui.lecture_tab import Lecture
from olley_ui.pipeline import Answer, Pipeline
from olley_ui.scene import CarScene, RenderMode
from olley_ui.viser_internals import run_javascript
from olley_ui.worker import LatestWinsWorker

LATER_IDLE_S = 0.25
"""The later sections (the ride-limiting speed, a search of some 30 ms in the API, and the
parameter study) are asked for once the setup has rested this long after its report was drawn
[s]: while a slider is dragged they would compete with the next report for the API's cores."""
CORE_SECTIONS: Final[tuple[ReportSection, ...]] = tuple(
    s for s in REPORT_SECTIONS if s not in ("random_response", "limits", "tires", "ride_limit")
)
"""The sections whose refusal the status banner says (the Road & comfort tab says its own)."""


class Session:
    """Everything of one browser tab."""

    def __init__(
        self,
        client: viser.ClientHandle,
        *,
        api: OlleyApi,
        monitor: HealthMonitor,
        render_mode: RenderMode,
        public_url: str,
    ) -> None:
        """``api`` and ``monitor`` are the dashboard's, shared by its tabs; ``render_mode`` is
        the tab's to start with; ``public_url`` the dashboard's URL (for a share link when the
        page's own is not known)."""
        self.client = client
        self.api = api
        self.monitor = monitor
        self.public_url = public_url
        self.alive = True
        self._lock = threading.RLock()
        self.setup = su.Setup()
        self.presets: list[Preset] = []
        self.iso_classes: list[Iso8608ClassOut] = []
        self.page_url: str | None = None
        self.motion_scale = 1.0
        self.answer: Answer | None = None
        """The last answer drawn."""
        self.updates_applied = 0
        self._changed_at: float | None = None
        self._status: tuple[Any, ...] = ()

        shared, problems = self._read_page_setup()
        if shared is not None:
            self.setup = shared
        self.gui = layout.make_gui(client, self.setup, render_mode, self.motion_scale)
        self._wire()
        v = self.setup.vehicle
        self.scene = CarScene(
            client.scene, geo.car_drawing(v.front_axle_to_cg_m, v.rear_axle_to_cg_m)
        )
        self.scene.configure_rendering(render_mode)
        self.scene.set_motion_scale_note(self.motion_scale)
        self._set_camera(self.setup.model)
        if problems:
            self._notify("Some link parameters were ignored", "; ".join(problems))
        views.draw_speed_line(self.gui, self.setup, None)

        self.pipeline = Pipeline(api)
        self.animation = Animation(client, self.scene, self._lock, render_mode, self.motion_scale)
        self.worker: LatestWinsWorker[su.Setup] = LatestWinsWorker(
            self._compute, name=f"olley-worker-{client.client_id}"
        )
        self.explorer = Explorer(
            self.gui.explore,
            api=api,
            client=client,
            get_setup=lambda: self.setup,
            apply=self.apply_design,
            name=f"olley-explore-{client.client_id}",
        )
        self.lecture = Lecture(
            self.gui.lecture,
            client=client,
            charts=self.gui.charts,
            apply_step=self.apply_tour_step,
            report=self._current_report,
        )
        monitor.add_listener(self._on_health)
        if monitor.up is False:
            self._set_status("down", monitor.message, self._down_detail())
        threading.Thread(target=self._load_lists, daemon=True).start()
        self.worker.submit(self.setup)

    def close(self) -> None:
        """Stop this tab's threads (the browser tab closed)."""
        self.alive = False
        self.monitor.remove_listener(self._on_health)
        self.worker.stop()
        self.explorer.close()
        self.animation.stop()

    # --- the page's URL (share links) --------------------------------------------------------

    def _read_page_setup(self) -> tuple[su.Setup | None, list[str]]:
        """Read the page's URL in the browser (the websocket request does not carry it).

        viser strips the query from the websocket URL, so the dashboard asks the page: a small
        script stores ``window.location.href`` in the tab's localStorage under a one-time key,
        and the server reads that key back with viser's localStorage API.
        """
        key = f"olley-href-{uuid.uuid4().hex}"
        script = (
            "try{localStorage.setItem('viser-user:" + key + "', window.location.href)}catch(e){}"
        )
        href: str | None = None
        for _ in range(3):  # the script and the read travel in order; retry if the page lags
            run_javascript(self.client, script)
            try:
                href = self.client.local_storage.get_item(key, timeout=1.5)
            except Exception:  # an old browser or a closed tab: no share link
                href = None
            if href is not None:
                break
            time.sleep(0.2)
        with contextlib.suppress(Exception):
            self.client.local_storage.remove_item(key)
        if not href:
            return None, []
        self.page_url = href.split("?")[0].split("#")[0]
        query = href.split("?", 1)[1].split("#")[0] if "?" in href else ""
        if not query:
            return None, []
        setup, problems = share_link.setup_from_query(query)
        self.motion_scale = share_link.motion_scale_from_query(query)
        return setup, problems

    def share_url(self) -> str:
        """The URL that reopens this tab's setup."""
        base = self.page_url or self.public_url
        query = share_link.setup_to_query(self.setup, motion_scale=self.motion_scale)
        return f"{base}?{query}" if query else base

    # --- widgets ------------------------------------------------------------------------------

    def _wire(self) -> None:
        g = self.gui
        for path, handle in g.sliders.items():
            handle.on_update(self._slider_callback(path, handle))
        for path, dropdown in g.choices.items():
            dropdown.on_update(self._choice_callback(path, dropdown))
        g.preset_dropdown.on_update(self._on_preset)
        g.random_button.on_click(self._on_drive_random)
        g.study_curve_dropdown.on_update(lambda _e: self._redraw(views.draw_study))
        g.playback_dropdown.on_update(self._on_playback)
        g.pause_checkbox.on_update(self._on_pause)
        g.motion_slider.on_update(self._on_motion_scale)
        g.light_checkbox.on_update(self._on_light)
        g.share_button.on_click(self._on_share)

    def _slider_callback(self, path: str, handle: Any) -> Callable[[viser.GuiEvent[Any]], None]:
        spec = sl.SLIDER_BY_PATH[path]

        def on_update(event: viser.GuiEvent[Any]) -> None:
            if event.client is None:  # set by the server (preset, share link): not a user move
                return
            self._change(lambda s: su.set_value(s, path, spec.to_si(handle.value)))

        return on_update

    def _choice_callback(self, path: str, dropdown: Any) -> Callable[[viser.GuiEvent[Any]], None]:
        def on_update(event: viser.GuiEvent[Any]) -> None:
            if event.client is None:
                return
            value = layout.choice_value(path, dropdown.value)
            if path == "tire_force_source":
                self._change(lambda s: su.with_tire_source(s, value))  # type: ignore[arg-type]
            else:
                self._change(lambda s: su.set_value(s, path, value))

        return on_update

    def _change(self, edit: Callable[[su.Setup], su.Setup]) -> None:
        """Apply a user's change to the setup and compute it (the newest change wins)."""
        self._changed_at = time.perf_counter()
        self.animation.hold()
        with self._lock:
            model = self.setup.model
            self.setup = edit(self.setup)
            setup = self.setup
        if setup.model != model:
            self._set_camera(setup.model)
        layout.show_road_widgets(self.gui, setup)
        views.draw_speed_line(self.gui, setup, self.answer)
        views.draw_class_line(self.gui, self.iso_classes, setup)
        self.worker.submit(setup)
        self.explorer.setup_changed(setup)

    def _on_drive_random(self, _event: viser.GuiEvent[Any]) -> None:
        self.gui.choices["road_kind"].value = su.ROAD_LABELS["random"]
        self._change(lambda s: su.set_value(s, "road_kind", "random"))

    def _on_playback(self, _event: viser.GuiEvent[Any]) -> None:
        self.animation.playback_speed = layout.PLAYBACK_SPEEDS.get(
            self.gui.playback_dropdown.value, 1.0
        )

    def _on_pause(self, _event: viser.GuiEvent[Any]) -> None:
        self.animation.paused = bool(self.gui.pause_checkbox.value)

    def _on_motion_scale(self, _event: viser.GuiEvent[Any]) -> None:
        self.motion_scale = float(self.gui.motion_slider.value)
        self.animation.set_motion_scale(self.motion_scale)

    def _on_light(self, _event: viser.GuiEvent[Any]) -> None:
        mode: RenderMode = "light" if self.gui.light_checkbox.value else "full"
        self.animation.render_mode = mode
        self.scene.configure_rendering(mode)

    def _on_share(self, _event: viser.GuiEvent[Any]) -> None:
        url = self.share_url()
        self.gui.share_text.value = url
        quoted = url.replace("\\", "\\\\").replace("'", "\\'")
        run_javascript(
            self.client,
            "try{history.replaceState(null,'','" + quoted + "')}catch(e){}"
            "try{navigator.clipboard&&navigator.clipboard.writeText('" + quoted + "')}catch(e){}",
        )
        self._notify("Share link", "The link is in the address bar and in the Link field.")

    def _on_preset(self, event: viser.GuiEvent[Any]) -> None:
        if event.client is None:
            return
        name = self.gui.preset_dropdown.value
        preset = next((p for p in self.presets if p.name == name), None)
        if preset is not None:
            self.apply_preset(preset)

    def apply_preset(self, preset: Preset) -> None:
        """Fill every slider with the preset's half car (the road and speed stay)."""
        self._changed_at = time.perf_counter()
        with self._lock:
            self.setup = su.setup_from_half_car(
                preset.half_car, preset.roll_frequency_hz, self.setup
            )
            setup = self.setup
        layout.show_setup(self.gui, setup)
        self._say_preset(preset)
        self.worker.submit(setup)
        self.explorer.setup_changed(setup)

    def apply_design(self, values: Mapping[str, float]) -> None:
        """Set the sliders to a design of the Explore tab (its values by setup path; the setup
        keeps them exact, the sliders show them on their steps)."""
        self._changed_at = time.perf_counter()
        with self._lock:
            self.setup = su.set_values(self.setup, values)
            setup = self.setup
        layout.show_setup(self.gui, setup)
        self.worker.submit(setup)
        self.explorer.setup_changed(setup)

    def apply_tour_step(self, preset_key: str | None, values: Mapping[str, Any]) -> None:
        """Set the dashboard up for a step of the Lecture tour: the preset's car (by key), then
        the step's values by setup path, as one change of the user's (one recompute); the
        sliders, the pickers and the preset picker show it."""
        preset = next((p for p in self.presets if p.key == preset_key), None)

        def edit(setup: su.Setup) -> su.Setup:
            if preset is not None:
                setup = su.setup_from_half_car(preset.half_car, preset.roll_frequency_hz, setup)
            return su.set_values(setup, values)

        self._change(edit)
        layout.show_setup(self.gui, self.setup)
        if preset is not None:
            self.gui.preset_dropdown.value = preset.name
            self._say_preset(preset)

    def _say_preset(self, preset: Preset) -> None:
        """The preset's description under the preset picker."""
        self.gui.preset_html.content = (
            f'<div style="{ro.FONT}font-size:11.5px;color:#4b5563;padding:0 2px 4px">'
            f"{html.escape(preset.description)}</div>"
        )

    def _current_report(self) -> Any:
        """The API's report of the current setup (None while it is being computed)."""
        answer = self.answer
        return answer.report if answer is not None and answer.setup == self.setup else None

    def _load_lists(self) -> None:
        """The ISO 8608 classes and the presets, from the API (once per tab)."""
        if not self.iso_classes:
            with contextlib.suppress(ApiError):
                self.iso_classes = self.api.iso8608_classes()
                views.draw_class_line(self.gui, self.iso_classes, self.setup)
        try:
            presets = self.api.presets().presets
        except ApiError:
            return
        self.presets = presets
        options = ["(choose a preset)", *(p.name for p in presets)]
        self.gui.preset_dropdown.options = options
        self.gui.preset_dropdown.value = options[0]

    def _set_camera(self, model: su.ModelKind = "half") -> None:
        """The side view of the half car; a three-quarter front view of the full car (its roll
        and its far wheels show)."""
        cam = self.client.camera
        cam.up_direction = (0.0, 0.0, 1.0)
        if model == "full":
            cam.position = (4.6, -4.6, 2.6)
            cam.look_at = (0.0, 0.0, 2.9)
        else:
            cam.position = (0.3, -7.4, 3.0)
            cam.look_at = (0.0, 0.0, 2.15)

    def _notify(self, title: str, body: str) -> None:
        with contextlib.suppress(Exception):
            self.client.add_notification(title, body, auto_close_seconds=6.0)

    # --- status -------------------------------------------------------------------------------

    def _down_detail(self) -> str:
        kept = (
            "The dashboard keeps showing the last computed setup"
            if self.answer is not None
            else "Nothing could be computed yet"
        )
        return f"{kept} and reconnects by itself (checking every {HEALTH_INTERVAL_S:g} s)."

    def _set_status(
        self,
        kind: ro.StatusKind,
        text: str,
        detail: str = "",
        latency_ms: float | None = None,
        updates: int | None = None,
    ) -> None:
        key = (kind, text, detail, None if latency_ms is None else round(latency_ms), updates)
        if self._status == key:
            return
        self._status = key
        self.gui.status_html.content = ro.status_html(kind, text, detail, latency_ms, updates)

    def _on_health(self, up: bool, message: str) -> None:
        if not self.alive:
            return
        if up:
            self._set_status("ok", f"Connected to {message} — recomputing…")
            if not self.presets:
                threading.Thread(target=self._load_lists, daemon=True).start()
            self.worker.submit(self.setup)
        else:
            self._set_status("down", message, self._down_detail())

    def _say_error(self, error: ApiError) -> None:
        if isinstance(error, ApiRejected):
            self._set_status(
                "rejected", error.message, "The animation and the curves keep the last valid setup."
            )
        else:
            self.monitor.report_down(str(error))
            self._set_status("down", str(error), self._down_detail())

    # --- computing (the worker thread) ---------------------------------------------------------

    def _compute(self, setup: su.Setup, is_stale: Callable[[], bool]) -> None:
        if not self.alive:
            return
        t0 = time.perf_counter()
        changed_at = self._changed_at  # (none, or a later one, for a first setup or a retry)
        start = changed_at if changed_at is not None and changed_at <= t0 else t0
        try:
            answer = self.pipeline.report(setup)
        except ApiError as error:
            if not is_stale():
                self._say_error(error)
                self.animation.release()
            return
        if is_stale() or not self.alive:
            return  # the newer setup's computation releases the animation
        self._show(answer)
        elapsed_ms = 1000.0 * (time.perf_counter() - start)
        self.updates_applied += 1
        refused = answer.refusal(*CORE_SECTIONS)
        with self._lock, self.client.atomic():
            if refused:
                self._set_status(
                    "rejected",
                    " ".join(sorted({r.message for r in refused})),
                    "The parts the API refused keep the last valid setup.",
                )
            else:
                self._set_status(
                    "ok",
                    f"Connected to {self.api.base_url}",
                    "",
                    elapsed_ms,
                    self.updates_applied,
                )
        self.animation.release()
        self.client.flush()  # the answers and the status go out in one batch

        if self.pipeline.needs(setup, rq.LATER_SECTIONS) and self._rest(LATER_IDLE_S, is_stale):
            try:
                later = self.pipeline.later(setup)
            except ApiError as error:
                if not is_stale():
                    self._say_error(error)
                return
            if not is_stale() and self.alive:
                self._show(later)
                self.client.flush()

    def _show(self, answer: Answer) -> None:
        """Draw what ``answer`` changed, with the new animation (the caller flushes: the batch
        goes out as one)."""
        with self._lock, self.client.atomic():
            views.draw(self.gui, answer)
            sim, full = answer.report.simulation, answer.report.full_car_simulation
            # (A switch of model brings or drops the full car's simulation: play the other.)
            if answer.setup.model == "full":
                if full is not None and "full_car_simulation" in answer.changed:
                    self.animation.play_full(answer.setup, full)
            elif sim is not None and {"simulation", "full_car_simulation"} & answer.changed:
                self.animation.play(answer.setup, sim)
            pb = answer.report.pitch_bounce
            if "pitch_bounce" in answer.changed and pb is not None:
                self.scene.set_centres(
                    [(m.oscillation_centre_m, m.character, m.frequency_hz) for m in pb.modes]
                )
            views.draw_speed_line(self.gui, self.setup, answer)
            self.answer = answer

    def _redraw(self, draw: Callable[[layout.Gui, Answer], None]) -> None:
        """Draw one panel again from the last answer (a view choice, not a new setup)."""
        answer = self.answer
        if answer is not None:
            with self._lock:
                draw(self.gui, answer)

    def _rest(self, duration_s: float, is_stale: Callable[[], bool]) -> bool:
        """Wait while the setup rests; False as soon as a newer setup comes (or the tab closes)."""
        deadline = time.perf_counter() + duration_s
        while time.perf_counter() < deadline:
            if is_stale() or not self.alive:
                return False
            time.sleep(0.01)
        return not is_stale() and self.alive
