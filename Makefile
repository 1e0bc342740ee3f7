PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
DATA ?= data/synth

.PHONY: setup test bench complexity data clean

setup: $(VENV)/.installed

$(VENV)/.installed: requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	touch $@

test: setup
	$(PY) -m pytest -q

bench: setup
	$(PY) -m events bench
	$(PY) -m model bench

complexity: setup
	$(PY) -m model complexity --config paper

# The default synthetic dataset (sim/): 10 participants x 38 gestures x 4 repetitions
# of 1 s at 320x180, 30 Hz labels; about 10 minutes on 2 cores.
data: setup
	$(PY) -m sim generate --out $(DATA) --preset default --seed 0 --workers 2

clean:
	rm -rf $(VENV) .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
