"""What a quantize run is asked for: the variants and their recipes, and the run's options."""

from __future__ import annotations

from dataclasses import dataclass

from . import gate as G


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
