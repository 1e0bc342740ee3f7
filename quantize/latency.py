"""Host latency of a variant's graphs against FP32's, timed interleaved in one run."""

from __future__ import annotations

import time

import numpy as np

from bundle import make_session as session

from .options import GRAPHS


def _percentiles(times_ms: list[float]) -> dict:
    """p50 / p90 / p99 (ms, 3 decimals) and the number of runs of a list of call times in ms."""
    p50, p90, p99 = np.percentile(times_ms, [50, 90, 99])
    return {"p50": round(float(p50), 3), "p90": round(float(p90), 3), "p99": round(float(p99), 3),
            "runs": len(times_ms)}


def host_latency_interleaved(path_sets: dict, fp32_inputs: dict, runs: int, warmup: int) -> dict:
    """ms per call on one CPU thread, per graph and per frame (backbone + refiner), of several
    variants (name -> graph -> path): p50 / p90 / p99 over `runs` after `warmup`. The variants
    run round-robin one run at a time, so a change of load on a shared host reaches every
    variant alike."""
    sess = {n: {g: session(p[g]) for g in GRAPHS} for n, p in path_sets.items()}
    chains = {n: {**{g: [s[g]] for g in GRAPHS}, "frame": [s["backbone"], s["refiner"]]} for n, s in sess.items()}
    feeds = {**{g: [fp32_inputs[g]] for g in GRAPHS}, "frame": [fp32_inputs["backbone"], fp32_inputs["refiner"]]}
    times = {n: {k: [] for k in feeds} for n in path_sets}
    for i in range(warmup + runs):
        for n in path_sets:
            for k in feeds:
                t0 = time.perf_counter()
                for s, f in zip(chains[n][k], feeds[k]):
                    s.run(None, f)
                if i >= warmup:
                    times[n][k].append((time.perf_counter() - t0) * 1e3)
    return {n: {k: _percentiles(t) for k, t in times[n].items()} for n in path_sets}
