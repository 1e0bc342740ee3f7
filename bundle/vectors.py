"""Conformance vectors and the tolerance rule, written once for export, quantize and runtime.

A vector file is an npz with `in.<input>` (samples, ...) arrays, `out.<output>` arrays of
the expected outputs and, optionally, `tol.<output>` per-element absolute tolerances of
the same shape. A variant's file may hold outputs only and name the FP32 file for inputs.

The rule (per output): outputs in mm within MM_TOLERANCE absolute; every other output
within NORMALIZED_TOLERANCE after normalising by its scale, max(1, max |reference|).
Outputs of the 3D lift add, element by element, SENSITIVITY_SAFETY times their measured
sensitivity to float32-sized changes of the 2D input (PERTURB_PX pixels, PERTURB_CONF of
confidence; export.parity measures it): triangulating a joint that one view barely sees
amplifies rounding thousands of times, and a flat tolerance would fail there on rounding
alone while a wrong graph fails everywhere.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from common.atomic import atomic_path

from .manifest import MANIFEST, BundleError
from .session import make_session

MM_TOLERANCE = 0.05
NORMALIZED_TOLERANCE = 1e-4
PERTURB_PX = 1e-4  # a few float32 ulps at a few hundred px
PERTURB_CONF = 1e-5
SENSITIVITY_SAFETY = 3.0
TOLERANCE_RULE = {"mm": MM_TOLERANCE, "normalized": NORMALIZED_TOLERANCE, "perturb_px": PERTURB_PX,
                  "perturb_confidence": PERTURB_CONF, "safety": SENSITIVITY_SAFETY,
                  "formula": "base + safety * sum over (view x u|v|confidence) of |lift(perturbed 2D) - lift(2D)|; "
                             "base = mm for mm outputs, else normalized * max(1, max |reference|)"}


def output_tolerance(unit: str, reference: np.ndarray) -> tuple[float, float]:
    """(scale, absolute tolerance) of one output under the rule; `unit` as the manifest gives it."""
    reference = np.asarray(reference)
    finite = reference[np.isfinite(reference)] if reference.size else reference
    scale = max(1.0, float(np.abs(finite).max())) if finite.size else 1.0
    return scale, MM_TOLERANCE if unit.startswith("mm") else NORMALIZED_TOLERANCE * scale


@dataclass(frozen=True)
class Agreement:
    """How one output matches its reference: the worst |error|, the tolerance of the element
    nearest failing, and the worst |error| / tolerance (pass: <= 1)."""

    max_abs: float
    tolerance: float
    ratio: float

    @property
    def passed(self) -> bool:
        return bool(self.ratio <= 1.0)


def agreement(got, expected, tolerance) -> Agreement:
    """got, expected: arrays of one shape; tolerance: a scalar or an array of that shape.
    NaN or infinity on either side is an infinite error: a graph that computes NaN fails,
    even against a reference that holds NaN too."""
    got, expected = np.asarray(got, np.float64), np.asarray(expected, np.float64)
    with np.errstate(invalid="ignore"):  # inf - inf: replaced by the line below
        err = np.abs(got - expected)
    err = np.where(np.isfinite(got) & np.isfinite(expected), err, np.inf)
    tol = np.broadcast_to(np.asarray(tolerance, np.float64), err.shape)
    if not err.size:
        return Agreement(0.0, float(np.max(tol, initial=0.0)), 0.0)
    ratio = err / np.maximum(tol, 1e-30)
    worst = int(np.argmax(ratio))
    return Agreement(float(err.max()), float(tol.flat[worst]), float(ratio.flat[worst]))


def write_vectors(path: str | Path, arrays: dict[str, np.ndarray]) -> None:
    """Write an npz of vectors (keys `in.*`, `out.*`, `tol.*`) atomically."""
    for key in arrays:
        if key.split(".", 1)[0] not in ("in", "out", "tol"):
            raise ValueError(f"{path}: vector key {key!r} must start with in., out. or tol.")
    with atomic_path(path) as tmp:
        np.savez_compressed(tmp, **arrays)


def read_vectors(path: str | Path, keys=()) -> dict[str, np.ndarray]:
    """All arrays of a vector file; each of `keys` must be present (error names the file)."""
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except (OSError, ValueError) as err:
        raise BundleError(f"{path}: cannot read conformance vectors ({err})") from None
    for key in keys:
        if key not in arrays:
            raise BundleError(f"{path}: missing array '{key}'")
    return arrays


def feeds(arrays: dict[str, np.ndarray], names: list[str]) -> list[dict[str, np.ndarray]]:
    """Per sample, the graph feed {input name: array} from `in.<name>` arrays."""
    samples = len(arrays[f"in.{names[0]}"])
    return [{n: arrays[f"in.{n}"][i] for n in names} for i in range(samples)]


def check_graph_vectors(root: str | Path, graph: str, spec: dict, entry: dict, threads: int = 1,
                        variant: str = "fp32") -> list[tuple[str, int, Agreement]]:
    """Run one graph's conformance vectors through ONNX Runtime: per output (name, samples,
    Agreement). `spec` is the graph's interface (manifest `graphs.<graph>`), `entry` its
    variant entry: the file to run and its `conformance` (vectors, the file of the inputs
    when they are another variant's, scalar tolerances where no `tol.<output>` array)."""
    root = Path(root)
    vec = entry.get("conformance")
    if not vec:
        raise BundleError(f"{root / MANIFEST}: variants.{variant}.graphs.{graph}.conformance: missing")
    in_names = [i["name"] for i in spec["inputs"]]
    out_names = [o["name"] for o in spec["outputs"]]
    vectors_path = root / vec["file"]
    inputs_path = root / vec.get("inputs", vec["file"])
    vectors = read_vectors(vectors_path, [f"out.{n}" for n in out_names])
    inputs = vectors if inputs_path == vectors_path else read_vectors(inputs_path)
    for n in in_names:
        if f"in.{n}" not in inputs:
            raise BundleError(f"{inputs_path}: missing array 'in.{n}'")
    samples = feeds(inputs, in_names)
    if len(vectors[f"out.{out_names[0]}"]) != len(samples):
        raise BundleError(f"{vectors_path}: {len(vectors[f'out.{out_names[0]}'])} output samples for "
                          f"{len(samples)} input samples in {inputs_path}")
    session = make_session(root / entry["file"], threads)
    got = [session.run(out_names, f) for f in samples]
    out = []
    for k, n in enumerate(out_names):
        tol = vectors[f"tol.{n}"] if f"tol.{n}" in vectors else float(vec["tolerances"][n])
        out.append((n, len(samples), agreement(np.stack([g[k] for g in got]), vectors[f"out.{n}"], tol)))
    return out
