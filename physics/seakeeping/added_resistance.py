"""Empirical added resistance in head waves (STAwave-2 type): a check of the mean wave force.

The time-domain model gets its added resistance from the pressure integration on the moving
hull (:mod:`physics.seakeeping.froude_krylov_kernels`); this module gives the semi-empirical
estimate that speed-power trial analysis uses for head waves (the STAwave-2 method of Boom,
Huisman and Mennen, 2013, as recommended by the ITTC for trials and adopted in ISO 15016),
computed from main particulars only:

- motion-induced part (Jinkine-Ferdinande form fitted to model tests)

      R_AWML = 4 rho g zeta_a^2 B^2 / L  w^b1 exp(b1 / d1 (1 - w^d1)) a1 a2,
      a1 = 60.3 C_B^1.34,  a2 = Fr^1.5 exp(-3.5 Fr) (Fr >= 0.12; 0.0072 + 0.1676 Fr below),
      w = sqrt(L / g) k_yy^(1/3) / (1.17 Fr^-0.143) omega,
      (b1, d1) = (11, 14) for w < 1, (-8.5, -14) for w >= 1;

- wave reflection at the bow (Faltinsen's asymptotic short-wave limit)

      R_AWRL = 1/2 rho g zeta_a^2 B alpha_1 (1 + 5 Fr),
      alpha_1 = pi^2 I1(1.5 k T)^2 / (pi^2 I1(1.5 k T)^2 + K1(1.5 k T)^2),

  with I1, K1 the modified Bessel functions; the speed factor (1 + 5 Fr) is Faltinsen's
  forward-speed correction (``reflection_speed_factor=False`` leaves it out).

In irregular long-crested head seas R_AW = 2 int S(omega) R_AW(omega) / zeta_a^2 d omega.
The method's range (ISO 15016): 4 <= L/B <= 9, 2.2 <= B/T <= 9, 0.10 <= Fr <= 0.30,
0.50 <= C_B <= 0.90, 0.22 <= k_yy/L <= 0.28; outside it a ``ValueError`` names the parameter.
Units: SI (m, s, rad/s, kg/m^3); forces in N.
"""

from __future__ import annotations

import math

import numpy as np

from physics.constants import RHO_SEAWATER, G

__all__ = ["motion_added_resistance", "reflection_added_resistance",
           "irregular_added_resistance", "outside_range"]

_RANGES = {"L/B": (4.0, 9.0), "B/T": (2.2, 9.0), "Fr": (0.10, 0.30), "C_B": (0.50, 0.90),
           "k_yy/L": (0.22, 0.28)}


def outside_range(lpp: float, beam: float, draft: float, cb: float, kyy: float,
                  fr: float) -> list[str]:
    """The ship's parameters outside the empirical method's range, as messages (empty: valid).

    ``lpp``, ``beam``, ``draft`` [m], ``cb`` [-], ``kyy`` pitch radius of gyration over the
    length [-], ``fr`` Froude number [-].
    """
    values = {"L/B": lpp / beam, "B/T": beam / draft, "Fr": fr, "C_B": cb, "k_yy/L": kyy}
    out = []
    for name, v in values.items():
        lo, hi = _RANGES[name]
        if not lo - 1e-9 <= v <= hi + 1e-9:
            out.append(f"{name} = {v:.3f} is outside the range of the empirical "
                       f"added-resistance method, [{lo}, {hi}]")
    return out


def _check(lpp: float, beam: float, draft: float, cb: float, kyy: float, fr: float) -> None:
    problems = outside_range(lpp, beam, draft, cb, kyy, fr)
    if problems:
        raise ValueError(problems[0])


def motion_added_resistance(omega, speed: float, *, lpp: float, beam: float, draft: float,
                            cb: float, kyy: float, rho: float = RHO_SEAWATER,
                            g: float = G) -> np.ndarray:
    """Motion-induced added resistance per unit wave amplitude squared [N/m^2] in head waves.

    ``omega`` [rad/s] wave frequencies, ``speed`` [m/s], ``kyy`` pitch radius of gyration over
    the length [-]; see the module docstring for the formula.
    """
    fr = speed / math.sqrt(g * lpp)
    _check(lpp, beam, draft, cb, kyy, fr)
    a1 = 60.3 * cb**1.34
    a2 = 0.0072 + 0.1676 * fr if fr < 0.12 else fr**1.5 * math.exp(-3.5 * fr)
    w = math.sqrt(lpp / g) * kyy ** (1.0 / 3.0) / (1.17 * fr**-0.143) * np.asarray(omega, float)
    low = w < 1.0
    b1 = np.where(low, 11.0, -8.5)
    d1 = np.where(low, 14.0, -14.0)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        shape = np.where(w > 0.0, w**b1 * np.exp(b1 / d1 * (1.0 - w**d1)), 0.0)
    return 4.0 * rho * g * beam**2 / lpp * shape * a1 * a2


def reflection_added_resistance(omega, speed: float, *, lpp: float, beam: float, draft: float,
                                rho: float = RHO_SEAWATER, g: float = G,
                                reflection_speed_factor: bool = True) -> np.ndarray:
    """Added resistance from wave reflection per unit amplitude squared [N/m^2], head waves."""
    from scipy.special import i1, k1

    x = 1.5 * np.asarray(omega, float) ** 2 / g * draft
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        i = math.pi**2 * i1(x) ** 2
        alpha = np.where(x > 0.0, i / (i + k1(x) ** 2), 0.0)
    fr = speed / math.sqrt(g * lpp)
    factor = 1.0 + 5.0 * fr if reflection_speed_factor else 1.0
    return 0.5 * rho * g * beam * alpha * factor


def irregular_added_resistance(omega, spectrum, speed: float, *, lpp: float, beam: float,
                               draft: float, cb: float, kyy: float, rho: float = RHO_SEAWATER,
                               g: float = G, reflection_speed_factor: bool = True
                               ) -> tuple[float, float]:
    """(motion part, reflection part) [N] of the mean added resistance in irregular head seas.

    Long-crested seas of spectral density ``spectrum`` [m^2 s/rad] on the uniform grid
    ``omega`` [rad/s]; the trapezoidal rule of 2 int S R_AW / zeta_a^2 d omega.
    """
    omega = np.asarray(omega, float)
    s = np.asarray(spectrum, float)
    if omega.ndim != 1 or omega.shape != s.shape or omega.shape[0] < 3:
        raise ValueError("omega and spectrum must be 1-D arrays of the same length (>= 3)")
    dw = np.diff(omega)
    if not np.allclose(dw, dw[0], rtol=1e-9):
        raise ValueError("omega must be a uniform grid")
    ml = motion_added_resistance(omega, speed, lpp=lpp, beam=beam, draft=draft, cb=cb, kyy=kyy,
                                 rho=rho, g=g)
    rl = reflection_added_resistance(omega, speed, lpp=lpp, beam=beam, draft=draft, rho=rho,
                                     g=g, reflection_speed_factor=reflection_speed_factor)
    return (float(2.0 * np.trapezoid(s * ml, omega)), float(2.0 * np.trapezoid(s * rl, omega)))
