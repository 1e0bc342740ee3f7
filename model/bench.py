"""CPU timings of the model variants: forward (eval) and forward + backward (train).

One "frame" is a stereo pair; the batch is 2 frames, so the backbone sees 4 views.
Prints warm-up count, p50 / p90 over the repeats, threads and CPU model.
"""
from __future__ import annotations

import time

import numpy as np
import torch

from common.machine import cpu_model

from . import create_model
from .geometry import example_rig


def stereo_batch(cfg, batch: int = 2):
    lnes = torch.rand(batch, 2, cfg.input.channels, cfg.input.height, cfg.input.width)
    return (lnes, *example_rig(batch, cfg.input.height, cfg.input.width))


def forward_backward(model, inputs) -> None:
    out = model(*inputs)
    loss = out["joints_3d"].square().mean() + out["heatmaps"].square().mean() + out["mask_logits"].square().mean()
    loss = loss + model.classify(out["keypoints_2d_refined"].unsqueeze(1), out["confidence"].unsqueeze(1)).square().mean()
    loss.backward()


def time_ms(fn, repeat: int, warmup: int = 2) -> np.ndarray:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return np.array(times) * 1e3


def context_block_onnx(repeat: int) -> str:
    """The paper-size SSM context block (both views, 23 x 40 tokens) under torch and ONNX Runtime, 1 thread."""
    import tempfile
    import warnings

    import onnxruntime as ort

    context = create_model("paper", seed=0).backbone.context.eval()
    x = torch.randn(2, context[0].out_proj.out_channels, 23, 40)
    with tempfile.TemporaryDirectory() as tmp:
        path = f"{tmp}/context.onnx"
        with warnings.catch_warnings():  # the TorchScript exporter's deprecation notice
            warnings.simplefilter("ignore")
            torch.onnx.export(context, (x,), path, opset_version=17, dynamo=False, input_names=["x"])
        options = ort.SessionOptions()
        options.intra_op_num_threads = 1
        session = ort.InferenceSession(path, options, providers=["CPUExecutionProvider"])
    feed = {"x": x.numpy()}
    ort_ms = time_ms(lambda: session.run(None, feed), repeat, warmup=3)
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    with torch.no_grad():
        torch_ms = time_ms(lambda: context(x), repeat, warmup=3)
        err = np.abs(session.run(None, feed)[0] - context(x).numpy()).max()
    torch.set_num_threads(threads)
    return (f" paper SSM context block (2 views, 23x40 tokens, 1 thread): torch p50 {np.percentile(torch_ms, 50):.1f} ms, "
            f"ONNX Runtime p50 {np.percentile(ort_ms, 50):.1f} ms (x{np.percentile(torch_ms, 50) / np.percentile(ort_ms, 50):.2f}), "
            f"max |diff| {err:.1e}")


def run_bench(configs: list[str], repeat: int = 5) -> int:
    print(f"CPU: {cpu_model()}, torch threads: {torch.get_num_threads()}, batch: 2 stereo frames, warm-up: 2")
    for name in configs:
        model = create_model(name, seed=0)
        inputs = stereo_batch(model.cfg)
        model.eval()
        with torch.no_grad():
            fwd = time_ms(lambda: model(*inputs), repeat)
        model.train()
        train = time_ms(lambda: forward_backward(model, inputs), repeat)
        print(f"{name:>6} {model.cfg.input.width}x{model.cfg.input.height}: forward p50 {np.percentile(fwd, 50):8.1f} ms "
              f"p90 {np.percentile(fwd, 90):8.1f} ms | forward+backward p50 {np.percentile(train, 50):8.1f} ms "
              f"p90 {np.percentile(train, 90):8.1f} ms")
        if name == "tiny":
            p50 = np.percentile(train, 50)
            print(f"  tiny forward+backward target < 2000 ms: {p50:.0f} ms, {'PASS' if p50 < 2000 else 'FAIL'}")
    print(context_block_onnx(repeat * 4))
    return 0
