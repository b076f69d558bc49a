"""``shipsim hydro``: build (tiny database, real Capytaine solve), gz figure, info."""

import numpy as np
import pytest
import yaml

from physics.config.loader import config_root
from shipsim.cli import main


def tiny_ship(tmp_path, **mass):
    data = yaml.safe_load((config_root() / "ships" / "ropax.yaml").read_text())
    data["name"] = "tiny"
    data["hydro"].update(n_omega=4, omega_min=0.3, omega_max=1.2, headings_deg=[180.0],
                         band_omega_min=0.3, band_omega_max=1.2,
                         bem_mesh={"n_stations": 12, "n_below": 4, "n_above": 1, "n_deck": 2})
    data["mass"].update(mass)
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_build_writes_a_cached_database_with_progress(tmp_path, monkeypatch, capsys):
    pytest.importorskip("capytaine")
    import xarray as xr

    monkeypatch.setenv("SHIPSIM_HYDRO_CACHE", str(tmp_path / "cache"))
    ship = tiny_ship(tmp_path)
    assert main(["hydro", "build", str(ship)]) == 0
    out = capsys.readouterr()
    assert "a-priori estimate" in out.out and "stored" in out.out
    files = list((tmp_path / "cache").glob("tiny-*.nc"))
    assert len(files) == 1
    with xr.open_dataset(files[0], engine="h5netcdf") as ds:
        assert ds.sizes["omega"] == 4 and ds.sizes["heading"] == 1
        assert np.all(ds.radiation_damping.sel(dof="heave", dof_j="heave").values > 0)
    # a second build finds it in the cache
    assert main(["hydro", "build", str(ship)]) == 0
    assert "already stored" in capsys.readouterr().out


def test_gz_command_writes_the_figure(tmp_path, capsys):
    out = tmp_path / "gz.png"
    assert main(["hydro", "gz", "ships/ropax.yaml", "--out", str(out), "--max-heel", "60"]) == 0
    assert out.stat().st_size > 10_000
    assert "max GZ" in capsys.readouterr().out


def test_info_reports_equilibrium_and_roll_period(capsys):
    assert main(["hydro", "info", "ships/ropax.yaml"]) == 0
    text = capsys.readouterr().out
    assert "equilibrium: draft 6.6000 m" in text
    assert "natural roll period 17.5" in text


def test_impossible_loading_is_a_clear_cli_error(tmp_path, capsys):
    ship = tiny_ship(tmp_path, mass_t=60000.0)
    assert main(["hydro", "info", str(ship)]) == 2
    assert "impossible loading" in capsys.readouterr().err
