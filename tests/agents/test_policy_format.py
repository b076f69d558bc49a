"""The policy folder format: nothing is executed on load, every file is checked."""

from __future__ import annotations

import json
import pickle
import shutil

import numpy as np
import pytest
import torch

from agents.policy import TrainedPolicy, resolve_policy_path
from agents.policy_format import (
    PolicyFormatError,
    read_policy,
    verify,
    write_manifest,
)
from shipsim.cli import main


class _Payload:
    """Unpickling this creates the file ``path`` (what a crafted policy would do)."""

    def __init__(self, path):
        self.path = str(path)

    def __reduce__(self):
        return (open, (self.path, "w"))


@pytest.fixture
def shipped(tmp_path):
    dst = tmp_path / "pol"
    shutil.copytree(resolve_policy_path("ppo_pto_pti_head_hs6.5"), dst)
    return dst


def test_shipped_policy_verifies_and_round_trips(shipped):
    files = verify(shipped)
    assert {"policy.yaml", "weights.pt", "normalization.npz"} <= set(files)
    saved = read_policy(shipped)
    assert saved.meta["network"]["activation"] == "Tanh"
    assert saved.normalization.norm_obs and saved.normalization.obs_mean.ndim == 1


def test_missing_and_altered_files_are_named(shipped):
    (shipped / "normalization.npz").unlink()
    with pytest.raises(PolicyFormatError, match=r"normalization\.npz is missing"):
        TrainedPolicy(shipped)
    shutil.rmtree(shipped)
    shutil.copytree(resolve_policy_path("ppo_pto_pti_head_hs6.5"), shipped)
    w = bytearray((shipped / "weights.pt").read_bytes())
    w[-100] ^= 0xFF
    (shipped / "weights.pt").write_bytes(bytes(w))
    with pytest.raises(PolicyFormatError, match=r"weights\.pt has been altered"):
        TrainedPolicy(shipped)
    (shipped / "manifest.json").write_text(json.dumps({"format": "shipsim-policy",
                                                       "version": 99, "files": {}}))
    with pytest.raises(PolicyFormatError, match="format version 99"):
        TrainedPolicy(shipped)


def test_crafted_weights_do_not_run(shipped, tmp_path):
    """A weights.pt that is a pickle with a payload (and a manifest made to match): the
    restricted loader refuses it, and the payload's file is never created."""
    marker = tmp_path / "pwned_weights"
    torch.save({"policy": {}, "x": _Payload(marker)}, shipped / "weights.pt",
               _use_new_zipfile_serialization=True)
    write_manifest(shipped)
    with pytest.raises(PolicyFormatError, match=r"weights\.pt: not a plain tensor file"):
        TrainedPolicy(shipped)
    assert not marker.exists()


def test_crafted_statistics_do_not_run(shipped, tmp_path):
    marker = tmp_path / "pwned_npz"
    np.savez(shipped / "normalization.npz", obs_mean=np.array([_Payload(marker)], object))
    write_manifest(shipped)
    with pytest.raises(PolicyFormatError, match="not a plain-array"):
        TrainedPolicy(shipped)
    assert not marker.exists()


def test_old_pickle_format_is_refused_without_running(tmp_path):
    """The old format (model.zip + vecnormalize.pkl) is refused before anything is read, with
    the conversion command; a payload in its pickle never runs."""
    marker = tmp_path / "pwned_pkl"
    old = tmp_path / "old"
    old.mkdir()
    (old / "vecnormalize.pkl").write_bytes(pickle.dumps(_Payload(marker)))
    (old / "model.zip").write_bytes(b"PK")
    (old / "policy.yaml").write_text("algorithm: ppo\n")
    with pytest.raises(PolicyFormatError, match="old pickle-based format.*shipsim policy "
                                                 "convert"):
        TrainedPolicy(old)
    assert main(["evaluate", "--policies", str(old), "--seeds", "1", "--duration", "10",
                 "--out", str(tmp_path / "ev")]) == 2
    assert not marker.exists()


def test_convert_keeps_the_actions(tmp_path):
    """An old-format folder written by SB3 itself converts to the same deterministic actions."""
    import yaml
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    venv = VecNormalize(make_vec_env("Pendulum-v1", n_envs=2, seed=0))
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=64, seed=0,
                policy_kwargs={"net_arch": [16], "log_std_init": -1.0})
    model.learn(128)
    old = tmp_path / "old"
    old.mkdir()
    model.save(old / "model.zip")
    venv.save(str(old / "vecnormalize.pkl"))
    (old / "policy.yaml").write_text(yaml.safe_dump({"algorithm": "ppo", "name": "pend"}))
    obs = np.random.default_rng(3).normal(size=(32, 3))
    expected, _ = model.predict(venv.normalize_obs(obs), deterministic=True)
    assert main(["policy", "convert", str(old), "--out", str(tmp_path / "new")]) == 0
    got, _ = TrainedPolicy(tmp_path / "new").predict(obs)
    np.testing.assert_array_equal(got, expected)
    assert main(["policy", "info", str(tmp_path / "new")]) == 0
