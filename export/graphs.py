"""The three deployment graphs, as thin modules around the model's own code, and their export.

- backbone:   both views as one batch of 2 (index 0 = left, 1 = right), gate state in and out.
- refiner:    triangulation + KeypointBEV with its iterations unrolled; the rig is an input.
- classifier: a (1, T, 188) window of frame features (`model.classifier.frame_features`:
  normalised keypoints and hand placement) -> 38 logits; T is fixed at export (`--frames`).

Each wrapper holds the submodule under the model's own attribute name, so ONNX node
names read `/backbone/stages.1/...`, the module path in the PyTorch model.

Every tensor of an exported graph has a static shape, and the graphs use only operators
that mobile accelerators take (NNAPI, CoreML ML Program): see `export.portable`. The
parity gate compares the result with the original PyTorch module.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path

import onnx
import torch
from torch import nn

from model.classifier import FRAME_FEATURES
from model.egoev import HEATMAP_STRIDE, EgoEVHandPose, detect_2d, lift_3d

from .portable import fold_constants, mobile_forms, rewrite_for_mobile, static_shape, target_operators

OPSET = 17


@dataclass(frozen=True)
class TensorSpec:
    name: str
    shape: tuple  # ints, or a string for a dynamic axis
    unit: str
    dtype: str = "float32"

    def as_dict(self) -> dict:
        return {"name": self.name, "dtype": self.dtype, "shape": list(self.shape), "unit": self.unit}


class BackboneGraph(nn.Module):
    def __init__(self, model: EgoEVHandPose):
        super().__init__()
        self.backbone = model.backbone
        self.temperature = model.cfg.softargmax_temperature

    def forward(self, lnes, gate_buffer, gate_mask):
        out = detect_2d(self.backbone, lnes, gate_buffer, gate_mask, self.temperature)
        return (out["heatmaps"], out["gate_mask"], out["features"], out["keypoints_2d"], out["confidence"],
                out["gate_buffer"])


class RefinerGraph(nn.Module):
    def __init__(self, model: EgoEVHandPose):
        super().__init__()
        self.refiner = model.refiner
        self.image_size = model.image_size
        self.undistort_iterations = model.cfg.undistort_iterations
        self.workspace_mm = model.workspace_mm

    def forward(self, features, keypoints_2d, confidence, K, dist, R, T):
        out = lift_3d(self.refiner, features, keypoints_2d, confidence, K, dist, R, T,
                      self.image_size, self.undistort_iterations, self.workspace_mm)
        return (out["joints_3d_init"], out["joints_3d_iters"], out["joints_3d"], out["keypoints_2d_refined"],
                out["keypoints_2d_iters"])


class ClassifierGraph(nn.Module):
    def __init__(self, model: EgoEVHandPose):
        super().__init__()
        self.classifier = model.classifier

    def forward(self, window):
        return self.classifier(window)


def graph_specs(model: EgoEVHandPose, window_frames: int = 24) -> dict[str, dict]:
    """Per graph: module, example-input builder, input and output TensorSpecs."""
    cfg = model.cfg
    h, w, c = cfg.input.height, cfg.input.width, cfg.input.channels
    fh, fw, f = h // HEATMAP_STRIDE, w // HEATMAP_STRIDE, cfg.backbone.feature_channels
    j, n = cfg.backbone.num_joints, cfg.refiner.iterations
    return {
        "backbone": {
            "module": BackboneGraph(model),
            "inputs": [TensorSpec("lnes", (2, c, h, w), "LNES, [0, 1] per polarity channel (0 OFF, 1 ON); batch = [left, right]"),
                       TensorSpec("gate_buffer", (2, c, h, w), "previous call's gate_buffer_out (zeros on the first frame)"),
                       TensorSpec("gate_mask", (2, 1, fh, fw), "previous call's mask (zeros on the first frame)")],
            "outputs": [TensorSpec("heatmaps", (2, j, fh, fw), "heatmap, ~[0, 1]"),
                        TensorSpec("mask", (2, 1, fh, fw), "hand probability [0, 1]"),
                        TensorSpec("features", (2, f, fh, fw), "feature map"),
                        TensorSpec("keypoints_2d", (2, j, 2), "px, image coordinates (u, v)"),
                        TensorSpec("confidence", (2, j), "[0, 1]"),
                        TensorSpec("gate_buffer_out", (2, c, h, w), "this call's LNES, next call's gate_buffer")],
        },
        "refiner": {
            "module": RefinerGraph(model),
            "inputs": [TensorSpec("features", (1, 2, f, fh, fw), "backbone features of [left, right]"),
                       TensorSpec("keypoints_2d", (1, 2, j, 2), "px"),
                       TensorSpec("confidence", (1, 2, j), "[0, 1]"),
                       TensorSpec("K", (1, 2, 3, 3), "px, intrinsics at the model's input resolution"),
                       TensorSpec("dist", (1, 2, 5), "radtan [k1, k2, p1, p2, k3]"),
                       TensorSpec("R", (1, 3, 3), "rotation camera 0 -> camera 1"),
                       TensorSpec("T", (1, 3), "mm, translation camera 0 -> camera 1")],
            "outputs": [TensorSpec("joints_3d_init", (1, j, 3), "mm, camera-0 frame, triangulated"),
                        TensorSpec("joints_3d_iters", (1, n, j, 3), "mm, camera-0 frame, after each iteration"),
                        TensorSpec("joints_3d", (1, j, 3), "mm, camera-0 frame, final"),
                        TensorSpec("keypoints_2d_refined", (1, 2, j, 2), "px, reprojection of the final pose"),
                        TensorSpec("keypoints_2d_iters", (1, n, 2, j, 2), "px, reprojection after each iteration")],
        },
        "classifier": {
            "module": ClassifierGraph(model),
            "inputs": [TensorSpec("window", (1, min(window_frames, cfg.classifier.max_frames), FRAME_FEATURES),
                                  "frame features (hands.frame_features), oldest first")],
            "outputs": [TensorSpec("logits", (1, cfg.classifier.num_classes), "gesture logits")],
            "example_frames": window_frames,
        },
    }


def export_graph(module: nn.Module, args: tuple, inputs: list[TensorSpec], outputs: list[TensorSpec],
                 path: str | Path, target: str = "mobile") -> onnx.ModelProto:
    """Export the module's mobile forms with the TorchScript exporter at static shapes, fold
    the constants, spell the operators mobile accelerators lack with ones they take
    (`export.portable`; `target` keeps native what a named accelerator runs), then run the
    full checker and strict shape inference."""
    dynamic = [s.name for s in inputs + outputs if any(isinstance(d, str) for d in s.shape)]
    if dynamic:
        raise ValueError(f"export: tensors {dynamic} have dynamic axes; every exported shape is static")
    native = target_operators(target)
    module = mobile_forms(module, native).eval()
    with warnings.catch_warnings():  # the TorchScript exporter's deprecation notice
        warnings.simplefilter("ignore")
        torch.onnx.export(module, args, str(path), opset_version=OPSET, dynamo=False,
                          input_names=[s.name for s in inputs], output_names=[s.name for s in outputs],
                          do_constant_folding=True)
    proto = rewrite_for_mobile(fold_constants(onnx.load(str(path))), native)
    onnx.checker.check_model(proto, full_check=True)
    inferred = onnx.shape_inference.infer_shapes(proto, check_type=True, strict_mode=True)
    loose = [vi.name for vi in inferred.graph.value_info if static_shape(vi) is None]
    if loose:
        raise ValueError(f"export: {len(loose)} tensors without a static shape, e.g. {loose[:3]}")
    onnx.save(proto, str(path))
    return proto
