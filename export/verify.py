"""`python -m export verify DIR`: the bundle's schema and the sha256 of every file.

A missing, altered or unlisted file fails with that file named; a graph whose
external-data path points outside the bundle is refused.
"""
from __future__ import annotations

import json
from pathlib import Path

import onnx

from model.checkpoint import file_sha256

from .bundle import SCHEMA_VERSION

REQUIRED = {"schema_version": int, "model": dict, "input": dict, "opset": int, "versions": dict,
            "graphs": dict, "calibration": dict, "conformance": dict, "files": dict}
GRAPHS = ("backbone", "refiner", "classifier")


class BundleError(ValueError):
    """A bundle fails verification; the message names the file and what is wrong."""


def _inside(root: Path, relative: str) -> bool:
    return (root / relative).resolve().is_relative_to(root.resolve())


def read_manifest(root: Path) -> dict:
    path = root / "manifest.json"
    try:
        manifest = json.loads(path.read_text())
    except FileNotFoundError:
        raise BundleError(f"{path}: missing") from None
    except json.JSONDecodeError as err:
        raise BundleError(f"{path}: not valid JSON at line {err.lineno} column {err.colno}: {err.msg}") from None
    for key, kind in REQUIRED.items():
        if key not in manifest:
            raise BundleError(f"{path}: missing key '{key}'")
        if not isinstance(manifest[key], kind):
            raise BundleError(f"{path}: '{key}' must be a {kind.__name__}, got {type(manifest[key]).__name__}")
    if manifest["schema_version"] != SCHEMA_VERSION:
        raise BundleError(f"{path}: schema_version {manifest['schema_version']} is not {SCHEMA_VERSION}")
    for name in GRAPHS:
        graph = manifest["graphs"].get(name)
        if not isinstance(graph, dict) or not {"file", "inputs", "outputs"} <= set(graph):
            raise BundleError(f"{path}: graphs.{name} must give file, inputs and outputs")
    return manifest


def verify_bundle(root: str | Path) -> dict:
    """Check a bundle folder; return its manifest, or raise BundleError."""
    root = Path(root)
    manifest = read_manifest(root)
    files = manifest["files"]
    for rel, digest in files.items():
        if not _inside(root, rel):
            raise BundleError(f"{root / rel}: listed path leaves the bundle")
        path = root / rel
        if not path.is_file():
            raise BundleError(f"{path}: listed in manifest.json but missing")
        if file_sha256(path) != digest:
            raise BundleError(f"{path}: sha256 differs from manifest.json (altered file)")
    present = {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()} - {"manifest.json"}
    unlisted = sorted(present - set(files))
    if unlisted:
        raise BundleError(f"{root / unlisted[0]}: file not listed in manifest.json")
    for name in GRAPHS:
        rel = manifest["graphs"][name]["file"]
        if rel not in files:
            raise BundleError(f"{root / rel}: graph file not listed in manifest.json files")
        proto = onnx.load(str(root / rel), load_external_data=False)
        graph_dir = (root / rel).parent
        for init in proto.graph.initializer:
            if init.data_location != onnx.TensorProto.EXTERNAL:
                continue
            location = {e.key: e.value for e in init.external_data}.get("location", "")
            target = (graph_dir / location).resolve()
            if not target.is_relative_to(root.resolve()):
                raise BundleError(f"{root / rel}: initializer '{init.name}' points outside the bundle ({location})")
            if target.relative_to(root.resolve()).as_posix() not in files:
                raise BundleError(f"{root / rel}: external data '{location}' is not listed in manifest.json")
    return manifest
