"""Event-camera data: event arrays, time slicing and LNES (numpy only, never torch)."""

from .array import EventArray, EventStats, concatenate
from .lnes import DEFAULT_DT_US, LNES_MODES, LnesConfig, lnes, lnes_sequence, signed_surface

__all__ = [
    "EventArray", "EventStats", "concatenate",
    "DEFAULT_DT_US", "LNES_MODES", "LnesConfig", "lnes", "lnes_sequence", "signed_surface",
]
