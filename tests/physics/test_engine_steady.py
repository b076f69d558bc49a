"""Steady states of the cycle model along the propeller law; balances; mean-value error."""

from __future__ import annotations

import numpy as np
import pytest

from physics.engine.model import Engine
from physics.engine.reference import CLASS_RANGES
from physics.engine.scenarios import mean_value_error_steady
from physics.engine.testbed import steady_states

LOADS = (0.25, 0.5, 0.75, 0.85, 1.0)


@pytest.fixture(scope="module")
def cycle():
    return Engine.from_file(model="cycle")


@pytest.fixture(scope="module")
def mean_value():
    return Engine.from_file(model="mean_value")


@pytest.fixture(scope="module")
def points(cycle):
    return steady_states(cycle, LOADS, t_end=30.0)


def test_sfoc_range_and_minimum(points):
    sfoc = np.array([p.outputs["sfoc"] for p in points])
    assert np.all((sfoc > 170.0) & (sfoc < 200.0)), sfoc
    assert 0.7 <= LOADS[int(np.argmin(sfoc))] <= 0.9, sfoc


def test_trends_along_the_propeller_law(points):
    p_ca = np.array([p.outputs["p_im"] for p in points])
    afr = np.array([p.outputs["afr"] for p in points])
    t_turb = np.array([p.outputs["t_turb_out"] for p in points])
    assert np.all(np.diff(p_ca) > 0)          # charge air rises with load
    assert afr[-1] > afr[0] and afr[2] > afr[0]  # more air excess at high load
    assert t_turb[0] > t_turb[2] > t_turb[-1] - 30.0  # exhaust after turbine falls with load
    for p in points:
        assert p.outputs["surge_margin"] > 0.1  # well clear of surge on the propeller law


@pytest.mark.parametrize("quantity, key, offset, scale", [
    ("sfoc_g_kwh", "sfoc", 0.0, 1.0),
    ("charge_air_bar_abs", "p_im", 0.0, 1e-5),
    ("exhaust_after_turbine_c", "t_turb_out", -273.15, 1.0),
    ("exhaust_cylinder_outlet_c", "t_exh", -273.15, 1.0),
    ("air_fuel_ratio", "afr", 0.0, 1.0),
])
def test_within_class_ranges(points, quantity, key, offset, scale):
    for p in points:
        lo, hi = CLASS_RANGES[quantity][p.load]
        v = p.outputs[key] * scale + offset
        assert lo <= v <= hi, (quantity, p.load, v)


def test_energy_and_mass_balance(points):
    for p in points:
        b = p.balance
        # fuel energy = brake work + exhaust enthalpy + heat losses (+ unburnt), over 8 cycles
        assert abs(b.energy_residual) < 0.01
        assert abs(b.mass_residual) < 0.001
        # the storage change over the window is small: the point is steady
        assert abs(b.storage_change) < 0.01 * b.fuel_energy
        assert abs(b.mass_storage_change) < 0.001 * b.mass_in
        # and the shares are those of a medium-speed diesel
        assert 0.42 < b.brake_work / b.fuel_energy < 0.50
        assert 0.2 < b.exhaust_enthalpy / b.fuel_energy < 0.45


@pytest.mark.parametrize("model", ["cycle", "mean_value"])
def test_balance_closes_with_storage_in_a_transient(model, points):
    """In a transient the boundary fluxes alone do not balance; with the stored energy and mass
    of the control volumes they do: the kernels conserve energy and mass."""
    import math

    from physics.engine import layout as L
    from physics.engine.testbed import balance_of

    eng = Engine.from_file(model=model)
    p = points[1]
    state = eng.initial_state(p.load)
    if model == "cycle":
        state = p.state.copy()
    s0 = state.copy()
    out = eng.new_outputs()
    omega = p.outputs["omega"]
    for _ in range(100):  # 1 s with 40 % more fuel: receivers and turbocharger charge up
        eng.advance(state, 0.01, omega, 1.4 * p.fuel, out)
    b = balance_of(eng, s0, state)
    assert abs(b.energy_residual) > 1e-3
    assert abs(b.energy_residual - b.storage_change / b.fuel_energy) < 1e-9
    assert abs((b.mass_in - b.mass_out - b.mass_storage_change) / b.mass_in) < 1e-9
    assert math.isfinite(out[L.O_TORQUE])


def test_mean_value_against_cycle_steady(cycle, mean_value):
    _, rows = mean_value_error_steady(cycle, mean_value, LOADS, t_end=30.0)
    for r in rows:
        for k in ("torque", "sfoc", "p_im"):
            assert abs(r[k]) < 0.03, r


@pytest.mark.slow
def test_packaged_maps_are_those_of_the_cycle_model():
    """`shipsim engine maps` regenerates the packaged mean-value maps (same cycle model)."""
    from physics.engine.mapgen import generate_maps
    from physics.engine.model import load_engine_config
    from physics.engine.params import default_map_path, load_mv_maps

    cfg = load_engine_config()
    maps, _ = generate_maps(cfg)
    packaged, _ = load_mv_maps(default_map_path(cfg))
    for k in ("etav", "imep", "texh"):
        np.testing.assert_allclose(maps[k], packaged[k], rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize("model", ["cycle", "mean_value"])
@pytest.mark.parametrize("load", [0.25, 0.49, 0.75])
def test_steady_state_is_the_same_from_any_start(model, load, cycle, mean_value):
    """One steady state at a speed and torque, whatever the start: receivers and turbocharger
    from 10 % to 100 % load. Boost, SFOC, exhaust temperature and turbocharger speed agree
    within 0.5 % (a false low-efficiency region of the compressor table would let the
    turbocharger settle in a second match from a low start)."""
    from physics.engine.testbed import dynamometer_run, propeller_law

    eng = cycle if model == "cycle" else mean_value
    omega, torque = propeller_law(eng, load)
    rows = []
    for start in (0.1, 0.3, 0.6, 1.0):
        _, _, out, _ = dynamometer_run(eng, omega, torque, state=eng.initial_state(start),
                                       t_end=60.0)
        rows.append([out["p_im"], out["sfoc"], out["t_exh"], out["tc_speed"]])
    rows = np.array(rows)
    np.testing.assert_allclose(rows, np.broadcast_to(rows.mean(axis=0), rows.shape), rtol=0.005)
