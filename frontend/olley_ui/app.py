"""The Olley dashboard: a viser app that is a client of the Olley REST API.

``run(host, port, api_url)`` serves the dashboard (``olley ui``). Each browser tab gets its own
:class:`~olley_ui.session.Session`, with its own GUI (``client.gui``), scene (``client.scene``),
setup, request worker and animation thread, so students in one class never move each other's
sliders. The modules, by responsibility:

- :mod:`olley_ui.setup`: the setup, held in the shared request models, its fields by path;
- :mod:`olley_ui.sliders`: the sliders, each a field of the setup with its unit and range;
- :mod:`olley_ui.share_link`: the setup as a URL query string and back;
- :mod:`olley_ui.report_request`: the setup's report request (the one request of a change);
- :mod:`olley_ui.layout`: the widgets (``make_gui`` returns their handles);
- :mod:`olley_ui.pipeline`: setup in, the API's typed report out (one request per change);
- :mod:`olley_ui.views`: one drawing function per panel;
- :mod:`olley_ui.animation`: the car driving the simulation;
- :mod:`olley_ui.explore`: the Explore tab's design sweep: its inputs and requests
  (``inputs``), its carpet of comfort against road holding (``carpet``), its widgets
  (``panel``), and its runs (``runs``: foreground or a background job, the newest wins; designs
  applied to the sliders);
- :mod:`olley_ui.session`: one tab, wiring the others together;
- :mod:`olley_ui.health`, :mod:`olley_ui.client`, :mod:`olley_ui.viser_internals`.

Every number shown comes from the API over HTTP, parsed with the shared schemas.

Environment: ``OLLEY_UI_RENDER=light|full`` sets the default render mode of new tabs (light:
no environment map, no shadows; for software WebGL). Each tab can switch it in "View".
"""

from __future__ import annotations

import contextlib
import os
import threading

import viser

from olley_ui.client import OlleyApi
from olley_ui.health import HealthMonitor
from olley_ui.scene import RenderMode
from olley_ui.session import Session


def default_render_mode() -> RenderMode:
    """The render mode of new tabs: ``OLLEY_UI_RENDER`` (``light`` or ``full``), else full."""
    value = os.environ.get("OLLEY_UI_RENDER", "full").strip().lower()
    return "light" if value == "light" else "full"


class DashboardApp:
    """The viser server, the API client and the sessions of every connected tab."""

    def __init__(
        self, host: str, port: int, api_url: str, render_mode: RenderMode | None = None
    ) -> None:
        self.api = OlleyApi(api_url)
        self.monitor = HealthMonitor(self.api)
        self.render_mode: RenderMode = render_mode or default_render_mode()
        client_host = "127.0.0.1" if host in ("0.0.0.0", "::", "") else host
        self.public_url = f"http://{client_host}:{port}/"
        self.sessions: dict[int, Session] = {}
        self._lock = threading.Lock()
        self.server = viser.ViserServer(host=host, port=port, label="Olley", verbose=False)
        self.server.scene.set_up_direction("+z")
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)

    def _on_connect(self, client: viser.ClientHandle) -> None:
        session = Session(
            client,
            api=self.api,
            monitor=self.monitor,
            render_mode=self.render_mode,
            public_url=self.public_url,
        )
        with self._lock:
            self.sessions[client.client_id] = session

    def _on_disconnect(self, client: viser.ClientHandle) -> None:
        with self._lock:
            session = self.sessions.pop(client.client_id, None)
        if session is not None:
            session.close()

    def stop(self) -> None:
        """Stop every session, the health check and the server."""
        with self._lock:
            sessions = list(self.sessions.values())
            self.sessions.clear()
        for s in sessions:
            s.close()
        self.monitor.stop()
        self.server.stop()
        self.api.close()


def run(host: str, port: int, api_url: str, render_mode: RenderMode | None = None) -> None:
    """Serve the dashboard on ``host:port`` as a client of the API at ``api_url``.

    ``render_mode`` is the default of new tabs (each tab can switch); ``None`` reads
    ``OLLEY_UI_RENDER``. Blocks until Ctrl-C (KeyboardInterrupt) or SIGTERM.
    """
    import signal

    app = DashboardApp(host, port, api_url, render_mode)
    client_host = "127.0.0.1" if host in ("0.0.0.0", "::") else host
    print(
        f"Olley dashboard on http://{client_host}:{port} (API {api_url}, "
        f"render mode {app.render_mode})",
        flush=True,
    )
    stop = threading.Event()

    def _term(signum: int, frame: object) -> None:
        stop.set()

    with contextlib.suppress(ValueError):  # not the main thread (tests)
        signal.signal(signal.SIGTERM, _term)
    try:
        while not stop.is_set():
            stop.wait(0.5)
    except KeyboardInterrupt:
        pass
    finally:
        app.stop()
