"""Inputs of the seakeeping model: what it refuses and which settings reach it.

- a finite water depth (the model is deep-water only) is refused where the sea enters it;
- the resistance table and the rudder position are checked on load, with the field, its value,
  its unit and the allowed range in the message; gravity is no config key (one constant g);
- the hydro settings ``retardation_t_max`` and ``truncation_tol`` reach the retardation
  functions the model uses;
- the frequency-domain RAO of a ship overtaking waves (omega_e < 0) is the complex conjugate
  response, H(omega_e) = conj(H(|omega_e|)).
"""

import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest

from physics.config import ConfigError, SeaStateConfig, from_mapping, load
from physics.config.base import to_mapping
from physics.config.hull import ShipConfig
from physics.config.propulsion import PropulsionConfig
from physics.config.seakeeping import AutopilotConfig, ResistanceConfig, SeakeepingConfig
from physics.constants import G
from physics.hydro.database import load_database
from physics.hydro.timedomain import radiation_model
from physics.seakeeping import layout as L
from physics.seakeeping.model import HydroCoefficients, build_sea
from physics.seakeeping.rao import frequency_domain_rao
from physics.seakeeping.ship import build_ship_motions
from physics.waves import dispersion_wavenumber, realise


def _dummy_hydro():
    return HydroCoefficients(np.zeros((6, 6)), np.zeros((6, 6, 2)), 0.1, np.array([0.1, 3.0]),
                             np.array([0.0, math.pi]), np.zeros((2, 2, 6), complex), 0.0)


def _grid_sea(**extra):
    cfg = from_mapping(SeaStateConfig, {
        "hs": 4.5, "tz": 12.0, "discretisation": {"n_components": 50,
                                                  "method": "wavenumber_grid"}} | extra)
    return realise(cfg, np.random.default_rng(1))


# --- finite depth ---------------------------------------------------------------------------

def test_finite_depth_is_refused_by_the_seakeeping_model():
    comps = _grid_sea(depth=15.0)
    assert comps.depth == 15.0
    with pytest.raises(ValueError, match=r"sea_state\.depth = 15\.0 m.*deep-water only.*null"):
        build_sea(comps, _dummy_hydro())


def test_deep_water_sea_is_accepted():
    sea = build_sea(_grid_sea(), _dummy_hydro())
    assert sea.amp.shape == (50,)
    assert math.isinf(_grid_sea(depth=None).depth)


# --- resistance table -----------------------------------------------------------------------

@pytest.mark.parametrize("table, match", [
    ({"speeds_kn": [4, 8, 12], "resistance_kn": [24.0, 10.0, 197.5]},
     r"speeds_kn\[0\] = 4\.0 kn; allowed: 0 kn"),
    ({"speeds_kn": [0, 8, 12], "resistance_kn": [5.0, 88.7, 197.5]},
     r"resistance_kn\[0\] = 5\.0 kN; allowed: 0 kN"),
    ({"speeds_kn": [0, 8, 8], "resistance_kn": [0.0, 88.7, 197.5]},
     r"speeds_kn\[2\] = 8\.0 kn; allowed: > speeds_kn\[1\] = 8\.0 kn"),
    ({"speeds_kn": [0, 12, 8], "resistance_kn": [0.0, 88.7, 197.5]},
     r"speeds_kn\[2\] = 8\.0 kn; allowed: > speeds_kn\[1\] = 12\.0 kn"),
    ({"speeds_kn": [0, 8, 12], "resistance_kn": [0.0, 88.7, 80.0]},
     r"resistance_kn\[2\] = 80\.0 kN; allowed: >= resistance_kn\[1\] = 88\.7 kN"),
    ({"speeds_kn": [0, 8], "resistance_kn": [0.0, 88.7, 90.0]}, r"same length"),
])
def test_bad_resistance_table_is_refused(table, match):
    with pytest.raises(ConfigError, match=r"'resistance': .*" + match):
        from_mapping(SeakeepingConfig, {"resistance": table})


def test_valid_resistance_tables_are_accepted():
    # a flat stretch (equal resistance) is allowed; the committed table loads unchanged
    c = from_mapping(ResistanceConfig, {"speeds_kn": [0, 4, 8], "resistance_kn": [0, 0, 10]})
    assert c.resistance_kn == (0.0, 0.0, 10.0)
    sk = load(SeakeepingConfig, "seakeeping/ropax.yaml")
    assert sk.resistance.speeds_kn[0] == 0.0 and sk.resistance.resistance_kn[-1] == 2388.0


# --- rudder position ------------------------------------------------------------------------

@pytest.mark.parametrize("x", [0.0, 5.0, -301.0])
def test_rudder_must_be_aft_of_the_cg(x):
    with pytest.raises(ConfigError, match=r"'autopilot\.rudder_x'.*\[m\].*-300 <= value < 0"):
        from_mapping(SeakeepingConfig, {
            "resistance": {"speeds_kn": [0, 10], "resistance_kn": [0, 50]},
            "autopilot": {"rudder_x": x}})


def test_rudder_just_aft_of_the_cg_is_accepted():
    assert from_mapping(AutopilotConfig, {"rudder_x": -0.5}).rudder_x == -0.5


# --- gravity --------------------------------------------------------------------------------

@pytest.mark.parametrize(("cls", "path", "section"), [
    (ShipConfig, "ships/ropax.yaml", None),
    (PropulsionConfig, "propulsion/ropax_twin_screw.yaml", "propeller"),
])
def test_gravity_is_not_a_config_key(cls, path, section):
    """One g for the waves and the ship (physics.constants.G): a config may not set its own."""
    data = to_mapping(load(cls, path))
    (data if section is None else data[section])["gravity"] = 9.81
    key = "gravity" if section is None else f"{section}.gravity"
    with pytest.raises(ConfigError, match=rf"'{key}': unknown key 'gravity'"):
        from_mapping(cls, data)


def test_the_waves_and_the_ship_share_one_gravity():
    ship = load(ShipConfig, "ships/ropax.yaml")
    sk = load(SeakeepingConfig, "seakeeping/ropax.yaml")
    db = load_database(ship)
    # the shipped database was solved with this g, and the model's hydrostatics use it
    assert db.attrs["g"] == G == 9.81
    sm, _ = build_ship_motions(ship, sk, speed=7.0, db=db)
    assert sm.model.params[L.P_G] == G
    # the waves' dispersion relation uses the same g
    assert dispersion_wavenumber(np.array([0.7]), None)[0] == 0.7**2 / G


# --- hydro time-domain settings -------------------------------------------------------------

def test_truncation_settings_reach_the_model():
    ship = load(ShipConfig, "ships/ropax.yaml")
    sk = load(SeakeepingConfig, "seakeeping/ropax.yaml")
    db = load_database(ship)
    dt = sk.integrator.dt
    sm, _ = build_ship_motions(ship, sk, speed=7.0, db=db)
    h = ship.hydro
    ref = radiation_model(db, dt=dt, t_max=h.retardation_t_max, tol=h.truncation_tol)
    np.testing.assert_array_equal(sm.model.ret_kernel, ref.kernel.T)
    # a looser tolerance truncates earlier, a shorter t_max caps the table: both reach the model
    loose = dataclasses.replace(ship, hydro=dataclasses.replace(h, truncation_tol=0.05))
    short = dataclasses.replace(ship, hydro=dataclasses.replace(h, retardation_t_max=8.0))
    n_lag = sm.model.ret_kernel.shape[0]
    n_loose = build_ship_motions(loose, sk, speed=7.0, db=db)[0].model.ret_kernel.shape[0]
    n_short = build_ship_motions(short, sk, speed=7.0, db=db)[0].model.ret_kernel.shape[0]
    assert n_loose < n_lag
    assert n_short == round(8.0 / dt) + 1 < n_lag


# --- RAO in following seas ------------------------------------------------------------------

def _uncoupled_db():
    w = np.linspace(0.1, 2.0, 20)
    a = np.zeros((len(w), 6, 6))
    b = np.zeros((len(w), 6, 6))
    for i in range(6):
        a[:, i, i] = 1.0e6 * (1.0 + 0.2 * i) * (1.0 + 0.1 * w)
        b[:, i, i] = 2.0e5 * (1.0 + i) * w * np.exp(-w)
    heads = np.array([0.0, math.pi])
    exc = np.ones((len(w), 2, 6)) * 1.0e5  # real excitation: the response phase is -arg(H)
    v = SimpleNamespace
    return v(omega=v(values=w), heading=v(values=heads), added_mass=v(values=a),
             radiation_damping=v(values=b), excitation_re=v(values=exc),
             excitation_im=v(values=np.zeros_like(exc)))


def test_rao_phase_flips_when_the_ship_overtakes_the_waves():
    """Following seas (heading 0) at the same wave frequency, encounter +0.3 and -0.3 rad/s:
    the same |omega_e|, so for uncoupled DOFs and a real excitation the magnitudes agree and
    the phases are opposite (H(-w) = conj(H(w)))."""
    db = _uncoupled_db()
    mass = np.diag([2.0e7] * 3 + [5.0e8, 9.0e9, 9.0e9])
    omega = 0.8
    k = omega**2 / G
    we = 0.3
    # every DOF in resonance at |omega_e| (restoring = inertia term): damping-controlled, the
    # response lags the excitation by 90 deg at omega_e > 0 and leads it at omega_e < 0
    a_we = np.array([np.interp(we, db.omega.values, db.added_mass.values[:, i, i])
                     for i in range(6)])
    stiff = np.diag(we**2 * (np.diag(mass) + a_we))
    u_pos, u_neg = (omega - we) / k, (omega + we) / k
    pos = frequency_domain_rao(db, mass, stiff, [omega], heading=0.0, speed=u_pos)[0]
    neg = frequency_domain_rao(db, mass, stiff, [omega], heading=0.0, speed=u_neg)[0]
    np.testing.assert_allclose(np.abs(neg), np.abs(pos), rtol=1e-12)
    np.testing.assert_allclose(np.angle(neg), -np.angle(pos), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(np.angle(pos), -math.pi / 2, atol=1e-9)
    np.testing.assert_allclose(np.angle(neg), math.pi / 2, atol=1e-9)
    # closed form at omega_e = +0.3 (unchanged by the fix)
    a = np.interp(we, db.omega.values, db.added_mass.values[:, 2, 2])
    b = np.interp(we, db.omega.values, db.radiation_damping.values[:, 2, 2])
    x3 = 1.0e5 / (-we**2 * (mass[2, 2] + a) + 1j * we * b + stiff[2, 2])
    assert pos[2] == pytest.approx(x3, rel=1e-12)
    assert neg[2] == pytest.approx(np.conj(x3), rel=1e-12)
