"""Play a recording as a live stream: packets at recording speed (or N times it) to a
transport (:mod:`events.transports`), with optional faults, so that tests and demos drive
a live input end to end.

A packet is sent when the wall clock reaches its time: the newest event its bytes
complete, mapped from the first event at ``1 / speed`` s per second of stream time. The
bytes are the recording's own (the header first, unless ``header=False``), cut every
``packet_bytes`` bytes; a size that is not a whole number of words splits words across
packets, as a driver's buffers may. ``loops`` > 1 plays an EVT 3.0 encoding of the events
again and again, each pass shifted to follow the last, for streams longer than the file.

Faults, each at a time ``at_s`` in seconds of stream time from the first event:

=================== ==================================================================
``stall``  AT:MS    no bytes for MS ms of wall clock; what was due meanwhile then goes
                    at once (a driver that stalls and catches up)
``disconnect`` AT:MS  the connection closes for MS ms; packets due meanwhile are lost;
                    it reopens, the header again first (TCP only)
``burst`` AT:MS:X   for MS ms of stream time every packet is sent X times (X x the rate)
``corrupt`` AT      the packet due at AT is replaced by random bytes of its length
=================== ==================================================================
"""
from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from .formats.evt3 import encode_evt3
from .io import EventReader, read_events
from .transports import Sender


@dataclass
class Faults:
    """Faults to inject (see the module docstring); times in s of stream time, ms."""

    stall: list = field(default_factory=list)        # (at_s, ms)
    disconnect: list = field(default_factory=list)   # (at_s, ms)
    burst: list = field(default_factory=list)        # (at_s, ms, factor)
    corrupt: list = field(default_factory=list)      # at_s

    def __bool__(self) -> bool:
        return bool(self.stall or self.disconnect or self.burst or self.corrupt)


def parse_fault(kind: str, text: str) -> tuple:
    """'AT:MS' (stall, disconnect), 'AT:MS:X' (burst), 'AT' (corrupt) -> a tuple of floats;
    ValueError naming the option."""
    parts = text.split(":")
    want = {"stall": 2, "disconnect": 2, "burst": 3, "corrupt": 1}[kind]
    shape = {"stall": "AT_S:MS", "disconnect": "AT_S:MS", "burst": "AT_S:MS:FACTOR", "corrupt": "AT_S"}[kind]
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(values) != want or not all(np.isfinite(v) and v >= 0 for v in values):
        raise ValueError(f"--{kind} {text}: expected {shape} (numbers >= 0)")
    if kind == "burst" and values[2] < 1:
        raise ValueError(f"--burst {text}: FACTOR must be >= 1")
    return values[0] if kind == "corrupt" else values


def file_packets(path, packet_bytes: int = 1024, header: bool = True) -> tuple[bytes, Iterator[tuple[int, bytes]]]:
    """(header bytes, iterator of (time us, data bytes)) of a RAW / DAT file: its own bytes,
    each packet timed by the newest event it completes."""
    with open(path, "rb") as f:
        raw = f.read()
    reader = EventReader(path)
    reader.close()
    if reader.format not in ("evt3", "evt2", "evt21", "evt21_legacy", "dat"):
        raise ValueError(f"{path}: only RAW (EVT 2 / 2.1 / 3) and DAT recordings can be played, not {reader.format}")
    start = reader.data_offset

    def packets():
        last = None
        for a in range(start, len(raw), packet_bytes):
            chunk = raw[a:a + packet_bytes]
            for ev in reader.feed(chunk):
                last = int(ev.t[-1])
            if last is not None:
                yield last, chunk
    return (raw[:start] if header else b""), packets()


def looped_packets(path, loops: int, packet_us: int = 1000) -> tuple[bytes, Iterator[tuple[int, bytes]]]:
    """(EVT 3.0 header, packets) of the recording's events played `loops` times, each pass
    starting after the last ended; packets of `packet_us` stream time.

    The first pass is encoded once. A pass shifted by a whole number of TIME_HIGH ticks
    (4096 us) differs from it only in the TIME_HIGH words, so each later pass is the
    first with those words moved on: a soak of hours costs the player almost nothing."""
    ev = read_events(path)
    if not len(ev):
        raise ValueError(f"{path}: no events to play")
    t = ev.t.astype(np.int64)
    span = -(-(int(t[-1]) - int(t[0]) + packet_us) // 4096) * 4096
    head = f"% evt 3.0\n% format EVT3;height={ev.height};width={ev.width}\n% end\n".encode()
    edges = np.arange(int(t[0]), int(t[-1]) + packet_us + 1, packet_us)
    cuts = np.searchsorted(t, edges)
    parts = [(int(t[b - 1]), encode_evt3(t[a:b], ev.x[a:b], ev.y[a:b], ev.p[a:b]))
             for a, b in zip(cuts[:-1], cuts[1:]) if b > a]
    times = np.array([pt for pt, _ in parts], np.int64)
    words = np.concatenate([w for _, w in parts])
    bounds = np.cumsum([0] + [len(w) for _, w in parts])
    is_high = (words & 0xF000) == 0x8000
    high = words[is_high] & 0xFFF

    def packets():
        for k in range(loops):
            shifted = words.copy()
            ticks = np.uint16((k * (span >> 12)) & 0xFFF)  # the 12-bit counter wraps
            shifted[is_high] = 0x8000 | ((high + ticks) & 0xFFF)
            data = shifted.astype("<u2").tobytes()
            for i, pt in enumerate(times + k * span):
                yield int(pt), data[2 * bounds[i]:2 * bounds[i + 1]]
    return head, packets()


def play(path, to: str, speed: float = 1.0, *, packet_bytes: int = 1024, header: bool = True,
         loops: int = 1, faults: Faults | None = None, seed: int = 0, sender: Sender | None = None,
         speed_at=(), log=None) -> dict:
    """Send `path` to the transport `to` (or an open `sender`); returns what was sent:
    packets, bytes, the faults injected, seconds taken. speed_at: (at_s, speed) pairs, the
    speed from that stream time on."""
    for v in [speed] + [x for _, x in speed_at]:
        if not v > 0 or not np.isfinite(v):
            raise ValueError(f"--speed {v}: must be a finite number > 0")
    changes = sorted(speed_at)
    if packet_bytes < 1:
        raise ValueError(f"--packet-bytes {packet_bytes}: must be >= 1")
    faults = faults or Faults()
    if (faults.disconnect or faults.burst) and packet_bytes % 8:
        raise ValueError(f"--packet-bytes {packet_bytes}: a disconnect or burst resends whole words; "
                         "use a multiple of 8")
    if loops > 1:
        head, packets = looped_packets(path, loops)
    else:
        head, packets = file_packets(path, packet_bytes, header)
    rng = np.random.default_rng(seed)
    stalls = sorted(faults.stall)
    cuts = sorted(faults.disconnect)
    corrupt = sorted(faults.corrupt)
    sent = {"packets": 0, "bytes": 0, "stalls": 0, "disconnects": 0, "lost_packets": 0, "burst_packets": 0,
            "corrupt_packets": 0}
    own = sender is None
    sender = sender or Sender(to)
    wall0 = t_first = None
    anchor_s = 0.0  # stream time (s from the first event) at which wall0 holds
    lost_until = None
    begun = time.perf_counter()
    try:
        if head:
            sender.send(head)
        for t, data in packets:
            if t_first is None:
                t_first, wall0 = t, time.perf_counter()
            rel_s = (t - t_first) / 1e6
            while changes and rel_s >= changes[0][0]:
                at, new = changes.pop(0)
                wall0, anchor_s, speed = wall0 + (at - anchor_s) / speed, at, new
            delay = wall0 + (rel_s - anchor_s) / speed - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            if stalls and rel_s >= stalls[0][0]:
                time.sleep(stalls.pop(0)[1] / 1e3)
                sent["stalls"] += 1
            if cuts and rel_s >= cuts[0][0]:
                at, ms = cuts.pop(0)
                sender.reconnect(ms / 1e3)
                sent["disconnects"] += 1
                if head:
                    sender.send(head)
                # Stream time went on while the link was down: what was due then is lost.
                lost_until = rel_s + ms / 1e3 * speed
            if lost_until is not None and rel_s < lost_until:
                sent["lost_packets"] += 1
                continue
            if corrupt and rel_s >= corrupt[0]:
                corrupt.pop(0)
                data = rng.integers(0, 256, len(data), dtype=np.uint8).tobytes()
                sent["corrupt_packets"] += 1
            copies = 1
            for at, ms, factor in faults.burst:
                if at <= rel_s < at + ms / 1e3:
                    copies = int(round(factor))
                    sent["burst_packets"] += 1
            for _ in range(copies):
                sender.send(data)
            sent["packets"] += 1
            sent["bytes"] += len(data) * copies
    finally:
        if own:
            sender.close()
    sent["seconds"] = round(time.perf_counter() - begun, 3)
    if log is not None:
        log(f"sent {sent['packets']} packets ({sent['bytes']} bytes) in {sent['seconds']} s")
    return sent
