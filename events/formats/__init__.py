"""Event file formats: Prophesee RAW (EVT 3.0, EVT 2.0, EVT 2.1 standard and
IMX636 legacy), Prophesee DAT, DSEC's HDF5 ``events.h5``, NumPy npz and CSV.

One module per encoding, each with the bit layout in its docstring:
:mod:`.evt3`, :mod:`.evt2` (2.0 and 2.1), :mod:`.dat`, :mod:`.hdf5`, :mod:`.npz`,
:mod:`.csvfile`; :mod:`.header` parses ``% key value`` headers, :mod:`.sensors`
knows the sensors those headers name, and
:mod:`.common` holds the error type, the anomaly counters and the shared
vectorised steps. The public entry points are in :mod:`events.io`.

Format names (``format=`` everywhere): ``evt3``, ``evt2``, ``evt21``,
``evt21_legacy``, ``dat``, ``h5``, ``npz``, ``csv``; ``raw`` means "a RAW file, the
header says which EVT". Aliases such as ``EVT3.0`` or ``evt2.1`` work.
"""

from __future__ import annotations

import os

from .common import TRIGGER_DTYPE, DecodeStats, EventFormatError
from .dat import DatDecoder
from .evt2 import Evt2Decoder, Evt21Decoder
from .evt3 import Evt3Decoder

__all__ = ["FORMATS", "RAW_FORMATS", "STREAM_FORMATS", "TRIGGER_FORMATS", "EXTENSIONS",
           "DESCRIPTIONS", "normalize_format", "format_from_extension", "make_decoder",
           "EventFormatError", "DecodeStats", "TRIGGER_DTYPE"]

RAW_FORMATS = ("evt3", "evt2", "evt21", "evt21_legacy")
STREAM_FORMATS = RAW_FORMATS + ("dat",)           # decoded chunk by chunk
FORMATS = STREAM_FORMATS + ("h5", "npz", "csv")   # every one is also writable
TRIGGER_FORMATS = RAW_FORMATS + ("npz",)          # can store external triggers
EXTENSIONS = {".raw": "raw", ".dat": "dat", ".h5": "h5", ".hdf5": "h5", ".npz": "npz",
              ".csv": "csv", ".txt": "csv"}
DESCRIPTIONS = {
    "evt3": "Prophesee RAW, EVT 3.0", "evt2": "Prophesee RAW, EVT 2.0",
    "evt21": "Prophesee RAW, EVT 2.1", "evt21_legacy": "Prophesee RAW, EVT 2.1 (IMX636 legacy)",
    "dat": "Prophesee DAT (CD events)", "h5": "DSEC events.h5, HDF5",
    "npz": "NumPy npz archive", "csv": "CSV text",
}

_ALIASES = {"evt3": "evt3", "evt30": "evt3", "evt2": "evt2", "evt20": "evt2", "evt21": "evt21",
            "evt21legacy": "evt21_legacy", "dat": "dat", "h5": "h5", "hdf5": "h5",
            "dsec": "h5", "npz": "npz", "csv": "csv",
            "txt": "csv", "raw": "raw"}


def normalize_format(name: str) -> str:
    """Canonical format name (or ``"raw"``); ValueError for an unknown name."""
    if not isinstance(name, str):
        raise TypeError(f"format must be a str, got {type(name).__name__}")
    key = "".join(c for c in name.lower() if c.isalnum())
    if key not in _ALIASES:
        raise ValueError(f"unknown event format {name!r}; known: {', '.join(FORMATS)} "
                         "(or 'raw' to follow the RAW header)")
    return _ALIASES[key]


def format_from_extension(path) -> str | None:
    """Format implied by a file name's extension, or None."""
    return EXTENSIONS.get(os.path.splitext(os.fspath(path))[1].lower())


def make_decoder(fmt: str):
    """A fresh stateful decoder for one of :data:`STREAM_FORMATS`."""
    return {"evt3": Evt3Decoder, "evt2": Evt2Decoder, "dat": DatDecoder,
            "evt21": lambda: Evt21Decoder(legacy=False),
            "evt21_legacy": lambda: Evt21Decoder(legacy=True)}[fmt]()
