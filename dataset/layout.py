"""Reading a dataset folder (numpy, events and calibration only; never torch or sim).

Layout (written by ``sim.generate_dataset``; real recordings are converted into it)::

    DIR/
      dataset.json            "sequences" (names), "splits" ({name: file}), "calibration"
      calibration.yaml        the stereo rig (any format calibration.load_rig reads)
      splits/heter.json       {"train": [...], "test": [...]}
      splits/homo.json        {"train": [...], "test": [...]}
      sequences/<name>/
        left.raw  right.raw   events of camera 0 / 1 (any event format; see meta "files")
        labels.npz            per-frame ground truth (see load_labels)
        meta.json             "resolution" [w, h], "files" {left, right, labels}, name, ...

Every error is a :class:`DatasetError` whose message starts with the file at fault.
"""
from __future__ import annotations

import dataclasses
import json
import zipfile
from pathlib import Path

import numpy as np

from calibration import StereoRig, load_rig
from events import EventArray, read_events
from events.formats import EXTENSIONS

#: labels.npz "status" per joint: annotated, interpolated over a short gap, unusable.
STATUS_ORIGINAL, STATUS_INTERPOLATED, STATUS_INVALID = 0, 1, 2
#: The arrays every labels.npz holds; the rest (joints_2d, visibility, masks, ...) are
#: written by sim and read by training, but a converted recording may lack them.
LABEL_KEYS = ("t_us", "joints_3d", "status", "gesture")
#: Event file suffixes, in the order a folder without meta.json "files" is searched
#: (RAW first: it is what sim writes by default).
EVENT_SUFFIXES = tuple(EXTENSIONS)
VIEWS = ("left", "right")


class DatasetError(ValueError):
    """A dataset folder, sequence folder or file that cannot be read; the message names
    the file (and the key) at fault."""


def _read_json(path: Path, hint: str = "") -> dict:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DatasetError(f"{path}: missing{hint}") from None
    except json.JSONDecodeError as err:
        raise DatasetError(f"{path}: not valid JSON ({err.msg} at line {err.lineno})") from None
    if not isinstance(data, dict):
        raise DatasetError(f"{path}: expected a JSON object, got {type(data).__name__}")
    return data


def load_labels(path, keys: tuple[str, ...] | None = None) -> dict:
    """Read a ``labels.npz``; masks come back unpacked.

    Returns a dict of numpy arrays (F frames): ``t_us (F,) int64`` frame end times;
    ``joints_3d (F, 42, 3) float32`` mm, left-camera frame; ``status (F, 42) int8``
    (STATUS_*); 0-d ``gesture``; and where written (sim writes them all) ``joints_2d (F,
    2, 42, 2) float32`` px (view 0 = left), ``visibility (F, 2, 42) int8`` (0 visible, 1
    occluded, 2 out of view), ``masks (F, 2, H, W) bool`` hand masks (``masks_packed``
    keeps the stored bits), 0-d ``group``, ``participant``, ``rep``, ``lighting`` (0
    normal, 1 low).

    keys: read only these arrays (each must be present; masks stay packed); None reads
    all and requires LABEL_KEYS.
    """
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            out = {k: z[k] for k in (z.files if keys is None else keys) if k in z.files}
    except FileNotFoundError:
        raise DatasetError(f"{path}: missing") from None
    except (OSError, ValueError, zipfile.BadZipFile) as err:
        raise DatasetError(f"{path}: not a readable npz ({err})") from None
    missing = [k for k in (LABEL_KEYS if keys is None else keys) if k not in out]
    if missing:
        raise DatasetError(f"{path}: missing array '{missing[0]}'")
    if keys is None and "masks" in out:
        if "mask_shape" not in out:
            raise DatasetError(f"{path}: missing array 'mask_shape' (needed to unpack 'masks')")
        h, w = (int(v) for v in out["mask_shape"])
        packed = out.pop("masks")
        out["masks_packed"] = packed
        out["masks"] = np.unpackbits(packed, axis=-1, count=h * w).reshape(len(packed), 2, h, w).astype(bool)
    return out


def _sequence_files(folder: Path, named: dict) -> dict[str, Path]:
    where = folder / "meta.json"
    out = {}
    for view in VIEWS:
        if view in named:
            path = folder / named[view]
            if not path.is_file():
                raise DatasetError(f"{path}: missing (named by {where} files.{view})")
        else:
            found = [folder / f"{view}{s}" for s in EVENT_SUFFIXES if (folder / f"{view}{s}").is_file()]
            if not found:
                raise DatasetError(f"{folder}: no {view} event file ({view}{', '.join(EVENT_SUFFIXES)})")
            path = found[0]
        out[view] = path
    out["labels"] = folder / named.get("labels", "labels.npz")
    return out


def sequence_files(folder) -> dict[str, Path]:
    """``{"left", "right", "labels"}`` paths of a sequence folder: as named by meta.json
    "files" where it has them, else ``left.*`` / ``right.*`` with an event suffix
    (EVENT_SUFFIXES order) and ``labels.npz``. meta.json is optional here; the event
    files must exist, the labels file need not."""
    folder = Path(folder)
    meta = folder / "meta.json"
    named = _read_json(meta).get("files", {}) if meta.exists() else {}
    return _sequence_files(folder, named)


def event_file(folder, view: str) -> Path:
    """The event file of ``view`` ("left" / "right") in a sequence folder (see sequence_files)."""
    if view not in VIEWS:
        raise ValueError(f"view must be one of {VIEWS}, got {view!r}")
    return sequence_files(folder)[view]


@dataclasses.dataclass
class Sequence:
    """One loaded sequence: name, left / right EventArray at sensor resolution, labels
    (see load_labels), meta (meta.json) and the folder it came from."""

    name: str
    left: EventArray
    right: EventArray
    labels: dict
    meta: dict
    folder: Path


def load_sequence(folder) -> Sequence:
    """Load one sequence folder: events of both views at meta.json "resolution", labels, meta."""
    folder = Path(folder)
    where = folder / "meta.json"
    meta = _read_json(where)
    res = meta.get("resolution")
    if not (isinstance(res, list) and len(res) == 2 and all(isinstance(v, int) and v > 0 for v in res)):
        raise DatasetError(f"{where}: missing key 'resolution' [w, h] (got {res!r})")
    files = meta.get("files", {})
    if not isinstance(files, dict):
        raise DatasetError(f"{where}: key 'files' must map left / right / labels to file names")
    paths = _sequence_files(folder, files)
    left, right = (read_events(paths[v], resolution=tuple(res)) for v in VIEWS)
    return Sequence(meta.get("name", folder.name), left, right, load_labels(paths["labels"]), meta, folder)


@dataclasses.dataclass
class Dataset:
    """A dataset folder: root, dataset.json contents (info), the rig, the sequence names
    and the splits ({split: {"train": [...], "test": [...], ...}})."""

    root: Path
    info: dict
    rig: StereoRig
    sequences: list
    splits: dict

    def path(self, name: str) -> Path:
        return self.root / "sequences" / name

    def sequence(self, name: str) -> Sequence:
        return load_sequence(self.path(name))

    def names(self, split: str, part: str) -> list[str]:
        """Sequence names of a split part (``split`` e.g. "heter" / "homo", ``part``
        "train" / "test")."""
        if split not in self.splits:
            raise DatasetError(f"{self.root / 'dataset.json'}: no split {split!r} (has {sorted(self.splits)})")
        if part not in self.splits[split]:
            raise DatasetError(f"{self.root / self.info['splits'][split]}: missing key {part!r}")
        return list(self.splits[split][part])

    def list(self, split: str | None = None, part: str | None = None) -> list[str]:
        """Names of a split part (see names); all names when ``split`` is None."""
        if split is None:
            if part is not None:
                raise ValueError("part needs a split")
            return list(self.sequences)
        return self.names(split, part)


def load_dataset(root) -> Dataset:
    """Open a dataset folder: reads dataset.json, the rig and the split files."""
    root = Path(root)
    where = root / "dataset.json"
    info = _read_json(where, f" (is {root} a dataset folder?)")
    if not isinstance(info.get("sequences"), list):
        raise DatasetError(f"{where}: missing key 'sequences' (a list of names)")
    calib = root / info.get("calibration", "calibration.yaml")
    if not calib.is_file():
        raise DatasetError(f"{calib}: missing (the rig named by {where} 'calibration')")
    splits = {}
    for name, rel in info.get("splits", {}).items():
        splits[name] = _read_json(root / rel, f" (split {name!r} of {where})")
    return Dataset(root, info, load_rig(calib), list(info["sequences"]), splits)


def list_sequences(root, split: str | None = None, part: str | None = None) -> list[str]:
    """Names of the sequences of ``root`` in a split part (see :meth:`Dataset.list`)."""
    return load_dataset(root).list(split, part)
