"""`quantize_bundle`: build variants, gate them on the task, diagnose failures, time them,
record everything in the bundle.

Variants (graph -> recipe; `variants.py` builds them):
- int8_static:  all three static QDQ, every op but the float islands, U8 activations with
                U16 where 8 bits are too coarse, per-channel 7-bit S8 weights;
- w8a16:        the same with every activation U16;
- npu_qdq:      all three by ONNX Runtime's QNN configuration (QNN w8a16);
- int8_dynamic: backbone as int8_static; refiner and classifier dynamic INT8 (MatMul / Gemm);
- fp16:         all three FP16 with float32 inputs and outputs.
The gate (`gate.py`, statistics in `hands.stats`) compares each with FP32 on the same held-out
sequences: paired bounds, PASS / FAIL / INCONCLUSIVE, more sequences while inconclusive.
Files: <variant>/<graph>.onnx, conformance/<variant>/<graph>.npz (the variant's own outputs on
the FP32 vectors' inputs, which it references). FP32 files are never rewritten. Each passing
variant becomes a `variants.<name>` entry of the manifest (`bundle.manifest`), and `choice`
names the variant per target unit: cpu the fastest passing one not slower than FP32 on this
host, npu a passing variant whose every graph is static integer QDQ, gpu a passing FP16 one.
"""

from __future__ import annotations

import shutil
import tempfile
import time
from pathlib import Path

import numpy as np
import onnx
import onnxruntime

import bundle as fmt
from bundle import Engine
from bundle import make_session as session
from dataset import load_dataset
from hands import stats

from . import gate as G
from . import variants as V
from .calib import FeedReader, subsample
from .errors import CalibrationDataError, GateError, QuantizeError
from .evaluation import Evaluator, gate_order
from .latency import host_latency_interleaved
from .options import GRAPHS, Options, PRECISIONS, RECIPES
from .pipeline import load_recording, run_sequence
from .record import _gate_message, _record, _top1_note, format_table
from .repair import STATIC, _Builder, _gate_and_fix
from .vectors import conformance_inputs


def variant_names(precision: str) -> list[str]:
    """The variants of a --precision value: one of PRECISIONS or a comma-separated list of
    them (e.g. "int8,npu"), in order, each once. npu_qdq needs ONNX Runtime's QNN
    quantization configuration."""
    names = []
    for part in (p.strip() for p in precision.split(",")):
        if part not in PRECISIONS:
            raise QuantizeError(f"--precision: {part!r} is not one of {', '.join(PRECISIONS)} (or a comma-separated list)")
        names += [n for n in PRECISIONS[part] if n not in names]
    if "npu_qdq" in names and not V.qnn_available():
        raise QuantizeError("--precision: npu_qdq needs onnxruntime.quantization.execution_providers.qnn, which this "
                            f"ONNX Runtime {onnxruntime.__version__} lacks")
    return names


def quantize_bundle(bundle: str | Path, options: Options = Options(), log=print) -> dict:
    """Add the variants of `options.precision` to the bundle; return the updated manifest.

    Raises CalibrationDataError when there is nothing to calibrate on, GateError (after
    writing the variants that passed) when a variant fails the gate.
    """
    root = Path(bundle)
    started = time.perf_counter()
    log = (lambda msg, _log=log: _log(f"[{time.perf_counter() - started:5.0f} s] {msg}"))
    fp32 = fmt.open_bundle(root)  # verifies every file first
    manifest = fp32.manifest
    names = variant_names(options.precision)
    if options.calibration_method not in V.METHODS:
        raise QuantizeError(f"--calibration-method: {options.calibration_method!r} is not one of {', '.join(V.METHODS)}")
    if not 0.5 <= options.gate.confidence < 1.0:
        raise QuantizeError(f"--confidence: {options.gate.confidence} is not in [0.5, 1)")
    if options.gate.top1_bounds not in ("exact", "score"):
        raise QuantizeError(f"--top1-bounds: {options.gate.top1_bounds!r} is not one of exact, score")
    if options.gate.resamples < 100:
        raise QuantizeError(f"--bootstrap-resamples: at least 100, got {options.gate.resamples}")
    if options.max_gate_sequences is not None and options.max_gate_sequences <= 0:
        raise QuantizeError(f"--max-gate-sequences: must be positive, got {options.max_gate_sequences}")
    for key, allowed in (("activations", ("mixed", "u8", "u16")), ("weights", ("per-channel", "per-tensor")),
                         ("weight_bits", (7, 8)), ("quantize_ops", ("all", "conv"))):
        if getattr(options, key) not in allowed:
            raise QuantizeError(f"--{key.replace('_', '-')}: {getattr(options, key)!r} is not one of "
                                f"{', '.join(map(str, allowed))}")
    if not options.graphs or set(options.graphs) - set(GRAPHS):
        raise QuantizeError(f"--graphs: {','.join(options.graphs)!r} must name some of {', '.join(GRAPHS)}")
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
    gate_names = gate_order(test_names, options.gate.seed)
    if options.max_gate_sequences:
        gate_names = gate_names[:options.max_gate_sequences]
    fp32_paths = {g: root / fmt.graph_entry(manifest, fmt.FP32, g)["file"] for g in GRAPHS}
    fp32_bytes = {g: p.read_bytes() for g, p in fp32_paths.items()}

    looks = stats.looks(options.gate_sequences, len(gate_names))
    log(f"calibration data: {len(calib_names)} {options.split}/train sequences; gate: {options.split}/test "
        f"sequences, looks at {looks} of {len(test_names)}, {100 * options.gate.confidence:g} % one-sided bounds "
        f"(each look at alpha {(1 - options.gate.confidence) / len(looks):.4g})")
    feeds = {g: [] for g in GRAPHS}
    for name in calib_names:
        run = run_sequence(Engine(fp32), load_recording(dataset, name, fp32.preprocessing), keep_feeds=True)
        for g in GRAPHS:
            feeds[g] += run.feeds[g]
    feeds = {g: subsample(f, options.calibration_frames) for g, f in feeds.items()}
    in_names = {g: [s["name"] for s in manifest["graphs"][g]["inputs"]] for g in GRAPHS}
    readers = {g: FeedReader(g, feeds[g], in_names[g], options.progress) for g in GRAPHS}

    evaluator = Evaluator(fp32, gate_names, lambda n: load_recording(dataset, n, fp32.preprocessing),
                          options.gate_sequences, options.gate, options.workers)
    fp32_metrics = evaluator.fp32_metrics
    log(f"fp32: MPJPE {fp32_metrics['mpjpe_mm']:.2f} mm, PA-MPJPE {fp32_metrics['pa_mpjpe_mm']:.2f} mm, "
        f"Top-1 {100 * fp32_metrics['top1']:.1f} % over {fp32_metrics['sequences']} sequences, "
        f"{fp32_metrics['frames']} frames")
    if not evaluator.top1_attainable():
        log(f"warning: {_top1_note(options.gate, len(gate_names), len(looks))}; every variant can at best be "
            "INCONCLUSIVE, and none is repaired")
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
        calibrations = {g: V.Calibration(pre_models[g], readers[g], options.calibration_method,
                                         work / f"{g}.calibration.json")
                        for g in GRAPHS if g in options.graphs and any(RECIPES[n][g] in STATIC for n in names)}
        log(f"calibrated {', '.join(calibrations)} ({options.calibration_method}, "
            f"{', '.join(str(len(readers[g])) for g in calibrations)} samples)")
        results, rejected = {}, {}
        for name in names:
            builder = _Builder(name, work, pre, kept["fp16" if name == "fp16" else "int8"], calibrations, fp32_paths,
                               options)
            for g in GRAPHS:
                if g in options.graphs:
                    builder.build(g)
                else:
                    builder.keep_fp32(g, f"not quantized (--graphs {','.join(options.graphs)})")
            if options.repair:
                gate_result, blamed, attribution = _gate_and_fix(builder, evaluator, diag_feeds,
                                                                 options.max_float_layers, log)
            else:
                gate_result, blamed, attribution = evaluator.check({g: builder.path(g) for g in GRAPHS}), [], {}
                log(f"{name}: {G.describe(gate_result)} (no repair)")
            entry = {"builder": builder, "gate": gate_result, "blamed": blamed, "attribution": attribution}
            (results if gate_result["passed"] else rejected)[name] = entry
        everything = {**results, **rejected}  # rejected ones too: what they would have cost
        timed = host_latency_interleaved({"fp32": fp32_paths, **{n: {g: e["builder"].path(g) for g in GRAPHS}
                                                                  for n, e in everything.items()}},
                                         bench_inputs, options.runs, options.warmup)
        fp32_latency = timed["fp32"]
        for name, entry in everything.items():
            entry["latency"] = timed[name]
        fp32_metrics = evaluator.fp32_metrics  # every sequence a look reached
        manifest = _record(root, manifest, results, rejected, pre_models, conf_inputs, fp32_metrics,
                           fp32_latency, options, calib_names, evaluator, len(test_names), feeds)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for g, p in fp32_paths.items():  # the promise: FP32 graphs untouched
        if p.read_bytes() != fp32_bytes[g]:
            raise QuantizeError(f"{p}: FP32 graph changed during quantization")
    log(format_table(manifest))
    if rejected:
        raise GateError(_gate_message(rejected, options.gate, fp32_metrics, len(gate_names), len(looks)),
                        manifest["quantization"]["rejected"])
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
