"""The cold start's split compilation (physics.plant.precompile).

The slow test compiles the environment kernels from an empty numba cache in a new process, with
the split, and checks that the plant step compiled none of the callees again: each callee the
split compiled has exactly one compiled version in the process, and it is the split's (a
signature that differed from the plant step's call would leave a second one, or another one).
"""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.plant import precompile as P
from physics.plant.model import PlantBuilder
from physics.plant.settling import settle
from ship_env.config import TRAINING_FIDELITY

CHILD = """
import json, numpy as np, gymnasium as gym, ship_env
from physics.plant import precompile as P
from physics.seakeeping.dynamics_kernels import rhs
env = gym.make('ShipPropulsion-v0'); env.reset(seed=0)
env.step(np.zeros(env.action_space.shape, np.float32))
b = env.unwrapped._batch.plant.builder
ship = b.ship_arrays(b.sea(0))
rows = [('rhs', [str(s) for s in rhs.signatures], str(P.rhs_signature(b, ship)),
         sum(rhs.stats.cache_misses.values()))]
for d, sig in P.propulsion_jobs(b, ship):
    rows.append((d.py_func.__name__, [str(s) for s in d.signatures], str(tuple(sig)), 0))
print(json.dumps(rows))
"""


@pytest.mark.slow
def test_cold_start_split_compiles_each_callee_once(tmp_path):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path), "SHIPSIM_PARALLEL_COMPILE": "1"}
    p = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True,
                       check=True, timeout=900)
    rows = json.loads(p.stdout.strip().splitlines()[-1])
    for name, compiled, expected, _misses in rows:
        assert compiled == [expected], name
    # rhs came from the helper's cache entry, not from a compilation in this process
    assert rows[0][3] == 0
    assert "compiling the environment kernels" in p.stderr


@pytest.fixture(scope="module")
def head_scenario():
    """Head seas at the environments' default fidelity (compiled in every test session)."""
    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    return dataclasses.replace(sc, fidelity=TRAINING_FIDELITY)


def _builder(scenario):
    return PlantBuilder(scenario)


def test_nothing_to_do_when_the_plant_step_is_cached(head_scenario, monkeypatch):
    """Once the plant step is compiled (here by a settling), no helper is started."""
    def refuse(*_a, **_k):
        raise AssertionError("no helper process expected")

    b = _builder(head_scenario)
    settle(b, 1.0)                   # compiles (or loads) the plant step, whatever ran before
    monkeypatch.setattr(P, "_helper_command", refuse)
    assert P.precompile(b) is False


def test_switched_off_by_the_environment(head_scenario, monkeypatch):
    monkeypatch.setattr(P, "is_cached", lambda _k: False)
    monkeypatch.setenv(P.ENV_SWITCH, "0")
    assert P.precompile(_builder(head_scenario)) is False


def test_a_failed_helper_warns_and_the_plant_still_runs(head_scenario, monkeypatch):
    """A helper that fails leaves its kernels to this process (here loaded from the cache)."""
    monkeypatch.setattr(P, "is_cached", lambda _k: False)
    monkeypatch.setenv(P.ENV_SWITCH, "1")
    monkeypatch.setattr(P.os, "cpu_count", lambda: 2)
    monkeypatch.setattr(P, "_helper_command",
                        lambda path: [sys.executable, "-c", "import sys; sys.exit(3)"])
    b = _builder(head_scenario)
    with pytest.warns(RuntimeWarning, match="exit 3"):
        assert P.precompile(b) is True
        start = settle(b, 2.0)          # settling asks again (the cache is "cold" here)
    assert np.all(np.isfinite(start.state))


def test_the_helper_reads_the_scenario_as_plain_data(head_scenario, tmp_path):
    """The scenario goes to the helper as JSON and comes back equal."""
    from physics.config.base import from_mapping, to_mapping
    from physics.config.scenario import ScenarioConfig

    path = tmp_path / "scenario.json"
    path.write_text(json.dumps(to_mapping(head_scenario)))
    assert from_mapping(ScenarioConfig, json.loads(path.read_text())) == head_scenario


def test_a_helper_that_outlasts_the_timeout_is_stopped(head_scenario, monkeypatch):
    monkeypatch.setattr(P, "is_cached", lambda _k: False)
    monkeypatch.setenv(P.ENV_SWITCH, "1")
    monkeypatch.setattr(P.os, "cpu_count", lambda: 2)
    monkeypatch.setattr(P, "HELPER_TIMEOUT", 0.5)
    monkeypatch.setattr(P, "_helper_command",
                        lambda path: [sys.executable, "-c", "import time; time.sleep(60)"])
    b = _builder(head_scenario)
    with pytest.warns(RuntimeWarning, match="timed out"):
        assert P.precompile(b) is True


def test_a_scenario_that_is_not_json_falls_back_to_one_process(head_scenario, monkeypatch):
    def refuse(*_a, **_k):
        raise TypeError("not serialisable")

    b = _builder(head_scenario)
    monkeypatch.setattr(P, "is_cached", lambda _k: False)
    monkeypatch.setenv(P.ENV_SWITCH, "1")
    monkeypatch.setattr(P.os, "cpu_count", lambda: 2)
    monkeypatch.setattr(P.json, "dumps", refuse)
    with pytest.warns(RuntimeWarning, match="as JSON"):
        assert P.precompile(b) is False
