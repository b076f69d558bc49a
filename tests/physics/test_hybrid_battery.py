"""Battery: kernel vs a slow reference, energy bookkeeping over a random 10-minute torque
profile, each SOC and power limit, and refused bad configs."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from physics.config import ConfigError, from_mapping, load, to_mapping
from physics.config.propulsion import BatteryConfig, HotelLoadConfig, PropulsionConfig
from physics.constants import KWH, RPM
from physics.hybrid import battery_kernels as bk
from physics.hybrid import build_battery_params, build_hybrid_params
from physics.hybrid import hybrid_kernels as hk
from physics.hybrid import machine_kernels as mk


@pytest.fixture(scope="module")
def cfg():
    return load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")


def test_kernel_matches_reference(cfg):
    b = cfg.battery
    p = build_battery_params(b)
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(bk.N_OUTPUTS)
    q_cap = b.capacity_kwh * KWH / (0.5 * (b.voltage_empty + b.voltage_full))
    for soc in (0.21, 0.5, 0.89):
        for power in (-2e6, -1.0, 0.0, 1.0, 2.9e6):
            bk.battery_derivatives(p, np.array([soc, 0.0, 0.0]), power, ds, out)
            v = b.voltage_empty + (b.voltage_full - b.voltage_empty) * soc
            r = b.internal_resistance
            i = (v - math.sqrt(v * v - 4 * r * power)) / (2 * r)  # the textbook root
            assert out[bk.O_CURRENT] == pytest.approx(i, rel=1e-9, abs=1e-9)
            assert ds[bk.S_SOC] == pytest.approx(-i / q_cap, rel=1e-9, abs=1e-15)
            assert ds[bk.S_TERMINAL_ENERGY] == pytest.approx(power, rel=1e-9, abs=1e-6)
            assert ds[bk.S_LOSS_ENERGY] == pytest.approx(r * i * i, rel=1e-9, abs=1e-12)
            assert out[bk.O_STORED_ENERGY] == pytest.approx(
                q_cap * (b.voltage_empty * soc + 0.5 * (b.voltage_full - b.voltage_empty)
                         * soc ** 2), rel=1e-12)


def _rk4_battery(params, st, speeds, cmds, dt):
    q = np.zeros(2)
    out = np.zeros(hk.N_OUTPUTS)
    ks = []
    for c in (0.0, 0.5, 0.5, 1.0):
        s = st + c * dt * (ks[-1] if ks else 0.0)
        d = np.zeros(bk.N_STATES)
        hk.hybrid_derivatives(params, s, speeds, cmds, q, d, out)
        ks.append(d)
    return st + dt / 6 * (ks[0] + 2 * ks[1] + 2 * ks[2] + ks[3])


def test_energy_bookkeeping_closes_over_random_ten_minutes(cfg):
    """Energy out of the terminals + losses = stored energy lost, to round-off (1e-9 of the
    throughput), and the terminal-energy state is the time integral of the battery power."""
    params = build_hybrid_params(cfg.machine, cfg.battery, cfg.hotel)
    bp = params[hk.H_BATTERY:hk.H_BATTERY + bk.N_PARAMS]
    rng = np.random.default_rng(42)
    dt = 0.1
    st = np.array([0.55, 0.0, 0.0])
    throughput = 0.0
    energy = 0.0  # integral of the reported battery power P dt
    q_lim = cfg.machine.rated_torque
    out = np.zeros(hk.N_OUTPUTS)
    q = np.zeros(2)
    d = np.zeros(bk.N_STATES)
    b = cfg.battery
    for _ in range(120):  # 120 segments of 5 s = 10 min
        cmds = rng.uniform(-1.3 * q_lim, 1.3 * q_lim, 2)
        speeds = rng.uniform(1300, 1550, 2) * RPM
        for _ in range(50):
            hk.hybrid_derivatives(params, st, speeds, cmds, q, d, out)
            p_now = out[hk.O_BATTERY_POWER]
            # the power is the bus balance of the machines (no hotel load on this bus)
            assert p_now == pytest.approx(out[hk.O_ELECTRIC_POWER] + out[hk.O_ELECTRIC_POWER + 1]
                                          + cfg.hotel.power, rel=1e-12, abs=1e-6)
            # away from the SOC bands nothing depends on the SOC within a segment, so P is
            # constant over the step and P dt is its exact integral
            assert b.soc_min + b.soc_band < st[bk.S_SOC] < b.soc_max - b.soc_band
            throughput += abs(p_now) * dt
            energy += p_now * dt
            st = _rk4_battery(params, st, speeds, cmds, dt)
    e0 = bk.stored_energy(bp, 0.55)
    e1 = bk.stored_energy(bp, st[bk.S_SOC])
    residual = (e0 - e1) - (st[bk.S_TERMINAL_ENERGY] + st[bk.S_LOSS_ENERGY])
    assert throughput > 0.5e9  # the profile really moves energy (> 140 kWh)
    assert st[bk.S_LOSS_ENERGY] > 0
    assert abs(residual) < 1e-9 * throughput
    assert abs(st[bk.S_TERMINAL_ENERGY] - energy) < 1e-9 * throughput
    assert cfg.battery.soc_min <= st[bk.S_SOC] <= cfg.battery.soc_max


def test_power_above_the_circuit_maximum_is_clamped(cfg):
    """Above V_oc^2 / (4 R) the current is held at V_oc / (2 R) and the delivered power at
    V_oc^2 / (4 R), as documented (the plant never asks for it: its limit is 0.9 of that)."""
    p = build_battery_params(cfg.battery)
    r = cfg.battery.internal_resistance
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(bk.N_OUTPUTS)
    for soc in (0.2, 0.6, 0.9):
        st = np.array([soc, 0.0, 0.0])
        v = bk.open_circuit_voltage(p, soc)
        p_max = v * v / (4 * r)
        i_max = v / (2 * r)
        for factor in (1.0 + 1e-9, 1.5, 10.0, 1e6):
            bk.battery_derivatives(p, st, factor * p_max, ds, out)
            assert out[bk.O_CURRENT] == pytest.approx(i_max, rel=1e-12)
            assert out[bk.O_CURRENT] <= i_max * (1 + 1e-12)
            assert out[bk.O_TERMINAL_POWER] == pytest.approx(p_max, rel=1e-12)
            assert ds[bk.S_TERMINAL_ENERGY] == pytest.approx(p_max, rel=1e-12)
            assert ds[bk.S_LOSS_ENERGY] == pytest.approx(r * i_max ** 2, rel=1e-12)
            assert out[bk.O_TERMINAL_VOLTAGE] == pytest.approx(0.5 * v, rel=1e-12)
            assert ds[bk.S_SOC] == pytest.approx(-i_max / p[bk.P_CHARGE_CAPACITY], rel=1e-12)
        # continuous at the maximum: just below it the exact root tends to the same current
        bk.battery_derivatives(p, st, (1.0 - 1e-12) * p_max, ds, out)
        assert out[bk.O_CURRENT] == pytest.approx(i_max, rel=1e-5)
        # the discharge limit keeps the plant at or below 0.9 of the maximum
        lim, _ = bk.discharge_limit(p, soc)
        assert lim <= 0.9 * p_max * (1 + 1e-12)


def _run(params, soc0, speeds, cmds, seconds, dt=0.5):
    st = np.array([soc0, 0.0, 0.0])
    out = np.zeros(hk.N_OUTPUTS)
    q = np.zeros(2)
    d = np.zeros(bk.N_STATES)
    socs = []
    for _ in range(int(seconds / dt)):
        st = _rk4_battery(params, st, speeds, cmds, dt)
        socs.append(st[bk.S_SOC])
    hk.hybrid_derivatives(params, st, speeds, cmds, q, d, out)
    return np.array(socs), q, out


def test_soc_lower_limit_is_respected_and_reported(cfg):
    c = dataclasses.replace(cfg, hotel=HotelLoadConfig(power=0.0))
    params = build_hybrid_params(c.machine, c.battery, c.hotel)
    speeds = np.array([1500.0, 1500.0]) * RPM
    cmds = np.array([11500.0, 11500.0])  # full PTI on both sides
    socs, q, out = _run(params, 0.30, speeds, cmds, 3600.0)
    assert socs.min() >= cfg.battery.soc_min - 1e-9
    assert socs[-1] == pytest.approx(cfg.battery.soc_min, abs=2e-3)
    assert np.all(q < 0.05 * 11500)  # motoring curtailed to (almost) nothing
    for s in range(2):
        assert int(out[hk.O_FLAGS + s]) & int(hk.FLAG_SOC_LOW)
        assert out[hk.O_CURTAILMENT + s] > 0.9 * 11459


def test_soc_upper_limit_is_respected_and_reported(cfg):
    c = dataclasses.replace(cfg, hotel=HotelLoadConfig(power=0.0))
    params = build_hybrid_params(c.machine, c.battery, c.hotel)
    speeds = np.array([1500.0, 1500.0]) * RPM
    cmds = np.array([-11500.0, -11500.0])  # full PTO on both sides
    socs, q, out = _run(params, 0.80, speeds, cmds, 3600.0)
    assert socs.max() <= cfg.battery.soc_max + 1e-9
    assert socs[-1] == pytest.approx(cfg.battery.soc_max, abs=2e-3)
    assert np.all(q > -0.05 * 11500)
    for s in range(2):
        assert int(out[hk.O_FLAGS + s]) & int(hk.FLAG_SOC_HIGH)


def _full_machines(params, cmd):
    q = np.zeros(2)
    d = np.zeros(bk.N_STATES)
    out = np.zeros(hk.N_OUTPUTS)
    speeds = np.array([1500.0, 1500.0]) * RPM
    hk.hybrid_derivatives(params, np.array([0.6, 0, 0]), speeds, np.array([cmd, cmd]), q, d, out)
    return q, out


def test_battery_rated_above_both_machines_never_limits_them(cfg):
    """A battery rated 4 MW either way takes both machines at full rating: 2 x 1.8 MW / 0.95 =
    3.79 MW of discharge, 2 x 1.8 MW x 0.95 = 3.42 MW of charge, with no curtailment."""
    b = dataclasses.replace(cfg.battery, max_charge_power=4.0e6, max_discharge_power=4.0e6)
    params = build_hybrid_params(cfg.machine, b, HotelLoadConfig(power=0.0))
    for cmd, p_bus in ((2e4, 2 * 1.8e6 / 0.95), (-2e4, -2 * 1.8e6 * 0.95)):
        q, out = _full_machines(params, cmd)
        assert out[hk.O_BATTERY_POWER] == pytest.approx(p_bus, rel=1e-9)
        assert np.all(out[hk.O_FLAGS:hk.O_FLAGS + 2] == mk.FLAG_POWER)  # the machines' own


def test_discharge_power_limit(cfg):
    # a discharge rating of 3.0 MW (the shipped one) binds
    b = dataclasses.replace(cfg.battery, max_discharge_power=3.0e6)
    params = build_hybrid_params(cfg.machine, b, HotelLoadConfig(power=0.0))
    q, out = _full_machines(params, 2e4)
    # 2 x 1.8 MW / 0.95 = 3.79 MW requested > 3.0 MW allowed
    assert out[hk.O_BATTERY_POWER] == pytest.approx(3.0e6, rel=1e-9)
    assert np.all(q < 11459) and q[0] == pytest.approx(q[1])
    assert all(int(out[hk.O_FLAGS + s]) & int(hk.FLAG_DISCHARGE_POWER) for s in range(2))


def test_charge_power_limit(cfg):
    # a charge rating of 2.25 MW (the shipped one) binds
    b = dataclasses.replace(cfg.battery, max_charge_power=2.25e6)
    params = build_hybrid_params(cfg.machine, b, HotelLoadConfig(power=0.0))
    q, out = _full_machines(params, -2e4)
    # 2 x 1.8 MW x 0.95 = 3.42 MW offered > 2.25 MW accepted
    assert out[hk.O_BATTERY_POWER] == pytest.approx(-2.25e6, rel=1e-9)
    assert np.all(q > -11459) and q[0] == pytest.approx(q[1])
    assert all(int(out[hk.O_FLAGS + s]) & int(hk.FLAG_CHARGE_POWER) for s in range(2))


@pytest.mark.parametrize("over,match", [
    ({"soc_min": 0.9, "soc_max": 0.2}, "soc_min.*0.9.*below soc_max.*0.2"),
    ({"soc_min": 0.5, "soc_max": 0.5}, "soc_min.*below soc_max"),
    ({"initial_soc": 0.95}, "initial_soc.*0.95"),
    ({"soc_band": 0.2, "soc_min": 0.3, "soc_max": 0.6}, "soc_band"),
    ({"capacity_kwh": -5.0}, "capacity_kwh.*-5.0.*kWh"),
    ({"voltage_full": 800.0}, "voltage_full.*800"),
])
def test_bad_battery_config_is_refused(cfg, over, match):
    with pytest.raises(ConfigError, match=match):
        from_mapping(BatteryConfig, to_mapping(cfg.battery) | over)
