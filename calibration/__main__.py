"""``python -m calibration <verb> ...``: convert, check, from-events.

Each verb is one entry in :data:`COMMANDS` (a function adding its sub-parser with
:func:`common.cli.add_verb`). Exit codes: 0 success, 2 bad input or usage (a
CalibrationError, an unreadable event file or a bad option; the message names the file,
the field and the format tried), 130 interrupted. What a reader inferred rather than read
(T's unit, derived extrinsics, a resolution from the option) is printed as ``note:``
lines; ``check`` prints ``warning:`` lines (stderr) for suspicious but usable values.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from common.cli import UsageError, add_verb, make_parser, resolution_arg, run_cli
from common.outputs import check_output_file

from .errors import CalibrationError
from .formats import FORMATS


def _out_format(path: str, explicit: str | None) -> str:
    if explicit:
        return explicit
    if Path(path).suffix.lower() == ".json":
        return "json"
    if _is_folder(path):
        return "ros"
    return "kalibr"


def _is_folder(path: str) -> bool:
    return Path(path).is_dir() or path.endswith(("/", "\\"))


def _cameras(text: str):
    parts = str(text).split(",")
    if len(parts) != 2 or not all(p.strip().isdigit() for p in parts):
        raise argparse.ArgumentTypeError(f"cameras must be two indices I,J, e.g. 2,3, got "
                                         f"{text!r}")
    return int(parts[0]), int(parts[1])


def _add_read_options(p) -> None:
    """Options that tell a reader what a file leaves out."""
    p.add_argument("--resolution", type=resolution_arg, metavar="WxH",
                   help="image size for files that hold none (OpenCV stereo output); a file "
                        "that has one must agree")
    p.add_argument("--cameras", type=_cameras, metavar="I,J",
                   help="the stereo pair in a file of more cameras (basalt / TUM-VIE: 2,3; "
                        "Kalibr and DSEC: camI, camJ)")


def _source(files: list[str]):
    if len(files) > 2:
        raise UsageError(f"at most two calibration files (OpenCV intrinsics + extrinsics, or a "
                         f"ROS left + right), got {len(files)}")
    return files[0] if len(files) == 1 else tuple(files)


def _read(args, files: list[str], fmt=None):
    from .formats import read_rig

    return read_rig(_source(files), fmt, resolution=args.resolution, cameras=args.cameras)


def _print_notes(found) -> None:
    for note in found.notes:
        print(f"note: {note}", file=sys.stderr)


# --------------------------------------------------------------------------- convert

def _convert(args) -> int:
    from .formats import ros_paths, save_rig

    found = _read(args, args.inputs, args.source_format)
    out_format = _out_format(args.output, args.to)
    # A ROS pair named by its left file is read from both files; each target written is
    # checked against every file read, so a forgotten output cannot land on an input.
    targets = ros_paths(args.output) if out_format == "ros" and not _is_folder(args.output) else [args.output]
    for target in targets:
        check_output_file(target, [*found.files, *args.inputs], option="output")
    _print_notes(found)
    written = save_rig(found.rig, args.output, out_format)
    for p in written:
        print(p)
    return 0


def _register_convert(sub) -> None:
    p = add_verb(sub, "convert", _convert, "convert a stereo calibration between formats")
    p.add_argument("inputs", nargs="+", metavar="INPUT",
                   help="calibration file (format detected), ROS stem or folder; two files "
                        "for an OpenCV intrinsics + extrinsics pair")
    p.add_argument("output", help="file to write (ROS: <stem>_left/_right.yaml, or a folder)")
    p.add_argument("--to", choices=("kalibr", "opencv", "ros", "json"),
                   help="output format (default: json for .json, ros for a folder, else kalibr)")
    p.add_argument("--from", dest="source_format", choices=FORMATS,
                   help="input format (default: detected)")
    _add_read_options(p)


# --------------------------------------------------------------------------- check

def _check(args) -> int:
    from .formats import load_file_rectification
    from .summary import describe, format_description, rig_problems

    found = _read(args, args.files, args.format)
    rig, where = found.rig, _source(args.files)
    name = " + ".join(args.files)
    warnings = rig_problems(rig, name)
    file_rect = load_file_rectification(where, rig, found.format)
    if args.events:
        from events import read_events

        left, right = (read_events(p, resolution=args.events_resolution) for p in args.events)
        rig.check_events(left, right, name)
    d = describe(rig, file_rect)
    d["file"], d["format"] = name, found.format
    d["notes"] = list(found.notes)
    d["warnings"] = [str(w) for w in warnings]
    for w in warnings:
        print(f"warning: {w}", file=sys.stderr)
    if args.json:
        print(json.dumps(d, indent=2))
    else:
        print(f"{name} ({found.format})")
        for note in found.notes:
            print(f"note: {note}")
        print(format_description(d))
    return 0


def _register_check(sub) -> None:
    p = add_verb(sub, "check", _check, "print intrinsics, field of view, baseline, rotation and "
                                       "rectification residual of a calibration")
    p.add_argument("files", nargs="+", metavar="FILE",
                   help="calibration file (format detected); two files for an OpenCV "
                        "intrinsics + extrinsics pair or a ROS left + right")
    p.add_argument("--format", choices=FORMATS)
    p.add_argument("--events", nargs=2, metavar=("LEFT", "RIGHT"),
                   help="event recordings whose sensor sizes must match the calibration")
    p.add_argument("--events-resolution", type=resolution_arg, metavar="WxH",
                   help="sensor size of the --events files when they do not say")
    p.add_argument("--json", action="store_true", help="print JSON")
    _add_read_options(p)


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
    streams = [read_events(path, resolution=args.resolution) for path in (args.left, args.right)]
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
    p.add_argument("--resolution", type=resolution_arg, metavar="WxH",
                   help="sensor size of the event files when they do not say (events info "
                        "shows what they imply)")
    p.add_argument("--report", help="also write the report as JSON here")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


COMMANDS = {"convert": _register_convert, "check": _register_check,
            "from-events": _register_from_events}


def build_parser() -> argparse.ArgumentParser:
    parser, sub = make_parser("python -m calibration", "Stereo calibration tools (numpy + OpenCV).")
    for register in COMMANDS.values():
        register(sub)
    return parser


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'convert': 'python -m calibration convert camchain.yaml rig.json',
    'check': 'python -m calibration check camchain.yaml --events left.raw right.raw',
    'from-events': 'python -m calibration from-events left.raw right.raw --board 9x6 --square 25 --out rig.yaml',
}


def main(argv=None) -> int:
    return run_cli(build_parser(), argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
