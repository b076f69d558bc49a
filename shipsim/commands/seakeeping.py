"""``shipsim seakeeping validate``: the 6-DoF model against its independent references.

Writes, into ``--out`` (default ``seakeeping_validation``):

- ``seakeeping_raos.png``: heave and pitch RAOs in small regular head waves at the
  ``--speeds`` (default 0 and 24 kn),
  time domain (the blended non-linear model) against the frequency-domain RAOs of the same
  hull's Capytaine database;
- ``seakeeping_added_resistance.png``: the mean added resistance in regular head waves at
  ``--ar-speed`` (default 20 kn) against the empirical STAwave-2-type estimate from the main
  particulars (left out, with the reason printed, for a ship outside the empirical method's
  range of L/B, B/T, C_B, k_yy/L and Froude number, such as the Wigley hull);
- ``seakeeping_decays.png``: single-DOF heave and pitch decays against the exact linear
  Cummins solution (inverse Fourier transform of the database coefficients), with the
  estimate 2 pi sqrt((I + A(omega_n)) / C) and the exact decay's period as four usual
  readings give it (:func:`physics.seakeeping.validation.decay_period_readings`);
- ``seakeeping_validation.nc``: the numbers behind the three figures (groups ``raos``,
  ``added_resistance``, ``decays``).

About 40 simulated runs of 40-300 s each (the last measured run time is in
``docs/performance.md``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from shipsim.commands._args import config_argument

__all__ = ["register"]


def register(subparsers) -> None:
    """Add the ``seakeeping`` sub-command."""
    p = subparsers.add_parser("seakeeping", help="validation of the 6-DoF seakeeping model",
                              description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="seakeeping_command", metavar="ACTION", required=True)
    v = sub.add_parser("validate", help="RAOs, added resistance and decays against references")
    config_argument(v, "ship", default="ships/ropax.yaml", what="ship config", alias="--ship")
    v.add_argument("--seakeeping", default="seakeeping/ropax.yaml", help="seakeeping config")
    v.add_argument("--out", default="seakeeping_validation", help="output folder")
    v.add_argument("--amplitude", type=float, default=0.25,
                   help="wave amplitude of the RAO runs [m] (small: the model is non-linear)")
    v.add_argument("--speeds", type=float, nargs="+", default=[0.0, 24.0], metavar="KN",
                   help="ship speeds of the RAO runs [kn] (within the seakeeping config's "
                        "resistance curve; give the ship file before --speeds)")
    v.add_argument("--ar-speed", type=float, default=20.0, metavar="KN",
                   help="ship speed of the added-resistance runs [kn]")
    v.add_argument("--quick", action="store_true",
                   help="fewer frequencies (4 RAO, 5 added-resistance points)")
    v.set_defaults(func=_validate)


def _validate(args) -> int:
    import math

    import numpy as np

    from physics.atomic import atomic_path
    from physics.config import load
    from physics.config.hull import ShipConfig
    from physics.config.seakeeping import SeakeepingConfig
    from physics.constants import KNOT, G
    from physics.seakeeping.added_resistance import outside_range
    from physics.seakeeping.validation import (
        added_resistance_comparison,
        decay_comparison,
        plot_added_resistance_comparison,
        plot_decay_comparison,
        plot_rao_comparison,
        rao_comparison,
    )

    if not 0.0 < args.amplitude <= 2.0:
        raise ValueError(f"--amplitude = {args.amplitude} m; allowed: (0, 2] m")
    ship = load(ShipConfig, args.ship)
    sk = load(SeakeepingConfig, args.seakeeping)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rao_w = np.array([0.35, 0.5, 0.65, 0.8]) if args.quick else None
    ar_w = np.array([0.35, 0.42, 0.52, 0.56, 0.7]) if args.quick else None
    top = max(sk.resistance.speeds_kn)
    for name, kn in [("--speeds", v) for v in args.speeds] + [("--ar-speed", args.ar_speed)]:
        if not 0.0 <= kn <= top:
            raise ValueError(f"{name} {kn:g} kn; allowed: 0 to {top:g} kn (the top of the "
                             f"resistance curve of {args.seakeeping})")
    h = ship.hull
    cb = ship.mass.mass / ship.water_density / (h.lpp * h.beam * h.draft)
    ar_problems = outside_range(h.lpp, h.beam, h.draft, cb, ship.mass.kyy / h.lpp,
                                args.ar_speed * KNOT / math.sqrt(G * h.lpp))
    raos = rao_comparison(ship, sk, speeds_kn=tuple(args.speeds), omegas=rao_w,
                          amplitude=args.amplitude, progress=True)
    plot_rao_comparison(raos, out / "seakeeping_raos.png")
    groups = [("raos", raos)]
    figures = ["seakeeping_raos.png"]
    if ar_problems:
        print("added resistance: not compared, " + "; ".join(ar_problems))
    else:
        ar = added_resistance_comparison(ship, sk, speed_kn=args.ar_speed, omegas=ar_w,
                                         progress=True)
        plot_added_resistance_comparison(ar["omega"].values, ar["sigma_td"].values,
                                         ar["sigma_empirical"].values, h.lpp,
                                         out / "seakeeping_added_resistance.png",
                                         speed_kn=ar.attrs["speed_kn"])
        groups.append(("added_resistance", ar))
        figures.append("seakeeping_added_resistance.png")
    decays = decay_comparison(ship, sk, progress=True)
    plot_decay_comparison(decays, out / "seakeeping_decays.png")
    groups.append(("decays", decays))
    figures.append("seakeeping_decays.png")
    nc = out / "seakeeping_validation.nc"
    with atomic_path(nc) as tmp:
        for i, (group, ds) in enumerate(groups):
            ds.to_netcdf(tmp, group=group, mode="w" if i == 0 else "a")
    err = np.abs(raos["pitch_td"] / raos["pitch_fd"] - 1.0).where(
        raos["pitch_fd"] > 0.1 * raos["pitch_fd"].max("omega"))
    print(f"pitch RAO: largest relative difference {float(err.max()):.1%} "
          f"(where above 10 % of the peak, wave amplitude {args.amplitude} m)")
    for dof in ("heave", "pitch"):
        a = decays.attrs
        est = a[f"{dof}_reading_estimate_s"]
        readings = ", ".join(f"{k.replace('_', ' ')} {a[f'{dof}_reading_{k}_s'] / est - 1:+.1%}"
                             for k in ("fit", "first_cycle", "decay_spectrum_peak",
                                       "response_peak"))
        print(f"{dof} decay: period {a[f'{dof}_period_td_s']:.3f} s, exact "
              f"{a[f'{dof}_period_exact_s']:.3f} s; estimate sqrt((I + A(wn))/C) {est:.3f} s, "
              f"the exact decay's period read as {readings}")
    print(f"wrote {out}/" + ", ".join([*figures, "seakeeping_validation.nc"]))
    return 0
