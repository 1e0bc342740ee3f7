"""Command line for the model stage: `python -m model {complexity,bench} ...`."""
from __future__ import annotations

import argparse
import json
import sys


def _complexity(args) -> int:
    from . import create_model
    from .complexity import complexity_report, format_report

    report = complexity_report(create_model(args.config, seed=0), frames=args.frames)
    print(json.dumps(report, indent=2) if args.json else format_report(report))
    return 0


def _bench(args) -> int:
    from .bench import run_bench

    return run_bench(args.configs, repeat=args.repeat)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m model", description=__doc__)
    sub = parser.add_subparsers(dest="verb", required=True)
    p = sub.add_parser("complexity", help="parameters, MACs and FLOPs per module beside the paper's Table VI")
    p.add_argument("--config", default="paper", help="config name or YAML path (default: paper)")
    p.add_argument("--frames", type=int, default=32, help="classifier window length T (default: 32)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(run=_complexity)
    p = sub.add_parser("bench", help="CPU latency of forward and forward+backward per config")
    p.add_argument("--configs", nargs="+", default=["tiny", "small"], help="configs to time (default: tiny small)")
    p.add_argument("--repeat", type=int, default=5)
    p.set_defaults(run=_bench)
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
