# Two commands do all the set-up themselves on a fresh machine:
#   make run    -- the main job on the shipped default device configuration
#   make test   -- the test suite
# The display driven by the real BRLTTY (braille-sim serve), in two terminals:
#   make serve                            -- BRLTTY (vr driver) and the display's live view
#   make write TEXT="Hello, world!"       -- a BrlAPI client writes; the line refreshes
VENV   ?= .venv
PYTHON ?= python3
PY      = $(VENV)/bin/python

.PHONY: run test test-fast test-long bench sysdeps serve write

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[dev]'
	touch $@

# System libraries: ngspice for the drive circuits (coils), liblouis for grade 2 and other
# tables, brltty and python3-brlapi for `serve`. Installed with apt where we are root; otherwise we say what to install and carry on
# (the tests that need one skip, saying why; -rs lists the skips). Under CI=true a library
# that cannot be installed is an error, here and in the tests (tests/conftest.py).
sysdeps:
	@bash tools/sysdeps.sh

run: $(VENV)/.installed sysdeps
	$(VENV)/bin/braille-sim type "Hello, world!"

# the whole suite, slow validation included, on two processes (a file's tests stay on one, so
# its module fixtures are built once; about 7 minutes on 2 cores): what CI runs
test: $(VENV)/.installed sysdeps
	$(PY) -m pytest -q -rs -n 2 --dist loadfile -m "(slow or not slow) and not long"

# the production 3-D meshes (issue 16's validation; minutes each, not in CI)
test-long: $(VENV)/.installed sysdeps
	$(PY) -m pytest -q -rs -m long

# the fast tests only, for the edit-test loop
test-fast: $(VENV)/.installed sysdeps
	$(PY) -m pytest -q -rs

# BRLTTY in the foreground of `serve` (no console, speech or config; its files in a private
# /tmp directory, stopped with the display), BrlAPI at 127.0.0.1:$(BRLAPI) = TCP port 4101+$(BRLAPI)
BRLAPI ?= 10
TEXT   ?= Hello, world!
serve: $(VENV)/.installed sysdeps
	$(VENV)/bin/braille-sim serve --brltty --brlapi $(BRLAPI)

write: $(VENV)/.installed
	$(PY) -m controller.brltty --host 127.0.0.1:$(BRLAPI) "$(TEXT)"

bench: $(VENV)/.installed
	$(PY) benchmarks/bench_dot.py
