"""EgoEV-HandPose: backbone on both views -> soft-argmax -> triangulation -> KeypointBEV -> classifier.

The two halves of a frame are module-level functions of the submodule they run
(`detect_2d` of the backbone, `lift_3d` of the refiner), so that the exported
graphs call exactly the code the PyTorch model calls.
"""
from __future__ import annotations

import torch
from torch import nn

from .classifier import GestureClassifier, frame_features
from .config import ModelConfig, load_config
from .egoblaze import HEATMAP_STRIDE, EgoBlaze
from .geometry import heatmap_to_image_coords, soft_argmax_2d, triangulate_pixels
from .keypoint_bev import KeypointBEV


def detect_2d(backbone: EgoBlaze, lnes: torch.Tensor, gate_buffer: torch.Tensor | None,
              gate_mask: torch.Tensor | None, temperature: float) -> dict[str, torch.Tensor]:
    """Views as a batch: lnes (N, 2, H, W) -> backbone outputs plus keypoints_2d (N, 42, 2)
    image px and confidence (N, 42) in [0, 1] from the soft-argmax of the heatmaps."""
    out = backbone(lnes, gate_buffer, gate_mask)
    uv, conf = soft_argmax_2d(out["heatmaps"], temperature)
    return {**out, "keypoints_2d": heatmap_to_image_coords(uv, HEATMAP_STRIDE), "confidence": conf}


def lift_3d(refiner: KeypointBEV | None, features: torch.Tensor, keypoints: torch.Tensor, confidence: torch.Tensor,
            K: torch.Tensor, dist: torch.Tensor, R: torch.Tensor, T: torch.Tensor,
            image_size: tuple[int, int], undistort_iterations: int,
            workspace_mm: tuple[tuple[float, ...], tuple[float, ...]]) -> dict[str, torch.Tensor]:
    """features (B, 2, F, h, w), keypoints (B, 2, 42, 2) px, confidence (B, 2, 42) ->
    joints_3d_init (B, 42, 3) mm by weighted triangulation clipped into the workspace box
    (min, max), plus the refiner's outputs (none when `refiner` is None)."""
    init = triangulate_pixels(keypoints, confidence, K, dist, R, T, iterations=undistort_iterations)
    low, high = (init.new_tensor(b) for b in workspace_mm)
    init = torch.maximum(torch.minimum(init, high), low)
    if refiner is None:
        return {"joints_3d_init": init}
    return {"joints_3d_init": init, **refiner(features, init, K, dist, R, T, image_size)}


class EgoEVHandPose(nn.Module):
    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.cfg = cfg
        self.backbone = EgoBlaze(cfg.backbone, cfg.input.channels)
        self.refiner = KeypointBEV(cfg.refiner, cfg.backbone.feature_channels, cfg.backbone.num_joints)
        self.classifier = GestureClassifier(cfg.classifier)

    @property
    def image_size(self) -> tuple[int, int]:
        return self.cfg.input.height, self.cfg.input.width

    @property
    def workspace_mm(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        return self.cfg.workspace_min_mm, self.cfg.workspace_max_mm

    def forward(self, lnes: torch.Tensor, K: torch.Tensor, dist: torch.Tensor, R: torch.Tensor, T: torch.Tensor,
                gate_buffer: torch.Tensor | None = None, gate_mask: torch.Tensor | None = None,
                refine: bool = True) -> dict[str, torch.Tensor]:
        """One stereo frame; refine=False stops at the triangulation (joints_3d_init).

        lnes: (B, 2 views, 2, H, W); K (B, 2, 3, 3) and dist (B, 2, 5) for the H x W images;
        R (B, 3, 3), T (B, 3) mm map camera 0 into camera 1; gate state as returned by the
        previous call (flattened views, (2B, ...)), or None for the first frame.
        Per-view outputs are (B, 2, ...); 3D outputs are mm in the camera-0 frame.
        """
        b, v, c, h, w = lnes.shape
        if v != 2 or (h, w) != self.image_size:
            raise ValueError(f"lnes: expected (B, 2, {c}, {self.image_size[0]}, {self.image_size[1]}), got {tuple(lnes.shape)}")
        views = detect_2d(self.backbone, lnes.reshape(b * v, c, h, w), gate_buffer, gate_mask,
                          self.cfg.softargmax_temperature)
        per_view = {k: views[k].reshape(b, v, *views[k].shape[1:])
                    for k in ("heatmaps", "mask_logits", "features", "keypoints_2d", "confidence")}
        lifted = lift_3d(self.refiner if refine else None, per_view["features"], per_view["keypoints_2d"],
                         per_view["confidence"],
                         K, dist, R, T, self.image_size, self.cfg.undistort_iterations, self.workspace_mm)
        return {**per_view, **lifted, "gate_buffer": views["gate_buffer"], "gate_mask": views["gate_mask"]}

    def classify(self, keypoints_seq: torch.Tensor, confidence_seq: torch.Tensor) -> torch.Tensor:
        """(B, T, 2, 42, 2) refined 2D keypoints px and (B, T, 2, 42) their backbone
        confidence -> (B, 38) gesture logits."""
        h, w = self.image_size
        return self.classifier(frame_features(keypoints_seq, confidence_seq, w, h))


def create_model(name: str | ModelConfig = "small", seed: int | None = None) -> EgoEVHandPose:
    """Build a variant by config name (`paper`, `small`, `tiny`), YAML path or ModelConfig."""
    cfg = name if isinstance(name, ModelConfig) else load_config(name)
    if seed is not None:
        torch.manual_seed(seed)
    return EgoEVHandPose(cfg)
