"""Fit a profile's compute unit to measured latencies: per-op-class efficiencies, per-node
dispatch and per-call overhead, robustly in log space, judged on held-out whole models.
(Over 600 lines as one concern: the fit, its held-out judgement and its report.)

The profiler's model of one graph call on a unit (profiler.py) is linear in its unknowns:

    t = sum_k a_k X_k + d N + o + F

X_k = sum over runtime nodes of key k = (precision, op class) of max(FLOPs / peak, bytes /
bandwidth) (the roofline time at efficiency 1, s), a_k = 1 / efficiency_k, N the dispatched
(non-fused) nodes, d the dispatch overhead per node, o the per-call overhead, F the time
the fit does not scale: broadcast restarts, per-axis scale runs, and the dispatch of the op
classes the unit measured apart (class_dispatch_us), at the unit's measured costs. A node
whose floor (profiler.floor_s, measured apart) is longer than its scaled roofline time
takes its floor, which no unknown scales either: t is linear in the unknowns piecewise. The fit
minimises sum_i huber(log t_i - log y_i) over the training measurements y_i plus a weak
pull of every log-parameter towards the profile's prior value (so that a parameter the
data cannot see stays where it was), by iteratively reweighted Gauss-Newton on the log
parameters (which keeps them positive). A parameter whose terms carry under 2 % of the
predicted time of every training model is not identified: it keeps its prior value and
its provenance.

Held-out models: whole models (every precision and runtime of a model together) are split
off before the fit, by a seeded hash of the model name or by name, and never enter it;
their prediction errors give the profile's error band.
"""
from __future__ import annotations

import copy
import hashlib
import math
import statistics
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from .costs import OP_CLASSES, PRECISIONS, GraphCost, as_precision, critical_path, graph_cost
from .measured import Measurement
from .profiler import as_unit_runs, call_key, floor_s, measured_apart_s, pays_unit_dispatch, unit_precision
from .schema import PROFILE_DIR, SCHEDULES, DeviceProfile, parse_profile

PATH_ROUNDS = 4          # refits at most, until the critical paths of a critical_path schedule stay put
MIN_SHARE = 0.02         # a parameter whose terms stay under this share of every prediction is not fitted
HUBER = 0.10             # log-residual where the loss turns linear (~10 %)
PRIOR_WEIGHT = 1e-4      # pull of each log-parameter towards its prior (per training row)
PRIOR_WEIGHTS = (1e-5, 1e-4, 1e-3, 1e-2)  # candidates of --tune (inner leave-one-model-out)
MEMORY_PRIOR = 0.3       # prior 1 / memory efficiency (start compute-bound: the peak estimates are guesses)
TIE_WEIGHT = 1.0         # pull of an efficiency towards (base precision's, same class) x the precisions' ratio
DEFAULT_CALL_US = 100.0  # prior per-call overhead where a unit has none
DEFAULT_INPUT_NS = 0.01  # prior ns per input byte where a unit has none: ~free unless the data says not
BAND_FLOOR = 0.10        # a band is at least +-10 % (run-to-run and release-to-release spread)
NOISE_FLOOR = 0.05       # least sd of a measurement's log latency in the intervals (two AI Hub releases' figures
                         # of one model differ by up to ~12 %)


class FitError(ValueError):
    """Measurements that cannot be fitted (none for the device, no graph for a model, ...)."""


@dataclass
class Sample:
    """One measurement and its graph's nodes as the profiler sees them on the unit: per
    runtime node its roofline compute and memory times at efficiency 1 (s) and the keys of
    the unknowns that scale them, its dispatch key (None when fused or measured apart), the
    call key, the time no unknown scales (profiler.measured_apart_s), and its floor
    (profiler.floor_s)."""
    m: Measurement
    y_s: float
    compute: np.ndarray
    memory: np.ndarray          # activation bytes / bandwidth
    weights: np.ndarray         # weight bytes / bandwidth
    eff_keys: list
    mem_keys: list
    dispatch_keys: list
    precision: str              # the call's (the unit's precision of the graph's main one)
    call_key: tuple             # profiler.call_key of the unit and precision
    after: list = field(default_factory=list)   # per node, the indices of the nodes it reads from
    fixed: np.ndarray | None = None             # per node, s the fit does not scale (measured apart)
    floor: np.ndarray | None = None             # per node, the least s of its work (profiler.floor_s)
    inputs: float = 0.0                         # the call's converted input bytes x 1e-9 (s per ns/B)

    @property
    def input_key(self) -> tuple:
        return ("input", self.precision)


def sample(m: Measurement, cost: GraphCost, unit, bandwidth_b_s, memory_classes=()) -> Sample:
    """bandwidth_b_s: B/s of a node by its working set and traffic precision
    (DeviceProfile.bandwidth_b_s). memory_classes: the precisions whose activation traffic
    gets a memory efficiency per op class (with those the unit has already)."""
    cost = as_unit_runs(cost, unit)
    split = set(memory_classes) | set(unit.memory_class_efficiency or {})
    comp, mem, wts, ek, mk, dk, after, fixed, floor = [], [], [], [], [], [], [], [], []
    runtime_index = {}
    for i, n in enumerate(cost.nodes):
        if not n.runtime:
            continue
        runtime_index[i] = len(comp)
        after.append(tuple(runtime_index[j] for j in n.after if j in runtime_index))
        p = unit_precision(unit, n.precision)
        comp.append(n.flops / unit.peak_ops_per_s[p].value)
        w = n.weight_bytes if n.bytes else 0
        pt = unit_precision(unit, n.traffic)
        bw = bandwidth_b_s(n.bytes, pt)
        mem.append((n.bytes - w) / bw)
        wts.append(w / bw)
        ek.append((p, n.op_class))
        mk.append(("memory", pt, n.op_class) if pt in split else ("memory", pt))
        dk.append(("dispatch", p) if pays_unit_dispatch(n, unit, p) else None)
        fixed.append(measured_apart_s(n, unit, p))
        floor.append(floor_s(n, unit, p))
    prec = unit_precision(unit, cost.precision)
    return Sample(m, m.latency_ms * 1e-3, np.array(comp), np.array(mem), np.array(wts), ek, mk, dk,
                  prec, call_key(unit, prec), after, np.array(fixed), np.array(floor),
                  # a unit whose profile has an input term (an accelerator the inputs are handed to) fits it
                  cost.converted_input_bytes * 1e-9 if unit.input_ns_per_byte else 0.0)


def node_parts(values: dict, c, mm, ww, ek, mk, dk, fx=0.0, fl=0.0) -> list:
    """[(key, s)] of one node's predicted time, as profiler.node_time_s adds it up: compute
    (c x a_class) or activation plus weight traffic (mm x b_memory + ww x b_weights; x a_class
    where the unit has no memory efficiency for that precision), or its floor fl (key
    "fixed"), whichever is longest, plus its dispatch (dk None: fused, none), plus its fixed
    time fx (key "fixed")."""
    tc = values[ek] * c
    ka = mk if mk in values else ek
    kw = ("weights", mk[1]) if ("weights", mk[1]) in values else ka
    ta, tw = values[ka] * mm, values[kw] * ww
    if fl > max(tc, ta + tw):
        parts = [("fixed", fl)]
    else:
        parts = [(ek, tc)] if tc >= ta + tw else [(ka, ta), (kw, tw)]
    return parts + ([(dk, values[dk])] if dk is not None else []) + ([("fixed", fx)] if fx else [])


def node_times(values: dict, s: Sample) -> np.ndarray:
    """(N,) s: each node's predicted time, the call left out."""
    return np.array([sum(t for _, t in node_parts(values, *n))
                     for n in zip(s.compute, s.memory, s.weights, s.eff_keys, s.mem_keys, s.dispatch_keys, s.fixed,
                                  s.floor)])


def waits_for(values: dict, s: Sample, schedule: str) -> np.ndarray:
    """(N,) bool: the nodes of `s` a call waits for under `schedule`: all of them
    (sequential), or those of its longest chain with node times from `values` (critical_path)."""
    if schedule == "sequential":
        return np.ones(len(s.compute), dtype=bool)
    return critical_path(s.after, node_times(values, s))


def keep_nodes(s: Sample, keep: np.ndarray) -> Sample:
    """`s` with only the nodes where `keep` (a waits_for mask) is set, for predicting and
    fitting (it keeps no `after`: take chains of the full sample)."""
    if keep.all():
        return s
    pick = np.flatnonzero(keep)
    return Sample(s.m, s.y_s, s.compute[keep], s.memory[keep], s.weights[keep], [s.eff_keys[i] for i in pick],
                  [s.mem_keys[i] for i in pick], [s.dispatch_keys[i] for i in pick], s.precision, s.call_key, fixed=s.fixed[keep],
                  floor=s.floor[keep], inputs=s.inputs)


def predict_terms(values: dict, s: Sample) -> dict:
    """key -> its part of the predicted time (s) of one call: node_parts of every node, + the
    call."""
    parts = {}
    for n in zip(s.compute, s.memory, s.weights, s.eff_keys, s.mem_keys, s.dispatch_keys, s.fixed, s.floor):
        for k, t in node_parts(values, *n):
            parts[k] = parts.get(k, 0.0) + t
    parts[s.call_key] = parts.get(s.call_key, 0.0) + values[s.call_key]
    if s.inputs:
        parts[s.input_key] = parts.get(s.input_key, 0.0) + values[s.input_key] * s.inputs
    return parts


def used_keys(s: Sample) -> set:
    return (set(s.eff_keys) | set(s.mem_keys) | {("weights", k[1]) for k, w in zip(s.mem_keys, s.weights) if w > 0}
            | {k for k in s.dispatch_keys if k is not None} | {s.call_key} | ({s.input_key} if s.inputs else set()))


def kind(key) -> str:
    """'eff' for an efficiency (precision, class), else 'memory', 'weights', 'dispatch',
    'call', 'input' (ns per byte of the call's inputs) or 'ratio' (the tie between
    two precisions' efficiencies, in no prediction)."""
    return "eff" if key[0] in PRECISIONS else key[0]


def key_name(key) -> str:
    return f"{key[0]}/{key[1]}" if kind(key) == "eff" else " ".join([key[0], "/".join(key[1:])]).rstrip()


# --- graphs for measurements -----------------------------------------------------------------
_COST_CACHE: dict = {}


def measurement_cost(m: Measurement) -> GraphCost:
    """The graph a measurement ran, costed at its precision: the row's ONNX file, else the
    zoo model of its name (input size from the `input` column)."""
    from . import zoo

    key = (m.model, m.onnx, m.input, m.file if m.onnx else "", m.precision)
    if key in _COST_CACHE:
        return _COST_CACHE[key]
    bindings, size = {}, None
    for part in filter(None, (s.strip() for s in m.input.split(","))):
        if "=" in part:
            k, v = part.split("=", 1)
            bindings[k.strip()] = int(v)
        else:
            size = int(part)
    if m.onnx:
        path = Path(m.onnx)
        if not path.is_absolute() and m.file:
            path = Path(m.file).parent / path
        if not path.exists():
            raise FitError(f"{m.file}:{m.row}: onnx: no such file {path}")
        base = graph_cost(path, m.model, bindings=bindings)
    elif m.model in zoo.MODELS:
        base_key = (m.model, size)
        if base_key not in _COST_CACHE:
            _COST_CACHE[base_key] = graph_cost(zoo.build(m.model, input_size=size), m.model)
        base = _COST_CACHE[base_key]
    else:
        raise FitError(f"{m.file}:{m.row}: model '{m.model}': not a zoo model and no onnx path given")
    cost = as_precision(base, m.precision) if base.precision == "fp32" else base
    _COST_CACHE[key] = cost
    return cost


def has_graph(m: Measurement) -> bool:
    from . import zoo

    return bool(m.onnx) or m.model in zoo.MODELS


# --- held-out split --------------------------------------------------------------------------
def split_models(models, fraction: float = 0.3, seed: int = 0, holdout=None) -> tuple[list, list]:
    """(train, held-out) model names. holdout: names to hold out (overrides fraction); else
    the first ceil(fraction x n) models in the order of sha256(f'{seed}:{name}')."""
    models = sorted(set(models))
    if holdout:
        held = [m for m in models if m in set(holdout)]
        missing = set(holdout) - set(models)
        if missing:
            raise FitError(f"--holdout: no measurements of {', '.join(sorted(missing))}")
    else:
        order = sorted(models, key=lambda m: hashlib.sha256(f"{seed}:{m}".encode()).hexdigest())
        held = sorted(order[:max(1, math.ceil(fraction * len(models)))]) if fraction > 0 and len(models) > 2 else []
    train = [m for m in models if m not in held]
    if not train:
        raise FitError("no model left to fit: hold out fewer")
    return train, held


# --- the fit ------------------------------------------------------------------------------------
@dataclass
class UnitFit:
    unit: str
    keys: list                  # (precision, class) of the efficiencies, ("dispatch"|"call", precision)
    values: dict                # key -> fitted value (a_k = 1/eff, dispatch s per node, call s)
    fitted: dict                # key -> True if identified by the data, False if kept at the prior
    share: dict                 # key -> largest share of a training prediction its terms carry
    train: list                 # model names
    held_out: list              # model names
    rows_train: list = field(default_factory=list)   # dicts: model, precision, predicted_ms, measured_ms, ratio
    rows_held: list = field(default_factory=list)
    iterations: int = 0
    derived: dict = field(default_factory=dict)      # key -> how a value no training row saw was set
    prior_weight: float = PRIOR_WEIGHT
    base: str = "fp32"                              # the precision of the unit's base efficiency table
    schedule: str = "sequential"                    # how a call adds up its nodes (schema.SCHEDULES)
    tuning: dict = field(default_factory=dict)       # "schedule prior-weight" -> inner leave-one-model-out score
    schedule_scores: dict = field(default_factory=dict)  # schedule tried -> its best inner score
    covariance: tuple = ((), None)                  # (keys, matrix) of the fitted log values (robust_log_fit)
    prior: dict = field(default_factory=dict)        # key -> the value the fit pulled it towards (prior_values)

    def x95(self, key) -> float | None:
        """The 95 % interval of a fitted value as a factor (value / f to value x f)."""
        keys, cov = self.covariance
        if key not in keys or not self.fitted.get(key):
            return None
        i = keys.index(key)
        return math.exp(1.96 * math.sqrt(max(cov[i, i], 0.0)))

    def uncertainty_record(self) -> dict:
        """The fitted log values' spread for the profile: per term its 95 % factor, and the
        correlations (a prediction's interval needs them: two terms the data trade against
        each other are each loose while their sum is tight)."""
        keys, cov = self.covariance
        pick = [i for i, k in enumerate(keys) if kind(k) != "ratio" and self.fitted.get(k)]
        if not pick:
            return {}
        c = cov[np.ix_(pick, pick)]
        sd = np.sqrt(np.maximum(np.diag(c), 0.0))
        corr = c / np.maximum(np.outer(sd, sd), 1e-300)
        return {"terms": [key_name(keys[i]) for i in pick], "sd_log": [_sig(v, 3) for v in sd],
                "x95": [_sig(math.exp(1.96 * v), 3) for v in sd],
                "correlation": [[round(float(v), 3) for v in row] for row in corr]}

    def predict_s(self, s: Sample) -> float:
        return sum(predict_terms(self.values, s).values())

    def efficiency(self, key) -> float:
        return 1.0 / self.values[key]


def derive(fit: UnitFit, key, prior: float) -> tuple[float, str]:
    """A value for a key no training measurement exercised: an efficiency another precision
    fitted for the same class, scaled by the median ratio of the two precisions over the
    classes both fitted; else the prior."""
    if kind(key) == "eff":
        p, c = key
        for q in PRECISIONS:
            if q == p or not fit.fitted.get((q, c)):
                continue
            common = [c2 for c2 in OP_CLASSES if fit.fitted.get((p, c2)) and fit.fitted.get((q, c2))]
            if common:
                r = statistics.median(fit.values[(p, c2)] / fit.values[(q, c2)] for c2 in common)
                return fit.values[(q, c)] * r, (f"{q}/{c} x the median {p}/{q} ratio of {', '.join(common)} "
                                                 f"({p} {c} not identified by the measurements)")
    return prior, "the prior (no measurement exercised it)"


# A fit records the priors it started from (`fit.priors` of the unit, in the profile's own
# units: efficiencies, us, ns per byte) and the next fit starts from those, not from the
# values the last fit wrote: refitting the same rows gives the same profile, and data seen
# once are not counted again as a prior.
def _to_record(k, v: float, back: bool = False) -> float:
    """A value in the fit's units (1 / efficiency, s) -> the profile's (efficiency, us, ns/B):
    what `apply_fit` writes and `fit.priors` records; `back`: the other way."""
    if kind(k) in ("eff", "memory", "weights"):
        return 1.0 / v
    scale = 1e6 if kind(k) in ("dispatch", "call") else 1.0
    return v / scale if back else v * scale


def prior_values(unit, keys) -> dict:
    """key -> the value a fit pulls it towards: the prior the unit's last fit recorded
    (`fit.priors`), else the unit's current number."""
    recorded = (unit.fit or {}).get("priors") or {}
    v = {}
    for k in keys:
        r = recorded.get(key_name(k))
        if kind(k) != "ratio" and isinstance(r, (int, float)) and not isinstance(r, bool) and r > 0:
            v[k] = _to_record(k, float(r), back=True)
        elif kind(k) == "dispatch":
            v[k] = max(unit.dispatch_us(k[1]), 0.01) * 1e-6
        elif kind(k) == "call":  # ("call",): one for every precision, the unit's own
            v[k] = max(unit.call_us(k[1] if len(k) > 1 else None) or DEFAULT_CALL_US, 1.0) * 1e-6
        elif kind(k) == "input":
            v[k] = max(unit.input_s(k[1]) * 1e9, DEFAULT_INPUT_NS)
        elif kind(k) == "ratio":
            v[k] = 1.0
        elif kind(k) == "memory":  # ("memory", precision[, class])
            e = unit.memory_eff(k[2], k[1]) if len(k) == 3 else (unit.memory_efficiency or {}).get(k[1])
            v[k] = 1.0 / e.value if e else MEMORY_PRIOR
        elif kind(k) == "weights":
            e = (unit.weight_memory_efficiency or {}).get(k[1]) or (unit.memory_efficiency or {}).get(k[1])
            v[k] = 1.0 / e.value if e else 1.0
        else:
            p, c = k
            v[k] = 1.0 / unit.eff(c, p)
    return v


def robust_log_fit(samples: list[Sample], keys: list, prior: dict, free: set, iterations: int = 200,
                   huber: float = HUBER, prior_weight: float = PRIOR_WEIGHT, ties=(),
                   tie_weight: float = TIE_WEIGHT, start: dict | None = None) -> tuple[dict, int, float]:
    """Huber-IRLS Gauss-Newton (Levenberg-damped) on log parameters; `free` keys move, the
    others stay at their prior. ties: (a, b, r) key triples adding tie_weight/2 x (log a -
    log b - log r)^2: an efficiency of one precision pulled towards the same class's at the
    base precision times a shared ratio r (itself a parameter, in no prediction). Returns
    (values, iterations, final loss, covariance); `start`: initial values (default the prior).
    covariance: (free keys, matrix) of their log values, Gauss-Newton at the solution with
    the residual variance over the rows less the free parameters (at least NOISE_FLOOR^2)."""
    index = {k: i for i, k in enumerate(keys)}
    sid = np.concatenate([np.full(len(s.compute), i) for i, s in enumerate(samples)]).astype(int)
    C = np.concatenate([s.compute for s in samples])
    M = np.concatenate([s.memory for s in samples])
    W = np.concatenate([s.weights for s in samples])
    ei = np.array([index[k] for s in samples for k in s.eff_keys], dtype=int)
    mi = np.array([index.get(k, -1) for s in samples for k in s.mem_keys], dtype=int)
    wi = np.array([index.get(("weights", k[1]), index.get(k, -1)) for s in samples for k in s.mem_keys], dtype=int)
    dmask = np.array([k is not None for s in samples for k in s.dispatch_keys])
    di = np.array([index[k] for s in samples for k in s.dispatch_keys if k is not None], dtype=int)
    ci = np.array([index[s.call_key] for s in samples], dtype=int)
    IN = np.array([s.inputs for s in samples])
    ii = np.array([index.get(s.input_key, 0) for s in samples], dtype=int)
    fixed = np.bincount(sid, np.concatenate([s.fixed for s in samples]), len(samples))
    FL = np.concatenate([s.floor for s in samples])
    S, K = len(samples), len(keys)
    y = np.log(np.array([s.y_s for s in samples]))

    def predict(th):
        p = np.exp(th)
        tc = p[ei] * C
        ka, kw = np.where(mi >= 0, mi, ei), np.where(wi >= 0, wi, ei)
        ta, tw = p[ka] * M, p[kw] * W
        comp = tc >= ta + tw
        node = np.where(comp, tc, ta + tw)
        low = FL > node  # at its floor: no unknown scales it
        node = np.maximum(node, FL)
        t = np.bincount(sid, node, S) + np.bincount(sid[dmask], p[di], S) + p[ci] + p[ii] * IN + fixed
        J = np.zeros((S, K))
        c_, m_ = comp & ~low, ~comp & ~low
        np.add.at(J, (sid[c_], ei[c_]), tc[c_])
        np.add.at(J, (sid[m_], ka[m_]), ta[m_])
        np.add.at(J, (sid[m_], kw[m_]), tw[m_])
        np.add.at(J, (sid[dmask], di), p[di])
        np.add.at(J, (np.arange(S), ci), p[ci])
        np.add.at(J, (np.arange(S), ii), p[ii] * IN)
        return t, J / t[:, None]

    th0 = np.log(np.array([prior[k] for k in keys]))
    th = np.log(np.array([(start or prior)[k] for k in keys]))
    mask_fixed = np.array([k not in free for k in keys])
    th[mask_fixed] = th0[mask_fixed]
    mask = np.array([k in free for k in keys])
    # a call's fixed and per-input-byte times are not pulled towards their priors: only
    # graphs small enough for them to matter can tell them apart, and a pull towards the
    # last fit's value would let the many large graphs outvote those few (the data alone
    # keep or drop them, MIN_SHARE)
    pull = mask & np.array([kind(k) not in ("input", "call") for k in keys])
    lo, hi = np.log(0.1), np.log(1e6)   # efficiency at most 10 (the schema's bound), at least 1e-6
    V = np.zeros((len(ties), len(keys)))
    for row, (a, b, rk) in enumerate(ties):
        V[row, index[a]], V[row, index[b]], V[row, index[rk]] = 1.0, -1.0, -1.0

    def loss(th):
        t, _ = predict(th)
        r = np.log(t) - y
        hub = np.where(np.abs(r) <= huber, 0.5 * r ** 2, huber * (np.abs(r) - 0.5 * huber))
        return (hub.sum() + 0.5 * prior_weight * len(y) * np.sum(((th - th0) * pull) ** 2)
                + 0.5 * tie_weight * np.sum((V @ th) ** 2))

    lam, cur, it = 1e-2, loss(th), 0
    for it in range(1, iterations + 1):
        t, J = predict(th)                           # J: d log t / d theta
        r = np.log(t) - y
        w = np.where(np.abs(r) <= huber, 1.0, huber / np.maximum(np.abs(r), 1e-12))
        J[:, ~mask] = 0.0
        reg = prior_weight * len(y) * pull
        H = J.T @ (w[:, None] * J) + np.diag(reg) + tie_weight * (V.T @ V) * np.outer(mask, mask)
        g = J.T @ (w * r) + reg * (th - th0) + tie_weight * (V.T @ (V @ th)) * mask
        improved = False
        for _ in range(20):
            step = -np.linalg.solve(H + lam * np.diag(np.diag(H) + 1e-9), g)
            step[~mask] = 0.0
            cand = th + step
            eff_keys = np.array([kind(k) in ("eff", "memory", "weights") for k in keys])
            cand[eff_keys] = np.clip(cand[eff_keys], lo, hi)
            cand[~eff_keys] = np.clip(cand[~eff_keys], np.log(1e-9), np.log(10.0))
            new = loss(cand)
            if new < cur:
                th, lam, improved = cand, max(lam / 3, 1e-9), True
                break
            lam *= 4
        if not improved or abs(cur - new) < 1e-12 * max(1.0, cur):
            cur = min(cur, new)
            break
        cur = new
    t, J = predict(th)
    r = np.log(t) - y
    w = np.where(np.abs(r) <= huber, 1.0, huber / np.maximum(np.abs(r), 1e-12))
    J[:, ~mask] = 0.0
    reg = prior_weight * len(y) * pull
    H = J.T @ (w[:, None] * J) + np.diag(reg) + tie_weight * (V.T @ V) * np.outer(mask, mask)
    # the residual variance, but never under NOISE_FLOOR^2: with as many parameters as rows
    # the fit interpolates, and zero residuals say nothing about the figures' own spread
    dof = len(y) - int(mask.sum())
    sigma2 = max(float(np.sum(w * r ** 2)) / dof if dof > 0 else 0.0, NOISE_FLOOR ** 2)
    free_ix = np.flatnonzero(mask)
    cov = np.linalg.pinv(H[np.ix_(free_ix, free_ix)]) * sigma2
    return {k: float(v) for k, v in zip(keys, np.exp(th))}, it, float(cur), ([keys[i] for i in free_ix], cov)


def samples_for(measurements: list[Measurement], profile: DeviceProfile, unit_name: str,
                costs: dict | None = None, memory_classes=()) -> list[Sample]:
    """costs: model label -> GraphCost for measurements whose graph the caller has costed
    already (e.g. a bundle's, with its conformance feeds); the rest are costed here."""
    unit = profile.units[unit_name]
    return [sample(m, (costs or {}).get(m.model) or measurement_cost(m), unit, profile.bandwidth_b_s, memory_classes)
            for m in measurements]


def fit_unit(measurements: list[Measurement], profile: DeviceProfile, unit_name: str, *, fraction: float = 0.3,
             seed: int = 0, holdout=None, prior_weight: float = PRIOR_WEIGHT, schedule: str | None = None,
             tune: bool = False, schedules=SCHEDULES, costs: dict | None = None, memory_classes=(),
             log=lambda *_: None) -> UnitFit:
    """Fit one compute unit of `profile` to `measurements` (already filtered to that unit,
    modelled precisions, a graph each). schedule: how a call adds up its nodes (default: the
    unit's). tune: choose the prior weight among PRIOR_WEIGHTS and the schedule among
    `schedules` by leave-one-model-out over the training models only (the held-out ones stay
    unseen). costs, memory_classes: as samples_for."""
    if unit_name not in profile.units:
        raise FitError(f"{profile.name}: no compute unit '{unit_name}' (has {', '.join(profile.units)})")
    if not measurements:
        raise FitError(f"{profile.name}/{unit_name}: no measurements to fit")
    if tune:
        train_m, held_m = split_models([m.key for m in measurements], fraction, seed, holdout)
        inner = [m for m in measurements if m.key in set(train_m)]
        scores = {}
        for sch in schedules:
            for w in PRIOR_WEIGHTS:
                errs = []
                for model in train_m:
                    f = fit_unit(inner, profile, unit_name, holdout=[model], prior_weight=w, schedule=sch, costs=costs,
                                 memory_classes=memory_classes)
                    errs += [abs(math.log(r["ratio"])) for r in f.rows_held]
                scores[(sch, w)] = statistics.fmean(errs)
                log(f"  {sch}, prior weight {w:g}: inner leave-one-model-out mean |log error| {scores[(sch, w)]:.3f}")
        best_sch, best_w = min(scores, key=scores.get)
        fit = fit_unit(measurements, profile, unit_name, fraction=fraction, seed=seed, holdout=holdout,
                       prior_weight=best_w, schedule=best_sch, costs=costs, memory_classes=memory_classes)
        fit.tuning = {f"{sch} {w:g}": round(v, 4) for (sch, w), v in scores.items()}
        fit.schedule_scores = {sch: min(v for (s, _), v in scores.items() if s == sch) for sch in schedules}
        return fit
    unit = profile.units[unit_name]
    schedule = schedule or unit.schedule
    train_m, held_m = split_models([m.key for m in measurements], fraction, seed, holdout)
    full = samples_for(measurements, profile, unit_name, costs, memory_classes)
    values = prior_values(unit, sorted(set().union(*(used_keys(s) for s in full))))
    paths = None
    for _ in range(PATH_ROUNDS if schedule == "critical_path" else 1):
        # the chain a call waits for depends on the node times, which the fit moves: refit
        # until the chains stay put
        now = [waits_for(values, s, schedule) for s in full]
        if paths is not None and all(np.array_equal(a, b) for a, b in zip(now, paths)):
            break
        paths = now
        fit = _fit_samples([keep_nodes(s, k) for s, k in zip(full, now)], full, unit, train_m, held_m, prior_weight)
        values = fit.values
    fit.schedule = schedule
    for rows, names in ((fit.rows_train, train_m), (fit.rows_held, held_m)):
        for s in (keep_nodes(s, waits_for(fit.values, s, schedule)) for s in full if s.m.key in set(names)):
            pred = fit.predict_s(s) * 1e3
            rows.append({"model": s.m.model, "precision": s.m.precision, "runtime": s.m.runtime,
                         "predicted_ms": float(pred), "measured_ms": s.m.latency_ms,
                         "ratio": float(s.m.latency_ms / pred), "error_pct": float((pred / s.m.latency_ms - 1) * 100),
                         "source": s.m.source()})
    return fit


def _fit_samples(samples: list[Sample], full: list[Sample], unit, train_m, held_m, prior_weight) -> UnitFit:
    """The fit proper on the training models' samples (nodes a call waits for); `full`: every
    node of every sample, so that each key any node uses gets a value."""
    train = [s for s in samples if s.m.key in set(train_m)]
    keys = sorted(set().union(*(used_keys(s) for s in train)))
    precs = sorted({k[0] for k in keys if kind(k) == "eff"})
    counts = {p: sum(1 for s in train if s.precision == p) for p in precs}
    base = max(precs, key=lambda p: (counts[p], p)) if precs else None
    ties = [((p, c), (base, c), ("ratio", p)) for p in precs if p != base for c in OP_CLASSES
            if (p, c) in keys and (base, c) in keys]
    ratinput_keys = sorted({t[2] for t in ties})
    keys += ratinput_keys
    prior = prior_values(unit, keys)
    for rk in ratinput_keys:  # the median prior ratio
        prior[rk] = statistics.median(prior[a] / prior[b] for a, b, r in ties if r == rk)
    started_from = dict(prior)
    free = set(keys)
    derived = {}
    for _ in range(len(keys)):  # drop parameters the data cannot see, refit
        # three starts (the max() makes the loss non-convex, and a term too small to matter has
        # no gradient in log space): the prior, a compute-bound one (memory 10 x faster,
        # compute 4 x slower than the prior), and one where a call's time is its inputs rather
        # than its fixed overhead; the lower loss wins
        slow = {k: (v * 4 if kind(k) == "eff" else v / 10 if kind(k) in ("memory", "weights") else v)
                for k, v in prior.items()}
        boundary = {k: (1.0 if kind(k) == "input" else v / 10 if kind(k) == "call" else v) for k, v in prior.items()}
        starts = (prior, slow, boundary) if any(kind(k) == "input" for k in free) else (prior, slow)
        values, iters, _, covariance = min((robust_log_fit(train, keys, prior, free, ties=ties, start=st,
                                                       prior_weight=prior_weight) for st in starts), key=lambda r: r[2])
        fit = UnitFit(unit.name, keys, values, {k: k in free for k in keys}, {}, train_m, held_m, iterations=iters,
                      derived=derived, prior_weight=prior_weight, base=base)
        share = {}
        parts = [predict_terms(values, s) for s in train]
        for k in keys:
            share[k] = max(p.get(k, 0.0) / sum(p.values()) for p in parts)
        weak = {k for k in free if share[k] < MIN_SHARE and kind(k) != "ratio"
                and not any(t[0] == k for t in ties)}  # a tied efficiency is held by its tie
        if not weak:
            break
        free -= weak
        fit.fitted = {k: k in free for k in keys}
        for k in weak:  # not identified: the value another precision implies, else the prior
            if kind(k) in ("call", "input"):  # too small to matter anywhere: it stays as small as fitted
                prior[k] = values[k]
                fit.derived[k] = f"fitted, under {MIN_SHARE:.0%} of every prediction (not identified)"
            else:
                prior[k], fit.derived[k] = derive(fit, k, prior[k])
    fit.share = share
    fit.covariance = covariance
    fit.fitted = {k: k in free for k in keys}
    fit.derived = {k: v for k, v in fit.derived.items() if k not in free}
    needed = set().union(*(used_keys(s) for s in full)) | {(p, c) for p in {k[0] for k in keys if kind(k) == "eff"}
                                                           for c in OP_CLASSES}
    unseen = prior_values(unit, sorted(needed - set(keys)))
    for k, v in unseen.items():
        fit.values[k], fit.derived[k] = derive(fit, k, v)
    fit.prior = {**unseen, **started_from}
    return fit


def error_factor(row: dict) -> float:
    """How far a prediction row is off, as a factor >= 1 either way."""
    return max(row["ratio"], 1 / row["ratio"])


def error_summary(rows: list[dict]) -> dict:
    """Median and largest |error| (%, predicted against measured), worst factor, band of
    measured / predicted ratios (at least +-BAND_FLOOR)."""
    if not rows:
        return {"n": 0}
    errs = [abs(r["error_pct"]) for r in rows]
    factors = [error_factor(r) for r in rows]
    ratios = [r["ratio"] for r in rows]
    return {"n": len(rows), "median_abs_error_pct": float(statistics.median(errs)), "max_abs_error_pct": float(max(errs)),
            "worst_factor": float(max(factors)), "within_1_5x": int(sum(f <= 1.5 for f in factors)),
            "within_25pct": int(sum(e <= 25 for e in errs)),
            "band_low": float(min(min(ratios), 1 - BAND_FLOOR)), "band_high": float(max(max(ratios), 1 + BAND_FLOOR))}


# --- writing the profile ----------------------------------------------------------------------
def _fact(value, prov, src):
    return {"value": float(value), "provenance": prov, "source": src}


def _sig(v: float, digits: int = 4) -> float:
    return float(f"{v:.{digits}g}")


def _schedule_record(fit: UnitFit, src: str) -> dict:
    if len(fit.schedule_scores) > 1:
        how = ("chosen by leave-one-model-out over the training models (best mean |log error|: "
               + ", ".join(f"{sch} {v:.3f}" for sch, v in fit.schedule_scores.items()) + ")")
        return {"value": fit.schedule, "provenance": "measured", "source": f"{how}; {src}"}
    how = "the only schedule tried" if fit.schedule_scores else "set, not chosen by the fit"
    return {"value": fit.schedule, "provenance": "estimate", "source": f"{how}; {src}"}


def apply_fit(data: dict, fit: UnitFit, files: list[str], where: str, *,
              by: str = "`python -m device_profiles fit`", what: str = "published measurements") -> dict:
    """The profile mapping `data` with the unit's fitted numbers written in (provenance
    measured, each with its source), the held-out band and the fit's record."""
    unit = data["compute_units"][fit.unit]
    when = time.strftime("%Y-%m-%d", time.gmtime())
    held = error_summary(fit.rows_held)
    trained = error_summary(fit.rows_train)
    base = fit.base
    src = (f"fitted {when} by {by} to {len(fit.rows_train)} {what} of {len(fit.train)} models ({where}; "
           f"{', '.join(files)}); {len(fit.held_out)} held-out models never in the fit")
    def fact_for(k, value):
        share = fit.share.get(k)
        if fit.fitted.get(k) and share is not None and share >= MIN_SHARE:
            return _fact(value, "measured", f"{src}; share of a prediction up to {share:.0%}")
        if fit.fitted.get(k):  # free, but held by its tie to the base precision rather than by the data
            return _fact(value, "estimate", f"not identified by the measurements (share of a prediction up to "
                                            f"{share:.0%}): set by its tie to {base}/{k[1]} x the fitted {k[0]}/{base} "
                                            f"ratio; {src}")
        how = fit.derived.get(k, "the prior (not identified by the measurements)")
        return _fact(value, "estimate", f"{how}; as used by the fit {when} ({where})")

    for k in sorted(fit.values, key=str):  # every number the fit used, so the profile predicts what it predicted
        if kind(k) == "ratio":
            continue
        if kind(k) == "eff":
            p, c = k
            prior_only = fit.derived.get(k, "the prior").startswith("the prior")
            if p == base and not fit.fitted.get(k) and prior_only and c in unit["efficiency"]:
                continue  # the base table's own fact (a micro-benchmark's, say), unchanged
            f = fact_for(k, _sig(_to_record(k, fit.values[k])))
            if p == base:
                unit["efficiency"][c] = f
            else:
                unit.setdefault("precision_efficiency", {}).setdefault(p, {})[c] = f
        elif kind(k) == "memory" and len(k) == 3:  # ("memory", precision, class)
            table = unit.setdefault("memory_class_efficiency", {}).setdefault(k[1], {})
            table[k[2]] = fact_for(k, _sig(_to_record(k, fit.values[k])))
        elif kind(k) in ("memory", "weights"):
            name = "memory_efficiency" if kind(k) == "memory" else "weight_memory_efficiency"
            unit.setdefault(name, {})[k[1]] = fact_for(k, _sig(_to_record(k, fit.values[k])))
        elif kind(k) == "input":
            unit.setdefault("input_ns_per_byte", {})[k[1]] = fact_for(k, _sig(_to_record(k, fit.values[k])))
        elif k == ("call",):  # one for every precision
            unit["inference_overhead_us"] = fact_for(k, _sig(_to_record(k, fit.values[k])))
            overheads = unit.get("precision_overheads") or {}
            for p in list(overheads):
                overheads[p].pop("inference_overhead_us", None)
                if not overheads[p]:
                    del overheads[p]
            if "precision_overheads" in unit and not overheads:
                del unit["precision_overheads"]
        else:
            field_name = {"dispatch": "dispatch_overhead_us", "call": "inference_overhead_us"}[kind(k)]
            f = fact_for(k, _sig(_to_record(k, fit.values[k])))
            if k[1] == base:
                unit[field_name] = f
            else:
                unit.setdefault("precision_overheads", {}).setdefault(k[1], {})[field_name] = f
    if fit.tuning or (unit.get("schedule") or {}).get("value", "sequential") != fit.schedule:
        unit["schedule"] = _schedule_record(fit, src)  # else the record of the fit that chose it stays
    if held["n"]:
        band_src = (f"measured / predicted latency of the {held['n']} held-out measurements "
                    f"({', '.join(fit.held_out)}): median |error| {held['median_abs_error_pct']:.1f} %, worst "
                    f"x{held['worst_factor']:.2f}; at least +-{BAND_FLOOR:.0%}")
        unit["latency_error_band"] = {"low": _fact(_sig(held["band_low"], 3), "measured", band_src),
                                      "high": _fact(_sig(held["band_high"], 3), "measured", band_src)}
    unit["fit"] = {
        "date": when, "files": list(files), "selection": where, "method": "Huber IRLS Gauss-Newton on log latency, "
        f"schedule {fit.schedule}, huber {HUBER}, prior weight {fit.prior_weight:g}"
        + (f" (chosen by leave-one-model-out over the training models: {fit.tuning})" if fit.tuning else "")
        + f", tie weight {TIE_WEIGHT}; parameters under {MIN_SHARE:.0%} of every prediction kept at the prior",
        "train_models": list(fit.train), "held_out_models": list(fit.held_out),
        "not_identified": [key_name(k) for k in fit.keys if not fit.fitted[k]],
        # 95 % intervals of the fitted values (Gauss-Newton covariance at the solution), as
        # factors: `profile` says which terms of a prediction the measurements do not pin down
        "uncertainty": fit.uncertainty_record(),
        # where the next fit of this unit starts from (prior_values): the same rows refit the same
        "priors": {key_name(k): float(f"{_to_record(k, v):.12g}") for k, v in sorted(fit.prior.items(), key=str)
                   if kind(k) != "ratio"},
        "train_error": {k: (v if isinstance(v, int) else _sig(v, 4)) for k, v in trained.items()},
        "held_out_error": {k: (v if isinstance(v, int) else _sig(v, 4)) for k, v in held.items()},
        "held_out": [{"model": r["model"], "precision": r["precision"], "runtime": r["runtime"],
                      "predicted_ms": _sig(r["predicted_ms"], 4), "measured_ms": r["measured_ms"],
                      "error_pct": round(r["error_pct"], 1)} for r in fit.rows_held],
    }
    return data


def select(measurements: list[Measurement], device: str, unit: str | None = None, runtime: str | None = None,
           log=print) -> dict[str, list[Measurement]]:
    """unit -> the measurements of `device` to fit: rows of that profile (rows without a
    profile when none names it), modelled precisions, with a graph; one runtime per unit (the
    given one, else the one with the most rows)."""
    rows = [m for m in measurements if m.profile == device] or [m for m in measurements if not m.profile]
    if not rows:
        raise FitError(f"no measurements for profile '{device}' (the files name: "
                       f"{', '.join(sorted({m.profile for m in measurements if m.profile})) or 'none'})")
    skipped = [m for m in rows if not m.precision]
    nograph = sorted({m.model for m in rows if m.precision and not has_graph(m)})
    if nograph:
        log(f"no graph for {', '.join(nograph)}: left out (add an onnx column or a zoo model)")
    if skipped:
        log(f"{len(skipped)} rows at a precision the profiler does not model "
            f"({', '.join(sorted({m.published_precision or '?' for m in skipped}))}): left out")
    rows = [m for m in rows if m.precision and has_graph(m)]
    out = {}
    for u in sorted({m.unit for m in rows}):
        if unit and u != unit:
            continue
        ur = [m for m in rows if m.unit == u]
        rts = {}
        for m in ur:
            rts[m.runtime] = rts.get(m.runtime, 0) + 1
        rt = runtime if runtime else max(rts, key=lambda r: (rts[r], r == "qnn_dlc", r))
        chosen = [m for m in ur if m.runtime == rt]
        if chosen:
            out[u] = chosen
    if not out:
        raise FitError(f"no measurements of profile '{device}' left for unit {unit or 'any'} / runtime "
                       f"{runtime or 'any'}")
    return out


def fit_profile(device: str, measurements: list[Measurement], files: list[str], *, unit: str | None = None,
                runtime: str | None = None, fraction: float = 0.3, seed: int = 0, holdout=None,
                profile_path: str | Path | None = None, tune: bool = False,
                log=print) -> tuple[dict, dict[str, UnitFit]]:
    """(profile mapping with every fitted unit written in, unit -> UnitFit)."""
    path = Path(profile_path) if profile_path else PROFILE_DIR / f"{device}.yaml"
    if not path.exists():
        from .schema import ProfileError, profile_names
        raise ProfileError(f"no device profile '{device}' (known: {', '.join(profile_names())})")
    data = yaml.safe_load(path.read_text())
    profile = parse_profile(data, str(path))
    fits = {}
    for u, rows in select(measurements, device, unit, runtime, log).items():
        if u not in profile.units:
            log(f"{device}: {len(rows)} measurements for unit '{u}', which the profile lacks: left out")
            continue
        rt = rows[0].runtime
        unit_d = data["compute_units"][u]
        unit_d.setdefault("runtime", rt)  # the first fit names the runtime the unit's numbers describe
        own = unit_d["runtime"] == rt
        # another runtime on the same unit: fitted from its own numbers (else the unit's) and
        # written under runtimes.<rt>, the unit's own numbers untouched
        target = unit_d if own else copy.deepcopy({**{k: v for k, v in unit_d.items() if k not in ("runtime", "runtimes")},
                                                   **(unit_d.get("runtimes") or {}).get(rt, {})})
        prior = profile if own or rt not in (profile.units[u].runtimes or {}) else profile.for_runtime(rt)
        f = fit_unit(rows, prior, u, fraction=fraction, seed=seed, holdout=holdout, tune=tune, log=log)
        where = (f"{device}/{u}, runtime {rt}, precisions "
                 f"{', '.join(sorted({m.precision for m in rows}))}, devices {', '.join(sorted({m.device for m in rows}))}")
        apply_fit({"compute_units": {u: target}}, f, files, where)
        if not own:
            unit_d.setdefault("runtimes", {})[rt] = target
        fits[u] = f
    if not fits:
        raise FitError(f"{device}: nothing fitted")
    power = compare_power(measurements, device, parse_profile(data, str(path)))
    if power:
        apply_power(data, power, files)
    parse_profile(data, str(path))  # never write a profile that would not load
    return data, fits


def format_fit(device: str, fits: dict[str, UnitFit]) -> str:
    lines = []
    for u, f in fits.items():
        lines.append(f"{device}/{u} ({f.schedule}): {len(f.train)} models fitted, {len(f.held_out)} held out "
                     f"({', '.join(f.held_out) or 'none'})")
        for k in f.keys:
            name = key_name(k)
            val = (f"efficiency {f.efficiency(k):.3f}" if kind(k) in ("eff", "memory", "weights") else
                   f"x{f.values[k]:.3f} of base time" if kind(k) == "ratio" else
                   f"{f.values[k]:.3f} ns/B" if kind(k) == "input" else f"{f.values[k] * 1e6:.2f} us")
            x95 = f.x95(k)
            lines.append(f"    {name:<22}{val:<22}{'fitted' if f.fitted[k] else 'prior (not identified)':<24}"
                         f"share up to {f.share[k]:>4.0%}" + (f"   95 % x/{x95:.2f}" if x95 else ""))
        w = max([20] + [len(r["model"]) + 1 for r in f.rows_train + f.rows_held])
        lines.append(f"    {'model':<{w}}{'prec':<6}{'predicted ms':>13}{'measured ms':>13}{'error':>9}  split")
        for rows, tag in ((f.rows_train, "train"), (f.rows_held, "HELD-OUT")):
            for r in sorted(rows, key=lambda r: (r["model"], r["precision"])):
                lines.append(f"    {r['model']:<{w}}{r['precision']:<6}{r['predicted_ms']:>13.3f}{r['measured_ms']:>13.3f}"
                             f"{r['error_pct']:>+8.1f}%  {tag}")
        for rows, tag in ((f.rows_train, "train"), (f.rows_held, "held-out")):
            e = error_summary(rows)
            if e["n"]:
                lines.append(f"    {tag}: {e['n']} measurements, median |error| {e['median_abs_error_pct']:.1f} %, "
                             f"worst x{e['worst_factor']:.2f}, {e['within_1_5x']}/{e['n']} within 1.5x, "
                             f"{e['within_25pct']}/{e['n']} within 25 %; band x{e['band_low']:.2f}-x{e['band_high']:.2f}")
    return "\n".join(lines)


def cross_validate(measurements: list[Measurement], profile: DeviceProfile, unit_name: str,
                   prior_weight: float = PRIOR_WEIGHT, schedule: str | None = None, group=None) -> list[dict]:
    """Leave-one-group-out: for every group of models (default: each model alone; e.g.
    `zoo.family` leaves a whole architecture family out), fit on all the others and predict
    the group. Returns the prediction rows (as UnitFit.rows_held), each with its `group`."""
    group = group or (lambda model: model)
    groups: dict[str, list[str]] = {}
    for model in sorted({m.key for m in measurements}):
        groups.setdefault(group(model), []).append(model)
    rows = []
    for name, models in sorted(groups.items()):
        if len(models) == len({m.key for m in measurements}):
            raise FitError(f"leave-one-group-out: group '{name}' holds every model; nothing left to fit")
        f = fit_unit(measurements, profile, unit_name, holdout=models, prior_weight=prior_weight, schedule=schedule)
        rows += [{**r, "group": name} for r in f.rows_held]
    return rows


def format_groups(rows: list[dict]) -> str:
    """A table of cross_validate rows per group: measurements, median |error|, worst factor."""
    lines = ["| held-out family | models | measurements | median abs error | worst | within 1.5x |",
             "|---|---|---|---|---|---|"]
    for name in sorted({r["group"] for r in rows}):
        part = [r for r in rows if r["group"] == name]
        e = error_summary(part)
        models = ", ".join(sorted({r["model"] for r in part}))
        lines.append(f"| {name} | {models} | {e['n']} | {e['median_abs_error_pct']:.1f} % | x{e['worst_factor']:.2f} | "
                     f"{e['within_1_5x']}/{e['n']} |")
    off = sorted((r for r in rows if error_factor(r) > 1.5), key=lambda r: r["ratio"])
    lines += [f"outside 1.5x with its family out: {r['model']} {r['precision']} predicted {r['predicted_ms']:.3f} ms, "
              f"measured {r['measured_ms']:.3f} ms ({r['error_pct']:+.0f} %)" for r in off]
    return "\n".join(lines)


def compare_power(measurements: list[Measurement], device: str, profile: DeviceProfile) -> list[dict]:
    """Rows with a published energy per inference (energy_mj, or power_w x latency_ms)
    against the profile's energy estimate of the same graph on the same unit."""
    from .profiler import estimate_graph

    out = []
    for m in measurements:
        if m.profile != device or not m.precision or not has_graph(m) or m.unit not in profile.units:
            continue
        measured_mj = m.energy_mj or (m.power_w * m.latency_ms if m.power_w else None)
        if not measured_mj:
            continue
        e = estimate_graph(measurement_cost(m), profile, m.unit, m.precision)
        out.append({"model": m.model, "precision": m.precision, "unit": m.unit, "measured_mj": measured_mj,
                    "predicted_mj": e.energy_j * 1e3, "ratio": measured_mj / (e.energy_j * 1e3), "source": m.source()})
    return out


def apply_power(data: dict, rows: list[dict], files: list[str]) -> dict:
    """Record published energy figures against the estimate and the band they give."""
    ratios = [r["ratio"] for r in rows]
    src = (f"measured / predicted energy per inference of {len(rows)} published measurements "
           f"({', '.join(sorted({r['model'] for r in rows}))}; {', '.join(files)})")
    data["power_error_band"] = {"low": _fact(_sig(min(min(ratios), 1 - BAND_FLOOR), 3), "measured", src),
                                "high": _fact(_sig(max(max(ratios), 1 + BAND_FLOOR), 3), "measured", src)}
    ref = data.setdefault("power_reference", {})
    ref["measured"] = [{k: (_sig(v, 4) if isinstance(v, float) else v) for k, v in r.items()} for r in rows]
    ref["summary"] = (f"energy model compared with {len(rows)} published measurements: measured / predicted "
                      f"x{min(ratios):.2f}-x{max(ratios):.2f} (median x{statistics.median(ratios):.2f})")
    return data
