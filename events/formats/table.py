"""Whole-file formats that store one row per event with absolute timestamps
(npz, CSV): the resolution rule and the clean-up they share.

Resolution, in order: the caller's ``resolution=(w, h)``; the file's own
metadata; otherwise the smallest sensor holding every event,
``(max x + 1, max y + 1)`` (:data:`DEFAULT_RESOLUTION`, the EVK4's 1280 x 720,
for a file without events).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .common import DecodeStats, ResolutionSource

__all__ = ["DEFAULT_RESOLUTION", "resolve_resolution", "clean_table"]

DEFAULT_RESOLUTION = (1280, 720)


def resolve_resolution(x: np.ndarray, y: np.ndarray, resolution, meta,
                       meta_keys: str = "width / height"):
    """``(width, height, ResolutionSource)``, see the module docstring; ``meta`` is the
    file's (w, h) or None, ``meta_keys`` names where the file keeps it."""
    if resolution is not None:
        return int(resolution[0]), int(resolution[1]), ResolutionSource("option")
    if meta is not None:
        return int(meta[0]), int(meta[1]), ResolutionSource("metadata", meta_keys)
    if not len(x):
        w, h = DEFAULT_RESOLUTION
        return w, h, ResolutionSource("default", f"no events and no {meta_keys}: the EVK4's "
                                      f"{w} x {h}")
    # Clip so that a negative or absurd coordinate (counted as out of bounds
    # later) cannot make an invalid sensor size.
    return (int(np.clip(x.max(), 0, (1 << 16) - 1)) + 1,
            int(np.clip(y.max(), 0, (1 << 16) - 1)) + 1, ResolutionSource("extent"))


def outside_sensor(x: np.ndarray, y: np.ndarray, width: int, height: int) -> np.ndarray:
    """(n,) bool: coordinates off a width x height sensor, negative ones included (signed
    columns in npz, CSV and HDF5 files)."""
    return (x < 0) | (x >= width) | (y < 0) | (y >= height)


def clean_table(t, x, y, p, width: int, height: int, stats: DecodeStats,
                offset_of: Callable[[int], int | None]):
    """Drop events outside the sensor and stable-sort by t, counting both
    (``out_of_bounds``, ``non_monotonic``); ``offset_of(i)`` gives the byte
    offset of input row i for the stats. Returns t int64, x, y uint16, p int8."""
    n = len(t)
    bad = outside_sensor(x, y, width, height)
    if bad.any():
        first = int(np.argmax(bad))
        stats.note("out_of_bounds", int(bad.sum()), offset_of(first))
        keep = np.flatnonzero(~bad)
    else:
        keep = None
    t = t.astype(np.int64, copy=False)
    if keep is not None:
        t, x, y, p = t[keep], x[keep], y[keep], p[keep]
    if len(t) > 1:
        late = t < np.maximum.accumulate(t)
        if late.any():
            first = int(np.argmax(late))
            stats.note("non_monotonic", int(late.sum()),
                       offset_of(int(keep[first]) if keep is not None else first))
            order = np.argsort(t, kind="stable")
            t, x, y, p = t[order], x[order], y[order], p[order]
    stats.events += len(t)
    stats.words += n
    return t, x.astype(np.uint16), y.astype(np.uint16), (p > 0).astype(np.int8)
