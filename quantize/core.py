"""`quantize_bundle`: build variants, gate them on the task, diagnose failures, time them,
record everything in the bundle.

Variants (graph -> recipe):
- int8_static:  backbone, refiner, classifier static INT8 QDQ, calibrated on recordings;
- int8_dynamic: backbone static INT8 QDQ; refiner and classifier dynamic INT8 (MatMul / Gemm);
- fp16:         all three FP16 with float32 inputs and outputs.
Files: <variant>/<graph>.onnx, conformance/<variant>/<graph>.npz (the variant's own outputs on
the FP32 vectors' inputs, which it references). FP32 files are never rewritten. Each passing
variant becomes a `variants.<name>` entry of the manifest (`bundle.manifest`), and `choice`
names the variant per target unit: cpu the fastest passing one not slower than FP32 on this
host, npu a passing variant whose every graph is static INT8, gpu a passing FP16 one.
"""
from __future__ import annotations

import json
import math
import os
import platform
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import onnx
import onnxruntime

import bundle as fmt
from bundle import Engine, SequenceRun, make_session as session
from common.atomic import atomic_path
from dataset import load_dataset
from hands import metrics as M

from . import diagnose, variants as V
from .calib import FeedReader, subsample
from .errors import CalibrationDataError, GateError, QuantizeError
from .pipeline import classify, load_recording, run_sequence

GRAPHS = ("backbone", "refiner", "classifier")
RECIPES = {
    "int8_static": {"backbone": "int8_static", "refiner": "int8_static", "classifier": "int8_static"},
    "int8_dynamic": {"backbone": "int8_static", "refiner": "int8_dynamic", "classifier": "int8_dynamic"},
    "fp16": {"backbone": "fp16", "refiner": "fp16", "classifier": "fp16"},
}
PRECISIONS = {"int8": ("int8_static", "int8_dynamic"), "fp16": ("fp16",), "all": tuple(RECIPES)}


@dataclass(frozen=True)
class Gate:
    """Allowed cost of a variant against FP32 on the held-out split."""

    max_mpjpe_increase_mm: float = 1.0
    max_top1_drop: float = 1.0  # percentage points

    def check(self, fp32: dict, variant: dict) -> dict:
        d_mpjpe = variant["mpjpe_mm"] - fp32["mpjpe_mm"]
        d_pa = variant["pa_mpjpe_mm"] - fp32["pa_mpjpe_mm"]
        # rounded: one sequence of 100 is 100 * (0.40 - 0.39) = 1.0000000000000009 points in floats
        drop = round(100.0 * (fp32["top1"] - variant["top1"]), 9)
        d_mpjpe = round(d_mpjpe, 9) if math.isfinite(d_mpjpe) else d_mpjpe
        ok = math.isfinite(d_mpjpe) and d_mpjpe <= self.max_mpjpe_increase_mm and drop <= self.max_top1_drop
        return {**variant, "mpjpe_increase_mm": d_mpjpe, "pa_mpjpe_increase_mm": d_pa, "top1_drop_points": drop,
                "passed": bool(ok)}


@dataclass(frozen=True)
class Options:
    precision: str = "all"
    data: str = "data/synth"
    split: str = "heter"
    calibration_method: str = "minmax"
    calibration_sequences: int = 4
    calibration_frames: int = 64
    gate_sequences: int = 100
    gate: Gate = Gate()
    max_float_layers: int = 4
    runs: int = 50
    warmup: int = 5
    diagnose_frames: int = 4
    progress: bool = True


# ------------------------------------------------------------------ metrics

def _hand_pa_mpjpe(pred, gt, valid) -> float:
    """PA-MPJPE with each hand aligned on its own (as model evaluation reports it)."""
    errors, counts = 0.0, 0
    for hand in (slice(0, 21), slice(21, 42)):
        keep = valid[:, hand].sum(1) >= 3
        if keep.any():
            v = valid[keep][:, hand]
            errors += M.pa_mpjpe(pred[keep][:, hand], gt[keep][:, hand], v) * v.sum()
            counts += v.sum()
    return float(errors / counts) if counts else float("nan")


def task_metrics(engine: Engine, recordings: list) -> dict:
    """MPJPE, PA-MPJPE (mm) and Top-1 (fraction) of one set of graphs over recordings."""
    return metrics_from_runs([run_sequence(engine, rec) for rec in recordings], recordings)


def metrics_from_runs(runs: list, recordings: list) -> dict:
    """Gate figures from per-recording SequenceRun-like objects (joints_3d, logits)."""
    pred, gt, valid, logits, labels = [], [], [], [], []
    for run, rec in zip(runs, recordings):
        pred.append(run.joints_3d)
        gt.append(rec.joints_3d[:len(run.joints_3d)])
        valid.append(rec.valid_3d[:len(run.joints_3d)])
        logits.append(run.logits)
        labels.append(rec.gesture)
    pred, gt, valid = np.concatenate(pred), np.concatenate(gt), np.concatenate(valid)
    if not np.isfinite(pred).all():
        mpjpe = pa = float("inf")
    else:
        mpjpe, pa = M.mpjpe(pred, gt, valid), _hand_pa_mpjpe(pred, gt, valid)
    logits = np.stack(logits)
    top1 = M.top1_accuracy(np.nan_to_num(logits, nan=-np.inf), np.array(labels)) if np.isfinite(logits).any() else 0.0
    return {"mpjpe_mm": float(mpjpe), "pa_mpjpe_mm": float(pa), "top1": float(top1),
            "sequences": len(recordings), "frames": int(len(pred)),
            "top1_resolution_points": round(100.0 / len(recordings), 3)}


class Evaluator:
    """Gate figures of a mix of graphs (graph -> ONNX path; missing graphs run FP32).

    The FP32 runs are kept (poses and refined keypoints only, a few kB per sequence), so
    a mix that changes only the classifier re-runs only the classifier; the first run also
    keeps its graph feeds (`fp32_runs[0].feeds`), the inputs the layer diagnosis replays.
    """

    def __init__(self, fp32: "fmt.Bundle", recordings: list):
        self.fp32, self.recordings = fp32, recordings
        engine = Engine(fp32)
        self.fp32_runs = [run_sequence(engine, rec, keep_feeds=i == 0) for i, rec in enumerate(recordings)]
        self.fp32_metrics = metrics_from_runs(self.fp32_runs, recordings)

    def metrics(self, paths: dict) -> dict:
        engine = Engine(self.fp32, {g: session(p) for g, p in paths.items()})
        if set(paths) <= {"classifier"}:
            runs = [SequenceRun(r.joints_3d, r.keypoints_2d_refined, r.confidence,
                                classify(engine, r.keypoints_2d_refined, r.confidence))
                    for r in self.fp32_runs]
            return metrics_from_runs(runs, self.recordings)
        return task_metrics(engine, self.recordings)


# ------------------------------------------------------------------ latency

def _percentiles(times_ms: list[float]) -> dict:
    """p50 / p90 / p99 (ms, 3 decimals) and the number of runs of a list of call times in ms."""
    p50, p90, p99 = np.percentile(times_ms, [50, 90, 99])
    return {"p50": round(float(p50), 3), "p90": round(float(p90), 3), "p99": round(float(p99), 3),
            "runs": len(times_ms)}


def host_latency_interleaved(path_sets: dict, fp32_inputs: dict, runs: int, warmup: int) -> dict:
    """ms per call on one CPU thread, per graph and per frame (backbone + refiner), of several
    variants (name -> graph -> path): p50 / p90 / p99 over `runs` after `warmup`. The variants
    run round-robin one run at a time, so a change of load on a shared host reaches every
    variant alike."""
    sess = {n: {g: session(p[g]) for g in GRAPHS} for n, p in path_sets.items()}
    chains = {n: {**{g: [s[g]] for g in GRAPHS}, "frame": [s["backbone"], s["refiner"]]} for n, s in sess.items()}
    feeds = {**{g: [fp32_inputs[g]] for g in GRAPHS}, "frame": [fp32_inputs["backbone"], fp32_inputs["refiner"]]}
    times = {n: {k: [] for k in feeds} for n in path_sets}
    for i in range(warmup + runs):
        for n in path_sets:
            for k in feeds:
                t0 = time.perf_counter()
                for s, f in zip(chains[n][k], feeds[k]):
                    s.run(None, f)
                if i >= warmup:
                    times[n][k].append((time.perf_counter() - t0) * 1e3)
    return {n: {k: _percentiles(t) for k, t in times[n].items()} for n in path_sets}


# ------------------------------------------------------------------ bundle helpers

def conformance_inputs(root: Path, manifest: dict, graph: str) -> tuple[str, list[dict]]:
    """The FP32 vectors' file (relative) and their feeds, one dict per sample."""
    entry = fmt.graph_entry(manifest, fmt.FP32, graph)["conformance"]
    names = [s["name"] for s in manifest["graphs"][graph]["inputs"]]
    arrays = fmt.read_vectors(root / entry["file"], [f"in.{n}" for n in names])
    return entry["file"], fmt.feeds(arrays, names)


def write_variant_vectors(path: Path, graph_path: Path, inputs_rel: str, feeds: list[dict], outputs: list[dict]) -> dict:
    """The variant's own outputs on the FP32 inputs; tolerances as the export rule sets them."""
    sess = session(graph_path)
    names = [o["name"] for o in outputs]
    got = [sess.run(names, f) for f in feeds]
    arrays, tolerances = {}, {}
    for k, spec in enumerate(outputs):
        ref = np.stack([g[k] for g in got])
        arrays[f"out.{spec['name']}"] = ref
        tolerances[spec["name"]] = fmt.output_tolerance(spec.get("unit", ""), ref)[1]
    fmt.write_vectors(path, arrays)
    return {"file": path.as_posix(), "inputs": inputs_rel, "samples": len(feeds), "tolerances": tolerances}


# ------------------------------------------------------------------ the tool

class _Builder:
    """Builds one variant's graphs into a work folder, with per-graph extra float layers."""

    def __init__(self, name: str, work: Path, pre: dict, kept: dict, readers: dict, method: str, fp32_paths: dict):
        self.name, self.work, self.pre, self.kept, self.readers, self.method = name, work, pre, kept, readers, method
        self.fp32_paths = fp32_paths
        self.extra = {g: [] for g in GRAPHS}
        self.fp32_graphs: dict[str, str] = {}  # graph -> why the whole graph stays FP32 (a mixed variant)
        self.fp16_blocked = {}
        (work / name).mkdir(parents=True, exist_ok=True)

    def path(self, graph: str) -> Path:
        return self.work / self.name / f"{graph}.onnx"

    def keep_fp32(self, graph: str, reason: str) -> None:
        self.fp32_graphs[graph] = reason
        self.extra[graph] = []
        self.fp16_blocked.pop(graph, None)
        shutil.copyfile(self.fp32_paths[graph], self.path(graph))

    def recipe(self, graph: str) -> str:
        return "fp32" if graph in self.fp32_graphs else RECIPES[self.name][graph]

    def build(self, graph: str) -> None:
        recipe = RECIPES[self.name][graph]
        exclude = set(self.kept[graph]) | set(self.extra[graph])
        if recipe == "int8_static":
            V.static_int8(self.pre[graph], self.path(graph), self.readers[graph], self.method, exclude)
        elif recipe == "int8_dynamic":
            V.dynamic_int8(self.pre[graph], self.path(graph), exclude)
        else:
            self.fp16_blocked[graph] = V.fp16(self.pre[graph], self.path(graph), exclude)

    def candidates(self, graph: str, model: onnx.ModelProto) -> set[str]:
        """Nodes that could go back to float: quantized ones for INT8, any compute node for FP16."""
        skip = set(self.kept[graph]) | set(self.extra[graph])
        if RECIPES[self.name][graph] == "fp16":
            return {n.name for n in model.graph.node if n.op_type not in diagnose.SHAPE_OPS and n.name not in skip}
        ops = V.QUANTIZED_OP_TYPES if RECIPES[self.name][graph] == "int8_static" else ("MatMul", "Gemm")
        return {n.name for n in model.graph.node if n.op_type in ops and n.name not in skip}


def _cost(result: dict, gate: Gate) -> float:
    """How far a gate result is from its limits, in units of the allowed change (>1: fails)."""
    d, drop = result["mpjpe_increase_mm"], result["top1_drop_points"]
    if not math.isfinite(d):
        return math.inf
    return max(d / max(gate.max_mpjpe_increase_mm, 1e-9), drop / max(gate.max_top1_drop, 1e-9))


def _describe(result: dict) -> str:
    return (f"MPJPE {result['mpjpe_mm']:.2f} mm ({result['mpjpe_increase_mm']:+.2f}), "
            f"Top-1 {100 * result['top1']:.1f} % ({-result['top1_drop_points']:+.1f} points)")


def attribute(builder: _Builder, gate: Gate, evaluator: Evaluator, log) -> dict:
    """Per graph, the gate result with only that graph taken from the variant (others FP32)."""
    out = {}
    for g in GRAPHS:
        if builder.recipe(g) == "fp32":
            continue
        out[g] = gate.check(evaluator.fp32_metrics, evaluator.metrics({g: builder.path(g)}))
        log(f"{builder.name}: {g} alone: {_describe(out[g])} -> {'PASS' if out[g]['passed'] else 'FAIL'}")
    return out


def _gate_and_fix(builder: _Builder, gate: Gate, evaluator: Evaluator, diag_feeds: dict,
                  max_layers: int, log) -> tuple[dict, list, dict]:
    """Gate the variant; when it fails, find the graph(s) that cost the accuracy and mend them.

    1. each graph quantized alone (the others FP32) is gated: a graph that fails alone is
       responsible; when every graph passes alone but the whole fails, the costliest one is;
    2. in a responsible graph the layer adding the most error (float vs quantized run of the
       graph on its own FP32 inputs) goes back to float and the graph alone is re-gated,
       until it passes or `max_layers` layers (over all graphs) are spent;
    3. a responsible graph that still fails alone stays FP32 (a mixed variant);
    4. while the whole still fails, the costliest remaining graph is mended the same way
       against the whole variant's gate (graphs that each cost one sequence can add up).
    Returns the final gate result, the layers returned to float and the attribution.
    """
    paths = lambda: {g: builder.path(g) for g in GRAPHS}  # noqa: E731
    result = gate.check(evaluator.fp32_metrics, evaluator.metrics(paths()))
    log(f"{builder.name}: {_describe(result)} -> {'PASS' if result['passed'] else 'FAIL'}")
    if result["passed"]:
        return result, [], {}
    attribution = attribute(builder, gate, evaluator, log)
    responsible = [g for g, r in attribution.items() if not r["passed"]]
    responsible.sort(key=lambda g: _cost(attribution[g], gate), reverse=True)
    blamed, done = [], set()
    while not result["passed"]:
        # Graphs failing alone first (each mended until it passes alone); then, while the
        # whole still fails, the costliest remaining graph, mended until the whole passes.
        left = [g for g in responsible if g not in done] or sorted(
            (g for g in attribution if g not in done and g not in builder.fp32_graphs),
            key=lambda g: _cost(attribution[g], gate), reverse=True)
        if not left:
            break
        g = left[0]
        done.add(g)
        whole = attribution[g]["passed"]
        check = lambda: gate.check(evaluator.fp32_metrics,  # noqa: E731
                                   evaluator.metrics(paths() if whole else {g: builder.path(g)}))
        current = result if whole else attribution[g]
        model = onnx.load(str(builder.pre[g]))
        while not current["passed"] and len(blamed) < max_layers:
            cands = builder.candidates(g, model)
            found = [b for b in diagnose.blame(g, builder.pre[g], builder.path(g), diag_feeds[g], cands)
                     if b.added > 0 or math.isinf(b.error)] if cands else []
            if not found:
                log(f"{builder.name}: {g}: no diverging layer left to return to float")
                break
            worst = found[0]
            log(f"{builder.name}: returning {g}:{worst.node} ({worst.op_type}) to float "
                f"(relative error {worst.error:.3g}, added {worst.added:.3g})")
            builder.extra[g].append(worst.node)
            blamed.append(worst)
            builder.build(g)
            current = check()
            log(f"{builder.name}: {g}{'' if whole else ' alone'}: {_describe(current)} -> "
                f"{'PASS' if current['passed'] else 'FAIL'}")
            attribution[g]["after_float_layers"] = {k: current[k] for k in
                                                    ("mpjpe_increase_mm", "top1_drop_points", "passed")}
        if not current["passed"]:
            reason = (f"{RECIPES[builder.name][g]} of this graph " + ("" if whole else "alone ")
                      + f"fails the gate ({_describe(current)}, {len(builder.extra[g])} layer(s) returned to float)")
            log(f"{builder.name}: {g} stays FP32: {reason}")
            builder.keep_fp32(g, reason)
            blamed = [x for x in blamed if x.graph != g]
        result = gate.check(evaluator.fp32_metrics, evaluator.metrics(paths()))
        log(f"{builder.name}: {_describe(result)} -> {'PASS' if result['passed'] else 'FAIL'}")
    if len(builder.fp32_graphs) == len(GRAPHS):
        result = {**result, "passed": False, "note": "every graph had to stay FP32: no variant"}
    return result, blamed, attribution


def quantize_bundle(bundle: str | Path, options: Options = Options(), log=print) -> dict:
    """Add the variants of `options.precision` to the bundle; return the updated manifest.

    Raises CalibrationDataError when there is nothing to calibrate on, GateError (after
    writing the variants that passed) when a variant fails the gate.
    """
    root = Path(bundle)
    fp32 = fmt.open_bundle(root)  # verifies every file first
    manifest = fp32.manifest
    if options.precision not in PRECISIONS:
        raise QuantizeError(f"--precision: {options.precision!r} is not one of {', '.join(PRECISIONS)}")
    if options.calibration_method not in V.METHODS:
        raise QuantizeError(f"--calibration-method: {options.calibration_method!r} is not one of {', '.join(V.METHODS)}")
    if options.runs < 50:
        raise QuantizeError(f"--runs: at least 50 runs are needed for p99, got {options.runs}")
    dataset = load_dataset(options.data)
    calib_names = subsample(dataset.names(options.split, "train"), options.calibration_sequences) \
        if options.calibration_sequences > 0 else []
    if not calib_names:
        raise CalibrationDataError(f"calibration: no samples: --calibration-sequences {options.calibration_sequences} "
                                   f"selects no sequence of {options.data} split {options.split}/train")
    test_names = dataset.names(options.split, "test")
    if options.gate_sequences <= 0 or not test_names:
        raise QuantizeError(f"--gate-sequences {options.gate_sequences}: the gate needs at least one sequence of "
                            f"{options.data} split {options.split}/test ({len(test_names)} available)")
    gate_names = subsample(test_names, options.gate_sequences)
    fp32_paths = {g: root / fmt.graph_entry(manifest, fmt.FP32, g)["file"] for g in GRAPHS}
    fp32_bytes = {g: p.read_bytes() for g, p in fp32_paths.items()}

    log(f"calibration data: {len(calib_names)} {options.split}/train sequences; "
        f"gate: {len(gate_names)} of {len(test_names)} {options.split}/test sequences")
    feeds = {g: [] for g in GRAPHS}
    for name in calib_names:
        run = run_sequence(Engine(fp32), load_recording(dataset, name, fp32.preprocessing), keep_feeds=True)
        for g in GRAPHS:
            feeds[g] += run.feeds[g]
    feeds = {g: subsample(f, options.calibration_frames) for g, f in feeds.items()}
    in_names = {g: [s["name"] for s in manifest["graphs"][g]["inputs"]] for g in GRAPHS}
    readers = {g: FeedReader(g, feeds[g], in_names[g], options.progress) for g in GRAPHS}

    recordings = [load_recording(dataset, n, fp32.preprocessing) for n in gate_names]
    evaluator = Evaluator(fp32, recordings)
    fp32_metrics = evaluator.fp32_metrics
    log(f"fp32: MPJPE {fp32_metrics['mpjpe_mm']:.2f} mm, PA-MPJPE {fp32_metrics['pa_mpjpe_mm']:.2f} mm, "
        f"Top-1 {100 * fp32_metrics['top1']:.1f} % over {fp32_metrics['frames']} frames")
    diag_feeds = {g: subsample(evaluator.fp32_runs[0].feeds[g], options.diagnose_frames) for g in GRAPHS}

    conf_inputs = {g: conformance_inputs(root, manifest, g) for g in GRAPHS}
    bench_inputs = {g: conf_inputs[g][1][0] for g in GRAPHS}
    work = Path(tempfile.mkdtemp(dir=root.parent, prefix=f".{root.name}.quantize-"))
    try:
        pre, pre_models, kept = {}, {}, {"int8": {}, "fp16": {}}
        for g in GRAPHS:
            pre[g] = _checked_preprocess(fp32_paths[g], fp32.sessions[g], work / f"{g}.pre.onnx", conf_inputs[g][1][:2], log)
            pre_models[g] = onnx.load(str(pre[g]))
            for kind in kept:
                kept[kind][g] = V.float_kept_nodes(pre_models[g], g, kind)
        results, rejected = {}, {}
        for name in PRECISIONS[options.precision]:
            builder = _Builder(name, work, pre, kept["fp16" if name == "fp16" else "int8"], readers,
                               options.calibration_method, fp32_paths)
            for g in GRAPHS:
                builder.build(g)
            gate_result, blamed, attribution = _gate_and_fix(builder, options.gate, evaluator, diag_feeds,
                                                             options.max_float_layers, log)
            entry = {"builder": builder, "gate": gate_result, "blamed": blamed, "attribution": attribution}
            (results if gate_result["passed"] else rejected)[name] = entry
        everything = {**results, **rejected}  # rejected ones too: what they would have cost
        timed = host_latency_interleaved({"fp32": fp32_paths, **{n: {g: e["builder"].path(g) for g in GRAPHS}
                                                                  for n, e in everything.items()}},
                                         bench_inputs, options.runs, options.warmup)
        fp32_latency = timed["fp32"]
        for name, entry in everything.items():
            entry["latency"] = timed[name]
        manifest = _record(root, manifest, results, rejected, pre_models, conf_inputs, fp32_metrics,
                           fp32_latency, options, calib_names, gate_names, len(test_names), feeds)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for g, p in fp32_paths.items():  # the promise: FP32 graphs untouched
        if p.read_bytes() != fp32_bytes[g]:
            raise QuantizeError(f"{p}: FP32 graph changed during quantization")
    log(format_table(manifest))
    if rejected:
        raise GateError(_gate_message(rejected, options.gate, fp32_metrics), manifest["quantization"]["rejected"])
    return manifest


def _checked_preprocess(src: Path, src_session, dst: Path, feeds: list[dict], log) -> Path:
    """Pre-processed graph if it reproduces the original (run by `src_session`) on the
    conformance inputs, else the original."""
    try:
        V.preprocess(src, dst)
        a, b = src_session, session(dst)
        for f in feeds:
            for x, y in zip(a.run(None, f), b.run(None, f)):
                if not np.allclose(x, y, rtol=1e-5, atol=1e-5, equal_nan=True):
                    raise QuantizeError("pre-processed graph differs from the original")
        return dst
    except Exception as err:  # noqa: BLE001 - any failure of the optional pass falls back to the original
        log(f"{src.name}: quantization pre-processing skipped ({type(err).__name__}: {err})")
        shutil.copyfile(src, dst)
        return dst


def _gate_message(rejected: dict, gate: Gate, fp32: dict) -> str:
    n = fp32["sequences"]
    step = 100.0 / n
    lines = [f"gate failed (allowed: MPJPE +{gate.max_mpjpe_increase_mm} mm, Top-1 -{gate.max_top1_drop} points; "
             f"fp32 MPJPE {fp32['mpjpe_mm']:.2f} mm, Top-1 {100 * fp32['top1']:.1f} % over {n} sequences, "
             f"Top-1 resolution {step:.2f} points):"]
    if gate.max_top1_drop < step:
        lines.append(f"  note: the allowed Top-1 drop ({gate.max_top1_drop} points) is below one sequence's worth "
                     f"({step:.2f} points): no gate sequence may change its gesture; run more sequences "
                     f"(--gate-sequences >= {math.ceil(100.0 / gate.max_top1_drop)}) to allow one")
    for name, e in rejected.items():
        r = e["gate"]
        lines.append(f"  {name}: MPJPE {r['mpjpe_mm']:.2f} mm ({r['mpjpe_increase_mm']:+.2f} mm), "
                     f"PA-MPJPE {r['pa_mpjpe_mm']:.2f} mm ({r['pa_mpjpe_increase_mm']:+.2f}), "
                     f"Top-1 {100 * r['top1']:.1f} % ({-r['top1_drop_points']:+.1f} points); "
                     f"layers returned to float: {len(e['blamed'])}"
                     + (f"; graphs kept FP32: {', '.join(e['builder'].fp32_graphs)}" if e["builder"].fp32_graphs else "")
                     + "".join(f"; {g} alone {r['mpjpe_increase_mm']:+.2f} mm / {-r['top1_drop_points']:+.1f} points"
                               for g, r in e["attribution"].items()))
    return "\n".join(lines)


def _precision_label(recipe: str, method: str) -> str:
    return {"fp32": "fp32 (the bundle's FP32 graph: its quantization alone fails the gate)",
            "int8_static": f"int8 static QDQ, per-channel s8 weights, u8 activations, {method} calibration",
            "int8_dynamic": "int8 dynamic (MatMul/Gemm weights s8, activations at run time)",
            "fp16": "fp16 (float32 inputs/outputs)"}[recipe]


def _record(root, manifest, results, rejected, pre_models, conf_inputs, fp32_metrics, fp32_latency, options,
            calib_names, gate_names, test_total, feeds) -> dict:
    manifest = json.loads(json.dumps(manifest))
    variants = manifest["variants"]
    for name in list(results) + list(rejected):  # a rerun replaces earlier results of the same name
        variants.pop(name, None)
        shutil.rmtree(root / name, ignore_errors=True)
        shutil.rmtree(root / "conformance" / name, ignore_errors=True)
    fp32_size = sum((root / fmt.graph_entry(manifest, fmt.FP32, g)["file"]).stat().st_size for g in GRAPHS)
    for name, e in results.items():
        b = e["builder"]
        graphs = {}
        for g in GRAPHS:
            rel = f"{name}/{g}.onnx"
            with atomic_path(root / rel) as tmp:
                shutil.copyfile(b.path(g), tmp)
            if g in b.fp32_graphs:
                kept_summary = {"whole graph FP32": {"reason": b.fp32_graphs[g]}}
            else:
                kept_summary = V.summarize_kept(b.kept[g], pre_models[g])
            if b.fp16_blocked.get(g):
                kept_summary["no FP16 kernel in ONNX Runtime CPU"] = {"op_types": b.fp16_blocked[g]}
            recipe = b.recipe(g)
            vec = write_variant_vectors(root / "conformance" / name / f"{g}.npz", root / rel, conf_inputs[g][0],
                                        conf_inputs[g][1], manifest["graphs"][g]["outputs"])
            vec["file"] = f"conformance/{name}/{g}.npz"
            graphs[g] = {"file": rel, "precision": "fp32" if recipe == "fp32" else recipe.split("_")[0],
                         "recipe": _precision_label(recipe, options.calibration_method), "sha256": "",
                         "bytes": (root / rel).stat().st_size, "kept_float": kept_summary,
                         "layers_returned_to_float": b.extra[g], "conformance": vec}
            if g in e["attribution"]:
                graphs[g]["gate_alone"] = {k: e["attribution"][g][k] for k in
                                           ("mpjpe_increase_mm", "top1_drop_points", "passed")}
                if "after_float_layers" in e["attribution"][g]:
                    graphs[g]["gate_alone"]["after_float_layers"] = e["attribution"][g]["after_float_layers"]
        size = sum(v["bytes"] for v in graphs.values())
        lat = e["latency"]
        slower = {k: lat[k]["p50"] > fp32_latency[k]["p50"] for k in ("frame",) + GRAPHS}
        variants[name] = {
            "precision": "fp16" if name == "fp16" else "int8", "graphs": graphs,
            "quantized_op_types": list(V.QUANTIZED_OP_TYPES) if "int8" in name else "all float ops",
            "layers_returned_to_float": [x.as_dict() for x in e["blamed"]],
            "mixed": bool(b.fp32_graphs), "graphs_kept_fp32": dict(b.fp32_graphs),
            "size_bytes": size, "size_vs_fp32": round(size / fp32_size, 3),
            "gate": e["gate"], "latency_ms": lat,
            "slower_than_fp32": bool(slower["frame"] or slower["classifier"]), "slower_than_fp32_per_graph": slower,
        }
    manifest["choice"], manifest["choice_reasons"] = choose(variants)
    manifest["quantization"] = {
        "data": str(options.data), "split": options.split,
        "calibration": {"method": options.calibration_method, "sequences": len(calib_names),
                        "samples": {g: len(f) for g, f in feeds.items()}},
        "gate": {"max_mpjpe_increase_mm": options.gate.max_mpjpe_increase_mm,
                 "max_top1_drop_points": options.gate.max_top1_drop,
                 "sequences": len(gate_names), "of_sequences": test_total, "frames": fp32_metrics["frames"],
                 "top1_resolution_points": round(100.0 / len(gate_names), 3),
                 "max_float_layers": options.max_float_layers},
        "fp32": {"gate": fp32_metrics, "latency_ms": fp32_latency, "size_bytes": fp32_size},
        "host": {"machine": platform.machine(), "processor": platform.processor() or None,
                 "cpu_count": os.cpu_count(), "intra_op_threads": 1, "onnxruntime": onnxruntime.__version__,
                 "load_average": [round(x, 2) for x in os.getloadavg()], "warmup": options.warmup, "runs": options.runs},
        "rejected": {n: {"gate": e["gate"], "layers_returned_to_float": [x.as_dict() for x in e["blamed"]],
                         "graphs_kept_fp32": dict(e["builder"].fp32_graphs),
                         "attribution": {g: {k: r[k] for k in ("mpjpe_increase_mm", "top1_drop_points", "passed")}
                                         for g, r in e["attribution"].items()},
                         "size_bytes": sum(e["builder"].path(g).stat().st_size for g in GRAPHS),
                         "latency_ms": e["latency"], "files": "not written (failed the gate)"}
                     for n, e in rejected.items()},
    }
    return fmt.write_manifest(root, manifest)


def choose(variants: dict) -> tuple[dict, dict]:
    """The variant per target unit, and why. cpu: the passing variant with the fastest frame
    on this host among those not slower than FP32, else FP32; npu: a passing variant whose
    every graph is static INT8 (an integer NPU runs nothing else), else none; gpu: a passing
    all-FP16 variant, else FP32."""
    passed = {n: v for n, v in variants.items() if n != fmt.FP32 and v["gate"]["passed"]}
    fast = [n for n, v in passed.items() if not v["slower_than_fp32"]]
    cpu = min(fast, key=lambda n: passed[n]["latency_ms"]["frame"]["p50"]) if fast else fmt.FP32
    integer = [n for n, v in passed.items()
               if all(g.get("recipe", "").startswith("int8 static") for g in v["graphs"].values())]
    half = [n for n, v in passed.items() if all(g["precision"] == "fp16" for g in v["graphs"].values())]
    reasons = {
        "cpu": (f"{cpu}: passes the gate, fastest frame on this host" if cpu != fmt.FP32 else
                "fp32: no passing variant is faster than FP32 on this host"),
        "npu": (f"{integer[0]}: passes the gate with every graph static INT8" if integer else
                "none: no variant with every graph static INT8 passes the gate"),
        "gpu": f"{half[0]}: passes the gate, all FP16" if half else "fp32: no all-FP16 variant passes the gate",
    }
    return {"cpu": cpu, "npu": integer[0] if integer else None, "gpu": half[0] if half else fmt.FP32}, reasons


def _float_note(v: dict) -> str:
    """'2 layers' plus the graphs a mixed variant keeps FP32."""
    note = f"{len(v['layers_returned_to_float'])} layers"
    if v.get("graphs_kept_fp32"):
        note += f"; FP32 graphs: {', '.join(v['graphs_kept_fp32'])}"
    return note


def format_table(manifest: dict) -> str:
    """One line per variant (FP32 first): gate figures, size, frame latency, CPU verdict."""
    q = manifest.get("quantization", {})
    fp = q.get("fp32", {})
    head = (f"{'variant':<13}{'MPJPE mm':>13}{'PA-MPJPE':>13}{'Top-1 %':>13}{'size MB':>12}"
            f"{'frame p50/p90/p99 ms':>24}  {'gate':<5}{'CPU':<12}float layers")
    lines = [head]

    def row(name, g, size, ratio, lat, gate, cpu, layers):
        d = lambda k: f"({g[k]:+.2f})" if k in g else ""  # noqa: E731
        top = f"{100 * g['top1']:.1f}" + (f"({-g['top1_drop_points']:+.1f})" if "top1_drop_points" in g else "")
        lat_s = f"{lat['p50']:.1f}/{lat['p90']:.1f}/{lat['p99']:.1f}" if lat else "-"
        lines.append(f"{name:<13}{g['mpjpe_mm']:>7.2f}{d('mpjpe_increase_mm'):>6}{g['pa_mpjpe_mm']:>7.2f}"
                     f"{d('pa_mpjpe_increase_mm'):>6}{top:>13}{size / 1e6:>7.2f}{ratio:>5}{lat_s:>24}  {gate:<5}"
                     f"{cpu:<12}{layers}")
    if fp:
        row("fp32", fp["gate"], fp["size_bytes"], "", fp["latency_ms"]["frame"], "-",
            "chosen" if manifest["choice"]["cpu"] == fmt.FP32 else "", "")
    for name, v in manifest.get("variants", {}).items():
        if name == fmt.FP32:
            continue
        cpu = "chosen" if manifest["choice"]["cpu"] == name else ("slower" if v["slower_than_fp32"] else "")
        row(name, v["gate"], v["size_bytes"], f"x{v['size_vs_fp32']:.2f}", v["latency_ms"]["frame"],
            "PASS" if v["gate"]["passed"] else "FAIL", cpu, _float_note(v))
    for name, v in q.get("rejected", {}).items():
        row(name, v["gate"], v.get("size_bytes", 0), f"x{v.get('size_bytes', 0) / fp['size_bytes']:.2f}" if fp else "",
            v.get("latency_ms", {}).get("frame"), "FAIL", "rejected", _float_note(v))
    lines.append(f"gate: {q.get('gate', {}).get('sequences')} of {q.get('gate', {}).get('of_sequences')} "
                 f"{q.get('split')}/test sequences (Top-1 resolution {q.get('gate', {}).get('top1_resolution_points')}"
                 f" points); latency on 1 thread, load average "
                 f"{q.get('host', {}).get('load_average')}")
    return "\n".join(lines)


