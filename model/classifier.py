"""Temporal gesture classifier over refined 2D keypoint sequences (paper Sec. III-C).

The paper feeds the classifier wrist-centred, palm-scaled keypoints (eqs. 6-7). That
normalisation removes where each hand is, how large it appears and whether it is there
at all, which is what separates zoom-in from zoom-out, a swipe from its mirror, or a
push from a wave once the 2D keypoints carry a few pixels of error. Each frame vector
therefore appends 20 numbers to the paper's 168: per view and hand the wrist position
in the image, the palm length (log) and the mean 2D confidence, and per view the
vector between the two wrists (see `frame_features`).
"""
from __future__ import annotations

import torch
from torch import nn

from hands.skeleton import FRAME_FEATURES, JOINTS_PER_HAND, MIDDLE_MCP, WRIST

from .blocks import EncoderLayer
from .config import ClassifierConfig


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


def frame_features(keypoints: torch.Tensor, confidence: torch.Tensor, image_width: float,
                   image_height: float, eps: float = 1e-5) -> torch.Tensor:
    """The classifier's frame vectors: the paper's normalised keypoints plus hand placement.

    keypoints: (..., 2 views, 42, 2) px in a W x H image; confidence: (..., 2 views, 42)
    in [0, 1]. Returns (..., 188) dimensionless, in this order:
      168  normalize_keypoints (view, hand, joint, u/v)
        8  wrist (view, hand, u/v): offset from the image centre / W
        4  wrist of hand 1 - wrist of hand 0 (view, u/v) / mean palm length of the two / 5
        4  log(palm length / W + 1e-4) (view, hand)
        4  mean confidence of the hand's 21 joints (view, hand)
    """
    if confidence.shape != keypoints.shape[:-1]:
        raise ValueError(f"confidence: expected {tuple(keypoints.shape[:-1])}, got {tuple(confidence.shape)}")
    hands = keypoints.unflatten(-2, (2, JOINTS_PER_HAND))  # (..., view, hand, 21, 2)
    wrist = hands[..., WRIST, :]  # (..., view, hand, 2)
    palm = (hands[..., MIDDLE_MCP, :] - wrist).norm(dim=-1)  # (..., view, hand)
    centre = keypoints.new_tensor([image_width / 2, image_height / 2])
    between = (wrist[..., 1, :] - wrist[..., 0, :]) / (palm.mean(-1, keepdim=True) + eps) / 5
    parts = [normalize_keypoints(keypoints, eps), (wrist - centre) / image_width, between,
             torch.log(palm / image_width + 1e-4), confidence.unflatten(-1, (2, JOINTS_PER_HAND)).mean(-1)]
    lead = keypoints.shape[:-3]
    return torch.cat([p.reshape(*lead, -1) for p in parts], dim=-1)


class GestureClassifier(nn.Module):
    """(B, T, 188) frame vectors (`frame_features`) -> (B, 38) logits: linear embed, CLS token, learned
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
        return self.head(self.norm(x[:, :1].squeeze(1)))  # the CLS output (a slice: ML Program has no Gather)
