"""Command line for the export stage.

    python -m export bundle --checkpoint C --calibration rig.yaml --out B   # graphs, parity, vectors, manifest
    python -m export verify B                                              # schema and sha256 of every file
    python -m export mobile B [--variant NAME ...]                        # .ort files, operator list, NNAPI / CoreML
    python -m export bench                                                 # ONNX Runtime against PyTorch
    python -m export deployed-clips --checkpoint C --data D --feeds keyframe@60 --out K.npz
                                                  # the runtime's own keypoints, for the deployed stage

Exit codes: 0 done; 1 parity or verification failed; 2 bad input (one `error:` line).
"""
from __future__ import annotations

import sys

from common.cli import add_verb, make_parser, run_cli


def _bundle(args) -> int:
    import calibration
    from model import create_model
    from model.checkpoint import load_checkpoint

    from .bundle import write_bundle
    from .parity import ParityError
    from .recording import load_recording

    if args.checkpoint:
        model, _ = load_checkpoint(args.checkpoint)
    else:
        print(f"no --checkpoint: exporting config '{args.config}' with random weights (seed {args.seed})")
        model = create_model(args.config, seed=args.seed).eval()
    rig = calibration.load_rig(args.calibration)
    recording = load_recording(args.recording, rig, frames=args.recording_frames)
    try:
        manifest = write_bundle(model, rig, args.out, checkpoint=args.checkpoint, recording=recording,
                                samples=args.samples, window_frames=args.frames, target=args.target)
    except ParityError as err:
        print(f"FAIL: {err}", file=sys.stderr)
        return 1
    print(f"wrote {args.out}: {len(manifest['files'])} files, graphs {', '.join(manifest['graphs'])}")
    return 0


def _verify(args) -> int:
    from bundle import BundleError, read_manifest, verify

    manifest = read_manifest(args.bundle)  # an unreadable manifest is bad input (exit 2)
    try:
        verify(args.bundle, manifest)
    except BundleError as err:
        print(f"FAIL: {err}", file=sys.stderr)
        return 1
    print(f"OK: {args.bundle}: schema {manifest['schema_version']}, {len(manifest['files'])} files verified, "
          f"variants {', '.join(manifest['variants'])}")
    return 0


def _mobile(args) -> int:
    from .mobile import package_mobile

    package_mobile(args.bundle, args.variant)
    return 0


def _deployed_clips(args) -> int:
    from .deployed import write_runtime_clips

    write_runtime_clips(args.checkpoint, args.data, args.split, args.feeds, args.runtime_config, args.frames, args.out)
    return 0


def _bench(args) -> int:
    from .bench import run_bench

    return run_bench(args.configs, repeat=args.repeat, threads=args.threads)


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'bundle': 'python -m export bundle --checkpoint checkpoints/demo_small.pt --calibration rig.yaml --out out/mine',
    'verify': 'python -m export verify out/mine',
    'mobile': 'python -m export mobile out/mine',
    'bench': 'python -m export bench --configs tiny',
    'deployed-clips': 'python -m export deployed-clips --checkpoint out/train/refit.pt --data data/synth '
                      '--feeds keyframe@30 keyframe@60 --out out/train/keypoints_deployed.npz',
}


def main(argv=None) -> int:
    parser, verbs = make_parser("python -m export", __doc__)
    p = add_verb(verbs, "bundle", _bundle, "export the graphs, prove parity and write a deployment bundle")
    p.add_argument("--checkpoint", help="trained checkpoint (.pt); without it, random weights of --config")
    p.add_argument("--config", default="tiny", help="config for random weights when no checkpoint (default tiny)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--calibration", required=True, help="stereo rig file (Kalibr, OpenCV, ROS, JSON)")
    p.add_argument("--out", required=True, help="bundle folder to write (an existing bundle is replaced atomically)")
    p.add_argument("--recording", help="sequence folder with left/right event files for the recording conformance "
                                       "(default: a short synthetic recording through the rig)")
    p.add_argument("--recording-frames", type=int, default=10, help="frames of the recording to keep (default 10)")
    p.add_argument("--samples", type=int, default=8, help="parity and conformance samples per graph (default 8)")
    p.add_argument("--target", default="mobile",
                   help="operators to spell out: mobile (every one NNAPI or CoreML ML Program lacks; default), or "
                        "only those an accelerator's list lacks: qnn_ep, coreml_mlprogram (device_profiles/operators/)")
    p.add_argument("--frames", type=int, default=24, help="classifier window length T, at most the model's max_frames (default 24)")
    p = add_verb(verbs, "verify", _verify, "check a bundle's schema and file hashes")
    p.add_argument("bundle")
    p = add_verb(verbs, "mobile", _mobile, "package variants for ONNX Runtime Mobile: .ort files, the operator "
                                           "list of a minimal build, what NNAPI and CoreML would run")
    p.add_argument("bundle")
    p.add_argument("--variant", action="append", help="a variant to package (repeatable; default: every variant)")
    p = add_verb(verbs, "bench", _bench, "ONNX Runtime CPU against PyTorch eager, per graph")
    p.add_argument("--configs", nargs="+", default=["tiny", "paper"])
    p.add_argument("--repeat", type=int, default=20)
    p.add_argument("--threads", type=int, default=2)
    p = add_verb(verbs, "deployed-clips", _deployed_clips, "the runtime's keypoints on the training sequences, as "
                                                                "its classifier samples them (the deployed stage's clips)")
    p.add_argument("--checkpoint", required=True, help="the weights to export and run (.pt)")
    p.add_argument("--data", required=True, help="dataset folder")
    p.add_argument("--split", default="heter", help="split whose training sequences to run (default heter)")
    p.add_argument("--feeds", nargs="+", required=True, help="runtime modes at output rates: keyframe@60 full@30 ...")
    p.add_argument("--runtime-config", help="runtime YAML over runtime/default.yaml")
    p.add_argument("--frames", type=int, default=24, help="classifier window length T of the bundle (default 24)")
    p.add_argument("--out", required=True, help=".npz to write (kept when made from the same weights and settings)")
    return run_cli(parser, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
