"""The `host` profile from measurement: micro-benchmarks for peaks, bandwidth and dispatch,
wall times of bundle graphs fitted as `fit` fits a device to published latencies, and the
report of predicted against measured latency.
(Over 600 lines as one concern: measuring this machine; the fitting itself is fit.py's.)

All measurements: ONNX Runtime CPU, intra_op_num_threads=1 (unless named), all graph
optimisations on, the fastest of repeated runs after warm-up runs (measured_s says why).
"""
from __future__ import annotations

import copy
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

from .costs import GraphCost, graph_cost
from .fit import UnitFit, apply_fit, fit_unit, format_fit
from .measured import Measurement
from .profiler import conformance_feeds, cost_bundle, estimate_graph, load_manifest
from .schema import PROFILE_DIR, load_profile, parse_profile

MEASURED_PRECISIONS = ("fp32", "int8")
# a peak measured more than this far off the profile's: another machine; the L2-resident
# bandwidth that far off: another state of this one
HOST_TOLERANCE = 0.25


def session(model, threads: int = 1, optimized_path: str | None = None) -> ort.InferenceSession:
    """make_session on a graph path or ModelProto."""
    src = model.SerializeToString() if isinstance(model, onnx.ModelProto) else model
    return make_session(src, threads, optimized_path=optimized_path)


def run_times_s(sess, feeds, runs: int, warmup: int = 2, min_seconds: float = 0.0) -> list[float]:
    """Seconds of each `sess.run` over at least `runs` runs and `min_seconds` of running (a
    sub-millisecond graph timed over a few milliseconds measures whatever the machine did in
    them), after `warmup` runs."""
    for _ in range(warmup):
        sess.run(None, feeds)
    times = []
    start = time.perf_counter()
    while len(times) < runs or time.perf_counter() - start < min_seconds:
        t = time.perf_counter()
        sess.run(None, feeds)
        times.append(time.perf_counter() - t)
    return times


def fastest_run_s(sess, feeds, runs: int, warmup: int = 2, min_seconds: float = 0.0) -> float:
    """The fastest of run_times_s (measured_s says why)."""
    return min(run_times_s(sess, feeds, runs, warmup, min_seconds))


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
    return 2 * n ** 3 / fastest_run_s(session(m, threads), feeds, runs)


def add_chain(n: int, chain: int) -> tuple[onnx.ModelProto, dict]:
    """(model, feeds): `chain` fp32 Adds of n-element tensors in a row, Y_k+1 = Y_k + B."""
    nodes = [helper.make_node("Add", [f"Y{k}", "B"], [f"Y{k + 1}"]) for k in range(chain)]
    m = _model(nodes, [helper.make_tensor_value_info(k, TensorProto.FLOAT, (n,)) for k in ("Y0", "B")],
               [helper.make_tensor_value_info(f"Y{chain}", TensorProto.FLOAT, (n,))])
    rng = np.random.default_rng(0)
    return m, {k: rng.standard_normal(n).astype(np.float32) for k in ("Y0", "B")}


def measure_bandwidth_b_s(kib: int = 65536, runs: int = 7, chain: int = 1, overheads_s=(0.0, 0.0)) -> float:
    """Achieved bytes/s of fp32 Adds of `kib` KiB arrays, two reads and one write per element,
    `chain` of them in a row (so that small arrays stay in the caches); overheads_s: (per
    node, per call) taken off first."""
    n = kib * 1024 // 4
    m, feeds = add_chain(n, chain)
    node_s, call_s = overheads_s
    return 3 * n * 4 * chain / (fastest_run_s(session(m), feeds, runs) - call_s - chain * node_s)


CACHE_KIB = (64, 256, 1024, 4096, 16384)  # per array, below the DRAM point: working sets from L2 to L3


def measure_cache_point_b_s(kib: int, overheads_s) -> float:
    """One cache_bandwidth point: B/s of chained Adds of `kib` KiB arrays, overheads_s as
    measure_bandwidth_b_s's."""
    return measure_bandwidth_b_s(kib, runs=9, chain=max(2, min(64, 16384 // kib)), overheads_s=overheads_s)


def measure_cache_bandwidth(dram_b_s: float, overheads_s) -> list[dict]:
    """cache_bandwidth points ({bytes: working set, gb_s}): chained Adds at CACHE_KIB, then
    the DRAM figure at 64 MiB arrays."""
    pts = [{"bytes": 3 * kib * 1024, "gb_s": round(measure_cache_point_b_s(kib, overheads_s) / 1e9, 3)}
           for kib in CACHE_KIB]
    return pts + [{"bytes": 3 * 65536 * 1024, "gb_s": round(dram_b_s / 1e9, 3)}]


def measure_cache_state_b_s() -> float:
    """The first cache_bandwidth point (L2-resident chained Adds), in a fraction of a second:
    what tells a shared host's fast state from its slow one (both its per-node overheads and
    its cache bandwidth move with it, by up to 2x within minutes)."""
    dispatch, call = measure_dispatch_us(runs=9)
    return measure_cache_point_b_s(CACHE_KIB[0], (dispatch * 1e-6, call * 1e-6))


def measure_dispatch_us(chain: int = 400, runs: int = 15) -> tuple[float, float]:
    """(per-node us, per-call us): a chain of Adds on 4-element tensors against one Add."""
    (m, feeds), (one, _) = add_chain(4, chain), add_chain(4, 1)
    t_chain = fastest_run_s(session(m), feeds, runs)
    t_one = fastest_run_s(session(one), feeds, runs)
    return (t_chain - t_one) / (chain - 1) * 1e6, t_one * 1e6


CONV_DISPATCH_SHAPE = (16, 4, 4)  # channels, height, width: convolutions whose work is well under their set-up
# (channels of a dense and of a depthwise convolution, and two output sizes): convolutions whose
# MACs are well under their least time per output position
PIXEL_FLOOR_CHANNELS = {"conv": 4, "depthwise_conv": 16}
PIXEL_FLOOR_SIZES = ((64, 96), (8, 12))


def conv_chain(n: int, precision: str, channels: int, group: int, h: int, w: int, rng) -> tuple[onnx.ModelProto, dict]:
    """(graph, feeds): `n` chained 3 x 3 same-padded convolutions (Conv, at int8 QLinearConv
    on uint8 activations and int8 weights) of (1, channels, h, w) tensors."""
    q = precision == "int8"
    et = TensorProto.UINT8 if q else TensorProto.FLOAT
    inits, ops = [], []
    if q:
        inits = [helper.make_tensor("s", TensorProto.FLOAT, (), [0.05]), helper.make_tensor("z", TensorProto.UINT8, (), [128]),
                 helper.make_tensor("ws", TensorProto.FLOAT, (), [0.01]), helper.make_tensor("wz", TensorProto.INT8, (), [0])]
    wshape = (channels, channels // group, 3, 3)
    for k in range(n):
        wk = rng.integers(-20, 20, wshape).astype(np.int8) if q else rng.standard_normal(wshape).astype(np.float32) * 0.1
        inits.append(onnx.numpy_helper.from_array(wk, f"W{k}"))
        ins = [f"Y{k}", "s", "z", f"W{k}", "ws", "wz", "s", "z"] if q else [f"Y{k}", f"W{k}"]
        ops.append(helper.make_node("QLinearConv" if q else "Conv", ins, [f"Y{k + 1}"], pads=[1, 1, 1, 1], group=group))
    shape = (1, channels, h, w)
    x = rng.integers(100, 156, shape).astype(np.uint8) if q else rng.random(shape, np.float32)
    return _model(ops, [helper.make_tensor_value_info("Y0", et, shape)],
                  [helper.make_tensor_value_info(f"Y{n}", et, shape)], inits), {"Y0": x}


def _chain_per_node_s(precision, channels, group, h, w, runs, rng, long=64, short=16) -> float:
    """Seconds per node of conv_chain: a chain of `long` against one of `short`, fastest runs."""
    t = [fastest_run_s(session(m), feeds, runs, min_seconds=0.3)
         for m, feeds in (conv_chain(n, precision, channels, group, h, w, rng) for n in (long, short))]
    return (t[0] - t[1]) / (long - short)


def measure_conv_dispatch_us(peaks: dict, runs: int = 15) -> dict:
    """{precision: {conv|depthwise_conv: us}}: the time a small convolution takes beyond its
    FLOPs at `peaks` (ops/s by precision): chains of 16 and of 64 conv_chain convolutions of
    CONV_DISPATCH_SHAPE tensors, the difference per node. ONNX Runtime's convolutions set up
    far more per call than an Add (measure_dispatch_us)."""
    rng = np.random.default_rng(0)
    c, h, w = CONV_DISPATCH_SHAPE
    out = {}
    for p in MEASURED_PRECISIONS:
        for cls, group in (("conv", 1), ("depthwise_conv", c)):
            work = 2 * c * (c // group) * 9 * h * w / peaks[p]
            out.setdefault(p, {})[cls] = max(_chain_per_node_s(p, c, group, h, w, runs, rng) - work, 0.0) * 1e6
    return out


def measure_pixel_floor_ns(runs: int = 7) -> dict:
    """{precision: {conv|depthwise_conv: ns}}: the least time a convolution spends per output
    position, however few its MACs (pixel_floor_ns): conv_chain convolutions of
    PIXEL_FLOOR_CHANNELS channels at the two PIXEL_FLOOR_SIZES, the difference per position
    (the set-up per node cancels)."""
    rng = np.random.default_rng(0)
    (h1, w1), (h0, w0) = PIXEL_FLOOR_SIZES
    out = {}
    for p in MEASURED_PRECISIONS:
        for cls, c in PIXEL_FLOOR_CHANNELS.items():
            group = 1 if cls == "conv" else c
            big, small = (_chain_per_node_s(p, c, group, h, w, runs, rng, long=16, short=4) for h, w in ((h1, w1), (h0, w0)))
            out.setdefault(p, {})[cls] = max(big - small, 0.0) / (h1 * w1 - h0 * w0) * 1e9
    return out


def measure_restart_ns(precision: str = "fp32", nodes: int = 16, runs: int = 15) -> float:
    """ns a broadcasting elementwise node spends per operand restart (costs.broadcast_restarts):
    `nodes` Adds and Muls (at int8 QLinearAdds and QLinearMuls, whose restarts differ: their mean) of
    (R, 1) with (R, 32768 / R), at R = 64 and R = 2048. The output, the dispatch and the call
    are the same at both R and cancel in the difference."""
    rng = np.random.default_rng(0)
    q = precision == "int8"
    if precision not in ("fp32", "int8"):
        raise ValueError(f"no host micro-benchmark for {precision}")
    et = TensorProto.UINT8 if q else TensorProto.FLOAT
    scale = [helper.make_tensor("s", TensorProto.FLOAT, (), [0.05]), helper.make_tensor("z", TensorProto.UINT8, (), [128])]

    def per_node_s(r):
        ops = [helper.make_node(("QLinear" if q else "") + ("Add", "Mul")[k % 2],
                                ["A", "s", "z", "B", "s", "z", "s", "z"] if q else ["A", "B"], [f"Y{k}"],
                                domain="com.microsoft" if q else "") for k in range(nodes)]
        shapes = {"A": (r, 1), "B": (r, 32768 // r)}
        m = _model(ops, [helper.make_tensor_value_info(k, et, v) for k, v in shapes.items()],
                   [helper.make_tensor_value_info(f"Y{k}", et, None) for k in range(nodes)], scale if q else ())
        m.opset_import.append(helper.make_opsetid("com.microsoft", 1))
        feeds = {k: (rng.integers(100, 156, v).astype(np.uint8) if q else rng.random(v, np.float32))
                 for k, v in shapes.items()}
        return fastest_run_s(session(m), feeds, runs) / nodes

    return (per_node_s(2048) - per_node_s(64)) / (2048 - 64) * 1e9


def measure_scale_run_ns(shape=(64, 512), nodes: int = 16, runs: int = 15) -> float:
    """ns a per-axis DequantizeLinear spends per run of elements sharing one scale
    (costs.scale_runs): `nodes` DequantizeLinears of one int8 `shape` tensor with a scale per
    column (axis 1: a run per element) against one scale for all. The bytes, the dispatch and
    the call are the same in both and cancel in the difference."""
    rng = np.random.default_rng(0)
    rows, cols = shape

    def per_node_s(per_axis):
        n = cols if per_axis else 1
        inits = [helper.make_tensor("s", TensorProto.FLOAT, (n,) if per_axis else (), [0.01] * n),
                 helper.make_tensor("z", TensorProto.INT8, (n,) if per_axis else (), [0] * n)]
        ops = [helper.make_node("DequantizeLinear", ["X", "s", "z"], [f"Y{k}"], axis=1) for k in range(nodes)]
        m = _model(ops, [helper.make_tensor_value_info("X", TensorProto.INT8, shape)],
                   [helper.make_tensor_value_info(f"Y{k}", TensorProto.FLOAT, shape) for k in range(nodes)], inits)
        return fastest_run_s(session(m), {"X": rng.integers(-100, 100, shape).astype(np.int8)}, runs) / nodes

    return (per_node_s(True) - per_node_s(False)) / (rows * cols) * 1e9


def micro_benchmarks() -> dict:
    """One pass of calibrate-host's micro-benchmarks (a few seconds): peaks (1 and 2 threads),
    DRAM bandwidth, dispatch and call, the cache curve, GridSample's efficiency, broadcast
    restarts, per-axis scale runs, and the convolutions' set-up and floors."""
    peaks = {p: measure_matmul_ops_s(precision=p) for p in MEASURED_PRECISIONS}
    bandwidth = measure_bandwidth_b_s()
    dispatch, call = measure_dispatch_us()
    return {"peaks": peaks, "peaks2": {p: measure_matmul_ops_s(precision=p, threads=2) for p in MEASURED_PRECISIONS},
            "bandwidth": bandwidth, "dispatch": dispatch, "call": call,
            "cache": measure_cache_bandwidth(bandwidth, (dispatch * 1e-6, call * 1e-6)),
            "grid": measure_grid_sample_eff(peaks["fp32"]),
            "restart": {p: measure_restart_ns(p) for p in MEASURED_PRECISIONS},
            "conv_dispatch": measure_conv_dispatch_us(peaks), "pixel_floor": measure_pixel_floor_ns(),
            "scale_run": measure_scale_run_ns()}


# micro-benchmark figures that are times (lower is faster); the others are rates
_TIME_FIGURES = {"dispatch", "call", "restart", "conv_dispatch", "pixel_floor", "scale_run"}


def fastest_figures(passes: list[dict]) -> dict:
    """Each micro-benchmark figure at its fastest over `passes` (micro_benchmarks' dicts): the
    least time, the highest rate, point by point of the cache curve. A shared host's slow
    spells only ever slow a figure down, as with the graphs' fastest runs (measured_s)."""
    def best(key, values):
        if isinstance(values[0], dict):
            return {k: best(key, [v[k] for v in values]) for k in values[0]}
        if isinstance(values[0], list):  # the cache curve, point by point (the same bytes in every pass)
            return [best(key, list(point)) for point in zip(*values)]
        return (min if key in _TIME_FIGURES else max)(values)

    return {k: best(k, [p[k] for p in passes]) for k in passes[0]}


def measure_grid_sample_eff(peak_ops_s: float, nodes: int = 24, runs: int = 15) -> float:
    """Achieved share of `peak_ops_s` of bilinear GridSample (costs.py's FLOPs) at the demo
    refiner's scale: 42 points from a 32-channel 48 x 80 map, `nodes` of them at once (the
    time of a graph with one subtracted). No bundle graph spends enough time in GridSample
    for the fit to see it."""
    rng = np.random.default_rng(0)

    def graph(n):
        grids = [helper.make_tensor(f"G{k}", TensorProto.FLOAT, (1, 42, 1, 2), rng.uniform(-1, 1, 84).astype(np.float32))
                 for k in range(n)]
        ops = [helper.make_node("GridSample", ["X", f"G{k}"], [f"Y{k}"], align_corners=0) for k in range(n)]
        ops.append(helper.make_node("Concat", [f"Y{k}" for k in range(n)], ["Y"], axis=3))
        return _model(ops, [helper.make_tensor_value_info("X", TensorProto.FLOAT, (1, 32, 48, 80))],
                      [helper.make_tensor_value_info("Y", TensorProto.FLOAT, (1, 32, 42, n))], grids)

    many, one = graph(nodes), graph(1)
    feeds = {"X": rng.standard_normal((1, 32, 48, 80)).astype(np.float32)}
    per_node = sum(n.flops for n in graph_cost(one).nodes if n.op_type == "GridSample")
    dt = fastest_run_s(session(many), feeds, runs) - fastest_run_s(session(one), feeds, runs)
    return per_node / peak_ops_s / (dt / (nodes - 1))


def load_average() -> str:
    try:
        return " ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        return "n/a"


MIN_SECONDS = 0.15  # the least time each graph is run for per round


def runs_for(cost: GraphCost) -> int:
    """Enough repeats for a stable fastest run without minutes of profiling on the big graphs."""
    flops = cost.total("flops")
    return 5 if flops > 5e9 else 10 if flops > 5e8 else 20


def ort_cost(graph: onnx.ModelProto | str | Path, name: str, bindings: dict | None = None,
             feeds: dict | None = None) -> GraphCost:
    """The cost of the graph ONNX Runtime's CPU provider runs for `graph` (a path or a
    ModelProto) on this machine:
    the graph after all its optimisations (QLinear kernels, fused activations, the NCHWc
    blocked layout and its reorders, the Transposes around NHWC int8 kernels), which is
    what a session on this CPU executes and what the host profile is fitted to. Costed
    `as_run`: a Quantize/DequantizeLinear it left standing is a kernel of its own, and its
    consumer a float one."""
    with tempfile.TemporaryDirectory() as tmp:
        opt = Path(tmp) / "optimized.onnx"
        session(graph, 1, optimized_path=str(opt))
        model = onnx.load(str(opt))
    return graph_cost(model, name, bindings=bindings, feeds=feeds, as_run=True)


def bundle_graphs(bundles: list[str | Path], precisions=MEASURED_PRECISIONS, log=print):
    """Every graph of every variant at one of `precisions` of every bundle (the quantize
    stage's int8_static, npu_qdq and int8_dynamic, make-int8's int8): yields dicts with bundle,
    variant, graph, precision, file (relative), cost (as ONNX Runtime runs it here) and
    feeds (the first FP32 conformance inputs)."""
    for b in bundles:
        manifest = load_manifest(b)
        variants = {n: v.get("precision", n) for n, v in manifest["variants"].items()}
        skipped = sorted(n for n, p in variants.items() if p not in precisions)
        if skipped:
            log(f"{b}: variants {', '.join(skipped)} skipped (the host is measured at {', '.join(precisions)})")
        feeds = {}  # every variant is fed the FP32 conformance inputs: read them once
        for v, p in variants.items():
            if p not in precisions:
                continue
            for g, (cost, rel) in cost_bundle(b, p, variant=v, cost_fn=ort_cost).items():
                if g not in feeds:
                    feeds[g] = conformance_feeds(b, manifest, g)
                yield {"bundle": str(b), "variant": v, "graph": g, "precision": p, "file": rel, "cost": cost,
                       "feeds": feeds[g]}


# Public CNNs at small inputs (random weights), timed beside the bundles' graphs so that the
# fit sees more than two bundles' worth of shapes: (zoo model, input size).
ZOO_GRAPHS = (("resnet18", 96), ("mobilenet_v2", 128), ("squeezenet1_1", 128), ("shufflenet_v2", 128),
              ("efficientnet_b0", 96), ("googlenet", 96), ("regnet_y_800mf", 96), ("mnasnet05", 128),
              ("mobilenet_v3_small", 160), ("densenet121", 64))


def zoo_graphs(folder: str | Path, models=ZOO_GRAPHS):
    """ZOO_GRAPHS written under `folder` as runnable FP32 graphs, as bundle_graphs' dicts."""
    from . import zoo

    folder = Path(folder)
    for name, size in models:
        path = folder / f"{name}_{size}.onnx"
        onnx.save(zoo.build(name, weights=True, input_size=size), str(path))
        feeds = {"image": np.random.default_rng(0).random((1, 3, size, size), np.float32)}
        yield {"bundle": str(folder), "variant": "fp32", "graph": f"{name}_{size}", "precision": "fp32", "file": path.name,
               "cost": ort_cost(path, name, feeds=feeds), "feeds": feeds}


ROUNDS = 5  # interleaved timing rounds per graph (more rounds: more chances to catch an undisturbed one)


def within_tolerance(measured: float, ref: float) -> bool:
    """Whether `measured` is within HOST_TOLERANCE of the profile's `ref` (either way): for a
    peak, the same machine; for the L2-resident bandwidth, the same state of it."""
    return abs(math.log(measured / ref)) <= math.log(1 + HOST_TOLERANCE)


def time_graphs(items: list[dict], rounds: int = ROUNDS, ref_b_s: float | None = None, probe=None) -> dict:
    """Time every item's graph (bundle_graphs' dicts) in `rounds` rounds, the graphs
    interleaved within a round, so that a slow spell of a shared machine lands on every graph
    rather than on one. Sets item["runs"] to each round's run times (s).

    The host's state (the L2-resident bandwidth, B/s) is measured before the first round and
    after each one by `probe` (default measure_cache_state_b_s) where ref_b_s or probe is
    given. The reference state is ref_b_s (the one a profile describes), else the fastest the
    probe measured. While fewer than two rounds began and ended in it, up to `rounds` more are
    timed, since a shared host flips between a fast and a slow state within minutes. Returns
    {"rounds", "in_state", "states"}: rounds timed, of those the ones begun and ended in the
    state (None without a probe), and the state before the first round and after the last
    ({} without a probe)."""
    track = ref_b_s is not None or probe is not None
    probe = probe or measure_cache_state_b_s
    for it in items:
        it["session"], it["runs"] = session(Path(it["bundle"]) / it["file"]), []
    states = [probe()] if track else []
    good = 0
    for r in range(2 * rounds if track else rounds):
        if r >= rounds and good >= 2:
            break
        for it in items:
            it["runs"].append(run_times_s(it["session"], it["feeds"], runs_for(it["cost"]), 3, MIN_SECONDS))
        if track:
            states.append(probe())
            ref = ref_b_s or max(states)
            good = sum(within_tolerance(a, ref) and within_tolerance(b, ref) for a, b in zip(states, states[1:]))
    return {"rounds": len(items[0]["runs"]) if items else 0, "in_state": good if track else None,
            "states": {"before": states[0], "after": states[-1]} if states else {}}


def measured_s(runs: list[list[float]]) -> float:
    """A graph's time on this machine: its fastest run of all rounds. On a shared host a busy
    neighbour only ever slows a run down, so the fastest of many is what the CPU does
    undisturbed: of the statistics tried (round medians, low percentiles) it is the one two
    back-to-back measurements agree on best (README, The host)."""
    return min(min(r) for r in runs)


def round_medians_s(runs: list[list[float]]) -> list[float]:
    return [statistics.median(r) for r in runs]


def graph_label(item: dict) -> str:
    return f"{Path(item['bundle']).name}/{item['variant']}/{item['graph']}"


def host_measurements(items: list[dict], cpu: str, how: str) -> tuple[list[Measurement], dict]:
    """(rows, label -> GraphCost): timed graphs (time_graphs) as measurement rows for `fit`."""
    rows, costs = [], {}
    for it in items:
        label = graph_label(it)
        costs[label] = it["cost"]
        rows.append(Measurement(model=label, device=cpu, unit="cpu", runtime=f"onnxruntime {ort.__version__}",
                                latency_ms=measured_s(it["runs"]) * 1e3, source_repo="this machine",
                                source_path="calibrate-host", precision=it["precision"],
                                onnx=str(Path(it["bundle"]) / it["file"]), threads="1",
                                statistic=f"fastest run of {len(it['runs'])} interleaved rounds ({how})"))
    return rows, costs


def fit_host(data: dict, rows: list[Measurement], costs: dict, where: str, held_out=(), log=print) -> UnitFit:
    """Fit the `cpu` unit of the host profile mapping `data` (its peaks measured, its other
    numbers the priors) to wall times of whole graphs, in place, as `fit` fits a device to
    published ones; `held_out` labels stay out and give the unit's band. ONNX Runtime's
    sequential executor runs one node at a time, so the schedule is sequential. Integer traffic
    gets a memory efficiency per op class: ONNX Runtime's quantising kernels, its NHWC int8
    convolutions and its byte transposes stream at very different rates."""
    fit = fit_unit(rows, parse_profile(data, "host.yaml"), "cpu", fraction=0, holdout=list(held_out) or None,
                   tune=True, schedules=("sequential",), costs=costs, memory_classes=("int8",), log=log)
    apply_fit(data, fit, ["calibrate-host"], where, by="`python -m device_profiles calibrate-host`",
              what="wall times on this machine")
    return fit


def _fact(v, prov, src):
    return {"value": float(v), "provenance": prov, "source": src}


def calibrate_host(bundles: list[str | Path], out: str | Path | None = None, held_out=(), zoo_models=ZOO_GRAPHS,
                   log=print) -> dict:
    """Measure this CPU (peaks, bandwidth, dispatch), the bundles' graphs and `zoo_models`,
    fit the host profile to the graphs' wall times and write it (atomically); returns the
    mapping. The `held_out` bundles' graphs are timed in the same rounds (a shared host's
    speed drifts by tens of per cent over minutes, so a check at another moment measures
    the drift) and predicted, not fitted."""
    out = Path(out or PROFILE_DIR / "host.yaml")
    # the priors: the profile being replaced, else the committed one
    prior = yaml.safe_load((out if out.exists() else PROFILE_DIR / "host.yaml").read_text())["compute_units"]["cpu"]
    cpu, load0 = cpu_model(), load_average()
    log(f"host: {cpu}, load average {load0}")
    passes = []

    def probe():  # a pass of micro-benchmarks before the timing and after each round; its L2 figure tells the state
        passes.append(micro_benchmarks())
        return passes[-1]["cache"][0]["gb_s"] * 1e9

    with tempfile.TemporaryDirectory() as tmp:
        zoo_dir = Path(tmp) / "zoo"
        zoo_dir.mkdir()
        items = list(bundle_graphs(list(bundles) + list(held_out), log=log)) + list(zoo_graphs(zoo_dir, zoo_models))
        timed = time_graphs(items, probe=probe)
    mb = fastest_figures(passes)
    peaks, peaks2, bandwidth, dispatch, call, cache, grid, restart, conv_dispatch, pixel_floor, scale_run = (
        mb[k] for k in ("peaks", "peaks2", "bandwidth", "dispatch", "call", "cache", "grid", "restart", "conv_dispatch",
                        "pixel_floor", "scale_run"))
    log(f"micro-benchmarks, the fastest of {len(passes)} passes: peaks 1 thread: fp32 {peaks['fp32'] / 1e9:.1f} GFLOP/s, "
        f"int8 {peaks['int8'] / 1e9:.1f} GOP/s; 2 threads: fp32 {peaks2['fp32'] / 1e9:.1f}, int8 {peaks2['int8'] / 1e9:.1f}; "
        f"bandwidth {bandwidth / 1e9:.1f} GB/s; dispatch (Add chain) {dispatch:.2f} us/node, one-node call {call:.1f} us; "
        f"GridSample at {grid:.4f} of the fp32 peak; bandwidth by working set "
        + ", ".join(f"{p['bytes'] / 2 ** 20:g} MiB {p['gb_s']:.0f}" for p in cache)
        + " GB/s; broadcast restart " + ", ".join(f"{p} {v:.1f} ns" for p, v in restart.items())
        + f"; per-axis scale run {scale_run:.2f} ns; convolution dispatch "
        + ", ".join(f"{p} {c} {v:.2f} us" for p, t in conv_dispatch.items() for c, v in t.items())
        + "; convolution floor per output position "
        + ", ".join(f"{p} {c} {v:.1f} ns" for p, t in pixel_floor.items() for c, v in t.items()))
    busy = [p for p in MEASURED_PRECISIONS if peaks2[p] < 1.3 * peaks[p]] if (os.cpu_count() or 1) > 1 else []
    if busy:
        log(f"warning: two threads gave under 1.3x one thread's {' and '.join(busy)} peak: another process "
            "holds the second core, so cpu_2t and the timings below are not this machine's own; run it again")
    log(f"{timed['rounds']} rounds, {timed['in_state']} begun and ended in the micro-benchmarks' fastest state; "
        + state_line(timed["states"], cache[0]["gb_s"] * 1e9, "the micro-benchmarks' fastest", timed["in_state"]))
    when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    how = (f"ONNX Runtime {ort.__version__} CPU, 1 thread, {when}, load average {load0} -> {load_average()}; "
           f"micro-benchmarks: the fastest of {len(passes)} passes, before the timing and after each round")
    for it in items:
        log(f"  {graph_label(it):<28} {measured_s(it['runs']) * 1e3:10.3f} ms (round medians "
            + ", ".join(f"{w * 1e3:.3f}" for w in round_medians_s(it["runs"])) + ")")

    cpu_unit = {
        "peak_ops_per_s": {p: _fact(peaks[p], "measured", f"{'MatMul fp32' if p == 'fp32' else 'MatMulInteger u8 x s8'} "
                                                          f"768^3, fastest of 7 ({how})") for p in MEASURED_PRECISIONS},
        # the priors of the fit: the last calibration's efficiencies, this run's micro-benchmarks (GridSample's
        # too: no graph spends enough time in it for the fit to see it)
        "efficiency": dict(copy.deepcopy(prior["efficiency"]), grid_sample=_fact(
            round(grid, 5), "measured", f"24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one ({how})")),
        "precision_efficiency": copy.deepcopy(prior.get("precision_efficiency") or {}),
        **{k: copy.deepcopy(prior[k]) for k in ("memory_efficiency", "memory_class_efficiency") if prior.get(k)},
        "dispatch_overhead_us": _fact(round(dispatch, 3), "measured", f"a chain of 400 tiny Adds ({how})"),
        "inference_overhead_us": _fact(round(call, 2), "measured", f"session.run of a one-Add graph, fastest of 15 ({how})"),
        "class_dispatch_us": {p: {c: _fact(round(v, 3), "measured", (
            f"chains of 64 against 16 3 x 3 {'QLinearConvs' if p == 'int8' else 'Convs'} "
            f"({'depthwise' if c == 'depthwise_conv' else 'dense'}) of {' x '.join(map(str, CONV_DISPATCH_SHAPE))} "
            f"tensors, per node less its FLOPs at the peak, fastest runs ({how})")) for c, v in t.items()}
            for p, t in conv_dispatch.items()},
        "broadcast_restart_ns": {p: _fact(round(v, 2), "measured", (
            f"16 {'QLinearAdds and QLinearMuls' if p == 'int8' else 'Adds and Muls'} of (R, 1) with (R, 32768 / R), "
            f"R = 2048 against R = 64, fastest of 15 ({how})")) for p, v in restart.items()},
        "pixel_floor_ns": {p: {c: _fact(round(v, 2), "measured", (
            f"{'QLinearConvs' if p == 'int8' else 'Convs'} 3 x 3 of {PIXEL_FLOOR_CHANNELS[c]} channels "
            f"({'depthwise' if c == 'depthwise_conv' else 'dense'}), chains of 16 against 4, at "
            f"{' against '.join(f'{h} x {w}' for h, w in PIXEL_FLOOR_SIZES)}, per output position ({how})"))
            for c, v in t.items()} for p, t in pixel_floor.items()},
        "scale_run_ns": {"int8": _fact(round(scale_run, 3), "measured", (
            "16 DequantizeLinears of a 64 x 512 int8 tensor, a scale per column against one for all, "
            f"per element, fastest of 15 ({how})"))},
    }
    node = 10
    s = node / 45.0
    data = {
        "name": "host", "display_name": f"development host ({cpu}, ONNX Runtime CPU)", "kind": "host",
        "host": {"cpu_model": cpu},
        "process_node_nm": _fact(node, "estimate", "a 7-10 nm class server CPU assumed"),
        "compute_units": {"cpu": cpu_unit},
        "default_unit": {"fp32": "cpu", "int8": "cpu"},
        "memory_bandwidth_gb_s": _fact(round(bandwidth / 1e9, 3), "measured", f"64 MiB fp32 Add, 3 x 4 B per element ({how})"),
        # int8 traffic keeps the flat bandwidth: ONNX Runtime's requantising kernels and byte
        # transposes are held up by their work per element more than by the caches (charged by
        # the curve, the fit's INT8 backbones came out further off)
        "cache_bandwidth": {"provenance": "measured", "precisions": ["fp32"], "points": cache,
                            "source": f"chains of fp32 Adds of {', '.join(f'{k:g}' for k in CACHE_KIB)} KiB arrays and "
                                      f"one of 64 MiB (working set 3 arrays), per-node and per-call overheads taken "
                                      f"off, fastest of 9 runs ({how})"},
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
    rows, costs = host_measurements(items, cpu, how)
    fitted_on = ", ".join(sorted({Path(b).name for b in bundles})) + (f" and {len(zoo_models)} zoo CNNs" if zoo_models else "")
    held = [graph_label(it) for it in items if it["bundle"] in {str(b) for b in held_out}]
    fit = fit_host(data, rows, costs, f"host/cpu, graphs of {fitted_on}, {how}", held, log=log)
    log(format_fit("host", {"cpu": fit}))
    # two threads: the same fitted shares of the 2-thread peaks
    data["compute_units"]["cpu_2t"] = dict(
        copy.deepcopy(data["compute_units"]["cpu"]),
        peak_ops_per_s={p: _fact(peaks2[p], "measured", f"same micro-benchmark on 2 threads ({how})")
                        for p in MEASURED_PRECISIONS})
    data["compute_units"]["cpu_2t"].pop("fit", None)
    parse_profile(data, str(out))  # never write a profile that would not load
    atomic_write_text(out, "# The development host, from `python -m device_profiles calibrate-host` (measured).\n"
                      + yaml.safe_dump(data, sort_keys=False, width=120))
    log(f"wrote {out}")
    return data


def predict_us(cost: GraphCost, profile, unit: str = "cpu") -> float:
    """The profiler's roofline latency (us) of one call of `cost` on `unit`."""
    return estimate_graph(cost, profile, unit).latency_s * 1e6


def host_report(bundles: list[str | Path], profile: str | Path = "host", rounds: int = ROUNDS, log=print) -> list[dict]:
    """Fresh wall times of every graph against the host profile's prediction: time_graphs,
    measured_s of its rounds, spread the (max - min) / min of the round medians."""
    prof = load_profile(profile)
    load0 = load_average()
    items = list(bundle_graphs(bundles, log=lambda *_: None))
    ref = prof.cache_bandwidth.b_s[0] if prof.cache_bandwidth else None
    timed = time_graphs(items, rounds, ref)
    rows = []
    for it in items:
        pred, wall, meds = predict_us(it["cost"], prof), measured_s(it["runs"]) * 1e6, round_medians_s(it["runs"])
        rows.append({"bundle": it["bundle"], "variant": it["variant"], "graph": it["graph"], "precision": it["precision"],
                     "predicted_ms": pred / 1e3, "measured_ms": wall / 1e3,
                     "round_medians_ms": [w * 1e3 for w in meds],
                     "spread_pct": (max(meds) - min(meds)) / min(meds) * 100,
                     "error_pct": (pred - wall) / wall * 100})
    load1 = load_average()
    in_profiled = "" if timed["in_state"] is None else f", {timed['in_state']} begun and ended in the profiled state"
    log(f"host: {cpu_model()}, ONNX Runtime {ort.__version__}, 1 thread, load average {load0} -> {load1}; "
        f"profile {prof.name}; measured: the fastest run of {timed['rounds']} interleaved rounds{in_profiled}; "
        "spread: between the round medians")
    log(f"{'bundle':<20}{'variant':<14}{'graph':<11}{'predicted ms':>13}{'measured ms':>13}{'spread':>8}{'error':>9}")
    for r in rows:
        log(f"{Path(r['bundle']).name:<20}{r['variant']:<14}{r['graph']:<11}{r['predicted_ms']:>13.3f}"
            f"{r['measured_ms']:>13.3f}{r['spread_pct']:>7.0f}%{r['error_pct']:>+8.1f}%")
    within = sum(abs(r["error_pct"]) <= 15 for r in rows)
    log(f"{within} of {len(rows)} graphs within 15 %, {sum(abs(r['error_pct']) <= 10 for r in rows)} within 10 %; "
        f"median spread between rounds {statistics.median(r['spread_pct'] for r in rows):.0f} %")
    log(state_line(timed["states"], ref, rounds_in_state=timed["in_state"]))
    return rows


def state_line(state_b_s: dict, ref_b_s: float | None, of: str = "the profile's",
               rounds_in_state: int | None = None) -> str:
    """The host's state around a timing ({"before"|"after": measure_cache_state_b_s}) against
    `ref_b_s` (the profile's first cache_bandwidth point), with a warning where either is off
    by over HOST_TOLERANCE, unless two or more rounds ran in the state anyway (time_graphs'
    count): else the timings measure the machine's state as much as the model."""
    if ref_b_s is None:
        return "host state: not checked (no cache curve to compare)"
    line = "host state: L2-resident Add bandwidth " + ", ".join(f"{b / 1e9:.0f} GB/s {k} the timing"
                                                              for k, b in state_b_s.items())
    line += f"; {of} {ref_b_s / 1e9:.0f} GB/s"
    off = [b / ref_b_s for b in state_b_s.values() if not within_tolerance(b, ref_b_s)]
    if off and (rounds_in_state or 0) >= 2:
        return line + f"; {rounds_in_state} rounds ran in that state, and their fastest runs stand"
    if off:
        line += (f"\nwarning: the host ran in another state than {of} figure (x{off[0]:.2f}): a shared machine's "
                 "per-node overheads and cache bandwidth move together by up to 2x within minutes, so these timings "
                 "measure that as much as the model; run it again")
    return line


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
    parse_profile(data, str(path))
    atomic_write_text(path, text.splitlines()[0] + "\n" + yaml.safe_dump(data, sort_keys=False, width=120))
    return data


# --- `profile --device host`: does the host profile describe this machine? ----------------------


def probe_host(seconds_budget: float = 3.0) -> dict:
    """A few-second probe of this CPU: model name, 1-thread fp32 and int8 MatMul peaks, fp32
    Add bandwidth (DRAM, and L2-resident: measure_cache_state_b_s), load average before and
    after."""
    t0 = time.perf_counter()
    load0 = load_average()
    fp32 = measure_matmul_ops_s(512, "fp32", runs=5)
    int8 = measure_matmul_ops_s(512, "int8", runs=5)
    bw = measure_bandwidth_b_s(runs=5)  # the arrays of the profile's DRAM figure (measure_bandwidth_b_s)
    return {"cpu_model": cpu_model(), "fp32_ops_s": fp32, "int8_ops_s": int8, "bandwidth_b_s": bw,
            "cache_b_s": measure_cache_state_b_s(),
            "load_average": f"{load0} -> {load_average()}", "seconds": time.perf_counter() - t0,
            "onnxruntime": ort.__version__, "when": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}


def check_host(profile_path: str | Path | None = None, probe: dict | None = None) -> dict:
    """Compare the host profile with a probe of this machine: {"probe", "profile": {...},
    "ratios": {measured / profile}, "differs": [reasons it is another machine], "state": why
    the machine runs in another state than the profile's (the L2-resident bandwidth), else
    None, "cpu_model_profile"}."""
    path = Path(profile_path or PROFILE_DIR / "host.yaml")
    data = yaml.safe_load(path.read_text())
    probe = probe or probe_host()
    cpu = data["compute_units"]["cpu"]
    have = {"fp32_ops_s": cpu["peak_ops_per_s"]["fp32"]["value"], "int8_ops_s": cpu["peak_ops_per_s"]["int8"]["value"],
            "bandwidth_b_s": data["memory_bandwidth_gb_s"]["value"] * 1e9}
    if data.get("cache_bandwidth") and "cache_b_s" in probe:  # profiles and probes from before it lack it
        have["cache_b_s"] = data["cache_bandwidth"]["points"][0]["gb_s"] * 1e9
    ratios = {k: probe[k] / v for k, v in have.items()}
    prof_cpu = (data.get("host") or {}).get("cpu_model") or data.get("display_name", "")
    label = {"fp32_ops_s": ("fp32 MatMul", "GFLOP/s"), "int8_ops_s": ("int8 MatMul", "GOP/s"),
             "bandwidth_b_s": ("bandwidth", "GB/s"), "cache_b_s": ("L2-resident bandwidth", "GB/s")}
    off = {k: f"{label[k][0]} measured {probe[k] / 1e9:.3g} {label[k][1]} against the profile's {have[k] / 1e9:.3g} "
              f"(x{r:.2f})" for k, r in ratios.items() if not within_tolerance(probe[k], have[k])}
    state = off.pop("cache_b_s", None)  # the machine's state, not another machine
    differs = list(off.values())
    # Profiles written before CPUs carried family, model and features record the name alone.
    recorded = (data.get("host") or {}).get("cpu_model") or ""
    seen = probe["cpu_model"] if "(" in recorded else probe["cpu_model"].split(" (")[0]
    if seen and seen not in prof_cpu:
        differs.insert(0, f"CPU '{probe['cpu_model']}' is not the profile's ({prof_cpu})")
    return {"probe": probe, "profile": have, "ratios": ratios, "differs": differs, "state": state,
            "cpu_model_profile": prof_cpu, "path": str(path)}


def refit_host(check: dict, out: str | Path | None = None) -> dict:
    """Rewrite the host profile's peaks (both CPU units, scaled by the probe's ratios) and
    bandwidth from a probe (provenance measured); efficiencies, which are shares of those
    peaks, are kept (a first-order refit: `calibrate-host` refits them too). Returns the
    profile mapping written."""
    path = Path(out or check["path"])
    data = yaml.safe_load(Path(check["path"]).read_text())
    p = check["probe"]
    how = (f"`profile --device host` probe: MatMul 512^3 and 64 MiB Add, fastest of 5, ONNX Runtime {p['onnxruntime']} "
           f"CPU, {p['when']}, load average {p['load_average']}")
    for name, u in data["compute_units"].items():
        for prec, key in (("fp32", "fp32_ops_s"), ("int8", "int8_ops_s")):
            if prec in u["peak_ops_per_s"]:
                f = u["peak_ops_per_s"][prec]
                scale = p[key] / check["profile"][key]
                f.update(_fact(f["value"] * scale, "measured",
                               f"{how}; x{scale:.3f} of the previous figure ({'1 thread' if name == 'cpu' else name})"))
    scale = p["bandwidth_b_s"] / check["profile"]["bandwidth_b_s"]
    data["memory_bandwidth_gb_s"] = _fact(round(p["bandwidth_b_s"] / 1e9, 3), "measured", how)
    if data.get("cache_bandwidth"):
        # the probe measures the curve's first point and DRAM: the cached points move with the first
        cb = data["cache_bandwidth"]
        cached = check["ratios"].get("cache_b_s", scale)
        cb["points"] = [{"bytes": q["bytes"], "gb_s": round(q["gb_s"] * (scale if k == len(cb["points"]) - 1 else cached), 3)}
                        for k, q in enumerate(cb["points"])]
        cb["source"] = (f"{how}; x{cached:.3f} (DRAM x{scale:.3f}) of the last calibrate-host's curve "
                        f"({cb['source']})")
    data["display_name"] = f"development host ({p['cpu_model']}, ONNX Runtime CPU)"
    data["host"] = {"cpu_model": p["cpu_model"], "probe": {k: (float(v) if isinstance(v, float) else v)
                                                            for k, v in p.items()},
                    "refit": "peaks and bandwidth from the probe; efficiencies kept from the last calibrate-host"}
    parse_profile(data, str(path))
    atomic_write_text(path, "# The development host: peaks refitted by `profile --device host --refit-host`.\n"
                      + yaml.safe_dump(data, sort_keys=False, width=120))
    return data


def format_check(check: dict) -> str:
    p = check["probe"]
    lines = [f"host check: {p['cpu_model']}, probe {p['seconds']:.1f} s, load average {p['load_average']}: "
             f"fp32 {p['fp32_ops_s'] / 1e9:.1f} GFLOP/s (x{check['ratios']['fp32_ops_s']:.2f} of the profile), "
             f"int8 {p['int8_ops_s'] / 1e9:.1f} GOP/s (x{check['ratios']['int8_ops_s']:.2f}), bandwidth "
             f"{p['bandwidth_b_s'] / 1e9:.1f} GB/s (x{check['ratios']['bandwidth_b_s']:.2f})"
             + (f", L2-resident {p['cache_b_s'] / 1e9:.0f} GB/s (x{check['ratios']['cache_b_s']:.2f})"
                if "cache_b_s" in check["ratios"] else "")]
    if check["differs"]:
        lines.append("warning: the host profile describes another machine: " + "; ".join(check["differs"])
                     + " (pass --refit-host to refit it from this probe, or run calibrate-host)")
    if check.get("state"):
        lines.append(f"warning: this host runs in another state than when it was profiled: {check['state']}; a shared "
                     "machine's per-node overheads and cache bandwidth move together by up to 2x within minutes, and "
                     "the latencies below are those of the profiled state")
    return "\n".join(lines)
