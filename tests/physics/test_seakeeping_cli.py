"""``shipsim seakeeping validate``: figures and numbers against the independent references."""

import numpy as np
import pytest
import xarray as xr

from shipsim.cli import main


def test_bad_amplitude_is_refused(capsys):
    assert main(["seakeeping", "validate", "--amplitude", "5"]) == 2
    assert "--amplitude = 5.0 m; allowed: (0, 2] m" in capsys.readouterr().err


@pytest.mark.slow
def test_quick_validation_writes_the_figures_and_the_numbers(tmp_path):
    """About 40 s: 4 RAO frequencies at 0 and 24 kn, 5 added-resistance frequencies, 2 decays."""
    assert main(["seakeeping", "validate", "--quick", "--out", str(tmp_path)]) == 0
    for name in ("raos", "added_resistance", "decays"):
        assert (tmp_path / f"seakeeping_{name}.png").stat().st_size > 10_000
    nc = tmp_path / "seakeeping_validation.nc"
    raos = xr.open_dataset(nc, group="raos")
    big = raos["pitch_fd"] > 0.1 * raos["pitch_fd"].max("omega")
    err = np.abs(raos["pitch_td"] / raos["pitch_fd"] - 1.0).where(big)
    assert float(err.max()) < 0.10
    decays = xr.open_dataset(nc, group="decays")
    assert decays.attrs["pitch_period_td_s"] == pytest.approx(
        decays.attrs["pitch_period_exact_s"], rel=0.01)
    ar = xr.open_dataset(nc, group="added_resistance")
    assert ar.attrs["speed_kn"] == 20.0 and ar["sigma_td"].size == 5
