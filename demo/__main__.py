"""`python -m demo [--out out/demo]`: the whole toolchain on the embedded default, ending in
a report a person can read (`<out>/report.md` with PNG figures).

Steps (each a stage's own command line, logged under <out>/logs):
data -> bundle -> quantize -> mobile -> conformance -> replay -> plan (the headset and a CPU
board; the headset's choice recorded in the bundle) -> runtime (the planned configuration,
JSONL + virtual CAN) -> evaluate -> one profile per device -> report.
"""
from __future__ import annotations

import json
import os
import platform
import shutil
import sys
import time
from pathlib import Path

import numpy as np

import events
from bundle import read_manifest
from common.atomic import atomic_write_text
from common.cli import EXIT_FAILED, UsageError, make_parser, run_cli
from common.outputs import check_output_folder, mark_folder

from .report import budget_figure, device_rows, read_jsonl, skeleton_figure, timeline_figure, variant_rows
from .steps import Plan, StepError, bench_step, build_plan, profile_steps, run_step, run_steps, runs_precision


def device_names() -> list[str]:
    from device_profiles import profile_names

    return list(profile_names())


def duty_cycle(summary: dict) -> tuple[float, float]:
    """(backbone fraction, refiner fraction) of the runtime's frames."""
    tiers, frames = summary["tiers"], max(summary["frames"], 1)
    return (tiers.get("KEYFRAME", 0) + tiers.get("REFINE", 0)) / frames, tiers.get("REFINE", 0) / frames


def chosen_precision(manifest: dict) -> tuple[str, str | None]:
    """(precision, variant) to profile and run beside FP32: the quantize stage's NPU choice,
    else its CPU choice, else the first other variant that passed the gate; (fp32, None)
    when there is none."""
    others = [n for n in manifest["variants"] if n != "fp32"]
    choice = manifest["choice"]
    name = next((n for n in (choice.get("npu"), choice.get("cpu")) if n in others), others[0] if others else None)
    return (manifest["variants"][name]["precision"], name) if name else ("fp32", None)


def bench_rows(bench: dict | None) -> list[str]:
    """Markdown rows: FP32 and the variant side by side, from `runtime bench`'s JSON."""
    if not bench:
        return ["No variant passed the gate: the runtime ran FP32 only."]
    rows = ["| variant | mode | MPJPE mm | Top-1 % | frames/s |", "|---|---|---|---|---|"]
    for rate, r in bench["rates"].items():
        for v, vr in r["variants"].items():
            for mode in ("full", "keyframe"):
                m = vr[mode]
                rows.append(f"| {v} | {mode} @ {rate} Hz | {m['mpjpe_mm']:.2f} | {100 * m['top1']:.1f} | {m['fps']:.1f} |")
    return [f"`runtime bench` on {bench['sequences']} HETER test sequences, the variants interleaved:", "", *rows]


def step_warnings(steps: list) -> list[str]:
    """Every `warning:` line a step printed (its log and its output), under its step's name,
    so that no warning stays in a log file only."""
    found = []
    for s in steps:
        for path in (s.log, s.stdout):
            if path is not None and Path(path).exists():
                found += [f"- {s.name}: {line.strip()}" for line in Path(path).read_text(errors="replace").splitlines()
                          if line.strip().startswith("warning:")]
    return (["Warnings the steps gave:", "", *dict.fromkeys(found), ""] if found else [])


def plan_rows(folder: Path) -> list[str]:
    """Markdown: each planned device's choice and its candidates, from `device_profiles plan`."""
    text = folder / "plan.txt"
    if not text.is_file():
        return []
    if (folder / "frontier.png").is_file():
        (folder.parent / "figures").mkdir(exist_ok=True)
        shutil.copyfile(folder / "frontier.png", folder.parent / "figures" / "plan_frontier.png")
    return ["## Plan", "", "`device_profiles plan`: accuracy measured by the runtime on each candidate, verdicts at "
            "the duty cycle it measured (the bands are the profiles'):", "", "```", text.read_text().rstrip(), "```", "",
            "![plan frontier](figures/plan_frontier.png)", ""]


def write_report(plan: Plan, steps: list, started: float, manifest: dict, summary: dict,
                 bench: dict | None = None) -> Path:
    """Write <out>/report.md (and its figures) from the steps' outputs; `manifest` is the
    bundle's manifest.json after quantize, `summary` the runtime step's JSON summary, `bench`
    the FP32-beside-variant bench's JSON (None without a variant)."""
    out = plan.out
    fig = out / "figures"
    records = read_jsonl(out / "poses.jsonl")
    rec = plan.recording()
    with np.load(rec / "labels.npz") as z:
        labels = {k: z[k] for k in ("t_us", "joints_3d", "joints_2d")}
    left, right = (events.read_events(rec / f"{v}.raw") for v in ("left", "right"))
    timeline_figure(records, labels, fig / "keyframe_timeline.png")
    skeleton_figure(records, labels, left, right, fig / "skeletons.png",
                    dt_us=int(manifest["input"]["lnes"]["dt_us"]))
    reports = {p.stem: json.loads(p.read_text()) for p in sorted((out / "profiles").glob("*.json"))}
    budget_figure(reports, fig / "device_budgets.png")
    conformance = json.loads((out / "conformance.json").read_text())
    evaluation = json.loads((out / "eval.json").read_text())["overall"]
    precision, variant = chosen_precision(manifest)
    # the devices profile_steps left out (read from the same rule, not from missing reports)
    skipped = [d for d in plan.device_names if variant and not runs_precision(d, precision)]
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
        *step_warnings(steps),
        "## Bundle and quantization", "",
        f"Graphs: {graph_list}; the refiner's "
        f"{manifest['graphs']['refiner']['iterations']} iterations unrolled. All {len(manifest['parity'])} graph "
        "outputs matched PyTorch within the parity gate (export writes no bundle otherwise).", "",
        *variant_rows(manifest), "",
        f"CPU conformance: {passed_rows} of {len(conformance['rows'])} outputs within tolerance "
        f"({'PASS' if conformance['passed'] else 'FAIL'}).", "",
        *plan_rows(out / "plan"),
        "## Runtime (the configuration planned for the headset)", "",
        f"Recording `{rec.name}`: {summary['frames']} frames at {summary['fps']:.0f} frames/s on this host, latency p50 "
        f"{summary['latency_ms']['p50']:.2f} ms, p99 {summary['latency_ms']['p99']:.2f} ms. Tiers: "
        + ", ".join(f"{t} {n}" for t, n in summary["tiers"].items())
        + f". Backbone on {100 * kf:.0f} % of frames, refiner on {100 * rf:.0f} %. Sink errors: "
        f"{summary['sink_errors']}. Outputs: `poses.jsonl` and virtual CAN (`runtime/egoev_hands.dbc`).", "",
        "![keyframe timeline](figures/keyframe_timeline.png)", "",
        "![skeletons](figures/skeletons.png)", "",
        "### FP32 and the chosen variant", "", *bench_rows(bench), "",
        "## Devices", "",
        f"Duty cycle from the runtime run above (backbone {kf:.2f}, refiner {rf:.2f}). Each cell: estimate / budget, "
        "verdict (headroom).", "",
        *device_rows(reports), "",
        *([f"Not profiled at {precision} (no compute unit of theirs runs it): {', '.join(skipped)}.", ""]
          if skipped else []),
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
    return atomic_write_text(out / "report.md", "\n".join(lines) + "\n")


def _is_old_demo(folder: Path) -> bool:
    """A demo folder written before folders carried their marker: a report and its logs."""
    return (folder / "report.md").is_file() and (folder / "logs").is_dir()


def _demo(args) -> int:
    started = time.perf_counter()
    out = Path(args.out)
    if not Path(args.checkpoint).is_file():
        raise UsageError(f"{args.checkpoint}: --checkpoint: no such file")
    check_output_folder(out, "demo", inputs=(args.checkpoint,), recognise=_is_old_demo)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    mark_folder(out, "demo")
    plan = build_plan(out, Path(args.checkpoint), args.devices or device_names(), args.gate_sequences)
    done = []
    try:
        for step in plan.steps:
            done.append(run_step(step, out / "logs"))
        summary = json.loads(next(s for s in done if s.name == "runtime").stdout.read_text())
        duty = duty_cycle(summary)
        workers = os.cpu_count() or 1  # the profiles are independent and single-threaded
        done += run_steps(profile_steps(plan, *duty), out / "logs", workers)
        manifest = read_manifest(plan.bundle)
        precision, variant = chosen_precision(manifest)
        bench = None
        if variant is not None:
            done.append(run_step(bench_step(plan, variant), out / "logs"))
            done += run_steps(profile_steps(plan, *duty, variant=variant, precision=precision), out / "logs", workers)
            bench = json.loads((out / "bench.json").read_text())
    except StepError as err:  # a stage ran and failed: the demo's check failed, not its input
        print(f"error: {err}", file=sys.stderr)
        return EXIT_FAILED
    report = write_report(plan, done, started, manifest, summary, bench)
    print(f"report: {report} ({time.perf_counter() - started:.0f} s)")
    return 0


# One example command line per verb, shown by its --help.
EXAMPLES = {
    '': 'python -m demo --out out/demo',
}


def main(argv=None) -> int:
    parser, _ = make_parser("python -m demo", __doc__, verbs=False)
    parser.add_argument("--out", default="out/demo", help="demo folder (replaced; default out/demo)")
    parser.add_argument("--checkpoint", default="checkpoints/demo_small.pt")
    parser.add_argument("--devices", nargs="*", help="device profiles (default: every profile)")
    parser.add_argument("--gate-sequences", type=int, default=76, help="held-out sequences for the quantize gate (all 76 of the demo data)")
    parser.set_defaults(run=_demo)
    return run_cli(parser, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
