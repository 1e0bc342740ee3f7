"""`python -m quantize BUNDLE [--precision all|int8|static|w8a16|npu|fp16,...] [--split heter] ...`: add
variants that pass a paired statistical accuracy gate against FP32.

Exit codes: 0 every variant passed; 1 a variant failed the gate (the passing ones are
written); 2 bad input (one `error:` line).
"""
from __future__ import annotations

import logging
import sys

from common.cli import make_parser, run_cli


def _quantize(a) -> int:
    from .core import Options, quantize_bundle
    from .errors import GateError
    from .gate import Gate

    logging.getLogger("root").setLevel(logging.ERROR)  # ORT quantization tools log at INFO / WARNING
    options = Options(precision=a.precision, data=a.data, split=a.split, calibration_method=a.calibration_method,
                      calibration_sequences=a.calibration_sequences, calibration_frames=a.calibration_frames,
                      gate_sequences=a.gate_sequences, max_gate_sequences=a.max_gate_sequences,
                      gate=Gate(a.max_mpjpe_increase_mm, a.max_top1_drop, a.max_pa_mpjpe_increase_mm,
                                a.confidence, a.bootstrap_resamples, top1_bounds=a.top1_bounds),
                      max_float_layers=a.max_float_layers, repair=not a.no_repair, activations=a.activations,
                      weights=a.weights, weight_bits=a.weight_bits, quantize_ops=a.quantize_ops,
                      graphs=tuple(g.strip() for g in a.graphs.split(",") if g.strip()),
                      runs=a.runs, workers=a.workers, progress=not a.no_progress)
    try:
        quantize_bundle(a.bundle, options)
    except GateError as err:
        print(f"FAIL: {err}", file=sys.stderr)
        return 1
    return 0


# One example command line per verb, shown by its --help.
EXAMPLES = {
    '': 'python -m quantize out/demo/bundle --precision all --data data/heter_test_seed3 --split heter',
}


def main(argv=None) -> int:
    from .core import PRECISIONS
    from .variants import METHODS

    p, _ = make_parser("python -m quantize", __doc__, verbs=False)
    p.add_argument("bundle", help="bundle folder (from `python -m export bundle`); variants are added in place")
    p.add_argument("--precision", default="all",
                   help=f"one of {', '.join(PRECISIONS)} or a comma-separated list (default all)")
    p.add_argument("--data", default="data/synth", help="dataset root (default data/synth)")
    p.add_argument("--split", default="heter", help="split: train part calibrates, test part gates")
    p.add_argument("--calibration-method", choices=METHODS, default="minmax")
    p.add_argument("--calibration-sequences", type=int, default=4)
    p.add_argument("--calibration-frames", type=int, default=64, help="samples per graph at most (default 64)")
    p.add_argument("--gate-sequences", type=int, default=100,
                   help="held-out sequences of the gate's first look (default 100); an INCONCLUSIVE verdict "
                        "doubles them, up to the whole held-out split")
    p.add_argument("--workers", type=int, default=None,
                   help="threads running the gate's sequences (default: one per core)")
    p.add_argument("--max-gate-sequences", type=int, default=None,
                   help="at most this many held-out sequences in all (default: the whole split)")
    p.add_argument("--max-mpjpe-increase-mm", type=float, default=1.0)
    p.add_argument("--max-pa-mpjpe-increase-mm", type=float, default=None, help="default: the MPJPE allowance")
    p.add_argument("--max-top1-drop", type=float, default=1.0, help="percentage points (default 1)")
    p.add_argument("--confidence", type=float, default=0.95,
                   help="one-sided confidence of the non-inferiority bounds (default 0.95)")
    p.add_argument("--bootstrap-resamples", type=int, default=4000)
    p.add_argument("--top1-bounds", choices=("exact", "score"), default="exact",
                   help="Top-1 drop bounds: exact (Clopper-Pearson on both flip rates, Bonferroni; default) or "
                        "score (Tango's score interval: tighter, near-nominal rather than guaranteed coverage)")
    p.add_argument("--max-float-layers", type=int, default=4, help="layers the diagnosis may return to float")
    p.add_argument("--activations", choices=("mixed", "u8", "u16"), default="mixed",
                   help="static INT8 activations: mixed (8-bit, 16-bit where 8-bit noise is high; default), u8, u16")
    p.add_argument("--weights", choices=("per-channel", "per-tensor"), default="per-channel")
    p.add_argument("--weight-bits", type=int, choices=(7, 8), default=7,
                   help="7 (default): no U8S8 saturation on x86 CPUs without VNNI; 8: the full range")
    p.add_argument("--quantize-ops", choices=("all", "conv"), default="all",
                   help="all (default): every op QDQ, an integer graph; conv: only Conv, MatMul, Gemm")
    p.add_argument("--graphs", default="backbone,refiner,classifier",
                   help="graphs the variants quantize, comma-separated (default all three; the others stay FP32)")
    p.add_argument("--no-repair", action="store_true",
                   help="gate the variants as built: no 16-bit widening, no layer back to float, no FP32 graph")
    p.add_argument("--runs", type=int, default=50, help="timed runs per graph after warm-up (>= 50)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(run=_quantize)
    return run_cli(p, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
