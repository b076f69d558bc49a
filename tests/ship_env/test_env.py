"""The single env: checkers for every id and action mode, reward sum, actions, config errors."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import ship_env
from physics.config.base import ConfigError
from physics.plant.signals import side_column

# small, fast fidelity and short episodes (the default tests must stay fast)
FAST = {"fidelity": {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value"},
        "settle": 10.0}


def make(env_id="ShipPropulsion-v0", **kw):
    return gym.make(env_id, max_episode_steps=kw.pop("max_episode_steps", 20), **{**FAST, **kw})


@pytest.mark.parametrize("env_id", list(ship_env.ENV_IDS))
@pytest.mark.parametrize("mode", ["pto_pti", "setpoint", "both"])
def test_checkers_pass_without_warnings(env_id, mode):
    from gymnasium.utils.env_checker import check_env as gym_check
    from stable_baselines3.common.env_checker import check_env as sb3_check

    env = make(env_id, action_mode=mode, wave_preview=(50.0,) if mode == "both" else None)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gym_check(env.unwrapped, skip_render_check=True)
        sb3_check(env.unwrapped, warn=True)
    assert env.action_space.shape == ((4,) if mode == "both" else (2,))


def test_registered_entry_points():
    spec = gym.spec("ShipPropulsion-v0")
    assert spec.vector_entry_point == "ship_env.vector:ShipPropulsionVectorEnv"
    assert spec.max_episode_steps == ship_env.MAX_EPISODE_STEPS
    env = make(max_episode_steps=None)
    assert isinstance(env.unwrapped, ship_env.ShipPropulsionEnv)


def test_truncated_by_time_limit_and_episode_length():
    env = make(max_episode_steps=3)
    env.reset(seed=0)
    flags = [env.step(np.zeros(2, np.float32))[3] for _ in range(3)]
    assert flags == [False, False, True]
    env = ship_env.ShipPropulsionEnv(episode_length=1.0, **FAST)  # 2 intervals of 0.5 s
    env.reset(seed=0)
    assert [env.step(np.zeros(2))[3] for _ in range(2)] == [False, True]


def test_reward_parts_add_up_exactly():
    env = make(action_mode="both")
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    for _ in range(10):
        _, r, term, _, info = env.step(rng.uniform(-1.2, 1.2, 4).astype(np.float32))
        parts = [info[f"reward_{p}"] for p in env.unwrapped.reward_parts]
        assert sum(parts) == r           # exactly, in the documented order
        assert info["reward_load"] <= 0 and info["reward_soc"] <= 0
        assert info["reward_limits"] <= 0
        assert not term


def test_fuel_part_is_zero_in_calm_water_at_the_settled_point():
    """In still water with zero action the plant stays at its settled point: the load and fuel
    parts vanish (to the settling residual) and SOC stays at its target."""
    env = make(scenario="scenarios/head_hs6.5.yaml", hs_range=(0.0, 0.0), settle=120.0)
    env.reset(seed=0)
    _, r, _, _, info = env.step(np.zeros(2))
    assert abs(info["reward_fuel"]) < 1e-3      # fuel within 1e-4 of the calm-water rate
    assert info["reward_load"] > -1e-4
    assert info["reward_soc"] == 0.0
    assert info["hs"] == 0.0


@pytest.mark.parametrize("bad", [np.array([np.nan, 0.0]), np.array([0.0, np.inf]),
                                 np.array([-np.inf, 0.0])])
def test_non_finite_action_raises(bad):
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="not finite"):
        env.step(bad)


@pytest.mark.parametrize("bad", [np.zeros(3), np.zeros((1, 2)), np.zeros(0), 0.5])
def test_wrong_shape_action_raises(bad):
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        env.step(bad)


def test_non_numeric_action_raises():
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="not an array of numbers"):
        env.step(["a", "b"])


def test_out_of_range_action_is_clipped():
    """Documented rule: entries outside [-1, 1] act as the nearest bound."""
    e1, e2 = make(), make()
    e1.reset(seed=5)
    e2.reset(seed=5)
    o1, r1, _, _, i1 = e1.step(np.array([3.0, -7.0]))
    o2, r2, _, _, i2 = e2.step(np.array([1.0, -1.0]))
    assert i1["action_clipped"] and not i2["action_clipped"]
    np.testing.assert_array_equal(o1, o2)
    assert r1 == r2
    rated = e1.unwrapped.plant.builder.scenario.propulsion.machine.rated_torque
    from physics.plant import layout as L
    assert e1.unwrapped._batch.controls[0, L.C_MACHINE] == rated
    assert e1.unwrapped._batch.controls[0, L.C_MACHINE + 1] == -rated


def test_step_before_reset_raises():
    env = ship_env.ShipPropulsionEnv(**FAST)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2))


@pytest.mark.parametrize("kw, match", [
    ({"action_mode": "torque"}, "action_mode"),
    ({"control_interval": -1.0}, "control_interval"),
    ({"control_interval": 0.25}, "multiple"),
    ({"observations": ("soc", "rpm")}, "unknown name"),
    ({"hs_range": (3.0, 2.0)}, "low must be"),
    ({"reward": {"load": -1.0}}, "reward.load"),
    ({"fidelity": {"engine_model": "fast"}}, "engine_model"),
    ({"colour": 1}, "unexpected keyword"),
    ({"hs_range": 3.0}, "hs_range.*expected a list"),
    ({"wave_preview": 60.0}, "wave_preview.*expected a list"),
    ({"observations": "soc"}, "observations.*expected a list"),
    ({"observations": ("soc", "soc")}, "named twice"),
    ({"soc_limits": (0.05, 0.99)}, "soc_limits.*battery"),
    ({"episode_length": 0.25}, r"episode_length = 0.25 s .*control_interval = 0.5 s"),
    ({"action_mode": "setpoint", "machine_action": "tracking"},
     "machine_action = 'tracking' with action_mode = 'setpoint'"),
    ({"action_mode": "setpoint", "machine_action": "available"}, "machine_action"),
])
def test_bad_arguments_raise_clear_errors(kw, match):
    with pytest.raises((ConfigError, ValueError, TypeError), match=match):
        ship_env.ShipPropulsionEnv(**{**FAST, **kw})


def test_determinism_same_seed_same_everything():
    def rollout():
        env = make(action_mode="both", wave_preview=(0.0, 60.0), hs_range=(2.0, 7.0))
        obs, info = env.reset(seed=11)
        traj = [(obs, info)]
        rng = np.random.default_rng(1)
        for _ in range(8):
            traj.append(env.step(rng.uniform(-1, 1, 4)))
        return traj
    a, b = rollout(), rollout()
    for x, y in zip(a, b, strict=True):
        for u, v in zip(x, y, strict=True):
            if isinstance(u, np.ndarray):
                np.testing.assert_array_equal(u, v)
            else:
                assert u == v


def test_reset_draws_new_sea_and_hs_from_range():
    env = make(hs_range=(1.0, 3.0))
    _, i1 = env.reset(seed=1)
    _, i2 = env.reset()
    assert i1["sea_seed"] != i2["sea_seed"]
    assert 1.0 <= i1["hs"] <= 3.0 and 1.0 <= i2["hs"] <= 3.0 and i1["hs"] != i2["hs"]


def test_observation_subset_and_names():
    env = make(observations=["soc", "brake_power_port"], wave_preview=[25.0])
    obs, _ = env.reset(seed=0)
    assert env.unwrapped.observation_names == ("soc", "brake_power_port", "wave_preview_25m")
    assert obs.shape == (3,) and env.observation_space.contains(obs)


def test_terminate_on_soc():
    """With an SOC band just below the start SOC, full PTI leaves it and, if configured, the
    episode terminates; without the option only the limits part says so."""
    for term_on in (True, False):
        env = make(terminate_on_soc=term_on, soc_limits=(0.5999, 0.9), max_episode_steps=None)
        env.reset(seed=0)
        for _ in range(100):
            _, r, term, _, info = env.step(np.ones(2))
            if info["soc_out_of_range"]:
                break
        assert info["soc_out_of_range"] and info["soc"] < 0.5999 and info["status"] == 0
        assert term == term_on
        assert (info["reward_limits"] <= -100.0) == term_on


def test_render_rgb_array():
    env = make(render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(3):
        env.step(np.zeros(2))
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.std() > 0
    env.close()


def test_partial_fidelity_mapping_keeps_the_training_fidelity():
    """A fidelity mapping changes only the fields it names (the rest: TRAINING_FIDELITY)."""
    env = ship_env.ShipPropulsionEnv(fidelity={"n_components": 20}, settle=10.0)
    fid = env._batch.scenario.fidelity
    t = ship_env.TRAINING_FIDELITY
    assert fid.n_components == 20
    assert (fid.mesh_scale, fid.engine_model, fid.motion_dt, fid.propulsion_substeps) == (
        t.mesh_scale, t.engine_model, t.motion_dt, t.propulsion_substeps)


def test_complex_action_is_refused():
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="complex"):
        env.step(np.array([0.1 + 0.2j, 0.0]))


def test_available_machine_action_is_never_curtailed_at_full_action():
    """machine_action="available": a full action either way is within what the machines and
    the battery give (no curtailment in calm water, where the speed hardly changes within an
    interval), while "rated" +1 is curtailed by the battery's discharge rating (both machines
    motoring plus the hotel load exceed 3 MW)."""
    curt = {}
    for mode in ("rated", "available"):
        env = ship_env.ShipPropulsionEnv(scenario="scenarios/still_water_24kn.yaml",
                                         machine_action=mode, **FAST)
        env.reset(seed=0)
        for a in (1.0, -1.0):
            for _ in range(4):
                _, _, _, _, info = env.step(np.array([a, a]))
            curt[mode, a] = info["curtailment"]
    assert curt["rated", 1.0] > 0.1
    assert curt["available", 1.0] < 1e-3 and curt["available", -1.0] < 1e-2
    with pytest.raises(ConfigError, match="machine_action"):
        ship_env.ShipPropulsionEnv(machine_action="full", **FAST)


def test_available_speed_margin_keeps_full_actions_uncurtailed_in_waves():
    """Saturated actions (+-1 held for 3 s, random signs) in Hs 6.5 m: with the range taken at
    the interval-start speed the engine's speed-up within the interval curtails some of them
    (the machine's power limit, P / w); with the range narrowest over +-3 % of that speed none.
    Measured: 27 of 200 intervals above 1 % of the rated torque, then 0."""
    counts = {}
    for margin in (0.0, 0.03):
        env = ship_env.ShipPropulsionEnv(scenario="scenarios/head_hs6.5.yaml",
                                         machine_action="available",
                                         available_speed_margin=margin, **FAST)
        env.reset(seed=3)
        rng = np.random.default_rng(0)
        n = 0
        for k in range(200):
            if k % 6 == 0:
                a = float(rng.choice([-1.0, 1.0]))
            n += env.step(np.array([a, a]))[4]["curtailment"] > 0.01
        counts[margin] = n
    assert counts[0.0] >= 10 and counts[0.03] == 0
    with pytest.raises(ConfigError, match="available_speed_margin"):
        ship_env.ShipPropulsionEnv(available_speed_margin=0.5, **FAST)


def test_tracking_machine_action_is_never_curtailed_in_waves():
    """machine_action="tracking": the torque follows the command range at every plant
    evaluation, so the saturated random-sign actions of the margin test above (Hs 6.5 m, seed
    3) are never curtailed at all, where "available" without a margin is (the machine's power
    limit as the engine speeds up within the interval). Measured: 27 intervals then 0."""
    counts, largest = {}, {}
    for mode in ("available", "tracking"):
        env = ship_env.ShipPropulsionEnv(scenario="scenarios/head_hs6.5.yaml",
                                         machine_action=mode, **FAST)
        env.reset(seed=3)
        rng = np.random.default_rng(0)
        n, big = 0, 0.0
        for k in range(200):
            if k % 6 == 0:
                a = float(rng.choice([-1.0, 1.0]))
            c = env.step(np.array([a, a]))[4]["curtailment"]
            n += c > 0.01
            big = max(big, c)
        counts[mode], largest[mode] = n, big
    assert counts["available"] >= 10
    assert counts["tracking"] == 0 and largest["tracking"] < 1e-6


def test_tracking_action_is_the_fraction_of_the_range_and_leaves_other_envs_alone():
    """A tracking env steps its own copy of the shared plant model: a "rated" env made after
    it runs as one made before it (bit for bit), a zero action gives the "rated" env's
    trajectory (the same physics), and a half action commands half the available torque."""
    def run(mode, a, steps=6):
        env = ship_env.ShipPropulsionEnv(scenario="scenarios/head_hs6.5.yaml",
                                         machine_action=mode, **FAST)
        obs, _ = env.reset(seed=1)
        rows = [obs]
        for _ in range(steps):
            rows.append(env.step(np.array([a, a]))[0])
        return env, np.array(rows)

    _, before = run("rated", 0.5)
    _, zero_tracking = run("tracking", 0.0)
    env_t, _ = run("tracking", 0.5)
    _, after = run("rated", 0.5)
    _, zero_rated = run("rated", 0.0)
    np.testing.assert_array_equal(before, after)
    np.testing.assert_array_equal(zero_tracking, zero_rated)
    from physics.hybrid import hybrid_kernels as hk
    from physics.plant import layout as L

    batch = env_t._batch
    assert batch.model.hybrid[hk.H_COMMAND_MODE] == hk.COMMAND_FRACTION
    assert batch.plant.builder.model.hybrid[hk.H_COMMAND_MODE] == hk.COMMAND_TORQUE
    out = batch.outs[0]
    ratio = float(batch.scenario.propulsion.machine.speed_ratio)
    for s in range(2):
        o = side_column(0, s)
        w = out[o + L.S_ENGINE_SPEED] * ratio
        _, high = hk.command_range(batch.plant.builder.model.hybrid, w,
                                   out[L.B_SOC])
        # the command is of the step-start speed, the speed output of the step end: within a
        # 0.1 s plant step the speed (and the range, P / w where the battery binds) moves ~0.1 %
        assert out[o + L.S_MACHINE_CMD] == pytest.approx(0.5 * high, rel=5e-3)


@pytest.mark.parametrize("machine_action", ["available", "tracking"])
def test_checkers_pass_with_the_range_machine_actions(machine_action):
    from gymnasium.utils.env_checker import check_env as gym_check

    env = make(machine_action=machine_action)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gym_check(env.unwrapped, skip_render_check=True)


def test_reset_shows_the_scenarios_initial_heel():
    """The parametric-roll scenario starts heeled by initial_roll_deg = 0.5 deg; the reset
    observation and info show it, as the first step then does (an earlier version added the
    heel to the state after the start outputs were written, so the reset read roll 0)."""
    import math

    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig
    from physics.plant import layout as L
    from physics.seakeeping import layout as SL
    from ship_env.spaces import OBSERVATIONS
    from ship_env.vector import ShipPropulsionVectorEnv

    heel = math.radians(load(ScenarioConfig, "scenarios/parametric_roll.yaml").initial_roll_deg)
    assert heel > 0.0
    env = make("ShipPropulsionParamRoll-v0").unwrapped
    obs, info = env.reset(seed=0)
    k = env.observation_names.index("roll")
    scale = OBSERVATIONS["roll"].factor
    b = env._batch
    roll0 = b.states[0, b.plant.builder.idx[L.I_SK] + SL.S_ROLL]   # heel + settled residue
    assert info["roll"] == roll0 == pytest.approx(heel, abs=1e-12)
    assert obs[k] == pytest.approx(roll0 / scale, rel=1e-12)
    assert b.plant.out[L.O_ROLL] == roll0
    obs1, _, _, _, info1 = env.step(np.zeros(2))
    assert abs(info1["roll"] - heel) < 0.1 * heel        # the roll goes on from the heel
    venv = ShipPropulsionVectorEnv(2, scenario="scenarios/parametric_roll.yaml", **FAST)
    vobs, vinfo = venv.reset(seed=[0, 1])
    assert np.array_equal(vobs[0], obs) and vinfo["roll"][0] == info["roll"]
    vobs, _, _, _, vinfo = venv.step(np.zeros((2, 2)))
    assert np.array_equal(vobs[0], obs1) and vinfo["roll"][0] == info1["roll"]


def test_info_equals_the_entries_read_one_by_one():
    """Every entry of the info dict has its array's value, its kind and its place."""
    env = make(action_mode="both", wave_preview=(0.0, 60.0))
    env.reset(seed=3)
    b = env.unwrapped._batch
    rng = np.random.default_rng(4)
    for _ in range(4):
        action = rng.uniform(-1.5, 1.5, 4)      # out of range too: action_clipped True
        info = env.step(action)[-1]
        ref = {name: kind(a[0] if c is None else a[0, c]) for name, a, c, kind in b._infos}
        assert list(info) == list(ref)
        for name, v in ref.items():
            assert type(info[name]) is type(v), name
            assert info[name] == v, name
        assert info["action_clipped"] == bool(np.any(np.abs(action) > 1.0))


def test_actions_of_any_accepted_type_give_the_same_controls():
    """float32, float64, a list and a non-contiguous view set the same controls."""
    env = make(action_mode="both")
    env.reset(seed=0)
    b = env.unwrapped._batch
    a = np.array([0.3, -0.7, 0.2, 1.2])
    controls = []
    for x in (a, a.astype(np.float32), a.tolist(), np.stack([a, a], axis=1)[:, 0]):
        b.set_actions(x, env.unwrapped._mask, single=True)
        controls.append(b.controls.copy())
    for c in controls[1:]:
        np.testing.assert_allclose(c, controls[0], rtol=1e-7)
    np.testing.assert_array_equal(controls[2], controls[0])
    np.testing.assert_array_equal(controls[3], controls[0])
