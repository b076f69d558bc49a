"""Governor kernel against a plain-Python reference; limiters; the seed's tests."""

from __future__ import annotations

import numpy as np
import pytest

from physics.config.base import ConfigError, from_mapping
from physics.config.governor import GovernorConfig
from physics.constants import BAR, RPM
from physics.engine.model import Engine
from physics.engine.scenarios import (
    governor_params_of,
    load_step_test,
    mean_value_error_load_step,
    ramp_test,
)
from physics.governor import kernels as K
from physics.governor.params import build_governor_params, with_gains

RATED = 514.0 * RPM


@pytest.fixture(scope="module")
def gcfg():
    return GovernorConfig(kp=5.0, ki=3.0)


@pytest.fixture(scope="module")
def gp(gcfg):
    return build_governor_params(gcfg, RATED)


def _reference(cfg, state, setpoint, speed, p_ca, dt):
    """Plain-Python governor (the module docstring's four rules)."""
    cmd = min(max(setpoint, cfg.setpoint_min_rpm * RPM), cfg.setpoint_max_rpm * RPM)
    step = cfg.setpoint_rate_rpm_per_s * RPM * dt
    sp = state["sp"] + min(max(cmd - state["sp"], -step), step)
    e = (sp - speed) / RATED
    smoke = float(np.interp(p_ca / BAR, cfg.smoke_charge_air_bar, cfg.smoke_max_rack))
    torque = float(np.interp(speed / RPM, cfg.torque_speed_rpm, cfg.torque_max_rack))
    umax = max(min(cfg.rack_max, smoke, torque), cfg.rack_min)
    u = cfg.kp * e + state["i"]
    integ = state["i"]
    if not ((u >= umax and e > 0) or (u <= cfg.rack_min and e < 0)):
        integ += cfg.ki * e * dt
    integ = min(max(integ, cfg.rack_min), umax)
    rack = min(max(cfg.kp * e + integ, cfg.rack_min), umax)
    return {"sp": sp, "i": integ}, rack, umax


def test_table_lookup_against_interp(gp, gcfg):
    for p_bar in (0.5, 1.0, 1.7, 2.2, 3.9, 4.5, 6.0):
        got = K.table_lookup(gp, K.G_P_SMOKE_X, K.G_P_SMOKE_Y, len(gcfg.smoke_charge_air_bar),
                             p_bar * BAR)
        assert got == pytest.approx(np.interp(p_bar, gcfg.smoke_charge_air_bar,
                                              gcfg.smoke_max_rack), abs=1e-12)


def test_governor_step_against_reference(gp, gcfg):
    rng = np.random.default_rng(7)
    state = np.zeros(K.G_N_STATES)
    out = np.zeros(K.G_N_OUT)
    K.governor_init(gp, state, 0.8 * RATED, 0.5)
    ref = {"sp": 0.8 * RATED, "i": 0.5}
    for _ in range(2000):
        sp = RATED * rng.uniform(0.5, 1.1)
        speed = RATED * rng.uniform(0.6, 1.05)
        p_ca = rng.uniform(0.9e5, 4.5e5)
        dt = rng.uniform(0.005, 0.05)
        K.governor_step(gp, state, sp, speed, p_ca, dt, out)
        ref, rack, umax = _reference(gcfg, ref, sp, speed, p_ca, dt)
        assert out[K.G_OUT_RACK] == pytest.approx(rack, abs=1e-12)
        assert out[K.G_OUT_RACK_MAX] == pytest.approx(umax, abs=1e-12)
        assert state[K.G_S_SP] == pytest.approx(ref["sp"], abs=1e-12)
        assert state[K.G_S_INT] == pytest.approx(ref["i"], abs=1e-12)


def test_anti_windup_leaves_saturation_at_once(gp):
    state = np.zeros(K.G_N_STATES)
    out = np.zeros(K.G_N_OUT)
    K.governor_init(gp, state, 0.6 * RATED, 0.5)
    for _ in range(3000):  # 30 s far below the setpoint with a low charge-air pressure
        K.governor_step(gp, state, RATED, 0.6 * RATED, 1.2e5, 0.01, out)
    assert out[K.G_OUT_SMOKE_ACTIVE] == 1.0
    assert state[K.G_S_INT] <= out[K.G_OUT_RACK_MAX] + 1e-12
    # the speed now overshoots the ramped setpoint: the rack must fall below the limit
    # on the very next step (a wound-up integrator would hold it at the limit)
    limit = out[K.G_OUT_RACK_MAX]
    K.governor_step(gp, state, state[K.G_S_SP], state[K.G_S_SP] + 0.02 * RATED, 1.2e5, 0.01,
                    out)
    assert out[K.G_OUT_RACK] < limit - 0.05


def test_setpoint_rate_limiter(gp, gcfg):
    state = np.zeros(K.G_N_STATES)
    out = np.zeros(K.G_N_OUT)
    K.governor_init(gp, state, 0.7 * RATED, 0.5)
    for _ in range(1000):
        K.governor_step(gp, state, RATED, 0.7 * RATED, 3e5, 0.01, out)
    rate = (out[K.G_OUT_SETPOINT] - 0.7 * RATED) / 10.0 / RPM
    assert rate == pytest.approx(gcfg.setpoint_rate_rpm_per_s, rel=1e-9)


def test_gains_of_the_wrong_sign_are_refused():
    with pytest.raises(ConfigError, match=r"kp.*\[-\].*0 < value"):
        from_mapping(GovernorConfig, {"kp": -2.0, "ki": 1.0}, key="governor")
    with pytest.raises(ConfigError, match=r"ki.*\[1/s\]"):
        from_mapping(GovernorConfig, {"kp": 2.0, "ki": -1.0}, key="governor")
    gp = build_governor_params(GovernorConfig(kp=1.0, ki=1.0), RATED)
    with pytest.raises(ValueError, match="wrong sign"):
        with_gains(gp, -1.0, 1.0)
    with pytest.raises(ValueError, match="wrong sign"):
        with_gains(gp, 1.0, 0.0)


def test_limiter_tables_are_checked():
    with pytest.raises(ConfigError, match="must increase"):
        from_mapping(GovernorConfig, {"kp": 1.0, "ki": 1.0, "smoke_charge_air_bar": [2.0, 1.0],
                                      "smoke_max_rack": [0.5, 0.6]})
    with pytest.raises(ConfigError, match="same length"):
        from_mapping(GovernorConfig, {"kp": 1.0, "ki": 1.0, "torque_speed_rpm": [100.0, 200.0],
                                      "torque_max_rack": [0.5]})


@pytest.mark.parametrize("key, value, message", [
    ("smoke_charge_air_bar", [1.0e5, 2.0e5, 3.0e5, 4.0e5, 5.0e5, 6.0e5],
     r"'governor\.smoke_charge_air_bar\[0\]': out of range: got 100000\.0 \[bar\]; allowed: "
     r"0 < value <= 12 \[bar\]"),
    ("setpoint_max_rpm", 5400.0,
     r"'governor\.setpoint_max_rpm': out of range: got 5400\.0 \[rpm\]; allowed: 0 < value "
     r"<= 4000 \[rpm\]"),
    ("torque_speed_rpm", [1500.0, 3000.0, 4000.0, 4500.0, 5140.0, 5600.0],
     r"'governor\.torque_speed_rpm\[3\]': out of range: got 4500\.0 \[rpm\]"),
])
def test_unit_slips_in_the_governor_are_refused(key, value, message):
    """Pa for bar and x10 speeds are out of range on their own; rad/s speeds are caught
    against the rated speed in the engine config (tests/physics/test_engine_inputs.py)."""
    with pytest.raises(ConfigError, match=message):
        from_mapping(GovernorConfig, {"kp": 1.0, "ki": 1.0, key: value}, key="governor")
    # the defaults pass
    from_mapping(GovernorConfig, {"kp": 1.0, "ki": 1.0}, key="governor")


# ------------------------------------------------------------------ the seed's tests
@pytest.fixture(scope="module")
def cycle():
    return Engine.from_file(model="cycle")


@pytest.fixture(scope="module")
def mean_value():
    return Engine.from_file(model="mean_value")


def test_seed_ramp_test(cycle):
    """+1/3 of the revolutions from reduced load: settles in 2-4 min, overshoot < 2 %."""
    _, m = ramp_test(cycle, governor_params_of(cycle))
    assert m.final_rpm / m.start_rpm == pytest.approx(4.0 / 3.0)
    assert m.overshoot_pct < 2.0
    assert 120.0 <= m.settling_time_s <= 240.0


def test_load_step_with_smoke_limiter(cycle):
    """20 % MCR load step from 50 % MCR against ISO 8528-5 class G2 (and IACS UR M3.2): speed
    dip at most 10 %, back into +-2 % within 5 s (and into +-1 % within 5 s); the smoke limiter
    sets the rack during the turbocharger's lag (measured: 0.29 s, the dip 2.8 %, back into
    +-1 % in 2.7 s)."""
    r, m = load_step_test(cycle, governor_params_of(cycle))
    assert m.dip_pct < 10.0
    assert m.recovery_2pct_s < 5.0
    assert m.recovery_1pct_s < 5.0
    act = r["smoke_limited"] > 0
    assert act.sum() * (r["t"][1] - r["t"][0]) > 0.2
    # the smoke limit is below the mechanical stop while it acts: it visibly cuts the fuel
    assert np.all(r["rack_max"][act] < 1.0)


def test_mean_value_load_step_against_cycle(cycle, mean_value):
    _, _, err = mean_value_error_load_step(cycle, mean_value, governor_params_of(cycle))
    assert err["speed"] < 0.05   # max |n_mv - n_cycle| / n_cycle over the transient
    assert abs(err["dip"]) < 0.05    # relative difference of the peak speed dips
    assert err["p_im"] < 0.05


def test_seed_ramp_test_mean_value(mean_value):
    _, m = ramp_test(mean_value, governor_params_of(mean_value))
    assert m.overshoot_pct < 2.0
    assert 120.0 <= m.settling_time_s <= 240.0


def test_limiter_flags_name_the_limit_that_sets_the_rack(gp):
    """Far below the setpoint the rack saturates: at rated speed and a high charge-air pressure
    on the mechanical stop (neither limiter flagged: the default torque table is 1.0 = the stop
    above 450 rpm), at 300 rpm on the torque limiter (0.75), at a low charge-air pressure on
    the smoke limiter."""
    cases = ((RATED, 4.5e5, 0.0, 0.0), (300 * RPM, 4.5e5, 0.0, 1.0),
             (RATED, 1.2e5, 1.0, 0.0))
    for speed, p_ca, smoke, torque in cases:
        state = np.zeros(K.G_N_STATES)
        out = np.zeros(K.G_N_OUT)
        K.governor_init(gp, state, 1.05 * RATED, 1.0)
        for _ in range(200):
            K.governor_step(gp, state, 1.05 * RATED, speed, p_ca, 0.01, out)
        assert out[K.G_OUT_RACK] == out[K.G_OUT_RACK_MAX]
        assert (out[K.G_OUT_SMOKE_ACTIVE], out[K.G_OUT_TORQUE_ACTIVE]) == (smoke, torque)
