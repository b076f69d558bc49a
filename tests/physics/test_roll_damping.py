"""Ikeda's simplified roll damping (Kawahara et al. 2012): reference values and physics.

References
----------
[K] Kawahara, Maekawa & Ikeda (2012), J. Shipping and Ocean Engineering 2, 201-210, and the
    authors' program Roll_Damping.for (Osaka Prefecture University, 2009).
[RDE] M. Alexandersson, rolldecay-estimators (github.com/martinlarsalbert/rolldecay-estimators),
    tests/test_simplified_ikeda.py: B44_hat = 0.010156148773301035 for the standard hull of [K]
    (L/B = 6, B/d = 4, Cb = 0.65, Cm = 0.98, phi_a = 10 deg, bBK/B = 0.025, lBK/Lpp = 0.2),
    OG/d = -0.2, omega_hat = 0.6, Lpp = 300 m, nu = 1.14e-6 m^2/s, g = 9.81 m/s^2, zero speed.
    That implementation is a Python port of [K]'s program, itself checked there against
    P. Piehl's independent port over 1000 random hulls. [K] shows its comparisons with the
    original Ikeda method as figures only, so this is the tabulated number available.
[ITTC] ITTC 7.5-02-07-04.5 (2011) "Numerical estimation of roll damping", forward-speed
    corrections of Ikeda, Himeno & Tanaka (1978).
"""

import math
import warnings

import numpy as np
import pytest

from physics.constants import KNOT, RHO_SEAWATER, G
from physics.seakeeping.roll_damping import (
    VALIDITY_RANGES,
    fit_linear_quadratic,
    ikeda_roll_damping,
    ikeda_roll_damping_lq,
)

RHO = RHO_SEAWATER


def kawahara_standard(og_d=-0.2, omega_hat=0.6, lpp=300.0, bilge_keels=True, **over):
    """The standard hull of [K] as keyword arguments."""
    beam = lpp / 6.0
    draft = beam / 4.0
    kw = dict(lpp=lpp, beam=beam, draft=draft, cb=0.65, cm=0.98, og=og_d * draft,
              omega=omega_hat / math.sqrt(beam / (2 * G)), phi_a=math.radians(10.0), speed=0.0,
              nu=1.14e-6, g=G)
    if bilge_keels:
        kw.update(bilge_keel_length=0.2 * lpp, bilge_keel_breadth=0.025 * beam)
    kw.update(over)
    return kw


def ropax(**over):
    """The project's reference ro-pax (CG 5.595 m above the waterline: og = -5.595 m)."""
    kw = dict(lpp=180.0, beam=28.0, draft=6.6, cb=0.578, cm=0.975, og=6.6 - 12.195,
              omega=2 * math.pi / 17.5, phi_a=math.radians(10.0), speed=0.0,
              bilge_keel_length=0.25 * 180.0, bilge_keel_breadth=0.4, rho=RHO, g=G)
    kw.update(over)
    return kw


# ---------------------------------------------------------------------------------------------
# Published reference value


def test_reference_value_kawahara_standard_hull():
    # Reference [RDE]. Tolerance: relative 1e-8. Both sides evaluate the same closed-form
    # regressions in double precision; the only differences are rounding (the wave-component
    # polynomials in Cb have coefficients ~1e6 and cancel to O(1)). A wrong digit in any
    # coefficient of the wave (34 % of the total here), eddy (10 %) or bilge-keel (56 %)
    # formula moves the result by far more than 1e-8.
    r = ikeda_roll_damping(**kawahara_standard())
    assert r.b44_hat == pytest.approx(0.010156148773301035, rel=1e-8)
    assert r.b44_hat == pytest.approx(r.b_f_hat + r.b_w_hat + r.b_e_hat + r.b_l_hat + r.b_bk_hat,
                                      rel=1e-14)
    # every component contributes at this point, so the check covers all of them
    assert r.b_w_hat > 0.2 * r.b44_hat
    assert r.b_bk_hat > 0.4 * r.b44_hat
    assert r.b_e_hat > 0.05 * r.b44_hat
    assert r.b_l_hat == 0.0


def test_dimensional_b44_and_normalisation():
    # B44_hat = B44 / (rho V B^2) sqrt(B / 2g) with V = Cb L B d [K]; closed form, rel 1e-12.
    kw = ropax(speed=15 * KNOT)
    r = ikeda_roll_damping(**kw)
    vol = kw["cb"] * kw["lpp"] * kw["beam"] * kw["draft"]
    assert r.volume == pytest.approx(vol, rel=1e-14)
    assert r.b44 == pytest.approx(r.b44_hat * RHO * vol * kw["beam"] ** 2
                                  * math.sqrt(2 * G / kw["beam"]), rel=1e-12)
    assert r.omega_hat == pytest.approx(kw["omega"] * math.sqrt(kw["beam"] / (2 * G)), rel=1e-14)
    assert sum(r.components.values()) == pytest.approx(r.b44, rel=1e-12)


# ---------------------------------------------------------------------------------------------
# Friction: Reynolds-number and speed scaling


def test_friction_laminar_scales_with_sqrt_viscosity_and_not_with_amplitude():
    # C_f = 1.328 Rn^-0.5 with Rn ~ r_f^2 phi_a^2 omega / nu  =>  B_F ~ nu^0.5 and, since
    # B_F ~ phi_a C_f, independent of phi_a. Exact power laws: rel 1e-12.
    base = ikeda_roll_damping(**ropax())
    four_nu = ikeda_roll_damping(**ropax(nu=4 * 1.19e-6))
    assert four_nu.b_f_hat / base.b_f_hat == pytest.approx(2.0, rel=1e-12)
    big_phi = ikeda_roll_damping(**ropax(phi_a=math.radians(20.0)))
    assert big_phi.b_f_hat == pytest.approx(base.b_f_hat, rel=1e-12)
    # the other components do not depend on viscosity
    assert four_nu.b_w_hat == base.b_w_hat and four_nu.b_e_hat == base.b_e_hat


def test_friction_turbulent_term():
    # Kato: C_f = 1.328 Rn^-0.5 + 0.014 Rn^-0.114: larger, and weaker in nu than nu^0.5.
    lam = ikeda_roll_damping(**ropax())
    tur = ikeda_roll_damping(**ropax(turbulent_friction=True))
    tur4 = ikeda_roll_damping(**ropax(turbulent_friction=True, nu=4 * 1.19e-6))
    assert tur.b_f_hat > lam.b_f_hat
    assert 4**0.114 < tur4.b_f_hat / tur.b_f_hat < 2.0
    # the added part is exactly the 0.014 Rn^-0.114 term: ratio of the two C_f parts
    r_f = 6.6 * ((0.887 + 0.145 * 0.578) * (1.7 + 0.578 * 28 / 6.6) - 2 * (6.6 - 12.195) / 6.6
                 ) / math.pi
    rn = 3.22 * r_f**2 * math.radians(10.0) ** 2 / (17.5 * 1.19e-6)
    expected = 1 + 0.014 * rn**-0.114 / (1.328 * rn**-0.5)
    assert tur.b_f_hat / lam.b_f_hat == pytest.approx(expected, rel=1e-12)


def test_friction_froude_scaling_model_vs_ship():
    # Geometrically similar hulls at equal omega_hat and Froude number: every component except
    # friction is Froude-scaled, so its *_hat is identical (rel 1e-12); B_F_hat scales as
    # lambda^-0.75 (B_F ~ rho L^2 r_f^2 omega^0.5 nu^0.5 ~ lambda^3.75, scale ~ lambda^4.5).
    lam = 50.0
    ship = ropax(speed=15 * KNOT)
    model = dict(ship)
    for key in ("lpp", "beam", "draft", "og", "bilge_keel_length", "bilge_keel_breadth"):
        model[key] = ship[key] / lam
    model["omega"] = ship["omega"] * math.sqrt(lam)
    model["speed"] = ship["speed"] / math.sqrt(lam)
    rs, rm = ikeda_roll_damping(**ship), ikeda_roll_damping(**model)
    for name in ("b_w_hat", "b_e_hat", "b_l_hat", "b_bk_hat"):
        assert getattr(rm, name) == pytest.approx(getattr(rs, name), rel=1e-12), name
    assert rm.b_f_hat / rs.b_f_hat == pytest.approx(lam**0.75, rel=1e-10)


def test_friction_forward_speed_factor():
    # [ITTC]: B_F = B_F0 (1 + 4.1 U / (omega L)); rel 1e-12.
    kw = ropax()
    b0 = ikeda_roll_damping(**kw).b_f_hat
    for kn in (5.0, 15.0, 24.0):
        u = kn * KNOT
        b = ikeda_roll_damping(**ropax(speed=u)).b_f_hat
        assert b / b0 == pytest.approx(1 + 4.1 * u / (kw["omega"] * kw["lpp"]), rel=1e-12)


# ---------------------------------------------------------------------------------------------
# Lift, eddy and wave at forward speed


def test_lift_zero_at_rest_linear_in_speed_and_hand_value():
    assert ikeda_roll_damping(**ropax(speed=0.0)).b_l_hat == 0.0
    b1 = ikeda_roll_damping(**ropax(speed=6.0)).b_l_hat
    b2 = ikeda_roll_damping(**ropax(speed=12.0)).b_l_hat
    assert b1 > 0.0
    assert b2 == pytest.approx(2.0 * b1, rel=1e-12)
    # [ITTC] B_L = rho/2 L d U k_N l_O l_R (1 - 1.4 OG/l_R + 0.7 OG^2/(l_O l_R)),
    # k_N = 2 pi d / L + kappa (4.1 B / L - 0.045), kappa = 0.1 for 0.92 < Cm <= 0.97,
    # l_O = 0.3 d, l_R = 0.5 d; hand evaluation, rel 1e-12. OG/d = -0.5 (G above WL).
    lpp, beam, d, u = 150.0, 25.0, 8.0, 8.0
    kw = dict(lpp=lpp, beam=beam, draft=d, cb=0.6, cm=0.95, og=-0.5 * d, omega=0.4, phi_a=0.1,
              speed=u)
    r = ikeda_roll_damping(**kw)
    k_n = 2 * math.pi * d / lpp + 0.1 * (4.1 * beam / lpp - 0.045)
    b_l = 0.5 * RHO * lpp * d * u * k_n * (0.3 * d) * (0.5 * d) * (1 + 1.4 + 0.7 * 0.25 / 0.15)
    assert r.components["L"] == pytest.approx(b_l, rel=1e-12)
    # a CG higher above the waterline lengthens both lever arms: more lift damping
    high = ikeda_roll_damping(**{**kw, "og": -1.0 * d})
    low = ikeda_roll_damping(**{**kw, "og": 0.1 * d})
    assert high.b_l_hat > r.b_l_hat > low.b_l_hat


def test_eddy_decreases_with_speed_by_ikeda_factor():
    # [ITTC]: B_E = B_E0 (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U; rel 1e-12.
    kw = ropax()
    b0 = ikeda_roll_damping(**kw).b_e_hat
    prev = b0
    for kn in (2.0, 5.0, 10.0, 15.0, 24.0):
        u = kn * KNOT
        b = ikeda_roll_damping(**ropax(speed=u)).b_e_hat
        k = kw["omega"] * kw["lpp"] / u
        assert b / b0 == pytest.approx((0.04 * k) ** 2 / (1 + (0.04 * k) ** 2), rel=1e-12)
        assert 0.0 < b < prev
        prev = b


def test_wave_speed_factor_limits():
    # [ITTC] factor 0.5[(A2+1) + (A2-1) tanh(20(Om-0.3)) + (2A1-A2-1) exp(-150(Om-0.25)^2)],
    # Om = U omega / g, xi_d = omega^2 d / g, A1 = 1 + xi_d^-1.2 exp(-2 xi_d),
    # A2 = 0.5 + xi_d^-1 exp(-2 xi_d): hand evaluation at the hump Om = 0.25 (rel 1e-12);
    # -> A2 for Om >> 0.3 (rel 1e-9); -> 1 as Om -> 0 (to the formula's own tanh(-6) and
    # exp(-9.4) residuals, about 3e-4 here).
    kw = kawahara_standard()
    b0 = ikeda_roll_damping(**kw).b_w_hat
    om, d = kw["omega"], kw["draft"]
    xi = om**2 * d / G
    a1 = 1.0 + xi**-1.2 * math.exp(-2 * xi)
    a2 = 0.5 + math.exp(-2 * xi) / xi
    hump = ikeda_roll_damping(**{**kw, "speed": 0.25 * G / om}).b_w_hat
    expected = 0.5 * ((a2 + 1) + (a2 - 1) * math.tanh(20 * (0.25 - 0.3)) + (2 * a1 - a2 - 1))
    assert hump / b0 == pytest.approx(expected, rel=1e-12)
    assert expected > 2.0  # forward speed raises the wave damping a lot at the hump
    fast = ikeda_roll_damping(**{**kw, "speed": 1.0 * G / om}).b_w_hat
    assert fast / b0 == pytest.approx(a2, rel=1e-9)
    slow = ikeda_roll_damping(**{**kw, "speed": 1e-4}).b_w_hat
    assert slow / b0 == pytest.approx(1.0, abs=1e-3)


# ---------------------------------------------------------------------------------------------
# Bilge keels and positivity


def test_bilge_keel_component_zero_without_positive_with_and_growing():
    bare = ikeda_roll_damping(**kawahara_standard(bilge_keels=False))
    assert bare.b_bk_hat == 0.0
    with_bk = ikeda_roll_damping(**kawahara_standard())
    assert with_bk.b_bk_hat > 0.0
    assert with_bk.b44_hat == pytest.approx(bare.b44_hat + with_bk.b_bk_hat, rel=1e-12)
    beam, lpp = 50.0, 300.0
    by_breadth = [ikeda_roll_damping(**kawahara_standard(bilge_keel_breadth=b * beam)).b_bk_hat
                  for b in np.linspace(0.01, 0.06, 6)]
    by_length = [ikeda_roll_damping(**kawahara_standard(bilge_keel_length=f * lpp)).b_bk_hat
                 for f in np.linspace(0.05, 0.4, 8)]
    assert np.all(np.diff(by_breadth) > 0) and np.all(np.diff(by_length) > 0)
    # and its equivalent linear value grows strongly with roll amplitude (mostly quadratic
    # damping: x4 amplitude gives x3.5 here)
    a = ikeda_roll_damping(**kawahara_standard(phi_a=math.radians(5))).b_bk_hat
    b = ikeda_roll_damping(**kawahara_standard(phi_a=math.radians(20))).b_bk_hat
    assert 3.0 * a < b < 4.5 * a


def test_total_and_components_positive_over_validity_range():
    rng = np.random.default_rng(12345)
    n_clipped = 0
    for _ in range(1500):
        lpp = 150.0
        beam = lpp / rng.uniform(4.0, 8.0)
        draft = beam / rng.uniform(2.5, 4.5)
        bk = rng.random() < 0.7
        kw = dict(lpp=lpp, beam=beam, draft=draft, cb=rng.uniform(0.5, 0.85),
                  cm=rng.uniform(0.9, 0.99), og=rng.uniform(-1.5, 0.2) * draft,
                  omega=rng.uniform(0.05, 1.0) / math.sqrt(beam / (2 * G)),
                  phi_a=math.radians(rng.uniform(1.0, 30.0)),
                  speed=rng.uniform(0.0, 0.3) * math.sqrt(G * lpp),
                  bilge_keel_length=rng.uniform(0.05, 0.4) * lpp if bk else 0.0,
                  bilge_keel_breadth=rng.uniform(0.01, 0.06) * beam if bk else 0.0)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            r = ikeda_roll_damping(**kw)
        n_clipped += bool(caught)
        assert r.b44_hat > 0.0 and r.b44 > 0.0
        assert min(r.components_hat.values()) >= 0.0
        assert (r.b_bk_hat > 0.0) == bk
    assert n_clipped < 100  # clipping only near Cb = 0.85


def test_negative_eddy_regression_is_clipped_with_warning():
    # The C_R regression of [K] changes sign at Cb ~ 0.843 (B/d = 3.5): at Cb = 0.85 it is
    # negative; the module clips B_E to 0 and warns.
    kw = kawahara_standard(cb=0.85, bilge_keels=True)
    with pytest.warns(RuntimeWarning, match="eddy"):
        r = ikeda_roll_damping(**kw)
    assert r.b_e_hat == 0.0 and r.b44_hat > 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert ikeda_roll_damping(**kawahara_standard(cb=0.83)).b_e_hat > 0.0


# ---------------------------------------------------------------------------------------------
# Validity range and input errors


@pytest.mark.parametrize("over, name, unit", [
    (dict(cb=0.45), "cb", "-"),
    (dict(cb=0.9), "cb", "-"),
    (dict(cm=0.85), "cm", "-"),
    (dict(cm=0.995), "cm", "-"),
    (dict(draft=50.0 / 2.2), "beam/draft", "-"),
    (dict(draft=50.0 / 4.8), "beam/draft", "-"),
    (dict(og=-1.6 * 12.5), "og/draft", "-"),
    (dict(og=0.3 * 12.5), "og/draft", "-"),
    (dict(bilge_keel_length=0.02 * 300), "bilge_keel_length/lpp", "-"),
    (dict(bilge_keel_length=0.45 * 300), "bilge_keel_length/lpp", "-"),
    (dict(bilge_keel_breadth=0.005 * 50), "bilge_keel_breadth/beam", "-"),
    (dict(bilge_keel_breadth=0.07 * 50), "bilge_keel_breadth/beam", "-"),
    (dict(omega=1.1 / math.sqrt(50 / (2 * G))), "omega_hat", "-"),
])
def test_out_of_range_raises_and_extrapolation_relaxes(over, name, unit):
    kw = kawahara_standard(**over)
    with pytest.raises(ValueError) as err:
        ikeda_roll_damping(**kw)
    msg = str(err.value)
    lo, hi, _, _ = VALIDITY_RANGES[name]
    assert msg.startswith(name + " = ")
    assert f"{lo:g}, {hi:g}]" in msg and unit in msg and "allow_extrapolation" in msg
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        r = ikeda_roll_damping(**kw, allow_extrapolation=True)
    assert math.isfinite(r.b44)


def test_range_edges_are_accepted():
    # inclusive bounds: B/d = 2.5 and 4.5, OG/d = -1.5 and 0.2, omega_hat = 1.0
    for over in (dict(draft=20.0), dict(draft=50.0 / 4.5), dict(og=-1.5 * 12.5),
                 dict(og=0.2 * 12.5), dict(omega_hat=1.0)):
        assert ikeda_roll_damping(**kawahara_standard(**over)).b44_hat > 0.0


@pytest.mark.parametrize("over, fragment", [
    (dict(speed=-1.0), "speed"),
    (dict(lpp=0.0), "lpp"),
    (dict(beam=float("nan")), "beam"),
    (dict(omega=-0.1), "omega"),
    (dict(phi_a=0.0), "phi_a"),
    (dict(phi_a=1.6), "phi_a"),
    (dict(og=float("inf")), "og"),
    (dict(bilge_keel_breadth=0.0), "bilge_keel"),
    (dict(bilge_keel_length=-1.0), "bilge_keel_length"),
    (dict(cb=1.2), "cb"),
])
def test_bad_inputs_raise_even_with_extrapolation(over, fragment):
    with pytest.raises(ValueError, match=fragment):
        ikeda_roll_damping(**ropax(**over), allow_extrapolation=True)


# ---------------------------------------------------------------------------------------------
# Linear + quadratic split


def test_fit_recovers_exact_b1_b2():
    omega, b1, b2 = 0.4, 3.0e6, 2.0e8
    phi = np.radians(np.linspace(2, 30, 9))
    fit = fit_linear_quadratic(omega, phi, b1 + 8 / (3 * math.pi) * omega * phi * b2)
    assert fit.b1 == pytest.approx(b1, rel=1e-10)
    assert fit.b2 == pytest.approx(b2, rel=1e-10)
    assert fit.max_rel_residual < 1e-12
    nn = fit_linear_quadratic(omega, phi, b1 + 8 / (3 * math.pi) * omega * phi * b2,
                              nonnegative=True)
    assert nn.b1 == pytest.approx(b1, rel=1e-8) and nn.b2 == pytest.approx(b2, rel=1e-8)
    with pytest.raises(ValueError):
        fit_linear_quadratic(omega, [0.1, 0.1], [1.0, 1.0])


def test_fit_of_bare_hull_is_exact_split():
    # Without bilge keels (laminar friction): B_F, B_W, B_L do not depend on phi_a and B_E is
    # proportional to phi_a, so the split is exact: B1 = B_F + B_W + B_L and
    # B2 = B_E / (8/(3 pi) omega phi_a). rel 1e-9.
    kw = ropax(speed=15 * KNOT, bilge_keel_length=0.0, bilge_keel_breadth=0.0)
    kw.pop("phi_a")
    phi = np.radians(np.arange(5.0, 26.0, 5.0))
    fit = ikeda_roll_damping_lq(phi_a=phi, **kw)
    r = ikeda_roll_damping(phi_a=phi[2], **kw)
    c = r.components
    assert fit.b1 == pytest.approx(c["F"] + c["W"] + c["L"], rel=1e-9)
    assert fit.b2 == pytest.approx(c["E"] / (8 / (3 * math.pi) * kw["omega"] * phi[2]),
                                   rel=1e-9)
    assert fit.max_rel_residual < 1e-9
    assert np.allclose(fit.equivalent(phi), fit.b44_eq, rtol=1e-9)


# ---------------------------------------------------------------------------------------------
# Reference ro-pax: printed table and sanity bounds


def test_reference_ropax_estimate(capsys):
    volume, gm = 19242.0, 1.60
    mass = RHO * volume
    c44 = RHO * G * volume * gm
    i44 = mass * (0.37 * 28.0) ** 2  # I44 + A44, total roll radius of gyration 0.37 B (assumed)
    crit = 2.0 * math.sqrt(c44 * i44)
    phis = np.radians(np.arange(5.0, 26.0, 1.0))
    lines = []
    zeta10 = []
    for kn in (0.0, 15.0, 24.0):
        u = kn * KNOT
        for deg in (5, 10, 15, 20, 25):
            r = ikeda_roll_damping(**ropax(speed=u, phi_a=math.radians(deg)))
            lines.append(
                f"{kn:4.0f} kn {deg:3d} deg  F {r.b_f_hat:.5f} W {r.b_w_hat:.5f} "
                f"E {r.b_e_hat:.5f} L {r.b_l_hat:.5f} BK {r.b_bk_hat:.5f}  "
                f"B44_hat {r.b44_hat:.5f}  B44 {r.b44:.4e} N m s  zeta {r.b44 / crit:.4f}")
            if deg == 10:
                zeta10.append(r.b44 / crit)
            assert 0.0 < r.b44 / crit < 0.3
        kw = ropax(speed=u)
        kw.pop("phi_a")
        fit = ikeda_roll_damping_lq(phi_a=phis, **kw)
        nn = ikeda_roll_damping_lq(phi_a=phis, nonnegative=True, **kw)
        lines.append(f"     fit 5-25 deg: B1 {fit.b1:.4e} N m s  B2 {fit.b2:.4e} N m s^2  "
                     f"zeta1 {fit.b1 / crit:.4f}  b2 {fit.b2 / i44:.4f} 1/rad  "
                     f"(max rel. residual {fit.max_rel_residual:.1%}); B1,B2>=0: "
                     f"zeta1 {nn.b1 / crit:.4f} b2 {nn.b2 / i44:.4f} 1/rad")
        assert fit.max_rel_residual < 0.1
        assert fit.b2 > 0.0
    with capsys.disabled():
        print("\nreference ro-pax (I44+A44 = m (0.37 B)^2):\n" + "\n".join(lines))
    # damping grows with speed (lift) at fixed amplitude
    assert zeta10[0] < zeta10[1] < zeta10[2]
