"""ONNX Runtime CPU against PyTorch eager, per graph and config, measured in one run.

Each graph gets warm-up runs, then `repeat` timed runs; p50 / p90 / p99 and the
eager / ORT ratio of the p50s are printed with the thread count and CPU model.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import torch

from common.machine import cpu_model
from model import create_model
from model.bench import time_ms
from model.geometry import example_rig

from .graphs import export_graph, graph_specs
from bundle import make_session

from .parity import parity_inputs


def _pcts(t: np.ndarray) -> str:
    p50, p90, p99 = np.percentile(t, [50, 90, 99])
    return f"{p50:8.2f} {p90:8.2f} {p99:8.2f}"


def run_bench(configs: list[str], repeat: int = 20, threads: int = 2, warmup: int = 3) -> int:
    torch.set_num_threads(threads)
    print(f"CPU: {cpu_model()}; threads: torch {threads}, ONNX Runtime {threads}; warm-up {warmup}, repeat {repeat}")
    print(f"{'config':<7}{'graph':<11}{'torch p50/p90/p99 ms':>27}{'ORT p50/p90/p99 ms':>27}{'torch/ORT':>11}")
    for name in configs:
        model = create_model(name, seed=0).eval()
        h, w = model.image_size
        inputs = parity_inputs(model, example_rig(1, h, w), samples=1)
        with tempfile.TemporaryDirectory() as tmp:
            for graph, spec in graph_specs(model).items():
                args = inputs[graph][0]
                path = Path(tmp) / f"{graph}.onnx"
                export_graph(spec["module"], args, spec["inputs"], spec["outputs"], path)
                session = make_session(path, threads)
                feed = {s.name: a.numpy() for s, a in zip(spec["inputs"], args)}
                n = repeat if name != "paper" or graph == "classifier" else max(5, repeat // 4)
                with torch.no_grad():
                    eager = time_ms(lambda: spec["module"](*args), n, warmup)
                onnx_ms = time_ms(lambda: session.run(None, feed), n, warmup)
                ratio = np.percentile(eager, 50) / np.percentile(onnx_ms, 50)
                print(f"{name:<7}{graph:<11}{_pcts(eager):>27}{_pcts(onnx_ms):>27}{ratio:>10.2f}x", flush=True)
    return 0
