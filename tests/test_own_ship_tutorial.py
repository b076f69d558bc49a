"""docs/own_ship.md runs as written: its Python blocks execute and its ship YAML loads."""

import re
from pathlib import Path

import numpy as np
import pytest

DOC = Path(__file__).resolve().parents[1] / "docs" / "own_ship.md"


def _blocks(lang):
    return re.findall(rf"```{lang}\n(.*?)```", DOC.read_text(), flags=re.S)


@pytest.mark.parametrize("i", range(len(_blocks("python"))))
def test_tutorial_python_block_runs(i, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    exec(compile(_blocks("python")[i], f"{DOC.name}[python {i}]", "exec"), {})


def test_tutorial_blank_ship_file_is_the_shipped_wigley(tmp_path):
    """The blank file of step 1 loads and makes the same hull as configs/ships/wigley.yaml."""
    from physics.config import load
    from physics.config.hull import ShipConfig
    from physics.hull.forms import hull_mesh

    path = tmp_path / "my_wigley.yaml"
    path.write_text(_blocks("yaml")[0])
    mine = load(ShipConfig, path)
    shipped = load(ShipConfig, "ships/wigley.yaml")
    assert mine.mass == shipped.mass and mine.hull == shipped.hull
    np.testing.assert_array_equal(hull_mesh(mine.hull, mine.mesh).vertices,
                                  hull_mesh(shipped.hull, shipped.mesh).vertices)
    assert mine.hydro.bem_mesh == shipped.hydro.bem_mesh
