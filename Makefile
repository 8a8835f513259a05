# Two commands do all the set-up themselves on a fresh machine:
#   make run    -- the main job on the shipped default device configuration
#   make test   -- the test suite
VENV   ?= .venv
PYTHON ?= python3
PY      = $(VENV)/bin/python

.PHONY: run test test-slow bench sysdeps

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[dev]'
	touch $@

# System libraries: ngspice for the drive circuits (coils). Installed with apt where we are
# root; otherwise we say what to install and carry on (the tests that need it skip, saying why).
sysdeps:
	@bash tools/sysdeps.sh

run: $(VENV)/.installed sysdeps
	$(VENV)/bin/braille-sim dot

test: $(VENV)/.installed sysdeps
	$(PY) -m pytest -q

test-slow: $(VENV)/.installed sysdeps
	$(PY) -m pytest -q -m slow

bench: $(VENV)/.installed
	$(PY) benchmarks/bench_dot.py
