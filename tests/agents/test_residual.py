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
