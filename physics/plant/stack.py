"""The work arrays of N ships in stacked arrays, and the jitted view of one ship among them.

A batch of ships (the environments' :class:`ship_env.batch.ShipBatch`) holds each ship's sea,
seakeeping scratch and plant work (:class:`~physics.seakeeping.model.SeaArrays`,
:class:`~physics.seakeeping.model.Scratch` with its
:class:`~physics.seakeeping.froude_krylov_kernels.FKWork`, :class:`~physics.plant.model.PlantWork`)
as the *same* namedtuple types whose fields carry a leading ship axis: an array (n, ...) for an
array field, an array (n,) for a scalar field (the Froude-Krylov scratch apart, below).
:func:`ship_view` builds ship ``i``'s own namedtuples from them inside a kernel (views, no
copies; inlined into the caller at numba's IR level, which spares a separately optimised
module), so one compiled kernel serves every batch size, and no :class:`numba.typed.List`
is needed (whose methods numba compiles again in every process, seconds at start-up).

The Froude-Krylov work (:class:`~physics.seakeeping.froude_krylov_kernels.FKWork`) is pure
scratch: a pressure integration reads only entries it has written itself, and nothing in it
outlives the integration (the vector env's ships stepped on one row give the single envs'
trajectories bit for bit: ``tests/ship_env/test_vector.py``, both pressure rules). Its
stacked arrays therefore have ``fk_rows`` rows instead of ``n`` (:func:`stack`): ships stepped
one after the other share one row (it stays in the core's caches from ship to ship instead of
each ship's own copy being fetched from memory, and a batch holds one set instead of one per
ship: 0.9 MB at the environments' default fidelity, 3.6 MB on the full mesh, against about
29 kB of each ship's own work arrays), ships stepped in threads take the row of their thread.
:func:`ship_view` takes the row to use.

:func:`stack` builds the stacked tuples from one ship's arrays (all ships of a batch share the
hull mesh and the number of wave components, so the shapes agree); :func:`store` writes a
ship's new arrays (a new sea at a reset) into its row; :func:`row` gives the same views in
Python (``tests/physics/test_plant_stack.py`` checks that the two agree field by field).
"""

from __future__ import annotations

import numpy as np

from physics._jit import njit
from physics.plant.model import PlantWork
from physics.seakeeping.froude_krylov_kernels import FKWork
from physics.seakeeping.model import Scratch, SeaArrays

__all__ = ["stack", "store", "row", "ship_view"]

_TYPES = (SeaArrays, Scratch, PlantWork)


def _stack_one(item, n: int, fk_rows: int):
    """The stacked form of one namedtuple (recursively), ``n`` rows, each a copy of ``item``.

    An :class:`FKWork` gets ``fk_rows`` rows.
    """
    if type(item) is FKWork:
        n = fk_rows
    fields = []
    for v in item:
        if isinstance(v, tuple) and hasattr(v, "_fields"):
            fields.append(_stack_one(v, n, fk_rows))
        else:
            a = np.asarray(v)
            fields.append(np.array(np.broadcast_to(a, (n,) + a.shape), order="C"))
    return type(item)(*fields)


def stack(ship: tuple, n: int, *, fk_rows: int = 1) -> tuple:
    """(SeaArrays, Scratch, PlantWork) with a leading axis of ``n`` rows, each a copy of ``ship``.

    ``ship`` is one ship's triple (:meth:`physics.plant.model.PlantBuilder.ship_arrays`).
    ``fk_rows``: rows of the Froude-Krylov scratch (see the module docstring): 1 where the
    ships are stepped one after the other, a row per thread where they are stepped in threads
    (the environments' parallel kernel leaves a row unused between two threads' rows).
    """
    if n < 1:
        raise ValueError(f"n = {n}: a batch holds at least one ship")
    if fk_rows < 1:
        raise ValueError(f"fk_rows = {fk_rows}: the Froude-Krylov scratch needs at least one "
                         "row")
    if tuple(map(type, ship)) != _TYPES:
        raise TypeError("ship must be a (SeaArrays, Scratch, PlantWork) triple")
    return tuple(_stack_one(item, int(n), int(fk_rows)) for item in ship)


def _store_one(stacked, item, i: int, where: str) -> None:
    for name, dst, v in zip(item._fields, stacked, item, strict=True):
        if type(v) is FKWork:
            continue        # scratch shared by the ships: nothing of a ship's own to store
        if isinstance(v, tuple) and hasattr(v, "_fields"):
            _store_one(dst, v, i, f"{where}.{name}")
            continue
        a = np.asarray(v)
        if a.shape != dst.shape[1:]:
            raise ValueError(f"{where}.{name} has shape {a.shape}; the batch holds "
                             f"{dst.shape[1:]} (every ship of a batch has the same mesh and "
                             "number of wave components)")
        dst[i] = a


def store(stacked: tuple, ship: tuple, i: int) -> None:
    """Write one ship's (SeaArrays, Scratch, PlantWork) into row ``i`` of ``stacked``.

    The Froude-Krylov scratch is left as it is (it holds nothing between integrations).
    """
    if tuple(map(type, ship)) != _TYPES:
        raise TypeError("ship must be a (SeaArrays, Scratch, PlantWork) triple")
    for name, dst, item in zip(("sea", "scratch", "work"), stacked, ship, strict=True):
        _store_one(dst, item, int(i), name)


@njit(inline="always")
def _sea_view(s, i):
    return SeaArrays(s.amp[i], s.omega[i], s.k[i], s.phase[i], s.j0[i], s.dk[i], s.cmu[i],
                     s.smu[i], s.dif_re[i], s.dif_im[i])


@njit(inline="always")
def _fk_view(w, i):
    return FKWork(w.verts_e[i], w.vert_f[i], w.eta_v[i], w.points[i], w.weights[i], w.eta_p[i],
                  w.z_p[i], w.p_dyn[i], w.c_re[i], w.c_im[i], w.work_v[i], w.work_p[i],
                  w.face_wet[i], w.edge_wet[i], w.arg[i])


@njit(inline="always")
def _scratch_view(c, i, j):
    return Scratch(_fk_view(c.fk, j), c.f3[i], c.m3[i], c.rot[i], c.pose[i], c.tau[i],
                   c.tmp6[i], c.nu[i], c.dnu[i], c.mu[i], c.mu_hist[i], c.mu_hist1[i],
                   c.mu_stage[i], c.k1[i], c.k2[i], c.k3[i], c.k4[i], c.stage[i], c.a_pose[i],
                   c.m_pose[i], c.fk_keep[i], c.wave_ph[i])


@njit(inline="always")
def _work_view(w, i):
    return PlantWork(
        w.hub[i], w.px[i], w.py[i], w.eta[i], w.c_re[i], w.c_im[i], w.work[i], w.prop_out[i],
        w.prop_out0[i], w.thrust[i], w.omega[i], w.sk_out[i], w.gov_out[i], w.eng_out[i],
        w.q_engine[i], w.q_prop[i], w.q_prop2[i], w.d_omega[i], w.d_omega2[i], w.omega_pred[i],
        w.machine_speed[i], w.machine_cmd[i], w.machine_q[i], w.m_torque0[i], w.hyb_out[i],
        w.hyb_out0[i], w.d_batt[i], w.d_batt2[i], w.batt_pred[i], w.shaft_state[i],
        w.shaft_d[i], w.shaft_out[i], w.pose0[i], w.rate0[i], w.rate1[i], w.pose_sub[i],
        w.fuel_acc[i], w.energy_acc[i], w.rot[i], w.ph[i], w.ph_key[i])


@njit(inline="always")
def ship_view(seas, scratches, works, i, j):
    """Ship ``i``'s (SeaArrays, Scratch, PlantWork): views into the stacked arrays, no copies.

    ``j`` is the row of the Froude-Krylov scratch to use (0 for ships stepped one after the
    other, the thread's own in threads).
    """
    return _sea_view(seas, i), _scratch_view(scratches, i, j), _work_view(works, i)


def row(stacked, i: int, j: int = 0):
    """Ship ``i``'s namedtuples (NumPy views into the stacked arrays), for use outside kernels.

    ``j``: the row of the Froude-Krylov scratch. Scalar fields come back as NumPy scalars.
    """
    if isinstance(stacked, tuple) and not hasattr(stacked, "_fields"):
        return tuple(row(s, i, j) for s in stacked)
    k = j if type(stacked) is FKWork else i
    return type(stacked)(*(row(v, i, j) if isinstance(v, tuple) else v[k] for v in stacked))
