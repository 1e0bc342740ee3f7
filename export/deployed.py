"""Classifier inputs as deployed (`python -m export deployed-clips`): the keypoints the
runtime's gesture classifier samples on training sequences, produced by the runtime itself.

The weights are exported to a bundle, each training sequence runs through
`runtime.Pipeline` at each feed (a runtime mode at an output rate, "keyframe@60"), and what
its gesture runner kept (held and tracked frames, confidence decayed as the runtime decays
it) is sampled at the classifier's rate on the grid of the runtime's own classifier
windows, so every window the runtime ran is one of the clips. No part of the scheduler is
re-implemented here, so the clips follow the runtime as it changes. The model's `deployed`
training stage reads the file this writes (model/deployed.py).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from model.deployed import parse_feed, read_runtime_clips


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


def write_runtime_clips(checkpoint: str | Path, data_root: str | Path, split: str, feeds: list[str],
                        runtime_config: str | None, window_frames: int, out: str | Path, log=print) -> bool:
    """The runtime's keypoints of `checkpoint`'s weights on the `split` training sequences,
    per feed, into `out` (.npz: kp<feed>_<sequence>, conf<feed>_<sequence>, and what they
    were made from: the weights' hash, the feeds, the sequence names and the runtime
    settings), with the bundle in `<out's folder>/deployed_bundle`. False (nothing done)
    when `out` already holds them."""
    from tqdm import tqdm

    from common.atomic import atomic_path
    from common.outputs import check_output_file
    from dataset import load_dataset
    from model.checkpoint import load_checkpoint
    from model.train import pose_weights_hash
    from runtime import load_config

    from .bundle import write_bundle

    check_output_file(out, inputs=(checkpoint,), option="--out")
    settings = [load_config(runtime_config, rate_hz=parse_feed(f)[1], threads=1).as_dict() for f in feeds]
    model, _ = load_checkpoint(checkpoint)
    dataset = load_dataset(data_root)
    names = dataset.list(split, "train")
    weights = pose_weights_hash(model, classifier=True)
    held = read_runtime_clips(out, weights, feeds, names)
    if held is not None and json.loads(str(held["settings"])) == settings:
        log(f"{out}: already holds the runtime's keypoints of these weights, feeds and settings")
        return False
    bundle_dir = Path(out).parent / "deployed_bundle"
    log(f"exporting {checkpoint} to {bundle_dir}")
    write_bundle(model, dataset.rig, bundle_dir, checkpoint=checkpoint, samples=2, window_frames=window_frames,
                 log=lambda *_: None)
    arrays = {}
    for f, feed in enumerate(feeds):
        with tqdm(total=len(names), desc=f"runtime keypoints ({feed})") as bar:
            kp, conf, _ = runtime_keypoints(bundle_dir, data_root, names, feed, runtime_config, progress=bar)
        arrays |= {f"kp{f}_{i}": k for i, k in enumerate(kp)} | {f"conf{f}_{i}": c for i, c in enumerate(conf)}
    with atomic_path(out) as tmp:
        np.savez(tmp, weights=np.array(weights), feeds=np.array(json.dumps(list(feeds))),
                 names=np.array(json.dumps(names)), settings=np.array(json.dumps(settings)), **arrays)
    log(f"wrote {out}: {len(feeds)} feed(s) x {len(names)} sequences")
    return True
