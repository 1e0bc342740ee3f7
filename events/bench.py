"""LNES throughput benchmark on one CPU core.

The stream imitates an egocentric hand recording on a 1280x720 EVK4: most
events come from a hand-sized Gaussian blob drifting across the image, the
rest are uniform background noise, timestamps uniform over the window. The
figure of merit is million events per second turned into LNES, measured on
the events of one window (``events_in_window``) after warm-up, p50 of the
repeats. NumPy runs these operations single-threaded; the process is also
pinned to one core where the OS allows, so the figure is per core.
"""

from __future__ import annotations

import os
import platform
import statistics
import time

import numpy as np

from .array import EventArray
from .lnes import DEFAULT_DT_US, LNES_MODES, lnes

TARGET_MEV_S = 50.0


def cpu_model() -> str:
    """CPU model name from /proc/cpuinfo, else platform's best guess."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith(("model name", "hardware", "cpu model")):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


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
            for _ in range(warmup):
                lnes(ev, t_now, dt_us, mode, out=out)
            times = []
            for _ in range(max(1, repeat)):
                start = time.perf_counter()
                lnes(ev, t_now, dt_us, mode, out=out)
                times.append(time.perf_counter() - start)
            p50 = statistics.median(times)
            modes[mode] = {"p50_ms": p50 * 1e3, "p90_ms": float(np.percentile(times, 90)) * 1e3,
                           "mev_s": in_window / p50 / 1e6}
    finally:
        if before is not None:
            os.sched_setaffinity(0, before)
    return {"cpu": cpu_model(), "numpy": np.__version__, "cores_used": 1,
            "resolution": [width, height], "dt_us": dt_us, "events": n_events,
            "events_in_window": in_window, "repeat": repeat, "warmup": warmup,
            "target_mev_s": TARGET_MEV_S, "modes": modes}


def format_report(r: dict) -> str:
    lines = [
        f"CPU: {r['cpu']} (1 core, numpy {r['numpy']})",
        f"stream: {r['events']} events, {r['resolution'][0]}x{r['resolution'][1]}, "
        f"window {r['dt_us']} us holds {r['events_in_window']} events "
        f"({r['events_in_window'] / r['dt_us']:.1f} Mev/s stream rate)",
        f"p50 of {r['repeat']} runs after {r['warmup']} warm-up, target {r['target_mev_s']:.0f} Mev/s:",
    ]
    for mode, m in r["modes"].items():
        verdict = "PASS" if m["mev_s"] >= r["target_mev_s"] else "FAIL"
        lines.append(f"  {mode:<11} {m['p50_ms']:7.2f} ms p50 ({m['p90_ms']:.2f} ms p90)"
                     f"  {m['mev_s']:7.1f} Mev/s  {verdict}")
    return "\n".join(lines)
