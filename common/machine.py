"""What CPU this is, in words a benchmark report can carry.

Virtual machines often report a bare model name ("AMD EPYC") whatever the silicon behind
it, and the same name can stand for CPUs whose int8 kernels differ twofold. So the
description adds the family and model numbers and the instruction-set extensions that
the kernels of ONNX Runtime, PyTorch and numba pick between.
"""
from __future__ import annotations

import platform
from pathlib import Path

# x86 flags and ARM features that change which kernels run (the description lists them in this order).
KERNEL_FEATURES = ("avx2", "fma", "avx512f", "avx512_vnni", "avx_vnni", "avx512_bf16", "amx_int8", "amx_bf16",
                   "asimd", "asimddp", "i8mm", "sve", "sve2", "bf16")


def _read_cpuinfo() -> str:
    try:
        return Path("/proc/cpuinfo").read_text(errors="replace")
    except OSError:
        return ""


def cpu_flags(cpuinfo: str | None = None) -> set[str]:
    """The first processor's x86 flags or ARM features from /proc/cpuinfo (or the text
    given); empty where there is none."""
    for line in (_read_cpuinfo() if cpuinfo is None else cpuinfo).splitlines():
        key, _, value = line.partition(":")
        if key.strip().lower() in ("flags", "features"):
            return set(value.split())
    return set()


def cpu_model(cpuinfo: str | None = None) -> str:
    """'<model name> (family F model M; features ...)' from /proc/cpuinfo (or the text
    given), else platform's best guess. Only the first processor's entry is read."""
    if cpuinfo is None:
        cpuinfo = _read_cpuinfo()
    fields: dict[str, str] = {}
    for line in cpuinfo.splitlines():
        if not line.strip():
            if fields:
                break  # the first processor is enough
            continue
        key, _, value = line.partition(":")
        fields.setdefault(key.strip().lower(), value.strip())
    name = (fields.get("model name") or fields.get("hardware") or fields.get("cpu model")
            or platform.processor() or platform.machine() or "unknown")
    ids = []
    if "cpu family" in fields and "model" in fields:
        ids.append(f"family {fields['cpu family']} model {fields['model']}")
    elif "cpu implementer" in fields and "cpu part" in fields:
        ids.append(f"implementer {fields['cpu implementer']} part {fields['cpu part']}")
    have = set((fields.get("flags") or fields.get("features") or "").split())
    features = [f for f in KERNEL_FEATURES if f in have]
    if features:
        ids.append("features " + " ".join(features))
    return f"{name} ({'; '.join(ids)})" if ids else name
