"""CPU conformance of a bundle: every variant's stored vectors through ONNX Runtime, against
their tolerances (the rule and the vector format are `bundle.vectors`').

Each graph of each variant (`variants.<name>.graphs.<graph>.conformance`), and its `.ort`
file where the bundle was packaged for ONNX Runtime Mobile (`variants.<name>.ort`), must reproduce
its recorded outputs (`out.<name>`) on the inputs of its own file or of the file its
entry's "inputs" names (a quantized variant's vectors reference the FP32 inputs), within
its per-element `tol.<name>` arrays or the entry's scalar tolerances. The bundle's files
are verified (sha256) first: a tampered bundle is refused before anything runs.

numpy + onnxruntime: this runs where the glasses' software runs, without torch.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import bundle as fmt

from .util import atomic_write_text, pass_fail_summary


@dataclass(frozen=True)
class ConformanceRow(fmt.Agreement):
    """One graph output of one variant over its samples (Agreement's worst error, tolerance
    and ratio)."""

    graph: str = ""
    output: str = ""
    samples: int = 0
    variant: str = fmt.FP32


def check_graph(root: Path, name: str, spec: dict, entry: dict, threads: int = 1,
                variant: str = fmt.FP32) -> list[ConformanceRow]:
    """Run one graph's vectors; one row per output. `spec` is the graph's interface
    (manifest `graphs.<name>`), `entry` its variant entry (file, conformance)."""
    label = name if variant == fmt.FP32 else f"{variant}/{name}"
    return [ConformanceRow(a.max_abs, a.tolerance, a.ratio, label, output, samples, variant)
            for output, samples, a in fmt.check_graph_vectors(root, name, spec, entry, threads, variant)]


def run_conformance(bundle: str | Path, threads: int = 1, variants: bool = True,
                    verify_files: bool = True) -> list[ConformanceRow]:
    """Rows for every FP32 graph output, then (variants=True) every other variant's."""
    root = Path(bundle)
    manifest = fmt.read_manifest(root)
    fmt.verify_unless(root, manifest, verify_files)
    names = list(manifest["variants"]) if variants else [fmt.FP32]
    rows = []
    for vname in names:
        ort = manifest["variants"][vname].get("ort", {}).get("graphs", {})
        for g in fmt.GRAPHS:
            entry = fmt.graph_entry(manifest, vname, g)
            rows += check_graph(root, g, manifest["graphs"][g], entry, threads, vname)
            if g in ort:  # the ONNX Runtime Mobile (.ort) file, against the same vectors
                rows += check_graph(root, g, manifest["graphs"][g], {**entry, "file": ort[g]["file"]},
                                    threads, f"{vname}.ort")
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
