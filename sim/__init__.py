"""Synthetic stereo event data: the embedded default dataset (numpy + OpenCV, never torch).

Two hands (21 joints each, MediaPipe order) of 10 synthetic participants perform the 38
gestures of ``hands.gestures`` in front of a head-mounted stereo pair of event cameras
(``calibration.StereoRig``); the scene is rendered at sub-millisecond steps and turned
into events by a contrast-threshold pixel model, with per-frame ground truth. The files
follow the layout real data will be converted into (README, "Synthetic data").

Public API (loaded on first use, so ``import sim.checkerboard`` stays light):

* :func:`generate_dataset`, :data:`PRESETS` - write a dataset (``python -m sim generate``);
* :func:`load_dataset`, :func:`list_sequences`, :func:`load_sequence`,
  :func:`load_labels` - read one back (the ``dataset`` package's, re-exported);
* :func:`simulate_sequence`, :class:`SimSettings`, :class:`SequenceSpec` - one sequence
  in memory; :func:`simulate_recording` - a short two-hand one through a given rig;
* :func:`default_rig`, :func:`rig_for_resolution` - the paper-like default rig.
"""

from __future__ import annotations

import importlib

# Values are modules relative to sim, except the readers, which live in the top-level
# ``dataset`` package (so ``sim.load_dataset`` does not load the simulator).
_EXPORTS = {
    "generate_dataset": ".dataset", "PRESETS": ".dataset", "sequence_specs": ".dataset",
    "HETER_TEST_PARTICIPANTS": ".dataset", "HOMO_TRAIN_REPS": ".dataset", "SIM_VERSION": ".dataset",
    "load_dataset": "dataset", "list_sequences": "dataset", "load_sequence": "dataset",
    "load_labels": "dataset", "Dataset": "dataset", "Sequence": "dataset",
    "simulate_sequence": ".sequence", "simulate_recording": ".sequence", "SimSettings": ".sequence",
    "SequenceSpec": ".sequence", "frame_times_us": ".sequence",
    "default_rig": ".rig", "rig_for_resolution": ".rig",
    "PARTICIPANTS": ".hand", "NUM_PARTICIPANTS": ".hand",
    "LIGHTING": ".esim", "EventSimulator": ".esim", "make_sensor": ".esim",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name], __name__), name)
    raise AttributeError(f"module 'sim' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_EXPORTS))
