"""Soak: the runtime on a long live stream, with memory and latency recorded as it goes.

A test sequence's two recordings are played by two ``python -m events play`` processes
over loopback TCP, looped to `minutes` of stream time, at `speed` x the recording, and at
x1 for the stream minutes `realtime` = (from, to). The runtime (this process) reads them as a live source in
its configured mode. Every `bucket_s` of stream time (a minute) it records its resident
memory and the latencies of that bucket's frames; the report (`report.md`, `soak.json`,
`soak.png` in the `out` folder) judges RSS growth after the warm-up buckets, the p99
latency of the last ten buckets against the first ten, and that frames due = published +
dropped.
"""
from __future__ import annotations

import json
import os
import resource
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from .config import load_config
from .live import LiveSource
from .pipeline import Pipeline
from .runner import LatencyStats, run_stream
from .sinks import SinkSet
from common.atomic import atomic_save_figure
from common.outputs import check_output_folder, folder_output

WARMUP_BUCKETS = 2
COMPARE_BUCKETS = 10


def rss_mb() -> float:
    """This process's resident memory now, MiB (Linux /proc; else the peak)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except OSError:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_soak(bundle, sequence: Path, minutes: float, speed: float, realtime: tuple | None, out: Path,
             config=None, mode: str | None = None, progress=None, bucket_s: float = 60.0) -> dict:
    """Run the soak (module docstring); returns the report dict (also written under `out`)."""
    from events import read_events

    check_output_folder(out, "soak", inputs=(sequence,))
    cfg = load_config(config)
    pipe = Pipeline(bundle, cfg, mode)
    span_s = max(float(read_events(sequence / "left.raw").duration_us), 1.0) / 1e6
    loops = int(np.ceil(minutes * 60 / span_s))
    ports = [_free_port(), _free_port()]
    speed_at = [] if realtime is None else ["--speed-at", f"{realtime[0] * 60:g}:1",
                                            "--speed-at", f"{realtime[1] * 60:g}:{speed:g}"]
    players = [subprocess.Popen([sys.executable, "-m", "events", "play", str(sequence / f"{v}.raw"),
                                 "--to", f"tcp-listen://127.0.0.1:{p}", "--loops", str(loops), "--speed", f"{speed:g}",
                                 *speed_at], stderr=subprocess.PIPE, text=True)
               for v, p in zip(("left", "right"), ports)]
    rows, current = [], {"lat": LatencyStats(), "frames": 0}
    state = {"bucket": 0, "t0": None, "begun": time.perf_counter()}

    def on_frame(result):
        if state["t0"] is None:
            state["t0"] = result.t_us
        bucket = int((result.t_us - state["t0"]) / (bucket_s * 1e6))
        if bucket > state["bucket"]:
            rows.append({"bucket": state["bucket"], "rss_mb": round(rss_mb(), 2), "frames": current["frames"],
                                "wall_s": round(time.perf_counter() - state["begun"], 1),
                                **{f"latency_{k}": v for k, v in current["lat"].summary().items()}})
            current["lat"], current["frames"] = LatencyStats(), 0
            state["bucket"] = bucket
            if progress is not None:
                row = rows[-1]
                progress(f"bucket {row['bucket']}: RSS {row['rss_mb']} MiB, p99 {row['latency_p99']} ms, "
                         f"{row['frames']} frames, {row['wall_s']} s")
        current["lat"].add(result.arrival_latency_ms)
        current["frames"] += 1

    live = {**cfg.live, "idle_timeout_s": 5.0}
    try:
        with LiveSource(f"tcp://127.0.0.1:{ports[0]}", f"tcp://127.0.0.1:{ports[1]}", bundle.width, bundle.height,
                        pipe.dt_us, rate_hz=cfg.rate_hz, resolution=tuple(bundle.rig.cam0.resolution),
                        time_offset_us=bundle.rig.time_offset_us, max_events_per_view=cfg.load["max_events_per_view"],
                        silent_us=cfg.load["silent_us"], live=live) as src:
            summary = run_stream(pipe, src, SinkSet([]), on_frame=on_frame)
    finally:
        for p in players:
            p.wait(timeout=30) if p.poll() is None else None
    sent = []
    for p in players:
        lines = (p.stderr.read() or "").strip().splitlines()
        if p.returncode != 0 or not lines or not lines[-1].startswith("{"):
            raise RuntimeError(f"player {' '.join(p.args[3:6])} failed (exit {p.returncode}): "
                               + (lines[-1] if lines else "no output"))
        sent.append(json.loads(lines[-1]))
    return write_report(out, summary, rows, sent, {"minutes": minutes, "speed": speed,
                                                          "realtime_min": realtime,
                                                          "sequence": str(sequence), "mode": pipe.mode,
                                                          "bucket_s": bucket_s})


def judge(summary: dict, rows: list[dict]) -> dict:
    """The soak's three checks from its per-bucket rows: RSS growth after the warm-up
    buckets (< 20 MiB); the median p99 latency of the last ten buckets no more than 10 %
    above the first ten's (a run that slows down; the spread of the buckets' p99 is given
    beside it, as the noise the ratio is read against); frames due = published + dropped."""
    after = [r for r in rows if r["bucket"] >= WARMUP_BUCKETS]
    growth = after[-1]["rss_mb"] - after[0]["rss_mb"] if len(after) > 1 else float("nan")
    first = [r["latency_p99"] for r in after[:COMPARE_BUCKETS]]
    last = [r["latency_p99"] for r in after[-COMPARE_BUCKETS:]]
    ratio = float(np.median(last) / np.median(first)) if first and last else float("nan")
    p99s = [r["latency_p99"] for r in after]
    live = summary.get("live", {})
    unaccounted = live.get("frames_due", 0) - live.get("frames_published", 0) - live.get("frames_dropped", 0)
    return {"rss_growth_mb": round(growth, 2), "rss_ok": bool(growth < 20.0),
            "p99_last_over_first": round(ratio, 3), "p99_ok": bool(ratio <= 1.10),
            "p99_bucket_range_ms": [round(min(p99s), 3), round(max(p99s), 3)] if p99s else None,
            "frames_unaccounted": int(unaccounted), "frames_ok": unaccounted == 0}


def write_report(out: Path, summary: dict, rows: list[dict], sent: list[dict], settings: dict) -> dict:
    verdict = judge(summary, rows)
    report = {"settings": settings, "verdict": verdict, "summary": summary, "buckets": rows, "players": sent}
    with folder_output(out, "soak") as tmp:
        (tmp / "soak.json").write_text(json.dumps(report, indent=2, default=float) + "\n")
        _plot(tmp / "soak.png", rows)
        (tmp / "report.md").write_text(_markdown(settings, verdict, summary))
    return report


def _markdown(settings: dict, verdict: dict, summary: dict) -> str:
    live = summary.get("live", {})
    lines = [
        "# Soak", "",
        f"{settings['minutes']:g} minutes of stream time of `{settings['sequence']}` (looped), played over loopback "
        f"TCP at x{settings['speed']:g}" + (f", x1 from minute {settings['realtime_min'][0]:g} to "
                                          f"{settings['realtime_min'][1]:g}" if settings["realtime_min"] else "")
        + f"; runtime mode {settings['mode']}; {summary['elapsed_s']:.0f} s of wall clock.", "",
        "| check | measured | limit | result |", "|---|---|---|---|",
        f"| RSS growth after bucket {WARMUP_BUCKETS} ({settings['bucket_s']:g} s each) | "
        f"{verdict['rss_growth_mb']:+.2f} MiB | < 20 MiB | "
        f"{'PASS' if verdict['rss_ok'] else 'FAIL'} |",
        f"| median p99 latency, last {COMPARE_BUCKETS} buckets / first {COMPARE_BUCKETS} | "
        f"x{verdict['p99_last_over_first']:.3f} (buckets' p99 {verdict['p99_bucket_range_ms'][0]:g} to "
        f"{verdict['p99_bucket_range_ms'][1]:g} ms) | <= x1.10 | "
        f"{'PASS' if verdict['p99_ok'] else 'FAIL'} |",
        f"| frames unaccounted (due - published - dropped) | {verdict['frames_unaccounted']} | 0 | "
        f"{'PASS' if verdict['frames_ok'] else 'FAIL'} |", "",
        f"Frames due {live.get('frames_due')}, published {live.get('frames_published')}, late (tracked) "
        f"{live.get('late_frames')}, dropped {live.get('frames_dropped')}; latency from arrival over the whole run: "
        f"p50 {summary['latency_ms']['p50']} ms, p95 {summary['latency_ms']['p95']} ms, p99 "
        f"{summary['latency_ms']['p99']} ms.", "",
        "![RSS and latency against stream time](soak.png)", "",
    ]
    return "\n".join(lines)


def _plot(path: Path, rows: list[dict]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = [r["bucket"] + 1 for r in rows]
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    a.plot(m, [r["rss_mb"] for r in rows], "-o", ms=3)
    a.set_ylabel("RSS, MiB")
    for k, style in (("latency_p50", "-"), ("latency_p99", "--")):
        b.plot(m, [r[k] for r in rows], style, label=k.split("_")[1])
    b.set_ylabel("latency from arrival, ms")
    b.set_xlabel("stream time, buckets")
    b.legend()
    fig.tight_layout()
    atomic_save_figure(fig, path, tight=False)
