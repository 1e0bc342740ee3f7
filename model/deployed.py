"""Classifier inputs as deployed: the keypoints the runtime's gesture classifier samples on
training sequences, produced by the runtime itself.

The `deployed` training stage fine-tunes the classifier on these. A bundle of the current
weights runs each training sequence through `runtime.Pipeline` at each *feed* (a runtime
mode at an output rate, "keyframe@60"), and what its gesture runner kept (held and
tracked frames, confidence decayed as the runtime decays it) is sampled at the classifier's
rate on the grid of the runtime's own classifier runs, so every window the runtime ran is
one of the clips. No part of the scheduler is re-implemented here, so the clips follow the
runtime as it changes.
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

FEED_MODES = ("full", "keyframe")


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


def feeds_key(feeds, runtime_config) -> str:
    """sha256 of the feeds and every runtime setting they run under: with the weights, what
    runtime keypoints depend on."""
    from runtime import load_config

    settings = [load_config(runtime_config, rate_hz=parse_feed(f)[1], threads=1).as_dict() for f in feeds]
    return hashlib.sha256(json.dumps([list(feeds), settings], sort_keys=True).encode()).hexdigest()


def runtime_keypoints(bundle_dir: str | Path, data_root: str | Path, names: list[str], feed: str,
                      runtime_config: str | Path | None = None, progress=None
                      ) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """Per sequence of `names` (of the dataset at data_root): keypoints (F, 2, 42, 2) model
    px and confidence (F, 2, 42) as the classifier samples them, at times (F,) us, with the
    bundle's FP32 graphs run as `feed` ("keyframe@60") under `runtime_config`
    (runtime/default.yaml when None). The F times are the label times moved onto the grid
    of the runtime's first classifier window (its phase depends on the frames before the
    first pose; later windows lie on it to the rounding of frame times, under 1 us); a
    sequence on which the runtime kept no frame gets zero confidence.
    `progress`: a tqdm-like bar updated per sequence."""
    import bundle as fmt
    from dataset import load_dataset
    from runtime import load_config
    from runtime.bench import run_sequence
    from runtime.gestures import sample_kept

    mode, rate_hz = parse_feed(feed)
    cfg = load_config(runtime_config, rate_hz=rate_hz, threads=1)
    opened = fmt.open_bundle(bundle_dir, fmt.FP32, threads=1)
    dataset = load_dataset(data_root)
    step_us = 1e6 / cfg.classifier["sample_hz"]
    keypoints, confidence, times = [], [], []
    for name in names:
        run = run_sequence(opened, dataset.path(name), mode, cfg, keep_history=True)
        want = run["labels"]["t_us"].astype(np.float64)
        ran = [r.t_us for r in run["res"] if r.probs is not None]
        if ran:  # the grid of the first run's window, as GestureRunner computes it
            back = np.floor((ran[0] - want[0]) / step_us + 1e-9) - np.arange(len(want))
            want = ran[0] - step_us * back
        if run["history"]:
            kp, conf = sample_kept(run["history"], want)
        else:
            kp, conf = np.zeros((len(want), 2, 42, 2)), np.zeros((len(want), 2, 42))
        keypoints.append(kp.astype(np.float32))
        confidence.append(conf.astype(np.float32))
        times.append(want)
        if progress is not None:
            progress.update(1)
    return keypoints, confidence, times


def write_runtime_keypoints(path: str | Path, key: str, model, data_root, names: list[str], feeds,
                            runtime_config, window_frames: int, log=print) -> None:
    """Export `model` (torch, left as it is) to `<path's folder>/deployed_bundle`, run every
    feed over the sequences `names` and write their runtime_keypoints to `path` (.npz:
    kp<feed>_<sequence>, conf<feed>_<sequence> and `key`)."""
    import copy

    from tqdm import tqdm

    from common.atomic import atomic_path
    from dataset import load_dataset
    from export.bundle import write_bundle

    bundle_dir = Path(path).parent / "deployed_bundle"
    log(f"[deployed] exporting the current weights to {bundle_dir}")
    write_bundle(copy.deepcopy(model).cpu().eval(), load_dataset(data_root).rig, bundle_dir, samples=2,
                 window_frames=window_frames, log=lambda *_: None)
    arrays = {}
    for f, feed in enumerate(feeds):
        with tqdm(total=len(names), desc=f"runtime keypoints ({feed})") as bar:
            kp, conf, _ = runtime_keypoints(bundle_dir, data_root, names, feed, runtime_config, progress=bar)
        arrays |= {f"kp{f}_{i}": k for i, k in enumerate(kp)} | {f"conf{f}_{i}": c for i, c in enumerate(conf)}
    with atomic_path(path) as tmp:
        np.savez(tmp, key=np.array(key), **arrays)
