"""`python -m demo [--out out/demo]`: the whole toolchain on the embedded default, ending in
a report a person can read (`<out>/report.md` with PNG figures).

Steps (each a stage's own command line, logged under <out>/logs):
data -> bundle -> quantize -> conformance -> replay -> runtime (KEYFRAME, JSONL + virtual
CAN) -> evaluate -> one profile per device -> report.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import sys
import time
from pathlib import Path

import numpy as np

import events

from .report import budget_figure, device_rows, read_jsonl, skeleton_figure, timeline_figure, variant_rows
from .steps import Plan, StepError, build_plan, profile_steps, run_step


def device_names() -> list[str]:
    from device_profiles import profile_names

    return list(profile_names())


def duty_cycle(summary: dict) -> tuple[float, float]:
    """(backbone fraction, refiner fraction) of the runtime's frames."""
    tiers, frames = summary["tiers"], max(summary["frames"], 1)
    return (tiers.get("KEYFRAME", 0) + tiers.get("REFINE", 0)) / frames, tiers.get("REFINE", 0) / frames


def chosen_precision(manifest: dict) -> tuple[str, str | None]:
    """(precision, variant) to show op-type latency for: the quantize stage's CPU choice, else
    the first variant that passed the gate, else FP32."""
    variants = manifest.get("variants") or {}
    choice = (manifest.get("quantization") or {}).get("cpu_choice")
    name = choice if choice in variants else next(iter(variants), None)
    if name is None:
        return "fp32", None
    return ("int8" if name.startswith("int8") else "fp16" if name.startswith("fp16") else "fp32"), name


def write_report(plan: Plan, steps: list, started: float, manifest: dict, summary: dict) -> Path:
    """Write <out>/report.md (and its figures) from the steps' outputs; `manifest` is the
    bundle's manifest.json after quantize, `summary` the runtime step's JSON summary."""
    out = plan.out
    fig = out / "figures"
    records = read_jsonl(out / "poses.jsonl")
    rec = plan.recording()
    with np.load(rec / "labels.npz") as z:
        labels = {k: z[k] for k in ("t_us", "joints_3d", "joints_2d")}
    left, right = (events.read_events(rec / f"{v}.raw") for v in ("left", "right"))
    timeline_figure(records, labels, fig / "keyframe_timeline.png")
    skeleton_figure(records, labels, left, right, fig / "skeletons.png")
    reports = {p.stem: json.loads(p.read_text()) for p in sorted((out / "profiles").glob("*.json"))}
    budget_figure(reports, fig / "device_budgets.png")
    conformance = json.loads((out / "conformance.json").read_text())
    evaluation = json.loads((out / "eval.json").read_text())["overall"]
    precision, variant = chosen_precision(manifest)
    op_chart = next((out / "profiles" / n / "latency_by_op.png" for n in reports
                     if reports[n]["precision"] == precision and (out / "profiles" / n / "latency_by_op.png").exists()),
                    None)
    if op_chart is not None:
        shutil.copyfile(op_chart, fig / "latency_by_op.png")
    kf, rf = duty_cycle(summary)
    graph_list = ", ".join(f"{g} ({v['nodes']} nodes)" for g, v in manifest["graphs"].items())
    passed_rows = sum(r["passed"] for r in conformance["rows"])
    lines = [
        "# EgoEV-HandPose toolchain demo", "",
        f"Checkpoint `{plan.checkpoint}` ({manifest['model']['name']} config), bundle `{plan.bundle}`. "
        f"Ran in {time.perf_counter() - started:.0f} s on {platform.machine()} with {os.cpu_count()} CPUs "
        f"(load average at the end {os.getloadavg()[0]:.2f}).", "",
        "## Steps", "", "| step | command | exit | s |", "|---|---|---|---|",
        *[f"| {s.name} | `{s.command}` | {s.code} | {s.seconds:.1f} |" for s in steps], "",
        "## Bundle and quantization", "",
        f"Graphs: {graph_list}; the refiner's "
        f"{manifest['graphs']['refiner']['iterations']} iterations unrolled. All {len(manifest['parity'])} graph "
        "outputs matched PyTorch within the parity gate (export writes no bundle otherwise).", "",
        *variant_rows(manifest), "",
        f"CPU conformance: {passed_rows} of {len(conformance['rows'])} outputs within tolerance "
        f"({'PASS' if conformance['passed'] else 'FAIL'}).", "",
        "## Runtime (KEYFRAME mode)", "",
        f"Recording `{rec.name}`: {summary['frames']} frames at {summary['fps']:.0f} frames/s on this host, latency p50 "
        f"{summary['latency_ms']['p50']:.2f} ms, p99 {summary['latency_ms']['p99']:.2f} ms. Tiers: "
        + ", ".join(f"{t} {n}" for t, n in summary["tiers"].items())
        + f". Backbone on {100 * kf:.0f} % of frames, refiner on {100 * rf:.0f} %. Sink errors: "
        f"{summary['sink_errors']}. Outputs: `poses.jsonl` and virtual CAN (`runtime/egoev_hands.dbc`).", "",
        "![keyframe timeline](figures/keyframe_timeline.png)", "",
        "![skeletons](figures/skeletons.png)", "",
        "## Devices", "",
        f"Duty cycle from the runtime run above (backbone {kf:.2f}, refiner {rf:.2f}). Each cell: estimate / budget, "
        "verdict (headroom).", "",
        *device_rows(reports), "",
        "![budgets](figures/device_budgets.png)", "",
    ]
    if op_chart is not None:
        lines += [f"Latency by op type, {variant or 'fp32'} graphs on {op_chart.parent.name}:", "",
                  "![latency by op type](figures/latency_by_op.png)", ""]
    lines += [
        "## Accuracy (model evaluate, HETER test participant of the demo data)", "",
        f"{evaluation['sequences']} sequences, {evaluation['frames']} frames: M-2D {evaluation['m2d_px']:.1f} px, "
        f"MPJPE {evaluation['mpjpe_mm']:.1f} mm (initial triangulation {evaluation['init_mpjpe_mm']:.1f} mm), "
        f"PA-MPJPE {evaluation['pa_mpjpe_mm']:.1f} mm, PCK-AUC {evaluation['pck_auc']:.3f} "
        f"(initial {evaluation['init_pck_auc']:.3f}), Top-1 {100 * evaluation['top1']:.1f} %.", "",
        "![PCK curve](figures/pck_curve.png)", "", "![confusion](figures/confusion.png)", "",
    ]
    path = out / "report.md"
    tmp = path.with_name(".report.md.partial")
    tmp.write_text("\n".join(lines) + "\n")
    os.replace(tmp, path)
    return path


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m demo", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default="out/demo", help="demo folder (replaced; default out/demo)")
    parser.add_argument("--checkpoint", default="checkpoints/demo_small.pt")
    parser.add_argument("--devices", nargs="*", help="device profiles (default: every profile)")
    parser.add_argument("--gate-sequences", type=int, default=76, help="held-out sequences for the quantize gate (all 76 of the demo data)")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    out = Path(args.out)
    if out.exists():
        shutil.rmtree(out)
    plan = build_plan(out, Path(args.checkpoint), args.devices or device_names(), args.gate_sequences)
    done = []
    try:
        for step in plan.steps:
            done.append(run_step(step, out / "logs"))
        summary = json.loads(next(s for s in done if s.name == "runtime").stdout.read_text())
        duty = duty_cycle(summary)
        for step in profile_steps(plan, *duty):
            done.append(run_step(step, out / "logs"))
        manifest = json.loads((plan.bundle / "manifest.json").read_text())
        precision, variant = chosen_precision(manifest)
        if variant is not None:
            for step in profile_steps(plan, *duty, variant=variant, precision=precision):
                done.append(run_step(step, out / "logs"))
    except StepError as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    report = write_report(plan, done, started, manifest, summary)
    print(f"report: {report} ({time.perf_counter() - started:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
