"""A campaign on Ray against the same runs serially in one process, timed in one script.

    .venv/bin/python benchmarks/campaign.py [--runs 64] [--duration 1800] [--workers 2]

The campaign: ``--runs`` coupled runs of the reference ro-pax at full fidelity
(``ship_env.FULL_FIDELITY``: the default mesh, 100 wave components, multi-rate step, mean-value
engine), ``--duration`` s each after
the 120 s settling, over Hs x heading x seeds of the head-sea scenario. Both ways run as
fresh processes of ``shipsim campaign`` (so both pay the imports and the numba cache load):

- serial: ``--backend serial``, every run in the one process;
- Ray: a local Ray instance of ``--workers`` CPUs, one task per run.

Printed: both wall times and their ratio (with and without Ray's own start-up), the
per-worker start-up (first run in a worker minus the median of the other runs), the overhead
per task (the Ray campaign's CPU-slots x wall time minus the runs' own wall time, per run),
whether both stores hold identical results, and the machine's load average before and after.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from physics.config.base import to_mapping
from ship_env.config import FULL_FIDELITY


def _campaign(runs: int, duration: float) -> dict:
    hs = [2.0, 4.0, 5.5, 7.0]
    headings = [180.0, 150.0, 120.0, 90.0]
    seeds = max(1, runs // (len(hs) * len(headings)))
    return {"name": "benchmark", "base_scenario": "scenarios/head_hs6.5.yaml",
            "kind": "simulate", "axes": {"sea_state.hs": hs, "sea_state.heading_deg": headings},
            "n_seeds": seeds, "first_seed": 80_000, "duration": duration, "warmup": 60.0,
            "fidelity": to_mapping(FULL_FIDELITY)}


def _run(cmd: list[str]) -> tuple[float, str]:
    t0 = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{done.stdout}\n{done.stderr}")
    return wall, done.stdout


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=64)
    p.add_argument("--duration", type=float, default=1800.0)
    p.add_argument("--workers", type=int, default=2)
    args = p.parse_args()
    from shipsim.campaign import open_results, read_log

    shipsim = str(Path(sys.executable).with_name("shipsim"))
    camp = _campaign(args.runs, args.duration)
    n = len(camp["axes"]["sea_state.hs"]) * len(camp["axes"]["sea_state.heading_deg"]) * \
        camp["n_seeds"]
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}; "
          f"{os.cpu_count()} CPUs; {n} runs of {args.duration:g} s at full fidelity")
    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "benchmark.yaml"
        f.write_text(yaml.safe_dump(camp, sort_keys=False))
        base = [shipsim, "campaign", str(f), "--no-progress", "--no-figures"]
        serial_wall, _ = _run(base + ["--out", f"{tmp}/serial", "--backend", "serial"])
        ray_wall, out = _run(base + ["--out", f"{tmp}/ray", "--workers", str(args.workers)])
        m = re.search(r"Ray start-up ([0-9.]+) s", out)
        ray_start = float(m.group(1)) if m else float("nan")
        log = read_log(f"{tmp}/ray")
        walls = np.array([line["wall_s"] for line in log])
        first = np.array([bool(line["first_in_process"]) for line in log])
        rest = float(np.median(walls[~first]))
        startup = walls[first] - rest
        overhead = (args.workers * (ray_wall - ray_start) - walls.sum()) / len(walls)
        a, b = open_results(f"{tmp}/serial"), open_results(f"{tmp}/ray")
        names = [v for v in a.data_vars if v not in ("wall_s", "worker")]
        same = all(np.array_equal(a[v].values, b[v].values,
                                  equal_nan=a[v].dtype.kind == "f") for v in names)
    print(f"serial, one process:  {serial_wall:7.1f} s")
    print(f"Ray, {args.workers} workers:       {ray_wall:7.1f} s (Ray start-up {ray_start:.1f} s)")
    print(f"speed-up:             {serial_wall / ray_wall:7.2f} x "
          f"({serial_wall / (ray_wall - ray_start):.2f} x without Ray's start-up)")
    print(f"run wall time in a worker: median {rest:.2f} s; start-up per worker "
          f"{np.mean(startup):.2f} s (first run's extra, {first.sum()} workers)")
    print(f"overhead per task: {overhead * 1e3:.0f} ms (CPU slots x wall - runs' wall, per run)")
    print(f"results identical to serial: {same}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
