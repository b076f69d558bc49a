"""Env steps per second, as ratios against Gymnasium's reference envs stepped in this process.

    .venv/bin/python benchmarks/env.py [--steps 2000] [--repeats 5] [--sizes 32]
        [--fidelity mesh_scale,n_components,engine[,motion_dt,propulsion_substeps]]
        [--no-parallel] [--sync]

Every rate is timed in this one process on pre-sampled actions (a seeded generator's uniform
draws in each action space, cycled; no ``action_space.sample()`` in the loop), after a warm-up,
as the best of ``--repeats`` timings (on a shared machine other tenants only slow a run down).
Printed per line: env steps per wall-second, per CPU-second of this process (all its threads),
and the ratio against HalfCheetah-v5 (MuJoCo) and Pendulum-v1 stepped the same way.

Lines:

- the single env (``ShipPropulsion-v0``) at its default fidelity
  (``ship_env.TRAINING_FIDELITY``; ``--fidelity`` for another, e.g. the full model
  ``1.0,100,mean_value`` with ``mesh`` null), 0.5 s control interval;
- the native vector env of N ships (``--sizes``) on one core, per env step against the single
  env;
- its threaded form (``parallel=True``: numba ``prange`` over the ships; the first compile takes
  minutes, then it is cached) against the serial form, on the cores this process may use;
- with ``--sync``, Gymnasium's ``SyncVectorEnv`` of N single envs too.

The machine's load average is printed before and after: compare only runs made on a quiet
machine, and ratios from one run. The figures and their floors are in ``docs/performance.md``.
"""

from __future__ import annotations

import argparse
import os
import time

import gymnasium as gym
import numpy as np

import ship_env  # noqa: F401  (registers the envs)


def _actions(space, n: int, seed: int = 0, batch: int | None = None) -> np.ndarray:
    """``n`` pre-sampled actions (uniform in the box), shape (n, [batch,] dim), float32."""
    rng = np.random.default_rng(seed)
    shape = (n,) + ((batch,) if batch else ()) + space.shape
    return rng.uniform(space.low, space.high, size=shape).astype(space.dtype)


def _rate(env, actions: np.ndarray, per_step: int, repeats: int, vector: bool = False):
    """(best env steps per wall-second, per CPU-second) of stepping ``env`` through ``actions``.

    Episodes that end are reset inside the timing (as a training loop would).
    """
    def run():
        for a in actions:
            if vector:
                env.step(a)          # vector envs reset their ended ships themselves
                continue
            _, _, term, trunc, _ = env.step(a)
            if term or trunc:
                env.reset()
    run()                            # warm (compiles, fills caches)
    best_wall = best_cpu = 0.0
    n = len(actions) * per_step
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        run()
        w, c = time.perf_counter() - w0, time.process_time() - c0
        best_wall = max(best_wall, n / w)
        best_cpu = max(best_cpu, n / max(c, 1e-9))
    return best_wall, best_cpu


def _line(label: str, wall: float, cpu: float, refs: dict[str, float], extra: str = "") -> None:
    ratios = "  ".join(f"{wall / r:5.2f} x {name}" for name, r in refs.items())
    print(f"{label:<34s} {wall:9.0f} /s wall {cpu:9.0f} /s CPU   {ratios}  {extra}")


def _fidelity(text: str | None) -> dict | None:
    if not text:
        return None
    f = text.split(",")
    fid = {"mesh": None, "mesh_scale": float(f[0]), "n_components": int(f[1]),
           "engine_model": f[2]}
    if len(f) == 5:
        fid.update(motion_dt=float(f[3]), propulsion_substeps=int(f[4]))
    return fid


def main() -> None:
    """Print the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000, help="env steps per timing, single env")
    ap.add_argument("--repeats", type=int, default=5, help="timings per line; the best is shown")
    ap.add_argument("--sizes", default="32", help="N values of the vector env, comma-separated")
    ap.add_argument("--fidelity", default=None,
                    help="mesh_scale,n_components,engine_model[,motion_dt,propulsion_substeps] "
                         "on the ship config's mesh (default: the training fidelity)")
    ap.add_argument("--no-parallel", action="store_true", help="skip the threaded vector env")
    ap.add_argument("--sync", action="store_true", help="also time SyncVectorEnv")
    args = ap.parse_args()
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}; "
          f"cores this process may use: {len(os.sched_getaffinity(0))}")
    refs = {}
    for name in ("HalfCheetah-v5", "Pendulum-v1"):
        try:
            env = gym.make(name)
        except (ImportError, gym.error.DependencyNotInstalled) as exc:
            print(f"{name}: not available ({exc}); pip install -e '.[bench]' for MuJoCo")
            continue
        env.reset(seed=0)
        refs[name] = _rate(env, _actions(env.action_space, args.steps), 1, args.repeats)[0]
        env.close()
        print(f"{name:<34s} {refs[name]:9.0f} /s wall")
    fid = _fidelity(args.fidelity)
    kw = {} if fid is None else {"fidelity": fid}
    env = gym.make("ShipPropulsion-v0", **kw)
    env.reset(seed=0)
    f = env.unwrapped._batch.scenario.fidelity
    print(f"fidelity: mesh {f.mesh} x {f.mesh_scale}, {f.n_components} components, "
          f"{f.engine_model} engine, motions {f.motion_dt} s / {f.propulsion_substeps} "
          "propulsion sub-steps; control interval 0.5 s")
    acts = _actions(env.action_space, args.steps)
    single, single_cpu = _rate(env, acts, 1, args.repeats)
    env.close()
    _line("single env", single, single_cpu, refs)
    for n in (int(s) for s in args.sizes.split(",")):
        k = max(20, args.steps // n)
        native = gym.make_vec("ShipPropulsion-v0", num_envs=n, **kw)
        native.reset(seed=0)
        va = _actions(native.single_action_space, k, batch=n)
        r_nat, c_nat = _rate(native, va, n, args.repeats, vector=True)
        native.close()
        _line(f"native vector N = {n}, one thread", r_nat, c_nat, refs,
              f"{r_nat / single:.2f} x single env")
        if not args.no_parallel:
            par = gym.make_vec("ShipPropulsion-v0", num_envs=n, parallel=True, **kw)
            par.reset(seed=0)
            r_par, c_par = _rate(par, va, n, args.repeats, vector=True)
            par.close()
            _line(f"native vector N = {n}, threads", r_par, c_par, refs,
                  f"{r_par / r_nat:.2f} x one thread")
        if args.sync:
            sync = gym.vector.SyncVectorEnv([lambda: gym.make("ShipPropulsion-v0", **kw)] * n)
            sync.reset(seed=0)
            r_sync, c_sync = _rate(sync, va, n, args.repeats, vector=True)
            sync.close()
            _line(f"SyncVectorEnv N = {n}", r_sync, c_sync, refs,
                  f"native {r_nat / r_sync:.2f} x")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print("targets (docs/performance.md): single env >= 6,000 /s per CPU-s and >= 0.4 x "
          "HalfCheetah-v5; vector N = 32 >= 1.3 x single; threads >= 1.7 x one thread on 2 "
          "idle cores")


if __name__ == "__main__":
    main()
