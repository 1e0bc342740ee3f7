"""Prophesee DAT (decoded CD events): decoder (chunked) and encoder.

Layout: the ``% key value`` header (see :mod:`.header`), then two bytes,
event type (0x00 Event2d or 0x0C EventCd; 0x0E external triggers is not
read here) and event size (8), then little-endian 8-byte records::

    bytes 0..3  u32 t, microseconds
    bytes 4..7  u32: [13:0] x  [27:14] y  [31:28] polarity (0 = OFF, else ON)

t is 32 bits and wraps every 71.6 min: a decrease whose forward distance
across the wrap is at most :data:`WRAP_TOLERANCE` us is a wrap, any other
decrease a backwards step (counted as ``time_backwards``; the events are
then clamped like every stream reader's).
"""

from __future__ import annotations

import numpy as np

from .common import DecodeStats, unwrap_time_high

__all__ = ["DatDecoder", "encode_dat", "CD_TYPES", "RECORD_BYTES", "WRAP_TOLERANCE"]

CD_TYPES = (0x00, 0x0C)
TRIGGER_TYPE = 0x0E
RECORD_BYTES = 8
WRAP_TOLERANCE = 1 << 30  # us, ~17.9 min: the largest gap a wrap may hide


class DatDecoder:
    """Stateful DAT record decoder (the type / size bytes are read by the caller)."""

    name = "dat"
    word_bytes = RECORD_BYTES
    events_per_byte = 1 / 8  # capacity hint: exact, one event per record
    mask_bits = 1
    loop_period_us = 1 << 32

    def __init__(self):
        self.prev = -1   # last raw 32-bit timestamp
        self.loops = 0

    def decode(self, data, offset: int, stats: DecodeStats):
        rec = np.frombuffer(data, "<u4").reshape(-1, 2)
        stats.words += len(rec)
        raw = rec[:, 0].astype(np.int64)
        d = rec[:, 1]
        t, loops, back = unwrap_time_high(raw, 32, WRAP_TOLERANCE, self.prev, self.loops)
        stats.time_loops += loops - self.loops
        if back.any():
            stats.note("time_backwards", int(back.sum()),
                       offset + RECORD_BYTES * int(np.argmax(back)))
        if len(raw):
            self.prev, self.loops = int(raw[-1]), loops
        pos = np.arange(len(rec), dtype=np.int64)
        rows = (pos, t, ((d >> 14) & 0x3FFF).astype(np.uint16), (d & 0x3FFF).astype(np.uint16),
                (d >> 28 != 0).astype(np.int8), None)
        return rows, None


def encode_dat(t, x, y, p) -> np.ndarray:
    """Records (uint32, shape (n, 2)) for time-sorted events with
    ``0 <= t`` and ``x, y < 16384``; t is stored modulo 2**32."""
    out = np.empty((len(t), 2), np.uint32)
    out[:, 0] = np.asarray(t, np.int64) & 0xFFFFFFFF
    out[:, 1] = (np.asarray(x, np.uint32) | (np.asarray(y, np.uint32) << 14)
                 | (np.asarray(p, np.uint32) << 28))
    return out
