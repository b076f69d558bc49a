"""The native vector env: make_vec default, equality with single envs, autoreset, SB3 adapter."""

from __future__ import annotations

import gymnasium as gym
import numba
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

import ship_env

FAST = {"fidelity": {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value"},
        "settle": 10.0}
KEYS = ("reward_load", "reward_fuel", "reward_soc", "reward_limits", "soc", "fuel_kg",
        "brake_power_port", "sea_seed", "hs", "status", "time")


def test_make_vec_uses_native_vector_env():
    venv = gym.make_vec("ShipPropulsion-v0", num_envs=3, **FAST)
    assert isinstance(venv, ship_env.ShipPropulsionVectorEnv)
    assert venv.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert venv.max_episode_steps == ship_env.MAX_EPISODE_STEPS
    assert venv.observation_space.shape == (3, len(ship_env.spaces.DEFAULT_OBSERVATIONS))
    assert venv.action_space.shape == (3, 2)


@pytest.mark.parametrize("mode, machine_action, quadrature", [
    ("pto_pti", "rated", "vertex"), ("both", "rated", "vertex"), ("pto_pti", "tracking", "vertex"),
    ("pto_pti", "rated", "edge_midpoint")])
def test_vector_equals_single_envs_bit_for_bit(mode, machine_action, quadrature):
    """The vector env's ships share one row of the Froude-Krylov scratch
    (:mod:`physics.plant.stack`): with either pressure rule, nothing of one ship's integration
    reaches the next ship's."""
    n, steps = 3, 12
    fidelity = {**FAST["fidelity"], "pressure_quadrature": quadrature}
    kw = {**FAST, "fidelity": fidelity, "action_mode": mode, "wave_preview": (30.0,),
          "hs_range": (3.0, 6.5), "machine_action": machine_action}
    venv = gym.make_vec("ShipPropulsion-v0", num_envs=n, **kw)
    envs = [gym.make("ShipPropulsion-v0", **kw) for _ in range(n)]
    rng = np.random.default_rng(7)
    vo, vi = venv.reset(seed=40)
    so = [e.reset(seed=40 + i) for i, e in enumerate(envs)]
    for i in range(n):
        np.testing.assert_array_equal(vo[i], so[i][0])
        assert vi["sea_seed"][i] == so[i][1]["sea_seed"]
    n_act = venv.single_action_space.shape[0]
    for _ in range(steps):
        a = rng.uniform(-1.1, 1.1, (n, n_act))
        vo, vr, vt, vtr, vi = venv.step(a)
        for i, e in enumerate(envs):
            o, r, t, tr, info = e.step(a[i])
            # the same compiled kernel runs both: equality is exact (tolerance 0 < 1e-12)
            np.testing.assert_array_equal(vo[i], o)
            assert vr[i] == r and vt[i] == t and vtr[i] == tr
            for k in KEYS:
                assert vi[k][i] == info[k], k


def test_vector_determinism():
    def run():
        venv = gym.make_vec("ShipPropulsion-v0", num_envs=2, action_mode="both", **FAST)
        obs, _ = venv.reset(seed=5)
        rng = np.random.default_rng(0)
        out = [obs]
        for _ in range(6):
            o, r, *_rest, info = venv.step(rng.uniform(-1, 1, (2, 4)))
            out += [o, r, info["reward_fuel"], info["sea_seed"]]
        return out
    for a, b in zip(run(), run(), strict=True):
        np.testing.assert_array_equal(a, b)


def test_next_step_autoreset_after_truncation():
    venv = gym.make_vec("ShipPropulsion-v0", num_envs=2, max_episode_steps=2, **FAST)
    _, info0 = venv.reset(seed=1)
    a = np.zeros((2, 2))
    _, _, _, tr1, _ = venv.step(a)
    _, _, _, tr2, _ = venv.step(a)
    assert not tr1.any() and tr2.all()
    obs, r, te, tr, info = venv.step(a)   # the reset step
    assert (r == 0).all() and not te.any() and not tr.any()
    assert (info["time"] == 0).all()
    assert (info["sea_seed"] != info0["sea_seed"]).all()
    assert "reward_load" not in info or not info["_reward_load"].any()


def test_same_step_autoreset_returns_final_obs():
    venv = ship_env.ShipPropulsionVectorEnv(2, max_episode_steps=2, autoreset_mode="SameStep",
                                            **FAST)
    venv.reset(seed=1)
    venv.step(np.zeros((2, 2)))
    obs, r, te, tr, info = venv.step(np.zeros((2, 2)))
    assert tr.all() and info["_final_obs"].all()
    assert (info["time"] == 0).all()
    # Gymnasium's format: final_info is a dict of arrays with ``_key`` masks
    assert info["final_info"]["time"][0] == pytest.approx(1.0)
    assert info["final_info"]["_time"].all()
    assert not np.array_equal(info["final_obs"][0], obs[0])


def test_same_step_final_info_has_the_sync_vector_env_format():
    """final_obs / final_info as Gymnasium's SyncVectorEnv gives them in SameStep mode."""
    kw = dict(max_episode_steps=2, **FAST)
    native = ship_env.ShipPropulsionVectorEnv(2, autoreset_mode="SameStep", **kw)
    sync = gym.make_vec("ShipPropulsion-v0", num_envs=2, vectorization_mode="sync",
                        vector_kwargs={"autoreset_mode": AutoresetMode.SAME_STEP}, **kw)
    results = []
    for venv in (native, sync):
        venv.reset(seed=1)
        venv.step(np.zeros((2, 2)))
        results.append(venv.step(np.zeros((2, 2)))[4])
    a, b = results
    assert a["final_obs"].dtype == object and b["final_obs"].dtype == object
    assert isinstance(a["final_info"], dict) and isinstance(b["final_info"], dict)
    for key in ("time", "reward_load", "soc", "status"):
        np.testing.assert_allclose(a["final_info"][key], b["final_info"][key], rtol=1e-12)
        assert a["final_info"][f"_{key}"].all() and b["final_info"][f"_{key}"].all()
    # every entry, mask and dtype of the vector infos (built from the batch's arrays at once)
    # as Gymnasium's aggregation of the single envs' info dicts gives them
    for x, y in ((a, b), (a["final_info"], b["final_info"])):
        keys = {k for k in y if k not in ("final_obs", "_final_obs", "final_info",
                                          "_final_info")}
        assert keys == {k for k in x if k not in ("final_obs", "_final_obs", "final_info",
                                                  "_final_info")}
        for k in keys:
            np.testing.assert_array_equal(x[k], y[k], err_msg=k)
            assert x[k].dtype == y[k].dtype, k


def test_vector_bad_actions():
    venv = ship_env.ShipPropulsionVectorEnv(2, **FAST)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros(2))
    with pytest.raises(ValueError, match=r"action\[1, 0\].*not finite"):
        venv.step(np.array([[0.0, 0.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError, match="num_envs"):
        ship_env.ShipPropulsionVectorEnv(0, **FAST)


def test_sb3_adapter_trains_without_subprocvecenv():
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecEnv

    from ship_env.sb3 import make_sb3_vec_env

    venv = make_sb3_vec_env("ShipPropulsion-v0", 2, max_episode_steps=8, **FAST)
    assert isinstance(venv, VecEnv)
    obs = venv.reset()
    assert obs.shape == (2, len(ship_env.spaces.DEFAULT_OBSERVATIONS))
    dones_seen = False
    for _ in range(8):
        obs, rew, dones, infos = venv.step(np.zeros((2, 2), np.float32))
        if dones.any():
            dones_seen = True
            assert infos[0]["TimeLimit.truncated"] and "terminal_observation" in infos[0]
            # the ended episode's last info, not the new episode's reset info
            assert infos[0]["time"] == pytest.approx(8 * 0.5)
            assert "reward_load" in infos[0]
    assert dones_seen
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=16, n_epochs=1, seed=0, device="cpu")
    model.learn(16)
    action, _ = model.predict(obs, deterministic=True)
    assert action.shape == (2, 2)


@pytest.mark.slow
@pytest.mark.parametrize("machine_action", ["rated", "tracking"])
def test_parallel_kernel_equals_serial(machine_action):
    """The prange kernel (compiles for about a minute) gives the serial trajectories exactly,
    also with the per-batch plant model of machine_action "tracking"."""
    kw = {**FAST, "action_mode": "both", "wave_preview": (20.0,),
          "machine_action": machine_action}
    a = ship_env.ShipPropulsionVectorEnv(4, parallel=True, **kw)
    b = ship_env.ShipPropulsionVectorEnv(4, **kw)
    oa, _ = a.reset(seed=3)
    ob, _ = b.reset(seed=3)
    rng = np.random.default_rng(2)
    for _ in range(6):
        act = rng.uniform(-1, 1, (4, 4))
        oa, ra, *_ = a.step(act)
        ob, rb, *_ = b.step(act)
        np.testing.assert_array_equal(oa, ob)
        np.testing.assert_array_equal(ra, rb)


@pytest.mark.slow
def test_parallel_batch_refuses_too_few_scratch_rows():
    """The threads' Froude-Krylov scratch rows are checked before the prange kernel runs: a
    batch whose stacked scratch has fewer rows than the threads need is refused."""
    from numba import typed

    from physics.plant.stack import stack

    venv = ship_env.ShipPropulsionVectorEnv(2, parallel=True, **FAST)
    b = venv._batch
    assert b.ships[1].fk.verts_e.shape[0] == 2 * numba.config.NUMBA_NUM_THREADS - 1
    builder = b.plant.builder
    short = typed.List()
    short.append(stack(builder.ship_arrays(builder.sea(0)), 2, fk_rows=1))
    b._ships_list = short
    if numba.get_num_threads() > 1:
        with pytest.raises(RuntimeError, match="Froude-Krylov scratch"):
            b.step(np.ones(2, bool))
