"""Roofline latency, energy, power and budget verdicts of a bundle on a device profile.

Latency of a node on a compute unit at precision p (s):
    t = max(FLOPs / peak[p], bytes / bandwidth) / efficiency[class, p] + dispatch overhead
(fused nodes: compute only, no dispatch; folded nodes: nothing). A graph adds its unit's
per-call overhead. Nodes at a precision the unit lacks run at the nearest one it has
(fp32 -> fp16 -> int8 on an NPU without fp32, int8 -> fp16 -> fp32 on a float-only unit).

Pipeline, per output frame (the runtime's scheduler):
    cost = backbone x keyframe fraction + refiner x refine fraction + classifier / S
S = classifier stride in frames (default 8); tracking between keyframes is left out (an
estimate of a few kFLOPs of 2D updates, negligible here).
- latency: one full frame, backbone + refiner (the pose path), at the sustained clock
  (peak latency / sustained_thermal_factor); the classifier is off the pose path.
- FPS: sustained_thermal_factor / (pipeline time per frame).
- energy per frame: sum of FLOPs x energy per op at each node's precision + bytes x energy
  per byte, weighted as above; power = energy per frame x target pose rate (dynamic power
  of the model's work only: no leakage, sensors or display).
- memory: all graphs' weights + the largest peak activation of any one graph (the graphs
  run one after the other and can share one activation arena).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import bundle as fmt
from bundle import BundleError

from .costs import OP_CLASSES, GraphCost, graph_cost
from .schema import DeviceProfile

GRAPHS = ("backbone", "refiner", "classifier")
FALLBACK = {"fp32": ("fp32", "fp16", "int8"), "fp16": ("fp16", "fp32", "int8"), "int8": ("int8", "fp16", "fp32")}


@dataclass
class GraphEstimate:
    """Predicted cost of one graph call on one unit. Times in s, energy in J, bytes in B."""
    name: str
    file: str
    precision: str
    unit: str
    latency_s: float
    energy_j: float
    flops: int
    macs: int
    bytes: int
    weight_bytes: int
    peak_activation_bytes: int
    by_class_s: dict
    by_op_s: dict
    bound: dict = field(default_factory=dict)  # "compute" / "memory" -> node count


def unit_precision(unit, precision: str) -> str:
    for p in FALLBACK[precision]:
        if p in unit.peak_ops_per_s:
            return p
    raise BundleError(f"unit {unit.name} has no peak for any precision")


def node_time_s(node, unit, bandwidth_b_s: float) -> tuple[float, str]:
    """(seconds, 'compute'|'memory') of one runtime node on `unit`."""
    p = unit_precision(unit, node.precision)
    compute = node.flops / unit.peak_ops_per_s[p].value
    memory = node.bytes / bandwidth_b_s
    t = max(compute, memory) / unit.eff(node.op_class, p)
    if not node.fused:
        t += unit.dispatch_overhead_us.value * 1e-6
    return t, ("compute" if compute >= memory else "memory")


def estimate_graph(cost: GraphCost, profile: DeviceProfile, unit_name: str | None = None,
                   precision: str | None = None, file: str = "") -> GraphEstimate:
    """Roofline latency and energy of one call of a costed graph."""
    precision = precision or cost.precision
    unit = profile.unit_for(precision, unit_name)
    bw = profile.fact("memory_bandwidth_gb_s") * 1e9
    by_class = {c: 0.0 for c in OP_CLASSES}
    by_op: dict[str, float] = {}
    bound = {"compute": 0, "memory": 0}
    energy = 0.0
    for n in cost.nodes:
        if not n.runtime:
            continue
        t, b = node_time_s(n, unit, bw)
        by_class[n.op_class] += t
        by_op[n.op_type] = by_op.get(n.op_type, 0.0) + t
        bound[b] += 1
        p = unit_precision(unit, n.precision)
        energy += n.flops * profile.energy_per_op_pj[p].value * 1e-12 + n.bytes * profile.energy_per_byte_pj.value * 1e-12
    call = unit.inference_overhead_us.value * 1e-6 if unit.inference_overhead_us else 0.0
    return GraphEstimate(cost.name, file, precision, unit.name, sum(by_class.values()) + call, energy, cost.total("flops"),
                         cost.macs, cost.total("bytes"), cost.weight_bytes, cost.peak_activation_bytes, by_class, by_op,
                         bound)


def load_manifest(bundle: str | Path) -> dict:
    """The bundle's manifest, its files verified (the profile costs what would ship)."""
    return fmt.verify(bundle)


def variant_name(manifest: dict, precision: str, where: str = fmt.MANIFEST) -> str:
    """The bundle variant holding `precision` graphs: fp32 for fp32; else a variant of
    that name, else the one the quantize stage chose for a unit among those of that
    precision, else the first of that precision."""
    if precision == fmt.FP32:
        return fmt.FP32
    variants = manifest["variants"]
    if precision in variants:
        return precision
    chosen = set((manifest.get("choice") or {}).values())
    named = sorted((n for n, v in variants.items() if v.get("precision") == precision),
                   key=lambda n: (n not in chosen, n))
    if not named:
        raise BundleError(f"{where}: variants: no {precision} variant (has {', '.join(variants)}); build it with "
                          "the quantize stage or pick --precision fp32")
    return named[0]


def graph_file(bundle: str | Path, manifest: dict, graph: str, precision: str, variant: str | None = None) -> Path:
    """The ONNX file of `graph` in `variant` (default: `variant_name` for `precision`)."""
    where = f"{Path(bundle) / fmt.MANIFEST}"
    name = fmt.resolve_variant(manifest, variant or variant_name(manifest, precision, where), where=where)
    return Path(bundle) / fmt.graph_entry(manifest, name, graph)["file"]


def conformance_feeds(bundle: str | Path, manifest: dict, graph: str) -> dict[str, np.ndarray]:
    """First FP32 conformance sample's inputs of a graph ({} when the bundle has none)."""
    entry = fmt.graph_entry(manifest, fmt.FP32, graph).get("conformance")
    if not entry or not (Path(bundle) / entry["file"]).exists():
        return {}
    arrays = fmt.read_vectors(Path(bundle) / entry["file"])
    return {k[3:]: v[0] for k, v in arrays.items() if k.startswith("in.")}


def cost_bundle(bundle: str | Path, precision: str = "fp32", frames: int | None = None,
                variant: str | None = None) -> dict[str, tuple]:
    """graph -> (GraphCost, file) for every graph of a bundle at `precision` (from `variant`
    when given). frames binds the classifier's dynamic axis; default: the T of its
    conformance vectors."""
    manifest = load_manifest(bundle)
    out = {}
    for g in GRAPHS:
        path = graph_file(bundle, manifest, g, precision, variant)
        feeds = conformance_feeds(bundle, manifest, g)
        bindings = {}
        if g == "classifier":
            t = frames or (feeds["window"].shape[1] if "window" in feeds else None)
            if t is None:
                raise BundleError(f"{bundle}: classifier window length unknown: pass --frames")
            bindings = {"frames": int(t)}
            if "window" in feeds and feeds["window"].shape[1] != t:
                feeds = {}
        out[g] = (graph_cost(path, g, bindings=bindings, feeds=feeds), str(Path(path).relative_to(bundle)))
    return out


def verdict(name: str, value: float, budget: float, unit: str, higher_is_better: bool = False) -> dict:
    """PASS/FAIL with headroom in % of the budget (positive = room left)."""
    headroom = (value - budget) / budget * 100 if higher_is_better else (budget - value) / budget * 100
    return {"metric": name, "value": value, "budget": budget, "unit": unit,
            "status": "PASS" if headroom >= 0 else "FAIL", "headroom_pct": headroom}


def profile_pipeline(costs: dict[str, tuple], profile: DeviceProfile, *, unit: str | None = None,
                     precision: str = "fp32", duty_cycle: tuple[float, float] = (1.0, 1.0),
                     classifier_stride: int = 8, overrides: dict | None = None) -> dict:
    """The full report: per-graph estimates, pipeline figures and the four verdicts.

    overrides: budget values replacing the profile's (keys latency_budget_ms,
    target_pose_rate_hz, power_budget_w, ram_for_model_mb)."""
    kf, rf = duty_cycle
    if not (0 <= kf <= 1 and 0 <= rf <= 1):
        raise ValueError(f"duty cycle fractions must lie in [0, 1], got {kf}, {rf}")
    if classifier_stride < 1:
        raise ValueError("classifier stride must be >= 1 frame")
    budgets = {k: profile.fact(k) for k in ("latency_budget_ms", "target_pose_rate_hz", "power_budget_w",
                                            "ram_for_model_mb")}
    budgets.update(overrides or {})
    est = {g: estimate_graph(c, profile, unit, precision if precision != "fp32" else None, f)
           for g, (c, f) in costs.items()}
    weights = {"backbone": kf, "refiner": rf, "classifier": 1.0 / classifier_stride}
    sustained = profile.fact("sustained_thermal_factor")
    frame_s = sum(est[g].latency_s * w for g, w in weights.items())
    energy = sum(est[g].energy_j * w for g, w in weights.items())
    latency_ms = (est["backbone"].latency_s + est["refiner"].latency_s) / sustained * 1e3
    fps = sustained / frame_s if frame_s > 0 else float("inf")
    power = energy * budgets["target_pose_rate_hz"]
    ram_mb = (sum(e.weight_bytes for e in est.values()) + max(e.peak_activation_bytes for e in est.values())) / 2**20
    verdicts = [verdict("latency", latency_ms, budgets["latency_budget_ms"], "ms"),
                verdict("fps", fps, budgets["target_pose_rate_hz"], "Hz", higher_is_better=True),
                verdict("power", power, budgets["power_budget_w"], "W"),
                verdict("memory", ram_mb, budgets["ram_for_model_mb"], "MiB")]
    return {
        "device": profile.name, "display_name": profile.display_name, "precision": precision,
        "duty_cycle": {"keyframe": kf, "refine": rf}, "classifier_stride": classifier_stride,
        "sustained_thermal_factor": sustained,
        "graphs": {g: {"file": e.file, "unit": e.unit, "precision": e.precision, "latency_ms": e.latency_s * 1e3,
                       "energy_mj": e.energy_j * 1e3, "gflops": e.flops / 1e9, "gmacs": e.macs / 1e9,
                       "mbytes_moved": e.bytes / 1e6, "weights_mib": e.weight_bytes / 2**20,
                       "peak_activation_mib": e.peak_activation_bytes / 2**20,
                       "latency_ms_by_class": {k: v * 1e3 for k, v in e.by_class_s.items()},
                       "latency_ms_by_op": {k: v * 1e3 for k, v in sorted(e.by_op_s.items(), key=lambda kv: -kv[1])},
                       "nodes_bound": e.bound} for g, e in est.items()},
        "pipeline": {"time_per_frame_ms": frame_s * 1e3, "latency_ms": latency_ms, "fps": fps,
                     "energy_per_frame_mj": energy * 1e3, "power_w": power, "ram_mib": ram_mb},
        "verdicts": verdicts,
    }


def format_report(report: dict) -> str:
    lines = [f"{report['display_name']} ({report['device']}), precision {report['precision']}, duty cycle "
             f"keyframe {report['duty_cycle']['keyframe']:.2f} / refine {report['duty_cycle']['refine']:.2f}, "
             f"classifier every {report['classifier_stride']} frames, sustained factor "
             f"{report['sustained_thermal_factor']:.2f}", "",
             f"{'graph':<11}{'unit':<7}{'prec':<6}{'GFLOPs':>9}{'MB moved':>10}{'lat ms':>9}{'mJ':>8}{'weights MiB':>12}"
             f"{'peak act MiB':>13}"]
    for g, e in report["graphs"].items():
        lines.append(f"{g:<11}{e['unit']:<7}{e['precision']:<6}{e['gflops']:>9.3f}{e['mbytes_moved']:>10.1f}"
                     f"{e['latency_ms']:>9.3f}{e['energy_mj']:>8.3f}{e['weights_mib']:>12.2f}"
                     f"{e['peak_activation_mib']:>13.2f}")
    p = report["pipeline"]
    lines += ["", f"pipeline: {p['time_per_frame_ms']:.3f} ms compute per frame, {p['energy_per_frame_mj']:.3f} mJ "
                  f"per frame", "",
              f"{'budget':<9}{'estimate':>12}{'budget':>12}{'unit':>6}{'headroom':>11}  verdict"]
    for v in report["verdicts"]:
        lines.append(f"{v['metric']:<9}{v['value']:>12.3f}{v['budget']:>12.3f}{v['unit']:>6}"
                     f"{v['headroom_pct']:>+10.1f}%  {v['status']}")
    return "\n".join(lines)
