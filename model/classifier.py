"""Temporal gesture classifier over refined 2D keypoint sequences (paper Sec. III-C)."""
from __future__ import annotations

import torch
from torch import nn

from .blocks import EncoderLayer
from .config import ClassifierConfig

JOINTS_PER_HAND = 21
WRIST, MIDDLE_MCP = 0, 9
FRAME_FEATURES = 2 * 2 * 2 * JOINTS_PER_HAND  # views x hands x 21 joints x (u, v) = 168


def normalize_keypoints(keypoints: torch.Tensor, eps: float = 1e-5) -> torch.Tensor:
    """Wrist-centred, palm-scaled frame vectors (paper eqs. 6-7).

    keypoints: (..., 2 views, 42, 2) px. Each hand in each view is shifted so its
    wrist (joint 0) is the origin and divided by its palm length (wrist to middle
    MCP, joint 9). Returns (..., 168) dimensionless, ordered view, joint, coordinate.
    """
    if keypoints.shape[-3:] != (2, 2 * JOINTS_PER_HAND, 2):
        raise ValueError(f"keypoints: expected (..., 2, 42, 2), got {tuple(keypoints.shape)}")
    hands = keypoints.unflatten(-2, (2, JOINTS_PER_HAND))  # (..., view, hand, 21, 2)
    centred = hands - hands[..., WRIST:WRIST + 1, :]
    palm = centred[..., MIDDLE_MCP:MIDDLE_MCP + 1, :].norm(dim=-1, keepdim=True)
    return (centred / (palm + eps)).flatten(-4)


class GestureClassifier(nn.Module):
    """(B, T, 168) frame vectors -> (B, 38) logits: linear embed, CLS token, learned
    temporal positions, pre-norm transformer encoder, MLP head on the CLS output."""

    def __init__(self, cfg: ClassifierConfig):
        super().__init__()
        self.cfg = cfg
        self.embed = nn.Linear(FRAME_FEATURES, cfg.dim)
        self.cls_token = nn.Parameter(torch.zeros(1, 1, cfg.dim))
        self.pos_embed = nn.Parameter(torch.randn(1, cfg.max_frames + 1, cfg.dim) * 0.02)
        self.layers = nn.Sequential(*[EncoderLayer(cfg.dim, cfg.heads, cfg.ffn_dim, cfg.dropout) for _ in range(cfg.layers)])
        self.norm = nn.LayerNorm(cfg.dim)
        self.head = nn.Sequential(nn.Linear(cfg.dim, cfg.head_hidden), nn.GELU(), nn.Dropout(cfg.dropout),
                                  nn.Linear(cfg.head_hidden, cfg.num_classes))

    def forward(self, frames: torch.Tensor) -> torch.Tensor:
        b, t, f = frames.shape
        if f != FRAME_FEATURES:
            raise ValueError(f"frames: expected (B, T, {FRAME_FEATURES}), got {tuple(frames.shape)}")
        if t > self.cfg.max_frames:
            raise ValueError(f"frames: T={t} exceeds classifier.max_frames={self.cfg.max_frames}")
        x = torch.cat([self.cls_token.expand(b, -1, -1), self.embed(frames)], dim=1)
        x = self.layers(x + self.pos_embed[:, : t + 1])
        return self.head(self.norm(x[:, 0]))
