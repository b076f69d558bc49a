"""The env kernels against slow, obviously-correct Python references.

:func:`ship_env.kernels.ship_interval` is checked against a loop of ``plant_step`` calls whose
outputs are turned into the reward parts by the formulas of the env docstring, written out
plainly; :func:`ship_env.kernels.observe` against the table scaling and a direct sum over the
wave components for the bow preview.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import ship_env
from physics.plant import layout as L
from physics.plant.kernels import plant_step
from physics.plant.signals import side_column
from ship_env import kernels as K

FAST = {"fidelity": {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value"},
        "settle": 10.0}


def _reference_interval(batch, sea, scr, pw, state, memory, control, n_sub, p_mean):
    """Reward parts of one interval by the documented formulas (plain Python)."""
    rp = batch.rp
    target = p_mean[K.X_SOC_TARGET]
    d0 = (batch.outs[0][L.B_SOC] - target) / rp[K.R_SOC_HALF]    # SOC at the interval start
    load, fuel, over, curt, n = 0.0, 0.0, 0.0, 0.0, 0
    fuel_eq, e_prop = 0.0, 0.0
    out = np.zeros(L.N_OUTPUTS)
    for _ in range(n_sub):
        plant_step(batch.plant.builder.model, sea, scr, pw, state, memory, control, out)
        if out[L.O_STATUS] != 0:
            break
        n += 1
        e_b = out[L.B_ENERGY]   # terminal energy of the step (its sub-steps)
        fuel_eq += e_b * (rp[K.R_FUEL_EQ] if e_b > 0 else rp[K.R_FUEL_EQ_CHG])  # documented
        for side in range(2):
            o = side_column(0, side)
            e_prop += out[o + L.S_PROP_ENERGY]
            p = out[o + L.S_ENGINE_POWER]
            # the wave load: propeller torque about its moving mean times 2 pi n, its mean
            # square a plain mean over the first 1 / beta steps, then a moving one
            wave = (out[o + L.S_PROP_TORQUE] - p_mean[K.X_Q_MEAN + side]) \
                * 2 * math.pi * out[o + L.S_PROP_REV]
            gain = max(rp[K.R_BETA], 1.0 / (p_mean[K.X_N] + 1))
            p_mean[K.X_D_VAR + side] += gain * (wave ** 2 - p_mean[K.X_D_VAR + side])
            scale = (math.sqrt(p_mean[K.X_D_VAR + side] + rp[K.R_LOAD_FLOOR])
                     if rp[K.R_LOAD_RELATIVE] else rp[K.R_LOAD_SCALE])
            load += 0.5 * ((p - p_mean[side]) / scale) ** 2
            p_mean[side] = p_mean[side] + rp[K.R_ALPHA] * (p - p_mean[side])
            for k, col in ((2, L.S_ENGINE_SPEED), (4, L.S_PROP_TORQUE)):
                p_mean[k + side] += rp[K.R_ALPHA] * (out[o + col] - p_mean[k + side])
            fuel += out[o + L.S_FUEL_USED]
            over += max(0.0, p / rp[K.R_P_MCR] - 1.0)
            curt += abs(out[o + L.S_MACHINE_CURTAIL]) / rp[K.R_Q_MACHINE]
        p_mean[K.X_N] += 1
    soc = out[L.B_SOC]
    soc_out = float(not rp[K.R_SOC_MIN] <= soc <= rp[K.R_SOC_MAX])
    return {
        "load": -rp[K.R_W_LOAD] * load / n,
        "fuel": -rp[K.R_W_FUEL] * (((fuel + fuel_eq) / e_prop)
                                   / (rp[K.R_FUEL_REF] / rp[K.R_PROP_REF]) - 1.0),
        "soc": -rp[K.R_W_SOC] * ((soc - target) / rp[K.R_SOC_HALF]) ** 2
        - rp[K.R_W_SOC_PRICE] * (((soc - target) / rp[K.R_SOC_HALF]) ** 2 - d0 ** 2),
        "limits": -rp[K.R_W_LIMITS] * (over / n + curt / n + soc_out),
        "fuel_kg": fuel,
        "battery_fuel_kg": fuel_eq,
    }


@pytest.mark.parametrize("action,relative", [((0.0, 0.0), False), ((1.0, -0.6), False),
                                             ((-1.0, -1.0), False), ((0.7, 0.2), True)])
def test_interval_against_reference(action, relative):
    reward = {"soc_price": 50.0, "load_relative": relative, "wave_load_time_constant": 1.0}
    env = ship_env.ShipPropulsionEnv(wave_preview=(0.0, 40.0), reward=reward,
                                     domain={"soc": [0.5, 0.7]}, **FAST)
    env.reset(seed=2)
    b = env.unwrapped._batch
    sea, _, _ = b.ship(0)
    # an independent copy of the ship's state and fresh work arrays for the reference
    _, scr, pw = b.plant.builder.ship_arrays(b.plant.builder.sea(0))
    ref_sea = sea
    state, memory = b.states[0].copy(), b.memories[0].copy()
    p_mean = b.aux[0].copy()   # moving means, the wave load's mean square, the step count
    control = np.zeros(L.N_CONTROLS)
    control[L.C_MACHINE:L.C_MACHINE + 2] = np.array(action) * b.act_scale[:2]
    for _ in range(3):
        ref = _reference_interval(b, ref_sea, scr, pw, state, memory, control, b.n_sub, p_mean)
        _, r, _, _, info = env.step(np.array(action))
        # same operations in a different order of evaluation: agreement to round-off; the
        # parts are O(1), 1e-12 leaves room for a few ulps of reassociation
        for part in ("load", "fuel", "soc", "limits"):
            assert info[f"reward_{part}"] == pytest.approx(ref[part], rel=1e-12, abs=1e-13)
        assert info["fuel_kg"] == pytest.approx(ref["fuel_kg"], rel=1e-13)
        assert info["battery_fuel_kg"] == pytest.approx(ref["battery_fuel_kg"], rel=1e-13,
                                                        abs=1e-15)
        np.testing.assert_array_equal(b.states[0], state)   # the same plant steps
        np.testing.assert_allclose(b.aux[0], p_mean, rtol=1e-13)


def test_observe_against_table_and_direct_wave_sum():
    dist = (0.0, 25.0, 80.0)
    env = ship_env.ShipPropulsionEnv(wave_preview=dist, **FAST)
    env.reset(seed=4)
    for _ in range(4):
        obs, *_ = env.step(np.array([0.3, -0.2]))
    b = env.unwrapped._batch
    out = b.outs[0]
    n = len(b.src)
    for j, name in enumerate(b.obs_names[:n]):
        ob = ship_env.spaces.OBSERVATIONS[name]
        col = ob.column
        if ob.reference in ("mean", "target"):    # about the env's moving mean or target
            ref = b.aux[0, ob.mean_column]
        else:
            ref = b.plant.out[col] if ob.reference == "settled" else 0.0
        assert obs[j] == pytest.approx(np.clip((out[col] - ref) / b.scale[j], -10, 10),
                                       rel=1e-14, abs=1e-15), name
    # the bow preview: eta = sum_j a_j cos(k_j (x cos mu + y sin mu) - omega_j t + phi_j)
    from physics.seakeeping import layout as SL

    sea = b.ship(0)[0]
    s0 = b.plant.builder.idx[L.I_SK]
    st = b.states[0]
    t = st[b.plant.builder.idx[L.I_TIME]]
    yaw = st[s0 + SL.S_YAW]
    for j, d in enumerate(dist):
        r = b.plant.builder.model.bow_x + d
        x = st[s0 + SL.S_X] + math.cos(yaw) * r
        y = st[s0 + SL.S_Y] + math.sin(yaw) * r
        eta = sum(a * math.cos(k * (x * sea.cmu + y * sea.smu) - w * t + ph)
                  for a, k, w, ph in zip(sea.amp, sea.k, sea.omega, sea.phase, strict=True))
        # the grid recurrence accumulates ~1e-15 relative error per component
        assert obs[n + j] * 3.0 == pytest.approx(eta, abs=1e-10)
    # the preview at distance 0 is the bow elevation the plant computed at the step start,
    # advanced by dt: they differ, but both are in the sea's range
    assert abs(obs[n]) * 3.0 < 4 * b.hs[0]


def test_observation_clip_and_nonfinite():
    env = ship_env.ShipPropulsionEnv(obs_clip=2.0, **FAST)
    env.reset(seed=0)
    b = env.unwrapped._batch
    b.outs[0, b.src[0]] = 1e9
    b.outs[0, b.src[1]] = np.nan
    K.batch_interval(b.plant.builder.model, b.ships, b.arrays, np.ones(1, bool), 0, b.rp,
                     b.spec._replace(clip=2.0), b.scratch)
    assert b.obs[0, 0] == 2.0 and b.obs[0, 1] == 0.0


def test_fuel_equivalence_factor_is_the_calm_water_specific_fuel():
    """R_FUEL_EQ = calm-water fuel per joule of brake energy / generator efficiency.

    At the single-rate 0.1 s step, where the settled state is steady to round-off (after the
    multi-rate settling the engine's fuel rate and power differ from its SFOC by 2e-4)."""
    env = ship_env.ShipPropulsionEnv(**{**FAST, "fidelity": {
        **FAST["fidelity"], "motion_dt": 0.1, "propulsion_substeps": 1}})
    b = env.unwrapped._batch
    out = b.plant.out
    fuel_rate = sum(out[side_column(L.S_FUEL_RATE, s)] for s in range(2))  # kg/s
    power = sum(out[side_column(L.S_ENGINE_POWER, s)] for s in range(2))  # W
    eta = b.scenario.propulsion.machine.efficiency_generator
    sfoc = out[side_column(L.S_SFOC, 0)] / 3.6e9  # g/kWh -> kg/J
    assert b.rp[K.R_FUEL_EQ] == pytest.approx(fuel_rate / power / eta, rel=1e-9)
    assert b.rp[K.R_FUEL_EQ] == pytest.approx(sfoc / eta, rel=1e-6)
    eta_m = b.scenario.propulsion.machine.efficiency_motor
    assert b.rp[K.R_FUEL_EQ_CHG] == pytest.approx(sfoc * eta_m, rel=1e-6)
    p_prop = sum(out[side_column(L.S_PROP_TORQUE, s)] * 2 * math.pi
                 * out[side_column(L.S_PROP_REV, s)] for s in range(2))
    # the reference is the step's shaft energy integrated over its sub-steps; at the settled
    # calm-water state it equals the end-of-step power times dt (measured: 6.5e-5 apart)
    assert b.rp[K.R_PROP_REF] == pytest.approx(p_prop * b.plant.dt, rel=3e-4)


def test_fuel_equivalent_definition():
    from physics.hybrid.fuel_equivalent import battery_fuel, fuel_equivalent_factors

    f = fuel_equivalent_factors(2e-7, 0.95, 0.9)
    assert f.draw == pytest.approx(2e-7 / 0.95) and f.store == pytest.approx(2e-7 * 0.9)
    assert battery_fuel(1e6, *f) == pytest.approx(1e6 * f.draw)       # drawn: fuel owed
    assert battery_fuel(-1e6, *f) == pytest.approx(-1e6 * f.store)    # stored: fuel saved
    # a cycle that gives back all it took costs the machines' losses both ways
    assert battery_fuel(1e6, *f) + battery_fuel(-1e6, *f) > 0.0
    for bad in ((0.0, 0.95, 0.9), (2e-7, 0.0, 0.9), (2e-7, 0.95, 1.2)):
        with pytest.raises(ValueError):
            fuel_equivalent_factors(*bad)
