"""Event-camera data: event arrays, time slicing, LNES and event files
(NumPy, with numba-compiled loops where they pay, :mod:`events.jit`; never torch)."""

from .array import EventArray, EventStats, concatenate
from .formats import FORMATS
from .formats.common import TRIGGER_DTYPE, DecodeStats, EventFormatError
from .io import EventReader, Recording, decode_bytes, read_events, read_recording, write_events
from .lnes import DEFAULT_DT_US, LNES_MODES, LnesConfig, lnes, lnes_sequence, signed_surface

__all__ = [
    "EventArray", "EventStats", "concatenate",
    "DEFAULT_DT_US", "LNES_MODES", "LnesConfig", "lnes", "lnes_sequence", "signed_surface",
    "read_events", "read_recording", "write_events", "decode_bytes", "EventReader", "Recording",
    "EventFormatError", "DecodeStats", "TRIGGER_DTYPE", "FORMATS",
]
