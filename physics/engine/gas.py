"""Working-gas properties: air and stoichiometric combustion products mixed by mass.

The gas is an ideal-gas mixture of air and stoichiometric diesel combustion products; its
composition is the burnt-gas mass fraction ``x = F (1 + AFR_st) / m`` (``F`` the mass of burnt
fuel in the gas, clipped to 1). Specific heats are linear in temperature, ``cp = a + b T``, and
mixed linearly in ``x``; linear ``cp`` keeps the inverse ``T(u)`` a closed form (one square
root), which the crank-angle kernel evaluates at every step. Against JANAF data:

- air, ``956 + 0.155 T``: within 3 % over 300-2000 K (1002/1111/1266 J/(kg K) at
  300/1000/2000 K against the tables' 1005/1141/1249; largest deviation -2.6 % near 1000 K);
- burnt gas, ``1010 + 0.19 T``: 4-6 % *low* between about 760 and 1500 K against the
  stoichiometric products of C12H23 + air (CO2, H2O, N2): 1200 against 1272 J/(kg K) at
  1000 K (-5.7 %), 1295 against 1370 at 1500 K (-5.5 %), about -6 % at worst near 1200 K;
  within 3 % at 300 K and at 2000 K. The line is not a least-squares fit of the products.

The coefficients are kept as they are: the engine is calibrated with them (combustion, heat
transfer and the turbocharger scaling, against SFOC, charge-air and exhaust temperatures of the
class), and that calibration absorbs the low burnt-gas cp; changing them would move every
calibrated result.

Sensible internal energy ``u(T) = integral of cv from T_REF_U to T`` and enthalpy ``h = u + R T``.
Heat release adds ``LHV`` per kg of burnt fuel; the fuel itself enters with zero sensible energy,
so ``LHV`` is referred to ``T_REF_U``.
"""

from __future__ import annotations

import math

from physics._jit import njit

__all__ = ["T_REF_U", "gas_r", "gas_u", "gas_h", "gas_t_from_u", "gas_t_from_h", "gas_cp",
           "burnt_fraction"]

T_REF_U = 298.15
"""Reference temperature of the sensible energies [K]."""

R_AIR = 287.05
R_BURNT = 288.3
CP0_AIR, CP1_AIR = 956.0, 0.155
CP0_BURNT, CP1_BURNT = 1010.0, 0.19


@njit
def burnt_fraction(m, f, afr_st):
    """Burnt-gas mass fraction [-] of gas of mass ``m`` [kg] holding ``f`` [kg] burnt fuel."""
    if m <= 0.0:
        return 0.0
    x = f * (1.0 + afr_st) / m
    if x > 1.0:
        return 1.0
    if x < 0.0:
        return 0.0
    return x


@njit
def gas_r(x):
    """Gas constant [J/(kg K)] at burnt fraction ``x`` [-]."""
    return R_AIR + x * (R_BURNT - R_AIR)


@njit
def gas_cp(t, x):
    """Isobaric specific heat [J/(kg K)] at temperature ``t`` [K], burnt fraction ``x`` [-]."""
    return CP0_AIR + x * (CP0_BURNT - CP0_AIR) + (CP1_AIR + x * (CP1_BURNT - CP1_AIR)) * t


@njit
def _cv_coeffs(x):
    r = gas_r(x)
    a = CP0_AIR + x * (CP0_BURNT - CP0_AIR) - r
    b = CP1_AIR + x * (CP1_BURNT - CP1_AIR)
    return a, b


@njit
def gas_u(t, x):
    """Sensible internal energy [J/kg] at ``t`` [K], ``x`` [-] (zero at ``T_REF_U``)."""
    a, b = _cv_coeffs(x)
    return a * (t - T_REF_U) + 0.5 * b * (t * t - T_REF_U * T_REF_U)


@njit
def gas_h(t, x):
    """Specific enthalpy ``u + R T`` [J/kg] at ``t`` [K], ``x`` [-]."""
    return gas_u(t, x) + gas_r(x) * t


@njit
def gas_t_from_u(u, x):
    """Temperature [K] whose sensible internal energy is ``u`` [J/kg] at ``x`` [-]."""
    a, b = _cv_coeffs(x)
    c = u + a * T_REF_U + 0.5 * b * T_REF_U * T_REF_U
    disc = a * a + 2.0 * b * c
    if disc < 0.0:
        disc = 0.0
    return (-a + math.sqrt(disc)) / b


@njit
def gas_t_from_h(h, x):
    """Temperature [K] whose specific enthalpy is ``h`` [J/kg] at ``x`` [-]."""
    a, b = _cv_coeffs(x)
    a2 = a + gas_r(x)
    c = h + a * T_REF_U + 0.5 * b * T_REF_U * T_REF_U
    disc = a2 * a2 + 2.0 * b * c
    if disc < 0.0:
        disc = 0.0
    return (-a2 + math.sqrt(disc)) / b
