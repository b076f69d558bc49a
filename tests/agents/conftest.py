"""Tiny training configurations for the agent tests (coarse mesh, few wave components)."""

from __future__ import annotations

import pytest
import yaml

TINY_ENV = {
    "scenario": "scenarios/head_hs6.5.yaml",
    "fidelity": {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value",
                 "motion_dt": 0.5, "propulsion_substeps": 5},
    "settle": 10.0,
}


def write_config(path, **changes):
    """A tiny PPO training YAML at ``path`` (a few seconds per thousand steps)."""
    cfg = {
        "name": "tiny",
        "env": dict(TINY_ENV),
        "episode_steps": 40,
        "n_envs": 2,
        "total_timesteps": 128,
        "ppo": {"n_steps": 64, "batch_size": 64, "n_epochs": 2},
        "eval": {"freq": 128, "n_episodes": 2},
        "checkpoint_freq": 128,
    }
    for k, v in changes.items():
        if isinstance(v, dict) and isinstance(cfg.get(k), dict):
            cfg[k] = {**cfg[k], **v}
        else:
            cfg[k] = v
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path


@pytest.fixture
def tiny_config(tmp_path):
    """Factory of tiny training YAMLs in the test's temporary folder."""
    def make(name="tiny.yaml", **changes):
        return write_config(tmp_path / name, **changes)
    return make
