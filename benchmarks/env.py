"""Env steps per second, as ratios against Gymnasium's reference envs stepped in this process.

    .venv/bin/python benchmarks/env.py [--steps 2000] [--repeats 5] [--sizes 32]
        [--fidelity mesh_scale,n_components,engine[,motion_dt,propulsion_substeps]]
        [--no-parallel] [--sync]

Every rate is timed in this one process on pre-sampled actions (a seeded generator's uniform
draws in each action space, cycled; no ``action_space.sample()`` in the loop), after a warm-up,
as the best of ``--repeats`` timings (on a shared machine other tenants only slow a run down).
The timings are interleaved: each round times every env once, so that the reference envs and
the ship envs meet the same phases of the machine's speed (which can change by 1.5 x within
minutes here) and the ratios compare like with like.
Printed per line: env steps per wall-second, per CPU-second of this process (all its threads),
and the ratio against HalfCheetah-v5 (MuJoCo) and Pendulum-v1 stepped the same way; under the
table each floor's ratio within every round (median, lowest, highest), which shows how far the
host's changing speed moves it.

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


def _runner(env, actions: np.ndarray, vector: bool = False):
    """A function that steps ``env`` once through ``actions``.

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
    return run


def _interleaved(jobs: dict, repeats: int) -> tuple[dict, dict]:
    """Best (env steps per wall-second, per CPU-second) of each job, timed in rounds.

    ``jobs`` maps a label to (run, env steps per run). Each is warmed once (compiles, fills
    caches); then every round times each job once, so that all of them meet the same phases
    of a shared machine's speed and their ratios hold within a round. Also returns each job's
    wall rate in every round (in round order).
    """
    for run, _ in jobs.values():
        run()
    best = {k: (0.0, 0.0) for k in jobs}
    rounds: dict[str, list[float]] = {k: [] for k in jobs}
    for _ in range(repeats):
        for k, (run, n) in jobs.items():
            w0, c0 = time.perf_counter(), time.process_time()
            run()
            w, c = time.perf_counter() - w0, time.process_time() - c0
            best[k] = (max(best[k][0], n / w), max(best[k][1], n / max(c, 1e-9)))
            rounds[k].append(n / w)
    return best, rounds


def _spread(label: str, num: list[float], den: list[float]) -> None:
    """One floor's ratio in each round: median [lowest, highest]."""
    r = np.asarray(num) / np.asarray(den)
    print(f"  {label:<40s} {np.median(r):5.2f} x [{r.min():.2f}, {r.max():.2f}]")


def _round_ratios(rounds: dict, sizes: list[int]) -> None:
    """The floors' ratios within each round (see :func:`_spread`)."""
    print(f"the ratios within each of the {len(rounds['single env'])} rounds, median [lowest, "
          "highest] (the table's are of the best rounds):")
    if "HalfCheetah-v5" in rounds:
        _spread("single env / HalfCheetah-v5", rounds["single env"], rounds["HalfCheetah-v5"])
    for n in sizes:
        one = f"native vector N = {n}, one thread"
        _spread(f"vector N = {n} / single env", rounds[one], rounds["single env"])
        thr = f"native vector N = {n}, threads"
        if thr in rounds:
            _spread(f"vector N = {n}, threads / one thread", rounds[thr], rounds[one])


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
    jobs, closers, ref_names = {}, [], []
    for name in ("HalfCheetah-v5", "Pendulum-v1"):
        try:
            env = gym.make(name)
        except (ImportError, gym.error.DependencyNotInstalled) as exc:
            print(f"{name}: not available ({exc}); pip install -e '.[bench]' for MuJoCo")
            continue
        env.reset(seed=0)
        jobs[name] = (_runner(env, _actions(env.action_space, args.steps)), args.steps)
        closers.append(env)
        ref_names.append(name)
    fid = _fidelity(args.fidelity)
    kw = {} if fid is None else {"fidelity": fid}
    env = gym.make("ShipPropulsion-v0", **kw)
    env.reset(seed=0)
    closers.append(env)
    f = env.unwrapped._batch.scenario.fidelity
    print(f"fidelity: mesh {f.mesh} x {f.mesh_scale}, {f.n_components} components, "
          f"{f.engine_model} engine, motions {f.motion_dt} s / {f.propulsion_substeps} "
          "propulsion sub-steps; control interval 0.5 s")
    jobs["single env"] = (_runner(env, _actions(env.action_space, args.steps)), args.steps)
    sizes = [int(x) for x in args.sizes.split(",")]
    for n in sizes:
        k = max(20, args.steps // n)
        forms = [("one thread", {})]
        if not args.no_parallel:
            forms.append(("threads", {"parallel": True}))
        for label, extra in forms:
            vec = gym.make_vec("ShipPropulsion-v0", num_envs=n, **extra, **kw)
            vec.reset(seed=0)
            closers.append(vec)
            va = _actions(vec.single_action_space, k, batch=n)
            jobs[f"native vector N = {n}, {label}"] = (_runner(vec, va, vector=True), k * n)
        if args.sync:
            sync = gym.vector.SyncVectorEnv([lambda: gym.make("ShipPropulsion-v0", **kw)] * n)
            sync.reset(seed=0)
            closers.append(sync)
            va = _actions(sync.single_action_space, k, batch=n)
            jobs[f"SyncVectorEnv N = {n}"] = (_runner(sync, va, vector=True), k * n)
    best, rounds = _interleaved(jobs, args.repeats)
    for e in closers:
        e.close()
    refs = {name: best[name][0] for name in ref_names}
    for name in ref_names:
        print(f"{name:<34s} {refs[name]:9.0f} /s wall")
    single = best["single env"][0]
    _line("single env", *best["single env"], refs)
    for n in sizes:
        one = f"native vector N = {n}, one thread"
        _line(one, *best[one], refs, f"{best[one][0] / single:.2f} x single env")
        thr = f"native vector N = {n}, threads"
        if thr in best:
            _line(thr, *best[thr], refs, f"{best[thr][0] / best[one][0]:.2f} x one thread")
        syn = f"SyncVectorEnv N = {n}"
        if syn in best:
            _line(syn, *best[syn], refs, f"native {best[one][0] / best[syn][0]:.2f} x")
    _round_ratios(rounds, sizes)
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print("targets (docs/performance.md): single env >= 6,000 /s per CPU-s and >= 0.4 x "
          "HalfCheetah-v5; vector N = 32 >= 1.3 x single; threads >= 1.7 x one thread on 2 "
          "idle cores")


if __name__ == "__main__":
    main()
