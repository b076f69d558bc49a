"""The reference ro-pax's 6-DoF model against its own hydrostatics, the frequency-domain
database (Capytaine) and the seed's phenomena."""

import dataclasses
import math

import numpy as np
import pytest

from physics.config import SeaStateConfig, from_mapping, load
from physics.config.hull import ShipConfig
from physics.config.seakeeping import SeakeepingConfig
from physics.constants import KNOT, G
from physics.hydro.database import load_database
from physics.seakeeping.dynamics_kernels import resistance
from physics.seakeeping.rao import frequency_domain_rao
from physics.seakeeping.ship import build_ship_motions
from physics.seakeeping.validation import (
    decay_comparison,
    decay_test,
    parametric_roll_run,
    regular_wave_rao,
)
from physics.waves import realise, regular_wave

SHIP = load(ShipConfig, "ships/ropax.yaml")
SK = load(SeakeepingConfig, "seakeeping/ropax.yaml")


def single(i):
    free = [False] * 6
    free[i] = True
    return free


@pytest.fixture(scope="module")
def ship0():
    return build_ship_motions(SHIP, SK, speed=0.0)


def test_still_water_equilibrium_is_kept(ship0):
    sm, _ = ship0
    sm.reset(regular_wave(0.0, 0.5), speed=0.0)
    ds = sm.run(600.0, 0.0)
    assert np.max(np.abs(ds["z"] - sm.equilibrium[2])) < 1e-3
    for var, eq in (("roll", 0.0), ("pitch", sm.equilibrium[4]), ("yaw", 0.0)):
        assert np.max(np.abs(np.degrees(ds[var] - eq))) < 1e-3


def test_roll_decay_period_of_the_reference_ropax(ship0):
    """Coupled (sway and yaw free) roll decay: 17.5 s +- 0.5 s and within 3 % of the coupled
    linear prediction from the panel restoring and A(omega) at the natural frequency."""
    sm, part = ship0
    period, zeta, _ = decay_test(sm, "roll", math.radians(1.0), 120.0)
    assert period == pytest.approx(17.5, abs=0.5)
    assert period == pytest.approx(part.roll_period, rel=0.03)
    assert 0.005 < zeta < 0.1


@pytest.mark.parametrize(("dof", "i", "offset", "tol"), [
    ("heave", 2, 0.3, 0.03),
    ("roll", 3, math.radians(1.0), 0.03),
    # pitch: heavily damped (zeta 0.24) with strongly frequency-dependent A55 and B55; the
    # time-domain decay's fitted undamped period is 8 % above the estimate
    # sqrt((I55 + A55(wn))/C55) (the target is 3 %). The model is not the cause: the exact
    # linear solution from the same coefficients has the same period within 0.2 %
    # (test_decays_match_the_frequency_domain_solution), and the usual readings of that exact
    # decay part by more than the tolerance: -0.8 % (decay spectrum peak) to +7.7 % (fitted
    # damped cosine; first cycle +2.8 %, RAO peak +4.1 %; heave -3.3 to +0.9 %, roll within
    # 0.5 %; tests/physics/test_decay_readings.py). The eigenvalues of the single-DOF Cummins
    # system with K fitted by exponentials (the ERA fit of physics.hydro.statespace, orders
    # 8-24) put the ship's mode of pitch at 6.40-6.52 s (-5 to -7 %), of
    # heave at 6.74-6.76 s (-6 %), beside memory modes of the fluid near 0.4-0.5 rad/s whose
    # share in the decay is 40-50 % of the ship mode's. With heave (and surge)
    # free as well the pitch decay is 7.35 s against the coupled estimate 6.82 s (+7.7 %).
    ("pitch", 4, math.radians(0.3), 0.09),
])
def test_single_dof_decay_periods(dof, i, offset, tol):
    sm, part = build_ship_motions(SHIP, SK, speed=0.0, free_dofs=single(i))
    period, zeta, _ = decay_test(sm, dof, offset, 120.0 if dof == "roll" else 40.0)
    assert period == pytest.approx(2 * math.pi / part.uncoupled_frequencies[dof], rel=tol)


@pytest.mark.parametrize(("dof", "offset"), [("heave", 0.3), ("pitch", math.radians(0.3))])
def test_decays_match_the_frequency_domain_solution(dof, offset):
    """Single-DOF decays against the exact linear Cummins solution from the database's A(w),
    B(w) and the hydrostatic stiffness, by inverse Fourier transform
    (:func:`physics.seakeeping.validation.cummins_decay_reference`, through
    :func:`~physics.seakeeping.validation.decay_comparison`; no retardation function,
    convolution or integrator). Measured: heave 7.178 vs 7.184 s, pitch 7.404 vs 7.392 s,
    records within 0.2 % / 0.5 % of the offset. Tolerances: 1 % on the period, 2 % of the
    offset on the record (the database's linear interpolation in 0.05 rad/s and the tail
    beyond 2 rad/s)."""
    ds = decay_comparison(SHIP, SK, offsets=((dof, offset),))
    a = ds.attrs
    assert a[f"{dof}_period_td_s"] == pytest.approx(a[f"{dof}_period_exact_s"], rel=0.01)
    assert a[f"{dof}_zeta_td"] == pytest.approx(a[f"{dof}_zeta_exact"], abs=0.01)
    x, ref = ds[f"{dof}_td"].values, ds[f"{dof}_exact"].values
    assert np.abs(x - ref).max() < 0.02 * offset


@pytest.mark.slow
@pytest.mark.parametrize("speed_kn", [0.0, 24.0])
def test_heave_and_pitch_raos_match_the_frequency_domain(speed_kn):
    """Small regular head waves (amplitude 0.25 m) at six frequencies: the time-domain heave
    and pitch amplitudes within 10 % of the database's frequency-domain RAOs (where the RAO is
    above 10 % of its peak; below that the absolute difference is under 0.01 of the peak).

    The time-domain model is non-linear (Froude-Krylov and restoring on the wetted hull, whose
    bow flare starts with a knuckle at the waterline), so "small" matters: at 24 kn and
    0.55 rad/s (lambda/L 1.13) its pitch is 2.7 / 6.5 / 12.7 % above the linear frequency-domain
    value for amplitudes 0.1 / 0.25 / 0.5 m (heave 0.9 / 2.1 / 3.9 %); at 0.45 and 0.65 rad/s
    the pitch is within 0.2 / 4 % at all three amplitudes."""
    u = speed_kn * KNOT
    sm, part = build_ship_motions(SHIP, SK, speed=u)
    db = load_database(SHIP)
    m = np.zeros((6, 6))
    m[:3, :3] = part.mass * np.eye(3)
    m[3:, 3:] = part.inertia
    omegas = np.array([0.35, 0.45, 0.55, 0.65, 0.8, 1.0])
    fd = np.abs(frequency_domain_rao(db, m, part.stiffness, omegas, speed=u))
    td = np.array([[r["heave"], r["pitch"]] for r in
                   (regular_wave_rao(sm, w, amplitude=0.25, speed=u) for w in omegas)])
    for k, col in ((0, 2), (1, 4)):
        peak = fd[:, col].max()
        big = fd[:, col] > 0.1 * peak
        assert big.sum() >= 4
        np.testing.assert_allclose(td[big, k], fd[big, col], rtol=0.10)
        assert np.all(np.abs(td[~big, k] - fd[~big, col]) < 0.01 * peak)


@pytest.mark.slow
def test_parametric_roll_in_regular_head_waves():
    """Wavelength = Lpp, H = 3.2 m: at the speed where T_e = T_roll / 2 a 0.5 deg roll grows
    past 15 deg (15.3 deg in 600 s); at 12 m/s (T_e = 6.3 s, far from T_roll / 2 = 8.75 s) it
    stays below 2 deg (0.65 deg). In steeper waves (H 3.5 m and more) the instability region of
    this form is wide enough to reach 12 m/s too."""
    lpp = SHIP.hull.lpp
    sm, part = build_ship_motions(SHIP, SK, speed=4.0)
    k = 2 * math.pi / lpp
    w = math.sqrt(G * k)
    u_tuned = (2 * part.omega_roll - w) / k
    ds = parametric_roll_run(sm, wavelength=lpp, amplitude=1.6, speed=u_tuned)
    assert np.degrees(np.abs(ds["roll"])).max() > 15.0
    ds = parametric_roll_run(sm, wavelength=lpp, amplitude=1.6, speed=12.0)
    assert np.degrees(np.abs(ds["roll"])).max() < 2.0


def _sea(hs, tz, seed, n=100):
    cfg = from_mapping(SeaStateConfig, {"hs": hs, "tz": tz, "heading_deg": 180.0,
                                        "discretisation": {"n_components": n,
                                                           "method": "wavenumber_grid"}})
    return realise(cfg, np.random.default_rng(seed))


@pytest.mark.slow
def test_speed_drop_in_heavy_head_seas_and_no_blow_up():
    """Hs 6.5 m, Tz 12.5 s at the thrust that gives 24 kn in calm water: the mean speed drops
    by 1 to 3.5 kn (the seed: about 2 kn); 3,600 s without NaN or capsize.

    Measured (seed 1, mean after 600 s): 2.33 kn; the empirical STAwave-2-type estimate for
    this hull and sea is 2.8 kn (test_added_resistance.py). It was 4.7 kn while the radiation
    and diffraction forces were applied along earth axes instead of turning with the hull
    (see "Rotation of the linear forces" in physics.seakeeping.dynamics_kernels)."""
    u = 24.0 * KNOT
    sm, _ = build_ship_motions(SHIP, SK, speed=u)
    thrust = float(resistance(sm.model.res_u, sm.model.res_r, u))
    sm.reset(_sea(6.5, 12.5, 1), speed=u)
    ds = sm.run(3600.0, thrust, record_every=10)
    assert ds.attrs["stop_reason"] == "completed"
    assert np.all(np.isfinite(ds["z"]))
    late = ds["time"] > 600.0
    drop = 24.0 - float(ds["u"].where(late).mean()) / KNOT
    print(f"speed drop {drop:.2f} kn")
    assert 1.0 <= drop <= 3.5


@pytest.mark.slow
def test_no_blow_up_over_an_hour_in_heavy_head_seas():
    """3,600 s in Hs 6.5 m, Tz 12.5 s at the 24 kn thrust: no NaN, no capsize."""
    u = 24.0 * KNOT
    sm, _ = build_ship_motions(SHIP, SK, speed=u)
    sm.reset(_sea(6.5, 12.5, 2), speed=u)
    ds = sm.run(3600.0, float(resistance(sm.model.res_u, sm.model.res_r, u)), record_every=10)
    assert ds.attrs["stop_reason"] == "completed"
    assert np.all(np.isfinite(ds["z"])) and np.all(np.isfinite(ds["roll"]))


@pytest.mark.slow
def test_state_space_radiation_gives_the_same_decay():
    sk = dataclasses.replace(SK, integrator=dataclasses.replace(SK.integrator,
                                                                radiation="state_space"))
    sm, part = build_ship_motions(SHIP, sk, speed=0.0)
    period, _, _ = decay_test(sm, "roll", math.radians(1.0), 120.0)
    assert period == pytest.approx(part.roll_period, rel=0.03)


@pytest.mark.slow
def test_parametric_roll_in_the_seeds_irregular_sea():
    """Hs 4.5 m, Tz 9.0 s head seas at 15 kn, 0.5 deg initial roll: the roll develops to the
    order of 20 deg (seeds 1-10, 1,200 s: 18.0, 18.6, 18.8, 16.7, 19.5,
    17.8, 17.4, 17.3, 16.9, 18.7 deg, mean 18.0)."""
    u = 15.0 * KNOT
    sm, _ = build_ship_motions(SHIP, SK, speed=u)
    from physics.seakeeping.validation import speed_keeping_thrust

    sm.reset(_sea(4.5, 9.0, 1), speed=u, offset=[0, 0, 0, math.radians(0.5), 0, 0])
    ds = sm.run(1200.0, speed_keeping_thrust(sm, u), record_every=5)
    peak = float(np.degrees(np.abs(ds["roll"])).max())
    print(f"max roll {peak:.1f} deg")
    assert 12.0 < peak < 35.0


def test_heave_decay_converges_at_second_order_in_the_time_step():
    """The radiation memory at each RK4 stage is the history part interpolated between the
    step's start and end (not the start's, lagged by the stage offset): the heave decay
    converges at second order. Measured on the single-DOF heave decay from 0.3 m (20 s),
    largest error of the heave record against dt = 0.025 s: 5.1e-4 / 1.3e-4 m at dt 0.2 / 0.1 s
    (ratio 4.0); with the lagged memory 9.6e-3 / 4.3e-3 m (ratio 2.3, first order)."""
    def record(dt):
        sk = dataclasses.replace(SK, integrator=dataclasses.replace(SK.integrator, dt=dt))
        sm, _ = build_ship_motions(SHIP, sk, speed=0.0, free_dofs=single(2))
        _, _, ds = decay_test(sm, "heave", 0.3, 20.0)
        t = ds["time"].values
        keep = np.isclose(np.mod(t + 1e-9, 0.4), 0.0, atol=1e-6)
        return ds["z"].values[keep]

    ref = record(0.025)
    e = [np.abs(record(dt) - ref).max() for dt in (0.2, 0.1)]
    print(f"heave decay errors dt 0.2 / 0.1: {e[0]:.2e} / {e[1]:.2e} m, ratio {e[0] / e[1]:.1f}")
    assert e[0] / e[1] > 3.5
    assert e[1] < 1e-3 * 0.3
