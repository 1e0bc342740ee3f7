"""CPU conformance of a bundle: every stored vector through ONNX Runtime, against its tolerance.

Quantized variants (manifest["variants"][name], written by `python -m quantize`) are checked
too: each variant graph must reproduce its own recorded outputs
(conformance/<variant>/<graph>.npz, `out.<name>`) on the inputs of the file its entry's
"inputs" names (the FP32 vectors), within the entry's tolerances.

numpy + onnxruntime (and the project's numpy-only calibration): this runs where the glasses'
software runs, without torch.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import onnxruntime as ort

from .bundle import BundleError, make_session
from .util import atomic_write_text, pass_fail_summary


@dataclass(frozen=True)
class ConformanceRow:
    graph: str
    output: str
    samples: int
    max_abs: float
    tolerance: float  # at the element nearest its tolerance
    variant: str = "fp32"
    ratio: float | None = None  # worst |error| / tolerance; None: max_abs against the scalar

    @property
    def passed(self) -> bool:
        return bool(self.ratio <= 1.0 if self.ratio is not None else self.max_abs <= self.tolerance)


class ConformanceError(ValueError):
    """The bundle cannot be checked (missing manifest entry or vector file)."""


def _session(path: Path, threads: int) -> ort.InferenceSession:
    """The runtime's own CPU session (denormals flushed), so conformance runs as the runtime does."""
    try:
        return make_session(path, threads)
    except BundleError as err:
        raise ConformanceError(str(err)) from None


def _load_vectors(path: Path):
    try:
        return np.load(path)
    except (OSError, ValueError) as err:
        raise ConformanceError(f"{path}: cannot read conformance vectors ({err})") from None


def check_graph(root: Path, name: str, graph: dict, entry: dict, threads: int = 1,
                variant: str = "fp32") -> list[ConformanceRow]:
    """Run one graph's vectors; one row per output. `graph` gives the file and the input /
    output names; `entry` the vectors' file (and optionally a separate "inputs" file)."""
    vectors_path = root / entry["file"]
    vectors = _load_vectors(vectors_path)
    inputs_path = root / entry.get("inputs", entry["file"])
    inputs = vectors if inputs_path == vectors_path else _load_vectors(inputs_path)
    graph_path = root / graph["file"]
    if not graph_path.is_file():
        raise ConformanceError(f"{graph_path}: graph file missing")
    session = _session(graph_path, threads)
    in_names = [i["name"] for i in graph["inputs"]]
    out_names = [o["name"] for o in graph["outputs"]]
    for path, arrays, key in ([(inputs_path, inputs, f"in.{n}") for n in in_names]
                              + [(vectors_path, vectors, f"out.{n}") for n in out_names]):
        if key not in arrays:
            raise ConformanceError(f"{path}: missing array '{key}'")
    samples = len(inputs[f"in.{in_names[0]}"])
    if len(vectors[f"out.{out_names[0]}"]) != samples:
        raise ConformanceError(f"{vectors_path}: {len(vectors[f'out.{out_names[0]}'])} output samples for "
                               f"{samples} input samples in {inputs_path}")
    # A vector file may carry per-element tolerances `tol.<name>`; otherwise the manifest's scalar.
    errors, tolerances = {n: [] for n in out_names}, {n: [] for n in out_names}
    for i in range(samples):
        got = session.run(out_names, {n: inputs[f"in.{n}"][i] for n in in_names})
        for n, g in zip(out_names, got):
            diff = np.abs(g.astype(np.float64) - vectors[f"out.{n}"][i])
            errors[n].append(np.where(np.isfinite(diff), diff, np.inf))
            tol = vectors[f"tol.{n}"][i] if f"tol.{n}" in vectors else float(entry["tolerances"][n])
            tolerances[n].append(np.broadcast_to(np.asarray(tol, np.float64), diff.shape))
    label = name if variant == "fp32" else f"{variant}/{name}"
    rows = []
    for n in out_names:
        err, tol = np.stack(errors[n]), np.stack(tolerances[n])
        ratio = err / np.maximum(tol, 1e-30)
        k = int(np.argmax(ratio))
        rows.append(ConformanceRow(label, n, samples, float(err.max()), float(tol.flat[k]), variant,
                                   float(ratio.flat[k])))
    return rows


def _variant_rows(root: Path, manifest_path: Path, manifest: dict, threads: int) -> list[ConformanceRow]:
    """Every variant graph against its own vectors; inputs / outputs named as the FP32 graph's."""
    rows = []
    variants = manifest.get("variants") or {}
    if not isinstance(variants, dict):
        raise ConformanceError(f"{manifest_path}: 'variants' must be an object")
    for vname, variant in variants.items():
        try:
            graphs, entries = variant["graphs"], variant["conformance"]
        except (KeyError, TypeError):
            raise ConformanceError(f"{manifest_path}: variants.{vname} must give graphs and conformance") from None
        for name, entry in entries.items():
            if name not in graphs or name not in manifest["graphs"]:
                raise ConformanceError(f"{manifest_path}: variants.{vname}.conformance.{name} has no graph")
            graph = {**manifest["graphs"][name], "file": graphs[name]["file"]}
            rows += check_graph(root, name, graph, entry, threads, variant=vname)
    return rows


def run_conformance(bundle: str | Path, threads: int = 1, variants: bool = True) -> list[ConformanceRow]:
    """Rows for every FP32 graph output, then (variants=True) every variant graph output."""
    root = Path(bundle)
    manifest_path = root / "manifest.json"
    try:
        manifest = json.loads(manifest_path.read_text())
        graphs, entries = manifest["graphs"], manifest["conformance"]["graphs"]
    except FileNotFoundError:
        raise ConformanceError(f"{manifest_path}: missing") from None
    except (json.JSONDecodeError, KeyError, TypeError) as err:
        raise ConformanceError(f"{manifest_path}: not a bundle manifest ({type(err).__name__}: {err})") from None
    rows = []
    for name, entry in entries.items():
        if name not in graphs:
            raise ConformanceError(f"{manifest_path}: conformance.graphs.{name} has no graphs.{name}")
        rows += check_graph(root, name, graphs[name], entry, threads)
    if variants:
        rows += _variant_rows(root, manifest_path, manifest, threads)
    return rows


def format_rows(rows: list[ConformanceRow]) -> str:
    width = max([11] + [len(r.graph) + 2 for r in rows])
    lines = [f"{'graph':<{width}}{'output':<22}{'samples':>8}{'max |err|':>11}{'tolerance':>11}  result"]
    lines += [f"{r.graph:<{width}}{r.output:<22}{r.samples:>8}{r.max_abs:>11.2e}{r.tolerance:>11.2e}  "
              f"{'PASS' if r.passed else 'FAIL'}" for r in rows]
    lines.append(pass_fail_summary(rows))
    return "\n".join(lines)


def write_json(rows: list[ConformanceRow], path: str | Path) -> None:
    """The rows and the verdict as JSON, written atomically."""
    data = {"passed": all(r.passed for r in rows), "rows": [{**asdict(r), "passed": r.passed} for r in rows]}
    atomic_write_text(path, json.dumps(data, indent=2))
