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
from bundle import Engine, SequenceRun
from bundle import make_session as session
from common.atomic import atomic_path, file_sha256
from common.machine import cpu_model
from dataset import load_dataset
from hands import stats

from . import diagnose
from . import gate as G
from . import variants as V
from .calib import FeedReader, subsample
from .errors import CalibrationDataError, GateError, QuantizeError
from .pipeline import classify, load_recording, run_sequence, run_sequences

GRAPHS = ("backbone", "refiner", "classifier")
RECIPES = {
    "int8_static": {"backbone": "int8_static", "refiner": "int8_static", "classifier": "int8_static"},
    "w8a16": {"backbone": "w8a16", "refiner": "w8a16", "classifier": "w8a16"},
    "npu_qdq": {"backbone": "npu_qdq", "refiner": "npu_qdq", "classifier": "npu_qdq"},
    "int8_dynamic": {"backbone": "int8_static", "refiner": "int8_dynamic", "classifier": "int8_dynamic"},
    "fp16": {"backbone": "fp16", "refiner": "fp16", "classifier": "fp16"},
}
PRECISIONS = {"int8": ("int8_static", "int8_dynamic"), "static": ("int8_static",), "w8a16": ("w8a16",), "npu": ("npu_qdq",), "fp16": ("fp16",),
              "all": ("int8_static", "npu_qdq", "int8_dynamic", "fp16")}


@dataclass(frozen=True)
class Options:
    precision: str = "all"
    data: str = "data/synth"
    split: str = "heter"
    calibration_method: str = "minmax"
    calibration_sequences: int = 4
    calibration_frames: int = 64
    gate_sequences: int = 100  # the first look; INCONCLUSIVE doubles it, up to the whole split
    max_gate_sequences: int | None = None  # None: the whole held-out split
    gate: G.Gate = G.Gate()
    max_float_layers: int = 4
    repair: bool = True            # False: gate the recipes as built (no 16-bit widening, float layers, FP32 graphs)
    activations: str = "mixed"     # static INT8 activations: mixed (u8, u16 where 8-bit noise is high), u8, u16
    weights: str = "per-channel"   # static INT8 weights: per-channel or per-tensor
    weight_bits: int = 7           # 7 (reduce_range: no U8S8 saturation on x86 without VNNI) or 8
    quantize_ops: str = "all"      # all: every op QDQ (integer graph); conv: only Conv, MatMul, Gemm
    graphs: tuple = GRAPHS         # the graphs a variant quantizes; the others are FP32 copies
    runs: int = 50
    warmup: int = 5
    diagnose_frames: int = 4
    workers: int | None = None     # threads running the gate's sequences (None: one per core)
    progress: bool = True


# ------------------------------------------------------------------ metrics

def task_metrics(engine: Engine, recordings: list, workers: int | None = None) -> dict:
    """MPJPE, PA-MPJPE (mm) and Top-1 (fraction) of one set of graphs over recordings."""
    runs = run_sequences(engine.bundle, engine.sessions, recordings, workers=workers)
    return G.pooled(G.sequence_figures(runs, recordings))


def gate_order(names: list[str], seed: int = 0) -> list[str]:
    """The held-out sequences in the order the gate takes them: a fixed-seed random
    permutation, so the first n of them (every look) are a random sample of the split."""
    order = np.random.Generator(np.random.PCG64(seed)).permutation(len(names))
    return [names[i] for i in order]


class Evaluator:
    """FP32 and mixes of graphs (graph -> ONNX path; missing graphs run FP32) on the same
    held-out sequences, and the sequential gate over them.

    `names` is the whole held-out split in gate order; the first look runs `first` of them
    and each INCONCLUSIVE verdict doubles the count, up to all (`stats.looks`). Recordings
    and FP32 runs are loaded when a look first needs them and kept (poses and refined
    keypoints only, a few kB per sequence), so a mix that changes only the classifier
    re-runs only the classifier; a graph whose file is byte-equal to FP32's counts as FP32;
    per-sequence figures of a mix are cached by its files' sha256. The first FP32 run also
    keeps its graph feeds (`fp32_runs[0].feeds`), the inputs the layer diagnosis replays.
    """

    def __init__(self, fp32: fmt.Bundle, names: list[str], load, first: int, gate: G.Gate,
                 workers: int | None = None):
        if not names:
            raise QuantizeError("gate: no held-out sequences")
        self.fp32, self.names, self.load, self.gate = fp32, list(names), load, gate
        self.workers = workers
        self.looks = stats.looks(first, len(self.names))
        self.alpha = (1.0 - gate.confidence) / len(self.looks)
        # open_bundle checked the files against these
        self.fp32_sha = {g: fmt.graph_entry(fp32.manifest, fmt.FP32, g)["sha256"] for g in GRAPHS}
        self.recordings, self.fp32_runs, self._fp32 = [], [], None
        self._cache: dict = {}
        self.runs_made = 0  # sequences run through a variant (for the log)
        self._ensure(self.looks[0])

    def _ensure(self, n: int) -> None:
        if len(self.recordings) >= n:
            return
        recs = [self.load(name) for name in self.names[len(self.recordings):n]]
        runs = run_sequences(self.fp32, None, recs, keep_first_feeds=not self.fp32_runs, workers=self.workers)
        part = G.sequence_figures(runs, recs)
        self.recordings += recs
        self.fp32_runs += runs
        self._fp32 = part if self._fp32 is None else G.concat([self._fp32, part])

    @property
    def fp32_metrics(self) -> dict:
        """Pooled FP32 figures over every sequence run so far."""
        return G.pooled(self._fp32)

    def figures(self, paths: dict, n: int) -> dict:
        """Per-sequence gate figures of a mix over the first n sequences."""
        self._ensure(n)
        digests = {g: file_sha256(p) for g, p in paths.items()}
        paths = {g: Path(p) for g, p in paths.items() if digests[g] != self.fp32_sha[g]}
        if not paths:
            return G.take(self._fp32, n)
        key = tuple(sorted((g, digests[g]) for g in paths))
        have = self._cache.get(key)
        done = 0 if have is None else len(have["correct"])
        if done < n:
            recs, base = self.recordings[done:n], self.fp32_runs[done:n]
            sessions = {g: session(p) for g, p in paths.items()}
            engine = Engine(self.fp32, sessions)
            if set(paths) <= {"classifier"}:
                runs = [SequenceRun(r.joints_3d, r.keypoints_2d_refined, r.confidence,
                                    classify(engine, r.keypoints_2d_refined, r.confidence)) for r in base]
            else:
                runs = run_sequences(self.fp32, sessions, recs, workers=self.workers)
                self.runs_made += len(recs)
            part = G.sequence_figures(runs, recs)
            have = part if have is None else G.concat([have, part])
            self._cache[key] = have
        return G.take(have, n)

    def top1_attainable(self) -> bool:
        """Whether a variant with no flip at all passes Top-1 on the whole split."""
        return self.gate.best_top1_bound(len(self.names), len(self.looks)) <= self.gate.max_top1_drop

    def check(self, paths: dict) -> dict:
        """The gate's verdict on a mix: look after look until it is not INCONCLUSIVE or every
        held-out sequence is in; each look's bounds at alpha / (planned looks)."""
        for k, n in enumerate(self.looks):
            result = self.gate.check(G.take(self._fp32_upto(n), n), self.figures(paths, n), self.alpha)
            if result["verdict"] != G.INCONCLUSIVE:
                break
        result.update(look=k + 1, looks=list(self.looks), of_sequences=len(self.names))
        if result["verdict"] == G.INCONCLUSIVE:
            result["reason"] += (f"; still inconclusive on all {len(self.names)} held-out sequences: "
                                 "non-inferiority not shown")
        return result

    def _fp32_upto(self, n: int) -> dict:
        self._ensure(n)
        return self._fp32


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

NSR_WIDE = 0.02  # 8-bit noise above 2 % of a tensor's RMS (SQNR below 34 dB): that tensor gets 16 bits
STATIC = ("int8_static", "w8a16", "npu_qdq")  # graph recipes that are static integer QDQ


class _Builder:
    """Builds one variant's graphs into a work folder, with per-graph 16-bit activation
    tensors (`wide`) and extra float layers (`extra`)."""

    def __init__(self, name: str, work: Path, pre: dict, kept: dict, calibrations: dict, fp32_paths: dict,
                 options: Options | None = None):
        self.name, self.work, self.pre, self.kept, self.calibrations = name, work, pre, kept, calibrations
        self.fp32_paths = fp32_paths
        o = options or Options()
        self.mixed = o.activations == "mixed"
        self.static = {"activation": "u16" if o.activations == "u16" else "u8", "all_ops": o.quantize_ops == "all",
                       "per_channel": o.weights == "per-channel", "reduce_range": o.weight_bits == 7}
        self.extra = {g: [] for g in GRAPHS}
        self.wide: dict[str, set] = {g: set() for g in GRAPHS}
        self.ranked: set = set()                # graphs whose 16-bit tensors are chosen
        self.widened: dict[str, str] = {}       # graph -> why all its activations went to 16 bits
        self.fp32_graphs: dict[str, str] = {}   # graph -> why the whole graph stays FP32 (a mixed variant)
        self.fp16_blocked = {}
        (work / name).mkdir(parents=True, exist_ok=True)

    def path(self, graph: str) -> Path:
        return self.work / self.name / f"{graph}.onnx"

    def keep_fp32(self, graph: str, reason: str) -> None:
        self.fp32_graphs[graph] = reason
        self.extra[graph] = []
        self.wide[graph] = set()
        self.fp16_blocked.pop(graph, None)
        shutil.copyfile(self.fp32_paths[graph], self.path(graph))

    def recipe(self, graph: str) -> str:
        return "fp32" if graph in self.fp32_graphs else RECIPES[self.name][graph]

    def _rank(self, graph: str, exclude: set) -> None:
        """The 16-bit tensors of a mixed INT8 graph: those whose 8-bit noise-to-signal ratio on
        the calibration samples exceeds NSR_WIDE, and the refiner's pose tensors in mm (8 bits
        over a metre are 4 mm steps). Candidates are the float tensors the graph's inputs and
        its quantized nodes carry (ONNX Runtime ignores an override of a tensor it leaves float)."""
        calibration = self.calibrations[graph]
        model = calibration.model
        quantized = [n for n in model.graph.node if n.name not in exclude]
        tensors = [i.name for i in model.graph.input] + [o for n in quantized for o in n.output]
        self.wide[graph] = set()
        self.ranked.add(graph)
        if not self.mixed:
            return
        wide = {t for t, r in calibration.noise_ranking(tensors) if r > NSR_WIDE}
        wide |= {o for n in quantized if V.is_pose_arithmetic(n, graph) for o in n.output if o in calibration.stats}
        self.wide[graph] = wide

    def widen(self, graph: str) -> bool:
        """Every activation of a mixed INT8 graph to 16 bits (W8A16: still integer); False when
        it has them already."""
        if RECIPES[self.name][graph] != "int8_static" or graph in self.fp32_graphs or graph in self.widened:
            return False
        if self.static["activation"] == "u16":
            return False
        self.widened[graph] = "every activation 16-bit: the graph did not pass with 8-bit activations"
        return True

    def build(self, graph: str) -> None:
        recipe = RECIPES[self.name][graph]
        exclude = set(self.kept[graph]) | set(self.extra[graph])
        if recipe == "int8_static":
            if graph not in self.ranked:
                self._rank(graph, exclude)
            static = {**self.static, "activation": "u16"} if graph in self.widened else self.static
            V.static_int8(self.pre[graph], self.path(graph), self.calibrations[graph], exclude, self.wide[graph],
                          **static)
        elif recipe == "w8a16":
            V.static_int8(self.pre[graph], self.path(graph), self.calibrations[graph], exclude,
                          **{**self.static, "activation": "u16"})
        elif recipe == "npu_qdq":
            V.qnn_qdq(self.pre[graph], self.path(graph), self.calibrations[graph], exclude)
        elif recipe == "int8_dynamic":
            V.dynamic_int8(self.pre[graph], self.path(graph), exclude)
        else:
            self.fp16_blocked[graph] = V.fp16(self.pre[graph], self.path(graph), exclude)

    def candidates(self, graph: str, model: onnx.ModelProto) -> set[str]:
        """Nodes that could go back to float: any compute node for FP16 and static QDQ (every op
        is quantized there), the MatMuls / Gemms for dynamic INT8."""
        skip = set(self.kept[graph]) | set(self.extra[graph])
        if RECIPES[self.name][graph] == "int8_dynamic":
            return {n.name for n in model.graph.node if n.op_type in ("MatMul", "Gemm") and n.name not in skip}
        return {n.name for n in model.graph.node if n.op_type not in diagnose.SHAPE_OPS and n.name not in skip}


def attribute(builder: _Builder, evaluator: Evaluator, log) -> dict:
    """Per graph, the gate result with only that graph taken from the variant (others FP32)."""
    out = {}
    for g in GRAPHS:
        if builder.recipe(g) == "fp32":
            continue
        out[g] = evaluator.check({g: builder.path(g)})
        log(f"{builder.name}: {g} alone: {G.describe(out[g])}")
    return out


def _summary(result: dict) -> dict:
    """The figures of a gate result kept per graph (attribution, after a repair)."""
    m = result["metrics"]
    return {"verdict": result["verdict"], "passed": result["passed"], "sequences": result["sequences"],
            "mpjpe_increase_mm": m["mpjpe"]["increase_mm"],
            "mpjpe_increase_bounds_mm": [m["mpjpe"]["lower"], m["mpjpe"]["upper"]],
            "pa_mpjpe_increase_mm": m["pa_mpjpe"]["increase_mm"],
            "pa_mpjpe_increase_bounds_mm": [m["pa_mpjpe"]["lower"], m["pa_mpjpe"]["upper"]],
            "top1_drop_points": m["top1"]["drop_points"],
            "top1_drop_bounds_points": [m["top1"]["lower"], m["top1"]["upper"]],
            "flips_lost": m["top1"]["lost"], "flips_gained": m["top1"]["gained"],
            "mcnemar_p": m["top1"]["p_two_sided"], "reason": result["reason"]}


def _gate_and_fix(builder: _Builder, evaluator: Evaluator, diag_feeds: dict, max_layers: int,
                  log) -> tuple[dict, list, dict]:
    """Gate the variant; when the verdict shows harm, find the graph(s) that cost the accuracy
    and mend them.

    Every verdict is the sequential paired gate (`Evaluator.check`): PASS, FAIL, or
    INCONCLUSIVE on the whole held-out split (non-inferiority not shown: not shipped). A
    result is mended only while it is `gate.repairable`: a metric FAILS, or is INCONCLUSIVE
    with its mean cost beyond the allowance. An INCONCLUSIVE result whose every mean cost is
    inside its allowance shows no harm, only too few sequences (the demo's classifier moves
    several of 76 sequences either way under any perturbation, FP16 included): mending
    would chase noise at a full evaluation per step, so it is left as it is.
    1. each graph quantized alone (the others FP32) is gated: a graph whose result alone is
       repairable is responsible; when none is but the whole is, the costliest (largest
       mean cost against its allowance) is;
    2. a responsible static INT8 graph first gets 16-bit activations everywhere (W8A16,
       still integer) and is re-gated;
    3. then the layer adding the most error (float vs quantized run of the graph on its own
       FP32 inputs) goes back to float and the graph is re-gated, until it is no longer
       repairable or `max_layers` layers (over all graphs) are spent;
    4. a responsible graph that is still repairable stays FP32 (a mixed variant);
    5. while the whole is repairable, the costliest remaining graph is mended the same way
       against the whole variant's gate (graphs that each cost a little can add up).
    When even a variant without a single Top-1 flip could not pass on the whole split
    (`Evaluator.top1_attainable`), nothing is mended: no layer can make it pass.
    Returns the final gate result, the layers returned to float and the attribution.
    """
    paths = lambda: {g: builder.path(g) for g in GRAPHS}
    result = evaluator.check(paths())
    log(f"{builder.name}: {G.describe(result)}")
    attainable = evaluator.top1_attainable()
    if not G.repairable(result) or not attainable:
        if not result["passed"]:
            log(f"{builder.name}: not mended: " + ("no layer can make the Top-1 allowance attainable"
                                                   if not attainable else
                                                   "no metric fails or is estimated beyond its allowance; "
                                                   "more held-out sequences would decide"))
        return result, [], {}
    attribution = attribute(builder, evaluator, log)
    responsible = [g for g, r in attribution.items() if G.repairable(r)]
    responsible.sort(key=lambda g: G.cost(attribution[g]), reverse=True)
    summaries = {g: _summary(r) for g, r in attribution.items()}
    blamed, done = [], set()
    while G.repairable(result):
        # Graphs not passing alone first (each mended until it passes alone); then, while the
        # whole does not pass, the costliest remaining graph, mended until the whole passes.
        left = [g for g in responsible if g not in done] or sorted(
            (g for g in attribution if g not in done and g not in builder.fp32_graphs),
            key=lambda g: G.cost(attribution[g]), reverse=True)
        if not left:
            break
        g = left[0]
        done.add(g)
        whole = not G.repairable(attribution[g])
        check = lambda: evaluator.check(paths() if whole else {g: builder.path(g)})
        current = result if whole else attribution[g]
        model = onnx.load(str(builder.pre[g]))
        if G.repairable(current) and builder.widen(g):
            log(f"{builder.name}: {g}: every activation to 16 bits (W8A16) before any layer goes to float")
            builder.build(g)
            current = check()
            log(f"{builder.name}: {g}{'' if whole else ' alone'} with 16-bit activations: {G.describe(current)}")
            summaries[g]["after_16bit_activations"] = _summary(current)
        while G.repairable(current) and len(blamed) < max_layers:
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
            log(f"{builder.name}: {g}{'' if whole else ' alone'}: {G.describe(current)}")
            summaries[g]["after_float_layers"] = _summary(current)
        if G.repairable(current):
            reason = (f"{RECIPES[builder.name][g]} of this graph " + ("" if whole else "alone ")
                      + f"does not pass the gate ({current['verdict']}: {current['reason']}; "
                      f"{len(builder.extra[g])} layer(s) returned to float)")
            log(f"{builder.name}: {g} stays FP32: {reason}")
            builder.keep_fp32(g, reason)
            blamed = [x for x in blamed if x.graph != g]
        result = evaluator.check(paths())
        log(f"{builder.name}: {G.describe(result)}")
    if len(builder.fp32_graphs) == len(GRAPHS):
        result = {**result, "passed": False, "verdict": G.FAIL, "note": "every graph had to stay FP32: no variant"}
    return result, blamed, summaries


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


def _top1_note(gate: G.Gate, n: int, looks: int) -> str:
    return (f"the allowed Top-1 drop ({gate.max_top1_drop:g} points) cannot be shown on {n} held-out sequences at "
            f"{100 * gate.confidence:g} % confidence: with no flip at all the drop's upper bound is still "
            f"{gate.best_top1_bound(n, looks):.2f} points; allow at least that, or give the gate "
            f">= {gate.sequences_needed_for_top1(1)} held-out sequences (--gate-sequences that many, in one look)")


def _gate_message(rejected: dict, gate: G.Gate, fp32: dict, total: int, looks: int) -> str:
    lines = [f"gate not passed (allowed: MPJPE +{gate.max_mpjpe_increase_mm:g} mm, PA-MPJPE "
             f"+{gate.allowance('pa_mpjpe'):g} mm, Top-1 -{gate.max_top1_drop:g} points, shown with "
             f"{100 * gate.confidence:g} % one-sided bounds; fp32 MPJPE {fp32['mpjpe_mm']:.2f} mm, "
             f"Top-1 {100 * fp32['top1']:.1f} % over {fp32['sequences']} sequences):"]
    if gate.best_top1_bound(total, looks) > gate.max_top1_drop:
        lines.append(f"  note: {_top1_note(gate, total, looks)}")
    for name, e in rejected.items():
        r = e["gate"]
        why = f"{r['note']}; {r['reason']}" if r.get("note") else r["reason"]
        lines.append(f"  {name}: {r['verdict']} ({why}); {G.describe(r)}; "
                     f"layers returned to float: {len(e['blamed'])}"
                     + (f"; graphs kept FP32: {', '.join(e['builder'].fp32_graphs)}" if e["builder"].fp32_graphs else "")
                     + "".join(f"; {g} alone {a['verdict']} {a['mpjpe_increase_mm']:+.2f} mm / "
                               f"{-a['top1_drop_points']:+.1f} points" for g, a in e["attribution"].items()))
    return "\n".join(lines)


def _precision_label(recipe: str, method: str, wide: int = 0, of: int = 0, static: dict | None = None) -> str:
    st = static or {"per_channel": True, "reduce_range": True, "all_ops": True}
    weights = (f"{'per-channel' if st['per_channel'] else 'per-tensor'} s8 weights "
               f"({'7-bit range' if st['reduce_range'] else 'full range'})")
    ops = "every op" if st["all_ops"] else "Conv/MatMul/Gemm"
    if recipe == "int8_static":
        if st.get("activation") == "u16":
            acts = "u16 activations"
        else:
            acts = "u8 activations" + (f", u16 on {wide} of {of} activation tensors" if wide else "")
        return f"int8 static QDQ ({ops}), {weights}, {acts}, {method} calibration"
    return {"fp32": "fp32 (the bundle's FP32 graph: its quantization alone does not pass the gate)",
            "w8a16": f"int8 static QDQ ({ops}), {weights}, u16 activations (W8A16), {method} calibration",
            "npu_qdq": f"int8 static QDQ by ONNX Runtime's QNN configuration (get_qnn_qdq_config): per-channel u8 "
                       f"weights, u16 activations (QNN w8a16), {method} calibration",
            "int8_dynamic": "int8 dynamic (MatMul/Gemm weights s8, activations at run time)",
            "fp16": "fp16 (float32 inputs/outputs)"}[recipe]


def _record(root, manifest, results, rejected, pre_models, conf_inputs, fp32_metrics, fp32_latency, options,
            calib_names, evaluator, test_total, feeds) -> dict:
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
        bits = {g: V.activation_bits(onnx.load(str(b.path(g)))) for g in GRAPHS}
        bits16 = {g: sum(k == 16 for k in bits[g].values()) for g in GRAPHS}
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
                         "recipe": _precision_label(recipe, options.calibration_method, bits16[g], len(bits[g]),
                                                    {**b.static, "activation": "u16"} if g in b.widened else b.static),
                         "sha256": "",
                         "bytes": (root / rel).stat().st_size, "kept_float": kept_summary,
                         "layers_returned_to_float": b.extra[g], "conformance": vec}
            if bits[g]:
                wide = sorted(t for t, k in bits[g].items() if k == 16)
                graphs[g]["activations_16bit"] = {
                    "count": bits16[g], "of": len(bits[g]),
                    "rule": b.widened.get(g) or ({"w8a16": "every activation (W8A16)",
                                                  "npu_qdq": "every activation (QNN w8a16)"}.get(recipe)
                                                 or f"8-bit noise-to-signal above {NSR_WIDE:g} on calibration "
                                                    "samples, and the refiner's mm pose tensors"),
                    **({"tensors": wide} if len(wide) <= 200 else {})}
            if g in e["attribution"]:
                graphs[g]["gate_alone"] = G.for_manifest(e["attribution"][g])
        size = sum(v["bytes"] for v in graphs.values())
        lat = e["latency"]
        slower = {k: lat[k]["p50"] > fp32_latency[k]["p50"] for k in ("frame",) + GRAPHS}
        variants[name] = {
            "precision": "fp16" if name == "fp16" else "int8", "graphs": graphs,
            "quantized_op_types": ("MatMul, Gemm (dynamic); backbone every op" if name == "int8_dynamic" else
                                   "every op but the kept-float nodes" if name != "fp16" else "all float ops"),
            "layers_returned_to_float": [x.as_dict() for x in e["blamed"]],
            "mixed": bool(b.fp32_graphs), "graphs_kept_fp32": dict(b.fp32_graphs),
            "size_bytes": size, "size_vs_fp32": round(size / fp32_size, 3),
            "gate": G.for_manifest(e["gate"]), "latency_ms": lat,
            "slower_than_fp32": bool(slower["frame"] or slower["classifier"]), "slower_than_fp32_per_graph": slower,
        }
    manifest["choice"], manifest["choice_reasons"] = choose(variants)
    manifest["quantization"] = {
        "data": str(options.data), "split": options.split,
        "calibration": {"method": options.calibration_method, "sequences": len(calib_names),
                        "samples": {g: len(f) for g, f in feeds.items()}},
        "static_int8": {"activations": options.activations, "weights": options.weights,
                        "weight_bits": options.weight_bits, "quantize_ops": options.quantize_ops,
                        "mixed_rule": f"u16 where the 8-bit noise-to-signal ratio on calibration samples exceeds "
                                      f"{NSR_WIDE:g}, and the refiner's mm pose tensors", "repair": options.repair},
        "gate": {"max_mpjpe_increase_mm": options.gate.max_mpjpe_increase_mm,
                 "max_pa_mpjpe_increase_mm": options.gate.allowance("pa_mpjpe"),
                 "max_top1_drop_points": options.gate.max_top1_drop,
                 "confidence": options.gate.confidence, "one_sided": True,
                 "rule": "PASS: every cost's upper bound inside its allowance; FAIL: a lower bound outside; "
                         "else INCONCLUSIVE, resolved by the next look (more sequences); INCONCLUSIVE on the "
                         "whole split is not shipped",
                 "mm_bounds": f"percentile bootstrap of the paired per-joint difference, sequences resampled "
                              f"({options.gate.resamples} resamples, seed {options.gate.seed})",
                 "top1_bounds": ("exact Clopper-Pearson bounds on lost and gained flip rates, Bonferroni"
                                 if options.gate.top1_bounds == "exact" else "Tango score interval")
                                + "; exact McNemar p-values",
                 "looks": list(evaluator.looks), "alpha_per_look": round(evaluator.alpha, 6),
                 "sequence_order": f"fixed-seed random permutation (seed {options.gate.seed}) of the split",
                 "sequences": fp32_metrics["sequences"], "of_sequences": test_total, "frames": fp32_metrics["frames"],
                 "sequence_names": evaluator.names[:fp32_metrics["sequences"]],
                 "top1_resolution_points": round(100.0 / fp32_metrics["sequences"], 3),
                 "top1_best_bound_points": round(options.gate.best_top1_bound(len(evaluator.names),
                                                                              len(evaluator.looks)), 4),
                 "top1_attainable": evaluator.top1_attainable(),
                 "max_float_layers": options.max_float_layers},
        "fp32": {"gate": G.for_manifest(fp32_metrics), "latency_ms": fp32_latency, "size_bytes": fp32_size},
        "host": {"machine": platform.machine(), "cpu": cpu_model(),
                 "cpu_count": os.cpu_count(), "intra_op_threads": 1, "onnxruntime": onnxruntime.__version__,
                 "load_average": [round(x, 2) for x in os.getloadavg()], "warmup": options.warmup, "runs": options.runs},
        "rejected": {n: {"gate": G.for_manifest(e["gate"]),
                         "layers_returned_to_float": [x.as_dict() for x in e["blamed"]],
                         "graphs_kept_fp32": dict(e["builder"].fp32_graphs),
                         "attribution": G.for_manifest(e["attribution"]),
                         "size_bytes": sum(e["builder"].path(g).stat().st_size for g in GRAPHS),
                         "latency_ms": e["latency"],
                         "files": f"not written ({e['gate']['verdict']} at the gate)"}
                     for n, e in rejected.items()},
    }
    return fmt.write_manifest(root, manifest)


def choose(variants: dict) -> tuple[dict, dict]:
    """The variant per target unit, and why. cpu: the passing variant with the fastest frame
    on this host among those not slower than FP32, else FP32; npu: a passing variant whose
    every graph is static integer QDQ (an integer NPU runs nothing else; the one made with
    ONNX Runtime's QNN configuration first, then the smallest), else none; gpu: a passing
    all-FP16 variant, else FP32."""
    passed = {n: v for n, v in variants.items() if n != fmt.FP32 and v["gate"]["passed"]}
    fast = [n for n, v in passed.items() if not v["slower_than_fp32"]]
    cpu = min(fast, key=lambda n: passed[n]["latency_ms"]["frame"]["p50"]) if fast else fmt.FP32
    integer = sorted((n for n, v in passed.items()
                      if all(g.get("recipe", "").startswith("int8 static") for g in v["graphs"].values())),
                     key=lambda n: (n != "npu_qdq", passed[n].get("size_bytes", 0)))
    half = [n for n, v in passed.items() if all(g["precision"] == "fp16" for g in v["graphs"].values())]
    reasons = {
        "cpu": (f"{cpu}: passes the gate, fastest frame on this host" if cpu != fmt.FP32 else
                "fp32: no passing variant is faster than FP32 on this host"),
        "npu": (f"{integer[0]}: passes the gate with every graph static integer QDQ" if integer else
                "none: no variant with every graph static integer QDQ passes the gate"),
        "gpu": f"{half[0]}: passes the gate, all FP16" if half else "fp32: no all-FP16 variant passes the gate",
    }
    return {"cpu": cpu, "npu": integer[0] if integer else None, "gpu": half[0] if half else fmt.FP32}, reasons


def _float_note(v: dict) -> str:
    """'2 layers' plus the graphs a mixed variant keeps FP32."""
    note = f"{len(v['layers_returned_to_float'])} layers"
    if v.get("graphs_kept_fp32"):
        note += f"; FP32 graphs: {', '.join(v['graphs_kept_fp32'])}"
    return note


def _num(x, fmt_: str) -> str:
    """A manifest figure formatted; "inf" and other non-numbers as they are."""
    return format(x, fmt_) if isinstance(x, (int, float)) else str(x)


def format_table(manifest: dict) -> str:
    """One line per variant (FP32 first): the gate's verdict and figures (mean cost [one-sided
    lower, upper bound] per metric, Top-1 flips lost / gained and the exact McNemar p-value,
    sequences used), size, frame latency, CPU verdict."""
    q = manifest.get("quantization", {})
    fp = q.get("fp32", {})
    qg = q.get("gate", {})
    head = (f"{'variant':<13}{'gate':<13}{'seqs':>5}  {'MPJPE mm [bounds]':<30}{'PA-MPJPE mm [bounds]':<30}"
            f"{'Top-1 % drop [bounds]':<32}{'flips -/+':>10}{'McNemar p':>10}{'size MB':>13}"
            f"{'frame p50/p90/p99 ms':>22}  {'CPU':<9}float layers")
    lines = [head]

    def cost(g, metric, key):
        e = (g.get("metrics") or {}).get(metric)
        if not e:
            return "-"
        return f"{_num(e[key], '+.2f')} [{_num(e['lower'], '+.2f')}, {_num(e['upper'], '+.2f')}]"

    def row(name, g, size, ratio, lat, verdict, cpu, layers):
        lat_s = f"{lat['p50']:.1f}/{lat['p90']:.1f}/{lat['p99']:.1f}" if lat else "-"
        m = (g.get("metrics") or {}).get("top1")
        flips = f"-{m['lost']}/+{m['gained']}" if m else "-"
        p = _num(m["p_two_sided"], ".3g") if m else "-"
        mp = f"{_num(g['mpjpe_mm'], '.2f')} {cost(g, 'mpjpe', 'increase_mm')}"
        pa = f"{_num(g['pa_mpjpe_mm'], '.2f')} {cost(g, 'pa_mpjpe', 'increase_mm')}"
        top = f"{_num(100 * g['top1'], '.1f')} {cost(g, 'top1', 'drop_points')}"
        seqs = g.get("sequences", "-")
        lines.append(f"{name:<13}{verdict:<13}{seqs:>5}  {mp:<30}{pa:<30}{top:<32}{flips:>10}{p:>10}"
                     f"{size / 1e6:>8.2f}{ratio:>5}{lat_s:>22}  {cpu:<9}{layers}")
    if fp:
        row("fp32", fp["gate"], fp["size_bytes"], "", fp["latency_ms"]["frame"], "reference",
            "chosen" if manifest["choice"]["cpu"] == fmt.FP32 else "", "")
    for name, v in manifest.get("variants", {}).items():
        if name == fmt.FP32:
            continue
        cpu = "chosen" if manifest["choice"]["cpu"] == name else ("slower" if v["slower_than_fp32"] else "")
        row(name, v["gate"], v["size_bytes"], f"x{v['size_vs_fp32']:.2f}", v["latency_ms"]["frame"],
            v["gate"].get("verdict", "PASS" if v["gate"]["passed"] else "FAIL"), cpu, _float_note(v))
    for name, v in q.get("rejected", {}).items():
        row(name, v["gate"], v.get("size_bytes", 0), f"x{v.get('size_bytes', 0) / fp['size_bytes']:.2f}" if fp else "",
            v.get("latency_ms", {}).get("frame"), v["gate"].get("verdict", "FAIL"), "rejected", _float_note(v))
    lines.append(f"gate: looks at {qg.get('looks')} of {qg.get('of_sequences')} {q.get('split')}/test sequences "
                 f"(FP32 ran {qg.get('sequences')}); allowances MPJPE +{qg.get('max_mpjpe_increase_mm')} mm, PA-MPJPE "
                 f"+{qg.get('max_pa_mpjpe_increase_mm')} mm, Top-1 -{qg.get('max_top1_drop_points')} points; "
                 f"bounds one-sided {_num(100 * qg.get('confidence', 0.95), 'g')} % overall (alpha "
                 f"{qg.get('alpha_per_look')} per look); best possible Top-1 bound "
                 f"{qg.get('top1_best_bound_points')} points; latency on 1 thread, load average "
                 f"{q.get('host', {}).get('load_average')}")
    return "\n".join(lines)
