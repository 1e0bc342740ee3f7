"""A live stereo source: two byte transports (:mod:`events.transports`) decoded as the
bytes arrive, cut into frames due on the stream's clock, in real time.

Each view is read by a thread: packets -> :class:`events.stream.StreamDecoder` -> events
at model resolution on camera 0's clock, held with the wall time they arrived. Memory is
bounded: a view holds at most ``max_held_events`` (the oldest go first, counted as
``overflow``), what frames no longer need is let go after each frame, and freed arrays
go back to the system (:func:`runtime.util.fix_heap_growth`).

Frames are due every ``1 / rate`` s of stream time from the first event. Frame k is
*ready* when each view has an event at or after its end, has ended, or has stalled (no
bytes for ``stall_ms`` of wall clock while the other view is ready); a view that ended or
stalled is marked silent for that frame (the pipeline then runs on the live view alone),
never waited for. The frame's *arrival* is the wall time its data completed.

Real time. A frame that waited longer than ``degrade_after_ms`` since its arrival is
*late*: the pipeline takes its cheapest tier (tracking). A frame that waited longer than
``drop_after_ms`` is *dropped* when a newer frame is ready, and counted; so is every
frame skipped to reach the newest that is still in time. Frames due = published +
dropped, always. For a second of stream after a late or dropped frame the pipeline runs
the backbone without the refiner where it would have refined (``pressure``): the
refiner's cost is what would make the next frames late.

Breaks. A reconnect or a replaced file restarts the view's decoder and marks the next
frame (``notes``). A corrupt time word can make a view's clock leap ahead: events more
than ``max_leap_ms`` ahead of both views' clocks are set aside (counted ``implausible``,
noted on the next frame), and the decoder goes on from the clock before the leap. While
the other view is live its clock is the judge, however long the leap lasts (the view then
reads as silent, and the frames say so); a view alone takes a leap that lasted
``leap_confirm_ms`` of wall clock as the stream's new time.
"""
from __future__ import annotations

import threading
import time
from collections import deque

import numpy as np

import events
from events import EventArray
from events.stream import StreamDecoder
from events.transports import Break, open_transport

from .sources import Source, StereoWindow
from .util import fix_heap_growth

PRESSURE_US = 1_000_000  # after a late or dropped frame, this much stream time runs without the refiner


class _LiveView(threading.Thread):
    """One view's reader thread; the main thread reads its state under `cond`."""

    def __init__(self, transport, decoder: StreamDecoder, width: int, height: int, offset_us: int, name: str,
                 max_held: int, max_leap_us: int, leap_confirm_s: float):
        super().__init__(name=f"live-{name}", daemon=True)
        self.transport, self.decoder = transport, decoder
        self.w, self.h, self.offset, self.view_name = width, height, int(offset_us), name
        self.max_held, self.max_leap_us, self.leap_confirm_s = int(max_held), int(max_leap_us), leap_confirm_s
        self.cond = threading.Condition()
        self.chunks: deque = deque()       # (EventArray, newest t, arrival perf_counter s)
        self.held = 0
        self.last_t: int | None = None     # newest event time, camera-0 clock, us
        self.last_bytes_s: float | None = None
        self.ended = False
        self.error: str | None = None
        self.events_in = self.overflow = self.implausible = 0
        self.notes: list[str] = []         # breaks not yet reported on a frame
        self.breaks = 0
        self.other: _LiveView | None = None  # the other view, whose clock vouches for this one's
        self._leap_since: float | None = None

    def _convert(self, chunk: EventArray) -> EventArray:
        small = chunk.rescaled(self.w, self.h) if (chunk.width, chunk.height) != (self.w, self.h) else chunk
        if self.offset:
            small = EventArray.from_arrays(small.t.astype(np.int64) + self.offset, small.x, small.y, small.p,
                                           self.w, self.h)
        return small

    def _plausible(self, ev: EventArray, now: float) -> EventArray:
        """The events not beyond a leap of the clock (see the module docstring)."""
        other = self.other.last_t if self.other is not None and not self.other.ended else None
        clocks = [c for c in (self.last_t, other) if c is not None]
        if not clocks:
            return ev
        limit = max(clocks) + self.max_leap_us
        if int(ev.t[-1]) <= limit:
            self._leap_since = None
            return ev
        if self._leap_since is None:
            self._leap_since = now
            with self.cond:
                self.notes.append(f"{self.view_name}: clock leapt {(int(ev.t[-1]) - max(clocks)) / 1e6:.3f} s ahead "
                                  f"of the stream's; its events set aside")
        # Alone, a view's clock may start anew (a stream that resumed later); beside a live
        # view, a leap of one clock only is a corrupt time word.
        if other is None and (self.last_t is None or now - self._leap_since >= self.leap_confirm_s):
            self._leap_since = None
            return ev
        keep = int(np.searchsorted(ev.t, limit, side="right"))
        self.implausible += len(ev) - keep
        if self.last_t is not None:
            # The decoder raised later events to the leap; let them keep their own times.
            self.decoder.reader.reset_clock(self.last_t - self.offset)
        return ev[:keep]

    def _push(self, ev: EventArray, now: float) -> None:
        with self.cond:
            self.chunks.append((ev, int(ev.t[-1]), now))
            self.held += len(ev)
            self.events_in += len(ev)
            self.last_t = int(ev.t[-1])
            while self.held > self.max_held and len(self.chunks) > 1:
                old = self.chunks.popleft()[0]
                self.held -= len(old)
                self.overflow += len(old)
            self.cond.notify_all()

    def run(self) -> None:
        try:
            for item in self.transport.packets():
                now = time.perf_counter()
                if isinstance(item, Break):
                    self.decoder.restart()
                    with self.cond:
                        self.breaks += 1
                        self.notes.append(f"{self.view_name}: {item.reason}, {item.gap_s * 1e3:.0f} ms without bytes")
                    continue
                for ev in self.decoder.feed(item):
                    ev = self._plausible(self._convert(ev), now)
                    if len(ev):
                        self._push(ev, now)
                with self.cond:
                    self.last_bytes_s = now
                    self.cond.notify_all()
            for ev in self.decoder.finish():
                ev = self._plausible(self._convert(ev), time.perf_counter())
                if len(ev):
                    self._push(ev, time.perf_counter())
        except (ValueError, OSError) as err:  # EventFormatError is a ValueError
            self.error = f"{self.view_name}: {err}"
        finally:
            with self.cond:
                self.ended = True
                self.cond.notify_all()

    # -- read by the main thread, under cond ------------------------------------------

    def arrival_at(self, t_us: int) -> float | None:
        """Wall time the first event at or after t_us arrived (None: not yet)."""
        for _, newest, arrived in self.chunks:
            if newest >= t_us:
                return arrived
        return None

    def events_between(self, t0: int, t1: int) -> EventArray:
        parts = [ev for ev, newest, _ in self.chunks if newest >= t0 and int(ev.t[0]) < t1]
        if not parts:
            return EventArray.empty(self.w, self.h)
        return (events.concatenate(parts) if len(parts) > 1 else parts[0]).window(t0, t1)

    def trim(self, keep_from: int) -> None:
        while self.chunks and self.chunks[0][1] < keep_from:
            self.held -= len(self.chunks.popleft()[0])


class LiveSource(Source):
    """Two live inputs (transport specs, see :mod:`events.transports`): the frames of a
    live stereo stream (module docstring). format: the encoding of headerless streams;
    resolution: the sensor (w, h) of the bundle's calibration, which a stream's header must
    state (or not state at all); live: the runtime config's `live` section."""

    def __init__(self, left: str, right: str, width: int, height: int, dt_us: int, *, format: str | None = None,
                 resolution=None, live: dict, **kw):
        super().__init__(width, height, dt_us, **kw)
        self.specs = (str(left), str(right))
        self.live = dict(live)
        self.resolution = tuple(resolution) if resolution is not None else None
        self.transports = []
        try:
            for spec in self.specs:
                self.transports.append(open_transport(spec, self.live["idle_timeout_s"]))
        except BaseException:
            self.close()
            raise
        self.decoders = [StreamDecoder(format, self.resolution, spec) for spec in self.specs]
        self.stats.update(frames_due=0, frames_dropped=0, late_frames=0, overflow=[0, 0], implausible=[0, 0],
                          breaks=[0, 0], stalled_frames=[0, 0], notes=[])
        self.views: list[_LiveView] = []
        fix_heap_growth()  # a live run lasts hours

    def _chunks(self, view: int):  # the live path cuts frames itself (windows)
        raise NotImplementedError

    def _check_sensor(self, view: _LiveView) -> None:
        """A stream whose header states another sensor than the calibration's is refused."""
        dec = view.decoder
        if self.resolution is None or not dec.ready:
            return
        src = dec.resolution_source
        stated = src is not None and src.kind not in ("default", "extent")
        if stated and (dec.width, dec.height) != self.resolution:
            raise events.EventFormatError(view.transport.spec, 0, f"stream is {dec.width}x{dec.height} "
                                          f"({src.describe()}) but the bundle's calibration is "
                                          f"{self.resolution[0]}x{self.resolution[1]}")

    def windows(self):
        L = self.live
        offsets = (0, self.offset_us)
        self.views = [_LiveView(t, d, self.width, self.height, o, n, L["max_held_events"], int(L["max_leap_ms"] * 1e3),
                                L["leap_confirm_ms"] / 1e3)
                      for t, d, o, n in zip(self.transports, self.decoders, offsets, ("left", "right"))]
        self.views[0].other, self.views[1].other = self.views[1], self.views[0]
        for v in self.views:
            v.start()
        stall_s, degrade_s, drop_s = L["stall_ms"] / 1e3, L["degrade_after_ms"] / 1e3, L["drop_after_ms"] / 1e3
        self._grace_us = int(round(1e6 / self.rate_hz))
        keep = max(2 * self.dt_us, self.silent_us)
        behind_until = -1  # stream time until which the runtime counts as behind
        try:
            start = self._first_time(stall_s)
            if start is None:
                self.stats["ended_by"] = "no events"
                return
            k = 1
            while True:
                t_end = self.frame_time(start, k)
                state = self._wait_ready(t_end, stall_s)
                if state is None:
                    return
                arrival, silent = state
                # Real time: skip frames that waited too long while a newer one is ready.
                now = time.perf_counter()
                skipped = 0
                while now - arrival > drop_s:
                    t_next = self.frame_time(start, k + skipped + 1)
                    nxt = self._ready_now(t_next)
                    if nxt is None:
                        break
                    skipped += 1
                    t_end, (arrival, silent) = t_next, nxt
                k += skipped
                late = now - arrival > degrade_s
                if late or skipped:
                    behind_until = t_end + PRESSURE_US
                win = self._window(t_end, silent, arrival, k, skipped, late, t_end < behind_until)
                self.stats["frames_due"] += 1 + skipped
                self.stats["frames_dropped"] += skipped
                self.stats["late_frames"] += late
                self.stats["frames"] += 1
                yield win
                for v in self.views:
                    with v.cond:
                        v.trim(t_end - keep)
                k += 1
        finally:
            for t in self.transports:
                t.stop()
            for v in self.views:
                v.join(timeout=2.0)
            self._collect()

    def _first_time(self, stall_s: float) -> int | None:
        """The stream clock's origin: the first event of either view, once both have spoken
        (or one has, and the other stayed silent for stall_s since)."""
        one_since = None
        while True:
            firsts = []
            for v in self.views:
                with v.cond:
                    self._check_sensor(v)
                    if v.chunks:
                        firsts.append(int(v.chunks[0][0].t[0]))
            if firsts and one_since is None:
                one_since = time.perf_counter()
            if len(firsts) == 2 or (firsts and time.perf_counter() - one_since > stall_s):
                first = min(firsts)
                # Sequences whose clock starts at 0 keep frame times on the label grid.
                return 0 if first < 1_000_000 else first
            if all(v.ended for v in self.views) and not firsts:
                self._note_errors()
                return None
            with self.views[0].cond:
                self.views[0].cond.wait(0.01)

    def _view_state(self, v: _LiveView, t_end: int, now: float, stall_s: float):
        """('ready', the wall time frame t_end's data completed), or ('gone' (ended) |
        'stalled' (no bytes for stall_s, or none yet) | 'wait', None)."""
        with v.cond:
            if v.last_t is not None and v.last_t >= t_end:
                return "ready", v.arrival_at(t_end)
            if v.ended:
                # As from a file: a stream that ended less than a frame before t_end still
                # speaks for that frame.
                if v.last_t is not None and v.chunks and v.last_t + self._grace_us >= t_end:
                    return "ready", v.chunks[-1][2]
                return "gone", None
            if v.last_bytes_s is not None and now - v.last_bytes_s > stall_s:
                return "stalled", None
            if v.last_bytes_s is None and v.last_t is None:
                return "stalled", None
            return "wait", None

    def _ready_now(self, t_end: int):
        """(arrival, silent) when frame t_end is ready on both views right now, else None."""
        now = time.perf_counter()
        states = [self._view_state(v, t_end, now, float("inf")) for v in self.views]
        if all(s == "ready" for s, _ in states):
            return max(a for _, a in states), (False, False)
        return None

    def _wait_ready(self, t_end: int, stall_s: float):
        """Block until frame t_end is ready: (arrival, silent per view), or None when both
        views are gone for good."""
        while True:
            now = time.perf_counter()
            states = [self._view_state(v, t_end, now, stall_s) for v in self.views]
            kinds = [s for s, _ in states]
            if all(k == "gone" for k in kinds):
                self._note_errors()
                self.stats["ended_by"] = "both views ended"
                return None
            if "ready" in kinds and "wait" not in kinds:
                arrival = max(a for s, a in states if s == "ready")
                silent = tuple(k != "ready" for k in kinds)
                for i, k in enumerate(kinds):
                    self.stats["stalled_frames"][i] += k == "stalled"
                return arrival, silent
            # Nothing ready: stream time stands still while no view speaks; wait.
            with self.views[0].cond:
                self.views[0].cond.wait(0.002)

    def _window(self, t_end: int, silent, arrival: float, seq: int, skipped: int, late: bool,
                pressure: bool) -> StereoWindow:
        views, before, dropped, quiet, notes = [], [], [], [], []
        for v in self.views:
            with v.cond:
                win = v.events_between(t_end - self.dt_us, t_end)
                earlier = v.events_between(t_end - 2 * self.dt_us, t_end - self.dt_us)
                quiet.append(not len(v.events_between(t_end - self.silent_us, t_end)))
                notes += v.notes
                v.notes.clear()
            cut = max(0, len(win) - self.cap)
            views.append(win[cut:])
            before.append(earlier[max(0, len(earlier) - self.cap):])
            dropped.append(cut)
        silent = tuple(s or q for s, q in zip(silent, quiet))
        for i in range(2):
            self.stats["dropped"][i] += dropped[i]
        self.stats["notes"] += notes
        return StereoWindow(t_end, tuple(views), tuple(dropped), tuple(silent), tuple(before), seq=seq,
                            arrival_s=arrival, late=late, frames_dropped=skipped, pressure=pressure,
                            notes=tuple(notes))

    def _note_errors(self) -> None:
        errors = [v.error for v in self.views if v.error]
        self.stats["error"] = "; ".join(errors) if errors else None

    def _collect(self) -> None:
        for i, v in enumerate(self.views):
            self.stats["events"][i] = v.events_in
            self.stats["overflow"][i] = v.overflow
            self.stats["implausible"][i] = v.implausible
            self.stats["breaks"][i] = v.breaks
        self._note_errors()

    @property
    def decode_stats(self) -> list[dict]:
        return [d.stats.as_dict() if d.stats is not None else {} for d in self.decoders]

    def close(self) -> None:
        for t in self.transports:
            t.close()
