"""``shipsim compare <a.nc> <b.nc> ...``: overlay figures and a summary table of several runs.

Reads runs written by ``shipsim simulate`` (or the demo) and writes into ``--out`` (default
``results``) the overlays ``<stem>_{waves,motions,propeller,engine,compressor}.png`` (the
seed's Figs. 2-5: still water, Hs 3.25 m and Hs 6.5 m of one realisation) and
``<stem>_summary.txt``: the statistics of each run and, for runs of the same realisation at
different heights, the ratios of the standard deviations and of the mean changes from still
water (a linear plant gives the height ratio).
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``compare`` sub-command."""
    p = sub.add_parser("compare", help="overlay figures and summary table of several runs",
                       description=__doc__)
    p.add_argument("runs", nargs="+", help="NetCDF files of runs")
    p.add_argument("--out", default="results", help="output folder (results)")
    p.add_argument("--stem", default="compare", help="file name stem (compare)")
    p.add_argument("--skip", type=float, default=0.0,
                   help="initial time left out of the statistics [s] (0)")
    p.add_argument("--no-figures", action="store_true", help="write the table only")
    p.set_defaults(func=run)


def run_compare(paths, *, out, stem: str = "compare", skip: float = 0.0,
                figures: bool = True):
    """Compare the runs in ``paths`` (NetCDF files); returns (summary text, figure paths)."""
    from physics.atomic import atomic_write_text
    from physics.plant.figures import comparison_figures
    from physics.plant.results import read_run, summary_table

    runs = [read_run(p) for p in paths]
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    table = summary_table(runs, skip=skip)
    atomic_write_text(out / f"{stem}_summary.txt", table + "\n")
    pngs = comparison_figures(runs, out, stem) if figures else []
    print(table)
    print(f"compared {len(runs)} runs; wrote {out / f'{stem}_summary.txt'}"
          + (f" and {len(pngs)} figures" if pngs else ""))
    return table, pngs


def run(args: argparse.Namespace) -> int:
    """Command body."""
    if not args.skip >= 0:
        raise ValueError(f"--skip = {args.skip!r} s is outside the allowed range >= 0 s")
    run_compare(args.runs, out=args.out, stem=args.stem, skip=args.skip,
                figures=not args.no_figures)
    return 0
