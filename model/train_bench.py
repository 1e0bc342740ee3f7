"""Training throughput (`python -m model bench --train`): per stage, stereo frames per
second and where a step's time goes (waiting for data, forward, backward, optimiser), with
the FLOP/s the forward and backward achieve against this machine's convolution peak.

Two pipelines run in one process on the same sequences, one after the other: `before`,
the settings training had before the input cache (LNES computed from the events for every
item, in one loader worker; fp32; no compilation), and `after`, the training config's own.
Their ratio is the speed-up; both halves share the machine's state of the moment, so it
is the figure to quote, not either absolute rate.
"""
from __future__ import annotations

import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from torch.utils.flop_counter import FlopCounterMode

from common.machine import cpu_model
from dataset import load_dataset, load_sequence

from .config import load_config
from .data import SequenceCache
from .train import TrainConfig, Trainer, load_train_config

BEFORE = {"input_cache": False, "workers": 1, "precision": "fp32", "compile": False, "threads": 0}
PHASES = ("data", "forward", "backward", "optimizer")


def conv_peak_flops(repeat: int = 20) -> float:
    """FLOP/s of torch's best case on this CPU at the current thread count: a dense 3 x 3
    convolution, 64 to 64 channels on (8, 64, 90, 160), channels-last fp32, forward."""
    conv = torch.nn.Conv2d(64, 64, 3, padding=1, bias=False).to(memory_format=torch.channels_last)
    x = torch.randn(8, 64, 90, 160).contiguous(memory_format=torch.channels_last)
    flops = 2 * 64 * 64 * 9 * 90 * 160 * 8
    best = float("inf")
    with torch.no_grad():
        conv(x)
        for _ in range(repeat):
            start = time.perf_counter()
            conv(x)
            best = min(best, time.perf_counter() - start)
    return flops / best


def step_flops(trainer: Trainer, run) -> int:
    """FLOPs of one training step: the forward pass counted by torch's counter (matrix
    products and convolutions, 2 per multiply-accumulate; elementwise work not counted),
    with each trained module's counted three times (forward, and the gradients of its
    inputs and of its weights). The counter's own backward count treats depthwise
    convolutions as dense, so it is not used."""
    batch = trainer._on_device(next(run.batches))
    clips = trainer._on_device(next(run.clip_batches)) if run.clip_batches else None
    counter = FlopCounterMode(display=False)
    with counter, torch.no_grad():
        run.net(batch, clips)
    counts = {name.split(".")[-1]: sum(ops.values()) for name, ops in counter.get_flop_counts().items()}
    trained = {name for name, module in trainer.model.named_children()
               if any(p.requires_grad for p in module.parameters())}
    parts = {name: counts.get(name, 0) for name, _ in trainer.model.named_children()}
    rest = counter.get_total_flops() - sum(parts.values())
    return rest + sum(flops * (3 if name in trained else 1) for name, flops in parts.items())


def time_stage(tcfg: TrainConfig, stage: str, data: Path, sequences: list[SequenceCache], steps: int,
               warmup: int, device: str, cache_dir: Path) -> dict:
    """Run `stage` from scratch for warmup + steps steps in a scratch folder; the phase
    times of the timed steps (seconds each), the stage's FLOPs per step and the set-up
    time (which includes building the input cache where `cache_dir` does not hold it)."""
    with tempfile.TemporaryDirectory(prefix="train_bench_") as tmp:
        start = time.perf_counter()
        trainer = Trainer(tcfg, data, tmp, log=lambda *_: None, sequences=sequences, device=device,
                          cache_dir=cache_dir)
        setup_s = time.perf_counter() - start
        run = trainer.start_stage(stage, None)
        flops = step_flops(trainer, run)
        times = {p: [] for p in PHASES}
        for i in range(warmup + steps):
            last = time.perf_counter()

            def clock(phase):
                nonlocal last
                if trainer.device.type == "cuda":
                    torch.cuda.synchronize()
                now = time.perf_counter()
                if i >= warmup:
                    times[phase].append(now - last)
                last = now
            trainer.train_step(run, clock)
        del run
    batch = getattr(tcfg.stages, stage).batch_size or tcfg.batch_size
    step_s = np.sum([times[p] for p in PHASES], axis=0)
    return {"batch": batch, "setup_s": setup_s, "flops": flops, "step_s": step_s,
            **{p: np.asarray(times[p]) for p in PHASES}}


def format_row(name: str, r: dict, peak: float) -> str:
    step = float(np.median(r["step_s"]))
    compute = float(np.median(r["forward"] + r["backward"]))
    ms = " ".join(f"{p} {np.median(r[p]) * 1e3:6.0f}" for p in PHASES)
    achieved = r["flops"] / compute
    return (f"  {name:<7} {r['batch'] / step:6.1f} frames/s | step {step * 1e3:6.0f} ms: {ms} | "
            f"{achieved / 1e9:5.1f} GFLOP/s = {achieved / peak * 100:4.1f} % of peak | setup {r['setup_s']:.0f} s")


def run_train_bench(config: str, data: str | Path, stages: list[str], steps: int = 20, warmup: int = 3,
                    sequences: int = 96, device: str = "cpu") -> int:
    """Print the `before` and `after` pipelines of `config` on the first `sequences`
    training sequences of `data`, per stage, and their frames-per-second ratio."""
    data = Path(data)
    after = load_train_config(config)
    before = dataclasses.replace(after, **BEFORE)
    cfg = load_config(after.model)
    dataset = load_dataset(data)
    names = dataset.list(after.split, "train")[:sequences]
    print(f"CPU: {cpu_model()}; torch threads {torch.get_num_threads()}; device {device}")
    print(f"config {config} (model {after.model}), {len(names)} training sequences of {data}; "
          f"{warmup} warm-up + {steps} timed steps per stage and pipeline; medians")
    loaded = [SequenceCache(load_sequence(dataset.path(n)), cfg.input.width, cfg.input.height) for n in names]
    peak = conv_peak_flops()
    print(f"convolution peak (dense 3x3, 64 ch, fp32): {peak / 1e9:.1f} GFLOP/s")
    changed = {k: getattr(after, k) for k in BEFORE if getattr(after, k) != BEFORE[k]}
    print(f"before: {BEFORE}\nafter:  the config's own ({changed or 'the same'})")
    with tempfile.TemporaryDirectory(prefix="train_bench_inputs_") as cache_dir:
        for stage in stages:
            rows = {name: time_stage(tcfg, stage, data, loaded, steps, warmup, device, Path(cache_dir))
                    for name, tcfg in (("before", before), ("after", after))}
            print(f"{stage}: {rows['after']['flops'] / 1e9:.2f} GFLOP per step (forward + backward)")
            for name, r in rows.items():
                print(format_row(name, r, peak))
            fps = {n: r["batch"] / float(np.median(r["step_s"])) for n, r in rows.items()}
            print(f"  after / before: x{fps['after'] / fps['before']:.2f} frames/s")
    return 0
