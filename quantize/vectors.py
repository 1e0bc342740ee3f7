"""A variant's conformance vectors: its own outputs on the FP32 vectors' inputs."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import bundle as fmt
from bundle import make_session as session


def conformance_inputs(root: Path, manifest: dict, graph: str) -> tuple[str, list[dict]]:
    """The FP32 vectors' file (relative) and their feeds, one dict per sample."""
    entry = fmt.graph_entry(manifest, fmt.FP32, graph)["conformance"]
    names = [s["name"] for s in manifest["graphs"][graph]["inputs"]]
    arrays = fmt.read_vectors(root / entry["file"], [f"in.{n}" for n in names])
    return entry["file"], fmt.feeds(arrays, names)


def write_variant_vectors(path: Path, graph_path: Path, inputs_rel: str, feeds: list[dict], outputs: list[dict]) -> dict:
    """The variant's own outputs on the FP32 inputs; tolerances as the export rule sets them."""
    sess = session(graph_path)
    names = [o["name"] for o in outputs]
    got = [sess.run(names, f) for f in feeds]
    arrays, tolerances = {}, {}
    for k, spec in enumerate(outputs):
        ref = np.stack([g[k] for g in got])
        arrays[f"out.{spec['name']}"] = ref
        tolerances[spec["name"]] = fmt.output_tolerance(spec.get("unit", ""), ref)[1]
    fmt.write_vectors(path, arrays)
    return {"file": path.as_posix(), "inputs": inputs_rel, "samples": len(feeds), "tolerances": tolerances}
