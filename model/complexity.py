"""Parameter and compute counts per module, beside the paper's Table VI.

Counting convention: MACs are the multiply-accumulates of convolutions, matrix
products and attention (counted by `torch.utils.flop_counter`, which scores each
MAC of those ops as 2 FLOPs and ignores elementwise work); FLOPs = 2 x MACs.
Parameter counts are true counts: every trainable tensor, nothing skipped.
"""
from __future__ import annotations

import torch
from torch.utils.flop_counter import FlopCounterMode

from .classifier import FRAME_FEATURES
from .egoev import HEATMAP_STRIDE, EgoEVHandPose
from .geometry import example_rig

# Table VI of the paper: parameters (M) and "GFLOPs" (convention unstated).
PAPER = {
    "egoblaze_per_view": (1.40, 5.51),
    "egoblaze_stereo": (1.40, 11.02),
    "keypoint_bev": (4.48, 8.84),
    "classifier": (2.56, 0.003),
    "total": (8.44, 19.86),
}


def count_parameters(module: torch.nn.Module) -> int:
    return sum(p.numel() for p in module.parameters() if p.requires_grad)


def count_macs(fn, *args) -> int:
    counter = FlopCounterMode(display=False)
    with torch.no_grad(), counter:
        fn(*args)
    return counter.get_total_flops() // 2


def complexity_report(model: EgoEVHandPose, frames: int = 32) -> dict:
    """Counts for one stereo frame at the config's input size and a `frames`-long classifier window."""
    cfg = model.cfg
    model.eval()
    h, w = cfg.input.height, cfg.input.width
    fh, fw = h // HEATMAP_STRIDE, w // HEATMAP_STRIDE
    rig = example_rig(1, h, w)
    lnes = torch.zeros(1, cfg.input.channels, h, w)
    features = torch.randn(1, 2, cfg.backbone.feature_channels, fh, fw)
    points = torch.randn(1, cfg.backbone.num_joints, 3) * 50 + torch.tensor(cfg.refiner.pose_center_mm)
    window = torch.randn(1, frames, FRAME_FEATURES)

    bb_params, bb_macs = count_parameters(model.backbone), count_macs(model.backbone, lnes)
    ref_params = count_parameters(model.refiner)
    ref_macs = count_macs(model.refiner, features, points, *rig, (h, w))
    cls_params, cls_macs = count_parameters(model.classifier), count_macs(model.classifier, window)
    rows = {
        "egoblaze_per_view": (bb_params, bb_macs),
        "egoblaze_stereo": (bb_params, 2 * bb_macs),
        "keypoint_bev": (ref_params, ref_macs),
        "classifier": (cls_params, cls_macs),
        "total": (bb_params + ref_params + cls_params, 2 * bb_macs + ref_macs + cls_macs),
    }
    r, c = cfg.refiner, cfg.classifier
    tokens = 2 * r.memory_pool[0] * r.memory_pool[1]
    # What the paper's operation order would cost on top: the 1x1 conv on both full
    # feature maps, and memory K/V re-projected in every iteration instead of once.
    paper_order_extra = 2 * fh * fw * cfg.backbone.feature_channels * r.dim + \
        (r.iterations - 1) * r.decoder_layers * 2 * tokens * r.dim * r.dim
    # A counter that hooks nn.Linear but not attention's fused input projections sees
    # only the embedding and the head, and misses q/k/v weights.
    qkv_params = c.layers * 3 * (c.dim * c.dim + c.dim)
    linear_only_macs = frames * FRAME_FEATURES * c.dim + c.dim * c.head_hidden + c.head_hidden * c.num_classes
    notes = [
        f"EgoBlaze: {bb_macs / 1e9:.2f} GMACs = {2 * bb_macs / 1e9:.2f} GFLOPs per view at {w}x{h}. The paper's "
        f"5.51 G states no resolution; MACs grow with pixel count, so 5.51 GFLOPs would mean about "
        f"{5.51e9 / (2 * bb_macs) * 100:.0f} % of these pixels and 5.51 GMACs about {5.51e9 / bb_macs * 100:.0f} %.",
        f"KeypointBEV: the 1x1 projection runs after sampling and pooling (same values, see keypoint_bev.py) and "
        f"memory K/V are projected once for all {r.iterations} iterations; the paper's order would add "
        f"{paper_order_extra / 1e9:.2f} GMACs (total {(ref_macs + paper_order_extra) / 1e9:.2f} GMACs = "
        f"{2 * (ref_macs + paper_order_extra) / 1e9:.2f} GFLOPs).",
        f"Classifier: true count {cls_params / 1e6:.2f} M parameters, {cls_macs / 1e9:.3f} GMACs for T={frames}. "
        f"Leaving out attention's q/k/v projections ({qkv_params / 1e6:.2f} M) gives {(cls_params - qkv_params) / 1e6:.2f} M, "
        f"and counting nn.Linear layers outside attention only gives {linear_only_macs / 1e9:.4f} GMACs: "
        f"that is how the paper's 2.56 M / 0.003 G come out.",
    ]
    return {
        "config": cfg.name,
        "input": {"height": h, "width": w, "classifier_frames": frames},
        "convention": "MACs of conv/matmul/attention via torch.utils.flop_counter; FLOPs = 2 x MACs; true parameter counts",
        "modules": {name: {"params": p, "macs": m, "flops": 2 * m,
                           "paper_params_m": PAPER[name][0], "paper_gflops": PAPER[name][1]}
                    for name, (p, m) in rows.items()},
        "notes": notes,
    }


def format_report(report: dict) -> str:
    lines = [f"config {report['config']}: input {report['input']['width']}x{report['input']['height']}, "
             f"classifier window T={report['input']['classifier_frames']}",
             f"counting: {report['convention']}", "",
             f"{'module':<20}{'params (M)':>11}{'paper (M)':>10}{'diff':>8}{'GMACs':>9}{'GFLOPs':>9}{'paper G':>9}"]
    for name, m in report["modules"].items():
        diff = (m["params"] / 1e6 - m["paper_params_m"]) / m["paper_params_m"] * 100
        lines.append(f"{name:<20}{m['params'] / 1e6:>11.3f}{m['paper_params_m']:>10.2f}{diff:>+7.1f}%"
                     f"{m['macs'] / 1e9:>9.3f}{m['flops'] / 1e9:>9.3f}{m['paper_gflops']:>9.3f}")
    return "\n".join(lines + [""] + [f"- {n}" for n in report["notes"]])
