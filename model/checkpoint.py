"""Checkpoints: config, weights, optimiser state, step and the data split's hash.

Everything stored is a tensor, a number, a string or a container of those, so
`torch.load(weights_only=True)` reads it and no pickled code ever runs.
"""
from __future__ import annotations

from pathlib import Path

import torch

from common.atomic import atomic_path, file_sha256  # noqa: F401  (file_sha256: kept importable from here)

from .config import ConfigError, config_from_dict
from .egoev import EgoEVHandPose

FORMAT_VERSION = 1


class CheckpointError(ValueError):
    """A checkpoint file is unreadable, incomplete, or does not match its config."""


def atomic_write(path: str | Path, write, mode: str = "wb") -> None:
    """Call write(file) on a file object (opened with `mode`) that replaces `path` only once
    write returns; common.atomic does the rest."""
    with atomic_path(path) as tmp, open(tmp, mode) as f:
        write(f)


def save_checkpoint(path: str | Path, model: EgoEVHandPose, *, optimizer: torch.optim.Optimizer | None = None,
                    scheduler=None, step: int = 0, stage: str = "", split_hash: str = "", extra: dict | None = None,
                    weights: dict | None = None) -> None:
    """Write atomically: a temporary file in the same folder, then rename. `weights`: a
    state dict to store instead of the model's own (a weight average)."""
    state = {
        "format_version": FORMAT_VERSION,
        "config": model.cfg.to_dict(),
        "model": weights if weights is not None else model.state_dict(),
        "optimizer": optimizer.state_dict() if optimizer is not None else None,
        "scheduler": scheduler.state_dict() if scheduler is not None else None,
        "step": int(step),
        "stage": stage,
        "split_hash": split_hash,
        "extra": extra or {},
    }
    atomic_write(path, lambda f: torch.save(state, f))


def read_checkpoint(path: str | Path) -> dict:
    """The raw checkpoint dict, checked for the keys every checkpoint has."""
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise CheckpointError(f"{path}: no such checkpoint") from None
    except Exception as err:  # torch raises several types for corrupt or non-checkpoint files
        raise CheckpointError(f"{path}: not a readable checkpoint ({type(err).__name__}: {err})") from None
    if not isinstance(state, dict):
        raise CheckpointError(f"{path}: expected a dict at the top level, got {type(state).__name__}")
    for key in ("format_version", "config", "model", "step"):
        if key not in state:
            raise CheckpointError(f"{path}: missing key '{key}'")
    if state["format_version"] != FORMAT_VERSION:
        raise CheckpointError(f"{path}: format_version {state['format_version']} is not {FORMAT_VERSION}")
    return state


def load_checkpoint(path: str | Path) -> tuple[EgoEVHandPose, dict]:
    """Build the model from the stored config and load its weights strictly.

    Returns (model in eval mode, the checkpoint dict). A config key that is unknown,
    of the wrong type, or whose value gives different weight shapes is named.
    """
    state = read_checkpoint(path)
    try:
        cfg = config_from_dict(state["config"])
    except ConfigError as err:
        raise CheckpointError(f"{path}: config: {err}") from None
    model = EgoEVHandPose(cfg)
    expected = model.state_dict()
    weights = state["model"]
    missing = [k for k in expected if k not in weights]
    unexpected = [k for k in weights if k not in expected]
    wrong = [k for k in expected if k in weights and weights[k].shape != expected[k].shape]
    if missing or unexpected or wrong:
        parts = []
        if missing:
            parts.append(f"missing weights {missing[:3]}")
        if unexpected:
            parts.append(f"unexpected weights {unexpected[:3]}")
        if wrong:
            k = wrong[0]
            parts.append(f"weight '{k}' is {tuple(weights[k].shape)} but config '{cfg.name}' makes "
                         f"{tuple(expected[k].shape)} (check the config's '{k.split('.')[0]}' keys)")
        raise CheckpointError(f"{path}: weights do not match the stored config: " + "; ".join(parts))
    model.load_state_dict(weights)
    return model.eval(), state
