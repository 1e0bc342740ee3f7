"""Reading and writing event files: the public entry points.
(Over 600 lines as one concern: the dispatch between formats, streaming readers and the atomic writers; each
format's codec lives in events/formats/.)

================ ========================== ======= ======= ========
format           files                      read    write   triggers
================ ========================== ======= ======= ========
``evt3``         ``.raw`` (EVK4 default)    stream  yes     yes
``evt2``         ``.raw``                   stream  yes     yes
``evt21``        ``.raw``                   stream  yes     yes
``evt21_legacy`` ``.raw`` (IMX636 EVT 2.1)  stream  yes     yes
``dat``          ``.dat``                   stream  yes     no
``h5``           ``.h5``, ``.hdf5`` (DSEC)  chunked yes     no
``npz``          ``.npz``                   whole   yes     yes
``csv``          ``.csv``, ``.txt``         whole   yes     no
================ ========================== ======= ======= ========

The format comes from ``format=``, else the extension (a ``.raw`` file's
header then says which EVT), else a look at the first bytes. Naming the
encoding (``format="evt2"`` ...) also says a header is optional: a headerless
stream whose first byte is ``%`` is then data (:func:`~events.formats.header.read_header`).

Resolution (``width`` x ``height``): ``resolution=(w, h)`` if given, else the
file's header / metadata (RAW: ``% format ...;width=;height=``, ``% geometry``;
DAT: ``% Width`` / ``% Height``), else for RAW and DAT the sensor that the header's
camera lines name (``% plugin_name``, ``% system_ID``, ``% sensor_generation``: the
table in :mod:`events.formats.sensors`), else the EVK4's 1280 x 720 (what a
headerless stream most likely is); for DSEC's HDF5 its ``width`` / ``height``
attributes, else DSEC's 640 x 480; for npz and CSV ``(max x + 1, max y + 1)``.
Readers and :class:`Recording` say which rule applied in ``resolution_source``.

Bad input: every problem either raises :class:`EventFormatError` (a
``ValueError`` with ``path`` and byte ``offset``) or is survived and counted
in the reader's :class:`DecodeStats`:

=========================================== =====================================
case                                        outcome
=========================================== =====================================
missing header (RAW without ``format=``)    raise, offset 0
first line ``%...`` not a header line       raise, offset 0 (with ``format=``: data)
later line that is not a header line        the header ends, data starts there
header naming no format (RAW)               raise, offset of the header's end
unknown format tag (``% format EVT4``)      raise, offset of the line
bad width / height / time base in a header  raise, offset of the line
DAT type other than CD, event size not 8    raise, offset of the type byte
npz that is not an npz / lacks columns      raise (offset 0 / None)
HDF5 that is not HDF5 / not DSEC's layout   raise (offset 0 / None), naming the dataset
CSV line that is not integers               raise, offset of the line
truncated last word or record               counted ``truncated_bytes``, bytes ignored
unknown word type                           counted ``unknown_words``, skipped
events before TIME_HIGH / ADDR_Y / base x   counted ``orphan_events``, dropped
coordinates outside the sensor              counted ``out_of_bounds``, dropped
TIME_HIGH backwards without a loop (a loop  counted ``time_backwards``; the events
is "top of the counter, then near 0")       after it count as ``non_monotonic``
                                            (DAT: a record whose time goes back)
events earlier than their predecessors      counted ``non_monotonic``: RAW / DAT /
                                            HDF5 raise them to the running max (a stream
                                            cannot be reordered), npz / CSV sort
=========================================== =====================================

``strict=True`` turns the first counted anomaly into an
:class:`EventFormatError` at its offset. (An unknown ``format=`` name, bad
``resolution`` or ``chunk_bytes`` is a programming error: plain ValueError.)

Writers (:func:`write_events`) replace the target atomically (common.atomic: temp file in
the same folder, then ``os.replace``). RAW and DAT keep times modulo their
counter's period (2**24 us, 2**34 us, 2**32 us); when the first time is at or
beyond one period, or negative, the writer records the whole periods in a
``% egoev_time_base_us`` header line, which these readers add back (other
readers see the times modulo the period, as for any camera recording).
"""

from __future__ import annotations

import dataclasses
import io
import os
from collections.abc import Iterator

import numpy as np

from common.atomic import atomic_path

from .array import EventArray, concatenate
from .formats import (FORMATS, TRIGGER_FORMATS, format_from_extension, make_decoder,
                      normalize_format)
from .formats.common import (TRIGGER_DTYPE, DecodeStats, EventFormatError, ResolutionSource,
                             RowFilter, empty_triggers, expand_rows, make_triggers)
from .formats.csvfile import read_csv, write_csv
from .formats.dat import CD_TYPES, RECORD_BYTES, TRIGGER_TYPE, WRAP_TOLERANCE, encode_dat
from .formats.evt2 import encode_evt2, encode_evt21
from .formats.evt3 import encode_evt3
from .formats.hdf5 import DSEC_RESOLUTION, EVENT_BYTES, H5_SIGNATURE, H5Events, write_h5
from .formats.header import (dat_header_bytes, header_resolution, raw_format, raw_header_bytes,
                             read_full, read_header)
from .formats.npz import read_npz, write_npz
from .formats.sensors import sensor_from_header
from .formats.table import DEFAULT_RESOLUTION, outside_sensor

__all__ = ["Recording", "EventReader", "read_events", "read_recording", "write_events",
           "decode_bytes", "EventFormatError", "DecodeStats", "TRIGGER_DTYPE", "FORMATS",
           "TIME_BASE_KEY"]

TIME_BASE_KEY = "egoev_time_base_us"
_PIECE_BYTES = 1 << 18  # decode granularity (see EventReader._stream)
_PERIOD = {"evt3": 1 << 24, "evt2": 1 << 34, "evt21": 1 << 34, "evt21_legacy": 1 << 34,
           "dat": 1 << 32}
_MAX_SIDE = {"evt3": 2048, "evt2": 2048, "evt21": 2048, "evt21_legacy": 2048, "dat": 16384}
_MAX_TRIGGER_ID = {"evt3": 15, "evt2": 31, "evt21": 31, "evt21_legacy": 31, "npz": 255}


@dataclasses.dataclass
class Recording:
    """A whole decoded file: change events, external triggers
    (:data:`TRIGGER_DTYPE`: t us, id, p), the header as a dict, the format
    name, the decode's anomaly counters and where the resolution came from."""

    events: EventArray
    triggers: np.ndarray
    header: dict
    format: str
    stats: DecodeStats
    resolution_source: ResolutionSource | None = None

    @property
    def width(self) -> int:
        return self.events.width

    @property
    def height(self) -> int:
        return self.events.height


def _check_resolution(resolution):
    if resolution is None:
        return None
    try:
        w, h = (int(v) for v in resolution)
    except (TypeError, ValueError):
        raise ValueError(f"resolution must be (width, height), got {resolution!r}") from None
    if not (0 < w <= 1 << 16 and 0 < h <= 1 << 16):
        raise ValueError(f"resolution {w}x{h} is outside 1..65536")
    return w, h


def _sniff(f, path) -> str:
    """Format of a file whose name says nothing: from its first bytes."""
    f.seek(0)
    head = read_full(f, 64)
    f.seek(0)
    if head.startswith(b"PK"):
        return "npz"
    if head.startswith(H5_SIGNATURE):
        return "h5"
    if head.startswith(b"%"):
        header = read_header(f, path)
        f.seek(0)
        if raw_format(header, path) is not None:
            return "raw"
        if header.find("version") is not None or header.find("data") is not None:
            return "dat"
        raise EventFormatError(path, header.end, "'%' header names no known format "
                               "(neither RAW '% format'/'% evt' nor DAT '% Version')")
    if head and all(32 <= b < 127 or b in b"\t\r\n" for b in head):
        return "csv"
    raise EventFormatError(path, 0, "cannot tell the event format from the name or the first "
                           "bytes; pass format=")


def _stream_resolution(header, path, options, resolution):
    """(width, height, ResolutionSource) of a RAW / DAT file: the caller's ``resolution``,
    else the header's geometry, else the sensor its camera lines name, else the EVK4's."""
    if resolution is not None:
        return (*resolution, ResolutionSource("option"))
    meta = header_resolution(header, path, options)
    if meta is not None:
        return (*meta[0], ResolutionSource("header", meta[1]))
    found = sensor_from_header(header)
    if found is not None:
        sensor, key, value = found
        return (*sensor.resolution, ResolutionSource("sensor", f"{key} {value}", sensor.name))
    w, h = DEFAULT_RESOLUTION
    why = ("the header names no geometry and no camera of the sensor table"
           if header.entries else "no header")
    return w, h, ResolutionSource("default", f"the EVK4's {w} x {h}: {why}; pass "
                                  "--resolution WxH if that is wrong")


def _time_base(header, path) -> int:
    found = header.find(TIME_BASE_KEY)
    if found is None:
        return 0
    try:
        return int(found[0])
    except ValueError:
        raise EventFormatError(path, found[1], f"header {TIME_BASE_KEY} {found[0]!r} is not "
                               "an integer") from None


class EventReader:
    """Events of one file, chunk by chunk, with bounded memory for RAW / DAT.

    ``path``: a file name or a binary file object. ``chunk_bytes``: bytes read
    per step (any size: words split across reads are reassembled, and the
    decoder state carries over). ``format``, ``resolution``: see the module
    docstring. ``strict``: raise on the first counted anomaly. ``columns``:
    CSV column order when the file has no header row.

    Iterating yields non-empty :class:`EventArray` chunks in time order (one
    pass). :meth:`windows` yields consecutive time windows instead.
    ``.triggers`` holds the external triggers decoded so far (kept apart
    from the change events), ``.header`` the header dict, ``.stats`` the
    counters, ``.format``, ``.width``, ``.height`` what was found and
    ``.resolution_source`` (:class:`~events.formats.common.ResolutionSource`) why.
    npz and CSV files are read whole when the reader opens.
    """

    def __init__(self, path, chunk_bytes: int = 1 << 20, format: str | None = None, *,
                 resolution=None, strict: bool = False, columns=None):
        if isinstance(chunk_bytes, bool) or not isinstance(chunk_bytes, int) or chunk_bytes < 1:
            raise ValueError(f"chunk_bytes must be a positive int, got {chunk_bytes!r}")
        self.chunk_bytes = chunk_bytes
        self.strict = strict
        self._own = not hasattr(path, "read")
        if self._own:
            self.path = os.fspath(path)
            self._f = open(self.path, "rb")
        else:
            name = getattr(path, "name", None)
            self.path = name if isinstance(name, str) else "<bytes>"
            self._f = path
        self._triggers: list[np.ndarray] = []
        self._table = None
        self._h5 = None
        # Where decoded chunks go: read_recording's one growing buffer, else None (each
        # chunk gets its own arrays).
        self._columns: _Columns | None = None
        self._scratch: _Columns | None = None
        self._consumed = False
        try:
            self._open(format, _check_resolution(resolution), columns)
        except BaseException:
            self.close()
            raise

    # -- opening ---------------------------------------------------------------------

    def _open(self, format, resolution, columns) -> None:
        f, path = self._f, self.path
        fmt = normalize_format(format) if format is not None else format_from_extension(path)
        if fmt is None:
            fmt = _sniff(f, path)
        if fmt in ("npz", "csv"):
            f.seek(0)
            reader = read_npz if fmt == "npz" else read_csv
            extra = {} if fmt == "npz" else {"columns": columns}
            t, x, y, p, w, h, trig, header, stats, source = reader(f, path, resolution, **extra)
            self._table = EventArray._trusted(*(_ro(a) for a in (t, x, y, p)), w, h)
            self._triggers = [trig]
            self.format, self.header, self.stats = fmt, header, stats
            self.width, self.height, self.resolution_source = w, h, source
            self._check_strict()
            return
        # A caller who names the encoding may hand over a headerless stream (whose first
        # byte can be '%'); only then is a first line that is not a header line data.
        if fmt == "h5":
            self._open_h5(resolution)
            return
        header = read_header(f, path, optional=format is not None and fmt != "raw")
        named = None
        if fmt != "dat":
            try:
                named = raw_format(header, path)
            except EventFormatError:
                if fmt == "raw":
                    raise
                # The caller named the format: an unknown tag in the header
                # does not stop them reading the data.
        if fmt == "raw":
            if named is None:
                if header.end == 0:
                    raise EventFormatError(path, 0, "no '% key value' header: not a Prophesee "
                                           "RAW file, or a headerless stream (then pass "
                                           "format='evt3', 'evt2', 'evt21' or 'evt21_legacy')")
                raise EventFormatError(path, header.end, "RAW header names no format (no "
                                       "'% format' or '% evt' line); pass format=")
            fmt = named[0]
        self.width, self.height, self.resolution_source = _stream_resolution(
            header, path, named[1] if named else None, resolution)
        self.format, self.header = fmt, header.as_dict()
        self.stats = DecodeStats(bytes_read=header.end)
        self._base = _time_base(header, path)
        self._offset = header.end
        if fmt == "dat":
            self._read_dat_type(header.end)
        self._decoder = make_decoder(fmt)
        self._pending = b""
        self.data_offset = self._offset  # where the events start (after the header)
        self._filter = RowFilter(self.width, self.height, self.stats)
        self._check_strict()

    def _open_h5(self, resolution) -> None:
        # A named file goes to HDF5's own driver (much faster than through a Python file).
        self._h5 = h5 = H5Events(self.path if self._own else self._f, self.path)
        if resolution is not None:
            w, h, source = *resolution, ResolutionSource("option")
        elif h5.meta is not None:
            w, h, where = h5.meta
            source = ResolutionSource("metadata", f"width / height attributes of {where}")
        else:
            w, h = DSEC_RESOLUTION
            source = ResolutionSource("layout", f"DSEC events.h5: its Prophesee Gen3.1 VGA "
                                      f"cameras, {w} x {h}; pass --resolution WxH for another "
                                      "camera")
        self.width, self.height, self.resolution_source = w, h, source
        self.format, self.header, self.stats = "h5", h5.header(), DecodeStats()

    def _stream_h5(self) -> Iterator[EventArray]:
        """Chunks of a DSEC file, with the stream readers' repairs: events outside the
        sensor dropped, late ones raised to the running maximum (both counted; HDF5 has
        no byte offsets, so none is recorded)."""
        step = max(1, self.chunk_bytes // EVENT_BYTES)
        stats, w, h = self.stats, self.width, self.height
        last_t = None  # the running maximum of the times output so far
        for t, x, y, p in self._h5.chunks(step, stats):
            bad = outside_sensor(x, y, w, h)
            if bad.any():
                stats.note("out_of_bounds", int(bad.sum()), None)
                keep = ~bad
                t, x, y, p = t[keep], x[keep], y[keep], p[keep]
            if len(t) and ((last_t is not None and t[0] < last_t) or (t[1:] < t[:-1]).any()):
                run = np.maximum.accumulate(t)
                if last_t is not None:
                    np.maximum(run, last_t, out=run)
                stats.note("non_monotonic", int((run != t).sum()), None)
                t = run
            self._check_strict()
            if not len(t):
                continue
            last_t = int(t[-1])
            stats.events += len(t)
            yield EventArray._trusted(_ro(t), _ro(x.astype(np.uint16)), _ro(y.astype(np.uint16)),
                                      _ro((p > 0).astype(np.int8)), w, h)

    def _read_dat_type(self, at: int) -> None:
        """The two bytes after a DAT header: event type and size."""
        two = read_full(self._f, 2)
        self.stats.bytes_read += len(two)
        if len(two) < 2:
            self.stats.note("truncated_bytes", len(two), at)
            self._offset = at + len(two)
            return
        kind, size = two
        if kind == TRIGGER_TYPE:
            raise EventFormatError(self.path, at, "DAT of external trigger events (type 0x0E) "
                                   "is not supported; only CD event files are")
        if kind not in CD_TYPES:
            raise EventFormatError(self.path, at, f"unknown DAT event type 0x{kind:02X} "
                                   "(expected 0x00 or 0x0C, CD events)")
        if size != RECORD_BYTES:
            raise EventFormatError(self.path, at + 1, f"DAT event size {size}, expected 8")
        self._offset = at + 2

    # -- context manager ---------------------------------------------------------------

    def close(self) -> None:
        if self._h5 is not None:
            self._h5.close()
        if self._own and not self._f.closed:
            self._f.close()

    def __enter__(self) -> "EventReader":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- events ---------------------------------------------------------------------------

    @property
    def triggers(self) -> np.ndarray:
        """External triggers decoded so far (all of them once iterated)."""
        if len(self._triggers) != 1:
            self._triggers = [np.concatenate(self._triggers) if self._triggers
                              else empty_triggers()]
        return self._triggers[0]

    def __iter__(self) -> Iterator[EventArray]:
        if self._consumed:
            return
        self._consumed = True
        if self._table is not None:
            step = max(1, self.chunk_bytes // 8)
            for i in range(0, len(self._table), step):
                yield self._table[i:i + step]
            return
        yield from self._stream_h5() if self._h5 is not None else self._stream()

    def _stream(self) -> Iterator[EventArray]:
        while True:
            chunk = self._f.read(self.chunk_bytes)
            if not chunk:
                break
            yield from self.feed(chunk)
        self.drop_partial_word()

    def feed(self, chunk: bytes) -> Iterator[EventArray]:
        """Decode bytes that follow those fed before (a RAW / DAT stream arriving in
        packets of any size): a word split across packets is reassembled, and the decoder
        state carries over. Yields the non-empty chunks of events they complete."""
        wb = self._decoder.word_bytes
        self.stats.bytes_read += len(chunk)
        data = self._pending + chunk if self._pending else chunk
        n = len(data) - len(data) % wb
        self._pending = data[n:]
        view = memoryview(data)
        # Decode in pieces small enough for the CPU cache: the decoders
        # make a dozen temporaries per word, and numpy passes over
        # cache-resident arrays run ~1.5x faster than over RAM.
        piece = max(wb, _PIECE_BYTES - _PIECE_BYTES % wb)
        for start in range(0, n, piece):
            stop = min(n, start + piece)
            events = self._decode(view[start:stop], self._offset)
            self._offset += stop - start
            self._check_strict()
            if len(events):
                yield events

    def drop_partial_word(self) -> None:
        """End of the bytes (or a break in them, such as a reconnect): a word left
        incomplete is counted as ``truncated_bytes`` and dropped."""
        if self._pending:
            self.stats.note("truncated_bytes", len(self._pending), self._offset)
            self._offset += len(self._pending)
            self._pending = b""
            self._check_strict()

    def reset_clock(self, t_us: int) -> None:
        """Compare later events with t_us (us, the stream's clock) rather than the running
        maximum: after a corrupt time word made the clock leap ahead, and the caller set
        the events of the leap aside, the events that follow keep their own times."""
        self._filter.last_t = int(t_us) - self._base

    def restart_decoder(self) -> None:
        """Forget the decoder's carried state (time, row, vector base) after a break in
        the stream: until the stream states them again, its events count as orphans
        rather than take stale values. The running maximum time is kept."""
        self.drop_partial_word()
        self._decoder = make_decoder(self.format)

    def _decode(self, data, offset: int) -> EventArray:
        dec, cols = self._decoder, self._columns
        clean = None
        if hasattr(dec, "decode_clean"):
            if cols is None:  # the reader's scratch buffer, copied out below
                if self._scratch is None or len(self._scratch.cols[0]) < 6 * len(data):
                    self._scratch = _Columns(6 * len(data))  # up to 12 events per word
                cols = self._scratch
                cols.n = 0
            start = cols.n
            clean = dec.decode_clean(data, self._filter, self.stats, cols)
        if clean is not None:
            trig = clean if len(clean[0]) else None
            t, x, y, p = (a[start:cols.n] for a in cols.cols)
            if cols is not self._columns:
                t, x, y, p = (a.copy() for a in (t, x, y, p))
        else:
            rows, trig = dec.decode(data, offset, self.stats)
            t, y, x, p, mask = self._filter.apply(offset, dec.word_bytes, *rows,
                                                  mask_bits=dec.mask_bits,
                                                  t_sorted=getattr(dec, "t_sorted", False))
            alloc = self._columns.alloc if self._columns is not None else None
            t, x, y, p = expand_rows(t, y, x, p, mask, dec.mask_bits, alloc)
        if self._base:
            t += self._base
        self.stats.events += len(t)
        if trig is not None:
            self._add_triggers(offset, dec.word_bytes, *trig)
        return EventArray._trusted(_ro(t), _ro(x), _ro(y), _ro(p), self.width, self.height)

    def _add_triggers(self, offset, word_bytes, pos, t, id_, p) -> None:
        bad = t < 0
        if bad.any():
            self.stats.note("orphan_events", int(bad.sum()),
                            offset + word_bytes * int(pos[np.argmax(bad)]))
            t, id_, p = t[~bad], id_[~bad], p[~bad]
        self.stats.triggers += len(t)
        self._triggers.append(make_triggers(t + self._base, id_, p))

    def _check_strict(self) -> None:
        if self.strict and self.stats.anomalies:
            name, offset = self.stats.first_anomaly()
            raise EventFormatError(self.path, offset, f"{name} (strict mode): "
                                   f"{DecodeStats.describe()[name]}")

    def windows(self, dt_us: int, start: int | None = None) -> Iterator[tuple[int, EventArray]]:
        """Yield ``(t_end, events in [t_end - dt_us, t_end))`` for consecutive
        windows, the first starting at ``start`` (default: the first event),
        until every event has been in a window; windows in gaps are yielded
        empty. Events before ``start`` are skipped. Reads chunk by chunk; a
        window is yielded once an event at or after its end has been read
        (or the file ended)."""
        if isinstance(dt_us, bool) or not isinstance(dt_us, (int, np.integer)) or dt_us <= 0:
            raise ValueError(f"dt_us must be a positive int (microseconds), got {dt_us!r}")
        dt_us = int(dt_us)
        parts, t_end = [], None  # events not yet in a window (joined lazily: no quadratic copy)
        for chunk in self:
            if t_end is None:
                t_end = (int(chunk.t[0]) if start is None else int(start)) + dt_us
            parts.append(chunk)
            last = int(chunk.t[-1])
            if last < t_end:
                continue
            pending = concatenate(parts) if len(parts) > 1 else parts[0]
            ends = t_end + dt_us * np.arange((last - t_end) // dt_us + 1, dtype=np.int64)
            cuts = np.searchsorted(pending.t, ends, side="left")
            lo = int(np.searchsorted(pending.t, t_end - dt_us, side="left"))
            for end, cut in zip(ends.tolist(), cuts.tolist()):
                yield end, pending[lo:cut]
                lo = cut
            parts, t_end = [pending[lo:]], int(ends[-1]) + dt_us
        pending = concatenate(parts) if len(parts) > 1 else parts[0] if parts else None
        if pending is not None and len(pending):  # the file ended: flush the rest
            lo = int(np.searchsorted(pending.t, t_end - dt_us, side="left"))
            while lo < len(pending):
                cut = int(np.searchsorted(pending.t, t_end, side="left"))
                yield t_end, pending[lo:cut]
                lo, t_end = cut, t_end + dt_us


def _ro(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


class _Columns:
    """Growable t / x / y / p buffers that a whole-file read decodes into.

    :meth:`alloc` hands out the next ``n`` slots of each buffer; the decoder
    writes the chunk's events there directly (``np.take(..., out=...)``).
    Why not collect the chunks and concatenate: each retained chunk would be
    fresh memory (page faults, cold caches) copied once more at the end;
    writing into one buffer lets the decoder's temporaries reuse warm memory
    (measured 10-20 % faster whole-file decoding). The buffers start at an
    estimate and double when it is exceeded; pages past the end are never
    touched, so an over-estimate costs address space, not memory.
    """

    def __init__(self, capacity: int):
        self.n = 0
        self.cols = [np.empty(max(capacity, 1024), d)
                     for d in (np.int64, np.uint16, np.uint16, np.int8)]

    def alloc(self, m: int):
        """Views of the next ``m`` slots of each buffer, committed."""
        while self.n + m > len(self.cols[0]):
            self.grow()
        views = tuple(a[self.n:self.n + m] for a in self.cols)
        self.n += m
        return views

    def tail(self):
        """Views of the free slots of each buffer, for a writer that then commits
        how many it filled."""
        return tuple(a[self.n:] for a in self.cols)

    def commit(self, m: int) -> None:
        self.n += m

    def grow(self) -> None:
        """Double the capacity, keeping the events so far."""
        grown = [np.empty(2 * len(a), a.dtype) for a in self.cols]
        for g, a in zip(grown, self.cols):
            g[:self.n] = a[:self.n]
        self.cols = grown

    def events(self, width: int, height: int) -> EventArray:
        return EventArray._trusted(*(_ro(a[:self.n]) for a in self.cols), width, height)


def _remaining_bytes(f) -> int:
    here = f.tell()
    end = f.seek(0, io.SEEK_END)
    f.seek(here)
    return max(0, end - here)


def read_recording(path, format: str | None = None, *, resolution=None, strict: bool = False,
                   columns=None, chunk_bytes: int = 16 << 20) -> Recording:
    """Decode a whole file: events, triggers, header, format and stats."""
    with EventReader(path, chunk_bytes, format, resolution=resolution, strict=strict,
                     columns=columns) as r:
        if r._table is not None:
            events = r._table
            list(r)  # marks the reader consumed
        elif r._h5 is not None:
            parts = list(r)
            events = concatenate(parts) if parts else EventArray.empty(r.width, r.height)
        else:
            # Capped so that a huge file cannot ask for more address space
            # than a small device allows up front; past the cap it grows.
            guess = int(_remaining_bytes(r._f) * r._decoder.events_per_byte)
            out = _Columns(min(guess, 1 << 26))
            r._columns = out
            for _ in r:  # each chunk is a view of out's buffers
                pass
            events = out.events(r.width, r.height)
        return Recording(events, r.triggers, r.header, r.format, r.stats, r.resolution_source)


def read_events(path, format: str | None = None, *, resolution=None, strict: bool = False,
                columns=None) -> EventArray:
    """The change events of a whole file (triggers are in :func:`read_recording`)."""
    return read_recording(path, format, resolution=resolution, strict=strict,
                          columns=columns).events


def decode_bytes(data: bytes, format: str | None = None, *, resolution=None,
                 strict: bool = False, columns=None, chunk_bytes: int = 16 << 20,
                 name: str = "<bytes>") -> Recording:
    """:func:`read_recording` of an in-memory file (errors name ``name``)."""
    buf = io.BytesIO(bytes(data))
    buf.name = name
    return read_recording(buf, format, resolution=resolution, strict=strict, columns=columns,
                          chunk_bytes=chunk_bytes)


# -- writing ------------------------------------------------------------------------------


def _as_triggers(triggers) -> np.ndarray:
    if triggers is None:
        return empty_triggers()
    a = np.asarray(triggers)
    if a.dtype.names and all(k in a.dtype.names for k in ("t", "id", "p")):
        out = make_triggers(a["t"], a["id"], a["p"])
    elif hasattr(triggers, "t"):
        out = make_triggers(triggers.t, triggers.id, triggers.p)
    else:
        raise TypeError("triggers must be a structured array (or object) with t, id and p")
    if len(out) and not np.isin(out["p"], (0, 1)).all():
        raise ValueError("trigger p must be 0 (falling) or 1 (rising)")
    return out


def _write_format(path: str, format: str | None) -> str:
    fmt = normalize_format(format) if format is not None else format_from_extension(path)
    if fmt is None:
        raise ValueError(f"cannot tell the format from the name {path!r}; pass format= "
                         f"(one of {', '.join(FORMATS)})")
    return "evt3" if fmt == "raw" else fmt


def _atomic_write(path: str, write) -> None:
    """Call ``write(f)`` on a binary file that replaces ``path`` once it is complete."""
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        write(f)


def _stream_base(fmt: str, events: EventArray, trig: np.ndarray) -> int:
    """Whole counter periods below the first time (see the module docstring)."""
    firsts = [int(events.t[0])] if len(events) else []
    if len(trig):
        firsts.append(int(trig["t"].min()))
    if not firsts:
        return 0
    return min(firsts) // _PERIOD[fmt] * _PERIOD[fmt]


def _check_dat_gaps(t: np.ndarray) -> None:
    wraps = np.diff(t >> 32)
    bad = (wraps > 1) | ((wraps == 1) & (np.diff(t) > WRAP_TOLERANCE))
    if bad.any():
        i = int(np.argmax(bad)) + 1
        raise ValueError(f"events {i - 1} and {i} are {int(t[i] - t[i - 1])} us apart across a "
                         "32-bit DAT time wrap; DAT cannot encode that gap (use raw or npz)")


def write_events(path, events: EventArray, format: str | None = None, triggers=None, *,
                 header: dict | None = None) -> str:
    """Write ``events`` (and ``triggers``, for formats that hold them) to
    ``path`` atomically; returns the format written.

    ``format``: from the extension when None (``.raw`` is EVT 3.0; pass
    ``format="evt2"``, ``"evt21"`` or ``"evt21_legacy"`` for the others).
    ``header``: extra ``key -> value`` lines for RAW / DAT headers (keys the
    writer owns, such as ``format``, are ignored) or the npz ``header_json``.
    Raises ValueError for data the format cannot hold (coordinates beyond
    2047 in EVT formats, trigger ids too large, triggers for DAT / CSV).
    """
    path = os.fspath(path)
    if not isinstance(events, EventArray):
        raise TypeError(f"events must be an EventArray, got {type(events).__name__}")
    fmt = _write_format(path, format)
    trig = _as_triggers(triggers)
    if len(trig) and fmt not in TRIGGER_FORMATS:
        raise ValueError(f"{fmt} cannot store external triggers ({len(trig)} given); "
                         f"use one of {', '.join(TRIGGER_FORMATS)}")
    if len(trig) and int(trig["id"].max()) > _MAX_TRIGGER_ID[fmt]:
        raise ValueError(f"{fmt} trigger ids go up to {_MAX_TRIGGER_ID[fmt]}, "
                         f"got {int(trig['id'].max())}")
    w, h = events.width, events.height
    if fmt in _MAX_SIDE and max(w, h) > _MAX_SIDE[fmt]:
        raise ValueError(f"{fmt} addresses at most {_MAX_SIDE[fmt]} pixels per side; "
                         f"the sensor is {w}x{h}")
    ev = (events.t, events.x, events.y, events.p)

    if fmt == "npz":
        _atomic_write(path, lambda f: write_npz(f, *ev, w, h, trig, header))
    elif fmt == "h5":
        with atomic_path(path) as tmp:
            write_h5(tmp, *ev, w, h)
    elif fmt == "csv":
        _atomic_write(path, lambda f: write_csv(f, *ev, w, h))
    else:
        base = _stream_base(fmt, events, trig)
        t = events.t - base
        extra = dict(header or {})
        extra.pop(TIME_BASE_KEY, None)
        if base:
            extra[TIME_BASE_KEY] = base
        if len(trig):
            trig = trig.copy()
            trig["t"] -= base
        if fmt == "dat":
            _check_dat_gaps(t)
            head = dat_header_bytes(w, h, extra) + bytes((0x0C, RECORD_BYTES))
            body = encode_dat(t, *ev[1:])
        elif fmt == "evt3":
            head, body = raw_header_bytes(fmt, w, h, extra), encode_evt3(t, *ev[1:], trig)
        elif fmt == "evt2":
            head, body = raw_header_bytes(fmt, w, h, extra), encode_evt2(t, *ev[1:], trig)
        else:
            head = raw_header_bytes(fmt, w, h, extra)
            body = encode_evt21(t, *ev[1:], trig, legacy=fmt == "evt21_legacy")
        data = np.ascontiguousarray(body.astype(body.dtype.newbyteorder("<"), copy=False))

        def write(f):
            f.write(head)
            f.write(data.reshape(-1).view(np.uint8))  # the buffer itself, no copy
        _atomic_write(path, write)
    return fmt

