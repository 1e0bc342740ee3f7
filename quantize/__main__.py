"""`python -m quantize BUNDLE [--precision int8|fp16|all] [--split heter] ...`: add gated variants.

Exit codes: 0 every variant passed; 1 a variant failed the gate (the passing ones are
written); 2 bad input (one `error:` line).
"""
from __future__ import annotations

import logging
import sys

from common.cli import make_parser, run_cli


def _quantize(a) -> int:
    from .core import Gate, Options, quantize_bundle
    from .errors import GateError

    logging.getLogger("root").setLevel(logging.ERROR)  # ORT quantization tools log at INFO / WARNING
    options = Options(precision=a.precision, data=a.data, split=a.split, calibration_method=a.calibration_method,
                      calibration_sequences=a.calibration_sequences, calibration_frames=a.calibration_frames,
                      gate_sequences=a.gate_sequences,
                      gate=Gate(a.max_mpjpe_increase_mm, a.max_top1_drop), max_float_layers=a.max_float_layers,
                      runs=a.runs, progress=not a.no_progress)
    try:
        quantize_bundle(a.bundle, options)
    except GateError as err:
        print(f"FAIL: {err}", file=sys.stderr)
        return 1
    return 0


def main(argv=None) -> int:
    from .core import PRECISIONS
    from .variants import METHODS

    p, _ = make_parser("python -m quantize", __doc__, verbs=False)
    p.add_argument("bundle", help="bundle folder (from `python -m export bundle`); variants are added in place")
    p.add_argument("--precision", choices=sorted(PRECISIONS), default="all")
    p.add_argument("--data", default="data/synth", help="dataset root (default data/synth)")
    p.add_argument("--split", default="heter", help="split: train part calibrates, test part gates")
    p.add_argument("--calibration-method", choices=METHODS, default="minmax")
    p.add_argument("--calibration-sequences", type=int, default=4)
    p.add_argument("--calibration-frames", type=int, default=64, help="samples per graph at most (default 64)")
    p.add_argument("--gate-sequences", type=int, default=100,
                   help="held-out sequences the gate runs (default 100: Top-1 in 1-point steps)")
    p.add_argument("--max-mpjpe-increase-mm", type=float, default=1.0)
    p.add_argument("--max-top1-drop", type=float, default=1.0, help="percentage points (default 1)")
    p.add_argument("--max-float-layers", type=int, default=4, help="layers the diagnosis may return to float")
    p.add_argument("--runs", type=int, default=50, help="timed runs per graph after warm-up (>= 50)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(run=_quantize)
    return run_cli(p, argv)


if __name__ == "__main__":
    sys.exit(main())
