"""``shipsim tune peak-shaving|mpc``: tune the rule-based baseline, identify the MPC's model.

``mpc`` runs :func:`agents.baselines.mpc_model.identify` (env runs on training seeds; the
engine-torque lag model and the disturbance predictors) and writes ``mpc.yaml`` and the
predictors' ``.npz`` files, by default into ``configs/baselines``.

Runs :func:`agents.baselines.tuning.tune` (a coordinate search over the high-pass time
constant, the power share, the speed and the SOC gains; candidates that do not sustain the
charge are infeasible) and writes the best parameters as a YAML, by default
``configs/baselines/peak_shaving.yaml``, which ``shipsim evaluate`` uses for ``peak_shaving``.
"""

from __future__ import annotations

import argparse

__all__ = ["register"]


def register(subparsers) -> None:
    """Add the ``tune`` sub-command."""
    p = subparsers.add_parser("tune", help="tune the peak-shaving baseline on training seeds",
                              description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="tune_command", metavar="BASELINE", required=True)
    t = sub.add_parser("peak-shaving", help="coordinate search of PeakShavingPolicy's gains")
    t.add_argument("--seeds", type=int, default=4, help="training seeds 0..N-1 (4)")
    t.add_argument("--duration", type=float, default=900.0, help="episode length [s] (900)")
    t.add_argument("--sweeps", type=int, default=2, help="coordinate sweeps at most (2)")
    t.add_argument("--out", default=None,
                   help="YAML to write (default: configs/baselines/peak_shaving.yaml)")
    t.set_defaults(func=_peak_shaving)
    m = sub.add_parser("mpc", help="identify the MPC's control model and predictors")
    m.add_argument("--duration", type=float, default=900.0,
                   help="simulated time per identification run [s] (900)")
    m.add_argument("--out", default=None,
                   help="folder to write into (default: configs/baselines)")
    m.set_defaults(func=_mpc)


def _mpc(args) -> int:
    from agents.baselines.mpc_model import identify
    from physics.limits import check_duration

    check_duration(args.duration, "--duration")
    path = identify(args.out, duration=args.duration)
    print(f"wrote {path} and the predictors beside it")
    return 0


def _peak_shaving(args) -> int:
    import dataclasses

    import yaml

    from agents.baselines.tuning import tune
    from physics.atomic import atomic_write_text
    from physics.config.loader import config_root
    from physics.limits import check_duration

    if not 1 <= args.seeds <= 100:
        raise ValueError(f"--seeds {args.seeds}: allowed: 1 to 100")
    if not 1 <= args.sweeps <= 10:
        raise ValueError(f"--sweeps {args.sweeps}: allowed: 1 to 10")
    check_duration(args.duration, "--duration")
    out = args.out or str(config_root() / "baselines" / "peak_shaving.yaml")
    from pathlib import Path

    from agents.baselines.tuning import PeakShavingConfig
    from physics.config.loader import load

    # the search starts from the parameters in force (the file's, else the defaults)
    start = load(PeakShavingConfig, out) if Path(out).is_file() else PeakShavingConfig()
    r = tune(start, seeds=list(range(args.seeds)), duration=args.duration, sweeps=args.sweeps)
    best = dataclasses.asdict(r["best"])
    head = (f"# Peak-shaving parameters tuned by `shipsim tune peak-shaving` (coordinate search,"
            f"\n# agents/baselines/tuning.py) on training seeds {r['seeds']}, {r['duration']:g} s"
            f" episodes,\n# at the operating points of agents.baselines.tuning.TUNING_POINTS: "
            f"mean brake-power-std\n# change against the PI governor {r['score']:+.1f} % "
            f"(start {r['start_score']:+.1f} %), charge sustained.\n")
    atomic_write_text(out, head + yaml.safe_dump(best, sort_keys=False))
    print(f"best {best}: {r['score']:+.1f} % (start {r['start_score']:+.1f} %); wrote {out}")
    return 0
