"""Frame-by-frame inference over sequences, as the runtime's ALWAYS-FULL mode runs it:
backbone and refiner on every frame, the gate state fed back from the previous frame.

Sequences advance in lockstep, several at a time, so that the backbone sees one large
batch per time step instead of one frame: the same results up to float rounding (each
sequence keeps its own gate state), far less per-call overhead.
"""
from __future__ import annotations

import numpy as np
import torch

from .egoev import EgoEVHandPose

KEEP = ("keypoints_2d", "confidence", "joints_3d_init", "joints_3d_iters", "joints_3d", "keypoints_2d_refined")
KEEP_2D = ("keypoints_2d", "confidence", "joints_3d_init")


@torch.no_grad()
def infer_sequences(model: EgoEVHandPose, sequences: list, batch: int = 16, progress=None,
                    refine: bool = True, device: torch.device | str | None = None) -> list[dict[str, np.ndarray]]:
    """sequences: indexable frame lists (e.g. StereoFrames.sequence_frames(s)), each item a dict
    with lnes (2 views, 2, H, W) and the rig at H x W: K (2, 3, 3) px, dist (2, 5), R (3, 3),
    T (3,) mm. Returns per sequence (F, ...) arrays of KEEP (px, [0, 1] and mm, camera-0 frame),
    or with refine=False of KEEP_2D alone (the refiner not run). Inputs go to `device`
    (default: where the model's weights are).

    Side effects: puts `model` in eval mode with channels-last weights, and turns on
    torch's flush-denormal mode for the process."""
    model.eval().to(memory_format=torch.channels_last)  # faster CPU depthwise convolutions
    torch.set_flush_denormal(True)  # saturated sigmoids reach denormal floats, slow on CPUs
    device = device or next(model.parameters()).device
    results = [None] * len(sequences)
    for first in range(0, len(sequences), batch):
        group = list(range(first, min(first + batch, len(sequences))))
        length = max(len(sequences[s]) for s in group)
        buffer = mask = None
        keep = KEEP if refine else KEEP_2D
        out = {s: {k: [] for k in keep} for s in group}
        for f in range(length):
            # A sequence that has ended repeats its last frame; its extra outputs are dropped.
            items = [sequences[s][min(f, len(sequences[s]) - 1)] for s in group]
            stacked = {k: torch.stack([it[k] for it in items]).to(device) for k in ("lnes", "K", "dist", "R", "T")}
            res = model(stacked["lnes"], stacked["K"], stacked["dist"], stacked["R"], stacked["T"], buffer, mask,
                        refine=refine)
            buffer, mask = res["gate_buffer"], res["gate_mask"]
            for i, s in enumerate(group):
                if f < len(sequences[s]):
                    for k in keep:
                        out[s][k].append(res[k][i].float().cpu().numpy())
        for s in group:
            results[s] = {k: np.stack(v) for k, v in out[s].items()}
        if progress is not None:
            progress.update(len(group))
    return results


def infer_sequence(model: EgoEVHandPose, frames) -> dict[str, np.ndarray]:
    """One sequence, frame by frame; see infer_sequences."""
    return infer_sequences(model, [frames], batch=1)[0]
