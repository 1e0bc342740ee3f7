"""EgoBlaze: the weight-shared per-view backbone (LNES -> heatmaps, hand mask, features).

Shapes for a config with input H x W (both multiples of 4):
- in:  lnes (B, 2, H, W); gate state: buffer (B, 2, H, W), mask (B, 1, H/4, W/4)
- out: heatmaps (B, 42, H/4, W/4), mask_logits (B, 1, H/4, W/4),
       features (B, F, H/4, W/4), and the new gate state.
Both views run as one batch, so "shared by both views" is literal.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .blocks import BlazeBlock, ConvBNReLU, SSMBlock
from .config import BackboneConfig

# Heatmaps, features and the gate's mask are at 1/HEATMAP_STRIDE of the input: the stem and
# the first stage each halve it, and the decoder climbs back to the first stage's scale.
HEATMAP_STRIDE = 4


class ConfidenceGate(nn.Module):
    """Recurrent gate on the input: keeps last frame's evidence where last frame saw a hand.

    conf = sigmoid(key * CNN(key)) with key the previous frame's hand-mask probability;
    out = buffer * conf + lnes, with buffer the previous frame's LNES. The next call's
    buffer is this call's LNES, not `out`: training shows the gate the previous frame's
    LNES, and feeding `out` back instead compounds evidence frame after frame into
    values training never saw (small config, HETER test: backbone 2D median error
    23.5 px that way against 14.2 px this way). The state is explicit (inputs and
    outputs) so that an exported graph stays stateless and the runtime owns the
    recurrence. Values below `floor` are zeroed, as in training.
    """

    floor = 1e-3

    def __init__(self, hidden: int):
        super().__init__()
        self.cnn = nn.Sequential(nn.Conv2d(1, hidden, 3, padding=1), nn.ReLU(), nn.Conv2d(hidden, 1, 3, padding=1))

    def forward(self, lnes: torch.Tensor, buffer: torch.Tensor, prev_mask: torch.Tensor) -> torch.Tensor:
        conf = torch.sigmoid(prev_mask * self.cnn(prev_mask))
        conf = F.interpolate(conf, size=lnes.shape[-2:], mode="nearest")
        out = buffer * conf + lnes
        # out * [out > floor] without a comparison (mobile accelerators lack Greater and
        # Where): in float32 out - floor is 0 or at least 1e-10 away from it, so the clip
        # is exactly 0 or 1. The scale stays finite in half precision (no 0 * inf).
        scale = min(2.0 ** 40, torch.finfo(out.dtype).max)
        return out * ((out - self.floor) * scale).clamp(0.0, 1.0)


class UpBlock(nn.Module):
    """U-Net step: upsample to the skip's size, add projected skip, one BlazeBlock."""

    def __init__(self, in_channels: int, skip_channels: int, out_channels: int, kernel_size: int):
        super().__init__()
        self.reduce = nn.Conv2d(in_channels, out_channels, 1, bias=False)
        self.skip = nn.Conv2d(skip_channels, out_channels, 1, bias=False)
        self.block = BlazeBlock(out_channels, out_channels, kernel_size)

    def forward(self, x: torch.Tensor, skip: torch.Tensor) -> torch.Tensor:
        x = F.interpolate(self.reduce(x), size=skip.shape[-2:], mode="nearest")
        return self.block(x + self.skip(skip))


class Decoder(nn.Module):
    def __init__(self, bottom_channels: int, skip_channels: list[int], channels: tuple[int, ...], kernel_size: int):
        super().__init__()
        ins = [bottom_channels, *channels[:-1]]
        self.ups = nn.ModuleList(UpBlock(i, s, o, kernel_size) for i, s, o in zip(ins, skip_channels, channels))

    def forward(self, x: torch.Tensor, skips: list[torch.Tensor]) -> torch.Tensor:
        for up, skip in zip(self.ups, skips):
            x = up(x, skip)
        return x


class EgoBlaze(nn.Module):
    def __init__(self, cfg: BackboneConfig, in_channels: int = 2):
        super().__init__()
        self.cfg = cfg
        k = cfg.kernel_size
        self.gate = ConfidenceGate(cfg.gate_channels)
        self.stem = ConvBNReLU(in_channels, cfg.stem_channels, 3, stride=2)  # H/2
        stages, prev = [], cfg.stem_channels
        for ch, n in zip(cfg.stage_channels, cfg.stage_blocks):
            blocks = [BlazeBlock(prev, ch, k, stride=2)] + [BlazeBlock(ch, ch, k) for _ in range(n - 1)]
            stages.append(nn.Sequential(*blocks))
            prev = ch
        self.stages = nn.ModuleList(stages)  # H/4, H/8, ..., H/2^(n+1)
        self.context = nn.Sequential(*[SSMBlock(prev, cfg.ssm_expand, cfg.ssm_state) for _ in range(cfg.ssm_layers)])
        skips = list(reversed(cfg.stage_channels[:-1]))
        self.hm_decoder = Decoder(prev, skips, cfg.decoder_channels, k)
        self.seg_decoder = Decoder(prev, skips, cfg.seg_channels, k)
        self.features = nn.Conv2d(cfg.decoder_channels[-1], cfg.feature_channels, 1)
        self.hm_head = nn.Conv2d(cfg.feature_channels, cfg.num_joints, 1)
        self.seg_head = nn.Conv2d(cfg.seg_channels[-1], 1, 1)

    def initial_state(self, batch: int, height: int, width: int, device=None) -> tuple[torch.Tensor, torch.Tensor]:
        """Zero gate state: (buffer (B, 2, H, W), mask (B, 1, H/S, W/S)), S = HEATMAP_STRIDE."""
        return (torch.zeros(batch, self.stem[0].in_channels, height, width, device=device),
                torch.zeros(batch, 1, height // HEATMAP_STRIDE, width // HEATMAP_STRIDE, device=device))

    def forward(self, lnes: torch.Tensor, buffer: torch.Tensor | None = None,
                prev_mask: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
        b, _, h, w = lnes.shape
        if buffer is None or prev_mask is None:
            buffer, prev_mask = self.initial_state(b, h, w, lnes.device)
        x = self.stem(self.gate(lnes, buffer, prev_mask))
        skips = []
        for stage in self.stages:
            x = stage(x)
            skips.append(x)
        x = self.context(skips.pop())
        skips.reverse()
        features = self.features(self.hm_decoder(x, skips))
        mask_logits = self.seg_head(self.seg_decoder(x, skips))
        return {
            "heatmaps": self.hm_head(features),
            "mask_logits": mask_logits,
            "features": features,
            "gate_buffer": lnes,
            "gate_mask": torch.sigmoid(mask_logits),
        }
