"""``python -m events <verb> ...``.

Each verb is one entry in :data:`COMMANDS`: a function that adds its
sub-parser with :func:`common.cli.add_verb` (its function is called with the
parsed args and returns an exit code). Add a verb by writing such a function
and adding it to the dict; imports heavy for a verb belong inside it.

Verbs: ``bench`` (LNES and EVT 3.0 decode throughput), ``info FILE``
(format, resolution and where it came from, events, pixel extent, duration,
mean / peak rate, anomalies),
``convert IN OUT`` (any readable format to any writable one; the output
format from the extension or ``--to``), ``play REC --to SPEC`` (a recording as a
live stream, with faults: :mod:`events.play`). Errors in a file print
``error: <file>: byte <offset>: ...`` and exit 2.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from common.cli import UsageError, add_verb, make_parser, resolution_arg, run_cli


def _bench(args) -> int:
    from . import bench

    result = bench.run(n_events=args.events, repeat=args.repeat, warmup=args.warmup)
    if args.decode_events > 0:
        repeat = min(args.repeat, 7) if args.decode_repeat is None else args.decode_repeat
        result["decode"] = bench.run_decode(n_events=args.decode_events, repeat=max(1, repeat),
                                            warmup=min(args.warmup, 1))
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(bench.format_report(result))
        if "decode" in result:
            print(bench.format_decode_report(result["decode"]))
    return 0


def _register_bench(sub) -> None:
    p = add_verb(sub, "bench", _bench, "LNES and EVT 3.0 decode throughput on one core (Mev/s)")
    p.add_argument("--events", type=int, default=1_500_000,
                   help="events in the 33 ms synthetic window (default 1.5 M)")
    p.add_argument("--repeat", type=int, default=20, help="timed runs per mode (p50 reported)")
    p.add_argument("--warmup", type=int, default=3, help="untimed runs per mode first")
    p.add_argument("--decode-events", type=int, default=2_000_000,
                   help="events in the EVT 3.0 decode benchmark (0 skips it; default 2 M)")
    p.add_argument("--decode-repeat", type=int, default=None,
                   help="timed decode runs, ours and evt3's (default: min(--repeat, 7))")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def _info(args) -> int:
    from .formats import DESCRIPTIONS
    from .io import EventReader

    if args.peak_bin_us < 1:
        raise UsageError(f"--peak-bin-us: {args.peak_bin_us}; the bin is at least 1 us")
    with EventReader(args.file, format=args.format, resolution=args.resolution) as r:
        summary = _summarise(r, args.peak_bin_us)
        summary.update(file=args.file, format=r.format, description=DESCRIPTIONS[r.format],
                       width=r.width, height=r.height,
                       resolution_source=r.resolution_source.as_dict(), triggers=len(r.triggers),
                       header=r.header, stats=r.stats.as_dict(),
                       anomalies=r.stats.anomalies)
    if args.json:
        print(json.dumps(summary, indent=2, default=str))
    else:
        print(_format_info(summary))
    return 0


def _summarise(reader, peak_bin_us: int) -> dict:
    """Count, time span, pixel extent, mean and peak rate of a stream, chunk by chunk.

    The peak rate is the largest count in a ``peak_bin_us`` bin (bins start
    at the first event) scaled to events per second, as EventArray.stats.
    A bin split across chunks is joined before it is compared.
    """
    n = n_on = 0
    t0 = t1 = None
    peak = cur_bin = cur_count = 0
    lo, hi = [1 << 16] * 2, [-1] * 2  # x, y
    for ev in reader:
        if t0 is None:
            t0 = int(ev.t[0])
        t1 = int(ev.t[-1])
        n += len(ev)
        for i, c in enumerate((ev.x, ev.y)):
            lo[i], hi[i] = min(lo[i], int(c.min())), max(hi[i], int(c.max()))
        n_on += int(np.count_nonzero(ev.p))
        bins = (ev.t - t0) // peak_bin_us
        first, last = int(bins[0]), int(bins[-1])
        counts = np.bincount(bins - first)
        if first == cur_bin:
            counts[0] += cur_count
        else:
            peak = max(peak, cur_count)
        peak = max(peak, int(counts[:-1].max(initial=0)))
        cur_bin, cur_count = last, int(counts[-1])
    peak = max(peak, cur_count)
    duration = (t1 - t0) * 1e-6 if n > 1 else 0.0
    extent = ({"x_min": lo[0], "x_max": hi[0], "y_min": lo[1], "y_max": hi[1]} if n else None)
    return {"events": n, "extent": extent, "on_fraction": n_on / n if n else 0.0, "t_first_us": t0,
            "t_last_us": t1, "duration_s": duration,
            "mean_rate_ev_s": n / duration if duration > 0 else 0.0,
            "peak_rate_ev_s": peak * 1e6 / peak_bin_us if n else 0.0, "peak_bin_us": peak_bin_us}


def _format_info(s: dict) -> str:
    lines = [f"file:        {s['file']}",
             f"format:      {s['format']} ({s['description']})",
             f"resolution:  {s['width']} x {s['height']} {s['resolution_source']['text']}",
             f"events:      {s['events']:,}" + (f" ({100 * s['on_fraction']:.1f} % ON)"
                                                 if s['events'] else "")]
    e = s["extent"]
    if e is not None:
        # What the data covers: the check on a resolution that came by default.
        lines.append(f"extent:      x {e['x_min']}..{e['x_max']}, y {e['y_min']}..{e['y_max']} "
                     f"({e['x_max'] - e['x_min'] + 1} x {e['y_max'] - e['y_min'] + 1} px)")
    if s["events"]:
        lines += [f"duration:    {s['duration_s']:.6f} s "
                  f"(t {s['t_first_us']} .. {s['t_last_us']} us)",
                  f"mean rate:   {s['mean_rate_ev_s'] / 1e6:.3f} Mev/s",
                  f"peak rate:   {s['peak_rate_ev_s'] / 1e6:.3f} Mev/s "
                  f"({s['peak_bin_us']} us bins)"]
    lines.append(f"triggers:    {s['triggers']}")
    from .formats.common import DecodeStats

    st = s["stats"]
    bad = {k: st[k] for k in DecodeStats.ANOMALIES if st[k]}
    if bad:
        lines.append("anomalies:   " + ", ".join(
            f"{k}={v} (first at byte {st['first_offset'].get(k)})" for k, v in bad.items()))
    else:
        lines.append("anomalies:   none")
    if st["time_loops"]:
        lines.append(f"time loops:  {st['time_loops']}")
    for k, v in s["header"].items():
        lines.append(f"header:      {k} {v}")
    return "\n".join(lines)


def _register_info(sub) -> None:
    p = add_verb(sub, "info", _info, "format, resolution, event count, duration and rates of "
                                     "an event file")
    p.add_argument("file")
    p.add_argument("--format", default=None, help="override the format (default: from the "
                                                  "extension and header)")
    p.add_argument("--resolution", type=resolution_arg, default=None,
                   help="sensor WxH, e.g. 640x480: overrides what the file says or implies "
                        "(events info says where the resolution came from)")
    p.add_argument("--peak-bin-us", type=int, default=1000,
                   help="bin of the peak rate, microseconds (default 1000)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")


def _convert(args) -> int:
    from .formats import RAW_FORMATS, TRIGGER_FORMATS, normalize_format
    from .io import _write_format, read_recording, write_events

    out_fmt = _write_format(args.output, args.to)
    rec = read_recording(args.input, args.from_format, resolution=args.resolution)
    if rec.stats.anomalies:
        where = ", ".join(f"{k} first at byte {v}" for k, v in rec.stats.first_offset.items())
        print(f"warning: {args.input}: {rec.stats.anomalies} anomalies while reading "
              f"({where}); see 'python -m events info'", file=sys.stderr)
    triggers = rec.triggers if out_fmt in TRIGGER_FORMATS else None
    if len(rec.triggers) and triggers is None:
        print(f"note: {len(rec.triggers)} external triggers not written: "
              f"{out_fmt} cannot store them", file=sys.stderr)
    # Carry the header between RAW files only: DAT / npz keys mean nothing in RAW.
    header = rec.header if rec.format in RAW_FORMATS and out_fmt in RAW_FORMATS else None
    write_events(args.output, rec.events, out_fmt, triggers, header=header)
    print(f"{args.input} ({rec.format}) -> {args.output} ({normalize_format(out_fmt)}): "
          f"{len(rec.events):,} events, {0 if triggers is None else len(triggers)} triggers")
    return 0


def _register_convert(sub) -> None:
    p = add_verb(sub, "convert", _convert, "convert an event file (format from the extension "
                                           "or --to)")
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--to", default=None, help="output format: evt3, evt2, evt21, "
                   "evt21_legacy, dat, h5 (DSEC layout), npz, csv (default: from the "
                   "extension; .raw = evt3)")
    p.add_argument("--from", dest="from_format", default=None,
                   help="input format (default: from the extension and header)")
    p.add_argument("--resolution", type=resolution_arg, default=None,
                   help="sensor WxH of the input, e.g. 640x480: overrides what the file says "
                        "or implies")


def _play(args) -> int:
    from .play import Faults, parse_fault, play

    try:
        faults = Faults(*([parse_fault(kind, v) for v in getattr(args, kind) or []]
                          for kind in ("stall", "disconnect", "burst", "corrupt")))
    except ValueError as err:
        raise UsageError(str(err)) from None
    if args.loops < 1:
        raise UsageError(f"--loops {args.loops}: must be >= 1")
    # The summary goes to stderr: with `--to -` standard output carries the stream.
    speed_at = []
    for text in args.speed_at or []:
        at, _, v = text.partition(":")
        try:
            speed_at.append((float(at), float(v)))
        except ValueError:
            raise UsageError(f"--speed-at {text}: expected AT_S:SPEED") from None
    sent = play(args.recording, args.to, args.speed, packet_bytes=args.packet_bytes, header=not args.no_header,
                loops=args.loops, faults=faults, seed=args.seed, speed_at=speed_at)
    print(json.dumps(sent), file=sys.stderr)
    return 0


def _register_play(sub) -> None:
    p = add_verb(sub, "play", _play, "send a RAW / DAT recording as a live stream, at recording speed or "
                                     "N times it, with optional faults")
    p.add_argument("recording")
    p.add_argument("--to", required=True,
                   help="tcp://HOST:PORT (connect to a listening reader), tcp-listen://HOST:PORT (wait for the "
                        "reader to connect), fifo:PATH, or - (standard output)")
    p.add_argument("--speed", type=float, default=1.0, help="x recording speed (default 1)")
    p.add_argument("--speed-at", action="append", metavar="AT_S:SPEED",
                   help="from AT_S s of stream time on, play at SPEED (repeatable)")
    p.add_argument("--packet-bytes", type=int, default=1024,
                   help="bytes per packet (default 1024; a size that is no whole number of words splits words)")
    p.add_argument("--no-header", action="store_true", help="send the data without the %% header")
    p.add_argument("--loops", type=int, default=1,
                   help="play the events this many times, each pass after the last (EVT 3.0 re-encoded)")
    p.add_argument("--stall", action="append", metavar="AT_S:MS", help="no bytes for MS ms at AT_S s (repeatable)")
    p.add_argument("--disconnect", action="append", metavar="AT_S:MS",
                   help="close the connection for MS ms at AT_S s; what was due meanwhile is lost (TCP)")
    p.add_argument("--burst", action="append", metavar="AT_S:MS:FACTOR",
                   help="send each packet FACTOR times for MS ms of stream time from AT_S s")
    p.add_argument("--corrupt", action="append", metavar="AT_S", help="replace the packet due at AT_S s by random bytes")
    p.add_argument("--seed", type=int, default=0, help="seed of the corrupt bytes")


COMMANDS = {"bench": _register_bench, "info": _register_info, "convert": _register_convert, "play": _register_play}


def build_parser() -> argparse.ArgumentParser:
    parser, sub = make_parser("python -m events", "Event-camera data tools (numpy only).")
    for register in COMMANDS.values():
        register(sub)
    return parser


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'bench': 'python -m events bench',
    'info': 'python -m events info rec.raw',
    'convert': 'python -m events convert rec.raw rec.dat',
    'play': 'python -m events play left.raw --to tcp-listen://127.0.0.1:5000 --speed 1 --stall 2:300',
}


def main(argv=None) -> int:
    return run_cli(build_parser(), argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
