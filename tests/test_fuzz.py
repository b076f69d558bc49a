"""Fuzzing configs, plants and actions: a named error or a finite, physical result.

Hypothesis mutates the shipped head-seas scenario (one to three of its numbers, lists and
switches replaced by extreme, wrong-typed or scaled values) and the actions given to the env.
Every outcome must be one of

- a :class:`physics.config.ConfigError` naming the key (message bounded in length),
- another named error of the documented kinds (ValueError, MemoryError, FileNotFoundError)
  with a message,
- a result whose every recorded value is finite, with a stop reason the plant defines;
- for actions: a non-finite entry refused by name, an out-of-range one clipped (and said so).

The examples are drawn deterministically (``derandomize``: the same cases on every run, as
CI needs); their counts keep the module to well under a minute on the project's 2-core
machine.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from physics.config import ConfigError
from physics.config.base import MAX_MESSAGE, from_mapping, to_mapping
from physics.config.loader import load
from physics.config.scenario import ScenarioConfig

BASE = to_mapping(load(ScenarioConfig, "scenarios/head_hs6.5.yaml"))


def _leaves(node, path=()):
    """Paths of the numbers and booleans of a mapping (list elements included)."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, (*path, i))
    elif isinstance(node, bool | int | float):
        yield path


LEAVES = sorted(_leaves(BASE), key=str)

EXTREMES = st.sampled_from([0, -1, 1e-12, -1e-12, 1e12, 1e308, -1e308, 2**64, -(2**80), True,
                            False, "12", "", None, [], {}, [1.0, 2.0], float("nan"),
                            float("inf")])
SCALES = st.sampled_from([0.0, 0.01, 0.5, 0.9, 1.1, 2.0, 10.0, -1.0, 1e6])
NEAR = st.sampled_from([0.25, 0.5, 0.8, 1.25, 2.0, 4.0])
"""Scales of the plant mutants: mostly valid configs, so that most examples run the plant."""
PLANT_LEAVES = [p for p in LEAVES if p[:2] not in (("ship", "hull"), ("ship", "hydro"))]
"""The hull form and the BEM settings key the hydrodynamic database: mutants of them would
only meet the (named) missing-database error."""


def _set(data, path, value):
    node = data
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value


def _get(data, path):
    for k in path:
        data = data[k]
    return data


@st.composite
def mutated(draw, plant=False):
    """A deep copy of the scenario mapping with 1-3 leaves changed."""
    data = copy.deepcopy(BASE)
    leaves = PLANT_LEAVES if plant else LEAVES
    for path in draw(st.lists(st.sampled_from(leaves), min_size=1, max_size=3, unique=True)):
        old = _get(data, path)
        if plant or draw(st.booleans()):
            value = old if isinstance(old, bool) else old * draw(NEAR if plant else SCALES)
            if isinstance(old, int) and not isinstance(old, bool):
                value = int(value)
        else:
            value = draw(EXTREMES)
        _set(data, path, value)
    return data


def _load(data):
    """The config, or None after checking the ConfigError is named and bounded."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)      # steep-sea warnings are fine
            return from_mapping(ScenarioConfig, data)
    except ConfigError as exc:
        msg = str(exc)
        # the key, or (a constraint between fields) the fields named in the message
        assert exc.key or re.search(r"[a-z_]+(\.[a-z_]+)* = ", msg), msg
        assert len(msg) <= MAX_MESSAGE + 200, len(msg)
        return None


@settings(max_examples=300, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(mutated())
def test_config_mutants_are_refused_by_name_or_valid(data):
    cfg = _load(data)
    if cfg is not None:
        assert math.isfinite(cfg.speed_kn) and cfg.duration > 0


def _finite_result(ds):
    from physics.plant.layout import STATUS_NAMES

    reason = ds.attrs["stop_reason"]
    assert reason == "completed" or reason in STATUS_NAMES, reason
    for name, var in ds.data_vars.items():
        assert np.all(np.isfinite(var.values)), (name, reason)


@settings(max_examples=30, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(mutated(plant=True))
def test_plant_mutants_run_finite_or_stop_by_name(data):
    from physics.plant.simulator import Simulator
    from ship_env.batch import TRAINING_FIDELITY

    cfg = _load(data)
    if cfg is None:
        return
    sc = dataclasses.replace(cfg, fidelity=TRAINING_FIDELITY)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            ds = Simulator(sc).run(5.0, settle=0.0)
    except (ValueError, MemoryError, FileNotFoundError) as exc:
        assert str(exc)
        return
    _finite_result(ds)


_ENV = {}


def _env():
    import gymnasium

    import ship_env  # noqa: F401

    if "env" not in _ENV:
        _ENV["env"] = gymnasium.make(
            "ShipPropulsion-v0", scenario="scenarios/head_hs6.5.yaml", action_mode="both",
            settle=10.0, fidelity={"mesh_scale": 0.3, "n_components": 10,
                                   "engine_model": "mean_value", "motion_dt": 0.5,
                                   "propulsion_substeps": 5})
    return _ENV["env"]


ACTION_VALUES = st.one_of(st.floats(-1.0, 1.0), st.floats(allow_nan=True, allow_infinity=True),
                          st.sampled_from([-1.0, 1.0, 1.0000001, -1e30, 0.0]))


@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1), st.lists(st.lists(ACTION_VALUES, min_size=4, max_size=4),
                                           min_size=1, max_size=6))
def test_actions_give_a_named_error_or_a_finite_step(seed, actions):
    env = _env()
    obs, _ = env.reset(seed=seed)
    for a in actions:
        a = np.asarray(a, np.float64)
        if not np.all(np.isfinite(a)):
            with pytest.raises(ValueError, match="action"):
                env.step(a)
            continue
        obs, reward, terminated, truncated, info = env.step(a)
        # out-of-range entries are clipped, as documented, and said so
        assert bool(info["action_clipped"]) == bool(np.any(np.abs(a) > 1.0))
        assert np.all(np.isfinite(obs)) and math.isfinite(reward)
        assert all(math.isfinite(v) for v in info.values()
                   if isinstance(v, float | np.floating))
        if terminated:
            break
