"""NumPy ``.npz`` event archives.

Written by :func:`write_npz` (uncompressed, no pickles)::

    t int64 (us)   x uint16   y uint16   p int8 (1 = ON)
    width, height                 0-d int64
    trigger_t, trigger_id, trigger_p   external triggers (may be empty)
    header_json                   0-d str: the header dict as JSON

Read by :func:`read_npz`, which also accepts archives from elsewhere: the
columns may be called ``t``/``ts``/``timestamp``/``timestamps``/``t_us``,
``x``, ``y``, ``p``/``polarity``/``pol``, or be the fields of one structured
array member; ``p`` may be bool, 0/1 or -1/+1 (> 0 is ON); the resolution
may be ``width`` + ``height`` or a 2-element ``resolution``/``sensor_size``.
Times must be integers (microseconds). Pickled members are refused.
"""

from __future__ import annotations

import io
import json

import numpy as np

from .common import DecodeStats, EventFormatError, empty_triggers, make_triggers
from .table import clean_table, resolve_resolution

__all__ = ["read_npz", "write_npz"]

_ALIASES = {"t": ("t", "ts", "timestamp", "timestamps", "t_us"), "x": ("x",), "y": ("y",),
            "p": ("p", "polarity", "pol")}


def _pick(names, path) -> dict | None:
    """Map t/x/y/p to the first alias present in ``names``."""
    found = {}
    for col, aliases in _ALIASES.items():
        hit = next((a for a in aliases if a in names), None)
        if hit is None:
            return None
        found[col] = hit
    return found


def _columns(members: dict, path) -> dict:
    names = _pick(members, path)
    if names is not None:
        return {c: members[k] for c, k in names.items()}
    for key, a in members.items():  # one structured array holding the columns
        if a.dtype.names:
            names = _pick(a.dtype.names, path)
            if names is not None:
                return {c: np.asarray(a[k]).reshape(-1) for c, k in names.items()}
    raise EventFormatError(path, None, "npz holds no event columns: needs t, x, y and p "
                           f"(or aliases) as members or fields; found {sorted(members)}")


def _check(cols: dict, path) -> None:
    n = None
    for c, a in cols.items():
        if a.ndim != 1:
            raise EventFormatError(path, None, f"npz column {c!r} must be 1-D, has shape {a.shape}")
        ok = np.issubdtype(a.dtype, np.integer) or (c == "p" and a.dtype == np.bool_)
        if not ok:
            unit = " (integer microseconds)" if c == "t" else ""
            raise EventFormatError(path, None, f"npz column {c!r} must be integers{unit}, "
                                   f"has dtype {a.dtype}")
        if n is not None and len(a) != n:
            raise EventFormatError(path, None, f"npz column {c!r} has {len(a)} values, "
                                   f"'t' has {n}")
        n = len(a) if n is None else n


def _int_member(members, key, path) -> int:
    a = members[key]
    if a.size != 1 or not np.issubdtype(a.dtype, np.integer):
        raise EventFormatError(path, None, f"npz member {key!r} must be one integer")
    v = int(a.reshape(-1)[0])
    if not 0 < v <= 1 << 16:
        raise EventFormatError(path, None, f"npz member {key!r} = {v} is outside 1..65536")
    return v


def _meta_resolution(members, path):
    if "width" in members and "height" in members:
        return _int_member(members, "width", path), _int_member(members, "height", path)
    for key in ("resolution", "sensor_size"):
        if key in members:
            a = members[key]
            if a.shape != (2,) or not np.issubdtype(a.dtype, np.integer):
                raise EventFormatError(path, None, f"npz member {key!r} must be [width, height]")
            w, h = (int(v) for v in a)
            if not (0 < w <= 1 << 16 and 0 < h <= 1 << 16):
                raise EventFormatError(path, None, f"npz member {key!r} = {[w, h]} is out of range")
            return w, h
    return None


def _triggers(members, path) -> np.ndarray:
    keys = ("trigger_t", "trigger_id", "trigger_p")
    if not all(k in members for k in keys):
        return empty_triggers()
    t, i, p = (members[k] for k in keys)
    if not all(a.ndim == 1 and len(a) == len(t) and np.issubdtype(a.dtype, np.integer)
               for a in (t, i, p)):
        raise EventFormatError(path, None, "npz trigger_t/trigger_id/trigger_p must be "
                               "equal-length 1-D integer arrays")
    if len(i) and (i.min() < 0 or i.max() > 255):
        raise EventFormatError(path, None, "npz trigger_id must be in 0..255")
    return make_triggers(t, i, (p > 0).astype(np.int8))


def read_npz(f, path, resolution=None):
    """Read a whole archive from binary file ``f``. Returns
    ``(t, x, y, p, width, height, triggers, header, stats, resolution source)``."""
    stats = DecodeStats()
    data = f.read()
    stats.bytes_read = len(data)
    try:
        loaded = np.load(io.BytesIO(data), allow_pickle=False)
        if not isinstance(loaded, np.lib.npyio.NpzFile):
            raise EventFormatError(path, 0, "a single .npy array, not an .npz archive")
        with loaded as z:
            members = {k: z[k] for k in z.files}
    except EventFormatError:
        raise
    except Exception as e:  # zipfile, zlib, npy-header and pickle errors all mean "not an npz"
        raise EventFormatError(path, 0, f"not a readable npz archive ({type(e).__name__}: {e})") \
            from None
    cols = _columns(members, path)
    _check(cols, path)
    header = {}
    if "header_json" in members:
        try:
            header = json.loads(str(members["header_json"].reshape(-1)[0]))
            assert isinstance(header, dict)
        except Exception:
            raise EventFormatError(path, None, "npz member 'header_json' is not a JSON object") \
                from None
    x = cols["x"].astype(np.int64)
    y = cols["y"].astype(np.int64)
    width, height, source = resolve_resolution(x, y, resolution, _meta_resolution(members, path),
                                               "npz members width / height")
    t, x, y, p = clean_table(cols["t"], x, y, cols["p"].astype(np.int64), width, height, stats,
                             lambda i: None)
    triggers = _triggers(members, path)
    stats.triggers = len(triggers)
    return t, x, y, p, width, height, triggers, header, stats, source


def write_npz(f, t, x, y, p, width, height, triggers, header) -> None:
    """Write the archive described in the module docstring to file ``f``."""
    np.savez(f, t=np.asarray(t, np.int64), x=np.asarray(x, np.uint16),
             y=np.asarray(y, np.uint16), p=np.asarray(p, np.int8),
             width=np.int64(width), height=np.int64(height),
             trigger_t=triggers["t"].astype(np.int64), trigger_id=triggers["id"].astype(np.uint8),
             trigger_p=triggers["p"].astype(np.int8),
             header_json=np.array(json.dumps(header or {}, default=str)))
