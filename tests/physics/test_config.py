"""Config layer: typed frozen objects, validation errors naming file, key, value, unit, range."""

import dataclasses
from dataclasses import dataclass

import numpy as np
import pytest

from physics.config import ConfigError, SeaStateConfig, config_root, load, param
from physics.config.base import from_mapping, to_mapping
from physics.config.scenario import SIMULATOR_DISCRETISATIONS, ScenarioConfig
from physics.constants import KNOT


def write(tmp_path, text, name="sea.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


GOOD = "hs: 6.5\ntz: 12.5\ngamma: 3.3\nheading_deg: 180\n"


def test_shipped_seastates_load():
    names = sorted((config_root() / "seastates").glob("*.yaml"))
    assert len(names) >= 4
    for p in names:
        cfg = load(SeaStateConfig, p)
        assert cfg.hs >= 0


def test_loaded_config_is_frozen_and_typed(tmp_path):
    cfg = load(SeaStateConfig, write(tmp_path, GOOD))
    assert isinstance(cfg.hs, float)
    assert cfg.heading == pytest.approx(3.141592653589793)
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.hs = 1.0
    assert to_mapping(cfg)["discretisation"]["n_components"] == 100


@pytest.mark.parametrize(
    ("text", "key", "pieces"),
    [
        ("hs: -1.0\ntz: 12.5\n", "hs", ["-1.0", "[m]", "0 <= value <= 30"]),
        ("hs: 6.5\ntz: 0.0\n", "tz", ["0.0", "[s]", "0 < value <= 40"]),
        ("hs: 6.5\ntz: -3\n", "tz", ["-3", "[s]"]),
        ("hs: 6.5\ntz: 12.5\ngamma: 0.5\n", "gamma", ["0.5", "1 <= value <= 20"]),
        ("hs: 6.5\ntz: 12.5\nhss: 3\n", "hss", ["unknown key", "known keys"]),
        ("hs: six\ntz: 12.5\n", "hs", ["expected a number", "'six'", "[m]"]),
        ("hs: 6.5\ntz: 12.5\ndiscretisation:\n  n_components: 10.5\n",
         "discretisation.n_components", ["expected an integer", "10.5"]),
        ("hs: 6.5\ntz: 12.5\ndiscretisation:\n  method: spline\n",
         "discretisation.method", ["'spline'", "one of"]),
        ("tz: 12.5\n", "hs", ["missing required key", "[m]"]),
        ("hs: 6.5\ntz: 12.5\ntp: 14\n", "", ["exactly one of 'tz' and 'tp'"]),
        ("hs: 6.5\ntz: .nan\n", "tz", ["not a finite number"]),
        ("hs: true\ntz: 12.5\n", "hs", ["expected a number"]),
    ],
)
def test_bad_values_name_file_key_value_unit_range(tmp_path, text, key, pieces):
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        load(SeaStateConfig, path)
    msg = str(info.value)
    assert str(path) in msg
    assert info.value.key == key
    if key:
        assert f"'{key}'" in msg
    for piece in pieces:
        assert piece in msg


def test_invalid_yaml_and_empty_file(tmp_path):
    with pytest.raises(ConfigError, match="invalid YAML"):
        load(SeaStateConfig, write(tmp_path, "hs: [1, 2\n"))
    with pytest.raises(ConfigError, match="empty"):
        load(SeaStateConfig, write(tmp_path, ""))


def test_missing_file_lists_places_searched():
    with pytest.raises(ConfigError, match="not found; looked in"):
        load(SeaStateConfig, "seastates/no_such_sea.yaml")


@dataclass(frozen=True)
class _Case:
    name: str = param(doc="case name")
    sea_state: SeaStateConfig = param(doc="the sea")
    speed_kn: float = param(unit="kn", ge=0.0, le=40.0, doc="ship speed")

    @property
    def speed(self) -> float:
        return self.speed_kn * KNOT


def test_composition_by_file_name_and_inline(tmp_path):
    write(tmp_path, GOOD, "heavy.yaml")
    case = load(_Case, write(tmp_path, "name: a\nsea_state: heavy.yaml\nspeed_kn: 24\n", "c.yaml"))
    assert case.sea_state.hs == 6.5
    assert case.speed == pytest.approx(12.3467, rel=1e-4)
    # a file from the shipped configs root
    case2 = from_mapping(_Case, {"name": "b", "sea_state": "seastates/head_hs4.5_tz9.0.yaml",
                                 "speed_kn": 15})
    assert case2.sea_state.tz == 9.0
    # errors inside an included file name that file
    bad = write(tmp_path, "hs: 6.5\ntz: 12.5\ngamma: 0.2\n", "bad.yaml")
    with pytest.raises(ConfigError) as info:
        load(_Case, write(tmp_path, "name: a\nsea_state: bad.yaml\nspeed_kn: 24\n", "c2.yaml"))
    assert str(bad) in str(info.value)
    assert "gamma" in str(info.value)
    # nested key path for an inline section
    with pytest.raises(ConfigError) as info:
        from_mapping(_Case, {"name": "c", "speed_kn": 5,
                             "sea_state": {"hs": 1.0, "tz": 5.0, "heading_deg": 999}})
    assert info.value.key == "sea_state.heading_deg"
    with pytest.raises(ConfigError, match=r"\[kn\]"):
        from_mapping(_Case, {"name": "c", "speed_kn": 50,
                             "sea_state": "seastates/still_water.yaml"})


SCENARIO = ("name: s\nship: ships/ropax.yaml\nseakeeping: seakeeping/ropax.yaml\n"
            "propulsion: propulsion/ropax_twin_screw.yaml\n"
            "engine: engines/medium_speed_12v51.yaml\nspeed_kn: 24.0\nsea_state: {sea}\n")


@pytest.mark.parametrize("disc", ["  method: random_in_bins\n", "  n_components: 50\n"])
def test_scenario_refuses_a_discretisation_the_simulator_does_not_run(tmp_path, disc):
    """The coupled simulator realises the sea on the wavenumber grid only: a scenario whose sea
    says random_in_bins (explicitly or by default) is refused on load, not silently re-gridded."""
    write(tmp_path, GOOD + "discretisation:\n" + disc, "sea.yaml")
    path = write(tmp_path, SCENARIO.format(sea="sea.yaml"), "scenario.yaml")
    with pytest.raises(ConfigError) as info:
        load(ScenarioConfig, path)
    assert info.value.file == str(path)
    assert info.value.key == "sea_state.discretisation.method"
    msg = str(info.value)
    for piece in (str(path), "'sea_state.discretisation.method'", "'random_in_bins'",
                  "allowed: 'wavenumber_grid'"):
        assert piece in msg
    # the method the simulator runs is accepted, inline as from a file
    write(tmp_path, GOOD + "discretisation:\n  method: wavenumber_grid\n", "grid.yaml")
    sc = load(ScenarioConfig, write(tmp_path, SCENARIO.format(sea="grid.yaml"), "ok.yaml"))
    assert sc.sea_state.discretisation.method == "wavenumber_grid"


def test_shipped_scenarios_say_the_discretisation_they_run():
    for p in sorted((config_root() / "scenarios").glob("*.yaml")):
        sc = load(ScenarioConfig, p)
        assert sc.sea_state.discretisation.method in SIMULATOR_DISCRETISATIONS, p


def test_both_methods_are_honoured_by_realise():
    from physics.waves import realise

    grid = realise(from_mapping(SeaStateConfig, {"hs": 6.5, "tz": 12.5, "discretisation": {
        "n_components": 50, "method": "wavenumber_grid"}}), np.random.default_rng(3))
    bins = realise(from_mapping(SeaStateConfig, {"hs": 6.5, "tz": 12.5, "discretisation": {
        "n_components": 50, "method": "random_in_bins"}}), np.random.default_rng(3))
    j0, dk = grid.wavenumber_grid()
    np.testing.assert_allclose(grid.wavenumber, (j0 + np.arange(50)) * dk, rtol=1e-12)
    with pytest.raises(ValueError, match="not on an equal grid"):
        bins.wavenumber_grid()


@dataclass(frozen=True)
class _Point:
    xyz: tuple[float, float, float] = param(unit="m", ge=-10.0, le=10.0, doc="a point")
    tags: tuple[str, ...] = param((), doc="labels")


def test_fixed_and_variable_length_tuples():
    pt = from_mapping(_Point, {"xyz": [1, 2.5, -3], "tags": ["a", "b"]})
    assert pt.xyz == (1.0, 2.5, -3.0)
    assert pt.tags == ("a", "b")
    with pytest.raises(ConfigError, match="list of 3 values"):
        from_mapping(_Point, {"xyz": [1, 2]})
    with pytest.raises(ConfigError) as info:
        from_mapping(_Point, {"xyz": [1, 2, 30]})
    assert info.value.key == "xyz[2]"


def test_yaml_floats_without_exponent_sign(tmp_path):
    from physics.config import read_yaml

    data = read_yaml(write(tmp_path, "a: 1e6\nb: 12.0e6\nc: -2.5E-3\nd: 7\ne: .nan\nf: 1_000.5\n"))
    assert data["a"] == 1e6 and isinstance(data["a"], float)
    assert data["b"] == 12.0e6
    assert data["c"] == -2.5e-3
    assert data["d"] == 7 and isinstance(data["d"], int)
    assert data["f"] == 1000.5


def test_wheel_ships_the_configs_and_data(tmp_path):
    """A built wheel holds the default configs (as physics._configs) and the data files, so that
    `pip install .` then `gymnasium.make(...)` works outside a checkout."""
    import subprocess
    import sys
    import zipfile
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(root), "--no-deps",
                    "--no-build-isolation", "-q", "-w", str(tmp_path)], check=True,
                   capture_output=True)
    wheel = next(tmp_path.glob("shipsim-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "physics/_configs/ships/ropax.yaml" in names
    assert "physics/_configs/scenarios/head_hs6.5.yaml" in names
    assert any(n.startswith("physics/data/hydro/") and n.endswith(".nc") for n in names)
    assert any(n.startswith("physics/data/engine/") and n.endswith(".npz") for n in names)
    assert "physics/_configs/train/ppo_pto_pti_head_hs6.5.yaml" in names
    from agents.policy import shipped_policies

    for name in shipped_policies():
        for f in ("manifest.json", "weights.pt", "normalization.npz", "policy.yaml", "train.yaml"):
            assert f"agents/policies/{name}/{f}" in names
