"""Crank-angle kernels of the 0D filling-and-emptying engine model.

Each cylinder is a control volume (mass ``m``, sensible internal energy ``U``, burnt-fuel mass
``F``) integrated by explicit Euler in steps of one crank degree:

    dm = (m_in - m_ex) dt + dm_f
    dU = (m_in h_in - m_ex h_ex) dt + eta_c LHV dm_f - Q_wall - p dV
    dF = (m_in f_in - m_ex f_ex) dt + eta_c dm_f

with valve flows from the orifice equation (upwind properties, Cd times the curtain area of a
sin^2 lift curve), double-Wiebe heat release (fuel latched at inlet valve closing; duration
longer at higher fuel and in rich charges), and Woschni wall heat transfer. The receivers are
control volumes of the same form; the compressor and turbine are quasi-steady map points, the
turbocharger shaft obeys ``J omega d omega/dt = eta_m P_t - P_c``. All cylinders are resolved,
each at its own crank angle (equal firing intervals 720/n deg).

Every energy and mass flux is added to one control volume and subtracted from another, so the
scheme conserves energy and mass exactly; the ``A_*`` accumulators of the state record every
boundary flux for the balance checks.

A valve flow is capped at half the mass that would equalise the pressures in one step (the
explicit scheme would otherwise ring at nearly equal pressures, where the orifice flow function
is steep); this cap binds only in the last part of a pressure equalisation.
"""

from __future__ import annotations

import math

from physics._jit import njit
from physics.engine.gas import (
    burnt_fraction,
    gas_cp,
    gas_h,
    gas_r,
    gas_t_from_h,
    gas_t_from_u,
)
from physics.engine.layout import (
    A_AIR_ENTH,
    A_AIR_MASS,
    A_COMP_WORK,
    A_CYL_IN,
    A_CYL_OUT,
    A_CYL_OUT_ENTH,
    A_EXH_ENTH,
    A_EXH_MASS,
    A_FRICTION,
    A_FUEL_ENERGY,
    A_FUEL_MASS,
    A_IC_HEAT,
    A_IND_WORK,
    A_TC_LOSS,
    A_TIME,
    A_TURB_WORK,
    A_UNBURNT,
    A_WALL_HEAT,
    C_DUR,
    C_ETA_C,
    C_F,
    C_M,
    C_MF,
    C_PREF,
    C_SOC,
    C_TREF,
    C_U,
    N_CA,
    N_CYL_STATES,
    N_PSI,
    N_WIEBE,
    O_AFR,
    O_C_ETA,
    O_C_FLOW,
    O_C_FLOW_CORR,
    O_C_PR,
    O_FRICTION_TORQUE,
    O_FUEL_RATE,
    O_IND_TORQUE,
    O_LAMBDA,
    O_P_EM,
    O_P_IM,
    O_P_MAX,
    O_POWER,
    O_SFOC,
    O_STATUS,
    O_SURGE_MARGIN,
    O_T_EM,
    O_T_ETA,
    O_T_EXH,
    O_T_EXH_FILT,
    O_T_FLOW,
    O_T_IM,
    O_T_TURB_OUT,
    O_TC_SPEED,
    O_TORQUE,
    P_AFR_ST,
    P_BETA_P,
    P_BORE,
    P_CM_FACTOR,
    P_DUR_D,
    P_DUR_EXP,
    P_DUR_P,
    P_ETA_TC_MECH,
    P_EVO,
    P_EXH_FILTER_TAU,
    P_FIXED,
    P_FMEP_A,
    P_FMEP_B,
    P_FMEP_C,
    P_IC_EFF,
    P_IVC,
    P_J_TC,
    P_LAMBDA_GAIN,
    P_LAMBDA_REF,
    P_LHV,
    P_MF_RATED,
    P_NCYL,
    P_P_AMB,
    P_P_BACK,
    P_SOC,
    P_SOC_RETARD,
    P_T_AMB,
    P_T_COOL,
    P_T_WALL,
    P_V_EM,
    P_V_IM,
    P_V_IVC,
    P_VD,
    P_WOSCHNI,
    S_ACC,
    S_CRANK,
    S_CRANK_FRAC,
    S_CYL,
    S_EM_F,
    S_EM_M,
    S_EM_U,
    S_IM_F,
    S_IM_M,
    S_IM_U,
    S_LAMBDA,
    S_PMAX,
    S_PMAX_RUN,
    S_TC_OMEGA,
    S_TEXH_FILT,
    S_TORQUE_LAST,
    T_AEX,
    T_AIN,
    T_AWALL,
    T_PSI,
    T_VOL,
    T_VPOW,
    T_WIEBE_D,
    T_WIEBE_P,
)
from physics.engine.turbomaps import compressor_point, turbine_point

__all__ = ["engine_cycle_advance", "receiver_state", "orifice_flow", "turbocharger_step",
           "friction_mep", "write_receiver_outputs"]

DEG = math.pi / 180.0


@njit
def receiver_state(m, u_tot, f, volume, afr_st):
    """Pressure [Pa], temperature [K], burnt fraction [-], gas constant [J/(kg K)] of a volume.

    ``m`` [kg], ``u_tot`` [J], ``f`` burnt-fuel mass [kg], ``volume`` [m^3], ``afr_st`` [-].
    """
    x = burnt_fraction(m, f, afr_st)
    t = gas_t_from_u(u_tot / m, x)
    r = gas_r(x)
    return m * r * t / volume, t, x, r


@njit
def orifice_flow(params, area, p_up, t_up, r_up, p_down):
    """Orifice mass flow [kg/s] through effective area ``area`` [m^2] from up to down.

    ``p_up`` [Pa] >= ``p_down`` [Pa]; ``t_up`` [K], ``r_up`` [J/(kg K)].
    """
    ratio = p_down / p_up
    fx = ratio * (N_PSI - 1)
    if not fx >= 0.0:  # negative or NaN pressure (non-physical state): stay inside the table
        fx = 0.0
    i = int(fx)
    if i >= N_PSI - 1:
        return 0.0
    w = fx - i
    psi = params[T_PSI + i] * (1.0 - w) + params[T_PSI + i + 1] * w
    return area * p_up / math.sqrt(r_up * t_up) * psi


@njit
def _wiebe(params, off, a0, a1, dur):
    """Share of the fuel burnt between ``a0`` and ``a1`` [deg] after the start, duration ``dur``.

    The table index is kept inside the table (numba does no bounds check): a valid start and
    crank angle give ``0 <= a0 < a1``; a negative or NaN argument (a non-physical state) reads
    the first entry instead of memory before the table.
    """
    y0 = a0 / dur
    y1 = a1 / dur
    if not y0 >= 0.0:
        y0 = 0.0
    if not y1 >= 0.0:
        y1 = 0.0
    if y0 >= 1.0:
        return 0.0
    if y1 > 1.0:
        y1 = 1.0
    f0 = y0 * (N_WIEBE - 1)
    f1 = y1 * (N_WIEBE - 1)
    i0 = int(f0)
    i1 = int(f1)
    if i1 >= N_WIEBE - 1:
        x1 = params[off + N_WIEBE - 1]
    else:
        x1 = params[off + i1] + (f1 - i1) * (params[off + i1 + 1] - params[off + i1])
    x0 = params[off + i0] + (f0 - i0) * (params[off + i0 + 1] - params[off + i0])
    return x1 - x0


@njit
def _latch(params, state, b, m, x, p, t, fuel):
    """Start a cycle at inlet valve closing: fuel, start, duration, Woschni reference."""
    afr = params[P_AFR_ST]
    air = m * (1.0 - x)
    lam = air / (fuel * afr) if fuel > 0.0 else 10.0
    f_rel = fuel / params[P_MF_RATED]
    # start of combustion: P_SOC at zero fuel, retarded by P_SOC_RETARD per unit relative fuel
    soc = params[P_SOC] + params[P_SOC_RETARD] * f_rel
    # wrapped into one cycle, 0 <= soc <= 720, so the burn angle of _burn stays >= 0 and the
    # Wiebe tables are read inside their bounds; a start more than a cycle from TDC (only
    # absurd fuel gives one) is first reduced modulo 720
    if soc >= N_CA or soc < -N_CA:
        soc = soc % N_CA
    if soc < 0.0:
        soc += N_CA
    dur = params[P_DUR_D] * max(f_rel, 0.05) ** params[P_DUR_EXP]
    lref = params[P_LAMBDA_REF]
    if lam < lref:
        dur *= 1.0 + params[P_LAMBDA_GAIN] * (lref / lam - 1.0)
    state[b + C_MF] = fuel
    state[b + C_SOC] = soc
    state[b + C_DUR] = dur
    state[b + C_PREF] = p
    state[b + C_TREF] = t
    state[b + C_ETA_C] = min(1.0, lam)
    return lam


@njit
def _burn(params, state, b, idx):
    """Fuel mass [kg] that burns (is injected) during crank step ``idx`` -> ``idx + 1``.

    The Wiebe share burnt between the crank angles ``max(idx, soc)`` and ``idx + 1`` after the
    latched start ``soc``: the step that holds a start between whole degrees burns the share
    from the start to the next whole degree, so the whole latched charge burns over the cycle
    (to round-off) for any start (left out, that share would be up to 0.63 % of the charge, by
    where the start falls within its degree; ``tests/physics/test_engine_kernels.py`` checks
    that the burnt charge is the latched one); the packaged mean-value maps are generated with
    this accounting. The fuel-rate and SFOC
    outputs are those of the commanded fuel; the energy and mass accumulators count the fuel
    that burns.
    """
    mf = state[b + C_MF]
    if mf <= 0.0:
        return 0.0
    a = idx - state[b + C_SOC]
    if a <= -1.0:
        a += N_CA
    a0 = a
    if a0 < 0.0:
        # the step holds the start: burn from the start (angle 0) to the step's end, a + 1
        a0 = 0.0
    dur = state[b + C_DUR]
    dur_p = params[P_DUR_P]
    if a0 >= dur and a0 >= dur_p:
        return 0.0
    beta = params[P_BETA_P]
    dx = (beta * _wiebe(params, T_WIEBE_P, a0, a + 1.0, dur_p)
          + (1.0 - beta) * _wiebe(params, T_WIEBE_D, a0, a + 1.0, dur))
    return mf * dx


@njit
def woschni_factor(params):
    """The constant factor C 3.26 B^-0.2 of the Woschni correlation (:func:`_woschni`).

    C is the calibration ``P_WOSCHNI`` [-], B the bore [m]; the crank step computes it once for
    all cylinders.
    """
    return params[P_WOSCHNI] * 3.26 * math.exp(-0.2 * math.log(params[P_BORE]))


@njit
def _woschni(params, state, b, idx, p, t, omega, factor):
    """Woschni heat-transfer coefficient [W/(m^2 K)] at crank index ``idx``.

    h = C 3.26 B^-0.2 (p [kPa] w)^0.8 T^-0.55, ``factor`` the constant part
    (:func:`woschni_factor`).
    """
    cm = params[P_CM_FACTOR] * omega
    ivc = int(params[P_IVC])
    evo = int(params[P_EVO])
    closed = idx >= ivc or idx < evo
    if closed:
        pref = state[b + C_PREF]
        p_mot = pref * params[T_VPOW + idx]
        w = 2.28 * cm + 3.24e-3 * params[P_VD] * state[b + C_TREF] / (
            pref * params[P_V_IVC]) * max(p - p_mot, 0.0)
    else:
        w = 6.18 * cm
    return factor * math.exp(0.8 * math.log(p * 1e-3 * w) - 0.55 * math.log(t))


@njit
def _valve(params, area, p, t, r, h, fr, vol, pr, tr, rr, hr, frr, dt):
    """Flow [kg/s] from a receiver (pr, tr, ...) into the cylinder (p, t, ...), upwind h, f/m."""
    if area <= 0.0:
        return 0.0, 0.0, 0.0
    if pr >= p:
        q = orifice_flow(params, area, pr, tr, rr, p)
        cap = 0.5 * (pr - p) * vol / (1.35 * r * t * dt)
        if q > cap:
            q = cap
        return q, hr, frr
    q = orifice_flow(params, area, p, t, r, pr)
    cap = 0.5 * (p - pr) * vol / (1.35 * r * t * dt)
    if q > cap:
        q = cap
    return -q, h, fr


@njit
def _cylinder_step(params, state, b, idx, dt, omega, fuel,
                   p_im, t_im, r_im, h_im, fr_im, p_em, t_em, r_em, h_em, fr_em, k_wall):
    """Advance one cylinder by one crank degree; returns the fluxes to the receivers."""
    afr = params[P_AFR_ST]
    m = state[b + C_M]
    u_tot = state[b + C_U]
    f = state[b + C_F]
    vol = params[T_VOL + idx]
    p, t, x, r = receiver_state(m, u_tot, f, vol, afr)
    if idx == int(params[P_IVC]):
        state[S_LAMBDA] = _latch(params, state, b, m, x, p, t, fuel)
    if p > state[S_PMAX_RUN]:
        state[S_PMAX_RUN] = p
    h = gas_h(t, x)
    fr = f / m
    q_in, h_in, fr_in = _valve(params, params[T_AIN + idx], p, t, r, h, fr, vol,
                               p_im, t_im, r_im, h_im, fr_im, dt)
    q_ex, h_ex, fr_ex = _valve(params, params[T_AEX + idx], p, t, r, h, fr, vol,
                               p_em, t_em, r_em, h_em, fr_em, dt)
    q_ex = -q_ex  # positive out of the cylinder into the exhaust receiver
    dmf = _burn(params, state, b, idx)
    eta_c = state[b + C_ETA_C]
    hc = _woschni(params, state, b, idx, p, t, omega, k_wall)
    q_wall = hc * params[T_AWALL + idx] * (t - params[P_T_WALL]) * dt
    dvol = params[T_VOL + idx + 1] - vol
    # p dV with the pressure at mid-step predicted along the isentrope. That alone is second
    # order (motored compression work 0.05 % off at 1 deg; the explicit p dV would leave the
    # end of compression about 1.5 % too cold), but heat release and wall heat enter by explicit
    # Euler, so with combustion the scheme is first order in the crank step: the closed-cycle
    # work, inlet closing to exhaust opening at rated fuel, is -0.51 % off at 1 deg and
    # -0.25 % at 0.5 deg against a converged integral
    gamma = 1.0 + r / (gas_cp(t, x) - r)
    work = p * (1.0 - 0.5 * gamma * dvol / vol) * dvol
    state[b + C_M] = m + (q_in - q_ex) * dt + dmf
    state[b + C_U] = (u_tot + (q_in * h_in - q_ex * h_ex) * dt
                      + eta_c * params[P_LHV] * dmf - q_wall - work)
    state[b + C_F] = f + (q_in * fr_in - q_ex * fr_ex) * dt + eta_c * dmf
    acc = S_ACC
    state[acc + A_FUEL_MASS] += dmf
    state[acc + A_FUEL_ENERGY] += params[P_LHV] * dmf
    state[acc + A_UNBURNT] += (1.0 - eta_c) * params[P_LHV] * dmf
    state[acc + A_IND_WORK] += work
    state[acc + A_WALL_HEAT] += q_wall
    state[acc + A_CYL_IN] += q_in * dt
    state[acc + A_CYL_OUT] += q_ex * dt
    state[acc + A_CYL_OUT_ENTH] += q_ex * h_ex * dt
    return (q_in * dt, q_in * h_in * dt, q_in * fr_in * dt,
            q_ex * dt, q_ex * h_ex * dt, q_ex * fr_ex * dt)


@njit
def friction_mep(params, omega):
    """Friction mean effective pressure [Pa] at crankshaft speed ``omega`` [rad/s]."""
    cm = params[P_CM_FACTOR] * omega
    return params[P_FMEP_A] + params[P_FMEP_B] * cm + params[P_FMEP_C] * cm * cm


@njit
def turbocharger_step(params, state, dt, p_im, t_im, p_em, t_em, x_em, fr_em):
    """Compressor, charge-air cooler, turbine and shaft over ``dt`` [s]; updates the receivers.

    Receiver conditions ``p_*`` [Pa], ``t_*`` [K], ``x_em`` [-] burnt fraction and ``fr_em``
    [-] burnt-fuel mass per gas mass of the exhaust receiver. Returns the compressor and
    turbine mass flows [kg/s].
    """
    p_amb = params[P_P_AMB]
    t_amb = params[P_T_AMB]
    omega = state[S_TC_OMEGA]
    mc, t2, _, _, _, _ = compressor_point(params, p_amb, t_amb, p_im, omega)
    t_ic = t2 - params[P_IC_EFF] * (t2 - params[P_T_COOL])
    h1 = gas_h(t_amb, 0.0)
    h2 = gas_h(t2, 0.0)
    h_ic = gas_h(t_ic, 0.0)
    p_out = p_amb + params[P_P_BACK]
    mt, drop, eta_t = turbine_point(params, p_em, t_em, p_out, omega)
    t_out = t_em * (1.0 - eta_t * drop)
    h_em = gas_h(t_em, x_em)
    h_out = gas_h(t_out, x_em)
    pc = mc * (h2 - h1)
    pt = mt * (h_em - h_out)
    acc = S_ACC
    state[S_IM_M] += mc * dt
    state[S_IM_U] += mc * h_ic * dt
    state[S_EM_M] -= mt * dt
    state[S_EM_U] -= mt * h_em * dt
    state[S_EM_F] -= mt * fr_em * dt
    eta_m = params[P_ETA_TC_MECH]
    # rotor kinetic energy J omega^2 / 2 advanced by the net power: exact energy bookkeeping
    w2 = omega * omega + 2.0 * (eta_m * pt - pc) * dt / params[P_J_TC]
    state[S_TC_OMEGA] = math.sqrt(w2) if w2 > 1.0 else 1.0
    state[acc + A_AIR_MASS] += mc * dt
    state[acc + A_AIR_ENTH] += mc * h1 * dt
    state[acc + A_IC_HEAT] += mc * (h2 - h_ic) * dt
    state[acc + A_COMP_WORK] += pc * dt
    state[acc + A_TURB_WORK] += pt * dt
    state[acc + A_TC_LOSS] += (1.0 - eta_m) * pt * dt
    state[acc + A_EXH_MASS] += mt * dt
    state[acc + A_EXH_ENTH] += mt * h_out * dt
    return mc, mt


@njit
def _crank_step(params, state, dt, omega, fuel):
    """All cylinders, the receivers and the turbocharger over one crank degree."""
    afr = params[P_AFR_ST]
    p_im, t_im, x_im, r_im = receiver_state(state[S_IM_M], state[S_IM_U], state[S_IM_F],
                                            params[P_V_IM], afr)
    p_em, t_em, x_em, r_em = receiver_state(state[S_EM_M], state[S_EM_U], state[S_EM_F],
                                            params[P_V_EM], afr)
    h_im = gas_h(t_im, x_im)
    h_em = gas_h(t_em, x_em)
    fr_im = state[S_IM_F] / state[S_IM_M]
    fr_em = state[S_EM_F] / state[S_EM_M]
    ncyl = int(params[P_NCYL])
    interval = N_CA // ncyl
    crank = int(state[S_CRANK])
    k_wall = woschni_factor(params)
    dm_im = 0.0
    du_im = 0.0
    df_im = 0.0
    dm_em = 0.0
    du_em = 0.0
    df_em = 0.0
    for k in range(ncyl):
        idx = crank - k * interval
        if idx < 0:
            idx += N_CA
        b = S_CYL + k * N_CYL_STATES
        a1, a2, a3, a4, a5, a6 = _cylinder_step(params, state, b, idx, dt, omega, fuel,
                                                p_im, t_im, r_im, h_im, fr_im,
                                                p_em, t_em, r_em, h_em, fr_em, k_wall)
        dm_im += a1
        du_im += a2
        df_im += a3
        dm_em += a4
        du_em += a5
        df_em += a6
    state[S_ACC + A_FRICTION] += friction_mep(params, omega) * params[P_VD] * ncyl / N_CA
    state[S_ACC + A_TIME] += dt
    if params[P_FIXED] != 0.0:
        return
    state[S_IM_M] -= dm_im
    state[S_IM_U] -= du_im
    state[S_IM_F] -= df_im
    state[S_EM_M] += dm_em
    state[S_EM_U] += du_em
    state[S_EM_F] += df_em
    turbocharger_step(params, state, dt, p_im, t_im, p_em, t_em, x_em, fr_em)


@njit
def write_receiver_outputs(params, state, fuel, omega, out):
    """Receiver, turbocharger and fuel outputs common to both model variants (see layout)."""
    afr = params[P_AFR_ST]
    p_im, t_im, _, _ = receiver_state(state[S_IM_M], state[S_IM_U], state[S_IM_F],
                                      params[P_V_IM], afr)
    p_em, t_em, _, _ = receiver_state(state[S_EM_M], state[S_EM_U], state[S_EM_F],
                                      params[P_V_EM], afr)
    out[O_P_IM] = p_im
    out[O_T_IM] = t_im
    out[O_P_EM] = p_em
    out[O_T_EM] = t_em
    omega_tc = state[S_TC_OMEGA]
    out[O_TC_SPEED] = omega_tc
    mc, _, eta_c, sm, mcorr, pr = compressor_point(params, params[P_P_AMB], params[P_T_AMB],
                                                   p_im, omega_tc)
    out[O_C_FLOW] = mc
    out[O_C_FLOW_CORR] = mcorr
    out[O_C_PR] = pr
    out[O_C_ETA] = eta_c
    out[O_SURGE_MARGIN] = sm
    mt, drop, eta_t = turbine_point(params, p_em, t_em, params[P_P_AMB] + params[P_P_BACK],
                                    omega_tc)
    out[O_T_FLOW] = mt
    out[O_T_ETA] = eta_t
    out[O_T_TURB_OUT] = t_em * (1.0 - eta_t * drop)
    fuel_rate = fuel * params[P_NCYL] * omega / (4.0 * math.pi)
    out[O_FUEL_RATE] = fuel_rate
    out[O_AFR] = mc / fuel_rate if fuel_rate > 0.0 else 0.0
    # cycle model: trapped charge at inlet closing; mean-value model: delivered air (layout)
    out[O_LAMBDA] = state[S_LAMBDA]
    out[O_POWER] = out[O_TORQUE] * omega
    out[O_SFOC] = fuel_rate / out[O_POWER] * 3.6e9 if out[O_POWER] > 0.0 else 0.0
    ok = math.isfinite(p_im) and math.isfinite(p_em) and math.isfinite(omega_tc)
    out[O_STATUS] = 0.0 if ok and p_im > 0.0 and p_em > 0.0 else 1.0


@njit
def engine_cycle_advance(params, state, dt, omega, fuel, out):
    """Advance the crank-angle engine model over one outer step.

    Parameters
    ----------
    params : float64 array (N_PARAMS,)
        Engine parameters (:func:`physics.engine.params.build_engine_params`).
    state : float64 array (n_states_cycle(n_cylinders),)
        Engine state slice (layout ``S_*``, ``A_*``, ``C_*``), updated in place.
    dt : float
        Outer step [s]; the model takes whole crank-degree sub-steps of 1 deg / omega and
        carries the remaining fraction of a degree to the next call.
    omega : float
        Crankshaft speed, held over the step [rad/s] (a state of the shaft line).
    fuel : float
        Fuel injected per cylinder and cycle [kg] (governor rack times ``P_MF_FULL``).
    out : float64 array (N_OUTPUTS,)
        Outputs (layout ``O_*``): brake torque is the mean over the crank degrees stepped.
    """
    if not omega > 0.0:
        out[O_STATUS] = 2.0
        return
    frac = state[S_CRANK_FRAC] + omega * dt / DEG
    n = int(frac)
    state[S_CRANK_FRAC] = frac - n
    h = DEG / omega
    w0 = state[S_ACC + A_IND_WORK]
    fr0 = state[S_ACC + A_FRICTION]
    m0 = state[S_ACC + A_CYL_OUT]
    e0 = state[S_ACC + A_CYL_OUT_ENTH]
    for _ in range(n):
        _crank_step(params, state, h, omega, fuel)
        crank = int(state[S_CRANK]) + 1
        if crank >= N_CA:
            crank = 0
            state[S_PMAX] = state[S_PMAX_RUN]
            state[S_PMAX_RUN] = 0.0
        state[S_CRANK] = crank
    if n > 0:
        ang = n * DEG
        ti = (state[S_ACC + A_IND_WORK] - w0) / ang
        tf = (state[S_ACC + A_FRICTION] - fr0) / ang
        state[S_TORQUE_LAST] = ti - tf
        out[O_IND_TORQUE] = ti
        out[O_FRICTION_TORQUE] = tf
        dm = state[S_ACC + A_CYL_OUT] - m0
        if dm > 1e-9:
            out[O_T_EXH] = gas_t_from_h((state[S_ACC + A_CYL_OUT_ENTH] - e0) / dm,
                                        burnt_fraction(state[S_EM_M], state[S_EM_F],
                                                       params[P_AFR_ST]))
            tau = params[P_EXH_FILTER_TAU]
            state[S_TEXH_FILT] += (out[O_T_EXH] - state[S_TEXH_FILT]) * min(n * h / tau, 1.0)
    out[O_TORQUE] = state[S_TORQUE_LAST]
    out[O_T_EXH_FILT] = state[S_TEXH_FILT]
    out[O_P_MAX] = state[S_PMAX]
    write_receiver_outputs(params, state, fuel, omega, out)
