# OmniWheels: set-up, tests and demo. Run from the repository root.
VENV ?= .venv
PYTHON ?= python3
PY := $(VENV)/bin/python

.PHONY: all venv test test-fast test-openmodelica demo bench bench-smoke clean distclean

all: test

venv: $(VENV)/.installed

# Rebuilt when requirements.txt is newer than the stamp.
$(VENV)/.installed: requirements.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet -r requirements.txt
	touch $@

# On every core, one test file per worker at a time (a file's fixtures are built once; the files that
# share the examples' simulations run in one worker: tests/conftest.py); the tests that need
# OpenModelica or MuJoCo have targets of their own (test-openmodelica, bench).
PYTEST_WORKERS ?= auto
test: $(VENV)/.installed
	tools/system-packages
	$(PY) -m harness lint
	$(PY) -m ruff check harness tests
	$(PY) -m mypy
	$(PY) -m pytest -ra -n $(PYTEST_WORKERS) --dist loadscope -m "not openmodelica and not mujoco"

# One case of each part of the physics and of each tool (tests/conftest.py FAST): minutes, not half an hour.
test-fast: $(VENV)/.installed
	$(PY) -m harness lint
	$(PY) -m ruff check harness tests
	$(PY) -m pytest -ra -n $(PYTEST_WORKERS) --dist loadscope -m "fast and not openmodelica and not mujoco"

# Needs omc on PATH (docs/openmodelica.md); its tests fail, not skip, without it.
test-openmodelica: $(VENV)/.installed
	$(PY) -m pytest -ra -m openmodelica

# The README's pictures (docs/) are the demo's: the forklift zigzag's animation and trajectory, two diagrams.
demo: $(VENV)/.installed
	$(PY) -m harness demo --out build/demo
	mkdir -p docs
	cp build/demo/animations/OmniWheels.Examples.MecanumZigzag.gif docs/forklift-zigzag.gif
	cp build/demo/OmniWheels.Examples.MecanumZigzag.trajectory.png docs/forklift-zigzag-trajectory.png
	cp build/demo/OmniWheels.Wheels.Examples.SingleRollerWheelOnRig.diagram.svg docs/single-roller-wheel-rig.diagram.svg
	cp build/demo/OmniWheels.Verification.PlanarSpringDamper.diagram.svg docs/planar-spring-damper.diagram.svg

# The bench's extra (MuJoCo) is installed here only, never by make test.
$(VENV)/.bench-installed: requirements-bench.txt $(VENV)/.installed
	$(PY) -m pip install --quiet -r requirements-bench.txt
	touch $@

bench: $(VENV)/.bench-installed
	$(PY) -m pytest -q -m mujoco tests/test_bench.py
	$(PY) -m harness.outputs.bench

# CI: one short example on the cs route, no sweep, no MuJoCo (keeps the script working; no timing asserted).
bench-smoke: $(VENV)/.installed
	$(PY) -m harness.outputs.bench --smoke

clean:
	rm -rf build .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV)
