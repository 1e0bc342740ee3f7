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
        precision_overheads: {int8: {dispatch_overhead_us: fact, inference_overhead_us: fact}}  optional
        memory_efficiency: {fp16: fact, ...}     optional: achieved share of the bandwidth; where
                                                 given, a node takes max(compute / efficiency,
                                                 memory / memory_efficiency), else
                                                 max(compute, memory) / efficiency
        weight_memory_efficiency: {fp16: fact}   optional: the same for weight bytes, which add to
                                                 the activations' memory time
        memory_class_efficiency: {int8: {<op class>: fact}}   optional: memory_efficiency of
                                                 one op class's activation traffic (a transpose
                                                 streams worse than a quantisation)
        class_dispatch_us: {fp32: {<op class>: fact}}   optional: dispatch_overhead_us of one
                                                 op class, measured apart (a convolution sets up
                                                 more per call than an Add); the fit keeps it
        pixel_floor_ns: {int8: {<op class>: fact}}   optional: the least ns a convolution of
                                                 that class spends per output position
                                                 (costs.output_pixels), however few its MACs: its
                                                 time is at least positions x floor (ONNX
                                                 Runtime's kernels on few channels); measured
                                                 apart, the fit keeps it
        broadcast_restart_ns: {fp32: fact, int8: fact}   optional: ns a broadcasting
                                                 elementwise node spends each time it restarts an
                                                 operand (costs.broadcast_restarts), added to its
                                                 time like the dispatch (ONNX Runtime's CPU kernels)
        input_ns_per_byte: {fp16: fact}          optional: ns per byte of the graph's inputs
                                                 that a non-convolution node reads first
                                                 (costs.GraphCost.converted_input_bytes) a call
                                                 spends converting them to the unit's precision
                                                 and layout, added to the call; `fit` fits it
                                                 only for a unit that has it
        scale_run_ns: {int8: fact}               optional: ns a per-axis Quantize/DequantizeLinear
                                                 spends on each run of elements sharing one scale
                                                 (costs.scale_runs), added the same way
        schedule: {value: sequential|critical_path, provenance, source}   optional (default
                                                 sequential): a graph call takes the sum of its
                                                 nodes' times, or, where independent branches
                                                 run side by side, that of its longest chain of
                                                 dependent nodes (costs.critical_path)
        fusion: {value: [name, ...], provenance, source}   optional (default none): what the
                                                 unit's compiler fuses, names of costs.FUSIONS:
                                                 residual (an Add and its activation into the
                                                 convolution that feeds it), depthwise_pointwise
                                                 (a depthwise output kept on chip for the 1x1
                                                 that reads it), elementwise (a chain of them as
                                                 one kernel), concat (a float Concat written in
                                                 place by its producers), input_scale (a
                                                 constant scale of the input folded into the
                                                 convolution that reads it)
        call: {value: per_precision|shared, provenance, source}   optional (default
                                                 per_precision): whether `fit` gives each precision
                                                 its own per-call time or one for all (a runtime
                                                 that hands the accelerator its graph the same
                                                 way at every precision)
        latency_error_band: {low: fact, high: fact}   optional: measured / predicted latency of
                                                 held-out models (written by `fit`)
        fit: {...}                               optional: the record `fit` writes (free form; its `priors` are where the next fit starts)
        operators: {source: "where the list is published", ops: [OpType, ...]} or the name of
                                                 such a list in device_profiles/operators/   optional: the
                                                 ONNX operators the unit runs; `profile` puts
                                                 every other node on the profile's CPU unit and
                                                 charges one more call per extra partition
        runtime: name                            optional: the runtime (e.g. qnn_dlc) the unit's
                                                 own numbers describe (written by `fit`)
        runtimes: {name: {fields of a unit}}     optional: another runtime's numbers on the same
                                                 silicon (`fit --runtime`), each replacing the
                                                 unit's field of that name (`profile --runtime`)
    default_unit: {fp32: unit, fp16: unit, int8: unit}
    memory_bandwidth_gb_s, ram_for_model_mb, power_budget_w, target_pose_rate_hz,
    latency_budget_ms, sustained_thermal_factor (0-1]: facts
    cache_bandwidth: {provenance, source, precisions: [fp32, ...], points: [{bytes: B, gb_s: G}, ...]}
                                                 optional: the bandwidth a node whose bytes are
                                                 charged at one of `precisions` gets by its working
                                                 set (its bytes read and written), bytes increasing;
                                                 log-log between points, the end points' beyond
                                                 them; other nodes, and every node without it:
                                                 memory_bandwidth_gb_s
    energy: {scaling: "rule", per_op_pj: {fp32|fp16|int8: fact}, per_byte_pj: fact}
    latency_error_band: {low: fact, high: fact}  optional: the band of a unit without its own
    power_error_band: {low: fact, high: fact}    optional: measured / predicted power
    power_reference: {...}                       optional: where energy figures come from and
                                                 published power measurements compared

A band {low, high} bounds measured / predicted: a predicted latency L means L x low to
L x high. Profiles without one get DEFAULT_BAND (an estimate).
"""
from __future__ import annotations

import bisect
import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import yaml

from bundle import BundleError, unit_kind

from .costs import FUSIONS, OP_CLASSES, PRECISIONS

PROFILE_DIR = Path(__file__).with_name("profiles")
PROVENANCES = ("official", "press", "estimate", "measured")
SCHEDULES = ("sequential", "critical_path")
CALLS = ("per_precision", "shared")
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
class Band:
    """measured / predicted lies in [low, high] (facts with their provenance)."""
    low: Fact
    high: Fact

    def as_dict(self) -> dict:
        return {"low": self.low.value, "high": self.high.value, "provenance": self.high.provenance,
                "source": self.high.source}


DEFAULT_BAND = Band(Fact(1 / 3, "estimate", "no measured band recorded for this profile: the unfitted profiles "
                              "were off by 1.6x-4.7x on public models (DESIGN.md section 9), so x1/3-x3 is assumed"),
                    Fact(3.0, "estimate", "no measured band recorded for this profile: the unfitted profiles "
                              "were off by 1.6x-4.7x on public models (DESIGN.md section 9), so x1/3-x3 is assumed"))


def _ns_to_s(fact) -> float:
    """A measured-apart time in ns (a Fact, or None where not measured) in seconds."""
    return fact.value * 1e-9 if fact else 0.0


@dataclass(frozen=True)
class ComputeUnit:
    name: str
    peak_ops_per_s: dict          # precision -> Fact (ops/s)
    efficiency: dict              # op class -> Fact (fraction of roofline)
    precision_efficiency: dict    # precision -> {op class -> Fact}
    dispatch_overhead_us: Fact
    inference_overhead_us: Fact | None
    precision_overheads: dict = None     # precision -> {"dispatch_overhead_us"|"inference_overhead_us": Fact}
    memory_efficiency: dict = None       # precision -> Fact: achieved share of the bandwidth, apart from compute
    weight_memory_efficiency: dict = None  # precision -> Fact: the same for weight bytes (default: memory_efficiency)
    latency_error_band: Band | None = None
    fit: dict | None = None
    schedule: str = "sequential"   # one of SCHEDULES
    memory_class_efficiency: dict = None  # precision -> {op class -> Fact}
    broadcast_restart_ns: dict = None     # precision -> Fact (ns per operand restart)
    class_dispatch_us: dict = None        # precision -> {op class -> Fact}: measured apart, not fitted
    scale_run_ns: dict = None             # precision -> Fact (ns per run sharing one scale)
    pixel_floor_ns: dict = None           # precision -> {op class -> Fact}: least ns per output position
    operators: frozenset | None = None     # the ONNX op types the unit runs (None: every one)
    operators_source: str = ""
    runtime: str | None = None            # the runtime these numbers describe
    runtimes: dict = None                 # runtime name -> ComputeUnit of that runtime
    input_ns_per_byte: dict = None        # precision -> Fact (ns per byte of the graph's inputs)
    fusion: tuple = ()                    # names of costs.FUSIONS: what the unit's compiler fuses beyond costs.py
    call: str = "per_precision"           # one of CALLS: whether a fit gives each precision its own per-call time

    def memory_eff(self, op_class: str, precision: str):
        """The achieved share of the bandwidth of `op_class`'s activation traffic at
        `precision` (a Fact): its class's, else the precision's, else None (not measured apart)."""
        f = (self.memory_class_efficiency or {}).get(precision, {}).get(op_class)
        return f or (self.memory_efficiency or {}).get(precision)

    def eff(self, op_class: str, precision: str) -> float:
        over = self.precision_efficiency.get(precision, {})
        return (over.get(op_class) or self.efficiency[op_class]).value

    def class_dispatch(self, precision: str, op_class: str):
        """The measured per-node overhead (a Fact) of `op_class` at `precision`, else None."""
        return (self.class_dispatch_us or {}).get(precision, {}).get(op_class)

    def dispatch_us(self, precision: str) -> float:
        """Per-node overhead (us) at `precision`, of the op classes without class_dispatch_us."""
        f = (self.precision_overheads or {}).get(precision, {}).get("dispatch_overhead_us")
        return (f or self.dispatch_overhead_us).value

    def restart_s(self, precision: str) -> float:
        """Seconds per broadcast restart of an operand at `precision` (0 where not measured)."""
        return _ns_to_s((self.broadcast_restart_ns or {}).get(precision))

    def pixel_floor_s(self, precision: str, op_class: str) -> float:
        """The least seconds per output position of an `op_class` convolution at `precision` (0 where not measured)."""
        return _ns_to_s((self.pixel_floor_ns or {}).get(precision, {}).get(op_class))

    def scale_run_s(self, precision: str) -> float:
        """Seconds per run of a per-axis Quantize/DequantizeLinear at `precision` (0 where not measured)."""
        return _ns_to_s((self.scale_run_ns or {}).get(precision))

    def input_s(self, precision: str) -> float:
        """Seconds per byte of a call's inputs at `precision` (0 where not measured)."""
        return _ns_to_s((self.input_ns_per_byte or {}).get(precision))

    def call_us(self, precision: str | None) -> float:
        f = (self.precision_overheads or {}).get(precision, {}).get("inference_overhead_us") or self.inference_overhead_us
        return f.value if f else 0.0


@dataclass(frozen=True)
class CacheBandwidth:
    """Achieved bandwidth by working set: bytes (B, increasing) -> b_s (B/s)."""
    bytes: tuple
    b_s: tuple
    precisions: tuple
    provenance: str
    source: str

    def at(self, working_set: float) -> float:
        """B/s for a node moving `working_set` bytes: log-log interpolation, clamped."""
        x = math.log(min(max(working_set, self.bytes[0]), self.bytes[-1]))
        xs = [math.log(b) for b in self.bytes]
        k = max(1, min(bisect.bisect_left(xs, x), len(xs) - 1))
        t = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
        return math.exp((1 - t) * math.log(self.b_s[k - 1]) + t * math.log(self.b_s[k]))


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
    latency_error_band: Band | None = None
    power_error_band: Band | None = None
    power_reference: dict | None = None
    cache_bandwidth: CacheBandwidth | None = None

    def bandwidth_b_s(self, working_set: float, precision: str = "fp32") -> float:
        """B/s a node moving `working_set` bytes charged at `precision` gets: cache_bandwidth's
        where the profile has one for that precision, else memory_bandwidth_gb_s."""
        if self.cache_bandwidth is not None and precision in self.cache_bandwidth.precisions:
            return self.cache_bandwidth.at(working_set)
        return self.fact("memory_bandwidth_gb_s") * 1e9

    def band(self, unit: str | None = None) -> Band:
        """The latency band of `unit` (its own, else the profile's, else DEFAULT_BAND)."""
        u = self.units.get(unit) if unit else None
        return (u.latency_error_band if u is not None and u.latency_error_band else None) or \
            self.latency_error_band or DEFAULT_BAND

    def power_band(self) -> Band:
        return self.power_error_band or DEFAULT_BAND

    def fact(self, key: str) -> float:
        return self.facts[key].value

    def runtimes(self) -> dict[str, list[str]]:
        """unit name -> the runtimes it has numbers for (its own first)."""
        return {n: ([u.runtime] if u.runtime else []) + sorted(u.runtimes or {}) for n, u in self.units.items()}

    def for_runtime(self, runtime: str | None) -> "DeviceProfile":
        """The profile as deployed with `runtime`: each unit with numbers for it takes them
        (the others keep their own). None: the profile as it is."""
        if runtime is None:
            return self
        known = self.runtimes()
        if not any(runtime in r for r in known.values()):
            have = "; ".join(f"{n}: {', '.join(r) or 'unnamed'}" for n, r in known.items())
            raise ProfileError(f"{self.name}: no numbers for runtime '{runtime}' (units have {have})")
        units = {n: u if u.runtime == runtime or runtime not in (u.runtimes or {}) else u.runtimes[runtime]
                 for n, u in self.units.items()}
        return dataclasses.replace(self, units=units)

    @property
    def cpu_unit(self) -> ComputeUnit:
        """Where nodes an accelerator does not run go (the first unit named cpu...)."""
        for name, u in self.units.items():
            if name.startswith("cpu"):
                return u
        raise ProfileError(f"{self.name}: a unit lists its operators but the profile has no cpu unit for the rest")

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


def _precision_facts(d, key, where, **fact_kw) -> dict:
    """An optional {precision: fact} under `key`; fact_kw as parse_fact's (default: shares, at
    most 10)."""
    out = {}
    for p, f in (d.get(key) or {}).items():
        if p not in PRECISIONS:
            raise ProfileError(f"{where}.{key}.{p}: unknown precision")
        out[p] = parse_fact(f, f"{where}.{key}.{p}", **(fact_kw or {"at_most": 10.0}))
    return out


def _precision_tables(d, key, where, names, what, **fact_kw) -> dict:
    """An optional {precision: {name: fact}} under `key`, each name one of `names` (`what`
    in the message of a bad one); fact_kw as parse_fact's."""
    out = {}
    for p, table in (d.get(key) or {}).items():
        if p not in PRECISIONS:
            raise ProfileError(f"{where}.{key}.{p}: unknown precision")
        if not isinstance(table, dict):
            raise ProfileError(f"{where}.{key}.{p}: expected a mapping {what} -> fact")
        for n, f in table.items():
            if n not in names:
                raise ProfileError(f"{where}.{key}.{p}.{n}: unknown {what}")
            out.setdefault(p, {})[n] = parse_fact(f, f"{where}.{key}.{p}.{n}", **fact_kw)
    return out


def _parse_unit(name, d, where) -> ComputeUnit:
    unit = _parse_unit_numbers(name, d, where)
    rt = d.get("runtime")
    if rt is not None and not isinstance(rt, str):
        raise ProfileError(f"{where}.runtime: expected a runtime name")
    others = d.get("runtimes") or {}
    if not isinstance(others, dict):
        raise ProfileError(f"{where}.runtimes: expected a mapping runtime name -> unit fields")
    base = {k: v for k, v in d.items() if k not in ("runtime", "runtimes", "operators")}
    runtimes = {}
    for r, fields in others.items():
        if not isinstance(fields, dict):
            raise ProfileError(f"{where}.runtimes.{r}: expected a mapping of unit fields")
        if r == rt:
            raise ProfileError(f"{where}.runtimes.{r}: the unit's own runtime; its numbers are the unit's")
        other = _parse_unit_numbers(name, {**base, **fields}, f"{where}.runtimes.{r}")
        # a runtime's operators are its own: another runtime's list says nothing of it
        runtimes[r] = dataclasses.replace(other, runtime=r, runtimes={},
                                          **_operators(fields.get("operators"), f"{where}.runtimes.{r}.operators"))
    return dataclasses.replace(unit, runtime=rt, runtimes=runtimes, **_operators(d.get("operators"), f"{where}.operators"))


OPERATOR_DIR = Path(__file__).parent / "operators"


def _operators(ops, where) -> dict:
    """A unit's `operators`: inline {source, ops}, or the name of a list in OPERATOR_DIR."""
    if ops is None:
        return {}
    if isinstance(ops, str):
        path = OPERATOR_DIR / f"{ops}.yaml"
        if not path.is_file():
            known = ", ".join(sorted(f.stem for f in OPERATOR_DIR.glob("*.yaml")))
            raise ProfileError(f"{where}: no operator list '{ops}' (known: {known})")
        ops, where = yaml.safe_load(path.read_text()), str(path)
    if not isinstance(ops, dict) or not isinstance(ops.get("source"), str) or not ops["source"].strip() \
            or not isinstance(ops.get("ops"), list) or not all(isinstance(o, str) for o in ops["ops"]):
        raise ProfileError(f"{where}: expected {{source: text, ops: [OpType, ...]}}")
    return {"operators": frozenset(ops["ops"]), "operators_source": ops["source"].strip()}


def _parse_unit_numbers(name, d, where) -> ComputeUnit:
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
    over = _precision_tables(d, "precision_efficiency", where, OP_CLASSES, "op class", at_most=10.0)
    dispatch = parse_fact(_need(d, "dispatch_overhead_us", where), f"{where}.dispatch_overhead_us", positive=False)
    inf = d.get("inference_overhead_us")
    inference = parse_fact(inf, f"{where}.inference_overhead_us", positive=False) if inf is not None else None
    povers = _precision_tables(d, "precision_overheads", where, ("dispatch_overhead_us", "inference_overhead_us"),
                               "field", positive=False)
    band = parse_band(d.get("latency_error_band"), f"{where}.latency_error_band")
    fit = d.get("fit")
    if fit is not None and not isinstance(fit, dict):
        raise ProfileError(f"{where}.fit: expected a mapping")
    memeff = _precision_facts(d, "memory_efficiency", where)
    wmemeff = _precision_facts(d, "weight_memory_efficiency", where)
    mclass = _precision_tables(d, "memory_class_efficiency", where, OP_CLASSES, "op class", at_most=10.0)
    restart = _precision_facts(d, "broadcast_restart_ns", where, positive=False)
    cdispatch = _precision_tables(d, "class_dispatch_us", where, OP_CLASSES, "op class", positive=False)
    scale_run = _precision_facts(d, "scale_run_ns", where, positive=False)
    pixel = _precision_tables(d, "pixel_floor_ns", where, OP_CLASSES, "op class", positive=False)
    schedule = _choice(d, "schedule", where, SCHEDULES) or "sequential"
    fusion = _fusions(d, where)
    call = _choice(d, "call", where, CALLS) or "per_precision"
    return ComputeUnit(name, peak, eff, over, dispatch, inference, povers, memeff, wmemeff, band, fit, schedule,
                       mclass, restart, cdispatch, scale_run, pixel,
                       input_ns_per_byte=_precision_facts(d, "input_ns_per_byte", where, positive=False),
                       fusion=fusion, call=call)


def _record(d, key, where) -> dict | None:
    """An optional {value, provenance, source} record."""
    rec = d.get(key)
    if rec is None:
        return None
    if not isinstance(rec, dict) or not {"value", "provenance", "source"} <= set(rec):
        raise ProfileError(f"{where}.{key}: expected {{value, provenance, source}}")
    if rec["provenance"] not in PROVENANCES:
        raise ProfileError(f"{where}.{key}.provenance: '{rec['provenance']}' is not one of {', '.join(PROVENANCES)}")
    return rec


def _choice(d, key, where, choices) -> str | None:
    """An optional record whose value is one of `choices`."""
    rec = _record(d, key, where)
    if rec is not None and rec["value"] not in choices:
        raise ProfileError(f"{where}.{key}.value: '{rec['value']}' is not one of {', '.join(choices)}")
    return rec and rec["value"]


def _fusions(d, where) -> tuple:
    """A unit's optional `fusion` record: its value a list of costs.FUSIONS names."""
    rec = _record(d, "fusion", where)
    if rec is None:
        return ()
    if not isinstance(rec["value"], list):
        raise ProfileError(f"{where}.fusion.value: expected a list of {', '.join(FUSIONS)}, got {rec['value']!r}")
    for k, name in enumerate(rec["value"]):
        if name not in FUSIONS:
            raise ProfileError(f"{where}.fusion.value[{k}]: '{name}' is not one of {', '.join(FUSIONS)}")
    return tuple(rec["value"])


def parse_band(d, where: str) -> Band | None:
    """An optional {low, high} band of facts with low <= 1 <= high."""
    if d is None:
        return None
    low = parse_fact(_need(d, "low", where), f"{where}.low")
    high = parse_fact(_need(d, "high", where), f"{where}.high")
    if not low.value <= 1.0 <= high.value:
        raise ProfileError(f"{where}: expected low <= 1 <= high, got {low.value:g} and {high.value:g}")
    return Band(low, high)


def parse_cache_bandwidth(d, where: str) -> CacheBandwidth | None:
    if d is None:
        return None
    if not isinstance(d, dict):
        raise ProfileError(f"{where}: expected {{provenance, source, precisions, points}}")
    for k in ("provenance", "source", "precisions", "points"):
        _need(d, k, where)
    precs = d["precisions"]
    if not isinstance(precs, list) or not precs or any(p not in PRECISIONS for p in precs):
        raise ProfileError(f"{where}.precisions: expected a list of {', '.join(PRECISIONS)}, got {precs!r}")
    if d["provenance"] not in PROVENANCES:
        raise ProfileError(f"{where}.provenance: '{d['provenance']}' is not one of {', '.join(PROVENANCES)}")
    pts = d["points"]
    if not isinstance(pts, list) or len(pts) < 2:
        raise ProfileError(f"{where}.points: expected at least two {{bytes, gb_s}} points")
    xs, ys = [], []
    for i, pt in enumerate(pts):
        for k in ("bytes", "gb_s"):
            v = _need(pt, k, f"{where}.points[{i}]")
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
                raise ProfileError(f"{where}.points[{i}].{k}: expected a positive number, got {v!r}")
        if xs and pt["bytes"] <= xs[-1]:
            raise ProfileError(f"{where}.points[{i}].bytes: must increase, got {pt['bytes']!r} after {xs[-1]!r}")
        xs.append(float(pt["bytes"]))
        ys.append(float(pt["gb_s"]) * 1e9)
    return CacheBandwidth(tuple(xs), tuple(ys), tuple(precs), d["provenance"], str(d["source"]))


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
        try:
            unit_kind(name)
        except BundleError as err:
            raise ProfileError(f"{path}: compute_units.{name}: {err}") from None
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
    pref = data.get("power_reference")
    if pref is not None and not isinstance(pref, dict):
        raise ProfileError(f"{path}: power_reference: expected a mapping")
    return DeviceProfile(data["name"], data["display_name"], data["kind"], facts, units, dict(defaults),
                         scaling.strip(), e_op, e_byte, str(path),
                         parse_band(data.get("latency_error_band"), f"{path}: latency_error_band"),
                         parse_band(data.get("power_error_band"), f"{path}: power_error_band"), pref,
                         parse_cache_bandwidth(data.get("cache_bandwidth"), f"{path}: cache_bandwidth"))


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
