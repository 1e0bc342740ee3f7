"""Stereo event sources: two event streams read in chunks, aligned on camera 0's clock,
cut into overlapping LNES windows at the output rate.

Load policy (bursts): a window holding more than ``max_events_per_view`` events of one
view keeps only its newest ``max_events_per_view``; the oldest are dropped from that
window. With the "newest" LNES those are the events of least weight (the surface is
``1 - age / dT``), so the image keeps the recent motion, and the LNES and tracker work per
frame stay bounded by the cap. ``StereoWindow.dropped`` counts, per view, the events
each window left out; the source's ``stats`` sum them.

End of input: the run ends when either stream ends (end of file, a truncated file, a
decode error): frames need both clocks, and a stream that ended says nothing about the
other. The error, if any, is kept in ``stats["error"]``; nothing is raised.
"""
from __future__ import annotations

import time
from abc import ABC, abstractmethod
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import events
from events import EventArray

from .util import Closing


@dataclass(frozen=True)
class StereoWindow:
    """One output frame's input: t_end_us (camera-0 clock), events of [t_end - dT, t_end)
    of each view at model resolution, events dropped by the load policy, silent views;
    `before`: each view's events of the window one dT earlier, [t_end - 2 dT, t_end - dT)
    (what the backbone's gate saw as its previous frame in training).

    Live sources (:mod:`runtime.live`) also say: `seq`, the frame's index on the due grid;
    `arrival_s`, the perf_counter time its data completed; `late`, whether it waited long
    enough that the pipeline should take its cheapest tier; `frames_dropped`, the frames
    skipped just before it; `pressure`, whether a frame was late or dropped within the
    last second of stream (the pipeline then runs no refiner); `notes`, breaks in the
    streams since the last frame."""

    t_end_us: int
    views: tuple[EventArray, EventArray]
    dropped: tuple[int, int]
    silent: tuple[bool, bool]
    before: tuple[EventArray, EventArray] | None = None
    seq: int | None = None
    arrival_s: float | None = None
    late: bool = False
    frames_dropped: int = 0
    pressure: bool = False
    notes: tuple[str, ...] = ()


class _ViewStream:
    """One view's chunks, rescaled and shifted onto camera 0's clock, buffered for windows."""

    def __init__(self, chunks: Iterable[EventArray], width: int, height: int, offset_us: int, name: str):
        self._it = iter(chunks)
        self.w, self.h, self.offset, self.name = width, height, int(offset_us), name
        self.buffer = EventArray.empty(width, height)
        self.exhausted = False
        self.error: str | None = None
        self.events_in = 0

    def _convert(self, chunk: EventArray) -> EventArray:
        small = chunk.rescaled(self.w, self.h) if (chunk.width, chunk.height) != (self.w, self.h) else chunk
        if self.offset:
            t = small.t.astype(np.int64) + self.offset
            small = EventArray.from_arrays(t, small.x, small.y, small.p, self.w, self.h)
        return small

    def fill(self, t_end: int) -> None:
        """Read until an event at or after t_end is buffered, or the stream ends."""
        parts = [self.buffer]
        last = int(self.buffer.t[-1]) if len(self.buffer) else None
        while not self.exhausted and (last is None or last < t_end):
            try:
                chunk = next(self._it)
            except StopIteration:
                self.exhausted = True
                break
            except (ValueError, OSError) as err:  # EventFormatError is a ValueError
                self.exhausted, self.error = True, f"{self.name}: {err}"
                break
            if len(chunk):
                chunk = self._convert(chunk)
                self.events_in += len(chunk)
                parts.append(chunk)
                last = int(chunk.t[-1])
        if len(parts) > 1:
            self.buffer = events.concatenate(parts)

    def covers(self, t_end: int, grace_us: int) -> bool:
        """Whether the stream still speaks for the window ending at t_end: not ended, or
        its last event is less than grace_us (one frame) before t_end."""
        return not self.exhausted or (len(self.buffer) > 0 and int(self.buffer.t[-1]) + grace_us >= t_end)

    def trim(self, keep_from: int) -> None:
        cut = int(np.searchsorted(self.buffer.t, keep_from, side="left"))
        if cut:
            self.buffer = self.buffer[cut:]


class Source(Closing, ABC):
    """A stereo source: iterate :meth:`windows` (StereoWindow per output frame); a context
    manager that closes what it opened."""

    def __init__(self, width: int, height: int, dt_us: int, rate_hz: float = 60.0, *,
                 frame_times=None, start_us: int | None = None, time_offset_us: float = 0.0,
                 max_events_per_view: int = 200_000, silent_us: int = 100_000, realtime: bool = False,
                 speed: float = 1.0):
        self.width, self.height, self.dt_us = int(width), int(height), int(dt_us)
        self.rate_hz = float(rate_hz)
        self.frame_times = None if frame_times is None else [int(t) for t in frame_times]
        self.start_us = start_us
        self.offset_us = int(round(time_offset_us))
        self.cap, self.silent_us = int(max_events_per_view), int(silent_us)
        self.realtime, self.speed = realtime, float(speed)
        self.stats = {"frames": 0, "dropped": [0, 0], "events": [0, 0], "error": None, "ended_by": None}

    @abstractmethod
    def _chunks(self, view: int) -> Iterable[EventArray]:
        """Sensor-resolution chunks of view 0 (left) or 1 (right), in time order."""

    def _times(self, streams) -> Iterator[int]:
        if self.frame_times is not None:
            yield from self.frame_times
            return
        start = self.start_us
        if start is None:
            for s in streams:
                s.fill(-(1 << 62))
            firsts = [int(s.buffer.t[0]) for s in streams if len(s.buffer)]
            first = min(firsts) if firsts else 0
            # Sequences whose clock starts at 0 keep frame times on the label grid.
            start = 0 if first < 1_000_000 else first
        k = 1
        while True:
            yield self.frame_time(start, k)
            k += 1

    def frame_time(self, start: int, k: int) -> int:
        """The end (us) of frame k >= 1 of the output grid that starts at `start`."""
        return start + int(round(k * 1e6 / self.rate_hz))

    def _cut(self, stream: _ViewStream, t_end: int) -> tuple[EventArray, int, bool, EventArray]:
        """(window, events dropped from it, silent, the window one dT earlier)."""
        win = stream.buffer.window(t_end - self.dt_us, t_end)
        dropped = max(0, len(win) - self.cap)
        if dropped:
            win = win[dropped:]
        before = stream.buffer.window(t_end - 2 * self.dt_us, t_end - self.dt_us)
        before = before[max(0, len(before) - self.cap):]
        silent = not len(stream.buffer.window(t_end - self.silent_us, t_end))
        return win, dropped, silent, before

    def windows(self) -> Iterator[StereoWindow]:
        streams = [_ViewStream(self._chunks(v), self.width, self.height, 0 if v == 0 else self.offset_us,
                               ("left", "right")[v]) for v in (0, 1)]
        wall0 = first_t = None
        keep = max(2 * self.dt_us, self.silent_us)
        if self.frame_times is not None and len(self.frame_times) > 1:
            grace = int(np.max(np.diff(self.frame_times)))
        else:
            grace = int(round(1e6 / self.rate_hz))
        try:
            for t_end in self._times(streams):
                for s in streams:
                    s.fill(t_end)
                ended = [s for s in streams if not s.covers(t_end, grace)]
                if ended:
                    s = ended[0]
                    self.stats["error"] = s.error or next((x.error for x in streams if x.error), None)
                    self.stats["ended_by"] = s.name
                    return
                cut = [self._cut(s, t_end) for s in streams]
                if self.realtime:
                    if wall0 is None:
                        wall0, first_t = time.perf_counter(), t_end
                    delay = wall0 + (t_end - first_t) / 1e6 / self.speed - time.perf_counter()
                    if delay > 0:
                        time.sleep(delay)
                for v in (0, 1):
                    self.stats["dropped"][v] += cut[v][1]
                    self.stats["events"][v] = streams[v].events_in
                self.stats["frames"] += 1
                yield StereoWindow(t_end, (cut[0][0], cut[1][0]), (cut[0][1], cut[1][1]), (cut[0][2], cut[1][2]),
                                   (cut[0][3], cut[1][3]))
                for s in streams:
                    s.trim(t_end - keep)
            self.stats["ended_by"] = "frame_times"
        finally:
            for v in (0, 1):
                self.stats["events"][v] = streams[v].events_in


class SourceError(ValueError):
    """An input that does not fit the bundle (names the file)."""


class FileSource(Source):
    """Two event files in any `events` format, read `chunk_bytes` at a time.

    resolution: the sensor (w, h) the bundle's calibration describes. A file that states
    its own size (header geometry, the sensor its header names, metadata) must match it,
    or SourceError names both; `rescale=True` maps such a file onto the calibrated sensor
    instead. A file that states nothing is read at `resolution`. file_resolution: the
    files' (w, h) given by the user, overriding what they state. The events are then
    rescaled to the model's width x height.
    """

    def __init__(self, left, right, width: int, height: int, dt_us: int, *, resolution=None,
                 file_resolution=None, rescale: bool = False, chunk_bytes: int = 1 << 18, **kw):
        super().__init__(width, height, dt_us, **kw)
        self.paths = (Path(left), Path(right))
        self.readers = []
        try:
            for p in self.paths:
                self.readers.append(self._open(p, chunk_bytes, resolution, file_resolution, rescale))
        except BaseException:
            self.close()
            raise

    @staticmethod
    def _open(path: Path, chunk_bytes: int, expected, given, rescale: bool):
        reader = events.EventReader(path, chunk_bytes=chunk_bytes, resolution=given)
        if expected is None:
            return reader
        source = reader.resolution_source
        stated = given is not None or (source is not None and source.kind not in ("default", "extent"))
        if not stated:  # the file says nothing about its sensor: it is the calibrated one
            reader.close()
            return events.EventReader(path, chunk_bytes=chunk_bytes, resolution=tuple(expected))
        if (reader.width, reader.height) != tuple(expected) and not rescale:
            reader.close()
            why = source.describe() if source is not None else ""
            raise SourceError(f"{path}: events are {reader.width}x{reader.height} ({why}) but the bundle's "
                              f"calibration is {expected[0]}x{expected[1]}; use this sensor's calibration, or "
                              "--rescale-events to map the events onto the calibrated sensor")
        return reader

    def _chunks(self, view: int):
        return iter(self.readers[view])

    def close(self) -> None:
        for r in self.readers:
            r.close()

    @property
    def decode_stats(self) -> list[dict]:
        return [r.stats.as_dict() for r in self.readers]


class ArraySource(Source):
    """Two in-memory EventArrays (sensor resolution), fed in `chunk_us` slices as a file
    would be: for tests and benchmarks."""

    def __init__(self, left: EventArray, right: EventArray, width: int, height: int, dt_us: int, *,
                 chunk_us: int = 10_000, **kw):
        super().__init__(width, height, dt_us, **kw)
        self.arrays, self.chunk_us = (left, right), int(chunk_us)

    def _chunks(self, view: int):
        ev = self.arrays[view]
        if not len(ev):
            return
        t0, t1 = int(ev.t[0]), int(ev.t[-1])
        for a in range(t0, t1 + 1, self.chunk_us):
            part = ev.window(a, a + self.chunk_us)
            if len(part):
                yield part
