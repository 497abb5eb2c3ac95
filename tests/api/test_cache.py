"""The response cache (``olley.api.middleware.cache``): a repeated POST is answered from memory
with the very bytes of the computed answer; what its answer depends on (path, body, Accept) is
its key; sweeps and refusals are never kept; the least recently used answer goes first."""

from __future__ import annotations

from typing import Any

from olley.api.config import Settings
from olley.api.main import create_app
from olley.api.middleware.cache import ResponseCacheMiddleware
from olley_shared.schemas.quarter_car import LECTURE_QUARTER_CAR

from tests.api.conftest import TestClient

FREQUENCY = "/api/v1/quarter-car/frequency-response"
BODY: dict[str, Any] = {"vehicle": LECTURE_QUARTER_CAR, "points": 50}


def _client(**settings: Any) -> TestClient:
    return TestClient(create_app(Settings(**settings)))


def _cache(client: TestClient) -> ResponseCacheMiddleware:
    """The app's cache middleware (built on the first request)."""
    app: Any = client.app.middleware_stack  # type: ignore[attr-defined]
    while not isinstance(app, ResponseCacheMiddleware):
        app = app.app
    return app


def test_a_repeated_request_is_the_computed_answer_from_memory() -> None:
    with _client() as client, _client(response_cache_bytes=0) as uncached:
        first = client.post(FREQUENCY, json=BODY)
        second = client.post(FREQUENCY, json=BODY)
        fresh = uncached.post(FREQUENCY, json=BODY)
        assert first.headers["x-olley-cache"] == "miss"
        assert second.headers["x-olley-cache"] == "hit"
        assert second.content == first.content == fresh.content
        assert second.headers["content-type"] == first.headers["content-type"]
        assert "x-olley-cache" not in fresh.headers  # off: no header at all
        cache = _cache(client)
        assert (cache.hits, cache.misses) == (1, 1)


def test_the_key_is_the_path_the_body_and_the_media_type() -> None:
    with _client() as client:
        client.post(FREQUENCY, json=BODY)
        csv = client.post(FREQUENCY, json=BODY, headers={"Accept": "text/csv"})
        assert csv.headers["x-olley-cache"] == "miss"
        assert csv.headers["content-type"].startswith("text/csv")
        other = client.post(FREQUENCY, json={**BODY, "points": 51})
        assert other.headers["x-olley-cache"] == "miss"
        assert len(other.json()["frequency_hz"]) == 51
        modes = client.post("/api/v1/quarter-car/modes", json=LECTURE_QUARTER_CAR)
        assert modes.headers["x-olley-cache"] == "miss"
        again = client.post(FREQUENCY, json=BODY, headers={"Accept": "text/csv"})
        assert again.headers["x-olley-cache"] == "hit" and again.content == csv.content
        # The key is a 32-byte digest, whatever the body's size: the bound counts answers, and a
        # large request with a small answer must not hold its body in memory.
        assert {len(key) for key in _cache(client)._answers} == {32}


def test_refusals_and_sweeps_are_not_kept() -> None:
    with _client() as client:
        bad = {**BODY, "points": 1}
        for _ in range(2):
            response = client.post(FREQUENCY, json=bad)
            assert response.status_code == 422
            assert response.headers["x-olley-cache"] == "miss"
        sweep = {
            "vehicle": {**LECTURE_QUARTER_CAR, "damping_n_s_per_m": 3000.0},
            "road": {"kind": "iso8608", "road_class": "C"},
            "speed_m_s": 20.0,
            "parameters": {"spring_rate_n_per_m": [8e4, 9e4]},
        }
        for _ in range(2):
            response = client.post("/api/v1/quarter-car/sweep", json=sweep)
            assert response.status_code == 200, response.text
            assert "x-olley-cache" not in response.headers


def test_the_least_recently_used_answer_goes_first() -> None:
    # A cache of 4.4 times the largest of six 50- to 55-point answers keeps four of them (each
    # below a quarter of it), and an answer larger than a quarter of the cache is not kept.
    bodies = [{**BODY, "points": 50 + k} for k in range(6)]
    with _client(response_cache_bytes=0) as plain:
        sizes = [len(plain.post(FREQUENCY, json=body).content) for body in bodies]
    room = int(4.4 * max(sizes))
    with _client(response_cache_bytes=room) as client:
        for body in bodies:
            client.post(FREQUENCY, json=body)
        cache = _cache(client)
        assert cache._bytes <= room and len(cache._answers) == 4
        assert client.post(FREQUENCY, json=bodies[-1]).headers["x-olley-cache"] == "hit"
        assert client.post(FREQUENCY, json=bodies[0]).headers["x-olley-cache"] == "miss"
        large = client.post(FREQUENCY, json={**BODY, "points": 400})
        assert len(large.content) > room / 4
        again = client.post(FREQUENCY, json={**BODY, "points": 400})
        assert again.headers["x-olley-cache"] == "miss"
