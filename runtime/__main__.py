"""Command line for the runtime.

    python -m runtime conformance DIR [--json OUT]
    python -m runtime run --bundle DIR --left L --right R [--variant NAME|auto] [--mode keyframe|full]
                          [--out poses.jsonl] [--csv poses.csv] [--can INTERFACE:CHANNEL] [--config YAML]
                          (L, R: event files, or live inputs: fifo:PATH, -, tcp://HOST:PORT,
                           tcp-listen://HOST:PORT, follow:PATH; see runtime/live.py)
    python -m runtime replay DIR          # the bundle's recording in ALWAYS-FULL mode against expected.npz
    python -m runtime bench --bundle DIR --data DIR [--sequences N] [--rates 30,60] [--variant NAME|auto]
    python -m runtime sweep --bundle DIR --data DIR --grid YAML [--split train] [--sequences N] [--rates 30,60]
    python -m runtime headroom --bundle DIR --data DIR [--sequences N] [--rates 30,60] [--ratios 3,5]
    python -m runtime soak --bundle DIR --sequence SEQ [--minutes 60] [--speed 2] [--realtime FROM:TO]
    python -m runtime dbc [--out FILE]    # write the CAN description (runtime/egoev_hands.dbc)

Every verb that opens a bundle checks each file's sha256 against the manifest first and
refuses a mismatch naming the file (`--no-verify` skips that, with a warning). `--variant`
picks the graphs: a variant name, or `auto` for the quantize stage's choice for the unit
the execution provider runs on (default fp32).

Exit codes: 0 done; 1 a check failed (conformance, replay); 2 bad input (one `error:` line;
for `run` also a recording from which no frame came out); 130 interrupted (`run` stops at
the next frame, closes its outputs and prints the summary first).
"""
from __future__ import annotations

import json
import logging
import sys
from pathlib import Path

from common.cli import UsageError, add_verb, make_parser, resolution_arg, run_cli


def _providers(args) -> tuple[str, ...]:
    return tuple(p.strip() for p in args.providers.split(",") if p.strip())


def _conformance(args) -> int:
    from .conformance import format_rows, run_conformance, write_json

    rows = run_conformance(args.bundle, threads=args.threads, verify_files=not args.no_verify)
    print(format_rows(rows))
    if args.json:
        write_json(rows, args.json)
    return 0 if all(r.passed for r in rows) else 1


def _check_two_views(left: str, right: str, force: bool) -> None:
    """Both views from one camera triangulate to nonsense with no error of their own: refused
    (a warning with --force) when the two files are one, or hold the same bytes."""
    from common import file_sha256, same_file

    why = None
    if same_file(left, right):
        why = "are the same file"
    elif Path(left).is_file() and Path(right).is_file() and Path(left).stat().st_size == Path(right).stat().st_size \
            and file_sha256(left) == file_sha256(right):
        why = "hold identical events"
    if why is None:
        return
    message = f"{right}: --left {left} and --right {right} {why}; the 3D joints would be meaningless"
    if not force:
        raise UsageError(message + " (--force runs anyway)")
    print(f"warning: {message}", file=sys.stderr)


def _run(args) -> int:
    import signal

    from bundle import open_bundle

    from .config import load_config
    from .pipeline import Pipeline
    from .runner import input_warnings, run_stream
    from .sinks import SinkSet, open_sinks
    from .sources import FileSource
    from events.transports import is_live

    live = [is_live(v) for v in (args.left, args.right)]
    if live[0] != live[1]:
        raise UsageError(f"--left {args.left} --right {args.right}: both views must be files, or both live inputs")
    if not live[0]:
        _check_two_views(args.left, args.right, args.force)
    elif args.left == args.right and args.left != "-" and not args.force:
        raise UsageError(f"{args.right}: --left and --right name the same input (--force runs anyway)")
    elif args.left == args.right == "-":
        raise UsageError("--left - --right -: standard input can carry one view only")
    over = {"threads": args.threads} if args.threads else {}
    if args.rate is not None:
        if not args.rate > 0:
            raise UsageError(f"--rate {args.rate}: must be > 0 Hz")
        over["rate_hz"] = args.rate
    config = args.config
    if config is None:  # a plan recorded in the bundle (`device_profiles plan --write`) is its default
        from bundle import planned_config

        config = planned_config(args.bundle)
        if config is not None:
            print(f"config: {config} (the plan recorded in the bundle; --config overrides it)", file=sys.stderr)
    cfg = load_config(config, **over)
    bundle = open_bundle(args.bundle, args.variant, threads=cfg.threads, providers=_providers(args),
                         verify_files=not args.no_verify)
    pipe = Pipeline(bundle, cfg, args.mode)
    targets = [(k, t) for k, t in (("jsonl", args.out), ("csv", args.csv), ("can", args.can)) if t]
    common = dict(rate_hz=cfg.rate_hz, time_offset_us=bundle.rig.time_offset_us,
                  max_events_per_view=cfg.load["max_events_per_view"], silent_us=cfg.load["silent_us"])
    if live[0]:
        from .live import LiveSource

        settings = cfg.live if args.idle_timeout is None else {**cfg.live, "idle_timeout_s": args.idle_timeout}
        source = LiveSource(args.left, args.right, bundle.width, bundle.height, pipe.dt_us, format=args.format,
                            resolution=args.resolution or tuple(bundle.rig.cam0.resolution), live=settings, **common)
    else:
        source = FileSource(args.left, args.right, bundle.width, bundle.height, pipe.dt_us,
                            resolution=tuple(bundle.rig.cam0.resolution), file_resolution=args.resolution,
                            rescale=args.rescale_events, realtime=args.realtime, **common)
    with source:
        # An output may not overwrite an input: the files read, pipes and followed files included.
        files = tuple(v.partition(":")[2] if v.startswith(("fifo:", "follow:")) else v for v in (args.left, args.right)
                      if v != "-" and not v.startswith(("tcp://", "tcp-listen://")))
        sinks = open_sinks(targets, inputs=files)
        # Ctrl-C ends the run at the next frame: every sink flushed and closed, the summary printed.
        interrupted = []
        previous = signal.signal(signal.SIGINT, lambda *_: interrupted.append(True))
        try:
            with SinkSet(sinks) as sink_set:
                summary = run_stream(pipe, source, sink_set, status=None if args.quiet else sys.stderr,
                                     stop=lambda: bool(interrupted))
        finally:
            signal.signal(signal.SIGINT, previous)
    print(json.dumps(summary, indent=2))
    for line in input_warnings(summary, (args.left, args.right)):
        print(f"warning: {line}", file=sys.stderr)
    if summary["ended_by"] == "interrupted":
        return 130
    if not summary["frames"]:
        print(f"error: no frame came out of {args.left} and {args.right}"
              + (f" ({summary['input_error']})" if summary["input_error"] else ""), file=sys.stderr)
        return 2
    return 0


def _replay(args) -> int:
    from .replay import format_replay, replay_recording

    rows = replay_recording(args.bundle, threads=args.threads, variant=args.variant, verify_files=not args.no_verify)
    print(format_replay(rows))
    if args.variant != "fp32":
        print(f"variant {args.variant}: compared with FP32's PyTorch poses and tolerances (informational)")
        return 0
    return 0 if all(r.passed for r in rows) else 1


def _bench(args) -> int:
    from .bench import format_bench, run_bench
    from .util import atomic_write_text

    rates = tuple(float(r) for r in args.rates.split(","))
    report = run_bench(args.bundle, args.data, args.sequences, rates, args.threads, args.config, args.split,
                       variant=args.variant, verify_files=not args.no_verify, offset=args.sequence_offset)
    print(format_bench(report))
    if args.json:
        atomic_write_text(args.json, json.dumps(report, indent=2, default=float) + "\n")
    return 0


def _sweep(args) -> int:
    from .bench import format_sweep, load_grid, run_sweep
    from .util import atomic_write_text

    report = run_sweep(args.bundle, args.data, load_grid(args.grid), args.sequences,
                       tuple(float(r) for r in args.rates.split(",")), args.threads, args.split)
    print(format_sweep(report))
    if args.json:
        atomic_write_text(args.json, json.dumps(report, indent=2, default=float) + "\n")
    return 0


def _headroom(args) -> int:
    from .headroom import format_headroom, run_headroom
    from .util import atomic_write_text

    try:
        ratios = tuple(float(r) for r in args.ratios.split(",")) if args.ratios else None
    except ValueError:
        raise UsageError(f"--ratios {args.ratios}: expected comma-separated numbers") from None
    if ratios and not all(r >= 1 for r in ratios):  # NaN fails too
        raise UsageError(f"--ratios {args.ratios}: a frames/s ratio is a number of at least 1")
    report = run_headroom(args.bundle, args.data, args.sequences, tuple(float(r) for r in args.rates.split(",")),
                          ratios, args.threads, args.split, args.sequence_offset,
                          progress=lambda line: print(line, file=sys.stderr))
    print(format_headroom(report))
    if args.json:
        atomic_write_text(args.json, json.dumps(report, indent=2, default=float) + "\n")
    return 0


def _soak(args) -> int:
    from bundle import open_bundle

    from .soak import run_soak

    bundle = open_bundle(args.bundle, args.variant, threads=args.threads, verify_files=not args.no_verify)
    realtime = None
    if args.realtime:
        a, _, b = args.realtime.partition(":")
        try:
            realtime = (float(a), float(b))
        except ValueError:
            raise UsageError(f"--realtime {args.realtime}: expected FROM_MIN:TO_MIN") from None
    report = run_soak(bundle, Path(args.sequence), args.minutes, args.speed, realtime, Path(args.out),
                      config=args.config, mode=args.mode, bucket_s=args.bucket_s,
                      progress=lambda line: print(line, file=sys.stderr))
    v = report["verdict"]
    print(f"RSS growth {v['rss_growth_mb']:+.2f} MiB, p99 last/first x{v['p99_last_over_first']}, "
          f"frames unaccounted {v['frames_unaccounted']}; wrote {args.out}/report.md")
    return 0 if v["rss_ok"] and v["p99_ok"] and v["frames_ok"] else 1


def _dbc(args) -> int:
    from .can_codec import DBC_PATH, dbc_text
    from .util import atomic_write_text

    atomic_write_text(args.out or DBC_PATH, dbc_text())
    print(f"wrote {args.out or DBC_PATH}")
    return 0


def _bundle_options(p, variant_help: str) -> None:
    p.add_argument("--variant", default="fp32", help=variant_help)
    p.add_argument("--no-verify", action="store_true", help="skip the sha256 check of the bundle's files (warns)")


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'conformance': 'python -m runtime conformance out/demo/bundle --json out/conformance.json',
    'run': 'python -m runtime run --bundle out/demo/bundle --left left.raw --right right.raw --out poses.jsonl --csv poses.csv',
    'replay': 'python -m runtime replay out/demo/bundle',
    'bench': 'python -m runtime bench --bundle out/bundles/small --data data/heter_test_seed3 --sequences 48 --rates 30,60',
    'sweep': 'python -m runtime sweep --bundle out/bundles/small --data data/synth --grid runtime/sweep.yaml --split train',
    'headroom': 'python -m runtime headroom --bundle out/bundles/small --data data/heter_test_seed3 --sequences 0',
    'soak': 'python -m runtime soak --bundle out/bundles/small --sequence data/heter_test_seed3/sequences/p01_g00_r0_low --minutes 60',
    'dbc': 'python -m runtime dbc --out egoev.dbc',
}


def main(argv=None) -> int:
    logging.basicConfig(format="warning: %(message)s", level=logging.WARNING)
    parser, verbs = make_parser("python -m runtime", __doc__)
    p = add_verb(verbs, "conformance", _conformance, "run every variant's conformance vectors on ONNX Runtime CPU")
    p.add_argument("bundle", help="bundle folder (from `python -m export bundle`)")
    p.add_argument("--json", help="also write the results as JSON here")
    p.add_argument("--threads", type=int, default=1, help="ONNX Runtime intra-op threads (default 1)")
    p.add_argument("--no-verify", action="store_true", help="skip the sha256 check of the bundle's files (warns)")

    p = add_verb(verbs, "run", _run, "poses from a stereo pair of event files")
    p.add_argument("--bundle", required=True)
    p.add_argument("--left", required=True,
                   help="camera-0 events: a file (any events/ format), or a live input: fifo:PATH, - (stdin), "
                        "tcp://HOST:PORT, tcp-listen://HOST:PORT, follow:PATH")
    p.add_argument("--right", required=True, help="camera-1 events, as --left")
    p.add_argument("--format", choices=("evt3", "evt2", "evt21", "evt21_legacy", "dat"),
                   help="live inputs: the encoding of a stream that comes without a %% header")
    p.add_argument("--idle-timeout", type=float, metavar="S",
                   help="live inputs: end when no bytes came for S seconds (default: the config's live.idle_timeout_s)")
    p.add_argument("--force", action="store_true", help="run even when both views are one file or hold identical events")
    _bundle_options(p, "graphs to run: a variant name, or auto (the manifest's choice for the provider's unit); "
                       "default fp32")
    p.add_argument("--providers", default="cpu",
                   help="ONNX Runtime execution providers in order, e.g. qnn,cpu (default cpu; missing ones fall back)")
    p.add_argument("--mode", choices=("keyframe", "full"), default=None, help="default: the config's mode")
    p.add_argument("--out", help="JSONL output (one record per frame, flushed)")
    p.add_argument("--csv", help="CSV output")
    p.add_argument("--can", help="CAN output, INTERFACE:CHANNEL (python-can), e.g. virtual:vcan0")
    p.add_argument("--config", help="YAML overriding runtime/default.yaml")
    p.add_argument("--rate", type=float, help="output rate, Hz (overrides the config)")
    p.add_argument("--threads", type=int, help="ONNX Runtime threads (overrides the config)")
    p.add_argument("--realtime", action="store_true", help="replay at recording speed")
    p.add_argument("--resolution", type=resolution_arg, metavar="WxH",
                   help="the event files' sensor size, overriding what they state")
    p.add_argument("--rescale-events", action="store_true",
                   help="map events of another sensor size onto the calibrated one instead of refusing them")
    p.add_argument("--quiet", action="store_true", help="no status line")

    p = add_verb(verbs, "replay", _replay, "the bundle's recording in ALWAYS-FULL mode against its expected poses")
    p.add_argument("bundle")
    p.add_argument("--threads", type=int, default=1)
    _bundle_options(p, "graphs to replay (default fp32; another variant is compared informationally)")

    p = add_verb(verbs, "bench", _bench, "ALWAYS-FULL vs KEYFRAME on HETER test sequences, FP32 beside a variant")
    p.add_argument("--bundle", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--sequences", type=int, default=48, help="HETER test sequences, spread over the split (0: all)")
    p.add_argument("--sequence-offset", type=int, default=0,
                   help="shift the spread picks this many sequences on (other sequences than another run's)")
    p.add_argument("--rates", default="30,60", help="output rates, Hz, comma-separated")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--config", help="YAML overriding runtime/default.yaml (both modes)")
    p.add_argument("--split", choices=("test", "train"), default="test",
                   help="HETER split (tune on train, report test; default test)")
    p.add_argument("--json", help="also write the report as JSON here")
    _bundle_options(p, "a variant measured beside FP32, interleaved (auto: the CPU choice; default fp32 alone)")

    p = add_verb(verbs, "sweep", _sweep, "KEYFRAME under several scheduler settings against one ALWAYS-FULL run")
    p.add_argument("--bundle", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--grid", required=True, help="YAML: setting name -> runtime-config overrides (runtime/sweep.yaml)")
    p.add_argument("--sequences", type=int, default=48, help="HETER sequences, spread over the split (0: all)")
    p.add_argument("--rates", default="30,60", help="output rates, Hz, comma-separated")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--split", choices=("test", "train"), default="train", help="HETER split (default train: tune there)")
    p.add_argument("--json", help="also write the results as JSON here")

    p = add_verb(verbs, "headroom", _headroom, "MPJPE and Top-1 of REFINE-and-hold schedules at a frames/s ratio: a "
                                               "perfect pose-change sensor, hindsight, a clock (can tuning reach a "
                                               "goal?), and ALWAYS-FULL's Top-1 at the classifier's other phases")
    p.add_argument("--bundle", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--sequences", type=int, default=48, help="HETER sequences, spread over the split (0: all)")
    p.add_argument("--sequence-offset", type=int, default=0)
    p.add_argument("--rates", default="30,60", help="output rates, Hz, comma-separated")
    p.add_argument("--ratios", help="frames/s ratios against ALWAYS-FULL, comma-separated (default: each rate's "
                                    "goal in runtime bench, x3 at 30 Hz and x5 at 60 Hz)")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--split", choices=("test", "train"), default="test")
    p.add_argument("--json", help="also write the report as JSON here")

    p = add_verb(verbs, "soak", _soak, "the runtime on a long live stream (looped over loopback TCP): RSS and "
                                       "latency against stream time")
    p.add_argument("--bundle", required=True)
    p.add_argument("--sequence", required=True, help="a sequence folder (left.raw, right.raw) to loop")
    p.add_argument("--minutes", type=float, default=60.0, help="stream time to play, minutes (default 60)")
    p.add_argument("--speed", type=float, default=2.0, help="x recording speed (default 2)")
    p.add_argument("--realtime", metavar="FROM:TO", help="play at x1 between these minutes of stream time")
    p.add_argument("--bucket-s", type=float, default=60.0, help="stream seconds per row of the report (default 60)")
    p.add_argument("--out", default="out/soak", help="report folder (default out/soak)")
    p.add_argument("--config", help="YAML overriding runtime/default.yaml")
    p.add_argument("--mode", choices=("keyframe", "full"), default=None)
    p.add_argument("--threads", type=int, default=1)
    _bundle_options(p, "graphs to run (default fp32)")

    p = add_verb(verbs, "dbc", _dbc, "write the DBC describing the CAN output")
    p.add_argument("--out")
    return run_cli(parser, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
