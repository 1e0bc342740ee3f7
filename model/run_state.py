"""A training run's resumable state: the stage checkpoints and the learning curve of a run
folder, copied to and from a state folder (`model snapshot`, `model train --resume-from`),
and the weights-only checkpoint that is committed."""
from __future__ import annotations

import math
from pathlib import Path

import torch

from common.atomic import atomic_path

from .checkpoint import load_checkpoint, read_checkpoint, save_checkpoint
from .curve import CURVE_FILE
from .train import STAGES


def copy_run_state(src: str | Path, dst: str | Path, only_missing: bool) -> list[Path]:
    """Copy what resumes a run (the stage checkpoints and the learning curve) from run
    folder `src` to `dst`, each file atomically; with `only_missing`, files `dst` has
    are kept. A stage that is complete and followed by another is copied as its weights
    alone (`finished_stage`): resuming only loads them. Returns the files written."""
    src, dst = Path(src), Path(dst)
    if dst.exists() and src.exists() and src.samefile(dst):
        raise ValueError(f"{dst}: the run state would be copied onto itself")
    present = [stage for stage in STAGES if (src / f"{stage}.pt").is_file()]
    written = []
    for name in [f"{stage}.pt" for stage in present] + [CURVE_FILE]:
        if (src / name).is_file() and not (only_missing and (dst / name).exists()):
            state = read_checkpoint(src / name) if name[:-3] in present[:-1] else None
            with atomic_path(dst / name) as tmp:
                if state is not None and state["step"] >= state["extra"].get("stage_steps", math.inf):
                    torch.save(finished_stage(state), tmp)
                else:
                    tmp.write_bytes((src / name).read_bytes())
            written.append(dst / name)
    return written


def finished_stage(state: dict) -> dict:
    """A complete stage's checkpoint without what only resuming it needs (optimiser state,
    the weights trained beside an average, the RNG state)."""
    extra = {k: v for k, v in state["extra"].items() if k not in ("train_weights", "torch_rng")}
    return {**state, "optimizer": None, "scheduler": None, "extra": extra}


def export_demo(checkpoint: str | Path, out: str | Path) -> None:
    """A weights-only copy (no optimiser state) for committing: config, weights, step, split hash."""
    model, state = load_checkpoint(checkpoint)
    save_checkpoint(out, model, step=state["step"], stage=state.get("stage", ""), split_hash=state.get("split_hash", ""),
                    extra={"clip_frames": state.get("extra", {}).get("clip_frames", 24)})
