"""The fidelity table: speed and physics of each model fidelity, side by side, in one run.

    .venv/bin/python benchmarks/fidelity.py [--seeds 4] [--write docs/fidelity.md]

Rows: the full model at the single-rate 0.1 s step with a pressure integration at every RK4
stage (the reference), the full model with the multi-rate step (``ship_env.FULL_FIDELITY``),
the same with a pressure integration at every stage, and with the vertex pressure rule, the
environments' default (``ship_env.TRAINING_FIDELITY``) and the same with every stage
integrated, the previous training fidelity (half mesh, 40 components), and the full model with
the cycle engine. Columns, each from :class:`physics.plant.Simulator` runs
at zero control:

- real-time factor per CPU-second (simulated time over this process's CPU time), head seas
  Hs 6.5 m, Tz 12.5 s at the 24 kn setting, 600 s, the best of two runs;
- parametric roll: the largest |roll| within 1,200 s in ``scenarios/parametric_roll.yaml``
  (Hs 4.5 m, Tz 9.0 s, 18 kn setting, 0.5 deg initial heel), scenario seeds 0 and 1;
- the same sea with Tz 6.0 s (no parametric resonance expected), seeds 0 and 1;
- brake-power standard deviation in the head seas (mean of the two engines, 1,800 s after the
  settling, mean over ``--seeds`` seeds) and its change against the reference row;
- speed loss: calm-water speed minus the mean speed over those runs [kn].

With ``--write`` the table goes into the Markdown file (written atomically) with the command and
the machine's load average; otherwise it is printed.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import time

import numpy as np

from physics.atomic import atomic_write_text
from physics.config import load
from physics.config.scenario import FidelityConfig, ScenarioConfig
from physics.constants import KNOT
from physics.plant.simulator import Simulator
from ship_env.config import FULL_FIDELITY, TRAINING_FIDELITY

ROWS = (
    ("full model, single-rate 0.1 s, every RK4 stage integrated (reference)",
     dataclasses.replace(FULL_FIDELITY, motion_dt=0.1, propulsion_substeps=1,
                         pressure_integrations=4)),
    ("full model, multi-rate (`FULL_FIDELITY`)", FULL_FIDELITY),
    ("full model, multi-rate, every RK4 stage integrated",
     dataclasses.replace(FULL_FIDELITY, pressure_integrations=4)),
    ("full model, multi-rate, vertex rule",
     dataclasses.replace(FULL_FIDELITY, pressure_quadrature="vertex")),
    ("training, the envs' default (`TRAINING_FIDELITY`)", TRAINING_FIDELITY),
    ("training, every RK4 stage integrated",
     dataclasses.replace(TRAINING_FIDELITY, pressure_integrations=4)),
    ("previous training: half mesh, 40 components",
     FidelityConfig(mesh_scale=0.5, n_components=40, engine_model="mean_value", motion_dt=0.5,
                    propulsion_substeps=5)),
    ("full model, multi-rate, cycle engine",
     dataclasses.replace(FULL_FIDELITY, engine_model="cycle")),
)


def _with(sc: ScenarioConfig, fid: FidelityConfig, **kw) -> ScenarioConfig:
    return dataclasses.replace(sc, fidelity=fid, **kw)


def _rt_factor(sc: ScenarioConfig) -> float:
    sim = Simulator(sc)
    sim.run(5.0, settle=5.0)                    # compile and warm
    best = 0.0
    for _ in range(2):
        c0 = time.process_time()
        sim.run(600.0, settle=0.0)
        best = max(best, 600.0 / (time.process_time() - c0))
    return best


def _max_roll(sc: ScenarioConfig, seed: int) -> float:
    ds = Simulator(dataclasses.replace(sc, seed=seed)).run(1200.0)
    return float(np.abs(ds["roll"].values).max())


def _head_seas(sc: ScenarioConfig, seeds: int) -> tuple[float, float]:
    """(mean brake-power std [kW], mean speed loss [kn]) over the seeds."""
    stds, loss = [], []
    for seed in range(seeds):
        sim = Simulator(dataclasses.replace(sc, seed=seed))
        ds = sim.run(1800.0)
        stds.append(float(ds["engine_power"].values.std(axis=0).mean()))
        calm = sim.builder.op.speed / KNOT
        loss.append(calm - float(ds["speed"].values.mean()))
    return float(np.mean(stds)), float(np.mean(loss))


def main() -> None:
    """Run the rows and print or write the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4, help="head-sea seeds per row")
    ap.add_argument("--write", default=None, help="Markdown file to write the table to")
    args = ap.parse_args()
    head = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    proll = load(ScenarioConfig, "scenarios/parametric_roll.yaml")
    detuned = dataclasses.replace(proll, sea_state=dataclasses.replace(proll.sea_state, tz=6.0))
    load0 = os.getloadavg()
    rows = []
    for label, fid in ROWS:
        t0 = time.perf_counter()
        rt = _rt_factor(_with(head, fid))
        roll = [_max_roll(_with(proll, fid), s) for s in (0, 1)]
        det = [_max_roll(_with(detuned, fid), s) for s in (0, 1)]
        std, loss = _head_seas(_with(head, fid), args.seeds)
        rows.append((label, rt, roll, det, std, loss))
        print(f"{label}: {rt:.0f} x, roll {roll}, detuned {det}, std {std:.1f} kW, "
              f"loss {loss:.2f} kn ({time.perf_counter() - t0:.0f} s)", file=sys.stderr,
              flush=True)
    ref = rows[0][4]
    lines = [
        "| fidelity | real time per CPU-s (Hs 6.5 m) | parametric roll: max roll, seeds 0, 1 "
        "[deg] | Tz 6.0 s: max roll [deg] | brake-power std [kW] (vs reference) | "
        "speed loss [kn] |",
        "|---|---|---|---|---|---|",
    ]
    for label, rt, roll, det, std, loss in rows:
        lines.append(f"| {label} | {rt:,.0f} x | {roll[0]:.1f}, {roll[1]:.1f} | "
                     f"{det[0]:.1f}, {det[1]:.1f} | {std:,.0f} ({100 * (std / ref - 1):+.1f} %) "
                     f"| {loss:.2f} |")
    table = "\n".join(lines)
    load1 = os.getloadavg()
    note = (f"Measured with `.venv/bin/python benchmarks/fidelity.py --seeds {args.seeds}"
            f"{' --write ' + args.write if args.write else ''}` (load average "
            f"{load0[0]:.2f} before, {load1[0]:.2f} after; {args.seeds} head-sea seeds of "
            "1,800 s per row).")
    if not args.write:
        print(table)
        print(note)
        return
    text = open(args.write).read() if os.path.exists(args.write) else ""
    begin, end = "<!-- fidelity table: begin -->", "<!-- fidelity table: end -->"
    block = f"{begin}\n{table}\n\n{note}\n{end}"
    if begin in text and end in text:
        text = text[:text.index(begin)] + block + text[text.index(end) + len(end):]
    else:
        text = text + ("\n" if text else "") + block + "\n"
    atomic_write_text(args.write, text)
    print(f"wrote {args.write}")


if __name__ == "__main__":
    main()
