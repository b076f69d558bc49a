"""The training fidelity's longer mean-value engine sub-step against the engine's own 4 ms one."""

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
    assert b.model.engine[EL.P_MV_SUBSTEP] == 0.01
    assert b.engine.params[EL.P_MV_SUBSTEP] == 0.004


def test_substep_range_is_checked():
    with pytest.raises(ConfigError, match="engine_substep"):
        from_mapping(FidelityConfig, {"engine_substep": 0.5})


def test_head_sea_fluctuation_within_half_a_percent_of_the_4_ms_step():
    """Head seas Hs 6.5 m, 24 kn, two seeds of 600 s: the brake-power standard deviation with
    0.01 s sub-steps is within 0.5 % of the 0.004 s one (measured 0.27 % over 1,200 s), the
    fuel within 0.1 %."""
    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    out = {}
    for h in (None, 0.01):
        fid = dataclasses.replace(TRAINING_FIDELITY, engine_substep=h)
        runs = [Simulator(dataclasses.replace(sc, seed=s, fidelity=fid)).run(600.0)
                for s in (0, 1)]
        out[h] = (np.array([r["engine_power"].values.std(axis=0).mean() for r in runs]),
                  np.array([r["fuel_used"].values.sum() for r in runs]))
    np.testing.assert_allclose(out[0.01][0], out[None][0], rtol=5e-3)
    np.testing.assert_allclose(out[0.01][1], out[None][1], rtol=1e-3)
