"""Evaluation as in the paper: M-2D, MPJPE, PA-MPJPE, PCK-AUC (0-50 mm), Top-1, per scenario
and per refinement stage, with PNG plots.

Two steps, so metrics can be checked on a hand-made file: `predict` runs a checkpoint
over a split frame by frame (the gate fed back, as the runtime runs it) and writes a
predictions .npz; `metrics` computes everything from such a file.

Conventions: 2D errors are in sensor pixels (the dataset's resolution); PA-MPJPE
aligns each hand (21 joints) separately; Top-1 is per sequence, from the mean logits
of its T-frame windows.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import default_collate

from common.atomic import atomic_save_figure
from dataset import load_dataset
from hands import metrics as M
from hands import stats
from hands.gestures import GESTURES, GROUPS, NUM_GESTURES

from .checkpoint import atomic_write, load_checkpoint
from .data import KeypointClips, StereoFrames, scale_pixels
from .inference import infer_sequences

SCENARIOS = {
    "normal_light": lambda light, group: light == 0,
    "low_light": lambda light, group: light == 1,
    "single_hand": lambda light, group: group == 0,
    "bimanual_all": lambda light, group: group > 0,
    "interaction": lambda light, group: group == 1,
    "self_occlusion": lambda light, group: group == 2,
    "mutual_occlusion": lambda light, group: group == 3,
}


@torch.no_grad()
def predict(checkpoint: str | Path, data_root: str | Path, split: str = "heter", part: str = "test",
            clip_frames: int | None = None, clip_stride: int = 4, progress: bool = True) -> dict[str, np.ndarray]:
    """Run a checkpoint over a split; returns the arrays `metrics` takes."""
    from tqdm import tqdm

    model, state = load_checkpoint(checkpoint)
    bad = [k for k, v in state["model"].items() if v.is_floating_point() and not torch.isfinite(v).all()]
    if bad:
        print(f"warning: {checkpoint}: {len(bad)} weight tensors hold NaN or infinity (first: '{bad[0]}'); "
              "its figures are not a model's", file=sys.stderr)
    clip_frames = clip_frames or int(state.get("extra", {}).get("clip_frames", 24))
    dataset = load_dataset(data_root)
    names = dataset.list(split, part)
    if not names:
        raise ValueError(f"{dataset.root / dataset.info['splits'][split]}: split {split!r} has no {part} "
                         "sequences; nothing to evaluate")
    frames = StereoFrames(data_root, names, model.cfg)
    sensor_w, sensor_h = dataset.rig.cam0.resolution
    sx, sy = model.cfg.input.width / sensor_w, model.cfg.input.height / sensor_h
    rows = {k: [] for k in ("joints_3d", "joints_3d_init", "joints_3d_iters", "keypoints_2d", "gt_joints_3d",
                            "gt_joints_2d", "valid_3d", "valid_2d", "sequence")}
    seq_logits, seq_gesture, seq_lighting, seq_group = [], [], [], []
    with tqdm(total=len(frames.sequences), desc="evaluate", disable=not progress) as bar:
        outputs = infer_sequences(model, [frames.sequence_frames(s) for s in range(len(frames.sequences))], progress=bar)
    for s, (seq, out) in enumerate(zip(frames.sequences, outputs)):
        unscale = lambda uv: scale_pixels(uv, 1 / sx, 1 / sy)  # noqa: E731 - model px -> sensor px
        rows["joints_3d"].append(out["joints_3d"])
        rows["joints_3d_init"].append(out["joints_3d_init"])
        rows["joints_3d_iters"].append(out["joints_3d_iters"])
        rows["keypoints_2d"].append(unscale(out["keypoints_2d_refined"]))
        rows["gt_joints_3d"].append(seq.joints_3d)
        rows["gt_joints_2d"].append(unscale(seq.joints_2d))
        rows["valid_3d"].append(seq.valid_3d)
        rows["valid_2d"].append(seq.valid_2d)
        rows["sequence"].append(np.full(len(seq.t_us), s))
        clips = KeypointClips([out["keypoints_2d_refined"]], [out["confidence"]], [seq.gesture], clip_frames,
                              clip_stride)
        keypoints, confidence, _ = default_collate([clips[i] for i in range(len(clips))])
        seq_logits.append(model.classify(keypoints, confidence).mean(0).numpy())
        seq_gesture.append(seq.gesture)
        seq_lighting.append(seq.lighting)
        seq_group.append(GROUPS.index(GESTURES[seq.gesture].group))
    out = {k: np.concatenate(v) for k, v in rows.items()}
    out.update(seq_logits=np.stack(seq_logits), seq_gesture=np.array(seq_gesture),
               seq_lighting=np.array(seq_lighting), seq_group=np.array(seq_group), seq_names=np.array(names))
    return out


def heldout_errors(model, frames: StereoFrames, sensor_size: tuple[int, int],
                   refine: bool = False) -> dict[str, np.ndarray]:
    """Per held-out sequence (n,): sums of 2D joint errors (sensor px) over valid joints and
    their count, of triangulated 3D errors (mm) and their count, and with `refine` of the
    refined 3D errors (err_3d_refined, over the same joints)."""
    results = infer_sequences(model, [frames.sequence_frames(s) for s in range(len(frames.sequences))],
                              refine=refine)
    sx, sy = frames.cfg.input.width / sensor_size[0], frames.cfg.input.height / sensor_size[1]
    out = {k: [] for k in ("err_2d", "n_2d", "err_3d", "n_3d") + (("err_3d_refined",) if refine else ())}
    for seq, res in zip(frames.sequences, results):
        # A difference of model pixels scales to sensor pixels without the grids' half-pixel offset.
        e2 = np.linalg.norm((res["keypoints_2d"] - seq.joints_2d) / np.array([sx, sy], np.float32), axis=-1)
        e3 = np.linalg.norm(res["joints_3d_init"] - seq.joints_3d, axis=-1)
        out["err_2d"].append(e2[seq.valid_2d].sum())
        out["n_2d"].append(seq.valid_2d.sum())
        out["err_3d"].append(e3[seq.valid_3d].sum())
        out["n_3d"].append(seq.valid_3d.sum())
        if refine:
            out["err_3d_refined"].append(np.linalg.norm(res["joints_3d"] - seq.joints_3d, axis=-1)[seq.valid_3d].sum())
    return {k: np.asarray(v, np.float64) for k, v in out.items()}


PREDICTION_KEYS = ("joints_3d", "joints_3d_init", "joints_3d_iters", "keypoints_2d", "gt_joints_3d", "gt_joints_2d",
                   "valid_3d", "valid_2d", "sequence", "seq_logits", "seq_gesture", "seq_lighting", "seq_group")


def read_predictions(path: str | Path) -> dict[str, np.ndarray]:
    """A predictions file of `evaluate --predictions`; another kind of file is named."""
    try:
        with np.load(path, allow_pickle=False) as z:
            preds = {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError) as err:
        raise ValueError(f"{path}: not a predictions .npz ({type(err).__name__}: {err})") from None
    missing = [k for k in PREDICTION_KEYS if k not in preds]
    if missing:
        raise ValueError(f"{path}: not a predictions file of `model evaluate` (no array '{missing[0]}')")
    return preds


def _hand_pa_mpjpe(pred, gt, valid) -> float:
    """PA-MPJPE with each hand aligned on its own; mean over valid joints of both hands."""
    errors, counts = 0.0, 0
    for hand in (slice(0, 21), slice(21, 42)):
        keep = valid[:, hand].sum(1) >= 3  # a similarity needs three points
        if keep.any():
            v = valid[keep][:, hand]
            errors += M.pa_mpjpe(pred[keep][:, hand], gt[keep][:, hand], v) * v.sum()
            counts += v.sum()
    return float(errors / counts) if counts else float("nan")


def pose_metrics(p: dict, frames: np.ndarray) -> dict:
    """The pose metrics over the frames selected by the boolean mask `frames`."""
    v3, v2 = p["valid_3d"][frames], p["valid_2d"][frames]
    if not v3.any():
        return {}
    gt = p["gt_joints_3d"][frames]
    out = {
        "frames": int(frames.sum()),
        "m2d_px": M.error_2d(p["keypoints_2d"][frames].reshape(-1, 42, 2),
                             p["gt_joints_2d"][frames].reshape(-1, 42, 2), v2.reshape(-1, 42)),
        "mpjpe_mm": M.mpjpe(p["joints_3d"][frames], gt, v3),
        "pa_mpjpe_mm": _hand_pa_mpjpe(p["joints_3d"][frames], gt, v3),
        "pck_auc": M.pck_auc(p["joints_3d"][frames], gt, valid=v3),
        "init_mpjpe_mm": M.mpjpe(p["joints_3d_init"][frames], gt, v3),
        "init_pck_auc": M.pck_auc(p["joints_3d_init"][frames], gt, valid=v3),
    }
    return out


def metrics(p: dict) -> dict:
    """All metrics from a predictions dict (see `predict`)."""
    seq = p["sequence"]
    light = p["seq_lighting"][seq]
    group = p["seq_group"][seq]
    everything = np.ones(len(seq), bool)
    pred_labels = p["seq_logits"].argmax(-1)
    report = {"overall": {**pose_metrics(p, everything),
                          "top1": M.top1_accuracy(pred_labels, p["seq_gesture"]),
                          "sequences": int(len(p["seq_gesture"]))}}
    v3, gt = p["valid_3d"], p["gt_joints_3d"]
    stages = {"initial": M.mpjpe(p["joints_3d_init"], gt, v3)}
    for k in range(p["joints_3d_iters"].shape[1]):
        stages[f"iteration_{k + 1}"] = M.mpjpe(p["joints_3d_iters"][:, k], gt, v3)
    report["mpjpe_per_stage_mm"] = stages
    scenarios = {}
    for name, rule in SCENARIOS.items():
        in_seq = np.array([rule(lt, g) for lt, g in zip(p["seq_lighting"], p["seq_group"])])
        frames = np.array([rule(lt, g) for lt, g in zip(light, group)]) if len(seq) else everything
        if in_seq.any():
            scenarios[name] = {**pose_metrics(p, frames),
                               "top1": M.top1_accuracy(pred_labels[in_seq], p["seq_gesture"][in_seq]),
                               "sequences": int(in_seq.sum())}
    report["scenarios"] = scenarios
    thresholds, refined = M.pck_curve(p["joints_3d"], gt, valid=v3)
    _, initial = M.pck_curve(p["joints_3d_init"], gt, valid=v3)
    report["pck_curve"] = {"thresholds_mm": thresholds.tolist(), "refined": refined.tolist(), "initial": initial.tolist()}
    report["confusion"] = M.confusion_matrix(pred_labels, p["seq_gesture"], NUM_GESTURES).tolist()
    return report


def _per_sequence(p: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per sequence: the sum of refined joint errors (mm) over its valid 3D joints, their
    count, and whether its gesture is classified right."""
    err = np.linalg.norm(p["joints_3d"] - p["gt_joints_3d"], axis=-1)
    valid = p["valid_3d"].astype(bool)
    n = len(p["seq_gesture"])
    sums = np.bincount(p["sequence"], np.where(valid, err, 0.0).sum(1), minlength=n)
    counts = np.bincount(p["sequence"], valid.sum(1), minlength=n)
    return sums, counts, p["seq_logits"].argmax(-1) == p["seq_gesture"]


def compare(reference: dict, candidate: dict, alpha: float = 0.05) -> dict:
    """Two predictions (see `predict`) of the same split, paired by sequence: the MPJPE
    difference (candidate - reference, mm) with a two-sided 1 - alpha bootstrap interval
    over sequences, and Top-1 flips both ways with an exact McNemar test and exact bounds
    on the paired drop. Predictions of other sequences or frames are refused."""
    for key in ("seq_names", "gt_joints_3d"):
        if reference[key].shape != candidate[key].shape or not np.array_equal(reference[key], candidate[key]):
            raise ValueError(f"predictions: '{key}' differs: not the same sequences and frames")
    (rs, rc, rok), (cs, _, cok) = _per_sequence(reference), _per_sequence(candidate)
    mean, low, high = stats.paired_mean_bounds(rs, cs, rc, alpha / 2)
    lost, gained = stats.flips(rok, cok)
    n = len(rok)
    drop_low, drop_high = stats.paired_drop_bounds(lost, gained, n, alpha / 2)
    return {"sequences": n, "confidence": 1 - alpha,
            "mpjpe_mm": {"reference": float(rs.sum() / rc.sum()), "candidate": float(cs.sum() / rc.sum()),
                         "difference": mean, "interval": [low, high]},
            "top1": {"reference": float(rok.mean()), "candidate": float(cok.mean()), "lost": lost, "gained": gained,
                     "drop_points": 100.0 * (lost - gained) / n,
                     "drop_interval_points": [100.0 * drop_low, 100.0 * drop_high],
                     "p_two_sided": stats.mcnemar_exact(lost, gained)["p_two_sided"]}}


def format_comparison(c: dict) -> str:
    m, t = c["mpjpe_mm"], c["top1"]
    pct = f"{100 * c['confidence']:.0f} %"
    return (f"{c['sequences']} sequences, paired; {pct} intervals\n"
            f"MPJPE {m['reference']:.2f} -> {m['candidate']:.2f} mm: {m['difference']:+.2f} "
            f"[{m['interval'][0]:+.2f}, {m['interval'][1]:+.2f}] mm\n"
            f"Top-1 {100 * t['reference']:.1f} -> {100 * t['candidate']:.1f} %: {t['lost']} lost / {t['gained']} gained, "
            f"drop {t['drop_points']:+.1f} [{t['drop_interval_points'][0]:+.1f}, {t['drop_interval_points'][1]:+.1f}] "
            f"points, McNemar p {t['p_two_sided']:.3g}")


def format_report(report: dict) -> str:
    o = report["overall"]
    lines = [f"sequences {o['sequences']}, frames {o['frames']}",
             f"M-2D {o['m2d_px']:.2f} px | MPJPE {o['mpjpe_mm']:.2f} mm | PA-MPJPE {o['pa_mpjpe_mm']:.2f} mm | "
             f"PCK-AUC {o['pck_auc']:.3f} (initial {o['init_pck_auc']:.3f}) | Top-1 {100 * o['top1']:.1f} %",
             "MPJPE per stage: " + ", ".join(f"{k} {v:.2f} mm" for k, v in report["mpjpe_per_stage_mm"].items()),
             "", f"{'scenario':<18}{'seqs':>5}{'M-2D px':>9}{'MPJPE':>8}{'PA-MPJPE':>10}{'AUC':>7}{'Top-1 %':>9}"]
    for name, s in report["scenarios"].items():
        if "mpjpe_mm" in s:
            lines.append(f"{name:<18}{s['sequences']:>5}{s['m2d_px']:>9.2f}{s['mpjpe_mm']:>8.2f}{s['pa_mpjpe_mm']:>10.2f}"
                         f"{s['pck_auc']:>7.3f}{100 * s['top1']:>9.1f}")
    return "\n".join(lines)


def write_plots(report: dict, out_dir: str | Path) -> list[Path]:
    """pck_curve.png, mpjpe_per_stage.png, confusion.png in out_dir."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    pck = report["pck_curve"]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(pck["thresholds_mm"], pck["refined"], label=f"refined (AUC {report['overall']['pck_auc']:.3f})")
    ax.plot(pck["thresholds_mm"], pck["initial"], "--", label=f"triangulation (AUC {report['overall']['init_pck_auc']:.3f})")
    ax.set(xlabel="threshold (mm)", ylabel="PCK", ylim=(0, 1), title="3D PCK")
    ax.legend()
    paths.append(out_dir / "pck_curve.png")
    atomic_save_figure(fig, paths[-1])
    stages = report["mpjpe_per_stage_mm"]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(list(stages), list(stages.values()), "o-")
    ax.set(ylabel="MPJPE (mm)", title="MPJPE per refinement stage")
    paths.append(out_dir / "mpjpe_per_stage.png")
    atomic_save_figure(fig, paths[-1])
    confusion = np.array(report["confusion"], dtype=float)
    rows = confusion.sum(1, keepdims=True)
    fig, ax = plt.subplots(figsize=(7, 6))
    im = ax.imshow(np.divide(confusion, rows, out=np.zeros_like(confusion), where=rows > 0), cmap="Blues", vmin=0, vmax=1)
    ax.set(xlabel="predicted gesture", ylabel="true gesture", title="Gesture confusion (row-normalised)")
    fig.colorbar(im, ax=ax)
    paths.append(out_dir / "confusion.png")
    atomic_save_figure(fig, paths[-1])
    return paths


def save_json(report: dict, path: str | Path) -> None:
    atomic_write(path, lambda f: json.dump(report, f, indent=2), mode="w")
