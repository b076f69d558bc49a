"""The one place that holds the numba JIT options of every kernel in :mod:`physics`.

``fastmath`` stays off: the kernels must give the same trajectory bit for bit for the same seed
on one machine, and must agree with their NumPy references to round-off. The one exception is
floating-point contraction (``fastmath={"contract"}``, fused multiply-adds, one rounding instead
of two), which keeps both properties; the wave-sum kernel
:func:`physics.waves.grid_kernels.grid_sum_factors` uses it. ``cache=True`` keeps
compiled kernels on disk (``__pycache__``) so a second process starts fast.

A cache file that cannot be read (truncated by a full disk or a killed process) is treated as
a cache miss: the kernel is compiled again and the entry rewritten, with a warning naming the
file (:func:`_recover_unreadable_cache`; numba itself would raise ``UnpicklingError`` at every
later start).

Set the environment variable ``SHIPSIM_DISABLE_JIT=1`` (or numba's own ``NUMBA_DISABLE_JIT=1``)
to run the kernels as plain Python for debugging.
"""

from __future__ import annotations

import os
import pickle
import warnings

import numba
from numba.core import caching

__all__ = ["njit", "njit_parallel", "JIT_OPTIONS", "prange"]

JIT_OPTIONS = {"cache": True, "fastmath": False, "nogil": True, "error_model": "numpy"}
"""Options passed to :func:`numba.njit` for serial kernels."""

_DISABLED = os.environ.get("SHIPSIM_DISABLE_JIT", "0") == "1"

prange = numba.prange

_UNREADABLE = (pickle.UnpicklingError, EOFError, ValueError, TypeError, AttributeError,
               ImportError, IndexError, KeyError)
"""What unpickling a truncated or garbled numba cache file raises."""


def _recover_unreadable_cache() -> None:
    """Make numba's on-disk cache treat an unreadable index or data file as a miss."""
    cls = caching.IndexDataCacheFile
    if getattr(cls, "_shipsim_recovering", False):
        return
    load_index, load_data = cls._load_index, cls._load_data

    def _load_index(self):
        try:
            return load_index(self)
        except _UNREADABLE as exc:
            warnings.warn(f"numba cache index {self._index_path} is unreadable "
                          f"({type(exc).__name__}); compiling again and rewriting it",
                          RuntimeWarning, stacklevel=2)
            return {}

    def _load_data(self, name):
        try:
            return load_data(self, name)
        except _UNREADABLE as exc:
            # numba's load() takes OSError as "the data file is gone": a cache miss
            raise OSError(f"unreadable numba cache file {self._data_path(name)}") from exc

    cls._load_index, cls._load_data = _load_index, _load_data
    cls._shipsim_recovering = True


_recover_unreadable_cache()


def njit(func=None, **overrides):
    """Compile ``func`` with the project's JIT options (usable bare or with overrides)."""
    opts = {**JIT_OPTIONS, **overrides}

    def wrap(f):
        return f if _DISABLED else numba.njit(**opts)(f)

    return wrap if func is None else wrap(func)


def njit_parallel(func=None, **overrides):
    """Compile a batch kernel whose outer loop is a ``prange`` over ships."""
    return njit(func, parallel=True, **overrides)


def is_cached(kernel) -> bool:
    """Whether ``kernel`` (a numba dispatcher) has a usable compiled entry in its disk cache.

    True also when it is already compiled in this process or when the JIT is disabled; False
    when its cache index is missing or belongs to an older source of the kernel (numba then
    compiles it at its first call).
    """
    if _DISABLED or not hasattr(kernel, "_cache"):
        return True
    if kernel.signatures:
        return True
    try:
        return bool(kernel._cache._cache_file._load_index())
    except (OSError, AttributeError):
        return False


_ANNOUNCED: set[str] = set()


def announce_compile(kernels, what: str, seconds: float) -> bool:
    """Tell the user on stderr, once per process, that ``what`` is about to be compiled.

    ``kernels`` are the dispatchers whose first call compiles the rest; if any lacks a cache
    entry (:func:`is_cached`), one line says what is compiled, roughly how long it takes
    (``seconds``, measured on the project's 2-core machine) and that it happens once per
    machine and source version. Returns whether it printed.
    """
    import sys

    if what in _ANNOUNCED or all(is_cached(k) for k in kernels):
        return False
    _ANNOUNCED.add(what)
    print(f"shipsim: compiling the {what} once for this machine (about {seconds:.0f} s on 2 "
          "cores; later processes load them from numba's cache in __pycache__) ...",
          file=sys.stderr, flush=True)
    return True
