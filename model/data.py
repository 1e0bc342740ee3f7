"""Training data from a dataset in the `sim/` layout (which real recordings are converted into).

`StereoFrames` gives one stereo frame per item: LNES of both views at the model's
input resolution, the gate's previous-frame inputs, and the targets. `KeypointClips`
gives T-frame windows of cached 2D keypoints for the classifier.

The gate is trained with teacher forcing: its buffer is the previous frame's LNES and
its mask the previous frame's ground-truth hand mask, so a training item needs no
recurrence; at inference the runtime feeds the backbone's own outputs back.
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

import events
from common import file_sha256
from dataset import STATUS_INVALID, load_dataset, load_sequence, sequence_files

from .config import ModelConfig
from .egoev import HEATMAP_STRIDE

VISIBILITY_OUT_OF_VIEW = 2


@dataclass(frozen=True)
class Augment:
    """polarity_swap: probability of exchanging ON and OFF; window_jitter: the LNES window
    length dT is drawn from dT * [1 - j, 1 + j].

    The rest makes each training item's views look like another sensor's, so that a model
    does not learn one camera's fixed pattern (each draw holds for both windows of an item,
    and differs between the views):
    event_drop: each view loses a fraction U(0, event_drop) of its events (higher
    contrast thresholds); drop_pattern: the standard deviation of that fraction across
    pixels (threshold mismatch); noise_hz: background activity added at U(0, noise_hz)
    events per pixel and second; hot_pixels: U(0, hot_pixels) of the pixels made hot,
    firing at 20-300 Hz.
    """
    polarity_swap: float = 0.0
    window_jitter: float = 0.0
    event_drop: float = 0.0
    drop_pattern: float = 0.0
    noise_hz: float = 0.0
    hot_pixels: float = 0.0

    @property
    def changes_sensor(self) -> bool:
        return bool(self.event_drop or self.drop_pattern or self.noise_hz or self.hot_pixels)


@dataclass(frozen=True)
class SensorDraw:
    """One view's drawn sensor: keep (H*W,) probability that an event survives at each
    pixel, or None; noise_hz per pixel; hot_idx (K,) flat pixels, hot_hz (K,) their rates."""
    keep: np.ndarray | None
    noise_hz: float
    hot_idx: np.ndarray
    hot_hz: np.ndarray


def draw_sensor(augment: Augment, width: int, height: int, rng: np.random.Generator) -> SensorDraw:
    """A SensorDraw within the ranges of `augment`."""
    npx = width * height
    keep = None
    if augment.event_drop or augment.drop_pattern:
        drop = rng.uniform(0, augment.event_drop) + augment.drop_pattern * rng.standard_normal(npx)
        keep = (1.0 - drop.clip(0.0, 1.0)).astype(np.float32)
    n_hot = rng.binomial(npx, rng.uniform(0, augment.hot_pixels)) if augment.hot_pixels else 0
    return SensorDraw(keep, float(rng.uniform(0, augment.noise_hz)) if augment.noise_hz else 0.0,
                      rng.choice(npx, n_hot, replace=False), rng.uniform(20.0, 300.0, n_hot))


def resensed_window(ev: events.EventArray, t_end_us: int, dt_us: int, sensor: SensorDraw,
                    rng: np.random.Generator) -> events.EventArray:
    """The events of [t_end - dt, t_end) as `sensor` would have seen them: events dropped
    per pixel, background and hot-pixel events (random polarity) added. Time-sorted."""
    win = ev.window(t_end_us - dt_us, t_end_us)
    w, h = ev.width, ev.height
    t, x, y, p = win.t, win.x, win.y, win.p
    if sensor.keep is not None and len(win):
        kept = rng.random(len(win)) < sensor.keep[y.astype(np.int64) * w + x]
        t, x, y, p = t[kept], x[kept], y[kept], p[kept]
    seconds = dt_us * 1e-6
    n_noise = rng.poisson(sensor.noise_hz * w * h * seconds)
    hot = np.repeat(sensor.hot_idx, rng.poisson(sensor.hot_hz * seconds))
    pix = np.concatenate([rng.integers(0, w * h, n_noise), hot])
    if not pix.size:
        return win if sensor.keep is None else events.EventArray.from_arrays(t, x, y, p, w, h)
    return events.EventArray.from_arrays(
        np.concatenate([t, rng.integers(t_end_us - dt_us, t_end_us, pix.size)]),
        np.concatenate([x, (pix % w).astype(np.uint16)]), np.concatenate([y, (pix // w).astype(np.uint16)]),
        np.concatenate([p, rng.integers(0, 2, pix.size).astype(p.dtype)]), w, h, sort=True)


def split_hash(names: list[str]) -> str:
    """sha256 of the sorted sequence names: identifies the data a checkpoint was trained on."""
    return hashlib.sha256(json.dumps(sorted(names)).encode()).hexdigest()


def scale_pixels(uv: np.ndarray, sx: float, sy: float) -> np.ndarray:
    """Pixel coordinates (..., 2) on a grid resampled by (sx, sy): u' = (u + 0.5) s - 0.5."""
    return (uv + 0.5) * np.array([sx, sy], dtype=uv.dtype) - 0.5


def downsample_masks(masks: np.ndarray, stride: int) -> np.ndarray:
    """(..., H, W) bool -> (..., H/stride, W/stride) float32 fraction of hand pixels."""
    *lead, h, w = masks.shape
    blocks = masks.reshape(*lead, h // stride, stride, w // stride, stride)
    return blocks.mean(axis=(-3, -1), dtype=np.float32)


class SequenceCache:
    """One sequence's events (rescaled to the model grid) and labels, loaded once."""

    def __init__(self, seq, width: int, height: int):
        self.name, self.meta = seq.name, seq.meta
        src_w, src_h = seq.left.width, seq.left.height
        if src_w % width or src_h % height:
            raise ValueError(f"{seq.name}: sensor {src_w}x{src_h} is not an integer multiple of the model input "
                             f"{width}x{height}")
        self.views = (seq.left.rescaled(width, height), seq.right.rescaled(width, height))
        lab = seq.labels
        sx, sy = width / src_w, height / src_h
        self.t_us = lab["t_us"]
        self.joints_3d = lab["joints_3d"].astype(np.float32)
        self.joints_2d = scale_pixels(lab["joints_2d"].astype(np.float32), sx, sy)
        valid = lab["status"] != STATUS_INVALID
        self.valid_3d = valid
        self.valid_2d = valid[:, None, :] & (lab["visibility"] != VISIBILITY_OUT_OF_VIEW)
        # Masks go to the model grid, then to the heatmap grid, as fractions of hand pixels.
        stride = (src_h // height) * HEATMAP_STRIDE
        self.masks = downsample_masks(lab["masks"], stride) if src_h // height == src_w // width else None
        if self.masks is None:
            raise ValueError(f"{seq.name}: sensor {src_w}x{src_h} and model {width}x{height} differ in aspect")
        self.gesture = int(lab["gesture"])
        self.lighting = int(lab["lighting"])


# An LNES cell in "newest" mode is a function of one number: the age a = t_now - t of its
# newest event. Stored for the longest window augmentation can draw (dT * (1 + jitter)),
# the age gives the LNES of any shorter window dT' exactly, (dT' - a) / dT' where a <= dT'
# and 0 elsewhere, in the float32 operations of events.lnes. One pass over the events
# serves every jittered window of every epoch, and the gate's previous-frame LNES is the
# previous frame's entry.
INPUT_CACHE_VERSION = 1


def newest_ages(ev: events.EventArray, t_now_us: int, dt_us: int) -> tuple[np.ndarray, np.ndarray]:
    """The cells with an event in [t_now - dt, t_now): flat index into a (2, H, W) LNES
    (uint32, ascending) and the age of each cell's newest event (int64 us, 1..dt)."""
    win = ev.window(t_now_us - dt_us, t_now_us)
    if not len(win):
        return np.zeros(0, np.uint32), np.zeros(0, np.int64)
    flat = (win.p.astype(np.int64) * ev.height + win.y) * ev.width + win.x
    # Time-sorted, so a cell's newest event is its last one: its first in reverse order.
    cells, first_reversed = np.unique(flat[::-1], return_index=True)
    return cells.astype(np.uint32), t_now_us - win.t[len(win) - 1 - first_reversed].astype(np.int64)


def lnes_from_ages(cells: np.ndarray, ages: np.ndarray, dt_us: int, out: np.ndarray) -> np.ndarray:
    """The "newest" LNES of window dt_us into `out` (float32 (2, H, W), overwritten) from
    `newest_ages` of a window at least as long; events.lnes's numbers bit for bit."""
    out.fill(0.0)
    keep = ages <= dt_us
    out.reshape(-1)[cells[keep]] = np.multiply(dt_us - ages[keep].astype(np.int64), np.float32(1.0 / dt_us),
                                               dtype=np.float32)
    return out


def dataset_files_hash(root, names: list[str]) -> str:
    """sha256 over the named sequences' event and label files (name, role, bytes)."""
    data = load_dataset(root)
    digest = hashlib.sha256()
    for name in sorted(names):
        for role, path in sorted(sequence_files(data.path(name)).items()):
            digest.update(f"{name}/{role}:{file_sha256(path)}".encode())
    return digest.hexdigest()


class InputCache:
    """Newest-event ages of every frame and view of a StereoFrames, memory-mapped from
    `<folder>`: cells.npy (uint32), ages.npy (uint16 or uint32 us) and offsets.npy (int64,
    (2 * frames + 1,)); entry 2 * frame + view spans offsets[e]:offsets[e + 1]."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self.cells = np.load(self.folder / "cells.npy", mmap_mode="r")
        self.ages = np.load(self.folder / "ages.npy", mmap_mode="r")
        self.offsets = np.load(self.folder / "offsets.npy")
        self.max_dt_us = int(json.loads((self.folder / "meta.json").read_text())["max_dt_us"])

    @staticmethod
    def key(data_hash: str, width: int, height: int, max_dt_us: int) -> str:
        """The folder name: the data, the model grid, the longest window and the format."""
        spec = json.dumps([INPUT_CACHE_VERSION, data_hash, width, height, max_dt_us])
        return hashlib.sha256(spec.encode()).hexdigest()[:20]

    @classmethod
    def open_or_build(cls, root: Path, data_hash: str, sequences: list["SequenceCache"], max_dt_us: int,
                      log=print) -> "InputCache":
        """The cache of `sequences` (whose files hash to `data_hash`) under `root`, computed
        first where it is not there. The folder is written beside its place and renamed
        into it, so an interrupted build leaves nothing that could be read."""
        width, height = sequences[0].views[0].width, sequences[0].views[0].height
        folder = Path(root) / cls.key(data_hash, width, height, max_dt_us)
        if (folder / "meta.json").exists():
            return cls(folder)
        from tqdm import tqdm
        cells, ages, counts = [], [], [0]
        for seq in tqdm(sequences, desc="input cache", disable=log is None):
            for t in seq.t_us:
                for ev in seq.views:
                    c, a = newest_ages(ev, int(t), max_dt_us)
                    cells.append(c)
                    ages.append(a)
                    counts.append(len(c))
        folder.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=folder.parent, prefix=f".{folder.name}."))
        try:
            np.save(tmp / "cells.npy", np.concatenate(cells))
            np.save(tmp / "ages.npy", np.concatenate(ages).astype(np.uint16 if max_dt_us < 1 << 16 else np.uint32))
            np.save(tmp / "offsets.npy", np.cumsum(counts, dtype=np.int64))
            (tmp / "meta.json").write_text(json.dumps({"version": INPUT_CACHE_VERSION, "data_hash": data_hash,
                                                       "width": width, "height": height, "max_dt_us": max_dt_us,
                                                       "frames": sum(len(s.t_us) for s in sequences)}))
            os.replace(tmp, folder)
        except OSError:
            shutil.rmtree(tmp, ignore_errors=True)
            if not (folder / "meta.json").exists():  # not another process's build finishing first
                raise
        if log is not None:
            log(f"input cache: {folder} ({sum(f.stat().st_size for f in folder.iterdir()) / 2**20:.0f} MiB)")
        return cls(folder)

    def lnes(self, frame: int, dt_us: int, out: np.ndarray) -> np.ndarray:
        """Both views' LNES of window dt_us at `frame` into `out` (float32 (2, 2, H, W))."""
        if dt_us > self.max_dt_us:
            raise ValueError(f"{self.folder}: window {dt_us} us is longer than the cached {self.max_dt_us} us")
        for v in range(2):
            a, b = self.offsets[2 * frame + v], self.offsets[2 * frame + v + 1]
            lnes_from_ages(self.cells[a:b], self.ages[a:b], dt_us, out[v])
        return out


class StereoFrames(Dataset):
    """Items: dict of tensors for one stereo frame (see `__getitem__`).

    Indexing takes an int, or (int, seed) so that augmentation is a function of the
    sampler's seed and a resumed run sees the same augmented data.
    """

    def __init__(self, root, names: list[str], cfg: ModelConfig, augment: Augment = Augment(),
                 caches: list[SequenceCache] | None = None, inputs: InputCache | None = None):
        # The LNES settings are the model config's, so training and every later stage agree.
        self.cfg, self.dt_us, self.mode, self.augment = cfg, cfg.input.lnes_dt_us, cfg.input.lnes_mode, augment
        h, w = cfg.input.height, cfg.input.width
        dataset = load_dataset(root)
        rig = dataset.rig.scaled(w, h).to_torch_inputs()
        self.rig = {k: torch.as_tensor(np.asarray(v), dtype=torch.float32) for k, v in rig.items()}
        self.sequences = caches if caches is not None else [SequenceCache(load_sequence(dataset.path(n)), w, h)
                                                            for n in names]
        self.index = [(s, f) for s, seq in enumerate(self.sequences) for f in range(len(seq.t_us))]
        self.offsets = np.cumsum([0] + [len(seq.t_us) for seq in self.sequences])
        self.inputs = None
        if inputs is not None:
            self.use_inputs(inputs)

    @property
    def max_window_us(self) -> int:
        """The longest LNES window an item can draw (window jitter), microseconds."""
        return int(self.dt_us * (1 + self.augment.window_jitter)) + 1

    def use_inputs(self, inputs: InputCache) -> None:
        """Take LNES from `inputs` (made from these sequences) instead of the events."""
        if self.mode != "newest" or self.augment.changes_sensor:
            raise ValueError(f"{inputs.folder}: the input cache holds 'newest' LNES of the recorded sensor; "
                             f"this dataset draws mode {self.mode!r}"
                             + (" with sensor augmentation" if self.augment.changes_sensor else ""))
        if inputs.max_dt_us < self.max_window_us or len(inputs.offsets) != 2 * len(self.index) + 1:
            raise ValueError(f"{inputs.folder}: made for other frames or a shorter window than this dataset's")
        self.inputs = inputs

    def __len__(self) -> int:
        return len(self.index)

    def sequence_frames(self, s: int) -> "_SequenceFrames":
        """Sequence s's items in time order (no augmentation), for frame-by-frame inference."""
        return _SequenceFrames(self, s)

    def _lnes(self, seq: SequenceCache, t_us: int, dt_us: int, swap: bool,
              sensors: tuple[SensorDraw, SensorDraw] | None = None,
              rng: np.random.Generator | None = None) -> np.ndarray:
        h, w = self.cfg.input.height, self.cfg.input.width
        out = np.zeros((2, 2, h, w), dtype=np.float32)
        if t_us > 0:
            for v, ev in enumerate(seq.views):
                if sensors is not None:
                    ev = resensed_window(ev, t_us, dt_us, sensors[v], rng)
                events.lnes(ev, t_us, dt_us, mode=self.mode, out=out[v])
        return out[:, ::-1].copy() if swap else out

    def _cached_lnes(self, i: int | None, dt_us: int, swap: bool) -> np.ndarray:
        out = np.zeros((2, 2, self.cfg.input.height, self.cfg.input.width), dtype=np.float32)
        if i is not None:
            self.inputs.lnes(i, dt_us, out)
        return out[:, ::-1].copy() if swap else out

    def __getitem__(self, key) -> dict[str, torch.Tensor]:
        """lnes (2, 2, H, W), gate_buffer (2, 2, H, W), gate_mask (2, 1, h, w), joints_3d (42, 3) mm,
        joints_2d (2, 42, 2) px, valid_3d (42,), valid_2d (2, 42), masks (2, h, w) in [0, 1],
        gesture (), lighting (), and the rig K (2, 3, 3), dist (2, 5), R (3, 3), T (3,) mm."""
        i, seed = key if isinstance(key, tuple) else (key, None)
        s, f = self.index[i]
        seq = self.sequences[s]
        rng = np.random.default_rng(seed) if seed is not None else None
        swap = bool(rng is not None and rng.random() < self.augment.polarity_swap)
        dt = self.dt_us
        if rng is not None and self.augment.window_jitter:
            dt = int(dt * rng.uniform(1 - self.augment.window_jitter, 1 + self.augment.window_jitter))
        sensors = None
        if rng is not None and self.augment.changes_sensor:
            sensors = tuple(draw_sensor(self.augment, ev.width, ev.height, rng) for ev in seq.views)
        prev_t = int(seq.t_us[f - 1]) if f > 0 else 0
        prev_mask = seq.masks[f - 1] if f > 0 else np.zeros_like(seq.masks[0])
        if self.inputs is not None:
            lnes, gate = self._cached_lnes(i, dt, swap), self._cached_lnes(i - 1 if f > 0 else None, dt, swap)
        else:
            lnes = self._lnes(seq, int(seq.t_us[f]), dt, swap, sensors, rng)
            gate = self._lnes(seq, prev_t, dt, swap, sensors, rng)
        return {
            "lnes": torch.from_numpy(lnes),
            "gate_buffer": torch.from_numpy(gate),
            "gate_mask": torch.from_numpy(prev_mask[:, None].copy()),
            "joints_3d": torch.from_numpy(seq.joints_3d[f]),
            "joints_2d": torch.from_numpy(seq.joints_2d[f]),
            "valid_3d": torch.from_numpy(seq.valid_3d[f]),
            "valid_2d": torch.from_numpy(seq.valid_2d[f]),
            "masks": torch.from_numpy(seq.masks[f]),
            "gesture": torch.tensor(seq.gesture),
            "lighting": torch.tensor(seq.lighting),
            **self.rig,
        }


class _SequenceFrames:
    def __init__(self, frames: StereoFrames, s: int):
        self.frames, self.start = frames, int(frames.offsets[s])
        self.count = int(frames.offsets[s + 1]) - self.start

    def __len__(self) -> int:
        return self.count

    def __getitem__(self, f: int) -> dict[str, torch.Tensor]:
        return self.frames[self.start + f]


class KeypointClips(Dataset):
    """T-frame windows of per-frame keypoints (F, 2, 42, 2) px and their confidence (F, 2, 42),
    labelled with the sequence's gesture.

    Windows start every `stride` frames; sequences shorter than T give one window padded
    by repeating their last frame.
    """

    def __init__(self, keypoints: list[np.ndarray], confidence: list[np.ndarray], labels: list[int],
                 frames: int, stride: int):
        self.frames = frames
        self.windows = []
        for k, (kp, conf, label) in enumerate(zip(keypoints, confidence, labels, strict=True)):
            if conf.shape != kp.shape[:-1]:
                raise ValueError(f"sequence {k}: confidence {conf.shape} does not match keypoints {kp.shape}")
            starts = range(0, max(1, len(kp) - frames + 1), stride)
            self.windows += [(k, s, label) for s in starts]
        self.keypoints, self.confidence = keypoints, confidence

    def __len__(self) -> int:
        return len(self.windows)

    def _window(self, x: np.ndarray, start: int) -> np.ndarray:
        x = x[start:start + self.frames]
        if len(x) < self.frames:
            x = np.concatenate([x, np.repeat(x[-1:], self.frames - len(x), axis=0)])
        return x.astype(np.float32)

    def __getitem__(self, key) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(T, 2, 42, 2) px, (T, 2, 42) confidence, () label."""
        i = key[0] if isinstance(key, tuple) else key
        k, start, label = self.windows[i]
        return (torch.from_numpy(self._window(self.keypoints[k], start)),
                torch.from_numpy(self._window(self.confidence[k], start)), torch.tensor(label))
