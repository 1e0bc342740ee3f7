"""Throughput benchmarks on one CPU core: LNES and EVT 3.0 decoding.

LNES: the stream imitates an egocentric hand recording on a 1280x720 EVK4:
most events come from a hand-sized Gaussian blob drifting across the image,
the rest are uniform background noise, timestamps uniform over the window.
The figure of merit is million events per second turned into LNES, measured
on the events of one window (``events_in_window``) after warm-up, p50 of the
repeats, for the compiled loops and, in the same run, for their NumPy twins
(:mod:`events.jit`). Both are single-threaded; the process is also pinned to
one core where the OS allows, so the figure is per core.

Decode (:func:`run_decode`): an EVT 3.0 stream shaped like sensor output
(:func:`sensor_stream`: rows read out in order within each microsecond, runs
of neighbouring pixels along a moving contour plus isolated noise, about
2.8 bytes per event as real EVK4 recordings average) is encoded in memory,
then decoded by this package (bytes -> one EventArray, the whole
:func:`events.read_recording` path; compiled, and NumPy alone) and by the
``evt3`` package (Rust) in the same run, on the same core, p50 of the
repeats each. Every output is checked against the source events.
"""

from __future__ import annotations

import contextlib
import os
import statistics
import time

import numpy as np

from common.machine import cpu_model

from . import jit
from .array import EventArray
from .lnes import DEFAULT_DT_US, LNES_MODES, lnes

TARGET_MEV_S = 100.0       # LNES, per core, 1280 x 720
DECODE_TARGET_RATIO = 1.0  # EVT 3.0 decode against the evt3 package, same run


def synthetic_stream(n_events: int, width: int = 1280, height: int = 720,
                     duration_us: int = DEFAULT_DT_US, noise_fraction: float = 0.2,
                     t0_us: int = 1_000_000_000, seed: int = 0) -> EventArray:
    """A hand-like blob (sigma ~ 60 px, drifting 200 px over the span) plus
    uniform noise; ``n_events`` events with t in ``[t0_us, t0_us + duration_us)``.
    t0 is large so the int64 -> float path sees realistic timestamps."""
    rng = np.random.default_rng(seed)
    t = np.sort(rng.integers(0, duration_us, n_events)) + t0_us
    phase = (t - t0_us) / duration_us
    cx = width * 0.4 + 200.0 * phase
    cy = np.full(n_events, height * 0.5)
    x = rng.normal(cx, 60.0)
    y = rng.normal(cy, 60.0)
    noise = rng.random(n_events) < noise_fraction
    x[noise] = rng.uniform(0, width, noise.sum())
    y[noise] = rng.uniform(0, height, noise.sum())
    x = np.clip(x, 0, width - 1).astype(np.uint16)
    y = np.clip(y, 0, height - 1).astype(np.uint16)
    p = (rng.random(n_events) < 0.5).astype(np.int8)
    return EventArray.from_arrays(t, x, y, p, width, height)


def _pin_one_core():
    """Pin to one core; returns the previous affinity to restore, or None."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    before = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(before)})
    return before


def run(n_events: int = 1_500_000, repeat: int = 20, warmup: int = 3,
        width: int = 1280, height: int = 720, dt_us: int = DEFAULT_DT_US) -> dict:
    """Time :func:`lnes` for every mode; returns a JSON-able result dict."""
    ev = synthetic_stream(n_events, width, height, duration_us=dt_us)
    t_now = int(ev.t[0]) + dt_us
    in_window = len(ev.window(t_now - dt_us, t_now))
    out = np.zeros((2, height, width), np.float32)
    before = _pin_one_core()
    try:
        modes = {}
        for mode in LNES_MODES:
            modes[mode] = m = {}
            for path, context in (("compiled", contextlib.nullcontext), ("numpy", jit.disabled)):
                with context():
                    p50, p90 = _timed_p50_p90(lambda: lnes(ev, t_now, dt_us, mode, out=out),
                                              repeat, warmup)
                m[path] = {"p50_ms": p50 * 1e3, "p90_ms": p90 * 1e3,
                           "mev_s": in_window / p50 / 1e6}
            m["ratio_compiled_to_numpy"] = m["compiled"]["mev_s"] / m["numpy"]["mev_s"]
    finally:
        if before is not None:
            os.sched_setaffinity(0, before)
    return {"cpu": cpu_model(), "numpy": np.__version__, "compiled": jit.enabled(), "cores_used": 1,
            "resolution": [width, height], "dt_us": dt_us, "events": n_events,
            "events_in_window": in_window, "repeat": repeat, "warmup": warmup,
            "target_mev_s": TARGET_MEV_S, "modes": modes}


def format_report(r: dict) -> str:
    compiled = "compiled loops" if r["compiled"] else "numba missing: NumPy paths only"
    lines = [
        f"CPU: {r['cpu']} (1 core, numpy {r['numpy']}, {compiled})",
        f"stream: {r['events']} events, {r['resolution'][0]}x{r['resolution'][1]}, "
        f"window {r['dt_us']} us holds {r['events_in_window']} events "
        f"({r['events_in_window'] / r['dt_us']:.1f} Mev/s stream rate)",
        f"LNES, p50 of {r['repeat']} runs after {r['warmup']} warm-up, target {r['target_mev_s']:.0f} Mev/s:",
    ]
    for mode, m in r["modes"].items():
        c, n = m["compiled"], m["numpy"]
        verdict = "PASS" if c["mev_s"] >= r["target_mev_s"] else "FAIL"
        lines.append(f"  {mode:<11} {c['p50_ms']:7.2f} ms p50 ({c['p90_ms']:.2f} ms p90) "
                     f"{c['mev_s']:7.1f} Mev/s  {verdict}   (NumPy {n['mev_s']:.1f} Mev/s, "
                     f"x{m['ratio_compiled_to_numpy']:.2f})")
    return "\n".join(lines)


# -- EVT 3.0 decode ---------------------------------------------------------------------


def sensor_stream(n_events: int, rate_mev_s: float = 10.0, width: int = 1280, height: int = 720,
                  mean_run: float = 2.0, noise_fraction: float = 0.2, seed: int = 0) -> EventArray:
    """About ``n_events`` events as an event sensor reads them out.

    Groups of ``mean_run`` (geometric) neighbouring pixels on one row fire
    together, placed on a ring of radius ~150 px drifting across the image
    (a hand's contour; polarity by side), plus isolated noise events; group
    times uniform at ``rate_mev_s``. Within a microsecond events are ordered
    by row then column, as the readout sends them.
    """
    rng = np.random.default_rng(seed)
    n_groups = int(n_events / (mean_run * (1 - noise_fraction) + noise_fraction)) + 1
    duration = max(1, int(n_events / rate_mev_s))
    t = np.sort(rng.integers(0, duration, n_groups))
    phase = t / duration
    theta = rng.uniform(0, 2 * np.pi, n_groups)
    radius = 150 + 20 * rng.standard_normal(n_groups)
    x0 = width * (0.35 + 0.3 * phase) + radius * np.cos(theta)
    y0 = height * 0.5 + radius * np.sin(theta)
    length = rng.geometric(1 / mean_run, n_groups)
    p = (np.cos(theta) > 0).astype(np.int8)
    noise = rng.random(n_groups) < noise_fraction
    x0[noise] = rng.uniform(0, width, noise.sum())
    y0[noise] = rng.uniform(0, height, noise.sum())
    length[noise] = 1
    p[noise] = rng.integers(0, 2, noise.sum())
    x0 = np.clip(x0, 0, width - 1).astype(np.int64)
    y0 = np.clip(y0, 0, height - 1).astype(np.int64)
    group = np.repeat(np.arange(n_groups), length)
    x = x0[group] + np.arange(len(group)) - np.repeat(np.cumsum(length) - length, length)
    keep = x < width
    group, x = group[keep], x[keep]
    order = np.lexsort((x, y0[group], t[group]))
    group, x = group[order], x[order]
    return EventArray.from_arrays(t[group], x, y0[group], p[group], width, height)


def _times_interleaved(fs, repeat: int, warmup: int) -> list[list[float]]:
    """Seconds of ``repeat`` rounds that call each of ``fs`` once in turn, after ``warmup``
    untimed rounds: one list per function."""
    for _ in range(warmup):
        for f in fs:
            f()
    times = [[] for _ in fs]
    for _ in range(max(1, repeat)):
        for f, out in zip(fs, times):
            start = time.perf_counter()
            f()
            out.append(time.perf_counter() - start)
    return times


def _times(f, repeat: int, warmup: int) -> list[float]:
    """Seconds of ``repeat`` calls of ``f`` after ``warmup`` untimed ones."""
    return _times_interleaved([f], repeat, warmup)[0]


def _timed(f, repeat: int, warmup: int) -> tuple[float, float]:
    """(p50, best) seconds of ``repeat`` calls after ``warmup`` untimed ones."""
    times = _times(f, repeat, warmup)
    return statistics.median(times), min(times)


def _timed_p50_p90(f, repeat: int, warmup: int) -> tuple[float, float]:
    times = _times(f, repeat, warmup)
    return statistics.median(times), float(np.percentile(times, 90))


def run_decode(n_events: int = 2_000_000, repeat: int = 5, warmup: int = 1,
               width: int = 1280, height: int = 720) -> dict:
    """Time EVT 3.0 decoding, ours and the ``evt3`` package's, in this run."""
    import io as _io

    from .formats.evt3 import encode_evt3
    from .formats.header import raw_header_bytes
    from .io import read_recording

    ev = sensor_stream(n_events, width=width, height=height)
    payload = encode_evt3(ev.t, ev.x, ev.y, ev.p).astype("<u2").tobytes()
    raw = raw_header_bytes("evt3", width, height) + payload

    def ours():
        return read_recording(_io.BytesIO(raw)).events

    try:
        import evt3 as evt3_pkg
    except ImportError:  # its wheels are x86_64 / macOS only
        evt3_pkg = None

    def theirs():
        return evt3_pkg.decode_bytes(payload, sensor_width=width, sensor_height=height)

    def same(t, x, y, p):
        return (np.array_equal(np.asarray(t, np.int64), ev.t) and np.array_equal(x, ev.x)
                and np.array_equal(y, ev.y) and np.array_equal(p, ev.p))

    before = _pin_one_core()
    try:
        got = ours()
        result = {"events": len(ev), "bytes": len(payload),
                  "bytes_per_event": len(payload) / max(1, len(ev)),
                  "duration_s": ev.duration_us * 1e-6, "repeat": repeat, "warmup": warmup,
                  "compiled": jit.enabled(), "target_ratio": DECODE_TARGET_RATIO,
                  "ours_identical": bool(same(got.t, got.x, got.y, got.p))}
        with jit.disabled():
            got = ours()
            result["numpy_identical"] = bool(same(got.t, got.x, got.y, got.p))
            p50, _ = _timed(ours, repeat, warmup)
        result["numpy_mev_s"] = len(ev) / p50 / 1e6
        if evt3_pkg is not None:
            e = theirs()
            result["evt3_version"] = getattr(evt3_pkg, "__version__", "?")
            result["evt3_identical"] = bool(same(e.timestamp, e.x, e.y, e.polarity))
            # Alternated call by call, so that a slow spell of this shared host hits both alike.
            mine, other = _times_interleaved([ours, theirs], repeat, warmup)
            result["evt3_mev_s"] = len(ev) / statistics.median(other) / 1e6
            result["evt3_best_mev_s"] = len(ev) / min(other) / 1e6
        else:
            result["evt3_version"] = None
            mine = _times(ours, repeat, warmup)
        result["ours_mev_s"], result["ours_best_mev_s"] = (len(ev) / statistics.median(mine) / 1e6,
                                                           len(ev) / min(mine) / 1e6)
        if evt3_pkg is not None:
            result["ratio_ours_to_evt3"] = result["ours_mev_s"] / result["evt3_mev_s"]
    finally:
        if before is not None:
            os.sched_setaffinity(0, before)
    return result


def format_decode_report(d: dict) -> str:
    differs = lambda ok: "" if ok else "  OUTPUT DIFFERS"  # noqa: E731
    lines = [f"EVT 3.0 decode: {d['events']} events, {d['bytes_per_event']:.2f} bytes/event, "
             f"p50 of {d['repeat']} runs, target x{d['target_ratio']:.1f} the evt3 package:",
             f"  events ({'compiled' if d['compiled'] else 'NumPy'})"
             f"  {d['ours_mev_s']:7.1f} Mev/s (best {d['ours_best_mev_s']:.1f})"
             + differs(d["ours_identical"]),
             f"  events (NumPy)     {d['numpy_mev_s']:7.1f} Mev/s" + differs(d["numpy_identical"])]
    if d.get("evt3_version"):
        verdict = "PASS" if d["ratio_ours_to_evt3"] >= d["target_ratio"] else "FAIL"
        lines.append(f"  evt3 {d['evt3_version']:<10}    {d['evt3_mev_s']:7.1f} Mev/s "
                     f"(best {d['evt3_best_mev_s']:.1f})" + differs(d["evt3_identical"]))
        lines.append(f"  ratio ours / evt3: x{d['ratio_ours_to_evt3']:.2f}  {verdict}")
    else:
        lines.append("  evt3 package not installed: no reference figure, no verdict")
    return "\n".join(lines)
