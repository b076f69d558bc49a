"""``shipsim simulate`` / ``shipsim compare`` and the run files (physics/plant/results.py).

Runs are short (20 s after 10 s of calm-water settling) at coarse fidelity (mesh_scale 0.5,
30 wave components, mean-value engine) on a scenario derived from head_hs6.5 and written to
tmp_path, so the module takes a few seconds once numba's cache is warm.
"""

import json

import numpy as np
import pytest
import xarray as xr
import yaml

from physics.config.loader import config_root
from physics.plant.results import (
    port_starboard_correlation,
    read_run,
    statistics,
    summary_table,
    write_run,
)
from shipsim.cli import main

COARSE = {"mesh_scale": 0.5, "n_components": 30, "engine_model": "mean_value"}
FAST = ["--duration", "20", "--settle", "10"]


def scenario_file(tmp_path, name="coarse", wave_scale=1.0, **changes):
    """head_hs6.5 at coarse fidelity, with the config sections named from the configs root."""
    data = yaml.safe_load((config_root() / "scenarios" / "head_hs6.5.yaml").read_text())
    for key in ("ship", "seakeeping", "propulsion", "engine", "sea_state"):
        data[key] = data[key].replace("../", "")
    data.update(name=name, wave_scale=wave_scale, fidelity=COARSE, duration=20.0, **changes)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Three short runs: seed 1 twice (two folders), seed 2; plus the same sea at half height."""
    tmp = tmp_path_factory.mktemp("sim")
    sc = scenario_file(tmp)
    half = scenario_file(tmp, name="half", wave_scale=0.5)
    out = {}
    for key, path, args in (("a", sc, ["--seed", "7"]), ("b", sc, ["--seed", "7"]),
                            ("c", sc, ["--seed", "8"]), ("half", half, ["--seed", "7"])):
        folder = tmp / key
        figs = [] if key == "a" else ["--no-figures"]
        assert main(["simulate", str(path), *FAST, *args, "--out", str(folder), *figs]) == 0
        out[key] = folder
    return out


def test_simulate_writes_netcdf_summary_and_figures(runs):
    folder = runs["a"]
    assert (folder / "coarse.nc").is_file()
    assert "engine_power[port]" in (folder / "coarse_summary.txt").read_text()
    pngs = sorted(p.name for p in folder.glob("*.png"))
    assert pngs == ["coarse_compressor.png", "coarse_engine.png", "coarse_motions.png",
                    "coarse_port_starboard.png", "coarse_propeller.png", "coarse_waves.png"]
    for p in folder.glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 10_000
    assert not list(runs["b"].glob("*.png"))  # --no-figures


def test_netcdf_reopens_with_the_config_used(runs):
    with xr.open_dataset(runs["a"] / "coarse.nc", engine="h5netcdf") as ds:
        sc = json.loads(ds.attrs["scenario"])
        assert {k: sc["fidelity"][k] for k in COARSE} == COARSE
        assert sc["duration"] == 20.0 and sc["seed"] == 7 and ds.attrs["seed"] == 7
        assert sc["sea_state"]["hs"] == 6.5 and sc["speed_kn"] == 24.0
        assert ds.attrs["stop_reason"] == "completed" and ds.attrs["settle_s"] == 10.0
        assert ds.attrs["wave_components"] == 30 and ds.attrs["engine_model"] == "mean_value"
        assert ds.sizes["time"] == 40 and float(ds["time"][-1]) == pytest.approx(20.0)
        assert ds["engine_power"].attrs["units"] == "kW"
        assert list(ds["side"].values) == ["port", "starboard"]


def test_same_seed_same_data_bit_for_bit_different_seed_differs(runs):
    a, b, c = (read_run(runs[k] / "coarse.nc") for k in "abc")
    for name in ("wave_cg", "heave", "speed", "engine_power", "sfoc", "propeller_torque"):
        assert np.array_equal(a[name].values, b[name].values), name
    assert not np.array_equal(a["wave_cg"].values, c["wave_cg"].values)
    assert not np.array_equal(a["engine_power"].values, c["engine_power"].values)
    assert c.attrs["seed"] == 8


def test_compare_overlays_and_height_ratio(runs, tmp_path, capsys):
    out = tmp_path / "cmp"
    files = [str(runs["half"] / "half.nc"), str(runs["a"] / "coarse.nc")]
    assert main(["compare", *files, "--out", str(out)]) == 0
    text = (out / "compare_summary.txt").read_text()
    assert "== ratios coarse / half (wave heights 2 : 1" in text
    # the incident wave scales with the height; it is sampled at the ship's own CG, whose
    # position drifts apart by the different speed loss (a few cm in 20 s), hence 1 %
    row = next(line for line in text.splitlines()
               if line.startswith("wave_cg") and len(line.split()) == 3)
    assert float(row.split()[1]) == pytest.approx(2.0, rel=1e-2)
    for fam in ("waves", "motions", "propeller", "engine", "compressor"):
        assert (out / f"compare_{fam}.png").stat().st_size > 10_000
    assert "compared 2 runs" in capsys.readouterr().out


def test_cli_errors_are_clear(tmp_path, capsys):
    sc = scenario_file(tmp_path)
    assert main(["simulate", str(sc), "--duration", "-5", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "duration" in err and "-5" in err
    assert main(["compare", str(tmp_path / "missing.nc"), "--out", str(tmp_path)]) == 2
    assert "missing.nc" in capsys.readouterr().err


# --- results.py on synthetic runs (exact expected values) ----------------------------------

def synthetic(amplitude, roll_sign=1.0, name="syn", wave_scale=1.0, hs=6.5, mean=1000.0):
    t = np.arange(1, 2001) * 0.5
    s = np.sin(2 * np.pi * t / 10.0)
    sc = {"name": name, "wave_scale": wave_scale, "speed_kn": 24.0, "sea_state": {"hs": 6.5},
          "fidelity": COARSE}
    power = np.stack([mean + amplitude * s, mean + roll_sign * amplitude * s], axis=1)
    return xr.Dataset(
        {"wave_cg": ("time", amplitude * s, {"units": "m"}),
         "engine_power": (("time", "side"), power, {"units": "kW"})},
        coords={"time": t, "side": ["port", "starboard"]},
        attrs={"scenario": json.dumps(sc), "seed": 1, "hs_m": hs, "wave_components": 30,
               "stop_reason": "completed"})


def test_statistics_match_numpy_and_skip_cuts_the_start():
    ds = synthetic(3.0)
    st = statistics(ds)
    v = ds["engine_power"].sel(side="port").values
    assert st["engine_power[port]"]["mean"] == pytest.approx(v.mean(), rel=1e-14)
    assert st["engine_power[port]"]["std"] == pytest.approx(v.std(), rel=1e-14)
    assert st["wave_cg"]["max"] == pytest.approx(3.0, rel=1e-12)
    assert st["wave_cg"]["units"] == "m"
    late = statistics(ds, skip=500.0)["wave_cg"]
    assert late["mean"] == pytest.approx(ds["wave_cg"].values[1000:].mean(), abs=1e-14)
    with pytest.raises(ValueError, match="skip"):
        statistics(ds, skip=-1.0)


def test_port_starboard_correlation_in_phase_and_antiphase():
    assert port_starboard_correlation(synthetic(2.0)) == pytest.approx(1.0, abs=1e-12)
    assert port_starboard_correlation(synthetic(2.0, -1.0)) == pytest.approx(-1.0, abs=1e-12)
    assert np.isnan(port_starboard_correlation(synthetic(0.0)))


def test_summary_ratios_of_a_linear_plant_are_the_height_ratio(tmp_path):
    still = synthetic(0.0, name="still", hs=0.0)
    small = synthetic(1.0, name="small", wave_scale=0.5, mean=1100.0)
    big = synthetic(2.0, name="big", wave_scale=1.0, mean=1200.0)
    text = summary_table([still, small, big])
    assert "== ratios big / small (wave heights 2 : 1" in text
    row = next(line for line in text.split("== ratios")[1].splitlines()
               if line.startswith("engine_power[port]"))
    std_ratio, mean_ratio = (float(x) for x in row.split()[1:])
    assert std_ratio == pytest.approx(2.0, rel=1e-12)
    assert mean_ratio == pytest.approx(2.0, rel=1e-12)  # (1200 - 1000) / (1100 - 1000)
    # round trip through NetCDF keeps data and attributes
    back = read_run(write_run(big, tmp_path / "big.nc"))
    assert np.array_equal(back["engine_power"].values, big["engine_power"].values)
    assert back.attrs["scenario"] == big.attrs["scenario"]
