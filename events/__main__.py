"""``python -m events <verb> ...``.

Each verb is one entry in :data:`COMMANDS`: a function that adds its
sub-parser and sets ``func`` (called with the parsed args, returns an exit
code). Add a verb (``info``, ``convert``, ...) by writing such a function and
adding it to the dict; imports heavy for a verb belong inside its ``func``.
"""

from __future__ import annotations

import argparse
import json
import sys


def _bench(args) -> int:
    from . import bench

    result = bench.run(n_events=args.events, repeat=args.repeat, warmup=args.warmup)
    print(json.dumps(result, indent=2) if args.json else bench.format_report(result))
    return 0


def _register_bench(sub) -> None:
    p = sub.add_parser("bench", help="LNES throughput on one core (Mev/s)")
    p.add_argument("--events", type=int, default=1_500_000,
                   help="events in the 33 ms synthetic window (default 1.5 M)")
    p.add_argument("--repeat", type=int, default=20, help="timed runs per mode (p50 reported)")
    p.add_argument("--warmup", type=int, default=3, help="untimed runs per mode first")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=_bench)


COMMANDS = {"bench": _register_bench}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m events",
                                     description="Event-camera data tools (numpy only).")
    sub = parser.add_subparsers(dest="verb", required=True)
    for register in COMMANDS.values():
        register(sub)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
