"""Scratch INT8 variants of a bundle's graphs, for profiling and the host benchmark.

Not the shipping quantizer (that is the quantize stage, gated on accuracy): a copy of the
bundle with `int8/<graph>.onnx` beside the fp32 graphs: static QDQ (u8 activations, s8
weights) for the backbone, calibrated on a few random LNES-like frames, and dynamic
quantization of the MatMuls for the refiner and the classifier.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from onnxruntime.quantization import CalibrationDataReader, QuantFormat, QuantType, quantize_dynamic, quantize_static

import bundle as fmt
from common.outputs import folder_output

from .profiler import conformance_feeds, load_manifest


class RandomReader(CalibrationDataReader):
    """`samples` feeds: the conformance inputs with sparse random events in the LNES planes."""

    def __init__(self, base: dict[str, np.ndarray], samples: int = 4, seed: int = 0):
        rng = np.random.default_rng(seed)
        self._feeds = []
        for _ in range(samples):
            feed = {}
            for k, v in base.items():
                noise = (rng.random(v.shape) < 0.05) * rng.random(v.shape)
                feed[k] = np.clip(v + noise, 0, 1).astype(v.dtype) if k != "gate_mask" else v
            self._feeds.append(feed)
        self._it = iter(self._feeds)

    def get_next(self):
        return next(self._it, None)


def make_int8_bundle(bundle: str | Path, out: str | Path, samples: int = 4) -> Path:
    """Copy `bundle` to `out` and add int8/{backbone,refiner,classifier}.onnx plus a
    `variants.int8` entry (no conformance vectors: for costing and timing only); returns
    `out`. Replaces `out` atomically."""
    bundle, out = Path(bundle), Path(out)
    manifest = load_manifest(bundle)
    with folder_output(out, "bundle", inputs=(bundle,), recognise=fmt.is_bundle, mark=False) as tmp:
        shutil.copytree(bundle, tmp, dirs_exist_ok=True)
        shutil.rmtree(tmp / "int8", ignore_errors=True)
        (tmp / "int8").mkdir()
        feeds = conformance_feeds(bundle, manifest, "backbone")
        src = {g: bundle / fmt.graph_entry(manifest, fmt.FP32, g)["file"] for g in fmt.GRAPHS}
        quantize_static(str(src["backbone"]), str(tmp / "int8" / "backbone.onnx"),
                        RandomReader(feeds, samples), quant_format=QuantFormat.QDQ,
                        activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8)
        for g in ("refiner", "classifier"):
            quantize_dynamic(str(src[g]), str(tmp / "int8" / f"{g}.onnx"), weight_type=QuantType.QInt8)
        manifest["variants"]["int8"] = {
            "precision": "int8", "gate": None,
            "graphs": {g: {"file": f"int8/{g}.onnx", "precision": "int8", "sha256": ""} for g in fmt.GRAPHS},
            "method": "scratch: static QDQ u8/s8 (backbone, random calibration), dynamic s8 (refiner, classifier)"}
        fmt.write_manifest(tmp, manifest)
    return out
