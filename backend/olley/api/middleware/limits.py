"""Request-body size limit: a pure ASGI middleware answering 413 above ``max_body_bytes``.

It refuses a request whose ``Content-Length`` exceeds the limit before reading it, and counts the
bytes of a streamed (chunked) body as they arrive: once past the limit it stops passing the body
on (the app sees a disconnect) and answers 413 itself, whatever the app would have answered.
"""

from __future__ import annotations

import json

from starlette.types import ASGIApp, Message, Receive, Scope, Send


def _too_large_body(limit: int) -> bytes:
    message = f"body: request body larger than the limit of {limit} bytes"
    return json.dumps(
        {
            "detail": [
                {
                    "type": "body_too_large",
                    "loc": ["body"],
                    "msg": f"request body larger than the limit of {limit} bytes",
                    "input": None,
                    "ctx": {"max_body_bytes": limit},
                }
            ],
            "message": message,
        }
    ).encode()


class BodySizeLimitMiddleware:
    """Answer 413 to any HTTP request whose body is larger than ``max_body_bytes``.

    Parameters
    ----------
    app : ASGI app
        The wrapped application.
    max_body_bytes : int
        Largest accepted body [bytes], > 0.
    """

    def __init__(self, app: ASGIApp, max_body_bytes: int) -> None:
        if max_body_bytes <= 0:
            raise ValueError("max_body_bytes must be > 0")
        self.app = app
        self.max_body_bytes = max_body_bytes

    async def _reject(self, send: Send) -> None:
        body = _too_large_body(self.max_body_bytes)
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [
                    (b"content-type", b"application/json"),
                    (b"content-length", str(len(body)).encode()),
                    (b"connection", b"close"),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        for key, value in scope.get("headers", ()):
            if key == b"content-length":
                try:
                    declared = int(value)
                except ValueError:
                    declared = 0
                if declared > self.max_body_bytes:
                    await self._reject(send)
                    return

        received = 0
        too_large = False
        started = False

        async def limited_receive() -> Message:
            nonlocal received, too_large
            if too_large:
                return {"type": "http.disconnect"}
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_body_bytes:
                    too_large = True
                    return {"type": "http.disconnect"}
            return message

        async def guarded_send(message: Message) -> None:
            nonlocal started
            if too_large:
                return  # the app's answer to a truncated body is replaced by the 413
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, limited_receive, guarded_send)
        except Exception:
            if not too_large:
                raise
        if too_large and not started:
            await self._reject(send)
