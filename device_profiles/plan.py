"""From a budget to a configuration: what to ship on a device, with the accuracy the runtime
measured and the device verdicts with their bands.

    python -m device_profiles plan BUNDLE --data DIR --device xr2_gen2 [--device raspberry_pi_5]
        [--rate 60] [--latency-ms X] [--power-w P] [--fps F] [--memory-mb M]
        [--sequences 24] [--grid runtime/plan.yaml] [--out DIR] [--write]

Candidates: each variant of the bundle x each compute unit of the device that runs its
precision x each scheduler setting of the grid x each rate.

Accuracy is measured, never composed from separate figures: the runtime runs every
(variant, setting, rate) on the same sequences of the unseen split, interleaved
(runtime.bench), once for every device and unit: MPJPE with its 95 % bootstrap interval
over sequences, Top-1 with its Clopper-Pearson interval, and both paired against
ALWAYS-FULL FP32 at the same rate (MPJPE ratio, Top-1 flips with McNemar's test). The
runtime's tier fractions are the duty cycle the device profile costs (profile_pipeline):
latency, FPS, power and memory come with the profile's bands.

The choice, among the candidates whose every verdict PASSes: first those that keep
ALWAYS-FULL's Top-1 (a drop within runtime.bench's goal, or not significantly worse), then
the lowest MPJPE, then the lowest power; and of the candidates the sequences cannot tell
from that one (paired: MPJPE ratio interval holding 1, Top-1 not significantly worse), the
one with the least power. Where none PASSes, the best whose verdicts are all
PASS or MARGINAL is chosen and called MARGINAL; where none is, the closest miss is named
(the candidate whose worst budget it misses by the least) and the plan fails (exit 1). The
host profile on another machine gives UNKNOWN time verdicts (as `profile` does): its plan
is UNKNOWN, the most accurate candidate named but not judged.
"""
from __future__ import annotations

import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import bundle as fmt
from hands import stats

from .costs import graph_cost
from .profiler import cost_bundle, mark_unknown, profile_pipeline, verdict
from .schema import DeviceProfile, load_profile

DEFAULT_GRID = Path(__file__).resolve().parents[1] / "runtime" / "plan.yaml"
REFERENCE = "always_full"    # the grid's ALWAYS-FULL setting every candidate is paired against
ALPHA = 0.05
BUDGET_KEYS = {"latency": "latency_budget_ms", "power": "power_budget_w", "memory": "ram_for_model_mb"}


class PlanError(ValueError):
    """A plan that cannot be made (no variant, a grid without ALWAYS-FULL, ...)."""


@dataclass
class Measured:
    """One (variant, setting, rate) as the runtime ran it on the plan's sequences."""
    variant: str
    setting: str
    rate_hz: float
    mode: str
    sequences: int
    mpjpe_mm: float
    mpjpe_interval: tuple       # 95 %, bootstrap over sequences
    top1: float
    top1_interval: tuple        # 95 %, Clopper-Pearson; a sequence the classifier never ran on counts as wrong
    duty_cycle: tuple           # (backbone, refiner) fraction of frames
    classifier_stride: int
    host_fps: float             # frames/s on this host, one thread (for reference only)
    paired: dict = field(default_factory=dict)  # runtime.bench.judge against ALWAYS-FULL FP32
    per_sequence: dict = field(default_factory=dict)  # error_sum_mm, joints, correct: for pairing candidates


def measure(bundle_dir, data_root, grid: dict, rates, *, variants=None, sequences: int | None = 24,
            split: str = "test", threads: int = 1, progress: bool = True, offset: int = 0) -> list[Measured]:
    """Every (variant, setting, rate) through the runtime on `sequences` HETER sequences of
    `split` spread over the split, sequence by sequence with the order rotating (so that
    a shared host's load hits every key alike). variants: default every variant of the
    bundle."""
    from dataset import load_dataset
    from runtime.bench import aggregate, interleaved, judge, run_sequence, spread_names
    from runtime.config import load_config

    if REFERENCE not in grid or grid[REFERENCE].get("mode") != "full":
        raise PlanError(f"the grid needs the ALWAYS-FULL setting '{REFERENCE}: {{mode: full}}' to pair against")
    manifest = fmt.read_manifest(bundle_dir)
    variants = list(variants or manifest["variants"])
    dataset = load_dataset(data_root)
    names = spread_names(dataset.list("heter", split), sequences, offset)
    if not names:
        raise PlanError(f"{data_root}: no HETER {split} sequences")
    bundles = {v: fmt.open_bundle(bundle_dir, v, threads=threads, verify_files=v == fmt.FP32) for v in variants}
    keys = [(v, s) for v in variants for s in grid]
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(rates) * len(names) * len(keys), desc="plan: runtime runs", unit="run", leave=False)
    out = []
    for rate in rates:
        cfgs = {s: load_config(threads=threads, rate_hz=rate, **over) for s, over in grid.items()}

        def run(key, name):
            r = run_sequence(bundles[key[0]], dataset.path(name), cfgs[key[1]].mode, cfgs[key[1]])
            if bar is not None:
                bar.update()
            return r

        runs, _ = interleaved(names, keys, run)
        agg = {k: aggregate(cfgs[k[1]].mode, runs[k]) for k in keys}
        ref = agg[(fmt.FP32, REFERENCE)]
        for (v, s), a in agg.items():
            ps = a["per_sequence"]
            correct, n = sum(ps["correct"]), len(ps["correct"])
            tiers = a["tiers"]
            out.append(Measured(
                v, s, float(rate), cfgs[s].mode, n, a["mpjpe_mm"],
                stats.bootstrap_ratio_bounds(ps["error_sum_mm"], ps["joints"], ALPHA),
                correct / n, (stats.clopper_pearson_lower(correct, n, ALPHA / 2),
                            stats.clopper_pearson_upper(correct, n, ALPHA / 2)),
                (tiers["KEYFRAME"] + tiers["REFINE"], tiers["REFINE"]), int(cfgs[s].classifier["every"]),
                a["fps"], judge(ref, a, rate), {k: list(ps[k]) for k in ("error_sum_mm", "joints", "correct")}))
    if bar is not None:
        bar.close()
    return out


def units_running(profile: DeviceProfile, precision: str) -> list[str]:
    """The compute units of `profile` that run graphs of `precision`: those with a peak at
    it (a float graph also runs on a unit with an fp16 peak, compiled there at fp16)."""
    ok = {"fp32": ("fp32", "fp16"), "fp16": ("fp16",), "int8": ("int8",)}[precision]
    return [n for n, u in profile.units.items() if any(p in u.peak_ops_per_s for p in ok)]


def _miss(v: dict) -> float:
    """How far a verdict's estimate misses its budget, as a fraction of the budget (0: met)."""
    if v["status"] == "PASS":
        return 0.0
    if v["metric"] == "fps":
        return max(v["budget"] / max(v["value"], 1e-12) - 1.0, 0.0)
    return max(v["value"] / v["budget"] - 1.0, 0.0)


def evaluate_device(profile: DeviceProfile, bundle_dir, measured: list[Measured], budgets: dict | None = None,
                    costs: dict | None = None, manifest: dict | None = None) -> list[dict]:
    """Every candidate on `profile`: each measured (variant, setting, rate) on each unit
    that runs the variant's precision, with the four verdicts at its duty cycle and rate.
    budgets: latency_ms, power_w, memory_mb, fps replacing the profile's (fps defaults to
    the rate). costs: (variant, how) -> cost_bundle(...) already made, and manifest: the
    bundle's, already read (both shared across devices)."""
    budgets = budgets or {}
    manifest = manifest or fmt.read_manifest(bundle_dir)
    costs = costs if costs is not None else {}
    out = []
    how = "host" if profile.kind == "host" else "graph"  # a host profile costs the graphs ONNX Runtime runs here
    unknown = None
    if how == "host":  # the profile describes one machine: on another its time verdicts are UNKNOWN
        from .host import check_host

        differs = check_host(profile.path)["differs"]
        unknown = "the host profile describes another machine (" + "; ".join(differs) + ")" if differs else None
    for m in measured:
        precision = manifest["variants"][m.variant]["precision"]
        if (m.variant, how) not in costs:
            cost_fn = graph_cost
            if how == "host":
                from .host import ort_cost as cost_fn
            costs[(m.variant, how)] = cost_bundle(bundle_dir, precision, variant=m.variant, cost_fn=cost_fn)
        for unit in units_running(profile, precision):
            over = {"target_pose_rate_hz": m.rate_hz}
            for metric, key in BUDGET_KEYS.items():
                if budgets.get(metric) is not None:
                    over[key] = float(budgets[metric])
            rep = profile_pipeline(costs[(m.variant, how)], profile, unit=unit, precision=precision,
                                   duty_cycle=m.duty_cycle, classifier_stride=m.classifier_stride, overrides=over)
            if unknown:
                mark_unknown(rep, unknown)
            verdicts = {v["metric"]: v for v in rep["verdicts"]}
            if budgets.get("fps") is not None:  # a frame-rate budget apart from the output rate
                f = verdicts["fps"]
                verdicts["fps"] = verdict("fps", f["value"], float(budgets["fps"]), "Hz", higher_is_better=True,
                                          band=tuple(f["band"]), band_source=f["band_source"])
            statuses = {v["status"] for v in verdicts.values()}
            status = ("PASS" if statuses == {"PASS"} else "FAIL" if "FAIL" in statuses else
                      "UNKNOWN" if "UNKNOWN" in statuses else "MARGINAL")
            out.append({"device": profile.name, "unit": unit, "precision": precision, "runtime":
                        profile.units[unit].runtime, "status": status, "miss": max(_miss(v) for v in verdicts.values()),
                        "verdicts": verdicts, "pipeline": rep["pipeline"], "warnings": rep.get("warnings", []),
                        **asdict(m)})
    return out


def accuracy_key(c: dict) -> tuple:
    """Sort key, most accurate first: keeps ALWAYS-FULL's Top-1, then MPJPE, then power."""
    return (c["paired"].get("top1") != "PASS", c["mpjpe_mm"], c["pipeline"]["power_w"])


def frontier(cands: list[dict], cost: str) -> list[dict]:
    """The Pareto frontier of MPJPE against `cost` ('power' or 'latency'): candidates no
    other beats on both (cheaper or equal and at least as accurate, one strictly)."""
    val = (lambda c: c["pipeline"]["power_w"]) if cost == "power" else (lambda c: c["pipeline"]["latency_ms"])
    pts = sorted(cands, key=lambda c: (val(c), c["mpjpe_mm"]))
    out, best = [], math.inf
    for c in pts:
        if c["mpjpe_mm"] < best:
            out.append(c)
            best = c["mpjpe_mm"]
    return out


def indistinguishable(c: dict, best: dict) -> bool:
    """Whether the plan's sequences cannot tell candidate `c` from `best` (paired, the same
    sequences): the 95 % interval of its MPJPE ratio holds 1 and its Top-1 is not
    significantly worse (McNemar, one-sided)."""
    a, b = c["per_sequence"], best["per_sequence"]
    lo, hi = stats.bootstrap_ratio_bounds(a["error_sum_mm"], b["error_sum_mm"], ALPHA)
    lost, gained = stats.flips(b["correct"], a["correct"])
    return lo <= 1.0 <= hi and stats.mcnemar_exact(lost, gained)["p_worse"] >= ALPHA


def choose(cands: list[dict]) -> dict:
    """{'status': PASS|MARGINAL|UNKNOWN|MISS, 'choice': candidate, 'why': ...} for one device."""
    if cands and all(c["status"] == "UNKNOWN" for c in cands):
        return {"status": "UNKNOWN", "choice": min(cands, key=accuracy_key),
                "why": f"no verdict on time can be given: {cands[0]['warnings'][-1]}; the most accurate candidate "
                       "is named, unjudged"}
    for status in ("PASS", "MARGINAL"):
        ok = [c for c in cands if c["status"] == "PASS" or (status == "MARGINAL" and c["status"] == "MARGINAL")]
        if ok:
            best = min(ok, key=accuracy_key)
            # what the sequences cannot tell from the most accurate is as accurate: the cheapest of those
            peers = [c for c in ok if accuracy_key(c)[0] == accuracy_key(best)[0] and indistinguishable(c, best)]
            pick = min(peers, key=lambda c: (c["pipeline"]["power_w"], c["pipeline"]["latency_ms"]))
            why = ("the most accurate candidate whose every verdict PASSes" if status == "PASS" else
                   "no candidate PASSes every budget; this, the most accurate without a FAIL, is MARGINAL: "
                   "a budget lies inside its band")
            if pick is not best:
                why += (f" (the least power of the {len(peers)} the sequences cannot tell from the most accurate, "
                        f"{_label(best)} at {best['mpjpe_mm']:.2f} mm)")
            return {"status": status, "choice": pick, "why": why}
    best = min(cands, key=lambda c: (c["miss"], accuracy_key(c)))
    worst = max(best["verdicts"].values(), key=_miss)
    return {"status": "MISS", "choice": best,
            "why": f"nothing fits; closest: misses {worst['metric']} by {100 * _miss(worst):.0f} % "
                   f"(estimate {worst['value']:.3g} {worst['unit']} against {worst['budget']:.3g})"}


def make_plan(bundle_dir, data_root, devices: list[str], *, rates=(60.0,), budgets: dict | None = None,
              grid: dict | None = None, sequences: int | None = 24, split: str = "test", threads: int = 1,
              variants=None, progress: bool = True) -> dict:
    """The whole plan: the runtime's measurements (shared) and per device its candidates,
    frontiers and choice."""
    from runtime.bench import load_grid

    t0 = time.perf_counter()
    grid = grid if grid is not None else load_grid(DEFAULT_GRID)
    profiles = [load_profile(d) for d in devices]  # an unknown device fails before the runtime runs
    measured = measure(bundle_dir, data_root, grid, rates, variants=variants, sequences=sequences, split=split,
                       threads=threads, progress=progress)
    t_measure = time.perf_counter() - t0
    costs, manifest = {}, fmt.read_manifest(bundle_dir)
    plan = {"bundle": str(bundle_dir), "data": str(data_root), "split": split, "rates": list(rates),
            "grid": grid, "budgets": budgets or {}, "load_average": list(os.getloadavg()),
            "measured": [asdict(m) for m in measured], "devices": {}}
    for p in profiles:
        cands = evaluate_device(p, bundle_dir, measured, budgets, costs, manifest)
        choice = choose(cands)
        plan["devices"][p.name] = {
            "display_name": p.display_name, "candidates": cands, "choice": choice,
            "frontier_power": [_label(c) for c in frontier(cands, "power")],
            "frontier_latency": [_label(c) for c in frontier(cands, "latency")]}
    plan["interval_width"] = interval_width(measured)
    plan["wall_s"] = {"measure": t_measure, "total": time.perf_counter() - t0}
    return plan


def _label(c: dict) -> str:
    return f"{c['variant']}/{c['unit']}/{c['setting']}@{c['rate_hz']:g}Hz"


def interval_width(measured: list[Measured]) -> dict:
    """The median 95 % interval half-widths the plan's sequence count bought (MPJPE mm and
    %, Top-1 points); four times the sequences roughly halves them."""
    mp = sorted((m.mpjpe_interval[1] - m.mpjpe_interval[0]) / 2 for m in measured)
    rel = sorted((m.mpjpe_interval[1] - m.mpjpe_interval[0]) / 2 / m.mpjpe_mm for m in measured if m.mpjpe_mm)
    t1 = sorted((m.top1_interval[1] - m.top1_interval[0]) / 2 for m in measured)
    mid = lambda xs: xs[len(xs) // 2] if xs else float("nan")  # noqa: E731
    return {"sequences": measured[0].sequences if measured else 0, "mpjpe_half_mm": mid(mp),
            "mpjpe_half_pct": 100 * mid(rel), "top1_half_points": 100 * mid(t1)}


def format_plan(plan: dict) -> str:
    w = plan["interval_width"]
    lines = [f"plan for {plan['bundle']} on {w['sequences']} HETER {plan['split']} sequences of {plan['data']} "
             f"(95 % intervals: MPJPE +-{w['mpjpe_half_mm']:.1f} mm ({w['mpjpe_half_pct']:.0f} %), Top-1 "
             f"+-{w['top1_half_points']:.0f} points; 4x the sequences halve them)"]
    for name, d in plan["devices"].items():
        ch = d["choice"]
        c = ch["choice"]
        lines += ["", f"{d['display_name']} ({name}): {ch['status']}: {_label(c)} ({c['precision']}"
                      + (f", runtime {c['runtime']}" if c.get("runtime") else "") + f"): {ch['why']}",
                  f"  {'candidate':<44}{'MPJPE mm [95 %]':>22}{'Top-1 % [95 %]':>18}{'lost/gained':>12}"
                  f"{'duty kf/rf':>11}{'lat ms':>8}{'fps':>7}{'W':>7}{'MiB':>6}  verdicts l/f/p/m"]
        front = set(d["frontier_power"]) | set(d["frontier_latency"])
        for c in sorted(d["candidates"], key=accuracy_key):
            v, p, pr = c["verdicts"], c["pipeline"], c["paired"]
            mark = "*" if _label(c) == _label(ch["choice"]) else "f" if _label(c) in front else " "
            lines.append(
                f"{mark} {_label(c):<42}{c['mpjpe_mm']:>8.2f} [{c['mpjpe_interval'][0]:.1f}-{c['mpjpe_interval'][1]:.1f}]"
                f"{100 * c['top1']:>8.1f} [{100 * c['top1_interval'][0]:.0f}-{100 * c['top1_interval'][1]:.0f}]"
                f"{pr['top1_lost']:>6}/{pr['top1_gained']:<5}{c['duty_cycle'][0]:>6.2f}/{c['duty_cycle'][1]:.2f}"
                f"{p['latency_ms']:>8.2f}{p['fps']:>7.0f}{p['power_w']:>7.3f}{p['ram_mib']:>6.0f}  "
                + "/".join(v[k]["status"][0] for k in ("latency", "fps", "power", "memory")))
        lines.append("  (* chosen, f on the MPJPE frontier against power or latency; verdict letters: PASS, "
                     "MARGINAL, FAIL, UNKNOWN)")
    return "\n".join(lines)


def write_plot(plan: dict, path) -> Path:
    """frontier.png: per device, MPJPE against power and against latency, every candidate
    (PASS green, MARGINAL orange, FAIL grey), the frontier joined, the choice starred."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from common.atomic import atomic_save_figure

    devs = plan["devices"]
    fig, axes = plt.subplots(len(devs), 2, figsize=(10, 3.6 * len(devs)), squeeze=False)
    colours = {"PASS": "#2ca02c", "MARGINAL": "#ff7f0e", "FAIL": "#9a9a9a"}
    for row, (name, d) in zip(axes, devs.items()):
        for ax, cost, key, unit in ((row[0], "power", "power_w", "W"), (row[1], "latency", "latency_ms", "ms")):
            for c in d["candidates"]:
                ax.scatter(c["pipeline"][key], c["mpjpe_mm"], s=18, color=colours.get(c["status"], "#9a9a9a"))
            front = [c for c in d["candidates"] if _label(c) in set(d[f"frontier_{cost}"])]
            front.sort(key=lambda c: c["pipeline"][key])
            ax.plot([c["pipeline"][key] for c in front], [c["mpjpe_mm"] for c in front], color="#1f77b4", lw=1)
            ch = d["choice"]["choice"]
            ax.scatter(ch["pipeline"][key], ch["mpjpe_mm"], marker="*", s=160, color="#d62728", zorder=3)
            budget = ch["verdicts"][cost]["budget"]
            ax.axvline(budget, color="#d62728", ls="--", lw=0.8)
            ax.set_xlabel(f"{cost} ({unit})")
            ax.set_ylabel("MPJPE (mm)")
            ax.set_title(f"{name}: MPJPE against {cost}", fontsize=9)
    fig.tight_layout()
    return atomic_save_figure(fig, path, tight=False)


def write_choice(bundle_dir, plan: dict, device: str) -> list[str]:
    """Record `device`'s choice in the bundle (bundle.record_plan): its setting's overrides
    and rate as runtime.yaml, the variant as the choice of the unit's kind. A device whose
    plan missed every budget is refused. Returns the lines to print."""
    import yaml

    if device not in plan["devices"]:
        raise PlanError(f"--write {device}: not a planned device (planned: {', '.join(plan['devices'])})")
    ch = plan["devices"][device]["choice"]
    if ch["status"] == "MISS":
        raise PlanError(f"--write {device}: nothing fits its budgets ({ch['why']}); nothing recorded")
    c = ch["choice"]
    kind = fmt.unit_kind(c["unit"])
    text = (f"# The runtime config `python -m device_profiles plan --write {device}` chose for {device}/{c['unit']}\n"
            f"# ({c['setting']} at {c['rate_hz']:g} Hz, variant {c['variant']}, {ch['status']}); the runtime uses it\n"
            "# when given no --config.\n" + yaml.safe_dump({"rate_hz": c["rate_hz"], **plan["grid"][c["setting"]]},
                                                           sort_keys=False))
    record = {"device": device, "unit": c["unit"], "variant": c["variant"], "setting": c["setting"],
              "rate_hz": c["rate_hz"], "status": ch["status"], "budgets": {k: v["budget"] for k, v in c["verdicts"].items()},
              "mpjpe_mm": c["mpjpe_mm"], "mpjpe_interval": list(c["mpjpe_interval"]), "top1": c["top1"],
              "top1_interval": list(c["top1_interval"]), "sequences": c["sequences"], "data": plan["data"],
              "split": plan["split"]}
    fmt.record_plan(bundle_dir, record, kind, c["variant"], text)
    return [f"recorded the plan for {device} in {bundle_dir}: {fmt.PLAN_CONFIG} ({c['setting']} at {c['rate_hz']:g} Hz), "
            f"choice.{kind} = {c['variant']}"]
