"""Benchmark: real-time factor of the coupled plant (one core), cycle and mean-value engines.

Run:  python benchmarks/simulator.py
Head seas Hs 6.5 m, Tz 12.5 s at the 24 kn setting, 100 wave components, default hull mesh,
everything at 0.1 s (the scenario default) and with the multi-rate step (motions in RK4 steps
of 0.5 s, the propulsion chain in 5 sub-steps of 0.1 s: ``fidelity.motion_dt``,
``propulsion_substeps``); also the coarse training fidelity (mesh_scale 0.5, 40 components,
mean-value engine, multi-rate) used by the environments. Each line times ``Simulator.run`` of
DURATION simulated seconds (600 s, the length of the evaluation runs; the run's setup and
its Dataset included) three times after a short compile-and-settle run in the same
process, and shows the best: on a shared machine other tenants only ever slow a run down.
"""

from __future__ import annotations

import dataclasses
import math
import time

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.plant.simulator import Simulator

REPEATS = 3
DURATION = 600.0  # s

CASES = (
    # label, engine, mesh scale, components, motion dt [s], propulsion sub-steps
    ("cycle engine, default mesh, 100 components, dt 0.1 s", "cycle", 1.0, 100, 0.1, 1),
    ("cycle engine, default mesh, 100 components, 0.5 s / 5", "cycle", 1.0, 100, 0.5, 5),
    ("mean-value engine, default mesh, 100 components, dt 0.1 s", "mean_value", 1.0, 100, 0.1,
     1),
    ("mean-value engine, default mesh, 100 components, 0.5 s / 5", "mean_value", 1.0, 100,
     0.5, 5),
    ("training fidelity: mean-value, mesh x0.5, 40 components, 0.5 s / 5", "mean_value", 0.5,
     40, 0.5, 5),
)


def main():
    """Run the cases and print their real-time factors."""
    base = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    print("coupled plant, head seas Hs 6.5 m Tz 12.5 s, 24 kn setting, one core")
    for label, engine, mesh, n, dt, m in CASES:
        sc = dataclasses.replace(base, fidelity=dataclasses.replace(
            base.fidelity, engine_model=engine, mesh_scale=mesh, n_components=n, motion_dt=dt,
            propulsion_substeps=m))
        sim = Simulator(sc)
        sim.run(5.0, settle=5.0)
        wall = math.inf
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            ds = sim.run(DURATION, settle=0.0)
            wall = min(wall, time.perf_counter() - t0)
        print(f"  {label:68s} {DURATION / wall:8.1f} x real time  ({ds.attrs['stop_reason']})")
    print("targets: >= 50 x (cycle), >= 500 x (mean value), default mesh")


if __name__ == "__main__":
    main()
