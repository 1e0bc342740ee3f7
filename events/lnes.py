"""Locally-normalised event surfaces (LNES), vectorised.

An LNES summarises the events of one window ``[t_now - dT, t_now)`` as a
float32 image of shape ``(2, H, W)``, channels first as the backbone takes it.
Channel 0 is OFF (``p == 0``), channel 1 is ON (``p == 1``). An event of age
``a = t_now - t_i`` (microseconds, ``0 < a <= dT``) has weight
``1 - a / dT`` in ``[0, 1)``: recent events weigh close to 1, the oldest in
the window 0. Events outside the window are ignored.

Two modes:

``"newest"`` (what the EventHands / EventEgo3D code bases feed their nets):
    each (polarity, pixel) cell holds the weight of its newest event, so a
    newer event of one polarity overwrites older events of the same polarity
    at that pixel and leaves the other channel alone. Empty cells are 0.

``"signed_sum"`` (the EgoEV-HandPose paper's equation,
    ``S(x) = sum_i p_i * max(0, 1 - (t - t_i) / dT)`` with ``p_i`` in {-1, +1}):
    channel 1 holds the sum over the pixel's ON events, channel 0 the sum over
    its OFF events (both >= 0), so ``S = out[1] - out[0]`` exactly
    (:func:`signed_surface`). The paper states ``S`` is ``H x W x 2`` but its
    equation yields one signed channel; splitting the sum by polarity keeps
    the ``(2, H, W)`` shape of the other mode (one network input layer for
    both), keeps ``S`` recoverable, and also keeps the activity magnitude
    where ON and OFF events cancel, which a single signed channel would lose.

How: a scatter over a flat (polarity, y, x) index, one event at a time in
a compiled loop (:mod:`events.jit`), or where numba is missing the same
float32 operations in the same order through ``np.maximum.at`` /
``np.add.at`` (the two agree bit for bit). Since the weight grows with t,
the newest event of a cell is its largest weight, so a scatter-max is
exactly "newest wins" whatever the event order. Plain fancy assignment
``img[idx] = v`` is not used: NumPy does not define which of several writes
to one cell survives. ``python -m events bench`` measures both modes.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence

import numpy as np

from .array import EventArray
from .jit import enabled as jit_enabled
from .jit import njit, prefetch

__all__ = ["LNES_MODES", "DEFAULT_DT_US", "LnesConfig", "lnes", "lnes_sequence", "signed_surface"]

LNES_MODES = ("newest", "signed_sum")
DEFAULT_DT_US = 33_000


@dataclasses.dataclass(frozen=True)
class LnesConfig:
    """LNES settings: ``mode`` (one of :data:`LNES_MODES`) and ``dt_us``
    (window length, positive int microseconds)."""

    mode: str = "newest"
    dt_us: int = DEFAULT_DT_US

    def __post_init__(self):
        if not isinstance(self.mode, str):
            raise TypeError(f"mode must be a str, got {type(self.mode).__name__}")
        if self.mode not in LNES_MODES:
            raise ValueError(f"mode must be one of {LNES_MODES}, got {self.mode!r}")
        if isinstance(self.dt_us, bool) or not isinstance(self.dt_us, (int, np.integer)):
            raise TypeError(f"dt_us must be an int (microseconds), got {type(self.dt_us).__name__}")
        if self.dt_us <= 0:
            raise ValueError(f"dt_us must be positive, got {self.dt_us}")

    @classmethod
    def from_dict(cls, d: Mapping) -> "LnesConfig":
        """Build from a mapping such as a parsed YAML section; unknown keys,
        wrong types and bad values raise errors that name the key."""
        if not isinstance(d, Mapping):
            raise TypeError(f"LNES config must be a mapping, got {type(d).__name__}")
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - known, key=str)
        if unknown:
            raise KeyError(f"unknown LNES config key {unknown[0]!r}; known keys: {sorted(known)}")
        return cls(**d)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def _flat_index(events: EventArray, width: int, height: int) -> np.ndarray:
    """Flat index into a C-ordered (2, height, width) image, intp, shape (n,).

    intp because ``ufunc.at`` would convert a narrower index.
    """
    idx = np.multiply(events.p, height, dtype=np.intp)
    idx += events.y
    idx *= width
    idx += events.x
    return idx


def _weights(t: np.ndarray, t_now_us: int, dt_us: int) -> np.ndarray:
    """``1 - (t_now - t) / dT`` for t in the window, float32 (n,).

    The subtraction stays in int64: microsecond timestamps exceed float32's
    24-bit mantissa after 17 s.
    """
    return np.multiply(t - (t_now_us - dt_us), np.float32(1.0 / dt_us), dtype=np.float32)


def _image_shape(events: EventArray, resolution) -> tuple[int, int, int]:
    """(2, H, W) for the sensor, or for ``resolution`` = (width, height)."""
    width, height = events.width, events.height
    if resolution is not None:
        rw, rh = (int(v) for v in resolution)
        if rw < width or rh < height:
            raise ValueError(f"resolution {rw}x{rh} is smaller than the sensor's "
                             f"{width}x{height}")
        width, height = rw, rh
    return (2, height, width)


def _resolve_out(shape: tuple[int, int, int], out) -> np.ndarray:
    if out is None:
        return np.zeros(shape, np.float32)
    if (out.shape != shape or out.dtype != np.float32 or not out.flags.c_contiguous
            or not out.flags.writeable):
        raise ValueError(f"out must be a writeable C-contiguous float32 array of shape "
                         f"{shape}, got {out.dtype} {out.shape}")
    out.fill(0.0)
    return out


_PREFETCH_AHEAD = 64  # events ahead: far enough to cover a memory load, near enough to stay cached


def _lnes_compiled(t, x, y, p, start, dt_us, summed, height, width, flat):
    """LNES of the window's events (``start = t_now - dt_us``) into ``flat`` (float32,
    2 * height * width, zeros), the NumPy path's numbers bit for bit: the float32
    weight of ``_weights``, then a max ("newest") or a float32 add in event order
    ("signed_sum", ``summed``), as ``np.maximum.at`` / ``np.add.at`` apply them."""
    inv = np.float32(1.0 / dt_us)
    plane = height * width
    n = len(t)
    if summed:
        # Each add reads its pixel. The load of the event _PREFETCH_AHEAD places on is
        # started now, so noise scattered over an image larger than the caches does not
        # stall every add.
        for i in range(n):
            j = i + _PREFETCH_AHEAD
            if j < n:
                prefetch(flat, np.intp(p[j]) * plane + np.intp(y[j]) * width + x[j])
            flat[np.intp(p[i]) * plane + np.intp(y[i]) * width + x[i]] += np.float32(t[i] - start) * inv
        return
    # An event no older than every event before it carries the largest weight yet, so it
    # is stored without reading the pixel: in time-sorted windows that is every event, and
    # a load that misses the cache stalls the loop where a store does not (~4x here).
    newest = start
    for i in range(n):
        k = np.intp(p[i]) * plane + np.intp(y[i]) * width + x[i]
        w = np.float32(t[i] - start) * inv
        if t[i] >= newest:
            newest = t[i]
            flat[k] = w
        elif w > flat[k]:
            flat[k] = w


_lnes_loop = njit(_lnes_compiled)


def lnes(events: EventArray, t_now_us: int, dt_us: int = DEFAULT_DT_US, mode: str = "newest",
         out: np.ndarray | None = None, resolution: tuple[int, int] | None = None) -> np.ndarray:
    """LNES of the events in ``[t_now_us - dt_us, t_now_us)``.

    events: a time-sorted :class:`EventArray`; the window is located in
    O(log n), so the whole recording may be passed.
    t_now_us, dt_us: window end and length, microseconds.
    mode: ``"newest"`` or ``"signed_sum"`` (module docstring).
    out: optional float32 (2, H, W) buffer, overwritten and returned.
    resolution: optional (width, height) >= the sensor's, to pad the image at
    the right / bottom, e.g. 1280x720 -> 1280x736 for a stride-32 backbone.
    Returns float32 (2, H, W); channel 0 = OFF, 1 = ON.
    """
    cfg = LnesConfig(mode=mode, dt_us=dt_us)
    img = _resolve_out(_image_shape(events, resolution), out)
    win = events.window(t_now_us - cfg.dt_us, t_now_us)
    if not len(win):
        return img
    _, height, width = img.shape
    flat = img.reshape(-1)  # a view: img is C-contiguous
    start = t_now_us - cfg.dt_us
    if jit_enabled():
        _lnes_loop(win.t, win.x, win.y, win.p, start, cfg.dt_us, cfg.mode == "signed_sum",
                   height, width, flat)
        return img
    idx = _flat_index(win, width, height)
    weights = _weights(win.t, t_now_us, cfg.dt_us)
    (np.maximum if cfg.mode == "newest" else np.add).at(flat, idx, weights)
    return img


def lnes_sequence(events: EventArray, t_ends_us: Sequence[int], dt_us: int = DEFAULT_DT_US,
                  mode: str = "newest", resolution: tuple[int, int] | None = None) -> np.ndarray:
    """LNES for each window end in ``t_ends_us``: float32 (N, 2, H, W).

    Each frame costs O(log n + events in its window), so overlapping or
    sparse window ends are both fine.
    """
    t_ends = [int(t) for t in t_ends_us]
    frames = np.zeros((len(t_ends),) + _image_shape(events, resolution), np.float32)
    for k, t_end in enumerate(t_ends):
        lnes(events, t_end, dt_us, mode, out=frames[k], resolution=resolution)
    return frames


def signed_surface(img: np.ndarray) -> np.ndarray:
    """The paper's single signed surface ``S = ON - OFF`` from a (2, H, W)
    LNES, float32 (H, W). Exact for ``"signed_sum"`` images."""
    if img.ndim != 3 or img.shape[0] != 2:
        raise ValueError(f"img must have shape (2, H, W), got {img.shape}")
    return img[1] - img[0]
