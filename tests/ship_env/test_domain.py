"""Domain randomisation at reset: reproducible by seed, inside its ranges, checked up front."""

from __future__ import annotations

import numpy as np
import pytest

from physics.config import ConfigError
from ship_env.vector import ShipPropulsionVectorEnv

FAST = {"fidelity": {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value"},
        "settle": 10.0}
DOMAIN = {"hs": [2.0, 7.0], "tz": [7.0, 13.0], "heading_deg": [90.0, 180.0],
          "soc": [0.4, 0.8]}
OBS = ["soc", "soc_deviation", "brake_power_port", "roll"]


def _env(n=4, **kw):
    return ShipPropulsionVectorEnv(n, domain=DOMAIN, observations=OBS, **FAST, **kw)


def test_domain_resets_are_reproducible_by_seed_and_inside_the_ranges():
    a, b = _env(), _env()
    oa, ia = a.reset(seed=7)
    ob, ib = b.reset(seed=7)
    np.testing.assert_array_equal(oa, ob)
    np.testing.assert_array_equal(ia["sea_seed"], ib["sea_seed"])
    np.testing.assert_array_equal(ia["hs"], ib["hs"])
    assert np.all((0.4 <= ia["soc"]) & (ia["soc"] <= 0.8)) and len(set(ia["soc"])) == 4
    # the realised Hs (4 std of the components) is near the drawn one, inside the range
    assert np.all((1.5 < ia["hs"]) & (ia["hs"] < 7.5))
    assert np.all(oa[:, 1] == 0.0)             # soc_deviation: the target is the initial SOC
    for _ in range(40):
        oa, *_ = a.step(np.full((4, 2), -1.0))  # full generating: the SOC rises
        ob, *_ = b.step(np.full((4, 2), -1.0))
    np.testing.assert_array_equal(oa, ob)
    assert np.all(oa[:, 1] > 0.0)
    oc, ic = a.reset(seed=8)
    assert not np.array_equal(ic["soc"], ia["soc"])


def test_domain_seas_differ_in_period_and_heading():
    """Two ships with the same Hs draw differ in their seas' periods and headings: their roll
    responses differ (beam seas roll the ship, head seas hardly)."""
    env = _env(8)
    env.reset(seed=3)
    roll = np.zeros(8)
    for _ in range(200):
        obs, *_ = env.step(np.zeros((8, 2)))
        roll = np.maximum(roll, np.abs(obs[:, 3]))
    assert roll.max() > 5.0 * roll.min()


def test_a_steep_domain_is_refused_up_front():
    with pytest.raises(ValueError, match="domain: the steepest draw.*breaking"):
        ShipPropulsionVectorEnv(2, domain={"hs": [2.0, 12.0], "tz": [3.0, 10.0]}, **FAST)
    with pytest.raises(ConfigError, match="hs_range and domain.hs"):
        ShipPropulsionVectorEnv(2, hs_range=[3.0, 5.0], domain={"hs": [2.0, 4.0]}, **FAST)
    with pytest.raises(ConfigError, match="soc"):
        ShipPropulsionVectorEnv(2, domain={"soc": [0.8, 0.4]}, **FAST)
