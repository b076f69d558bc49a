"""Training pipeline: config validation, CLI smoke run, resume, determinism, learnability."""

from __future__ import annotations

import json
import re

import gymnasium
import numpy as np
import pytest
import torch

from agents.baselines import PIGovernorPolicy
from agents.config import TrainConfig
from agents.policy import TrainedPolicy
from agents.train import env_kwargs, load_train_config, train
from physics.config import ConfigError
from physics.config.base import from_mapping
from ship_env.vector import ShipPropulsionVectorEnv
from shipsim.cli import main

from .conftest import TINY_ENV


def test_bad_training_config_names_the_key():
    with pytest.raises(ConfigError, match="algorithm"):
        from_mapping(TrainConfig, {"name": "x", "algorithm": "dqn"})
    with pytest.raises(ConfigError, match="n_envs"):
        from_mapping(TrainConfig, {"name": "x", "n_envs": 0})
    for seed in (-1, 2**32, 2**40):        # SB3 seeds NumPy's legacy generator: < 2**32
        with pytest.raises(ConfigError, match=f"'seed'.*got {seed}"):
            from_mapping(TrainConfig, {"name": "x", "seed": seed})
    assert from_mapping(TrainConfig, {"name": "x", "seed": 2**32 - 1}).seed == 2**32 - 1
    with pytest.raises(ConfigError, match="episode_length = 0.2 s .*control_interval = 0.5 s"):
        from_mapping(TrainConfig, {"name": "x", "env": {"episode_length": 0.2}})
    with pytest.raises(ConfigError, match="machine_action = 'available' with action_mode"):
        from_mapping(TrainConfig, {"name": "x", "env": {"action_mode": "setpoint",
                                                         "machine_action": "available"}})
    with pytest.raises(ConfigError, match="batch_size"):
        from_mapping(TrainConfig, {"name": "x", "n_envs": 1, "ppo": {"n_steps": 8,
                                                                      "batch_size": 64}})
    with pytest.raises(ConfigError, match="action_mode"):
        from_mapping(TrainConfig, {"name": "x", "env": {"action_mode": "rudder"}})
    with pytest.raises(ConfigError, match="env_id.*not a registered id"):
        from_mapping(TrainConfig, {"name": "x", "env_id": "CartPole-v1"})
    with pytest.raises(ConfigError, match="env_id.*parametric_roll.*env.scenario"):
        from_mapping(TrainConfig, {"name": "x", "env_id": "ShipPropulsionParamRoll-v0"})
    from_mapping(TrainConfig, {"name": "x", "env_id": "ShipPropulsionParamRoll-v0",
                               "env": {"scenario": "scenarios/parametric_roll.yaml"}})


def test_shipped_training_configs_load():
    from physics.config.loader import config_root

    files = sorted((config_root() / "train").glob("*.yaml"))
    assert files, "no training configs in configs/train"
    for f in files:
        cfg = load_train_config(f)
        assert cfg.name == f.stem


def test_cli_train_smoke_then_resume(tiny_config, tmp_path):
    cfg = tiny_config()
    out = tmp_path / "runs"
    assert main(["train", str(cfg), "--total-timesteps", "128", "--out", str(out),
                 "--no-progress"]) == 0
    run = out / "tiny"
    for f in ("train.yaml", "summary.json", "final/weights.pt", "final/normalization.npz",
              "final/policy.yaml", "final/manifest.json", "best/manifest.json",
              "eval/evaluations.npz", "checkpoints/step_128/manifest.json",
              "checkpoints/step_128/optimizer.pt", "checkpoints/step_128/state.json"):
        assert (run / f).exists(), f
    assert not list(run.rglob("*.pkl")) and not list(run.rglob("*.zip"))
    assert any((run / "tb").rglob("events.out.tfevents*"))
    s = json.loads((run / "summary.json").read_text())
    assert s["total_timesteps"] == 128 and s["seed"] == 0
    # the saved policy acts in the env it was trained on
    pol = TrainedPolicy(run / "final")
    venv = ShipPropulsionVectorEnv(2, **env_kwargs(pol.env_config))
    obs, _ = venv.reset(seed=1)
    a, _ = pol.predict(obs)
    assert a.shape == (2, 2) and np.all(np.isfinite(a))
    with pytest.raises(ValueError, match="expects"):
        pol.predict(obs[:, :5])
    # resume from the last checkpoint up to 256 steps. The evaluation record carries on, and
    # best/ is replaced only by a better evaluation: the record's one evaluation (at 128
    # steps) is made unbeatable here, so best/ must stay as it is (an earlier version started
    # a fresh record with best -inf, and its first evaluation overwrote best/)
    ev = dict(np.load(run / "eval" / "evaluations.npz"))
    assert ev["timesteps"].tolist() == [128]
    ev["results"] = np.full_like(ev["results"], 1e6)
    np.savez(run / "eval" / "evaluations.npz", **ev)
    best = (run / "best" / "weights.pt").read_bytes()
    assert main(["train", str(cfg), "--total-timesteps", "256", "--out", str(out),
                 "--no-progress", "--resume", "latest"]) == 0
    s = json.loads((run / "summary.json").read_text())
    assert s["total_timesteps"] == 256 and s["resumed_from"] == 128
    assert s["evaluations"]["timesteps"] == [128, 256]
    assert s["evaluations"]["mean_reward"][0] == 1e6 and s["best_mean_reward"] == 1e6
    ev = np.load(run / "eval" / "evaluations.npz")
    assert ev["timesteps"].tolist() == [128, 256] and ev["results"].shape == (2, 2)
    assert ev["ep_lengths"].shape == (2, 2)
    assert (run / "best" / "weights.pt").read_bytes() == best


def test_cli_train_bad_resume(tiny_config, tmp_path, capsys):
    cfg = tiny_config()
    assert main(["train", str(cfg), "--out", str(tmp_path), "--resume", "latest",
                 "--no-progress"]) == 2
    assert "no checkpoint" in capsys.readouterr().err


def _params(run):
    policy = TrainedPolicy(run / "final").policy
    return {k: v.clone() for k, v in policy.state_dict().items()}


def test_same_seed_same_training(tiny_config, tmp_path):
    cfg = load_train_config(tiny_config(), total_timesteps=256)
    a = train(cfg, tmp_path / "a", progress=False, tensorboard=False)
    b = train(cfg, tmp_path / "b", progress=False, tensorboard=False)
    pa, pb = _params(a), _params(b)
    assert pa.keys() == pb.keys()
    for k in pa:
        assert torch.equal(pa[k], pb[k]), k
    ea, eb = np.load(a / "eval" / "evaluations.npz"), np.load(b / "eval" / "evaluations.npz")
    np.testing.assert_array_equal(ea["results"], eb["results"])
    c = train(load_train_config(tiny_config(), total_timesteps=256, seed=1), tmp_path / "c",
              progress=False, tensorboard=False)
    assert any(not torch.equal(pa[k], v) for k, v in _params(c).items())


def _episode_return(policy, cfg, seeds):
    venv = ShipPropulsionVectorEnv(len(seeds), max_episode_steps=cfg.episode_steps,
                                   **env_kwargs(cfg.env))
    obs, _ = venv.reset(seed=seeds)
    total = np.zeros(len(seeds))
    actions = []
    for _ in range(cfg.episode_steps - 1):
        a, _ = policy.predict(obs)
        actions.append(a)
        obs, r, _, _, _ = venv.step(a)
        total += r
    return total.mean(), float(np.mean(actions))


def test_short_training_improves_the_evaluation_reward(tiny_config, tmp_path):
    """Learnability: the SOC part pulls towards 0.7 from the initial 0.6, so charging (PTO,
    negative torque) pays, and constant full PTO (curtailed by the battery's charge limit) is
    the best policy: -294.1 against -318.4 for the zero action (the PI baseline, also what the
    untrained network outputs) and -355.7 for full PTI. PPO finds it in 12,288 steps (about
    40 s): measured -294.1 with mean action -0.99 to -1.00 for training seeds 0-3.

    The problem is posed so that it is learnable: the policy sees the SOC only (the other
    observations are noise for this reward), and the discount horizon (gamma 0.9: 10 steps) is
    short against the 40-step episode. With gamma 0.99 (a 100-step horizon) and no observation
    of the time left, the value function learnt that a low SOC goes with a high return-to-go
    (states late in an episode under a discharging policy), and the bootstrapped advantages
    then rewarded discharging: training seeds 1 and 3 converged on full PTI (-355.7)."""
    cfg = load_train_config(tiny_config(
        total_timesteps=12288, n_envs=4,
        env={"reward": {"load": 0.0, "fuel": 0.0, "soc": 100.0, "limits": 0.0,
                        "soc_target": 0.7},
             "observations": ["soc"]},
        ppo={"n_steps": 16, "batch_size": 64, "n_epochs": 10, "learning_rate": 1e-3,
             "log_std_init": -0.5, "gamma": 0.9, "gae_lambda": 0.95},
        eval={"freq": 100_000, "n_episodes": 2}, checkpoint_freq=100_000))
    run = train(cfg, tmp_path, progress=False, tensorboard=False)
    seeds = [5, 6, 7, 8]
    base, _ = _episode_return(PIGovernorPolicy(gymnasium.spaces.Box(-1, 1, (2,))), cfg, seeds)
    trained, mean_action = _episode_return(TrainedPolicy(run / "final"), cfg, seeds)
    assert mean_action < -0.5          # it charges
    assert trained > base + 15.0       # and that is worth it (deterministic; found: +24.3)


def test_training_over_two_scenarios(tiny_config, tmp_path):
    """``extra_scenarios``: the ships split over the scenarios, each group at its own speed
    setting and sea, in one SB3 VecEnv; seeds run on through the groups."""
    from agents.train import make_training_env

    cfg = load_train_config(tiny_config(
        n_envs=4, extra_scenarios=["scenarios/parametric_roll.yaml"],
        eval={"freq": 128, "n_episodes": 2}))
    venv = make_training_env(cfg, 4, info_keys=("ship_speed",))
    assert venv.num_envs == 4
    assert venv.seed(7) == [7, 8, 9, 10]
    obs = venv.reset()
    assert obs.shape == (4, venv.observation_space.shape[0])
    venv.step_async(np.zeros((4, 2)))
    obs, rew, dones, infos = venv.step_wait()
    assert obs.shape[0] == rew.shape[0] == dones.shape[0] == len(infos) == 4
    # head seas at the 24 kn setting in ships 0-1, the 18 kn parametric-roll case in 2-3
    speed = [info["ship_speed"] for info in infos]
    assert min(speed[:2]) > max(speed[2:]) + 2.0
    assert all(set(info) == {"ship_speed"} for info in infos)   # only the entries asked for
    venv.close()
    venv = make_training_env(cfg, 4)                 # training's default: no entries copied
    venv.reset()
    venv.step_async(np.zeros((4, 2)))
    assert venv.step_wait()[3] == [{}, {}, {}, {}]
    venv.close()
    run = train(cfg, tmp_path, progress=False, tensorboard=False)
    assert (run / "final" / "manifest.json").exists()
    with pytest.raises(ConfigError, match="n_envs = 3"):
        load_train_config(tiny_config(name="bad.yaml", n_envs=3,
                                      extra_scenarios=["scenarios/parametric_roll.yaml"]))


def test_learning_rate_anneals_linearly(tiny_config, tmp_path):
    """ppo.learning_rate_final: the Adam step size goes linearly from learning_rate to it over
    total_timesteps (SB3 counts the progress over the whole run, resumed steps included); the
    optimizer state is saved with the checkpoint."""
    from agents.train import LinearLearningRate

    sched = LinearLearningRate(3e-4, 3e-5)
    assert sched(1.0) == pytest.approx(3e-4) and sched(0.0) == pytest.approx(3e-5)
    assert sched(0.5) == pytest.approx(1.65e-4)
    cfg = tiny_config(ppo={"learning_rate": 1e-3, "learning_rate_final": 1e-4})
    out = tmp_path / "runs"
    assert main(["train", str(cfg), "--total-timesteps", "128", "--out", str(out),
                 "--no-progress"]) == 0
    opt = torch.load(out / "tiny" / "checkpoints" / "step_128" / "optimizer.pt",
                     weights_only=True)
    # the one update (after the one rollout of 2 x 64 steps) ran at the end: the final rate
    assert opt["policy"]["param_groups"][0]["lr"] == pytest.approx(1e-4)
    with pytest.raises(ConfigError, match="learning_rate_final"):
        from_mapping(TrainConfig, {"name": "x", "ppo": {"learning_rate_final": -1.0}})




def test_fine_tuning_starts_from_the_policy(tiny_config, tmp_path):
    """init_policy: the run starts from the folder's weights and normalisation statistics and
    trains with this config's schedule and seed; mismatched networks, observations or
    algorithms and missing files are refused."""
    from agents.train import _init_from_policy, make_training_env

    out = tmp_path / "runs"
    src = train(load_train_config(tiny_config()), out, progress=False, tensorboard=False)
    init = str(src / "final")

    def tuned(file, **changes):
        return load_train_config(tiny_config(name=file, **changes), name=file[:-5],
                                 init_policy=init)

    cfg = tuned("tune.yaml", ppo={"learning_rate": 1e-3, "learning_rate_final": 1e-4,
                                  "n_epochs": 3})
    venv, model = _init_from_policy(cfg, make_training_env(cfg, cfg.n_envs), None)
    pa = _params(src)
    for k, v in model.policy.state_dict().items():
        assert torch.equal(pa[k], v), k
    vs = TrainedPolicy(init).normalization
    np.testing.assert_array_equal(venv.obs_rms.mean, vs.obs_mean)
    assert venv.obs_rms.count == vs.obs_count and venv.training
    assert model.lr_schedule(1.0) == pytest.approx(1e-3) and model.n_epochs == 3
    venv.close()
    run = train(cfg, out, progress=False, tensorboard=False)
    assert any(not torch.equal(pa[k], v) for k, v in _params(run).items())
    s = json.loads((run / "summary.json").read_text())
    assert s["init_policy"] == init and s["total_timesteps"] == 128
    assert TrainedPolicy(run / "final").normalization.obs_count > vs.obs_count
    with pytest.raises(ValueError, match="net_arch"):
        train(tuned("arch.yaml", ppo={"net_arch": [8]}), out, progress=False,
              tensorboard=False)
    with pytest.raises(ValueError, match="observes"):
        train(tuned("obs.yaml", env={**TINY_ENV, "observations": ["soc", "ship_speed"]}), out,
              progress=False, tensorboard=False)
    with pytest.raises(ValueError, match="'ppo' policy"):
        train(tuned("sac.yaml", algorithm="sac"), out, progress=False, tensorboard=False)
    with pytest.raises(FileNotFoundError, match="init_policy.*no such folder"):
        train(load_train_config(tiny_config(name="none.yaml"), name="none",
                                init_policy=str(tmp_path / "nowhere")), out,
              progress=False, tensorboard=False)


def test_init_policy_must_mean_the_same_actions_and_observations():
    """init_policy: a policy whose env gave its actions or observations another meaning is
    refused, naming the field and both values. An earlier version compared only the
    algorithm, network and observation names, so the shipped pto_pti policy (machine_action
    'tracking') started a setpoint run: same action shape, other controls."""
    import dataclasses

    import yaml

    from agents.policy import resolve_policy_path
    from agents.train import _check_init_env, _init_from_policy

    shipped = resolve_policy_path("ppo_pto_pti_head_hs6.5")
    cfg = load_train_config("train/ppo_setpoint_head_hs6.5.yaml", init_policy=str(shipped))
    with pytest.raises(ValueError, match=r"env\.action_mode = 'pto_pti'.*= 'setpoint'"):
        _init_from_policy(cfg, None, None)     # refused before the env is used
    meta = yaml.safe_load((shipped / "policy.yaml").read_text())
    base = load_train_config("train/ppo_pto_pti_head_hs6.5_tuned.yaml",
                             init_policy=str(shipped))
    _check_init_env(base, meta, shipped / "policy.yaml")     # its own second stage: accepted
    for field, value in (("machine_action", "rated"), ("max_machine_torque", 0.5),
                         ("control_interval", 1.0), ("wave_preview", (0.0, 60.0)),
                         ("obs_clip", 5.0)):
        cfg = dataclasses.replace(base, env=dataclasses.replace(base.env, **{field: value}))
        with pytest.raises(ValueError, match=rf"env\.{field} = .*this run's env\.{field} = "
                                             rf"{re.escape(repr(value))}"):
            _check_init_env(cfg, meta, shipped / "policy.yaml")
    # a field of the other action mode does not matter
    cfg = dataclasses.replace(base, env=dataclasses.replace(base.env, max_setpoint_offset=0.1))
    _check_init_env(cfg, meta, shipped / "policy.yaml")
