"""How close REFINE-and-hold schedules can come to ALWAYS-FULL at a given frames/s ratio.

With one model frame in `ratio` and the pose held in between, what MPJPE costs depends on
where the model frames go. Four placements are scored against ALWAYS-FULL, the budget
shared by all sequences:

- motion: the model frames placed, with hindsight, where the true pose changes most
  (dynamic programming per sequence, :func:`hold_schedule`). What is scored is the
  model's error, not the pose change it minimises, so another placement may score better
  by chance within the interval; but if hindsight misses a goal, a trigger on hand motion
  will hardly meet it, and the goal needs a cheaper tier (more model frames for the same
  cost) rather than a better trigger.
- sensor: a model frame as soon as the true pose has moved a threshold since the last one
  (:func:`sensor_holds`): a perfect pose-change sensor without foresight, what a trigger
  on the events could at best become.
- model: with hindsight, where ALWAYS-FULL's own pose changes most. It also sees where the
  model's error happens to jump from frame to frame, which nothing foretells.
- periodic: a model frame every ceil(ratio) frames, the clock the defaults run.

All four are optimistic alike: TRACK frames cost nothing and `model_interval_ms` is
ignored; a model frame gives ALWAYS-FULL's pose of that frame (a REFINE after held frames
sees the same gate input, the window one LNES length before).

Gestures: the classifier is re-run on each schedule's held keypoints (the runtime's
gesture runner, as KEYFRAME feeds it) and its sequence gesture scored against
ALWAYS-FULL's, paired. Beside them, the floor any schedule is judged against: ALWAYS-FULL's
own keypoints with the classifier run at the other phases of its cadence (`classifier.every`),
which changes nothing but which windows it sees.
"""
from __future__ import annotations

import heapq
import math
import os
import time
from dataclasses import dataclass

import numpy as np

import bundle as fmt
from dataset import load_dataset
from hands import stats

from .bench import ALPHA, FPS_GOALS, MPJPE_RATIO_GOAL, TOP1_DROP_GOAL_POINTS, error_sum_mm, label_frames, run_sequence, spread_names
from .config import load_config
from .gestures import GestureRunner


def hold_deviation(poses: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """(N, N) mm: D[j, i] = sum over joints k of weights[i, k] |poses[j, k] - poses[i, k]|:
    what showing frame j's pose at frame i departs from frame i's own, on the joints frame
    i is scored on.

    poses (N, 42, 3) mm; weights (N, 42), e.g. 1 on the valid joints of label frames and 0
    elsewhere. Joints not finite in both frames add nothing."""
    d = np.linalg.norm(poses[:, None] - poses[None, :], axis=-1)   # (N, N, 42)
    return (np.where(np.isfinite(d), d, 0.0) * weights[None]).sum(-1)


def truth_at(times_us: np.ndarray, labels: dict) -> np.ndarray:
    """(N, 42, 3) mm: the labelled joints at each frame time, linear between label times
    (NaN where either label's joint is invalid, or outside the labels)."""
    t, joints = labels["t_us"].astype(np.float64), labels["joints_3d"].astype(np.float64)
    joints = np.where((labels["status"] != 2)[..., None], joints, np.nan)
    if len(t) < 2:  # nothing to interpolate: a frame at the one label time gets it
        out = np.full((len(times_us), 42, 3), np.nan)
        out[times_us == (t[0] if len(t) else np.nan)] = joints[0] if len(t) else np.nan
        return out
    k = np.clip(np.searchsorted(t, times_us, side="right") - 1, 0, len(t) - 2)
    a = ((times_us - t[k]) / (t[k + 1] - t[k]))[:, None, None]
    with np.errstate(invalid="ignore"):
        out = (1 - a) * joints[k] + a * joints[k + 1]
    out = np.where(a == 0, joints[k], np.where(a == 1, joints[k + 1], out))  # a label time: that label alone
    return np.where((a >= 0) & (a <= 1), out, np.nan)


def hold_runs(deviation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The least-deviation schedules of every size, exactly: (best, pick), both (N+1, N+1).

    deviation (N, N): D[j, i] for holding frame j's pose at frame i (j <= i used). The
    frames split into runs, each starting at a model frame (frame 0 always one); best[k, e]
    is the least cost of frames [0, e) in k runs and pick[k, e] where the last run starts,
    built up run by run: O(N^3), for sequences of a few hundred frames."""
    n = len(deviation)
    before = np.concatenate([np.zeros((n, 1)), np.cumsum(np.asarray(deviation, np.float64), axis=1)], axis=1)
    j, e = np.arange(n)[:, None], np.arange(n + 1)[None, :]
    run_cost = np.where(e > j, before - before[np.arange(n), np.arange(n)][:, None], np.inf)  # (j, e): run j..e-1
    best = np.full((n + 1, n + 1), np.inf)
    best[0, 0] = 0.0
    pick = np.zeros((n + 1, n + 1), int)
    for k in range(1, n + 1):
        total = best[k - 1, :n, None] + run_cost
        pick[k] = np.argmin(total, axis=0)
        best[k] = total[pick[k], np.arange(n + 1)]
    return best, pick


def least_costs(best: np.ndarray) -> np.ndarray:
    """(N,) the least total deviation with at most 1, 2, ... N model frames."""
    return np.minimum.accumulate(best[1:, -1])


def schedule_holds(best: np.ndarray, pick: np.ndarray, model_frames: int) -> np.ndarray:
    """(N,) the model frame each frame shows under the least-deviation schedule of at most
    `model_frames` model frames (the fewest where several cost the least)."""
    n = best.shape[1] - 1
    k_max = max(1, min(int(model_frames), n))
    k = int(np.argmin(best[1:k_max + 1, n])) + 1
    holds, end = np.zeros(n, int), n
    for k in range(k, 0, -1):
        start = int(pick[k, end])
        holds[start:end] = start
        end = start
    return holds


def hold_schedule(deviation: np.ndarray, model_frames: int) -> np.ndarray:
    """:func:`schedule_holds` of :func:`hold_runs`: one sequence's best schedule."""
    return schedule_holds(*hold_runs(deviation), model_frames)


def allocate(curves: list[np.ndarray], total: int) -> list[int]:
    """Model frames per sequence, `total` in all (at least one each), each next one to the
    sequence whose least cost (curves[s][k - 1] with k frames) falls most by it. Greedy:
    the best split where the curves are convex, a good one where they are not."""
    ks = [1] * len(curves)
    gain = lambda s: curves[s][ks[s] - 1] - curves[s][ks[s]] if ks[s] < len(curves[s]) else -np.inf  # noqa: E731
    heap = [(-gain(s), s) for s in range(len(curves))]
    heapq.heapify(heap)
    for _ in range(max(0, total - len(curves))):
        g, s = heapq.heappop(heap)
        if g == np.inf:
            break
        ks[s] += 1
        heapq.heappush(heap, (-gain(s), s))
    return ks


SCHEDULES = ("motion", "sensor", "model", "periodic")


def pose_change(poses: np.ndarray) -> np.ndarray:
    """(N, N) mm: C[j, i] = the mean over joints finite in both of |poses[j] - poses[i]|
    (0 where none is); poses (N, 42, 3) mm."""
    d = np.linalg.norm(poses[:, None] - poses[None, :], axis=-1)
    ok = np.isfinite(d)
    return np.where(ok, d, 0.0).sum(-1) / np.maximum(ok.sum(-1), 1)


@dataclass
class SequenceRecord:
    """One ALWAYS-FULL run, ready to be re-scored under other schedules."""

    poses: np.ndarray            # (N, 42, 3) mm, ALWAYS-FULL's
    pairs: list                  # (frame, label) index pairs
    labels: dict
    first: int                   # the first frame with a pose (before it: warm-up in every mode)
    runs: dict                   # "model" / "motion" -> hold_runs of frames first..N-1
    change: np.ndarray           # pose_change of the true poses of frames first..N-1
    times_us: np.ndarray | None = None     # (N,) frame times
    keypoints: np.ndarray | None = None    # (N, 2, 42, 2) px, model resolution, ALWAYS-FULL's
    confidence: np.ndarray | None = None   # (N, 2, 42)

    @classmethod
    def from_run(cls, res: list, labels: dict) -> "SequenceRecord":
        times = np.array([r.t_us for r in res])
        poses = np.stack([r.joints_3d for r in res]).astype(np.float64)
        pairs = label_frames(times, labels["t_us"])
        first = next((i for i in range(len(poses)) if np.isfinite(poses[i]).any()), len(poses))
        weights = np.zeros(poses.shape[:2])
        for j, i in pairs:
            weights[j] = labels["status"][i] != 2
        truth = truth_at(times[first:], labels)
        runs = {"model": hold_runs(hold_deviation(poses[first:], weights[first:])),
                "motion": hold_runs(hold_deviation(truth, weights[first:]))}
        keypoints = confidence = None
        if all(hasattr(r, "keypoints_2d") for r in res):
            keypoints = np.stack([r.keypoints_2d for r in res]).astype(np.float64)
            confidence = np.stack([r.confidence for r in res]).astype(np.float64)
        return cls(poses, pairs, labels, first, runs, pose_change(truth), times, keypoints, confidence)

    @property
    def frames(self) -> int:
        return len(self.poses) - self.first

    @property
    def joints(self) -> int:
        return int(sum((self.labels["status"][i] != 2).sum() for _, i in self.pairs))

    def error_sum(self, holds: np.ndarray | None = None) -> float:
        """mm over the label frames' valid joints, frame j showing poses[first + holds[j - first]]
        (None: every frame its own pose)."""
        shown = np.arange(len(self.poses))
        if holds is not None:
            shown[self.first:] = self.first + holds
        frames, labels = (np.array([p[k] for p in self.pairs], int) for k in (0, 1))
        return error_sum_mm(self.poses[shown[frames]], self.labels["joints_3d"][labels],
                            self.labels["status"][labels] != 2)

    def gesture(self, runner: GestureRunner, holds: np.ndarray | None = None, phase: int = 0) -> int | None:
        """The gesture `runner` (fresh) names for the sequence, frame j showing the keypoints
        of first + holds[j - first] (None: its own), the classifier's cadence started
        `phase` frames in; None when it never ran (too short). As the runtime feeds it: only
        frames with keypoints, held frames as non-model frames."""
        shown = np.arange(len(self.poses))
        if holds is not None:
            shown[self.first:] = self.first + holds
        runner.frames = phase
        for j, k in enumerate(shown):
            if np.isfinite(self.keypoints[k]).all():
                runner.update(int(self.times_us[j]), self.keypoints[k], self.confidence[k], model_frame=bool(k == j))
        logits = runner.mean_logits
        return None if logits is None else int(np.argmax(logits))

    def periodic(self, step: int) -> np.ndarray:
        """(frames,) holds of a model frame every `step` frames."""
        return (np.arange(self.frames) // step) * step


def sensor_holds(change: np.ndarray, threshold_mm: float) -> np.ndarray:
    """(N,) the model frame each frame shows when a model frame runs as soon as the pose has
    moved more than `threshold_mm` (mean over joints) since the last one: a trigger that
    senses the change perfectly but not ahead. change: pose_change (N, N)."""
    holds, last = np.zeros(len(change), int), 0
    for i in range(1, len(change)):
        if change[last, i] > threshold_mm:
            last = i
        holds[i] = last
    return holds


def sensor_threshold(records: list, total: int, iterations: int = 40) -> float:
    """The least threshold (mm) at which `sensor_holds` of every record runs at most `total`
    model frames in all (bisection: a higher threshold never runs more)."""
    used = lambda th: sum(len(set(sensor_holds(r.change, th).tolist())) for r in records)  # noqa: E731
    lo, hi = 0.0, 1.0
    while used(hi) > total and hi < 1e6:
        lo, hi = hi, hi * 2
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if used(mid) > total else (lo, mid)
    return hi


def score_schedules(records: list[SequenceRecord], ratio: float) -> dict:
    """Per schedule kind, (per-sequence error sums, model frames used, each record's holds)
    at one model frame in `ratio`, the budget shared by all sequences: by `allocate` for the
    model and motion kinds, by one threshold for the sensor."""
    total = int(sum(r.frames for r in records) / ratio)
    scored = lambda holds: ([r.error_sum(h) for r, h in zip(records, holds)],  # noqa: E731
                            sum(len(set(h.tolist())) for h in holds), holds)
    out = {}
    for kind in ("model", "motion"):
        ks = allocate([least_costs(r.runs[kind][0]) for r in records], total)
        out[kind] = scored([schedule_holds(*r.runs[kind], k) for r, k in zip(records, ks)])
    threshold = sensor_threshold(records, total)
    out["sensor"] = scored([sensor_holds(r.change, threshold) for r in records])
    out["periodic"] = scored([r.periodic(math.ceil(ratio)) for r in records])
    return out


def gesture_flips(reference: np.ndarray, candidate: np.ndarray) -> dict:
    """Top-1 of `candidate` (N,) bool correct per sequence against `reference`, paired: the
    drop in points with its one-sided bound (runtime bench's), lost / gained sequences."""
    lost, gained = stats.flips(reference, candidate)
    n = len(reference)
    return {"top1": float(np.mean(candidate)), "top1_drop_points": 100.0 * (lost - gained) / max(n, 1),
            "top1_drop_upper_points": 100.0 * stats.paired_drop_bounds(lost, gained, n, ALPHA)[1],
            "top1_lost": lost, "top1_gained": gained}


def run_headroom(bundle_dir, data_root, sequences: int | None = 48, rates=(30.0, 60.0), ratios=None,
                 threads: int = 1, split: str = "test", offset: int = 0, progress=None) -> dict:
    """Per output rate, ALWAYS-FULL on each sequence and the schedules of
    :func:`score_schedules` at each frames/s ratio (default: the rate's goal in runtime
    bench), with bootstrap intervals over sequences."""
    dataset = load_dataset(data_root)
    names = spread_names(dataset.list("heter", split), sequences, offset)
    b = fmt.open_bundle(bundle_dir, fmt.FP32, threads=threads)
    t0 = time.perf_counter()
    out = {"bundle": str(bundle_dir), "split": split, "sequences": len(names), "rates": {}, "classifier": {},
           "load_average_before": list(os.getloadavg())}
    for rate in rates:
        rr = tuple(ratios) if ratios else (FPS_GOALS.get(float(rate), 3.0),)
        cfg = load_config(threads=threads, rate_hz=rate)
        records, full_named = [], []
        for n, name in enumerate(names):
            run = run_sequence(b, dataset.path(name), "full", cfg)
            records.append(SequenceRecord.from_run(run["res"], run["labels"]))
            full_named.append(None if run["logits"] is None else int(np.argmax(run["logits"])))
            if progress and (n + 1) % 50 == 0:
                progress(f"{rate:g} Hz: {n + 1}/{len(names)} sequences")
        full = np.array([r.error_sum() for r in records])
        joints = max(sum(r.joints for r in records), 1)
        frames = max(sum(r.frames for r in records), 1)
        truth = np.array([int(r.labels["gesture"]) for r in records])

        def named(holds, phase=0) -> np.ndarray:
            """The gesture each sequence is named under `holds` (None: its own keypoints), the
            classifier's cadence started `phase` frames in; None where it never ran."""
            runner = lambda: GestureRunner(b.sessions["classifier"], cfg.classifier, b.classifier_window,  # noqa: E731
                                           (b.width, b.height))
            return np.array([r.gesture(runner(), h, phase) for r, h in zip(records, holds)], dtype=object)

        own = [None] * len(records)
        full_named = np.array(full_named, dtype=object)   # as the runtime's own classifier named them
        full_ok = full_named == truth
        phases = {}
        for p in range(1, cfg.classifier["every"]):
            got = named(own, p)
            phases[str(p)] = {**gesture_flips(full_ok, got == truth), "unclassified": int(sum(g is None for g in got))}
        out["classifier"][f"{rate:g}"] = {"full_top1": float(full_ok.mean()), "every": int(cfg.classifier["every"]),
                                          "unclassified": int(sum(g is None for g in full_named)), "phases": phases}
        rows = {}
        for ratio in rr:
            row = {"full_mpjpe_mm": float(full.sum() / joints), "goal": MPJPE_RATIO_GOAL}
            for kind, (sums, used, holds) in score_schedules(records, ratio).items():
                sums = np.array(sums)
                lo, hi = stats.bootstrap_ratio_bounds(sums, full, ALPHA)
                row[kind] = {"mpjpe_mm": float(sums.sum() / joints), "mpjpe_ratio": float(sums.sum() / full.sum()),
                             "interval": [lo, hi], "model_frame_fraction": used / frames,
                             **gesture_flips(full_ok, named(holds) == truth)}
            rows[f"{ratio:g}"] = row
        out["rates"][f"{rate:g}"] = rows
    out["load_average_after"] = list(os.getloadavg())
    out["wall_s"] = time.perf_counter() - t0
    return out


def _gesture_cell(g: dict) -> str:
    return f"Top-1 {-g['top1_drop_points']:+.1f} ({g['top1_lost']} lost / {g['top1_gained']} gained)"


def format_headroom(report: dict) -> str:
    lines = [f"{report['sequences']} HETER {report['split']} sequences, bundle {report['bundle']}: MPJPE and Top-1 against "
             "ALWAYS-FULL of schedules of model frames and held poses at a frames/s ratio (TRACK frames free); "
             "motion = placed with hindsight where the true pose changes, sensor = as soon as it has changed "
             "(no foresight), model = with hindsight where ALWAYS-FULL's pose changes, periodic = a clock"]
    for rate, rows in report["rates"].items():
        c = report["classifier"][rate]
        # A phase at which the classifier's window does not fit into some sequences is not
        # noise: those sequences lose their gesture outright.
        same = [g for g in c["phases"].values() if g["unclassified"] <= c["unclassified"]]
        drops = [g["top1_drop_points"] for g in same]
        changed = [g["top1_lost"] + g["top1_gained"] for g in same]
        line = (f"{rate} Hz: ALWAYS-FULL Top-1 {100 * c['full_top1']:.1f} % ({c['unclassified']} sequences too short "
                f"for the classifier's window)")
        if drops:
            line += (f"; its own keypoints with the classifier at {len(drops)} other phases of its cadence (every "
                     f"{c['every']} frames; {len(c['phases']) - len(same)} more leave sequences unclassified): Top-1 "
                     f"{-max(drops):+.1f} to {-min(drops):+.1f} points, {min(changed)} to {max(changed)} sequences lost "
                     f"or gained: the noise a schedule's gesture drop (goal {TOP1_DROP_GOAL_POINTS:g} point) is judged against")
        lines.append(line)
        for ratio, row in rows.items():
            cells = "; ".join(f"{kind} x{row[kind]['mpjpe_ratio']:.3f} [{row[kind]['interval'][0]:.3f}, "
                              f"{row[kind]['interval'][1]:.3f}], {_gesture_cell(row[kind])}" for kind in SCHEDULES)
            motion, sensor = row["motion"]["interval"], row["sensor"]["interval"]
            verdict = ("out of reach even with hindsight on the true motion" if motion[0] > row["goal"] else
                       "within reach of a perfect pose-change sensor" if sensor[1] <= row["goal"] else
                       "out of reach of a perfect pose-change sensor, not of hindsight" if sensor[0] > row["goal"] else
                       "at the edge for a perfect pose-change sensor")
            lines.append(f"{rate} Hz, x{ratio} ({100 * row['motion']['model_frame_fraction']:.1f} % model frames): ALWAYS-FULL "
                         f"{row['full_mpjpe_mm']:.2f} mm; {cells}; goal MPJPE <= x{row['goal']}: {verdict}")
    return "\n".join(lines)
