"""The JONSWAP wave spectrum (Pierson-Moskowitz for gamma = 1) and its spectral moments.

The spectrum is written in the angular frequency omega [rad/s] as

    S(omega) = Hs^2 / 16 * f(omega / omega_p) / (omega_p * M0),
    f(x) = x^-5 exp(-5/4 x^-4) gamma^r(x),  r(x) = exp(-(x - 1)^2 / (2 sigma^2)),

with sigma = sigma_a below the peak (x <= 1) and sigma_b above it, and M_n = int x^n f(x) dx the
dimensionless moments of the shape. Normalising by the moment M0 of the actual shape (instead of
an empirical alpha(gamma)) makes m0 = int S domega = Hs^2 / 16 hold exactly for any gamma, and the
period ratios follow from the same moments:

    Tp / Tz = sqrt(M2 / M0),   Tp / T1 = M1 / M0,

where Tz = 2 pi sqrt(m0 / m2) (mean zero-upcrossing) and T1 = 2 pi m0 / m1 (mean period). For
gamma = 1 this gives the Pierson-Moskowitz value Tp / Tz = (5 pi / 4)^(1/4) = 1.408; for
gamma = 3.3, 1.286 (the values usually quoted, e.g. DNV-RP-C205 sec. 3.5.5).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy import integrate, optimize

__all__ = [
    "JonswapShape",
    "jonswap",
    "peak_frequency",
    "period_ratios",
    "energy_range",
]


def _check(name: str, value: float, unit: str, lo: float, lo_strict: bool, hi: float = math.inf):
    ok = (value > lo if lo_strict else value >= lo) and value <= hi and math.isfinite(value)
    if not ok:
        op = "<" if lo_strict else "<="
        raise ValueError(f"{name} = {value!r} {unit} is outside the allowed range "
                         f"{lo:g} {op} {name} <= {hi:g} {unit}")


@functools.lru_cache(maxsize=256)
def _moments(gamma: float, sigma_a: float, sigma_b: float) -> tuple[float, float, float, float]:
    """Dimensionless moments M0, M1, M2 of the shape f(x) and the tail start used for them."""
    shape = JonswapShape(gamma, sigma_a, sigma_b)
    out = []
    for n in range(3):
        def g(x, n=n):
            return x**n * shape.f(x)
        # below x = 0.15 the factor exp(-5/4 x^-4) is < 1e-108; split at the peak
        parts = [integrate.quad(g, a, b, limit=200, epsabs=0.0, epsrel=1e-13)[0]
                 for a, b in ((0.15, 1.0), (1.0, 2.0), (2.0, 50.0))]
        # above x = 50 the shape is x^-5 exp(-5/4 x^-4) to 1e-7: integrate that tail in closed form
        tail = (1.0 - math.exp(-1.25 * 50.0**-4)) / 5.0 if n == 0 else None
        if n == 1:
            tail = 50.0**-3 / 3.0
        elif n == 2:
            tail = 50.0**-2 / 2.0
        out.append(sum(parts) + tail)
    return out[0], out[1], out[2], 50.0


class JonswapShape:
    """The dimensionless JONSWAP shape f(x), x = omega / omega_p, and its moments.

    Parameters
    ----------
    gamma : float
        Peak enhancement factor [-], >= 1 (1 = Pierson-Moskowitz).
    sigma_a, sigma_b : float
        Peak widths below and above the peak [-].
    """

    def __init__(self, gamma: float = 3.3, sigma_a: float = 0.07, sigma_b: float = 0.09):
        _check("gamma", gamma, "[-]", 1.0, False, 20.0)
        _check("sigma_a", sigma_a, "[-]", 0.0, True, 0.5)
        _check("sigma_b", sigma_b, "[-]", 0.0, True, 0.5)
        self.gamma = float(gamma)
        self.sigma_a = float(sigma_a)
        self.sigma_b = float(sigma_b)

    def f(self, x):
        """Un-normalised shape x^-5 exp(-5/4 x^-4) gamma^r(x) of x = omega / omega_p."""
        x = np.asarray(x, dtype=float)
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            sigma = np.where(x <= 1.0, self.sigma_a, self.sigma_b)
            r = np.exp(-((x - 1.0) ** 2) / (2.0 * sigma**2))
            val = x**-5.0 * np.exp(-1.25 * x**-4.0) * self.gamma**r
        val = np.where(x > 0.0, val, 0.0)
        return val if val.ndim else float(val)

    @property
    def moments(self) -> tuple[float, float, float]:
        """Dimensionless moments (M0, M1, M2) of f."""
        m0, m1, m2, _ = _moments(self.gamma, self.sigma_a, self.sigma_b)
        return m0, m1, m2

    def cdf(self, x: float, n: int = 0) -> float:
        """Share of the n-th spectral moment (n = 0: energy) below x = omega / omega_p."""
        mn = self.moments[n]
        if x <= 0.15:
            return 0.0
        if x >= 50.0:
            tail = {0: (1.0 - math.exp(-1.25 * x**-4)) / 5.0, 1: x**-3 / 3.0, 2: x**-2 / 2.0}[n]
            return 1.0 - tail / mn
        pts = [p for p in (1.0, 2.0) if 0.15 < p < x]
        edges = [0.15, *pts, x]

        def g(u):
            return u**n * self.f(u)

        val = sum(integrate.quad(g, a, b, limit=200, epsrel=1e-12)[0]
                  for a, b in zip(edges[:-1], edges[1:], strict=True))
        return val / mn


def period_ratios(gamma: float = 3.3, sigma_a: float = 0.07,
                  sigma_b: float = 0.09) -> dict[str, float]:
    """Period ratios of the JONSWAP shape from its spectral moments.

    Returns
    -------
    dict
        ``tp_over_tz`` = sqrt(M2/M0) and ``tp_over_t1`` = M1/M0 [-].
    """
    m0, m1, m2 = JonswapShape(gamma, sigma_a, sigma_b).moments
    return {"tp_over_tz": math.sqrt(m2 / m0), "tp_over_t1": m1 / m0}


def peak_frequency(*, tp: float | None = None, tz: float | None = None, gamma: float = 3.3,
                   sigma_a: float = 0.07, sigma_b: float = 0.09) -> float:
    """Peak angular frequency omega_p [rad/s] from the peak period or the zero-upcrossing period.

    Parameters
    ----------
    tp : float, optional
        Peak period [s].
    tz : float, optional
        Mean zero-upcrossing period [s]; exactly one of ``tp`` and ``tz`` is given.
    gamma, sigma_a, sigma_b : float
        Shape parameters [-] (see :func:`jonswap`).
    """
    if (tp is None) == (tz is None):
        raise ValueError(f"give exactly one of tp and tz [s]; got tp={tp!r}, tz={tz!r}")
    if tp is None:
        _check("tz", tz, "s", 0.0, True, 40.0)
        tp = tz * period_ratios(gamma, sigma_a, sigma_b)["tp_over_tz"]
    else:
        _check("tp", tp, "s", 0.0, True, 60.0)
    return 2.0 * math.pi / tp


def jonswap(omega, hs: float, *, tp: float | None = None, tz: float | None = None,
            gamma: float = 3.3, sigma_a: float = 0.07, sigma_b: float = 0.09):
    """JONSWAP spectral density S(omega) [m^2 s / rad] with m0 = Hs^2 / 16 exactly.

    Parameters
    ----------
    omega : array_like
        Angular frequencies [rad/s]; S = 0 for omega <= 0.
    hs : float
        Significant wave height [m], >= 0.
    tp, tz : float
        Peak period or mean zero-upcrossing period [s]; exactly one.
    gamma : float
        Peak enhancement factor [-], 1 <= gamma <= 20.
    sigma_a, sigma_b : float
        Peak widths below/above the peak [-].
    """
    _check("hs", hs, "m", 0.0, False, 30.0)
    shape = JonswapShape(gamma, sigma_a, sigma_b)
    wp = peak_frequency(tp=tp, tz=tz, gamma=gamma, sigma_a=sigma_a, sigma_b=sigma_b)
    omega = np.asarray(omega, dtype=float)
    return hs**2 / 16.0 * shape.f(omega / wp) / (wp * shape.moments[0])


def energy_range(omega_p: float, shape: JonswapShape, fraction: float = 0.995,
                 m2_fraction: float | None = None) -> tuple[float, float]:
    """Frequency range [rad/s] holding ``fraction`` of m0, the rest split equally outside.

    Parameters
    ----------
    omega_p : float
        Peak angular frequency [rad/s].
    shape : JonswapShape
        The spectral shape.
    fraction : float
        Share of m0 inside the range [-], 0.9 <= fraction < 1.
    m2_fraction : float, optional
        If given, the upper bound is raised (never lowered) until the range also holds this
        share of the second moment m2 [-]: m2 fixes the zero-upcrossing period and the particle
        velocities, and the omega^-5 tail carries far more of m2 than of m0 (the 0.25 % of m0
        above the m0 range is about 5 % of m2 for gamma = 3.3).
    """
    _check("energy_fraction", fraction, "[-]", 0.9, False, 0.999999)
    if m2_fraction is not None:
        _check("m2_fraction", m2_fraction, "[-]", 0.5, False, 0.9999)
    x_lo, x_hi = _energy_range_x(shape.gamma, shape.sigma_a, shape.sigma_b, float(fraction),
                                 None if m2_fraction is None else float(m2_fraction))
    return x_lo * omega_p, x_hi * omega_p


@functools.lru_cache(maxsize=256)
def _energy_range_x(gamma: float, sigma_a: float, sigma_b: float, fraction: float,
                    m2_fraction: float | None) -> tuple[float, float]:
    """:func:`energy_range` in x = omega / omega_p, cached: a property of the shape alone.

    The root finding on the integrated shape costs far more than the rest of a realisation, so
    it runs once per shape, not at every realisation of a sea (every env reset); the env's
    reset time is measured by ``benchmarks/env.py`` (``docs/performance.md``).
    """
    shape = JonswapShape(gamma, sigma_a, sigma_b)
    tail = 0.5 * (1.0 - fraction)
    x_lo = optimize.brentq(lambda x: shape.cdf(x) - tail, 0.2, 1.0, xtol=1e-12)
    x_hi = optimize.brentq(lambda x: shape.cdf(x) - (1.0 - tail), 1.0, 200.0, xtol=1e-12)
    if m2_fraction is not None:
        below = shape.cdf(x_lo, 2)
        x_hi2 = optimize.brentq(lambda x: shape.cdf(x, 2) - below - m2_fraction, 1.0, 2000.0,
                                xtol=1e-12)
        x_hi = max(x_hi, x_hi2)
    return x_lo, x_hi
