"""The demo's steps: each one a command line of a stage, run in order, timed and logged.

Every step is a `python -m <stage> <verb>` a user could type; the demo adds nothing
those commands do not do, so the report's figures can be reproduced one by one.
"""
from __future__ import annotations

import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

from hands.gestures import GESTURES

# Participant 1 is in the HETER test split, participant 0 in its train split (sim/dataset.py):
# the gate is measured on unseen people, calibration uses seen ones.
TEST_PARTICIPANT, TRAIN_PARTICIPANT = 1, 0
# The demo checkpoint was trained on data of seed 0; seed 3 draws another simulated sensor,
# so the gate, the runtime and the evaluation judge the model on a camera it never saw.
DATA_SEED = 3
# The demo gates on 76 sequences, where one flipped gesture is 1.3 points and the Top-1 drop of
# a variant with no flip at all is only bounded at 4.7 points: a 1-point allowance could never
# pass there. The demo allows what its sequences can decide; `make quantize` gates the full
# split at the default 1 point.
DEMO_TOP1_ALLOWANCE_POINTS = 10.0
# The plan: the headset's NPU and a CPU-only board, on this many HETER test sequences (the
# plan prints the interval widths they buy); the headset's choice is what the runtime runs.
PLAN_DEVICES = ("xr2_gen2", "raspberry_pi_5")
PLAN_SEQUENCES = 8


@dataclass
class Step:
    name: str
    argv: list[str]
    allowed_codes: tuple[int, ...] = (0,)
    why: str = ""
    seconds: float = 0.0
    code: int | None = None
    log: Path | None = None  # the step's stderr (set by run_step)
    stdout: Path | None = None  # the step's stdout (set by run_step)
    exclusive: bool = False  # it measures this machine: run_steps runs it with nothing beside it

    @property
    def command(self) -> str:
        return " ".join(["python"] + self.argv[1:])


class StepError(RuntimeError):
    """A step exited with a code it is not allowed to."""


@dataclass
class Plan:
    out: Path
    checkpoint: Path
    device_names: list[str]
    steps: list[Step] = field(default_factory=list)

    @property
    def data(self) -> Path:
        return self.out / "data"

    @property
    def bundle(self) -> Path:
        return self.out / "bundle"

    def recording(self) -> Path:
        """The runtime's input: the first HETER test sequence with both hands moving."""
        gesture = next(g.index for g in GESTURES if g.hands == "both")
        return self.data / "sequences" / f"p{TEST_PARTICIPANT:02d}_g{gesture:02d}_r0_normal"


def build_plan(out: Path, checkpoint: Path, device_names: list[str], gate_sequences: int) -> Plan:
    """The fixed steps, data to evaluation; the profiler steps follow from the runtime's run."""
    py = sys.executable
    plan = Plan(out, checkpoint, device_names)
    data, bundle = plan.data, plan.bundle
    add = plan.steps.append
    add(Step("data", [py, "-m", "sim", "generate", "--out", str(data), "--preset", "default",
                      "--participants", f"{TRAIN_PARTICIPANT},{TEST_PARTICIPANT}", "--reps", "0-1",
                      "--lighting", "normal", "--seed", str(DATA_SEED), "--workers", "2", "--no-progress"],
             why="two repetitions of all 38 gestures for a HETER train and a HETER test participant, 320x180, "
                 "drawn with a seed (a sensor) no training sequence used"))
    add(Step("bundle", [py, "-m", "export", "bundle", "--checkpoint", str(checkpoint),
                        "--calibration", str(data / "calibration.yaml"), "--out", str(bundle),
                        "--recording", str(plan.recording())],
             why="FP32 graphs, parity with PyTorch, conformance vectors and the recording"))
    add(Step("quantize", [py, "-m", "quantize", str(bundle), "--precision", "all", "--data", str(data),
                          "--split", "heter", "--gate-sequences", str(gate_sequences),
                          "--max-top1-drop", f"{DEMO_TOP1_ALLOWANCE_POINTS:g}",
                          "--calibration-sequences", "4", "--max-float-layers", "2", "--runs", "50",
                          "--no-progress"],
             allowed_codes=(0, 1), why="INT8 / FP16 variants; exit 1 means a variant failed the gate and was left out"))
    add(Step("mobile", [py, "-m", "export", "mobile", str(bundle)],
             why="every variant as ONNX Runtime Mobile .ort files, the operator list of a minimal build, "
                 "and what NNAPI / CoreML would run"))
    add(Step("conformance", [py, "-m", "runtime", "conformance", str(bundle), "--json", str(out / "conformance.json")],
             why="every conformance vector, FP32 and variants, on ONNX Runtime CPU"))
    add(Step("replay", [py, "-m", "runtime", "replay", str(bundle)],
             why="the bundle's recording frame by frame in ALWAYS-FULL mode against PyTorch"))
    devices = [a for d in PLAN_DEVICES for a in ("--device", d)]
    add(Step("plan", [py, "-m", "device_profiles", "plan", str(bundle), "--data", str(data), *devices, "--rate", "60",
                      "--sequences", str(PLAN_SEQUENCES), "--out", str(out / "plan"), "--write", PLAN_DEVICES[0]],
             allowed_codes=(0, 1),
             why=f"the most accurate variant, unit and scheduler setting within each device's budgets, recorded in "
                 f"the bundle for {PLAN_DEVICES[0]}; exit 1 means a device has nothing that fits"))
    rec = plan.recording()
    add(Step("runtime", [py, "-m", "runtime", "run", "--bundle", str(bundle), "--left", str(rec / "left.raw"),
                         "--right", str(rec / "right.raw"), "--out", str(out / "poses.jsonl"),
                         "--can", "virtual:demo", "--quiet"],
             why=f"the configuration planned for {PLAN_DEVICES[0]} (the bundle's runtime.yaml), with JSONL and "
                 "virtual-CAN outputs"))
    add(Step("evaluate", [py, "-m", "model", "evaluate", "--checkpoint", str(checkpoint), "--data", str(data),
                          "--split", "heter", "--json", str(out / "eval.json"), "--plots", str(out / "figures")],
             why="PCK curve and gesture confusion of the checkpoint on the unseen participant"))
    return plan


BENCH_SEQUENCES = 8


def bench_step(plan: Plan, variant: str) -> Step:
    """FP32 and `variant` side by side in the runtime, both modes, on held-out sequences."""
    return Step("bench", [sys.executable, "-m", "runtime", "bench", "--bundle", str(plan.bundle), "--data",
                          str(plan.data), "--sequences", str(BENCH_SEQUENCES), "--rates", "60", "--variant", variant,
                          "--json", str(plan.out / "bench.json")],
                why=f"MPJPE, Top-1 and frames/s of FP32 and {variant} in the runtime, interleaved")


def runs_precision(device: str, precision: str) -> bool:
    """Whether the device profile names a compute unit for `precision` (a CPU-only host has
    none for fp16: `profile` would refuse it)."""
    from device_profiles import load_profile

    return load_profile(device).default_unit.get(precision) is not None


def profile_steps(plan: Plan, keyframe_fraction: float, refine_fraction: float, variant: str | None = None,
                  precision: str = "fp32") -> list[Step]:
    """One profiler step per device that runs `precision`, at the duty cycle the runtime
    measured, on the FP32 graphs or on a quantized variant's."""
    py, out = sys.executable, plan.out
    steps = []
    for name in plan.device_names:
        if not runs_precision(name, precision):
            continue
        tag = f"{name}@{variant}" if variant else name
        argv = [py, "-m", "device_profiles", "profile", str(plan.bundle), "--device", name,
                "--duty-cycle", f"{keyframe_fraction:.4f},{refine_fraction:.4f}", "--precision", precision,
                "--json", str(out / "profiles" / f"{tag}.json"), "--charts", str(out / "profiles" / tag)]
        if variant:
            argv += ["--variant", variant]
        # The host profile probes this CPU's speed, which a profile beside it would slow.
        steps.append(Step(f"profile:{tag}", argv, why="latency, FPS, power and memory verdicts",
                          exclusive=name == "host"))
    return steps


def run_step(step: Step, logs: Path, echo=print) -> Step:
    """Run one step: stdout to logs/<name>.out, stderr to logs/<name>.log; raise StepError on
    an exit code the step may not return."""
    return run_steps([step], logs, 1, echo)[0]


def run_steps(steps: list[Step], logs: Path, workers: int = 1, echo=print) -> list[Step]:
    """Run independent steps, up to `workers` at once and an `exclusive` one alone, each
    logged as run_step logs it. After a step fails no other starts, and StepError names the
    first failed one once the running ones have ended."""
    logs.mkdir(parents=True, exist_ok=True)
    pending, running, failed = list(steps), [], None
    while running or (pending and failed is None):
        while pending and failed is None and len(running) < max(1, workers) and not (
                running and (pending[0].exclusive or any(r.step.exclusive for r in running))):
            running.append(_start(pending.pop(0), logs, echo))
        time.sleep(0.02)
        for run in [r for r in running if r.proc.poll() is not None]:
            running.remove(run)
            step = _finish(run, echo)
            if step.code not in step.allowed_codes and failed is None:
                failed = step
    if failed is not None:
        tail = (failed.stdout.read_text(errors="replace") + failed.log.read_text(errors="replace"))[-2000:]
        raise StepError(f"step '{failed.name}' failed with exit code {failed.code} (log {failed.log}):\n{tail}")
    return steps


class _Running(NamedTuple):
    step: Step
    proc: subprocess.Popen
    files: tuple  # the step's open stdout and stderr logs
    started: float


def _start(step: Step, logs: Path, echo) -> _Running:
    stem = step.name.replace(":", "_")
    step.log, step.stdout = logs / f"{stem}.log", logs / f"{stem}.out"
    echo(f"[{step.name}] {step.command}")
    out, err = open(step.stdout, "w"), open(step.log, "w")
    proc = subprocess.Popen(step.argv, stdout=out, stderr=err, stdin=subprocess.DEVNULL)
    return _Running(step, proc, (out, err), time.perf_counter())


def _finish(run: _Running, echo) -> Step:
    step = run.step
    step.code = run.proc.wait()
    step.seconds = time.perf_counter() - run.started
    for f in run.files:
        f.close()
    echo(f"[{step.name}] exit {step.code} in {step.seconds:.1f} s")
    return step
