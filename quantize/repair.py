"""Building one variant's graphs, and the loop that gates it and returns the layers that cost
accuracy to float until it passes (or the allowance of float layers is spent)."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import onnx

from . import diagnose
from . import gate as G
from . import variants as V
from .evaluation import Evaluator
from .options import GRAPHS, Options, RECIPES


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
