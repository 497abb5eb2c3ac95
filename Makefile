# Olley: two commands on a fresh machine with Python 3.11+.
#   make run        - create .venv, install Olley from requirements.lock, start `olley serve`
#   make test       - create .venv from requirements-dev.lock, then lint, type-check and the whole suite
#   make test-fast  - the same without the tests marked slow (browser, Dask clusters, long runs)
#   make lock       - re-resolve both lock files from pyproject.toml (keeps versions that still fit)
#   make upgrade    - re-lock to the newest versions pyproject.toml allows, then `make test`
#
# Every install goes through pip with --require-hashes: the exact versions and sha256 hashes of
# the lock files, transitive dependencies and the build backend included, then Olley itself,
# editable and without dependencies of its own.

PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
PIP := $(BIN)/python -m pip
PYTEST := $(BIN)/python -m pytest --durations=10

.PHONY: run test test-fast lint typecheck hadolint pytest pytest-fast lock upgrade bench clean

$(BIN)/python:
	$(PYTHON) -c 'import sys; assert sys.version_info >= (3, 11), "Olley needs Python 3.11+"'
	$(PYTHON) -m venv $(VENV)

# The project is installed without build isolation: its build backend (setuptools) is in the lock,
# so nothing unpinned is fetched to build it.
define install_locked
	$(PIP) install --quiet --require-hashes -r $(1)
	$(PIP) install --quiet --no-deps --no-build-isolation -e .
endef

$(VENV)/.installed: requirements.lock pyproject.toml | $(BIN)/python
	$(call install_locked,requirements.lock)
	touch $@

$(VENV)/.installed-test: requirements-dev.lock pyproject.toml | $(BIN)/python
	$(call install_locked,requirements-dev.lock)
	touch $(VENV)/.installed $@

run: $(VENV)/.installed
	$(BIN)/olley serve

lint: $(VENV)/.installed-test
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

typecheck: $(VENV)/.installed-test
	$(BIN)/mypy backend shared

hadolint: $(VENV)/.installed-test
	$(BIN)/hadolint docker/Dockerfile

pytest: $(VENV)/.installed-test
	$(PYTEST)

pytest-fast: $(VENV)/.installed-test
	$(PYTEST) -m 'not slow'

test: lint typecheck hadolint pytest

test-fast: lint typecheck hadolint pytest-fast

# Both lock files come from pyproject.toml, for CPython 3.11 and newer (a universal resolution:
# one version of each package wherever it can be, with environment markers where it cannot), with
# the build backend of [build-system] read from pyproject.toml too. requirements.lock (the
# package, for `make run` and the Docker image) is resolved within requirements-dev.lock (the
# package with its test and dev extras), so the two never disagree on a version.
UV_COMPILE := $(BIN)/uv pip compile --quiet --universal --fork-strategy fewest \
	--python-version 3.11 --generate-hashes --custom-compile-command 'make lock'
BUILD_REQUIRES := $(BIN)/python -c 'import tomllib; \
	print(*tomllib.load(open("pyproject.toml", "rb"))["build-system"]["requires"], sep="\n")'

define compile_locks
	$(BUILD_REQUIRES) | $(UV_COMPILE) $(1) pyproject.toml - --all-extras -o requirements-dev.lock
	$(BUILD_REQUIRES) | $(UV_COMPILE) $(1) pyproject.toml - -c requirements-dev.lock \
		-o requirements.lock
endef

lock: $(VENV)/.installed-test
	$(call compile_locks,)

upgrade: $(VENV)/.installed-test
	$(call compile_locks,--upgrade)
	$(MAKE) test

bench: $(VENV)/.installed-test
	$(BIN)/python benchmarks/bench_api.py
	$(BIN)/python benchmarks/bench_load.py
	$(BIN)/python benchmarks/bench_simulation.py
	$(BIN)/python benchmarks/bench_sweep.py
	$(BIN)/python benchmarks/bench_dashboard.py
	$(BIN)/python benchmarks/bench_frame_cost.py

clean:
	rm -rf $(VENV) .mypy_cache .ruff_cache .pytest_cache .hypothesis
