"""``shipsim propeller [propulsion.yaml]``: the open-water diagram and the loss-factor figure."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``propeller`` sub-command."""
    p = sub.add_parser("propeller", help="open-water diagram and beta(h/R) figure of a propeller",
                       description=__doc__)
    p.add_argument("config", nargs="?", default="propulsion/ropax_twin_screw.yaml",
                   help="propulsion YAML (path, or relative to the configs folder; "
                        "default propulsion/ropax_twin_screw.yaml)")
    p.add_argument("--out", default="results/propeller", help="output folder "
                                                              "(results/propeller)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Command body: write ``open_water.png`` and ``loss_factor.png`` into ``--out``."""
    from physics.config import load
    from physics.config.propulsion import PropulsionConfig
    from physics.propeller.figures import plot_loss_factor, plot_open_water
    from physics.propeller.params import build_propeller_params, correction_reynolds

    cfg = load(PropulsionConfig, args.config)
    prop = cfg.propeller
    re = correction_reynolds(prop, cfg.shaft_line)
    n = cfg.shaft_line.propeller_rated_rpm / 60.0
    j_design = (1.0 - prop.wake_fraction) * prop.design_speed / (n * prop.diameter)
    pds = sorted({0.8, 1.0, 1.2, prop.pitch_ratio})
    out = Path(args.out)
    f1 = plot_open_water(out / "open_water.png", prop.area_ratio, prop.blades, pds, re,
                         design=(prop.pitch_ratio, j_design))
    params = build_propeller_params(prop, cfg.shaft_line)
    # design speed at MCR shaft speed, then heavier loadings at the same shaft speed
    points = [(prop.design_speed * f, n) for f in (1.0, 0.6, 0.3, 0.0)]
    f2 = plot_loss_factor(out / "loss_factor.png", params, points,
                          prop.ventilation.onset_h_over_r)
    print(f"wrote {f1}")
    print(f"wrote {f2}")
    return 0
