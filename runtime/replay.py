"""Replay a bundle's own recording in ALWAYS-FULL mode and compare with PyTorch's poses.

The recording (`conformance/recording/left.raw`, `right.raw`, frame end times `t_us` in
`expected.npz`) goes through the same FileSource and Pipeline as a live run; every
frame's graph outputs must match `expected.npz` within its tolerances: per element from
the `tol.<output>` arrays of expected.npz where the bundle has them (derived at export
from the sensitivity of the 3D lift to float32-sized 2D changes, see export/bundle.py),
else the manifest's flat `conformance.recording.tolerances`. Those tolerances are FP32's:
a quantized variant replays against the same PyTorch poses, and its rows show how far it
moved (`informational`), not a verdict.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

import bundle as fmt
from bundle import BundleError, open_bundle

from .config import load_config
from .pipeline import Pipeline
from .sources import FileSource
from .util import pass_fail_summary

OUTPUTS = ("keypoints_2d", "confidence", "joints_3d_init", "joints_3d", "keypoints_2d_refined")


@dataclass(frozen=True)
class ReplayRow(fmt.Agreement):
    """One recorded output over all frames: the worst |runtime - expected|, the tolerance of
    the element closest to failing, their ratio (pass: <= 1)."""

    output: str = ""
    frames: int = 0


def compare_output(name: str, got: np.ndarray, expected: np.ndarray, tolerance) -> ReplayRow:
    """got, expected (F, ...) in the output's unit; tolerance a scalar or an array of their shape."""
    a = fmt.agreement(got, expected, tolerance)
    return ReplayRow(a.max_abs, a.tolerance, a.ratio, name, len(got))


def replay_recording(bundle_dir: str | Path, threads: int = 1, variant: str = fmt.FP32,
                     verify_files: bool = True) -> list[ReplayRow]:
    """One row per recorded output: worst |runtime - expected| over all frames."""
    bundle = open_bundle(bundle_dir, variant, threads=threads, verify_files=verify_files)
    entry = (bundle.manifest.get("conformance") or {}).get("recording")
    mpath = bundle.root / "manifest.json"
    if not entry:
        raise BundleError(f"{mpath}: conformance.recording is empty (bundle exported without a recording)")
    for key in ("left", "right", "expected", "tolerances"):
        if key not in entry:
            raise BundleError(f"{mpath}: missing key 'conformance.recording.{key}'")
    epath = bundle.root / entry["expected"]
    try:
        with np.load(epath) as z:
            expected = {k: z[k] for k in z.files}
    except (OSError, ValueError) as err:
        raise BundleError(f"{epath}: cannot read ({err})") from None
    for key in ("t_us",) + OUTPUTS:
        if key not in expected:
            raise BundleError(f"{epath}: missing array '{key}'")
    # The export ran the model on every recorded frame from the first: no warm-up here.
    cfg = load_config(mode="full", threads=threads, scheduler={"min_history_ms": 0.0})
    pipe = Pipeline(bundle, cfg, mode="full")
    got = {k: [] for k in OUTPUTS}
    # The expected poses were computed without any clock shift between the views
    # (export.bundle.recording_lnes), so the replay uses none either.
    with FileSource(bundle.root / entry["left"], bundle.root / entry["right"], bundle.width, bundle.height,
                    pipe.dt_us, resolution=tuple(bundle.rig.cam0.resolution), frame_times=expected["t_us"],
                    time_offset_us=0.0, max_events_per_view=1 << 40) as source:
        for window in source.windows():
            out = pipe.process(window).model
            for k in OUTPUTS:
                got[k].append(out[k])
    frames = len(got["joints_3d"])
    if frames != len(expected["t_us"]):
        raise BundleError(f"{bundle.root / entry['left']}: the recording gave {frames} frames, "
                          f"expected.npz has {len(expected['t_us'])} ({source.stats['error'] or 'events ended'})")
    rows = []
    for k in OUTPUTS:
        tol = expected.get(f"tol.{k}", entry["tolerances"].get(k))
        if tol is None:
            raise BundleError(f"{mpath}: missing key 'conformance.recording.tolerances.{k}'")
        if np.ndim(tol) and np.shape(tol) != np.shape(expected[k]):
            raise BundleError(f"{epath}: 'tol.{k}' has shape {np.shape(tol)}, '{k}' {np.shape(expected[k])}")
        rows.append(compare_output(k, np.stack(got[k]), expected[k], tol))
    return rows


def format_replay(rows: list[ReplayRow]) -> str:
    lines = [f"{'output':<22}{'frames':>7}{'max |err|':>11}{'tol@worst':>11}{'err/tol':>9}  result"]
    lines += [f"{r.output:<22}{r.frames:>7}{r.max_abs:>11.2e}{r.tolerance:>11.2e}{r.ratio:>9.3f}  "
              f"{'PASS' if r.passed else 'FAIL'}" for r in rows]
    lines.append(pass_fail_summary(rows))
    return "\n".join(lines)
