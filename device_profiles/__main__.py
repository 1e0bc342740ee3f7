"""Command line: `python -m device_profiles {list,profile,fit,plan,zoo,calibrate-host,host-report,make-int8}`."""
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


def _dims(text: str) -> dict:
    out = {}
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, sep, value = part.partition("=")
        if not sep or not name.strip():
            raise argparse.ArgumentTypeError(f"--dims expects name=value[,name=value], got '{text}'")
        try:
            out[name.strip()] = int(value)
        except ValueError:
            raise argparse.ArgumentTypeError(f"--dims: '{value}' is not an integer (in '{text}')") from None
    return out


def _profile(args) -> int:
    from pathlib import Path

    from .charts import write_charts
    from .costs import graph_cost
    from .profiler import cost_bundle, cost_model, format_report, mark_unknown, profile_pipeline
    from .schema import load_profile

    profile = load_profile(args.device)  # an unknown device fails first, naming it
    target = Path(args.model)
    dims = {}
    for d in args.dims or []:
        dims.update(d)
    warnings, unknown = [], None
    if args.device == "host" and not args.no_host_check:
        from .host import check_host, format_check, refit_host

        check = check_host(profile.path)
        lines = format_check(check).splitlines()
        # Its warnings travel in the report, beside the verdicts they concern.
        print("\n".join(line for line in lines if not line.startswith("warning: ")))
        warnings = [line.removeprefix("warning: ") for line in lines if line.startswith("warning: ")]
        if check["differs"] and args.refit_host:
            refit_host(check)
            print(f"refitted {profile.path} from the probe")
            profile = load_profile(args.device)
        elif check["differs"]:
            unknown = "the host profile describes another machine (" + "; ".join(check["differs"]) + ")"
    cost_fn = graph_cost
    if profile.kind == "host":  # a host profile is fitted to the graphs ONNX Runtime runs here
        from .host import ort_cost as cost_fn
    if target.is_dir():
        frames = args.frames or dims.get("frames")
        precision = args.precision or "fp32"
        costs = cost_bundle(target, precision, frames, args.variant, cost_fn)
        kind = "bundle"
    else:
        if args.variant:
            raise ValueError(f"{target}: --variant applies to bundles; this is a file")
        costs = cost_model(target, args.precision, dims, cost_fn)
        precision = args.precision or next(iter(costs.values()))[0].precision
        kind = "model"
    profile = profile.for_runtime(args.runtime)
    report = profile_pipeline(costs, profile, unit=args.unit, precision=precision, duty_cycle=args.duty_cycle,
                              classifier_stride=args.classifier_stride)
    report[kind] = str(target)
    report["files"] = {g: f for g, (_, f) in costs.items()}
    report["warnings"] = warnings
    if unknown:
        mark_unknown(report, unknown)
    print(format_report(report))
    if args.json:
        atomic_write_text(args.json, json.dumps(report, indent=2) + "\n")
        print(f"wrote {args.json}")
    if args.charts:
        for p in write_charts(report, args.charts):
            print(f"wrote {p}")
    return 0 if all(v["status"] == "PASS" for v in report["verdicts"]) or not args.strict else EXIT_FAILED


def _fit(args) -> int:
    from pathlib import Path

    import yaml

    from . import measured
    from .fit import cross_validate, error_summary, fit_profile, format_fit, format_groups, select
    from .schema import PROFILE_DIR, load_profile

    if args.measurements is None and not args.ort_profile:
        args.measurements = [str(p) for p in sorted(measured.DB_DIR.glob("*.csv"))]
    args.measurements = args.measurements or []
    rows = []
    for f in args.measurements:
        rows += measured.read(f)
    for prof_json in args.ort_profile or []:
        if not (args.ort_onnx and args.ort_unit and args.ort_precision):
            raise ValueError(f"{prof_json}: an ONNX Runtime profile needs --ort-onnx, --ort-unit and --ort-precision")
        rows += measured.read_ort_profile(prof_json, args.ort_onnx, args.ort_device_label or args.device, args.ort_unit,
                                          args.ort_precision, profile=args.device)
    files = list(args.measurements) + list(args.ort_profile or [])
    if not rows:
        raise ValueError("no measurements given (--measurements FILE... or --ort-profile)")
    holdout = [h for h in (args.holdout or "").split(",") if h]
    prof0 = load_profile(args.device)  # the priors, before this fit
    data, fits = fit_profile(args.device, rows, files, unit=args.unit, runtime=args.runtime,
                             fraction=args.holdout_fraction, seed=args.seed, holdout=holdout or None,
                             tune=not args.no_tune)
    print(format_fit(args.device, fits))
    out = Path(args.out) if args.out else PROFILE_DIR / f"{args.device}.yaml"
    report = {"device": args.device, "files": files, "units": {}}
    for u, f in fits.items():
        report["units"][u] = {"train_models": f.train, "held_out_models": f.held_out, "held_out": f.rows_held,
                              "train": f.rows_train, "held_out_error": error_summary(f.rows_held),
                              "train_error": error_summary(f.rows_train)}
    if args.cv:
        from .zoo import family

        sel = select(rows, args.device, args.unit, args.runtime, log=lambda *_: None)
        for u in fits:
            for by, group in (("model", None), ("family", family)):
                cv = cross_validate(sel[u], prof0, u, fits[u].prior_weight, fits[u].schedule, group=group)
                e = error_summary(cv)
                report["units"][u][f"leave_one_{by}_out"] = {"rows": cv, "error": e}
                print(f"{args.device}/{u} leave-one-{by}-out ({fits[u].schedule}): {e['n']} measurements, median "
                      f"|error| {e['median_abs_error_pct']:.1f} %, worst x{e['worst_factor']:.2f}, {e['within_1_5x']}/"
                      f"{e['n']} within 1.5x, {e['within_25pct']}/{e['n']} within 25 %")
                if by == "family":
                    print(format_groups(cv))
    if not args.dry_run:
        header = (f"# {data['display_name']}: device profile (see device_profiles/schema.py for the layout).\n"
                  f"# Units {', '.join(fits)} fitted by `python -m device_profiles fit` to {', '.join(files)}.\n")
        atomic_write_text(out, header + yaml.safe_dump(data, sort_keys=False, width=120))
        print(f"wrote {out}")
    if args.json:
        atomic_write_text(args.json, json.dumps(report, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0


def _rates(text: str) -> tuple[float, ...]:
    try:
        rates = tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"--rate expects HZ[,HZ...], got '{text}'") from None
    if not rates or any(not r > 0 for r in rates):
        raise argparse.ArgumentTypeError(f"--rate expects positive rates, got '{text}'")
    return rates


def _plan(args) -> int:
    from pathlib import Path

    from common.outputs import folder_output

    from .plan import format_plan, make_plan, write_plot

    budgets = {"latency": args.latency_ms, "power": args.power_w, "fps": args.fps, "memory": args.memory_mb}
    grid = None
    if args.grid:
        from runtime.bench import load_grid

        grid = load_grid(args.grid)
    with folder_output(args.out, "plan", inputs=[args.bundle, args.data]) as out:
        plan = make_plan(args.bundle, args.data, args.device, rates=args.rate, budgets=budgets, grid=grid,
                         sequences=args.sequences, split=args.split, threads=args.threads)
        text = format_plan(plan)
        print(text)
        atomic_write_text(Path(out) / "plan.json", json.dumps(plan, indent=2, default=float) + "\n")
        atomic_write_text(Path(out) / "plan.txt", text + "\n")
        write_plot(plan, Path(out) / "frontier.png")
    print(f"wrote {args.out}/plan.json, plan.txt, frontier.png")
    missed = [d for d, p in plan["devices"].items() if p["choice"]["status"] == "MISS"]
    if args.write:
        from .plan import PlanError, write_choice

        try:
            for line in write_choice(args.bundle, plan, args.write):
                print(line)
        except PlanError as err:  # nothing fits that device: the plan has said so, nothing is recorded
            print(f"error: {err}", file=sys.stderr)
            return EXIT_FAILED
    return EXIT_FAILED if missed else 0


def _zoo(args) -> int:
    import onnx

    from . import zoo

    if not args.name:
        for name, spec in zoo.MODELS.items():
            print(f"{name:<22}{spec['params'] / 1e6:>8.2f} M params  {spec['reference']}")
        return 0
    if not args.out:
        raise ValueError("zoo: --out FILE is needed to write a model")
    m = zoo.build(args.name, weights=True, input_size=args.input)
    onnx.save(m, args.out)
    print(f"wrote {args.out} ({args.name}, {zoo.parameters(m) / 1e6:.2f} M parameters, random weights)")
    return 0


def _calibrate(args) -> int:
    from .host import calibrate_host

    calibrate_host(args.bundles, args.out, held_out=args.held_out or ())
    return 0


def _host_report(args) -> int:
    from .host import host_report

    rows = host_report(args.bundles, args.profile)
    if args.write_band:
        from .host import write_host_band

        data = write_host_band(rows, args.profile if args.profile.endswith((".yaml", ".yml")) else None)
        band = data["compute_units"]["cpu"]["latency_error_band"]
        print(f"wrote the cpu unit's latency band x{band['low']['value']:.2f}-x{band['high']['value']:.2f} "
              "into the host profile")
    if args.json:
        atomic_write_text(args.json, json.dumps(rows, indent=2) + "\n")
    return 0


def _make_int8(args) -> int:
    from .variants import make_int8_bundle

    print(f"wrote {make_int8_bundle(args.bundle, args.out)}")
    return 0


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'list': 'python -m device_profiles list',
    'profile': 'python -m device_profiles profile out/demo/bundle --device xr2_gen2 --duty-cycle 0.1667,0.1667',
    'fit': 'python -m device_profiles fit --device xr2_gen2 --json out/fit.json',
    'zoo': 'python -m device_profiles zoo',
    'plan': 'python -m device_profiles plan out/bundles/small --data data/heter_test_seed3 --device xr2_gen2 '
            '--device raspberry_pi_5 --rate 60 --power-w 0.4',
    'calibrate-host': 'python -m device_profiles calibrate-host --bundles out/bundles/tiny_int8 out/demo/bundle',
    'host-report': 'python -m device_profiles host-report --bundles out/bundles/tiny_int8 out/demo/bundle',
    'make-int8': 'python -m device_profiles make-int8 out/bundles/tiny --out out/bundles/tiny_int8',
}


def main(argv=None) -> int:
    parser, sub = make_parser("python -m device_profiles", __doc__)
    add_verb(sub, "list", _list, "every profile with its key figures and their provenance")
    p = add_verb(sub, "profile", _profile, "latency, FPS, power and memory of a bundle or any ONNX graph on a device, "
                                          "with PASS / FAIL / MARGINAL verdicts and their error bands")
    p.add_argument("model", metavar="MODEL.onnx|BUNDLE", help="an ONNX file or a bundle folder")
    p.add_argument("--device", required=True, help="profile name (see `list`) or a YAML path")
    p.add_argument("--precision", choices=("fp32", "fp16", "int8"),
                   help="bundle: the variant precision (default fp32); ONNX file: cost an fp32 graph as compiled at "
                        "this precision (fp16, or int8 = w8a8; default: the graph's own)")
    p.add_argument("--dims", type=_dims, action="append", metavar="NAME=VALUE[,...]",
                   help="sizes of symbolic input dims (ONNX file), e.g. --dims batch=1,frames=16")
    p.add_argument("--runtime", help="the runtime you deploy with, where a unit has numbers for several (e.g. tflite; "
                                     "default: each unit's own, named in the report)")
    p.add_argument("--variant", help="bundle variant to read the graphs from (e.g. int8_dynamic; default: the "
                                     "variant of --precision the quantize stage chose for the CPU, else the first)")
    p.add_argument("--unit", help="compute unit (default: the profile's unit for the precision)")
    p.add_argument("--duty-cycle", type=_duty, default=(1.0, 1.0), metavar="KEYFRAME,REFINE",
                   help="fractions of frames running the backbone and the refiner (default 1.0,1.0; bundles)")
    p.add_argument("--classifier-stride", type=int, default=8, help="classifier runs every S frames (default 8)")
    p.add_argument("--frames", type=int, help="classifier window T, for bundles whose T is a dynamic axis (default: the conformance vectors' T)")
    p.add_argument("--json", help="write the report as JSON")
    p.add_argument("--charts", help="folder for latency_by_op.png and budgets.png")
    p.add_argument("--strict", action="store_true", help="exit 1 when any verdict is not PASS")
    p.add_argument("--no-host-check", action="store_true", help="--device host: skip the few-second CPU probe")
    p.add_argument("--refit-host", action="store_true",
                   help="--device host: when the probe differs from the profile, refit its peaks and bandwidth")
    p = add_verb(sub, "fit", _fit, "fit a profile's efficiencies and overheads to measured latencies, with held-out "
                                   "models and the error band they give")
    p.add_argument("--device", required=True, help="profile name (rows of the measurement files naming it are used)")
    p.add_argument("--measurements", nargs="*", metavar="FILE",
                   help="measurement CSV / JSON files (layout: device_profiles/measured.py, README; default: every "
                        "CSV under device_profiles/measurements/)")
    p.add_argument("--unit", help="fit only this compute unit (default: every unit the measurements name)")
    p.add_argument("--runtime", help="use only this runtime's rows (default: the one with the most rows per unit)")
    p.add_argument("--holdout", help="comma-separated model names to hold out (default: a seeded hash split)")
    p.add_argument("--holdout-fraction", type=float, default=0.3, help="share of models held out (default 0.3)")
    p.add_argument("--seed", type=int, default=0, help="seed of the hash split (default 0)")
    p.add_argument("--cv", action="store_true", help="also report leave-one-model-out and leave-one-family-out "
                                                        "(device_profiles/zoo.py FAMILIES) cross-validation over every "
                                                        "model (held-out ones included), at the chosen prior weight")
    p.add_argument("--no-tune", action="store_true", help="skip choosing the prior weight and the schedule by "
                                                           "leave-one-model-out over the training models (faster; the "
                                                           "unit's schedule is kept)")
    p.add_argument("--out", help="profile to write (default: the device's profile under device_profiles/profiles)")
    p.add_argument("--json", help="write the fit report (held-out table, errors) as JSON")
    p.add_argument("--dry-run", action="store_true", help="fit and report, write no profile")
    p.add_argument("--ort-profile", nargs="*", metavar="PROFILE.json",
                   help="ONNX Runtime profiling traces taken on the device (one model: --ort-onnx)")
    p.add_argument("--ort-onnx", help="the ONNX graph the --ort-profile traces ran")
    p.add_argument("--ort-unit", help="the unit those traces ran on (cpu, gpu, npu, ...)")
    p.add_argument("--ort-precision", choices=("fp32", "fp16", "int8"), help="the precision they ran at")
    p.add_argument("--ort-device-label", help="the device's name for the traces' rows (default: --device)")
    p = add_verb(sub, "plan", _plan, "choose what to ship for a device's budgets: variant x unit x scheduler setting "
                 "x rate, accuracy measured by the runtime, verdicts with their bands")
    p.add_argument("bundle", help="bundle folder (its variants are the candidates)")
    p.add_argument("--data", required=True, help="dataset whose HETER sequences the runtime runs (an unseen seed)")
    p.add_argument("--device", action="append", required=True, help="device profile (repeat for several)")
    p.add_argument("--rate", type=_rates, default=(60.0,), metavar="HZ[,HZ...]", help="output rates (default 60)")
    p.add_argument("--latency-ms", type=float, help="latency budget (default: the profile's)")
    p.add_argument("--power-w", type=float, help="power budget (default: the profile's)")
    p.add_argument("--fps", type=float, help="least frames/s (default: the rate)")
    p.add_argument("--memory-mb", type=float, help="memory budget, MiB (default: the profile's)")
    p.add_argument("--sequences", type=int, default=24,
                   help="HETER sequences the runtime runs per candidate (default 24; the plan prints the interval "
                        "widths they buy)")
    p.add_argument("--split", default="test", help="HETER split (default test)")
    p.add_argument("--grid", help="scheduler settings YAML (default runtime/plan.yaml)")
    p.add_argument("--threads", type=int, default=1, help="ONNX Runtime threads of the runtime runs")
    p.add_argument("--out", default="out/plan", help="folder for plan.json, plan.txt, frontier.png (default out/plan)")
    p.add_argument("--write", metavar="DEVICE", help="record DEVICE's choice in the bundle (manifest `plan`, "
                   "`choice` of its unit, and runtime.yaml the runtime then uses by default)")
    p = add_verb(sub, "zoo", _zoo, "list the rebuilt public architectures, or write one as ONNX (random weights)")
    p.add_argument("name", nargs="?")
    p.add_argument("--out", help="ONNX file to write")
    p.add_argument("--input", type=int, help="image size (default: the model's)")
    p = add_verb(sub, "calibrate-host", _calibrate, "measure this machine and write the host profile")
    p.add_argument("--bundles", nargs="+", required=True, help="bundles (with int8/ variants where present)")
    p.add_argument("--out", help="profile path (default device_profiles/profiles/host.yaml)")
    p.add_argument("--held-out", nargs="+", metavar="BUNDLE",
                   help="bundles timed in the same rounds but left out of the fit: their errors are the cpu unit's "
                        "latency band")
    p = add_verb(sub, "host-report", _host_report, "predicted against measured latency per bundle graph on this host")
    p.add_argument("--bundles", nargs="+", required=True)
    p.add_argument("--profile", default="host")
    p.add_argument("--write-band", action="store_true",
                   help="record the measured / predicted range as host.yaml's cpu latency band")
    p.add_argument("--json")
    p = add_verb(sub, "make-int8", _make_int8, "copy a bundle and add scratch int8/ graphs (static QDQ / dynamic)")
    p.add_argument("bundle")
    p.add_argument("--out", required=True)
    return run_cli(parser, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
