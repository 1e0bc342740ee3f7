"""Prophesee EVT 2.0 (32-bit words) and EVT 2.1 (64-bit, vectorised):
decoders (chunked, stateful) and encoders.

EVT 2.0, one little-endian 32-bit word, type in bits 31..28::

    0x0 CD_OFF / 0x1 CD_ON  [27:22] t[5:0]  [21:11] x  [10:0] y
    0x8 TIME_HIGH           [27:0]  t[33:6]
    0xA EXT_TRIGGER         [27:22] t[5:0]  [12:8] channel id  [0] edge (1 = rising)
    0xE OTHERS, 0xF CONTINUED (skipped); other types are unknown.

EVT 2.1 is the same 32-bit "event half" plus a 32-bit validity mask, one
event at ``x + i`` for each set bit i (the sensor sends groups of 32 pixels
with x a multiple of 32). Two byte layouts exist:

* standard (``EVT21``, e.g. GenX320): one little-endian 64-bit word, event
  half in bits 63..32, mask in bits 31..0;
* legacy (``EVT21;endianness=legacy``, the IMX636): the two halves swapped,
  i.e. event half in the first four bytes, mask in the next four.

Time is 34 bits of microseconds (loops every 4 h 46 min); TIME_HIGH is
unwrapped as in EVT 3.0 with :data:`LOOP_TOLERANCE` ticks of 64 us.
"""

from __future__ import annotations

import numpy as np

from .common import UNKNOWN, DecodeStats, arange, time_high_schedule, unwrap_time_high

__all__ = ["Evt2Decoder", "Evt21Decoder", "encode_evt2", "encode_evt21", "LOOP_TOLERANCE"]

LOOP_TOLERANCE = 1 << 20  # TIME_HIGH ticks of 64 us: about 67 s
_TIME_HIGH, _TRIGGER = 0x8, 0xA
_OTHER_TYPES = (0xE, 0xF)
_UNKNOWN_TYPES = tuple(k for k in range(16) if k not in (0, 1, 8, 0xA, 0xE, 0xF))


class _Evt2Family:
    """Shared state and TIME_HIGH handling of EVT 2.0 and 2.1."""

    loop_period_us = 1 << 34

    def __init__(self):
        self.th_raw = -1
        self.loops = 0
        self.high = UNKNOWN  # absolute t >> 6 of the last TIME_HIGH

    def _decode_halves(self, half, mask, offset, stats: DecodeStats):
        """``half``: the 32-bit event halves (uint32); ``mask``: validity
        masks for EVT 2.1, None for EVT 2.0."""
        wb = self.word_bytes
        typ = half >> 28
        counts = np.bincount(typ, minlength=16)
        stats.words += len(half)
        stats.other_words += int(counts[list(_OTHER_TYPES)].sum())
        n_unknown = int(counts[list(_UNKNOWN_TYPES)].sum())
        if n_unknown:
            first = int(np.flatnonzero(np.isin(typ, _UNKNOWN_TYPES))[0])
            stats.note("unknown_words", n_unknown, offset + wb * first)

        is_high = typ == _TIME_HIGH
        hpos = np.flatnonzero(is_high)
        raw = (np.take(half, hpos) & 0x0FFFFFFF).astype(np.int64)
        if len(raw):
            high, loops, back = unwrap_time_high(raw, 28, LOOP_TOLERANCE, self.th_raw, self.loops)
            stats.time_loops += loops - self.loops
            if back.any():
                first = int(hpos[np.argmax(back)])
                stats.note("time_backwards", int(back.sum()), offset + wb * first)
            self.th_raw, self.loops = int(raw[-1]), loops
        else:
            high = raw
        high_ext = np.concatenate(([self.high], high))
        self.high = int(high_ext[-1])
        # TIME_HIGH words seen at each word (index into high_ext): one run per
        # TIME_HIGH, cheaper than a cumsum over every word since they are sparse.
        count = np.repeat(arange(len(hpos) + 1), np.diff(hpos, prepend=0, append=len(half)))

        pos = np.flatnonzero(typ <= 1)
        cw = np.take(half, pos)
        t = (np.take(high_ext, np.take(count, pos)) << 6) + ((cw >> 22) & 0x3F)
        rows = (pos, t, (cw & 0x7FF).astype(np.uint16), ((cw >> 11) & 0x7FF).astype(np.uint16),
                (cw >> 28).astype(np.int8), None if mask is None else np.take(mask, pos))
        if counts[_TRIGGER]:
            tp = np.flatnonzero(typ == _TRIGGER)
            tw = half[tp]
            triggers = (tp, (np.take(high_ext, np.take(count, tp)) << 6) + ((tw >> 22) & 0x3F),
                        (tw >> 8) & 0x1F, tw & 1)
        else:
            triggers = None
        return rows, triggers


class Evt2Decoder(_Evt2Family):
    """Stateful EVT 2.0 decoder (see :class:`~events.formats.evt3.Evt3Decoder`
    for the calling convention)."""

    name = "evt2"
    word_bytes = 4
    mask_bits = 1
    events_per_byte = 1 / 4  # capacity hint: exact, at most one event per word

    def decode(self, data, offset: int, stats: DecodeStats):
        return self._decode_halves(np.frombuffer(data, "<u4"), None, offset, stats)


class Evt21Decoder(_Evt2Family):
    """Stateful EVT 2.1 decoder, standard or IMX636 ``legacy`` layout."""

    word_bytes = 8
    mask_bits = 32
    events_per_byte = 1 / 2  # capacity hint: four events per word

    def __init__(self, legacy: bool = False):
        super().__init__()
        self.legacy = legacy
        self.name = "evt21_legacy" if legacy else "evt21"

    def decode(self, data, offset: int, stats: DecodeStats):
        pairs = np.frombuffer(data, "<u4").reshape(-1, 2)
        half, mask = (pairs[:, 0], pairs[:, 1]) if self.legacy else (pairs[:, 1], pairs[:, 0])
        return self._decode_halves(half, mask, offset, stats)


# -- encoders -------------------------------------------------------------------------


def _merge_items(t, triggers):
    """Time-order events and triggers: (item times, is-event flag, index into
    events or triggers). Triggers go after events of the same microsecond."""
    trig = triggers if triggers is not None else np.zeros(0, [("t", np.int64)])
    trig = trig[np.argsort(trig["t"], kind="stable")]
    item_t = np.concatenate((t, trig["t"].astype(np.int64)))
    order = np.argsort(item_t, kind="stable")
    is_event = order < len(t)
    return item_t[order], is_event, np.where(is_event, order, order - len(t)), trig


def _layout(item_t):
    """TIME_HIGH words before each item (stepping at most LOOP_TOLERANCE
    ticks, so every 34-bit loop is decodable) and each item's word index."""
    n_th, th_values = time_high_schedule(item_t >> 6, None, LOOP_TOLERANCE)
    size = n_th + 1
    start = np.cumsum(size) - size
    th_item = np.repeat(np.arange(len(item_t)), n_th)
    k = np.arange(len(th_item)) - np.repeat(np.cumsum(n_th) - n_th, n_th)
    return start[th_item] + k, (_TIME_HIGH << 28) | (th_values & 0x0FFFFFFF), start + n_th, \
        int(size.sum())


def _trigger_halves(item_t, idx, trig):
    return ((_TRIGGER << 28) | ((item_t & 0x3F) << 22)
            | (trig["id"][idx].astype(np.int64) << 8) | (trig["p"][idx].astype(np.int64) & 1))


def encode_evt2(t, x, y, p, triggers=None) -> np.ndarray:
    """EVT 2.0 words (uint32) for time-sorted events (``0 <= t``,
    ``x, y < 2048``) and triggers (id < 32): a TIME_HIGH whenever t >> 6
    changes, then one word per event or trigger."""
    t = np.asarray(t, np.int64)
    item_t, is_event, idx, trig = _merge_items(t, triggers)
    th_pos, th_words, at, total = _layout(item_t)
    words = np.empty(total, np.uint32)
    words[th_pos] = th_words
    e = idx[is_event]
    words[at[is_event]] = ((np.asarray(p, np.int64)[e] << 28) | ((item_t[is_event] & 0x3F) << 22)
                           | (np.asarray(x, np.int64)[e] << 11) | np.asarray(y, np.int64)[e])
    if len(trig):
        words[at[~is_event]] = _trigger_halves(item_t[~is_event], idx[~is_event], trig)
    return words


def encode_evt21(t, x, y, p, triggers=None, legacy: bool = False) -> np.ndarray:
    """EVT 2.1 words (uint64, standard layout, or ``legacy`` halves swapped)
    for time-sorted events. Consecutive events with equal (t, y, p), rising x
    and the same 32-pixel block share one word, as the sensor groups them."""
    t = np.asarray(t, np.int64)
    x, y, p = (np.asarray(a, np.int64) for a in (x, y, p))
    if len(t):
        block = x >> 5
        cont = ((np.diff(t) == 0) & (np.diff(y) == 0) & (np.diff(p) == 0)
                & (np.diff(block) == 0) & (np.diff(x) > 0))
        unit_of = np.cumsum(np.concatenate(([True], ~cont))) - 1
        first = np.flatnonzero(np.concatenate(([True], ~cont)))
        masks = np.bincount(unit_of, weights=np.left_shift(1, x & 31).astype(np.float64)
                            ).astype(np.int64)
    else:
        first = unit_of = masks = np.zeros(0, np.int64)
    item_t, is_unit, idx, trig = _merge_items(t[first], triggers)
    th_pos, th_halves, at, total = _layout(item_t)
    halves = np.zeros(total, np.int64)
    valid = np.zeros(total, np.int64)
    halves[th_pos] = th_halves
    u = idx[is_unit]
    f = first[u]
    halves[at[is_unit]] = ((p[f] << 28) | ((item_t[is_unit] & 0x3F) << 22)
                           | ((x[f] & ~31) << 11) | y[f])
    valid[at[is_unit]] = masks[u]
    if len(trig):
        halves[at[~is_unit]] = _trigger_halves(item_t[~is_unit], idx[~is_unit], trig)
    hi, lo = (valid, halves) if legacy else (halves, valid)
    return ((hi.astype(np.uint64) << np.uint64(32)) | lo.astype(np.uint64))
