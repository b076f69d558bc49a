"""Real-time factor of one engine, cycle and mean-value model, on one core.

Each model is advanced in a compiled loop (outer step 0.01 s, the coupled simulator's order)
at rated speed and fuel, after a warm-up; real-time factor = simulated time / wall time.
Run: .venv/bin/python benchmarks/engine.py
"""

from __future__ import annotations

import time

import numpy as np

from physics._jit import njit
from physics.engine import layout as L
from physics.engine.cycle_kernels import engine_cycle_advance
from physics.engine.meanvalue_kernels import engine_mv_advance
from physics.engine.model import Engine


@njit
def _run_cycle(params, state, n, dt, omega, fuel, out):
    for _ in range(n):
        engine_cycle_advance(params, state, dt, omega, fuel, out)


@njit
def _run_mv(params, state, n, dt, omega, fuel, out):
    for _ in range(n):
        engine_mv_advance(params, state, dt, omega, fuel, out)


def measure(model: str, sim_seconds: float, dt: float = 0.01) -> float:
    eng = Engine.from_file(model=model)
    state = eng.initial_state(1.0)
    out = np.zeros(L.N_OUTPUTS)
    run = _run_cycle if model == "cycle" else _run_mv
    fuel = eng.params[L.P_MF_RATED]
    run(eng.params, state, 10, dt, eng.rated_speed, fuel, out)  # compile / warm up
    n = int(sim_seconds / dt)
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        run(eng.params, state, n, dt, eng.rated_speed, fuel, out)
        best = min(best, time.perf_counter() - t0)
    return n * dt / best


def main() -> None:
    rtf_cycle = measure("cycle", 20.0)
    rtf_mv = measure("mean_value", 600.0)
    print("engine real-time factor (one core, outer step 0.01 s, rated point)")
    print(f"  cycle model (12 cylinders, 1 deg steps): {rtf_cycle:10.0f} x   (target >= 20 x)")
    print(f"  mean-value model (one Heun sub-step):    {rtf_mv:10.0f} x   (target >= 2,000 x)")


if __name__ == "__main__":
    main()
