"""The RLlib backend: its env, the export into the policy format, a training smoke test, CLI.

The tests that run RLlib share one local Ray instance (module fixture) and are skipped without
Ray; the CLI's option errors are checked without it.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import gymnasium
import numpy as np
import pytest

from agents.baselines import PIGovernorPolicy
from agents.evaluate import policy_spec, run_episodes
from agents.policy import TrainedPolicy
from agents.train import load_train_config
from shipsim.cli import main

from .conftest import TINY_ENV
from .test_train import _episode_return

LEARNABLE = {
    # tests/agents/test_train.py's learnable problem: SOC only, full PTO (charging) pays
    "total_timesteps": 6144, "n_envs": 4,
    "env": {"reward": {"load": 0.0, "fuel": 0.0, "soc": 100.0, "limits": 0.0,
                       "soc_target": 0.7},
            "observations": ["soc"]},
    "ppo": {"n_steps": 16, "batch_size": 64, "n_epochs": 10, "learning_rate": 1e-3,
            "log_std_init": -0.5, "gamma": 0.9, "gae_lambda": 0.95},
    "eval": {"freq": 3072, "n_episodes": 2}, "checkpoint_freq": 3072,
}

RESIDUAL = {
    # a residual on the peak shaving over two scenarios: every path of the env wrapper
    "episode_steps": 20, "n_envs": 4, "total_timesteps": 128,
    "extra_scenarios": ["scenarios/head_hs6.5_20kn.yaml"],
    "residual": {"scale": 0.5, "relative_authority": 1.2},
    "ppo": {"n_steps": 16, "batch_size": 32, "n_epochs": 2, "net_arch": [16, 8]},
    "eval": {"freq": 100_000, "n_episodes": 2}, "checkpoint_freq": 100_000,
}


@pytest.fixture(scope="module")
def ray_session():
    """One local Ray instance for the module's RLlib tests (each start costs seconds)."""
    pytest.importorskip("ray.rllib")
    from agents.rllib import RaySession

    with RaySession(None):
        yield


def test_env_steps_as_the_sb3_training_env(tiny_config):
    """RLlibShipVectorEnv (NEXT_STEP autoreset) gives the SB3 training env's rewards (SAME_STEP,
    ResidualVecEnv) over two scenarios: the first episode step for step, the second one step
    later (the reset step: reward 0, not done), so the base controller restarts in time."""
    from agents.rllib import RLlibShipVectorEnv
    from agents.train import make_training_env

    cfg = load_train_config(tiny_config(**RESIDUAL))
    env = RLlibShipVectorEnv(4, train_config=cfg, normalize_reward=False)
    assert env.observation_space.shape == (4, env.single_observation_space.shape[0])
    assert env.single_observation_space.dtype == np.float32
    sb3 = make_training_env(cfg, 4)
    sb3.seed(11)
    o_sb3 = sb3.reset()
    o, info = env.reset(seed=11)
    assert info == {}
    np.testing.assert_allclose(o, o_sb3.astype(np.float32))
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (2 * cfg.episode_steps, 4, 2)).astype(np.float32)
    r_sb3, r = [], []
    for a in actions:
        sb3.step_async(a)
        r_sb3.append(sb3.step_wait()[1])
    done_at = []
    for k in range(2 * cfg.episode_steps + 1):
        a = actions[k if k < cfg.episode_steps else max(k - 1, 0)]
        _, rew, term, trunc, _ = env.step(a)
        r.append(rew)
        if (term | trunc).any():
            done_at.append(k)
    assert done_at[0] == cfg.episode_steps - 1
    n = cfg.episode_steps
    # SB3's rewards are float32
    np.testing.assert_allclose(np.array(r[:n]), np.array(r_sb3[:n]), rtol=1e-6)
    np.testing.assert_array_equal(r[n], 0.0)                     # the reset step
    np.testing.assert_allclose(np.array(r[n + 1:]), np.array(r_sb3[n:]), rtol=1e-6)
    # RLlib seeds env runner w with seed + w: its ships are w-1 batches on
    seeded = RLlibShipVectorEnv(4, train_config=cfg, rllib_seed_base=11)
    np.testing.assert_array_equal(seeded.reset(seed=12)[0], env.reset(seed=11)[0])
    np.testing.assert_array_equal(seeded.reset(seed=11)[0], env.reset(seed=11)[0])
    np.testing.assert_array_equal(seeded.reset(seed=13)[0], env.reset(seed=15)[0])
    env.close()
    seeded.close()
    sb3.close()


def test_export_equals_the_rllib_module(ray_session, tiny_config, tmp_path):
    """The exported folder's deterministic action is the RLlib module's (the Gaussian's mean)
    on the MeanStdFilter's observations, to float32 rounding: the independent check of the
    weight mapping; the normalisation is reproduced bit for bit; and the folder evaluates."""
    import torch
    from ray.rllib.connectors.env_to_module import MeanStdFilter

    from agents.evaluate import policy_spec, run_episodes
    from agents.policy_format import read_policy
    from agents.rllib import MODULE_ID, RLlibShipVectorEnv, build_algorithm, train_loop

    cfg = load_train_config(tiny_config(**RESIDUAL))
    algo, runners, per = build_algorithm(cfg, 0)
    try:
        assert (runners, per) == (0, 4)
        run = train_loop(cfg, algo, tmp_path / cfg.name, progress=False, max_iterations=2)
        runner = algo.env_runner_group.local_env_runner
        (filt,) = [c for c in runner._env_to_module.connectors if isinstance(c, MeanStdFilter)]
        module = runner.module
        learner_module = algo.learner_group._learner.module[MODULE_ID]
        # observations: the env's, wider ones, and some beyond the filter's clip
        env = RLlibShipVectorEnv(4, train_config=cfg, normalize_reward=False)
        obs = [env.reset(seed=3)[0]]
        rng = np.random.default_rng(1)
        for _ in range(5):
            obs.append(env.step(rng.uniform(-1, 1, (4, 2)).astype(np.float32))[0])
        env.close()
        obs = np.concatenate(obs)
        obs = np.concatenate([obs, obs + rng.normal(0, 0.2, obs.shape),
                              obs + rng.normal(0, 50.0, obs.shape)]).astype(np.float32)
        z = filt._filters[None](obs, update=False)
        with torch.no_grad():
            out = module.forward_inference({"obs": torch.from_numpy(z)})
            values = learner_module.compute_values({"obs": torch.from_numpy(z)})
        n_act = 2
        mean = out["action_dist_inputs"][:, :n_act].numpy()
        log_std = out["action_dist_inputs"][:, n_act:].numpy()

        saved = read_policy(run / "final")
        assert saved.meta["backend"] == "rllib" and saved.meta["algorithm"] == "ppo"
        assert "residual" in saved.meta
        pol = TrainedPolicy(run / "final")
        zn = pol.normalize(obs)
        np.testing.assert_array_equal(zn, z)                    # exact, clip included
        assert np.abs(z).max() == pytest.approx(cfg.clip_observations)
        with torch.no_grad():
            t = torch.as_tensor(zn)
            dist = pol.policy.get_distribution(t).distribution
            v_sb3 = pol.policy.predict_values(t).squeeze(-1).numpy()
        np.testing.assert_allclose(dist.mean.numpy(), mean, rtol=0, atol=1e-5)
        np.testing.assert_allclose(np.log(dist.stddev.numpy()), log_std, rtol=0, atol=1e-6)
        np.testing.assert_allclose(v_sb3, values.numpy(), rtol=1e-5, atol=1e-5)
        action, _ = pol.predict(obs)
        np.testing.assert_allclose(action, np.clip(mean, -1, 1), rtol=0, atol=1e-5)
        assert np.abs(mean).max() > 1e-3                        # not a trivial comparison
    finally:
        algo.stop()
    s = json.loads((run / "summary.json").read_text())
    assert s["backend"] == "rllib" and s["total_timesteps"] == 128
    assert s["num_env_runners"] == 0 and s["num_envs_per_env_runner"] == 4
    # it evaluates as the SB3 policies do: the residual on the peak shaving, its env settings
    spec = policy_spec(str(run / "final"))
    h = run_episodes(spec, "scenarios/head_hs6.5.yaml", [1, 2], 5.0,
                     fidelity=TINY_ENV["fidelity"], settle=TINY_ENV["settle"])
    assert h["power"].shape == (10, 2, 2) and np.isfinite(h["power"]).all()
    # and it loads where Ray is not installed
    code = ("import sys; sys.modules['ray'] = None\n"
            "import numpy as np\n"
            "from agents.policy import TrainedPolicy\n"
            f"p = TrainedPolicy({str(run / 'final')!r})\n"
            "a, _ = p.predict(np.zeros((3, p.policy.observation_space.shape[0])))\n"
            "assert a.shape == (3, 2) and 'ray' not in [m.split('.')[0] for m in sys.modules"
            " if sys.modules[m] is not None]\n")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=Path(__file__).parents[2])


def test_cli_rllib_training_improves_the_reward(ray_session, tiny_config, tmp_path):
    """``shipsim train --backend rllib`` with one remote env runner learns the learnable
    problem of test_train.py: charging at full PTO (-294.1) against the zero action of the PI
    baseline and of the untrained network (-318.4) in 6,144 steps; measured -294.1 with mean
    action -1.00 for seeds 0-3 (with 12,288 steps too; 4,096 were enough)."""
    cfg_file = tiny_config(**LEARNABLE)
    out = tmp_path / "runs"
    assert main(["train", str(cfg_file), "--backend", "rllib", "--env-runners", "1",
                 "--out", str(out), "--no-progress"]) == 0
    run = out / "tiny"
    for f in ("train.yaml", "summary.json", "final/manifest.json", "best/manifest.json",
              "eval/evaluations.npz", "checkpoints/step_3072/manifest.json"):
        assert (run / f).exists(), f
    s = json.loads((run / "summary.json").read_text())
    assert s["total_timesteps"] == 6144 and s["num_env_runners"] == 1
    assert s["steps_per_s"] > 0 and len(s["training_history"]) == 6144 // 64
    assert s["evaluations"]["timesteps"] == [3072, 6144]
    cfg = load_train_config(cfg_file)
    seeds = [5, 6, 7, 8]
    base, _ = _episode_return(PIGovernorPolicy(gymnasium.spaces.Box(-1, 1, (2,))), cfg, seeds)
    trained, mean_action = _episode_return(TrainedPolicy(run / "final"), cfg, seeds)
    assert mean_action < -0.5          # it charges
    assert trained > base + 15.0       # and that is worth it


def test_cli_backend_option_errors(tiny_config, capsys, monkeypatch):
    """Options of the other backend and a missing Ray are clear errors."""
    cfg = str(tiny_config())
    assert main(["train", cfg, "--backend", "rllib", "--resume", "latest"]) == 2
    assert "--resume: an option of --backend sb3 only" in capsys.readouterr().err
    assert main(["train", cfg, "--backend", "rllib", "--init-policy", "x"]) == 2
    assert "--init-policy: an option of --backend sb3" in capsys.readouterr().err
    assert main(["train", cfg, "--address", "auto", "--env-runners", "2"]) == 2
    assert "--address, --env-runners: an option of --backend rllib only" \
        in capsys.readouterr().err
    monkeypatch.setitem(sys.modules, "ray", None)          # as if Ray were not installed
    assert main(["train", cfg, "--backend", "rllib"]) == 2
    assert 'pip install -e ".[cluster]"' in capsys.readouterr().err


def test_cli_rllib_refuses_sac(tiny_config, capsys):
    """SAC trains with --backend sb3 only (refused before Ray starts)."""
    pytest.importorskip("ray.rllib")
    assert main(["train", str(tiny_config(name="sac.yaml", algorithm="sac")), "--backend",
                 "rllib"]) == 2
    assert "the RLlib backend trains PPO only" in capsys.readouterr().err


def test_cli_rllib_trains_the_shipped_voyage_config(ray_session, tmp_path):
    """The shipped PPO config (train/ppo_pto_pti_voyage.yaml: 12 ships over three speed
    settings, domain randomisation, the residual on the peak shaving) trains one update
    (12,288 steps) with RLlib, and its policy evaluates like an SB3 one."""
    out = tmp_path / "runs"
    assert main(["train", "train/ppo_pto_pti_voyage.yaml", "--backend", "rllib",
                 "--total-timesteps", "12288", "--env-runners", "1", "--out", str(out),
                 "--no-progress"]) == 0
    run = out / "ppo_pto_pti_voyage"
    s = json.loads((run / "summary.json").read_text())
    assert s["total_timesteps"] == 12288
    h = run_episodes(policy_spec(str(run / "final")), "scenarios/head_hs6.5.yaml", [3], 30.0)
    assert h["power"].shape[1] == 1 and np.all(np.isfinite(h["power"]))
