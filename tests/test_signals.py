"""The signal schema (physics.plant.signals) and every table derived from it.

Each derived table (the kernels' layout constants, the Simulator's dataset, the observations and
their docstring table, the infos, the evaluation's histories) is checked against the schema, so
that a change in one of them that the schema does not know fails here.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.constants import KNOT, RPM
from physics.plant import layout as L
from physics.plant import signals as S

ROOT = Path(__file__).resolve().parents[1]
FAST_FIDELITY = {"mesh_scale": 0.5, "n_components": 30, "engine_model": "mean_value"}


def test_columns_are_the_schema_order_without_gaps():
    cols = [S.column(s.name) for s in S.SHIP]
    cols += [S.column(s.name, side) for side in (0, 1) for s in S.SIDE]
    cols += [S.column(s.name) for s in S.BATTERY] + [S.column("status")]
    assert cols == list(range(S.N_OUTPUTS))
    n_names = len({s.name for s in (*S.SHIP, *S.SIDE, *S.BATTERY, S.STATUS)})
    assert n_names == S.N_OUTPUTS - S.N_SIDE


def test_layout_constants_are_the_schema_columns():
    """Every O_/B_ constant is an absolute column and every S_ constant an offset of a side
    block; together they name every output exactly once."""
    names = {k: v for k, v in vars(L).items() if re.fullmatch(r"[OSB]_[A-Z_]+", k)}
    absolute = sorted(v for k, v in names.items() if k[0] in "OB")
    side = sorted(v for k, v in names.items() if k[0] == "S")
    assert absolute == list(range(S.N_SHIP)) + list(range(S.O_BATTERY, S.N_OUTPUTS))
    assert side == list(range(S.N_SIDE))
    assert L.N_OUTPUTS == S.N_OUTPUTS and L.N_SIDE == S.N_SIDE and L.O_STATUS == S.O_STATUS
    assert L.S_ENGINE_POWER == S.offset("engine_power")
    assert S.side_column(L.S_ENGINE_POWER, 1) == S.column("engine_power", 1)
    assert (L.C_MACHINE, L.C_SETPOINT, L.N_CONTROLS) == (0, 2, 4)


def test_look_ups_refuse_bad_names_and_sides():
    with pytest.raises(KeyError, match="not a plant output"):
        S.column("engine_power_port")
    with pytest.raises(ValueError, match="per side"):
        S.column("engine_power")
    with pytest.raises(ValueError, match="not per side"):
        S.column("soc", 0)
    with pytest.raises(KeyError, match="not a plant control"):
        S.control_column("rudder", 0)
    with pytest.raises(ValueError, match="no conversion"):
        S.convert(1.0, "m", "kn")


def test_conversions():
    assert S.convert(KNOT, "m/s", "kn") == pytest.approx(1.0, rel=1e-15)
    assert S.convert(100 * RPM, "rad/s", "rpm") == pytest.approx(100.0, rel=1e-15)
    assert S.convert(1.0, "rev/s", "rpm") == 60.0
    assert S.convert(273.15, "K", "degC") == 0.0
    assert S.convert(math.pi, "rad", "deg") == pytest.approx(180.0, rel=1e-15)


def test_no_side_block_arithmetic_outside_the_schema():
    pattern = re.compile(r"\bO_SIDE\b|\bL\.O_BATTERY\b|\*\s*(L\.)?N_SIDE\b")
    bad = []
    paths = [p for pkg in ("physics", "ship_env", "agents", "shipsim", "tests", "benchmarks")
             for p in (ROOT / pkg).rglob("*.py")]
    for path in sorted(paths):
        if path == ROOT / "physics" / "plant" / "signals.py" or path == Path(__file__).resolve():
            continue
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if pattern.search(line):
                bad.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not bad, "\n".join(bad)


def test_every_output_is_written_by_a_plant_step():
    from physics.plant.kernels import plant_step
    from physics.plant.model import PlantBuilder

    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    sc = dataclasses.replace(sc, fidelity=dataclasses.replace(sc.fidelity, **FAST_FIDELITY))
    b = PlantBuilder(sc)
    sea, scr, pw = b.ship_arrays(b.sea(1))
    state = b.initial_state()
    out = np.full(S.N_OUTPUTS, np.nan)
    plant_step(b.model, sea, scr, pw, state, b.new_memory(state), np.zeros(S.N_CONTROLS), out)
    assert np.all(np.isfinite(out))


def test_the_simulator_dataset_is_the_recorded_signals():
    from physics.plant.simulator import Simulator

    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    sc = dataclasses.replace(sc, fidelity=dataclasses.replace(sc.fidelity, **FAST_FIDELITY))
    ds = Simulator(sc).run(2.0, settle=1.0)
    recorded = {s.name: s for s in (*S.SHIP, *S.SIDE, *S.BATTERY, S.STATUS) if s.record_unit}
    assert set(ds.data_vars) == set(recorded)
    for name, sig in recorded.items():
        assert ds[name].attrs["units"] == sig.record_unit
        assert ds[name].attrs["long_name"] == sig.description
        assert ("side" in ds[name].dims) == S.is_per_side(name)
    # one value checked through its conversion: the engine speed in rpm
    assert float(ds["engine_rpm"].isel(time=-1, side=0)) == pytest.approx(514.0, rel=0.05)


def test_observations_follow_the_schema_and_the_docstring_shows_them():
    import ship_env
    from ship_env.spaces import OBSERVATIONS, observation_table

    for name, ob in OBSERVATIONS.items():
        sig = S.signal(ob.signal)
        assert ob.unit == sig.unit
        assert (ob.side is not None) == S.is_per_side(ob.signal), name
        if ob.side is not None:
            assert name.endswith(S.SIDE_LABELS[ob.side])
    table = observation_table()
    doc = ship_env.ShipPropulsionEnv.__doc__
    assert table.splitlines()[3] in doc
    from ship_env.spaces import DEFAULT_OBSERVATIONS

    for name, ob in OBSERVATIONS.items():
        i = str(DEFAULT_OBSERVATIONS.index(name)) if name in DEFAULT_OBSERVATIONS else "opt-in"
        row = next(r for r in table.splitlines() if r.split()[:2] == [i, name])
        assert row.split()[2] == ob.unit.split()[0]


def test_infos_follow_the_schema_and_the_evaluation_reads_them():
    import ship_env
    from agents.evaluate import HISTORY_INFOS
    from ship_env.infos import INFOS

    env = ship_env.ShipPropulsionEnv(fidelity=FAST_FIDELITY)
    _, info0 = env.reset(seed=0)
    _, _, _, _, info = env.step(np.zeros(2))
    assert list(info) == [e.name for e in INFOS]
    assert list(info0) == [e.name for e in INFOS if not e.name.startswith("reward_")]
    out = env.unwrapped.outputs
    for e in INFOS:
        if e.source == "output":
            assert info[e.name] == pytest.approx(out[S.column(e.key, e.side)], rel=1e-15)
            assert e.units == S.signal(e.key).unit
    names = {e.name for e in INFOS}
    for key, entries in HISTORY_INFOS.items():
        assert set(entries) <= names, key
        assert len({next(e.units for e in INFOS if e.name == n) for n in entries}) == 1
