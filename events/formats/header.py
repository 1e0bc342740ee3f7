"""The ASCII header of Prophesee RAW and DAT files.

Layout: zero or more lines ``% key value\\n`` at the very start of the file
(``\\r\\n`` tolerated), ended by a line ``% end`` (newer RAW files) or by the
first line that is not one (older RAW files, DAT files: the data may begin with
the byte ``%``; see :func:`read_header` for what makes a line). Examples::

    % evt 3.0
    % format EVT3;height=720;width=1280        <- name;option=value;...
    % geometry 1280x720                         <- older files
    % end

    % Data file containing CD events           <- DAT
    % Version 2
    % Width 640
    % Height 480

Keys are kept as written; lookups ignore case. A first line that starts with
``%`` but is not a header line (unless the caller named the encoding), or a
header that never ends within :data:`HEADER_LIMIT` bytes, raises
:class:`EventFormatError` at that line's offset.
"""

from __future__ import annotations

import dataclasses
import datetime
import re

from .common import EventFormatError

__all__ = ["HEADER_LIMIT", "Header", "read_full", "read_header", "raw_format", "raw_header_bytes",
           "dat_header_bytes", "header_resolution"]

HEADER_LIMIT = 1 << 20  # bytes; real headers are well under 1 KiB
_BLOCK = 1 << 16
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")


@dataclasses.dataclass
class Header:
    """Parsed header: ``entries`` (key, value, byte offset of the line) in
    file order, ``end`` the offset of the first data byte, ``ended`` whether
    a ``% end`` line closed it."""

    entries: list
    end: int
    ended: bool = False

    def as_dict(self) -> dict:
        """key -> value; a repeated key keeps its last value."""
        return {k: v for k, v, _ in self.entries}

    def find(self, key: str):
        """(value, line offset) of the last line whose key matches ``key``
        ignoring case, or None."""
        key = key.lower()
        for k, v, off in reversed(self.entries):
            if k.lower() == key:
                return v, off
        return None


def read_full(f, n: int) -> bytes:
    """Up to ``n`` bytes from ``f``, fewer only at the end of the file (a
    pipe or socket-like object may return short reads)."""
    parts, got = [], 0
    while got < n:
        part = f.read(n - got)
        if not part:
            break
        parts.append(part)
        got += len(part)
    return b"".join(parts)


#: Keys that real RAW / DAT headers carry (lower case). A header that an explicit
#: ``format=`` makes optional must name one of them or close with ``% end``.
KNOWN_KEYS = frozenset({
    "date", "evt", "format", "geometry", "width", "height", "version", "data", "plugin_name",
    "system_id", "serial_number", "integrator_name", "camera_integrator_name",
    "plugin_integrator_name", "firmware_version", "sensor_generation", "generation",
    "sensor_name", "egoev_time_base_us"})
_LINE_START = re.compile(rb"% [A-Za-z0-9_]")
_LINE_STOP = re.compile(rb"[\x00-\x08\x0a-\x1f\x7f]")  # control bytes, newline included


class _NotALine(Exception):
    """The bytes at a line start do not read as ``% key value``; ``reason`` says why."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


def _grow(f, buf: bytearray) -> bool:
    """Append the next block of ``f`` to ``buf``; False at the end of the file."""
    more = read_full(f, _BLOCK)
    buf += more
    return len(more) == _BLOCK


def _line_at(f, buf: bytearray, pos: int, eof: bool, path):
    """(text, start of the next line, eof) of the header line at ``pos``.

    A header line is ``%``, a space, a key starting with a letter, digit or underscore,
    then printable UTF-8 up to ``\\n`` (``\\r\\n`` tolerated) or the end of the file.
    Raises :class:`_NotALine` when the bytes there are not one: the first line of
    headerless binary data, or data after a header with no ``% end``. Why so strict:
    "starts with %" alone is true of one data word in 256, whereas binary data passes
    for a line only when its first bytes spell ``% ``, a key character and valid text up
    to a newline byte. Data that begins with a TIME_HIGH word, as recordings do, never
    does: that word's top byte (0x8X) is not ASCII.
    """
    while len(buf) - pos < 3 and not eof:
        eof = not _grow(f, buf)
    if not _LINE_START.match(bytes(buf[pos:pos + 3])):
        raise _NotALine("not a '% key value' header line")
    scan = pos + 3
    while True:
        stop = _LINE_STOP.search(buf, scan)
        if stop is not None or eof:
            break
        if len(buf) >= HEADER_LIMIT:
            raise EventFormatError(path, pos, f"header runs past {HEADER_LIMIT} bytes "
                                   "without ending (no data found)")
        scan = len(buf)
        eof = not _grow(f, buf)
    if stop is None:
        nl = nxt = len(buf)  # a file that is all header: last line without newline
    else:
        nl = stop.start()
        if buf[nl] == 0x0D and nl + 1 < len(buf) and buf[nl + 1] == 0x0A:
            nxt = nl + 2
        elif buf[nl] == 0x0A:
            nxt = nl + 1
        else:
            raise _NotALine("header line holds control characters")
    try:
        text = bytes(buf[pos:nl]).decode("utf-8")
    except UnicodeDecodeError:
        raise _NotALine("header line is not text (bad UTF-8)") from None
    return text, nxt, eof


def read_header(f, path, optional: bool = False) -> Header:
    """Parse the header at the start of binary file ``f`` and leave ``f``
    positioned at the first data byte.

    The header is the run of ``% key value`` lines at the start (see
    :func:`_line_at`); it ends at ``% end`` or at the first line that is not one
    (older files have no ``% end``, and their data may begin with the byte ``%``).
    A file whose first line is not a header line raises, unless ``optional``
    (the caller named the encoding, so a headerless stream is expected): then that
    file has an empty header (``end == 0``), and so has one whose "header" neither
    names a key real headers carry (:data:`KNOWN_KEYS`) nor ends with ``% end``.
    """
    f.seek(0)
    buf = bytearray(read_full(f, _BLOCK))
    eof = len(buf) < _BLOCK
    entries, pos, ended = [], 0, False
    while True:
        if pos >= len(buf) and not eof:
            eof = not _grow(f, buf)
        if pos >= len(buf) or buf[pos] != 0x25:  # '%'
            break
        try:
            text, nxt, eof = _line_at(f, buf, pos, eof, path)
        except _NotALine as bad:
            if pos == 0 and not optional:
                raise EventFormatError(path, pos, f"{bad.reason}; garbage header, or data "
                                       "where a header was expected (a headerless stream "
                                       "needs format=)") from None
            break
        body = text[1:].strip()
        if body.lower() == "end":
            pos, ended = nxt, True
            break
        key, _, value = body.partition(" ")
        entries.append((key, value.strip(), pos))
        pos = nxt
        if pos > HEADER_LIMIT:
            raise EventFormatError(path, pos, f"header longer than {HEADER_LIMIT} bytes")
    if optional and not ended and not any(k.lower() in KNOWN_KEYS for k, _, _ in entries):
        entries, pos = [], 0
    pos = min(pos, len(buf))
    f.seek(pos)
    return Header(entries, pos, ended)


_RAW_NAMES = {"EVT3": "evt3", "EVT2": "evt2", "EVT21": "evt21"}
_EVT_VERSIONS = {"3.0": "evt3", "3": "evt3", "2.0": "evt2", "2": "evt2", "2.1": "evt21"}


def _parse_side(text: str, what: str, path, offset: int) -> int:
    try:
        value = int(text.strip())
    except ValueError:
        raise EventFormatError(path, offset, f"header {what} {text!r} is not an integer") from None
    if not 0 < value <= 1 << 16:
        raise EventFormatError(path, offset, f"header {what} {value} is outside 1..65536")
    return value


def raw_format(header: Header, path):
    """(format, options, line offset) named by a RAW header, or None.

    ``% format NAME;k=v;...`` wins over the older ``% evt X.Y``. EVT21 with
    ``endianness=legacy`` (the IMX636's layout) is ``"evt21_legacy"``.
    An unknown name raises :class:`EventFormatError` at its line.
    """
    found = header.find("format")
    if found is not None:
        value, off = found
        name, *opts = [s.strip() for s in value.split(";")]
        options = {}
        for o in opts:
            k, _, v = o.partition("=")
            options[k.strip().lower()] = v.strip()
        fmt = _RAW_NAMES.get(name.upper())
        if fmt is None:
            raise EventFormatError(path, off, f"unknown RAW format {name!r} "
                                   f"(known: {', '.join(_RAW_NAMES)})")
        if fmt == "evt21" and options.get("endianness", "").lower() == "legacy":
            fmt = "evt21_legacy"
        return fmt, options, off
    found = header.find("evt")
    if found is not None:
        value, off = found
        fmt = _EVT_VERSIONS.get(value.strip())
        if fmt is None:
            raise EventFormatError(path, off, f"unknown RAW format 'evt {value}' "
                                   "(known: evt 3.0, 2.0, 2.1)")
        return fmt, {}, off
    return None


def header_resolution(header: Header, path, options: dict | None = None):
    """``((width, height), line)`` from a header, or None when it names neither;
    ``line`` says which header line gave it (for ``events info``).

    Looked up in order: ``width=`` / ``height=`` options of ``% format``,
    ``% geometry WxH``, ``% width`` / ``% height`` lines (DAT spells them
    ``Width`` / ``Height``). A value that is not a positive integer raises.
    """
    if options and "width" in options and "height" in options:
        off = header.find("format")[1]
        return ((_parse_side(options["width"], "width", path, off),
                 _parse_side(options["height"], "height", path, off)),
                "% format ...;width=;height=")
    geometry = header.find("geometry")
    if geometry is not None:
        value, off = geometry
        w, sep, h = value.lower().partition("x")
        if not sep:
            raise EventFormatError(path, off, f"header geometry {value!r} is not WxH")
        return (_parse_side(w, "width", path, off), _parse_side(h, "height", path, off)), \
            f"% geometry {value}"
    w, h = header.find("width"), header.find("height")
    if w is not None and h is not None:
        return ((_parse_side(w[0], "width", path, w[1]), _parse_side(h[0], "height", path, h[1])),
                "% Width / % Height")
    return None


def _date(extra: dict | None) -> str:
    """The caller's ``date`` entry (any case), else now: a caller that needs
    byte-identical files (fixtures, datasets) pins it."""
    for k, v in (extra or {}).items():
        if str(k).lower() == "date":
            v = str(v)
            if "\n" in v or "\r" in v or _CONTROL.search(v):
                raise ValueError(f"header date {v!r} cannot be written as one line")
            return v
    return datetime.datetime.now().strftime("%Y-%m-%d %H:%M:%S")


def _extra_lines(extra: dict | None, reserved: set) -> list[str]:
    lines = []
    for k, v in (extra or {}).items():
        k, v = str(k), str(v)
        if k.lower() in reserved:
            continue  # the writer owns these: they must match the data
        if not k or " " in k or "\n" in k + v or "\r" in k + v or _CONTROL.search(k + v):
            raise ValueError(f"header entry {k!r}: {v!r} cannot be written as one "
                             "'% key value' line")
        lines.append(f"% {k} {v}")
    return lines


_RAW_TAGS = {"evt3": ("3.0", "EVT3"), "evt2": ("2.0", "EVT2"), "evt21": ("2.1", "EVT21"),
             "evt21_legacy": ("2.1", "EVT21")}


def raw_header_bytes(fmt: str, width: int, height: int, extra: dict | None = None) -> bytes:
    """A RAW header for ``fmt`` ending with ``% end``; ``extra`` entries are
    written too, except keys the writer owns (format, evt, geometry, end);
    ``date`` defaults to now."""
    version, name = _RAW_TAGS[fmt]
    options = f"{name};height={height};width={width}"
    if fmt == "evt21_legacy":
        options += ";endianness=legacy"
    lines = [f"% date {_date(extra)}", f"% evt {version}", f"% format {options}",
             f"% geometry {width}x{height}"]
    lines += _extra_lines(extra, {"date", "evt", "format", "geometry", "end"})
    lines.append("% end")
    return ("\n".join(lines) + "\n").encode("utf-8")


def dat_header_bytes(width: int, height: int, extra: dict | None = None) -> bytes:
    """A DAT (version 2, CD events) header; the type/size bytes follow it.
    ``Date`` defaults to now."""
    lines = ["% Data file containing CD events", f"% Date {_date(extra)}", "% Version 2",
             f"% Width {width}", f"% Height {height}"]
    lines += _extra_lines(extra, {"data", "date", "version", "width", "height", "end"})
    return ("\n".join(lines) + "\n").encode("utf-8")
