"""Command line for the runtime.

    python -m runtime conformance DIR [--json OUT]
    python -m runtime run --bundle DIR --left L --right R [--mode keyframe|full] [--out poses.jsonl]
                          [--csv poses.csv] [--can INTERFACE:CHANNEL] [--config YAML] [--realtime]
    python -m runtime replay DIR          # the bundle's recording in ALWAYS-FULL mode against expected.npz
    python -m runtime bench --bundle DIR --data DIR [--sequences N] [--rates 30,60] [--config YAML] [--json OUT]
    python -m runtime dbc [--out FILE]    # write the CAN description (runtime/egoev_hands.dbc)
"""
from __future__ import annotations

import argparse
import json
import sys

from .conformance import ConformanceError, format_rows, run_conformance, write_json


def _conformance(args) -> int:
    try:
        rows = run_conformance(args.bundle, threads=args.threads)
    except ConformanceError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(format_rows(rows))
    if args.json:
        write_json(rows, args.json)
    return 0 if all(r.passed for r in rows) else 1


def _run(args) -> int:
    from .bundle import BundleError, open_bundle
    from .config import ConfigError, load_config
    from .pipeline import Pipeline
    from .runner import run_stream
    from .sinks import SinkSet, make_sink
    from .sources import FileSource

    try:
        over = {"threads": args.threads} if args.threads else {}
        if args.rate:
            over["rate_hz"] = args.rate
        cfg = load_config(args.config, **over)
        bundle = open_bundle(args.bundle, cfg.threads)
        pipe = Pipeline(bundle, cfg, args.mode)
        source = FileSource(args.left, args.right, bundle.width, bundle.height, pipe.dt_us,
                            resolution=tuple(bundle.rig.cam0.resolution), rate_hz=cfg.rate_hz,
                            time_offset_us=bundle.rig.time_offset_us, max_events_per_view=cfg.load["max_events_per_view"],
                            silent_us=cfg.load["silent_us"], realtime=args.realtime)
        sinks = []
        if args.out:
            sinks.append(make_sink("jsonl", args.out))
        if args.csv:
            sinks.append(make_sink("csv", args.csv))
        if args.can:
            sinks.append(make_sink("can", args.can))
    except (ConfigError, BundleError, ValueError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    with source, SinkSet(sinks) as sink_set:
        summary = run_stream(pipe, source, sink_set, status=None if args.quiet else sys.stderr)
    print(json.dumps(summary, indent=2))
    return 0


def _replay(args) -> int:
    from .bundle import BundleError
    from .replay import format_replay, replay_recording

    try:
        rows = replay_recording(args.bundle, threads=args.threads)
    except (BundleError, OSError, ValueError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(format_replay(rows))
    return 0 if all(r.passed for r in rows) else 1


def _bench(args) -> int:
    from .bench import format_bench, run_bench
    from .util import atomic_write_text

    rates = tuple(float(r) for r in args.rates.split(","))
    report = run_bench(args.bundle, args.data, args.sequences, rates, args.threads, args.config, args.split)
    print(format_bench(report))
    if args.json:
        atomic_write_text(args.json, json.dumps(report, indent=2, default=float) + "\n")
    return 0


def _dbc(args) -> int:
    from .can_codec import DBC_PATH, dbc_text
    from .util import atomic_write_text

    atomic_write_text(args.out or DBC_PATH, dbc_text())
    print(f"wrote {args.out or DBC_PATH}")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m runtime", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="verb", required=True)
    p = sub.add_parser("conformance", help="run a bundle's conformance vectors on ONNX Runtime CPU")
    p.add_argument("bundle", help="bundle folder (from `python -m export bundle`)")
    p.add_argument("--json", help="also write the results as JSON here")
    p.add_argument("--threads", type=int, default=1, help="ONNX Runtime intra-op threads (default 1)")
    p.set_defaults(run=_conformance)

    p = sub.add_parser("run", help="poses from a stereo pair of event files")
    p.add_argument("--bundle", required=True)
    p.add_argument("--left", required=True, help="camera-0 event file (any events/ format)")
    p.add_argument("--right", required=True, help="camera-1 event file")
    p.add_argument("--mode", choices=("keyframe", "full"), default=None, help="default: the config's mode")
    p.add_argument("--out", help="JSONL output (one record per frame, flushed)")
    p.add_argument("--csv", help="CSV output")
    p.add_argument("--can", help="CAN output, INTERFACE:CHANNEL (python-can), e.g. virtual:vcan0")
    p.add_argument("--config", help="YAML overriding runtime/default.yaml")
    p.add_argument("--rate", type=float, help="output rate, Hz (overrides the config)")
    p.add_argument("--threads", type=int, help="ONNX Runtime threads (overrides the config)")
    p.add_argument("--realtime", action="store_true", help="replay at recording speed")
    p.add_argument("--quiet", action="store_true", help="no status line")
    p.set_defaults(run=_run)

    p = sub.add_parser("replay", help="the bundle's recording in ALWAYS-FULL mode against its expected poses")
    p.add_argument("bundle")
    p.add_argument("--threads", type=int, default=1)
    p.set_defaults(run=_replay)

    p = sub.add_parser("bench", help="ALWAYS-FULL vs KEYFRAME on HETER test sequences")
    p.add_argument("--bundle", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--sequences", type=int, default=24, help="HETER test sequences, spread over the split (0: all)")
    p.add_argument("--rates", default="30,60", help="output rates, Hz, comma-separated")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--config", help="YAML overriding runtime/default.yaml (both modes)")
    p.add_argument("--split", choices=("test", "train"), default="test",
                   help="HETER split (tune on train, report test; default test)")
    p.add_argument("--json", help="also write the report as JSON here")
    p.set_defaults(run=_bench)

    p = sub.add_parser("dbc", help="write the DBC describing the CAN output")
    p.add_argument("--out")
    p.set_defaults(run=_dbc)
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
