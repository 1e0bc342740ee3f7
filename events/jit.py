"""Compiled loops for the steps that NumPy cannot make fast: a stateful word-by-word
decode and a scatter into an image are one pass in a loop but a dozen passes in NumPy.

numba compiles each loop on first use and caches the machine code on disk, so only the
first process on a machine pays the compile (about a second per loop). Every compiled loop
has a NumPy twin, the reference it is tested against, used when numba is missing or when
``EGOEV_NO_JIT=1`` is set (to compare the two, or on a platform without numba wheels).
"""

from __future__ import annotations

import contextlib
import os

try:
    import numba
except ImportError:  # no wheel for this platform: the NumPy paths run
    numba = None

__all__ = ["njit", "enabled", "disabled"]

_DISABLED = [False]  # set by disabled()


def njit(function):
    """The compiled version of ``function`` (numba nopython, no GIL, cached on disk), or
    None without numba."""
    if numba is None:
        return None
    return numba.njit(cache=True, nogil=True)(function)


def enabled() -> bool:
    """Whether the compiled loops run: numba importable, ``EGOEV_NO_JIT`` not 1 and not
    inside :func:`disabled`."""
    return numba is not None and not _DISABLED[0] and os.environ.get("EGOEV_NO_JIT", "") != "1"


@contextlib.contextmanager
def disabled():
    """Run the NumPy paths inside the block (a benchmark's reference, a test's twin)."""
    before, _DISABLED[0] = _DISABLED[0], True
    try:
        yield
    finally:
        _DISABLED[0] = before
