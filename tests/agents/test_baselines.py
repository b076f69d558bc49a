"""Baseline policies: interface, the high-pass design, and (slow) the peak-shaving figure."""

from __future__ import annotations

import math

import numpy as np
import pytest
from gymnasium import spaces

from agents.baselines import PeakShavingPolicy, PIGovernorPolicy
from agents.baselines.peak_shaving import highpass_coefficients

FAST = {"fidelity": {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value"},
        "settle": 10.0}
NAMES = ("brake_power_port", "brake_power_stbd", "soc")


def test_pi_governor_policy_is_zero_single_and_batched():
    pol = PIGovernorPolicy(spaces.Box(-1, 1, (4,), np.float32))
    a, s = pol.predict(np.ones(20))
    assert a.shape == (4,) and not a.any() and s is None
    a, _ = pol.predict(np.ones((3, 20)))
    assert a.shape == (3, 4) and a.dtype == np.float32


@pytest.mark.parametrize("tau, T", [(10.0, 0.5), (3.0, 0.1), (30.0, 2.0)])
def test_highpass_matches_tustin_formula(tau, T):
    """Bilinear transform of tau s / (tau s + 1): b = 2 tau / (2 tau + T) (1, -1),
    a = (1, (T - 2 tau) / (T + 2 tau))."""
    b, a = highpass_coefficients(tau, T)
    g = 2 * tau / (2 * tau + T)
    np.testing.assert_allclose(b, [g, -g], rtol=1e-14)
    np.testing.assert_allclose(a, [1.0, (T - 2 * tau) / (T + 2 * tau)], rtol=1e-14)


def test_highpass_step_response_follows_exp():
    """Unit step: the continuous filter gives exp(-t / tau). Tustin's response is
    g r^k with g = 2 tau / (2 tau + T) ~ exp(-T / (2 tau)) and r ~ exp(-T / tau): the exact
    response half a sample later, to O((T / tau)^3) per step; at T / tau = 0.05 the largest
    difference is below 5e-4 (measured 3.0e-4)."""
    tau, T = 10.0, 0.5
    b, a = highpass_coefficients(tau, T)
    x_prev, y_prev, ys = 0.0, 0.0, []
    for _ in range(100):
        y = b[0] * 1.0 + b[1] * x_prev - a[1] * y_prev
        x_prev, y_prev = 1.0, y
        ys.append(y)
    t = T * np.arange(100)
    np.testing.assert_allclose(ys, np.exp(-(t + 0.5 * T) / tau), atol=5e-4)


def test_peak_shaving_filter_against_scipy_lfilter():
    from scipy.signal import lfilter

    names = NAMES + ("engine_speed_port", "engine_speed_stbd")
    pol = PeakShavingPolicy(names, "pto_pti", 0.5, 2.4e6, 11500.0, 156.0, soc_gain=0.0,
                            share=0.7, speed_gain=1.3)
    rng = np.random.default_rng(0)
    p = np.cumsum(rng.normal(size=(50, 2)), axis=0) * 0.1
    w = np.cumsum(rng.normal(size=(50, 2)), axis=0) * 0.1
    obs = np.zeros((50, 5))
    obs[:, :2] = p
    obs[:, 3:] = w
    acts = []
    for k in range(50):
        a, _ = pol.predict(obs[k], episode_start=np.array([k == 0]))
        acts.append(a)
    # the filter starts at rest at the first sample: filter p - p[0]
    y = lfilter(pol.b, pol.a, p - p[0], axis=0)
    yw = lfilter(pol.b, pol.a, w - w[0], axis=0)
    np.testing.assert_allclose(np.array(acts), np.clip(pol.gain * y - 1.3 * yw, -1, 1),
                               rtol=1e-6, atol=1e-7)   # float32 actions
    assert pol.gain == pytest.approx(0.7 * 2.4e6 / (156.0 * 11500.0), rel=1e-14)


def test_peak_shaving_constant_power_gives_zero_and_soc_term_sign():
    pol = PeakShavingPolicy(NAMES, "both", 0.5, 2.4e6, 11500.0, 156.0, soc_gain=0.5,
                            speed_gain=0.0)
    obs = np.array([[0.7, 0.7, 0.0], [0.7, 0.7, 0.2]])
    for _ in range(3):
        a, st = pol.predict(obs)
    assert a.shape == (2, 4) and np.all(a[:, 2:] == 0)
    np.testing.assert_allclose(a[0, :2], 0.0, atol=1e-12)   # DC gain 0
    np.testing.assert_allclose(a[1, :2], 0.1, rtol=1e-6)    # SOC high: motor (PTI > 0)
    # an explicit state is used and not the policy's own
    a2, _ = pol.predict(obs, state=np.zeros((2, 4, 2)))
    assert a2[0, 0] > 0


def test_peak_shaving_validation():
    with pytest.raises(ValueError, match="missing"):
        PeakShavingPolicy(("soc",), "pto_pti", 0.5, 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="engine_speed_port"):
        PeakShavingPolicy(NAMES, "pto_pti", 0.5, 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="action_mode"):
        PeakShavingPolicy(NAMES, "setpoint", 0.5, 1.0, 1.0, 1.0, speed_gain=0.0)
    with pytest.raises(ValueError, match="tau"):
        PeakShavingPolicy(NAMES, "pto_pti", 0.5, 1.0, 1.0, 1.0, tau=0.0, speed_gain=0.0)


def _guarded(d, a, window=0.04, taper=0.01):
    """Action ``a`` (n, 2) through the SOC window at SOC deviations ``d`` (n,) [-]."""
    names = ("brake_power_port", "brake_power_stbd", "soc", "soc_deviation")
    pol = PeakShavingPolicy(names, "pto_pti", 0.5, 2.4e6, 11500.0, 156.0, speed_gain=0.0,
                            soc_scale=0.1, soc_window=window, soc_taper=taper)
    obs = np.zeros((len(d), 4))
    obs[:, 2] = 5.0                       # the SOC itself: not what the window reads
    obs[:, 3] = np.asarray(d) / 0.1       # the deviation in units of soc_scale
    return pol.soc_guard(np.asarray(a, np.float32), obs)


def test_soc_guard_leaves_the_action_inside_the_window():
    d = [-0.03, 0.0, 0.0299, 0.03]
    a = np.array([[0.8, -0.6], [1.0, -1.0], [0.3, -0.2], [-0.5, 0.5]], np.float32)
    np.testing.assert_array_equal(_guarded(d, a), a)


def test_soc_guard_stops_discharge_below_and_charge_above_the_window():
    """Below SOC_0 - w the PTI side (> 0) is 0 and the PTO side (charging) untouched; above
    SOC_0 + w the reverse; within the taper both scale linearly: at d = -0.035 (half-way
    through the taper of 0.01) a discharge of 0.8 becomes 0.4."""
    a = np.array([[0.8, -0.6]] * 5, np.float32)
    d = [-0.05, -0.04, -0.035, 0.035, 0.06]
    g = _guarded(d, a)
    np.testing.assert_allclose(g[0], [0.0, -0.6])
    np.testing.assert_allclose(g[1], [0.0, -0.6], atol=1e-6)
    np.testing.assert_allclose(g[2], [0.4, -0.6], rtol=1e-5)
    np.testing.assert_allclose(g[3], [0.8, -0.3], rtol=1e-5)
    np.testing.assert_allclose(g[4], [0.8, 0.0])
    # the setpoint columns of mode "both" are never touched, and window 0 is no guard
    names = ("brake_power_port", "brake_power_stbd", "soc")
    pol = PeakShavingPolicy(names, "both", 0.5, 2.4e6, 11500.0, 156.0, speed_gain=0.0)
    act = np.array([[0.5, 0.5, 0.2, -0.2]], np.float32)
    out = pol.soc_guard(act, np.array([[0.0, 0.0, -1.0]]))     # d = -0.35
    np.testing.assert_allclose(out, [[0.0, 0.0, 0.2, -0.2]])
    np.testing.assert_array_equal(_guarded([-0.3], [[0.8, -0.6]], window=0.0),
                                  np.float32([[0.8, -0.6]]))


def test_soc_guard_in_predict_and_its_validation():
    names = ("brake_power_port", "brake_power_stbd", "soc")
    pol = PeakShavingPolicy(names, "pto_pti", 0.5, 2.4e6, 11500.0, 156.0, speed_gain=0.0,
                            soc_gain=0.5)
    obs = np.array([[0.7, 0.7, 0.2]])       # SOC 0.07 above: the SOC term motors at 0.1
    for _ in range(2):
        a, _ = pol.predict(obs)
    raw, _ = pol.predict(obs, guard=False)
    np.testing.assert_allclose(raw, [[0.1, 0.1]], rtol=1e-6)
    a, _ = pol.predict(obs)
    np.testing.assert_allclose(a, [[0.1, 0.1]], rtol=1e-6)   # discharging above: allowed
    with pytest.raises(ValueError, match="soc_window"):
        PeakShavingPolicy(names, "pto_pti", 0.5, 1.0, 1.0, 1.0, speed_gain=0.0, soc_window=0.6)
    with pytest.raises(ValueError, match="soc_taper"):
        PeakShavingPolicy(names, "pto_pti", 0.5, 1.0, 1.0, 1.0, speed_gain=0.0, soc_taper=0.05)


def test_from_env_gain_matches_plant():
    import ship_env

    env = ship_env.ShipPropulsionEnv(**FAST)
    pol = PeakShavingPolicy.from_env(env)
    b = env.plant.builder
    m = b.scenario.propulsion.machine
    expected = 0.5 * 0.2 * b.engine.cfg.geometry.rated_power / (m.speed_ratio * b.op.engine_speed
                                                          * m.rated_torque)
    assert pol.gain == pytest.approx(expected, rel=1e-14)
    assert math.isfinite(pol.gain) and pol.gain > 0


@pytest.mark.parametrize("machine_action", ["available", "tracking"])
def test_from_env_refuses_a_range_machine_action(machine_action):
    """The policy computes a torque [N m]; with 'available' or 'tracking' action 1 is a
    fraction of a varying range, not max_machine_torque x the rated torque (an earlier version
    scaled its actions as if it were)."""
    from ship_env.vector import ShipPropulsionVectorEnv

    venv = ShipPropulsionVectorEnv(1, machine_action=machine_action, **FAST)
    with pytest.raises(ValueError, match=f"machine_action = '{machine_action}'.*'rated'"):
        PeakShavingPolicy.from_env(venv)


@pytest.mark.slow
def test_peak_shaving_lowers_brake_power_std_hs65_ten_seeds():
    """Hs 6.5 m head seas, 10 seeds (200-209; the tuned gains of
    configs/baselines/peak_shaving.yaml were chosen on seeds 0-3), 300 s episodes at the
    default training fidelity (statistics after 60 s): the peak shaving policy lowers the
    standard deviation of both engines' brake power against the PI governor alone on every
    seed, with the SOC inside [0.2, 0.9]."""
    from agents.evaluate import episode_metrics, policy_spec, run_episodes

    seeds = list(range(200, 210))
    hist, met = {}, {}
    for name in ("pi", "peak_shaving"):
        hist[name] = run_episodes(policy_spec(name), "scenarios/head_hs6.5.yaml", seeds, 300.0)
        met[name] = episode_metrics(hist[name], 60.0)
    pi, ps = met["pi"], met["peak_shaving"]
    for side in ("port", "stbd"):
        print(f"\n{side}: PI brake power std [MW]:", np.round(pi[f"power_std_{side}"], 4))
        print(f"{side}: peak shaving             :", np.round(ps[f"power_std_{side}"], 4))
    print("SOC range:", ps["soc_min"].min(), ps["soc_max"].max())
    print("fuel PI, peak [kg]:", pi["fuel"].sum(), ps["fuel"].sum())
    assert not hist["pi"]["terminated"].any() and not hist["peak_shaving"]["terminated"].any()
    for side in ("port", "stbd"):
        assert np.all(ps[f"power_std_{side}"] < pi[f"power_std_{side}"])
    assert ps["soc_min"].min() > 0.2 and ps["soc_max"].max() < 0.9
