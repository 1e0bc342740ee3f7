"""Reading dataset recordings (the sim/ layout) with events + numpy only.

DIR/dataset.json names the splits (`splits/<name>.json` with "train" / "test" lists);
DIR/sequences/<name>/ holds meta.json (resolution, files), the two event files and
labels.npz (t_us, joints_3d, status, gesture, ...).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

import events

from .errors import QuantizeError


class DatasetDir:
    """A dataset folder: its splits and its sequences."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        info_path = self.root / "dataset.json"
        try:
            self.info = json.loads(info_path.read_text())
        except FileNotFoundError:
            raise QuantizeError(f"{info_path}: missing (is --data a dataset folder?)") from None
        except json.JSONDecodeError as err:
            raise QuantizeError(f"{info_path}: not valid JSON ({err.msg} at line {err.lineno})") from None
        self.splits = self.info.get("splits", {})

    def names(self, split: str, part: str) -> list[str]:
        """Sequence names of a split part ("train" / "test")."""
        if split not in self.splits:
            raise QuantizeError(f"{self.root / 'dataset.json'}: no split {split!r} (has {sorted(self.splits)})")
        path = self.root / self.splits[split]
        try:
            lists = json.loads(path.read_text())
        except FileNotFoundError:
            raise QuantizeError(f"{path}: missing") from None
        if part not in lists:
            raise QuantizeError(f"{path}: missing key '{part}'")
        return list(lists[part])

    def sequence(self, name: str) -> "SequenceFiles":
        return SequenceFiles(self.root / "sequences" / name)


class SequenceFiles:
    """One sequence folder: left / right EventArray at sensor resolution and its labels."""

    def __init__(self, folder: Path):
        self.folder = folder
        meta_path = folder / "meta.json"
        try:
            self.meta = json.loads(meta_path.read_text())
        except FileNotFoundError:
            raise QuantizeError(f"{meta_path}: missing") from None
        self.name = self.meta.get("name", folder.name)
        files = self.meta.get("files", {"left": "left.raw", "right": "right.raw", "labels": "labels.npz"})
        try:
            w, h = self.meta["resolution"]
        except (KeyError, ValueError):
            raise QuantizeError(f"{meta_path}: missing key 'resolution' [w, h]") from None
        self.left = events.read_events(folder / files["left"], resolution=(w, h))
        self.right = events.read_events(folder / files["right"], resolution=(w, h))
        labels_path = folder / files.get("labels", "labels.npz")
        with np.load(labels_path, allow_pickle=False) as z:
            missing = [k for k in ("t_us", "joints_3d", "status", "gesture") if k not in z.files]
            if missing:
                raise QuantizeError(f"{labels_path}: missing array '{missing[0]}'")
            self.labels = {k: z[k] for k in ("t_us", "joints_3d", "status", "gesture")}
