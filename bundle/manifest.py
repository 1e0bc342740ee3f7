"""The bundle's manifest: schema, reading (older schemas upgraded), writing, verification.

A bundle is a folder; `manifest.json` describes it (README, "Bundle format", gives every
field). Schema 2 makes variants first-class: `variants.<name>.graphs.<graph>` gives each
graph's file, precision, sha256 and conformance vectors, for the FP32 export ("fp32") and
every variant the quantize stage added alike, and `choice` names the variant to run per
target unit. Schema 1 bundles (FP32 files under `graphs`, variants without hashes) are
upgraded in memory when read; anything newer than this code is refused by version.

Every error is a BundleError whose message starts with the file and the dotted key.
"""
from __future__ import annotations

import copy
import json
import logging
from pathlib import Path

import onnx

from common.atomic import atomic_write_text, file_sha256

SCHEMA_VERSION = 2
READS = (1, 2)
GRAPHS = ("backbone", "refiner", "classifier")
UNITS = ("cpu", "npu", "gpu")
FP32 = "fp32"
MANIFEST = "manifest.json"
# Top-level keys of schema 2 and their types.
REQUIRED = {"schema_version": int, "model": dict, "input": dict, "opset": int, "versions": dict, "graphs": dict,
            "variants": dict, "choice": dict, "calibration": dict, "conformance": dict, "files": dict}
INPUT_KEYS = {"height": int, "width": int, "channels": int, "lnes": dict}


class BundleError(ValueError):
    """A bundle that cannot be read, verified or run; the message names the file and key."""


def _check(cond: bool, path: Path, key: str, problem: str) -> None:
    if not cond:
        raise BundleError(f"{path}: {key}: {problem}")


def _typename(v) -> str:
    return type(v).__name__


def _upgrade_v1(m: dict) -> dict:
    """Schema 1 -> 2 in memory: FP32 files and conformance entries move into variants.fp32;
    quantize's variants get their graphs' sha256 from `files`; its CPU choice becomes
    choice.cpu."""
    m = copy.deepcopy(m)
    files = m.get("files") or {}
    conf_graphs = (m.get("conformance") or {}).pop("graphs", {}) or {}
    graphs, fp32 = m.get("graphs") or {}, {}
    for g, spec in graphs.items():
        if isinstance(spec, dict) and "file" in spec:
            rel = spec.pop("file")
            fp32[g] = {"file": rel, "precision": FP32, "sha256": files.get(rel), "conformance": conf_graphs.get(g)}
    variants = {FP32: {"precision": FP32, "graphs": fp32, "gate": None}}
    for name, v in (m.get("variants") or {}).items():
        if not isinstance(v, dict):
            continue
        v = dict(v)
        vconf = v.pop("conformance", {}) or {}
        out = {}
        for g, e in (v.get("graphs") or {}).items():
            e = dict(e) if isinstance(e, dict) else {"file": e}
            e.setdefault("precision", name)
            e["sha256"] = files.get(e.get("file"))
            e["conformance"] = vconf.get(g)
            out[g] = e
        v["graphs"] = out
        v.setdefault("precision", name.split("_")[0])
        variants[name] = v
    m["variants"] = variants
    cpu = (m.get("quantization") or {}).get("cpu_choice") or FP32
    m["choice"] = {"cpu": cpu if cpu in variants else FP32, "npu": None, "gpu": None}
    m["upgraded_from_schema"] = 1
    m["schema_version"] = SCHEMA_VERSION
    return m


def validate(m: dict, path: Path) -> dict:
    """Check a schema-2 manifest's structure; return it. `path` names it in errors."""
    for key, kind in REQUIRED.items():
        _check(key in m, path, key, "missing")
        _check(isinstance(m[key], kind), path, key, f"must be a {kind.__name__}, got {_typename(m[key])}")
    for key, kind in INPUT_KEYS.items():
        _check(isinstance(m["input"].get(key), kind), path, f"input.{key}", f"missing or not a {kind.__name__}")
    for key in ("mode", "dt_us"):
        _check(key in m["input"]["lnes"], path, f"input.lnes.{key}", "missing")
    for g in GRAPHS:
        spec = m["graphs"].get(g)
        _check(isinstance(spec, dict), path, f"graphs.{g}", "missing")
        for part in ("inputs", "outputs"):
            _check(isinstance(spec.get(part), list), path, f"graphs.{g}.{part}", "missing or not a list")
    _check(FP32 in m["variants"], path, "variants.fp32", "missing")
    for name, v in m["variants"].items():
        where = f"variants.{name}"
        _check(isinstance(v, dict) and isinstance(v.get("graphs"), dict), path, f"{where}.graphs", "missing")
        for g in GRAPHS:
            e = v["graphs"].get(g)
            _check(isinstance(e, dict), path, f"{where}.graphs.{g}", "missing")
            for key in ("file", "precision", "sha256"):
                _check(isinstance(e.get(key), str), path, f"{where}.graphs.{g}.{key}", "missing or not a string")
    for unit, name in m["choice"].items():
        _check(unit in UNITS, path, f"choice.{unit}", f"unknown unit (units: {', '.join(UNITS)})")
        _check(name is None or name in m["variants"], path, f"choice.{unit}",
               f"names variant {name!r}, which the bundle does not have")
    return m


def is_bundle(folder: str | Path) -> bool:
    """Whether `folder` holds a bundle whose manifest validates: one this toolchain may replace."""
    try:
        read_manifest(folder)
    except (ValueError, OSError):
        return False
    return True


def read_manifest(root: str | Path) -> dict:
    """The validated schema-2 manifest of a bundle folder (schema 1 upgraded in memory)."""
    path = Path(root) / MANIFEST
    try:
        m = json.loads(path.read_text())
    except FileNotFoundError:
        raise BundleError(f"{path}: missing (is {root} a bundle folder?)") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise BundleError(f"{path}: not valid JSON ({err})") from None
    _check(isinstance(m, dict), path, "(top level)", "must be a JSON object")
    version = m.get("schema_version")
    _check(isinstance(version, int), path, "schema_version", "missing or not an integer")
    if version not in READS:
        raise BundleError(f"{path}: schema_version: {version} is not one this toolchain reads "
                          f"({', '.join(map(str, READS))}); "
                          + ("re-export the bundle" if version < min(READS) else "update the toolchain"))
    if version == 1:
        m = _upgrade_v1(m)
    return validate(m, path)


def bundle_files(root: Path) -> dict[str, str]:
    """relative path -> sha256 of every file of the bundle but the manifest."""
    return {p.relative_to(root).as_posix(): file_sha256(p)
            for p in sorted(root.rglob("*")) if p.is_file() and p.name != MANIFEST}


def write_manifest(root: str | Path, manifest: dict) -> dict:
    """Hash every file, fill in each variant graph's sha256, validate, write atomically."""
    root = Path(root)
    m = json.loads(json.dumps(manifest))
    m["schema_version"] = SCHEMA_VERSION
    m.pop("upgraded_from_schema", None)
    m["files"] = bundle_files(root)
    for name, v in m.get("variants", {}).items():
        for g, e in v.get("graphs", {}).items():
            if e.get("file") not in m["files"]:
                raise BundleError(f"{root / MANIFEST}: variants.{name}.graphs.{g}.file: "
                                  f"{root / str(e.get('file'))} is not in the bundle")
            e["sha256"] = m["files"][e["file"]]
    validate(m, root / MANIFEST)
    atomic_write_text(root / MANIFEST, json.dumps(m, indent=2) + "\n")
    return m


PLAN_CONFIG = "runtime.yaml"  # the runtime config a plan chose (`device_profiles plan --write`)


def record_plan(root: str | Path, plan: dict, unit: str, variant: str, config_text: str) -> dict:
    """Record a plan's choice in the bundle: its runtime config as runtime.yaml (which the
    runtime then uses when given no --config), `choice.<unit>` = variant, and `plan` (what
    was chosen, for which device and budgets, with its accuracy). Returns the manifest."""
    root = Path(root)
    m = read_manifest(root)
    _check(unit in UNITS, root / MANIFEST, f"choice.{unit}", f"unknown unit (units: {', '.join(UNITS)})")
    _check(variant in m["variants"], root / MANIFEST, "plan.variant", f"the bundle has no variant {variant!r}")
    atomic_write_text(root / PLAN_CONFIG, config_text)
    m["choice"][unit] = variant
    m["plan"] = {**plan, "runtime_config": PLAN_CONFIG}
    return write_manifest(root, m)


def planned_config(root: str | Path) -> Path | None:
    """The runtime config a plan recorded in the bundle, else None."""
    try:
        m = json.loads((Path(root) / MANIFEST).read_text())
    except (OSError, ValueError):
        return None
    rel = (m.get("plan") or {}).get("runtime_config") if isinstance(m, dict) else None
    path = Path(root) / rel if isinstance(rel, str) and _inside(Path(root), rel) else None
    return path if path is not None and path.is_file() else None


def _inside(root: Path, relative: str) -> bool:
    return (root / relative).resolve().is_relative_to(root.resolve())


def verify(root: str | Path, manifest: dict | None = None) -> dict:
    """Every listed file present with its sha256, nothing unlisted, every variant graph's
    hash as listed, no external data outside the bundle. Returns the manifest."""
    root = Path(root)
    m = manifest if manifest is not None else read_manifest(root)
    files = m["files"]
    for rel, digest in files.items():
        if not _inside(root, rel):
            raise BundleError(f"{root / rel}: listed path leaves the bundle")
        path = root / rel
        if not path.is_file():
            raise BundleError(f"{path}: listed in {MANIFEST} but missing")
        if file_sha256(path) != digest:
            raise BundleError(f"{path}: sha256 differs from {MANIFEST} (altered file)")
    present = {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()} - {MANIFEST}
    unlisted = sorted(present - set(files))
    if unlisted:
        raise BundleError(f"{root / unlisted[0]}: file not listed in {MANIFEST}")
    for name, v in m["variants"].items():
        for g, e in v["graphs"].items():
            rel = e["file"]
            if files.get(rel) != e["sha256"]:
                raise BundleError(f"{root / rel}: variants.{name}.graphs.{g}.sha256 differs from the file's")
            _check_external_data(root, rel, files)
    return m


def verify_unless(root: str | Path, manifest: dict, verify_files: bool) -> dict:
    """`verify`, or (verify_files False, a user's explicit choice) a logged warning."""
    if verify_files:
        return verify(root, manifest)
    logging.getLogger(__name__).warning("%s: files not verified against %s (--no-verify)", root, MANIFEST)
    return manifest


def _check_external_data(root: Path, rel: str, files: dict) -> None:
    proto = onnx.load(str(root / rel), load_external_data=False)
    for init in proto.graph.initializer:
        if init.data_location != onnx.TensorProto.EXTERNAL:
            continue
        location = {e.key: e.value for e in init.external_data}.get("location", "")
        target = ((root / rel).parent / location).resolve()
        if not target.is_relative_to(root.resolve()):
            raise BundleError(f"{root / rel}: initializer '{init.name}' points outside the bundle ({location})")
        if target.relative_to(root.resolve()).as_posix() not in files:
            raise BundleError(f"{root / rel}: external data '{location}' is not listed in {MANIFEST}")


def unit_kind(unit: str) -> str:
    """The manifest's unit ("cpu", "npu", "gpu") of a device profile's unit name, which may
    carry a suffix (cpu_2t, gpu_vulkan)."""
    for kind in UNITS:
        if unit == kind or unit.startswith(kind + "_"):
            return kind
    raise BundleError(f"unit {unit!r}: not one of {', '.join(UNITS)} (or one of them with a _suffix)")


def resolve_variant(manifest: dict, name: str, unit: str = "cpu", where: str = MANIFEST) -> str:
    """A variant name: `name` itself, or with "auto" the manifest's choice for `unit`
    (FP32 where quantization chose nothing for it)."""
    if name == "auto":
        if unit not in UNITS:
            raise BundleError(f"unit {unit!r}: not one of {', '.join(UNITS)}")
        return manifest["choice"].get(unit) or FP32
    if name not in manifest["variants"]:
        raise BundleError(f"{where}: variants.{name}: no such variant (has {', '.join(manifest['variants'])})")
    return name


def classifier_frames(manifest: dict) -> int | None:
    """The T of the classifier's (1, T, 188) input when the export fixed it, else None (older
    bundles exported T as a dynamic axis)."""
    t = manifest["graphs"]["classifier"]["inputs"][0]["shape"][1]
    return t if isinstance(t, int) else None


def graph_entry(manifest: dict, variant: str, graph: str) -> dict:
    """variants.<variant>.graphs.<graph>: file, precision, sha256, conformance."""
    return manifest["variants"][variant]["graphs"][graph]
