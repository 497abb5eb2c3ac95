"""The Docker image and compose file run `olley` with the commands and ports it really uses.

No Docker engine is needed: the Dockerfile and compose.yaml are parsed, and each command is
parsed again by ``olley.cli.build_parser()``, so a renamed flag or a changed default port fails
here. hadolint (in ``make test``) lints the Dockerfile itself.
"""

from __future__ import annotations

import contextlib
import json
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import httpx
import pytest
import yaml
from olley.api.main import create_app
from olley.cli import DEFAULT_API_PORT, DEFAULT_UI_PORT, build_parser

from tests.e2e.harness import free_port

DOCKER = Path(__file__).resolve().parents[1] / "docker"


def _instructions() -> list[tuple[str, str]]:
    """(INSTRUCTION, arguments) of the Dockerfile, continuation lines joined, comments out."""
    text = (DOCKER / "Dockerfile").read_text()
    logical: list[str] = []
    current = ""
    for line in text.splitlines():
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if stripped.endswith("\\"):
            current += stripped[:-1] + " "
            continue
        logical.append(current + stripped)
        current = ""
    result = []
    for line in logical:
        keyword, _, rest = line.partition(" ")
        result.append((keyword.upper(), rest.strip()))
    return result


def _one(keyword: str) -> str:
    values = [rest for key, rest in _instructions() if key == keyword]
    assert len(values) == 1, f"expected one {keyword}, got {values}"
    return values[0]


def _health_ports(command: list[str]) -> list[tuple[int, str]]:
    urls = re.findall(r"https?://[^'\"\s]+", " ".join(command))
    assert urls, command
    return [(urlparse(u).port or 80, urlparse(u).path) for u in urls]


def _api_paths() -> set[str]:
    return set(create_app().openapi()["paths"])


def test_base_image_is_slim_python() -> None:
    assert re.fullmatch(r"python:3\.\d+-slim", _one("FROM"))


def test_runs_as_non_root() -> None:
    user = _one("USER")
    assert user.split(":")[0] not in ("root", "0")


def test_command_is_olley_serve_on_all_interfaces() -> None:
    command = json.loads(_one("CMD"))  # exec form
    assert command[:2] == ["olley", "serve"]
    args = build_parser().parse_args(command[1:])
    assert args.command == "serve" and args.host == "0.0.0.0"
    # The ports `olley serve` binds are the ones the image exposes.
    assert {args.api_port, args.ui_port} == {DEFAULT_API_PORT, DEFAULT_UI_PORT}
    exposed = {int(port) for port in _one("EXPOSE").split()}
    assert exposed == {DEFAULT_API_PORT, DEFAULT_UI_PORT}


def test_healthcheck_probes_the_api_health_route() -> None:
    healthcheck = _one("HEALTHCHECK")
    command = json.loads(healthcheck[healthcheck.index("CMD") + 3 :].strip())
    [(port, path)] = _health_ports(command)
    assert port == DEFAULT_API_PORT
    assert path in _api_paths() and path == "/api/v1/health"


@pytest.fixture(scope="module")
def compose() -> dict[str, Any]:
    data: dict[str, Any] = yaml.safe_load((DOCKER / "compose.yaml").read_text())
    return data


def _command(service: dict[str, Any]) -> list[str]:
    command = service["command"]
    return shlex.split(command) if isinstance(command, str) else list(command)


def _published(service: dict[str, Any]) -> set[int]:
    return {int(str(mapping).split(":")[-1]) for mapping in service["ports"]}


def test_compose_has_api_and_ui_with_healthchecks(compose: dict[str, Any]) -> None:
    services = compose["services"]
    assert {"api", "ui"} <= set(services)
    for name in ("api", "ui"):
        assert services[name]["healthcheck"]["test"][0] in ("CMD", "CMD-SHELL")
    assert services["ui"]["depends_on"]["api"]["condition"] == "service_healthy"
    assert services["api"]["build"]["dockerfile"] == "docker/Dockerfile"
    assert (DOCKER / services["api"]["build"]["context"] / "pyproject.toml").exists()


def test_compose_api_command_and_ports(compose: dict[str, Any]) -> None:
    api = compose["services"]["api"]
    command = _command(api)
    assert command[:2] == ["olley", "api"]
    args = build_parser().parse_args(command[1:])
    assert args.host == "0.0.0.0" and args.port == DEFAULT_API_PORT
    assert _published(api) == {args.port}
    [(port, path)] = _health_ports(api["healthcheck"]["test"])
    assert port == args.port and path in _api_paths()


def test_compose_ui_command_and_ports(compose: dict[str, Any]) -> None:
    ui = compose["services"]["ui"]
    command = _command(ui)
    assert command[:2] == ["olley", "ui"]
    args = build_parser().parse_args(command[1:])
    assert args.host == "0.0.0.0" and args.port == DEFAULT_UI_PORT
    assert _published(ui) == {args.port}
    # The dashboard reaches the API by its service name and port.
    api_url = urlparse(args.api_url)
    api_args = build_parser().parse_args(_command(compose["services"]["api"])[1:])
    assert api_url.hostname == "api" and api_url.port == api_args.port
    [(port, _)] = _health_ports(ui["healthcheck"]["test"])
    assert port == args.port


def _pip_installs() -> list[list[str]]:
    """The ``pip install`` commands of the Dockerfile's RUN instructions, in order."""
    commands = []
    for keyword, rest in _instructions():
        if keyword == "RUN":
            for part in rest.split("&&"):
                words = shlex.split(part)
                if words[:2] == ["pip", "install"]:
                    commands.append(words)
    return commands


def test_the_image_installs_the_lock_with_hashes_then_the_package_alone() -> None:
    locked, package = _pip_installs()
    assert "--require-hashes" in locked and locked[-2:] == ["-r", "requirements.lock"]
    # The package without dependencies of its own and without an unpinned build environment.
    assert {"--no-deps", "--no-build-isolation"} <= set(package) and package[-1] == "."
    copies = [rest.split() for key, rest in _instructions() if key == "COPY"]
    assert copies[0] == ["requirements.lock", "./"]  # its own layer, before the code


@pytest.mark.slow
def test_the_images_install_steps_give_a_working_olley(tmp_path: Path) -> None:
    """Without a Docker engine: the Dockerfile's COPY and pip steps replayed in a fresh venv (the
    same Python minor version as the image's base, on this machine), then `olley serve` answers
    the image's health check and the dashboard's page."""
    repo = DOCKER.parent
    context = tmp_path / "app"
    context.mkdir()
    for sources_and_dest in [rest.split() for key, rest in _instructions() if key == "COPY"]:
        *sources, dest = sources_and_dest
        for source in sources:
            target = context / dest / Path(source).name if dest.endswith("/") else context / dest
            if (repo / source).is_dir():
                shutil.copytree(repo / source, target, ignore=shutil.ignore_patterns("__pycache__"))
            else:
                shutil.copy(repo / source, target)
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=120)
    python = str(venv / "bin" / "python")
    for command in _pip_installs():
        args = [word for word in command[2:] if word != "--no-cache-dir"]
        subprocess.run(
            [python, "-m", "pip", "install", "--quiet", *args],
            cwd=context, check=True, timeout=900, capture_output=True,
        )  # fmt: skip
    shutil.rmtree(context / "backend")  # the installed package, not the copied sources, serves
    api_port, ui_port = free_port(), free_port()
    serve = subprocess.Popen(
        [str(venv / "bin" / "olley"), "serve", "--api-port", str(api_port), "--ui-port",
         str(ui_port)],
        cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    try:
        deadline = time.monotonic() + 90
        urls = [f"http://127.0.0.1:{api_port}/api/v1/health", f"http://127.0.0.1:{ui_port}/"]
        answered: dict[str, int] = {}
        while time.monotonic() < deadline and len(answered) < len(urls):
            for url in set(urls) - set(answered):
                with contextlib.suppress(httpx.HTTPError):
                    answered[url] = httpx.get(url, timeout=2).status_code
            time.sleep(0.5)
        assert answered == dict.fromkeys(urls, 200)
    finally:
        serve.terminate()
        serve.wait(timeout=30)
