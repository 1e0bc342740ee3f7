"""Where training runs: the torch device a name picks and the autocast precision on it."""
from __future__ import annotations

import os

import torch

from .config import ConfigError

DEVICES = ("auto", "cpu", "cuda", "mps")


def resolve_device(name: str) -> torch.device:
    """"auto" takes CUDA, then Apple's MPS, then the CPU; a device named but absent is an error."""
    if name not in DEVICES:
        raise ConfigError(f"device: {name!r} is not one of {DEVICES}")
    cuda, mps = torch.cuda.is_available(), torch.backends.mps.is_available()
    if name == "auto":
        name = "cuda" if cuda else "mps" if mps else "cpu"
    if (name == "cuda" and not cuda) or (name == "mps" and not mps):
        raise ConfigError(f"device: {name} is not available on this machine (try --device cpu)")
    if name == "cuda" and "LOCAL_RANK" in os.environ:
        return torch.device("cuda", int(os.environ["LOCAL_RANK"]))
    return torch.device(name)


def autocast_dtype(precision: str, device: torch.device) -> torch.dtype | None:
    """The autocast dtype of a precision setting on `device` (None: plain fp32)."""
    if precision == "fp16":
        if device.type != "cuda":
            raise ConfigError(f"precision: fp16 trains on CUDA only (device {device.type}); use bf16 or fp32")
        return torch.float16
    if precision == "auto":
        # On CPUs bf16 autocast slowed the 2D stage even with native AVX-512 BF16 (its
        # backward is depthwise and elementwise work), and emulated bf16 more so: fp32 there.
        native = device.type == "cuda" and torch.cuda.is_bf16_supported()
        return torch.bfloat16 if native else None
    return torch.bfloat16 if precision == "bf16" else None
