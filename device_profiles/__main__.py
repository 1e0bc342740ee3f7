"""Command line: `python -m device_profiles {list,profile,calibrate-host,host-report,make-int8}`."""
from __future__ import annotations

import argparse
import json
import sys

from common.atomic import atomic_write_text
from common.cli import EXIT_FAILED, add_verb, make_parser, run_cli


def _duty(text: str) -> tuple[float, float]:
    try:
        kf, rf = (float(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--duty-cycle expects KEYFRAME,REFINE fractions, got '{text}'") from None
    return kf, rf


def _list(args) -> int:
    from .schema import load_all

    for p in load_all():
        print(f"{p.name}: {p.display_name} [{p.kind}], {p.facts['process_node_nm'].value:g} nm")
        for u in p.units.values():
            peaks = ", ".join(f"{k} {f.value / 1e12:.3g} T ({f.provenance})" for k, f in u.peak_ops_per_s.items())
            print(f"    {u.name:<7} peak ops/s: {peaks}")
        for k in ("memory_bandwidth_gb_s", "ram_for_model_mb", "power_budget_w", "target_pose_rate_hz",
                  "latency_budget_ms", "sustained_thermal_factor"):
            f = p.facts[k]
            print(f"    {k:<26} {f.value:>10g}  {f.provenance:<9} {f.source}")
    return 0


def _profile(args) -> int:
    from .charts import write_charts
    from .profiler import cost_bundle, format_report, profile_pipeline
    from .schema import load_profile

    profile = load_profile(args.device)
    costs = cost_bundle(args.bundle, args.precision, args.frames, args.variant)
    report = profile_pipeline(costs, profile, unit=args.unit, precision=args.precision, duty_cycle=args.duty_cycle,
                              classifier_stride=args.classifier_stride)
    report["bundle"] = str(args.bundle)
    report["files"] = {g: f for g, (_, f) in costs.items()}
    print(format_report(report))
    if args.json:
        atomic_write_text(args.json, json.dumps(report, indent=2) + "\n")
        print(f"wrote {args.json}")
    if args.charts:
        for p in write_charts(report, args.charts):
            print(f"wrote {p}")
    return 0 if all(v["status"] == "PASS" for v in report["verdicts"]) or not args.strict else EXIT_FAILED


def _calibrate(args) -> int:
    from .host import calibrate_host

    calibrate_host(args.bundles, args.out)
    return 0


def _host_report(args) -> int:
    from .host import host_report

    rows = host_report(args.bundles, args.profile)
    if args.json:
        atomic_write_text(args.json, json.dumps(rows, indent=2) + "\n")
    return 0


def _make_int8(args) -> int:
    from .variants import make_int8_bundle

    print(f"wrote {make_int8_bundle(args.bundle, args.out)}")
    return 0


def main(argv=None) -> int:
    parser, sub = make_parser("python -m device_profiles", __doc__)
    add_verb(sub, "list", _list, "every profile with its key figures and their provenance")
    p = add_verb(sub, "profile", _profile, "latency, FPS, power and memory of a bundle on a device, with verdicts")
    p.add_argument("bundle")
    p.add_argument("--device", required=True, help="profile name (see `list`) or a YAML path")
    p.add_argument("--precision", default="fp32", choices=("fp32", "fp16", "int8"))
    p.add_argument("--variant", help="bundle variant to read the graphs from (e.g. int8_dynamic; default: the "
                                     "variant of --precision the quantize stage chose for the CPU, else the first)")
    p.add_argument("--unit", help="compute unit (default: the profile's unit for the precision)")
    p.add_argument("--duty-cycle", type=_duty, default=(1.0, 1.0), metavar="KEYFRAME,REFINE",
                   help="fractions of frames running the backbone and the refiner (default 1.0,1.0)")
    p.add_argument("--classifier-stride", type=int, default=8, help="classifier runs every S frames (default 8)")
    p.add_argument("--frames", type=int, help="classifier window T (default: the conformance vectors' T)")
    p.add_argument("--json", help="write the report as JSON")
    p.add_argument("--charts", help="folder for latency_by_op.png and budgets.png")
    p.add_argument("--strict", action="store_true", help="exit 1 when any verdict fails")
    p = add_verb(sub, "calibrate-host", _calibrate, "measure this machine and write the host profile")
    p.add_argument("--bundles", nargs="+", required=True, help="bundles (with int8/ variants where present)")
    p.add_argument("--out", help="profile path (default device_profiles/profiles/host.yaml)")
    p = add_verb(sub, "host-report", _host_report, "predicted against measured latency per bundle graph on this host")
    p.add_argument("--bundles", nargs="+", required=True)
    p.add_argument("--profile", default="host")
    p.add_argument("--json")
    p = add_verb(sub, "make-int8", _make_int8, "copy a bundle and add scratch int8/ graphs (static QDQ / dynamic)")
    p.add_argument("bundle")
    p.add_argument("--out", required=True)
    return run_cli(parser, argv)


if __name__ == "__main__":
    sys.exit(main())
