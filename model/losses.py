"""Training losses of the paper's staged curriculum (Sec. III-D), as small pure functions.

Units: 3D terms compare positions in cm (Smooth-L1 with beta 1 cm), 2D terms in
heatmap pixels (image px / stride), so that the paper's loss weights meet terms
of similar size.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

from .egoblaze import HEATMAP_STRIDE


@dataclass(frozen=True)
class LossWeights:
    """The paper's weights; `iteration` gives w_k (rising over iterations) for the 2D and 3D terms."""
    hms: float = 0.05
    seg: float = 1.0
    act: float = 10.0
    final_3d: float = 0.5

    @staticmethod
    def iteration(k: int, iterations: int) -> float:
        """w_k = (k + 1) / N for k = 0..N-1: later iterations weigh more."""
        return (k + 1) / iterations


def gaussian_heatmaps(keypoints: torch.Tensor, size: tuple[int, int], sigma: float = 2.0,
                      stride: int = HEATMAP_STRIDE) -> torch.Tensor:
    """Target heatmaps: keypoints (..., J, 2) image px -> (..., J, h, w) Gaussians peaking at 1.

    sigma is in heatmap pixels; the mapping image -> heatmap pixel is u_hm = (u + 0.5) / stride - 0.5.
    """
    h, w = size
    uv = (keypoints + 0.5) / stride - 0.5
    ys = torch.arange(h, dtype=keypoints.dtype, device=keypoints.device)
    xs = torch.arange(w, dtype=keypoints.dtype, device=keypoints.device)
    dx = (xs - uv[..., 0:1]).square()  # (..., J, w)
    dy = (ys - uv[..., 1:2]).square()  # (..., J, h)
    return torch.exp(-(dy.unsqueeze(-1) + dx.unsqueeze(-2)) / (2 * sigma * sigma))


def heatmap_loss(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """L_hms: squared error summed over each map's pixels, averaged over valid maps.

    pred, target: (..., J, h, w); valid: (..., J) bool. Summing per map keeps the term
    near 1 for a missed peak whatever the map size.
    """
    per_map = (pred - target).square().flatten(-2).sum(-1)
    return _masked_mean(per_map, valid)


def segmentation_loss(logits: torch.Tensor, masks: torch.Tensor) -> torch.Tensor:
    """L_seg: BCE between mask logits (..., 1, h, w) and the hand mask (..., h, w) in {0, 1}."""
    return F.binary_cross_entropy_with_logits(logits.squeeze(-3), masks.to(logits.dtype))


def pose_3d_loss(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """Smooth-L1 over (..., J, 3) mm positions, in cm, averaged over valid joints (..., J)."""
    per_joint = F.smooth_l1_loss(pred / 10.0, target / 10.0, beta=1.0, reduction="none").sum(-1)
    return _masked_mean(per_joint, valid)


def reprojection_loss(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor,
                      stride: int = HEATMAP_STRIDE, cap: float = 64.0) -> torch.Tensor:
    """L_Iter2D: Smooth-L1 over (..., V, J, 2) px in heatmap pixels, averaged over valid (..., V, J).

    Residuals are capped at `cap` heatmap px: a point far off (early in training) then
    adds a bounded term and no gradient, instead of dwarfing every other term.
    """
    residual = ((pred - target) / stride).clamp(-cap, cap)
    per_joint = F.smooth_l1_loss(residual, torch.zeros_like(residual), beta=1.0, reduction="none").sum(-1)
    return _masked_mean(per_joint, valid)


def refinement_loss(out: dict, joints_3d: torch.Tensor, joints_2d: torch.Tensor, valid_3d: torch.Tensor,
                    valid_2d: torch.Tensor, weights: LossWeights) -> tuple[torch.Tensor, dict]:
    """L_BEV = lambda_3d L_3D(final) + sum_k (w_k L_Iter2D^k + w_k L_3D^k).

    out: the model's outputs with joints_3d_iters (B, N, J, 3) and keypoints_2d_iters (B, N, V, J, 2);
    targets joints_3d (B, J, 3) mm, joints_2d (B, V, J, 2) px; masks valid_3d (B, J), valid_2d (B, V, J).
    """
    iters_3d, iters_2d = out["joints_3d_iters"], out["keypoints_2d_iters"]
    n = iters_3d.shape[1]
    terms = {"final_3d": pose_3d_loss(out["joints_3d"], joints_3d, valid_3d)}
    total = weights.final_3d * terms["final_3d"]
    for k in range(n):
        w = LossWeights.iteration(k, n)
        terms[f"iter{k}_3d"] = pose_3d_loss(iters_3d[:, k], joints_3d, valid_3d)
        terms[f"iter{k}_2d"] = reprojection_loss(iters_2d[:, k], joints_2d, valid_2d)
        total = total + w * (terms[f"iter{k}_3d"] + terms[f"iter{k}_2d"])
    return total, terms


def _masked_mean(values: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    valid = valid.to(values.dtype)
    return (values * valid).sum() / valid.sum().clamp_min(1.0)
