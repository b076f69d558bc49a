"""``shipsim train <configs/train/*.yaml>``: train an RL agent on the env.

``--backend sb3`` (default) runs :func:`agents.train.train` (Stable-Baselines3 PPO or SAC on
the native vector env, VecNormalize, evaluation on separate seeds, checkpoints, TensorBoard
logs, progress bar) and writes the run folder ``<out>/<name>`` (see :mod:`agents.train`).
``--resume latest`` (or a checkpoint file) goes on from the last checkpoint of that run folder;
``--init-policy <folder>`` (or the config's ``init_policy``) fine-tunes a trained policy with
the config's hyper-parameters and schedule.

``--backend rllib`` trains the same config's PPO with RLlib on a Ray cluster
(:func:`agents.rllib.train_rllib`: env runners stepping the native vector env; ``--address``
or ``RAY_ADDRESS`` names the cluster, else a local Ray instance is started) and writes the
same run folder, its policies in the same format (``shipsim evaluate`` runs them). It needs
Ray (``pip install -e ".[cluster]"``); ``--resume`` and ``--init-policy`` are SB3 only.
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
    p.add_argument("--backend", choices=("sb3", "rllib"), default="sb3",
                   help="sb3: Stable-Baselines3 on this machine; rllib: RLlib PPO on a Ray "
                        "cluster (or a local Ray instance)")
    p.add_argument("--address", default=None,
                   help="rllib: the Ray cluster's address (e.g. auto, ray://head:10001; "
                        "default: RAY_ADDRESS, else a local Ray instance)")
    p.add_argument("--env-runners", type=int, default=None,
                   help="rllib: remote env runners (0: sample in this process; default: as "
                        "many as the cluster's CPUs allow that split the ships evenly)")
    p.set_defaults(func=run)


SB3_ONLY = ("resume", "init_policy")
"""Options of the SB3 backend only (the RLlib backend refuses them)."""
RLLIB_ONLY = ("address", "env_runners")
"""Options of the RLlib backend only."""


def _check_backend_options(args: argparse.Namespace) -> None:
    """ValueError naming an option given for the backend it does not apply to."""
    wrong = SB3_ONLY if args.backend == "rllib" else RLLIB_ONLY
    given = [f"--{name.replace('_', '-')}" for name in wrong
             if getattr(args, name, None) is not None]
    if given:
        other = "sb3" if args.backend == "rllib" else "rllib"
        raise ValueError(f"{', '.join(given)}: an option of --backend {other} only; this run's "
                         f"backend is {args.backend}")


def run(args: argparse.Namespace) -> int:
    """Command body."""
    import json
    import sys

    from agents.train import load_train_config, train

    _check_backend_options(args)
    if args.backend == "rllib":
        from agents.rllib import require_ray

        try:
            require_ray()
        except ImportError as exc:
            print(f"shipsim train: error: {exc}", file=sys.stderr)
            return 2
    cfg = load_train_config(args.config, total_timesteps=args.total_timesteps, seed=args.seed,
                            n_envs=args.n_envs, name=args.name,
                            init_policy=args.init_policy)
    if args.backend == "rllib":
        from agents.rllib import train_rllib

        folder = train_rllib(cfg, args.out, address=args.address,
                             progress=not args.no_progress, num_env_runners=args.env_runners)
    else:
        folder = train(cfg, args.out, resume=args.resume, progress=not args.no_progress,
                       tensorboard=not args.no_tensorboard)
    summary = json.loads((folder / "summary.json").read_text())
    print(f"trained {cfg.algorithm.upper()} ({args.backend}) '{cfg.name}': "
          f"{summary['total_timesteps']} steps in {summary['wall_time_s']:.0f} s "
          f"({summary['steps_per_s']:.0f} steps/s); best eval reward "
          f"{summary['best_mean_reward']}; wrote {folder}")
    return 0
