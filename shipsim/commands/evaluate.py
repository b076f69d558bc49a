"""``shipsim evaluate``: compare policies on the same held-out seeds and sea states.

Runs :func:`agents.evaluate.evaluate_policies` for the policies given (``pi``: the PI-governor
baseline; ``peak_shaving``: the rule-based baseline; a trained policy folder, or the name of a
shipped policy, e.g. ``ppo_pto_pti_head_hs6.5``) on the scenarios given (``head_hs6.5``,
``head_hs3.25``, ``parametric_roll`` or scenario YAML paths) and writes into ``--out``:
``evaluation.csv`` (mean and 95 % interval over seeds of every metric), ``evaluation_per_seed.csv``,
``evaluation.md`` (the same table in Markdown) and the comparison figures.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``evaluate`` sub-command."""
    p = sub.add_parser("evaluate", help="compare policies on held-out seas (table, figures)",
                       description=__doc__)
    p.add_argument("--policies", nargs="+", default=None,
                   help="pi, peak_shaving, mpc, mpc_preview, hindsight, "
                        "policy folders or shipped names (default: pi, "
                        "peak_shaving and every shipped policy)")
    p.add_argument("--scenarios", nargs="+", default=["head_hs6.5"],
                   help="head_hs6.5, head_hs3.25, parametric_roll or YAML paths (head_hs6.5)")
    p.add_argument("--seeds", type=int, default=20, help="number of held-out seeds (20)")
    p.add_argument("--first-seed", type=int, default=10_000,
                   help="first reset seed; seed i is first-seed + i, all in [0, 2**32) "
                        "(10000)")
    p.add_argument("--duration", type=float, default=3600.0,
                   help="episode length [s] (3600: a voyage hour; a policy whose end SOC "
                        "leaves +-0.05 of its start, or that touches a SOC limit, is flagged)")
    p.add_argument("--warmup", type=float, default=60.0,
                   help="time left out of the statistics [s] (60)")
    p.add_argument("--fidelity", choices=("training", "full"), default="training",
                   help="plant fidelity of every policy: the env's training fidelity, or the "
                        "full one (default mesh, 100 wave components; training)")
    p.add_argument("--parallel", action="store_true",
                   help="step the ships in numba threads (first use compiles for minutes)")
    p.add_argument("--out", default=None,
                   help="output folder (results/evaluation; with --matrix results/matrix)")
    p.add_argument("--matrix", default=None,
                   help="weather-matrix YAML (e.g. evaluation/weather_matrix.yaml): every "
                        "policy over its grid of operating points (agents.matrix); resumes a "
                        "stopped run in the same --out; --policies replaces its policies")
    p.add_argument("--workers", type=int, default=None,
                   help="matrix cells run at once, one process each (default: the cores)")
    p.add_argument("--no-figures", action="store_true", help="tables only")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Command body."""
    from agents.evaluate import comparison_figures, evaluate_policies, markdown_table, write_tables
    from agents.policy import shipped_policies
    from physics.limits import check_duration

    if args.matrix is not None:
        return _matrix(args)
    args.out = args.out or "results/evaluation"
    # the names first: a misspelt policy or scenario is the likelier mistake
    from agents.evaluate import check_scenarios, policy_spec

    for p in args.policies or ():
        policy_spec(p)
    check_scenarios(args.scenarios)
    if args.seeds < 1:
        raise ValueError(f"--seeds {args.seeds}: allowed: >= 1")
    if not 0 <= args.first_seed <= 2**32 - args.seeds:
        raise ValueError(f"--first-seed {args.first_seed}: allowed: 0 <= first-seed and "
                         f"first-seed + seeds <= 2**32 (reset seeds are in [0, 2**32); "
                         f"--seeds {args.seeds})")
    check_duration(args.duration, "--duration")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {args.out}: a file, not a folder (the tables and figures go "
                         "into a folder)")
    if not 0.0 <= args.warmup < args.duration:
        raise ValueError(f"--warmup {args.warmup} s: allowed 0 <= warmup < duration "
                         f"({args.duration} s)")
    policies = args.policies or ["pi", "peak_shaving", *shipped_policies()]
    seeds = [args.first_seed + i for i in range(args.seeds)]
    import dataclasses

    from ship_env.config import FULL_FIDELITY

    fidelity = dataclasses.asdict(FULL_FIDELITY) if args.fidelity == "full" else None
    result = evaluate_policies(policies, args.scenarios, seeds, duration=args.duration,
                               warmup=args.warmup, parallel=args.parallel, fidelity=fidelity,
                               keep_histories=not args.no_figures)
    paths = write_tables(result, args.out)
    if not args.no_figures:
        paths += comparison_figures(result, args.out)
    for sc in result["scenarios"]:
        print(markdown_table(result, sc))
        print()
    print(f"wrote {len(paths)} files to {args.out}")
    return 0


def _matrix(args: argparse.Namespace) -> int:
    """``--matrix``: run or resume the weather matrix."""
    import dataclasses

    from agents.matrix import load_matrix_config, run_matrix

    cfg = load_matrix_config(args.matrix)
    if args.policies:
        cfg = dataclasses.replace(cfg, policies=tuple(args.policies))
        cfg._validate()
    if args.workers is not None and not 1 <= args.workers <= 256:
        raise ValueError(f"--workers {args.workers}: allowed: 1 to 256")
    out = args.out or "results/matrix"
    result = run_matrix(cfg, out, workers=args.workers)
    for lab, o in result["overall"].items():
        print(f"{lab}: median change {o['median_change']:+.1f} % over {result['n_cells']} "
              f"cells; worse than {result['labels'][0]} in {o['cells_worse_than_reference']}, "
              f"charge not sustained in {o['cells_not_sustained']} (an episode ended early in "
              f"{o['cells_ended_early']})")
    print(f"wrote {out}/matrix.csv, matrix.nc, matrix.md and the heat maps")
    return 0
