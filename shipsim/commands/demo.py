"""``shipsim demo``: the main job of the README, run end to end with the default configs.

1. Realises and plots the seed's three sea states (Hs 3.25 m and 6.5 m, Tz 12.5 s head seas;
   the parametric-roll sea Hs 4.5 m, Tz 9.0 s) from one seed: ``<out>/waves/``.
2. Runs the seed's coupled scenarios (configs/scenarios/): still water at 24 kn, the Hs 3.25 m
   and Hs 6.5 m head seas (one realisation, 1:2 in height), the parametric-roll case (Hs 4.5 m,
   Tz 9.0 s, the 18 kn setting: about 16 kn in these waves) and the governor ramp (+1/3 of
   the revolutions, calm water): NetCDF, summary and figures of each in ``<out>/runs/``.
3. Compares still water, Hs 3.25 m and Hs 6.5 m (the seed's Figs. 2-5 as overlays, and the
   statistics with the Hs 6.5 / Hs 3.25 ratios): ``<out>/compare_*``.
4. Compares the policies in the Hs 6.5 m head seas at the environments' training fidelity:
   the PI-governor baseline, the rule-based peak shaving and the shipped trained policies
   (``agents/policies``), on ``--agent-seeds`` held-out seeds of 300 s each (the full
   evaluation of the README uses 20 seeds of 600 s): ``<out>/evaluation/`` (table as CSV and
   Markdown, figures). Needs the ``rl`` extra; ``--no-agents`` skips it.

Fidelity and durations. The default (``--fidelity demo``) runs every scenario with the
environments' hull mesh and vertex pressure rule (:func:`demo_fidelity`; the parametric roll
develops there as with the full mesh, ``docs/fidelity.md``), the sea states' own 100 wave
components and the mean-value engine (many times faster than the cycle engine with the full
mesh), for 1200 s in
still water and in each head sea, 1800 s in the parametric-roll sea (the roll needs time to
build up) and 400 s for the governor ramp (the ramp takes about 140 s); each run first settles
120 s in calm water (not recorded; none for the ramp, whose first 60 s are calm). The policy
comparison runs at the environments' multi-rate training fidelity. ``--fidelity scenario``
uses each scenario's own fidelity (the cycle engine, the full mesh) and its own duration
(3600 s; 600 s for the governor ramp) unless ``--duration`` is given. The demo prints the wall
time of each step at the end; the last measured figures (and the real-time factors of either
fidelity) are in ``docs/performance.md``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

SEA_STATES = (
    "seastates/head_hs3.25_tz12.5.yaml",
    "seastates/head_hs6.5_tz12.5.yaml",
    "seastates/head_hs4.5_tz9.0.yaml",
)
def demo_fidelity() -> dict:
    """Fidelity of ``--fidelity demo``: the environments' hull mesh and pressure rule.

    ``ship_env.TRAINING_FIDELITY``'s mesh (``TRAINING_MESH``, which keeps the rows above the
    waterline that parametric roll needs: ``docs/fidelity.md``) and vertex rule, the mean-value
    engine, the sea states' own 100 wave components and the scenarios' 0.1 s step.
    """
    from ship_env.config import TRAINING_FIDELITY as F

    return {"mesh": F.mesh, "pressure_quadrature": F.pressure_quadrature,
            "engine_model": "mean_value"}
RUNS = (
    ("scenarios/still_water_24kn.yaml", 1200.0),
    ("scenarios/head_hs3.25.yaml", 1200.0),
    ("scenarios/head_hs6.5.yaml", 1200.0),
    ("scenarios/parametric_roll.yaml", 1800.0),
    ("scenarios/governor_ramp.yaml", 400.0),
)
"""Scenarios of the demo and their durations [s] at ``--fidelity demo``."""
COMPARED = ("still_water_24kn", "head_hs3.25", "head_hs6.5")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``demo`` sub-command."""
    p = sub.add_parser("demo", help="run the main demo job with the default configs",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="results", help="output folder (results)")
    p.add_argument("--seed", type=int, default=1, help="seed of every wave realisation (1)")
    p.add_argument("--fidelity", choices=("demo", "scenario"), default="demo",
                   help="demo: coarse and short, a few minutes (default); scenario: each "
                        "scenario's own fidelity and duration")
    p.add_argument("--duration", type=float, default=None,
                   help="simulated time of every scenario [s] (see the description)")
    p.add_argument("--no-figures", action="store_true", help="write NetCDF and tables only")
    p.add_argument("--agent-seeds", type=int, default=4,
                   help="held-out seeds of the policy comparison (4)")
    p.add_argument("--no-agents", action="store_true", help="skip the policy comparison")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Command body."""
    from shipsim.commands.compare import run_compare
    from shipsim.commands.simulate import derive_scenario, run_simulation
    from shipsim.commands.waves import run_waves

    if args.duration is not None and not args.duration > 0:
        raise ValueError(f"--duration = {args.duration!r} s is outside the allowed range > 0 s")
    out = Path(args.out)
    t_start = time.perf_counter()
    for sea in SEA_STATES:
        run_waves(sea, duration=3600.0, dt=0.25, seed=args.seed, out=out / "waves")
    timings = [("sea states", time.perf_counter() - t_start)]
    files = {}
    for path, demo_duration in RUNS:
        t0 = time.perf_counter()
        fid = demo_fidelity() if args.fidelity == "demo" else {}
        duration = args.duration
        if duration is None and args.fidelity == "demo":
            duration = demo_duration
        sc = derive_scenario(path, duration=duration, seed=args.seed, **fid)
        _, nc, _ = run_simulation(sc, out=out / "runs", figures=not args.no_figures)
        files[sc.name] = nc
        timings.append((f"{sc.name} ({sc.duration:.0f} s)", time.perf_counter() - t0))
    t0 = time.perf_counter()
    run_compare([files[n] for n in COMPARED], out=out, stem="compare",
                figures=not args.no_figures)
    timings.append(("comparison", time.perf_counter() - t0))
    if not args.no_agents:
        t0 = time.perf_counter()
        _compare_policies(out / "evaluation", args.agent_seeds, figures=not args.no_figures)
        timings.append((f"policies ({args.agent_seeds} seeds)", time.perf_counter() - t0))
    total = time.perf_counter() - t_start
    print("demo timing (wall):")
    for what, sec in timings:
        print(f"  {what:<32} {sec:7.1f} s")
    print(f"  {'total':<32} {total:7.1f} s; results in {out}/")
    return 0


def _compare_policies(out: Path, n_seeds: int, *, figures: bool) -> None:
    """Step 4 of the demo: PI, peak shaving and the shipped policies in Hs 6.5 m head seas."""
    from agents.evaluate import comparison_figures, evaluate_policies, markdown_table, write_tables
    from agents.policy import shipped_policies

    if n_seeds < 1:
        raise ValueError(f"--agent-seeds {n_seeds}: allowed: >= 1")
    policies = ["pi", "peak_shaving", *shipped_policies()]
    result = evaluate_policies(policies, ["head_hs6.5"], [10_000 + i for i in range(n_seeds)],
                               duration=300.0, warmup=60.0, keep_histories=figures)
    write_tables(result, out)
    if figures:
        comparison_figures(result, out)
    print(markdown_table(result, "head_hs6.5"))
