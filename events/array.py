"""Time-sorted event arrays.

An :class:`EventArray` holds one camera's contrast-detection events as four
parallel 1-D numpy arrays rather than one structured array:

* ``t``  int64, microseconds, non-decreasing;
* ``x``  uint16, column, ``0 <= x < width``;
* ``y``  uint16, row, ``0 <= y < height``;
* ``p``  int8, polarity: 1 = ON (brightness increase), 0 = OFF (decrease),
  the way Prophesee stores it. :meth:`EventArray.signed_polarity` gives +1/-1.

Why parallel arrays: every hot operation reads one field at a time
(``searchsorted`` on ``t``, index arithmetic on ``x``/``y``/``p``). Fields of a
structured array are strided views, and ``np.searchsorted`` on a strided view
copies it first, which turns an O(log n) window lookup into O(n) (measured:
3 us vs 34 ms on 10 M events).
Contiguous fields also vectorise better. Slicing costs four views.

The sensor resolution (``width``, ``height``) travels with the events because
it is needed to build images and to validate coordinates.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Sequence

import numpy as np

__all__ = ["EventArray", "EventStats", "concatenate"]

_FIELDS = (("t", np.int64), ("x", np.uint16), ("y", np.uint16), ("p", np.int8))
_MAX_SIDE = 1 << 16  # uint16 coordinates address at most 65536 columns / rows


@dataclasses.dataclass(frozen=True)
class EventStats:
    """Summary of an event array.

    Rates are events per second. ``peak_rate_ev_s`` is the largest count in a
    bin of ``peak_bin_us`` microseconds (bins start at the first event) scaled
    to events per second; 1 ms bins resolve the bursts a 33 ms LNES window
    sees while staying robust to single-timestamp clumps from the sensor's
    readout. ``max_pixel_count`` is the most events any one pixel fired (both
    polarities), a quick hot-pixel indicator.
    """

    count: int
    duration_s: float
    mean_rate_ev_s: float
    peak_rate_ev_s: float
    peak_bin_us: int
    on_fraction: float
    max_pixel_count: int

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def _first_bad(mask: np.ndarray) -> int | None:
    """Index of the first True in a boolean array, or None."""
    if not mask.any():
        return None
    return int(np.argmax(mask))


def _check_side(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an int, got {type(value).__name__}")
    if not 0 < value <= _MAX_SIDE:
        raise ValueError(f"{name} must be in 1..{_MAX_SIDE}, got {value}")
    return int(value)


def _as_field(name: str, values, dtype, upper: int | None) -> np.ndarray:
    """Validate one input column and return it as a read-only array of ``dtype``.

    The range check runs on the caller's dtype, before the cast, so that a
    negative or oversized coordinate is reported rather than wrapped.
    """
    a = np.asarray(values)
    if a.ndim != 1:
        raise ValueError(f"{name} must be 1-D, got shape {a.shape}")
    if a.dtype == np.bool_ and name == "p":
        a = a.astype(np.int8)
    if a.size and not np.issubdtype(a.dtype, np.integer):
        raise TypeError(f"{name} must have an integer dtype, got {a.dtype}")
    if a.size and name == "p":
        bad = _first_bad((a != 0) & (a != 1))
        if bad is not None:
            raise ValueError(
                f"p must be 0 (OFF) or 1 (ON); p[{bad}] = {a[bad]} "
                "(convert signed polarity with p > 0)"
            )
    elif a.size and upper is not None:
        bad = _first_bad((a < 0) | (a >= upper))
        if bad is not None:
            limit = "width" if name == "x" else "height"
            raise ValueError(
                f"{name}[{bad}] = {a[bad]} is outside 0..{upper - 1} ({limit}={upper})"
            )
    out = a.astype(dtype, copy=False).view()  # a view so the caller's flags stay theirs
    out.flags.writeable = False
    return out


class EventArray:
    """Time-sorted events of one sensor; see the module docstring for fields.

    Build with :meth:`from_arrays` or :meth:`empty`. ``len()`` is the event
    count. Indexing by a slice (view, O(1)), a boolean mask or an integer
    array (copies) returns an ``EventArray``; an integer returns a length-1
    ``EventArray``. Field arrays are read-only so that slices cannot break
    the sort invariant behind a caller's back.
    """

    __slots__ = ("t", "x", "y", "p", "width", "height")

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    p: np.ndarray
    width: int
    height: int

    def __init__(self, *args, **kwargs):
        raise TypeError("use EventArray.from_arrays(...) or EventArray.empty(...)")

    @classmethod
    def _trusted(cls, t, x, y, p, width, height) -> "EventArray":
        # Skips validation: only for arrays derived from an already valid EventArray.
        self = object.__new__(cls)
        self.t, self.x, self.y, self.p = t, x, y, p
        self.width, self.height = width, height
        return self

    @classmethod
    def from_arrays(cls, t, x, y, p, width: int, height: int, *, sort: bool = False) -> "EventArray":
        """Validate four equal-length columns and wrap them.

        t: integer microseconds, non-decreasing (or any order with
        ``sort=True``, which applies a stable sort). x, y: integer pixel
        coordinates inside ``width`` x ``height``. p: 0/1 (or bool).
        Arrays already of the target dtype are shared, not copied.
        Errors name the bad field and its first bad index.
        """
        width = _check_side("width", width)
        height = _check_side("height", height)
        upper = {"t": None, "x": width, "y": height, "p": None}
        cols = {
            name: _as_field(name, v, dtype, upper[name])
            for (name, dtype), v in zip(_FIELDS, (t, x, y, p))
        }
        n = len(cols["t"])
        for name, a in cols.items():
            if len(a) != n:
                raise ValueError(f"{name} has length {len(a)} but t has length {n}")
        if n > 1:
            back = _first_bad(cols["t"][1:] < cols["t"][:-1])
            if back is not None:
                if not sort:
                    i = back + 1
                    raise ValueError(
                        f"t must be non-decreasing: t[{i}] = {cols['t'][i]} < "
                        f"t[{i - 1}] = {cols['t'][i - 1]} (pass sort=True to sort)"
                    )
                order = np.argsort(cols["t"], kind="stable")
                cols = {k: _readonly(a[order]) for k, a in cols.items()}
        return cls._trusted(cols["t"], cols["x"], cols["y"], cols["p"], width, height)

    @classmethod
    def empty(cls, width: int, height: int) -> "EventArray":
        """A zero-length array of a ``width`` x ``height`` sensor."""
        return cls.from_arrays([], [], [], [], width, height)

    # -- container protocol -------------------------------------------------

    def __len__(self) -> int:
        return len(self.t)

    def __getitem__(self, key) -> "EventArray":
        if isinstance(key, (int, np.integer)) and not isinstance(key, bool):
            i = int(key) + len(self) if key < 0 else int(key)
            if not 0 <= i < len(self):
                raise IndexError(f"index {key} out of range for {len(self)} events")
            key = slice(i, i + 1)
        if isinstance(key, slice):
            if key.step is not None and key.step < 0:
                raise IndexError("a negative slice step would unsort t")
            return self._trusted(self.t[key], self.x[key], self.y[key], self.p[key],
                                 self.width, self.height)
        key = np.asarray(key)
        if key.dtype == np.bool_:
            if key.shape != self.t.shape:
                raise IndexError(f"mask has shape {key.shape}, expected {self.t.shape}")
        elif np.issubdtype(key.dtype, np.integer):
            if key.ndim != 1:
                raise IndexError(f"index array must be 1-D, got shape {key.shape}")
            if key.size > 1 and np.any(self.t[key[1:]] < self.t[key[:-1]]):
                raise IndexError("index array would unsort t; sort the indices first")
        else:
            raise IndexError(f"cannot index EventArray with dtype {key.dtype}")
        return self._trusted(*(_readonly(a[key]) for a in (self.t, self.x, self.y, self.p)),
                             self.width, self.height)

    def __repr__(self) -> str:
        span = f", t=[{self.t[0]}, {self.t[-1]}] us" if len(self) else ""
        return f"EventArray(n={len(self)}, {self.width}x{self.height}{span})"

    def rescaled(self, width: int, height: int) -> "EventArray":
        """The same events on a coarser (or finer) pixel grid of width x height.

        Sensor pixel x lands in pixel floor(x * width / self.width), so output pixel j
        gathers the sensor pixels whose centres lie in it; a camera matrix follows with
        u' = (u + 0.5) * width / self.width - 0.5. Times and polarities are unchanged.
        """
        if width <= 0 or height <= 0:
            raise ValueError(f"rescaled: width and height must be positive, got {width}x{height}")
        x = (self.x.astype(np.int64) * width // self.width).astype(np.uint16)
        y = (self.y.astype(np.int64) * height // self.height).astype(np.uint16)
        return EventArray._trusted(self.t, _readonly(x), _readonly(y), self.p, width, height)

    # -- polarity and time ----------------------------------------------------

    def signed_polarity(self) -> np.ndarray:
        """Polarity as int8 +1 (ON) / -1 (OFF), shape (n,)."""
        return (self.p * np.int8(2) - np.int8(1)).astype(np.int8, copy=False)

    @property
    def duration_us(self) -> int:
        """``t[-1] - t[0]`` in microseconds; 0 for fewer than two events."""
        return int(self.t[-1] - self.t[0]) if len(self) > 1 else 0

    def window(self, t_start_us: int, t_end_us: int) -> "EventArray":
        """Events with ``t_start_us <= t < t_end_us`` as a view; O(log n)."""
        i0, i1 = np.searchsorted(self.t, (t_start_us, t_end_us), side="left")
        return self[int(i0):int(max(i0, i1))]

    def iter_windows(self, dt_us: int, start: int | None = None, end: int | None = None,
                     step_us: int | None = None) -> Iterator[tuple[int, "EventArray"]]:
        """Yield ``(t_end, events in [t_end - dt_us, t_end))``.

        ``t_end`` runs ``start + dt_us, start + dt_us + step_us, ...`` and stops
        after the first window that reaches ``end`` (``t_end >= end``), so with
        ``step_us <= dt_us`` every event in ``[start, end)`` lands in some
        window. Defaults: ``start`` = first event, ``end`` = last event + 1,
        ``step_us`` = ``dt_us`` (back-to-back windows). All window bounds are
        located with one vectorised ``searchsorted``; the windows are views.
        """
        if dt_us <= 0:
            raise ValueError(f"dt_us must be positive, got {dt_us}")
        step_us = dt_us if step_us is None else step_us
        if step_us <= 0:
            raise ValueError(f"step_us must be positive, got {step_us}")
        if start is None or end is None:
            if not len(self):
                return
            start = int(self.t[0]) if start is None else start
            end = int(self.t[-1]) + 1 if end is None else end
        if end <= start:
            return
        count = -(-(end - start - dt_us) // step_us) + 1 if end - start > dt_us else 1
        ends = start + dt_us + step_us * np.arange(count, dtype=np.int64)
        lo = np.searchsorted(self.t, ends - dt_us, side="left")
        hi = np.searchsorted(self.t, ends, side="left")
        for t_end, i0, i1 in zip(ends.tolist(), lo.tolist(), hi.tolist()):
            yield t_end, self[i0:i1]

    def stats(self, peak_bin_us: int = 1000) -> EventStats:
        """Count, duration, mean / peak rate, ON fraction, busiest pixel.

        The mean rate is ``count / duration`` (0 when the duration is 0).
        The last peak bin may be partial, so the peak can only be under-read.
        """
        if peak_bin_us <= 0:
            raise ValueError(f"peak_bin_us must be positive, got {peak_bin_us}")
        n = len(self)
        if n == 0:
            return EventStats(0, 0.0, 0.0, 0.0, peak_bin_us, 0.0, 0)
        dur_s = self.duration_us * 1e-6
        bins = np.bincount((self.t - self.t[0]) // peak_bin_us)
        pix = np.bincount(self.y.astype(np.intp) * self.width + self.x)
        return EventStats(
            count=n,
            duration_s=dur_s,
            mean_rate_ev_s=n / dur_s if dur_s > 0 else 0.0,
            peak_rate_ev_s=float(bins.max()) * 1e6 / peak_bin_us,
            peak_bin_us=peak_bin_us,
            on_fraction=float(np.count_nonzero(self.p)) / n,
            max_pixel_count=int(pix.max()),
        )


def _readonly(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


def concatenate(parts: Sequence[EventArray]) -> EventArray:
    """Join arrays of one sensor end to end; O(total) copy.

    Each part is already sorted, so only the seams are checked: the first
    event of part k must not precede the last event of part k-1.
    """
    parts = list(parts)
    if not parts:
        raise ValueError("parts is empty: concatenate needs at least one EventArray "
                         "to know the resolution")
    w, h = parts[0].width, parts[0].height
    last = None
    for k, a in enumerate(parts):
        if (a.width, a.height) != (w, h):
            raise ValueError(f"parts[{k}] is {a.width}x{a.height}, parts[0] is {w}x{h}")
        if len(a):
            if last is not None and a.t[0] < last:
                raise ValueError(f"parts[{k}] starts at t={a.t[0]} before the previous "
                                 f"part ends at t={last}")
            last = a.t[-1]
    cols = [_readonly(np.concatenate([getattr(a, f) for a in parts])) for f, _ in _FIELDS]
    return EventArray._trusted(*cols, w, h)
