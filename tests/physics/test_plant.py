"""The coupled plant: reproducibility, batch = single, calm-water operating point, stops."""

import dataclasses

import numpy as np
import pytest

from physics.config import ConfigError, load
from physics.config.scenario import ScenarioConfig
from physics.plant import layout as L
from physics.plant.kernels import plant_step, plant_step_batch
from physics.plant.model import PlantBuilder
from physics.plant.signals import side_column
from physics.plant.simulator import Simulator

BASE = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
FAST = dataclasses.replace(BASE, fidelity=dataclasses.replace(
    BASE.fidelity, mesh_scale=0.5, n_components=30, engine_model="mean_value"))


@pytest.fixture(scope="module")
def sim():
    return Simulator(FAST)


def test_same_seed_same_run_bit_for_bit_and_seeds_differ(sim):
    a = sim.run(30.0, settle=10.0)
    b = sim.run(30.0, settle=10.0)
    c = Simulator(FAST, seed=7).run(30.0, settle=10.0)
    for var in ("heave", "pitch", "engine_power", "soc"):
        assert np.array_equal(a[var].values, b[var].values)
    assert not np.allclose(a["heave"].values, c["heave"].values)
    assert a.attrs["stop_reason"] == "completed"


def test_batch_step_equals_single_steps():
    b = PlantBuilder(FAST)
    seeds = (3, 4, 5)
    arrays = [b.ship_arrays(b.sea(s)) for s in seeds]
    states = np.stack([b.initial_state() for _ in seeds])
    memories = np.stack([b.new_memory(s) for s in states])
    controls = np.array([[1000.0, -2000.0, 0.0, 0.5], [0.0, 0.0, 0.0, 0.0],
                         [-500.0, 0.0, 1.0, 0.0]])
    outs = np.zeros((3, L.N_OUTPUTS))
    singles = [(states[i].copy(), memories[i].copy(), np.zeros(L.N_OUTPUTS)) for i in range(3)]
    active = np.ones(3, dtype=bool)
    for _ in range(20):
        plant_step_batch(b.model, tuple(a[0] for a in arrays), tuple(a[1] for a in arrays),
                         tuple(a[2] for a in arrays), states, memories, controls, outs, active)
        for i, (s, m, o) in enumerate(singles):
            plant_step(b.model, *arrays[i], s, m, controls[i], o)
    for i, (s, _, o) in enumerate(singles):
        np.testing.assert_array_equal(states[i], s)
        np.testing.assert_array_equal(outs[i], o)


def test_calm_water_holds_the_operating_point():
    calm = dataclasses.replace(FAST, wave_scale=0.0)
    ds = Simulator(calm).run(120.0, settle=120.0)
    assert ds.attrs["stop_reason"] == "completed"
    assert float(ds["speed"].mean()) == pytest.approx(24.0, abs=0.3)
    rpm = ds["engine_rpm"].sel(side="port")
    assert float(rpm.mean()) == pytest.approx(ds.attrs["setpoint_rpm"], rel=0.01)
    # port and starboard identical in calm water
    np.testing.assert_allclose(ds["engine_power"].sel(side="port"),
                               ds["engine_power"].sel(side="starboard"), rtol=1e-6)
    assert float(ds["heave"].std()) < 1e-3


def test_overspeed_trip_ends_the_run_with_its_reason():
    s = Simulator(FAST)
    s.builder.model.ctl[L.K_TRIP_SPEED] = 0.5 * s.builder.engine.rated_speed
    ds = s.run(20.0, settle=0.0)
    assert ds.attrs["stop_reason"] == "engine overspeed trip"
    assert ds.sizes["time"] >= 1


def test_stall_ends_the_run_with_its_reason():
    s = Simulator(FAST)
    s.builder.model.ctl[L.K_STALL_SPEED] = 2.0 * s.builder.engine.rated_speed
    ds = s.run(20.0, settle=0.0)
    assert ds.attrs["stop_reason"] == "engine stall"


def test_capsize_ends_the_coupled_run_with_its_reason():
    sc = dataclasses.replace(FAST, initial_roll_deg=8.0, seakeeping=dataclasses.replace(
        FAST.seakeeping, capsize_roll_deg=6.0))
    ds = Simulator(sc).run(20.0, settle=0.0)
    assert ds.attrs["stop_reason"] == "capsize"
    assert float(ds["time"].values[-1]) < 1.0


def test_speed_beyond_the_plant_is_refused():
    with pytest.raises(ValueError, match="of the engine MCR"):
        PlantBuilder(dataclasses.replace(FAST, speed_kn=29.0))


def test_bad_scenario_value_is_refused(tmp_path):
    p = tmp_path / "s.yaml"
    from physics.config import config_root

    text = (config_root() / "scenarios/head_hs6.5.yaml").read_text()
    p.write_text(text.replace("speed_kn: 24.0", "speed_kn: -3"))
    with pytest.raises(ConfigError, match="speed_kn"):
        load(ScenarioConfig, p)


def test_shaft_line_rating_must_be_the_engines(tmp_path):
    import yaml

    from physics.config import config_root

    root = config_root()
    prop = yaml.safe_load((root / "propulsion/ropax_twin_screw.yaml").read_text())
    prop["shaft_line"]["engine_rated_rpm"] = 1800.0
    (tmp_path / "prop.yaml").write_text(yaml.safe_dump(prop))
    text = (root / "scenarios/head_hs6.5.yaml").read_text()
    p = tmp_path / "s.yaml"
    p.write_text(text.replace("propulsion: propulsion/ropax_twin_screw.yaml",
                              f"propulsion: {tmp_path / 'prop.yaml'}"))
    with pytest.raises(ConfigError, match="engine_rated_rpm = 1800 .*514"):
        load(ScenarioConfig, p)


def test_multi_rate_step_follows_the_single_rate_step():
    """Motions in steps of 0.5 s with the propulsion chain in 5 sub-steps of 0.1 s (the
    environments' training fidelity) against everything at 0.1 s, same sea, 300 s after the
    settling: the statistics the studies use agree within the stated tolerances (measured:
    brake-power std +1.8 %, heave std +0.3 %, speed +0.02 kn, fuel +0.00 %, correlation of
    the engine-power records 0.994)."""
    def run(dt, m):
        fid = dataclasses.replace(FAST.fidelity, motion_dt=dt, propulsion_substeps=m)
        return Simulator(dataclasses.replace(FAST, fidelity=fid)).run(300.0, settle=30.0)

    one, multi = run(0.1, 1), run(0.5, 5)
    assert multi.attrs["stop_reason"] == "completed"
    keep = one["time"].values > 30.0
    p1 = one["engine_power"].values[keep]
    p5 = multi["engine_power"].values[keep]
    ratio = p5.std(axis=0) / p1.std(axis=0)
    z = multi["heave"].values[keep].std() / one["heave"].values[keep].std()
    du = float(multi["speed"][keep].mean() - one["speed"][keep].mean())
    fuel = float(multi["fuel_used"].sum() / one["fuel_used"].sum())
    corr = np.corrcoef(p1[:, 0], p5[:, 0])[0, 1]
    print(f"multi-rate / single-rate: power std {ratio}, heave std {z:.4f}, speed {du:+.3f} kn, "
          f"fuel {fuel:.4f}, power correlation {corr:.3f}")
    assert np.all(np.abs(ratio - 1.0) < 0.06)   # the 4-seed mean was +3.4 % (ship_env.config)
    assert abs(z - 1.0) < 0.01
    assert abs(du) < 0.1
    assert abs(fuel - 1.0) < 0.003
    assert corr > 0.9


def test_step_energies_integrate_the_shaft_and_battery_power():
    """``S_PROP_ENERGY`` and ``B_ENERGY`` are the propeller shaft energy and the battery's
    terminal energy integrated over a step's sub-steps: over 60 s with the machines working,
    they equal the sums of Q 2 pi n dt and P_battery dt at a 0.1 s step (single-rate, the
    same trajectory) within 0.5 %, and the battery's terminal energy matches the fall of its
    stored energy within its internal losses (< 5 % at these currents)."""
    b = PlantBuilder(FAST)
    sea, scr, pw = b.ship_arrays(b.sea(2))
    state = b.initial_state()
    mem = b.new_memory(state)
    control = np.array([8000.0, 6000.0, 0.0, 0.0])
    out = np.zeros(L.N_OUTPUTS)
    e_int, e_smp, eb_int, eb_smp = 0.0, 0.0, 0.0, 0.0
    stored0 = None
    for _ in range(600):
        plant_step(b.model, sea, scr, pw, state, mem, control, out)
        if stored0 is None:
            stored0 = out[L.B_STORED] + out[L.B_ENERGY]
        for side in range(2):
            o = side_column(0, side)
            e_int += out[o + L.S_PROP_ENERGY]
            e_smp += out[o + L.S_PROP_TORQUE] * 2 * np.pi * out[o + L.S_PROP_REV] * 0.1
        eb_int += out[L.B_ENERGY]
        eb_smp += out[L.B_POWER] * 0.1
    assert out[L.O_STATUS] == L.ST_OK
    assert e_int == pytest.approx(e_smp, rel=5e-3)
    assert eb_int == pytest.approx(eb_smp, rel=5e-3)
    fall = stored0 - out[L.B_STORED]
    assert eb_int > 0.0 and eb_int < fall < 1.05 * eb_int
