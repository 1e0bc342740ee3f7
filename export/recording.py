"""The short stereo recording a bundle carries for frame-by-frame conformance."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

import events
from calibration import StereoRig

FRAME_US = 33_333  # 30 Hz, the default label rate


def _event_file(folder: Path, view: str) -> Path:
    meta = folder / "meta.json"
    if meta.exists():
        files = json.loads(meta.read_text()).get("files", {})
        if view in files:
            return folder / files[view]
    found = sorted(p for p in folder.glob(f"{view}.*") if p.suffix in (".raw", ".dat", ".npz", ".csv"))
    if not found:
        raise FileNotFoundError(f"{folder}: no {view} event file ({view}.raw, .dat, .npz or .csv)")
    return found[0]


def load_recording(folder: str | Path | None, rig: StereoRig, frames: int = 10, seed: int = 0):
    """(left EventArray, right EventArray, frame end times (F,) int64 us) for a bundle.

    folder: a sequence folder (the `sim/` layout: left/right event files, optional
    labels.npz with t_us); None simulates a short two-hand sequence through `rig`.
    """
    if folder is None:
        return simulate_recording(rig, frames, seed)
    folder = Path(folder)
    w, h = rig.cam0.resolution
    left = events.read_events(_event_file(folder, "left"), resolution=(w, h))
    right = events.read_events(_event_file(folder, "right"), resolution=(w, h))
    if (left.width, left.height) != (w, h):
        raise ValueError(f"{folder}: events are {left.width}x{left.height} but the calibration is {w}x{h}")
    labels = folder / "labels.npz"
    if labels.exists():
        with np.load(labels) as z:
            t_ends = z["t_us"][:frames]
    else:
        t_ends = left.t[0] + FRAME_US * np.arange(1, frames + 1, dtype=np.int64)
    return left, right, np.asarray(t_ends, dtype=np.int64)


def simulate_recording(rig: StereoRig, frames: int = 10, seed: int = 0):
    """A bimanual synthetic sequence of `frames` frames at 30 Hz through `rig` (sim's generator)."""
    from hands.gestures import GESTURES
    from sim.esim import make_sensor
    from sim.sequence import SequenceSpec, SimSettings, frame_times_us, simulate_sequence

    w, h = rig.cam0.resolution
    gesture = next(g.index for g in GESTURES if g.hands == "both")
    settings = SimSettings(resolution=(w, h), duration_s=frames / 30.0)
    spec = SequenceSpec(0, gesture, 0, "normal", (seed, 0, gesture, 0, 0))
    sensors = tuple(make_sensor(w, h, [seed, view], settings.c_mean, settings.c_sigma, settings.hot_fraction,
                                settings.refractory_us) for view in range(2))
    result = simulate_sequence(spec, settings, rig, sensors)
    left, right = result.events
    return left, right, frame_times_us(settings.duration_s, settings.fps)[:frames]
