"""Hostile and absurd inputs: YAML tricks, includes, bounds, the physical envelope, caches."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
import textwrap
import time
import warnings

import numpy as np
import pytest

from physics.config import ConfigError
from physics.config.base import from_mapping, to_mapping
from physics.config.loader import load, parse_yaml
from physics.config.scenario import ScenarioConfig
from physics.config.sea import SeaStateConfig


def _scenario_mapping(**changes):
    d = to_mapping(load(ScenarioConfig, "scenarios/head_hs6.5.yaml"))
    d.update(changes)
    return d


# --- YAML -----------------------------------------------------------------------------------
@pytest.mark.parametrize("text, message", [
    ("a: 1\na: 2\n", "duplicate key 'a'"),
    ("a: 012\n", "octal in YAML 1.1"),
    ("a: 1:30\n", "base-60"),
    ("a: 1:30.5\n", "base-60"),
    ("a: yes\n", "'yes' is a boolean in YAML 1.1"),
    ("a: Off\n", "'Off' is a boolean"),
])
def test_ambiguous_yaml_is_refused(text, message):
    with pytest.raises(ConfigError, match=message):
        parse_yaml(text, "x.yaml")


def test_yaml_1_2_numbers_and_plain_values_still_read():
    assert parse_yaml("a: 1e6\nb: 0\nc: -0.5\nd: true\ne: 0x10\nf: '012'\n") == {
        "a": 1e6, "b": 0, "c": -0.5, "d": True, "e": 16, "f": "012"}


def test_alias_bomb_is_refused_quickly_with_a_short_message():
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 10):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]")
    lines.append("hs: *a9")
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match="expands to more than") as exc:
        parse_yaml("\n".join(lines), "bomb.yaml")
    assert time.perf_counter() - t0 < 5.0 and len(str(exc.value)) < 2000


def test_values_in_messages_are_cut():
    """A long value is echoed cut (an alias-expanded or huge value once made a 350 MB
    message)."""
    big = ["x" * 1000] * 1000
    with pytest.raises(ConfigError) as exc:
        from_mapping(SeaStateConfig, {"hs": big, "tz": 10.0})
    assert len(str(exc.value)) < 500


def test_integers_beyond_range_are_refused_by_name():
    with pytest.raises(ConfigError, match="'sea_state.hs'.*beyond the 64-bit range"):
        d = _scenario_mapping()
        d["sea_state"]["hs"] = 10**400
        from_mapping(ScenarioConfig, d)
    with pytest.raises(ConfigError, match="'seed'.*out of range.*< 4.29497e\\+09"):
        from_mapping(ScenarioConfig, _scenario_mapping(seed=2**32))
    with pytest.raises(ConfigError, match="'seed': an integer beyond the 64-bit range"):
        from_mapping(ScenarioConfig, _scenario_mapping(seed=2**64))


# --- includes ---------------------------------------------------------------------------------
def test_includes_stay_inside_the_allowed_folders(tmp_path, monkeypatch):
    ship = load(ScenarioConfig, "scenarios/head_hs6.5.yaml").ship
    (tmp_path / "other").mkdir()
    (tmp_path / "mine").mkdir()
    import yaml

    (tmp_path / "other" / "ship.yaml").write_text(yaml.safe_dump(to_mapping(ship)))
    d = _scenario_mapping(ship="../other/ship.yaml")
    scen = tmp_path / "mine" / "scenario.yaml"
    scen.write_text(yaml.safe_dump(d))
    monkeypatch.delenv("SHIPSIM_CONFIG_PATH", raising=False)
    with pytest.raises(ConfigError, match="lies outside the folders.*SHIPSIM_CONFIG_PATH"):
        load(ScenarioConfig, scen)
    d["ship"] = str(tmp_path / "other" / "ship.yaml")          # absolute: the same rule
    scen.write_text(yaml.safe_dump(d))
    with pytest.raises(ConfigError, match="lies outside"):
        load(ScenarioConfig, scen)
    monkeypatch.setenv("SHIPSIM_CONFIG_PATH", str(tmp_path / "other"))
    assert load(ScenarioConfig, scen).ship == ship
    # next to the including file, and the configs root, are always allowed
    (tmp_path / "mine" / "ship.yaml").write_text(yaml.safe_dump(to_mapping(ship)))
    d["ship"] = "ship.yaml"
    scen.write_text(yaml.safe_dump(d))
    monkeypatch.delenv("SHIPSIM_CONFIG_PATH")
    assert load(ScenarioConfig, scen).ship == ship


def test_a_folder_given_as_a_config_is_not_a_file(tmp_path):
    with pytest.raises(ConfigError, match="is a folder, not a file"):
        load(ScenarioConfig, tmp_path)


# --- physical bounds --------------------------------------------------------------------------
def test_sea_beyond_breaking_is_refused_and_steep_seas_warned():
    with pytest.raises(ConfigError, match="beyond the breaking limit"):
        from_mapping(SeaStateConfig, {"hs": 6.5, "tz": 0.1})
    with pytest.warns(UserWarning, match="steeper than open-ocean seas"):
        from_mapping(SeaStateConfig, {"hs": 7.0, "tz": 5.0})         # Hs/Lp 0.11
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        from_mapping(SeaStateConfig, {"hs": 6.5, "tz": 12.5})       # the seed's sea, 0.025


def test_effective_wave_height_is_bounded():
    with pytest.raises(ConfigError, match=r"hs x wave_scale = 6.5 x 4 = 26 m"):
        from_mapping(ScenarioConfig, _scenario_mapping(wave_scale=4.0))
    d = _scenario_mapping(wave_scale=2.0)
    d["sea_state"].update(hs=4.0, tz=4.0)      # Hs/Lp 0.097 as given, 0.19 as realised
    with pytest.warns(UserWarning), pytest.raises(ConfigError, match="wave_scale.*breaking"):
        from_mapping(ScenarioConfig, d)


def test_propeller_outside_the_hull_is_refused():
    d = _scenario_mapping()
    d["propulsion"]["propeller"]["position"] = [-84.5, 5.4, -2000.0]
    with pytest.raises(ConfigError, match="propeller.position.*z \\+ vcg = -1986.92 m.*allowed"):
        from_mapping(ScenarioConfig, d)
    d["propulsion"]["propeller"]["position"] = [3000.0, 5.4, -10.48]
    with pytest.raises(ConfigError, match="x \\+ lcg"):
        from_mapping(ScenarioConfig, d)


def test_absurd_turbocharger_inertia_is_refused():
    d = _scenario_mapping()
    d["engine"]["turbocharger"]["inertia"] = 1e-12
    with pytest.raises(ConfigError, match="turbocharger.inertia.*0.1 <= value"):
        from_mapping(ScenarioConfig, d)


def _short_run(sc=None, **changes):
    from physics.plant.simulator import Simulator
    from ship_env.batch import TRAINING_FIDELITY

    sc = sc or load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    return Simulator(dataclasses.replace(sc, fidelity=TRAINING_FIDELITY, **changes))


def test_leaving_the_envelope_stops_with_a_named_status():
    """A turbocharger above its overspeed limit and a propeller taking power from the water
    stop the run with their own status (the plant's limits lowered/raised so that the reference
    plant crosses them)."""
    from physics.plant import layout as L

    sim = _short_run()
    sim.builder.model.ctl[L.K_TC_TRIP] = 100.0          # rad/s, far below its running speed
    ds = sim.run(5.0, settle=0.0)
    assert ds.attrs["stop_reason"] == "turbocharger overspeed"
    assert ds.sizes["time"] <= 1


def test_side_status_kernel():
    from physics.engine import layout as EL
    from physics.plant import layout as L
    from physics.plant.kernels import side_status
    from physics.propeller import propeller_kernels as PK

    ctl = np.zeros(L.N_CTL)
    ctl[L.K_STALL_SPEED], ctl[L.K_TRIP_SPEED], ctl[L.K_TC_TRIP] = 10.0, 60.0, 1900.0
    eo, po = np.zeros(EL.N_OUTPUTS), np.zeros(PK.N_OUTPUTS)
    eo[EL.O_TC_SPEED], po[PK.O_TORQUE] = 1500.0, 1e5
    assert side_status(eo, po, 50.0, ctl) == L.ST_OK
    assert side_status(eo, po, 5.0, ctl) == L.ST_STALL
    assert side_status(eo, po, 70.0, ctl) == L.ST_OVERSPEED
    eo[EL.O_TC_SPEED] = 2000.0
    assert side_status(eo, po, 50.0, ctl) == L.ST_TC_OVERSPEED
    eo[EL.O_TC_SPEED], po[PK.O_TORQUE] = 1500.0, -1.0
    assert side_status(eo, po, 50.0, ctl) == L.ST_WINDMILLING


def test_runs_that_would_not_fit_in_memory_are_refused_up_front(monkeypatch):
    import physics.memory

    monkeypatch.setattr(physics.memory, "available_memory", lambda: 2**30)
    sim = _short_run(output_interval=0.5)
    t0 = time.perf_counter()
    with pytest.raises(MemoryError, match="would need about .* GiB; this machine has 1 GiB"):
        sim.run(900_000.0)
    assert time.perf_counter() - t0 < 1.0
    with pytest.raises(ValueError, match=r"duration = 1e\+12 s; allowed: 0 < duration <= 1e\+06"):
        sim.run(1e12)


# --- the numba cache --------------------------------------------------------------------------
def test_truncated_numba_cache_is_recompiled(tmp_path):
    """A truncated cache index and data file (a full disk, a killed process) are a cache miss
    with a warning, not an UnpicklingError at every later start."""
    (tmp_path / "kmod.py").write_text(textwrap.dedent("""
        from physics._jit import njit

        @njit
        def f(x):
            return 2.0 * x + 1.0
    """))
    run = [sys.executable, "-W", "always", "-c", "import kmod; print(kmod.f(2.0))"]
    env = {**__import__("os").environ, "PYTHONPATH": str(tmp_path)}
    first = subprocess.run(run, env=env, capture_output=True, text=True, check=True)
    assert first.stdout.strip() == "5.0"
    files = list((tmp_path / "__pycache__").glob("kmod.f-*.nb*"))
    assert {f.suffix for f in files} == {".nbi", ".nbc"}
    for f in files:
        f.write_bytes(f.read_bytes()[:20])
    second = subprocess.run(run, env=env, capture_output=True, text=True)
    assert second.returncode == 0, second.stderr[-2000:]
    assert second.stdout.strip() == "5.0" and "unreadable" in second.stderr
    third = subprocess.run(run, env=env, capture_output=True, text=True, check=True)
    assert "unreadable" not in third.stderr        # rewritten


# --- seeds of the envs --------------------------------------------------------------------------
def test_env_seeds_are_bounded_like_every_other_seed():
    import gymnasium

    import ship_env  # noqa: F401
    from ship_env.vector import ShipPropulsionVectorEnv

    fid = {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value",
           "motion_dt": 0.5, "propulsion_substeps": 5}
    env = gymnasium.make("ShipPropulsion-v0", settle=5.0, fidelity=fid)
    with pytest.raises(ValueError, match=r"seed = 18446744073709551616; allowed: an integer in"):
        env.reset(seed=2**64)
    venv = ShipPropulsionVectorEnv(2, settle=5.0, fidelity=fid)
    with pytest.raises(ValueError, match=r"seed of ship 1 = 4294967296"):
        venv.reset(seed=2**32 - 1)


def test_negative_gm_is_refused_with_the_reason():
    """A CG above the metacentre: a named error with GM and the KM to stay below, not a
    math domain error from a square root deep in the model build."""
    import dataclasses

    from physics.config import load
    from physics.config.scenario import ScenarioConfig
    from physics.plant.model import PlantBuilder

    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    high = dataclasses.replace(sc.ship, mass=dataclasses.replace(sc.ship.mass, vcg=25.0))
    with pytest.raises(ValueError, match=r"mass.vcg = 25.0 m gives a metacentric height GM = "
                                         r"-[0-9.]+ m .* allowed: GM > 0, i.e. mass.vcg below "
                                         r"KM = [0-9.]+ m"):
        PlantBuilder(dataclasses.replace(sc, ship=high))
