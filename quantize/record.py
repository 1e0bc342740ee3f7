"""What a run leaves in the bundle: the manifest's variants and per-unit choice, and the table
the command prints."""

from __future__ import annotations

import json
import os
import platform
import shutil

import onnx
import onnxruntime

import bundle as fmt
from common.atomic import atomic_path
from common.machine import cpu_model

from . import gate as G
from . import variants as V
from .options import GRAPHS
from .repair import NSR_WIDE
from .vectors import write_variant_vectors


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
