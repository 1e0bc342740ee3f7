"""The run loop: source -> pipeline -> sinks, with a live status line and a summary."""
from __future__ import annotations

import sys
import time
from collections import deque

import numpy as np

from .pipeline import TIERS, Pipeline
from .sinks import SinkSet, frame_record


def status_line(frames: int, elapsed_s: float, counts: dict, latencies, degraded: int,
                dropped: int, sink_errors: int, live: dict | None = None) -> str:
    """The live status line (latencies: the recent ones, ms); live: the frames due /
    dropped / late counts of a live source."""
    fps = frames / max(elapsed_s, 1e-9)
    lat = np.asarray(latencies) if len(latencies) else np.zeros(1)
    p50, p95, p99 = np.percentile(lat, [50, 95, 99])
    tiers = " ".join(f"{k[0]}{counts[k]}" for k in TIERS)
    line = f"{frames} frames {fps:6.1f} fps | {tiers} | latency p50 {p50:5.1f} p95 {p95:5.1f} p99 {p99:5.1f} ms"
    if live is not None:
        line += f" | due {live['frames_due']} late {live['late_frames']} dropped {live['frames_dropped']}"
    return line + f" | degraded {degraded} dropped events {dropped} sink errors {sink_errors}"


class LatencyStats:
    """Frame latencies in constant memory, for runs of any length: a histogram of
    log-spaced bins (0.1 % wide, 1 us to 100 s) for the percentiles of the whole run,
    and the last `recent` values for the status line."""

    RATIO = 1.001
    LO_MS = 1e-3

    def __init__(self, recent: int = 300):
        self.counts = np.zeros(int(np.ceil(np.log(1e8) / np.log(self.RATIO))) + 1, np.int64)
        self.recent: deque = deque(maxlen=recent)
        self.max = 0.0
        self.n = 0

    def add(self, ms: float) -> None:
        k = int(np.log(max(ms, self.LO_MS) / self.LO_MS) / np.log(self.RATIO))
        self.counts[min(k, len(self.counts) - 1)] += 1
        self.recent.append(ms)
        self.max = max(self.max, ms)
        self.n += 1

    def percentiles(self, qs) -> list[float]:
        """Percentiles (0-100) of every latency added (bin centres; 0 for none)."""
        if not self.n:
            return [0.0 for _ in qs]
        cum = np.cumsum(self.counts)
        out = []
        for q in qs:
            k = int(np.searchsorted(cum, max(1, int(np.ceil(q / 100 * self.n)))))
            out.append(min(self.LO_MS * self.RATIO ** (k + 0.5), self.max))
        return out

    def summary(self) -> dict:
        """p50 / p95 / p99 / max, ms."""
        p50, p95, p99 = self.percentiles((50, 95, 99))
        return {"p50": round(p50, 3), "p95": round(p95, 3), "p99": round(p99, 3), "max": round(self.max, 3)}


def run_stream(pipeline: Pipeline, source, sinks: SinkSet, *, status=None, status_every_s: float = 0.5,
               on_frame=None, stop=None) -> dict:
    """Process every window of `source`; write each frame to `sinks`; return a summary.

    status: a text stream for the live status line (None: quiet). on_frame(result): an
    optional callback (bench, soak, tests). stop(): checked before
    each frame; when it returns True the run ends there (`ended_by: "interrupted"`). Sink
    failures are counted, never raised. A frame's latency runs from the arrival of its
    data (live sources) or is its compute time (files).
    """
    model_wh = (pipeline.w, pipeline.h)
    sensor_wh = tuple(int(v) for v in pipeline.bundle.rig.cam0.resolution)
    latencies, frames = LatencyStats(), 0
    t0 = last = time.perf_counter()
    interrupted = False
    live = source.stats if "frames_due" in source.stats else None

    def line(now):
        return status_line(frames, now - t0, pipeline.counts, latencies.recent, pipeline.degraded_frames,
                           sum(source.stats["dropped"]), sum(sinks.error_counts().values()), live)

    for window in source.windows():
        if stop is not None and stop():
            interrupted = True
            break
        result = pipeline.process(window)
        frames += 1
        latency = result.latency_ms
        if window.arrival_s is not None:
            latency = result.arrival_latency_ms = (time.perf_counter() - window.arrival_s) * 1e3
        if sinks.sinks:  # a record nobody reads is not built (the bench runs without sinks)
            sinks.write(frame_record(result, model_wh, sensor_wh, window, latency))
        latencies.add(latency)
        if on_frame is not None:
            on_frame(result)
        now = time.perf_counter()
        if status is not None and now - last >= status_every_s:
            last = now
            status.write("\r" + line(now))
            status.flush()
    elapsed = time.perf_counter() - t0
    summary = {
        **pipeline.bundle.describe(), "mode": pipeline.mode,
        "frames": frames, "elapsed_s": round(elapsed, 3), "fps": round(frames / max(elapsed, 1e-9), 2),
        "tiers": dict(pipeline.counts), "degraded_frames": pipeline.degraded_frames,
        "implausible_joints": pipeline.implausible_joints,
        "latency_ms": latencies.summary(),
        "dropped_events": list(source.stats["dropped"]), "events": list(source.stats["events"]),
        "input_error": source.stats["error"], "ended_by": "interrupted" if interrupted else source.stats["ended_by"],
        "sink_errors": sinks.error_counts(), "sink_last_error": dict(sinks.last_error),
    }
    if live is not None:
        summary["live"] = {"frames_due": live["frames_due"], "frames_published": frames,
                           "frames_dropped": live["frames_dropped"], "late_frames": pipeline.late_frames,
                           "eased_frames": pipeline.eased_frames,
                           "stalled_frames": list(live["stalled_frames"]), "breaks": list(live["breaks"]),
                           "overflow_events": list(live["overflow"]), "implausible_events": list(live["implausible"]),
                           "notes": list(live["notes"])}
    if hasattr(source, "decode_stats"):
        stats = source.decode_stats
        summary["decode"] = [{k: v for k, v in d.items() if v and k != "first_offset"} for d in stats]
        summary["decode_first_offset"] = [d.get("first_offset", {}) for d in stats]
    if status is not None:
        status.write("\r" + line(time.perf_counter()) + "\n")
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
