"""Roll damping of a conventional ship hull by Ikeda's simplified method (plain NumPy).

The zero-speed components follow the simple prediction formula of

    Kawahara, Y., Maekawa, K., Ikeda, Y. (2012). "A simple prediction formula of roll damping
    of conventional cargo ships on the basis of Ikeda's method and its limitation."
    J. Shipping and Ocean Engineering 2, 201-210 (also in: Contemporary Ideas on Ship
    Stability and Capsizing in Waves, Springer 2011, 465-486),

i.e. regression formulae fitted to Ikeda's original component method over a family of
conventional cargo-ship hulls. The forward-speed corrections are those of the original method,

    Ikeda, Y., Himeno, Y., Tanaka, N. (1978). "Components of roll damping of ship at forward
    speed." J. Soc. Naval Arch. Japan 143, 113-125,

as summarised in ITTC recommended procedure 7.5-02-07-04.5 "Numerical estimation of roll
damping" (2011):

========================  ===================================================================
component                 forward-speed model
========================  ===================================================================
friction  B_F             B_F0 (1 + 4.1 U / (omega L))
wave      B_W             B_W0 * 0.5 [(A2 + 1) + (A2 - 1) tanh(20 (Om - 0.3))
                          + (2 A1 - A2 - 1) exp(-150 (Om - 0.25)^2)],  Om = U omega / g
eddy      B_E             B_E0 (0.04 K)^2 / (1 + (0.04 K)^2),  K = omega L / U
lift      B_L             rho/2 L d U k_N l_O l_R [1 - 1.4 OG/l_R + 0.7 OG^2 / (l_O l_R)]
bilge keel B_BK           no speed correction (see *Simplifications*)
========================  ===================================================================

Non-dimensional damping (Kawahara et al.)::

    B44_hat = B44 / (rho V B^2) * sqrt(B / (2 g)),    V = Cb L B d,
    omega_hat = omega sqrt(B / (2 g)).

B44 is the *equivalent linear* roll damping moment coefficient at roll amplitude phi_a and
frequency omega [N m s/rad]: the damping moment is -B44 dphi/dt in the equivalent-linear sense
(same energy dissipated per cycle of harmonic roll phi = phi_a sin(omega t)).

Sign convention for OG
----------------------
``og`` is the vertical distance from the calm waterline O DOWN to the centre of gravity (the
roll axis) G, in metres: **positive when G is below the waterline**, negative when G is above
it. This is the convention of Ikeda and Kawahara et al. ("Downward direction is positive").
A typical ro-pax with KG = 12.195 m at draught 6.6 m has its CG 5.595 m *above* the waterline,
so ``og = 6.6 - 12.195 = -5.595`` m (``og = draft - KG``).

Simplifications (stated, not hidden)
------------------------------------
* Friction: Kawahara et al. use only the laminar skin-friction coefficient
  C_f = 1.328 Rn^-0.5 (Rn = 3.22 r_f^2 phi_a^2 / (T nu)); at full scale the turbulent term of
  Kato's formula, +0.014 Rn^-0.114, is larger than the laminar one. It is off by default (so the
  published formula is reproduced) and switched on with ``turbulent_friction=True``.
* Bilge keels: the Kawahara regression for the normal-force + hull-pressure component at zero
  speed is used at every speed; the bilge-keel lift and wave components at forward speed that
  the ITTC procedure lists are neglected (Ikeda et al. 1978 found the forward-speed effect on
  the bilge-keel component small).
* Eddy: the C_R regression of Kawahara et al. turns negative for Cb above about 0.84 (still
  inside their stated range, most of all at large B/d); a negative B_E is clipped to 0 with a
  ``RuntimeWarning``.
* Lift: the hull lift coefficient uses the ITTC step values kappa = 0 (Cm <= 0.92),
  0.1 (0.92 < Cm <= 0.97), 0.3 (Cm > 0.97).
* Wave at speed: Ikeda's factor B_W / B_W0 is applied as published, uncapped. At low
  xi_d = omega^2 d / g it is large near Om = 0.25 (about 14 for the reference ro-pax at 15 kn);
  B_W0 is small there, so the absolute effect is modest, but it is a known weak point.
* Wave, eddy and bilge-keel formulae are regressions; outside the ranges below they are
  extrapolations and can give non-physical values (the "limitation" of Kawahara et al.).

Validity range (Kawahara et al.; raises ``ValueError`` unless ``allow_extrapolation=True``)::

    0.5  <= Cb        <= 0.85
    2.5  <= B/d       <= 4.5
    -1.5 <= OG/d      <= 0.2
    0.9  <= Cm        <= 0.99
    0.05 <= lBK/Lpp   <= 0.4     (only with bilge keels)
    0.01 <= bBK/B     <= 0.06    (only with bilge keels)
    0    <  omega_hat <= 1.0

This module runs once at model build time; it is plain Python/NumPy, not a numba kernel.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import nnls

from physics.constants import RHO_SEAWATER, G

__all__ = [
    "VALIDITY_RANGES",
    "LinearQuadraticFit",
    "RollDampingEstimate",
    "fit_linear_quadratic",
    "ikeda_roll_damping",
    "ikeda_roll_damping_lq",
]

# name -> (lower, upper, unit, description); bounds inclusive. Kawahara et al. (2012), Table 1
# and the authors' program Roll_Damping.for (2009).
VALIDITY_RANGES: dict[str, tuple[float, float, str, str]] = {
    "cb": (0.5, 0.85, "-", "block coefficient Cb"),
    "beam/draft": (2.5, 4.5, "-", "breadth-draught ratio B/d"),
    "og/draft": (-1.5, 0.2, "-", "OG/d (OG positive downward)"),
    "cm": (0.9, 0.99, "-", "midship section coefficient Cm"),
    "bilge_keel_length/lpp": (0.05, 0.4, "-", "bilge-keel length ratio lBK/Lpp"),
    "bilge_keel_breadth/beam": (0.01, 0.06, "-", "bilge-keel breadth ratio bBK/B"),
    "omega_hat": (0.0, 1.0, "-", "non-dimensional frequency omega sqrt(B/(2g))"),
}

_EIGHT_OVER_THREE_PI = 8.0 / (3.0 * math.pi)


@dataclass(frozen=True)
class RollDampingEstimate:
    """Result of :func:`ikeda_roll_damping`.

    Attributes
    ----------
    b_f_hat, b_w_hat, b_e_hat, b_l_hat, b_bk_hat : float
        Non-dimensional friction, wave, eddy, lift and bilge-keel components [-], each
        B_i / (rho V B^2) * sqrt(B / (2 g)), at the given speed.
    b44_hat : float
        Their sum [-].
    b44 : float
        Dimensional equivalent linear roll damping [N m s/rad].
    scale : float
        rho V B^2 sqrt(2 g / B) [N m s/rad]: ``b44 = b44_hat * scale``.
    omega : float
        Roll frequency [rad/s].
    omega_hat : float
        omega sqrt(B / (2 g)) [-].
    phi_a : float
        Roll amplitude [rad].
    speed : float
        Ship speed [m/s].
    volume : float
        Displaced volume used in the non-dimensionalisation, Cb Lpp B d [m^3].
    """

    b_f_hat: float
    b_w_hat: float
    b_e_hat: float
    b_l_hat: float
    b_bk_hat: float
    b44_hat: float
    b44: float
    scale: float
    omega: float
    omega_hat: float
    phi_a: float
    speed: float
    volume: float

    @property
    def components_hat(self) -> dict[str, float]:
        """Non-dimensional components by name (``F``, ``W``, ``E``, ``L``, ``BK``) [-]."""
        return {"F": self.b_f_hat, "W": self.b_w_hat, "E": self.b_e_hat, "L": self.b_l_hat,
                "BK": self.b_bk_hat}

    @property
    def components(self) -> dict[str, float]:
        """Dimensional components by name [N m s/rad]."""
        return {k: v * self.scale for k, v in self.components_hat.items()}


@dataclass(frozen=True)
class LinearQuadraticFit:
    """Linear + quadratic split of the amplitude dependence (:func:`fit_linear_quadratic`).

    The roll damping moment is modelled as B1 dphi/dt + B2 |dphi/dt| dphi/dt, whose equivalent
    linear coefficient at amplitude phi_a and frequency omega is
    B_eq = B1 + 8/(3 pi) omega phi_a B2.

    Attributes
    ----------
    b1 : float
        Linear coefficient [N m s/rad].
    b2 : float
        Quadratic coefficient [N m s^2/rad^2].
    omega : float
        Frequency of the fit [rad/s].
    phi_a : ndarray
        Amplitudes used [rad].
    b44_eq : ndarray
        Equivalent linear damping from the method at each amplitude [N m s/rad].
    max_rel_residual : float
        max |B1 + 8/(3 pi) omega phi_a B2 - b44_eq| / b44_eq over the amplitudes [-].
    """

    b1: float
    b2: float
    omega: float
    phi_a: np.ndarray
    b44_eq: np.ndarray
    max_rel_residual: float

    def equivalent(self, phi_a: float | np.ndarray) -> float | np.ndarray:
        """Equivalent linear damping of the fitted B1/B2 at amplitude ``phi_a`` [rad]."""
        return self.b1 + _EIGHT_OVER_THREE_PI * self.omega * np.asarray(phi_a) * self.b2


def _poly(x: float, coeffs: Sequence[float]) -> float:
    """Horner evaluation of coeffs[0] x^n + ... + coeffs[n]."""
    acc = 0.0
    for c in coeffs:
        acc = acc * x + c
    return acc


def _require(name: str, value: float, unit: str, lo: float, hi: float, allow: bool,
             description: str, lo_open: bool = False) -> None:
    """Raise ValueError if ``value`` lies outside [lo, hi] (or (lo, hi]) and not ``allow``."""
    below = value <= lo if lo_open else value < lo
    if (below or value > hi) and not allow:
        left = "(" if lo_open else "["
        raise ValueError(
            f"{name} = {value:.6g} {unit} ({description}) is outside the validity range "
            f"{left}{lo:g}, {hi:g}] of Kawahara et al. (2012); pass allow_extrapolation=True "
            f"to extrapolate")


def _positive(name: str, value: float, unit: str) -> float:
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} = {value!r} {unit} must be finite and > 0")
    return value


def _non_negative(name: str, value: float, unit: str) -> float:
    value = float(value)
    if not math.isfinite(value) or value < 0.0:
        raise ValueError(f"{name} = {value!r} {unit} must be finite and >= 0")
    return value


def _wave_hat_zero_speed(bd: float, cb: float, cm: float, ogd: float, omega_hat: float) -> float:
    """Kawahara et al. wave component B_W0_hat at zero speed [-]."""
    x1, x2, x3, x4, x5 = bd, cb, cm, 1.0 - ogd, omega_hat
    a11 = _poly(x2, [_poly(x1, [-0.002222, 0.040871, -0.286866, 0.599424]),
                     _poly(x1, [0.010185, -0.161176, 0.904989, -1.641389]),
                     _poly(x1, [-0.015422, 0.220371, -1.084987, 1.834167])])
    a12 = _poly(x2, [_poly(x1, [-0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327]),
                     _poly(x1, [0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778]),
                     _poly(x1, [-0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508]),
                     _poly(x1, [0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992])])
    a13 = _poly(x2, [_poly(x1, [0.192207, -2.787462, 12.507855, -14.764856]),
                     _poly(x1, [-0.350563, 5.222348, -23.974852, 29.007851]),
                     _poly(x1, [0.237096, -3.535062, 16.368376, -20.539908]),
                     _poly(x1, [-0.067119, 0.966362, -4.407535, 5.894703])])
    aa11 = _poly(x2, [_poly(x1, [17.945, -166.294, 489.799, -493.142]),
                      _poly(x1, [-25.507, 236.275, -698.683, 701.494]),
                      _poly(x1, [9.077, -84.332, 249.983, -250.787])])
    aa12 = _poly(x2, [_poly(x1, [-16.872, 156.399, -460.689, 463.848]),
                      _poly(x1, [24.015, -222.507, 658.027, -660.665]),
                      _poly(x1, [-8.56, 79.549, -235.827, 236.579])])
    aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0
    a1 = _poly(x4, [a11, a12, a13]) * aa1
    a2 = _poly(x4, [-1.402, 7.189, -10.993, 9.45])

    a3_cb = [
        [-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827],
        [61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938,
         4714.7918],
        [-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948,
         -10682.8619],
        [-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328,
         -4774.6414],
        [709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259, -457313.6939,
         46600.823],
        [-822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508, 538548.1194,
         -55751.1528],
        [299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393, -196679.7143,
         20467.0904],
    ]
    aa311 = (_poly(x2, [-17.102, 41.495, -33.234, 8.8007]) * x4
             + _poly(x2, [36.566, -89.203, 71.8, -18.108]))
    aa31 = _poly(x1, [-0.3767, 3.39, -10.356, 11.588]) * aa311
    aa32 = _poly(x1, [-0.0727, 0.7, -1.2818])
    xx4 = x4 - aa32
    aa3 = aa31 * (_poly(xx4, [-1.05584, 12.688, -63.70534, 172.84571, -274.05701, 257.68705,
                              -141.40915, 44.13177, -7.1654, 0.0])
                  + _poly(x1, [-0.0495, 0.4518, -0.61655]))
    a3 = _poly(x4, [_poly(x2, row) for row in a3_cb]) + aa3
    return a1 / x5 * math.exp(-a2 * (math.log(x5) - a3) ** 2 / 1.44)


def _eddy_hat_zero_speed(bd: float, cb: float, cm: float, ogd: float, omega_hat: float,
                         phi_a: float) -> float:
    """Kawahara et al. eddy component B_E0_hat at zero speed [-] (phi_a in rad)."""
    fe1 = (-0.0182 * cb + 0.0155) * (bd - 1.8) ** 3
    fe2 = _poly(cb, [-79.414, 215.695, -215.883, 93.894, -14.848])
    ae = fe1 + fe2
    be1 = ((3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd
           * ((0.9717 * cb**2 - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408))
    be2 = (0.25 * ogd + 0.95) * ogd + _poly(cb, [-219.2, 443.7, -283.3, 59.6])
    be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6
    cr = ae * math.exp(be1 + be2 * cm**be3)
    return 4.0 * omega_hat * phi_a / (3.0 * math.pi * cb * bd**3) * cr


def _bilge_keel_hat(bd: float, cb: float, cm: float, ogd: float, omega_hat: float,
                    phi_deg: float, lbk_l: float, bbk_b: float) -> float:
    """Kawahara et al. bilge-keel component B_BK_hat [-] (roll amplitude in degrees)."""
    fbk1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) ** 2 - 2.21 * cb + 2.632
    fbk2 = 0.00255 * phi_deg**2 + 0.122 * phi_deg + 0.4794
    fbk3 = ((-0.8913 * bbk_b**2 - 0.0733 * bbk_b) * lbk_l**2
            + (5.2857 * bbk_b**2 - 0.01185 * bbk_b + 0.00189) * lbk_l)
    abk = fbk1 * fbk2 * fbk3
    bbk1 = (5.0 * bbk_b + 0.3 * bd - 0.2 * lbk_l + 0.00125 * phi_deg**2 - 0.0425 * phi_deg
            - 1.86) * ogd
    bbk2 = -15.0 * bbk_b + 1.2 * cb - 0.1 * bd - 0.0657 * ogd**2 + 0.0586 * ogd + 1.6164
    bbk3 = 2.5 * ogd + 15.75
    return abk * math.exp(bbk1 + bbk2 * cm**bbk3) * omega_hat


def _wave_speed_factor(omega: float, speed: float, draft: float, g: float) -> float:
    """Ikeda's forward-speed factor B_W / B_W0 of the wave component [-]."""
    if speed == 0.0:
        return 1.0
    big_omega = speed * omega / g
    xi_d = omega**2 * draft / g
    a1 = 1.0 + xi_d**-1.2 * math.exp(-2.0 * xi_d)
    a2 = 0.5 + xi_d**-1.0 * math.exp(-2.0 * xi_d)
    return 0.5 * ((a2 + 1.0) + (a2 - 1.0) * math.tanh(20.0 * (big_omega - 0.3))
                  + (2.0 * a1 - a2 - 1.0) * math.exp(-150.0 * (big_omega - 0.25) ** 2))


def _lift_kappa(cm: float) -> float:
    """Ikeda's hull-lift coefficient kappa as a step function of Cm (ITTC 7.5-02-07-04.5)."""
    if cm <= 0.92:
        return 0.0
    if cm <= 0.97:
        return 0.1
    return 0.3


def ikeda_roll_damping(
    *,
    lpp: float,
    beam: float,
    draft: float,
    cb: float,
    cm: float,
    og: float,
    omega: float,
    phi_a: float,
    speed: float,
    bilge_keel_length: float = 0.0,
    bilge_keel_breadth: float = 0.0,
    rho: float = RHO_SEAWATER,
    nu: float = 1.19e-6,
    g: float = G,
    turbulent_friction: bool = False,
    allow_extrapolation: bool = False,
) -> RollDampingEstimate:
    """Equivalent linear roll damping of a hull by Ikeda's simplified method.

    Parameters
    ----------
    lpp : float
        Length between perpendiculars L [m].
    beam : float
        Moulded breadth B [m].
    draft : float
        Mean draught d [m].
    cb : float
        Block coefficient Cb = V / (L B d) [-].
    cm : float
        Midship section coefficient Cm = A_M / (B d) [-].
    og : float
        Distance from the calm waterline O down to the centre of gravity (roll axis) G [m];
        positive when G is below the waterline, negative when above (``og = draft - KG``).
    omega : float
        Roll frequency [rad/s] (normally the natural roll frequency).
    phi_a : float
        Roll amplitude [rad].
    speed : float
        Ship speed U [m/s], >= 0.
    bilge_keel_length : float, optional
        Length of each bilge keel lBK [m]; 0 (default) for no bilge keels.
    bilge_keel_breadth : float, optional
        Breadth (height) of each bilge keel bBK [m]; 0 (default) for no bilge keels.
    rho : float, optional
        Water density [kg/m^3] (default :data:`physics.constants.RHO_SEAWATER`).
    nu : float, optional
        Kinematic viscosity [m^2/s] (1.19e-6, sea water at 15 degC); enters only B_F.
    g : float, optional
        Gravitational acceleration [m/s^2] (default :data:`physics.constants.G`).
    turbulent_friction : bool, optional
        False (default): laminar C_f = 1.328 Rn^-0.5 as in Kawahara et al.; True: add Kato's
        turbulent term 0.014 Rn^-0.114 (Ikeda's original method, ITTC), better at full scale.
    allow_extrapolation : bool, optional
        False (default): raise ValueError when Cb, B/d, OG/d, Cm, lBK/Lpp, bBK/B or omega_hat
        lies outside the range of Kawahara et al. (see module docstring). True: evaluate the
        regressions anyway (results may be non-physical; a negative total still raises).

    Returns
    -------
    RollDampingEstimate
        Non-dimensional components, their sum and the dimensional B44 [N m s/rad].

    Raises
    ------
    ValueError
        For non-finite or non-positive dimensions, negative speed or bilge-keel size, a bilge
        keel with only one of length and breadth non-zero, an input outside the validity range
        (unless ``allow_extrapolation``), or a non-positive total damping.

    Warns
    -----
    RuntimeWarning
        When the eddy regression is negative and is clipped to zero.
    """
    lpp = _positive("lpp", lpp, "m")
    beam = _positive("beam", beam, "m")
    draft = _positive("draft", draft, "m")
    cb = _positive("cb", cb, "-")
    cm = _positive("cm", cm, "-")
    omega = _positive("omega", omega, "rad/s")
    phi_a = _positive("phi_a", phi_a, "rad")
    rho = _positive("rho", rho, "kg/m^3")
    nu = _positive("nu", nu, "m^2/s")
    g = _positive("g", g, "m/s^2")
    speed = _non_negative("speed", speed, "m/s")
    lbk = _non_negative("bilge_keel_length", bilge_keel_length, "m")
    bbk = _non_negative("bilge_keel_breadth", bilge_keel_breadth, "m")
    og = float(og)
    if not math.isfinite(og):
        raise ValueError(f"og = {og!r} m must be finite")
    if cb > 1.0 or cm > 1.0:
        raise ValueError(f"cb = {cb:g} and cm = {cm:g} (-) must not exceed 1")
    if phi_a >= 0.5 * math.pi:
        raise ValueError(f"phi_a = {phi_a:g} rad must be below pi/2")
    if (lbk > 0.0) != (bbk > 0.0):
        raise ValueError(
            f"bilge_keel_length = {lbk:g} m and bilge_keel_breadth = {bbk:g} m: give both "
            f"(bilge keels) or neither")
    has_bk = lbk > 0.0

    bd = beam / draft
    ogd = og / draft
    omega_hat = omega * math.sqrt(beam / (2.0 * g))
    lbk_l = lbk / lpp
    bbk_b = bbk / beam

    checks = [("cb", cb), ("beam/draft", bd), ("og/draft", ogd), ("cm", cm)]
    if has_bk:
        checks += [("bilge_keel_length/lpp", lbk_l), ("bilge_keel_breadth/beam", bbk_b)]
    for key, value in checks:
        lo, hi, unit, description = VALIDITY_RANGES[key]
        _require(key, value, unit, lo, hi, allow_extrapolation, description)
    lo, hi, unit, description = VALIDITY_RANGES["omega_hat"]
    _require("omega_hat", omega_hat, unit, lo, hi, allow_extrapolation, description,
             lo_open=True)

    volume = cb * lpp * beam * draft
    scale = rho * volume * beam**2 * math.sqrt(2.0 * g / beam)  # B44 = B44_hat * scale

    # Friction (Kato / Ikeda, with Kawahara's r_f and S_f), forward speed by Ikeda's factor.
    period = 2.0 * math.pi / omega
    r_f = draft * ((0.887 + 0.145 * cb) * (1.7 + cb * bd) - 2.0 * ogd) / math.pi
    s_f = lpp * (1.75 * draft + cb * beam)
    reynolds = 3.22 * r_f**2 * phi_a**2 / (period * nu)
    c_f = 1.328 * reynolds**-0.5
    if turbulent_friction:
        c_f += 0.014 * reynolds**-0.114
    b_f0 = 4.0 / (3.0 * math.pi) * rho * s_f * r_f**3 * phi_a * omega * c_f
    b_f = b_f0 * (1.0 + 4.1 * speed / (omega * lpp))

    # Wave.
    b_w_hat = (_wave_hat_zero_speed(bd, cb, cm, ogd, omega_hat)
               * _wave_speed_factor(omega, speed, draft, g))

    # Eddy.
    b_e_hat = _eddy_hat_zero_speed(bd, cb, cm, ogd, omega_hat, phi_a)
    if b_e_hat < 0.0:
        # The C_R regression changes sign near Cb ~ 0.84 (inside the stated range): the fit,
        # not the physics. Eddy damping cannot be negative; clip it and say so.
        warnings.warn(
            f"Kawahara eddy-damping regression is negative (B_E_hat = {b_e_hat:.3g}) at "
            f"cb = {cb:g}, beam/draft = {bd:.3g}, og/draft = {ogd:.3g}, cm = {cm:g}; "
            f"clipped to 0", RuntimeWarning, stacklevel=2)
        b_e_hat = 0.0
    if speed > 0.0:
        k2 = (0.04 * omega * lpp / speed) ** 2
        b_e_hat *= k2 / (1.0 + k2)

    # Hull lift.
    l_o, l_r = 0.3 * draft, 0.5 * draft
    k_n = 2.0 * math.pi * draft / lpp + _lift_kappa(cm) * (4.1 * beam / lpp - 0.045)
    b_l = (0.5 * rho * lpp * draft * speed * k_n * l_o * l_r
           * (1.0 - 1.4 * og / l_r + 0.7 * og**2 / (l_o * l_r)))

    # Bilge keels.
    b_bk_hat = (_bilge_keel_hat(bd, cb, cm, ogd, omega_hat, math.degrees(phi_a), lbk_l, bbk_b)
                if has_bk else 0.0)

    b_f_hat = b_f / scale
    b_l_hat = b_l / scale
    b44_hat = b_f_hat + b_w_hat + b_e_hat + b_l_hat + b_bk_hat
    if not b44_hat > 0.0:
        raise ValueError(
            f"non-positive total roll damping B44_hat = {b44_hat:.4g} (components F {b_f_hat:.3g},"
            f" W {b_w_hat:.3g}, E {b_e_hat:.3g}, L {b_l_hat:.3g}, BK {b_bk_hat:.3g}): the "
            f"regressions are being used outside their range")
    return RollDampingEstimate(
        b_f_hat=b_f_hat, b_w_hat=b_w_hat, b_e_hat=b_e_hat, b_l_hat=b_l_hat, b_bk_hat=b_bk_hat,
        b44_hat=b44_hat, b44=b44_hat * scale, scale=scale, omega=omega, omega_hat=omega_hat,
        phi_a=phi_a, speed=speed, volume=volume)


def fit_linear_quadratic(omega: float, phi_a: Sequence[float] | np.ndarray,
                         b44_eq: Sequence[float] | np.ndarray, *,
                         nonnegative: bool = False) -> LinearQuadraticFit:
    """Least-squares split of equivalent linear damping into linear and quadratic parts.

    Fits b44_eq(phi_a) ~= B1 + 8/(3 pi) omega phi_a B2 (unweighted, absolute residuals).
    The bilge-keel regression grows faster than linearly with phi_a (a cubic-like term), so
    over wide amplitude ranges at zero speed the unconstrained B1 can come out slightly
    negative; ``nonnegative=True`` constrains B1, B2 >= 0 (scipy.optimize.nnls).

    Parameters
    ----------
    omega : float
        Roll frequency at which ``b44_eq`` was evaluated [rad/s].
    phi_a : array_like
        Roll amplitudes [rad], at least two distinct values.
    b44_eq : array_like
        Equivalent linear damping at each amplitude [N m s/rad].
    nonnegative : bool, optional
        Constrain B1 >= 0 and B2 >= 0 (default False: ordinary least squares).

    Returns
    -------
    LinearQuadraticFit
        B1 [N m s/rad], B2 [N m s^2/rad^2] and the fit residual.
    """
    omega = _positive("omega", omega, "rad/s")
    phi = np.asarray(phi_a, dtype=float).ravel()
    b = np.asarray(b44_eq, dtype=float).ravel()
    if phi.shape != b.shape:
        raise ValueError(f"phi_a ({phi.size}) and b44_eq ({b.size}) must have the same length")
    if np.unique(phi).size < 2:
        raise ValueError("need at least two distinct roll amplitudes phi_a [rad] to fit B1, B2")
    design = np.column_stack([np.ones_like(phi), _EIGHT_OVER_THREE_PI * omega * phi])
    if nonnegative:
        (b1, b2), _ = nnls(design, b)
    else:
        (b1, b2), *_ = np.linalg.lstsq(design, b, rcond=None)
    resid = design @ np.array([b1, b2]) - b
    return LinearQuadraticFit(b1=float(b1), b2=float(b2), omega=omega, phi_a=phi, b44_eq=b,
                              max_rel_residual=float(np.max(np.abs(resid) / np.abs(b))))


def ikeda_roll_damping_lq(*, phi_a: Sequence[float] | np.ndarray, nonnegative: bool = False,
                          **hull) -> LinearQuadraticFit:
    """B1 and B2 of Ikeda's simplified method by least squares over roll amplitudes.

    Parameters
    ----------
    phi_a : array_like
        Roll amplitudes [rad] over which to fit (e.g. 5 to 25 degrees).
    nonnegative : bool, optional
        Constrain B1, B2 >= 0 (see :func:`fit_linear_quadratic`).
    **hull
        Every other keyword of :func:`ikeda_roll_damping` (lpp, beam, draft, cb, cm, og, omega,
        speed, bilge keels, rho, nu, g, turbulent_friction, allow_extrapolation).

    Returns
    -------
    LinearQuadraticFit
        See :func:`fit_linear_quadratic`.
    """
    phi = np.asarray(phi_a, dtype=float).ravel()
    b = np.array([ikeda_roll_damping(phi_a=float(p), **hull).b44 for p in phi])
    return fit_linear_quadratic(hull["omega"], phi, b, nonnegative=nonnegative)
