"""6-DoF model on a box barge without radiation: closed-form checks of the equations of motion.

With zero added mass and no wave radiation, a wall-sided box has closed-form natural periods:
heave T = 2 pi sqrt(m / (rho g A_wp)) = 2 pi sqrt(T_draft / g), roll
T = 2 pi k_xx / sqrt(g GM). The still-water equilibrium must be kept to round-off.
"""

import math

import numpy as np
import pytest

from physics.config import SeaStateConfig, from_mapping, load
from physics.config.seakeeping import SeakeepingConfig
from physics.constants import KNOT, RHO_SEAWATER, G
from physics.hull.shapes import box_barge
from physics.seakeeping import layout as L
from physics.seakeeping.model import HydroCoefficients, build_model
from physics.seakeeping.rigid_body_kernels import coriolis_centripetal, euler_rates
from physics.seakeeping.simulation import ShipMotions
from physics.waves import realise

RHO = RHO_SEAWATER
LEN, BEAM, DEPTH, DRAFT, KG = 100.0, 20.0, 12.0, 6.0, 4.0
KXX, KYY, KZZ = 7.0, 25.0, 25.0
MASS = RHO * LEN * BEAM * DRAFT
GM = DRAFT / 2 + BEAM**2 / (12 * DRAFT) - KG


def rot_np(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def test_euler_rates_match_rotation_kinematics():
    """R(Theta + dTheta) = R(Theta) exp([omega]x dt) to first order in dt."""
    ang = np.array([0.3, -0.2, 1.1])
    om = np.array([0.05, -0.02, 0.07])
    rates = np.zeros(3)
    euler_rates(ang[0], ang[1], om[0], om[1], om[2], rates)
    dt = 1e-6
    r0, r1 = rot_np(*ang), rot_np(*(ang + rates * dt))
    skew = (r0.T @ (r1 - r0)) / dt
    np.testing.assert_allclose([skew[2, 1], skew[0, 2], skew[1, 0]], om, rtol=1e-4, atol=1e-9)


def test_coriolis_centripetal_against_cross_products():
    rng = np.random.default_rng(0)
    inertia = np.diag([3.0, 5.0, 7.0]) + 0.3
    nu = rng.normal(size=6)
    out = np.zeros(6)
    coriolis_centripetal(2.5, inertia, nu, out)
    v, w = nu[:3], nu[3:]
    np.testing.assert_allclose(out[:3], 2.5 * np.cross(w, v), rtol=1e-13)
    np.testing.assert_allclose(out[3:], np.cross(w, inertia @ w), rtol=1e-13)


def make_box(*, zeta=0.0, b2=0.0, speed_table=None, dt=0.1, method="rk4", panels=(20, 6, 6)):
    mesh = box_barge(LEN, BEAM, DEPTH, nx=panels[0], ny=panels[1], nz=panels[2])
    cg = np.array([0.0, 0.0, KG])
    inertia = np.diag([MASS * KXX**2, MASS * KYY**2, MASS * KZZ**2])
    hydro = HydroCoefficients(
        added_mass_inf=np.zeros((6, 6)), retardation=np.zeros((6, 6, 2)), retardation_dt=dt,
        omega=np.array([0.1, 3.0]), headings=np.array([0.0, math.pi]),
        diffraction=np.zeros((2, 2, 6), complex), added_mass_roll=0.0)
    base = load(SeakeepingConfig, "seakeeping/ropax.yaml")
    cfg = from_mapping(SeakeepingConfig, {
        "resistance": speed_table or {"speeds_kn": [0, 10, 20], "resistance_kn": [0, 50, 200]},
        "integrator": {"dt": dt, "method": method},
        "roll_damping": {"linear_ratio": zeta, "quadratic": b2},
        "autopilot": {k: getattr(base.autopilot, k) for k in ("natural_frequency",
                                                              "damping_ratio")},
    })
    c44 = RHO * G * LEN * BEAM * DRAFT * GM
    model = build_model(verts_body=mesh.body_vertices(cg), faces=mesh.faces, mass=MASS,
                        inertia=inertia, c44=c44, hydro=hydro, cfg=cfg, lpp=LEN, beam=BEAM,
                        draft=DRAFT, cb=1.0, u_ref=0.0, prop_position=(-45.0, 5.0, 0.0), rho=RHO)
    ship = ShipMotions(model, hydro, [0.0, 0.0, KG - DRAFT, 0.0, 0.0, 0.0])
    calm = realise(from_mapping(SeaStateConfig, {
        "hs": 0.0, "tz": 8.0, "discretisation": {"n_components": 2,
                                                 "method": "wavenumber_grid"}}),
        np.random.default_rng(1))
    return ship, calm


def periods(t, x):
    up = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    # linear interpolation of the crossing times
    tc = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    return np.diff(tc)


def test_still_water_rest_is_kept():
    ship, calm = make_box()
    ship.reset(calm, speed=0.0)
    ds = ship.run(200.0, 0.0)
    assert np.max(np.abs(ds["z"] - (KG - DRAFT))) < 1e-9
    assert np.max(np.abs(ds["roll"])) < 1e-12
    assert np.max(np.abs(ds["pitch"])) < 1e-12


@pytest.mark.parametrize("method", ["rk4", "heun"])
def test_heave_and_roll_periods_closed_form(method):
    ship, calm = make_box(method=method, dt=0.05)
    ship.reset(calm, speed=0.0, offset=[0, 0, 0.1, 0, 0, 0])
    ds = ship.run(60.0, 0.0)
    t_heave = periods(ds["time"].values, ds["z"].values - (KG - DRAFT)).mean()
    assert t_heave == pytest.approx(2 * math.pi * math.sqrt(DRAFT / G), rel=2e-3)
    ship.reset(calm, speed=0.0, offset=[0, 0, 0, math.radians(1.0), 0, 0])
    ds = ship.run(60.0, 0.0)
    t_roll = periods(ds["time"].values, ds["roll"].values).mean()
    # small-angle period; the wall-sided GZ adds (1 + tan^2/2) BM: 1e-4 at 1 deg
    assert t_roll == pytest.approx(2 * math.pi * KXX / math.sqrt(G * GM), rel=2e-3)


def test_linear_roll_damping_gives_its_log_decrement():
    zeta = 0.05
    ship, calm = make_box(zeta=zeta, dt=0.05)
    ship.reset(calm, speed=0.0, offset=[0, 0, 0, math.radians(2.0), 0, 0])
    ds = ship.run(40.0, 0.0)
    r = ds["roll"].values
    peaks = [i for i in range(1, len(r) - 1)
             if r[i] > r[i - 1] and r[i] >= r[i + 1] and r[i] > 0]
    dec = np.log(r[peaks[0]] / r[peaks[1]])
    assert dec == pytest.approx(2 * math.pi * zeta / math.sqrt(1 - zeta**2), rel=0.02)


def test_thrust_drives_the_box_to_the_speed_where_it_equals_resistance():
    table = {"speeds_kn": [0, 10, 20], "resistance_kn": [0, 100, 400]}
    ship, calm = make_box(speed_table=table, dt=0.25, panels=(4, 2, 2))
    ship.reset(calm, speed=5.0)
    # 100 kN: R = T at 10 kn = 5.144 m/s; time constant m / (dR/du) = 634 s, so after 4000 s
    # the start's deficit of 0.14 m/s has decayed to 3e-4 m/s (6e-5 relative)
    ds = ship.run(4000.0, 100e3)
    assert ds["u"].values[-1] == pytest.approx(10 * KNOT, rel=1e-3)
    assert abs(ds["yaw"].values[-1]) < 1e-9


def test_capsize_stops_the_run_with_a_reason():
    ship, calm = make_box()
    # a heel beyond the capsize limit (45 deg) at once
    ship.reset(calm, speed=0.0, offset=[0, 0, 0, math.radians(46.0), 0, 0])
    ds = ship.run(10.0, 0.0)
    assert ds.attrs["stop_reason"] == L.STATUS_NAMES[L.STATUS_CAPSIZE]
