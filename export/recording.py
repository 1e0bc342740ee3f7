"""The short stereo recording a bundle carries for frame-by-frame conformance."""
from __future__ import annotations

from pathlib import Path

import numpy as np

import dataset
import events
from calibration import StereoRig

FRAME_US = 33_333  # 30 Hz, the default label rate


def load_recording(folder: str | Path | None, rig: StereoRig, frames: int = 10, seed: int = 0):
    """(left EventArray, right EventArray, frame end times (F,) int64 us) for a bundle.

    folder: a sequence folder (the dataset layout: left/right event files, optional
    meta.json and labels.npz with t_us); None simulates a short two-hand sequence through `rig`.
    """
    if folder is None:
        import sim  # the simulator (OpenCV) only when asked for

        return sim.simulate_recording(rig, frames, seed)
    folder = Path(folder)
    w, h = rig.cam0.resolution
    files = dataset.sequence_files(folder)
    left = events.read_events(files["left"], resolution=(w, h))
    right = events.read_events(files["right"], resolution=(w, h))
    if (left.width, left.height) != (w, h):
        raise ValueError(f"{folder}: events are {left.width}x{left.height} but the calibration is {w}x{h}")
    if files["labels"].exists():
        t_ends = dataset.load_labels(files["labels"], keys=("t_us",))["t_us"][:frames]
    else:
        t_ends = left.t[0] + FRAME_US * np.arange(1, frames + 1, dtype=np.int64)
    return left, right, np.asarray(t_ends, dtype=np.int64)
