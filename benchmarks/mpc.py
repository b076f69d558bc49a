"""Milliseconds per control step of the MPC baselines and the hindsight bound's preparation.

    .venv/bin/python benchmarks/mpc.py [--steps 1200]

One ship in the head seas (Hs 6.5 m, Tz 12.5 s, 24 kn, held-out seed 10001) at the env's
default fidelity: for ``mpc`` and ``mpc_preview`` the wall time of ``predict`` per control step
(after 100 steps of warm-up) beside the plant's own step, and the median and 99th percentile of
the QP solves; for ``hindsight`` the wall time of its preparation for that ship (the warm
starts' runs, ``HINDSIGHT_ITERATIONS`` whole-episode QPs and the rollouts), and of one
whole-episode QP of a 1,800 s episode (3,600 control steps). The replay then costs nothing per
step. The machine's load average is printed before and after.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--steps", type=int, default=1200)
    args = p.parse_args()
    from agents.evaluate import policy_spec
    from ship_env.vector import ShipPropulsionVectorEnv

    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    warm = 100
    for tok in ("mpc", "mpc_preview"):
        spec = policy_spec(tok)
        env = ShipPropulsionVectorEnv(1, scenario="scenarios/head_hs6.5.yaml",
                                      max_episode_steps=args.steps + 10, **spec.env)
        pol = spec.factory(env)
        obs, _ = env.reset(seed=[10_001])
        t_pol = t_env = 0.0
        for k in range(args.steps):
            t0 = time.perf_counter()
            a, _ = pol.predict(obs, episode_start=np.array([k == 0]))
            t1 = time.perf_counter()
            obs, *_ = env.step(a)
            t2 = time.perf_counter()
            if k >= warm:
                t_pol += t1 - t0
                t_env += t2 - t1
        qp = np.array(list(pol.solve_times)[warm:])
        n = args.steps - warm
        print(f"{tok}: {1e3 * t_pol / n:.2f} ms per control step (QP median "
              f"{1e3 * np.median(qp):.2f} ms, 99th percentile {1e3 * np.percentile(qp, 99):.2f}"
              f" ms); the plant's step {1e3 * t_env / n:.2f} ms")
    from agents.bounds import (
        HINDSIGHT_ITERATIONS,
        HINDSIGHT_TAPS,
        HINDSIGHT_WARM_STARTS,
        HindsightProblem,
        hindsight_qp,
        lag_response,
    )

    t0 = time.perf_counter()
    policy_spec("hindsight").prepare("scenarios/head_hs6.5.yaml", [10_001],
                                     0.5 * args.steps, None, None)
    print(f"hindsight: preparation (the warm starts {', '.join(HINDSIGHT_WARM_STARTS)}, "
          f"{HINDSIGHT_ITERATIONS} QPs, {HINDSIGHT_ITERATIONS + 1 + len(HINDSIGHT_WARM_STARTS)} "
          f"rollouts of {0.5 * args.steps:g} s) {time.perf_counter() - t0:.1f} s for one ship; "
          "the replay then costs nothing per step")
    rng = np.random.default_rng(0)
    T = 3600
    pb = HindsightProblem(base=rng.normal(6.0, 0.6, (2, T)),
                          response=lag_response(0.44, HINDSIGHT_TAPS), u_ref=np.zeros((2, T)),
                          limit=6.5, u_lo=np.full(2, -0.7),
                          u_hi=np.full(2, 1.3), p_lo=-1.2, p_hi=1.5, soc0=0.6, soc_gain=1.5e-4,
                          soc_band=(0.33, 0.87),
                          soc_end=0.6, weight_rate=0.002, weight_limit=0.2,
                          weight_trust=0.1, cost_from=120)
    t0 = time.perf_counter()
    hindsight_qp(pb)
    print(f"hindsight QP of {T} steps: {time.perf_counter() - t0:.2f} s")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
