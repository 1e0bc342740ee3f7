"""EgoEV-HandPose: backbone on both views -> soft-argmax -> triangulation -> KeypointBEV -> classifier."""
from __future__ import annotations

import torch
from torch import nn

from .classifier import GestureClassifier, normalize_keypoints
from .config import ModelConfig, load_config
from .egoblaze import EgoBlaze
from .geometry import heatmap_to_image_coords, soft_argmax_2d, triangulate_pixels
from .keypoint_bev import KeypointBEV

HEATMAP_STRIDE = 4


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

    def keypoints_2d(self, heatmaps: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(N, 42, h, w) heatmaps -> keypoints (N, 42, 2) image px, confidence (N, 42) in [0, 1]."""
        uv, conf = soft_argmax_2d(heatmaps, self.cfg.softargmax_temperature)
        return heatmap_to_image_coords(uv, HEATMAP_STRIDE), conf

    def forward(self, lnes: torch.Tensor, K: torch.Tensor, dist: torch.Tensor, R: torch.Tensor, T: torch.Tensor,
                gate_buffer: torch.Tensor | None = None, gate_mask: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
        """One stereo frame.

        lnes: (B, 2 views, 2, H, W); K (B, 2, 3, 3) and dist (B, 2, 5) for the H x W images;
        R (B, 3, 3), T (B, 3) mm map camera 0 into camera 1; gate state as returned by the
        previous call (flattened views, (2B, ...)), or None for the first frame.
        Per-view outputs are (B, 2, ...); 3D outputs are mm in the camera-0 frame.
        """
        b, v, c, h, w = lnes.shape
        if v != 2 or (h, w) != self.image_size:
            raise ValueError(f"lnes: expected (B, 2, {c}, {self.image_size[0]}, {self.image_size[1]}), got {tuple(lnes.shape)}")
        bb = self.backbone(lnes.reshape(b * v, c, h, w), gate_buffer, gate_mask)
        uv, conf = self.keypoints_2d(bb["heatmaps"])
        uv, conf = uv.reshape(b, v, *uv.shape[1:]), conf.reshape(b, v, -1)
        init = triangulate_pixels(uv, conf, K, dist, R, T)
        features = bb["features"].reshape(b, v, *bb["features"].shape[1:])
        out = self.refiner(features, init, K, dist, R, T, self.image_size)
        per_view = {k: bb[k].reshape(b, v, *bb[k].shape[1:]) for k in ("heatmaps", "mask_logits")}
        return {**per_view, "features": features, "keypoints_2d": uv, "confidence": conf,
                "joints_3d_init": init, **out, "gate_buffer": bb["gate_buffer"], "gate_mask": bb["gate_mask"]}

    def classify(self, keypoints_seq: torch.Tensor) -> torch.Tensor:
        """(B, T, 2, 42, 2) refined 2D keypoints px -> (B, 38) gesture logits."""
        return self.classifier(normalize_keypoints(keypoints_seq))


def create_model(name: str | ModelConfig = "small", seed: int | None = None) -> EgoEVHandPose:
    """Build a variant by config name (`paper`, `small`, `tiny`), YAML path or ModelConfig."""
    cfg = name if isinstance(name, ModelConfig) else load_config(name)
    if seed is not None:
        torch.manual_seed(seed)
    return EgoEVHandPose(cfg)
