"""Command line for the runtime: `python -m runtime conformance DIR [--json OUT]`."""
from __future__ import annotations

import argparse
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


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m runtime", description=__doc__)
    sub = parser.add_subparsers(dest="verb", required=True)
    p = sub.add_parser("conformance", help="run a bundle's conformance vectors on ONNX Runtime CPU")
    p.add_argument("bundle", help="bundle folder (from `python -m export bundle`)")
    p.add_argument("--json", help="also write the results as JSON here")
    p.add_argument("--threads", type=int, default=1, help="ONNX Runtime intra-op threads (default 1)")
    p.set_defaults(run=_conformance)
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
