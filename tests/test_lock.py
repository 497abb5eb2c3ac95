"""The lock files pin what was tested, and every install goes through them.

``requirements-dev.lock`` (the package with its test and dev extras) and ``requirements.lock``
(the package alone, for ``make run`` and the Docker image) come from ``make lock``. The reference
here is pyproject.toml itself, read with the standard library's tomllib and judged with
``packaging``'s implementation of the PEP 440 specifiers and PEP 508 markers, which is also
pip's: every requirement there is met by the lock, and the environment the suite runs in holds
exactly the lock's versions.
"""

from __future__ import annotations

import re
import subprocess
import tomllib
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import pytest
from packaging.markers import Marker
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

REPO = Path(__file__).resolve().parents[1]
DEV_LOCK = REPO / "requirements-dev.lock"
RUNTIME_LOCK = REPO / "requirements.lock"
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text())
# Installed beside the lock's packages: the project itself, and the venv's own installer.
NOT_LOCKED = {"olley", "pip"}


@dataclass(frozen=True)
class Pin:
    name: str
    version: Version
    marker: Marker | None
    hashes: frozenset[str]

    def applies(self) -> bool:
        return self.marker is None or self.marker.evaluate()


def _pins(path: Path) -> list[Pin]:
    """The pins of a requirements file written by ``uv pip compile --generate-hashes``."""
    pins: list[Pin] = []
    logical = re.sub(r"\\\n\s*", " ", path.read_text())
    for line in logical.splitlines():
        line = line.split(" #", 1)[0].strip()
        if not line or line.startswith("#"):
            continue
        hashes = frozenset(re.findall(r"--hash=sha256:([0-9a-f]{64})", line))
        spec = re.sub(r"\s*--hash=\S+", "", line).strip()
        requirement = Requirement(spec)
        [specifier] = list(requirement.specifier)
        assert specifier.operator == "==", f"{path.name}: {spec} is not an exact pin"
        pins.append(
            Pin(
                canonicalize_name(requirement.name),
                Version(specifier.version),
                requirement.marker,
                hashes,
            )
        )
    return pins


def _applicable(path: Path) -> dict[str, Pin]:
    applicable: dict[str, Pin] = {}
    for pin in _pins(path):
        if pin.applies():
            assert pin.name not in applicable, f"{path.name}: two pins of {pin.name} apply here"
            applicable[pin.name] = pin
    return applicable


def _requirements(*extras: str) -> list[Requirement]:
    project = PYPROJECT["project"]
    names = [*project["dependencies"], *PYPROJECT["build-system"]["requires"]]
    for extra in extras:
        names += project["optional-dependencies"][extra]
    return [Requirement(name) for name in names]


@pytest.mark.parametrize("path", [DEV_LOCK, RUNTIME_LOCK], ids=lambda p: p.name)
def test_every_pin_is_exact_and_hashed(path: Path) -> None:
    pins = _pins(path)
    assert len(pins) > 50  # the transitive dependencies are there, not only the direct ones
    for pin in pins:
        assert pin.hashes, f"{path.name}: {pin.name} has no sha256 hash"


@pytest.mark.parametrize(
    ("path", "extras"),
    [(DEV_LOCK, tuple(PYPROJECT["project"]["optional-dependencies"])), (RUNTIME_LOCK, ())],
    ids=["requirements-dev.lock", "requirements.lock"],
)
def test_the_lock_meets_every_requirement_of_pyproject(path: Path, extras: tuple[str]) -> None:
    """A dependency added to pyproject.toml without ``make lock`` fails here."""
    pins = _applicable(path)
    for requirement in _requirements(*extras):
        if requirement.marker is not None and not requirement.marker.evaluate():
            continue
        name = canonicalize_name(requirement.name)
        assert name in pins, f"{requirement} is in pyproject.toml but not in {path.name}"
        assert requirement.specifier.contains(pins[name].version, prereleases=True), (
            f"{path.name} pins {name}=={pins[name].version}, outside {requirement}"
        )


def test_the_runtime_lock_is_the_dev_lock_without_the_extras() -> None:
    dev = {(pin.name, str(pin.marker)): pin for pin in _pins(DEV_LOCK)}
    for pin in _pins(RUNTIME_LOCK):
        assert (pin.name, str(pin.marker)) in dev, f"{pin.name} is only in requirements.lock"
        twin = dev[(pin.name, str(pin.marker))]
        assert (pin.version, pin.hashes) == (twin.version, twin.hashes), pin.name
    # The image carries no test or lock tool.
    tools = {"pytest", "mypy", "ruff", "playwright", "schemathesis", "hypothesis", "uv"}
    assert not tools & {pin.name for pin in _pins(RUNTIME_LOCK)}


def test_one_version_of_numpy_and_scipy_for_every_python() -> None:
    """The lock is resolved for CPython 3.11 and newer at once, preferring one version of a
    package wherever one fits, so the numerical core is the tested one on every Python."""
    for name in ("numpy", "scipy"):
        [pin] = [pin for pin in _pins(DEV_LOCK) if pin.name == name]
        assert pin.marker is None


def test_the_suite_runs_on_exactly_the_locked_versions() -> None:
    """The environment running the suite (``.venv`` under ``make test``) is the lock's: every
    pin that applies here is installed at its version, and nothing else is installed."""
    pins = _applicable(DEV_LOCK)
    installed = {
        canonicalize_name(dist.metadata["Name"]): Version(dist.version)
        for dist in metadata.distributions()
    }
    wrong = {
        name: (str(installed.get(name)), str(pin.version))
        for name, pin in pins.items()
        if installed.get(name) != pin.version
    }
    assert not wrong, f"installed, locked: {wrong}; `make clean test` rebuilds .venv"
    extra = set(installed) - set(pins) - NOT_LOCKED
    assert not extra, f"installed but not locked: {sorted(extra)}; `make clean test` rebuilds .venv"


def _make_dry_run(*targets: str) -> list[str]:
    """The commands ``make`` would run for a fresh venv, without running them."""
    run = subprocess.run(
        ["make", "--dry-run", "--always-make", "VENV=/nonexistent/venv", *targets],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    return run.stdout.splitlines()


@pytest.mark.parametrize(
    ("target", "lock"),
    [("run", "requirements.lock"), ("test", "requirements-dev.lock")],
)
def test_make_installs_from_the_lock_with_hashes_checked(target: str, lock: str) -> None:
    installs = [line for line in _make_dry_run(target) if " pip install " in line]
    assert installs, "no pip install in the recipe"
    assert installs[0].endswith(f"pip install --quiet --require-hashes -r {lock}")
    # The project itself: no dependency of its own, and no unpinned build environment.
    assert installs[-1].endswith("pip install --quiet --no-deps --no-build-isolation -e .")
    assert len(installs) == 2


def test_ci_runs_make_test() -> None:
    commands = [
        line.strip()
        for line in (REPO / ".ci" / "run").read_text().splitlines()
        if line.strip() and not line.strip().startswith("#")
    ]
    assert commands[-1] == "make test"
    assert not [line for line in commands if "pip install" in line]
