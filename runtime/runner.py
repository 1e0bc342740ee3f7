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
               on_frame=None) -> dict:
    """Process every window of `source`; write each frame to `sinks`; return a summary.

    status: a text stream for the live status line (None: quiet). on_frame(result): an
    optional callback (bench, tests). Sink failures are counted, never raised.
    """
    model_wh = (pipeline.w, pipeline.h)
    sensor_wh = tuple(int(v) for v in pipeline.bundle.rig.cam0.resolution)
    latencies, frames = [], 0
    t0 = last = time.perf_counter()
    for window in source.windows():
        result = pipeline.process(window)
        latencies.append(result.latency_ms)
        frames += 1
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
        "input_error": source.stats["error"], "ended_by": source.stats["ended_by"],
        "sink_errors": sinks.error_counts(), "sink_last_error": dict(sinks.last_error),
    }
    if hasattr(source, "decode_stats"):
        summary["decode"] = [{k: v for k, v in d.items() if v and k != "first_offset"} for d in source.decode_stats]
    if status is not None:
        status.write("\r" + status_line(frames, elapsed, pipeline.counts, latencies, pipeline.degraded_frames,
                                        sum(source.stats["dropped"]), sum(sinks.error_counts().values())) + "\n")
        status.flush()
    return summary


def stderr_status():
    return sys.stderr
