"""Env steps per second: single env, SyncVectorEnv of N, native vector env of N (one run).

    .venv/bin/python benchmarks/env.py [--steps 200] [--fidelity mesh_scale,n_components,engine]

Default: the training fidelity (``ship_env.config.TRAINING_FIDELITY``: mesh 0.5, 40 wave
components, mean-value engine, motions in one RK4 step of 0.5 s with the propulsion chain in 5
sub-steps of 0.1 s) at the 0.5 s control interval (one plant step per env step), head seas
Hs 6.5 m, zero actions, N = 2, 8, 32, all in this one process (numba kernels compiled and
warmed before timing; each figure the best of ``--repeats`` timings; ``--parallel`` adds the
prange kernel, whose first compile takes minutes). One env step of a vector env of N counts N
env steps.
"""

from __future__ import annotations

import argparse
import os
import time

import gymnasium as gym
import numpy as np

import ship_env


def _rate(step, action, n_env: int, n_steps: int, repeats: int) -> float:
    """Env steps per second: the best of ``repeats`` timings of ``n_steps`` vector steps.

    The best, not the mean: on a shared machine the other tenants only ever slow a run down.
    """
    step(action)  # warm
    best = 0.0
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(n_steps):
            step(action)
        best = max(best, n_env * n_steps / (time.perf_counter() - t0))
    return best


def main() -> None:
    """Print the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200, help="env steps timed for the single env")
    ap.add_argument("--fidelity", default=None,
                    help="mesh_scale,n_components,engine_model[,motion_dt,propulsion_substeps] "
                         "(default: training fidelity)")
    ap.add_argument("--sizes", default="2,8,32", help="N values")
    ap.add_argument("--repeats", type=int, default=5, help="timings per line; the best is shown")
    ap.add_argument("--parallel", action="store_true",
                    help="also time the native vector env with parallel=True (prange threads)")
    args = ap.parse_args()
    fid = ship_env.TRAINING_FIDELITY
    kw = {}
    if args.fidelity:
        f = args.fidelity.split(",")
        kw["fidelity"] = {"mesh_scale": float(f[0]), "n_components": int(f[1]),
                          "engine_model": f[2]}
        if len(f) == 5:
            kw["fidelity"].update(motion_dt=float(f[3]), propulsion_substeps=int(f[4]))
        label = args.fidelity
    else:
        label = (f"{fid.mesh_scale},{fid.n_components},{fid.engine_model},{fid.motion_dt},"
                 f"{fid.propulsion_substeps}")
    print(f"fidelity {label}; control interval 0.5 s; cores visible {os.cpu_count()}")
    env = gym.make("ShipPropulsion-v0", **kw)
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape, np.float32)
    single = _rate(env.step, zero, 1, args.steps, args.repeats)
    print(f"{'single env':<28s} {single:10.1f} env steps/s  "
          f"({1e3 / single:.2f} ms per env step)")
    for n in (int(s) for s in args.sizes.split(",")):
        k = max(10, args.steps // n)
        sync = gym.vector.SyncVectorEnv([lambda: gym.make("ShipPropulsion-v0", **kw)] * n)
        sync.reset(seed=0)
        za = np.zeros((n,) + env.action_space.shape, np.float32)
        r_sync = _rate(sync.step, za, n, k, args.repeats)
        native = gym.make_vec("ShipPropulsion-v0", num_envs=n, **kw)
        native.reset(seed=0)
        r_nat = _rate(native.step, za, n, k, args.repeats)
        print(f"{'SyncVectorEnv':<14s} N = {n:<3d}     {r_sync:10.1f} env steps/s")
        print(f"{'native vector':<14s} N = {n:<3d}     {r_nat:10.1f} env steps/s  "
              f"({r_nat / r_sync:.2f} x SyncVectorEnv)")
        if args.parallel:
            par = gym.make_vec("ShipPropulsion-v0", num_envs=n, parallel=True, **kw)
            par.reset(seed=0)
            r_par = _rate(par.step, za, n, k, args.repeats)
            print(f"{'native prange':<14s} N = {n:<3d}     {r_par:10.1f} env steps/s  "
                  f"({r_par / r_sync:.2f} x SyncVectorEnv)")
            par.close()
        sync.close()
        native.close()


if __name__ == "__main__":
    main()
