"""Device profiles: YAML files under device_profiles/profiles/, one per target, validated.

Every number is a fact record `{value: V, provenance: official|press|estimate|measured,
source: "..."}`. Layout (units in the key names):

    name, display_name, kind (headset|glasses|devkit|sbc|host)
    process_node_nm                         fact, nm
    compute_units:
      <unit>:                               cpu | gpu | npu (and variants such as cpu_2t)
        peak_ops_per_s: {fp32|fp16|int8: fact}   ops/s, 1 MAC = 2 ops; at least one precision
        efficiency: {<op class>: fact}           achieved fraction of the roofline, every class
        precision_efficiency: {int8: {<op class>: fact}}   optional per-precision overrides
        dispatch_overhead_us: fact               per executed node
        inference_overhead_us: fact (optional)   per graph call
    default_unit: {fp32: unit, fp16: unit, int8: unit}
    memory_bandwidth_gb_s, ram_for_model_mb, power_budget_w, target_pose_rate_hz,
    latency_budget_ms, sustained_thermal_factor (0-1]: facts
    energy: {scaling: "rule", per_op_pj: {fp32|fp16|int8: fact}, per_byte_pj: fact}
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from .costs import OP_CLASSES, PRECISIONS

PROFILE_DIR = Path(__file__).with_name("profiles")
PROVENANCES = ("official", "press", "estimate", "measured")
UNIT_KINDS = ("cpu", "gpu", "npu")
FACT_KEYS = ("process_node_nm", "memory_bandwidth_gb_s", "ram_for_model_mb", "power_budget_w",
             "target_pose_rate_hz", "latency_budget_ms", "sustained_thermal_factor")


class ProfileError(ValueError):
    """A profile file with a missing or mistyped field; the message names the file and key."""


@dataclass(frozen=True)
class Fact:
    value: float
    provenance: str
    source: str


@dataclass(frozen=True)
class ComputeUnit:
    name: str
    peak_ops_per_s: dict          # precision -> Fact (ops/s)
    efficiency: dict              # op class -> Fact (fraction of roofline)
    precision_efficiency: dict    # precision -> {op class -> Fact}
    dispatch_overhead_us: Fact
    inference_overhead_us: Fact | None

    def eff(self, op_class: str, precision: str) -> float:
        over = self.precision_efficiency.get(precision, {})
        return (over.get(op_class) or self.efficiency[op_class]).value


@dataclass(frozen=True)
class DeviceProfile:
    name: str
    display_name: str
    kind: str
    facts: dict                   # FACT_KEYS -> Fact
    units: dict                   # unit name -> ComputeUnit
    default_unit: dict            # precision -> unit name
    energy_scaling: str
    energy_per_op_pj: dict        # precision -> Fact (pJ per op)
    energy_per_byte_pj: Fact
    path: str = ""

    def fact(self, key: str) -> float:
        return self.facts[key].value

    def unit_for(self, precision: str, unit: str | None = None) -> ComputeUnit:
        name = unit or self.default_unit.get(precision)
        if name is None:
            raise ProfileError(f"{self.name}: no default compute unit for {precision}; pass --unit")
        if name not in self.units:
            raise ProfileError(f"{self.name}: no compute unit '{name}' (has {', '.join(self.units)})")
        return self.units[name]


def _need(d, key, where):
    if not isinstance(d, dict):
        raise ProfileError(f"{where}: expected a mapping, got {type(d).__name__}")
    if key not in d:
        raise ProfileError(f"{where}: missing required field '{key}'")
    return d[key]


def parse_fact(d, where: str, *, positive: bool = True, at_most: float | None = None) -> Fact:
    """A {value, provenance, source} record; `where` is the dotted key for messages."""
    if not isinstance(d, dict):
        raise ProfileError(f"{where}: expected {{value, provenance, source}}, got {type(d).__name__}")
    for k in ("value", "provenance", "source"):
        if k not in d:
            raise ProfileError(f"{where}.{k}: missing required field '{k}'")
    v = d["value"]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ProfileError(f"{where}.value: expected a number, got {v!r}")
    if positive and not v > 0:
        raise ProfileError(f"{where}.value: must be > 0, got {v!r}")
    if at_most is not None and v > at_most:
        raise ProfileError(f"{where}.value: must be <= {at_most}, got {v!r}")
    if d["provenance"] not in PROVENANCES:
        raise ProfileError(f"{where}.provenance: '{d['provenance']}' is not one of {', '.join(PROVENANCES)}")
    if not isinstance(d["source"], str) or not d["source"].strip():
        raise ProfileError(f"{where}.source: expected a non-empty string")
    return Fact(float(v), d["provenance"], d["source"].strip())


def _parse_unit(name, d, where) -> ComputeUnit:
    peaks = _need(d, "peak_ops_per_s", where)
    if not isinstance(peaks, dict) or not peaks:
        raise ProfileError(f"{where}.peak_ops_per_s: expected at least one of {', '.join(PRECISIONS)}")
    for p in peaks:
        if p not in PRECISIONS:
            raise ProfileError(f"{where}.peak_ops_per_s.{p}: unknown precision (use {', '.join(PRECISIONS)})")
    peak = {p: parse_fact(f, f"{where}.peak_ops_per_s.{p}") for p, f in peaks.items()}
    effs = _need(d, "efficiency", where)
    eff = {c: parse_fact(_need(effs, c, f"{where}.efficiency"), f"{where}.efficiency.{c}", at_most=10.0)
           for c in OP_CLASSES}
    over = {}
    for p, table in (d.get("precision_efficiency") or {}).items():
        if p not in PRECISIONS:
            raise ProfileError(f"{where}.precision_efficiency.{p}: unknown precision")
        over[p] = {c: parse_fact(f, f"{where}.precision_efficiency.{p}.{c}", at_most=10.0) for c, f in table.items()}
        bad = set(over[p]) - set(OP_CLASSES)
        if bad:
            raise ProfileError(f"{where}.precision_efficiency.{p}.{sorted(bad)[0]}: unknown op class")
    dispatch = parse_fact(_need(d, "dispatch_overhead_us", where), f"{where}.dispatch_overhead_us", positive=False)
    inf = d.get("inference_overhead_us")
    inference = parse_fact(inf, f"{where}.inference_overhead_us", positive=False) if inf is not None else None
    return ComputeUnit(name, peak, eff, over, dispatch, inference)


def parse_profile(data: dict, path: str = "<profile>") -> DeviceProfile:
    """Validate a profile mapping; raises ProfileError naming `path` and the dotted key."""
    if not isinstance(data, dict):
        raise ProfileError(f"{path}: expected a mapping at the top level")
    for k in ("name", "display_name", "kind"):
        if not isinstance(_need(data, k, path), str):
            raise ProfileError(f"{path}: {k}: expected a string")
    facts = {}
    for k in FACT_KEYS:
        facts[k] = parse_fact(_need(data, k, path), f"{path}: {k}",
                              at_most=1.0 if k == "sustained_thermal_factor" else None)
    units_d = _need(data, "compute_units", path)
    if not isinstance(units_d, dict) or not units_d:
        raise ProfileError(f"{path}: compute_units: expected at least one unit")
    units = {}
    for name, u in units_d.items():
        if not any(name.startswith(k) for k in UNIT_KINDS):
            raise ProfileError(f"{path}: compute_units.{name}: unit names start with cpu, gpu or npu")
        units[name] = _parse_unit(name, u, f"{path}: compute_units.{name}")
    defaults = _need(data, "default_unit", path)
    if not isinstance(defaults, dict):
        raise ProfileError(f"{path}: default_unit: expected a mapping precision -> unit")
    for p, u in defaults.items():
        if p not in PRECISIONS:
            raise ProfileError(f"{path}: default_unit.{p}: unknown precision")
        if u not in units:
            raise ProfileError(f"{path}: default_unit.{p}: no compute unit '{u}'")
    energy = _need(data, "energy", path)
    scaling = _need(energy, "scaling", f"{path}: energy")
    if not isinstance(scaling, str) or not scaling.strip():
        raise ProfileError(f"{path}: energy.scaling: expected the scaling rule as a string")
    per_op = _need(energy, "per_op_pj", f"{path}: energy")
    e_op = {p: parse_fact(_need(per_op, p, f"{path}: energy.per_op_pj"), f"{path}: energy.per_op_pj.{p}")
            for p in PRECISIONS}
    e_byte = parse_fact(_need(energy, "per_byte_pj", f"{path}: energy"), f"{path}: energy.per_byte_pj")
    return DeviceProfile(data["name"], data["display_name"], data["kind"], facts, units, dict(defaults),
                         scaling.strip(), e_op, e_byte, str(path))


def load_profile(name_or_path: str | Path) -> DeviceProfile:
    """A profile by name (device_profiles/profiles/<name>.yaml) or by path."""
    p = Path(name_or_path)
    if not p.suffix:
        p = PROFILE_DIR / f"{name_or_path}.yaml"
        if not p.exists():
            raise ProfileError(f"no device profile '{name_or_path}' (known: {', '.join(profile_names())})")
    try:
        data = yaml.safe_load(p.read_text())
    except yaml.YAMLError as err:
        raise ProfileError(f"{p}: not valid YAML: {err}") from None
    return parse_profile(data, str(p))


def profile_names() -> list[str]:
    return sorted(p.stem for p in PROFILE_DIR.glob("*.yaml"))


def load_all() -> list[DeviceProfile]:
    return [load_profile(n) for n in profile_names()]
