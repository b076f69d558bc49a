"""The seed's qualitative findings, checked on simulated data (slow: minutes of simulation).

One wave realisation of Hs 6.5 m, Tz 12.5 s head seas, and the same realisation scaled 1:2 in
height (Hs 3.25 m), at the governor setting of 24 kn in calm water; the first 200 s (the
response to the waves switching on) are left out of the statistics. Mean-value engines (their
steady-state and transient error against the cycle model is within 3 and 5 %, see the engine
tests) to keep the runs short.
"""

import dataclasses

import numpy as np
import pytest

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.plant.simulator import Simulator

DURATION = 1400.0
T0 = 200.0


def _run(name):
    sc = load(ScenarioConfig, f"scenarios/{name}.yaml")
    sc = dataclasses.replace(sc, fidelity=dataclasses.replace(sc.fidelity,
                                                              engine_model="mean_value"))
    ds = Simulator(sc).run(DURATION)
    assert ds.attrs["stop_reason"] == "completed"
    return ds.where(ds["time"] > T0, drop=True)


@pytest.fixture(scope="module")
def runs():
    return {name: _run(name) for name in ("still_water_24kn", "head_hs3.25", "head_hs6.5")}


def port(ds, var):
    return ds[var].sel(side="port").values


@pytest.mark.slow
def test_emergence_in_heavy_seas_only(runs):
    assert port(runs["head_hs6.5"], "h_over_r").min() < 0.5   # h/R approaches 0
    # clearly positive in Hs 3.25 m (measured: 0.89 and 0.94 for the two hull forms)
    assert port(runs["head_hs3.25"], "h_over_r").min() > 0.7


@pytest.mark.slow
def test_at_emergence_torque_drops_and_revolutions_rise(runs):
    ds = runs["head_hs6.5"]
    hr, q, n = port(ds, "h_over_r"), port(ds, "propeller_torque"), port(ds, "propeller_rpm")
    low = hr < np.quantile(hr, 0.05)  # the 5 % most emerged instants
    assert q[low].mean() < q.mean()
    # the unloaded shaft speeds up: revolutions above their mean and rising at emergence
    assert n[low].mean() > n.mean()
    assert np.gradient(n)[low].mean() > 0.0


@pytest.mark.slow
def test_power_fluctuates_more_in_heavy_seas_not_in_proportion(runs):
    s3, s6 = runs["head_hs3.25"], runs["head_hs6.5"]
    std3, std6 = port(s3, "engine_power").std(), port(s6, "engine_power").std()
    assert std6 > std3
    # not proportional to Hs: the ratio of the propeller torque fluctuations (emergence
    # clips the torque) differs from 2 by more than 20 %
    ratio = port(s6, "propeller_torque").std() / port(s3, "propeller_torque").std()
    # measured: engine power std ratio 2.88, propeller torque std ratio 3.56
    print(f"engine power std ratio {std6 / std3:.2f}, propeller torque std ratio {ratio:.2f}")
    assert abs(ratio - 2.0) > 0.4


@pytest.mark.slow
def test_mean_sfoc_is_higher_in_heavy_seas(runs):
    """Measured: 189.382 against 189.375 g/kWh, a small margin (189.598 against 188.703 with
    the hotel load off the shafts, where the engines run above MCR more of the time)."""
    sfoc6 = port(runs["head_hs6.5"], "sfoc").mean()
    sfoc3 = port(runs["head_hs3.25"], "sfoc").mean()
    print(f"mean SFOC {sfoc6:.3f} g/kWh in Hs 6.5 m, {sfoc3:.3f} g/kWh in Hs 3.25 m")
    assert sfoc6 > sfoc3


@pytest.mark.slow
def test_compressor_points_scatter_more_in_heavy_seas(runs):
    c3 = port(runs["head_hs3.25"], "compressor_corrected_flow").std()
    c6 = port(runs["head_hs6.5"], "compressor_corrected_flow").std()
    assert c6 > c3


@pytest.mark.slow
def test_speed_drop_of_about_two_knots(runs):
    """At the 24 kn governor setting Hs 6.5 m costs 1.99 kn (the seed: about 2 kn; 1.81 kn with
    the hotel load off the shafts, 3.9 kn while the radiation and diffraction forces did not
    turn with the hull)."""
    drop = float(runs["still_water_24kn"]["speed"].mean() - runs["head_hs6.5"]["speed"].mean())
    print(f"speed drop {drop:.2f} kn")
    assert 1.0 <= drop <= 3.5


def _corr(a, b):
    a = a - a.mean()
    b = b - b.mean()
    return float((a * b).mean() / np.sqrt((a * a).mean() * (b * b).mean()))


@pytest.mark.slow
def test_parametric_roll_and_engines_in_antiphase():
    """The seed's parametric-roll case (Hs 4.5 m, Tz 9.0 s, about 15 kn in the waves): roll of
    the order of 20 deg; port and starboard engine powers nearly equal before the roll develops
    and roughly in antiphase once it has (measured: 20.1 deg, correlation 0.94 in the first
    200 s and -0.36 while |roll| > 5 deg)."""
    sc = load(ScenarioConfig, "scenarios/parametric_roll.yaml")
    sc = dataclasses.replace(sc, fidelity=dataclasses.replace(sc.fidelity,
                                                              engine_model="mean_value"))
    ds = Simulator(sc).run(1500.0)
    assert ds.attrs["stop_reason"] == "completed"
    roll = np.abs(ds["roll"].values)
    assert 12.0 < roll.max() < 35.0
    pp, ps = port(ds, "engine_power"), ds["engine_power"].sel(side="starboard").values
    early = ds["time"].values < 200.0
    rolling = roll > 5.0
    assert rolling.sum() > 100
    assert _corr(pp[early], ps[early]) > 0.8
    assert _corr(pp[rolling], ps[rolling]) < -0.1


@pytest.mark.slow
@pytest.mark.parametrize("name", ["still_water_24kn", "head_hs3.25", "head_hs6.5",
                                  "parametric_roll", "governor_ramp"])
def test_every_scenario_runs_its_full_duration_at_the_default_settings(name):
    """Each shipped scenario over its own duration (3,600 s; the governor ramp 600 s) at the
    default fidelity (cycle engine, everything at 0.1 s): completed, nothing non-finite."""
    sc = load(ScenarioConfig, f"scenarios/{name}.yaml")
    ds = Simulator(sc).run()
    assert ds.attrs["stop_reason"] == "completed"
    assert float(ds["time"].values[-1]) == pytest.approx(sc.duration, abs=1.0)
    for var in ds.data_vars:
        v = ds[var].values
        if np.issubdtype(v.dtype, np.floating):
            assert np.all(np.isfinite(v)), var
