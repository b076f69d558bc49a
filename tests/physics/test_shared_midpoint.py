"""RK4's shared pressure loads against a pressure integration at every stage."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.plant import layout as PL
from physics.plant.model import PlantBuilder
from physics.plant.simulator import Simulator
from physics.seakeeping import layout as SL
from physics.seakeeping.dynamics_kernels import (
    PRESSURE_KEEP,
    PRESSURE_NEW,
    PRESSURE_SHARED,
    init_memory,
    rhs,
    step,
)
from physics.seakeeping.model import memory_size
from physics.waves import realise
from physics.waves.grid_kernels import component_phasors_about
from ship_env.config import TRAINING_FIDELITY


@pytest.fixture(scope="module")
def head_sea():
    return load(ScenarioConfig, "scenarios/head_hs6.5.yaml")


def _stage_load(builder, sea, scr, t, s, pressure):
    sk = builder.model.sk
    component_phasors_about(sea.amp, sea.omega, sea.k, sea.phase, t, 0.0, scr.wave_ph[0],
                            scr.wave_ph[1])
    forces = np.zeros(SL.N_OUTPUTS)
    rhs(sk, sea, scr, t, s, np.zeros(2), np.zeros(6), forces, np.zeros_like(s), pressure)
    return np.concatenate([scr.f3, scr.m3])       # earth axes


@pytest.mark.parametrize("case", ["calm, upright", "head sea, heeled"])
def test_shared_load_is_the_kept_one_moved_by_the_stiffness(head_sea, case):
    """The load at a pose that differs from the kept one by (dt / 2)^2 times typical
    accelerations (4 cm of heave, 2-3 mrad) against the kept load moved by the calm-water
    stiffness, earth axes. Upright in calm water the stiffness is the load's derivative: each
    degree of freedom alone is moved to round-off, and together to within 10 % of the change
    of the load (measured: heave force 0.2 %, pitch moment 0.1 %, roll moment 5.6 %, the
    second-order terms of the Euler angles with the pitch stiffness, 270 times the roll's).
    Heaved 0.3 m and heeled 0.1 rad in the head sea, the waves' crest lowers the roll
    stiffness and the heel couples heave and pitch into roll, which the calm-water matrix does
    not have: the moved load is still closer to the direct one than the kept load (measured
    for the roll moment: a third of the change made up); the motion-level comparison below
    bounds what is left."""
    b = PlantBuilder(dataclasses.replace(head_sea, fidelity=TRAINING_FIDELITY))
    sea, scr, _ = b.ship_arrays(realise(head_sea.sea_state, np.random.default_rng(5)))
    state = b.initial_state()
    s2 = state[b.idx[PL.I_SK]:b.idx[PL.I_SK] + b.idx[PL.I_N_SK]].copy()
    if case == "calm, upright":
        sea.amp[:] = 0.0
        frac = 0.1
    else:
        s2[SL.S_Z] += 0.3
        s2[SL.S_ROLL] += 0.1
        s2[SL.S_PITCH] += 0.01
        frac = 0.9
    s3 = s2.copy()
    s3[:6] += (0.002, 0.001, 0.04, 0.003, 0.002, 0.0005)
    t = 321.0
    kept = _stage_load(b, sea, scr, t, s2, PRESSURE_KEEP)
    shared = _stage_load(b, sea, scr, t, s3, PRESSURE_SHARED)
    direct = _stage_load(b, sea, scr, t, s3, PRESSURE_NEW)
    change = direct - kept
    for i in (2, 3, 4):           # heave force, roll and pitch moments
        assert abs(shared[i] - direct[i]) < frac * abs(change[i]), (i, shared, direct, kept)


def test_needs_rk4_and_the_stiffness(head_sea):
    sk = dataclasses.replace(head_sea.seakeeping, integrator=dataclasses.replace(
        head_sea.seakeeping.integrator, method="heun"))
    fid = dataclasses.replace(TRAINING_FIDELITY, pressure_integrations=3)
    with pytest.raises(ValueError, match="pressure_integrations"):
        PlantBuilder(dataclasses.replace(head_sea, seakeeping=sk, fidelity=fid))


def test_first_stage_reuses_only_this_seas_last_stage_at_this_time(head_sea):
    """With 2 integrations a step keeps its last stage's load for the next step's first. A
    scratch that kept a load of another sea (a new episode's sea at the same time) gives the
    result of a fresh scratch, bit for bit; the same sea at that time gives another (the
    kept load is used: here from a step that started from the same state, a step's motion
    away, so millimetres apart)."""
    fid = dataclasses.replace(TRAINING_FIDELITY, pressure_integrations=2)
    b = PlantBuilder(dataclasses.replace(head_sea, fidelity=fid))
    sk = b.model.sk
    s0 = b.initial_state()[b.idx[PL.I_SK]:b.idx[PL.I_SK] + b.idx[PL.I_N_SK]].copy()
    dt = sk.params[SL.P_DT]

    def one_step(sea, scr, t):
        s = s0.copy()
        mem = np.zeros(memory_size(sk))
        init_memory(mem, s, sk.params[SL.P_U_REF])
        step(sk, sea, scr, mem, t, s, np.full(2, 5e5), np.zeros(SL.N_OUTPUTS))
        return s

    sea_a, scr_a, _ = b.ship_arrays(realise(head_sea.sea_state, np.random.default_rng(1)))
    sea_b, scr_b, _ = b.ship_arrays(realise(head_sea.sea_state, np.random.default_rng(2)))
    one_step(sea_a, scr_a, 100.0 - dt)             # keeps sea a's load at t = 100 s
    assert scr_a.fk_keep[1, 13] == 100.0
    _, fresh, _ = b.ship_arrays(realise(head_sea.sea_state, np.random.default_rng(2)))
    np.testing.assert_array_equal(one_step(sea_b, scr_a, 100.0), one_step(sea_b, fresh, 100.0))
    one_step(sea_b, scr_b, 100.0 - dt)             # sea b's own load at t = 100 s
    kept = one_step(sea_b, scr_b, 100.0)
    assert not np.array_equal(kept, one_step(sea_b, fresh, 100.0))
    np.testing.assert_allclose(kept[:6], one_step(sea_b, fresh, 100.0)[:6], rtol=0, atol=5e-3)


@pytest.mark.parametrize("n_int", [pytest.param(3, marks=pytest.mark.slow), 2])
def test_head_sea_motions_and_power_with_shared_loads(head_sea, n_int):
    """Head seas Hs 6.5 m, 24 kn, two seeds of 600 s at the training fidelity: the brake-power
    standard deviation within 1 % of four pressure integrations per step (measured +0.5 and
    -0.2 % with 3 and with 2), heave and pitch within 0.5 % (measured -0.2 to -0.3 % and +0.04
    to +0.16 %)."""
    out = {}
    for n in (4, n_int):
        fid = dataclasses.replace(TRAINING_FIDELITY, pressure_integrations=n)
        rows = []
        for seed in (0, 1):
            r = Simulator(dataclasses.replace(head_sea, seed=seed, fidelity=fid)).run(600.0)
            rows.append([r["engine_power"].values.std(axis=0).mean(), r["heave"].values.std(),
                         r["pitch"].values.std()])
        out[n] = np.array(rows)
    np.testing.assert_allclose(out[n_int][:, 0], out[4][:, 0], rtol=1e-2)
    np.testing.assert_allclose(out[n_int][:, 1:], out[4][:, 1:], rtol=5e-3)
    assert not np.array_equal(out[n_int], out[4])
