"""Calibration data readers: recorded graph feeds handed to ONNX Runtime's calibrators."""
from __future__ import annotations

import sys

import numpy as np
from onnxruntime.quantization import CalibrationDataReader
from tqdm import tqdm

from .errors import CalibrationDataError


def subsample(items: list, limit: int | None) -> list:
    """At most `limit` items, evenly spread over the list (all when limit is None)."""
    if limit is None or len(items) <= limit:
        return list(items)
    keep = np.linspace(0, len(items) - 1, limit).round().astype(int)
    return [items[i] for i in keep]


class FeedReader(CalibrationDataReader):
    """Feeds a list of input dicts (name -> float32 array) one by one, with a progress bar.

    The feeds come from dataset recordings: LNES frames with the backbone's gate state for
    the backbone, cached FP32 backbone outputs plus the rig for the refiner, keypoint
    windows for the classifier.
    """

    def __init__(self, graph: str, feeds: list[dict], input_names: list[str], progress: bool = True):
        if not feeds:
            raise CalibrationDataError(
                f"calibration of {graph}: no samples (the calibration split gave no frames; "
                "check --data, --split and --calibration-sequences)")
        missing = [n for n in input_names if n not in feeds[0]]
        if missing:
            raise CalibrationDataError(f"calibration of {graph}: feeds lack input(s) {missing}")
        self.graph = graph
        self.feeds = [{n: np.ascontiguousarray(f[n], dtype=np.float32) for n in input_names} for f in feeds]
        self.progress = progress
        self.rewind()

    def __len__(self) -> int:
        return len(self.feeds)

    def rewind(self) -> None:
        self._next = 0
        self._bar = None

    def get_next(self):
        if self._bar is None and self.progress:
            self._bar = tqdm(total=len(self.feeds), desc=f"calibrate {self.graph}", unit="sample",
                             file=sys.stderr, leave=True)
        if self._next >= len(self.feeds):
            if self._bar is not None:
                self._bar.close()
            return None
        feed = self.feeds[self._next]
        self._next += 1
        if self._bar is not None:
            self._bar.update(1)
        return feed
