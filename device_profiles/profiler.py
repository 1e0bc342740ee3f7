"""Roofline latency, energy, power and budget verdicts of a bundle on a device profile.

Latency of a node on a compute unit at precision p (s):
    t = max(FLOPs / peak[p], bytes / bandwidth) / efficiency[class, p] + dispatch overhead[p]
or, on a unit whose memory efficiency was measured apart (`fit`):
    t = max(FLOPs / peak[p] / efficiency[class, p],
            activation bytes / bandwidth / memory_efficiency[p, class] + weight bytes / bandwidth / weight_memory_efficiency[p])
        + dispatch[p]
(bandwidth: the profile's cache_bandwidth at the node's bytes where it has one for the
precision the bytes are charged at, else its memory_bandwidth_gb_s; memory_efficiency[p,
class]: the class's where memory_class_efficiency has it, else the precision's; fused nodes:
compute only, no dispatch; folded nodes: nothing; the memory efficiencies are those of the
precision a node's bytes are charged at, fp32 for integer kernels that give float tensors).
Where the unit measured them apart, t is at least the node's floor (floor_s) before the
dispatch, and the time of measured_apart_s adds to it. A graph call takes the sum
of its nodes' times, or on a unit with `schedule: critical_path` (independent branches run
side by side) the sum along its longest chain of dependent nodes, plus the unit's per-call
overhead. Nodes at a precision the unit lacks run at the nearest one it has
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

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import bundle as fmt
from bundle import BundleError

from .costs import OP_CLASSES, GraphCost, compiled, critical_path, graph_cost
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
    serial_latency_s: float = 0.0  # the call if no branches overlap (= latency_s on a sequential unit)
    partitions: int = 1            # runs of consecutive nodes on the unit (graph order)
    cpu_nodes: dict = field(default_factory=dict)  # op type -> nodes the unit does not run (on the CPU unit)
    terms_s: dict = field(default_factory=dict)    # fitted term (fit.key_name) -> its part of latency_s


def unit_precision(unit, precision: str) -> str:
    for p in FALLBACK[precision]:
        if p in unit.peak_ops_per_s:
            return p
    raise BundleError(f"unit {unit.name} has no peak for any precision")


def call_key(unit, precision: str) -> tuple:
    """The fitted term of a call's fixed time: ("call",) where the unit has one for every
    precision (`call: shared`), else ("call", precision)."""
    return ("call",) if unit.call == "shared" else ("call", precision)


def measured_apart_s(node, unit, precision: str) -> float:
    """The part of a node's time its unit measured apart rather than fitted, added to the
    rest: its broadcast restarts, its per-axis scale runs, and its op class's dispatch where
    the unit has one (class_dispatch_us)."""
    own = unit.class_dispatch(precision, node.op_class)
    return (node.restarts * unit.restart_s(precision) + node.scale_runs * unit.scale_run_s(precision)
            + (own.value * 1e-6 if own and not node.fused else 0.0))


def pays_unit_dispatch(node, unit, precision: str) -> bool:
    """Whether a node pays the unit's per-node dispatch (fitted): not when fused, nor when its
    op class has a dispatch measured apart (class_dispatch_us, in measured_apart_s)."""
    return not node.fused and not unit.class_dispatch(precision, node.op_class)


def floor_s(node, unit, precision: str) -> float:
    """The least time of a node's work, however few its FLOPs and bytes (pixel_floor_ns):
    a convolution's output positions at its class's floor; 0 for other nodes."""
    return node.pixels * unit.pixel_floor_s(precision, node.op_class)


def node_time_s(node, unit, bandwidth_b_s: float) -> tuple[float, str]:
    """(seconds, 'compute'|'memory') of one runtime node on `unit`."""
    p = unit_precision(unit, node.precision)
    compute = node.flops / unit.peak_ops_per_s[p].value
    memory = node.bytes / bandwidth_b_s
    pm = unit_precision(unit, node.traffic)
    mem_eff = unit.memory_eff(node.op_class, pm)
    if mem_eff is not None:  # measured apart: compute, activation and weight traffic scale separately
        w_eff = (unit.weight_memory_efficiency or {}).get(pm) or mem_eff
        w = node.weight_bytes if node.bytes else 0
        compute = compute / unit.eff(node.op_class, p)
        memory = (node.bytes - w) / bandwidth_b_s / mem_eff.value + w / bandwidth_b_s / w_eff.value
        t = max(compute, memory)
    else:
        t = max(compute, memory) / unit.eff(node.op_class, p)
    t = max(t, floor_s(node, unit, p))
    if pays_unit_dispatch(node, unit, p):
        t += unit.dispatch_us(p) * 1e-6
    t += measured_apart_s(node, unit, p)
    return t, ("compute" if compute >= memory else "memory")


def as_unit_runs(cost: GraphCost, unit) -> GraphCost:
    """The cost as `unit`'s compiler runs the graph: with its own fusions (`fusion`)."""
    return compiled(cost, unit.fusion)


def estimate_graph(cost: GraphCost, profile: DeviceProfile, unit_name: str | None = None,
                   precision: str | None = None, file: str = "") -> GraphEstimate:
    """Roofline latency and energy of one call of a costed graph."""
    precision = precision or cost.precision
    unit = profile.unit_for(precision, unit_name)
    cost = as_unit_runs(cost, unit)
    by_class = {c: 0.0 for c in OP_CLASSES}
    by_op: dict[str, float] = {}
    bound = {"compute": 0, "memory": 0}
    energy = 0.0
    times = np.zeros(len(cost.nodes))
    # A unit that lists its operators runs only those; the rest run on the CPU unit, and
    # each further run of nodes back on the unit is another call of it (its per-call time).
    fallback = profile.cpu_unit if unit.operators is not None and not unit.name.startswith("cpu") else None
    cpu_nodes, partitions, on_unit = {}, 0, False
    ran_on, bounds = [unit] * len(cost.nodes), [""] * len(cost.nodes)
    for i, n in enumerate(cost.nodes):
        if not n.runtime:
            continue
        here = unit
        if fallback is not None and n.op_type not in unit.operators:
            here = fallback
            cpu_nodes[n.op_type] = cpu_nodes.get(n.op_type, 0) + 1
        partitions += here is unit and not on_unit
        on_unit = here is unit
        ran_on[i] = here
        times[i], b = node_time_s(n, here, profile.bandwidth_b_s(n.bytes, unit_precision(here, n.traffic)))
        bound[b] += 1
        bounds[i] = b
        p = unit_precision(here, n.precision)
        energy += n.flops * profile.energy_per_op_pj[p].value * 1e-12 + n.bytes * profile.energy_per_byte_pj.value * 1e-12
    # every node runs (and spends energy); the call waits only for its longest chain where branches overlap
    timed = critical_path([n.after for n in cost.nodes], times) if unit.schedule == "critical_path" else times > 0
    terms = {}
    for n, t, on, here, b in zip(cost.nodes, times, timed, ran_on, bounds):
        if on:
            by_class[n.op_class] += t
            by_op[n.op_type] = by_op.get(n.op_type, 0.0) + t
            if here is not unit:
                terms[f"on {here.name}"] = terms.get(f"on {here.name}", 0.0) + t
                continue
            p = unit_precision(unit, n.precision)
            d = unit.dispatch_us(p) * 1e-6 if pays_unit_dispatch(n, unit, p) else 0.0
            key = f"{p}/{n.op_class}" if b == "compute" else f"memory {unit_precision(unit, n.traffic)}"
            terms[key] = terms.get(key, 0.0) + t - d
            terms[f"dispatch {p}"] = terms.get(f"dispatch {p}", 0.0) + d
    p = unit_precision(unit, cost.precision)
    call_term = " ".join(call_key(unit, p))  # as the fit names it (fit.key_name)
    terms[call_term] = unit.call_us(p) * 1e-6 * max(partitions, 1)
    terms[f"input {p}"] = cost.converted_input_bytes * unit.input_s(p)
    call = terms[call_term] + terms[f"input {p}"]
    latency = sum(by_class.values()) + call
    serial = float(times.sum()) + call if unit.schedule == "critical_path" else latency
    return GraphEstimate(cost.name, file, precision, unit.name, latency, energy, cost.total("flops"), cost.macs,
                         cost.total("bytes"), cost.weight_bytes, cost.peak_activation_bytes, by_class, by_op, bound, serial,
                         max(partitions, 1), cpu_nodes, {k: v for k, v in terms.items() if v > 0})


PINNED_X95 = 2.0   # a fitted term whose 95 % interval reaches beyond x2 either way is not pinned down
TERM_SHARE = 0.10  # terms under this share of a graph's time are not reported
NO_FIT = "the unit has no fit record"


def term_uncertainty(e: GraphEstimate, unit) -> dict:
    """How sure the fit makes `e`'s predicted time on `unit`: `x95`, the 95 % interval of
    the prediction as a factor (its terms' shares against the fitted covariance, in log
    space; None without a fit record), and `terms`, those carrying at least TERM_SHARE of
    the time, each with its own factor. A term is not pinned down where the fit kept it at
    its prior, or where its factor and the prediction's both exceed PINNED_X95 (two terms the
    data trade against each other are each loose while their sum is tight)."""
    fit = unit.fit or {}
    rec, weak = fit.get("uncertainty") or {}, set(fit.get("not_identified") or [])
    index = {t: i for i, t in enumerate(rec.get("terms", []))}
    shares = {t: v / e.latency_s for t, v in e.terms_s.items() if e.latency_s and not t.startswith("on ")}
    x95 = None
    if index:
        g = np.zeros(len(index))
        for t, sh in shares.items():
            if t in index:
                g[index[t]] = sh
        sd, corr = np.array(rec["sd_log"]), np.array(rec["correlation"])
        x95 = float(math.exp(1.96 * math.sqrt(max(float((g * sd) @ corr @ (g * sd)), 0.0))))
    terms = []
    for t, sh in sorted(shares.items(), key=lambda kv: -kv[1]):
        if sh < TERM_SHARE:
            continue
        own = rec["x95"][index[t]] if t in index else None
        why = (NO_FIT if not fit else
               "kept at its prior: not identified by the measurements" if t in weak else
               "the fit record has no interval for it" if own is None else
               f"95 % interval x{1 / own:.2f} to x{own:.2f} of it" if x95 is not None and x95 > PINNED_X95 and
               own > PINNED_X95 else "")
        terms.append({"term": t, "ms": e.terms_s[t] * 1e3, "share": sh, "x95": own, "pinned": not why, "why": why})
    return {"x95": x95, "terms": terms}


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
                variant: str | None = None, cost_fn=graph_cost) -> dict[str, tuple]:
    """graph -> (GraphCost, file) for every graph of a bundle at `precision` (from `variant`
    when given). frames binds the classifier's dynamic axis (bundles whose T is not static);
    default: the T of its conformance vectors. cost_fn(graph, name, bindings=, feeds=): the costing (default the
    graph as stored; host.ort_cost: as ONNX Runtime runs it here)."""
    manifest = load_manifest(bundle)
    out = {}
    for g in GRAPHS:
        path = graph_file(bundle, manifest, g, precision, variant)
        feeds = conformance_feeds(bundle, manifest, g)
        bindings = {}
        static_t = fmt.classifier_frames(manifest)
        if g == "classifier" and static_t is not None:
            if frames not in (None, static_t):
                raise BundleError(f"{bundle}: --frames {frames}: the classifier takes windows of {static_t} frames")
        elif g == "classifier":
            t = frames or (feeds["window"].shape[1] if "window" in feeds else None)
            if t is None:
                raise BundleError(f"{bundle}: classifier window length unknown: pass --frames")
            bindings = {"frames": int(t)}
            if "window" in feeds and feeds["window"].shape[1] != t:
                feeds = {}
        out[g] = (cost_fn(path, g, bindings=bindings, feeds=feeds), str(Path(path).relative_to(bundle)))
    return out


def verdict(name: str, value: float, budget: float, unit: str, higher_is_better: bool = False,
            band: tuple[float, float] | None = None, band_source: str = "") -> dict:
    """PASS / FAIL / MARGINAL with headroom in % of the budget (positive = room left).

    band: (lowest, highest) value the estimate's error band allows (default: the value
    itself). PASS when the whole band meets the budget, FAIL when none of it does,
    MARGINAL when the budget lies inside the band."""
    headroom = (value - budget) / budget * 100 if higher_is_better else (budget - value) / budget * 100
    lo, hi = band if band is not None else (value, value)
    if higher_is_better:
        status = "PASS" if lo >= budget else "FAIL" if hi < budget else "MARGINAL"
    else:
        status = "PASS" if hi <= budget else "FAIL" if lo > budget else "MARGINAL"
    return {"metric": name, "value": value, "budget": budget, "unit": unit, "status": status,
            "headroom_pct": headroom, "band": [lo, hi], "band_source": band_source}


def mark_unknown(report: dict, why: str, metrics=("latency", "fps", "power")) -> dict:
    """Set the time-based verdicts of `report` to UNKNOWN: its profile does not describe the
    machine (`why`), so neither the estimate nor its band can be relied on. Memory, counted
    from the graphs, keeps its verdict."""
    for v in report["verdicts"]:
        if v["metric"] in metrics:
            v["status"] = "UNKNOWN"
            v["band_source"] = f"unknown: {why}"
    report.setdefault("warnings", []).append(f"latency, FPS and power verdicts UNKNOWN: {why}")
    return report


PLAIN = "model"  # the graph name of a plain ONNX file


def cost_model(path: str | Path, precision: str | None = None, dims: dict | None = None,
               cost_fn=graph_cost) -> dict[str, tuple]:
    """{"model": (GraphCost, file)} of any ONNX graph. dims binds symbolic input dims;
    precision: the precision to cost an fp32 graph at (what a device compiler makes of it:
    fp16, or int8 as w8a8); a graph already at fp16 / int8 is costed as it is. cost_fn: as
    for cost_bundle.
    Errors (GraphCostError) name the file."""
    import onnx

    from .costs import GraphCostError, _symbolic_dims, as_precision, bind_dims

    path = Path(path)
    if not path.exists():
        raise GraphCostError(f"{path}: no such file")
    try:
        model = onnx.load(str(path))
    except Exception as err:  # noqa: BLE001  (protobuf DecodeError and friends: not an ONNX file)
        raise GraphCostError(f"{path}: not an ONNX model ({type(err).__name__}: {str(err).splitlines()[0][:80]})") \
            from None
    if not model.graph.node:
        raise GraphCostError(f"{path}: not an ONNX model (no graph nodes)")
    unbound = sorted(_symbolic_dims(bind_dims(model, dims or {})))
    if unbound:
        raise GraphCostError(f"{path}: input dims {', '.join(unbound)} are symbolic: bind them with --dims "
                             + ",".join(f"{d}=N" for d in unbound))
    try:
        cost = cost_fn(model, path.stem, bindings=dims or {})
    except GraphCostError as err:
        raise GraphCostError(f"{path}: {err}") from None
    if precision and precision != cost.precision and cost.precision == "fp32":
        cost = as_precision(cost, precision)
    return {PLAIN: (cost, path.name)}


def widest_band(profile: DeviceProfile, units) -> tuple:
    """(low, high, provenance, source) of the widest latency band among `units`."""
    bands = [profile.band(u) for u in units]
    lo = min(bands, key=lambda b: b.low.value)
    hi = max(bands, key=lambda b: b.high.value)
    return lo.low.value, hi.high.value, hi.high.provenance, hi.high.source


def profile_pipeline(costs: dict[str, tuple], profile: DeviceProfile, *, unit: str | None = None,
                     precision: str = "fp32", duty_cycle: tuple[float, float] = (1.0, 1.0),
                     classifier_stride: int = 8, overrides: dict | None = None) -> dict:
    """The full report: per-graph estimates, pipeline figures and the four verdicts, each
    with the error band of the profile (latency and FPS: the unit's measured band; power:
    the profile's power band; memory: none, it is counted).

    A bundle's graphs run as the runtime schedules them (see the module doc); any other set
    of graphs (a plain ONNX file: {"model": ...}) runs once per frame, all on the pose path.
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
    bundle_like = set(GRAPHS) <= set(est)
    if bundle_like:
        weights = {"backbone": kf, "refiner": rf, "classifier": 1.0 / classifier_stride}
        pose = ("backbone", "refiner")
    else:
        weights = {g: 1.0 for g in est}
        pose = tuple(est)
    sustained = profile.fact("sustained_thermal_factor")
    frame_s = sum(est[g].latency_s * w for g, w in weights.items())
    energy = sum(est[g].energy_j * w for g, w in weights.items())
    latency_ms = sum(est[g].latency_s for g in pose) / sustained * 1e3
    fps = sustained / frame_s if frame_s > 0 else float("inf")
    power = energy * budgets["target_pose_rate_hz"]
    ram_mb = (sum(e.weight_bytes for e in est.values()) + max(e.peak_activation_bytes for e in est.values())) / 2**20
    lo, hi, prov, src = widest_band(profile, sorted({e.unit for e in est.values()}))
    band_src = f"{prov}: {src}"
    # A unit that overlaps independent branches was fitted on CNNs with a few short ones; a
    # graph of many long ones may overlap less: the band reaches up to no overlap at all.
    serial = {"latency": sum(est[g].serial_latency_s for g in pose) / sustained * 1e3 / latency_ms if latency_ms else 1.0,
              "fps": sum(est[g].serial_latency_s * w for g, w in weights.items()) / frame_s if frame_s else 1.0}
    highs = {k: max(hi, r) for k, r in serial.items()}
    srcs = {k: band_src + (f"; up to x{r:.2f} if none of the graphs' independent branches overlap (the unit's "
                           f"schedule is critical_path)" if r > hi else "") for k, r in serial.items()}
    pb = profile.power_band()
    power_src = f"{pb.high.provenance}: {pb.high.source}"
    verdicts = [verdict("latency", latency_ms, budgets["latency_budget_ms"], "ms",
                        band=(latency_ms * lo, latency_ms * highs["latency"]), band_source=srcs["latency"]),
                verdict("fps", fps, budgets["target_pose_rate_hz"], "Hz", higher_is_better=True,
                        band=(fps / highs["fps"], fps / lo), band_source=srcs["fps"]),
                verdict("power", power, budgets["power_budget_w"], "W", band=(power * pb.low.value, power * pb.high.value),
                        band_source=power_src),
                verdict("memory", ram_mb, budgets["ram_for_model_mb"], "MiB", band_source="counted from the graphs")]
    return {
        "device": profile.name, "display_name": profile.display_name, "precision": precision,
        "duty_cycle": {"keyframe": kf, "refine": rf}, "classifier_stride": classifier_stride,
        "sustained_thermal_factor": sustained,
        # the runtime each unit's numbers describe (`--runtime` picks among a unit's runtimes)
        "runtimes": {u: profile.units[u].runtime for u in sorted({e.unit for e in est.values()})},
        "latency_band": {"low": lo, "high": hi, "provenance": prov, "source": src, "no_overlap": serial},
        "power_band": {"low": pb.low.value, "high": pb.high.value, "provenance": pb.high.provenance,
                       "source": pb.high.source},
        "power_reference": profile.power_reference or {},
        "graphs": {g: {"file": e.file, "unit": e.unit, "precision": e.precision, "latency_ms": e.latency_s * 1e3,
                       "serial_latency_ms": e.serial_latency_s * 1e3,
                       "energy_mj": e.energy_j * 1e3, "gflops": e.flops / 1e9, "gmacs": e.macs / 1e9,
                       "mbytes_moved": e.bytes / 1e6, "weights_mib": e.weight_bytes / 2**20,
                       "peak_activation_mib": e.peak_activation_bytes / 2**20,
                       "latency_ms_by_class": {k: v * 1e3 for k, v in e.by_class_s.items()},
                       "latency_ms_by_op": {k: v * 1e3 for k, v in sorted(e.by_op_s.items(), key=lambda kv: -kv[1])},
                       "nodes_bound": e.bound, "partitions": e.partitions, "cpu_nodes": e.cpu_nodes,
                       "fit_uncertainty": term_uncertainty(e, profile.units[e.unit])}
                   for g, e in est.items()},
        "pipeline": {"time_per_frame_ms": frame_s * 1e3, "latency_ms": latency_ms, "fps": fps,
                     "energy_per_frame_mj": energy * 1e3, "power_w": power, "ram_mib": ram_mb},
        "verdicts": verdicts,
    }


def format_report(report: dict) -> str:
    if report["duty_cycle"] and set(GRAPHS) <= set(report["graphs"]):
        how = (f"duty cycle keyframe {report['duty_cycle']['keyframe']:.2f} / refine "
               f"{report['duty_cycle']['refine']:.2f}, classifier every {report['classifier_stride']} frames")
    else:
        how = "every graph once per frame"
    runtimes = ", ".join(f"{u} {r or 'unnamed'}" for u, r in (report.get("runtimes") or {}).items())
    lines = [f"{report['display_name']} ({report['device']}), precision {report['precision']}, {how}, sustained factor "
             f"{report['sustained_thermal_factor']:.2f}" + (f"; runtime: {runtimes}" if runtimes else ""), "",
             f"{'graph':<11}{'unit':<7}{'prec':<6}{'GFLOPs':>9}{'MB moved':>10}{'lat ms':>9}{'mJ':>8}{'weights MiB':>12}"
             f"{'peak act MiB':>13}"]
    for g, e in report["graphs"].items():
        lines.append(f"{g:<11}{e['unit']:<7}{e['precision']:<6}{e['gflops']:>9.3f}{e['mbytes_moved']:>10.1f}"
                     f"{e['latency_ms']:>9.3f}{e['energy_mj']:>8.3f}{e['weights_mib']:>12.2f}"
                     f"{e['peak_activation_mib']:>13.2f}")
    p = report["pipeline"]
    lb, pb = report["latency_band"], report["power_band"]
    lines += ["", f"pipeline: {p['time_per_frame_ms']:.3f} ms compute per frame, {p['energy_per_frame_mj']:.3f} mJ "
                  f"per frame", "",
              f"{'budget':<9}{'estimate':>12}  {'band':<21}{'budget':>10}{'unit':>6}{'headroom':>11}  verdict"]
    for v in report["verdicts"]:
        band = f"{v['band'][0]:.3g}-{v['band'][1]:.3g}" if v["band"][0] != v["band"][1] else "exact (counted)"
        lines.append(f"{v['metric']:<9}{v['value']:>12.3f}  {band:<21}{v['budget']:>10.3f}{v['unit']:>6}"
                     f"{v['headroom_pct']:>+10.1f}%  {v['status']}")
    for g, e in report["graphs"].items():
        if e.get("cpu_nodes"):
            lines.append(f"partitions: {g} runs in {e['partitions']} partition(s) on {e['unit']}; on the CPU: "
                         + ", ".join(f"{op} x{k}" for op, k in sorted(e["cpu_nodes"].items())))
    unfitted = sorted({e["unit"] for e in report["graphs"].values()
                       if any(t["why"] == NO_FIT for t in (e.get("fit_uncertainty") or {}).get("terms", []))})
    if unfitted:
        lines.append(f"uncertain: {', '.join(unfitted)}: no fit record, so no term of its predictions is pinned down "
                     "by measurements (the latency band says how far off it may be)")
    for g, e in report["graphs"].items():
        u = e.get("fit_uncertainty") or {}
        if u.get("x95"):
            lines.append(f"fit: {g} on {e['unit']} within x{1 / u['x95']:.2f}-x{u['x95']:.2f} of the prediction "
                         f"(95 %, from the fitted terms' covariance; the latency band adds the held-out error)")
        for t in u.get("terms", []):
            if not t["pinned"] and t["why"] != NO_FIT:
                lines.append(f"uncertain: {g}: the term '{t['term']}' carries {t['share']:.0%} of its time "
                             f"({t['ms']:.3f} ms) and the measurements do not pin it down ({t['why']})")
    lines += [f"warning: {w}" for w in report.get("warnings", [])]
    lines += ["", f"latency band x{lb['low']:.2f}-x{lb['high']:.2f} ({lb['provenance']}): {lb['source']}"]
    worst = max((lb.get("no_overlap") or {"": 1.0}).values())
    if worst > lb["high"]:
        lines.append(f"branches: the unit overlaps independent branches (schedule critical_path); with none "
                     f"overlapping the pose path takes x{lb['no_overlap']['latency']:.2f} and a frame "
                     f"x{lb['no_overlap']['fps']:.2f}, and the latency and FPS bands reach that far")
    lines += [f"power band x{pb['low']:.2f}-x{pb['high']:.2f} ({pb['provenance']}): {pb['source']}"]
    ref = report.get("power_reference") or {}
    if ref.get("summary"):
        lines.append(f"power: {ref['summary']}")
    return "\n".join(lines)
