"""The one place that holds the numba JIT options of every kernel in :mod:`physics`.

``fastmath`` stays off: the kernels must give the same trajectory bit for bit for the same seed
on one machine, and must agree with their NumPy references to round-off. The one exception is
floating-point contraction (``fastmath={"contract"}``, fused multiply-adds, one rounding instead
of two), which keeps both properties; the wave-sum kernel
:func:`physics.waves.grid_kernels.grid_sum_factors` uses it. ``cache=True`` keeps
compiled kernels on disk (``__pycache__``) so a second process starts fast.

Set the environment variable ``SHIPSIM_DISABLE_JIT=1`` (or numba's own ``NUMBA_DISABLE_JIT=1``)
to run the kernels as plain Python for debugging.
"""

from __future__ import annotations

import os

import numba

__all__ = ["njit", "njit_parallel", "JIT_OPTIONS", "prange"]

JIT_OPTIONS = {"cache": True, "fastmath": False, "nogil": True, "error_model": "numpy"}
"""Options passed to :func:`numba.njit` for serial kernels."""

_DISABLED = os.environ.get("SHIPSIM_DISABLE_JIT", "0") == "1"

prange = numba.prange


def njit(func=None, **overrides):
    """Compile ``func`` with the project's JIT options (usable bare or with overrides)."""
    opts = {**JIT_OPTIONS, **overrides}

    def wrap(f):
        return f if _DISABLED else numba.njit(**opts)(f)

    return wrap if func is None else wrap(func)


def njit_parallel(func=None, **overrides):
    """Compile a batch kernel whose outer loop is a ``prange`` over ships."""
    return njit(func, parallel=True, **overrides)
