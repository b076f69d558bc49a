"""The validation report (``shipsim validate [--quick]``): every model against its references.

Each case runs the model against something independent of it: a closed form, a published fit,
a second solution of the same equations, or the seed paper's statement; it writes its figures
and returns checks, each a measured value, its reference, the tolerance and the verdict.
:func:`run_validation` runs the cases and :func:`write_report` writes one Markdown report
(``validation_report.md``) with the pass/fail table, the figures and the notes.

==================  ===================================================================
case                what it compares
==================  ===================================================================
waves               JONSWAP variance and periods: closed forms; a realisation's variance
                    and zero-upcrossing period against the spectrum
hydrostatics        Wigley hull: volume, waterplane, KB, BM_T against the closed forms;
                    the reference ro-pax floats at its design draft and GM
raos                heave and pitch RAOs of the time-domain model in small regular head
                    waves against the frequency-domain RAOs of the hull's Capytaine database
                    (the reference ro-pax, and the Wigley hull at zero speed)
decays              heave and pitch decays against the exact linear Cummins solution
parametric_roll     roll growth rate in regular head waves of wavelength Lpp over a detuning
                    sweep against Mathieu's equation (the model's own GM variation and roll
                    damping)
propeller           Wageningen B4-70 open-water values against the published polynomials
engine              steady states along the propeller law against the engine class's ranges;
                    one steady state from any start; mean-value against cycle model
governor            the seed's ramp test
findings            the seed's findings on the coupled plant in head seas
==================  ===================================================================

``--quick`` runs every case with fewer points and shorter records (the test suite runs it);
the full report is the one kept in ``docs/validation/``.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

__all__ = ["Check", "CaseResult", "CASES", "run_validation", "write_report"]


@dataclasses.dataclass
class Check:
    """One comparison: ``value`` against ``reference`` within ``tolerance`` (text).

    ``passed`` is None for a figure reported for information (no verdict), with the reason in
    ``note``.
    """

    quantity: str
    value: float
    reference: float | str
    tolerance: str
    unit: str
    passed: bool | None
    note: str = ""


@dataclasses.dataclass
class CaseResult:
    """A case's checks, figures (paths relative to the report) and notes."""

    name: str
    title: str
    checks: list[Check]
    figures: list[str]
    notes: list[str]
    seconds: float = 0.0

    @property
    def passed(self) -> bool:
        """No check failed (a check without a verdict does not fail)."""
        return all(c.passed is not False for c in self.checks)


def _rel(quantity, value, ref, rtol, unit, note=""):
    ok = bool(abs(value - ref) <= rtol * abs(ref))
    tol = f"{rtol:.1%}" if rtol >= 1e-3 else f"{rtol:.0e} (relative)"
    return Check(quantity, float(value), float(ref), tol, unit, ok, note)


def _within(quantity, value, lo, hi, unit, note=""):
    return Check(quantity, float(value), f"{lo:g} .. {hi:g}", "range", unit,
                 bool(lo <= value <= hi), note)


# ------------------------------------------------------------------------------------ waves
def waves_case(out: Path, quick: bool) -> CaseResult:
    from physics.config import SeaStateConfig, from_mapping
    from physics.waves import elevation, jonswap, period_ratios, realise
    from physics.waves.dataset import wave_dataset
    from physics.waves.figures import plot_waves

    checks = []
    w = np.linspace(1e-3, 40.0, 400_001)
    for gamma in (1.0, 3.3, 7.0):
        m0 = np.trapezoid(jonswap(w, 6.5, gamma=gamma, tz=12.5), w)
        checks.append(_rel(f"m0 of JONSWAP gamma {gamma:g} / (Hs^2/16)", m0 / (6.5**2 / 16),
                           1.0, 5e-3, "-", "quadrature of the spectrum"))
    checks.append(_rel("Tp/Tz of Pierson-Moskowitz (gamma 1)", period_ratios(1.0)["tp_over_tz"],
                       (5 * math.pi / 4) ** 0.25, 1e-6, "-", "closed form (5 pi/4)^(1/4)"))
    cfg = from_mapping(SeaStateConfig, {"hs": 6.5, "tz": 12.5, "gamma": 3.3,
                                        "heading_deg": 180.0})
    comps = realise(cfg, np.random.default_rng(7))
    hours = 1 if quick else 3
    t = np.arange(0.0, hours * 3600.0, 0.25)
    eta = elevation(comps, np.zeros((1, 2)), t)[:, 0]
    tol = 0.05 if quick else 0.03
    note = (f"one {hours} h record (seed 7): the sampling error of a statistic over "
            f"~{hours * 3600 / 12.5:.0f} wave periods is a few per cent")
    checks.append(_rel("variance / (Hs^2/16) of a realisation", eta.var() / (6.5**2 / 16), 1.0,
                       tol, "-", note))
    up = np.count_nonzero((eta[:-1] < 0) & (eta[1:] >= 0))
    checks.append(_rel("zero-upcrossing period of a realisation", (t[-1] - t[0]) / up, 12.5,
                       tol, "s", note))
    plot_waves(wave_dataset(cfg, comps, t[t < 1800.0]), out / "waves.png")
    return CaseResult("waves", "Waves: JONSWAP spectrum and realisation", checks, ["waves.png"],
                      [])


# ----------------------------------------------------------------------------- hydrostatics
def hydrostatics_case(out: Path, quick: bool) -> CaseResult:
    from physics.config import load
    from physics.config.hull import HullFormConfig, MeshResolutionConfig, ShipConfig
    from physics.hull.equilibrium import equilibrium
    from physics.hull.forms import hull_mesh
    from physics.hull.hydrostatics import hydrostatics, pose_for_draft

    length, beam, draft = 100.0, 10.0, 6.25
    res = (MeshResolutionConfig(n_stations=40, n_below=10, n_above=2, n_deck=2) if quick else
           MeshResolutionConfig(n_stations=80, n_below=20, n_above=2, n_deck=2))
    mesh = hull_mesh(HullFormConfig(form="wigley", lpp=length, beam=beam, depth=10.0,
                                    draft=draft), res)
    cg = np.array([0.0, 0.0, 4.0])
    hs = hydrostatics(mesh, cg, pose_for_draft(cg, draft))
    vol = 4.0 / 9.0 * length * beam * draft
    tol = 0.006 if quick else 0.002
    note = (f"{mesh.n_faces} panels; the chords' error falls with the square of the panel "
            "size")
    checks = [
        _rel("Wigley volume", hs.volume, vol, tol, "m^3", "4/9 L B T; " + note),
        _rel("Wigley waterplane area", hs.waterplane_area, 2.0 / 3.0 * length * beam, tol,
             "m^2", "2/3 L B"),
        _rel("Wigley KB", hs.kb, 5.0 / 8.0 * draft, tol, "m", "5/8 T"),
        _rel("Wigley BM_T", hs.bm_t, 32.0 / 105.0 * (beam / 2) ** 3 * length / vol, tol, "m",
             "32/105 (B/2)^3 L / V"),
    ]
    ship = load(ShipConfig, "ships/ropax.yaml")
    eq = equilibrium(hull_mesh(ship.hull, ship.mesh), ship.mass.mass, ship.mass.cg,
                     rho=ship.water_density)
    checks.append(Check("ro-pax equilibrium draft", eq.draft, ship.hull.draft, "1 mm", "m",
                        bool(abs(eq.draft - ship.hull.draft) < 1e-3),
                        "the mass of ships/ropax.yaml floats it at its design draft"))
    checks.append(Check("ro-pax GM_T", eq.hydrostatics.gm_t, 1.60, "5 mm", "m",
                        bool(abs(eq.hydrostatics.gm_t - 1.60) < 5e-3), "the config's KG"))
    return CaseResult("hydrostatics", "Hydrostatics", checks, [], [])


# ------------------------------------------------------------------------------------ RAOs
def raos_case(out: Path, quick: bool) -> CaseResult:
    from physics.config import load
    from physics.config.hull import ShipConfig
    from physics.config.seakeeping import SeakeepingConfig
    from physics.seakeeping.validation import plot_rao_comparison, rao_comparison

    checks, figures = [], []
    cases = (("ro-pax", "ships/ropax.yaml", "seakeeping/ropax.yaml",
              (0.0,) if quick else (0.0, 24.0), 0.25, 0.10,
              np.array([0.45, 0.55, 0.65]) if quick else None),
             ("Wigley", "ships/wigley.yaml", "seakeeping/wigley.yaml", (0.0,), 0.1, 0.05,
              np.array([0.5, 0.7, 0.9]) if quick else
              np.array([0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.1])))
    for label, ship_file, sk_file, speeds, amp, rtol, omegas in cases:
        ship, sk = load(ShipConfig, ship_file), load(SeakeepingConfig, sk_file)
        ds = rao_comparison(ship, sk, speeds_kn=speeds, omegas=omegas, amplitude=amp)
        fig = f"raos_{label.lower().replace('-', '')}.png"
        plot_rao_comparison(ds, out / fig)
        figures.append(fig)
        for kn in speeds:
            for dof in ("heave", "pitch"):
                td = ds[f"{dof}_td"].sel(speed_kn=kn).values
                fd = ds[f"{dof}_fd"].sel(speed_kn=kn).values
                big = fd > 0.1 * fd.max()
                err = float(np.max(np.abs(td[big] / fd[big] - 1.0)))
                checks.append(Check(f"{label} {dof} RAO at {kn:g} kn, largest difference",
                                    err, 0.0, f"{rtol:.0%}", "-", bool(err <= rtol),
                                    f"wave amplitude {amp} m, {int(big.sum())} frequencies "
                                    "above 10 % of the peak; the model is non-linear, so "
                                    "small waves"))
    return CaseResult("raos", "RAOs: time domain against the BEM database", checks, figures,
                      [])


# ----------------------------------------------------------------------------------- decays
def decays_case(out: Path, quick: bool) -> CaseResult:
    from physics.config import load
    from physics.config.hull import ShipConfig
    from physics.config.seakeeping import SeakeepingConfig
    from physics.seakeeping.validation import decay_comparison, plot_decay_comparison

    name = "wigley" if quick else "ropax"
    ship = load(ShipConfig, f"ships/{name}.yaml")
    sk = load(SeakeepingConfig, f"seakeeping/{name}.yaml")
    ds = decay_comparison(ship, sk)
    plot_decay_comparison(ds, out / "decays.png")
    a = ds.attrs
    checks = []
    for dof in ("heave", "pitch"):
        checks.append(_rel(f"{name} {dof} decay period", a[f"{dof}_period_td_s"],
                           a[f"{dof}_period_exact_s"], 0.01, "s",
                           "exact: inverse Fourier transform of the Cummins equation with the "
                           "database's A(w), B(w)"))
        checks.append(Check(f"{name} {dof} damping ratio", a[f"{dof}_zeta_td"],
                            a[f"{dof}_zeta_exact"], "0.01", "-",
                            bool(abs(a[f"{dof}_zeta_td"] - a[f"{dof}_zeta_exact"]) <= 0.01)))
    return CaseResult("decays", "Decays against the exact linear solution", checks,
                      ["decays.png"], [])


# -------------------------------------------------------------------------- parametric roll
def parametric_roll_case(out: Path, quick: bool) -> CaseResult:
    from physics.seakeeping.mathieu import mathieu_sweep, plot_mathieu_sweep

    ratios = (1.8, 2.0, 2.2) if quick else (1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3)
    ds = mathieu_sweep(ratios, amplitude=0.8, duration=200.0 if quick else 300.0,
                       mesh_scale=0.5 if quick else 1.0)
    plot_mathieu_sweep(ds, out / "parametric_roll.png")
    from physics.seakeeping.mathieu import band_edges, mathieu_curve

    checks = []
    margin = float(ds.attrs["edge_margin"])
    x = ds["ratio_wave"].values
    fine = np.linspace(x.min(), x.max(), 2001)
    pred_edges = band_edges(fine, mathieu_curve(ds, fine))
    meas_edges = band_edges(x, ds["sigma_model"].values)
    # the model's edges are interpolated between the sweep's points: coarser in --quick
    edge_tol = 0.08 if quick else 0.05
    for name, pred, meas in zip(("lower", "upper"), pred_edges, meas_edges, strict=True):
        checks.append(Check(f"{name} edge of the unstable band, omega_e / w0", meas, pred,
                            f"{edge_tol:g}", "-",
                            bool(math.isfinite(meas) and abs(meas - pred) <= edge_tol),
                            "the model's: the zero crossing of its growth rates between the "
                            "sweep's points"))
    for i, r in enumerate(x):
        pred, meas = float(ds["sigma_mathieu"][i]), float(ds["sigma_model"][i])
        label = f"roll growth rate at omega_e / w0 = {r:.3f}"
        if min(abs(r - e) for e in pred_edges if math.isfinite(e)) < margin:
            checks.append(Check(label, meas, pred, "not judged", "1/s", None,
                                f"within {margin} of a band edge of Mathieu's equation"))
            continue
        same_sign = math.isfinite(meas) and (pred > 0) == (meas > 0)
        close = math.isfinite(meas) and (pred < 0 or abs(meas - pred) <= 0.005 + 0.3 * abs(pred))
        checks.append(Check(label, meas, pred, "sign; 0.005 1/s + 30 % where unstable", "1/s",
                            bool(same_sign and close)))
    notes = [
        "Regular head waves of length Lpp and height 1.6 m on the reference ro-pax; the speed "
        "sets the encounter frequency omega_e. Mathieu's equation phi'' + 2 zeta w0 phi' + "
        "w0^2 (1 + h cos(omega_e t)) phi = 0 gives the growth rate sigma = w0 sqrt((h/4)^2 - "
        "(omega_e/(2 w0) - 1)^2) - zeta w0 of the first instability region, with the model's "
        "own roll period and damping ratio (a calm-water decay at that speed, w0 scaled to the "
        "mean GM on the wave) and its own GM variation h (the righting moment at the heave and "
        "pitch the model goes through on the wave, sampled over two encounter periods). The "
        "reference of each row is Mathieu's rate, the value the model's; w0 is the roll "
        "frequency on the wave.",
        f"The quasi-static GM variation (the hull balanced on a frozen wave) is h = "
        f"{ds.attrs['h_quasi_static']:.3f}, the dynamic one {float(ds['h'].mean()):.3f}: the "
        "heave and pitch response near its resonance deepens the swing, so the band of the "
        "quasi-static estimate is narrower than the model's.",
    ]
    return CaseResult("parametric_roll", "Parametric roll against Mathieu's equation", checks,
                      ["parametric_roll.png"], notes)


# ---------------------------------------------------------------------------------- propeller
def propeller_case(out: Path, quick: bool) -> CaseResult:
    from physics.propeller import openwater_kernels as ok
    from physics.propeller.openwater import extended_blocks, wageningen_kt_kq

    kt, kq = wageningen_kt_kq(np.array([0.0]), 1.0, 0.70, 4)
    et, _ = extended_blocks(1.0, 0.70, 4)
    src = "Oosterveld & van Oossanen (1975) polynomials, B4-70, P/D 1.0, Re 2e6"
    checks = [
        Check("KT(J=0)", float(kt[0]), 0.45474, "5e-6", "-", bool(abs(kt[0] - 0.45474) < 5e-6),
              src),
        Check("10 KQ(J=0)", 10 * float(kq[0]), 0.67538, "5e-6", "-",
              bool(abs(10 * kq[0] - 0.67538) < 5e-6), src),
        Check("J at KT = 0", float(et[ok.E_J0]), 1.0618, "5e-5", "-",
              bool(abs(et[ok.E_J0] - 1.0618) < 5e-5), src),
    ]
    notes = ["The reference values are the same published fit evaluated independently, not "
             "open-water measurements (none were available to this project)."]
    return CaseResult("propeller", "Propeller open-water table", checks, [], notes)


# -------------------------------------------------------------------------------------- engine
def engine_case(out: Path, quick: bool) -> CaseResult:
    from physics.engine.figures import steady_figure
    from physics.engine.model import Engine
    from physics.engine.reference import CLASS_RANGES
    from physics.engine.scenarios import mean_value_error_steady
    from physics.engine.testbed import dynamometer_run, propeller_law

    cycle = Engine.from_file(model="cycle")
    loads = (0.25, 0.5, 1.0) if quick else (0.25, 0.5, 0.75, 0.85, 1.0)
    mv = Engine.from_file(model="mean_value")
    # the cycle model's steady points, and the mean-value model at the same speed and fuel
    points, rows = mean_value_error_steady(cycle, mv, loads=loads, t_end=30.0)
    checks = []
    keys = (("sfoc_g_kwh", "sfoc", 0.0, 1.0, "g/kWh"), ("charge_air_bar_abs", "p_im", 0.0,
                                                         1e-5, "bar"),
            ("exhaust_after_turbine_c", "t_turb_out", -273.15, 1.0, "degC"),
            ("air_fuel_ratio", "afr", 0.0, 1.0, "-"))
    for p in points:
        for quantity, key, offset, scale, unit in keys:
            lo, hi = CLASS_RANGES[quantity][p.load]
            checks.append(_within(f"{quantity} at {p.load:.0%} load",
                                  p.outputs[key] * scale + offset, lo, hi, unit,
                                  "class range of the makers' project guides"))
    omega, torque = propeller_law(cycle, 0.49)
    boost = [dynamometer_run(cycle, omega, torque, state=cycle.initial_state(s), t_end=60.0)[2]
             ["p_im"] for s in (0.1, 0.3, 0.6, 1.0)]
    spread = (max(boost) - min(boost)) / np.mean(boost)
    checks.append(Check("boost spread over four starts at 49 % load", spread, 0.0, "0.5 %",
                        "-", bool(spread <= 0.005), "one steady state from any start"))
    for key, label in (("torque", "brake torque"), ("sfoc", "SFOC"), ("p_im", "boost")):
        worst = max(abs(r[key]) for r in rows)
        checks.append(Check(f"mean-value against cycle model: {label}, largest error", worst,
                            0.0, "3 %", "-", bool(worst <= 0.03),
                            "same speed and fuel per cycle as the cycle model's points"))
    steady_figure(points, out / "engine_steady.png")
    return CaseResult("engine", "Engine steady states", checks, ["engine_steady.png"], [])


# ------------------------------------------------------------------------------------ governor
def governor_case(out: Path, quick: bool) -> CaseResult:
    from physics.engine.model import Engine
    from physics.engine.scenarios import governor_params_of, ramp_test

    eng = Engine.from_file(model="mean_value" if quick else "cycle")
    _, m = ramp_test(eng, governor_params_of(eng))
    rate = eng.cfg.governor.setpoint_rate_rpm_per_s
    ramp_s = (m.final_rpm - m.start_rpm) / rate
    checks = [
        _within("ramp test settling time (+1/3 rpm)", m.settling_time_s, 120.0, 240.0, "s",
                "the seed: 2 to 4 minutes"),
        Check("ramp test overshoot", m.overshoot_pct, 2.0, "< 2 %", "%",
              bool(m.overshoot_pct < 2.0)),
    ]
    notes = [f"The seed's statement cannot fail here: the setpoint rate limiter "
             f"({rate:g} rpm/s) takes the setpoint from {m.start_rpm:.0f} to "
             f"{m.final_rpm:.0f} rpm in {ramp_s:.0f} s, inside the 2-4 min by construction; "
             "the check shows the governor follows the ramp without overshoot."]
    return CaseResult("governor", "Governor: the seed's ramp test", checks, [], notes)


# ------------------------------------------------------------------------------------ findings
def findings_case(out: Path, quick: bool) -> CaseResult:
    from physics.config import load
    from physics.config.scenario import ScenarioConfig
    from physics.plant.simulator import Simulator

    duration, t0 = (700.0, 200.0) if quick else (1400.0, 200.0)
    runs = {}
    for name in ("still_water_24kn", "head_hs3.25", "head_hs6.5"):
        sc = load(ScenarioConfig, f"scenarios/{name}.yaml")
        sc = dataclasses.replace(sc, fidelity=dataclasses.replace(sc.fidelity,
                                                                  engine_model="mean_value"))
        ds = Simulator(sc).run(duration)
        runs[name] = ds.where(ds["time"] > t0, drop=True)

    def port(name, var):
        return runs[name][var].sel(side="port").values

    drop = float(runs["still_water_24kn"]["speed"].mean() - runs["head_hs6.5"]["speed"].mean())
    hr = port("head_hs6.5", "h_over_r")
    q, n = port("head_hs6.5", "propeller_torque"), port("head_hs6.5", "propeller_rpm")
    low = hr < np.quantile(hr, 0.05)
    sfoc = {k: float(np.mean(port(k, "sfoc"))) for k in ("head_hs3.25", "head_hs6.5")}
    checks = [
        _within("speed loss in Hs 6.5 m head seas at the 24 kn setting", drop, 1.0, 3.5, "kn",
                "the seed: about 2 kn"),
        _within("least h/R in Hs 6.5 m (propeller emergence)", float(hr.min()), -1.0, 0.5, "-",
                "the seed: the propeller emerges in heavy seas"),
        _within("least h/R in Hs 3.25 m (no emergence)", float(port("head_hs3.25",
                                                                    "h_over_r").min()),
                0.7, 10.0, "-", "the seed: not in moderate seas"),
        Check("torque at the 5 % most emerged instants / mean", float(q[low].mean() / q.mean()),
              "< 1", "-", "-", bool(q[low].mean() < q.mean()),
              "the seed: the torque drops at emergence"),
        Check("rpm at the 5 % most emerged instants / mean", float(n[low].mean() / n.mean()),
              "> 1", "-", "-", bool(n[low].mean() > n.mean()),
              "the seed: the revolutions rise at emergence"),
    ]
    checks.append(Check("mean SFOC Hs 6.5 m / Hs 3.25 m", sfoc["head_hs6.5"] /
                        sfoc["head_hs3.25"], "> 1", "-", "-",
                        bool(sfoc["head_hs6.5"] > sfoc["head_hs3.25"]),
                        "the seed: higher specific consumption in heavy seas"))
    notes = [f"Coupled plant (mean-value engine), {duration:.0f} s per run, statistics after "
             f"{t0:.0f} s; one realisation of Hs 6.5 m and the same scaled to Hs 3.25 m."]
    return CaseResult("findings", "The seed's findings on the coupled plant", checks, [], notes)


CASES: dict[str, Callable[[Path, bool], CaseResult]] = {
    "waves": waves_case, "hydrostatics": hydrostatics_case, "raos": raos_case,
    "decays": decays_case, "parametric_roll": parametric_roll_case,
    "propeller": propeller_case, "engine": engine_case, "governor": governor_case,
    "findings": findings_case,
}
"""The validation cases, in the report's order."""


def run_validation(out: str | Path, *, quick: bool = False, cases=None,
                   progress: bool = True) -> list[CaseResult]:
    """Run the cases (``cases``: names of :data:`CASES`, default all) writing into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    names = list(CASES) if cases is None else list(cases)
    unknown = [n for n in names if n not in CASES]
    if unknown:
        raise ValueError(f"unknown validation cases {unknown}; cases: {', '.join(CASES)}")
    from tqdm.auto import tqdm

    results = []
    bar = tqdm(names, desc="validation", unit="case", disable=not progress)
    for name in bar:
        bar.set_postfix_str(name)
        t0 = time.perf_counter()
        r = CASES[name](out, quick)
        r.seconds = time.perf_counter() - t0
        results.append(r)
    return results


def _fmt(v) -> str:
    if isinstance(v, str):
        return v
    a = abs(v)
    return f"{v:.5g}" if a == 0 or 1e-3 <= a < 1e6 else f"{v:.3e}"


def write_report(results: list[CaseResult], out: str | Path, *, quick: bool = False,
                 command: str = "shipsim validate") -> Path:
    """Write ``validation_report.md`` into ``out``: summary, checks, figures, notes."""
    from physics.atomic import atomic_write_text

    out = Path(out)
    n_checks = sum(len(r.checks) for r in results)
    n_fail = sum(c.passed is False for r in results for c in r.checks)
    lines = ["# Validation report", "",
             f"Made by `{command}`{' (quick: fewer points, shorter records)' if quick else ''}. "
             f"{n_checks} checks, {n_fail} failed.", "",
             "| case | checks | failed | run time |", "|---|---|---|---|"]
    for r in results:
        fails = sum(c.passed is False for c in r.checks)
        lines.append(f"| [{r.title}](#{r.name}) | {len(r.checks)} | {fails} | "
                     f"{r.seconds:.0f} s |")
    for r in results:
        lines += ["", f'<a id="{r.name}"></a>', "", f"## {r.title}", "",
                  "| quantity | value | reference | tolerance | unit | verdict | note |",
                  "|---|---|---|---|---|---|---|"]
        for c in r.checks:
            verdict = {True: "pass", False: "**FAIL**", None: "-"}[c.passed]
            lines.append(f"| {c.quantity} | {_fmt(c.value)} | {_fmt(c.reference)} | "
                         f"{c.tolerance} | {c.unit} | {verdict} | {c.note} |")
        for note in r.notes:
            lines += ["", note]
        for fig in r.figures:
            lines += ["", f"![{r.title}]({fig})"]
    path = out / "validation_report.md"
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path
