PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
DATA ?= data/synth

.PHONY: setup test bench complexity data train evaluate clean

TRAIN_OUT ?= out/train
DEMO_CHECKPOINT := checkpoints/demo_small.pt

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
	$(PY) -m export bench

complexity: setup
	$(PY) -m model complexity --config paper

# The default synthetic dataset (sim/): 10 participants x 38 gestures x 4 repetitions
# of 1 s at 320x180, 30 Hz labels: 45,600 frames, ~0.9 GB, about 10 minutes on 2 cores.
data: setup
	$(PY) -m sim generate --out $(DATA) --preset default --seed 0 --workers 2

$(DATA)/dataset.json:
	$(MAKE) data

# The demo model (config small) in four resumable stages; the weights-only final
# checkpoint lands in $(DEMO_CHECKPOINT). About 35 minutes on 2 cores.
train: setup $(DATA)/dataset.json
	$(PY) -m model train --config demo --data $(DATA) --out $(TRAIN_OUT) --export $(DEMO_CHECKPOINT)

evaluate: setup $(DATA)/dataset.json
	$(PY) -m model evaluate --checkpoint $(DEMO_CHECKPOINT) --data $(DATA) --split heter \
		--json $(TRAIN_OUT)/eval_heter.json --plots docs/eval

clean:
	rm -rf $(VENV) .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
