"""ALWAYS-FULL against KEYFRAME on the synthetic HETER test sequences: accuracy, tiers, speed.

MPJPE over label frames (frames whose end time equals a label time; status != invalid),
Top-1 per sequence from the mean logits of the classifier runs, frames/s over the
pipeline (events to poses, no sinks), latency p50 / p99, tier fractions; and, per
segment of ground-truth hand speed, the fraction of frames that ran REFINE and the
runtime's own (event-based) speed estimate.

The two modes (and, with a variant, both modes of FP32 and of the variant) run sequence by
sequence, interleaved, the order rotating, each on a fresh pipeline; the 1-min load average
is sampled after every sequence, so a shared host's load is visible next to the figures
and hits every run alike.
"""
from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np

import bundle as fmt
from dataset import load_dataset, load_labels
from hands import metrics as M
from hands import stats

from .config import load_config
from .pipeline import REFINE, TIERS, TRACK, Pipeline
from .runner import run_stream
from .sinks import SinkSet
from .sources import FileSource

SPEED_BINS_MM_S = (0, 100, 300, 1000, np.inf)
# What KEYFRAME must deliver against ALWAYS-FULL (rate Hz -> least frames/s ratio).
FPS_GOALS = {30.0: 3.0, 60.0: 5.0}
MPJPE_RATIO_GOAL = 1.05
TOP1_DROP_GOAL_POINTS = 1.0
# ... and what the drop's one-sided 95 % bound must stay under for a release: a small point
# drop on few sequences says little (48 sequences cannot bound it under 3 points).
TOP1_DROP_BOUND_POINTS = 3.0
ALPHA = 0.05


def _gt_speed(labels: dict) -> np.ndarray:
    """(F,) mm/s: per label frame, the larger over hands of the median joint speed (valid joints)."""
    j, t = labels["joints_3d"].astype(np.float64), labels["t_us"] / 1e6
    v = np.zeros(len(t))
    if len(t) > 1:
        d = np.linalg.norm(np.diff(j, axis=0), axis=-1) / np.diff(t)[:, None]
        ok = (labels["status"][1:] != 2) & (labels["status"][:-1] != 2)
        d = np.where(ok, d, np.nan).reshape(len(t) - 1, 2, 21)
        with np.errstate(all="ignore"):
            import warnings
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                v[1:] = np.nan_to_num(np.nanmax(np.nanmedian(d, axis=2), axis=1))
    return v


def label_frames(times_us: np.ndarray, label_times_us: np.ndarray) -> list[tuple[int, int]]:
    """(output frame, label) index pairs: the frames whose end time equals a label time."""
    out = []
    for i, tl in enumerate(label_times_us):
        j = int(np.searchsorted(times_us, tl))
        if j < len(times_us) and times_us[j] == tl:
            out.append((j, i))
    return out


def error_sum_mm(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray) -> float:
    """mm: the joint errors of (F, 42, 3) poses against their labels, summed over the valid
    (F, 42) joints; a joint with no pose (NaN) counts from the origin."""
    err = np.linalg.norm(np.where(np.isfinite(pred), pred, 0.0) - gt, axis=-1)
    return float(err[valid].sum())


def run_sequence(bundle, seq_dir, mode: str, cfg, keep_history: bool = False) -> dict:
    """One sequence through a fresh pipeline: its frames, summary, labels and classifier logits;
    with `keep_history`, also what the gesture classifier sampled its windows from
    ("history": GestureRunner.kept)."""
    lab = load_labels(seq_dir / "labels.npz")
    pipe = Pipeline(bundle, cfg, mode)
    if keep_history:
        pipe.gestures.kept = []
    res = []
    with FileSource(seq_dir / "left.raw", seq_dir / "right.raw", bundle.width, bundle.height, pipe.dt_us,
                    resolution=tuple(bundle.rig.cam0.resolution), rate_hz=cfg.rate_hz,
                    time_offset_us=bundle.rig.time_offset_us) as src:
        summary = run_stream(pipe, src, SinkSet([]), on_frame=res.append)
    logits = pipe.gestures.mean_logits
    out = {"res": res, "summary": summary, "labels": lab, "logits": logits}
    if keep_history:
        out["history"] = pipe.gestures.kept
    return out


def aggregate(mode: str, runs: list[dict]) -> dict:
    pred, gt, valid, lat, logits, labels_g, tiers_at, speed_at, est_at = [], [], [], [], [], [], [], [], []
    frames, elapsed, counts = 0, 0.0, dict.fromkeys(TIERS, 0)
    per_seq = {"error_sum_mm": [], "joints": [], "correct": []}
    for run in runs:
        first = len(pred)
        res, s, lab = run["res"], run["summary"], run["labels"]
        frames += s["frames"]
        elapsed += s["elapsed_s"]
        for k in TIERS:
            counts[k] += s["tiers"][k]
        lat += [r.latency_ms for r in res]
        times = np.array([r.t_us for r in res])
        gspeed = _gt_speed(lab)
        # Every frame gets the speed of the label segment it falls in.
        seg = np.clip(np.searchsorted(lab["t_us"], times), 0, len(lab["t_us"]) - 1)
        tiers_at += [r.tier for r in res]
        speed_at += list(gspeed[seg])
        est_at += [r.speed_mm_s for r in res]
        for j, i in label_frames(times, lab["t_us"]):
            pred.append(res[j].joints_3d)
            gt.append(lab["joints_3d"][i])
            valid.append(lab["status"][i] != 2)
        if run["logits"] is not None:
            logits.append(run["logits"])
            labels_g.append(int(lab["gesture"]))
        p, g, v = (np.stack(a[first:]) for a in (pred, gt, valid))
        per_seq["error_sum_mm"].append(error_sum_mm(p, g, v))
        per_seq["joints"].append(int(v.sum()))
        # A sequence the classifier never ran on names no gesture: it counts as wrong.
        per_seq["correct"].append(run["logits"] is not None and int(np.argmax(run["logits"])) == int(lab["gesture"]))
    pred, gt, valid = np.stack(pred), np.stack(gt), np.stack(valid)
    pred = np.where(np.isfinite(pred), pred, 0.0)
    lat = np.asarray(lat)
    tiers_at, speed_at, est_at = np.array(tiers_at), np.array(speed_at), np.array(est_at)
    segments = []
    for lo, hi in zip(SPEED_BINS_MM_S[:-1], SPEED_BINS_MM_S[1:]):
        m = (speed_at >= lo) & (speed_at < hi)
        segments.append({"speed_mm_s": [lo, None if np.isinf(hi) else hi], "frames": int(m.sum()),
                         "refine_fraction": float((tiers_at[m] == REFINE).mean()) if m.any() else None,
                         "model_fraction": float((tiers_at[m] != TRACK).mean()) if m.any() else None,
                         "estimated_speed_median": (float(np.median(est_at[m]))
                                                    if m.any() and np.isfinite(est_at[m]).all() else None)})
    return {"mode": mode, "sequences": len(runs), "frames": frames, "fps": frames / max(elapsed, 1e-9),
            "mpjpe_mm": M.mpjpe(pred, gt, valid), "label_frames": int(len(pred)),
            "top1": M.top1_accuracy(np.argmax(logits, -1), labels_g) if logits else float("nan"),
            "classified_sequences": len(logits),
            "tiers": {k: counts[k] / max(frames, 1) for k in TIERS},
            "latency_ms": {"p50": float(np.percentile(lat, 50)), "p99": float(np.percentile(lat, 99))},
            "segments": segments, "per_sequence": per_seq}


def judge(full: dict, key: dict, rate_hz: float) -> dict:
    """KEYFRAME against ALWAYS-FULL on the same sequences: frames/s ratio, MPJPE ratio with a
    bootstrap interval over sequences, Top-1 drop with the flips both ways and an exact
    McNemar test; PASS / FAIL per goal. Top-1 passes when the drop is within the goal or
    KEYFRAME is not significantly worse (one-sided p >= ALPHA)."""
    f, k = full["per_sequence"], key["per_sequence"]
    lo, hi = stats.bootstrap_ratio_bounds(k["error_sum_mm"], f["error_sum_mm"], ALPHA)
    lost, gained = stats.flips(f["correct"], k["correct"])
    n = len(f["correct"])
    drop = 100.0 * (lost - gained) / max(n, 1)
    p_worse = stats.mcnemar_exact(lost, gained)["p_worse"]
    drop_upper = 100.0 * stats.paired_drop_bounds(lost, gained, n, ALPHA)[1]
    # Shown beside it: the exact bound is conservative (coverage above 95 %); Tango's score
    # bound is near-nominal and tighter. The verdict keeps the exact one, as the quantize gate does by default.
    drop_upper_score = 100.0 * stats.paired_drop_bounds_score(lost, gained, n, ALPHA)[1]
    fps_ratio, mpjpe_ratio = key["fps"] / full["fps"], key["mpjpe_mm"] / full["mpjpe_mm"]
    fps_goal = FPS_GOALS.get(float(rate_hz))
    verdict = lambda ok: "PASS" if ok else "FAIL"  # noqa: E731
    return {
        "fps_ratio": fps_ratio, "fps_goal": fps_goal,
        "fps": verdict(fps_ratio >= fps_goal) if fps_goal else None,
        "mpjpe_ratio": mpjpe_ratio, "mpjpe_ratio_interval": [lo, hi], "mpjpe_goal": MPJPE_RATIO_GOAL,
        "mpjpe": verdict(mpjpe_ratio <= MPJPE_RATIO_GOAL),
        "top1_drop_points": drop, "top1_lost": lost, "top1_gained": gained, "sequences": n,
        "top1_p_worse": p_worse, "top1_drop_upper_points": drop_upper, "top1_drop_upper_score_points": drop_upper_score,
        "top1_goal_points": TOP1_DROP_GOAL_POINTS,
        "top1": verdict(drop <= TOP1_DROP_GOAL_POINTS or p_worse >= ALPHA),
        "top1_bound_goal_points": TOP1_DROP_BOUND_POINTS,
        "top1_bound": verdict(drop <= TOP1_DROP_GOAL_POINTS and drop_upper <= TOP1_DROP_BOUND_POINTS),
    }


def interleaved(names: list[str], keys: list, run) -> tuple[dict, dict]:
    """run(key, name) for every key on every sequence name, sequence by sequence with the
    order of the keys rotating, so that load from other processes on a shared host hits
    every key alike. Returns ({key: [results in name order]}, 1-min load average summary)."""
    runs = {k: [] for k in keys}
    loads = []
    for i, name in enumerate(names):
        for k in keys[i % len(keys):] + keys[:i % len(keys)]:
            runs[k].append(run(k, name))
        loads.append(os.getloadavg()[0])
    return runs, {"min": min(loads), "max": max(loads), "mean": float(np.mean(loads))}


def bench_rate(bundles: dict, dataset, names, rate_hz: float, threads: int, config=None) -> dict:
    """Both modes of every opened bundle variant (name -> Bundle, FP32 first) on every
    sequence, interleaved (`interleaved`)."""
    cfg = load_config(config, threads=threads, rate_hz=rate_hz)
    keys = [(v, mode) for v in bundles for mode in ("full", "keyframe")]
    runs, load = interleaved(names, keys, lambda k, name: run_sequence(bundles[k[0]], dataset.path(name), k[1], cfg))
    out = {"variants": {}, "load_average_1min": load}
    for v in bundles:
        full, key = aggregate("full", runs[(v, "full")]), aggregate("keyframe", runs[(v, "keyframe")])
        out["variants"][v] = {"full": full, "keyframe": key, **judge(full, key, rate_hz)}
    out.update(out["variants"][fmt.FP32])  # FP32's figures at the top, as the report reads them
    return out


def spread_names(names: list[str], count: int | None, offset: int = 0) -> list[str]:
    """`count` names spread over the split (participants, gestures, lighting), not its first
    ones; `offset` shifts every pick that many names on (wrapping), so that two runs with
    offsets under the spacing see different sequences."""
    if not count:
        return names
    picks = np.linspace(0, len(names) - 1, min(count, len(names))).round().astype(int)
    return [names[i] for i in dict.fromkeys((picks + offset) % len(names))]


def load_grid(path) -> dict:
    """A sweep grid: YAML mapping each setting's name to runtime-config overrides (nested
    like runtime/default.yaml), each validated; errors name the setting and the key."""
    import yaml

    from .config import ConfigError

    try:
        grid = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise ConfigError("<file>", f"cannot read a sweep grid ({err})", str(path)) from None
    if not isinstance(grid, dict) or not grid:
        raise ConfigError("<root>", "expected a mapping of setting name -> overrides", str(path))
    for name, over in grid.items():
        if not isinstance(over, dict):
            raise ConfigError(str(name), f"expected a mapping of overrides, got {type(over).__name__}", str(path))
        try:
            load_config(**over)
        except ConfigError as err:
            raise ConfigError(f"{name}.{err.key}", err.detail, str(path)) from None
    return {str(k): v for k, v in grid.items()}


def run_sweep(bundle_dir, data_root, grid: dict, sequences: int | None = 48, rates=(30.0, 60.0), threads: int = 1,
              split: str = "train") -> dict:
    """KEYFRAME under each setting of `grid` (name -> config overrides) against one ALWAYS-FULL
    run of the defaults, on the same sequences, interleaved per sequence with the order
    rotating: how the scheduler's settings are chosen (tune on train, report on test)."""
    dataset = load_dataset(data_root)
    names = spread_names(dataset.list("heter", split), sequences)
    b = fmt.open_bundle(bundle_dir, fmt.FP32, threads=threads)
    out = {"bundle": str(bundle_dir), "split": split, "sequences": len(names), "threads": threads,
           "grid": grid, "load_average_before": list(os.getloadavg()), "rates": {}}
    t0 = time.perf_counter()
    for rate in rates:
        cfgs = {"full": load_config(threads=threads, rate_hz=rate)}
        cfgs |= {k: load_config(threads=threads, rate_hz=rate, **over) for k, over in grid.items()}
        runs, load = interleaved(names, list(cfgs), lambda k, name: run_sequence(
            b, dataset.path(name), "full" if k == "full" else "keyframe", cfgs[k]))
        full = aggregate("full", runs["full"])
        rows = {}
        for k in grid:
            key = aggregate("keyframe", runs[k])
            rows[k] = {"keyframe": {m: key[m] for m in ("mpjpe_mm", "top1", "fps", "tiers")}, **judge(full, key, rate)}
        out["rates"][f"{rate:g}"] = {"full": {k: full[k] for k in ("mpjpe_mm", "top1", "fps")}, "settings": rows,
                                     "load_average_1min": load}
    out["load_average_after"] = list(os.getloadavg())
    out["wall_s"] = time.perf_counter() - t0
    return out


def format_sweep(report: dict) -> str:
    lines = [f"{report['sequences']} HETER {report['split']} sequences, bundle {report['bundle']}, "
             f"{report['threads']} thread(s), KEYFRAME per setting against one ALWAYS-FULL run"]
    for rate, r in report["rates"].items():
        f, la = r["full"], r["load_average_1min"]
        lines.append(f"\n{rate} Hz (1-min load {la['min']:.2f}-{la['max']:.2f}): ALWAYS-FULL {f['mpjpe_mm']:.2f} mm, "
                     f"Top-1 {100 * f['top1']:.1f} %, {f['fps']:.1f} frames/s")
        lines.append(f"{'setting':<24}{'MPJPE':>8}{'ratio':>7}{'Top-1':>7}{'lost/gained':>12}{'fps x':>7}"
                     f"{'TRACK/KEYFR/REFINE %':>22}  verdicts fps / MPJPE / Top-1")
        for k, row in r["settings"].items():
            m = row["keyframe"]
            t = m["tiers"]
            lines.append(f"{k:<24}{m['mpjpe_mm']:>8.2f}{row['mpjpe_ratio']:>7.3f}{100 * m['top1']:>6.1f}%"
                         f"{row['top1_lost']:>6}/{row['top1_gained']:<5}{row['fps_ratio']:>7.2f}"
                         f"{t['TRACK'] * 100:>10.0f}/{t['KEYFRAME'] * 100:.0f}/{t['REFINE'] * 100:.0f}"
                         f"  {row['fps']} / {row['mpjpe']} / {row['top1']}")
    return "\n".join(lines)


def run_bench(bundle_dir, data_root, sequences: int | None = 24, rates=(30.0, 60.0), threads: int = 1,
              config=None, split: str = "test", variant: str = fmt.FP32, verify_files: bool = True,
              offset: int = 0) -> dict:
    """Both modes at each output rate, for FP32 and (when `variant` names another, or
    "auto" picks one for the CPU) that variant beside it; config: a runtime YAML overriding
    runtime/default.yaml; split: the HETER split (tune the scheduler on "train", report "test");
    offset: as spread_names'."""
    dataset = load_dataset(data_root)
    names = spread_names(dataset.list("heter", split), sequences, offset)
    bundles = {fmt.FP32: fmt.open_bundle(bundle_dir, fmt.FP32, threads=threads, verify_files=verify_files)}
    chosen = fmt.resolve_variant(bundles[fmt.FP32].manifest, variant, "cpu", str(bundle_dir))
    if chosen != fmt.FP32:
        bundles[chosen] = fmt.open_bundle(bundle_dir, chosen, threads=threads, verify_files=False)
    t0 = time.perf_counter()
    out = {"bundle": str(bundle_dir), "sequences": len(names), "sequence_names": names, "split": split,
           "threads": threads,
           "variants": list(bundles), "execution_providers": bundles[fmt.FP32].providers,
           "default_rate_hz": load_config().rate_hz, "config": str(config) if config else None,
           "cpu_count": os.cpu_count(),
           "load_average_before": list(os.getloadavg()), "rates": {}}
    for rate in rates:
        out["rates"][f"{rate:g}"] = bench_rate(bundles, dataset, names, rate, threads, config)
    out["load_average_after"] = list(os.getloadavg())
    out["wall_s"] = time.perf_counter() - t0
    return out


def format_bench(report: dict) -> str:
    lines = [f"{report['sequences']} HETER {report.get('split', 'test')} sequences, bundle {report['bundle']}, "
             f"{report['threads']} thread(s); "
             f"load average before {report['load_average_before'][0]:.2f}, after {report['load_average_after'][0]:.2f}"]
    for rate, r in report["rates"].items():
        la = r["load_average_1min"]
        default = " (default)" if float(rate) == report.get("default_rate_hz") else ""
        lines.append(f"\n{rate} Hz output{default}; modes interleaved per sequence; 1-min load average "
                     f"{la['min']:.2f}-{la['max']:.2f} (mean {la['mean']:.2f}) on {report.get('cpu_count')} CPUs")
        lines.append(f"{'variant':<14}{'mode':<10}{'MPJPE mm':>10}{'Top-1':>8}{'TRACK':>8}{'KEYFR':>8}{'REFINE':>8}"
                     f"{'fps':>8}{'p50 ms':>8}{'p99 ms':>8}")
        for v, vr in r.get("variants", {"fp32": r}).items():
            for mode in ("full", "keyframe"):
                m = vr[mode]
                lines.append(f"{v:<14}{mode:<10}{m['mpjpe_mm']:>10.2f}{m['top1'] * 100:>7.1f}%" +
                             "".join(f"{m['tiers'][k] * 100:>7.1f}%" for k in TIERS) +
                             f"{m['fps']:>8.1f}{m['latency_ms']['p50']:>8.2f}{m['latency_ms']['p99']:>8.2f}")
        for v, vr in r.get("variants", {"fp32": r}).items():
            lo, hi = vr["mpjpe_ratio_interval"]
            fps_goal = f"goal >= {vr['fps_goal']:g}: {vr['fps']}" if vr["fps_goal"] else "no goal"
            lines.append(f"{v} KEYFRAME / FULL: fps x{vr['fps_ratio']:.2f} ({fps_goal}); "
                         f"MPJPE x{vr['mpjpe_ratio']:.3f} [{lo:.3f}, {hi:.3f}] (goal <= {vr['mpjpe_goal']}: "
                         f"{vr['mpjpe']}); Top-1 {-vr['top1_drop_points']:+.1f} points, {vr['top1_lost']} lost / "
                         f"{vr['top1_gained']} gained of {vr['sequences']} (drop at most {vr['top1_drop_upper_points']:.1f} points, "
                         f"{100 * (1 - ALPHA):.0f} % exact; {vr['top1_drop_upper_score_points']:.1f} by Tango's score "
                         f"bound), McNemar p(worse) {vr['top1_p_worse']:.3f} "
                         f"(goal: within {vr['top1_goal_points']:g} point or not worse at p < {ALPHA}: {vr['top1']}; "
                         f"within {vr['top1_goal_points']:g} point with the bound within "
                         f"{vr['top1_bound_goal_points']:g}: {vr['top1_bound']})")
        lines.append("REFINE per segment of ground-truth hand speed (keyframe mode; estimate = the runtime's "
                     "event-based speed, median):")
        for s in r["keyframe"]["segments"]:
            lo, hi = s["speed_mm_s"]
            rng = f"{lo:g}-{hi:g}" if hi is not None else f">= {lo:g}"
            pct = lambda x: "-" if x is None else f"{x * 100:.1f}%"  # noqa: E731
            est = "-" if s["estimated_speed_median"] is None else f"{s['estimated_speed_median']:.0f}"
            lines.append(f"  {rng:>10} mm/s  {s['frames']:>6} frames  REFINE {pct(s['refine_fraction']):>6}  "
                         f"any model tier {pct(s['model_fraction']):>6}  estimate {est:>5} mm/s")
    return "\n".join(lines)
