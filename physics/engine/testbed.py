"""Test harness of the engine: a lumped shaft with a propeller-law load, and a dynamometer.

This is the *test load* used by the engine's own tests, figures and tuning, not the ship's
shaft line (which another component owns): the crankshaft speed is a state of this harness,
``J d omega/dt = Q_engine - Q_load``, with ``Q_load = c omega^2 + Q_extra(t)`` and
``c = Q_rated / omega_rated^2`` (a fixed-pitch propeller in calm water), so the engine kernel
never holds its own speed.

- :func:`dynamometer_run` holds the speed and trims the fuel until the cycle-mean brake torque
  equals a target (steady states);
- :func:`simulate` closes the loop with the PI governor (:mod:`physics.governor`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from physics.engine import layout as L
from physics.engine.model import Engine

__all__ = ["SHAFT_INERTIA", "dynamometer_run", "steady_state", "steady_states", "simulate",
           "Balance", "balance_of", "storage_energy", "storage_mass", "SteadyPoint",
           "propeller_law", "check_load", "MAX_LOAD"]

SHAFT_INERTIA = 10000.0
"""Test-bed inertia referred to the crankshaft [kg m^2]: engine and flywheel (~4,000), gearbox
(~1,000) and a 5 m propeller with entrained water (~60,000 at 150 rpm through a 3.4:1 gear,
~5,000 at engine speed)."""

STEPS_PER_CYCLE = 24
"""Outer steps per four-stroke cycle in the harness (30 crank degrees each)."""


MAX_LOAD = 1.1
"""Largest test-bed load [-] (share of MCR): the 110 % overload rating."""


TRIM_FUEL_LIMIT = 1.5
"""Highest fuel of the dynamometer trim, a multiple of the full-rack fuel [-] (the rack stop of
:class:`physics.config.governor.GovernorConfig` allows up to 1.5)."""


def check_load(load: float, name: str = "load") -> float:
    """``load`` as a float after checking 0 < load <= :data:`MAX_LOAD` (a share, not a %)."""
    load = float(load)
    if not 0.0 < load <= MAX_LOAD:
        raise ValueError(f"{name} = {load!r} [-]; allowed: 0 < {name} <= {MAX_LOAD} "
                         "(share of MCR, not a percentage)")
    return load


def propeller_law(engine: Engine, load: float):
    """Speed [rad/s] and brake torque [N m] at ``load`` (share of MCR, 0-1.1) on the law."""
    load = check_load(load)
    omega = engine.rated_speed * load ** (1.0 / 3.0)
    return omega, engine.rated_torque * load ** (2.0 / 3.0)


@dataclasses.dataclass
class Balance:
    """Energy and mass balance over a window of a run [J], [kg] and relative residuals [-]."""

    fuel_energy: float
    brake_work: float
    exhaust_enthalpy: float
    heat_losses: float
    unburnt: float
    storage_change: float
    energy_residual: float
    mass_in: float
    mass_out: float
    mass_storage_change: float
    mass_residual: float


def storage_energy(engine: Engine, state: np.ndarray) -> float:
    """Energy held in the control volumes and the turbocharger rotor [J]."""
    e = state[L.S_IM_U] + state[L.S_EM_U] + 0.5 * engine.params[L.P_J_TC] * state[
        L.S_TC_OMEGA] ** 2
    if engine.model == "cycle":
        for k in range(engine.cfg.geometry.n_cylinders):
            e += state[L.S_CYL + k * L.N_CYL_STATES + L.C_U]
    return float(e)


def storage_mass(engine: Engine, state: np.ndarray) -> float:
    """Gas mass held in the control volumes [kg]."""
    m = state[L.S_IM_M] + state[L.S_EM_M]
    if engine.model == "cycle":
        for k in range(engine.cfg.geometry.n_cylinders):
            m += state[L.S_CYL + k * L.N_CYL_STATES + L.C_M]
    return float(m)


def balance_of(engine: Engine, s0: np.ndarray, s1: np.ndarray) -> Balance:
    """Energy and mass balance between two states of one run.

    Fuel energy (LHV of fuel injected) against brake work + net exhaust enthalpy (gas leaving the
    turbine minus air drawn in, both sensible enthalpies referred to 298.15 K) + heat losses
    (walls, charge-air cooler, friction, turbocharger bearings) + chemical energy of unburnt fuel.

    ``energy_residual`` is that balance of the boundary fluxes alone, relative to the fuel
    energy; the change of stored energy (control volumes and turbocharger rotor) is returned
    separately as ``storage_change`` [J] and is not included in the residual. At a steady state
    the storage change is small; in a transient ``energy_residual - storage_change /
    fuel_energy`` closes to round-off, since the kernels conserve energy. The mass balance is
    the same: ``mass_residual`` from the boundary flows, ``mass_storage_change`` apart.
    """
    d = s1[L.S_ACC:L.S_ACC + L.N_ACC] - s0[L.S_ACC:L.S_ACC + L.N_ACC]
    fuel = d[L.A_FUEL_ENERGY]
    brake = d[L.A_IND_WORK] - d[L.A_FRICTION]
    exhaust = d[L.A_EXH_ENTH] - d[L.A_AIR_ENTH]
    losses = d[L.A_WALL_HEAT] + d[L.A_IC_HEAT] + d[L.A_FRICTION] + d[L.A_TC_LOSS]
    storage = storage_energy(engine, s1) - storage_energy(engine, s0)
    resid = (fuel - brake - exhaust - losses - d[L.A_UNBURNT]) / fuel
    m_in = d[L.A_AIR_MASS] + d[L.A_FUEL_MASS]
    m_out = d[L.A_EXH_MASS]
    dm = storage_mass(engine, s1) - storage_mass(engine, s0)
    return Balance(fuel, brake, exhaust, losses, d[L.A_UNBURNT], storage, resid, m_in, m_out,
                   dm, (m_in - m_out) / m_in)


@dataclasses.dataclass
class SteadyPoint:
    """A steady operating point of the engine (means over whole cycles)."""

    load: float
    outputs: dict
    balance: Balance
    fuel: float
    state: np.ndarray


_KEYS = {"torque": L.O_TORQUE, "power": L.O_POWER, "fuel_rate": L.O_FUEL_RATE,
         "p_im": L.O_P_IM, "t_im": L.O_T_IM, "p_em": L.O_P_EM, "t_em": L.O_T_EM,
         "t_exh": L.O_T_EXH_FILT, "tc_speed": L.O_TC_SPEED, "c_flow": L.O_C_FLOW,
         "c_flow_corr": L.O_C_FLOW_CORR, "c_pr": L.O_C_PR, "c_eta": L.O_C_ETA,
         "surge_margin": L.O_SURGE_MARGIN, "afr": L.O_AFR, "lambda": L.O_LAMBDA,
         "t_turb_out": L.O_T_TURB_OUT, "p_max": L.O_P_MAX, "t_eta": L.O_T_ETA}


def dynamometer_run(engine: Engine, omega: float, torque: float, *, t_end: float = 40.0,
                    state: np.ndarray | None = None, fuel: float | None = None,
                    average_cycles: int = 8):
    """Hold ``omega`` [rad/s], trim fuel until the brake torque is ``torque`` [N m].

    The trim keeps the fuel within 0 to :data:`TRIM_FUEL_LIMIT` x the full-rack fuel, so a
    start far below the point (an empty charge-air receiver, a slow turbocharger) waits at that
    limit for the boost to build up instead of asking for more fuel than the engine takes.

    Returns ``(state, fuel, mean outputs over the last cycles, balance over those cycles)``.
    """
    p = engine.params
    mf_r = p[L.P_MF_RATED]
    if fuel is None:
        fuel = mf_r * max(torque / engine.rated_torque, 0.05)
    if state is None:
        state = engine.initial_state(max(torque / engine.rated_torque, 0.1) ** 1.5)
    out = engine.new_outputs()
    dt = 4.0 * math.pi / omega / STEPS_PER_CYCLE
    n_cycles = int(t_end / (STEPS_PER_CYCLE * dt))
    hist = np.zeros((average_cycles * STEPS_PER_CYCLE, L.N_OUTPUTS))
    s_mark = None
    for c in range(n_cycles):
        tq = 0.0
        if c == n_cycles - average_cycles:
            s_mark = state.copy()
        for k in range(STEPS_PER_CYCLE):
            engine.advance(state, dt, omega, fuel, out)
            tq += out[L.O_TORQUE]
            if c >= n_cycles - average_cycles:
                hist[(c - n_cycles + average_cycles) * STEPS_PER_CYCLE + k] = out
        tq /= STEPS_PER_CYCLE
        if c < n_cycles - average_cycles:
            fuel = min(max(fuel + 0.5 * (torque - tq) / engine.rated_torque * mf_r, 0.0),
                       TRIM_FUEL_LIMIT * p[L.P_MF_FULL])
        if out[L.O_STATUS] != 0.0:
            raise RuntimeError(f"engine run became non-physical (status {out[L.O_STATUS]})")
    mean = hist.mean(axis=0)
    outputs = {k: float(mean[i]) for k, i in _KEYS.items()}
    outputs["p_max"] = float(hist[:, L.O_P_MAX].max())
    outputs["sfoc"] = outputs["fuel_rate"] / outputs["power"] * 3.6e9
    outputs["omega"] = omega
    bal = balance_of(engine, s_mark, state)
    # exhaust temperature at the cylinder outlet: enthalpy mean over the averaging window
    outputs["t_exh"] = _mean_exhaust_temperature(engine, s_mark, state)
    return state, fuel, outputs, bal


def _mean_exhaust_temperature(engine, s0, s1):
    from physics.engine.gas import burnt_fraction, gas_t_from_h

    d = s1[L.S_ACC:L.S_ACC + L.N_ACC] - s0[L.S_ACC:L.S_ACC + L.N_ACC]
    x = burnt_fraction(s1[L.S_EM_M], s1[L.S_EM_F], engine.cfg.fuel.afr_stoich)
    return float(gas_t_from_h(d[L.A_CYL_OUT_ENTH] / d[L.A_CYL_OUT], x))


def steady_state(engine: Engine, load: float, **kwargs) -> SteadyPoint:
    """Steady state at ``load`` (share of MCR) on the propeller law."""
    omega, torque = propeller_law(engine, load)
    state, fuel, outputs, bal = dynamometer_run(engine, omega, torque, **kwargs)
    outputs["load"] = load
    return SteadyPoint(load, outputs, bal, fuel, state)


def steady_states(engine: Engine, loads=(0.25, 0.5, 0.75, 0.85, 1.0), **kwargs):
    """Steady states along the propeller law (list of :class:`SteadyPoint`)."""
    return [steady_state(engine, ld, **kwargs) for ld in loads]


def simulate(engine: Engine, governor_params: np.ndarray, *, t_end: float, setpoint,
             extra_torque=None, omega0: float, state: np.ndarray | None = None,
             load_coefficient: float | None = None, inertia: float = SHAFT_INERTIA,
             dt: float = 0.01, record_every: int = 10):
    """Closed-loop run: engine + governor + lumped shaft with the propeller-law load.

    Parameters
    ----------
    engine : Engine
        Either model variant.
    governor_params : ndarray
        From :func:`physics.governor.params.build_governor_params`.
    t_end : float
        Duration [s].
    setpoint : callable
        ``setpoint(t)`` -> commanded crankshaft speed [rad/s] (before the rate limiter).
    extra_torque : callable, optional
        ``extra_torque(t)`` -> load torque added to the propeller law [N m].
    omega0 : float
        Initial speed [rad/s].
    state : ndarray, optional
        Initial engine state (default: the steady state at ``omega0`` against the propeller
        law, from a 30 s dynamometer run).
    load_coefficient : float, optional
        ``c`` of ``Q = c omega^2`` [N m s^2]; default ``Q_rated / omega_rated^2``.
    inertia : float
        Shaft inertia at the crankshaft [kg m^2].
    dt : float
        Outer step [s].
    record_every : int
        Keep every n-th step in the histories.

    Returns
    -------
    dict of ndarrays: t, omega, setpoint, rack, rack_max, smoke_limited, torque, load_torque,
    fuel, p_im, t_exh, tc_speed, surge_margin, lambda, sfoc
    """
    from physics.governor.kernels import (
        G_N_OUT,
        G_N_STATES,
        G_OUT_RACK,
        G_OUT_RACK_MAX,
        G_OUT_SETPOINT,
        G_OUT_SMOKE_ACTIVE,
        governor_init,
        governor_step,
    )

    c = load_coefficient or engine.rated_torque / engine.rated_speed**2
    omega = omega0
    mf_full = engine.params[L.P_MF_FULL]
    if state is None:
        state, fuel0, _, _ = dynamometer_run(engine, omega, c * omega * omega, t_end=30.0)
    else:
        fuel0 = engine.params[L.P_MF_RATED] * c * omega * omega / engine.rated_torque
    out = engine.new_outputs()
    engine.advance(state, 1e-3, omega, fuel0, out)  # 1 ms: fills the outputs (charge air)
    gstate = np.zeros(G_N_STATES)
    gout = np.zeros(G_N_OUT)
    governor_init(governor_params, gstate, omega, fuel0 / mf_full)
    n = int(round(t_end / dt))
    keys = ("t", "omega", "setpoint", "rack", "rack_max", "smoke_limited", "torque",
            "load_torque", "fuel", "p_im", "t_exh", "tc_speed", "surge_margin", "lambda", "sfoc")
    rec = {k: [] for k in keys}
    for i in range(n):
        t = i * dt
        governor_step(governor_params, gstate, setpoint(t), omega, out[L.O_P_IM], dt, gout)
        fuel = gout[G_OUT_RACK] * mf_full
        engine.advance(state, dt, omega, fuel, out)
        q_load = c * omega * omega + (extra_torque(t) if extra_torque else 0.0)
        omega += (out[L.O_TORQUE] - q_load) / inertia * dt
        if out[L.O_STATUS] != 0.0 or omega <= 0.0:
            raise RuntimeError(f"run stopped at t = {t:.2f} s: engine status "
                               f"{out[L.O_STATUS]:g}, speed {omega:.3g} rad/s")
        if i % record_every == 0:
            for k, v in (("t", t + dt), ("omega", omega), ("setpoint", gout[G_OUT_SETPOINT]),
                         ("rack", gout[G_OUT_RACK]), ("rack_max", gout[G_OUT_RACK_MAX]),
                         ("smoke_limited", gout[G_OUT_SMOKE_ACTIVE]),
                         ("torque", out[L.O_TORQUE]), ("load_torque", q_load), ("fuel", fuel),
                         ("p_im", out[L.O_P_IM]), ("t_exh", out[L.O_T_EXH_FILT]),
                         ("tc_speed", out[L.O_TC_SPEED]),
                         ("surge_margin", out[L.O_SURGE_MARGIN]),
                         ("lambda", out[L.O_LAMBDA]), ("sfoc", out[L.O_SFOC])):
                rec[k].append(v)
    result = {k: np.asarray(v) for k, v in rec.items()}
    result["state"] = state
    return result


