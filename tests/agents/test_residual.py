"""Residual policies: zero residual is the base controller; training and evaluation round trip."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

from agents.evaluate import evaluate_policies, policy_spec
from agents.residual import ResidualVecEnv, base_controller
from agents.train import load_train_config, train
from physics.config import ConfigError
from ship_env.sb3 import SB3VecEnv
from ship_env.vector import ShipPropulsionVectorEnv

from .conftest import TINY_ENV

OBS = ["brake_power_port", "brake_power_stbd", "engine_speed_port", "engine_speed_stbd", "soc",
       "soc_deviation"]


def test_zero_residual_is_the_base_controller():
    kw = dict(TINY_ENV, observations=OBS, machine_action="rated", domain={"soc": [0.5, 0.7]})
    a = ResidualVecEnv(SB3VecEnv(ShipPropulsionVectorEnv(
        2, autoreset_mode=AutoresetMode.SAME_STEP, **kw)), 0.5)
    direct = ShipPropulsionVectorEnv(2, **kw)
    base = base_controller(direct)
    a.seed(3)
    oa = a.reset()
    ob, _ = direct.reset(seed=3)
    np.testing.assert_array_equal(oa, ob)
    start = np.ones(2, bool)
    for _ in range(20):
        a.step_async(np.zeros((2, 2)))
        oa, *_ = a.step_wait()
        act, _ = base.predict(ob, episode_start=start)
        start[:] = False
        ob, *_ = direct.step(act)
        np.testing.assert_array_equal(oa, ob)


def test_residual_training_and_evaluation(tiny_config, tmp_path):
    cfg = load_train_config(tiny_config(env={**TINY_ENV, "observations": OBS,
                                             "machine_action": "rated"},
                                        residual={"scale": 0.5}))
    run = train(cfg, tmp_path, progress=False, tensorboard=False)
    spec = policy_spec(str(run / "final"))
    assert spec.env["machine_action"] == "rated"
    r = evaluate_policies(["peak_shaving", str(run / "final")], ["head_hs6.5"], [4],
                          duration=10.0, warmup=0.0, settle=10.0, progress=False,
                          fidelity=TINY_ENV["fidelity"])
    assert len(r["labels"]) == 2
    with pytest.raises(ConfigError, match="residual.*machine_action 'rated'"):
        load_train_config(tiny_config(name="bad.yaml", residual={"scale": 0.5},
                                      env={**TINY_ENV, "machine_action": "tracking"}))


def test_relative_authority_follows_the_base_action():
    from agents.residual import Authority

    fixed = Authority(2, 0.5)
    assert np.array_equal(fixed(np.ones((2, 2)), np.ones(2, bool)), np.full((2, 1), 0.5))
    auth = Authority(2, 0.5, relative=1.2, time_constant=10.0, interval=0.5)
    rng = np.random.default_rng(0)
    start = np.ones(2, bool)
    for _ in range(400):
        # ship 0 in a calm sea (base rms 0.01), ship 1 in a rough one (rms 0.6)
        base = rng.normal(size=(2, 2)) * np.array([[0.01], [0.6]])
        a = auth(base, start)
        start[:] = False
    assert a[0, 0] == pytest.approx(1.2 * 0.01, rel=0.5)    # k x rms, a moving estimate
    assert a[1, 0] == 0.5                                   # capped at the scale
    a = auth(np.array([[0.01, 0.01], [0.6, 0.6]]), np.array([False, True]))
    assert a[1, 0] == pytest.approx(0.5) and a[0, 0] < 0.05
    a = auth(np.full((2, 2), 0.01), np.array([False, True]))   # a new episode: a fresh mean
    assert a[1, 0] == pytest.approx(1.2 * 0.01)
    with pytest.raises(ValueError, match="relative_authority"):
        Authority(1, 0.5, relative=0.0)


def test_the_combined_action_keeps_the_soc_window():
    """The base's SOC window acts on base + residual: a residual cannot discharge the battery
    below SOC_0 - soc_window (nor charge it above SOC_0 + soc_window), and inside the window
    the sum passes unchanged."""
    from agents.residual import _combine, base_parameters

    venv = ShipPropulsionVectorEnv(3, observations=OBS, machine_action="rated",
                                   **{k: v for k, v in TINY_ENV.items() if k != "observations"})
    base = base_controller(venv)
    assert base_parameters({"tau": 8.0})["soc_window"] == base.soc_window == 0.04
    obs = np.zeros((3, len(OBS)))
    scale = venv.plant_facts.observation_scales["soc_deviation"]
    obs[:, OBS.index("soc_deviation")] = np.array([-0.06, 0.0, 0.06]) / scale
    b = np.full((3, 2), 0.2)
    res = np.array([[1.0, -1.0]] * 3)
    out = _combine(base, obs, b, res, np.full((3, 1), 0.5))
    np.testing.assert_allclose(out, [[0.0, -0.3], [0.7, -0.3], [0.7, 0.0]], rtol=1e-6)
