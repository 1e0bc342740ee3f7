"""The learning curve: held-out M-2D and MPJPE recorded while training, and its plot.

`model train --heldout DIR --eval-every N` scores the weights every N steps (the average,
where one is kept) on every `every`-th HETER test sequence of DIR, frame by frame with the
gate fed back, and appends one JSON line per point to `<out>/curve.jsonl`:
{"stage", "step", "stage_seconds", "cores", "m2d_px", "init_mpjpe_mm"[, "mpjpe_mm"]}.
`stage_seconds` is the stage's training time so far (resumed runs add to it), `cores`
the torch threads times the processes. `python -m model curve` draws the file.
"""
from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np

from common.atomic import atomic_save_figure
from dataset import load_dataset

from .data import StereoFrames
from .evaluate import heldout_errors

CURVE_FILE = "curve.jsonl"


class HeldoutScorer:
    """Every `every`-th HETER test sequence of `root`, loaded once at the model's input size."""

    def __init__(self, root: str | Path, cfg, every: int = 12):
        dataset = load_dataset(root)
        names = dataset.list("heter", "test")[::every]
        if not names:
            raise ValueError(f"{root}: its HETER test split is empty")
        self.root, self.names, self.sensor_size = Path(root), names, dataset.rig.cam0.resolution
        self.frames = StereoFrames(root, names, cfg)

    def score(self, model, weights: dict | None = None, refine: bool = False) -> dict:
        """M-2D (sensor px) and triangulated MPJPE (mm), and with `refine` the refined
        MPJPE, of `model` (or of a copy holding `weights`), means over valid joints."""
        model = copy.deepcopy(model)  # scoring changes modes and memory format; the caller's model keeps its own
        if weights is not None:
            model.load_state_dict(weights)
        errors = heldout_errors(model, self.frames, self.sensor_size, refine=refine)
        out = {"m2d_px": float(errors["err_2d"].sum() / errors["n_2d"].sum()),
               "init_mpjpe_mm": float(errors["err_3d"].sum() / errors["n_3d"].sum())}
        if refine:
            out["mpjpe_mm"] = float(errors["err_3d_refined"].sum() / errors["n_3d"].sum())
        return out


def append_point(path: str | Path, point: dict) -> None:
    """One JSON line, flushed before returning, so an interrupted run keeps every point."""
    with open(path, "a", encoding="utf-8") as f:
        f.write(json.dumps(point) + "\n")
        f.flush()


def read_curve(path: str | Path) -> list[dict]:
    """The points of a curve file, the last one kept where a resumed run measured a
    (stage, step) again; a line that does not parse is named by its number."""
    points = {}
    for n, line in enumerate(Path(path).read_text(encoding="utf-8").splitlines(), 1):
        if line.strip():
            try:
                point = json.loads(line)
                points[(point["stage"], point["step"])] = point
            except (json.JSONDecodeError, KeyError, TypeError) as err:
                raise ValueError(f"{path}: line {n}: not a curve point ({err})") from None
    return list(points.values())


def core_hours(points: list[dict], stages: tuple[str, ...]) -> np.ndarray:
    """Cumulative core-hours at each point: a stage's points start where the stages
    before it (in `stages` order) ended."""
    offsets, total = {}, 0.0
    for stage in stages:
        offsets[stage] = total
        total += max((p["stage_seconds"] * p.get("cores", 1) for p in points if p["stage"] == stage), default=0.0)
    return np.array([(offsets[p["stage"]] + p["stage_seconds"] * p.get("cores", 1)) / 3600 for p in points])


def plot_curve(points: list[dict], out_png: str | Path, stages: tuple[str, ...],
               reference: dict | None = None, reference_label: str = "") -> Path:
    """M-2D and MPJPE against the 2D stage's steps and against core-hours; `reference`
    (a HeldoutScorer.score result) is drawn as a dashed level."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    hours = core_hours(points, stages)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for col, (xlabel, xs) in enumerate((("training step (per stage)", np.array([p["step"] for p in points])),
                                        ("core-hours (all stages)", hours))):
        for row, (key, label) in enumerate((("m2d_px", "held-out M-2D (px)"),
                                            ("init_mpjpe_mm", "held-out MPJPE (mm)"))):
            ax = axes[row, col]
            for stage in stages:
                idx = [i for i, p in enumerate(points) if p["stage"] == stage and key in p]
                if idx:
                    ax.plot(xs[idx], [points[i][key] for i in idx], "o-", ms=3, label=f"{stage} ({key})")
                if key == "init_mpjpe_mm":
                    ref = [i for i, p in enumerate(points) if p["stage"] == stage and "mpjpe_mm" in p]
                    if ref:
                        ax.plot(xs[ref], [points[i]["mpjpe_mm"] for i in ref], "s-", ms=3, label=f"{stage} (refined)")
            if reference is not None and key in reference:
                ax.axhline(reference[key], ls="--", c="k", lw=1, label=f"{reference_label} ({key})")
            if reference is not None and key == "init_mpjpe_mm" and "mpjpe_mm" in reference:
                ax.axhline(reference["mpjpe_mm"], ls=":", c="k", lw=1, label=f"{reference_label} (refined)")
            ax.set(xlabel=xlabel, ylabel=label)
            ax.set_yscale("log")
            ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
            ax.yaxis.set_minor_formatter(matplotlib.ticker.ScalarFormatter())
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
    fig.tight_layout()
    return atomic_save_figure(fig, out_png, tight=False)
