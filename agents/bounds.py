"""What a rated shaft machine can take off the engine-load fluctuation: a static estimate.

A PTO/PTI machine can hold its engine's brake power at the mean only while the fluctuation
about that mean is within what the machine can add or take: at most ``pto`` [W] more generator
load (filling a dip of the engine's load, e.g. when the propeller emerges and unloads) and
``pti`` [W] more motor power (shaving a peak). A clairvoyant controller with no lag that used
exactly that on the baseline's own record leaves the residual

    r(t) = d(t) - clip(d(t), -pto, +pti),   d(t) = P(t) - mean(P).

The estimate is static and not a strict bound: it takes the baseline's brake-power record as
what the machine has to fight, while the machine's torque also changes the shaft speed and with
it the governor's fuel response, which the estimate does not see, and it ignores the battery's
charge-power limit. Trained policies can beat it on the reference plant (the shipped
policy's result and the estimate's are in ``agents/policies/README.md``; the slow tests
``tests/agents/test_agent_acceptance.py`` assert the estimate and the policy's target).

For the reference plant (``configs/propulsion/ropax_twin_screw.yaml``) the shaft generators
carry the 1 MW hotel load (0.5 MW each) at zero command, so a 1.8 MW machine has
``pto = 1.3 MW`` of generator capacity left to fill a dip and ``pti = 2.3 MW`` of swing
towards motoring (without the hotel load on the shafts: 1.8 MW either way);
:func:`machine_capacities` computes these from the configs. The estimate ignores the battery's
power ratings (2.25 MW of charge in the reference plant, less than the 2 x 1.3 MW x 0.95 the
two machines could put into it together).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["machine_capacities", "clairvoyant_residual_std", "HindsightProblem",
           "hindsight_qp", "hindsight_actions", "ReplayPolicy", "HINDSIGHT_ITERATIONS"]


def machine_capacities(machine, hotel) -> tuple[float, float]:
    """(pto, pti) [W]: the generator load a machine can add and the motor swing it can give.

    ``machine`` and ``hotel`` are the ``propulsion.machine`` and ``propulsion.hotel`` config
    sections; with ``hotel.through_pto`` each of the two machines carries half the hotel load
    at zero command.
    """
    share = 0.5 * hotel.power if hotel.through_pto else 0.0
    rated = machine.rated_power
    if not rated > share:
        raise ValueError(f"machine.rated_power = {rated} W does not exceed its hotel share "
                         f"{share} W")
    return rated - share, rated + share


def clairvoyant_residual_std(power, pto: float, pti: float) -> np.ndarray:
    """Standard deviation [W] of the fluctuation a static clairvoyant machine leaves.

    ``power`` (n_samples, ...) [W] are baseline brake-power records along axis 0 (one per
    remaining index: seed, engine); ``pto``, ``pti`` [W] >= 0 (see the module docstring).
    Returns the residual's standard deviation per record, shape ``power.shape[1:]``.
    """
    p = np.asarray(power, float)
    if p.ndim < 1 or p.shape[0] < 2:
        raise ValueError("power needs at least two samples along axis 0")
    if not (pto >= 0.0 and pti >= 0.0):
        raise ValueError(f"pto = {pto} W, pti = {pti} W: both must be >= 0")
    d = p - p.mean(axis=0)
    r = d - np.clip(d, -pto, pti)
    return r.std(axis=0)


# -- the hindsight bound ------------------------------------------------------------------
#
# For a recorded sea realisation, the machine-torque trajectory over the whole episode that is
# optimal for the MPC's control model (agents.baselines.mpc) with the propeller shaft torque
# known in advance, solved once as one sparse QP (OSQP) per ship, then replayed open loop on
# the plant. The shaft torque the plant meets depends a little on the machines (through the
# shaft speed), and the battery loses what the control model leaves out (the machines' and
# the battery's efficiencies), so the trajectory is solved again on the shaft torque of its own
# replay and with the end-of-episode SOC raised by what the replay fell short
# (``HINDSIGHT_ITERATIONS`` solves in all); the last replay is the bound's result.

HINDSIGHT_ITERATIONS = 3
"""QP solves per ship: on the PI governor's record, then on each replay's own."""


@dataclass(frozen=True)
class HindsightProblem:
    """One ship's hindsight QP in scaled units (see :func:`hindsight_qp`).

    Torques are over the machine's rated torque at the engine, ``m_scale``.
    """

    demand: np.ndarray       # (2, T) g Qp[k+1] - r M0, scaled
    qe0: np.ndarray          # (2,) engine torque at the start, scaled
    lag: float               # a [-]
    limit: float             # engine torque at the rack stop, scaled
    u_lo: np.ndarray         # (2,) machine torque change bounds, scaled
    u_hi: np.ndarray
    p_lo: float              # bounds on u_port + u_stbd (battery power), scaled
    p_hi: float
    soc0: float
    soc_gain: float          # SOC drawn per scaled torque step [-]
    soc_band: tuple[float, float]
    soc_end: float           # SOC required at the end [-]
    weight_rate: float
    weight_limit: float


def _hindsight_objective(pb, T, iu, ie, iz, im, nv):
    """(P, q) of :func:`hindsight_qp`'s cost (OSQP's 1/2 x'Px + q'x)."""
    import scipy.sparse as sp

    P = sp.lil_matrix((nv, nv))
    q = np.zeros(nv)
    for s in range(2):
        for k in range(T):
            e, m = ie + s * T + k, im + s
            P[e, e] += 2.0
            P[m, m] += 2.0
            P[e, m] += -2.0
            P[m, e] += -2.0
            q[iz + s * T + k] = pb.weight_limit
        for k in range(1, T):
            i, j = iu + s * T + k, iu + s * T + k - 1
            P[i, i] += 2.0 * pb.weight_rate
            P[j, j] += 2.0 * pb.weight_rate
            P[i, j] += -2.0 * pb.weight_rate
            P[j, i] += -2.0 * pb.weight_rate
    return P, q


def hindsight_qp(pb: HindsightProblem, *, eps: float = 1e-6) -> np.ndarray:
    """The optimal machine-torque changes u (2, T), scaled, of one ship.

    Minimises ``sum_s sum_k (Qe_s[k+1] - mu_s)^2 + rho (u_s[k] - u_s[k-1])^2 + lambda z_s[k]``
    over u, the engine torques Qe, their means mu (the optimum's mu is Qe's mean over the
    episode: the cost is the variance of the brake torque), the limit excess z >= 0 and the
    SOC, subject to ``Qe[k+1] = a Qe[k] + (1 - a) (demand[k] - u[k])``, the machine and
    battery-power bounds, the SOC band, ``Qe <= limit + z`` and ``SOC[T] >= soc_end``.
    """
    import osqp
    import scipy.sparse as sp

    d = np.asarray(pb.demand, float)
    T = d.shape[1]
    a = pb.lag
    nu, ne, nz, ns = 2 * T, 2 * T, 2 * T, T
    iu, ie, iz, im, isoc = 0, nu, nu + ne, nu + ne + nz, nu + ne + nz + 2
    nv = isoc + ns
    P, q = _hindsight_objective(pb, T, iu, ie, iz, im, nv)
    rows, lo, hi = [], [], []

    def row(entries, low, high):
        rows.append(entries)
        lo.append(low)
        hi.append(high)

    for s in range(2):
        for k in range(T):
            e, u = ie + s * T + k, iu + s * T + k
            # Qe[k+1] - a Qe[k] + (1 - a) u[k] = (1 - a) demand[k]  (+ a qe0 at k = 0)
            ent = {e: 1.0, u: 1.0 - a}
            rhs = (1.0 - a) * d[s, k]
            if k == 0:
                rhs += a * pb.qe0[s]
            else:
                ent[e - 1] = -a
            row(ent, rhs, rhs)
            row({e: 1.0, iz + s * T + k: -1.0}, -np.inf, pb.limit)
            row({u: 1.0}, pb.u_lo[s], pb.u_hi[s])
            row({iz + s * T + k: 1.0}, 0.0, np.inf)
    lo_soc, hi_soc = pb.soc_band
    for k in range(T):
        row({iu + k: 1.0, iu + T + k: 1.0}, pb.p_lo, pb.p_hi)
        ent = {isoc + k: 1.0, iu + k: pb.soc_gain, iu + T + k: pb.soc_gain}
        rhs = 0.0
        if k == 0:
            rhs = pb.soc0
        else:
            ent[isoc + k - 1] = -1.0
        row(ent, rhs, rhs)
        row({isoc + k: 1.0}, lo_soc, hi_soc)
    row({isoc + T - 1: 1.0}, pb.soc_end, np.inf)
    A = sp.lil_matrix((len(rows), nv))
    for i, ent in enumerate(rows):
        for j, v in ent.items():
            A[i, j] = v
    solver = osqp.OSQP()
    solver.setup(P=sp.triu(P.tocsc(), format="csc"), q=q, A=A.tocsc(), l=np.array(lo),
                 u=np.array(hi), verbose=False, eps_abs=eps, eps_rel=eps, max_iter=200_000,
                 polishing=True)
    res = solver.solve(raise_error=False)
    if res.x is None or res.info.status not in ("solved", "solved inaccurate"):
        raise RuntimeError(f"the hindsight QP was not solved: {res.info.status}")
    return np.asarray(res.x[iu:iu + nu], float).reshape(2, T)


class ReplayPolicy:
    """Replays precomputed actions (T, n_ships, 2) open loop, one row per call."""

    def __init__(self, actions: np.ndarray):
        self.actions = np.asarray(actions, np.float32)
        self.k = 0

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """(the next row of actions, None); zeros after the last row."""
        obs = np.asarray(observation)
        n = obs.shape[0] if obs.ndim == 2 else 1
        a = self.actions[self.k] if self.k < self.actions.shape[0] else \
            np.zeros((n, 2), np.float32)
        self.k += 1
        return (a if obs.ndim == 2 else a[0]), None


def _rollout(scenario, seeds, duration, fidelity, settle, *, actions=None, oracle=None):
    """Physical observations (T+1, n, n_obs), their names and the facts of one rollout.

    The ships sail under the PI governor alone, the ``actions`` (T, n, 2) replayed open loop,
    or, with ``oracle``, the clairvoyant MPC that knows those shaft torques in advance.
    """
    from tqdm.auto import tqdm

    from agents.baselines.mpc import MPCPolicy, mpc_observations, physical_observations
    from agents.baselines.mpc_model import load_mpc
    from ship_env.vector import ShipPropulsionVectorEnv

    env_kw = {"observations": list(mpc_observations()), "fidelity": fidelity,
              "settle": settle}
    venv = ShipPropulsionVectorEnv(len(seeds), scenario=scenario,
                                   max_episode_steps=int(round(duration / 0.5)) + 1,
                                   **{k: v for k, v in env_kw.items() if v is not None})
    f = venv.plant_facts
    n_steps = int(round(duration / f.control_interval))
    names = venv.observation_names
    pol = None
    if oracle is not None:
        cfg, pred, _ = load_mpc()
        pol = MPCPolicy.from_env(venv, cfg=cfg, predictor=pred, oracle=oracle)
    obs, _ = venv.reset(seed=list(seeds))
    rec = [obs.copy()]
    zero = np.zeros((len(seeds), 2), np.float32)
    start = np.ones(len(seeds), bool)
    what = ("clairvoyant MPC" if pol is not None else
            "replay" if actions is not None else "PI governor")
    for k in tqdm(range(n_steps), desc=f"hindsight: rollout of the {what}", unit="step",
                  leave=False, disable=n_steps * len(seeds) < 20_000):
        if pol is not None:
            a = pol.predict(obs, episode_start=start)[0]
        else:
            a = zero if actions is None else np.asarray(actions[k], np.float32)
        start[:] = False
        obs, *_ = venv.step(a)
        rec.append(obs.copy())
    venv.close()
    return physical_observations(np.array(rec), names, f), list(names), f


def hindsight_actions(scenario, seeds, duration, *, fidelity=None, settle=None,
                      iterations: int = HINDSIGHT_ITERATIONS, cfg=None) -> np.ndarray:
    """The hindsight bound's actions (T, n_seeds, 2) for ``scenario`` on ``seeds``.

    See the comment above :data:`HINDSIGHT_ITERATIONS`. ``cfg``: the MPC's control model
    (default: ``configs/baselines/mpc.yaml``).
    """
    from agents.baselines.mpc_model import load_mpc

    cfg = cfg if cfg is not None else load_mpc()[0]
    actions = None
    soc_extra = np.zeros(len(seeds))
    for _ in range(int(iterations)):
        rec, names, f = _rollout(scenario, seeds, duration, fidelity, settle, actions=actions)
        i = {o: names.index(o) for o in names}
        r, m_rated = f.machine_speed_ratio, f.machine_rated_torque
        ms = r * m_rated
        w_m = f.machine_speed_ratio * f.setpoint_speed
        m0 = np.array([f.settled_outputs["machine_torque_port"],
                       f.settled_outputs["machine_torque_stbd"]])
        from agents.baselines.mpc import battery_bounds, machine_bounds

        p_lo, p_hi = battery_bounds(f, m0)
        u_lo, u_hi = machine_bounds(f, m0)
        soc_gain = f.control_interval * w_m * m_rated / f.battery_capacity
        lo, hi = f.soc_limits
        T = rec.shape[0] - 1
        new = np.zeros((T, len(seeds), 2), np.float32)
        for n in range(len(seeds)):
            qp = np.stack([rec[1:, n, i["shaft_torque_port"]],
                           rec[1:, n, i["shaft_torque_stbd"]]])
            qe0 = np.array([rec[0, n, i[f"brake_power_{s}"]] / rec[0, n, i[f"engine_speed_{s}"]]
                            for s in ("port", "stbd")])
            soc0 = float(rec[0, n, i["soc"]])
            if actions is not None:
                # what the last replay fell short of (or exceeded) the start SOC
                soc_extra[n] += soc0 - float(rec[-1, n, i["soc"]])
            pb = HindsightProblem(
                demand=(cfg.load_gain * qp - r * m0[:, None]) / ms, qe0=qe0 / ms,
                lag=cfg.lag, limit=cfg.torque_limit / ms,
                u_lo=u_lo, u_hi=u_hi, p_lo=p_lo, p_hi=p_hi, soc0=soc0,
                soc_gain=soc_gain, soc_band=(lo + cfg.soc_margin, hi - cfg.soc_margin),
                soc_end=min(hi - cfg.soc_margin, soc0 + soc_extra[n]),
                weight_rate=cfg.weight_rate, weight_limit=cfg.weight_limit)
            u = hindsight_qp(pb)
            new[:, n, :] = np.clip(u.T * m_rated / f.torque_per_action, -1.0, 1.0)
        actions = new
    return actions


def hindsight_mpc(scenario, seeds, duration, *, fidelity=None, settle=None,
                  iterations: int = HINDSIGHT_ITERATIONS):
    """The hindsight bound as a clairvoyant MPC: a policy factory ``factory(venv)``.

    The MPC of :mod:`agents.baselines.mpc` whose forecast is the shaft torque the ships meet
    (recorded on the previous rollout of the same seeds: first under the PI governor, then
    under this controller itself, ``iterations`` rollouts in all), re-planned at every step
    from the measured state: the open-loop replay of the whole-episode QP
    (:func:`hindsight_actions`) loses to the causal MPC where the lag model is off (half of
    the one-step torque change is not explained), the feedback does not.
    """
    from agents.baselines.mpc import MPCPolicy

    oracle = None
    for _ in range(int(iterations)):
        rec, names, _ = _rollout(scenario, seeds, duration, fidelity, settle, oracle=oracle)
        i = {o: names.index(o) for o in names}
        oracle = np.stack([rec[:, :, i["shaft_torque_port"]],
                           rec[:, :, i["shaft_torque_stbd"]]], 2)

    def factory(venv):
        return MPCPolicy.from_env(venv, oracle=oracle)

    return factory
