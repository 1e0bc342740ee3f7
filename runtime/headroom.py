"""How close any REFINE-and-hold schedule can come to ALWAYS-FULL at a given frames/s ratio.

A scheduler sees neither the truth nor the future: the most it can aim for is to stay as
near ALWAYS-FULL's poses as its budget of model frames allows. The schedule that does so
knowing every frame's ALWAYS-FULL pose in advance (model frames placed where holding
would drift furthest) is found exactly by dynamic programming (:func:`hold_schedule`),
per sequence. Its MPJPE against ALWAYS-FULL's is the floor under what tuning `runtime
sweep` can reach (another schedule may score better on ground truth only by chance, within
the interval): if the floor misses a goal, no threshold will meet it, and the goal needs
a cheaper tier (more model frames for the same cost) rather than a better scheduler.

The floor is optimistic on purpose: TRACK frames cost nothing, `model_interval_ms` is
ignored, and a model frame gives ALWAYS-FULL's pose of that frame (at 60 Hz a REFINE after
held frames sees a refreshed gate instead). It scores poses only: the classifier is not
re-run on held keypoints.
"""
from __future__ import annotations

import math
import os
import time

import numpy as np

import bundle as fmt
from dataset import load_dataset
from hands import stats

from .bench import ALPHA, FPS_GOALS, MPJPE_RATIO_GOAL, label_frames, run_sequence, spread_names
from .config import load_config


def hold_deviation(poses: np.ndarray, scored: np.ndarray) -> np.ndarray:
    """(N, N) mm: D[j, i] = sum over joints of |poses[j] - poses[i]| where frame i is scored
    (0 elsewhere): what showing model frame j's pose at frame i departs from frame i's own.

    poses (N, 42, 3) mm; scored (N,) bool. Joints not finite in both frames add nothing."""
    d = np.linalg.norm(poses[:, None] - poses[None, :], axis=-1)   # (N, N, 42)
    return np.where(np.isfinite(d), d, 0.0).sum(-1) * scored[None, :]


def hold_schedule(deviation: np.ndarray, model_frames: int) -> np.ndarray:
    """(N,) index of the model frame whose pose each frame shows, for the schedule of at
    most `model_frames` model frames (frame 0 always one) with the least total deviation.

    deviation (N, N): D[j, i] for holding frame j's pose at frame i (j <= i used). Exact:
    the frames split into runs, each starting at a model frame, and best[k][e] (the least
    cost of frames [0, e) in k runs) is built up run by run."""
    n = len(deviation)
    k_max = max(1, min(int(model_frames), n))
    before = np.concatenate([np.zeros((n, 1)), np.cumsum(np.asarray(deviation, np.float64), axis=1)], axis=1)
    j, e = np.arange(n)[:, None], np.arange(n + 1)[None, :]
    run_cost = np.where(e > j, before - before[np.arange(n), np.arange(n)][:, None], np.inf)  # (j, e): run j..e-1
    best = np.full((k_max + 1, n + 1), np.inf)
    best[0, 0] = 0.0
    pick = np.zeros((k_max + 1, n + 1), int)
    for k in range(1, k_max + 1):
        total = best[k - 1, :n, None] + run_cost
        pick[k] = np.argmin(total, axis=0)
        best[k] = total[pick[k], np.arange(n + 1)]
    k = int(np.argmin(best[1:, n])) + 1     # more runs never cost more; the first least is kept
    holds, end = np.zeros(n, int), n
    for k in range(k, 0, -1):
        start = int(pick[k, end])
        holds[start:end] = start
        end = start
    return holds


def _error_sum(pose: np.ndarray, gt: np.ndarray, valid: np.ndarray) -> float:
    """mm: the sum of joint errors over valid joints, as runtime bench scores a frame."""
    err = np.linalg.norm(np.where(np.isfinite(pose), pose, 0.0) - gt, axis=-1)
    return float(err[valid].sum())


def sequence_floor(res: list, labels: dict, ratios) -> dict:
    """One ALWAYS-FULL run's frames (FrameResult list) and labels -> per ratio, the error
    sums (mm) of the least-deviation hold schedule and of a model frame every ceil(ratio)
    frames, beside ALWAYS-FULL's own, and the joints scored."""
    poses = np.stack([r.joints_3d for r in res]).astype(np.float64)
    pairs = label_frames(np.array([r.t_us for r in res]), labels["t_us"])
    valid = labels["status"] != 2
    # Warm-up frames have no pose in any mode: the schedule starts at the first pose.
    first = next((i for i in range(len(poses)) if np.isfinite(poses[i]).any()), len(poses))
    scored = np.zeros(len(poses), bool)
    scored[[j for j, _ in pairs if j >= first]] = True
    dev = hold_deviation(poses[first:], scored[first:])
    score = lambda holds: sum(_error_sum(poses[holds[j]], labels["joints_3d"][i], valid[i])  # noqa: E731
                              for j, i in pairs)
    identity = np.arange(len(poses))
    out = {"full": score(identity), "joints": int(sum(valid[i].sum() for _, i in pairs)),
           "frames": len(poses) - first, "ratios": {}}
    for ratio in ratios:
        holds, periodic = identity.copy(), identity.copy()
        n = len(poses) - first
        if n:
            holds[first:] = first + hold_schedule(dev, max(1, int(n / ratio)))
            step = math.ceil(ratio)
            periodic[first:] = first + (np.arange(n) // step) * step
        out["ratios"][ratio] = {"floor": score(holds), "periodic": score(periodic),
                                "model_frames": int(len(set(holds[first:].tolist())))}
    return out


def run_headroom(bundle_dir, data_root, sequences: int | None = 48, rates=(30.0, 60.0), ratios=None,
                 threads: int = 1, split: str = "test", offset: int = 0, progress=None) -> dict:
    """Per output rate, ALWAYS-FULL on each sequence and the floor of every hold schedule at
    each frames/s ratio (default: the rate's goal in runtime bench), with bootstrap
    intervals over sequences."""
    dataset = load_dataset(data_root)
    names = spread_names(dataset.list("heter", split), sequences, offset)
    b = fmt.open_bundle(bundle_dir, fmt.FP32, threads=threads)
    t0 = time.perf_counter()
    out = {"bundle": str(bundle_dir), "split": split, "sequences": len(names), "rates": {},
           "load_average_before": list(os.getloadavg())}
    for rate in rates:
        rr = tuple(ratios) if ratios else (FPS_GOALS.get(float(rate), 3.0),)
        cfg = load_config(threads=threads, rate_hz=rate)
        per = []
        for n, name in enumerate(names):
            run = run_sequence(b, dataset.path(name), "full", cfg)
            per.append(sequence_floor(run["res"], run["labels"], rr))
            if progress and (n + 1) % 50 == 0:
                progress(f"{rate:g} Hz: {n + 1}/{len(names)} sequences")
        full = np.array([p["full"] for p in per])
        joints = max(sum(p["joints"] for p in per), 1)
        rows = {}
        for ratio in rr:
            row = {"full_mpjpe_mm": float(full.sum() / joints)}
            for kind in ("floor", "periodic"):
                sums = np.array([p["ratios"][ratio][kind] for p in per])
                lo, hi = stats.bootstrap_ratio_bounds(sums, full, ALPHA)
                row[kind] = {"mpjpe_mm": float(sums.sum() / joints), "mpjpe_ratio": float(sums.sum() / full.sum()),
                             "interval": [lo, hi]}
            frames = sum(p["frames"] for p in per)
            row["model_frame_fraction"] = sum(p["ratios"][ratio]["model_frames"] for p in per) / max(frames, 1)
            row["goal"] = MPJPE_RATIO_GOAL
            row["floor_meets_goal"] = row["floor"]["mpjpe_ratio"] <= MPJPE_RATIO_GOAL
            rows[f"{ratio:g}"] = row
        out["rates"][f"{rate:g}"] = rows
    out["load_average_after"] = list(os.getloadavg())
    out["wall_s"] = time.perf_counter() - t0
    return out


def format_headroom(report: dict) -> str:
    lines = [f"{report['sequences']} HETER {report['split']} sequences, bundle {report['bundle']}: the least MPJPE "
             "any schedule of model frames and held poses can reach at a frames/s ratio (free TRACK frames), "
             "against ALWAYS-FULL of the same run"]
    for rate, rows in report["rates"].items():
        for ratio, row in rows.items():
            f, p = row["floor"], row["periodic"]
            verdict = "reachable" if row["floor_meets_goal"] else "out of reach of any hold schedule"
            lines.append(f"{rate} Hz, x{ratio}: ALWAYS-FULL {row['full_mpjpe_mm']:.2f} mm; best schedule "
                         f"{f['mpjpe_mm']:.2f} mm x{f['mpjpe_ratio']:.3f} [{f['interval'][0]:.3f}, {f['interval'][1]:.3f}] "
                         f"({100 * row['model_frame_fraction']:.1f} % model frames); a model frame every "
                         f"{math.ceil(float(ratio))}: x{p['mpjpe_ratio']:.3f} [{p['interval'][0]:.3f}, "
                         f"{p['interval'][1]:.3f}]; goal MPJPE <= x{row['goal']}: {verdict}")
    return "\n".join(lines)
