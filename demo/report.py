"""The demo's report: `report.md` with PNG figures, from the files the steps wrote.

Inputs, all under the demo folder: poses.jsonl (runtime), profiles/<device>.json
(profiler), bundle/manifest.json (export + quantize), conformance.json, eval.json and
figures/ (model evaluate), and the recording's labels.npz.
"""
from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import events  # noqa: E402
from common.atomic import atomic_save_figure  # noqa: E402
from hands.skeleton import BONES  # noqa: E402

TIERS = ("TRACK", "KEYFRAME", "REFINE")
TIER_COLOURS = {"TRACK": "#9db4c0", "KEYFRAME": "#f2a541", "REFINE": "#c0392b"}


def read_jsonl(path: Path) -> list[dict]:
    """Records of a JSONL file; a line that is not JSON is named by its number."""
    records = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if line.strip():
                try:
                    records.append(json.loads(line))
                except json.JSONDecodeError as err:
                    raise ValueError(f"{path}:{number}: not a JSON record: {err}") from None
    return records


def as_array(value, shape: tuple[int, ...]) -> np.ndarray:
    """A JSON nested list with nulls -> float array of `shape`, nulls as NaN."""
    return np.array([np.nan if v is None else v for v in np.asarray(value, dtype=object).ravel()],
                    dtype=np.float64).reshape(shape)


def hand_speed_mm_s(t_us: np.ndarray, joints_3d: np.ndarray) -> np.ndarray:
    """(F,) fastest hand's mean joint speed, mm/s, from (F,) us and (F, 42, 3) mm labels."""
    dt = np.diff(t_us).astype(np.float64) * 1e-6
    step = np.linalg.norm(np.diff(joints_3d, axis=0), axis=-1)  # (F-1, 42)
    per_hand = np.stack([np.nanmean(step[:, :21], axis=1), np.nanmean(step[:, 21:], axis=1)], 1) / dt[:, None]
    speed = np.nanmax(np.nan_to_num(per_hand, nan=0.0), axis=1)
    return np.concatenate([speed[:1], speed])


def timeline_figure(records: list[dict], labels: dict, path: Path) -> Path:
    """Tier per output frame against the labelled hand speed and the runtime's estimate."""
    t = np.array([r["t_us"] for r in records], dtype=np.int64)
    t0 = labels["t_us"][0]
    fig, (ax, strip) = plt.subplots(2, 1, figsize=(9, 4), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    ax.plot((labels["t_us"] - t0) / 1e6, hand_speed_mm_s(labels["t_us"], labels["joints_3d"]), "k-", lw=1.5,
            label="labelled hand speed")
    estimate = as_array([r.get("speed_mm_s") for r in records], (len(records),))
    if np.isfinite(estimate).any():  # a scheduler without a speed threshold does not estimate it
        ax.plot((t - t0) / 1e6, estimate, "-", color="#2e86de", lw=1, label="runtime's event-based estimate")
    ax.set_ylabel("mm/s")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("Tier per frame against hand speed")
    for tier in TIERS:
        sel = np.array([r["tier"] == tier for r in records])
        strip.vlines((t[sel] - t0) / 1e6, 0, 1, color=TIER_COLOURS[tier], lw=2, label=f"{tier} ({sel.sum()})")
    strip.set_yticks([])
    strip.set_xlabel("time, s")
    strip.legend(loc="upper center", bbox_to_anchor=(0.5, -0.6), ncol=3, fontsize=8, frameon=False)
    return atomic_save_figure(fig, path, dpi=110)


def nearest_records(records: list[dict], t_us: np.ndarray) -> list[int]:
    """Index of the output frame nearest each label time."""
    t = np.array([r["t_us"] for r in records], dtype=np.int64)
    return [int(np.argmin(np.abs(t - x))) for x in t_us]


def draw_skeleton(ax, uv: np.ndarray, colour: str, label: str) -> None:
    """(42, 2) px joints as bones; joints with NaN are left out."""
    for a, b in BONES:
        if np.isfinite(uv[[a, b]]).all():
            ax.plot(uv[[a, b], 0], uv[[a, b], 1], "-", color=colour, lw=1.2)
    ax.plot(uv[:, 0], uv[:, 1], ".", color=colour, ms=3, label=label)


def skeleton_figure(records: list[dict], labels: dict, left: "events.EventArray", right: "events.EventArray",
                    path: Path, frames: int = 3, dt_us: int = events.DEFAULT_DT_US) -> Path:
    """A few labelled frames: both views' LNES with ground-truth and predicted skeletons;
    `dt_us` is the LNES window, the bundle's (manifest input.lnes.dt_us) in the demo."""
    picks = np.linspace(len(labels["t_us"]) // 4, len(labels["t_us"]) - 1, frames).astype(int)
    nearest = nearest_records(records, labels["t_us"][picks])
    fig, axes = plt.subplots(frames, 2, figsize=(9, 2.7 * frames), squeeze=False)
    for row, (f, k) in enumerate(zip(picks, nearest)):
        predicted = as_array(records[k]["keypoints_2d"], (2, 42, 2))
        for view, ev in enumerate((left, right)):
            ax = axes[row, view]
            surface = events.lnes(ev, int(labels["t_us"][f]), dt_us)
            ax.imshow(surface[1] - surface[0], cmap="gray", vmin=-1, vmax=1)
            draw_skeleton(ax, labels["joints_2d"][f, view], "#27ae60", "ground truth")
            draw_skeleton(ax, predicted[view], "#e74c3c", f"predicted ({records[k]['tier']})")
            ax.set_xlim(0, ev.width)
            ax.set_ylim(ev.height, 0)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{'left' if view == 0 else 'right'} view, t = {(labels['t_us'][f] - labels['t_us'][0]) / 1e6:.2f} s",
                         fontsize=9)
        axes[row, 1].legend(loc="lower right", fontsize=7)
    return atomic_save_figure(fig, path, dpi=110)


def budget_figure(reports: dict[str, dict], path: Path) -> Path:
    """Headroom (% of budget, clipped to +-100) per device and budget; red is FAIL."""
    devices = list(reports)
    metrics = [v["metric"] for v in next(iter(reports.values()))["verdicts"]]
    head = np.array([[v["headroom_pct"] for v in reports[d]["verdicts"]] for d in devices])
    fig, ax = plt.subplots(figsize=(8, 0.45 * len(devices) + 1.2))
    ax.imshow(np.clip(head, -100, 100), cmap="RdYlGn", vmin=-100, vmax=100, aspect="auto")
    for i, d in enumerate(devices):
        for j, v in enumerate(reports[d]["verdicts"]):
            ax.text(j, i, f"{v['status']} {v['headroom_pct']:+.0f}%", ha="center", va="center", fontsize=7)
    ax.set_xticks(range(len(metrics)), metrics)
    ax.set_yticks(range(len(devices)), [f"{reports[d]['display_name']} ({reports[d]['precision']})" for d in devices],
                  fontsize=8)
    ax.set_title("Budget headroom per device (positive: room left)")
    return atomic_save_figure(fig, path, dpi=110)


def _band_cell(v: dict) -> str:
    lo, hi = v.get("band", (v["value"], v["value"]))
    return "" if lo == hi else f" [{lo:.3g}-{hi:.3g}]"


def device_rows(reports: dict[str, dict]) -> list[str]:
    """Markdown table rows: one per device, each verdict (PASS / FAIL / MARGINAL) with the
    estimate, its error band [low-high] where the profile has one, the budget and the
    headroom; the last column says where each device's bands come from (measured against
    published latencies, or an estimate)."""
    rows = ["| device | precision | latency ms | FPS | power W | memory MiB | bands |", "|---|---|---|---|---|---|---|"]
    for name, r in reports.items():
        cells = [f"{v['value']:.3g}{_band_cell(v)} / {v['budget']:.3g} **{v['status']}** ({v['headroom_pct']:+.0f} %)"
                 for v in r["verdicts"]]
        lb, pb = r.get("latency_band") or {}, r.get("power_band") or {}
        bands = (f"latency x{lb['low']:.2f}-x{lb['high']:.2f} {lb['provenance']}; power x{pb['low']:.2g}-x{pb['high']:.2g} "
                 f"{pb['provenance']}") if lb and pb else "none"
        rows.append(f"| {r['display_name']} | {r['precision']} | " + " | ".join(cells) + f" | {bands} |")
    notes = [f"- **{r['display_name']}, {r['precision']}**: warning: {w}" for r in reports.values()
             for w in r.get("warnings", [])]
    return rows + ([""] + notes if notes else [])


def variant_rows(manifest: dict) -> list[str]:
    """Markdown rows of the quantize stage's results (passed and rejected variants)."""
    q = manifest.get("quantization")
    if not q:
        return ["No quantization results in the bundle."]
    fp32 = q["fp32"]["gate"]
    rows = [f"Gate: MPJPE at most +{q['gate']['max_mpjpe_increase_mm']} mm, Top-1 at most "
            f"-{q['gate']['max_top1_drop_points']} points, on {q['gate']['sequences']} of {q['gate']['of_sequences']} "
            f"held-out sequences. Choice per unit: "
            + ", ".join(f"{u} **{manifest['choice'].get(u) or 'none'}**" for u in ("cpu", "npu", "gpu")) + ".", "",
            "| variant | result | MPJPE mm | MPJPE change, bounds | Top-1 % | Top-1 drop points, bounds (lost / gained) "
            "| size vs FP32 | frame p50 ms |",
            "|---|---|---|---|---|---|---|---|",
            f"| fp32 | reference | {fp32['mpjpe_mm']:.2f} | | {100 * fp32['top1']:.1f} | | 1.00 | "
            f"{q['fp32']['latency_ms']['frame']['p50']:.2f} |"]
    entries = [(n, v, "passed") for n, v in manifest["variants"].items() if n != "fp32"]
    entries += [(n, v, "rejected") for n, v in q.get("rejected", {}).items()]
    for name, v, result in entries:
        g = v["gate"]
        size = v.get("size_vs_fp32", v.get("size_bytes", 0) / max(q["fp32"]["size_bytes"], 1))
        mp, t1 = g.get("metrics", {}).get("mpjpe"), g.get("metrics", {}).get("top1")
        mp_cell = f"{mp['increase_mm']:+.2f} [{mp['lower']:+.2f}, {mp['upper']:+.2f}] {mp['verdict']}" if mp else ""
        t1_cell = (f"{t1['drop_points']:+.1f} [{t1['lower']:+.1f}, {t1['upper']:+.1f}] ({t1['lost']} / {t1['gained']}) "
                   f"{t1['verdict']}") if t1 else ""
        rows.append(f"| {name} | {result} ({g.get('verdict', '')}) | {g['mpjpe_mm']:.2f} | {mp_cell} | "
                    f"{100 * g['top1']:.1f} | {t1_cell} | {size:.2f} | {v['latency_ms']['frame']['p50']:.2f} |")
    mobile = [_mobile_summary(n, v) for n, v in manifest["variants"].items() if "ort" in v]
    if mobile:
        rows += ["", "ONNX Runtime Mobile (`export mobile`): " + "; ".join(mobile) + "."]
    return rows


def _mobile_summary(name: str, variant: dict) -> str:
    """One variant's `.ort` operator count and, per graph, what NNAPI / CoreML would take."""
    def takes(m: dict) -> str:
        return f"{m['supported_nodes']}/{m['nodes']} nodes in {m['partitions']} partitions"

    graphs = ", ".join(f"{g} NNAPI {takes(e['mobile']['nnapi'])}, CoreML {takes(e['mobile']['coreml_mlprogram'])}"
                       for g, e in variant["graphs"].items() if "mobile" in e)
    ort = variant["ort"]
    return f"{name}: {ort['operator_count']} operators in `{ort['required_operators']}`, {graphs}"
