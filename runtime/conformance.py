"""CPU conformance of a bundle: every stored vector through ONNX Runtime, against its tolerance.

numpy + onnxruntime only: this runs where the glasses' software runs, without torch.
"""
from __future__ import annotations

import json
import os
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import onnxruntime as ort


@dataclass(frozen=True)
class ConformanceRow:
    graph: str
    output: str
    samples: int
    max_abs: float
    tolerance: float

    @property
    def passed(self) -> bool:
        return bool(self.max_abs <= self.tolerance)


class ConformanceError(ValueError):
    """The bundle cannot be checked (missing manifest entry or vector file)."""


def _session(path: Path, threads: int) -> ort.InferenceSession:
    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.add_session_config_entry("session.set_denormal_as_zero", "1")  # as the runtime runs
    return ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])


def check_graph(root: Path, name: str, graph: dict, entry: dict, threads: int = 1) -> list[ConformanceRow]:
    """Run one graph's vectors; one row per output."""
    vectors_path = root / entry["file"]
    try:
        vectors = np.load(vectors_path)
    except (OSError, ValueError) as err:
        raise ConformanceError(f"{vectors_path}: cannot read conformance vectors ({err})") from None
    session = _session(root / graph["file"], threads)
    in_names = [i["name"] for i in graph["inputs"]]
    out_names = [o["name"] for o in graph["outputs"]]
    for key in [f"in.{n}" for n in in_names] + [f"out.{n}" for n in out_names]:
        if key not in vectors:
            raise ConformanceError(f"{vectors_path}: missing array '{key}'")
    samples = len(vectors[f"in.{in_names[0]}"])
    worst = dict.fromkeys(out_names, 0.0)
    for i in range(samples):
        got = session.run(out_names, {n: vectors[f"in.{n}"][i] for n in in_names})
        for n, g in zip(out_names, got):
            worst[n] = max(worst[n], float(np.abs(g - vectors[f"out.{n}"][i]).max()))
    return [ConformanceRow(name, n, samples, worst[n], float(entry["tolerances"][n])) for n in out_names]


def run_conformance(bundle: str | Path, threads: int = 1) -> list[ConformanceRow]:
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
    return rows


def format_rows(rows: list[ConformanceRow]) -> str:
    lines = [f"{'graph':<11}{'output':<22}{'samples':>8}{'max |err|':>11}{'tolerance':>11}  result"]
    lines += [f"{r.graph:<11}{r.output:<22}{r.samples:>8}{r.max_abs:>11.2e}{r.tolerance:>11.2e}  "
              f"{'PASS' if r.passed else 'FAIL'}" for r in rows]
    passed = sum(r.passed for r in rows)
    lines.append(f"{passed}/{len(rows)} outputs within tolerance: {'PASS' if passed == len(rows) else 'FAIL'}")
    return "\n".join(lines)


def write_json(rows: list[ConformanceRow], path: str | Path) -> None:
    """Atomically: temporary file in the same folder, then rename."""
    path = Path(path)
    data = {"passed": all(r.passed for r in rows), "rows": [{**asdict(r), "passed": r.passed} for r in rows]}
    fd, tmp = tempfile.mkstemp(dir=path.parent if str(path.parent) else ".", prefix=f".{path.name}.")
    with os.fdopen(fd, "w") as f:
        json.dump(data, f, indent=2)
    os.replace(tmp, path)
