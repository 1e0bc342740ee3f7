"""The `deployed` stage's inputs: classifier clips cut from the keypoints the runtime itself
produces on the training sequences.

The model package does not run the runtime (it never imports `runtime` or `export`): the
stage asks `python -m export deployed-clips` for them, which exports the stage's starting
weights to a bundle, runs each *feed* (a runtime mode at an output rate, "keyframe@60") over
the training sequences and writes what the runtime's gesture runner kept, sampled on the
grid of its classifier windows (export/deployed.py). That command keeps the file when it
was made from the same weights, feeds, sequences and runtime settings.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

FEED_MODES = ("full", "keyframe")
CLIPS_FILE = "keypoints_deployed.npz"


def parse_feed(feed: str) -> tuple[str, float]:
    """"keyframe@60" -> ("keyframe", 60.0); a ValueError names what is wrong."""
    mode, sep, rate = str(feed).partition("@")
    try:
        rate_hz = float(rate)
    except ValueError:
        rate_hz = float("nan")
    if not sep or mode not in FEED_MODES or not np.isfinite(rate_hz) or rate_hz <= 0:
        raise ValueError(f"feed {feed!r}: expected MODE@HZ with MODE one of {FEED_MODES} and HZ > 0, "
                         "for example 'keyframe@60'")
    return mode, rate_hz


def read_runtime_clips(path: str | Path, weights: str, feeds, names: list[str]) -> dict | None:
    """The arrays of a runtime-keypoints file (kp<feed>_<sequence>, conf<feed>_<sequence>)
    when it was made from `weights` (pose_weights_hash with the classifier) for `feeds`
    on the sequences `names`; None otherwise (or when there is none)."""
    path = Path(path)
    if not path.is_file():
        return None
    with np.load(path) as z:
        arrays = dict(z)
    made_for = (str(arrays.get("weights", "")), json.loads(str(arrays.get("feeds", "[]"))),
                json.loads(str(arrays.get("names", "[]"))))
    return arrays if made_for == (weights, list(feeds), list(names)) else None


def make_runtime_clips(checkpoint: str | Path, data_root: str | Path, split: str, feeds, runtime_config: str,
                       window_frames: int, out: str | Path) -> None:
    """Run `python -m export deployed-clips` on `checkpoint` (a subprocess: see the module
    docstring); its progress goes to this process's stderr. Raises RuntimeError if it fails."""
    cmd = [sys.executable, "-m", "export", "deployed-clips", "--checkpoint", str(checkpoint), "--data", str(data_root),
           "--split", split, "--feeds", *feeds, "--frames", str(window_frames), "--out", str(out)]
    if runtime_config:
        cmd += ["--runtime-config", runtime_config]
    if subprocess.run(cmd, cwd=Path(__file__).resolve().parents[1]).returncode != 0:
        raise RuntimeError(f"[deployed] {' '.join(cmd[1:])} failed (its error is above)")
