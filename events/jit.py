"""Compiled loops for the steps that NumPy cannot make fast: a stateful word-by-word
decode and a scatter into an image are one pass in a loop but a dozen passes in NumPy.

numba compiles each loop on first use and caches the machine code on disk, so only the
first process on a machine pays the compile (about a second per loop). Every compiled loop
has a NumPy twin, the reference it is tested against, used when numba is missing or when
``EGOEV_NO_JIT=1`` is set (to compare the two, or on a platform without numba wheels).
"""

from __future__ import annotations

import contextlib
import importlib.util
import os

__all__ = ["njit", "enabled", "disabled"]

_DISABLED = [False]  # set by disabled()
_HAVE_NUMBA = importlib.util.find_spec("numba") is not None


class _Compiled:
    """`function` compiled by numba (nopython, no GIL, cached on disk) at its first call:
    importing numba costs most of a second, which a command that never decodes EVT 3.0
    nor builds an LNES should not pay."""

    def __init__(self, function):
        self.function, self._compiled = function, None

    def __call__(self, *args):
        if self._compiled is None:
            import numba
            self._compiled = numba.njit(cache=True, nogil=True)(self.function)
        return self._compiled(*args)


def njit(function):
    """The compiled version of ``function``, or None without numba."""
    return _Compiled(function) if _HAVE_NUMBA else None


def enabled() -> bool:
    """Whether the compiled loops run: numba installed, ``EGOEV_NO_JIT`` not 1 and not
    inside :func:`disabled`."""
    return _HAVE_NUMBA and not _DISABLED[0] and os.environ.get("EGOEV_NO_JIT", "") != "1"


@contextlib.contextmanager
def disabled():
    """Run the NumPy paths inside the block (a benchmark's reference, a test's twin)."""
    before, _DISABLED[0] = _DISABLED[0], True
    try:
        yield
    finally:
        _DISABLED[0] = before
