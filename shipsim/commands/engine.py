"""``shipsim engine``: steady states, mean-value maps, governor tuning and governor tests."""

from __future__ import annotations

from shipsim.commands._args import config_argument

__all__ = ["register"]

_DEFAULT = "engines/medium_speed_12v51.yaml"


def register(subparsers) -> None:
    """Add ``engine`` and its sub-commands."""
    p = subparsers.add_parser("engine", help="diesel engine model: steady states, maps, "
                                             "governor tuning and tests")
    sub = p.add_subparsers(dest="engine_command", metavar="SUBCOMMAND")

    def config(parser):
        config_argument(parser, "config", default=_DEFAULT, what="engine config",
                        alias="--config")

    s = sub.add_parser("steady", help="steady states along the propeller law: table + figure")
    config(s)
    s.add_argument("--model", choices=("cycle", "mean_value"), default=None,
                   help="engine variant (default: the engine config's)")
    s.add_argument("--figure", default="figures/engine_steady.png",
                   help="figure file (PNG) (default: %(default)s)")
    s.set_defaults(func=_steady)

    m = sub.add_parser("maps", help="generate the mean-value maps from the cycle model")
    config(m)
    m.add_argument("--output", default=None, help="map file (default: the packaged one)")
    m.set_defaults(func=_maps)

    t = sub.add_parser("tune", help="identify the engine from a rack step; print model and "
                                    "gains (python-control)")
    config(t)
    t.add_argument("--model", choices=("cycle", "mean_value"), default=None,
                   help="engine variant (default: the engine config's)")
    t.add_argument("--load", type=float, default=0.5,
                   help="engine load, share of MCR [-] (default: %(default)s)")
    t.add_argument("--step", type=float, default=0.05,
                   help="fuel rack step [-] (default: %(default)s)")
    t.set_defaults(func=_tune)

    g = sub.add_parser("governor-test", help="the seed's ramp test (+1/3 rpm) and figure")
    config(g)
    g.add_argument("--model", choices=("cycle", "mean_value"), default=None,
                   help="engine variant (default: the engine config's)")
    g.add_argument("--figure", default="figures/engine_governor_ramp.png",
                   help="figure file (PNG) (default: %(default)s)")
    g.set_defaults(func=_governor_test)

    ls = sub.add_parser("load-step", help="20 %% MCR load step, cycle vs mean-value, figure")
    config(ls)
    ls.add_argument("--figure", default="figures/engine_load_step.png",
                    help="figure file (PNG) (default: %(default)s)")
    ls.set_defaults(func=_load_step)

    c = sub.add_parser("compare", help="mean-value against cycle model, steady states")
    config(c)
    c.set_defaults(func=_compare)
    p.set_defaults(func=lambda args: p.print_help())


def _engine(args, model=None):
    from physics.engine.model import Engine

    return Engine.from_file(args.config, model=model or getattr(args, "model", None))


def _steady(args) -> int:
    from physics.constants import BAR, RPM
    from physics.engine import layout as L
    from physics.engine.figures import steady_figure
    from physics.engine.reference import CLASS_RANGES, SOURCE
    from physics.engine.testbed import steady_states

    eng = _engine(args)
    pts = steady_states(eng)
    print(f"steady states of {eng.cfg.name} ({eng.model} model), propeller law, ISO ambient")
    hdr = ("load  rpm   P[kW]   SFOC  p_ca[bar]  T_cyl,out[C]  T_turb,out[C]  AFR  lambda  "
           "TC[rpm]  surge_m  p_max[bar]  E_res[%]  m_res[%]")
    print(hdr)
    for p in pts:
        o = p.outputs
        print(f"{p.load:4.2f} {o['omega'] / RPM:5.0f} {o['power'] / 1e3:7.0f} "
              f"{o['sfoc']:6.1f} {o['p_im'] / BAR:9.2f} {o['t_exh'] - 273.15:13.0f} "
              f"{o['t_turb_out'] - 273.15:14.0f} {o['afr']:5.1f} {o['lambda']:6.2f} "
              f"{o['tc_speed'] / RPM:8.0f} {o['surge_margin']:8.2f} "
              f"{o['p_max'] / BAR:10.0f} {p.balance.energy_residual * 100:9.2e} "
              f"{p.balance.mass_residual * 100:9.2e}")
    print(f"class ranges ({SOURCE}):")
    for k, v in CLASS_RANGES.items():
        print(f"  {k}: " + ", ".join(f"{ld:.0%} {lo:g}-{hi:g}" for ld, (lo, hi) in v.items()))
    if args.figure:
        mv_pts = None
        if eng.model == "cycle" and eng.params[L.P_MV_OK] == 1.0:
            mv_pts = steady_states(_engine(args, "mean_value"))
        print("figure:", steady_figure(pts, args.figure, mv_points=mv_pts))
    return 0


def _maps(args) -> int:
    import time

    from physics.engine.mapgen import generate_maps, save_maps
    from physics.engine.model import load_engine_config

    cfg = load_engine_config(args.config)
    t0 = time.perf_counter()
    maps, grid = generate_maps(cfg, progress=lambda i, n: print(f"  speed line {i}/{n}",
                                                                flush=True))
    path = save_maps(cfg, maps, grid, args.output)
    print(f"mean-value maps written to {path} in {time.perf_counter() - t0:.1f} s")
    return 0


def _tune(args) -> int:
    from physics.governor.tuning import tune

    eng = _engine(args)
    r = tune(eng, load=args.load, step=args.step)
    m = r["model"]
    print(f"rack step {args.step:g} at {args.load:.0%} MCR ({eng.model} model), "
          "speed response (relative to rated) identified as FOPDT:")
    print(f"  G(s) = K exp(-theta s) / (tau s + 1),  K = {m.gain:.4f} [-], "
          f"tau = {m.tau:.3f} s, theta = {m.theta:.4f} s")
    print("  python-control model (3rd-order Pade delay):")
    print("   ", str(r["transfer_function"]).replace("\n", "\n    "))
    kp, ki = r["zn"]
    print(f"Ziegler-Nichols PI (reaction curve): kp = {kp:.4g} [-], ki = {ki:.4g} [1/s]")
    kp, ki = r["refined"]
    info = r["step_info"]
    print(f"refined PI: kp = {kp:.4g} [-], ki = {ki:.4g} [1/s]  (linear loop: overshoot "
          f"{info['Overshoot']:.2f} %, settling {info['SettlingTime']:.2f} s)")
    return 0


def _governor_test(args) -> int:
    from physics.engine.figures import governor_ramp_figure
    from physics.engine.scenarios import governor_params_of, ramp_test

    eng = _engine(args)
    r, m = ramp_test(eng, governor_params_of(eng))
    print(f"ramp test ({eng.model} model): {m.start_rpm:.0f} -> {m.final_rpm:.0f} rpm, "
          f"overshoot {m.overshoot_pct:.2f} %, settled (+-1 %) {m.settling_time_s:.0f} s "
          f"= {m.settling_time_s / 60:.2f} min after the ramp start")
    if args.figure:
        print("figure:", governor_ramp_figure(r, args.figure))
    return 0


def _load_step(args) -> int:
    from physics.engine.figures import load_step_figure
    from physics.engine.scenarios import governor_params_of, mean_value_error_load_step

    cyc = _engine(args, "cycle")
    mv = _engine(args, "mean_value")
    hist, met, err = mean_value_error_load_step(cyc, mv, governor_params_of(cyc))
    for name, m in met.items():
        print(f"{name:10s}: from {m.start_rpm:.0f} rpm, dip {m.dip_pct:.2f} %, back in +-2 % "
              f"after {m.recovery_2pct_s:.2f} s, in +-1 % after {m.recovery_1pct_s:.2f} s, "
              f"smoke limiter active {m.smoke_limited_share:.0%} of the 15 s after the step")
    print(f"mean-value vs cycle: max |dn|/n = {err['speed']:.2%}, peak-dip difference "
          f"{err['dip']:+.1%}, max |dp_ca|/p_ca = {err['p_im']:.2%}")
    if args.figure:
        print("figure:", load_step_figure(hist, args.figure))
    return 0


def _compare(args) -> int:
    from physics.engine.scenarios import mean_value_error_steady

    _, rows = mean_value_error_steady(_engine(args, "cycle"), _engine(args, "mean_value"))
    print("mean-value vs cycle model at the cycle model's steady states (same speed, fuel):")
    print("load  torque   SFOC    p_ca")
    for r in rows:
        print(f"{r['load']:4.2f} {r['torque']:+7.2%} {r['sfoc']:+7.2%} {r['p_im']:+7.2%}")
    return 0
