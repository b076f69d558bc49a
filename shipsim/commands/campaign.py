"""``shipsim campaign <campaign.yaml>``: many runs over a grid of settings, on Ray.

Loads the campaign (``configs/campaigns/*.yaml``: a base scenario, the config keys to sweep,
seeds, what to record; see :mod:`shipsim.campaign.config`), checks every run's config, and
runs the runs not yet in ``<out>/results.zarr`` as Ray tasks: on a local Ray instance
(``--workers`` CPUs, default all) or on a cluster with ``--address`` (or ``RAY_ADDRESS``).
Results are written as runs finish, so a stopped campaign resumes where it stopped; a failed
run is recorded with its error and the campaign goes on (``--retry-failed`` runs them again).
``--backend serial`` runs in this process without Ray. At the end the campaign's figure is
drawn (``--no-figures``: not). ``--quick`` runs the campaign's small variant.

Exit status: 0 when every run is done (or left out), 1 when some failed.
"""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``campaign`` sub-command."""
    p = sub.add_parser("campaign", help="sweep a scenario over a grid of settings, on Ray",
                       description=__doc__)
    p.add_argument("campaign", help="campaign YAML (path, or relative to the configs folder, "
                                    "e.g. campaigns/speed_loss_polar.yaml)")
    p.add_argument("--out", default=None,
                   help="campaign folder (default: campaigns/<name>[_quick])")
    p.add_argument("--quick", action="store_true", help="the campaign's small variant")
    p.add_argument("--address", default=None,
                   help="Ray cluster address, e.g. 10.0.0.5:6379 (default: RAY_ADDRESS, else "
                        "a local Ray instance)")
    p.add_argument("--workers", type=int, default=None,
                   help="CPUs of the local Ray instance (default: all)")
    p.add_argument("--backend", choices=("ray", "serial"), default="ray",
                   help="ray (default) or serial: one run after another in this process")
    p.add_argument("--retry-failed", action="store_true",
                   help="run the runs that failed before again")
    p.add_argument("--no-figures", action="store_true", help="draw no figure")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Command body."""
    from pathlib import Path

    from shipsim.campaign import load_campaign, run_campaign
    from shipsim.campaign.figures import draw

    camp = load_campaign(args.campaign, quick=args.quick)
    if args.address is not None and args.backend == "serial":
        raise ValueError("--address needs --backend ray")
    out = Path(args.out) if args.out else Path("campaigns") / (
        camp.settings.name + ("_quick" if args.quick else ""))
    result = run_campaign(camp, out, backend=args.backend, address=args.address,
                          workers=args.workers, progress=not args.no_progress,
                          retry_failed=args.retry_failed)
    print(f"{camp.settings.name}: {summary_lines(result)}; store {out / 'results.zarr'}")
    for run_id, error in result["failures"][:10]:
        print(f"  failed {run_id}: {error}")
    if len(result["failures"]) > 10:
        print(f"  ... and {len(result['failures']) - 10} more (the store's 'error' variable)")
    if not args.no_figures and result["done"]:
        for path in draw(camp, out):
            print(f"wrote {path}")
    return 1 if result["failed"] else 0


def summary_lines(result: dict) -> str:
    """One line of a campaign run's outcome for the terminal."""
    extra = (f", Ray start-up {result['ray_startup_s']:.1f} s"
             if "ray_startup_s" in result else "")
    return (f"{result['done']}/{result['runs']} runs done, {result['failed']} failed, "
            f"{result.get('left_out', 0)} left out ({result['ran']} run now, "
            f"{result['skipped']} already in the store) in {result['wall_s']:.1f} s{extra}")
