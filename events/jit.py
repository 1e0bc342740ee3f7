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

__all__ = ["njit", "enabled", "disabled", "prefetch"]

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
            _compile_prefetch()
            self._compiled = numba.njit(cache=True, nogil=True)(self.function)
        return self._compiled(*args)


def prefetch(array, index) -> None:
    """Ask the CPU to start loading ``array[index]`` (1-D), a hint with no effect on any
    result. A scatter into an image larger than the caches waits on one load per event;
    the CPU overlaps only the few that fit its reorder window, and a prefetch a few dozen
    events ahead overlaps many more. A no-op in Python; compiled loops get LLVM's prefetch."""


_PREFETCH_COMPILED = [False]


def _compile_prefetch() -> None:
    """Give :func:`prefetch` its numba implementation (once, before the first loop compiles)."""
    if _PREFETCH_COMPILED[0]:
        return
    from llvmlite import ir
    from numba import types
    from numba.core import cgutils
    from numba.extending import intrinsic, overload

    @intrinsic
    def _llvm_prefetch(typingctx, array, index):
        def codegen(context, builder, signature, args):
            data = context.make_array(signature.args[0])(context, builder, args[0]).data
            byte_ptr = ir.IntType(8).as_pointer()
            i32 = ir.IntType(32)
            fn = cgutils.get_or_insert_function(
                builder.module, ir.FunctionType(ir.VoidType(), [byte_ptr, i32, i32, i32]), "llvm.prefetch.p0i8")
            # read (0), keep in all cache levels (3), data cache (1)
            builder.call(fn, [builder.bitcast(builder.gep(data, [args[1]]), byte_ptr),
                              ir.Constant(i32, 0), ir.Constant(i32, 3), ir.Constant(i32, 1)])
            return context.get_dummy_value()
        return types.void(array, index), codegen

    @overload(prefetch)
    def _prefetch_overload(array, index):
        return lambda array, index: _llvm_prefetch(array, index)

    _PREFETCH_COMPILED[0] = True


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
