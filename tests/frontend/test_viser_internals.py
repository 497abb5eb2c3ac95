"""Pins the private viser behaviour that ``olley_ui.viser_internals`` relies on.

A real viser server and a websocket client that speaks viser's subprotocol and, as viser's page
does, sends its camera first (viser counts a client as connected from then on): the JavaScript that
``run_javascript`` queues for a client reaches that client's connection (msgpack keeps the
source as its UTF-8 bytes), and only that client's.
"""

from __future__ import annotations

import threading
import time
import uuid

import msgspec
import pytest
import viser
from olley_ui.viser_internals import run_javascript
from websockets.sync.client import connect

from tests.e2e.harness import free_port

CAMERA = {
    "type": "ViewerCameraMessage",
    "wxyz": [1.0, 0.0, 0.0, 0.0],
    "position": [0.0, 0.0, 5.0],
    "fov": 1.0,
    "near": 0.01,
    "far": 100.0,
    "image_height": 600,
    "image_width": 800,
    "look_at": [0.0, 0.0, 0.0],
    "up_direction": [0.0, 0.0, 1.0],
}


def _frames(url: str, stop_after_s: float) -> bytes:
    got = b""
    with connect(url, subprotocols=[f"viser-v{viser.__version__}"], open_timeout=10) as ws:  # type: ignore[list-item]
        ws.send(msgspec.msgpack.encode(CAMERA))
        deadline = time.monotonic() + stop_after_s
        while time.monotonic() < deadline:
            try:
                frame = ws.recv(timeout=0.2)
            except TimeoutError:
                continue
            got += frame if isinstance(frame, bytes) else frame.encode()
    return got


@pytest.mark.slow  # a real viser server and a websocket client: about 4 s
def test_javascript_reaches_the_one_client_it_is_for() -> None:
    port = free_port()
    server = viser.ViserServer(host="127.0.0.1", port=port, verbose=False)
    needle = f"window.__olleyPin = '{uuid.uuid4().hex}'"
    connected: list[int] = []

    def on_connect(client: viser.ClientHandle) -> None:
        connected.append(client.client_id)
        if len(connected) == 1:
            run_javascript(client, needle)

    server.on_client_connect(on_connect)
    try:
        url = f"ws://127.0.0.1:{port}"
        first = _frames(url, 2.0)
        second: list[bytes] = []
        t = threading.Thread(target=lambda: second.append(_frames(url, 2.0)))
        t.start()
        t.join(10)
        assert len(connected) == 2
        assert needle.encode() in first
        assert needle.encode() not in second[0]
    finally:
        server.stop()
