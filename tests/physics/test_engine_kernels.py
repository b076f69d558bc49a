"""Engine kernels against slow, obviously-correct references (NumPy / SciPy / plain Python)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp
from scipy.interpolate import RegularGridInterpolator

from physics.constants import RPM
from physics.engine import layout as L
from physics.engine import turbomaps
from physics.engine.cycle_kernels import (
    _burn,
    _crank_step,
    _latch,
    _wiebe,
    engine_cycle_advance,
    orifice_flow,
    turbocharger_step,
)
from physics.engine.gas import T_REF_U, gas_cp, gas_h, gas_r, gas_t_from_h, gas_t_from_u, gas_u
from physics.engine.meanvalue_kernels import mv_maps_at
from physics.engine.model import Engine, load_engine_config
from physics.engine.tables import PSI_GAMMA


@pytest.fixture(scope="module")
def cfg():
    return load_engine_config()


@pytest.fixture(scope="module")
def engine(cfg):
    return Engine.from_config(cfg)


# ------------------------------------------------------------------ gas properties
def _cp_ref(t, x):
    # linear fits of the module docstring, written out again
    return (956.0 + 0.155 * t) * (1 - x) + (1010.0 + 0.19 * t) * x


@pytest.mark.parametrize("x", [0.0, 0.4, 1.0])
@pytest.mark.parametrize("t", [300.0, 800.0, 1900.0])
def test_gas_energy_is_integral_of_cv(t, x):
    r = 287.05 * (1 - x) + 288.3 * x
    u_ref = quad(lambda tt: _cp_ref(tt, x) - r, T_REF_U, t)[0]
    assert gas_u(t, x) == pytest.approx(u_ref, rel=1e-10, abs=1e-6)
    assert gas_h(t, x) == pytest.approx(u_ref + r * t, rel=1e-10)
    assert gas_r(x) == pytest.approx(r)
    # inverses to round-off
    assert gas_t_from_u(u_ref, x) == pytest.approx(t, rel=1e-10)
    assert gas_t_from_h(u_ref + r * t, x) == pytest.approx(t, rel=1e-10)


@pytest.mark.parametrize("x", [0.0, 0.3, 1.0])
def test_gas_cp_kernel_is_the_documented_fit(x):
    # the fit the energy integral above is checked against is the kernel's own cp
    for t in (300.0, 1000.0, 2000.0):
        assert gas_cp(t, x) == pytest.approx(_cp_ref(t, x), rel=1e-14)


# standard dry-air cp [J/(kg K)]; the kernel (956 + 0.155 T) is measured at -0.25, +0.39,
# +0.34, -0.19, -1.73 and -2.63 % of these: within the documented 3 %
AIR_CP_TABLE = ((300.0, 1005.0), (400.0, 1014.0), (500.0, 1030.0), (600.0, 1051.0),
                (800.0, 1099.0), (1000.0, 1141.0))


@pytest.mark.parametrize("t, cp", AIR_CP_TABLE)
def test_gas_cp_of_air_against_tables(t, cp):
    assert abs(gas_cp(t, 0.0) / cp - 1.0) < 0.03


# stoichiometric diesel products (CO2, H2O, N2 of C12H23 + air), JANAF [J/(kg K)]; the kernel
# (1010 + 0.19 T) is measured at -5.66 % (1000 K) and -5.47 % (1500 K): the documented 6 %
# (physics.engine.gas), which the engine's calibration absorbs
BURNT_CP_TABLE = ((1000.0, 1272.0), (1500.0, 1370.0))


@pytest.mark.parametrize("t, cp", BURNT_CP_TABLE)
def test_gas_cp_of_burnt_gas_against_products(t, cp):
    dev = gas_cp(t, 1.0) / cp - 1.0
    assert abs(dev) < 0.06
    assert dev < 0.0  # low, as documented
    # a mixture is the mass-weighted mean of the two
    assert gas_cp(t, 0.25) == pytest.approx(0.75 * gas_cp(t, 0.0) + 0.25 * gas_cp(t, 1.0),
                                            rel=1e-14)


# ------------------------------------------------------------------ orifice flow
@pytest.mark.parametrize("ratio", [0.2, 0.5, 0.8, 0.95])
def test_orifice_flow_against_formula(engine, ratio):
    g = PSI_GAMMA
    p_up, t_up, r = 3.0e5, 700.0, 287.0
    rc = (2 / (g + 1)) ** (g / (g - 1))
    rr = max(ratio, rc)
    psi = math.sqrt(2 * g / (g - 1) * (rr ** (2 / g) - rr ** ((g + 1) / g)))
    ref = 0.01 * p_up / math.sqrt(r * t_up) * psi
    # table of 801 points, linear: 0.2 % near r = 0.95 (steep sqrt), better elsewhere
    assert orifice_flow(engine.params, 0.01, p_up, t_up, r, ratio * p_up) == pytest.approx(
        ref, rel=2e-3)


# ------------------------------------------------------------------ turbomachinery maps
def test_compressor_point_against_scipy_interpolation(engine):
    p = engine.params
    n, h = turbomaps.compressor_grid()
    flow = p[L.T_C_FLOW:L.T_C_FLOW + L.N_CN * L.N_CH].reshape(L.N_CN, L.N_CH)
    eta = p[L.T_C_ETA:L.T_C_ETA + L.N_CN * L.N_CH].reshape(L.N_CN, L.N_CH)
    fi = RegularGridInterpolator((n, h), flow)
    ei = RegularGridInterpolator((n, h), eta)
    rng = np.random.default_rng(1)
    for _ in range(20):
        omega = rng.uniform(0.4, 1.1) * p[L.P_C_SPEED_D]
        pr = rng.uniform(1.2, 4.5)
        t_in = 298.0
        mdot, t_out, e, _, mcorr, _ = turbomaps.compressor_point(p, 1.0e5, t_in, pr * 1.0e5,
                                                                  omega)
        head = pr ** turbomaps.K_COMP - 1.0
        nn = omega / math.sqrt(t_in / 288.15) / p[L.P_C_SPEED_D]
        # the table's head coefficient, held at the table's edge beyond it (as the kernel)
        pt = [[nn, min(head / p[L.P_C_HEAD_D] / nn**2, L.CH_1)]]
        assert mcorr == pytest.approx(float(fi(pt)[0]) * p[L.P_C_FLOW_D], rel=1e-9, abs=1e-9)
        e_ref = float(ei(pt)[0]) * p[L.P_C_ETA_MAX]
        assert e == pytest.approx(e_ref, rel=1e-9)
        assert t_out == pytest.approx(t_in * (1 + head / e_ref), rel=1e-9)
        assert mdot == pytest.approx(mcorr * (1e5 / 101325.0) / math.sqrt(t_in / 288.15),
                                     rel=1e-12)


def test_turbine_point_against_scipy_interpolation(engine):
    p = engine.params
    n, prs = turbomaps.turbine_grid()
    flow = p[L.T_T_FLOW:L.T_T_FLOW + L.N_TN * L.N_TP].reshape(L.N_TN, L.N_TP)
    fi = RegularGridInterpolator((n, prs), flow)
    for pr, t_in, rpm in ((1.5, 700.0, 8000.0), (3.0, 800.0, 14000.0), (2.2, 650.0, 11000.0)):
        omega = rpm * RPM
        mdot, drop, _ = turbomaps.turbine_point(p, pr * 1.03e5, t_in, 1.03e5, omega)
        nn = omega / math.sqrt(t_in / 288.15) / p[L.P_T_SPEED_D]
        ref = float(fi([[nn, pr]])[0]) * p[L.P_T_FLOW_D] * (pr * 1.03e5 / 101325.0) / math.sqrt(
            t_in / 288.15)
        assert mdot == pytest.approx(ref, rel=1e-9)
        assert drop == pytest.approx(1 - pr ** -turbomaps.KG_TURB, rel=1e-12)


def _h_ref(t, x):
    """Sensible enthalpy [J/kg]: integral of cv from T_REF_U (quadrature) plus R T."""
    r = 287.05 * (1 - x) + 288.3 * x
    return quad(lambda tt: _cp_ref(tt, x) - r, T_REF_U, t, epsabs=0.0, epsrel=1e-13)[0] + r * t


def _reference_turbocharger_step(p, omega, dt, p_im, t_im, p_em, t_em, x_em, fr_em):
    """NumPy/SciPy turbocharger step: map points, cooler, powers, shaft; returns the changes."""
    p_amb, t_amb = p[L.P_P_AMB], p[L.P_T_AMB]
    n, h = turbomaps.compressor_grid()
    cflow = RegularGridInterpolator(
        (n, h), p[L.T_C_FLOW:L.T_C_FLOW + L.N_CN * L.N_CH].reshape(L.N_CN, L.N_CH))
    ceta = RegularGridInterpolator(
        (n, h), p[L.T_C_ETA:L.T_C_ETA + L.N_CN * L.N_CH].reshape(L.N_CN, L.N_CH))
    theta = math.sqrt(t_amb / 288.15)
    head = (p_im / p_amb) ** (0.4 / 1.4) - 1.0
    n_c = omega / theta / p[L.P_C_SPEED_D]
    pt_c = [[n_c, min(head / p[L.P_C_HEAD_D] / max(n_c, L.CN_0) ** 2, L.CH_1)]]
    mc = float(cflow(pt_c)[0]) * p[L.P_C_FLOW_D] * (p_amb / 101325.0) / theta
    t2 = t_amb * (1.0 + head / (float(ceta(pt_c)[0]) * p[L.P_C_ETA_MAX]))
    t_ic = t2 - p[L.P_IC_EFF] * (t2 - p[L.P_T_COOL])
    nt, prs = turbomaps.turbine_grid()
    tflow = RegularGridInterpolator(
        (nt, prs), p[L.T_T_FLOW:L.T_T_FLOW + L.N_TN * L.N_TP].reshape(L.N_TN, L.N_TP))
    teta = RegularGridInterpolator(
        (nt, prs), p[L.T_T_ETA:L.T_T_ETA + L.N_TN * L.N_TP].reshape(L.N_TN, L.N_TP))
    p_out = p_amb + p[L.P_P_BACK]
    pr_t = p_em / p_out
    theta_t = math.sqrt(t_em / 288.15)
    pt_t = [[omega / theta_t / p[L.P_T_SPEED_D], pr_t]]
    mt = float(tflow(pt_t)[0]) * p[L.P_T_FLOW_D] * (p_em / 101325.0) / theta_t
    eta_t = float(teta(pt_t)[0]) * p[L.P_T_ETA_MAX]
    t_out = t_em * (1.0 - eta_t * (1.0 - pr_t ** (-0.333 / 1.333)))
    h1, h2, h_ic = _h_ref(t_amb, 0.0), _h_ref(t2, 0.0), _h_ref(t_ic, 0.0)
    h_em, h_out = _h_ref(t_em, x_em), _h_ref(t_out, x_em)
    pc = mc * (h2 - h1)
    pt = mt * (h_em - h_out)
    eta_m = p[L.P_ETA_TC_MECH]
    # J omega domega/dt = eta_m P_t - P_c, integrated as kinetic energy over dt
    w2 = omega**2 + 2.0 * (eta_m * pt - pc) * dt / p[L.P_J_TC]
    d = {L.S_IM_M: mc * dt, L.S_IM_U: mc * h_ic * dt, L.S_EM_M: -mt * dt,
         L.S_EM_U: -mt * h_em * dt, L.S_EM_F: -mt * fr_em * dt,
         L.S_TC_OMEGA: math.sqrt(w2) if w2 > 1.0 else 1.0}
    a = L.S_ACC
    d.update({a + L.A_AIR_MASS: mc * dt, a + L.A_AIR_ENTH: mc * h1 * dt,
              a + L.A_IC_HEAT: mc * (h2 - h_ic) * dt, a + L.A_COMP_WORK: pc * dt,
              a + L.A_TURB_WORK: pt * dt, a + L.A_TC_LOSS: (1.0 - eta_m) * pt * dt,
              a + L.A_EXH_MASS: mt * dt, a + L.A_EXH_ENTH: mt * h_out * dt})
    return d, mc, mt, pc, pt


@pytest.mark.parametrize("rpm, p_im, t_im, p_em, t_em, x_em, dt", [
    (15000.0, 4.0e5, 318.0, 3.6e5, 760.0, 0.38, 1.0e-3),   # near MCR
    (9000.0, 1.8e5, 310.0, 1.6e5, 690.0, 0.45, 5.0e-3),    # part load
    (12000.0, 3.0e5, 315.0, 3.3e5, 820.0, 0.60, 2.0e-3),   # turbine power > compressor's
    (16500.0, 1.2e5, 305.0, 2.0e5, 650.0, 0.30, 1.0e-2),   # over-speed, low delivery head
])
def test_turbocharger_step_against_numpy_reference(engine, rpm, p_im, t_im, p_em, t_em, x_em,
                                                   dt):
    """Compressor and turbine powers, cooler, receiver fluxes and the shaft update."""
    p = engine.params
    omega = rpm * RPM
    fr_em = x_em / (1.0 + p[L.P_AFR_ST])
    state = np.zeros(engine.n_states)  # the step adds to the receivers: zero shows the change
    state[L.S_TC_OMEGA] = omega
    mc, mt = turbocharger_step(p, state, dt, p_im, t_im, p_em, t_em, x_em, fr_em)
    ref, mc_ref, mt_ref, pc, pt = _reference_turbocharger_step(p, omega, dt, p_im, t_im, p_em,
                                                               t_em, x_em, fr_em)
    assert mc > 0.0 and mt > 0.0 and pc > 0.0 and pt > 0.0
    assert mc == pytest.approx(mc_ref, rel=1e-12)
    assert mt == pytest.approx(mt_ref, rel=1e-12)
    for i, v in ref.items():
        assert state[i] == pytest.approx(v, rel=1e-12), i
    # the shaft really moved, and by the net power
    assert abs(state[L.S_TC_OMEGA] - omega) > 1e-9 * omega
    assert (state[L.S_TC_OMEGA] > omega) == (p[L.P_ETA_TC_MECH] * pt > pc)
    untouched = np.ones(state.size, dtype=bool)
    untouched[list(ref)] = False
    assert not state[untouched].any()


def test_turbocharger_step_without_turbine_flow_keeps_the_speed_floor(engine):
    """Exhaust below the turbine outlet pressure: no turbine flow, and the rotor, braked by the
    compressor alone, stops at the 1 rad/s floor instead of a negative kinetic energy."""
    p = engine.params
    state = np.zeros(engine.n_states)
    state[L.S_TC_OMEGA] = 2.0
    mc, mt = turbocharger_step(p, state, 1.0, 1.05e5, 315.0, 0.9e5, 700.0, 0.4, 0.02)
    assert mt == 0.0 and state[L.S_EM_M] == 0.0 and state[L.S_ACC + L.A_TURB_WORK] == 0.0
    assert mc > 0.0 and state[L.S_ACC + L.A_COMP_WORK] > 0.5 * p[L.P_J_TC] * 2.0**2
    assert state[L.S_TC_OMEGA] == 1.0


def test_generic_compressor_map_passes_design_point():
    flow, _, k = turbomaps.generic_compressor_map()
    n, h = turbomaps.compressor_grid()
    f = RegularGridInterpolator((n, h), flow)
    assert float(f([[1.0, 1.0]])[0]) == pytest.approx(1.0, abs=0.02)  # grid interpolation
    phi_s = turbomaps.surge_flows(flow, k)
    # surge flow grows with speed and lies left of the design point at design speed
    assert np.all(np.diff(phi_s) > 0)
    assert 0.6 < np.interp(1.0, n, phi_s) < 0.85


# ------------------------------------------------------------------ mean-value maps
def test_mv_maps_against_scipy_interpolation(engine):
    from physics.engine.mapgen import map_grid

    p = engine.params
    assert p[L.P_MV_OK] == 1.0
    axes = map_grid()
    shape = (L.N_MV_N, L.N_MV_F, L.N_MV_P, L.N_MV_R)
    tabs = [RegularGridInterpolator(axes, p[o:o + L.N_MV].reshape(shape))
            for o in (L.T_MV_ETAV, L.T_MV_IMEP, L.T_MV_TEXH)]
    rng = np.random.default_rng(2)
    for _ in range(30):
        pt = [rng.uniform(a[0], a[-1]) for a in axes]
        got = mv_maps_at(p, *pt)
        for g, tab in zip(got, tabs, strict=True):
            assert g == pytest.approx(float(tab([pt])[0]), rel=1e-10, abs=1e-9)


# ------------------------------------------------------------------ table reads stay in bounds
@pytest.mark.parametrize("f_rel", [0.0, 0.4, 1.0, 1.6, 95.0, 400.0, -150.0])
def test_start_of_combustion_wraps_into_one_cycle(engine, f_rel):
    """The latched start lies in 0..720 deg for any fuel, and the burn reads only the tables.

    The first four are valid loads (unchanged: +720 when negative, else as is); 95 and 400 x
    rated fuel put the raw start beyond 720 deg, -150 x below -720 deg.
    """
    p = engine.params
    b = L.S_CYL
    state = np.zeros(engine.n_states)
    fuel = f_rel * p[L.P_MF_RATED]
    _latch(p, state, b, 1.0, 0.0, 3.0e5, 400.0, fuel)
    raw = p[L.P_SOC] + p[L.P_SOC_RETARD] * f_rel
    soc = state[b + L.C_SOC]
    assert 0.0 <= soc <= 720.0
    assert soc == pytest.approx(raw % 720.0, abs=1e-9)
    if abs(raw) < 720.0:
        assert soc == (raw + 720.0 if raw < 0.0 else raw)  # bit for bit the old rule
    burnt = [_burn(p, state, b, idx) for idx in range(720)]
    assert all(math.isfinite(d) and d >= 0.0 for d in burnt)
    assert sum(burnt) <= max(fuel, 0.0) * (1.0 + 1e-12)
    if 0.0 < f_rel <= 1.6:
        # the whole charge burns, the share between a start that falls between crank steps
        # and the next whole degree included (an earlier truncation lost up to 0.6 % of the charge)
        assert sum(burnt) == pytest.approx(fuel, rel=1e-12)
        frac = math.ceil(soc) - soc
        if frac > 0.0:
            beta, dur = p[L.P_BETA_P], state[b + L.C_DUR]
            first = (beta * _wiebe(p, L.T_WIEBE_P, 0.0, frac, p[L.P_DUR_P])
                     + (1.0 - beta) * _wiebe(p, L.T_WIEBE_D, 0.0, frac, dur))
            assert burnt[math.floor(soc) % 720] == pytest.approx(fuel * first, rel=1e-12)


def test_burnt_fuel_is_smooth_in_the_fuel_across_whole_degrees(engine):
    """The charge that burns is the latched charge for any start, so the burnt fuel per unit of
    latched fuel has no sawtooth as the start moves through a degree (8 deg per unit relative
    fuel in the default engine: a whole degree every 0.125 of rated fuel). An earlier
    truncation made it fall by up to 0.6 % within each such step of the fuel."""
    p = engine.params
    b = L.S_CYL
    shares = []
    for f_rel in np.linspace(0.30, 0.60, 61):       # starts across more than two degrees
        state = np.zeros(engine.n_states)
        fuel = f_rel * p[L.P_MF_RATED]
        _latch(p, state, b, 1.0, 0.0, 3.0e5, 400.0, fuel)
        shares.append(sum(_burn(p, state, b, idx) for idx in range(720)) / fuel)
    np.testing.assert_allclose(shares, 1.0, rtol=1e-12)


def test_wiebe_share_of_a_negative_or_nan_angle_reads_inside_the_table(engine):
    p = engine.params
    assert _wiebe(p, L.T_WIEBE_D, -30.0, -29.0, 60.0) == 0.0
    assert _wiebe(p, L.T_WIEBE_D, -0.5, 0.5, 60.0) == _wiebe(p, L.T_WIEBE_D, 0.0, 0.5, 60.0)
    assert math.isfinite(_wiebe(p, L.T_WIEBE_D, math.nan, math.nan, 60.0))
    assert math.isfinite(orifice_flow(p, 0.01, 3.0e5, 700.0, 287.0, math.nan))


# ------------------------------------------------------------------ closed-cylinder physics
def test_motored_compression_matches_isentropic_reference(cfg):
    """Closed valves, no heat transfer, no fuel: p(V) must follow dU = -p dV (solve_ivp)."""
    one = dataclasses.replace(cfg, geometry=dataclasses.replace(cfg.geometry, n_cylinders=1),
                              heat_transfer=dataclasses.replace(cfg.heat_transfer,
                                                                woschni_scale=1e-9))
    eng = Engine.from_config(one, fixed_boundary=True, mv_maps=False)
    p = eng.params.copy()
    p[L.T_AIN:L.T_AIN + L.N_CA] = 0.0
    p[L.T_AEX:L.T_AEX + L.N_CA] = 0.0
    state = eng.initial_state(p_im=2.0e5, t_im=320.0)
    b = L.S_CYL
    start = 540  # BDC, crank index of cylinder 0 after 540 steps
    out = np.zeros(L.N_OUTPUTS)
    omega = eng.rated_speed
    engine_cycle_advance(p, state, start * math.pi / 180 / omega + 1e-12, omega, 0.0, out)
    m = state[b + L.C_M]
    u0 = state[b + L.C_U]
    vol = p[L.T_VOL:L.T_VOL + L.N_CA + 1]
    engine_cycle_advance(p, state, 180 * math.pi / 180 / omega, omega, 0.0, out)  # to TDC

    def rhs(theta, y):
        v = np.interp(theta, np.arange(721.0), vol)
        dv = np.interp(theta, np.arange(720.0) + 0.5, np.diff(vol))
        t = gas_t_from_u(y[0] / m, 0.0)
        return [-m * gas_r(0.0) * t / v * dv]

    sol = solve_ivp(rhs, (540.0, 720.0), [u0], rtol=1e-10, atol=1e-6)
    u_ref = sol.y[0, -1]
    t_ref = gas_t_from_u(u_ref / m, 0.0)
    t_k = gas_t_from_u(state[b + L.C_U] / m, 0.0)
    # 1 deg steps with the mid-step pressure predicted against the exact integral: 0.3 %
    assert t_k == pytest.approx(t_ref, rel=3e-3)
    assert state[b + L.C_M] == m  # closed cylinder keeps its mass exactly


# ------------------------------------------------------------------ one crank step, reference
def _psi(ratio):
    g = PSI_GAMMA
    rc = (2 / (g + 1)) ** (g / (g - 1))
    rr = max(ratio, rc)
    return math.sqrt(max(2 * g / (g - 1) * (rr ** (2 / g) - rr ** ((g + 1) / g)), 0.0))


def _wiebe_x(y, a, m):
    y = min(max(y, 0.0), 1.0)
    return (1 - math.exp(-a * y ** (m + 1))) / (1 - math.exp(-a))


def _reference_cylinder_step(cfg, p, s, b, idx, dt, omega, recv):
    """Plain-Python crank step of one cylinder (valves, Wiebe, Woschni), fixed receivers."""
    afr = cfg.fuel.afr_stoich
    m, u_tot, f = s[b + L.C_M], s[b + L.C_U], s[b + L.C_F]
    x = min(f * (1 + afr) / m, 1.0)
    t = gas_t_from_u(u_tot / m, x)
    r = gas_r(x)
    v = p[L.T_VOL + idx]
    pc = m * r * t / v
    h = gas_h(t, x)

    def valve(area, pr, tr, rr, hr, frr):
        if area <= 0:
            return 0.0, 0.0, 0.0
        if pr >= pc:
            q = area * pr / math.sqrt(rr * tr) * _psi(pc / pr)
            return min(q, 0.5 * (pr - pc) * v / (1.35 * r * t * dt)), hr, frr
        q = area * pc / math.sqrt(r * t) * _psi(pr / pc)
        return -min(q, 0.5 * (pc - pr) * v / (1.35 * r * t * dt)), h, f / m

    qi, hi, fi = valve(p[L.T_AIN + idx], *recv["im"])
    qe, he, fe = valve(p[L.T_AEX + idx], *recv["em"])
    qe = -qe
    c = cfg.combustion
    a_rel = (idx - s[b + L.C_SOC]) % 720
    dmf = 0.0
    if s[b + L.C_MF] > 0 and a_rel < 200:
        dur = s[b + L.C_DUR]
        dx = (c.premixed_fraction * (_wiebe_x((a_rel + 1) / c.premixed_duration_deg, c.wiebe_a,
                                              c.premixed_shape)
                                     - _wiebe_x(a_rel / c.premixed_duration_deg, c.wiebe_a,
                                                c.premixed_shape))
              + (1 - c.premixed_fraction) * (_wiebe_x((a_rel + 1) / dur, c.wiebe_a,
                                                      c.diffusion_shape)
                                             - _wiebe_x(a_rel / dur, c.wiebe_a,
                                                        c.diffusion_shape)))
        dmf = s[b + L.C_MF] * dx
    cm = cfg.geometry.stroke / math.pi * omega
    ivc, evo = int(p[L.P_IVC]), int(p[L.P_EVO])
    if idx >= ivc or idx < evo:
        pmot = s[b + L.C_PREF] * (p[L.P_V_IVC] / v) ** 1.35
        w = 2.28 * cm + 3.24e-3 * p[L.P_VD] * s[b + L.C_TREF] / (
            s[b + L.C_PREF] * p[L.P_V_IVC]) * max(pc - pmot, 0.0)
    else:
        w = 6.18 * cm
    hc = cfg.heat_transfer.woschni_scale * 3.26 * cfg.geometry.bore ** -0.2 * (
        pc / 1e3) ** 0.8 * t ** -0.55 * w ** 0.8
    q_wall = hc * p[L.T_AWALL + idx] * (t - cfg.heat_transfer.wall_temperature) * dt
    dv = p[L.T_VOL + idx + 1] - v
    gamma = 1.0 + r / (_cp_ref(t, x) - r)
    work = pc * (1.0 - 0.5 * gamma * dv / v) * dv
    eta_c = s[b + L.C_ETA_C]
    new = s.copy()
    new[b + L.C_M] = m + (qi - qe) * dt + dmf
    new[b + L.C_U] = u_tot + (qi * hi - qe * he) * dt + eta_c * cfg.fuel.lhv * dmf - q_wall - work
    new[b + L.C_F] = f + (qi * fi - qe * fe) * dt + eta_c * dmf
    return new


@pytest.mark.parametrize("crank", [20, 150, 350, 380, 600])
def test_crank_step_against_python_reference(cfg, crank):
    """Compression, combustion, blow-down, overlap and intake against the Python reference."""
    one = dataclasses.replace(cfg, geometry=dataclasses.replace(
        cfg.geometry, n_cylinders=1, rated_power=cfg.geometry.rated_power / 12))
    eng = Engine.from_config(one, fixed_boundary=True, mv_maps=False)
    p = eng.params
    omega = eng.rated_speed
    state = eng.initial_state(p_im=3.5e5, p_em=3.1e5, t_im=320.0, t_em=780.0)
    out = np.zeros(L.N_OUTPUTS)
    fuel = p[L.P_MF_RATED]
    # run one cycle plus ``crank`` degrees so the latch, burn and gas exchange are all live
    engine_cycle_advance(p, state, (720 + crank) * math.pi / 180 / omega + 1e-12, omega, fuel,
                         out)
    assert int(state[L.S_CRANK]) == crank
    recv = {}
    for key, im, iu, i_f, vol in (("im", L.S_IM_M, L.S_IM_U, L.S_IM_F, p[L.P_V_IM]),
                                  ("em", L.S_EM_M, L.S_EM_U, L.S_EM_F, p[L.P_V_EM])):
        m, f = state[im], state[i_f]
        x = min(f * (1 + cfg.fuel.afr_stoich) / m, 1.0)
        t = gas_t_from_u(state[iu] / m, x)
        recv[key] = (m * gas_r(x) * t / vol, t, gas_r(x), gas_h(t, x), f / m)
    dt = math.pi / 180 / omega
    ref = _reference_cylinder_step(cfg, p, state, L.S_CYL, crank, dt, omega, recv)
    got = state.copy()
    _crank_step(p, got, dt, omega, fuel)
    b = L.S_CYL
    for k in (L.C_M, L.C_U, L.C_F):
        # the kernel's tables (flow function, Wiebe) against exact formulas: 0.1 % of the
        # change, plus round-off of the state itself
        change = abs(ref[b + k] - state[b + k])
        assert abs(got[b + k] - ref[b + k]) <= 2e-3 * change + 1e-9 * abs(ref[b + k]) + 1e-12


def test_inlet_valve_timing_is_adjustable(cfg):
    """Early inlet closing (Miller, shift < 0) traps less air: lower volumetric efficiency."""
    from physics.engine.mapgen import cylinder_point

    def etav(shift):
        c = dataclasses.replace(cfg, inlet_valve_shift_deg=shift, geometry=dataclasses.replace(
            cfg.geometry, n_cylinders=1, rated_power=cfg.geometry.rated_power / 12))
        eng = Engine.from_config(c, fixed_boundary=True, mv_maps=False)
        return cylinder_point(eng, 1.0, 0.9, 3.5e5, 0.9)[0]

    base, miller = etav(0.0), etav(-30.0)
    assert miller < base - 0.03


@pytest.mark.parametrize("model", ["cycle", "mean_value"])
def test_engine_advance_dispatches_like_the_model_kernels(model):
    from physics.engine.step_kernels import engine_advance, variant_tag

    eng = Engine.from_file(model=model)
    assert (variant_tag(eng.params) is None) == (model == "mean_value")
    s1 = eng.initial_state(0.8)
    s2 = s1.copy()
    o1, o2 = eng.new_outputs(), eng.new_outputs()
    for _ in range(20):
        eng.advance(s1, 0.01, 0.9 * eng.rated_speed, 0.01, o1)
        engine_advance(eng.params, variant_tag(eng.params), s2, 0.01, 0.9 * eng.rated_speed,
                       0.01, o2)
    np.testing.assert_array_equal(s1, s2)
    np.testing.assert_array_equal(o1, o2)


@pytest.mark.parametrize("model", ["cycle", "mean_value"])
def test_brake_torque_is_the_mean_over_the_step(model):
    """O_TORQUE times the crank angle stepped equals the step's indicated work less friction as
    the accumulators count them, also in the steps after a 30 % fuel step, where the torque
    changes within the step (the mean-value model's fuel lag, 0.08 s, is shorter than the
    0.1 s step). The angle is omega dt for the mean-value model; the cycle model steps whole
    crank degrees and carries the fraction to the next call."""
    eng = Engine.from_file(model=model)
    st = eng.initial_state(load=0.5)
    out = eng.new_outputs()
    w = eng.rated_speed * 0.5 ** (1 / 3)
    f0 = 0.6 * eng.params[L.P_MF_RATED]
    dt = 0.1
    for _ in range(20):
        eng.advance(st, dt, w, f0, out)
    for fuel in (1.3 * f0, 1.3 * f0):
        a0 = st[L.S_ACC:L.S_ACC + L.N_ACC].copy()
        frac0 = st[L.S_CRANK_FRAC]
        eng.advance(st, dt, w, fuel, out)
        d = st[L.S_ACC:L.S_ACC + L.N_ACC] - a0
        work = d[L.A_IND_WORK] - d[L.A_FRICTION]
        if model == "cycle":
            deg = math.radians(1.0)
            angle = deg * round(frac0 + w * dt / deg - st[L.S_CRANK_FRAC])
        else:
            angle = w * dt
        assert out[L.O_TORQUE] * angle == pytest.approx(work, rel=1e-9)
