PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
DATA ?= data/synth
# Evaluation data: the HETER test participants (1, 2, 9) drawn with another seed, so another
# simulated sensor (contrast thresholds, hot pixels) than any training sequence saw.
TEST_SEED ?= 3
TEST_DATA ?= data/heter_test_seed$(TEST_SEED)
BUNDLES ?= out/bundles

.PHONY: setup test fuzz bench soak complexity data test-data train train-snapshot evaluate quantize study demo docs-check clean

TRAIN_OUT ?= out/train
DEMO_CHECKPOINT := checkpoints/demo_small.pt

setup: $(VENV)/.installed

$(VENV)/.installed: requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	touch $@

# One worker per core, whole files per worker (module fixtures build once per file), one
# OpenMP thread per worker: two workers each spinning two torch threads on two cores wait
# on each other.
test: setup
	OMP_NUM_THREADS=1 $(PY) -m pytest -q -n auto --dist loadfile

# A longer, randomised search for new failing inputs (the suite itself is derandomised, so a
# green `make test` stays green): decoders under corrupted bytes, and the corrupted
# recordings through `runtime run`. A failure prints the input that reproduces it.
fuzz: setup
	EVENTS_FUZZ_RANDOM=1 EVENTS_FUZZ_EXAMPLES=2000 $(PY) -m pytest -q tests/test_events_fuzz.py
	EVENTS_FUZZ_RANDOM=1 EVENTS_FUZZ_EXAMPLES=300 $(PY) -m pytest -q tests/test_events_stream.py -k "property or random"
	$(PY) -m pytest -q tests/test_runtime_errors.py

# Speed targets, each printed as a ratio measured in the same run. The runtime and
# host-latency parts need the demo bundle and `make data`.
bench: setup $(BUNDLES)/small/manifest.json $(BUNDLES)/tiny/manifest.json $(BUNDLES)/paper/manifest.json $(TEST_DATA)/dataset.json
	$(PY) -m events bench
	$(PY) -m model bench
	$(PY) -m model bench --train --data $(DATA)
	$(PY) -m export bench
	$(PY) -m runtime bench --bundle $(BUNDLES)/small --data $(TEST_DATA) --sequences 48
	$(PY) -m runtime bench --bundle $(BUNDLES)/small --data $(TEST_DATA) --sequences 48 --rates 30 --config runtime/refine_on_speed.yaml
	$(PY) -m runtime bench --bundle $(BUNDLES)/small --data $(TEST_DATA) --sequences 48 --config runtime/refine_on_activity.yaml
	$(PY) -m runtime bench --bundle $(BUNDLES)/small --data $(TEST_DATA) --sequences 48 --config runtime/refine_every_100ms.yaml
	$(PY) -m runtime headroom --bundle $(BUNDLES)/small --data $(TEST_DATA) --sequences 48
	$(PY) -m device_profiles make-int8 $(BUNDLES)/tiny --out $(BUNDLES)/tiny_int8
	$(PY) -m device_profiles make-int8 $(BUNDLES)/paper --out $(BUNDLES)/paper_int8
	$(PY) -m device_profiles host-report --bundles $(BUNDLES)/tiny_int8 $(BUNDLES)/paper_int8


$(BUNDLES)/small/manifest.json: $(DEMO_CHECKPOINT) $(DATA)/dataset.json
	$(PY) -m export bundle --checkpoint $(DEMO_CHECKPOINT) --calibration $(DATA)/calibration.yaml --out $(BUNDLES)/small

$(BUNDLES)/%/manifest.json: $(DATA)/dataset.json
	$(PY) -m export bundle --config $* --calibration $(DATA)/calibration.yaml --out $(BUNDLES)/$* --samples 2 --recording-frames 2

# An hour of stream time through the live path (a test sequence looped over loopback TCP, x2,
# x1 for minutes 25 to 30): RSS and latency against stream time in out/soak/report.md.
# About 35 minutes on 2 cores.
soak: setup $(BUNDLES)/small/manifest.json $(TEST_DATA)/dataset.json
	$(PY) -m runtime soak --bundle $(BUNDLES)/small --sequence $(TEST_DATA)/sequences/p01_g00_r0_low \
		--minutes 60 --speed 2 --realtime 25:30 --out out/soak

# INT8 / FP16 variants of the demo bundle behind the task-accuracy gate (HETER test split
# of the unseen seed).
quantize: setup $(BUNDLES)/small/manifest.json $(TEST_DATA)/dataset.json
	$(PY) -m quantize $(BUNDLES)/small --precision all --data $(TEST_DATA) --split heter

# The whole toolchain on the embedded default, ending in out/demo/report.md.
demo: setup
	$(PY) -m demo --out out/demo

# The README's three recipes and docs/bring-your-own.md, as written (docs/run_recipes.py):
# a few minutes on 2 cores.
docs-check: setup
	$(PY) docs/run_recipes.py README.md docs/bring-your-own.md

complexity: setup
	$(PY) -m model complexity --config paper

# The default synthetic dataset (sim/): 10 participants x 38 gestures x 4 repetitions
# of 1 s at 320x180, 30 Hz labels: 45,600 frames, ~0.9 GB, about 10 minutes on 2 cores.
data: setup
	$(PY) -m sim generate --out $(DATA) --preset default --seed 0 --workers 2

$(DATA)/dataset.json:
	$(MAKE) data

# The HETER test split again with seed $(TEST_SEED): 456 sequences, about 5 minutes on 2 cores.
test-data: setup
	$(PY) -m sim generate --out $(TEST_DATA) --preset default --participants 1,2,9 --reps 0-3 \
		--seed $(TEST_SEED) --workers 2

$(TEST_DATA)/dataset.json:
	$(MAKE) test-data

# The demo model (config small) in six resumable stages; the weights-only final
# checkpoint lands in $(DEMO_CHECKPOINT). The run continues from the state committed in
# $(TRAIN_STATE) (`make train-snapshot` writes it) and records its learning curve on the
# unseen seed in $(TRAIN_OUT)/curve.jsonl.
TRAIN_STATE := checkpoints/train_state
train: setup $(DATA)/dataset.json $(TEST_DATA)/dataset.json
	$(PY) -m model train --config demo --data $(DATA) --out $(TRAIN_OUT) --resume-from $(TRAIN_STATE) \
		--heldout $(TEST_DATA) --eval-every 3000 --export $(DEMO_CHECKPOINT)

train-snapshot: setup
	$(PY) -m model snapshot --out $(TRAIN_OUT) --state $(TRAIN_STATE)
	$(PY) -m model curve $(TRAIN_STATE)/curve.jsonl --png docs/eval/learning_curve.png \
		--reference $(TRAIN_STATE)/reference.json

# On the unseen seed; `make evaluate TEST_DATA=$(DATA)` gives the figures on the training seed.
evaluate: setup $(TEST_DATA)/dataset.json
	$(PY) -m model evaluate --checkpoint $(DEMO_CHECKPOINT) --data $(TEST_DATA) --split heter \
		--json $(TRAIN_OUT)/eval_heter.json --plots docs/eval

# Where the 2D error comes from: short 2D-stage runs, one setting changed each, scored on the
# same frames of the unseen seed (model/configs/study_2d.yaml; README "Where the 2D error
# comes from"). Resumable; rows already measured are kept.
study: setup $(DATA)/dataset.json $(TEST_DATA)/dataset.json
	$(PY) -m model study --spec 2d --data $(DATA) --heldout $(TEST_DATA) --out out/study

clean:
	rm -rf $(VENV) .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
