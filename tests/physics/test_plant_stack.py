"""Stacked ship arrays (physics.plant.stack): every field viewed, rows stored and read back."""

from __future__ import annotations

import numpy as np
import pytest

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.plant.model import PlantBuilder
from physics.plant.stack import check_fields, row, ship_view, stack, store


def test_view_names_every_field():
    check_fields()


@pytest.fixture(scope="module")
def builder():
    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    return PlantBuilder(sc)


def test_store_and_view_round_trip(builder):
    calm = builder.ship_arrays(builder.sea(0).scaled(0.0))
    ships = stack(calm, 3)
    wavy = builder.ship_arrays(builder.sea(7))
    store(ships, wavy, 1)
    sea_py = row(ships, 1)[0]
    sea_nb = ship_view(*ships, 1)[0]
    for name, a, b, c in zip(wavy[0]._fields, wavy[0], sea_py, sea_nb, strict=True):
        np.testing.assert_array_equal(np.asarray(b), np.asarray(a), err_msg=name)
        np.testing.assert_array_equal(np.asarray(c), np.asarray(a), err_msg=name)
    # the other rows keep the calm sea; views write through to the stacked arrays
    np.testing.assert_array_equal(row(ships, 0)[0].amp, 0.0)
    ship_view(*ships, 2)[2].omega[:] = 5.0
    np.testing.assert_array_equal(ships[2].omega[2], 5.0)


def test_store_refuses_other_shapes(builder):
    import dataclasses

    sc = builder.scenario
    few = PlantBuilder(dataclasses.replace(sc, fidelity=dataclasses.replace(sc.fidelity,
                                                                            n_components=10)))
    ships = stack(builder.ship_arrays(builder.sea(0)), 2)
    with pytest.raises(ValueError, match=r"sea.amp has shape \(10,\).* the batch holds"):
        store(ships, few.ship_arrays(few.sea(0)), 0)


def test_stack_refuses_bad_input(builder):
    with pytest.raises(ValueError, match="at least one ship"):
        stack(builder.ship_arrays(builder.sea(0)), 0)
    with pytest.raises(TypeError, match="triple"):
        stack((1, 2, 3), 2)
