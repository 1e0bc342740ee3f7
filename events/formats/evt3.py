"""Prophesee EVT 3.0: vectorised decoder (chunked, stateful) and encoder.

Little-endian 16-bit words, type in bits 15..12::

    0x0 ADDR_Y       [11] system type (master/slave, ignored)  [10:0] y
    0x2 ADDR_X       [11] polarity  [10:0] x      -> one event at (x, y)
    0x3 VECT_BASE_X  [11] polarity  [10:0] x      -> base x and polarity of vectors
    0x4 VECT_12      [11:0] valid   -> events at base + i for set bits i; base += 12
    0x5 VECT_8       [7:0]  valid   -> events at base + i for set bits i; base += 8
    0x6 TIME_LOW     [11:0] t[11:0]
    0x7 CONTINUED_4  [3:0]  extra data (skipped)
    0x8 TIME_HIGH    [11:0] t[23:12]; the low 12 bits restart at 0
    0xA EXT_TRIGGER  [11:8] channel id  [0] edge (1 = rising)
    0xE OTHERS, 0xF CONTINUED_12 (skipped); other types are unknown.

Time is 24 bits of microseconds and loops every 2**24 us = 16.78 s: a
TIME_HIGH below the previous one is a loop when the counter went over the
top, see :func:`~events.formats.common.unwrap_time_high`
(:data:`LOOP_TOLERANCE` ticks of 4096 us).

Decoding, per chunk, with no Python loop over words (:meth:`Evt3Decoder.decode`):
every event word (ADDR_X, VECT_12, VECT_8; VECT_BASE_X rides along as an
empty row) sees the state set by the last state word before it. Splitting
the words into x words and state words, the k-th x word at position
``pos[k]`` has ``pos[k] - k`` state words before it; the time and y in force
after each count of state words come from forward fills over the (few)
state words: ``np.repeat`` of each TIME word's time over its run, and
"state words before minus time words before" as the ADDR_Y index. The
vector base is the last VECT_BASE_X plus the advances (12 or 8) of the
vector words since then, a difference of cumulative sums over the vector
words. The state of the previous chunk sits at index 0 of every table, so
chunks may split the stream anywhere. The rows then go through
:class:`~events.formats.common.RowFilter` and
:func:`~events.formats.common.expand_rows`.
"""

from __future__ import annotations

import numpy as np

from ..jit import enabled as jit_enabled
from ..jit import njit
from .common import UNKNOWN, UNSET, DecodeStats, arange, time_high_schedule, unwrap_time_high

__all__ = ["Evt3Decoder", "encode_evt3", "LOOP_TOLERANCE", "MIN_VECTOR"]

LOOP_TOLERANCE = 256  # TIME_HIGH ticks (4096 us each): a wrap may skip up to ~1 s
MIN_VECTOR = 3        # the encoder writes runs of at least this many events as vectors

_TIME_LOW, _TIME_HIGH, _TRIGGER = 0x6, 0x8, 0xA
_OTHER_TYPES = (0x7, 0xE, 0xF)
_UNKNOWN_TYPES = (0x1, 0x9, 0xB, 0xC, 0xD)
_ADVANCE = np.zeros(16, np.int64)   # base x advance after a word, by type
_ADVANCE[4], _ADVANCE[5] = 12, 8
_VALID = np.zeros(16, np.uint16)    # validity bits of a word, by type
_VALID[4], _VALID[5] = 0xFFF, 0xFF


class Evt3Decoder:
    """Stateful EVT 3.0 decoder: feed whole words in order with :meth:`decode`."""

    name = "evt3"
    word_bytes = 2
    events_per_byte = 0.5  # capacity hint: one event per word (real data: ~0.36 per byte)
    mask_bits = 12
    loop_period_us = 1 << 24

    def __init__(self):
        self.th_raw = -1      # last TIME_HIGH value as read (12 bits), -1 before the first
        self.loops = 0        # 24-bit loops so far
        self.high = UNKNOWN   # absolute t >> 12 of the last TIME_HIGH
        self.t = UNKNOWN      # time after the last TIME_LOW / TIME_HIGH word
        self.y = UNSET        # y of the last ADDR_Y
        self.base = UNKNOWN   # vector base x, advanced past the vectors seen
        self.pol = 0          # polarity of the last VECT_BASE_X
        self.t_sorted = False  # whether the last decode's row times are non-decreasing
        self._triggers_scratch = _trigger_columns(0)  # decode_clean's, grown on use

    def decode_clean(self, data, row_filter, stats: DecodeStats, columns):
        """The events of ``data`` in one compiled pass, or None.

        The fast path for a clean stream: it decodes and filters at once, appends
        the events to ``columns`` (``tail()``: the four free t, x, y, p arrays,
        ``commit(n)``, ``grow()``) and returns the triggers as in :meth:`decode`
        (empty arrays when none), when the words need nothing that
        :class:`~events.formats.common.RowFilter` would drop, repair or count (no
        unknown word, no event without state or outside the sensor, no time going
        back). Otherwise, or without numba, it returns None having changed
        nothing, and the caller decodes the words with :meth:`decode`, which
        handles every case.
        """
        if not jit_enabled():
            return None
        w = np.frombuffer(data, "<u2")
        if len(self._triggers_scratch[0]) < len(w):
            self._triggers_scratch = _trigger_columns(len(w))
        while True:
            state = np.array([self.th_raw, self.loops, self.high, self.t, self.y, self.base,
                              self.pol, row_filter.last_t, row_filter.width,
                              row_filter.height, 0, 0, 0], np.int64)
            status = _decode_clean(w, state, *columns.tail(), *self._triggers_scratch)
            if status != _FULL:
                break
            columns.grow()  # then decode the piece again from the same state
        if status == _FAILED:
            return None
        loops_before = self.loops
        (self.th_raw, self.loops, self.high, self.t, self.y, self.base, self.pol,
         row_filter.last_t, _, _, n, n_trig, other) = (int(v) for v in state)
        columns.commit(n)
        stats.words += len(w)
        stats.time_loops += self.loops - loops_before
        stats.other_words += other
        return tuple(a[:n_trig] for a in self._triggers_scratch)

    def decode(self, data, offset: int, stats: DecodeStats):
        """Decode the words of ``data`` (a multiple of 2 bytes) that start at
        file byte ``offset``. Returns ``(rows, triggers)``: rows as
        ``(word index, t, y, x, p, mask)`` arrays for
        :class:`~events.formats.common.RowFilter`, triggers as
        ``(word index, t, id, p)`` or None. Unknown state: t negative, y or
        x :data:`~events.formats.common.UNSET`.

        Words split into *x words* (ADDR_X, VECT_BASE_X, VECT_12, VECT_8: one
        row each) and *state words* (everything else). The (t, y) state is
        forward-filled over the state words alone; the k-th x word then sees
        the state after the ``pos[k] - k`` state words before it, with no
        pass over all words but the split itself. (np.take throughout: it is
        several times faster than fancy indexing.)
        """
        w = np.frombuffer(data, "<u2")
        stats.words += len(w)
        is_x = (w - np.uint16(0x2000)) < 0x4000  # types 2..5: 0x2000 <= w < 0x6000
        pos = np.flatnonzero(is_x)
        spos = np.flatnonzero(~is_x)
        sw = np.take(w, spos)
        styp = sw >> 12
        is_y, is_trig = styp == 0, styp == _TRIGGER
        is_time = (styp == _TIME_LOW) | (styp == _TIME_HIGH)
        n_trig = int(np.count_nonzero(is_trig))
        n_known = int(np.count_nonzero(is_y)) + int(np.count_nonzero(is_time)) + n_trig
        n_other = 0
        if n_known < len(sw):  # OTHERS / CONTINUED words, or unknown types
            n_other = int(np.count_nonzero(styp == 0x7)) + int(np.count_nonzero(styp >= 0xE))
            stats.other_words += n_other
            n_known += n_other
        if n_known < len(sw):
            unknown = np.isin(styp, _UNKNOWN_TYPES)
            stats.note("unknown_words", len(sw) - n_known,
                       offset + 2 * int(spos[np.argmax(unknown)]))

        # State index of each x word = state words before it; the time index
        # counts the time words among those, the y index the ADDR_Y words.
        # When the state words are only ADDR_Y and time words (the usual
        # case) the y index is the rest, which saves a second cumsum.
        before = pos - arange(len(pos))
        t_ext, time_count = self._times(sw, spos, is_time, offset, stats)
        tc = np.take(time_count, before)
        y_ext = self._y_values(sw, is_y)
        if n_known == len(sw) and not n_other and not n_trig:
            yc = before - tc
        else:
            y_count = np.zeros(len(sw) + 1, np.intp)
            np.cumsum(is_y.astype(np.intp), out=y_count[1:])
            yc = np.take(y_count, before)
        t = np.take(t_ext, tc)
        y = np.take(y_ext, yc)
        # Rows take their times from t_ext in order: sorted whenever t_ext is.
        self.t_sorted = bool(len(t_ext) < 2 or (t_ext[1:] >= t_ext[:-1]).all())
        x, p, mask = self._xwords(np.take(w, pos))

        triggers = None
        if n_trig:
            tp = np.flatnonzero(is_trig)
            tw = np.take(sw, tp)
            triggers = (np.take(spos, tp), np.take(t_ext, np.take(time_count, tp)),
                        (tw >> 8) & 0xF, tw & 1)
        return (pos, t, y, x, p, mask), triggers

    def _y_values(self, sw, is_y):
        """y of each ADDR_Y state word, after the carried-in y (uint16,
        UNSET before the first ADDR_Y of the stream)."""
        y_ext = np.empty(np.count_nonzero(is_y) + 1, np.uint16)
        y_ext[0] = self.y
        y_ext[1:] = np.take(sw, np.flatnonzero(is_y)) & 0x7FF
        self.y = int(y_ext[-1])
        return y_ext

    def _times(self, sw, spos, is_time, offset, stats):
        """Time (int64 us, negative before the first TIME_HIGH) after each
        time word, after the carried-in time; and for each count of state
        words, how many of them were time words."""
        tp = np.flatnonzero(is_time)
        tw = np.take(sw, tp)
        is_high = tw >= (_TIME_HIGH << 12)
        hp = np.flatnonzero(is_high)
        raw = (np.take(tw, hp) & 0xFFF).astype(np.int64)
        if len(raw):
            high, loops, back = unwrap_time_high(raw, 12, LOOP_TOLERANCE, self.th_raw, self.loops)
            stats.time_loops += loops - self.loops
            if back.any():
                first = int(spos[tp[hp[np.argmax(back)]]])
                stats.note("time_backwards", int(back.sum()), offset + 2 * first)
            self.th_raw, self.loops = int(raw[-1]), loops
        else:
            high = raw
        high_ext = np.concatenate(([self.high], high))
        # High part in force at each time word: the value of the last
        # TIME_HIGH at or before it (index 0: carried in), one run per TIME_HIGH.
        high_at = np.repeat(high_ext, np.diff(hp, prepend=0, append=len(tw)))
        # TIME_HIGH restarts the low bits at 0 (as the vendor's decoder does);
        # TIME_LOW keeps the high part.
        t_ext = np.empty(len(tw) + 1, np.int64)
        t_ext[0] = self.t
        t_ext[1:] = (high_at << 12) + (tw & 0xFFF) * ~is_high
        self.t, self.high = int(t_ext[-1]), int(high_ext[-1])
        # count[j] = time words among the first j state words. Time words are
        # sparse, so repeating each index over its run is ~3x faster than a
        # cumsum over all state words.
        runs = np.diff(tp, prepend=-1, append=len(sw))
        return t_ext, np.repeat(arange(len(tp) + 1), runs)

    def _xwords(self, xw):
        """x (uint16), p (int8) and validity mask (uint16) of every x word
        (ADDR_X, VECT_BASE_X, VECT_12, VECT_8; a VECT_BASE_X is a row with an
        empty mask)."""
        x = xw & 0x7FF
        p = ((xw & 0x800) != 0).view(np.int8)
        mask = (xw < 0x3000).astype(np.uint16)  # ADDR_X: one event at bit 0
        v = np.flatnonzero(xw >= 0x3000)         # VECT_BASE_X, VECT_12, VECT_8
        if not len(v):
            return x, p, mask
        # Vector words: base = last VECT_BASE_X + advances (12 / 8) since it,
        # a difference of cumulative sums; the count of VECT_BASE_X words
        # (high 32 bits) and the advance (low 32 bits) share one sum.
        vw = np.take(xw, v)
        vt = (vw >> 12).astype(np.intp)
        adv = np.take(_ADVANCE, vt)
        is_base = vt == 3
        acc = is_base.astype(np.int64)
        acc <<= 32
        acc += adv
        np.cumsum(acc, out=acc)
        k = acc >> 32                     # VECT_BASE_X words so far (0: carried in)
        moved = (acc & 0xFFFFFFFF) - adv  # advance before each word
        b = np.flatnonzero(is_base)
        bw = np.take(vw, b)
        # Base minus the advance already made when it was set, per VECT_BASE_X.
        origin = np.concatenate(([self.base], (bw & 0x7FF) - np.take(moved, b)))
        pol = np.concatenate(([self.pol], (bw & 0x800) != 0)).astype(np.int8)
        last = int(k[-1])
        self.base = int(origin[last] + moved[-1] + adv[-1])
        self.pol = int(pol[last])
        # The cap keeps a runaway garbage base from wrapping into the sensor.
        x[v] = np.minimum(np.take(origin, k) + moved, UNSET - 1)
        if origin[0] < 0:  # vectors before the first VECT_BASE_X of the stream
            x[v[k == 0]] = UNSET
        p[v] = np.take(pol, k)
        mask[v] = vw & np.take(_VALID, vt)
        return x, p, mask


def _trigger_columns(n: int):
    """Room for n triggers: word index, t, channel id, edge."""
    return np.empty(n, np.intp), np.empty(n, np.int64), np.empty(n, np.uint8), np.empty(n, np.int8)


_FAILED, _DONE, _FULL = 0, 1, 2  # what _clean_loop returns


def _clean_loop(w, state, t_out, x_out, y_out, p_out, trig_pos, trig_t, trig_id, trig_p):
    """The words ``w`` (uint16) decoded and filtered in one pass, for
    :meth:`Evt3Decoder.decode_clean`.

    state (int64, in and out): th_raw, loops, high, t, y, base, pol (the decoder's
    fields), last_t, width, height (the filter's), then out: events, triggers, other
    words. Events go to the four ``*_out`` arrays, triggers to the ``trig_*``
    arrays (one slot per word). Returns _DONE, or _FAILED at the first word the
    clean path cannot take, or _FULL when the ``*_out`` arrays may not hold the
    next word's events; after either, ``state`` is partly updated and must be
    dropped.
    """
    th_raw, loops, high, t, y = state[0], state[1], state[2], state[3], state[4]
    base, pol, last_t, width, height = state[5], state[6], state[7], state[8], state[9]
    n = 0
    n_trig = 0
    other = 0
    room = len(t_out) - 12
    for i in range(len(w)):
        word = np.int64(w[i])
        typ = word >> 12
        if n > room:
            return _FULL
        if typ == 0x2:  # ADDR_X: one event
            x0 = word & 0x7FF
            if t < last_t or y >= height or x0 >= width:  # t < 0 fails the first test
                return _FAILED
            last_t = t
            t_out[n] = t
            x_out[n] = x0
            y_out[n] = y
            p_out[n] = (word >> 11) & 1
            n += 1
        elif 0x3 <= typ <= 0x5:  # VECT_BASE_X, VECT_12, VECT_8: a row at the vector base
            if typ == 0x3:
                base, pol = word & 0x7FF, (word >> 11) & 1
                mask = np.int64(0)
            else:
                mask = word & (0xFFF if typ == 0x4 else 0xFF)
            x0 = base
            if typ != 0x3:
                base += 12 if typ == 0x4 else 8
            # RowFilter drops a row without state or outside the sensor, and raises a
            # row earlier than the running maximum: either is an anomaly to count
            # when the row holds events, and changes nothing when it holds none.
            if t < last_t or y >= height or x0 < 0 or x0 >= width:
                if mask != 0:
                    return _FAILED
                continue
            last_t = t
            if x0 + 12 > width and mask >> (width - x0) != 0:  # runs past the right edge
                return _FAILED
            b = 0
            while mask:
                if mask & 1:
                    t_out[n] = t
                    x_out[n] = x0 + b
                    y_out[n] = y
                    p_out[n] = pol
                    n += 1
                mask >>= 1
                b += 1
        elif typ == 0x0:  # ADDR_Y
            y = word & 0x7FF
        elif typ == 0x6:  # TIME_LOW
            t = (high << 12) + (word & 0xFFF)
        elif typ == 0x8:  # TIME_HIGH (unwrap_time_high's rule, one word at a time)
            raw = word & 0xFFF
            if th_raw >= 0 and raw < th_raw:
                if ((raw - th_raw) & 0xFFF) > LOOP_TOLERANCE:
                    return _FAILED
                loops += 1
            th_raw = raw
            high = raw + (loops << 12)
            t = high << 12
        elif typ == 0xA:  # EXT_TRIGGER
            if t < 0:
                return _FAILED
            trig_pos[n_trig] = i
            trig_t[n_trig] = t
            trig_id[n_trig] = (word >> 8) & 0xF
            trig_p[n_trig] = word & 1
            n_trig += 1
        elif typ == 0x7 or typ >= 0xE:  # CONTINUED_4, OTHERS, CONTINUED_12
            other += 1
        else:  # a type EVT 3.0 does not define
            return _FAILED
    state[0], state[1], state[2], state[3], state[4] = th_raw, loops, high, t, y
    state[5], state[6], state[7] = base, pol, last_t
    state[10], state[11], state[12] = n, n_trig, other
    return _DONE


_decode_clean = njit(_clean_loop)


# -- encoder --------------------------------------------------------------------------


def _units(t, x, y, p):
    """Group events into write units: runs of >= MIN_VECTOR consecutive
    events with equal (t, y, p) and x rising by 1..12 become one vector unit,
    every other event is a unit of its own. Returns (first event index of
    each unit, is-vector flag per unit, unit index per event)."""
    n = len(t)
    if n == 0:
        z = np.zeros(0, np.int64)
        return z, z.astype(bool), z
    dx = np.diff(x)
    cont = (np.diff(t) == 0) & (np.diff(y) == 0) & (np.diff(p) == 0) & (dx >= 1) & (dx <= 12)
    new_run = np.concatenate(([True], ~cont))
    run = np.cumsum(new_run) - 1
    in_vec = np.bincount(run)[run] >= MIN_VECTOR
    unit_start = new_run | ~in_vec
    first = np.flatnonzero(unit_start)
    return first, in_vec[first], np.cumsum(unit_start) - 1


def encode_evt3(t, x, y, p, triggers=None) -> np.ndarray:
    """EVT 3.0 words (uint16, little-endian when written) for time-sorted
    events with ``0 <= t``, ``x, y < 2048``; ``triggers`` a
    :data:`~events.formats.common.TRIGGER_DTYPE` array (id < 16).

    Order within the stream: one TIME_HIGH per 4096 us tick from the first
    item on (the sensor's cadence, so every 24-bit loop is decodable), a
    TIME_LOW whenever t changes, an ADDR_Y whenever y changes, then ADDR_X,
    or VECT_BASE_X + VECT_12... (+ VECT_8 for a short tail) for a run.
    Triggers are merged in by time, after events of the same microsecond.
    Decoding the result gives back exactly these events in this order.
    """
    t = np.asarray(t, np.int64)
    x, y, p = (np.asarray(a, np.int64) for a in (x, y, p))
    first, is_vec, unit_of = _units(t, x, y, p)
    n_units = len(first)
    last = np.concatenate((first[1:], [len(t)]))[:n_units] - 1
    span = x[last] - x[first] + 1
    n_vect = np.where(is_vec, (span + 11) // 12, 0)

    trig = triggers if triggers is not None else np.zeros(0, [("t", np.int64)])
    trig = trig[np.argsort(trig["t"], kind="stable")]
    item_t = np.concatenate((t[first], trig["t"].astype(np.int64)))
    order = np.argsort(item_t, kind="stable")  # units before triggers of equal t
    item_t = item_t[order]
    is_unit = order < n_units
    unit_item = np.flatnonzero(is_unit)        # item index of each unit, in unit order

    n_th, th_values = time_high_schedule(item_t >> 12, None, 1)
    need_tl = np.ones(len(item_t), bool)
    need_tl[1:] = np.diff(item_t) != 0
    uy = y[first]
    new_y = np.ones(n_units, bool)
    new_y[1:] = uy[1:] != uy[:-1]
    need_y = np.zeros(len(item_t), bool)
    need_y[unit_item] = new_y
    body = np.ones(len(item_t), np.int64)
    body[unit_item] += n_vect
    size = n_th + need_tl + need_y + body
    start = np.cumsum(size) - size
    words = np.empty(int(size.sum()), np.uint16)

    th_item = np.repeat(np.arange(len(item_t)), n_th)
    k = np.arange(len(th_item)) - np.repeat(np.cumsum(n_th) - n_th, n_th)
    words[start[th_item] + k] = 0x8000 | (th_values & 0xFFF)
    at = start + n_th
    words[at[need_tl]] = 0x6000 | (item_t[need_tl] & 0xFFF)
    at = at + need_tl
    words[at[need_y]] = uy[need_y[unit_item]]
    at = at + need_y

    # Units: ADDR_X or VECT_BASE_X first.
    ua = at[unit_item]
    words[ua] = np.where(is_vec, 0x3000, 0x2000) | (p[first] << 11) | x[first]
    if len(trig):
        ti = order[~is_unit] - n_units
        words[at[~is_unit]] = 0xA000 | (trig["id"][ti].astype(np.int64) << 8) | (trig["p"][ti] & 1)

    # Vector words: masks from the events of the vector units.
    if n_vect.any():
        vec_start = np.cumsum(n_vect) - n_vect
        ev = np.flatnonzero(is_vec[unit_of])
        u = unit_of[ev]
        rel = x[ev] - x[first[u]]
        masks = np.bincount(vec_start[u] + rel // 12, weights=np.left_shift(1, rel % 12),
                            minlength=int(n_vect.sum())).astype(np.int64)
        v_unit = np.repeat(np.arange(n_units), n_vect)
        kv = np.arange(len(v_unit)) - vec_start[v_unit]
        tail = span[v_unit] - 12 * kv  # pixels this word covers (<= 8: a VECT_8 fits)
        kind = np.where((kv == n_vect[v_unit] - 1) & (tail <= 8), 0x5000, 0x4000)
        words[ua[v_unit] + 1 + kv] = kind | masks
    return words
