"""Thrust and torque losses of a propeller near the free surface (emergence and ventilation).

After Smogeli (2006), *Control of marine propellers: from normal to extreme conditions*, PhD
thesis 2006:187, NTNU, ch. 3 (and Smogeli, Sorensen & Minsaas 2008, Control Eng. Practice 16),
which builds on Minsaas, Thon & Kauczynski (1983). The effective coefficients are
KT* = beta_tv KT and KQ* = beta_qv KQ with, for the relative submergence x = h/R (h: shaft depth
below the instantaneous local free surface, R: propeller radius):

* loss of effective disc area (the blade tips leave the water), the submerged share of the disc:

      beta_A(x) = 1 - (arccos x - x sqrt(1 - x^2)) / pi   for -1 < x < 1,
      beta_A = 1 for x >= 1,  beta_A = 0 for x <= -1 (fully emerged);

* ventilation (air drawn to the suction side): the thrust of a fully ventilated screw relative to
  the wetted one (Minsaas et al. 1983; blade lift with a ventilated suction side
  C_LV = (pi/2) alpha + 2 g h / V^2, and KT ~ 1.5 (AE/A0) C_L(0.7R)):

      beta_V = min(1, 1/4 + 3 (AE/A0) g h+ / (V_0.7^2 KT)),   V_0.7^2 = Va^2 + (0.7 pi n D)^2,
      h+ = (h + sqrt(h^2 + (R/2)^2)) / 2  (smooth positive part of h),

  which carries the loading dependence: a heavily loaded screw (large KT V^2) loses most of its
  thrust when it ventilates, a lightly loaded one hardly any; the min is a smooth one,
  a / (1 + a^8)^(1/8);

* extent of ventilation w(x): 0 above the onset submergence x_v, rising as a C1 smoothstep to 1
  at x_v - width (Smogeli's experiments show ventilation setting in at h/R ~ 1-1.5 for heavily
  loaded open screws);

      beta_tv = beta_A(x) (1 - w(x) (1 - beta_V)),      beta_qv = beta_tv^m  (m = 0.85, open).

Simplifications, stated: Smogeli's model has hysteresis (ventilation, once started, persists to
a larger submergence than its inception) and a time constant of the ventilated-thrust build-up;
here beta is a static, C1 and monotone function of h/R and the loading (Lipschitz in h/R, slope
below ~15 for any loading), so the integrator never meets a jump. The smooth h+ (instead of
max(h, 0)) is this model's choice, made for that reason. The Wagner effect and
the in-and-out-of-water dynamics are not modelled. beta = 1 exactly for x >= max(1, x_v) and
beta = 0 for x <= -1.
"""

from __future__ import annotations

import math

import numpy as np

from physics.constants import G
from physics.propeller import ventilation_kernels as _k

__all__ = ["thrust_loss_factor", "torque_loss_factor", "fully_ventilated_ratio"]


def fully_ventilated_ratio(depth, advance_speed, rev_per_s, diameter: float, area_ratio: float,
                           kt, gravity: float = G) -> np.ndarray:
    """Thrust ratio of the fully ventilated to the wetted screw, beta_V [-] (arrays broadcast).

    Parameters
    ----------
    depth : array_like
        Shaft depth below the local free surface h [m].
    advance_speed : array_like
        Va [m/s].
    rev_per_s : array_like
        n [rev/s].
    diameter : float
        D [m].
    area_ratio : float
        AE/A0 [-].
    kt : array_like
        Open-water KT at the operating point [-].
    gravity : float
        g [m/s^2], > 0.

    Raises
    ------
    ValueError
        For a non-finite or non-positive ``diameter``, ``area_ratio`` or ``gravity``, or
        non-finite array values (naming the quantity, value, unit and allowed range).
    """
    for name, value, unit in (("diameter", diameter, "m"), ("area_ratio", area_ratio, "-"),
                              ("gravity", gravity, "m/s^2")):
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer,
                                                             np.floating)):
            raise ValueError(f"{name} = {value!r} [{unit}] must be a finite number; allowed: "
                             f"0 < {name} < inf [{unit}]")
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} = {value!r} [{unit}] is outside the allowed range "
                             f"0 < {name} < inf [{unit}]")
    arrays = []
    for name, value, unit in (("depth", depth, "m"), ("advance_speed", advance_speed, "m/s"),
                              ("rev_per_s", rev_per_s, "rev/s"), ("kt", kt, "-")):
        try:
            a = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"{name} = {value!r} [{unit}] must be finite numbers") from None
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name} [{unit}] must be finite; got non-finite values")
        arrays.append(a)
    h, va, n, kt = np.broadcast_arrays(*arrays)
    out = np.empty(h.shape)
    flat = out.reshape(-1)
    for i, (hi, vai, ni, kti) in enumerate(zip(h.ravel(), va.ravel(), n.ravel(), kt.ravel(),
                                               strict=True)):
        v07 = vai * vai + (0.7 * math.pi * ni * diameter) ** 2
        flat[i] = _k.fully_ventilated_ratio(area_ratio, gravity, hi, v07, ni * ni * kti, ni,
                                            0.5 * diameter)
    return out


def thrust_loss_factor(h_over_r, beta_v=0.25, onset: float = 1.5,
                       width: float = 1.0) -> np.ndarray:
    """Thrust loss factor beta_tv(h/R) [-] for a given fully ventilated ratio (arrays broadcast).

    Parameters
    ----------
    h_over_r : array_like
        Relative submergence h/R [-].
    beta_v : array_like
        Fully ventilated thrust ratio beta_V [-] in (0, 1] (0.25: a heavily loaded screw).
    onset : float
        h/R below which ventilation starts [-].
    width : float
        h/R interval over which ventilation becomes full [-], > 0.

    Raises
    ------
    ValueError
        For a non-positive width or beta_v outside (0, 1].
    """
    if not (math.isfinite(width) and width > 0.0):
        raise ValueError(f"width = {width!r} [-]; allowed: finite > 0")
    if not math.isfinite(onset):
        raise ValueError(f"onset = {onset!r} [-] (h/R); allowed: finite")
    x, bv = np.broadcast_arrays(np.asarray(h_over_r, dtype=np.float64),
                                np.asarray(beta_v, dtype=np.float64))
    if not np.all(np.isfinite(x)):
        raise ValueError("h_over_r [-] must be finite; got non-finite values")
    if np.any(~(bv > 0.0)) or np.any(bv > 1.0):
        raise ValueError("beta_v [-] must lie in 0 < beta_v <= 1")
    out = np.empty(x.shape)
    flat = out.reshape(-1)
    for i, (xi, bvi) in enumerate(zip(x.ravel(), bv.ravel(), strict=True)):
        flat[i] = _k.thrust_loss_factor(xi, bvi, onset, width)
    return out


def torque_loss_factor(beta_t, exponent: float = 0.85) -> np.ndarray:
    """Torque loss factor beta_qv = beta_tv^m [-] (m = 0.85 for open propellers).

    ``beta_t`` is the thrust loss factor in [0, 1]; ``exponent`` m in (0, 1] [-].
    """
    if not 0.0 < exponent <= 1.0:
        raise ValueError(f"exponent = {exponent!r} [-]; allowed: 0 < exponent <= 1")
    b = np.asarray(beta_t, dtype=np.float64)
    if not np.all((b >= 0.0) & (b <= 1.0)):
        raise ValueError("beta_t [-] must lie in 0 <= beta_t <= 1 (finite)")
    return b ** exponent
