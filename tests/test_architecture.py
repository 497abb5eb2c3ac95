"""The import rule of docs/ARCHITECTURE.md, read off every module's import statements.

Each rule names a package and the imports it may not make. The imports are found with ``ast``
(module level, inside functions and under ``TYPE_CHECKING`` alike), relative imports resolved,
so a rule cannot be dodged by where the import is written.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
ROOTS = {"olley": REPO / "backend", "olley_shared": REPO / "shared", "olley_ui": REPO / "frontend"}

WEB = ("fastapi", "starlette", "uvicorn", "httpx")

RULES: dict[str, tuple[str, ...]] = {
    # the physics core: numpy, scipy and the shared vocabulary's plain names and caps
    "olley.physics": ("olley.", "olley_shared.schemas", "olley_ui", "pydantic", *WEB),
    # vehicles: core objects with their sources, no schemas, no web layer
    "olley.vehicles": ("olley.api", "olley.lecture", "olley_shared.schemas", "olley_ui",
                       "pydantic", "viser", *WEB),
    # the lecture's figures come from the core, not from the web layer
    "olley.lecture": ("olley.api", "olley_ui", *WEB),
    # services: request model -> core -> answer model; no HTTP
    "olley.api.services": ("olley.api.routes", "olley.api.middleware", "olley.api.main",
                           "olley.api.responses", "olley.api.deps", "olley_ui", *WEB),
    # jobs: below the services, but for the plan and the one error type
    "olley.api.jobs": ("olley.api.routes", "olley.api.middleware", "olley.api.main",
                       "olley.api.services.", "olley_ui", *WEB),
    # routes: HTTP only, one service call; no numbers computed here
    "olley.api.routes": ("numpy", "scipy", "olley.physics", "olley.vehicles", "olley.lecture",
                         "olley.api.jobs", "olley.api.middleware", "olley_ui"),
    # middleware: wraps requests; knows the services' error type, nothing else of them
    "olley.api.middleware": ("olley.api.routes", "olley.physics", "olley.vehicles",
                             "olley.api.jobs", "olley.api.services.", "olley_ui"),
    # the shared schemas and the dashboard never import the backend
    "olley_shared": ("olley.", "olley_ui"),
    "olley_ui": ("olley.",),
}  # fmt: skip
"""package -> forbidden import prefixes (a prefix ending in "." forbids the submodules only)."""

ALLOWED: dict[str, tuple[str, ...]] = {
    "olley.api.jobs": ("olley.api.services.errors",),
    "olley.api.middleware": ("olley.api.services.errors",),
}
"""package -> imports allowed although a forbidden prefix matches them."""


def _module_name(path: Path) -> str:
    for top, root in ROOTS.items():
        if path.is_relative_to(root / top):
            parts = path.relative_to(root).with_suffix("").parts
            return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
    raise ValueError(path)


def _imports(path: Path) -> set[str]:
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            found.add(base)
            found |= {f"{base}.{alias.name}" for alias in node.names}
    return found


def _modules() -> list[Path]:
    return sorted(p for top, root in ROOTS.items() for p in (root / top).rglob("*.py"))


def _forbidden(imported: str, prefixes: tuple[str, ...]) -> bool:
    for prefix in prefixes:
        if prefix.endswith("."):
            if imported.startswith(prefix):
                return True
        elif imported == prefix or imported.startswith(prefix + "."):
            return True
    return False


def _rule_of(module: str) -> str | None:
    owners = [p for p in RULES if module == p or module.startswith(p + ".")]
    return max(owners, key=len) if owners else None


def test_every_rule_names_a_package_that_exists() -> None:
    names = {_module_name(p) for p in _modules()}
    for package in RULES:
        assert package in names, package


@pytest.mark.parametrize("path", _modules(), ids=lambda p: _module_name(p))
def test_the_module_keeps_the_import_rule(path: Path) -> None:
    module = _module_name(path)
    package = _rule_of(module)
    if package is None:
        return
    allowed = ALLOWED.get(package, ())
    bad = sorted(
        imported
        for imported in _imports(path)
        if _forbidden(imported, RULES[package])
        and not any(imported == a or imported.startswith(a + ".") for a in allowed)
        and not imported.startswith(package + ".")
        and imported != package
    )
    assert not bad, f"{module} ({package}) imports {bad}"


def test_the_rule_catches_a_route_that_computes() -> None:
    """The checker itself: a route module importing numpy and the core is caught."""
    fake = REPO / "backend" / "olley" / "api" / "routes" / "fake_route_for_the_test.py"
    source = "import numpy as np\nfrom olley.physics import sdof\nfrom . import health\n"
    imports = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            imports |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            imports.add(node.module)
    assert _rule_of(_module_name(fake)) == "olley.api.routes"
    caught = {i for i in imports if _forbidden(i, RULES["olley.api.routes"])}
    assert caught == {"numpy", "olley.physics"}
