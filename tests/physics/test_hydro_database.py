"""The committed hydrodynamic database of the reference ro-pax: found, complete, physical."""

import math

import numpy as np
import pytest

from physics.config.hull import ShipConfig
from physics.config.loader import load
from physics.constants import G
from physics.hull.equilibrium import equilibrium
from physics.hull.ropax import ropax_hull
from physics.hydro import database as dbm
from physics.hydro.roll import kxx_for_roll_period, natural_roll_period
from physics.hydro.timedomain import excitation_for_components


@pytest.fixture(scope="module")
def ship():
    return load(ShipConfig, "ships/ropax.yaml")


@pytest.fixture(scope="module")
def db(ship):
    return dbm.load_database(ship)


def test_committed_database_is_found_small_and_complete(ship, db):
    path = dbm.find_database(ship)
    assert path is not None and path.parent.name == "hydro" and path.parent.parent.name == "data"
    assert path.stat().st_size < 3e6
    assert db.attrs["key"] == dbm.database_key(ship)
    for var in ("added_mass", "radiation_damping", "added_mass_inf", "added_mass_zero",
                "excitation_re", "excitation_im", "froude_krylov_re", "diffraction_im"):
        assert var in db and np.all(np.isfinite(db[var].values)), var
    np.testing.assert_allclose(db.omega.values, dbm.bem_frequencies(ship))
    assert list(db.dof.values) == list(dbm.DOF_NAMES)
    np.testing.assert_allclose(np.degrees(db.heading.values), ship.hydro.headings_deg)


def test_missing_database_names_the_build_command(ship, tmp_path, monkeypatch):
    import dataclasses

    other = dataclasses.replace(ship, hydro=dataclasses.replace(ship.hydro, n_omega=5))
    monkeypatch.setenv("SHIPSIM_HYDRO_CACHE", str(tmp_path))
    assert dbm.cache_dir() == tmp_path
    assert dbm.database_key(other) != dbm.database_key(ship)
    with pytest.raises(FileNotFoundError, match="shipsim hydro build"):
        dbm.load_database(other)


def test_key_ignores_time_domain_settings_and_radii_of_gyration(ship):
    import dataclasses

    other = dataclasses.replace(
        ship, hydro=dataclasses.replace(ship.hydro, retardation_dt=0.1),
        mass=dataclasses.replace(ship.mass, kxx=12.0))
    assert dbm.database_key(other) == dbm.database_key(ship)
    moved = dataclasses.replace(ship, mass=dataclasses.replace(ship.mass, vcg=11.0))
    assert dbm.database_key(moved) != dbm.database_key(ship)


def test_heave_excitation_tends_to_the_long_wave_limit(ship, db):
    """Long waves: Froude-Krylov -> rho g A_wp a (the waterplane rides the wave), and the
    diffraction part -> -omega^2 A33 a (the body accelerating with the water), so that
    |X3| -> rho g A_wp - omega^2 A33 (independent checks of both parts of the BEM solve)."""
    mesh = ropax_hull(ship.hull, ship.mesh)
    awp = equilibrium(mesh, ship.mass.mass, ship.mass.cg).hydrostatics.waterplane_area
    limit = ship.water_density * G * awp
    w0 = float(db.omega[0])  # 0.1 rad/s: a 6 km wave, k T = 7e-3
    heave = {"dof": "heave"}
    fk = complex(db.froude_krylov_re.sel(**heave).isel(omega=0, heading=-1)
                 + 1j * db.froude_krylov_im.sel(**heave).isel(omega=0, heading=-1))
    dif = complex(db.diffraction_re.sel(**heave).isel(omega=0, heading=-1)
                  + 1j * db.diffraction_im.sel(**heave).isel(omega=0, heading=-1))
    x3 = fk + dif
    a33 = float(db.added_mass.sel(dof="heave", dof_j="heave").isel(omega=0))
    assert abs(fk) == pytest.approx(limit, rel=0.01)
    assert abs(dif) == pytest.approx(w0**2 * a33, rel=0.05)
    assert abs(x3) == pytest.approx(limit - w0**2 * a33, rel=0.01)


def test_radiation_coefficients_are_physical(db):
    a = db.added_mass.values
    b = db.radiation_damping.values
    for i in range(6):
        assert np.all(b[:, i, i] > -1e-3 * np.abs(b[:, i, i]).max()), i  # no negative damping
        assert np.all(a[:, i, i] > 0), i
    # zero-speed reciprocity: A and B symmetric (to the BEM's discretisation error)
    for i, j in [(2, 4), (1, 3), (1, 5), (3, 5), (0, 2)]:
        scale = np.sqrt(np.abs(a[:, i, i]).max() * np.abs(a[:, j, j]).max())
        assert np.abs(a[:, i, j] - a[:, j, i]).max() < 0.02 * scale


def test_natural_roll_period_is_17_5_s(ship, db):
    """Free roll (sway and yaw free, potential-flow added inertia at the roll frequency)."""
    mesh = ropax_hull(ship.hull, ship.mesh)
    gm = equilibrium(mesh, ship.mass.mass, ship.mass.cg).hydrostatics.gm_t
    m, k = ship.mass, ship.mass.kxx
    period, a_eff = natural_roll_period(db, m.mass, k, gm, kzz=m.kzz)
    assert period == pytest.approx(17.5, abs=0.1)
    # the sway-roll coupling lowers the effective inertia below A44
    uncoupled, a44 = natural_roll_period(db, m.mass, k, gm)
    assert 0 < a_eff < a44 and uncoupled > period
    assert uncoupled == pytest.approx(17.5, abs=0.5)
    # the inverse gives back the configured kxx
    assert kxx_for_roll_period(db, m.mass, gm, period, kzz=m.kzz) == pytest.approx(k, rel=1e-3)
    # without the added inertia the period would be clearly shorter
    dry = 2 * math.pi * k / math.sqrt(G * gm)
    assert dry < period - 1.0


def test_excitation_interpolation_and_mirror(db):
    w = db.omega.values
    hs = db.heading.values
    x = db.excitation_re.values + 1j * db.excitation_im.values
    got = excitation_for_components(db, np.array([w[3], w[10]]), np.array([hs[2], hs[6]]))
    np.testing.assert_allclose(got, [x[3, 2], x[10, 6]], rtol=1e-12)
    mid = excitation_for_components(db, [0.5 * (w[4] + w[5])], [hs[1]])
    np.testing.assert_allclose(mid[0], 0.5 * (x[4, 1] + x[5, 1]), rtol=1e-12)
    # waves from starboard (heading -60 deg = 300 deg): sway, roll, yaw reversed
    port = excitation_for_components(db, [0.6], [math.radians(60.0)])[0]
    stbd = excitation_for_components(db, [0.6], [math.radians(300.0)])[0]
    np.testing.assert_allclose(stbd, port * np.array([1, -1, 1, -1, 1, -1]), rtol=1e-12)
    with pytest.raises(ValueError, match="outside the database range"):
        excitation_for_components(db, [5.0], [0.0])


def test_database_covers_the_scenario_encounter_band(ship, db):
    """Spectral peaks of the scenarios (Tz 9-12.5 s, JONSWAP Tp = 1.286 Tz) at 0, 15 and 24 kn,
    head to following seas: their encounter frequencies lie inside the checked band, and the
    wave frequencies up to 3 times the peak inside the table."""
    from physics.hydro.timedomain import encounter_frequency

    w_p = 2 * math.pi / (1.286 * np.array([9.0, 12.5]))
    assert math.isclose(float(encounter_frequency(1.0, math.pi, 0.0)), 1.0)
    for kn in ship.hydro.speeds_kn:
        for beta in np.radians([120.0, 150.0, 180.0]):
            we = encounter_frequency(w_p, beta, kn * 0.5144)
            assert np.all(we >= ship.hydro.band_omega_min)
            assert np.all(we <= ship.hydro.band_omega_max)
    assert 3 * w_p.max() <= float(db.omega[-1])
    assert w_p.min() / 2 >= float(db.omega[0])
