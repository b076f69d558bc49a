"""Triangular hull meshes: the :class:`HullMesh` container and its quality checks.

A hull mesh is a closed triangulated surface (hull up to the freeboard deck, closed by the deck,
the transom and any other end faces) with outward normals (faces counter-clockwise seen from
outside). Vertices are given in the *hull frame*: x forward from midships (Lpp / 2), y to port,
z up from the baseline (keel). The body frame of the kernels is the hull frame shifted to the CG
(:meth:`HullMesh.body_vertices`).

:func:`check_mesh` refuses, with a message that says what is wrong, where and how to fix it:
open edges (not watertight), non-manifold edges, inconsistent or inward normals, degenerate
(zero-area) panels and dimensions that are obviously in the wrong unit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["HullMesh", "MeshError", "check_mesh", "mesh_volume"]


class MeshError(ValueError):
    """A hull mesh was refused (not watertight, flipped normals, degenerate panels, units)."""


@dataclass(frozen=True, eq=False)
class HullMesh:
    """A closed triangular hull mesh in the hull frame.

    Attributes
    ----------
    vertices : ndarray (n_vertices, 3)
        Vertex positions [m], hull frame (x forward from midships, y to port, z up from keel).
    faces : ndarray (n_faces, 3) of int64
        Vertex indices of each triangle, counter-clockwise seen from outside.
    name : str
        A label for messages and cache keys.
    """

    vertices: np.ndarray
    faces: np.ndarray
    name: str = "hull"

    def __post_init__(self):
        v = np.ascontiguousarray(self.vertices, dtype=np.float64)
        f = np.ascontiguousarray(self.faces, dtype=np.int64)
        if v.ndim != 2 or v.shape[1] != 3:
            raise MeshError(f"vertices must have shape (n, 3), got {v.shape}")
        if f.ndim != 2 or f.shape[1] != 3:
            raise MeshError(f"faces must be triangles, shape (n, 3), got {f.shape}")
        if f.size and (f.min() < 0 or f.max() >= len(v)):
            raise MeshError(f"face indices must lie in 0..{len(v) - 1}, got {f.min()}..{f.max()}")
        v.setflags(write=False)
        f.setflags(write=False)
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "faces", f)

    @property
    def n_faces(self) -> int:
        """Number of triangles [-]."""
        return len(self.faces)

    def body_vertices(self, cg) -> np.ndarray:
        """Vertices in the body frame (origin at the CG ``cg`` [m], hull frame) [m]."""
        return np.ascontiguousarray(self.vertices - np.asarray(cg, dtype=np.float64))

    def face_vectors(self) -> np.ndarray:
        """Area-weighted outward normals ``n A`` of the faces [m^2], shape (n_faces, 3)."""
        a, b, c = (self.vertices[self.faces[:, i]] for i in range(3))
        return 0.5 * np.cross(b - a, c - a)

    def areas(self) -> np.ndarray:
        """Face areas [m^2]."""
        return np.linalg.norm(self.face_vectors(), axis=1)

    def extents(self) -> np.ndarray:
        """Length, breadth and height of the bounding box [m]."""
        return self.vertices.max(axis=0) - self.vertices.min(axis=0)


def mesh_volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Enclosed volume by the divergence theorem [m^3] (negative for inward normals)."""
    a, b, c = (vertices[faces[:, i]] for i in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def _edge_report(edges: np.ndarray, vertices: np.ndarray, limit: int = 3) -> str:
    pts = [f"({', '.join(f'{c:.3g}' for c in 0.5 * (vertices[i] + vertices[j]))})"
           for i, j in edges[:limit]]
    more = f" and {len(edges) - limit} more" if len(edges) > limit else ""
    return ", ".join(pts) + more


def check_mesh(mesh: HullMesh, *, min_length: float = 5.0, max_length: float = 500.0,
               rel_area_tol: float = 1e-10) -> None:
    """Refuse a mesh that cannot be integrated, with a message naming what, where and the fix.

    Parameters
    ----------
    mesh : HullMesh
        The mesh to check.
    min_length, max_length : float
        Plausible range of the hull's largest dimension [m]; outside it the unit is obviously
        wrong: too large for millimetres, centimetres or (for a ship over 152 m) feet read as
        metres, too small for kilometres or a normalised (model-scale) hull.
    rel_area_tol : float
        Faces smaller than this fraction of the mean face area are degenerate [-].

    Raises
    ------
    MeshError
        For degenerate panels, open or non-manifold edges, inconsistent or inward normals, or a
        size outside ``min_length .. max_length``.
    """
    v, f = mesh.vertices, mesh.faces
    if len(f) < 4:
        raise MeshError(f"mesh '{mesh.name}' has {len(f)} faces; a closed hull needs at least 4")
    size = float(mesh.extents().max())
    if not min_length <= size <= max_length:
        if size > max_length:
            # a unit smaller than the metre reads too large
            fix = ("millimetres? multiply by 0.001 (scale=0.001); centimetres? by 0.01; "
                   "feet? by 0.3048")
        else:
            # a unit larger than the metre, or a normalised or model-scale hull, reads too small
            fix = ("kilometres? multiply by 1000 (scale=1000); a normalised or model-scale "
                   "hull? multiply by its length or scale factor")
        raise MeshError(
            f"mesh '{mesh.name}': largest dimension = {size:.4g} m is outside the plausible "
            f"range {min_length:g} m <= size <= {max_length:g} m for a ship; the file is "
            f"probably in another unit: rescale it ({fix}) with `scale=` when loading"
        )
    areas = mesh.areas()
    bad = np.flatnonzero(areas <= rel_area_tol * areas.mean())
    if len(bad):
        centre = v[f[bad[0]]].mean(axis=0)
        raise MeshError(
            f"mesh '{mesh.name}': {len(bad)} degenerate panel(s) (zero area, collinear or repeated "
            f"vertices), first: face {bad[0]} near ({', '.join(f'{c:.3g}' for c in centre)}) m; "
            f"remove them (e.g. trimesh `update_faces(nondegenerate_faces())`) and re-export"
        )
    # directed edges: in a closed, consistently oriented mesh each edge (i, j) appears once and its
    # reverse (j, i) once
    directed = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    undirected = np.sort(directed, axis=1)
    uniq, counts = np.unique(undirected, axis=0, return_counts=True)
    open_edges = uniq[counts == 1]
    if len(open_edges):
        raise MeshError(
            f"mesh '{mesh.name}' is not watertight: {len(open_edges)} open edge(s), e.g. at "
            f"{_edge_report(open_edges, v)} m; close the hull with the deck, the transom and any "
            f"end faces (merge duplicate vertices first)"
        )
    nonmanifold = uniq[counts > 2]
    if len(nonmanifold):
        raise MeshError(
            f"mesh '{mesh.name}' has {len(nonmanifold)} non-manifold edge(s) shared by more than "
            f"two faces, e.g. at {_edge_report(nonmanifold, v)} m; remove internal faces"
        )
    d_uniq, d_counts = np.unique(directed, axis=0, return_counts=True)
    twice = d_uniq[d_counts > 1]
    if len(twice):
        raise MeshError(
            f"mesh '{mesh.name}' has inconsistent normals: {len(twice)} edge(s) run the same way "
            f"in both neighbouring faces, e.g. at {_edge_report(twice, v)} m; reorient the faces "
            f"consistently (e.g. trimesh `fix_normals()`)"
        )
    vol = mesh_volume(v, f)
    if vol <= 0.0:
        raise MeshError(
            f"mesh '{mesh.name}' has inward normals (enclosed volume {vol:.4g} m^3 < 0); reverse "
            f"the vertex order of every face so that they are counter-clockwise seen from outside"
        )
