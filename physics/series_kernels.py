"""cos, sin and exp of small arguments by their Taylor series, in loops that vectorise.

numba here has no vectorised libm (no SVML): a loop that calls ``math.cos`` makes one scalar
library call per element. The panel kernels need cos, sin and exp of small arguments only
(wavenumber-grid steps times ship-relative coordinates, below 1 rad), where the Taylor series
truncated at degree 19 is exact to round-off, and a polynomial loop vectorises. The array
functions here check the largest argument first and fall back to the library functions when
it exceeds :data:`SERIES_LIMIT`, so they hold for any input.

Truncation errors for |x| <= 1 (first omitted term): cos x, degree 18: 1/20! = 4e-19;
sin x, degree 19: 1/21! = 2e-20; exp x as the square of the degree-15 series of exp(x / 2):
2 (1/2)^16/16! = 1.5e-18 relative. Measured against ``math`` on 200,000 arguments in [-1, 1]:
within 1 ulp (cos, sin) and 3 ulp (exp) (``tests/physics/test_series_kernels.py``). The
timing against the library functions, measured once, is in ``docs/performance.md``.
"""

from __future__ import annotations

import math

from physics._jit import njit

__all__ = ["SERIES_LIMIT", "cis_series", "exp_series", "cis_array", "exp_array"]

SERIES_LIMIT = 1.0
"""Largest |x| [rad or -] at which the series are used."""


# reciprocals of the nested (Horner) forms, innermost first:
# cos x = 1 - z/(1 2) (1 - z/(3 4) (1 - ... (1 - z/(17 18)))), z = x^2, degree 18;
# sin x = x (1 - z/(2 3) (1 - ... (1 - z/(18 19)))), degree 19;
# exp x = P(x / 2)^2 with P(y) = 1 + y/1 (1 + y/2 (1 + ... (1 + y/15))), degree 15
_COS_R = tuple(1.0 / ((2 * k - 1) * 2 * k) for k in range(9, 0, -1))
_SIN_R = tuple(1.0 / (2 * k * (2 * k + 1)) for k in range(9, 0, -1))
_EXP_R = tuple(1.0 / n for n in range(15, 0, -1))


@njit(inline="always")
def cis_series(x):
    """(cos x, sin x) by the Taylor series (degrees 18, 19), for |x| <= :data:`SERIES_LIMIT`."""
    z = x * x
    c = 1.0
    s = 1.0
    for k in range(9):
        c = 1.0 - z * _COS_R[k] * c
        s = 1.0 - z * _SIN_R[k] * s
    return c, x * s


@njit(inline="always")
def exp_series(x):
    """Exp x as the square of the degree-15 Taylor series of exp(x / 2), |x| <= the limit."""
    y = 0.5 * x
    e = 1.0
    for k in range(15):
        e = 1.0 + y * _EXP_R[k] * e
    return e * e


@njit
def _cis_loop(x, n, c_out, s_out):
    for i in range(n):
        c_out[i], s_out[i] = cis_series(x[i])


@njit
def _exp_loop(x, n, out):
    for i in range(n):
        out[i] = exp_series(x[i])


@njit
def _largest(x, n):
    big = 0.0
    for i in range(n):
        big = max(big, abs(x[i]))
    return big


# the series loops are functions of their own: inlined after the check loop, LLVM did not
# vectorise them (docs/performance.md)
@njit
def cis_array(x, n, c_out, s_out):
    """Cos and sin of ``x[:n]`` into ``c_out``, ``s_out`` (series if all |x| <= the limit)."""
    if _largest(x, n) <= SERIES_LIMIT:
        _cis_loop(x, n, c_out, s_out)
    else:
        for i in range(n):
            c_out[i] = math.cos(x[i])
            s_out[i] = math.sin(x[i])


@njit
def exp_array(x, n, out):
    """Exp of ``x[:n]`` into ``out`` (series if all |x| <= the limit)."""
    if _largest(x, n) <= SERIES_LIMIT:
        _exp_loop(x, n, out)
    else:
        for i in range(n):
            out[i] = math.exp(x[i])
