"""Bad inputs give clear errors; the model variant is chosen by the config."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml

from physics.config.base import ConfigError
from physics.config.loader import config_root
from physics.constants import BAR, RPM
from physics.engine import layout as L
from physics.engine.model import Engine, load_engine_config
from physics.engine.params import build_engine_params
from physics.engine.turbomaps import check_compressor_map, compressor_grid


def _write(tmp_path, mutate):
    data = yaml.safe_load((config_root() / "engines/medium_speed_12v51.yaml").read_text())
    mutate(data)
    path = tmp_path / "engine.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_negative_lhv_is_refused(tmp_path):
    path = _write(tmp_path, lambda d: d["fuel"].__setitem__("lhv", -42.7e6))
    with pytest.raises(ConfigError, match=r"fuel\.lhv.*J/kg"):
        load_engine_config(path)


def test_wrong_sign_gain_in_the_engine_file(tmp_path):
    path = _write(tmp_path, lambda d: d["governor"].__setitem__("kp", -5.0))
    with pytest.raises(ConfigError, match=r"governor\.kp"):
        load_engine_config(path)


def test_map_that_misses_the_design_point(tmp_path):
    n, h = compressor_grid()
    speed = n[n <= 0.9]  # stops short of the design speed line
    flow = np.ones((speed.size, h.size))
    with pytest.raises(ValueError, match="design speed 1.0"):
        check_compressor_map(speed, h, flow)
    mfile = tmp_path / "short_map.npz"
    np.savez(mfile, speed=speed, head=h, flow=flow, efficiency=flow, surge_k=1.7)
    cfg = load_engine_config()
    comp = dataclasses.replace(cfg.turbocharger.compressor, map_file=str(mfile))
    bad = dataclasses.replace(cfg, turbocharger=dataclasses.replace(cfg.turbocharger,
                                                                     compressor=comp))
    with pytest.raises(ValueError, match="must cover the design point"):
        build_engine_params(bad)
    # a map whose flow at the design point is not 1 is refused too
    with pytest.raises(ValueError, match="design point is 0.5"):
        check_compressor_map(n, h, np.full((n.size, h.size), 0.5))


def test_firing_interval_must_be_whole_degrees(tmp_path):
    cfg = load_engine_config()
    bad = dataclasses.replace(cfg, geometry=dataclasses.replace(cfg.geometry, n_cylinders=7))
    allowed = r"1, 2, 3, 4, 5, 6, 8, 9, 10, 12, 15, 16, 18, 20, 24"
    with pytest.raises(ValueError, match=rf"n_cylinders = 7 .*allowed {allowed}\)"):
        build_engine_params(bad)
    # the file is refused on load, with the same list
    with pytest.raises(ConfigError, match=rf"geometry.*n_cylinders = 7 .*allowed: {allowed} "):
        load_engine_config(_write(tmp_path, lambda d: d["geometry"].__setitem__("n_cylinders", 7)))
    # and 15 (48 deg) is a valid count
    ok = load_engine_config(_write(tmp_path, lambda d: d["geometry"].__setitem__("n_cylinders",
                                                                               15)))
    assert build_engine_params(ok, mv_maps=False)[L.P_NCYL] == 15


def _set(*keys_value):
    *keys, value = keys_value

    def mutate(d):
        for k in keys[:-1]:
            d = d[k]
        d[keys[-1]] = value
    return mutate


UNIT_SLIPS = {
    "rated power in kW": (
        _set("geometry", "rated_power", 12000.0),
        r"'geometry': rated_power = 12000 \[W\] gives a brake mean effective pressure of "
        r"0\.019 \[bar\].*allowed: 3 <= bmep <= 35 \[bar\]"),
    "rated speed in rad/s": (
        _set("geometry", "rated_speed_rpm", 514.0 * RPM),
        r"'geometry': rated_power = 1.2e\+07 \[W\].*182 \[bar\].*rated_speed_rpm = 53.8"),
    "full-rack fuel x10": (
        _set("fuel", "full_rack_fuel", 0.135),
        r"fuel\.full_rack_fuel = 0\.135 \[kg\] is 11\.3 x the rated fuel.*allowed: 0\.8 <= "
        r"full_rack_fuel / rated fuel <= 2\.5 \[-\]"),
    "smoke limiter in Pa": (
        _set("governor", "smoke_charge_air_bar", [1.0e5, 1.5e5, 2.0e5, 2.5e5, 3.5e5, 4.5e5]),
        r"'governor\.smoke_charge_air_bar\[0\]': out of range: got 100000\.0 \[bar\]; "
        r"allowed: 0 < value <= 12 \[bar\]"),
    "torque limiter in rad/s": (
        _set("governor", "torque_speed_rpm", [v * RPM for v in (150, 300, 400, 450, 514, 560)]),
        r"governor\.torque_speed_rpm \(first breakpoint\) = 15\.708 \[rpm\] is 0\.0306 x the "
        r"rated speed.*allowed: 0\.05 \.\. 1\.5 x rated"),
    "setpoint x10": (
        _set("governor", "setpoint_max_rpm", 5400.0),
        r"'governor\.setpoint_max_rpm': out of range: got 5400\.0 \[rpm\]; allowed: 0 < value "
        r"<= 4000 \[rpm\]"),
    "setpoint above rated": (
        _set("governor", "setpoint_max_rpm", 1000.0),
        r"governor\.setpoint_max_rpm = 1000 \[rpm\] is 1\.95 x the rated speed.*0\.5 \.\. "
        r"1\.25 x rated"),
    "friction in bar": (
        _set("friction", {"a": 0.75, "b": 0.04, "c": 0.008}),
        r"friction: a = 0\.75 \[Pa\].*2\.01e-05 \[bar\].*allowed: 0\.1 <= FMEP <= 10 "
        r"\[bar\] \(are the coefficients in Pa"),
    "compressor speed in rad/s": (
        _set("turbocharger", "compressor", "design_speed_rpm", 15000.0 * RPM),
        r"'turbocharger\.compressor': design_speed_rpm = 1570\.8 \[rpm\].*flow coefficient of "
        r"0\.000877.*allowed: 0\.005 <= flow coefficient <= 0\.5 \[-\]"),
    "compressor speed below range": (
        _set("turbocharger", "compressor", "design_speed_rpm", 250.0),
        r"'turbocharger\.compressor\.design_speed_rpm': out of range: got 250\.0 \[rpm\]; "
        r"allowed: 1000 <= value <= 300000 \[rpm\]"),
    "turbocharger inertia x1000": (
        _set("turbocharger", "inertia", 4000.0),
        r"'turbocharger\.inertia': out of range: got 4000\.0 \[kg m\^2\]; allowed: 0\.1 <= value "
        r"<= 100 \[kg m\^2\]"),
    "exhaust valve open over a cycle": (
        _set("exhaust_valves", "closes_deg", 900.0),
        r"'exhaust_valves': closes_deg = 900\.0 \[deg\] is 772 \[deg\] after opens_deg = 128\.0"
        r" \[deg\].*60 < closes_deg - opens_deg <= 360 \[deg\]"),
    "inlet valve open in the expansion": (
        _set("inlet_valves", {"n_valves": 2, "diameter": 0.16, "max_lift": 0.045,
                              "opens_deg": 150.0, "closes_deg": 400.0,
                              "discharge_coefficient": 0.7}),
        r"inlet_valves\.opens_deg = 150 \[deg\]: the inlet valve would be open during the "
        r"expansion stroke.*allowed: 180 <= inlet opening \[deg\]"),
    "inlet valve open at TDC": (
        _set("inlet_valves", {"n_valves": 2, "diameter": 0.16, "max_lift": 0.045,
                              "opens_deg": 450.0, "closes_deg": 730.0,
                              "discharge_coefficient": 0.7}),
        r"inlet_valves\.closes_deg = 730 \[deg\]: the inlet valve would still be open at firing "
        r"TDC.*allowed: inlet closing <= 714 \[deg\]"),
    "exhaust opens after the inlet": (
        _set("exhaust_valves", {"n_valves": 2, "diameter": 0.15, "max_lift": 0.045,
                                "opens_deg": 330.0, "closes_deg": 500.0,
                                "discharge_coefficient": 0.7}),
        r"exhaust_valves\.opens_deg = 330 \[deg\] must come before the inlet opening 310"),
}


@pytest.mark.parametrize("case", list(UNIT_SLIPS))
def test_unit_slips_are_refused(tmp_path, case):
    """Each error names the field, the value and unit, and the allowed range."""
    mutate, message = UNIT_SLIPS[case]
    with pytest.raises(ConfigError, match=message):
        load_engine_config(_write(tmp_path, mutate))


def test_shipped_engine_passes_the_plausibility_checks():
    cfg = load_engine_config()
    g = cfg.geometry
    assert 18.0 < g.rated_bmep / BAR < 20.0
    # the config's rated fuel is the engine's (full-rack check)
    from physics.engine.params import rated_fuel_per_cycle

    assert g.rated_fuel_per_cycle == pytest.approx(rated_fuel_per_cycle(cfg), rel=1e-12)
    assert 0.05 < cfg.turbocharger.compressor.design_flow_coefficient < 0.1


def test_mean_value_without_maps_is_refused(tmp_path):
    cfg = load_engine_config()
    cfg = dataclasses.replace(cfg, name="no_such_engine", model="mean_value")
    with pytest.raises(ValueError, match="no mean-value maps"):
        Engine.from_config(cfg)


def test_model_is_selected_by_config(tmp_path):
    path = _write(tmp_path, lambda d: d.__setitem__("model", "mean_value"))
    eng = Engine.from_file(path)
    assert eng.model == "mean_value"
    assert eng.n_states == L.N_STATES_MV
    assert Engine.from_file().model == "cycle"
    with pytest.raises(ConfigError, match="model"):
        load_engine_config(_write(tmp_path, lambda d: d.__setitem__("model", "tabular")))


def test_stopped_crankshaft_is_reported():
    eng = Engine.from_file()
    s = eng.initial_state()
    out = eng.new_outputs()
    eng.advance(s, 0.01, 0.0, 0.01, out)
    assert out[L.O_STATUS] == 2.0


def test_test_bed_and_advance_refuse_bad_input():
    from physics.engine.testbed import propeller_law

    eng = Engine.from_file(model="mean_value")
    for load in (75.0, -0.5, 0.0):
        with pytest.raises(ValueError, match="share of MCR, not a percentage"):
            propeller_law(eng, load)
    s, out = eng.initial_state(0.5), eng.new_outputs()
    with pytest.raises(ValueError, match=r"dt = -0.5 s"):
        eng.advance(s, -0.5, 50.0, 0.01, out)
    with pytest.raises(ValueError, match="fuel = -0.01 kg"):
        eng.advance(s, 0.01, 50.0, -0.01, out)
    with pytest.raises(ValueError, match="omega"):
        eng.advance(s, 0.01, float("nan"), 0.01, out)


def test_mean_value_maps_belong_to_their_engine_configuration():
    """The packaged maps carry the hash of the configuration they were made from: a variant of
    the packaged engine under the same name gets none (the mean-value model refuses to run),
    and naming the packaged file for it is refused."""
    from physics.engine.params import cycle_config_hash, default_map_path

    cfg = load_engine_config()
    assert Engine.from_config(cfg, model="mean_value").params[L.P_MV_OK] == 1.0
    variant = dataclasses.replace(cfg, geometry=dataclasses.replace(
        cfg.geometry, compression_ratio=cfg.geometry.compression_ratio - 2.0))
    assert cycle_config_hash(variant) != cycle_config_hash(cfg)
    # the governor and the model variant do not enter the maps
    assert cycle_config_hash(dataclasses.replace(cfg, model="mean_value")) == \
        cycle_config_hash(cfg)
    assert Engine.from_config(variant).params[L.P_MV_OK] == 0.0
    with pytest.raises(ValueError, match="no mean-value maps made from its configuration"):
        Engine.from_config(variant, model="mean_value")
    with pytest.raises(ValueError, match="made for another engine configuration"):
        Engine.from_config(variant, model="mean_value", mv_maps=default_map_path(cfg))
