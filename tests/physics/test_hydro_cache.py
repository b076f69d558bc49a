"""The hydrodynamic database cache: concurrent builders, corrupt and implausible files."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest

pytest.importorskip("capytaine")

from physics.config.base import from_mapping, to_mapping  # noqa: E402
from physics.config.hull import ShipConfig  # noqa: E402
from physics.config.loader import load  # noqa: E402
from physics.hydro.database import (  # noqa: E402
    DatabaseError,
    build_database,
    check_database,
    database_key,
    load_database,
)

TINY_HYDRO = {"n_omega": 4, "headings_deg": [180.0], "lid": False, "omega_min": 0.3,
              "omega_max": 1.2, "band_omega_min": 0.3, "band_omega_max": 1.2,
              "bem_mesh": {"n_stations": 8, "n_below": 3, "n_above": 1, "n_deck": 1}}
"""A BEM problem that solves in about a second: the reference hull, 8 x 3 panels, 4
frequencies, head seas."""


def tiny_ship() -> ShipConfig:
    d = to_mapping(load(ShipConfig, "ships/ropax.yaml"))
    d["name"] = "tiny"
    d["hydro"].update(TINY_HYDRO)
    return from_mapping(ShipConfig, d)


_BUILDER = textwrap.dedent("""
    import sys
    sys.path.insert(0, {tests!r})
    from physics.test_hydro_cache import tiny_ship
    from physics.hydro.database import build_database
    print(build_database(tiny_ship()))
""")


def test_concurrent_builders_store_one_valid_database(tmp_path):
    """Two real `build` processes at once, three times: each time one valid file, no
    temporary left behind (an earlier version shared one temporary name between them and
    stored a corrupt file in 2 of 3 trials)."""
    from pathlib import Path

    tests = str(Path(__file__).resolve().parents[1])
    cfg = tiny_ship()
    for trial in range(3):
        cache = tmp_path / f"cache{trial}"
        env = {**__import__("os").environ, "SHIPSIM_HYDRO_CACHE": str(cache)}
        procs = [subprocess.Popen([sys.executable, "-c", _BUILDER.format(tests=tests)],
                                  env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True) for _ in range(2)]
        outs = [p.communicate(timeout=300) for p in procs]
        assert all(p.returncode == 0 for p in procs), [o[1][-2000:] for o in outs]
        # the path is the last line: Capytaine may log to stdout before it (the first
        # solve on a machine precomputes its Green function's tabulation and says so)
        paths = {o[0].strip().splitlines()[-1] for o in outs}
        assert len(paths) == 1
        files = sorted(f.name for f in cache.iterdir())
        assert files == [f"tiny-{database_key(cfg)}.nc", f"tiny-{database_key(cfg)}.nc.lock"]
        import xarray as xr

        with xr.open_dataset(cache / files[0], engine="h5netcdf") as ds:
            check_database(ds.load(), cfg, database_key(cfg), cache / files[0])


def test_corrupt_cache_is_named_and_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("SHIPSIM_HYDRO_CACHE", str(tmp_path))
    cfg = tiny_ship()
    path = build_database(cfg)
    good = load_database(cfg)
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])     # truncated
    with pytest.raises(DatabaseError, match=f"{path}.*cannot be read.*hydro build"):
        load_database(cfg)
    with pytest.warns(UserWarning, match="solving it again"):
        assert build_database(cfg) == path               # repaired without --force
    np.testing.assert_allclose(load_database(cfg).added_mass.values, good.added_mass.values)


def test_implausible_databases_are_refused(tmp_path):
    cfg = tiny_ship()
    ds = load_database_from(build_database(cfg, out_dir=tmp_path))
    key = database_key(cfg)
    check_database(ds, cfg, key, "x.nc")
    bad = ds.copy(deep=True)
    bad["radiation_damping"] = -bad.radiation_damping
    with pytest.raises(DatabaseError, match="not passive at omega"):
        check_database(bad, cfg, key, "x.nc")
    bad = ds.copy(deep=True)
    bad.added_mass.values[1, 2, 2] = np.nan
    with pytest.raises(DatabaseError, match="added_mass holds non-finite"):
        check_database(bad, cfg, key, "x.nc")
    with pytest.raises(DatabaseError, match="key"):
        check_database(ds, cfg, "0123456789abcdef", "x.nc")
    with pytest.raises(DatabaseError, match="frequencies"):
        check_database(ds.isel(omega=slice(0, 3)), cfg, key, "x.nc")
    with pytest.raises(DatabaseError, match="headings"):
        d = to_mapping(cfg)
        d["hydro"]["headings_deg"] = [150.0]
        check_database(ds, from_mapping(ShipConfig, d), key, "x.nc")


def load_database_from(path):
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


def test_shipped_database_passes_the_checks():
    from physics.hydro.database import find_database

    cfg = load(ShipConfig, "ships/ropax.yaml")
    ds = load_database(cfg)          # checks it
    check_database(ds, cfg, database_key(cfg), find_database(cfg))
