"""The shipped policies: files, configs, and that they act in the env they were trained on."""

from __future__ import annotations

import numpy as np
import pytest

from agents.config import TrainConfig
from agents.policy import SHIPPED_DIR, TrainedPolicy, resolve_policy_path, shipped_policies
from agents.train import env_kwargs
from physics.config.base import from_mapping
from ship_env.vector import ShipPropulsionVectorEnv

SHIPPED = shipped_policies()


def test_a_pto_pti_policy_for_head_seas_is_shipped():
    assert "ppo_pto_pti_head_hs6.5" in SHIPPED or "sac_pto_pti_head_hs6.5" in SHIPPED


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_policy_files_and_configs(name):
    import yaml

    folder = SHIPPED_DIR / name
    for f in ("manifest.json", "weights.pt", "normalization.npz", "policy.yaml", "train.yaml",
              "summary.json"):
        assert (folder / f).exists(), f
    assert sum(p.stat().st_size for p in folder.iterdir()) < 2_000_000   # "small"
    cfg = from_mapping(TrainConfig, yaml.safe_load((folder / "train.yaml").read_text()))
    pol = TrainedPolicy(name)
    assert resolve_policy_path(name) == folder
    assert pol.env_config.action_mode == cfg.env.action_mode
    assert pol.env_config.observations is not None     # spelt out


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_policy_acts_within_bounds(name):
    """The deterministic action is the network's mean on the normalised observation, clipped
    to the action space (SB3's predict), at the settling the policy was trained with."""
    pol = TrainedPolicy(name)
    venv = ShipPropulsionVectorEnv(2, **env_kwargs(pol.env_config))
    obs, _ = venv.reset(seed=[1, 2])
    policy = pol.policy
    for _ in range(5):
        a, _ = pol.predict(obs)
        assert a.shape == venv.action_space.shape
        obs_t = policy.obs_to_tensor(pol.normalize(obs))[0]
        mean = policy.get_distribution(obs_t).distribution.mean.detach().cpu().numpy()
        assert np.all(np.isfinite(mean))
        np.testing.assert_allclose(a, np.clip(mean, -1.0, 1.0), rtol=1e-6, atol=1e-7)
        obs, *_ = venv.step(a)
