"""``shipsim train <configs/train/*.yaml>``: train a Stable-Baselines3 agent on the env.

Runs :func:`agents.train.train` (PPO or SAC on the native vector env, VecNormalize,
evaluation on separate seeds, checkpoints, TensorBoard logs, progress bar) and writes the run
folder ``<out>/<name>`` (see :mod:`agents.train`). ``--resume latest`` (or a checkpoint file)
goes on from the last checkpoint of that run folder; ``--init-policy <folder>`` (or the config's
``init_policy``) fine-tunes a trained policy with the config's hyper-parameters and schedule.
"""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``train`` sub-command."""
    p = sub.add_parser("train", help="train an RL agent (PPO/SAC) on the ship environment",
                       description=__doc__)
    p.add_argument("config", help="training YAML (path, or relative to the configs folder, "
                                  "e.g. train/ppo_pto_pti_head_hs6.5.yaml)")
    p.add_argument("--total-timesteps", type=int, default=None,
                   help="env steps of the run (overrides the config)")
    p.add_argument("--seed", type=int, default=None, help="seed (overrides the config)")
    p.add_argument("--n-envs", type=int, default=None, help="ships stepped together")
    p.add_argument("--out", default="runs", help="parent folder of the run folder (runs)")
    p.add_argument("--name", default=None, help="run name (default: the config's)")
    p.add_argument("--resume", default=None,
                   help="checkpoint .zip of the run, or 'latest'")
    p.add_argument("--init-policy", default=None,
                   help="fine-tune: start from this trained policy folder (overrides the "
                        "config's init_policy)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-tensorboard", action="store_true", help="no TensorBoard logs")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Command body."""
    import json

    from agents.train import load_train_config, train

    cfg = load_train_config(args.config, total_timesteps=args.total_timesteps, seed=args.seed,
                            n_envs=args.n_envs, name=args.name,
                            init_policy=args.init_policy)
    folder = train(cfg, args.out, resume=args.resume, progress=not args.no_progress,
                   tensorboard=not args.no_tensorboard)
    summary = json.loads((folder / "summary.json").read_text())
    print(f"trained {cfg.algorithm.upper()} '{cfg.name}': {summary['total_timesteps']} steps in "
          f"{summary['wall_time_s']:.0f} s ({summary['steps_per_s']:.0f} steps/s); best eval "
          f"reward {summary['best_mean_reward']}; wrote {folder}")
    return 0
