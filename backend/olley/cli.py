"""The ``olley`` command: ``olley api``, ``olley ui``, ``olley serve`` and ``olley lecture``.

``olley serve`` starts the API and the dashboard as two child processes,
prints both URLs, and stops both on Ctrl-C (SIGINT) or SIGTERM. ``olley lecture``
writes the lecture's figures (PNG and CSV) and an ``index.html`` into a directory.
"""

from __future__ import annotations

import argparse
import copy
import logging
import os
import signal
import subprocess
import sys
import time
from collections.abc import Sequence

from olley import __version__

DEFAULT_HOST = "127.0.0.1"
DEFAULT_API_PORT = 8000
DEFAULT_UI_PORT = 8080


class NoHealthChecks(logging.Filter):
    """Keep the dashboard's and Docker's periodic ``GET /health`` out of the access log."""

    def filter(self, record: logging.LogRecord) -> bool:
        return "/api/v1/health" not in record.getMessage()


def _log_config() -> dict[str, object]:
    """uvicorn's logging, with the health checks left out of the access log (a dictConfig that
    each worker process applies for itself)."""
    from uvicorn.config import LOGGING_CONFIG

    config = copy.deepcopy(LOGGING_CONFIG)
    config["filters"] = {"no_health_checks": {"()": "olley.cli.NoHealthChecks"}}
    config["handlers"]["access"]["filters"] = ["no_health_checks"]
    return config


def _api(args: argparse.Namespace) -> int:
    import uvicorn

    if args.dask_scheduler:  # every worker's Settings() reads it
        os.environ["OLLEY_DASK_SCHEDULER"] = args.dask_scheduler

    # An import string of the app's factory: with several workers each process builds its app.
    uvicorn.run(
        "olley.api.main:create_app",
        factory=True,
        host=args.host,
        port=args.port,
        workers=args.workers,
        log_level=args.log_level,
        log_config=_log_config(),
    )
    return 0


def _ui(args: argparse.Namespace) -> int:
    from olley_ui.app import run

    run(host=args.host, port=args.port, api_url=args.api_url, render_mode=args.render)
    return 0


def _serve(args: argparse.Namespace) -> int:
    client_host = "127.0.0.1" if args.host in ("0.0.0.0", "::") else args.host
    api_url = f"http://{client_host}:{args.api_port}"
    base = [sys.executable, "-m", "olley.cli"]
    api_cmd = [*base, "api", "--host", args.host, "--port", str(args.api_port)]
    api_cmd += ["--workers", str(args.api_workers)]
    ui_cmd = [*base, "ui", "--host", args.host, "--port", str(args.ui_port)]
    ui_cmd += ["--api-url", api_url]
    if args.render is not None:
        ui_cmd += ["--render", args.render]
    # Each child in a session of its own: a Ctrl-C in the terminal then reaches only this
    # process, which passes one SIGINT on to each child. (Sharing the terminal's process group,
    # a child got the terminal's SIGINT and then ours, and uvicorn took the second one as
    # "force quit" and printed tracebacks.)
    children = [
        subprocess.Popen(api_cmd, start_new_session=True),
        subprocess.Popen(ui_cmd, start_new_session=True),
    ]
    print(f"Olley API:       {api_url}  (reference: {api_url}/docs)", flush=True)
    print(f"Olley dashboard: http://{client_host}:{args.ui_port}", flush=True)
    print("Press Ctrl-C to stop both.", flush=True)

    def _stop(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _stop)
    code = 0
    try:
        while all(child.poll() is None for child in children):
            time.sleep(0.2)
        code = next(child.returncode for child in children if child.returncode is not None)
        print("olley serve: a child process exited; stopping the other.", file=sys.stderr)
    except KeyboardInterrupt:
        pass
    finally:
        for child in children:
            if child.poll() is None:
                child.send_signal(signal.SIGINT)
        deadline = time.monotonic() + 5.0
        for child in children:
            try:
                child.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()
    return code


def _lecture(args: argparse.Namespace) -> int:
    from olley.lecture import INDEX_HTML, write_lecture

    start = time.monotonic()
    entries = write_lecture(args.out)
    seconds = time.monotonic() - start
    index = os.path.join(args.out, INDEX_HTML)
    print(
        f"olley lecture: wrote {len(entries)} figures (PNG and CSV), the worked examples and "
        f"{index} in {seconds:.1f} s",
        flush=True,
    )
    return 0


def _workers(text: str) -> int:
    value = int(text)
    if not 1 <= value <= 64:
        raise argparse.ArgumentTypeError(f"must be 1 to 64 worker processes, not {value}")
    return value


def _add_workers_option(parser: argparse.ArgumentParser, flag: str) -> None:
    parser.add_argument(
        flag,
        type=_workers,
        default=int(os.environ.get("OLLEY_API_WORKERS", "1")),
        metavar="N",
        help="API worker processes (uvicorn workers; default $OLLEY_API_WORKERS, else 1): one "
        "process computes one request at a time (the physics holds Python's GIL), so serve a "
        "room of many tabs or scripts with one worker per core",
    )


def _add_render_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--render",
        choices=("full", "light"),
        default=None,
        help="default render mode of new tabs: full (environment map, shadows) or light "
        "(no environment map or shadows: for machines without a GPU); default: "
        "$OLLEY_UI_RENDER, else full",
    )


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``olley`` command."""
    parser = argparse.ArgumentParser(
        prog="olley",
        description="Olley: tune a car's suspension for ride comfort and road holding.",
    )
    parser.add_argument("--version", action="version", version=f"olley {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="{api,ui,serve,lecture}")

    api = sub.add_parser("api", help="serve the REST API (docs at /docs)")
    api.add_argument("--host", default=os.environ.get("OLLEY_API_HOST", DEFAULT_HOST))
    api.add_argument(
        "--port", type=int, default=int(os.environ.get("OLLEY_API_PORT", DEFAULT_API_PORT))
    )
    _add_workers_option(api, "--workers")
    api.add_argument(
        "--dask-scheduler",
        default="",
        metavar="ADDRESS",
        help="Dask scheduler for background sweeps, e.g. tcp://10.0.0.5:8786 (default "
        "$OLLEY_DASK_SCHEDULER; none: an embedded LocalCluster, started on the first background "
        "sweep)",
    )
    api.add_argument("--log-level", default="info")
    api.set_defaults(func=_api)

    ui = sub.add_parser("ui", help="serve the 3D dashboard, a client of the REST API")
    ui.add_argument("--host", default=os.environ.get("OLLEY_UI_HOST", DEFAULT_HOST))
    ui.add_argument(
        "--port", type=int, default=int(os.environ.get("OLLEY_UI_PORT", DEFAULT_UI_PORT))
    )
    ui.add_argument(
        "--api-url",
        default=os.environ.get("OLLEY_API_URL", f"http://{DEFAULT_HOST}:{DEFAULT_API_PORT}"),
        help="base URL of the Olley REST API (default: %(default)s)",
    )
    _add_render_option(ui)
    ui.set_defaults(func=_ui)

    serve = sub.add_parser("serve", help="serve the API and the dashboard together")
    serve.add_argument("--host", default=os.environ.get("OLLEY_HOST", DEFAULT_HOST))
    serve.add_argument("--api-port", type=int, default=DEFAULT_API_PORT)
    serve.add_argument("--ui-port", type=int, default=DEFAULT_UI_PORT)
    _add_workers_option(serve, "--api-workers")
    _add_render_option(serve)
    serve.set_defaults(func=_serve)

    lecture = sub.add_parser(
        "lecture",
        help="write the lecture's figures (PNG and CSV) and an index.html",
        description="Write every figure of the lecture MECA0525 'Comfort and road holding' that "
        "Olley computes (road PSD and profile, tire harmonics, comfort criteria, quarter car, "
        "pitch and bounce, wheelbase filtering), in the lecture's order: a PNG and a CSV of its "
        "data for each, worked_examples.csv/.json (the lecture's worked examples beside Olley's "
        "numbers) and index.html, a self-contained page listing them with their sources. The "
        "files are the same, byte for byte, on every run; nothing is downloaded.",
    )
    lecture.add_argument(
        "--out",
        default="lecture",
        metavar="DIR",
        help="output directory, created if needed; files of the same names are overwritten "
        "(default: %(default)s)",
    )
    lecture.set_defaults(func=_lecture)
    return parser


SINGLE_THREADED_BLAS: dict[str, str] = {
    "OPENBLAS_NUM_THREADS": "1",
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
}
"""Olley's matrices are 2×2 to 8×8: a BLAS thread pool cannot speed them up, and its threads
spin while they wait for work, on the same cores as the other workers, the dashboard and the
browser. Measured with ``benchmarks/bench_load.py`` (2 cores, 2 workers, 32 clients), the
report endpoint served 29 requests/s with numpy's default OpenBLAS threads and 184 with one.
Set for every ``olley`` process before numpy is imported, unless the environment sets them."""


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``olley`` console script."""
    for name, value in SINGLE_THREADED_BLAS.items():
        os.environ.setdefault(name, value)
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except KeyboardInterrupt:
        return 0


if __name__ == "__main__":
    sys.exit(main())
