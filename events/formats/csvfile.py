"""Events as text: one event per line, integer columns.

Written by :func:`write_csv`::

    # width=1280 height=720
    t,x,y,p
    1000,640,360,1

Read by :func:`read_csv`: lines starting with ``#`` or ``%`` are comments
(a comment holding ``width=W`` and ``height=H`` sets the resolution); blank
lines are skipped; the delimiter is ``,`` if the first data line has one,
else whitespace. A first line naming the columns (``t``/``ts``/``timestamp``,
``x``, ``y``, ``p``/``polarity``, any order, extra columns ignored) sets the
order; without one the order is ``t,x,y,p``. A ``columns`` argument (e.g.
``"x,y,p,t"``, the Metavision CSV order) wins over both. t is integer
microseconds; p > 0 is ON (so 0/1 and -1/+1 both work). A line that does not
parse raises :class:`EventFormatError` at its byte offset.
"""

from __future__ import annotations

import io
import re
import warnings

import numpy as np

from .common import DecodeStats, EventFormatError, empty_triggers
from .table import clean_table, resolve_resolution

__all__ = ["read_csv", "write_csv", "DEFAULT_COLUMNS"]

DEFAULT_COLUMNS = ("t", "x", "y", "p")
_NAMES = {"t": "t", "ts": "t", "timestamp": "t", "time": "t", "t_us": "t", "x": "x", "y": "y",
          "p": "p", "pol": "p", "polarity": "p"}
_WIDTH = re.compile(rb"\bwidth\s*[=:]?\s*(\d+)", re.IGNORECASE)
_HEIGHT = re.compile(rb"\bheight\s*[=:]?\s*(\d+)", re.IGNORECASE)


def _lines(buf: bytes):
    """(byte offset, line without end-of-line) of every line."""
    pos = 0
    for line in buf.splitlines(keepends=True):
        yield pos, line.rstrip(b"\r\n")
        pos += len(line)


def _is_comment(line: bytes) -> bool:
    s = line.lstrip()
    return not s or s[:1] in (b"#", b"%")


def _parse_columns(spec, path, offset) -> tuple[str, ...] | None:
    names = [n.strip().lower() for n in re.split(r"[,\s;]+", spec.strip()) if n.strip()]
    mapped = [_NAMES.get(n) for n in names]
    if not all(c in mapped for c in DEFAULT_COLUMNS):
        return None
    return tuple(m or f"_{i}" for i, m in enumerate(mapped))


def read_csv(f, path, resolution=None, columns=None):
    """Read a whole CSV from binary file ``f``. Returns
    ``(t, x, y, p, width, height, triggers, header, stats, resolution source)``."""
    stats = DecodeStats()
    buf = f.read()
    stats.bytes_read = len(buf)
    try:
        buf.decode("utf-8")
    except UnicodeDecodeError as e:
        raise EventFormatError(path, e.start, "CSV is not UTF-8 text") from None
    if b"\x00" in buf:
        raise EventFormatError(path, buf.index(b"\x00"), "CSV holds a NUL byte: not text")

    meta_w = meta_h = None
    order = None
    if columns is not None:
        order = _parse_columns(",".join(columns) if not isinstance(columns, str) else columns,
                               path, None)
        if order is None:
            raise ValueError(f"columns must name t, x, y and p, got {columns!r}")
    data_start = None   # offset of the first data line
    delimiter = None
    for off, line in _lines(buf):
        if _is_comment(line):
            w, h = _WIDTH.search(line), _HEIGHT.search(line)
            if w and h:
                meta_w, meta_h = int(w.group(1)), int(h.group(1))
            continue
        text = line.decode("utf-8")
        if re.search(r"[A-Za-z_]", text):  # a header row naming the columns
            named = _parse_columns(text, path, off)
            if named is None:
                raise EventFormatError(path, off, f"CSV header {text.strip()!r} does not name "
                                       "columns t, x, y and p")
            if columns is None:
                order = named
            delimiter = "," if "," in text else None
            data_start = off + len(line)
            break
        data_start = off
        delimiter = "," if "," in text else None
        break
    order = order or DEFAULT_COLUMNS
    meta = None
    if meta_w is not None:
        if not (0 < meta_w <= 1 << 16 and 0 < meta_h <= 1 << 16):
            raise EventFormatError(path, 0, f"CSV resolution {meta_w}x{meta_h} is out of range")
        meta = (meta_w, meta_h)

    body = buf[data_start:] if data_start is not None else b""
    table = _parse_body(body, data_start or 0, len(order), delimiter, path)
    col = {name: table[:, i] for i, name in enumerate(order) if not name.startswith("_")}
    x, y = col["x"], col["y"]
    width, height, source = resolve_resolution(x, y, resolution, meta,
                                               "'# width=W height=H' comment")
    if len(table) and _needs_offsets(col, width, height):
        offsets = [off for off, line in _lines(body) if not _is_comment(line)]
        offset_of = lambda i: (data_start or 0) + offsets[i]  # noqa: E731
    else:
        offset_of = lambda i: None  # noqa: E731 - never called: nothing to report
    t, x, y, p = clean_table(col["t"], x, y, col["p"], width, height, stats, offset_of)
    header = {"width": str(width), "height": str(height)} if meta else {}
    return t, x, y, p, width, height, empty_triggers(), header, stats, source


def _needs_offsets(col, width, height) -> bool:
    """Whether clean_table will report an anomaly (so row offsets are needed)."""
    x, y, t = col["x"], col["y"], col["t"]
    return bool(((x < 0) | (x >= width) | (y < 0) | (y >= height)).any()
                or (len(t) > 1 and (np.diff(t) < 0).any()))


def _parse_body(body: bytes, start: int, ncols: int, delimiter, path) -> np.ndarray:
    """All data lines as an int64 (n, ncols) table; the first bad line
    raises EventFormatError at its offset."""
    if not any(not _is_comment(line) for _, line in _lines(body)):
        return np.zeros((0, ncols), np.int64)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            table = np.loadtxt(io.StringIO(body.decode("utf-8")), delimiter=delimiter,
                               dtype=np.int64, comments=["#", "%"], ndmin=2)
        if table.shape[1] == ncols:
            return table
    except ValueError:
        pass
    # Slow path, only for a bad file: find the first line that fails.
    for off, line in _lines(body):
        if _is_comment(line):
            continue
        fields = line.decode("utf-8").split(delimiter)
        if len(fields) != ncols:
            raise EventFormatError(path, start + off, f"CSV line has {len(fields)} fields, "
                                   f"expected {ncols}")
        for v in fields:
            try:
                int(v)
            except ValueError:
                raise EventFormatError(path, start + off, f"CSV value {v.strip()!r} is not an "
                                       "integer (t in microseconds, x, y, p)") from None
            if not -(1 << 63) <= int(v) < 1 << 63:
                raise EventFormatError(path, start + off, f"CSV value {v.strip()!r} does not "
                                       "fit in 64 bits")
    raise EventFormatError(path, start, "CSV does not parse as an integer table")


def write_csv(f, t, x, y, p, width, height) -> None:
    """Write the CSV described in the module docstring to binary file ``f``."""
    f.write(f"# width={width} height={height}\nt,x,y,p\n".encode())
    table = np.column_stack([np.asarray(a, np.int64) for a in (t, x, y, p)])
    step = 1 << 18  # format in blocks: bounded memory, no per-row Python
    for i in range(0, len(table), step):
        block = table[i:i + step]
        text = "\n".join(",".join(map(str, row)) for row in block.tolist())
        f.write(text.encode() + b"\n")
