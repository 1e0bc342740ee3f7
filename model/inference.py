"""Frame-by-frame inference over a sequence, as the runtime runs it (gate state fed back)."""
from __future__ import annotations

import numpy as np
import torch

from .egoev import EgoEVHandPose

KEEP = ("keypoints_2d", "confidence", "joints_3d_init", "joints_3d_iters", "joints_3d", "keypoints_2d_refined")


@torch.no_grad()
def infer_sequence(model: EgoEVHandPose, frames, batch_frames: int = 1) -> dict[str, np.ndarray]:
    """frames: a StereoFrames-like dataset restricted to one sequence's items in time order
    (indexable, each item a dict with lnes and the rig). Returns (F, ...) arrays of KEEP."""
    model.eval()
    torch.set_flush_denormal(True)  # the fed-back gate state decays towards denormals (see model/__main__.py)
    buffer = mask = None
    out = {k: [] for k in KEEP}
    for f in range(len(frames)):
        item = frames[f]
        rig = [item[k][None] for k in ("K", "dist", "R", "T")]
        res = model(item["lnes"][None], *rig, buffer, mask)
        buffer, mask = res["gate_buffer"], res["gate_mask"]
        for k in KEEP:
            out[k].append(res[k][0].numpy())
    return {k: np.stack(v) for k, v in out.items()}
