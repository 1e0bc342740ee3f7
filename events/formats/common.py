"""Pieces every event-file decoder shares: the error type, anomaly counters,
the trigger record, time-high unwrapping and the row -> event expansion.

Decoders turn words into *rows*: one row per event-carrying word (an EVT 3.0
ADDR_X or vector word, an EVT 2.x CD word, a DAT record), each with the
decoder state at that word (t, y, base x, polarity) and a validity mask of
the pixels it covers (bit i = pixel ``x + i``; a single event has mask 1).
:class:`RowFilter` then drops or repairs bad rows, counting each case in
:class:`DecodeStats`, and :func:`expand_rows` turns the rest into events.

Unknown decoder state (no TIME_HIGH / ADDR_Y / VECT_BASE_X seen yet) is
carried as a sentinel (negative time, :data:`UNSET` coordinate), so
"orphan" rows need no separate bookkeeping.
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np

__all__ = [
    "EventFormatError", "DecodeStats", "TRIGGER_DTYPE", "empty_triggers", "make_triggers",
    "UNKNOWN", "UNSET", "arange", "unwrap_time_high", "time_high_schedule", "RowFilter",
    "expand_rows", "ResolutionSource",
]

#: Sentinel for "time / base x not known yet" in int64 state; large enough
#: that adding any offset (vector advances, time low bits) keeps it negative.
UNKNOWN = -(1 << 50)
#: Sentinel for "y / x not known yet" in the uint16 row fields: no format
#: addresses pixel 65535, so it can only fail the bounds check.
UNSET = 0xFFFF

_ARANGE = np.arange(0, dtype=np.intp)


def arange(n: int) -> np.ndarray:
    """``np.arange(n)`` (intp) from a cached, read-only array."""
    global _ARANGE
    if n > len(_ARANGE):
        _ARANGE = np.arange(max(n, 2 * len(_ARANGE)), dtype=np.intp)
        _ARANGE.flags.writeable = False
    return _ARANGE[:n]

#: External trigger events: ``t`` microseconds (int64), ``id`` channel, ``p``
#: edge (1 = rising, 0 = falling), in stream order.
TRIGGER_DTYPE = np.dtype([("t", np.int64), ("id", np.uint8), ("p", np.int8)])


class EventFormatError(ValueError):
    """A file (or byte string) that cannot be decoded as the format it claims.

    ``path``: the file (``"<bytes>"`` for in-memory data); ``offset``: the
    byte offset of the problem in that file, or ``None`` where no byte
    position applies (a missing npz member); ``reason``: what is wrong.
    ``str(err)`` names all three.
    """

    def __init__(self, path, offset: int | None, reason: str):
        self.path = os.fspath(path) if path is not None else "<bytes>"
        self.offset = None if offset is None else int(offset)
        self.reason = reason
        where = f"byte {self.offset}" if self.offset is not None else "no byte offset"
        super().__init__(f"{self.path}: {where}: {reason}")

    def __reduce__(self):  # keep it picklable (multiprocessing) despite the custom __init__
        return (type(self), (self.path, self.offset, self.reason))


@dataclasses.dataclass(frozen=True)
class ResolutionSource:
    """Where a reader's width x height came from.

    ``kind``: ``option`` (the caller's ``resolution=``), ``header`` (a RAW / DAT header
    line), ``sensor`` (the sensor table, :mod:`.sensors`, from the camera the header
    names), ``metadata`` (npz / CSV / HDF5 keys), ``layout`` (what a known file layout
    implies), ``extent`` (the smallest sensor holding every event) or ``default``.
    ``detail``: the line, key or reason; ``sensor``: the sensor's name for ``sensor``.
    """

    kind: str
    detail: str = ""
    sensor: str | None = None

    def describe(self) -> str:
        """One phrase for ``events info``: "from the sensor table (Gen3 VGA), by ..."."""
        if self.kind == "option":
            return "from the option (--resolution / resolution=)"
        if self.kind == "sensor":
            return f"from the sensor table ({self.sensor}), by {self.detail}"
        if self.kind == "extent":
            return "from the data's extent (max x + 1, max y + 1)"
        if self.kind == "default":
            return f"by default ({self.detail})"
        where = {"header": "the header", "metadata": "the file's metadata",
                 "layout": "the file's layout"}[self.kind]
        return f"from {where} ({self.detail})" if self.detail else f"from {where}"

    def as_dict(self) -> dict:
        return {"kind": self.kind, "detail": self.detail, "sensor": self.sensor,
                "text": self.describe()}


# Anomaly counters: each is a case of bad input that the readers survive.
_ANOMALIES = {
    "truncated_bytes": "trailing bytes shorter than one word / record, ignored",
    "unknown_words": "words of a type the format does not define, skipped",
    "orphan_events": "events or triggers before the decoder state was set "
                     "(no TIME_HIGH, ADDR_Y or VECT_BASE_X yet), dropped",
    "out_of_bounds": "events outside width x height, dropped",
    "time_backwards": "TIME_HIGH words (DAT: records) that went back in time without a loop",
    "non_monotonic": "events earlier than an event before them: raised to the running "
                     "maximum (RAW, DAT) or stable-sorted (npz, CSV)",
}


@dataclasses.dataclass
class DecodeStats:
    """Counters of one decode. The anomaly counters (see :data:`ANOMALIES`)
    count bad input that was survived; ``first_offset`` maps each anomaly
    seen to the byte offset of its first occurrence. The other counters are
    informational: ``time_loops`` counts 24-bit (EVT 3.0), 34-bit (EVT 2.x) or
    32-bit (DAT) timer wraps, ``other_words`` OTHERS / CONTINUED words, which
    are valid but carry nothing decoded here."""

    ANOMALIES = tuple(_ANOMALIES)

    bytes_read: int = 0
    words: int = 0
    events: int = 0
    triggers: int = 0
    time_loops: int = 0
    other_words: int = 0
    truncated_bytes: int = 0
    unknown_words: int = 0
    orphan_events: int = 0
    out_of_bounds: int = 0
    time_backwards: int = 0
    non_monotonic: int = 0
    first_offset: dict = dataclasses.field(default_factory=dict)

    def note(self, name: str, count: int, offset: int | None) -> None:
        """Add ``count`` to anomaly ``name``, remembering its first byte
        offset (None where none applies, as inside an npz archive)."""
        if count:
            setattr(self, name, getattr(self, name) + int(count))
            self.first_offset.setdefault(name, None if offset is None else int(offset))

    @property
    def anomalies(self) -> int:
        """Sum of all anomaly counters (0 for a clean file)."""
        return sum(getattr(self, k) for k in self.ANOMALIES)

    def first_anomaly(self) -> tuple[str, int | None] | None:
        """(name, byte offset) of the earliest anomaly, or None if clean."""
        if not self.first_offset:
            return None
        off = self.first_offset
        name = min(off, key=lambda k: (off[k] is None, off[k] or 0))
        return name, off[name]

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)

    @staticmethod
    def describe() -> dict:
        """Anomaly name -> what it counts and what the reader did."""
        return dict(_ANOMALIES)


def empty_triggers() -> np.ndarray:
    return np.zeros(0, TRIGGER_DTYPE)


def make_triggers(t, id_, p) -> np.ndarray:
    """A :data:`TRIGGER_DTYPE` array from three equal-length columns."""
    out = np.empty(len(t), TRIGGER_DTYPE)
    out["t"], out["id"], out["p"] = t, id_, p
    return out


# -- time ---------------------------------------------------------------------------


def unwrap_time_high(raw: np.ndarray, bits: int, tolerance: int, prev_raw: int, loops: int):
    """Make a run of wrapping TIME_HIGH counter values absolute.

    raw: the counter values in stream order (int64, ``0 <= raw < 2**bits``).
    A value below its predecessor is a *loop* (the counter wrapped) when the
    forward distance across the wrap, ``(raw - prev) mod 2**bits``, is at most
    ``tolerance`` ticks: a real wrap shows up as "top of the range, then
    near 0". Any other decrease is a glitch ("backwards without a loop"): it
    is applied as is (the clamp downstream keeps the output sorted) and
    counted. Why not "any drop of more than half the range is a loop": a
    single flipped high bit would then shift the rest of the recording by a
    whole period (16.8 s in EVT 3.0); this rule limits the damage to the
    events until time catches up again.

    prev_raw: the last value of the previous chunk, or -1 if none yet;
    loops: wraps so far. Returns ``(absolute values, loops after the run,
    boolean mask of the backward glitches)``.
    """
    period = 1 << bits
    prev = np.empty_like(raw)
    prev[1:] = raw[:-1]
    prev[:1] = raw[:1] if prev_raw < 0 else prev_raw
    back = raw < prev
    looped = back & (((raw - prev) & (period - 1)) <= tolerance)
    wraps = np.cumsum(looped) + loops
    absolute = raw + wraps * period
    return absolute, int(wraps[-1]) if len(wraps) else loops, back & ~looped


def time_high_schedule(high: np.ndarray, prev_high: int | None, max_step: int):
    """TIME_HIGH words a writer must emit before each item.

    high: absolute time-high value (t >> low bits) of each item, non-decreasing.
    prev_high: the value last written, or None before the first item.
    Consecutive TIME_HIGH words never step by more than ``max_step`` ticks, so
    a reader with a loop tolerance >= max_step decodes every wrap
    (``max_step=1`` emits one word per tick, as the sensors do).
    Returns ``(count per item, values in order)``.
    """
    high = np.asarray(high, np.int64)
    before = np.empty_like(high)
    before[1:] = high[:-1]
    if len(high):
        before[0] = high[0] - 1 if prev_high is None else prev_high
    step = high - before
    count = -(-step // max_step)  # ceil; 0 where the high part is unchanged
    total = int(count.sum())
    item = np.repeat(np.arange(len(high)), count)
    k = np.arange(1, total + 1) - np.repeat(np.cumsum(count) - count, count)
    values = np.minimum(before[item] + k * max_step, high[item])
    return count, values


# -- rows -> events -------------------------------------------------------------------


class RowFilter:
    """Drops and repairs bad rows, counting each case in ``stats``; keeps the
    one piece of cross-chunk state this needs (the running maximum time).

    :meth:`apply` takes the rows of one chunk: word index within the chunk
    (for byte offsets), t (int64; negative = not known yet), y and x (uint16;
    :data:`UNSET` = not known yet), p (int8) and, for vector formats,
    validity masks (unsigned, bit i = pixel x + i, ``mask_bits`` wide).
    Each check first looks at a cheap reduction (first t, max, sortedness)
    and builds masks only for a chunk that fails it. Unknown state can only
    come before the decoder has seen its first TIME_HIGH / ADDR_Y /
    VECT_BASE_X, so negative times form a prefix, and UNSET fails the
    bounds check.
    """

    def __init__(self, width: int, height: int, stats: DecodeStats):
        self.width, self.height, self.stats = width, height, stats
        self.last_t = -1  # running maximum of the times output so far
        # Limits for the quick check: UNSET must fail it even on a 65536-wide
        # sensor (no stream format has a pixel 65535, so this loses nothing).
        self._xlim, self._ylim = min(width, UNSET), min(height, UNSET)

    def apply(self, offset: int, word_bytes: int, pos, t, y, x, p, mask=None, mask_bits=1,
              t_sorted=False):
        """Filtered ``(t, y, x, p, mask)``. ``t_sorted``: the decoder knows
        that ``t`` is non-decreasing (only its start is then checked)."""
        stats = self.stats
        cols = [pos, t, y, x, p, mask]

        def events_in(idx):
            m = cols[5]
            return len(idx) if m is None else int(np.bitwise_count(m[idx]).sum())

        def drop(bad, name):
            idx = np.flatnonzero(bad)
            if len(idx):
                stats.note(name, events_in(idx), offset + word_bytes * int(cols[0][idx[0]]))
                keep = np.flatnonzero(~bad)
                cols[:] = [None if a is None else np.take(a, keep) for a in cols]

        if len(t) and (t[0] < 0 or y.max() >= self._ylim or x.max() >= self._xlim):
            drop((cols[1] < 0) | (cols[2] == UNSET) | (cols[3] == UNSET), "orphan_events")
            drop((cols[2] >= self.height) | (cols[3] >= self.width), "out_of_bounds")
        pos, t, y, x, p, mask = cols
        if mask is not None and len(x):
            # A vector may run past the right edge: clear the bits beyond it.
            near = np.flatnonzero(x > self.width - mask_bits)
            if len(near):
                room = (self.width - x[near].astype(np.int64)).astype(mask.dtype)
                lost = mask[near] >> room
                over = lost != 0
                if over.any():
                    stats.note("out_of_bounds", int(np.bitwise_count(lost).sum()),
                               offset + word_bytes * int(pos[near[np.argmax(over)]]))
                    mask = mask.copy()
                    mask[near] &= (np.ones(1, mask.dtype) << room) - np.ones(1, mask.dtype)
                    cols[5] = mask
        if len(t):
            # Output must be sorted, and a stream cannot be reordered: raise
            # late events to the running maximum.
            if t[0] < self.last_t or (not t_sorted and (t[1:] < t[:-1]).any()):
                run = np.maximum.accumulate(t)
                np.maximum(run, self.last_t, out=run)
                idx = np.flatnonzero(run != t)
                stats.note("non_monotonic", events_in(idx), offset + word_bytes * int(pos[idx[0]]))
                t = run
            self.last_t = int(t[-1])
        return t, y, x, p, mask


# For each mask width: the positions of the set bits of every mask value, all
# lists concatenated, and where each mask's list starts. Built on first use.
_BIT_LUT: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _bit_lut(width: int):
    if width not in _BIT_LUT:
        masks = np.arange(1 << width, dtype=np.uint32)
        bits = ((masks[:, None] >> np.arange(width, dtype=np.uint32)) & 1).astype(bool)
        flat = np.nonzero(bits)[1].astype(np.uint8)  # row-major: masks in order, bits ascending
        counts = bits.sum(axis=1)
        start = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
        _BIT_LUT[width] = (flat, start)
    return _BIT_LUT[width]


def _fresh(n: int):
    return (np.empty(n, np.int64), np.empty(n, np.uint16), np.empty(n, np.uint16),
            np.empty(n, np.int8))


def expand_rows(t, y, x, p, mask=None, mask_bits=1, alloc=None):
    """Events of the filtered rows: four arrays (int64 t, uint16 x, uint16 y,
    int8 p), written into ``alloc(n)``'s four arrays of length n when given
    (so a whole-file read can decode straight into its result buffers).

    Without masks each row is one event. With masks each row yields one event
    per set bit, at ``x + bit``, bits ascending, sharing the row's t, y and p.
    Speed: one ``np.repeat`` makes the row index of every event, and
    ``np.take`` (much faster than fancy indexing) fetches the row fields; the
    bit positions come from a table of every mask's set bits, indexed by the
    row's table start plus the event's rank within its row.
    """
    if mask is not None and mask.dtype.itemsize > 2:
        # 32-bit masks (EVT 2.1): split each row into its two 16-bit halves.
        mask = np.stack(((mask & 0xFFFF).astype(np.uint16), (mask >> 16).astype(np.uint16)),
                        axis=1).reshape(-1)
        t, y, p, x = (np.repeat(a, 2) for a in (t, y, p, x))
        x[1::2] += 16  # no wrap: the filter cleared every bit beyond the sensor
        mask_bits = 16
    counts = None if mask is None else np.bitwise_count(mask).astype(np.intp)
    total = len(t) if counts is None else int(counts.sum())
    if counts is None or (total == len(mask) and not (mask > 1).any()):  # one event per row
        if alloc is None:
            return t, x, y, p
        out = alloc(len(t))
        for o, a in zip(out, (t, x, y, p)):
            o[:] = a
        return out
    ot, ox, oy, op = (alloc or _fresh)(total)
    row = np.repeat(arange(len(mask)), counts)
    flat, start = _bit_lut(12 if mask_bits <= 12 else 16)
    first = np.cumsum(counts)
    first -= counts                                  # index of each row's first event
    k = np.take(np.take(start, mask.astype(np.intp)) - first, row)
    k += arange(total)                               # table start + rank within the row
    np.take(x, row, out=ox)
    ox += np.take(flat, k)
    np.take(t, row, out=ot)
    np.take(y, row, out=oy)
    np.take(p, row, out=op)
    return ot, ox, oy, op
