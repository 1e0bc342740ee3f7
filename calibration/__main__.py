"""``python -m calibration <verb> ...``: convert, check, from-events.

Each verb is one entry in :data:`COMMANDS` (a function adding its sub-parser with
:func:`common.cli.add_verb`). Exit codes: 0 success, 2 bad input or usage (a
CalibrationError, an unreadable event file or a bad option; the message names the file
and field), 130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from common.cli import UsageError, add_verb, make_parser, run_cli

from .errors import CalibrationError


def _out_format(path: str, explicit: str | None) -> str:
    if explicit:
        return explicit
    p = Path(path)
    if p.suffix.lower() == ".json":
        return "json"
    if p.is_dir() or path.endswith("/"):
        return "ros"
    return "kalibr"


# --------------------------------------------------------------------------- convert

def _convert(args) -> int:
    from .formats import load_rig, save_rig

    rig = load_rig(args.input, args.source_format)
    written = save_rig(rig, args.output, _out_format(args.output, args.to))
    for p in written:
        print(p)
    return 0


def _register_convert(sub) -> None:
    p = add_verb(sub, "convert", _convert, "convert a stereo calibration between formats")
    p.add_argument("input", help="calibration file (format detected), ROS stem or folder")
    p.add_argument("output", help="file to write (ROS: <stem>_left/_right.yaml, or a folder)")
    p.add_argument("--to", choices=("kalibr", "opencv", "ros", "json"),
                   help="output format (default: json for .json, ros for a folder, else kalibr)")
    p.add_argument("--from", dest="source_format",
                   choices=("kalibr", "opencv", "ros", "json", "dsec"),
                   help="input format (default: detected)")


# --------------------------------------------------------------------------- check

def _check(args) -> int:
    from .formats import detect_format, load_file_rectification, load_rig
    from .summary import describe, format_description

    fmt = args.format or detect_format(args.file)
    rig = load_rig(args.file, fmt)
    file_rect = load_file_rectification(args.file, rig, fmt)
    if args.events:
        from events import read_events

        left, right = (read_events(p) for p in args.events)
        rig.check_events(left, right, args.file)
    d = describe(rig, file_rect)
    d["file"], d["format"] = str(args.file), fmt
    if args.json:
        print(json.dumps(d, indent=2))
    else:
        print(f"{args.file} ({fmt})")
        print(format_description(d))
    return 0


def _register_check(sub) -> None:
    p = add_verb(sub, "check", _check, "print intrinsics, field of view, baseline, rotation and "
                                       "rectification residual of a calibration")
    p.add_argument("file", help="calibration file (format detected)")
    p.add_argument("--format", choices=("kalibr", "opencv", "ros", "json", "dsec"))
    p.add_argument("--events", nargs=2, metavar=("LEFT", "RIGHT"),
                   help="event recordings whose sensor sizes must match the calibration")
    p.add_argument("--json", action="store_true", help="print JSON")


# --------------------------------------------------------------------------- from-events

def _from_events(args) -> int:
    from common.atomic import atomic_write_text
    from events import read_events

    from .formats import load_rig, save_rig
    from .from_events import calibrate_from_events, parse_board

    board = parse_board(args.board)
    if args.square <= 0:
        raise UsageError(f"--square must be positive, got {args.square}")
    out_format = _out_format(args.out, args.format)
    if args.k3 and out_format == "kalibr":
        raise UsageError("--k3: Kalibr radtan holds k1 k2 p1 p2 only; write --format opencv or "
                         "json to keep k3")
    streams = [read_events(path) for path in (args.left, args.right)]
    try:
        initial = load_rig(args.initial) if args.initial else None
        if initial is not None:
            initial.check_events(*streams, file=args.initial)
        rig, report = calibrate_from_events(
            streams[0], streams[1], board, args.square, model=args.model,
            fix_k3=not args.k3, time_offset_us=args.time_offset_us, initial=initial,
            progress=not args.no_progress)
    except CalibrationError as e:
        if e.file is None:
            raise e.located(f"{args.left} + {args.right}") from None
        raise
    written = save_rig(rig, args.out, out_format)
    if args.report:
        atomic_write_text(args.report, json.dumps(report.to_dict(), indent=2) + "\n")
    print(report.format())
    print("wrote " + ", ".join(str(p) for p in written))
    return 0


def _register_from_events(sub) -> None:
    p = add_verb(sub, "from-events", _from_events, "calibrate a stereo rig from two recordings "
                                                   "of a blinking checkerboard")
    p.add_argument("left", help="camera-0 event file (any format events.read_events reads)")
    p.add_argument("right", help="camera-1 event file")
    p.add_argument("--board", required=True, help="inner corners, columns x rows, e.g. 9x6")
    p.add_argument("--square", type=float, required=True, help="square side, mm")
    p.add_argument("--out", required=True, help="calibration file to write")
    p.add_argument("--format", choices=("kalibr", "opencv", "ros", "json"),
                   help="output format (default: json for .json, else kalibr)")
    p.add_argument("--model", choices=("radtan", "equidistant"), default="radtan")
    p.add_argument("--k3", action="store_true",
                   help="also estimate radtan k3 (Kalibr cannot store it)")
    p.add_argument("--time-offset-us", type=float, default=None,
                   help="known clock offset, t_left = t_right + offset (default: estimated)")
    p.add_argument("--initial", help="calibration whose intrinsics seed the solver")
    p.add_argument("--report", help="also write the report as JSON here")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


COMMANDS = {"convert": _register_convert, "check": _register_check,
            "from-events": _register_from_events}


def build_parser() -> argparse.ArgumentParser:
    parser, sub = make_parser("python -m calibration", "Stereo calibration tools (numpy + OpenCV).")
    for register in COMMANDS.values():
        register(sub)
    return parser


def main(argv=None) -> int:
    return run_cli(build_parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
