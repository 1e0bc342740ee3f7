"""KeypointBEV: reprojection-guided iterative 3D refinement (paper eqs. 2-5).

Per iteration k (unrolled Python loop: the exported graph has no Loop node):
  u_v   = project(P_k) in both views                       (B, 2, J, 2) px
  f_v   = bilinear sample of view v's features at u_v       (B, J, C)
  F_vis = LayerNorm(Linear([W f_L, W f_R]))                  (B, J, D)
  F_sp  = sigmoid(MLP(P_k)) * softplus(PE(gamma_k P_k))     (B, J, D)
  x     = Decoder(Q + F_vis + F_sp, memory)                 (B, J, D)
  P_k+1 = P_k + eta_k * head(x)                              (B, J, 3) mm
and x becomes the next iteration's queries Q.

The paper applies a 1x1 conv to the full feature maps before sampling and pooling.
A 1x1 conv is linear per pixel and bilinear sampling / average pooling are convex
combinations of pixels, so applying the same projection `W` after sampling and
after pooling gives the same values (except where a sample point leaves the map
and zero padding drops part of the bias) at a fraction of the cost.
"""
from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from .blocks import DecoderLayer
from .config import RefinerConfig
from .geometry import pixel_to_grid, project_stereo


def fourier_encode(x: torch.Tensor, frequencies: int) -> torch.Tensor:
    """(..., 3) normalised coordinates -> (..., 3 * 2 * frequencies) sin/cos at octave frequencies."""
    scales = (2.0 ** torch.arange(frequencies, dtype=x.dtype, device=x.device)) * math.pi
    angles = (x.unsqueeze(-1) * scales).flatten(-2)
    return torch.cat([torch.sin(angles), torch.cos(angles)], dim=-1)


def sample_views(features: torch.Tensor, uv: torch.Tensor, image_size: tuple[int, int]) -> torch.Tensor:
    """Bilinear features at pixel positions.

    features: (B, V, C, h, w) covering the full image; uv: (B, V, J, 2) image px;
    image_size: (H, W) px. Returns (B, V, J, C). Points outside the image read zeros.
    """
    b, v, c, h, w = features.shape
    grid = pixel_to_grid(uv, image_size[1], image_size[0]).reshape(b * v, -1, 1, 2)
    sampled = F.grid_sample(features.reshape(b * v, c, h, w), grid, mode="bilinear",
                            padding_mode="zeros", align_corners=False)  # (B*V, C, J, 1)
    return sampled.squeeze(-1).transpose(1, 2).reshape(b, v, -1, c)


class ViewSampler(nn.Module):
    """`sample_views` as a module (no weights), so that an export can swap in another
    form of the same sampling (`export.portable.BilinearSampleByMatmul`)."""

    def forward(self, features: torch.Tensor, uv: torch.Tensor, image_size: tuple[int, int]) -> torch.Tensor:
        return sample_views(features, uv, image_size)


def average_pool_to(x: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """(N, C, h, w) -> (N, C, *size) by non-overlapping average pooling (h, w must divide evenly)."""
    h, w = x.shape[-2:]
    if h % size[0] or w % size[1]:
        raise ValueError(f"feature map {h}x{w} does not divide into memory_pool {size[0]}x{size[1]}")
    return F.avg_pool2d(x, kernel_size=(h // size[0], w // size[1]))


class KeypointBEV(nn.Module):
    def __init__(self, cfg: RefinerConfig, feature_channels: int, num_joints: int = 42):
        super().__init__()
        self.cfg = cfg
        d = cfg.dim
        tokens = cfg.memory_pool[0] * cfg.memory_pool[1]
        self.feature_proj = nn.Linear(feature_channels, d)  # the paper's shared 1x1 conv
        self.view_embed = nn.Parameter(torch.zeros(2, 1, d))
        self.memory_pos = nn.Parameter(torch.randn(1, tokens, d) * 0.02)
        self.memory_norm = nn.LayerNorm(d)
        self.joint_embed = nn.Parameter(torch.randn(num_joints, d) * 0.02)
        self.global_query = nn.Linear(d, d)
        self.vis_proj = nn.Sequential(nn.Linear(2 * d, d), nn.LayerNorm(d))
        self.spatial_gate = nn.Sequential(nn.Linear(3, cfg.spatial_hidden), nn.ReLU(), nn.Linear(cfg.spatial_hidden, d))
        self.spatial_pe = nn.Linear(3 * 2 * cfg.fourier_frequencies, d)
        self.gamma = nn.Parameter(torch.ones(cfg.iterations))
        self.eta = nn.Parameter(torch.ones(cfg.iterations))
        self.layers = nn.ModuleList(DecoderLayer(d, cfg.heads, cfg.ffn_dim) for _ in range(cfg.decoder_layers))
        self.head = nn.Sequential(nn.LayerNorm(d), nn.Linear(d, 3))
        nn.init.normal_(self.head[1].weight, std=1e-3)  # start near the triangulated pose
        nn.init.zeros_(self.head[1].bias)
        self.register_buffer("pose_center", torch.tensor(cfg.pose_center_mm), persistent=False)
        self.sample = ViewSampler()

    def memory(self, features: torch.Tensor) -> torch.Tensor:
        """(B, 2, C, h, w) -> (B, 2 * tokens, D) memory tokens of both views."""
        b, v, c, h, w = features.shape
        pooled = average_pool_to(features.reshape(b * v, c, h, w), self.cfg.memory_pool)
        tokens = self.feature_proj(pooled.flatten(2).transpose(1, 2)).reshape(b, v, -1, self.cfg.dim)
        tokens = tokens + self.memory_pos.unsqueeze(1) + self.view_embed
        return self.memory_norm(tokens.reshape(b, -1, self.cfg.dim))

    def spatial_descriptor(self, points: torch.Tensor, k: int) -> torch.Tensor:
        """Eq. 4: (B, J, 3) mm -> (B, J, D) gated positional encoding for iteration k."""
        p = (points - self.pose_center) / self.cfg.pose_scale_mm
        pe = self.spatial_pe(fourier_encode(p * self.gamma[k], self.cfg.fourier_frequencies))
        return torch.sigmoid(self.spatial_gate(p)) * F.softplus(pe)

    def forward(self, features: torch.Tensor, points_init: torch.Tensor, K: torch.Tensor, dist: torch.Tensor,
                R: torch.Tensor, T: torch.Tensor, image_size: tuple[int, int]) -> dict[str, torch.Tensor]:
        """
        features: (B, 2, C, h, w) backbone maps of both views; points_init: (B, J, 3) mm, camera-0 frame;
        K: (B, 2, 3, 3); dist: (B, 2, 5) radtan; R: (B, 3, 3), T: (B, 3) mm (camera 0 -> camera 1);
        image_size: (H, W) px of the images K refers to.
        Returns joints_3d_iters (B, N, J, 3) mm, keypoints_2d_iters (B, N, 2, J, 2) px (the
        reprojections of each iteration's pose), and the final joints_3d / keypoints_2d.
        """
        memory = self.memory(features)
        memory_kv = [layer.cross_attn.project_kv(memory) for layer in self.layers]
        queries = self.joint_embed + self.global_query(memory.mean(1, keepdim=True))
        points = points_init
        uv = project_stereo(points, K, dist, R, T)
        points_iters, uv_iters = [], []
        for k in range(self.cfg.iterations):
            sampled = self.feature_proj(self.sample(features, uv, image_size))  # (B, 2, J, D)
            vis = self.vis_proj(torch.cat([sampled[:, 0], sampled[:, 1]], dim=-1))
            x = queries + vis + self.spatial_descriptor(points, k)
            for layer, kv in zip(self.layers, memory_kv):
                x = layer(x, kv)
            points = points + self.eta[k] * self.head(x) * self.cfg.step_scale_mm
            uv = project_stereo(points, K, dist, R, T)
            points_iters.append(points)
            uv_iters.append(uv)
            queries = x
        return {
            "joints_3d_iters": torch.stack(points_iters, dim=1),
            "keypoints_2d_iters": torch.stack(uv_iters, dim=1),
            "joints_3d": points,
            "keypoints_2d_refined": uv,
        }
