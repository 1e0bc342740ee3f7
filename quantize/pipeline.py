"""Dataset recordings for the quantization gate, run through the bundle's engine as the
runtime's ALWAYS-FULL mode runs them (`bundle.run_full`: backbone + refiner every frame,
gate state carried; the classifier over the sequence's windows, logits averaged).
"""
from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from bundle import Engine, Preprocessing, SequenceRun, run_full, sequence_logits
from dataset import STATUS_INVALID

CLIP_STRIDE = 4  # frames between classifier windows


@dataclass
class Recording:
    """One dataset sequence at model resolution: rescaled events, frame end times, labels."""

    name: str
    left: "events.EventArray"  # noqa: F821
    right: "events.EventArray"  # noqa: F821
    t_us: np.ndarray          # (F,) int64 frame end times
    joints_3d: np.ndarray     # (F, 42, 3) mm, camera-0 frame
    valid_3d: np.ndarray      # (F, 42) bool
    gesture: int


def load_recording(dataset, name: str, pre: Preprocessing) -> Recording:
    """A dataset sequence with its events rescaled to the model grid."""
    seq = dataset.sequence(name)
    lab = seq.labels
    return Recording(name, seq.left.rescaled(pre.width, pre.height), seq.right.rescaled(pre.width, pre.height),
                     np.asarray(lab["t_us"], dtype=np.int64), lab["joints_3d"].astype(np.float32),
                     lab["status"] != STATUS_INVALID, int(lab["gesture"]))


def run_sequence(engine: Engine, rec: Recording, keep_feeds: bool = False) -> SequenceRun:
    """ALWAYS-FULL over one recording, classifier windows of the bundle's exported T."""
    return run_full(engine, (rec.left, rec.right), rec.t_us, window=engine.bundle.classifier_window,
                    stride=CLIP_STRIDE, keep_feeds=keep_feeds)


def run_sequences(bundle, sessions: dict | None, recs: list[Recording], keep_first_feeds: bool = False,
                  workers: int | None = None) -> list[SequenceRun]:
    """`run_sequence` over `recs` (results in their order) on `workers` threads (default: one
    per core), each with an Engine of its own over the shared sessions (an engine carries a
    gate state). The work is ONNX Runtime runs and compiled LNES, which release the GIL, so
    two threads on two cores take half the time, with results identical to one thread."""
    local = threading.local()

    def one(item):
        i, rec = item
        engine = getattr(local, "engine", None)
        if engine is None:
            engine = local.engine = Engine(bundle, sessions)
        return run_sequence(engine, rec, keep_feeds=keep_first_feeds and i == 0)

    workers = max(1, min(workers or os.cpu_count() or 1, len(recs)))
    if workers == 1:
        return [one(item) for item in enumerate(recs)]
    with ThreadPoolExecutor(workers) as pool:
        return list(pool.map(one, enumerate(recs)))


def classify(engine: Engine, keypoints: np.ndarray, confidence: np.ndarray) -> np.ndarray:
    """(F, 2, 42, 2) px refined keypoints and (F, 2, 42) confidence -> (38,) mean logits."""
    return sequence_logits(engine, keypoints, confidence, engine.bundle.classifier_window, CLIP_STRIDE)[0]
