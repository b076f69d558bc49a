"""Hybrid system: randomized properties of ``hybrid_derivatives`` (bus balance, torque, power and
battery limits never exceeded, curtailment consistent with the request) over a few thousand
states, and the report of the hotel share that falls on the battery below the minimum speed."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from physics.config import load
from physics.config.propulsion import HotelLoadConfig, PropulsionConfig
from physics.constants import RPM
from physics.hybrid import battery_kernels as bk
from physics.hybrid import build_hybrid_params
from physics.hybrid import hybrid_kernels as hk
from physics.hybrid import machine_kernels as mk

TOL = 1e-9  # relative tolerance of the balances (round-off is ~1e-15)


@pytest.fixture(scope="module")
def cfg():
    return load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")


def _batteries(cfg):
    """The shipped battery, one whose power ratings bind, one whose circuit limit binds."""
    b = cfg.battery
    return {
        "shipped": b,
        "small rating": dataclasses.replace(b, max_discharge_power=1.5e6, max_charge_power=1.0e6),
        # V^2 / (4 R) = 0.81 .. 1.21 MW: the 0.9 V^2 / (4 R) circuit limit is below the rating
        "high resistance": dataclasses.replace(b, internal_resistance=0.25),
    }


def _random_state(rng, cfg, b):
    m = cfg.machine
    band = rng.integers(3)
    if band == 0:  # in and around the lower SOC band (incl. slightly below the limit)
        soc = rng.uniform(b.soc_min - 0.005, b.soc_min + 1.5 * b.soc_band)
    elif band == 1:  # in and around the upper band
        soc = rng.uniform(b.soc_max - 1.5 * b.soc_band, b.soc_max + 0.005)
    else:
        soc = rng.uniform(b.soc_min, b.soc_max)
    speeds = np.empty(2)
    for s in range(2):
        kind = rng.integers(4)
        if kind == 0:  # at or below the minimum speed, either direction
            speeds[s] = rng.uniform(-1.0, 1.0) * m.min_speed_rpm * RPM
        elif kind == 1:
            speeds[s] = 0.0 if rng.random() < 0.3 else m.min_speed_rpm * RPM
        else:  # the ramp and the full range, either direction
            speeds[s] = rng.choice([-1.0, 1.0]) * rng.uniform(m.min_speed_rpm, 1800.0) * RPM
    cmds = rng.uniform(-1.5, 1.5, 2) * m.rated_torque  # mixed PTO / PTI
    if rng.random() < 0.2:
        cmds[rng.integers(2)] = 0.0
    hotel = rng.uniform(0.0, 1.5e6) if rng.random() < 0.7 else 0.0
    through_pto = bool(rng.random() < 0.5)
    return soc, speeds, cmds, hotel, through_pto


def test_bus_balance_and_limits_hold_for_random_states(cfg):
    m = cfg.machine
    rng = np.random.default_rng(2024)
    batteries = _batteries(cfg)
    bases = {k: build_hybrid_params(m, b) for k, b in batteries.items()}
    names = list(bases)
    mp = next(iter(bases.values()))[hk.H_MACHINE:hk.H_MACHINE + mk.N_PARAMS]
    w_min = m.min_speed_rpm * RPM
    q = np.zeros(2)
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(hk.N_OUTPUTS)
    seen = {"unserved": 0, "discharge curtailed": 0, "charge curtailed": 0, "hotel flag": 0,
            "below min speed": 0}
    n = 4000
    for i in range(n):
        name = names[i % len(names)]
        battery = batteries[name]
        soc, speeds, cmds, hotel, through_pto = _random_state(rng, cfg, battery)
        params = bases[name].copy()
        params[hk.H_HOTEL_POWER] = hotel
        params[hk.H_HOTEL_THROUGH_PTO] = 1.0 if through_pto else 0.0
        bp = params[hk.H_BATTERY:hk.H_BATTERY + bk.N_PARAMS]
        st = np.array([soc, 0.0, 0.0])
        hk.hybrid_derivatives(params, st, speeds, cmds, q, ds, out)
        ctx = (name, soc, speeds.tolist(), cmds.tolist(), hotel, through_pto)

        pe = out[hk.O_ELECTRIC_POWER:hk.O_ELECTRIC_POWER + 2]
        p_batt = out[hk.O_BATTERY_POWER]
        unserved = out[hk.O_HOTEL_UNSERVED]
        scale = abs(pe[0]) + abs(pe[1]) + hotel + abs(p_batt) + 1.0
        # bus balance: machines + hotel - unserved = battery terminal power
        assert abs(pe[0] + pe[1] + hotel - unserved - p_batt) <= TOL * scale, ctx
        # the battery integrates exactly that power
        assert ds[bk.S_TERMINAL_ENERGY] == pytest.approx(p_batt, rel=1e-12, abs=1e-9), ctx
        assert unserved >= 0.0, ctx

        # battery limits: never beyond the SOC-dependent limits, the ratings or the circuit
        p_dis, p_ch = out[hk.O_DISCHARGE_LIMIT], out[hk.O_CHARGE_LIMIT]
        v = bk.open_circuit_voltage(bp, soc)
        p_circuit = v * v / (4.0 * battery.internal_resistance)
        assert 0.0 <= p_dis <= min(battery.max_discharge_power, 0.9 * p_circuit) * (1 + 1e-12)
        assert 0.0 <= p_ch <= battery.max_charge_power
        assert -p_ch * (1 + TOL) - 1e-6 <= p_batt <= p_dis * (1 + TOL) + 1e-6, ctx
        if soc <= battery.soc_min:
            assert p_dis == 0.0 and p_batt <= 1e-6, ctx
        if soc >= battery.soc_max:
            assert p_ch == 0.0 and p_batt >= -1e-6, ctx
        # unserved power is hotel load only, and (beyond round-off: the scaled bus can land an
        # ulp above the limit) only once every motor is curtailed to nothing, at the limit
        assert unserved <= hotel + TOL * scale, ctx
        if unserved > TOL * scale:
            seen["unserved"] += 1
            assert p_batt == pytest.approx(p_dis, rel=TOL, abs=1e-6), ctx
            assert np.all(pe <= TOL * scale), ctx
        # the SOC moves the right way
        assert (ds[bk.S_SOC] <= 0.0) if p_batt >= 0.0 else (ds[bk.S_SOC] > 0.0), ctx

        for s in range(2):
            w = speeds[s]
            q_req = out[hk.O_TORQUE_REQUEST + s]
            q_out = q[s]
            flags = int(out[hk.O_FLAGS + s])
            q_lim, _ = mk.machine_torque_limit(mp, w)
            # machine limits: torque (with the speed ramp) and power
            assert abs(q_out) <= q_lim * (1 + 1e-12) + 1e-9, ctx
            assert abs(q_out * w) <= m.rated_power * (1 + 1e-12), ctx
            assert abs(q_out) <= m.rated_torque * (1 + 1e-12), ctx
            if abs(w) <= w_min:
                seen["below min speed"] += 1
                assert q_out == 0.0, ctx
            # delivered torque: the request clipped and scaled, never beyond it or reversed
            assert q_out * q_req >= 0.0 and abs(q_out) <= abs(q_req) * (1 + 1e-12), ctx
            assert out[hk.O_TORQUE + s] == q_out, ctx
            assert out[hk.O_CURTAILMENT + s] == pytest.approx(q_req - q_out, abs=1e-9), ctx
            # the request is the command plus this side's hotel share (none at or below w_min)
            share = 0.0
            if through_pto and hotel > 0.0 and abs(w) > w_min:
                share = -0.5 * hotel / (m.efficiency_generator * w)
            assert q_req == pytest.approx(cmds[s] + share, rel=1e-12, abs=1e-9), ctx
            # electric power of the delivered torque
            assert pe[s] == pytest.approx(mk.machine_electric_power(mp, q_out, w), rel=1e-12,
                                          abs=1e-9), ctx
            # a curtailed torque carries a flag
            if abs(q_out) < abs(q_req) * (1 - 1e-12):
                assert flags & ~int(hk.FLAG_HOTEL_TO_BATTERY), ctx
            if flags & (int(hk.FLAG_DISCHARGE_POWER) | int(hk.FLAG_SOC_LOW)):
                seen["discharge curtailed"] += 1
            if flags & (int(hk.FLAG_CHARGE_POWER) | int(hk.FLAG_SOC_HIGH)):
                seen["charge curtailed"] += 1
            # the hotel share that falls on the battery is reported, and only then
            hotel_flag = bool(flags & int(hk.FLAG_HOTEL_TO_BATTERY))
            assert hotel_flag == (through_pto and hotel > 0.0 and abs(w) <= w_min), ctx
            seen["hotel flag"] += hotel_flag
    # the random states really reach every branch
    assert all(v > 20 for v in seen.values()), seen


def test_hotel_share_below_min_speed_falls_on_the_battery_and_is_reported(cfg):
    m = cfg.machine
    params = build_hybrid_params(m, cfg.battery, HotelLoadConfig(power=1.0e6, through_pto=True))
    q = np.zeros(2)
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(hk.N_OUTPUTS)
    w = np.array([1500.0 * RPM, 300.0 * RPM])  # starboard below its 450 rpm minimum
    hk.hybrid_derivatives(params, np.array([0.6, 0.0, 0.0]), w, np.zeros(2), q, ds, out)
    # port generates its half, starboard none: the other half comes from the battery
    assert q[0] == pytest.approx(-0.5e6 / (m.efficiency_generator * w[0]), rel=1e-12)
    assert q[1] == 0.0
    assert out[hk.O_BATTERY_POWER] == pytest.approx(0.5e6, rel=1e-9)
    assert out[hk.O_FLAGS] == 0.0
    assert out[hk.O_FLAGS + 1] == hk.FLAG_HOTEL_TO_BATTERY
    assert out[hk.O_HOTEL_UNSERVED] == 0.0
    # both sides stopped: the whole hotel load on the battery, both flagged
    hk.hybrid_derivatives(params, np.array([0.6, 0.0, 0.0]), np.zeros(2), np.zeros(2), q, ds, out)
    assert out[hk.O_BATTERY_POWER] == pytest.approx(1.0e6, rel=1e-9)
    assert np.all(out[hk.O_FLAGS:hk.O_FLAGS + 2] == hk.FLAG_HOTEL_TO_BATTERY)
    # hotel on the battery by design: not a reallocation, no flag
    batt = build_hybrid_params(m, cfg.battery, HotelLoadConfig(power=1.0e6, through_pto=False))
    hk.hybrid_derivatives(batt, np.array([0.6, 0.0, 0.0]), w, np.zeros(2), q, ds, out)
    assert np.all(out[hk.O_FLAGS:hk.O_FLAGS + 2] == 0.0)


def test_shipped_plant_sets_the_hotel_flag_only_below_the_minimum_speed(cfg):
    """The reference plant carries its 1 MW hotel load through the PTOs: at the machine
    speeds of sailing (above 450 rpm) the flag is never set; below, on that side only."""
    assert cfg.hotel.through_pto and cfg.hotel.power > 0.0
    params = build_hybrid_params(cfg.machine, cfg.battery, cfg.hotel)
    q = np.zeros(2)
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(hk.N_OUTPUTS)
    for rpm, flagged in ((0.0, True), (200.0, True), (460.0, False), (1500.0, False)):
        w = np.array([rpm, 1500.0]) * RPM
        hk.hybrid_derivatives(params, np.array([0.6, 0.0, 0.0]), w, np.array([5e3, -5e3]), q, ds,
                              out)
        assert bool(int(out[hk.O_FLAGS]) & int(hk.FLAG_HOTEL_TO_BATTERY)) == flagged
        assert not int(out[hk.O_FLAGS + 1]) & int(hk.FLAG_HOTEL_TO_BATTERY)


@pytest.mark.parametrize("through_pto", [True, False])
def test_command_range_is_the_uncurtailed_range_of_both_machines(cfg, through_pto):
    """``command_range``: both machines commanded alike at its bound are not curtailed (the
    delivered torque is the request, no flag), 1 % beyond it they are, at random speeds above
    the full-torque speed and random SOC, with the shipped and a small battery."""
    rng = np.random.default_rng(5)
    q = np.zeros(2)
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(hk.N_OUTPUTS)
    hotel = HotelLoadConfig(power=1.0e6, through_pto=through_pto)
    for b in (cfg.battery, _batteries(cfg)["small rating"]):
        params = build_hybrid_params(cfg.machine, b, hotel)
        for _ in range(300):
            w = rng.uniform(950.0, 1650.0) * RPM
            soc = rng.uniform(0.25, 0.85)
            low, high = hk.command_range(params, w, soc)
            assert low <= 0.0 <= high
            speeds = np.array([w, w])
            state = np.array([soc, 0.0, 0.0])
            for bound in (low, high):
                if bound == 0.0:
                    continue
                inside = (1.0 - 1e-9) * bound          # the bound itself, less round-off
                hk.hybrid_derivatives(params, state, speeds, np.array([inside, inside]), q, ds,
                                      out)
                assert np.all(out[hk.O_FLAGS:hk.O_FLAGS + 2] == 0.0)
                np.testing.assert_allclose(q, out[hk.O_TORQUE_REQUEST:hk.O_TORQUE_REQUEST + 2],
                                           rtol=1e-9)
                beyond = 1.01 * bound
                hk.hybrid_derivatives(params, state, speeds, np.array([beyond, beyond]), q, ds,
                                      out)
                assert np.all(np.abs(out[hk.O_CURTAILMENT:hk.O_CURTAILMENT + 2]) > 0.0)


def test_fraction_commands_are_never_curtailed_for_random_states(cfg):
    """``COMMAND_FRACTION`` mode: commands in [-1, 1] are that fraction of ``command_range`` at
    each side's speed and the SOC, and add no curtailment (to the range's 1e-9 round-off
    margin) to what a zero command has, over random forward speeds (incl. at and below the
    minimum speed), SOC (incl. the bands and slightly beyond the limits), mixed PTO / PTI
    fractions, hotel loads and the three batteries (ratings or the circuit binding). A zero
    command is curtailed only where the hotel share alone exceeds the machine's limit (machine
    speed below ~720 rpm with the 1 MW hotel load on the ramp of its torque limit)."""
    m = cfg.machine
    rng = np.random.default_rng(77)
    batteries = _batteries(cfg)
    names = list(batteries)
    q = np.zeros(2)
    ds = np.zeros(bk.N_STATES)
    out = np.zeros(hk.N_OUTPUTS)
    at_bound = uncurtailed = 0
    for i in range(3000):
        name = names[i % len(names)]
        battery = batteries[name]
        soc, speeds, _, hotel, through_pto = _random_state(rng, cfg, battery)
        speeds = np.abs(speeds)                    # the plant's shafts turn forward
        frac = rng.uniform(-1.0, 1.0, 2)
        if rng.random() < 0.3:                     # full actions, either way
            frac = rng.choice([-1.0, 1.0], 2)
        hot = HotelLoadConfig(power=hotel, through_pto=through_pto)
        params = build_hybrid_params(m, battery, hot, command="fraction")
        torque = build_hybrid_params(m, battery, hot)
        st = np.array([soc, 0.0, 0.0])
        out0 = np.zeros(hk.N_OUTPUTS)
        hk.hybrid_derivatives(params, st, speeds, np.zeros(2), q, ds, out0)
        hk.hybrid_derivatives(params, st, speeds, frac, q, ds, out)
        ctx = (name, soc, speeds.tolist(), frac.tolist(), hotel, through_pto)
        for s in range(2):
            low, high = hk.command_range(torque, speeds[s], soc)
            bound = high if frac[s] > 0.0 else -low
            expected = frac[s] * hk.FRACTION_INSIDE * bound
            assert out[hk.O_COMMAND + s] == pytest.approx(expected, rel=1e-15, abs=1e-12), ctx
            zero = abs(out0[hk.O_CURTAILMENT + s])
            assert abs(out[hk.O_CURTAILMENT + s]) <= zero + 1e-7 * m.rated_torque, ctx
            uncurtailed += zero == 0.0
            at_bound += abs(frac[s]) == 1.0 and bound > 0.0 and zero == 0.0
        # the same commands as torques in the torque mode give the same plant
        q_t = np.zeros(2)
        out_t = np.zeros(hk.N_OUTPUTS)
        hk.hybrid_derivatives(torque, st, speeds, out[hk.O_COMMAND:hk.O_COMMAND + 2].copy(),
                              q_t, np.zeros(bk.N_STATES), out_t)
        np.testing.assert_array_equal(q_t, q)
    assert at_bound > 500 and uncurtailed > 4000


def test_unknown_command_mode_is_refused(cfg):
    with pytest.raises(ValueError, match="command = 'power'.*'torque', 'fraction'"):
        build_hybrid_params(cfg.machine, cfg.battery, command="power")
