"""The MPC baseline and the hindsight bound: constraints, a brute-force check, determinism."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.optimize import minimize

from agents.baselines.mpc import MPCPolicy, mpc_observations
from agents.baselines.mpc_model import load_mpc
from agents.bounds import HindsightProblem, hindsight_qp
from agents.evaluate import PolicySpec, episode_metrics, policy_spec, run_episodes

pytest.importorskip("osqp")


def _problem(T, rng, **kw):
    base = dict(demand=rng.normal(0.0, 0.6, (2, T)) + 6.0, qe0=np.array([6.0, 6.0]), lag=0.45,
                limit=50.0, u_lo=np.array([-0.7, -0.7]), u_hi=np.array([1.3, 1.3]),
                p_lo=-1.0, p_hi=1.5, soc0=0.6, soc_gain=0.01, soc_band=(0.55, 0.65),
                soc_end=0.6, weight_rate=0.05, weight_limit=1.0)
    base.update(kw)
    return HindsightProblem(**base)


def _cost_and_constraints(pb):
    """The hindsight QP written out directly: simulate the model, compute the cost."""
    T = pb.demand.shape[1]

    def qe(u):
        u = u.reshape(2, T)
        out = np.zeros((2, T))
        prev = pb.qe0.copy()
        for k in range(T):
            prev = pb.lag * prev + (1 - pb.lag) * (pb.demand[:, k] - u[:, k])
            out[:, k] = prev
        return out

    def cost(u):
        e = qe(u)
        uu = u.reshape(2, T)
        var = ((e - e.mean(axis=1, keepdims=True)) ** 2).sum()
        rate = pb.weight_rate * (np.diff(uu, axis=1) ** 2).sum()
        excess = pb.weight_limit * np.clip(e - pb.limit, 0.0, None).sum()
        return var + rate + excess

    def soc(u):
        uu = u.reshape(2, T)
        return pb.soc0 - pb.soc_gain * np.cumsum(uu[0] + uu[1])

    cons = [{"type": "ineq", "fun": lambda u: u.reshape(2, T).sum(0) - pb.p_lo},
            {"type": "ineq", "fun": lambda u: pb.p_hi - u.reshape(2, T).sum(0)},
            {"type": "ineq", "fun": lambda u: soc(u) - pb.soc_band[0]},
            {"type": "ineq", "fun": lambda u: pb.soc_band[1] - soc(u)},
            {"type": "ineq", "fun": lambda u: soc(u)[-1] - pb.soc_end}]
    bounds = [(pb.u_lo[s], pb.u_hi[s]) for s in range(2) for _ in range(T)]
    return cost, cons, bounds


@pytest.mark.parametrize("kw", [
    {},                                                        # interior
    {"u_lo": np.array([-0.1, -0.1]), "u_hi": np.array([0.1, 0.1])},   # torque bounds bind
    {"p_lo": -0.05, "p_hi": 0.05},                             # battery power binds
    {"soc_gain": 0.2, "soc_band": (0.58, 0.62)},               # SOC band binds
])
def test_hindsight_qp_matches_a_brute_force_solution(kw):
    """OSQP on the sparse QP against SLSQP on the cost written out by simulation."""
    rng = np.random.default_rng(3)
    pb = _problem(6, rng, **kw)
    u = hindsight_qp(pb, eps=1e-9)
    cost, cons, bounds = _cost_and_constraints(pb)
    best = None
    for start in (np.zeros(12), rng.uniform(-0.05, 0.05, 12), u.ravel()):
        r = minimize(cost, start, method="SLSQP", bounds=bounds, constraints=cons,
                     options={"ftol": 1e-12, "maxiter": 1000})
        if best is None or r.fun < best.fun:
            best = r
    assert cost(u.ravel()) == pytest.approx(best.fun, rel=1e-4, abs=1e-7)
    assert np.allclose(u.ravel(), best.x, atol=2e-3)
    for c in cons:
        assert np.all(c["fun"](u.ravel()) >= -1e-6)


def test_hindsight_qp_is_deterministic():
    pb = _problem(50, np.random.default_rng(0))
    assert np.array_equal(hindsight_qp(pb), hindsight_qp(pb))


def _mpc_spec(cfg, pred):
    return PolicySpec("mpc", lambda v: MPCPolicy.from_env(v, cfg=cfg, predictor=pred),
                      {"action_mode": "pto_pti", "observations": list(mpc_observations())})


def test_mpc_respects_its_constraints_when_pushed_against_them():
    """No SOC price and a narrow SOC band in heavy head seas: the MPC would drain the battery
    (it does with the band wide); it keeps the SOC inside the band, the machine torque inside
    its rating and the actions inside [-1, 1], with the torque at its bounds at times."""
    cfg, pred, _ = load_mpc()
    cfg = dataclasses.replace(cfg, weight_soc=0.0, soc_margin=0.29)     # band [0.49, 0.61]
    h = run_episodes(_mpc_spec(cfg, pred), "scenarios/head_hs6.5.yaml", [7, 8], 600.0)
    soc = h["soc"]
    assert soc.min() >= 0.49 - 0.003                 # soft bound: within the slack's reach
    assert soc.min() < 0.52                          # it was pushed against it
    m = episode_metrics(h, 30.0)
    assert np.all(m["curtailed"] == 0)               # never asked for more than the machine has
    wide = dataclasses.replace(cfg, soc_margin=0.03)
    h2 = run_episodes(_mpc_spec(wide, pred), "scenarios/head_hs6.5.yaml", [7, 8], 600.0)
    assert h2["soc"].min() < 0.45                    # without the band it drains further


def test_mpc_actions_within_bounds_and_deterministic():
    from ship_env.vector import ShipPropulsionVectorEnv

    cfg, pred, _ = load_mpc()
    runs = []
    for _ in range(2):
        env = ShipPropulsionVectorEnv(2, scenario="scenarios/head_hs6.5.yaml",
                                      observations=list(mpc_observations()),
                                      max_episode_steps=400)
        pol = MPCPolicy.from_env(env, cfg=cfg, predictor=pred)
        obs, _ = env.reset(seed=[3, 4])
        acts = []
        for k in range(200):
            a, _ = pol.predict(obs, episode_start=np.full(2, k == 0))
            acts.append(a)
            obs, *_ = env.step(a)
        runs.append(np.array(acts))
    assert np.array_equal(runs[0], runs[1])
    assert np.all(np.abs(runs[0]) <= 1.0)
    assert np.abs(runs[0]).max() > 0.2               # it acts


def test_mpc_and_hindsight_against_peak_shaving():
    """Two held-out seeds, 600 s: the MPC with preview below the tuned peak shaving, and the
    hindsight bound at least as good as the MPCs; all charge-sustaining."""
    seeds = [10_001, 10_002]
    std = {}
    for tok in ("pi", "peak_shaving", "mpc", "mpc_preview", "hindsight"):
        m = episode_metrics(run_episodes(policy_spec(tok), "scenarios/head_hs6.5.yaml", seeds,
                                         600.0), 60.0)
        std[tok] = 0.5 * (m["power_std_port"] + m["power_std_stbd"]).mean()
        assert np.all(m["charge_sustained"] == 1.0), tok
    assert std["mpc_preview"] < std["peak_shaving"] < std["pi"]
    assert std["hindsight"] <= min(std["mpc"], std["mpc_preview"])


def test_unknown_mpc_keys_are_refused(tmp_path):
    import shutil

    from physics.config.loader import resolve_config_path

    src = resolve_config_path("baselines/mpc.yaml").parent
    for f in ("mpc.yaml", "mpc_predictor.npz", "mpc_preview_predictor.npz"):
        shutil.copy(src / f, tmp_path / f)
    (tmp_path / "mpc.yaml").write_text((tmp_path / "mpc.yaml").read_text() + "horizn: 3\n")
    with pytest.raises(ValueError, match="horizn"):
        load_mpc(tmp_path)
