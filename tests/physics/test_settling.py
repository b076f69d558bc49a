"""One calm-water start for the Simulator and the environments (physics.plant.settling)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.plant import layout as L
from physics.plant.model import PlantBuilder
from physics.plant.settling import MAX_SETTLE, settle
from physics.plant.signals import column

FAST = {"mesh_scale": 0.5, "n_components": 30, "engine_model": "mean_value"}


def _scenario(name: str) -> ScenarioConfig:
    sc = load(ScenarioConfig, f"scenarios/{name}.yaml")
    return dataclasses.replace(sc, fidelity=dataclasses.replace(sc.fidelity, **FAST))


def test_a_ramp_scenario_settles_at_its_base_setpoint():
    """The ramp (start 60 s) is held off while settling 120 s: the start is the settled base
    setpoint, not the middle of the ramp (the env's old settling ran the ramp)."""
    sc = _scenario("governor_ramp")
    b = PlantBuilder(sc)
    start = settle(b, 120.0)
    base = b.model.ctl[L.K_SETPOINT]
    assert start.state[b.idx[L.I_TIME]] == 0.0
    for side in (0, 1):
        assert start.out[column("setpoint_rpm", side)] == pytest.approx(base, rel=1e-12)
        assert start.out[column("engine_rpm", side)] == pytest.approx(base, rel=2e-3)
    assert math.isfinite(b.model.ctl[L.K_RAMP_START])     # the ramp is back for the run


def test_simulator_and_env_start_from_the_same_state():
    from physics.plant.simulator import Simulator
    from ship_env.plant import settled_plant

    sc = _scenario("parametric_roll")          # with an initial heel
    env_start = settled_plant(sc, 30.0)
    start = settle(Simulator(sc).builder, 30.0)
    np.testing.assert_array_equal(env_start.state, start.state)
    np.testing.assert_array_equal(env_start.out, start.out)
    heel = math.radians(sc.initial_roll_deg)
    assert start.out[column("roll")] == pytest.approx(heel, abs=1e-9)


def test_no_step_and_bad_durations():
    b = PlantBuilder(_scenario("still_water_24kn"))
    start = settle(b, 0.0)
    np.testing.assert_array_equal(start.state, b.initial_state())
    assert not start.out.any()
    assert settle(b, 0.0, min_steps=1).out[column("engine_power", 0)] > 0.0
    for bad in (-1.0, math.nan, math.inf, MAX_SETTLE + 1.0, True):
        with pytest.raises(ValueError, match="settle"):
            settle(b, bad)


def test_the_simulator_settles_with_its_constant_controls():
    """A run with constant PTI torque starts from the steady state under that torque: the
    engines' power at the first record is that of the end of the run (settled at zero control
    it would start about 0.5 MW higher per engine and fall after t = 0)."""
    from physics.plant.simulator import Simulator

    sc = dataclasses.replace(_scenario("still_water_24kn"), output_interval=0.5)
    ds = Simulator(sc).run(30.0, settle=60.0, control=[6000.0, 6000.0, 0.0, 0.0])
    p = ds["engine_power"].values         # kW
    np.testing.assert_allclose(p[0], p[-1], rtol=2e-3)
    free = Simulator(sc).run(2.0, settle=60.0)["engine_power"].values
    assert np.all(free[-1] - p[-1] > 300.0)    # the PTI takes load off each engine
