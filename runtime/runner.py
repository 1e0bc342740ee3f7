"""The run loop: source -> pipeline -> sinks, with a live status line and a summary."""
from __future__ import annotations

import sys
import time

import numpy as np

from .pipeline import TIERS, Pipeline
from .sinks import SinkSet, frame_record


def status_line(frames: int, elapsed_s: float, counts: dict, latencies: list[float], degraded: int,
                dropped: int, sink_errors: int) -> str:
    fps = frames / max(elapsed_s, 1e-9)
    lat = np.asarray(latencies[-300:]) if latencies else np.zeros(1)
    tiers = " ".join(f"{k[0]}{counts[k]}" for k in TIERS)
    return (f"{frames} frames {fps:6.1f} fps | {tiers} | latency p50 {np.percentile(lat, 50):5.1f} "
            f"p99 {np.percentile(lat, 99):5.1f} ms | degraded {degraded} dropped {dropped} sink errors {sink_errors}")


def run_stream(pipeline: Pipeline, source, sinks: SinkSet, *, status=None, status_every_s: float = 0.5,
               on_frame=None, stop=None) -> dict:
    """Process every window of `source`; write each frame to `sinks`; return a summary.

    status: a text stream for the live status line (None: quiet). on_frame(result): an
    optional callback (bench, tests). stop(): checked before each frame; when it returns
    True the run ends there (`ended_by: "interrupted"`). Sink failures are counted, never
    raised.
    """
    model_wh = (pipeline.w, pipeline.h)
    sensor_wh = tuple(int(v) for v in pipeline.bundle.rig.cam0.resolution)
    latencies, frames = [], 0
    t0 = last = time.perf_counter()
    interrupted = False
    for window in source.windows():
        if stop is not None and stop():
            interrupted = True
            break
        result = pipeline.process(window)
        latencies.append(result.latency_ms)
        frames += 1
        if sinks.sinks:  # a record nobody reads is not built (the bench runs without sinks)
            sinks.write(frame_record(result, model_wh, sensor_wh))
        if on_frame is not None:
            on_frame(result)
        now = time.perf_counter()
        if status is not None and now - last >= status_every_s:
            last = now
            status.write("\r" + status_line(frames, now - t0, pipeline.counts, latencies, pipeline.degraded_frames,
                                            sum(source.stats["dropped"]), sum(sinks.error_counts().values())))
            status.flush()
    elapsed = time.perf_counter() - t0
    lat = np.asarray(latencies) if latencies else np.zeros(1)
    summary = {
        **pipeline.bundle.describe(), "mode": pipeline.mode,
        "frames": frames, "elapsed_s": round(elapsed, 3), "fps": round(frames / max(elapsed, 1e-9), 2),
        "tiers": dict(pipeline.counts), "degraded_frames": pipeline.degraded_frames,
        "latency_ms": {"p50": round(float(np.percentile(lat, 50)), 3), "p99": round(float(np.percentile(lat, 99)), 3),
                       "max": round(float(lat.max()), 3)},
        "dropped_events": list(source.stats["dropped"]), "events": list(source.stats["events"]),
        "input_error": source.stats["error"], "ended_by": "interrupted" if interrupted else source.stats["ended_by"],
        "sink_errors": sinks.error_counts(), "sink_last_error": dict(sinks.last_error),
    }
    if hasattr(source, "decode_stats"):
        stats = source.decode_stats
        summary["decode"] = [{k: v for k, v in d.items() if v and k != "first_offset"} for d in stats]
        summary["decode_first_offset"] = [d["first_offset"] for d in stats]
    if status is not None:
        status.write("\r" + status_line(frames, elapsed, pipeline.counts, latencies, pipeline.degraded_frames,
                                        sum(source.stats["dropped"]), sum(sinks.error_counts().values())) + "\n")
        status.flush()
    return summary


def input_warnings(summary: dict, names=("left", "right")) -> list[str]:
    """One line per view whose recording decoded to nothing or with anomalies (unknown words,
    time going backwards, events out of bounds, ...): counts and the first byte offset."""
    from events import DecodeStats

    out = []
    decode = summary.get("decode") or [{}, {}]
    for v, name in enumerate(names):
        d = decode[v] if v < len(decode) else {}
        counts = {k: d[k] for k in DecodeStats.ANOMALIES if d.get(k)}
        if counts:
            first = (summary.get("decode_first_offset") or [{}, {}])[v]
            out.append(f"{name}: " + ", ".join(f"{n} {c}" + (f" (first at byte {first[n]})" if first.get(n) is not None
                                                            else "") for n, c in counts.items())
                       + f" in {d.get('words', 0)} words; {summary['events'][v]} events decoded")
        elif not summary["events"][v]:
            out.append(f"{name}: no events decoded")
    return out


def stderr_status():
    return sys.stderr
