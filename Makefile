# Olley: two commands on a fresh machine with Python 3.11+.
#   make run   - create .venv, install Olley, start `olley serve` (API :8000, dashboard :8080)
#   make test  - create .venv with the test extras, then lint, type-check and run the whole suite

PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin

.PHONY: run test lint typecheck hadolint pytest bench clean

$(BIN)/python:
	$(PYTHON) -c 'import sys; assert sys.version_info >= (3, 11), "Olley needs Python 3.11+"'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(VENV)/.installed-test: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[test]'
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
	$(BIN)/python -m pytest

test: lint typecheck hadolint pytest

bench: $(VENV)/.installed-test
	$(BIN)/python benchmarks/bench_api.py
	$(BIN)/python benchmarks/bench_load.py
	$(BIN)/python benchmarks/bench_simulation.py
	$(BIN)/python benchmarks/bench_sweep.py
	$(BIN)/python benchmarks/bench_dashboard.py
	$(BIN)/python benchmarks/bench_frame_cost.py

clean:
	rm -rf $(VENV) .mypy_cache .ruff_cache .pytest_cache .hypothesis
