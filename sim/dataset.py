"""Writing the on-disk dataset. Reading it is the top-level ``dataset`` package's job;
its readers are re-exported here for existing callers.

Layout (also in the README, "Synthetic data")::

    DIR/
      dataset.json            generator version, settings, seed, counts, participants
      calibration.yaml        the stereo rig (Kalibr camchain; calibration.load_rig reads it)
      splits/heter.json       {"train": [...], "test": [...]}: participants 1, 2, 9 test
      splits/homo.json        {"train": [...], "test": [...]}: repetitions 0-2 train
      sequences/p03_g14_r2_low/
        left.raw  right.raw   events of camera 0 / 1 (Prophesee RAW EVT 3.0 by default)
        labels.npz            per-frame ground truth (see dataset.load_labels)
        meta.json             gesture, participant, repetition, lighting, counts, ...

Everything written is a function of the seed and the settings only (no dates, no
timings, no dependence on the worker count): the same command gives byte-identical
files. Sequence names are ``p{participant:02d}_g{gesture:02d}_r{rep}_{lighting}``.
"""

from __future__ import annotations

import dataclasses
import io
import json
import sys
import time
import zipfile
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from calibration import StereoRig, load_rig, save_rig
from common.atomic import atomic_path, atomic_write_text
from dataset import Dataset, Sequence, list_sequences, load_dataset, load_labels, load_sequence
from events import EventArray, write_events
from hands.gestures import GESTURES, NUM_GESTURES

from .esim import LIGHTING, make_sensor
from .hand import NUM_PARTICIPANTS, PARTICIPANTS
from .rig import rig_for_resolution
from .sequence import SENSOR_MODES, SequenceSpec, SimSettings, sensor_parameters, sequence_sensors, simulate_sequence

__all__ = ["SIM_VERSION", "PRESETS", "HETER_TEST_PARTICIPANTS", "HOMO_TRAIN_REPS",
           "generate_dataset", "sequence_specs", "load_labels", "load_sequence",
           "load_dataset", "list_sequences", "Dataset", "Sequence", "save_npz",
           "EVENT_EXTENSIONS"]

SIM_VERSION = "1.1"  # 1.1: a camera per sequence (SimSettings.sensors)
HETER_TEST_PARTICIPANTS = (1, 2, 9)
HOMO_TRAIN_REPS = (0, 1, 2)
LOW_LIGHT_FRACTION = 0.3  # share of sequences in low light with lighting="mixed"
LIGHTING_MODES = ("mixed", "normal", "low", "both")
EVENT_EXTENSIONS = {"evt3": ".raw", "evt2": ".raw", "evt21": ".raw", "dat": ".dat",
                    "npz": ".npz"}
_FIXED_DATE = "1970-01-01 00:00:00"

#: Named dataset sizes. "default" is what ``make data`` writes; "tiny" is for tests.
PRESETS: dict[str, dict] = {
    "default": dict(participants=tuple(range(NUM_PARTICIPANTS)),
                    gestures=tuple(range(NUM_GESTURES)), reps=(0, 1, 2, 3),
                    settings=SimSettings(resolution=(320, 180), duration_s=1.0)),
    "tiny": dict(participants=(0, 1), gestures=(0, 14, 31), reps=(0,),
                 settings=SimSettings(resolution=(96, 64), duration_s=0.5)),
}


# ---------------------------------------------------------------- writing helpers

def save_npz(path, arrays: dict) -> None:
    """``np.savez_compressed`` without the zip entries' wall-clock dates, so that equal
    arrays give equal bytes. Written atomically; readable with ``np.load``."""
    with atomic_path(path) as tmp, open(tmp, "wb") as raw, zipfile.ZipFile(raw, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, value in arrays.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.asanyarray(value), allow_pickle=False)
            zf.writestr(info, buf.getvalue())


def _write_json(path: Path, obj) -> None:
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=True) + "\n")


def _write_events(path: Path, ev: EventArray, fmt: str) -> None:
    """Write one view's events with a fixed RAW / DAT header date, so that a dataset does
    not depend on when it was generated (npz files carry no date)."""
    write_events(path, ev, fmt, header=None if fmt == "npz" else {"date": _FIXED_DATE})


# ---------------------------------------------------------------- specs and splits

def _lightings(mode: str, seed: int, p: int, g: int, r: int) -> list[str]:
    if mode == "both":
        return ["normal", "low"]
    if mode in ("normal", "low"):
        return [mode]
    if mode != "mixed":
        raise ValueError(f"lighting must be one of {LIGHTING_MODES}, got {mode!r}")
    u = np.random.default_rng([seed, p, g, r, 7]).random()
    return ["low" if u < LOW_LIGHT_FRACTION else "normal"]


def sequence_specs(participants: Iterable[int], gestures: Iterable[int], reps: Iterable[int],
                   seed: int, lighting: str = "mixed") -> list[SequenceSpec]:
    """All sequences of a dataset, sorted by name. Each one's random streams derive from
    (seed, participant, gesture, rep, lighting) alone."""
    out = []
    for p in participants:
        for g in gestures:
            for r in reps:
                for light in _lightings(lighting, seed, p, g, r):
                    out.append(SequenceSpec(int(p), int(g), int(r), light,
                                            (int(seed), int(p), int(g), int(r),
                                             list(LIGHTING).index(light))))
    return sorted(out, key=lambda s: s.name)


def make_splits(specs: list[SequenceSpec]) -> dict[str, dict]:
    """HETER (participants 1, 2, 9 test) and HOMO (repetitions 0-2 train) splits."""
    heter = {"test_participants": list(HETER_TEST_PARTICIPANTS),
             "train": [s.name for s in specs if s.participant not in HETER_TEST_PARTICIPANTS],
             "test": [s.name for s in specs if s.participant in HETER_TEST_PARTICIPANTS]}
    homo = {"train_reps": list(HOMO_TRAIN_REPS),
            "train": [s.name for s in specs if s.rep in HOMO_TRAIN_REPS],
            "test": [s.name for s in specs if s.rep not in HOMO_TRAIN_REPS]}
    return {"heter": heter, "homo": homo}


# ---------------------------------------------------------------- workers

_WORKER: dict = {}


def _init_worker(root: str, settings: dict, seed: int, fmt: str) -> None:
    import cv2

    cv2.setNumThreads(1)  # one process per core; threads would only contend
    st = SimSettings.from_dict(settings)
    rig = load_rig(Path(root) / "calibration.yaml")
    w, h = st.resolution
    sensors, params = None, sensor_parameters(st)
    if st.sensors == "per_dataset":
        sensors = tuple(make_sensor(w, h, [seed, 1_000_003, v], **params) for v in range(2))
    _WORKER.update(root=Path(root), settings=st, rig=rig, sensors=sensors, sensor_params=params, fmt=fmt)


def _run_one(spec: SequenceSpec) -> dict:
    t0 = time.perf_counter()
    W = _WORKER
    sensors, params = W["sensors"], W["sensor_params"]
    if sensors is None:
        sensors, params = sequence_sensors(spec, W["settings"])
    res = simulate_sequence(spec, W["settings"], W["rig"], sensors)
    seq_dir = W["root"] / "sequences" / spec.name
    seq_dir.mkdir(parents=True, exist_ok=True)
    ext = EVENT_EXTENSIONS[W["fmt"]]
    for view, ev in zip(("left", "right"), res.events):
        _write_events(seq_dir / f"{view}{ext}", ev, W["fmt"])
    save_npz(seq_dir / "labels.npz", res.labels)
    meta = dict(res.meta, sensor=params, event_format=W["fmt"], files={"left": f"left{ext}",
                                                       "right": f"right{ext}",
                                                       "labels": "labels.npz"})
    _write_json(seq_dir / "meta.json", meta)
    return {"name": spec.name, "frames": meta["frames"], "events": meta["events"],
            "steps": res.render_steps, "seconds": time.perf_counter() - t0}


def generate_dataset(out, participants: Iterable[int] = range(NUM_PARTICIPANTS),
                     gestures: Iterable[int] = range(NUM_GESTURES),
                     reps: Iterable[int] = range(4), settings: SimSettings = SimSettings(),
                     seed: int = 0, lighting: str = "mixed", event_format: str = "evt3",
                     workers: int = 2, progress: bool = True, rig: StereoRig | None = None,
                     log=sys.stderr) -> dict:
    """Write a dataset to ``out`` (see the module docstring); returns a summary dict.

    rig: the full-resolution rig to scale to ``settings.resolution`` (default: the
    paper-like default rig). workers: processes (1 runs in this process); the output does
    not depend on it.
    """
    root = Path(out)
    participants, gestures, reps = (sorted({int(v) for v in x}) for x in (participants, gestures, reps))
    for p in participants:
        if not 0 <= p < NUM_PARTICIPANTS:
            raise ValueError(f"participant {p} is outside 0..{NUM_PARTICIPANTS - 1}")
    for g in gestures:
        if not 0 <= g < NUM_GESTURES:
            raise ValueError(f"gesture {g} is outside 0..{NUM_GESTURES - 1}")
    if any(r < 0 for r in reps):
        raise ValueError("repetitions must be >= 0")
    if event_format not in EVENT_EXTENSIONS:
        raise ValueError(f"event format must be one of {sorted(EVENT_EXTENSIONS)}, "
                         f"got {event_format!r}")
    if settings.sensors not in SENSOR_MODES:
        raise ValueError(f"sensors must be one of {SENSOR_MODES}, got {settings.sensors!r}")
    specs = sequence_specs(participants, gestures, reps, seed, lighting)
    if not specs:
        raise ValueError("nothing to generate: empty participants, gestures or repetitions")
    (root / "sequences").mkdir(parents=True, exist_ok=True)
    (root / "splits").mkdir(exist_ok=True)
    w, h = settings.resolution
    rig = rig_for_resolution(w, h, rig)
    save_rig(rig, root / "calibration.yaml", "kalibr")
    splits = make_splits(specs)
    for name, split in splits.items():
        _write_json(root / "splits" / f"{name}.json", split)

    t_start = time.perf_counter()
    initargs = (str(root), settings.as_dict(), int(seed), event_format)
    results = []
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(specs), unit="seq", desc="sim", file=log, dynamic_ncols=True)
    try:
        if workers <= 1:
            _init_worker(*initargs)
            it = map(_run_one, specs)
            pool = None
        else:
            import multiprocessing as mp

            pool = mp.get_context("spawn").Pool(workers, _init_worker, initargs)
            it = pool.imap_unordered(_run_one, specs, chunksize=1)
        for r in it:
            results.append(r)
            if bar is not None:
                ev = sum(x["events"]["left"] + x["events"]["right"] for x in results)
                bar.set_postfix_str(f"{ev / max(1e-9, time.perf_counter() - t_start) / 1e6:.2f} Mev/s",
                                    refresh=False)
                bar.update(1)
        if pool is not None:
            pool.close()
            pool.join()
    finally:
        if bar is not None:
            bar.close()
    elapsed = time.perf_counter() - t_start
    results.sort(key=lambda r: r["name"])
    ev_l = sum(r["events"]["left"] for r in results)
    ev_r = sum(r["events"]["right"] for r in results)
    frames = sum(r["frames"] for r in results)
    info = {
        "generator": "sim", "version": SIM_VERSION, "seed": int(seed),
        "settings": settings.as_dict(), "lighting": lighting,
        "lighting_conditions": {k: dataclasses.asdict(v) for k, v in LIGHTING.items()},
        "event_format": event_format, "event_extension": EVENT_EXTENSIONS[event_format],
        "calibration": "calibration.yaml",
        "participants": participants, "gestures": gestures, "reps": reps,
        "gesture_names": [GESTURES[g].name for g in gestures],
        "participant_models": [PARTICIPANTS[p].as_dict() for p in participants],
        "splits": {"heter": "splits/heter.json", "homo": "splits/homo.json"},
        "counts": {"sequences": len(results), "frames": frames,
                   "events": {"left": ev_l, "right": ev_r},
                   "low_light_sequences": sum(s.lighting == "low" for s in specs)},
        "sequences": [r["name"] for r in results],
    }
    _write_json(root / "dataset.json", info)
    total = ev_l + ev_r
    summary = {"root": str(root), "sequences": len(results), "frames": frames,
               "events": total, "seconds": elapsed,
               "events_per_s": total / elapsed if elapsed > 0 else 0.0,
               "sim_seconds": len(results) * settings.duration_s}
    if log is not None:
        print(f"wrote {len(results)} sequences ({frames} frames, {total / 1e6:.1f} M events, "
              f"{summary['sim_seconds']:.0f} s of stereo events) to {root} in {elapsed:.1f} s: "
              f"{summary['events_per_s'] / 1e6:.2f} M events/s, "
              f"{len(results) / max(elapsed, 1e-9):.2f} sequences/s", file=log)
    return summary
