"""HTTP client of the Olley REST API, as any script would use it.

Every request is a shared request model and every answer is parsed with the shared pydantic
schemas (``olley_shared.schemas``), the same models the API validates and answers with:
``post(path, body, answer)`` for any endpoint, and a named method for each one the dashboard
uses. Failures are turned into two exceptions that the dashboard can say in plain words:
:class:`ApiUnavailable` (nothing answers, a timeout, a 5xx) and :class:`ApiRejected` (the API
answered 4xx, with its own message).

The design sweeps answer in the request (``half_car_sweep``) or as a background job
(``submit_half_car_sweep`` → 202 with the job; ``job_status``, ``half_car_job_result`` and
``delete_job`` follow it); their answers are large and every job is new, so they are never
cached.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from typing import Any, Final, TypeVar

import httpx
from olley_shared.schemas.common import HealthResponse
from olley_shared.schemas.full_car import (
    FullCarModesResponse,
    FullCarSimulationRequest,
    FullCarSimulationResponse,
    FullCarVehicle,
)
from olley_shared.schemas.presets import PresetsResponse
from olley_shared.schemas.report import HalfCarReport, HalfCarReportRequest
from olley_shared.schemas.road import Iso8608ClassOut
from olley_shared.schemas.sweep import (
    HalfCarSweepRequest,
    HalfCarSweepResponse,
    JobAccepted,
    JobStatus,
    QuarterCarSweepRequest,
    QuarterCarSweepResponse,
)
from pydantic import BaseModel, RootModel, ValidationError

M = TypeVar("M", bound=BaseModel)

API_PREFIX = "/api/v1"
DEFAULT_TIMEOUT_S = 5.0
SWEEP_TIMEOUT_S = 60.0
"""Time allowed for a foreground sweep [s] (its grid and the optimum in one request)."""


class ApiError(Exception):
    """Base of the client's errors; ``str(error)`` is a sentence for the user."""


class ApiUnavailable(ApiError):
    """The API did not answer (connection refused, timeout) or failed (5xx, unreadable answer)."""


class ApiRejected(ApiError):
    """The API answered 4xx: the request is invalid; ``message`` is the API's own explanation."""

    def __init__(self, status_code: int, message: str, path: str) -> None:
        super().__init__(message)
        self.status_code = status_code
        self.message = message
        self.path = path


def _error_message(response: httpx.Response) -> str:
    """The API's human message of a 4xx answer (``ErrorResponse.message``), else the body."""
    try:
        body = response.json()
    except ValueError:
        return response.text.strip()[:500] or f"HTTP {response.status_code}"
    if isinstance(body, dict):
        message = body.get("message")
        if isinstance(message, str) and message:
            return message
        detail = body.get("detail")
        if isinstance(detail, list) and detail:
            parts = []
            for item in detail:
                if isinstance(item, dict):
                    loc = ".".join(str(p) for p in item.get("loc", []))
                    parts.append(f"{loc}: {item.get('msg', '')}".strip(": "))
            if parts:
                return "; ".join(parts)
        if isinstance(detail, str):
            return detail
    return str(body)[:500]


class OlleyApi:
    """A thread-safe client of one Olley API (``base_url`` like ``http://127.0.0.1:8000``).

    httpx.Client is safe to share between threads; its connection pool keeps the loopback
    connections open, so a request costs no TCP handshake.
    """

    def __init__(
        self,
        base_url: str,
        timeout_s: float = DEFAULT_TIMEOUT_S,
        *,
        http: httpx.Client | None = None,
        cache_size: int = 256,
    ) -> None:
        """``http``: an httpx client to use instead of a new one (tests pass the API's
        ``TestClient``, which is an ``httpx.Client`` that calls the app in-process).

        ``cache_size``: how many answers to POST requests to keep. The API is deterministic
        (the same body always gets the same answer), so when a slider changes only some of
        the dashboard's requests, the unchanged ones are answered from this cache of earlier
        API answers instead of being computed again. 0 disables it.
        """
        self.base_url = base_url.rstrip("/")
        self._cache: OrderedDict[tuple[str, bytes], BaseModel] = OrderedDict()
        self._cache_size = cache_size
        self._cache_lock = threading.Lock()
        self.cache_hits = 0
        self.requests_sent = 0
        """Requests that went to the API (cache hits excluded), for tests and benchmarks."""
        self._own_timeouts = http is None
        """A request's own timeout (a sweep's) applies to the client's own pool; a given
        ``http`` keeps its timeouts (the API's TestClient has none)."""
        self._http = http or httpx.Client(
            base_url=self.base_url,
            timeout=httpx.Timeout(timeout_s, connect=min(2.0, timeout_s)),
            limits=httpx.Limits(max_connections=32, max_keepalive_connections=16),
            headers={"Accept": "application/json"},
        )

    def close(self) -> None:
        """Close the connection pool."""
        self._http.close()

    def post(
        self,
        path: str,
        body: BaseModel,
        answer: type[M],
        *,
        cache: bool = True,
        timeout_s: float | None = None,
        status: int = 200,
    ) -> M:
        """``POST {path}`` (e.g. ``"/quarter-car/modes"``) with a request model (by its fields'
        public names), parsed into the ``answer`` model. Identical bodies are answered from the
        cache unless ``cache`` is false; ``timeout_s`` replaces the client's timeout; ``status``
        is the success status the endpoint answers (202 for a job)."""
        content = body.model_dump_json(by_alias=True).encode()
        if not cache or self._cache_size <= 0:
            return self._send("POST", path, answer, content, timeout_s=timeout_s, status=status)
        key = (path, content)
        with self._cache_lock:
            hit = self._cache.get(key)
            if hit is not None:
                self._cache.move_to_end(key)
                self.cache_hits += 1
                return hit  # type: ignore[return-value]
        got = self._send("POST", path, answer, content, timeout_s=timeout_s, status=status)
        with self._cache_lock:
            self._cache[key] = got
            while len(self._cache) > self._cache_size:
                self._cache.popitem(last=False)
        return got

    def get(self, path: str, answer: type[M]) -> M:
        """``GET {path}``, parsed into the ``answer`` model (never cached)."""
        return self._send("GET", path, answer, None)

    def delete(self, path: str) -> None:
        """``DELETE {path}`` (answered 204, no content)."""
        self._send("DELETE", path, None, None, status=204)

    def _send(
        self,
        method: str,
        path: str,
        model: type[M] | None,
        content: bytes | None,
        *,
        timeout_s: float | None = None,
        status: int = 200,
    ) -> M:
        path = api_path(path)
        url = f"{API_PREFIX}{path}"
        headers = {"Content-Type": "application/json"} if content is not None else None
        extra: dict[str, Any] = {}
        if timeout_s is not None and self._own_timeouts:
            extra["timeout"] = httpx.Timeout(timeout_s, connect=min(2.0, timeout_s))
        with self._cache_lock:
            self.requests_sent += 1
        try:
            response = self._http.request(method, url, content=content, headers=headers, **extra)
        except httpx.TimeoutException as exc:
            raise ApiUnavailable(
                f"The API at {self.base_url} did not answer {path} in time ({type(exc).__name__})."
            ) from exc
        except httpx.TransportError as exc:
            raise ApiUnavailable(
                f"Cannot reach the API at {self.base_url} ({_transport_reason(exc)})."
            ) from exc
        if 400 <= response.status_code < 500:
            raise ApiRejected(response.status_code, _error_message(response), path)
        if response.status_code != status:
            raise ApiUnavailable(
                f"The API at {self.base_url} failed on {path} with HTTP {response.status_code}."
            )
        if model is None:
            return None  # type: ignore[return-value]
        try:
            return model.model_validate_json(response.content)
        except ValidationError as exc:
            raise ApiUnavailable(
                f"The API's answer to {path} does not match the shared schema "
                f"{model.__name__} ({exc.error_count()} problems); are the API and the "
                "dashboard the same version?"
            ) from exc

    # --- The dashboard's endpoints -------------------------------------------------------------

    def health(self) -> HealthResponse:
        """GET /health."""
        return self.get("/health", HealthResponse)

    def presets(self) -> PresetsResponse:
        """GET /presets: the named vehicles."""
        return self.get("/presets", PresetsResponse)

    def iso8608_classes(self) -> list[Iso8608ClassOut]:
        """GET /road/iso8608-classes."""
        return self.get("/road/iso8608-classes", _Iso8608Classes).root

    def report(self, body: HalfCarReportRequest) -> HalfCarReport:
        """POST /half-car/report: the sections of one design that ``body`` asks for."""
        return self.post("/half-car/report", body, HalfCarReport)

    def full_car_modes(self, body: FullCarVehicle) -> FullCarModesResponse:
        """POST /full-car/modes: the seven modes, the roll frequency and split, Olley's rules."""
        return self.post("/full-car/modes", body, FullCarModesResponse)

    def full_car_simulate(self, body: FullCarSimulationRequest) -> BaseModel:
        """POST /full-car/simulate: the full car over the road under one or both tracks (a
        ``FullCarSimulationResponse``; its signals are read by name)."""
        return self.post("/full-car/simulate", body, FullCarSimulationResponse)

    def half_car_sweep(self, body: HalfCarSweepRequest) -> HalfCarSweepResponse:
        """POST /half-car/sweep, answered in the request (``body.run`` is "foreground")."""
        return self.post(
            "/half-car/sweep", _run(body, "foreground"), HalfCarSweepResponse, **_SWEEP
        )

    def quarter_car_sweep(self, body: QuarterCarSweepRequest) -> QuarterCarSweepResponse:
        """POST /quarter-car/sweep, answered in the request (``body.run`` is "foreground")."""
        return self.post(
            "/quarter-car/sweep", _run(body, "foreground"), QuarterCarSweepResponse, **_SWEEP
        )

    def submit_half_car_sweep(self, body: HalfCarSweepRequest) -> JobAccepted:
        """POST /half-car/sweep as a background job (``body.run`` is "background"): 202 with
        the job's id and status URL."""
        return self.post(
            "/half-car/sweep", _run(body, "background"), JobAccepted, **_SWEEP, status=202
        )

    def submit_quarter_car_sweep(self, body: QuarterCarSweepRequest) -> JobAccepted:
        """POST /quarter-car/sweep as a background job: 202 with the job."""
        return self.post(
            "/quarter-car/sweep", _run(body, "background"), JobAccepted, **_SWEEP, status=202
        )

    def job_status(self, status_url: str) -> JobStatus:
        """GET /jobs/{id} (the job's ``status_url``): its state and progress."""
        return self.get(status_url, JobStatus)

    def half_car_job_result(self, result_url: str) -> HalfCarSweepResponse:
        """GET /jobs/{id}/result of a half-car sweep (the status's ``result_url``)."""
        return self._send("GET", result_url, HalfCarSweepResponse, None, timeout_s=SWEEP_TIMEOUT_S)

    def quarter_car_job_result(self, result_url: str) -> QuarterCarSweepResponse:
        """GET /jobs/{id}/result of a quarter-car sweep."""
        return self._send(
            "GET", result_url, QuarterCarSweepResponse, None, timeout_s=SWEEP_TIMEOUT_S
        )

    def delete_job(self, status_url: str) -> None:
        """DELETE /jobs/{id}: cancel the job and remove it (``ApiRejected`` 404 if gone)."""
        self.delete(status_url)


_SWEEP: Final[dict[str, Any]] = {"cache": False, "timeout_s": SWEEP_TIMEOUT_S}
"""A sweep's answer is large and a job is new each time: no cache, a longer timeout."""

S = TypeVar("S", HalfCarSweepRequest, QuarterCarSweepRequest)


def _run(body: S, run: str) -> S:
    """``body`` to run in the foreground or as a job (a copy when it says otherwise)."""
    return body if body.run == run else body.model_copy(update={"run": run})


def api_path(url: str) -> str:
    """The path under the API's prefix of an endpoint given as a path (``"/jobs/1"``), a path
    with the prefix (``"/api/v1/jobs/1"``, as the API's links are) or a whole URL."""
    if "://" in url:
        url = "/" + url.split("://", 1)[1].split("/", 1)[-1]
    return url.removeprefix(API_PREFIX) if url.startswith(API_PREFIX + "/") else url


class _Iso8608Classes(RootModel[list[Iso8608ClassOut]]):
    """The list answer of ``GET /road/iso8608-classes``."""


def _transport_reason(exc: httpx.TransportError) -> str:
    if isinstance(exc, httpx.ConnectError):
        text = str(exc).lower()
        if "refused" in text:
            return "connection refused: is `olley api` running?"
        return f"cannot connect: {exc}"
    return f"{type(exc).__name__}: {exc}"
