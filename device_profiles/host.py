"""The `host` profile from measurement: micro-benchmarks for peaks and bandwidth, per-node
ONNX Runtime profiles of bundle graphs for the efficiency factors, and the report of
predicted against measured latency.

All measurements: ONNX Runtime CPU, intra_op_num_threads=1 (unless named), all graph
optimisations on, medians over repeated runs after warm-up runs.
"""
from __future__ import annotations

import copy
import json
import math
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import yaml
from onnx import TensorProto, helper

from bundle import make_session
from common.atomic import atomic_write_text
from common.machine import cpu_model

from .costs import DATA_OPS, OP_CLASSES, REDUCTION_OPS, GraphCost
from .profiler import conformance_feeds, cost_bundle, estimate_graph, load_manifest
from .schema import PROFILE_DIR, load_profile

MEASURED_PRECISIONS = ("fp32", "int8")
INTEGER_KERNELS = {"QLinearConv", "QLinearMatMul", "MatMulInteger", "ConvInteger", "DynamicQuantizeMatMul",
                   "MatMulIntegerToFloat", "QuantizeLinear", "DequantizeLinear", "DynamicQuantizeLinear",
                   "QLinearAdd", "QLinearMul", "QLinearSigmoid", "QLinearConcat", "QLinearAveragePool",
                   "QLinearGlobalAveragePool", "QLinearLeakyRelu"}
KERNEL_CLASS = {"ReorderInput": "conv", "ReorderOutput": "conv", "FusedConv": "conv", "QLinearConv": "conv",
                "FusedMatMul": "matmul", "Gemm": "matmul", "FusedGemm": "matmul", "MatMulIntegerToFloat": "matmul",
                "DynamicQuantizeMatMul": "matmul", "QLinearMatMul": "matmul", "MatMulInteger": "matmul",
                "MatMul": "matmul", "Conv": "conv", "GridSample": "grid_sample", "SkipLayerNormalization": "reduction",
                "NhwcMaxPool": "reduction", "QLinearAveragePool": "reduction", "QLinearGlobalAveragePool": "reduction"}


def session(model, threads: int = 1, profile_prefix: str | None = None) -> ort.InferenceSession:
    src = model.SerializeToString() if isinstance(model, onnx.ModelProto) else model
    return make_session(src, threads, profile_prefix=profile_prefix)


def median_run_s(sess, feeds, runs: int, warmup: int = 2, min_seconds: float = 0.0) -> float:
    """Median seconds of one `sess.run` over at least `runs` runs and `min_seconds` of
    running (a sub-millisecond graph timed over a few milliseconds measures whatever the
    machine did in them), after `warmup` runs."""
    for _ in range(warmup):
        sess.run(None, feeds)
    times = []
    start = time.perf_counter()
    while len(times) < runs or time.perf_counter() - start < min_seconds:
        t = time.perf_counter()
        sess.run(None, feeds)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def _model(nodes, inputs, outputs, inits=()):
    g = helper.make_graph(nodes, "bench", inputs, outputs, list(inits))
    return helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])


def measure_matmul_ops_s(n: int = 768, precision: str = "fp32", threads: int = 1, runs: int = 7) -> float:
    """Achieved ops/s (2 per MAC) of an n x n x n MatMul (fp32) or MatMulInteger (u8 x s8)."""
    rng = np.random.default_rng(0)
    if precision == "fp32":
        b = helper.make_tensor("B", TensorProto.FLOAT, (n, n), rng.standard_normal((n, n)).astype(np.float32).ravel())
        m = _model([helper.make_node("MatMul", ["A", "B"], ["Y"])],
                   [helper.make_tensor_value_info("A", TensorProto.FLOAT, (n, n))],
                   [helper.make_tensor_value_info("Y", TensorProto.FLOAT, (n, n))], [b])
        feeds = {"A": rng.standard_normal((n, n)).astype(np.float32)}
    elif precision == "int8":
        b = helper.make_tensor("B", TensorProto.INT8, (n, n), rng.integers(-127, 127, (n, n)).astype(np.int8).ravel())
        m = _model([helper.make_node("MatMulInteger", ["A", "B"], ["Y"])],
                   [helper.make_tensor_value_info("A", TensorProto.UINT8, (n, n))],
                   [helper.make_tensor_value_info("Y", TensorProto.INT32, (n, n))], [b])
        feeds = {"A": rng.integers(0, 255, (n, n)).astype(np.uint8)}
    else:
        raise ValueError(f"no host micro-benchmark for {precision}")
    return 2 * n ** 3 / median_run_s(session(m, threads), feeds, runs)


def measure_bandwidth_b_s(mib: int = 64, runs: int = 7) -> float:
    """Achieved DRAM bytes/s of a large fp32 Add (two reads and one write per element)."""
    n = mib * 2 ** 20 // 4
    m = _model([helper.make_node("Add", ["A", "B"], ["Y"])],
               [helper.make_tensor_value_info(k, TensorProto.FLOAT, (n,)) for k in "AB"],
               [helper.make_tensor_value_info("Y", TensorProto.FLOAT, (n,))])
    rng = np.random.default_rng(0)
    feeds = {k: rng.standard_normal(n).astype(np.float32) for k in "AB"}
    return 3 * n * 4 / median_run_s(session(m), feeds, runs)


def measure_dispatch_us(chain: int = 400, runs: int = 15) -> tuple[float, float]:
    """(per-node us, per-call us): a chain of Adds on 4-element tensors against one Add."""
    nodes = [helper.make_node("Add", [f"t{k}", "X"], [f"t{k + 1}"]) for k in range(chain)]
    m = _model(nodes, [helper.make_tensor_value_info("t0", TensorProto.FLOAT, (4,)),
                       helper.make_tensor_value_info("X", TensorProto.FLOAT, (4,))],
               [helper.make_tensor_value_info(f"t{chain}", TensorProto.FLOAT, (4,))])
    one = _model([helper.make_node("Add", ["t0", "X"], ["t1"])],
                 [helper.make_tensor_value_info(k, TensorProto.FLOAT, (4,)) for k in ("t0", "X")],
                 [helper.make_tensor_value_info("t1", TensorProto.FLOAT, (4,))])
    feeds = {"t0": np.zeros(4, np.float32), "X": np.ones(4, np.float32)}
    t_chain = median_run_s(session(m), feeds, runs)
    t_one = median_run_s(session(one), feeds, runs)
    return (t_chain - t_one) / (chain - 1) * 1e6, t_one * 1e6


def _kernel_class(op_name: str) -> str:
    if op_name in KERNEL_CLASS:
        return KERNEL_CLASS[op_name]
    if op_name in REDUCTION_OPS:
        return "reduction"
    if op_name in DATA_OPS or op_name in ("Squeeze", "Unsqueeze"):
        return "data_movement"
    return "elementwise"


def profile_graph(path: str | Path, feeds: dict, cost: GraphCost, runs: int, warmup: int = 3) -> dict:
    """Measured times of one graph (us): wall median (no profiling), kernel-sum median, and
    per (precision, class) kernel medians from ONNX Runtime's profiling trace (node events'
    `dur`). Profiling adds a fixed cost to every kernel event (about 4 us here, against
    sub-us kernels on small tensors), so each event is charged its share of the excess
    (kernel sum - wall) / kernels: the corrected per-key times sum to the wall time."""
    path = Path(path)
    wall = median_run_s(session(path), feeds, runs, warmup, MIN_SECONDS) * 1e6
    with tempfile.TemporaryDirectory() as tmp:
        sess = session(path, profile_prefix=os.path.join(tmp, "p"))
        for _ in range(warmup + runs):
            sess.run(None, feeds)
        trace = json.loads(Path(sess.end_profiling()).read_text())
    by_name = {n.name: n for n in cost.nodes}
    by_output = {}
    model = onnx.load(str(path), load_external_data=False)
    for node, nc in zip(model.graph.node, cost.nodes):
        for o in node.output:
            by_output[o] = nc
    run_spans = [(e["ts"], e["ts"] + e["dur"]) for e in trace if e.get("name") == "model_run"][-runs:]
    per_run = [dict() for _ in run_spans]
    counts = [dict() for _ in run_spans]
    totals = [0.0 for _ in run_spans]
    for e in trace:
        if e.get("cat") != "Node" or not e.get("name", "").endswith("_kernel_time"):
            continue
        k = next((i for i, (a, b) in enumerate(run_spans) if a <= e["ts"] <= b), None)
        if k is None:
            continue
        name, op = e["name"][: -len("_kernel_time")], e["args"].get("op_name", "")
        node = by_name.get(name) or by_output.get(name.removesuffix("_nchwc"))
        if node is not None:
            key = (node.precision if node.precision in MEASURED_PRECISIONS else "fp32", node.op_class)
        else:
            key = ("int8" if op in INTEGER_KERNELS else "fp32", _kernel_class(op))
        per_run[k][key] = per_run[k].get(key, 0.0) + e["dur"]
        counts[k][key] = counts[k].get(key, 0) + 1
        totals[k] += e["dur"]
    keys = {key for r in per_run for key in r}
    kernel_us = statistics.median(totals)
    kernels = {key: statistics.median([c.get(key, 0) for c in counts]) for key in keys}
    excess = max(kernel_us - wall, 0.0) / max(sum(kernels.values()), 1)
    by_key = {key: max(statistics.median([r.get(key, 0.0) for r in per_run]) - excess * kernels[key], 0.0)
              for key in keys}
    raw = {key: statistics.median([r.get(key, 0.0) for r in per_run]) for key in keys}
    return {"wall_us": wall, "kernel_us": kernel_us, "profiler_excess_us_per_kernel": excess,
            "kernels": int(sum(kernels.values())), "by_key_us": by_key, "raw_by_key_us": raw, "kernels_by_key": kernels}


def ideal_terms(cost: GraphCost, peaks: dict, bandwidth_b_s: float) -> tuple[dict, dict]:
    """Per (precision, class): summed roofline time at efficiency 1 (s) and dispatched nodes."""
    ideal, count = {}, {}
    for n in cost.nodes:
        if not n.runtime:
            continue
        p = n.precision if n.precision in peaks else "fp32"
        key = (p, n.op_class)
        ideal[key] = ideal.get(key, 0.0) + max(n.flops / peaks[p], n.bytes / bandwidth_b_s)
        count[key] = count.get(key, 0) + (0 if n.fused else 1)
    return ideal, count


def fit_efficiency(samples: list[dict], graph_weight: float = 3.0, min_kernel_us: float = 50.0) -> tuple[dict, float]:
    """Least squares for t = sum_k a_k ideal_k + o nodes; returns ({key: 1/a_k}, o in us).

    Rows, each relative to its measurement: every graph's wall time (weight graph_weight),
    and each (graph, key) cell whose profiled kernels average at least min_kernel_us (where
    the profiler's own few us per event do not matter) from graphs whose profiled sum stays
    within 1.5 x the wall time (a trace taken while the CPU was contended is not used).
    Unknowns that come out negative are dropped and the rest refitted; a_k >= 0.1.

    samples: [{"ideal": {key: s}, "count": {key: n}, "wall_us": us, optional "measured":
    {key: us}, "kernels_by_key": {key: n}, "kernel_us": us}]"""
    keys = sorted({k for s in samples for k in s["ideal"] if s["ideal"][k] > 0})
    rows, rhs = [], []
    for s in samples:
        measured, kernels = s.get("measured", {}), s.get("kernels_by_key", {})
        consistent = s.get("kernel_us", s["wall_us"]) <= 1.5 * s["wall_us"]
        for k, m in measured.items():
            if not consistent or k not in keys or m < min_kernel_us * max(kernels.get(k, 1), 1):
                continue
            scale = 1.0 / m
            rows.append([s["ideal"].get(j, 0.0) * 1e6 * scale if j == k else 0.0 for j in keys] +
                        [s["count"].get(k, 0) * scale])
            rhs.append(1.0)
        scale = graph_weight / s["wall_us"]
        rows.append([s["ideal"].get(j, 0.0) * 1e6 * scale for j in keys] + [sum(s["count"].values()) * scale])
        rhs.append(graph_weight)
    A, b = np.array(rows), np.array(rhs)
    active = list(range(A.shape[1]))
    while True:  # non-negative least squares by dropping negative unknowns
        x = np.zeros(A.shape[1])
        x[active] = np.linalg.lstsq(A[:, active], b, rcond=None)[0]
        neg = [i for i in active if x[i] < 0]
        if not neg:
            break
        active = [i for i in active if i not in neg]
    a = np.maximum(x[:-1], 0.1)  # efficiency at most 10 x the roofline (cache-resident data)
    return {k: float(1.0 / a[i]) for i, k in enumerate(keys)}, float(x[-1])


def load_average() -> str:
    try:
        return " ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        return "n/a"


MIN_SECONDS = 0.25  # the least time each graph is run for per measurement


def runs_for(cost: GraphCost) -> int:
    """Enough repeats for a stable median without minutes of profiling on the big graphs."""
    flops = cost.total("flops")
    return 5 if flops > 5e9 else 10 if flops > 5e8 else 20


def bundle_graphs(bundles: list[str | Path], precisions=MEASURED_PRECISIONS, log=print):
    """Every graph of every bundle at every precision present: yields dicts with bundle,
    graph, precision, file (relative), cost and feeds (the first FP32 conformance inputs)."""
    for b in bundles:
        manifest = load_manifest(b)
        for p in precisions:
            if p not in manifest["variants"]:
                log(f"{b}: no {p} variant, skipped")
                continue
            for g, (cost, rel) in cost_bundle(b, p).items():
                yield {"bundle": str(b), "graph": g, "precision": p, "file": rel, "cost": cost,
                       "feeds": conformance_feeds(b, manifest, g)}


def measure_bundles(bundles: list[str | Path], precisions=MEASURED_PRECISIONS, peaks=None, bandwidth=None,
                    log=print) -> list[dict]:
    """Costs and measurements of every graph of every bundle at every precision present."""
    out = []
    for item in bundle_graphs(bundles, precisions, log):
        b, g, p, cost = item["bundle"], item["graph"], item["precision"], item["cost"]
        m = profile_graph(Path(b) / item["file"], item.pop("feeds"), cost, runs_for(cost))
        s = {**item, **m}
        if peaks is not None:
            s["ideal"], s["count"] = ideal_terms(cost, peaks, bandwidth)
            s["measured"] = m["raw_by_key_us"]
        log(f"  {b} {p:<5} {g:<10} wall {m['wall_us'] / 1e3:9.3f} ms  profiled kernels {m['kernel_us'] / 1e3:9.3f} ms "
            f"({m['kernels']} kernels, {m['profiler_excess_us_per_kernel']:.2f} us/kernel profiling excess)")
        out.append(s)
    return out


def _fact(v, prov, src):
    return {"value": float(v), "provenance": prov, "source": src}


def calibrate_host(bundles: list[str | Path], out: str | Path | None = None, log=print) -> dict:
    """Measure, fit and write the host profile (atomically); returns the profile mapping."""
    out = Path(out or PROFILE_DIR / "host.yaml")
    cpu, load0 = cpu_model(), load_average()
    log(f"host: {cpu}, load average {load0}")
    peaks = {p: measure_matmul_ops_s(precision=p) for p in MEASURED_PRECISIONS}
    peaks2 = {p: measure_matmul_ops_s(precision=p, threads=2) for p in MEASURED_PRECISIONS}
    bandwidth = measure_bandwidth_b_s()
    dispatch_micro, call = measure_dispatch_us()
    log(f"peaks 1 thread: fp32 {peaks['fp32'] / 1e9:.1f} GFLOP/s, int8 {peaks['int8'] / 1e9:.1f} GOP/s; 2 threads: "
        f"fp32 {peaks2['fp32'] / 1e9:.1f}, int8 {peaks2['int8'] / 1e9:.1f}; bandwidth {bandwidth / 1e9:.1f} GB/s; "
        f"dispatch (Add chain) {dispatch_micro:.2f} us/node, one-node call {call:.1f} us")
    samples = measure_bundles(bundles, peaks=peaks, bandwidth=bandwidth, log=log)
    eff, dispatch = fit_efficiency(samples)
    load1 = load_average()
    when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    how = (f"ONNX Runtime {ort.__version__} CPU, 1 thread, {when}, load average {load0} -> {load1}")
    fitted_on = ", ".join(sorted({Path(s['bundle']).name + '/' + s['precision'] for s in samples}))

    def eff_table(p):
        table = {}
        for c in OP_CLASSES:
            if (p, c) in eff:
                table[c] = _fact(round(eff[(p, c)], 4), "measured",
                                 f"fitted to per-node ORT profiles of {fitted_on} ({how})")
            elif p == "fp32":
                table[c] = _fact(0.5, "estimate", "no node of this class in the fitted graphs")
        return table

    cpu_unit = {
        "peak_ops_per_s": {p: _fact(peaks[p], "measured", f"{'MatMul fp32' if p == 'fp32' else 'MatMulInteger u8 x s8'} "
                                                          f"768^3, median of 7 ({how})") for p in MEASURED_PRECISIONS},
        "efficiency": eff_table("fp32"),
        "precision_efficiency": {"int8": eff_table("int8")},
        "dispatch_overhead_us": _fact(round(dispatch, 3), "measured",
                                      f"fitted with the efficiencies; a chain of 400 tiny Adds gave {dispatch_micro:.2f} "
                                      f"us per node ({how})"),
        "inference_overhead_us": _fact(round(call, 2), "measured", f"session.run of a one-Add graph, median of 15 ({how})"),
    }
    cpu2 = dict(copy.deepcopy(cpu_unit), peak_ops_per_s={p: _fact(peaks2[p], "measured", f"same micro-benchmark on 2 threads ({how})")
                                          for p in MEASURED_PRECISIONS})
    node = 10
    s = node / 45.0
    data = {
        "name": "host", "display_name": f"development host ({cpu}, ONNX Runtime CPU)", "kind": "host",
        "host": {"cpu_model": cpu},
        "process_node_nm": _fact(node, "estimate", "Intel 7 (10 nm class) assumed for this Xeon"),
        "compute_units": {"cpu": cpu_unit, "cpu_2t": cpu2},
        "default_unit": {"fp32": "cpu", "int8": "cpu"},
        "memory_bandwidth_gb_s": _fact(round(bandwidth / 1e9, 3), "measured", f"64 MiB fp32 Add, 3 x 4 B per element ({how})"),
        "ram_for_model_mb": _fact(1024, "estimate", "what a tracking service may take on a workstation"),
        "power_budget_w": _fact(15.0, "estimate", "one server core's share of the package power"),
        "target_pose_rate_hz": _fact(30, "estimate", "the dataset's 30 Hz label rate"),
        "latency_budget_ms": _fact(33.3, "estimate", "one frame at 30 Hz"),
        "sustained_thermal_factor": _fact(1.0, "estimate", "server cooling: no throttling assumed"),
        "energy": {"scaling": f"Horowitz ISSCC 2014 45 nm figures x node / 45 = x {s:.3f} at {node} nm (estimate)",
                   "per_op_pj": {"fp32": _fact(2.3 * s, "estimate", f"Horowitz 45 nm fp32 2.3 pJ/op x {s:.3f}"),
                                 "fp16": _fact(0.75 * s, "estimate", f"Horowitz 45 nm fp16 0.75 pJ/op x {s:.3f}"),
                                 "int8": _fact(0.115 * s, "estimate", f"Horowitz 45 nm int8 0.115 pJ/op x {s:.3f}")},
                   "per_byte_pj": _fact(243.75 * s, "estimate", f"Horowitz 45 nm DRAM 244 pJ/B x {s:.3f}")},
    }
    from .schema import parse_profile
    parse_profile(data, str(out))  # never write a profile that would not load
    atomic_write_text(out, "# The development host, from `python -m device_profiles calibrate-host` (measured).\n"
                      + yaml.safe_dump(data, sort_keys=False, width=120))
    log(f"wrote {out}: dispatch {dispatch:.2f} us/node, call {call:.1f} us, efficiencies " +
        ", ".join(f"{p}/{c} {v:.3f}" for (p, c), v in sorted(eff.items())))
    return data


def predict_us(cost: GraphCost, profile, unit: str = "cpu") -> float:
    """The profiler's roofline latency (us) of one call of `cost` on `unit`."""
    return estimate_graph(cost, profile, unit).latency_s * 1e6


def host_report(bundles: list[str | Path], profile: str | Path = "host", rounds: int = 3, log=print) -> list[dict]:
    """Fresh wall times of every graph against the host profile's prediction.

    Each graph is timed in `rounds` rounds, the graphs interleaved within a round, so that
    a slow spell of a shared machine lands on every graph rather than on one: measured is
    the median over rounds, spread the (max - min) / median of the round medians."""
    prof = load_profile(profile)
    load0 = load_average()
    items = [{**it, "session": session(Path(it["bundle"]) / it["file"]), "walls": []}
             for it in bundle_graphs(bundles, log=lambda *_: None)]
    for _ in range(rounds):
        for it in items:
            it["walls"].append(median_run_s(it["session"], it["feeds"], runs_for(it["cost"]), 3, MIN_SECONDS) * 1e6)
    rows = []
    for it in items:
        pred, wall = predict_us(it["cost"], prof), statistics.median(it["walls"])
        rows.append({"bundle": it["bundle"], "graph": it["graph"], "precision": it["precision"],
                     "predicted_ms": pred / 1e3, "measured_ms": wall / 1e3,
                     "measured_rounds_ms": [w / 1e3 for w in it["walls"]],
                     "spread_pct": (max(it["walls"]) - min(it["walls"])) / wall * 100,
                     "error_pct": (pred - wall) / wall * 100})
    load1 = load_average()
    log(f"host: {cpu_model()}, ONNX Runtime {ort.__version__}, 1 thread, load average {load0} -> {load1}; "
        f"profile {prof.name}; measured: median of {rounds} interleaved rounds")
    log(f"{'bundle':<28}{'prec':<6}{'graph':<11}{'predicted ms':>13}{'measured ms':>13}{'spread':>8}{'error':>9}")
    for r in rows:
        log(f"{Path(r['bundle']).name:<28}{r['precision']:<6}{r['graph']:<11}{r['predicted_ms']:>13.3f}"
            f"{r['measured_ms']:>13.3f}{r['spread_pct']:>7.0f}%{r['error_pct']:>+8.1f}%")
    within = sum(abs(r["error_pct"]) <= 15 for r in rows)
    log(f"{within} of {len(rows)} graphs within 15 %, {sum(abs(r['error_pct']) <= 10 for r in rows)} within 10 %; "
        f"median spread between rounds {statistics.median(r['spread_pct'] for r in rows):.0f} %")
    return rows


def write_host_band(rows: list[dict], profile_path: str | Path | None = None) -> dict:
    """Record the host-report's measured / predicted range as the `cpu` unit's latency band
    (provenance measured), so that host verdicts carry the error seen on this machine. A
    band measured before is widened, not replaced: the same graph runs up to 2x slower in
    a busy spell of a shared host, and the band is meant to cover every spell seen."""
    path = Path(profile_path or PROFILE_DIR / "host.yaml")
    text = path.read_text()
    data = yaml.safe_load(text)
    ratios = [r["measured_ms"] / r["predicted_ms"] for r in rows]
    names = sorted({Path(r["bundle"]).name for r in rows})
    how = (f"measured / predicted latency of {len(rows)} graphs ({', '.join(names)}) by `host-report`, "
           f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {cpu_model()}, load average {load_average()}")
    old = data["compute_units"]["cpu"].get("latency_error_band") or {}
    low, high = min(ratios), max(ratios)
    band = {}
    for key, value, wider in (("low", low, min), ("high", high, max)):
        prev = old.get(key)
        if prev and prev.get("provenance") == "measured" and wider(prev["value"], value) == prev["value"]:
            band[key] = prev
        else:
            band[key] = _fact(round(value, 3), "measured", how)
    data["compute_units"]["cpu"]["latency_error_band"] = band
    from .schema import parse_profile
    parse_profile(data, str(path))
    atomic_write_text(path, text.splitlines()[0] + "\n" + yaml.safe_dump(data, sort_keys=False, width=120))
    return data


# --- `profile --device host`: does the host profile describe this machine? ----------------------
HOST_TOLERANCE = 0.25   # a measured peak more than 25 % off the profile's: the profile describes another machine


def probe_host(seconds_budget: float = 3.0) -> dict:
    """A few-second probe of this CPU: model name, 1-thread fp32 and int8 MatMul peaks, fp32
    Add bandwidth, load average before and after."""
    t0 = time.perf_counter()
    load0 = load_average()
    fp32 = measure_matmul_ops_s(512, "fp32", runs=5)
    int8 = measure_matmul_ops_s(512, "int8", runs=5)
    bw = measure_bandwidth_b_s(32, runs=5)
    return {"cpu_model": cpu_model(), "fp32_ops_s": fp32, "int8_ops_s": int8, "bandwidth_b_s": bw,
            "load_average": f"{load0} -> {load_average()}", "seconds": time.perf_counter() - t0,
            "onnxruntime": ort.__version__, "when": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}


def check_host(profile_path: str | Path | None = None, probe: dict | None = None) -> dict:
    """Compare the host profile with a probe of this machine: {"probe", "profile": {...},
    "ratios": {measured / profile}, "differs": [reasons], "cpu_model_profile"}."""
    path = Path(profile_path or PROFILE_DIR / "host.yaml")
    data = yaml.safe_load(path.read_text())
    probe = probe or probe_host()
    cpu = data["compute_units"]["cpu"]
    have = {"fp32_ops_s": cpu["peak_ops_per_s"]["fp32"]["value"], "int8_ops_s": cpu["peak_ops_per_s"]["int8"]["value"],
            "bandwidth_b_s": data["memory_bandwidth_gb_s"]["value"] * 1e9}
    ratios = {k: probe[k] / v for k, v in have.items()}
    prof_cpu = (data.get("host") or {}).get("cpu_model") or data.get("display_name", "")
    label = {"fp32_ops_s": ("fp32 MatMul", "GFLOP/s"), "int8_ops_s": ("int8 MatMul", "GOP/s"),
             "bandwidth_b_s": ("bandwidth", "GB/s")}
    differs = [f"{label[k][0]} measured {probe[k] / 1e9:.3g} {label[k][1]} against the profile's {have[k] / 1e9:.3g} "
               f"(x{r:.2f})" for k, r in ratios.items() if abs(math.log(r)) > math.log(1 + HOST_TOLERANCE)]
    # Profiles written before CPUs carried family, model and features record the name alone.
    recorded = (data.get("host") or {}).get("cpu_model") or ""
    seen = probe["cpu_model"] if "(" in recorded else probe["cpu_model"].split(" (")[0]
    if seen and seen not in prof_cpu:
        differs.insert(0, f"CPU '{probe['cpu_model']}' is not the profile's ({prof_cpu})")
    return {"probe": probe, "profile": have, "ratios": ratios, "differs": differs, "cpu_model_profile": prof_cpu,
            "path": str(path)}


def refit_host(check: dict, out: str | Path | None = None) -> dict:
    """Rewrite the host profile's peaks (both CPU units, scaled by the probe's ratios) and
    bandwidth from a probe (provenance measured); efficiencies, which are shares of those
    peaks, are kept (a first-order refit: `calibrate-host` refits them too). Returns the
    profile mapping written."""
    path = Path(out or check["path"])
    data = yaml.safe_load(Path(check["path"]).read_text())
    p = check["probe"]
    how = (f"`profile --device host` probe: MatMul 512^3 and 32 MiB Add, median of 5, ONNX Runtime {p['onnxruntime']} "
           f"CPU, {p['when']}, load average {p['load_average']}")
    for name, u in data["compute_units"].items():
        for prec, key in (("fp32", "fp32_ops_s"), ("int8", "int8_ops_s")):
            if prec in u["peak_ops_per_s"]:
                f = u["peak_ops_per_s"][prec]
                scale = p[key] / check["profile"][key]
                f.update(_fact(f["value"] * scale, "measured",
                               f"{how}; x{scale:.3f} of the previous figure ({'1 thread' if name == 'cpu' else name})"))
    data["memory_bandwidth_gb_s"] = _fact(round(p["bandwidth_b_s"] / 1e9, 3), "measured", how)
    data["display_name"] = f"development host ({p['cpu_model']}, ONNX Runtime CPU)"
    data["host"] = {"cpu_model": p["cpu_model"], "probe": {k: (float(v) if isinstance(v, float) else v)
                                                            for k, v in p.items()},
                    "refit": "peaks and bandwidth from the probe; efficiencies kept from the last calibrate-host"}
    from .schema import parse_profile
    parse_profile(data, str(path))
    atomic_write_text(path, "# The development host: peaks refitted by `profile --device host --refit-host`.\n"
                      + yaml.safe_dump(data, sort_keys=False, width=120))
    return data


def format_check(check: dict) -> str:
    p = check["probe"]
    lines = [f"host check: {p['cpu_model']}, probe {p['seconds']:.1f} s, load average {p['load_average']}: "
             f"fp32 {p['fp32_ops_s'] / 1e9:.1f} GFLOP/s (x{check['ratios']['fp32_ops_s']:.2f} of the profile), "
             f"int8 {p['int8_ops_s'] / 1e9:.1f} GOP/s (x{check['ratios']['int8_ops_s']:.2f}), bandwidth "
             f"{p['bandwidth_b_s'] / 1e9:.1f} GB/s (x{check['ratios']['bandwidth_b_s']:.2f})"]
    if check["differs"]:
        lines.append("warning: the host profile describes another machine: " + "; ".join(check["differs"])
                     + " (pass --refit-host to refit it from this probe, or run calibrate-host)")
    return "\n".join(lines)
