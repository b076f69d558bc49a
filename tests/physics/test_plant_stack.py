"""Stacked ship arrays (physics.plant.stack): every field viewed, rows stored and read back."""

from __future__ import annotations

import numpy as np
import pytest

from physics.config import load
from physics.config.scenario import ScenarioConfig
from physics.plant.model import PlantBuilder
from physics.plant.stack import row, ship_view, stack, store


@pytest.fixture(scope="module")
def builder():
    sc = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    return PlantBuilder(sc)


def _leaves(item, prefix=""):
    for name, v in zip(item._fields, item, strict=True):
        if isinstance(v, tuple):
            yield from _leaves(v, f"{prefix}{name}.")
        else:
            yield f"{prefix}{name}", v


def test_view_names_every_field_in_order(builder):
    """ship_view builds each namedtuple from the stacked fields in the types' own order: every
    field (filled with values of its own) equals the Python view of the same row."""
    ships = stack(builder.ship_arrays(builder.sea(0)), 3, fk_rows=2)
    leaves = [a for t in ships for _, a in _leaves(t)]
    for k, a in enumerate(leaves):              # distinct values in every field
        a[...] = np.arange(a.size).reshape(a.shape) % 997 + 1000 * k
    for i, j in ((0, 0), (1, 1), (2, 0), (2, 1)):
        views, rows = ship_view(*ships, i, j), row(ships, i, j)
        for v, r in zip(views, rows, strict=True):
            assert type(v) is type(r)
            for (name, x), (_, y) in zip(_leaves(v), _leaves(r), strict=True):
                np.testing.assert_array_equal(np.asarray(x), np.asarray(y), err_msg=name)


def test_store_and_view_round_trip(builder):
    calm = builder.ship_arrays(builder.sea(0).scaled(0.0))
    ships = stack(calm, 3)
    wavy = builder.ship_arrays(builder.sea(7))
    store(ships, wavy, 1)
    sea_py = row(ships, 1)[0]
    sea_nb = ship_view(*ships, 1, 0)[0]
    for name, a, b, c in zip(wavy[0]._fields, wavy[0], sea_py, sea_nb, strict=True):
        np.testing.assert_array_equal(np.asarray(b), np.asarray(a), err_msg=name)
        np.testing.assert_array_equal(np.asarray(c), np.asarray(a), err_msg=name)
    # the other rows keep the calm sea; views write through to the stacked arrays
    np.testing.assert_array_equal(row(ships, 0)[0].amp, 0.0)
    ship_view(*ships, 2, 0)[2].omega[:] = 5.0
    np.testing.assert_array_equal(ships[2].omega[2], 5.0)


def test_froude_krylov_scratch_has_its_own_rows(builder):
    """The Froude-Krylov scratch is stacked with ``fk_rows`` rows (default one, shared by the
    ships), every other field with one per ship; a stored ship leaves the scratch as it is,
    and a ship's views of it are the scratch row asked for."""
    ships = stack(builder.ship_arrays(builder.sea(0)), 4)
    fk = ships[1].fk
    assert all(a.shape[0] == 1 for a in fk)
    assert all(a.shape[0] == 4 for name, a in _leaves(ships[1]) if not name.startswith("fk."))
    assert all(a.shape[0] == 4 for t in (ships[0], ships[2]) for _, a in _leaves(t))
    before = [a.copy() for a in fk]
    store(ships, builder.ship_arrays(builder.sea(3)), 2)
    for a, b in zip(fk, before, strict=True):
        np.testing.assert_array_equal(a, b)
    assert np.shares_memory(row(ships, 3)[1].fk.verts_e, fk.verts_e[0])
    threaded = stack(builder.ship_arrays(builder.sea(0)), 4, fk_rows=3)
    assert all(a.shape[0] == 3 for a in threaded[1].fk)
    assert np.shares_memory(ship_view(*threaded, 0, 2)[1].fk.work_v, threaded[1].fk.work_v[2])
    with pytest.raises(ValueError, match="fk_rows = 0"):
        stack(builder.ship_arrays(builder.sea(0)), 2, fk_rows=0)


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
