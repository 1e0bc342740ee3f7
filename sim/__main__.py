"""``python -m sim generate | info | preview``: write, summarise and look at synthetic data."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

from common.cli import UsageError, add_verb, make_parser, run_cli
from common.outputs import check_output_folder, mark_folder


def _int_list(option: str, text: str, upper: int | None = None, names: dict | None = None) -> list[int]:
    """``"0-3,7"`` -> [0, 1, 2, 3, 7]; names (e.g. gesture names) map to their index.
    Errors name `option`."""
    out: list[int] = []
    for part in str(text).split(","):
        part = part.strip()
        if not part:
            continue
        if names is not None and part in names:
            out.append(names[part])
        elif part.startswith("-") and part[1:].isdigit():
            raise UsageError(f"{option}: {part} is negative; ids start at 0")
        elif "-" in part and part.replace("-", "").isdigit():
            a, b = (int(v) for v in part.split("-", 1))
            if b < a:
                raise UsageError(f"{option}: range {part!r} runs backwards")
            out.extend(range(a, b + 1))
        elif part.isdigit():
            out.append(int(part))
        elif names is not None:
            from hands.gestures import gesture_by_name

            try:
                out.append(gesture_by_name(part).index)
            except KeyError as e:
                raise UsageError(f"{option}: {e.args[0]}") from None
        else:
            raise UsageError(f"{option}: expected integers or ranges like 0-3, got {part!r}")
    if upper is not None:
        bad = [v for v in out if not 0 <= v < upper]
        if bad:
            raise UsageError(f"{option}: {bad[0]} is outside 0..{upper - 1}")
    return sorted(set(out))


def _cmd_generate(args) -> int:
    import dataclasses

    from hands.gestures import GESTURES, NUM_GESTURES

    from .dataset import PRESETS, generate_dataset
    from .hand import NUM_PARTICIPANTS
    from .rig import parse_resolution

    if args.seed < 0:
        raise UsageError(f"--seed: {args.seed} is negative; seeds are integers >= 0")
    if args.workers < 1:
        raise UsageError(f"--workers: {args.workers}; at least 1")
    check_output_folder(args.out, "dataset", inputs=(args.calibration,), recognise=is_dataset)
    preset = PRESETS[args.preset]
    names = {g.name: g.index for g in GESTURES}
    participants = (_int_list("--participants", args.participants, NUM_PARTICIPANTS) if args.participants
                    else list(preset["participants"]))
    gestures = (_int_list("--gestures", args.gestures, NUM_GESTURES, names) if args.gestures
                else list(preset["gestures"]))
    reps = _int_list("--reps", args.reps) if args.reps else list(preset["reps"])
    settings = preset["settings"]
    changes = {}
    if args.resolution:
        changes["resolution"] = parse_resolution(args.resolution)
    if args.duration is not None:
        changes["duration_s"] = args.duration
    if args.fps is not None:
        changes["fps"] = args.fps
    if args.no_noise:
        changes["noise"] = False
    if args.sensors:
        changes["sensors"] = args.sensors
    if args.max_step_us is not None:
        if args.max_step_us < 1:
            raise UsageError("--max-step-us must be >= 1")
        changes["max_step_us"] = args.max_step_us
    settings = dataclasses.replace(settings, **changes)
    if settings.duration_s <= 0 or settings.fps <= 0:
        raise UsageError("--duration and --fps must be positive")
    if int(settings.duration_s * settings.fps + 1e-6) < 1:
        raise UsageError("a sequence must hold at least one frame")
    rig = None
    if args.calibration:
        from calibration import load_rig

        rig = load_rig(args.calibration)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    mark_folder(args.out, "dataset")
    generate_dataset(args.out, participants, gestures, reps, settings, seed=args.seed,
                     lighting=args.lighting, event_format=args.format, workers=args.workers,
                     progress=not args.no_progress, rig=rig, log=sys.stdout)
    return 0


def is_dataset(folder: Path) -> bool:
    """A dataset this generator wrote before folders carried their marker: its
    dataset.json names the generator and lists the sequences."""
    try:
        info = json.loads((Path(folder) / "dataset.json").read_text())
    except (OSError, ValueError):
        return False
    return isinstance(info, dict) and "generator" in info and isinstance(info.get("sequences"), list)


def _cmd_info(args) -> int:
    from .dataset import load_dataset

    ds = load_dataset(args.dir)
    info = ds.info
    c = info["counts"]
    out = {
        "root": str(ds.root), "version": info["version"], "seed": info["seed"],
        "resolution": info["settings"]["resolution"], "fps": info["settings"]["fps"],
        "duration_s": info["settings"]["duration_s"], "sequences": c["sequences"],
        "frames": c["frames"], "events": c["events"],
        "low_light_sequences": c["low_light_sequences"],
        "heter": {k: len(ds.list("heter", k)) for k in ("train", "test")},
        "homo": {k: len(ds.list("homo", k)) for k in ("train", "test")},
        "baseline_mm": round(ds.rig.baseline_mm, 3),
    }
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for k, v in out.items():
            print(f"{k:20s} {v}")
    return 0


def _cmd_preview(args) -> int:
    """A PNG per view: the events of the LNES window (ON red, OFF blue), the hand mask
    (green) and the joints (white visible, yellow occluded)."""
    import cv2
    import numpy as np

    from common.atomic import atomic_path
    from events.lnes import DEFAULT_DT_US

    from .dataset import load_sequence

    seq = load_sequence(args.seq)
    L = seq.labels
    k = min(max(0, args.frame if args.frame >= 0 else len(L["t_us"]) // 2), len(L["t_us"]) - 1)
    t1 = int(L["t_us"][k])
    tiles = []
    for v, ev in enumerate((seq.left, seq.right)):
        win = ev.window(t1 - DEFAULT_DT_US, t1)
        img = np.zeros((ev.height, ev.width, 3), np.uint8)
        img[..., 1] = L["masks"][k, v] * 70
        on = win.p == 1
        img[win.y[on], win.x[on], 2] = 255
        img[win.y[~on], win.x[~on], 0] = 255
        s = max(1, 640 // ev.width)
        img = cv2.resize(img, (ev.width * s, ev.height * s), interpolation=cv2.INTER_NEAREST)
        for j in range(42):
            vis = L["visibility"][k, v, j]
            if vis < 2:
                u, w = L["joints_2d"][k, v, j]
                cv2.circle(img, (int(s * u + s / 2), int(s * w + s / 2)), 2,
                           (255, 255, 255) if vis == 0 else (0, 255, 255), -1)
        tiles.append(img)
    out = Path(args.out)
    with atomic_path(out) as tmp:
        try:  # an unknown extension raises cv2.error, a failed write only returns False
            written = cv2.imwrite(os.fspath(tmp), np.concatenate(tiles, axis=1))
        except cv2.error:
            written = False
        if not written:
            raise UsageError(f"{out}: could not write the image (is the extension .png?)")
    print(f"wrote {out} ({seq.name}, frame {k} at {t1} us)")
    return 0


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'generate': 'python -m sim generate --out data/synth --preset default --seed 0 --workers 2',
    'info': 'python -m sim info data/synth',
    'preview': 'python -m sim preview data/synth/sequences/<name> --out preview.png',
}


def main(argv=None) -> int:
    parser, sub = make_parser("python -m sim", __doc__)
    g = add_verb(sub, "generate", _cmd_generate, "write a synthetic dataset")
    g.add_argument("--out", required=True, help="dataset folder (created)")
    g.add_argument("--preset", choices=("default", "tiny"), default="default",
                   help="size preset; the options below override it")
    g.add_argument("--participants", help="e.g. 0-9 or 0,3,5 (ids 0-9)")
    g.add_argument("--gestures", help="indices, ranges or names, e.g. 0-13,clap")
    g.add_argument("--reps", help="repetition ids, e.g. 0-3")
    g.add_argument("--resolution", help="WxH, e.g. 320x180 (default from the preset)")
    g.add_argument("--duration", type=float, help="seconds per sequence")
    g.add_argument("--fps", type=float, help="label frame rate (default 30)")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--lighting", choices=("mixed", "normal", "low", "both"), default="mixed",
                   help="mixed: 30%% of the sequences in low light (default)")
    g.add_argument("--format", choices=("evt3", "evt2", "evt21", "dat", "npz"), default="evt3",
                   help="event file format (default: Prophesee RAW EVT 3.0, .raw)")
    g.add_argument("--calibration", help="a stereo calibration file (any format "
                   "calibration.load_rig reads) instead of the default EVK4 pair; it is "
                   "scaled to --resolution")
    g.add_argument("--workers", type=int, default=2, help="processes (default 2)")
    g.add_argument("--no-noise", action="store_true", help="no noise events or hot pixels")
    g.add_argument("--sensors", choices=("per_sequence", "per_dataset"),
                   help="per_sequence (default): every sequence a camera of its own, drawn from "
                        "the seed; per_dataset: one camera for the whole dataset")
    g.add_argument("--max-step-us", type=int,
                   help="longest render step when nothing moves (default 2000; steps are "
                        "always short enough that nothing moves more than 0.5 px)")
    g.add_argument("--no-progress", action="store_true")
    i = add_verb(sub, "info", _cmd_info, "summarise a dataset")
    i.add_argument("dir")
    i.add_argument("--json", action="store_true")
    p = add_verb(sub, "preview", _cmd_preview, "PNG of one frame of a sequence (both views)")
    p.add_argument("seq", help="a sequence folder")
    p.add_argument("--out", default="preview.png")
    p.add_argument("--frame", type=int, default=-1, help="frame index (default: middle)")
    return run_cli(parser, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
