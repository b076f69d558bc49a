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

__all__ = ["njit", "njit_parallel", "JIT_OPTIONS", "prange", "is_cached", "announce_compile",
           "kernel_tree_stamp", "tree_digest", "compile_settings"]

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


_KERNEL_ROOTS = tuple(os.path.dirname(os.path.abspath(p)) for p in (
    __file__, os.path.join(os.path.dirname(__file__), os.pardir, "ship_env", "__init__.py")))
"""The packages whose kernels share one cache stamp (``physics``, ``ship_env``)."""

_TREE_STAMP: list[str] = []


def kernel_tree_stamp() -> str:
    """SHA-256 of every kernel module of the project (the ``.py`` files that call ``njit``).

    numba stamps a cached kernel with its own source file only, so a kernel whose callee in
    another file changed (or was inlined from it) would load stale machine code. Every
    project kernel is stamped with this digest instead (:func:`_install_tree_stamp`): a change
    to any kernel module recompiles them all, once.
    """
    if not _TREE_STAMP:
        _TREE_STAMP.append(tree_digest(_KERNEL_ROOTS))
    return _TREE_STAMP[0]


def tree_digest(roots) -> str:
    """SHA-256 of the kernel modules under ``roots``, in a fixed order.

    The kernel modules are the ``.py`` files that contain ``njit``; each adds its path relative
    to its root and its contents.
    """
    import hashlib

    h = hashlib.sha256()
    for root in roots:
        for dirpath, dirnames, filenames in sorted(os.walk(root)):
            dirnames[:] = sorted(d for d in dirnames if d != "__pycache__")
            for name in sorted(filenames):
                if not name.endswith(".py"):
                    continue
                path = os.path.join(dirpath, name)
                with open(path, "rb") as f:
                    text = f.read()
                if b"njit" in text:
                    h.update(os.path.relpath(path, root).encode() + b"\0" + text + b"\0")
    return h.hexdigest()


def compile_settings() -> tuple:
    """The process-wide numba settings that change the machine code of every kernel.

    A process run with debug information (``NUMBA_DEBUGINFO``, or ``NUMBA_ENABLE_PROFILING``
    for ``perf``), another optimisation level (``NUMBA_OPT``) or bounds checks
    (``NUMBA_BOUNDSCHECK``) compiles slower code; numba's cache index records the signature
    and the CPU, not these, so such a process would leave its code in the cache for every later
    one (measured: the cycle engine 1.6 x slower after one profiling run). They are part of
    the kernels' cache stamp (:func:`_install_tree_stamp`): a process with other settings
    compiles its own code and later processes with the usual ones compile theirs again.
    """
    from numba.core import config

    return (bool(config.DEBUGINFO_DEFAULT), bool(config.ENABLE_PROFILING), str(config.OPT),
            config.BOUNDSCHECK)


def _install_tree_stamp() -> None:
    """Stamp the project's cached kernels with :func:`kernel_tree_stamp` (others unchanged)."""
    cls = caching._SourceFileBackedLocatorMixin
    if getattr(cls, "_shipsim_tree_stamp", False):
        return
    original = cls.get_source_stamp
    roots = tuple(os.path.realpath(r) + os.sep for r in _KERNEL_ROOTS)

    def get_source_stamp(self):
        if os.path.realpath(self._py_file).startswith(roots):
            return ("shipsim kernel tree", kernel_tree_stamp(), compile_settings())
        return original(self)

    cls.get_source_stamp = get_source_stamp
    cls._shipsim_tree_stamp = True


_install_tree_stamp()
