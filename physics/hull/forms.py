"""The one place a ship's hull surface is made from its config (``hull.form``).

:func:`hull_mesh` returns the closed, outward-oriented triangle mesh of a
:class:`~physics.config.hull.HullFormConfig` at a panel resolution: the parametric ro-pax
(:func:`physics.hull.ropax.ropax_hull`), the Wigley hull (:func:`physics.hull.shapes.wigley_hull`)
or a user's mesh file (:func:`physics.hull.io.load_hull_mesh`). Every consumer (hydrostatics,
the BEM database, the seakeeping model, the coupled plant, ``shipsim hydro``) calls it, so a
ship config with any form runs everywhere the reference ship does.
"""

from __future__ import annotations

import numpy as np

from physics.config.hull import HullFormConfig, MeshResolutionConfig
from physics.hull.mesh import HullMesh, MeshError

__all__ = ["hull_mesh", "resolution_applies", "mesh_file_path"]

EXTENT_RANGES = {"lpp": (0.95, 1.25), "beam": (0.95, 1.15), "depth": (0.95, 2.0)}
"""Allowed ratio of a mesh file's extent (x, y, z) to the config's ``lpp``, ``beam``, ``depth``
[-]: loose enough for overhangs, flare, sheer and bulwarks (the reference ro-pax's surface is
1.016 Lpp long and 1.11 D high), tight enough to catch a file in another unit or frame."""


def resolution_applies(hull: HullFormConfig) -> bool:
    """True when the form is generated at a panel resolution (not read from a mesh file)."""
    return hull.form != "mesh_file"


def mesh_file_path(hull: HullFormConfig):
    """The resolved path of a ``mesh_file`` form's file (working directory, then configs)."""
    from physics.config.loader import resolve_config_path

    try:
        return resolve_config_path(hull.mesh_file)
    except FileNotFoundError as exc:
        raise FileNotFoundError(f"hull.mesh_file: {exc}".replace("config file", "mesh file")) \
            from None


def hull_mesh(hull: HullFormConfig, resolution: MeshResolutionConfig | None = None, *,
              name: str = "hull") -> HullMesh:
    """The hull surface of ``hull`` at ``resolution`` (panel counts; None: the form's default).

    A ``mesh_file`` form ignores ``resolution`` (its panels are the file's) and is checked
    against the config's particulars and the hull frame: its extents in x, y, z over ``lpp``,
    ``beam``, ``depth`` within :data:`EXTENT_RANGES`, its keel on the baseline (z = 0) to 1 %
    of the depth, the middle of its length within 5 % of Lpp of midships (x = 0) and its
    breadth centred on y = 0 to 1 % of the beam.

    Raises
    ------
    FileNotFoundError
        If the mesh file is not found.
    physics.hull.mesh.MeshError
        If the mesh file's surface is open or flipped, or its extents disagree with the config.
    """
    if hull.form == "ropax":
        from physics.hull.ropax import ropax_hull

        return ropax_hull(hull, resolution, name=name)
    if hull.form == "wigley":
        from physics.hull.shapes import wigley_hull

        res = resolution or MeshResolutionConfig()
        mesh = wigley_hull(hull.lpp, hull.beam, hull.draft, hull.depth,
                           n_stations=res.n_stations, n_below=res.n_below,
                           n_above=res.n_above, n_deck=res.n_deck)
        return HullMesh(mesh.vertices, mesh.faces, name=name)
    if hull.form == "mesh_file":
        from physics.hull.io import load_hull_mesh

        path = mesh_file_path(hull)
        try:
            mesh = load_hull_mesh(path, scale=hull.mesh_file_scale,
                                  offset=hull.mesh_file_offset, name=name)
        except MeshError as exc:
            raise MeshError(f"{exc} (in the ship config: hull.mesh_file_scale = "
                            f"{hull.mesh_file_scale}, hull.mesh_file_offset = "
                            f"{list(hull.mesh_file_offset)} m)") from None
        _check_extents(mesh, hull, path)
        return mesh
    raise ValueError(f"hull.form = {hull.form!r}; allowed: 'ropax', 'wigley', 'mesh_file'")


def _check_extents(mesh: HullMesh, hull: HullFormConfig, path) -> None:
    if not np.all(np.isfinite(mesh.vertices)):
        raise MeshError(f"{path}: non-finite vertex coordinates")
    lo = mesh.vertices.min(axis=0)
    hi = mesh.vertices.max(axis=0)
    size = hi - lo
    for axis, key in enumerate(("lpp", "beam", "depth")):
        want = getattr(hull, key)
        a, b = EXTENT_RANGES[key]
        if not a * want <= size[axis] <= b * want:
            raise MeshError(
                f"{path}: the mesh's extent along {'xyz'[axis]} is {size[axis]:.4g} m, "
                f"{size[axis] / want:.3g} x hull.{key} = {want} m (allowed {a:g} to {b:g} x); "
                "check hull.mesh_file_scale (the file's unit) and the config's particulars")
    if abs(lo[2]) > 0.01 * hull.depth:
        raise MeshError(f"{path}: the keel is at z = {lo[2]:.4g} m; the hull frame has the "
                        "baseline at z = 0 (set hull.mesh_file_offset)")
    mid_x = 0.5 * (lo[0] + hi[0])
    if abs(mid_x) > 0.05 * hull.lpp:
        raise MeshError(f"{path}: the hull spans x = {lo[0]:.4g} .. {hi[0]:.4g} m, its middle "
                        f"{mid_x:.4g} m from x = 0; the hull frame has x from midships (set "
                        "hull.mesh_file_offset, e.g. -Lpp/2 in x for a file from the aft "
                        "perpendicular)")
    if abs(lo[1] + hi[1]) > 0.01 * hull.beam:
        raise MeshError(f"{path}: the hull spans y = {lo[1]:.4g} .. {hi[1]:.4g} m, off the "
                        "centre plane y = 0 (set hull.mesh_file_offset)")
