"""The MPC baseline and the hindsight bound: constraints, a brute-force check, determinism."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.optimize import minimize

from agents.baselines.mpc import MPCPolicy, mpc_observations
from agents.baselines.mpc_model import load_mpc
from agents.bounds import HindsightProblem, hindsight_qp, lag_response
from agents.evaluate import PolicySpec, episode_metrics, policy_spec, run_episodes

pytest.importorskip("osqp")


def _problem(T, rng, **kw):
    base = dict(base=rng.normal(0.0, 0.6, (2, T)) + 6.0, response=lag_response(0.45, 4),
                u_ref=np.zeros((2, T)), limit=50.0, u_lo=np.array([-0.7, -0.7]),
                u_hi=np.array([1.3, 1.3]),
                p_lo=-1.0, p_hi=1.5, soc0=0.6, soc_gain=0.01, soc_band=(0.55, 0.65),
                soc_end=0.6, weight_rate=0.05, weight_limit=1.0)
    base.update(kw)
    return HindsightProblem(**base)


def _cost_and_constraints(pb):
    """The hindsight QP written out directly: simulate the model, compute the cost."""
    T = pb.base.shape[1]

    def qe(u):
        du = u.reshape(2, T) - pb.u_ref
        out = pb.base.copy()
        for k in range(T):
            for i in range(min(len(pb.response), k + 1)):
                out[:, k] += pb.response[i] * du[:, k - i]
        return out

    def cost(u):
        e = qe(u)
        uu = u.reshape(2, T)
        var = ((e - e.mean(axis=1, keepdims=True)) ** 2).sum()
        rate = pb.weight_rate * (np.diff(uu, axis=1) ** 2).sum()
        excess = pb.weight_limit * np.clip(e - pb.limit, 0.0, None).sum()
        return var + rate + excess + pb.weight_trust * ((uu - pb.u_ref) ** 2).sum()

    def soc(u):
        uu = u.reshape(2, T)
        step = np.zeros(T) if pb.soc_step is None else pb.soc_step
        return pb.soc0 + np.cumsum(step - pb.soc_gain * (uu[0] + uu[1]))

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
    {"u_ref": np.array([[0.3, -0.2, 0.1, 0.0, 0.5, -0.4], [0.2] * 6]), "weight_trust": 0.3,
     "soc_step": np.array([0.004, -0.002, 0.001, 0.0, -0.003, 0.002]),
     "response": np.array([-0.3, -0.2, 0.1])},                 # a learning step
])
def test_hindsight_qp_matches_a_brute_force_solution(kw):
    """Clarabel on the sparse QP against SLSQP on the cost written out by simulation."""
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


def test_lag_response_takes_a_sustained_torque_off_the_engine():
    assert lag_response(0.45, 200).sum() == pytest.approx(-1.0)
    assert lag_response(0.45, 3) == pytest.approx([-0.55, -0.55 * 0.45, -0.55 * 0.45 ** 2])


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


@pytest.mark.slow
def test_mpc_and_hindsight_against_peak_shaving():
    """Two held-out seeds, 600 s of heavy head seas: the MPC with preview below the tuned peak
    shaving, and the hindsight bound at least as good as the MPCs; all charge-sustaining (about
    a minute: behind the slow marker)."""
    seeds = [10_001, 10_002]
    std = {}
    for tok in ("pi", "peak_shaving", "mpc", "mpc_preview", "hindsight"):
        m = episode_metrics(run_episodes(policy_spec(tok), "scenarios/head_hs6.5.yaml", seeds,
                                         600.0), 60.0)
        std[tok] = 0.5 * (m["power_std_port"] + m["power_std_stbd"]).mean()
        assert np.all(m["charge_sustained"] == 1.0), tok
    assert std["mpc_preview"] < std["peak_shaving"] < std["pi"]
    assert std["hindsight"] <= min(std["mpc"], std["mpc_preview"])


def test_hindsight_learns_what_the_machines_can_absorb():
    """A moderate bow-quartering sea (Hs 4 m, Tz 10 s, 135 deg, 20 kn), where the fluctuation
    is within the machines' and the battery's reach: learning from the PI governor alone (no
    warm start) takes nearly all of it off the engines, far beyond the causal MPC; the chosen
    iterate sustains the charge, and the bound is deterministic and replays as learnt."""
    from agents.bounds import ReplayPolicy, hindsight_actions
    from agents.evaluate import CHARGE_TOLERANCE
    from agents.matrix import Cell
    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig

    sc = Cell(4.0, 10.0, 135.0, 20.0).scenario(load(ScenarioConfig, "scenarios/head_hs6.5.yaml"))
    seeds = [10_003]
    res = hindsight_actions(sc, seeds, 300.0, iterations=6, warm_starts=(), warmup=0.0,
                            progress=False)
    assert res.power_std.shape == (7, 1) and res.labels[0] == "pi"
    best = res.best[0]
    assert res.power_std[best, 0] < 0.2 * res.power_std[0, 0]
    assert abs(res.soc_change[best, 0]) <= CHARGE_TOLERANCE
    again = hindsight_actions(sc, seeds, 300.0, iterations=6, warm_starts=(), warmup=0.0,
                              progress=False)
    assert np.array_equal(res.actions, again.actions)
    std = {}
    for tok in ("pi", "mpc"):
        m = episode_metrics(run_episodes(policy_spec(tok), sc, seeds, 300.0), 0.0)
        std[tok] = 0.5 * (m["power_std_port"] + m["power_std_stbd"]).mean()
    spec = PolicySpec("hindsight", lambda v: ReplayPolicy(res.actions), {"action_mode": "pto_pti"})
    m = episode_metrics(run_episodes(spec, sc, seeds, 300.0), 0.0)
    std["hindsight"] = 0.5 * (m["power_std_port"] + m["power_std_stbd"]).mean()
    # the replay is the learnt rollout (the statistics differ only by the first sample)
    assert std["hindsight"] == pytest.approx(res.power_std[best, 0] / 1e6, rel=0.02)
    assert std["hindsight"] < 0.5 * std["mpc"] < std["pi"]


def test_hindsight_starts_from_the_best_warm_start():
    """With the MPC as warm start the bound is never worse than the MPC's own trajectory, whose
    open-loop replay reproduces the closed-loop run exactly."""
    from agents.bounds import hindsight_actions, policy_actions

    seeds = [10_004]
    res = hindsight_actions("scenarios/head_hs6.5.yaml", seeds, 200.0, iterations=2,
                            warm_starts=("mpc",), progress=False)
    assert res.labels == ("pi", "mpc", "iteration 1", "iteration 2")
    assert res.power_std[res.best[0], 0] <= res.power_std[1, 0]
    acts = policy_actions("mpc", "scenarios/head_hs6.5.yaml", seeds, 200.0)
    h_mpc = run_episodes(policy_spec("mpc"), "scenarios/head_hs6.5.yaml", seeds, 200.0)
    from agents.bounds import ReplayPolicy

    spec = PolicySpec("replay", lambda v: ReplayPolicy(acts), {"action_mode": "pto_pti"})
    h_rep = run_episodes(spec, "scenarios/head_hs6.5.yaml", seeds, 200.0)
    assert np.array_equal(h_mpc["power"], h_rep["power"])


def test_unknown_mpc_keys_are_refused(tmp_path):
    import shutil

    from physics.config.loader import resolve_config_path

    src = resolve_config_path("baselines/mpc.yaml").parent
    for f in ("mpc.yaml", "mpc_predictor.npz", "mpc_preview_predictor.npz"):
        shutil.copy(src / f, tmp_path / f)
    (tmp_path / "mpc.yaml").write_text((tmp_path / "mpc.yaml").read_text() + "horizn: 3\n")
    with pytest.raises(ValueError, match="horizn"):
        load_mpc(tmp_path)


def _blend_run(radar_noise, history_gain, steps=1500, N=6, seed=0):
    """A ForecastBlend fed with forecasts of a known series: the radar's is the truth plus
    independent noise, the history's a shrunk truth. Mean squared errors of the radar, the
    history and the combination over the second half, and the last weights."""
    from agents.baselines.mpc import ForecastBlend

    rng = np.random.default_rng(seed)
    t = np.arange(steps + N + 1)
    y = np.sin(0.31 * t)[:, None] * np.array([1.0, 0.8]) + 0.1 * rng.normal(size=(t.size, 2))
    blend = ForecastBlend(1, N, np.exp(-1 / 120))
    err = {"radar": [], "history": [], "blend": []}
    for k in range(steps):
        truth = y[k + 1:k + N + 1].T[None]                           # (1, 2, N)
        radar = truth + radar_noise * rng.normal(size=truth.shape)
        history = history_gain * truth
        comb = blend.update(y[k][None], history, radar, np.array([k == 0]))
        if k >= steps // 2:
            for name, f in (("radar", radar), ("history", history), ("blend", comb)):
                err[name].append(((f - truth) ** 2).mean())
    return {k: float(np.mean(v)) for k, v in err.items()}, blend.weight[0]


def test_forecast_blend_trusts_the_forecast_that_has_been_right():
    good, w = _blend_run(radar_noise=0.05, history_gain=0.3)
    assert np.all(w > 0.9)                          # the radar's is nearly exact
    assert good["blend"] <= 1.1 * good["radar"]
    bad, w = _blend_run(radar_noise=2.0, history_gain=0.7)
    assert np.all(w < 0.15)                         # the radar's is noise: the history's wins
    assert bad["blend"] <= 1.1 * bad["history"]
    mid, w = _blend_run(radar_noise=0.4, history_gain=0.5)
    assert mid["blend"] < min(mid["radar"], mid["history"])   # each has what the other lacks
    assert np.all((w > 0.2) & (w < 0.9))


def test_forecast_blend_starts_each_episode_on_the_history_forecast():
    from agents.baselines.mpc import ForecastBlend

    N = 4
    blend = ForecastBlend(2, N, 0.99)
    ones, zeros = np.ones((2, 2, N)), np.zeros((2, 2, N))
    for k in range(3 * N):
        out = blend.update(np.ones((2, 2)), zeros, ones, np.array([k == 0, k == 0]))
    assert np.allclose(blend.weight, 1.0) and np.allclose(out, 1.0)
    out = blend.update(np.ones((2, 2)), zeros, ones, np.array([True, False]))
    assert np.allclose(out[0], 0.0) and np.allclose(out[1], 1.0)
    assert np.allclose(blend.weight[0], 0.0)
    with pytest.raises(ValueError, match="factor"):
        ForecastBlend(1, N, 1.0)
