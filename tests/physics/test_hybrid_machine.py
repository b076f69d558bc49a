"""PTO/PTI shaft machine: each limit, the efficiency in both directions, the kernel vs a slow
reference, and the hotel load through the PTOs."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from physics.config import ConfigError, from_mapping, load, to_mapping
from physics.config.propulsion import HotelLoadConfig, PropulsionConfig, ShaftMachineConfig
from physics.constants import RPM
from physics.hybrid import battery_kernels as bk
from physics.hybrid import build_hybrid_params, build_machine_params, initial_battery_state
from physics.hybrid import hybrid_kernels as hk
from physics.hybrid import machine_kernels as mk


@pytest.fixture(scope="module")
def cfg():
    return load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")


def ref_limit(m, w):
    aw = abs(w)
    r = min(max((aw / RPM - m.min_speed_rpm) / (m.full_torque_speed_rpm - m.min_speed_rpm), 0),
            1)
    return min(m.rated_torque * r, m.rated_power / aw if aw > 0 else math.inf)


def test_limit_kernel_matches_reference(cfg):
    p = build_machine_params(cfg.machine)
    for rpm in np.linspace(-2000, 2000, 4001):
        q, _ = mk.machine_torque_limit(p, rpm * RPM)
        assert q == pytest.approx(ref_limit(cfg.machine, rpm * RPM), rel=1e-12, abs=1e-9)


def test_torque_limit(cfg):
    p = build_machine_params(cfg.machine)
    q, flag = mk.machine_torque_limit(p, 1000 * RPM)  # 11.5 kN m x 105 rad/s = 1.2 MW < 1.8 MW
    assert q == cfg.machine.rated_torque and flag == mk.FLAG_TORQUE


def test_power_limit(cfg):
    p = build_machine_params(cfg.machine)
    q, flag = mk.machine_torque_limit(p, 1500 * RPM)
    assert flag == mk.FLAG_POWER
    assert q * 1500 * RPM == pytest.approx(cfg.machine.rated_power, rel=1e-12)
    q, flag = mk.machine_torque_limit(p, -1800 * RPM)  # either direction of rotation
    assert flag == mk.FLAG_POWER and q * 1800 * RPM == pytest.approx(1.8e6, rel=1e-12)


def test_speed_dependent_limit(cfg):
    p = build_machine_params(cfg.machine)
    q, flag = mk.machine_torque_limit(p, 600 * RPM)  # 1/3 of the ramp 450 -> 900 rpm
    assert flag == mk.FLAG_SPEED and q == pytest.approx(cfg.machine.rated_torque / 3, rel=1e-12)
    for rpm in (0.0, 200.0, 450.0):
        assert mk.machine_torque_limit(p, rpm * RPM)[0] == 0.0


def test_efficiency_in_both_directions(cfg):
    p = build_machine_params(cfg.machine)
    w = 1200 * RPM
    assert mk.machine_electric_power(p, 5000.0, w) == pytest.approx(5000 * w / 0.95, rel=1e-14)
    assert mk.machine_electric_power(p, -5000.0, w) == pytest.approx(-5000 * w * 0.95,
                                                                     rel=1e-14)
    # a machine driven backwards as a motor is still a motor (P_mech > 0)
    assert mk.machine_electric_power(p, -5000.0, -w) > 0


def _eval(params, soc, speeds, cmds):
    st = np.array([soc, 0.0, 0.0])
    q = np.zeros(2)
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(hk.N_OUTPUTS)
    hk.hybrid_derivatives(params, st, np.asarray(speeds, float), np.asarray(cmds, float), q, ds,
                          out)
    return q, ds, out


def test_machine_limits_are_reported_as_curtailment(cfg):
    c = dataclasses.replace(cfg, hotel=HotelLoadConfig(power=0.0))
    params = build_hybrid_params(c.machine, c.battery, c.hotel)
    q, _, out = _eval(params, 0.6, [1000 * RPM, 600 * RPM], [2e4, -2e4])
    assert q[0] == cfg.machine.rated_torque and q[1] == pytest.approx(-11500 / 3)
    assert out[hk.O_FLAGS] == mk.FLAG_TORQUE and out[hk.O_FLAGS + 1] == mk.FLAG_SPEED
    np.testing.assert_allclose(out[hk.O_CURTAILMENT:hk.O_CURTAILMENT + 2],
                               [2e4 - 11500, -2e4 + 11500 / 3], rtol=1e-12)
    q, _, out = _eval(params, 0.6, [1500 * RPM, 1500 * RPM], [1000.0, -1000.0])
    assert np.all(out[hk.O_FLAGS:hk.O_FLAGS + 2] == 0) and np.all(
        out[hk.O_CURTAILMENT:hk.O_CURTAILMENT + 2] == 0)


def test_hotel_load_through_pto_or_battery(cfg):
    w = np.array([1500 * RPM, 1480 * RPM])
    pto = build_hybrid_params(cfg.machine, cfg.battery, HotelLoadConfig(power=1e6,
                                                                         through_pto=True))
    q, _, out = _eval(pto, 0.6, w, [0.0, 0.0])
    np.testing.assert_allclose(q, -0.5e6 / (0.95 * w), rtol=1e-12)
    assert out[hk.O_BATTERY_POWER] == pytest.approx(0.0, abs=1e-6)
    batt = build_hybrid_params(cfg.machine, cfg.battery, HotelLoadConfig(power=1e6,
                                                                          through_pto=False))
    q, _, out = _eval(batt, 0.6, w, [0.0, 0.0])
    assert np.all(q == 0) and out[hk.O_BATTERY_POWER] == pytest.approx(1e6, rel=1e-12)
    # empty battery, hotel on the battery: the load is reported unserved, not silently dropped
    q, ds, out = _eval(batt, cfg.battery.soc_min, w, [0.0, 0.0])
    assert out[hk.O_HOTEL_UNSERVED] == pytest.approx(1e6) and out[hk.O_BATTERY_POWER] == 0.0
    assert ds[bk.S_SOC] == 0.0
    st = initial_battery_state(cfg.battery)
    assert st[bk.S_SOC] == cfg.battery.initial_soc


def test_bad_machine_config_is_refused(cfg):
    m = to_mapping(cfg.machine)
    with pytest.raises(ConfigError, match="full_torque_speed_rpm.*min_speed_rpm"):
        from_mapping(ShaftMachineConfig, m | {"full_torque_speed_rpm": 300.0})
    with pytest.raises(ConfigError, match="rated_power.*-1.*\\[W\\]"):
        from_mapping(ShaftMachineConfig, m | {"rated_power": -1.0})
    with pytest.raises(ConfigError, match="efficiency_motor.*1.1"):
        from_mapping(ShaftMachineConfig, m | {"efficiency_motor": 1.1})
