"""The physics core imports nothing from the web stack (a test walks the imports), and its
package docstrings list every module."""

from __future__ import annotations

import ast
import importlib
import json
import pkgutil
import subprocess
import sys
from pathlib import Path

import olley.physics
import pytest

FORBIDDEN = ("fastapi", "starlette", "pydantic", "viser", "httpx", "uvicorn")
PHYSICS_DIR = Path(olley.physics.__file__).parent


def _top_level(name: str) -> str:
    return name.split(".")[0]


def _module_names() -> list[str]:
    names = [olley.physics.__name__]
    names += [
        info.name for info in pkgutil.walk_packages(olley.physics.__path__, prefix="olley.physics.")
    ]
    return sorted(names)


def test_the_walk_finds_the_modules() -> None:
    # Guard against a walk that silently finds nothing.
    names = _module_names()
    for expected in ("olley.physics.sdof", "olley.physics.quarter_car", "olley.physics.wheelbase"):
        assert expected in names


@pytest.mark.parametrize("path", sorted(PHYSICS_DIR.rglob("*.py")), ids=lambda p: p.name)
def test_no_forbidden_import_statement(path: Path) -> None:
    # Static check of every .py file, including imports inside functions and TYPE_CHECKING.
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append(node.module)
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr == "import_module"
            and node.args
            and isinstance(node.args[0], ast.Constant)
            and isinstance(node.args[0].value, str)
        ):
            found.append(node.args[0].value)
    bad = sorted({name for name in found if _top_level(name) in FORBIDDEN})
    assert not bad, f"{path.name} imports {bad}"


def test_importing_every_module_loads_no_forbidden_package() -> None:
    # Dynamic check in a fresh interpreter: import every module of olley.physics (walked with
    # pkgutil), then look at sys.modules.
    script = (
        "import importlib, json, sys\n"
        f"for name in {_module_names()!r}:\n"
        "    importlib.import_module(name)\n"
        "print(json.dumps(sorted(sys.modules)))\n"
    )
    completed = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True, timeout=120
    )
    loaded = json.loads(completed.stdout.strip().splitlines()[-1])
    bad = sorted({name for name in loaded if _top_level(name) in FORBIDDEN})
    assert not bad, f"importing olley.physics loads {bad}"
    # The check can fail: the same subprocess does see a package it imports.
    assert "numpy" in {_top_level(name) for name in loaded}


def test_every_module_imports_in_process() -> None:
    for name in _module_names():
        assert importlib.import_module(name) is not None


def _listed(doc: str) -> set[str]:
    """The first word of each line of a docstring's "Modules" section."""
    section = doc.split("Modules\n-------", 1)[1].split("\n\n", 1)[0]
    return {line.split()[0] for line in section.splitlines() if line.strip()}


def _public_modules(directory: Path) -> set[str]:
    """The public modules and packages of a directory."""
    modules = {p.stem for p in directory.glob("*.py") if not p.stem.startswith("_")}
    packages = {p.name for p in directory.iterdir() if (p / "__init__.py").is_file()}
    return modules | {name for name in packages if not name.startswith("_")}


def test_the_package_docstring_lists_every_module() -> None:
    # Every public module and subpackage has a line there.
    listed = _listed(olley.physics.__doc__ or "")
    modules = _public_modules(PHYSICS_DIR)
    assert modules <= listed, sorted(modules - listed)


@pytest.mark.parametrize(
    "package",
    sorted(p.name for p in PHYSICS_DIR.iterdir() if (p / "__init__.py").is_file()),
)
def test_each_subpackage_docstring_lists_its_modules(package: str) -> None:
    module = importlib.import_module(f"olley.physics.{package}")
    listed = _listed(module.__doc__ or "")
    modules = _public_modules(PHYSICS_DIR / package)
    assert modules <= listed, sorted(modules - listed)
