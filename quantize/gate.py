"""The accuracy gate: FP32 and a variant on the same held-out sequences, a paired
non-inferiority decision per metric (`hands.stats` has the statistics).

Per sequence the gate keeps the figures a pooled metric is made of (`sequence_figures`):
the sum of MPJPE joint errors and their count, the same for PA-MPJPE (each hand aligned
on its own), and whether the sequence's gesture is right. FP32 and the variant share the
sequences, frames and valid joints, so the costs are paired differences:

- MPJPE, PA-MPJPE: mean paired increase in mm, bootstrap bounds over sequences;
- Top-1: flips lost / gained, exact McNemar p-values, exact bounds on the paired drop.

A metric PASSES when the upper bound of its cost is inside the allowance, FAILS when the
lower bound is outside it, and is INCONCLUSIVE otherwise. The variant passes when every
metric passes (an intersection-union test: no multiplicity correction needed) and fails
when any metric fails. The tool resolves INCONCLUSIVE by evaluating more sequences
(`looks`), spending alpha evenly over the planned looks (Bonferroni), so the whole
sequential gate keeps its 1 - alpha confidence; still INCONCLUSIVE on the whole held-out
split means non-inferiority is not shown, and the variant is not shipped.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hands import metrics as M
from hands import stats
from hands.stats import FAIL, INCONCLUSIVE, PASS

FIGURES = ("mpjpe_sum", "mpjpe_count", "pa_sum", "pa_count", "correct", "frames")
METRICS = ("mpjpe", "pa_mpjpe", "top1")
LABELS = {"mpjpe": "MPJPE increase", "pa_mpjpe": "PA-MPJPE increase", "top1": "Top-1 drop"}
UNITS = {"mpjpe": "mm", "pa_mpjpe": "mm", "top1": "points"}


# ------------------------------------------------------------------ per-sequence figures

def _pa_sums(pred, gt, valid) -> tuple[float, int]:
    """Sum and count of PA-MPJPE joint errors, each hand aligned on its own (frames where
    the hand has at least 3 valid joints), as model evaluation reports it."""
    total, count = 0.0, 0
    for hand in (slice(0, 21), slice(21, 42)):
        keep = valid[:, hand].sum(1) >= 3
        if keep.any():
            v = valid[keep][:, hand]
            total += M.pa_mpjpe(pred[keep][:, hand], gt[keep][:, hand], v) * v.sum()
            count += int(v.sum())
    return float(total), count


def sequence_figures(runs: list, recordings: list) -> dict:
    """Per-sequence gate figures of runs (objects with joints_3d (F, 42, 3) mm and logits
    (38,)) on their recordings: arrays `mpjpe_sum`, `mpjpe_count`, `pa_sum`, `pa_count`,
    `correct`, `frames`, one entry per sequence. A sequence with a non-finite pose gets
    infinite sums (a broken variant), one with no finite logit a wrong gesture."""
    rows = {k: [] for k in FIGURES}
    for run, rec in zip(runs, recordings):
        pred = np.asarray(run.joints_3d)
        gt, valid = rec.joints_3d[:len(pred)], rec.valid_3d[:len(pred)]
        count = int(valid.sum())
        if np.isfinite(pred).all():
            err = M.mpjpe(pred, gt, valid) * count if count else 0.0
            pa, pa_count = _pa_sums(pred, gt, valid)
        else:
            err, (pa, pa_count) = math.inf, (math.inf, sum(int(valid[:, h].sum()) for h in (slice(0, 21), slice(21, 42))))
        logits = np.asarray(run.logits, np.float64)
        correct = bool(np.isfinite(logits).any() and int(np.argmax(np.nan_to_num(logits, nan=-np.inf))) == rec.gesture)
        for k, v in zip(FIGURES, (err, count, pa, pa_count, correct, len(pred))):
            rows[k].append(v)
    return {k: np.asarray(v, bool if k == "correct" else np.float64 if k.endswith("sum") else np.int64)
            for k, v in rows.items()}


def take(figures: dict, n: int) -> dict:
    """The figures of the first n sequences."""
    return {k: v[:n] for k, v in figures.items()}


def concat(parts: list[dict]) -> dict:
    return {k: np.concatenate([p[k] for p in parts]) for k in FIGURES}


def pooled(figures: dict) -> dict:
    """MPJPE, PA-MPJPE (mm, per joint over all sequences) and Top-1 (fraction) of figures."""
    def ratio(s, c):
        total = float(np.sum(figures[c]))
        return float(np.sum(figures[s]) / total) if total else math.nan
    n = len(figures["correct"])
    return {"mpjpe_mm": ratio("mpjpe_sum", "mpjpe_count"), "pa_mpjpe_mm": ratio("pa_sum", "pa_count"),
            "top1": float(np.mean(figures["correct"])) if n else math.nan, "sequences": n,
            "frames": int(np.sum(figures["frames"])), "top1_resolution_points": round(100.0 / n, 3) if n else None}


# ------------------------------------------------------------------ the gate

def _r(x: float, digits: int = 4):
    """Rounded for the manifest; non-finite figures as strings ("inf"), valid JSON."""
    if isinstance(x, (float, np.floating)):
        return round(float(x), digits) if math.isfinite(x) else str(float(x))
    return x


@dataclass(frozen=True)
class Gate:
    """Allowed cost of a variant against FP32 on the held-out split, and the confidence
    the gate must show it with (one-sided, non-inferiority)."""

    max_mpjpe_increase_mm: float = 1.0
    max_top1_drop: float = 1.0  # percentage points
    max_pa_mpjpe_increase_mm: float | None = None  # None: the MPJPE allowance
    confidence: float = 0.95
    resamples: int = 4000  # bootstrap resamples of the sequences
    seed: int = 0
    top1_bounds: str = "exact"  # exact: Clopper-Pearson + Bonferroni; score: Tango's score interval

    def drop_bounds(self, lost: int, gained: int, n: int, alpha: float) -> tuple[float, float]:
        if self.top1_bounds == "score":
            return stats.paired_drop_bounds_score(lost, gained, n, alpha)
        if self.top1_bounds != "exact":
            raise ValueError(f"--top1-bounds: {self.top1_bounds!r} is not one of exact, score")
        return stats.paired_drop_bounds(lost, gained, n, alpha)

    def allowance(self, metric: str) -> float:
        if metric == "pa_mpjpe":
            return self.max_mpjpe_increase_mm if self.max_pa_mpjpe_increase_mm is None else self.max_pa_mpjpe_increase_mm
        return self.max_mpjpe_increase_mm if metric == "mpjpe" else self.max_top1_drop

    def best_top1_bound(self, n: int, looks: int = 1) -> float:
        """The smallest upper bound on the Top-1 drop (points) n sequences can give: no flip at all."""
        return 100.0 * self.drop_bounds(0, 0, n, (1.0 - self.confidence) / looks)[1]

    def sequences_needed_for_top1(self, looks: int = 1) -> int:
        """Fewest sequences whose best Top-1 bound lies inside the allowance (no flip at all)."""
        if self.max_top1_drop <= 0.0:
            return math.inf
        lo, hi = 1, 1
        while self.best_top1_bound(hi, looks) > self.max_top1_drop:
            lo, hi = hi, hi * 2
        while lo < hi:
            mid = (lo + hi) // 2
            if self.best_top1_bound(mid, looks) > self.max_top1_drop:
                lo = mid + 1
            else:
                hi = mid
        return hi

    def check(self, fp32: dict, variant: dict, alpha: float | None = None) -> dict:
        """The gate's verdict on per-sequence figures (`sequence_figures`) of FP32 and a
        variant over the same sequences; alpha (default 1 - confidence) is the one-sided
        error rate of each bound."""
        alpha = (1.0 - self.confidence) if alpha is None else alpha
        n = len(fp32["correct"])
        if len(variant["correct"]) != n or not np.array_equal(fp32["mpjpe_count"], variant["mpjpe_count"]):
            raise ValueError("gate: FP32 and the variant must be figures of the same sequences and joints")
        ref, var = pooled(fp32), pooled(variant)
        per = {}
        for metric, s, c in (("mpjpe", "mpjpe_sum", "mpjpe_count"), ("pa_mpjpe", "pa_sum", "pa_count")):
            mean, lo, hi = stats.paired_mean_bounds(fp32[s], variant[s], fp32[c], alpha, self.resamples, self.seed)
            per[metric] = {"fp32": ref[f"{metric}_mm"], "variant": var[f"{metric}_mm"], "increase_mm": mean,
                           "lower": lo, "upper": hi, "method": "paired bootstrap over sequences"}
        lost, gained = stats.flips(fp32["correct"], variant["correct"])
        lo, hi = self.drop_bounds(lost, gained, n, alpha)
        per["top1"] = {"fp32": ref["top1"], "variant": var["top1"], "drop_points": 100.0 * (lost - gained) / n,
                       "lower": 100.0 * lo, "upper": 100.0 * hi, "lost": lost, "gained": gained,
                       **stats.mcnemar_exact(lost, gained),
                       "method": ("exact Clopper-Pearson bounds on both flip rates, Bonferroni"
                                  if self.top1_bounds == "exact" else "Tango score interval")}
        for metric, entry in per.items():
            entry["allowance"] = self.allowance(metric)
            entry["verdict"] = stats.verdict(entry["lower"], entry["upper"], entry["allowance"])
        overall = stats.combine(e["verdict"] for e in per.values())
        result = {
            "verdict": overall, "passed": overall == PASS, "reason": self.reason(per, overall),
            "confidence": self.confidence, "alpha": alpha, "resamples": self.resamples, "seed": self.seed,
            "sequences": n, "frames": var["frames"], "top1_resolution_points": var["top1_resolution_points"],
            "mpjpe_mm": var["mpjpe_mm"], "pa_mpjpe_mm": var["pa_mpjpe_mm"], "top1": var["top1"],
            "fp32": {"mpjpe_mm": ref["mpjpe_mm"], "pa_mpjpe_mm": ref["pa_mpjpe_mm"], "top1": ref["top1"]},
            "mpjpe_increase_mm": per["mpjpe"]["increase_mm"], "pa_mpjpe_increase_mm": per["pa_mpjpe"]["increase_mm"],
            "top1_drop_points": round(per["top1"]["drop_points"], 9),
            "metrics": per,
        }
        return result

    @staticmethod
    def reason(per: dict, overall: str) -> str:
        """Which bound decided: the failing lower bound(s), else the inconclusive metric(s), else
        every passing upper bound."""
        def bound(m, side, op):
            e = per[m]
            return f"{LABELS[m]} {side} bound {e[side]:+.2f} {UNITS[m]} {op} allowance {e['allowance']:+.2f}"
        if overall == FAIL:
            return "; ".join(bound(m, "lower", ">") for m in METRICS if per[m]["verdict"] == FAIL)
        if overall == INCONCLUSIVE:
            return "; ".join(f"{LABELS[m]} bounds [{per[m]['lower']:+.2f}, {per[m]['upper']:+.2f}] {UNITS[m]} "
                             f"straddle allowance {per[m]['allowance']:+.2f}"
                             for m in METRICS if per[m]["verdict"] == INCONCLUSIVE)
        return "; ".join(bound(m, "upper", "<=") for m in METRICS)


LEGACY = ("mpjpe_mm", "pa_mpjpe_mm", "top1", "mpjpe_increase_mm", "pa_mpjpe_increase_mm", "top1_drop_points")


def for_manifest(result: dict) -> dict:
    """A gate result with floats rounded and non-finite figures as strings (valid JSON), but
    for the top-level figures older readers format as numbers (`LEGACY`: kept floats, inf
    written as JSON's Infinity as before)."""
    def clean(x):
        if isinstance(x, dict):
            return {k: clean(v) for k, v in x.items()}
        if isinstance(x, (list, tuple)):
            return [clean(v) for v in x]
        if isinstance(x, (np.integer,)):
            return int(x)
        if isinstance(x, (np.bool_,)):
            return bool(x)
        return _r(x, 6) if isinstance(x, (float, np.floating)) else x
    out = clean(result)
    for k in LEGACY:
        if k in result and isinstance(result[k], (float, np.floating)) and not math.isfinite(result[k]):
            out[k] = float(result[k])
    return out


def repairable(result: dict) -> bool:
    """Whether mending the variant could help: a metric FAILS, or is INCONCLUSIVE with its mean
    cost beyond the allowance. An INCONCLUSIVE metric whose mean cost is inside the allowance
    shows no harm, only too few sequences: more data decides it, not more float layers."""
    if result["passed"]:
        return False
    for m in METRICS:
        e = result["metrics"][m]
        value = e["increase_mm"] if m != "top1" else e["drop_points"]
        if e["verdict"] == FAIL or (e["verdict"] == INCONCLUSIVE and not value <= e["allowance"]):
            return True
    return False


def cost(result: dict) -> float:
    """How far a gate result is from its limits, in units of each allowance (> 1: beyond it),
    from the point estimates; the ranking key of attribution and repair."""
    out = 0.0
    for m in METRICS:
        e = result["metrics"][m]
        value = e["increase_mm"] if m != "top1" else e["drop_points"]
        if not math.isfinite(value):
            return math.inf
        out = max(out, value / max(e["allowance"], 1e-9))
    return out


def describe(result: dict) -> str:
    """One line: each metric's mean cost with its bounds, flips, the verdict and its sequences."""
    m = result["metrics"]

    def mm(k):
        e = m[k]
        return f"{e['increase_mm']:+.2f} [{e['lower']:+.2f}, {e['upper']:+.2f}]"
    t = m["top1"]
    return (f"MPJPE {result['mpjpe_mm']:.2f} mm ({mm('mpjpe')}), PA-MPJPE {result['pa_mpjpe_mm']:.2f} mm "
            f"({mm('pa_mpjpe')}), Top-1 {100 * result['top1']:.1f} % ({-t['drop_points']:+.1f} points, drop bounds "
            f"[{t['lower']:+.1f}, {t['upper']:+.1f}], flips -{t['lost']}/+{t['gained']}, McNemar p "
            f"{t['p_two_sided']:.3g}) on {result['sequences']} sequences -> {result['verdict']}")
