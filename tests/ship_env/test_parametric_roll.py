"""The env's default fidelity has the seed's parametric roll, and not where theory says no.

Head seas Hs 4.5 m, Tz 9.0 s at the 18 kn setting (``scenarios/parametric_roll.yaml``): the
mean encounter period is near half the natural roll period, and from the scenario's 0.5 deg
initial heel the roll grows to about 17 deg within 1,200 s with the full model (mesh of
``configs/ships/ropax.yaml``, 100 wave components). The same sea with Tz 6.0 s (waves much
shorter than the ship, peak encounter period near 0.3 T_phi) leaves the roll decaying from the
initial heel. Measured at the training fidelity before it kept the waterline rows and the
wave grid: 0.5 deg in both cases (``docs/fidelity.md``).
"""

from __future__ import annotations

import dataclasses
import math

import gymnasium as gym
import numpy as np
import pytest

import ship_env  # noqa: F401  (registers the envs)
from physics.config import load
from physics.config.scenario import ScenarioConfig
from ship_env.config import TRAINING_FIDELITY

DURATION = 1200.0  # s


def _max_roll(scenario: ScenarioConfig, seed: int) -> tuple[float, float]:
    """(max |roll| over the first 100 s, over DURATION) [deg] of an episode at zero action."""
    env = gym.make("ShipPropulsion-v0", scenario=scenario, max_episode_steps=100_000)
    env.reset(seed=seed)
    assert env.unwrapped._batch.scenario.fidelity == TRAINING_FIDELITY
    zero = np.zeros(env.action_space.shape, np.float32)
    n = int(DURATION / env.unwrapped.plant_facts.control_interval)
    early = peak = 0.0
    for k in range(n):
        _, _, terminated, _, info = env.step(zero)
        assert not terminated, info["status"]
        r = abs(math.degrees(info["roll"]))
        peak = max(peak, r)
        if (k + 1) * env.unwrapped.plant_facts.control_interval <= 100.0:
            early = peak
    return early, peak


@pytest.fixture(scope="module")
def scenario() -> ScenarioConfig:
    return load(ScenarioConfig, "scenarios/parametric_roll.yaml")


@pytest.mark.parametrize("seed", [0, 1])
def test_parametric_roll_grows(scenario, seed):
    early, peak = _max_roll(scenario, seed)
    assert early < 3.0          # it grows from the small initial heel ...
    assert peak >= 15.0         # ... to the seed's large roll


def test_detuned_sea_has_none(scenario):
    detuned = dataclasses.replace(scenario, sea_state=dataclasses.replace(scenario.sea_state,
                                                                          tz=6.0))
    for seed in (0, 1):
        assert _max_roll(detuned, seed)[1] < 3.0


def test_the_demo_runs_its_parametric_roll_case_where_it_develops():
    """``shipsim demo``'s default fidelity for the parametric-roll scenario: the roll grows
    (it decayed at the half mesh the demo used before, 0.5 deg)."""
    from physics.plant.simulator import Simulator
    from shipsim.commands.demo import RUNS, demo_fidelity
    from shipsim.commands.simulate import derive_scenario

    duration = dict(RUNS)["scenarios/parametric_roll.yaml"]
    sc = derive_scenario("scenarios/parametric_roll.yaml", duration=duration, seed=1,
                         **demo_fidelity())
    ds = Simulator(sc).run()
    assert float(np.abs(ds["roll"].values).max()) >= 15.0
