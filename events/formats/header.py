"""The ASCII header of Prophesee RAW and DAT files.

Layout: zero or more lines ``% key value\\n`` at the very start of the file
(``\\r\\n`` tolerated), ended by a line ``% end`` (newer RAW files) or by the
first byte that is not ``%`` (older RAW files, DAT files). Examples::

    % evt 3.0
    % format EVT3;height=720;width=1280        <- name;option=value;...
    % geometry 1280x720                         <- older files
    % end

    % Data file containing CD events           <- DAT
    % Version 2
    % Width 640
    % Height 480

Keys are kept as written; lookups ignore case. A header line that is not
printable text, or a header that never ends within :data:`HEADER_LIMIT`
bytes, raises :class:`EventFormatError` at that line's offset.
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


def read_header(f, path) -> Header:
    """Parse the header at the start of binary file ``f`` and leave ``f``
    positioned at the first data byte. A file that does not start with ``%``
    has an empty header (``end == 0``)."""
    f.seek(0)
    buf = bytearray(read_full(f, _BLOCK))
    eof = len(buf) < _BLOCK
    entries, pos, ended = [], 0, False
    while pos < len(buf) and buf[pos] == 0x25:  # '%'
        nl = buf.find(b"\n", pos)
        while nl < 0 and not eof:  # the line continues past what was read
            if len(buf) >= HEADER_LIMIT:
                raise EventFormatError(path, pos, f"header runs past {HEADER_LIMIT} bytes "
                                       "without ending (no data found)")
            more = read_full(f, _BLOCK)
            eof = len(more) < _BLOCK
            buf += more
            nl = buf.find(b"\n", pos)
        if nl < 0:
            nl = len(buf)  # a file that is all header: last line without newline
        line = bytes(buf[pos:nl]).rstrip(b"\r")
        try:
            text = line.decode("utf-8")
        except UnicodeDecodeError:
            raise EventFormatError(path, pos, "header line is not text (bad UTF-8); "
                                   "garbage header or data where a header was expected") from None
        if _CONTROL.search(text):
            raise EventFormatError(path, pos, "header line holds control characters; "
                                   "garbage header or data where a header was expected")
        body = text[1:].strip()
        nxt = nl + 1
        if body.lower() == "end":
            pos, ended = nxt, True
            break
        key, _, value = body.partition(" ")
        entries.append((key, value.strip(), pos))
        pos = nxt
        if pos >= len(buf) and not eof:
            more = read_full(f, _BLOCK)
            eof = len(more) < _BLOCK
            buf += more
        if pos > HEADER_LIMIT:
            raise EventFormatError(path, pos, f"header longer than {HEADER_LIMIT} bytes")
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
    """(width, height) from a header, or None when it names neither.

    Looked up in order: ``width=`` / ``height=`` options of ``% format``,
    ``% geometry WxH``, ``% width`` / ``% height`` lines (DAT spells them
    ``Width`` / ``Height``). A value that is not a positive integer raises.
    """
    if options and "width" in options and "height" in options:
        off = header.find("format")[1]
        return (_parse_side(options["width"], "width", path, off),
                _parse_side(options["height"], "height", path, off))
    geometry = header.find("geometry")
    if geometry is not None:
        value, off = geometry
        w, sep, h = value.lower().partition("x")
        if not sep:
            raise EventFormatError(path, off, f"header geometry {value!r} is not WxH")
        return _parse_side(w, "width", path, off), _parse_side(h, "height", path, off)
    w, h = header.find("width"), header.find("height")
    if w is not None and h is not None:
        return _parse_side(w[0], "width", path, w[1]), _parse_side(h[0], "height", path, h[1])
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
