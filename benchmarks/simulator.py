"""Benchmark: real-time factor of the coupled plant (one core), cycle and mean-value engines.

Run:  python benchmarks/simulator.py
Head seas Hs 6.5 m, Tz 12.5 s at the 24 kn setting, 100 wave components, default hull mesh,
everything at 0.1 s (the scenario default) and with the multi-rate step (motions in RK4 steps
of 0.5 s, the propulsion chain in 5 sub-steps of 0.1 s: ``fidelity.motion_dt``,
``propulsion_substeps``); also the environments' default fidelity
(``ship_env.TRAINING_FIDELITY``). Each line times ``Simulator.run`` of DURATION simulated
seconds (600 s; the run's setup and its Dataset included) three times after a short
compile-and-settle run in the same process, in CPU time of this process, and shows the best:
on a shared machine other tenants only ever slow a run down. ``benchmarks/fidelity.py`` puts
these factors beside what each fidelity keeps of the physics.
"""

from __future__ import annotations

import dataclasses
import math
import os
import time

from physics.config import load
from physics.config.scenario import FidelityConfig, ScenarioConfig
from physics.plant.simulator import Simulator
from ship_env.config import FULL_FIDELITY, TRAINING_FIDELITY

REPEATS = 3
DURATION = 600.0  # s

_FULL = FidelityConfig(mesh_scale=1.0, n_components=100, motion_dt=0.1)
CASES = (
    ("cycle engine, default mesh, 100 components, dt 0.1 s",
     dataclasses.replace(_FULL, engine_model="cycle")),
    ("cycle engine, default mesh, 100 components, 0.5 s / 5 (target >= 150 x)",
     dataclasses.replace(FULL_FIDELITY, engine_model="cycle")),
    ("mean-value engine, default mesh, 100 components, dt 0.1 s",
     dataclasses.replace(_FULL, engine_model="mean_value")),
    ("mean-value engine, default mesh, 100 components, 0.5 s / 5 (target >= 1,500 x)",
     FULL_FIDELITY),
    ("training fidelity (TRAINING_FIDELITY)", TRAINING_FIDELITY),
)


def main():
    """Run the cases and print their real-time factors."""
    base = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    print("coupled plant, head seas Hs 6.5 m Tz 12.5 s, 24 kn setting, one core")
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    for label, fid in CASES:
        sim = Simulator(dataclasses.replace(base, fidelity=fid))
        sim.run(5.0, settle=5.0)
        cpu = math.inf
        for _ in range(REPEATS):
            t0 = time.process_time()
            ds = sim.run(DURATION, settle=0.0)
            cpu = min(cpu, time.process_time() - t0)
        print(f"  {label:78s} {DURATION / cpu:8.1f} x real time per CPU-s  "
              f"({ds.attrs['stop_reason']})")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
