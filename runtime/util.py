"""Small helpers of the runtime package."""
from __future__ import annotations

import ctypes
import ctypes.util
import sys

from common.atomic import atomic_write_text

__all__ = ["Closing", "atomic_write_text", "pass_fail_summary", "fix_heap_growth"]

_M_MMAP_THRESHOLD = -3  # glibc's mallopt parameter
LARGE_BLOCK_BYTES = 64 * 1024


def fix_heap_growth() -> bool:
    """Make memory freed by a run of hours go back to the system (glibc only; True if set).

    glibc raises its mmap threshold each time a large block is freed, after which blocks
    of that size come from the heap; a live stream's event arrays of ever-changing size
    then fragment it, and the process grows by megabytes a minute while Python holds no
    more than before. A fixed threshold keeps such blocks mapped on their own."""
    if not sys.platform.startswith("linux"):
        return False
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name or "libc.so.6")
        return bool(libc.mallopt(_M_MMAP_THRESHOLD, LARGE_BLOCK_BYTES))
    except (OSError, AttributeError):  # another C library (musl) has no mallopt
        return False


class Closing:
    """A context manager that calls ``close()`` on exit (here a no-op; subclasses close
    what they opened)."""

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def pass_fail_summary(rows) -> str:
    """The last line of a conformance / replay table: rows have a boolean ``passed``."""
    passed = sum(bool(r.passed) for r in rows)
    return f"{passed}/{len(rows)} outputs within tolerance: {'PASS' if passed == len(rows) else 'FAIL'}"
