"""Small building blocks shared by the EgoEV-HandPose modules.

Everything here exports to ONNX (opset 17) with static shapes: no in-place updates
of views, no data-dependent control flow, no fused kernels that lack an ONNX form.
"""
from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn


class ChannelLayerNorm(nn.Module):
    """LayerNorm over the channel axis of a (B, C, H, W) map, per pixel."""

    def __init__(self, channels: int, eps: float = 1e-5):
        super().__init__()
        self.weight = nn.Parameter(torch.ones(channels))
        self.bias = nn.Parameter(torch.zeros(channels))
        self.eps = eps

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        mean = x.mean(1, keepdim=True)
        var = (x - mean).pow(2).mean(1, keepdim=True)
        x = (x - mean) / torch.sqrt(var + self.eps)
        return x * self.weight[:, None, None] + self.bias[:, None, None]


class BlazeBlock(nn.Module):
    """Residual depthwise-separable block with an asymmetric depthwise pair (1 x k, then k x 1).

    With stride 2 the shortcut is a 2x2 max-pool (ceil mode, so odd sizes round up
    exactly as the strided convolutions do) and extra output channels are zero-padded,
    as in BlazePose; that keeps the shortcut free of parameters.
    """

    def __init__(self, in_channels: int, out_channels: int, kernel_size: int = 5, stride: int = 1):
        super().__init__()
        if out_channels < in_channels:
            raise ValueError(f"BlazeBlock: out_channels {out_channels} < in_channels {in_channels}")
        pad = kernel_size // 2
        self.dw_row = nn.Conv2d(in_channels, in_channels, (1, kernel_size), stride=(1, stride),
                                padding=(0, pad), groups=in_channels, bias=False)
        self.dw_col = nn.Conv2d(in_channels, in_channels, (kernel_size, 1), stride=(stride, 1),
                                padding=(pad, 0), groups=in_channels, bias=False)
        self.pw = nn.Conv2d(in_channels, out_channels, 1, bias=False)
        self.bn = nn.BatchNorm2d(out_channels)
        self.pool = nn.MaxPool2d(2, ceil_mode=True) if stride == 2 else nn.Identity()
        self.extra_channels = out_channels - in_channels

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.bn(self.pw(self.dw_col(self.dw_row(x))))
        shortcut = self.pool(x)
        if self.extra_channels:
            # The zero-padded shortcut added as a slice: the same sum without a Pad node,
            # which mobile accelerators (CoreML ML Program) do not take.
            c = shortcut.shape[1]
            return F.relu(torch.cat([y[:, :c] + shortcut, y[:, c:]], 1))
        return F.relu(y + shortcut)


class ConvBNReLU(nn.Sequential):
    def __init__(self, in_channels: int, out_channels: int, kernel_size: int = 3, stride: int = 1):
        super().__init__(
            nn.Conv2d(in_channels, out_channels, kernel_size, stride, kernel_size // 2, bias=False),
            nn.BatchNorm2d(out_channels),
            nn.ReLU(),
        )


class DiagonalSSMKernel(nn.Module):
    """A real diagonal linear time-invariant state-space model, turned into a convolution kernel.

    Per channel c and state n: h[l] = exp(dt_c A_cn) h[l-1] + B_bar_cn x[l],
    y[l] = sum_n C_cn h_n[l] (zero-order hold, S4D-real initialisation A_n = -(n+1)).
    For a fixed sequence length L the recurrence equals a causal convolution with
    kernel K_c[l] = sum_n C_cn B_bar_cn exp(dt_c A_cn l). Computing K instead of
    scanning is what makes the block export exactly (no scan, no in-place state
    updates). Two kernels are kept, one per scan direction.
    """

    def __init__(self, channels: int, state: int, directions: int = 2):
        super().__init__()
        a = torch.arange(1, state + 1, dtype=torch.float32).repeat(directions, channels, 1)
        self.log_a = nn.Parameter(torch.log(a))  # (D, C, N)
        self.b = nn.Parameter(torch.randn(directions, channels, state) / math.sqrt(state))
        self.c = nn.Parameter(torch.randn(directions, channels, state) / math.sqrt(state))
        log_dt = torch.empty(directions, channels, 1).uniform_(math.log(1e-2), math.log(1e-1))
        self.log_dt = nn.Parameter(log_dt)

    def forward(self, steps: torch.Tensor) -> torch.Tensor:
        """Kernels (directions, C, S) at the given non-negative step counts (S,): tap l weighs the input l steps away."""
        a = -torch.exp(self.log_a)
        dt_a = torch.exp(self.log_dt) * a
        b_bar = (torch.exp(dt_a) - 1.0) / a * self.b
        decay = torch.exp(dt_a.unsqueeze(-1) * steps.to(a.dtype))  # (D, C, N, S)
        # mul + sum rather than einsum: the exporter then knows the kernel's shape.
        return ((self.c * b_bar).unsqueeze(-1) * decay).sum(2)


class AxialSSM(nn.Module):
    """Bidirectional SSM mixing along one spatial axis of a (B, C, H, W) map.

    For a fixed length L the forward and backward scans together are one L x L
    Toeplitz matrix per channel (lower triangle from the forward kernel, upper from
    the backward one), so the whole axis mix is a single batched MatMul. That form
    keeps static shapes for the exporter and runs as one GEMM under ONNX Runtime.
    """

    def __init__(self, channels: int, state: int, axis: str):
        super().__init__()
        if axis not in ("h", "w"):
            raise ValueError(f"AxialSSM: axis must be 'h' or 'w', got {axis!r}")
        self.axis = axis
        self.kernel = DiagonalSSMKernel(channels, state)
        self.skip = nn.Parameter(torch.ones(channels))

    def mixing_matrix(self, length: int) -> torch.Tensor:
        """(C, L, L) matrix M with y[t] = sum_s x[s] M[s, t]."""
        lags = torch.arange(-(length - 1), length, device=self.skip.device)  # d = t - s
        k = self.kernel(lags.abs())
        joined = torch.where(lags >= 0, k[0], k[1])  # forward taps for d >= 0, backward for d < 0
        steps = torch.arange(length, device=self.skip.device)
        return joined[:, steps[None, :] - steps[:, None] + (length - 1)]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, c, h, w = x.shape
        # Channels lead so each channel's rows meet its own matrix in one batched GEMM.
        seq = x.permute(1, 0, 2, 3) if self.axis == "w" else x.permute(1, 0, 3, 2)
        n, length = seq.shape[2], seq.shape[3]
        y = torch.matmul(seq.reshape(c, b * n, length), self.mixing_matrix(length)).reshape(c, b, n, length)
        y = y.permute(1, 0, 2, 3) if self.axis == "w" else y.permute(1, 0, 3, 2)
        return y + x * self.skip[:, None, None]


class SSMBlock(nn.Module):
    """Mamba-shaped context block with a time-invariant axial SSM in place of the selective scan.

    norm -> 1x1 expand to (x, z) -> depthwise 3x3 -> SiLU -> SSM along W then H
    -> gate by SiLU(z) -> 1x1 back -> residual. W then H gives every output token a
    view of the whole map in one block.
    """

    def __init__(self, channels: int, expand: int = 2, state: int = 16):
        super().__init__()
        inner = channels * expand
        self.norm = ChannelLayerNorm(channels)
        self.in_proj = nn.Conv2d(channels, 2 * inner, 1)
        self.local = nn.Conv2d(inner, inner, 3, padding=1, groups=inner)
        self.ssm_w = AxialSSM(inner, state, "w")
        self.ssm_h = AxialSSM(inner, state, "h")
        self.out_proj = nn.Conv2d(inner, channels, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        u, z = self.in_proj(self.norm(x)).chunk(2, dim=1)
        u = self.ssm_h(self.ssm_w(F.silu(self.local(u))))
        return x + self.out_proj(u * F.silu(z))


class Mlp(nn.Sequential):
    def __init__(self, dim: int, hidden: int, dropout: float = 0.0):
        super().__init__(nn.Linear(dim, hidden), nn.GELU(), nn.Dropout(dropout), nn.Linear(hidden, dim), nn.Dropout(dropout))


class Attention(nn.Module):
    """Multi-head attention with separate q / k / v projections.

    `project_kv` is split out so that a decoder can project a fixed memory once and
    reuse it across refinement iterations.
    """

    def __init__(self, dim: int, heads: int, dropout: float = 0.0):
        super().__init__()
        self.heads = heads
        self.q = nn.Linear(dim, dim)
        self.k = nn.Linear(dim, dim)
        self.v = nn.Linear(dim, dim)
        self.out = nn.Linear(dim, dim)
        self.dropout = dropout

    def _split(self, x: torch.Tensor) -> torch.Tensor:
        b, n, d = x.shape
        return x.reshape(b, n, self.heads, d // self.heads).transpose(1, 2)

    def project_kv(self, memory: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self._split(self.k(memory)), self._split(self.v(memory))

    def forward(self, x: torch.Tensor, kv: tuple[torch.Tensor, torch.Tensor] | None = None) -> torch.Tensor:
        k, v = kv if kv is not None else self.project_kv(x)
        q = self._split(self.q(x))
        y = F.scaled_dot_product_attention(q, k, v, dropout_p=self.dropout if self.training else 0.0)
        b, h, n, e = y.shape
        return self.out(y.transpose(1, 2).reshape(b, n, h * e))


class EncoderLayer(nn.Module):
    """Pre-norm transformer encoder layer."""

    def __init__(self, dim: int, heads: int, ffn_dim: int, dropout: float = 0.0):
        super().__init__()
        self.norm1 = nn.LayerNorm(dim)
        self.attn = Attention(dim, heads, dropout)
        self.norm2 = nn.LayerNorm(dim)
        self.mlp = Mlp(dim, ffn_dim, dropout)
        self.drop = nn.Dropout(dropout)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = x + self.drop(self.attn(self.norm1(x)))
        return x + self.mlp(self.norm2(x))


class DecoderLayer(nn.Module):
    """Pre-norm transformer decoder layer: self-attention, cross-attention to memory, MLP."""

    def __init__(self, dim: int, heads: int, ffn_dim: int, dropout: float = 0.0):
        super().__init__()
        self.norm1 = nn.LayerNorm(dim)
        self.self_attn = Attention(dim, heads, dropout)
        self.norm2 = nn.LayerNorm(dim)
        self.cross_attn = Attention(dim, heads, dropout)
        self.norm3 = nn.LayerNorm(dim)
        self.mlp = Mlp(dim, ffn_dim, dropout)

    def forward(self, x: torch.Tensor, memory_kv: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        x = x + self.self_attn(self.norm1(x))
        x = x + self.cross_attn(self.norm2(x), memory_kv)
        return x + self.mlp(self.norm3(x))
