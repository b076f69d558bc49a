"""The mean-value engine's Heun sub-steps against converged (1 ms) ones, in the coupled plant."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from physics.config import ConfigError, from_mapping, load
from physics.config.scenario import FidelityConfig, ScenarioConfig
from physics.engine import layout as EL
from physics.plant.model import PlantBuilder
from physics.plant.simulator import Simulator
from ship_env.config import TRAINING_FIDELITY


def test_substep_reaches_the_engine_parameters_without_touching_the_shared_ones():
    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    b = PlantBuilder(dataclasses.replace(sc, fidelity=TRAINING_FIDELITY))
    assert b.model.engine[EL.P_MV_SUBSTEP] == 0.05
    assert b.engine.params[EL.P_MV_SUBSTEP] == 0.02


def test_substep_range_is_checked():
    with pytest.raises(ConfigError, match="engine_substep"):
        from_mapping(FidelityConfig, {"engine_substep": 0.5})


def test_head_sea_fluctuation_of_the_longer_substeps_against_converged_ones():
    """Head seas Hs 6.5 m, 24 kn, two seeds of 600 s at the training fidelity: the brake-power
    standard deviation with the engine model's 0.02 s sub-steps is within 0.1 % of that with
    1 ms sub-steps (measured +0.02 %), with the training fidelity's 0.05 s within 0.5 %
    (measured +0.13 %), the fuel within 0.02 % (measured 0.004 %). Second order: halving the
    sub-step from 0.05 s quarters the difference within a factor of two (explicit Euler steps
    were -0.4 % at 0.01 s and -2 % at 0.05 s)."""
    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    out = {}
    for h in (0.001, 0.025, 0.02, 0.05):
        fid = dataclasses.replace(TRAINING_FIDELITY, engine_substep=h)
        runs = [Simulator(dataclasses.replace(sc, seed=s, fidelity=fid)).run(600.0)
                for s in (0, 1)]
        out[h] = (np.array([r["engine_power"].values.std(axis=0).mean() for r in runs]),
                  np.array([r["fuel_used"].values.sum() for r in runs]))
    ref_std, ref_fuel = out[0.001]
    np.testing.assert_allclose(out[0.02][0], ref_std, rtol=1e-3)
    np.testing.assert_allclose(out[0.05][0], ref_std, rtol=5e-3)
    for h in (0.02, 0.05):
        np.testing.assert_allclose(out[h][1], ref_fuel, rtol=2e-4)
    ratio = (out[0.05][0] - ref_std) / (out[0.025][0] - ref_std)
    assert np.all((ratio > 2.0) & (ratio < 8.0)), ratio
