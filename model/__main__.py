"""Command line for the model stage: `python -m model {complexity,bench} ...`."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from common.cli import UsageError, add_verb, make_parser, run_cli


def _complexity(args) -> int:
    from . import create_model
    from .complexity import complexity_report, format_report

    report = complexity_report(create_model(args.config, seed=0), frames=args.frames)
    print(json.dumps(report, indent=2) if args.json else format_report(report))
    return 0


def _bench(args) -> int:
    if args.train:
        from .train_bench import run_train_bench

        return run_train_bench(args.train_config, args.data, args.stages, steps=args.steps,
                               sequences=args.sequences, device=args.device)
    from .bench import run_bench

    return run_bench(args.configs, repeat=args.repeat)


def _train(args) -> int:
    from .run_state import copy_run_state, export_demo
    from .train import STAGES, Trainer, load_train_config

    tcfg = load_train_config(args.config)
    if args.resume_from:
        for path in copy_run_state(args.resume_from, args.out, only_missing=True):
            print(f"resuming from {path} (copied from {args.resume_from})")
    trainer = Trainer(tcfg, args.data, args.out, device=args.device, heldout=args.heldout, eval_every=args.eval_every)
    final = trainer.run(args.stages or STAGES)
    if args.export and trainer.is_main:
        export_demo(final, args.export)
        print(f"wrote {args.export} (weights only) from {final}")
    return 0


def _snapshot(args) -> int:
    from .run_state import copy_run_state

    written = copy_run_state(args.out, args.state, only_missing=False)
    if not written:
        raise UsageError(f"snapshot: {args.out} holds no stage checkpoint or curve")
    for path in written:
        print(f"wrote {path} ({path.stat().st_size / 2**20:.1f} MiB)")
    return 0


def _curve(args) -> int:
    from .curve import HeldoutScorer, plot_curve, read_curve
    from .train import STAGES

    reference = None
    if args.reference and args.reference.endswith(".json"):
        reference = json.loads(Path(args.reference).read_text())
    elif args.reference:
        if not args.heldout:
            raise UsageError("curve: --reference CHECKPOINT needs --heldout (the frames the curve was scored on)")
        from common import atomic_write_text, file_sha256

        from .checkpoint import load_checkpoint

        model, _ = load_checkpoint(args.reference)
        reference = HeldoutScorer(args.heldout, model.cfg).score(model, refine=True)
        if args.save_reference:
            atomic_write_text(args.save_reference, json.dumps(
                {**reference, "checkpoint": args.reference, "sha256": file_sha256(args.reference),
                 "heldout": args.heldout}, indent=1))
    if reference:
        print(f"{args.reference}: " + ", ".join(f"{k} {reference[k]:.2f}" for k in ("m2d_px", "init_mpjpe_mm", "mpjpe_mm")
                                                 if k in reference))
    points = read_curve(args.curve)
    if not points:
        raise UsageError(f"{args.curve}: no points")
    # a saved reference may name itself (the checkpoint file it scored has since been replaced)
    saved = reference or {}
    label = saved.get("label") or Path(str(saved.get("checkpoint") or args.reference or "")).name
    print(f"wrote {plot_curve(points, args.png, STAGES, reference, label)}")
    return 0


def _evaluate(args) -> int:
    import numpy as np

    from .checkpoint import atomic_write
    from .evaluate import format_report, metrics, predict, read_predictions, save_json, write_plots

    if args.predictions and Path(args.predictions).exists() and not args.checkpoint:
        preds = read_predictions(args.predictions)
    else:
        if not args.checkpoint:
            raise UsageError("evaluate: give --checkpoint (or --predictions of an earlier run)")
        preds = predict(args.checkpoint, args.data, args.split, args.part)
        if args.predictions:
            # a file object, so the name is kept as given (np.savez would append .npz)
            atomic_write(args.predictions, lambda f: np.savez_compressed(f, **preds))
    report = metrics(preds)
    print(format_report(report))
    if args.json:
        save_json(report, args.json)
    if args.plots:
        for path in write_plots(report, args.plots):
            print(f"wrote {path}")
    return 0


def _compare(args) -> int:
    from .evaluate import compare, format_comparison, read_predictions, save_json

    result = compare(*(read_predictions(path) for path in args.predictions))
    print(format_comparison(result))
    if args.json:
        save_json(result, args.json)
    return 0


def _study(args) -> int:
    from .study import run_study

    results = run_study(args.spec, args.data, args.heldout, args.out, every=args.every, only=args.rows)
    print((Path(args.out) / "table.md").read_text())
    print(f"{len(results)} rows in {Path(args.out) / 'results.json'}")
    return 0


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'complexity': 'python -m model complexity --config paper',
    'bench': 'python -m model bench --train --data data/synth --stages pose_2d',
    'train': 'python -m model train --config demo --data data/synth --out out/train --heldout data/heter_test_seed3 --eval-every 3000',
    'snapshot': 'python -m model snapshot --out out/train --state checkpoints/train_state',
    'curve': 'python -m model curve out/train/curve.jsonl --png docs/eval/learning_curve.png --reference checkpoints/train_state/reference.json',
    'evaluate': 'python -m model evaluate --checkpoint checkpoints/demo_small.pt --data data/heter_test_seed3 --split heter --json out/eval.json',
    'compare': 'python -m model compare out/previous.npz out/current.npz',
    'study': 'python -m model study --spec recipe --data data/synth --heldout data/heter_test_seed3 --out out/study_recipe',
}


def main(argv=None) -> int:
    import torch

    from .devices import DEVICES
    from .train import STAGES

    parser, verbs = make_parser("python -m model", __doc__)
    p = add_verb(verbs, "complexity", _complexity, "parameters, MACs and FLOPs per module beside the paper's Table VI")
    p.add_argument("--config", default="paper", help="config name or YAML path (default: paper)")
    p.add_argument("--frames", type=int, default=32, help="classifier window length T (default: 32)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p = add_verb(verbs, "bench", _bench, "CPU latency of forward and forward+backward per config")
    p.add_argument("--configs", nargs="+", default=["tiny", "small"], help="configs to time (default: tiny small)")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--train", action="store_true",
                   help="training throughput instead: frames/s per stage, today's pipeline against the config's")
    p.add_argument("--train-config", default="demo", help="with --train: the training config (default demo)")
    p.add_argument("--data", default="data/synth", help="with --train: dataset root (default data/synth)")
    p.add_argument("--stages", nargs="+", choices=STAGES, default=["pose_2d", "bev"],
                   help="with --train: stages to time (default pose_2d bev)")
    p.add_argument("--steps", type=int, default=20, help="with --train: timed steps per stage (default 20)")
    p.add_argument("--sequences", type=int, default=96, help="with --train: training sequences loaded (default 96)")
    p.add_argument("--device", default="cpu", choices=DEVICES, help="with --train: where to train (default cpu)")
    p = add_verb(verbs, "train", _train, "staged training (2D -> BEV -> classifier -> joint -> refit -> deployed), resumable")
    p.add_argument("--config", default="demo", help="training config name (model/configs/train_<name>.yaml) or path")
    p.add_argument("--data", default="data/synth", help="dataset root in the sim/ layout (default data/synth)")
    p.add_argument("--out", default="out/train", help="folder for the stage checkpoints (default out/train)")
    p.add_argument("--stages", nargs="+", choices=STAGES,
                   help="run only these stages (default: all, skipping completed ones)")
    p.add_argument("--export", help="also write a weights-only copy of the final checkpoint here")
    p.add_argument("--device", default="auto", choices=DEVICES,
                   help="auto (CUDA, then MPS, then CPU; the default), cpu, cuda or mps")
    p.add_argument("--heldout", help="dataset whose HETER test split (every 12th sequence) scores the learning curve")
    p.add_argument("--eval-every", type=int, default=0, help="with --heldout: steps between curve points "
                   "(default: at each stage's end only)")
    p.add_argument("--resume-from", help="a run state folder (`model snapshot`): its files that --out lacks are "
                   "copied there first, so the run continues from them")
    p = add_verb(verbs, "snapshot", _snapshot, "copy a run's resumable state (stage checkpoints, curve) to a folder")
    p.add_argument("--out", default="out/train", help="the run folder (default out/train)")
    p.add_argument("--state", default="checkpoints/train_state", help="where to copy it (default checkpoints/train_state)")
    p = add_verb(verbs, "curve", _curve, "plot a training run's learning curve (<out>/curve.jsonl)")
    p.add_argument("curve", help="curve.jsonl of `model train --heldout`")
    p.add_argument("--png", default="docs/eval/learning_curve.png", help="output plot")
    p.add_argument("--reference", help="a checkpoint to mark, scored on the same held-out frames, or the JSON "
                   "its scoring saved (--save-reference)")
    p.add_argument("--heldout", help="with --reference CHECKPOINT: the dataset the curve was scored on")
    p.add_argument("--save-reference", help="with --reference CHECKPOINT: also write its scores here as JSON")
    p = add_verb(verbs, "evaluate", _evaluate, "metrics of a checkpoint on a split, per scenario and refinement stage")
    p.add_argument("--checkpoint", help="checkpoint to evaluate")
    p.add_argument("--data", default="data/synth", help="dataset root (default data/synth)")
    p.add_argument("--split", default="heter", choices=["heter", "homo"])
    p.add_argument("--part", default="test", choices=["train", "test"])
    p.add_argument("--json", help="write the report as JSON here")
    p.add_argument("--plots", help="write PNG plots (PCK curve, MPJPE per stage, confusion) into this folder")
    p.add_argument("--predictions", help="save the predictions here (.npz); alone, re-score a saved file")
    p = add_verb(verbs, "compare", _compare, "two evaluations of the same split, paired by sequence (MPJPE and Top-1)")
    p.add_argument("predictions", nargs=2, metavar="NPZ",
                   help="reference then candidate, each from `evaluate --predictions`")
    p.add_argument("--json", help="write the comparison as JSON here")
    p = add_verb(verbs, "study", _study, "short 2D-stage runs, one setting changed each, on the same held-out frames")
    p.add_argument("--spec", default="2d", help="study file (model/configs/study_<name>.yaml) or path (default: 2d)")
    p.add_argument("--data", default="data/synth", help="training dataset (its HETER train split)")
    p.add_argument("--heldout", required=True, help="dataset whose HETER test split is scored (another seed)")
    p.add_argument("--every", type=int, default=12, help="score every N-th held-out sequence (default 12)")
    p.add_argument("--rows", nargs="+", help="measure only these rows (names or slugs); others measured before stay")
    p.add_argument("--out", default="out/study", help="folder for the runs, results.json and table.md")
    # Decaying recurrent state and saturated sigmoids reach denormal floats, which slow
    # CPU convolutions by an order of magnitude; flushing them changes nothing visible.
    torch.set_flush_denormal(True)
    return run_cli(parser, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
