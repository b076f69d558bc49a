"""``shipsim validate [--quick]``: every model against its references, one report.

Runs the validation cases of :mod:`shipsim.validate` (waves, hydrostatics, RAOs against the
BEM, decays, parametric roll against Mathieu's equation, the propeller table, the engine's
steady map, the governor's ramp test and the seed's findings) and writes into ``--out``
``validation_report.md`` (a pass/fail table with the tolerances, the notes and the figures)
with its figures. ``--quick`` runs every case with fewer points and shorter records (under a
minute); the full report (about 3 minutes on 2 cores) is kept in ``docs/validation/``. The
exit status is 1 when a check fails.
"""

from __future__ import annotations

import argparse

__all__ = ["register"]


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``validate`` sub-command."""
    p = sub.add_parser("validate", help="every model against its references: one report",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true",
                   help="fewer points and shorter records (the test suite's run)")
    p.add_argument("--out", default="results/validation", help="output folder")
    p.add_argument("--cases", nargs="+", default=None, metavar="CASE",
                   help="run only these cases (default: all; names in the report)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Command body: run the cases, write the report, print the summary."""
    from shipsim.validate import CASES, run_validation, write_report

    if args.cases is not None:
        unknown = [c for c in args.cases if c not in CASES]
        if unknown:
            raise ValueError(f"--cases {' '.join(unknown)}: unknown; cases: {', '.join(CASES)}")
    results = run_validation(args.out, quick=args.quick, cases=args.cases)
    command = "shipsim validate" + (" --quick" if args.quick else "") + \
        (f" --cases {' '.join(args.cases)}" if args.cases else "")
    path = write_report(results, args.out, quick=args.quick, command=command)
    failed = [(r.name, c) for r in results for c in r.checks if c.passed is False]
    for r in results:
        n_fail = sum(c.passed is False for c in r.checks)
        print(f"{r.name:16s} {len(r.checks):3d} checks, {n_fail} failed ({r.seconds:.0f} s)")
    for name, c in failed:
        print(f"FAILED {name}: {c.quantity} = {c.value:.4g} (reference {c.reference}, "
              f"tolerance {c.tolerance})")
    print(f"wrote {path}")
    return 1 if failed else 0
