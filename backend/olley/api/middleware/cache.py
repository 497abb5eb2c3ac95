"""A response cache for the API's computations: a pure ASGI middleware.

Every ``POST`` of the API but a sweep is a pure function of its body: the same body (and the same
``Accept``) gives the same bytes. In a lecture hall many tabs send the same body at once (the
same preset, the same step of the lecture tour, the first report of a new tab), so each worker
process keeps its latest answers, up to ``max_bytes`` in all, and answers a repeated request
from memory (least recently used first out). A sweep is left out: in the background it starts a
job (a side effect), in the foreground its answer is up to 10⁵ designs large.

A cached answer carries ``X-Olley-Cache: hit`` (a computed one ``miss``), for scripts and tests.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from dataclasses import dataclass

from starlette.types import ASGIApp, Message, Receive, Scope, Send

UNCACHED_SUFFIXES = ("/sweep",)
"""Paths (their ends) whose POST is not cached: the sweeps (see the module docstring)."""
KEY_HEADERS = (b"accept", b"origin")
"""The request headers an answer depends on besides the path and the body: the media type
(JSON or CSV) and, with CORS, the origin."""
CACHE_HEADER = b"x-olley-cache"


@dataclass(frozen=True)
class _Answer:
    status: int
    headers: list[tuple[bytes, bytes]]
    body: bytes

    @property
    def size(self) -> int:
        return len(self.body) + sum(len(k) + len(v) for k, v in self.headers)


def _key(scope: Scope, body: list[bytes]) -> bytes:
    """The digest of what an answer depends on: the path, :data:`KEY_HEADERS` and the body.

    A digest, not the bytes themselves: a request may be far larger than its answer (a sampled
    road of 10⁴ points, classified in a few numbers), and the cache's bound counts answers.
    """
    headers = dict(scope.get("headers", ()))
    digest = hashlib.blake2b(digest_size=32)
    for part in (str(scope["path"]).encode(), *(headers.get(h, b"") for h in KEY_HEADERS)):
        digest.update(len(part).to_bytes(8, "little"))
        digest.update(part)
    for chunk in body:
        digest.update(chunk)
    return digest.digest()


class ResponseCacheMiddleware:
    """Answer a repeated ``POST`` (same path, body and ``Accept``) from memory.

    Parameters
    ----------
    app : ASGI app
        The wrapped application.
    max_bytes : int
        The most bytes of answers kept [bytes]; 0 turns the cache off. An answer larger than a
        quarter of it is not kept.
    """

    def __init__(self, app: ASGIApp, max_bytes: int) -> None:
        if max_bytes < 0:
            raise ValueError("max_bytes must be ≥ 0")
        self.app = app
        self.max_bytes = max_bytes
        self._answers: OrderedDict[bytes, _Answer] = OrderedDict()
        self._bytes = 0
        self.hits = 0
        self.misses = 0

    def _cacheable(self, scope: Scope) -> bool:
        path = str(scope.get("path", ""))
        return (
            self.max_bytes > 0
            and scope["type"] == "http"
            and scope.get("method") == "POST"
            and not path.endswith(UNCACHED_SUFFIXES)
        )

    def _keep(self, key: bytes, answer: _Answer) -> None:
        if answer.size > self.max_bytes // 4:
            return
        old = self._answers.pop(key, None)
        if old is not None:
            self._bytes -= old.size
        self._answers[key] = answer
        self._bytes += answer.size
        while self._bytes > self.max_bytes:
            _, dropped = self._answers.popitem(last=False)
            self._bytes -= dropped.size

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if not self._cacheable(scope):
            await self.app(scope, receive, send)
            return
        # Read the whole body (the size limit outside this middleware has bounded it).
        chunks: list[bytes] = []
        messages: list[Message] = []
        while True:
            message = await receive()
            messages.append(message)
            if message["type"] != "http.request":
                break  # a disconnect: let the app see it
            chunks.append(message.get("body", b""))
            if not message.get("more_body", False):
                break
        key = _key(scope, chunks)
        cached = self._answers.get(key)
        if cached is not None:
            self._answers.move_to_end(key)
            self.hits += 1
            await send(
                {
                    "type": "http.response.start",
                    "status": cached.status,
                    "headers": [*cached.headers, (CACHE_HEADER, b"hit")],
                }
            )
            await send({"type": "http.response.body", "body": cached.body})
            return
        self.misses += 1

        replay = iter(messages)

        async def replayed_receive() -> Message:
            message = next(replay, None)
            return message if message is not None else await receive()

        start: Message | None = None
        body: list[bytes] = []

        async def capturing_send(message: Message) -> None:
            nonlocal start
            if message["type"] == "http.response.start":
                start = message
                message = {
                    **message,
                    "headers": [*message.get("headers", []), (CACHE_HEADER, b"miss")],
                }
            elif message["type"] == "http.response.body":
                body.append(message.get("body", b""))
                done = not message.get("more_body", False)
                if done and start is not None and start["status"] == 200:
                    # (only answers: a refusal is cheap, and not kept)
                    self._keep(key, _Answer(200, list(start.get("headers", [])), b"".join(body)))
            await send(message)

        await self.app(scope, replayed_receive, capturing_send)
