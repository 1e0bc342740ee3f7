"""DSEC's ``events.h5`` (HDF5): reader (chunked by event index) and writer.

Layout, as the DSEC dataset ships one file per camera (``events/left/events.h5``,
``events/right/events.h5``)::

    /events/x    (N,) uint16   px
    /events/y    (N,) uint16   px
    /events/p    (N,) uint8    polarity, 1 = ON
    /events/t    (N,) uint32   microseconds since t_offset, non-decreasing
    /ms_to_idx   (M,) uint64   ms_to_idx[k] = index of the first event with t >= 1000 k
    /t_offset    ()   int64    microseconds added to every t

The absolute time of event i is ``t[i] + t_offset``. The file names no sensor size:
the resolution is the caller's, else ``width`` / ``height`` attributes (on the file or
on ``/events``; this writer adds them), else DSEC's cameras' 640 x 480 (Prophesee
Gen3.1 VGA). DSEC compresses its files with HDF5 filters (Blosc, zstd) that h5py reads
once ``hdf5plugin`` is imported; it is imported here when installed.

h5py (and hdf5plugin) are imported only when such a file is opened: the rest of
``events`` needs numpy alone.
"""

from __future__ import annotations

import numpy as np

from .common import DecodeStats, EventFormatError

__all__ = ["H5Events", "write_h5", "H5_SIGNATURE", "DSEC_RESOLUTION", "EVENT_BYTES"]

H5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
DSEC_RESOLUTION = (640, 480)  # DSEC's event cameras: Prophesee Gen3.1 VGA
EVENT_BYTES = 9  # x, y (2 + 2), p (1), t (4): bytes per event as DSEC stores them
_COLUMNS = ("x", "y", "p", "t")


def _h5py():
    import h5py

    try:
        import hdf5plugin  # noqa: F401  registers the compression filters DSEC uses
    except ImportError:
        pass
    return h5py


def _describe(err: Exception) -> str:
    text = str(err).splitlines()[0] if str(err) else type(err).__name__
    if "filter" in text.lower() or "can't synchronously read" in text.lower():
        text += " (a compression filter h5py lacks? DSEC files need: pip install hdf5plugin)"
    return text


class H5Events:
    """One open DSEC-layout file: ``n`` events, ``t_offset`` (us), ``ms_to_idx`` length,
    ``meta`` (width, height) from attributes or None. :meth:`chunks` reads it in index
    ranges. ``f``: a path or a binary file object; ``path``: the name errors use."""

    def __init__(self, f, path):
        h5py = _h5py()
        self.path = path
        try:
            self.file = h5py.File(f, "r")
        except Exception as e:  # OSError for "not HDF5", and others for broken files
            raise EventFormatError(path, 0, f"not a readable HDF5 file ({_describe(e)})") \
                from None
        try:
            self._open()
        except BaseException:
            self.close()
            raise

    def _open(self) -> None:
        f, path = self.file, self.path
        if "CD" in f and "events" not in f:
            raise EventFormatError(path, None, "Prophesee's HDF5 event file (/CD/events, ECF "
                                   "codec) is not supported; convert it to RAW or DAT with "
                                   "Metavision, or export events/x, y, p, t (DSEC layout)")
        group = f.get("events")
        if group is None or not all(k in group for k in _COLUMNS):
            have = sorted(group.keys()) if group is not None else sorted(f.keys())
            raise EventFormatError(path, None, "HDF5 file without the DSEC layout: needs "
                                   f"datasets events/x, events/y, events/p, events/t (found "
                                   f"{', '.join(have) or 'nothing'} under "
                                   f"{'/events' if group is not None else '/'})")
        self.columns = {}
        for k in _COLUMNS:
            ds = group[k]
            if not hasattr(ds, "shape") or len(ds.shape) != 1 or ds.dtype.kind not in "iub":
                raise EventFormatError(path, None, f"events/{k} must be a 1-D integer dataset, "
                                       f"got {getattr(ds, 'dtype', type(ds).__name__)} "
                                       f"{getattr(ds, 'shape', '')}")
            self.columns[k] = ds
        lengths = {k: ds.shape[0] for k, ds in self.columns.items()}
        if len(set(lengths.values())) != 1:
            raise EventFormatError(path, None, "events/x, y, p, t differ in length: "
                                   + ", ".join(f"{k} {n}" for k, n in lengths.items()))
        self.n = lengths["t"]
        self.t_offset = 0
        if "t_offset" in f:
            value = np.asarray(f["t_offset"][()])
            if value.size != 1 or value.dtype.kind not in "iu":
                raise EventFormatError(path, None, f"t_offset must be one integer (us), got "
                                       f"{value.dtype} of shape {value.shape}")
            self.t_offset = int(value.reshape(-1)[0])
        self.ms_to_idx = 0
        if "ms_to_idx" in f:
            idx = np.asarray(f["ms_to_idx"][()])
            if idx.ndim != 1 or idx.dtype.kind not in "iu":
                raise EventFormatError(path, None, "ms_to_idx must be a 1-D integer array")
            if len(idx) and ((np.diff(idx.astype(np.int64)) < 0).any() or int(idx[-1]) > self.n):
                raise EventFormatError(path, None, "ms_to_idx must be non-decreasing event "
                                       f"indices up to {self.n} (the event count)")
            self.ms_to_idx = len(idx)
        self.meta = None
        for node in (f, group):
            if "width" in node.attrs and "height" in node.attrs:
                try:
                    w, h = int(node.attrs["width"]), int(node.attrs["height"])
                except (TypeError, ValueError):
                    raise EventFormatError(path, None, "width / height attributes must be "
                                           "integers") from None
                if not (0 < w <= 1 << 16 and 0 < h <= 1 << 16):
                    raise EventFormatError(path, None, f"width / height attributes {w}x{h} "
                                           "are outside 1..65536")
                self.meta = (w, h, "/" if node is f else "/events")
                break

    def header(self) -> dict:
        """What ``events info`` lists as the header."""
        return {"layout": "DSEC events.h5", "t_offset": str(self.t_offset),
                "ms_to_idx": f"{self.ms_to_idx} entries"}

    def chunks(self, step: int, stats: DecodeStats):
        """Yield ``(t int64 absolute us, x, y, p)`` for consecutive ranges of ``step``
        events. Read errors (a corrupt chunk, a filter h5py lacks) raise
        EventFormatError naming the dataset and the event index."""
        for start in range(0, self.n, step):
            stop = min(self.n, start + step)
            cols = {}
            for k, ds in self.columns.items():
                try:
                    cols[k] = ds[start:stop]
                except Exception as e:
                    raise EventFormatError(self.path, None, f"events/{k}[{start}:{stop}]: "
                                           f"cannot be read ({_describe(e)})") from None
            stats.words += stop - start
            stats.bytes_read += sum(a.nbytes for a in cols.values())
            t = cols["t"].astype(np.int64) + self.t_offset
            yield t, cols["x"], cols["y"], cols["p"]

    def close(self) -> None:
        file = getattr(self, "file", None)
        if file is not None:
            file.close()


def write_h5(f, t, x, y, p, width: int, height: int) -> None:
    """Write time-sorted events to binary file ``f`` in the DSEC layout (uncompressed,
    so that any h5py reads it), with ``width`` / ``height`` attributes. ``t_offset`` is
    the first time (us), so that t fits DSEC's uint32 for recordings up to 71 min;
    longer ones get int64 t."""
    h5py = _h5py()
    t = np.asarray(t, np.int64)
    t0 = int(t[0]) if len(t) else 0
    rel = t - t0
    t_dtype = np.uint32 if not len(rel) or int(rel[-1]) < 1 << 32 else np.int64
    n_ms = int(rel[-1]) // 1000 + 1 if len(rel) else 0
    ms_to_idx = np.searchsorted(rel, 1000 * np.arange(n_ms, dtype=np.int64), side="left")
    with h5py.File(f, "w") as h:
        h.attrs["width"], h.attrs["height"] = int(width), int(height)
        g = h.create_group("events")
        g.create_dataset("x", data=np.asarray(x, np.uint16))
        g.create_dataset("y", data=np.asarray(y, np.uint16))
        g.create_dataset("p", data=np.asarray(p, np.uint8))
        g.create_dataset("t", data=rel.astype(t_dtype))
        h.create_dataset("ms_to_idx", data=ms_to_idx.astype(np.uint64))
        h.create_dataset("t_offset", data=np.int64(t0))
