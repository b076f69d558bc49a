"""Hull meshes: generators give closed, outward meshes; bad meshes are refused clearly."""

import numpy as np
import pytest

from physics.config.hull import HullFormConfig, MeshResolutionConfig
from physics.hull.io import load_hull_mesh, save_hull_mesh
from physics.hull.mesh import HullMesh, MeshError, check_mesh, mesh_volume
from physics.hull.ropax import ropax_hull, section_exponent_for_cm
from physics.hull.shapes import box_barge, wigley_hull

HULL = HullFormConfig(lpp=180.0, beam=28.0, depth=14.5, draft=6.6)


@pytest.mark.parametrize("make", [
    lambda: box_barge(100.0, 20.0, 10.0),
    lambda: wigley_hull(100.0, 10.0, 6.25, 10.0),
    lambda: ropax_hull(HULL),
    lambda: ropax_hull(HULL, MeshResolutionConfig().scaled(0.5)),
])
def test_generated_meshes_are_closed_and_outward(make):
    mesh = make()
    check_mesh(mesh)
    assert mesh_volume(mesh.vertices, mesh.faces) > 0


def test_resolution_is_a_parameter():
    coarse = ropax_hull(HULL, MeshResolutionConfig().scaled(0.5))
    fine = ropax_hull(HULL, MeshResolutionConfig().scaled(2.0))
    assert fine.n_faces > 10 * coarse.n_faces
    # same hull: enclosed volumes within the coarse mesh's chord error
    v_c = mesh_volume(coarse.vertices, coarse.faces)
    v_f = mesh_volume(fine.vertices, fine.faces)
    assert abs(v_c / v_f - 1) < 0.03


def test_section_exponent_gives_the_section_coefficient():
    from scipy import integrate

    n = section_exponent_for_cm(0.975)
    area = integrate.quad(lambda s: (1 - s**n) ** (1 / n), 0, 1)[0]
    assert area == pytest.approx(0.975, rel=1e-8)


def _box():
    return box_barge(100.0, 20.0, 10.0, nx=4, ny=2, nz=2)


def test_open_mesh_is_refused_with_location():
    m = _box()
    bad = HullMesh(m.vertices, m.faces[1:], name="open")
    with pytest.raises(MeshError, match="not watertight.*open edge.*close the hull"):
        check_mesh(bad)


def test_flipped_normals_are_refused():
    m = _box()
    with pytest.raises(MeshError, match="inward normals.*reverse"):
        check_mesh(HullMesh(m.vertices, m.faces[:, ::-1], name="flipped"))


def test_inconsistent_normals_are_refused():
    m = _box()
    faces = m.faces.copy()
    faces[3] = faces[3, ::-1]
    with pytest.raises(MeshError, match="inconsistent normals.*fix_normals"):
        check_mesh(HullMesh(m.vertices, faces, name="mixed"))


def test_degenerate_panel_is_refused():
    m = _box()
    faces = np.concatenate([m.faces, [[0, 0, 1]]])
    with pytest.raises(MeshError, match="degenerate panel.*face"):
        check_mesh(HullMesh(m.vertices, faces, name="degenerate"))


@pytest.mark.parametrize("scale, hint", [
    (1000.0, r"millimetres\? multiply by 0\.001"),
    (1000.0, r"feet\? by 0\.3048"),
    (0.01, r"kilometres\? multiply by 1000"),
])
def test_wrong_units_are_refused(scale, hint):
    """Too large: a unit below the metre (mm, cm, ft: feet->m is x 0.3048); too small: above."""
    m = _box()
    with pytest.raises(MeshError, match=f"another unit.*{hint}") as err:
        check_mesh(HullMesh(m.vertices * scale, m.faces, name="units"))
    if scale < 1.0:
        assert "millimetres" not in str(err.value) and "feet" not in str(err.value)
    else:
        assert "kilometres" not in str(err.value)


def test_stl_round_trip_and_bad_file(tmp_path):
    m = wigley_hull(100.0, 10.0, 6.25, 10.0, n_stations=12, n_below=4)
    path = save_hull_mesh(m, tmp_path / "wigley.stl")
    back = load_hull_mesh(path)
    assert back.n_faces == m.n_faces
    assert mesh_volume(back.vertices, back.faces) == pytest.approx(
        mesh_volume(m.vertices, m.faces), rel=1e-6)
    mm = load_hull_mesh(save_hull_mesh(HullMesh(m.vertices * 1000, m.faces),
                                       tmp_path / "mm.obj"), scale=0.001)
    assert mm.extents()[0] == pytest.approx(100.0)
    with pytest.raises(MeshError, match="mm.obj.*another unit"):
        load_hull_mesh(tmp_path / "mm.obj")
    opened = HullMesh(m.vertices, m.faces[2:])
    with pytest.raises(MeshError, match="open.stl.*not watertight"):
        load_hull_mesh(save_hull_mesh(opened, tmp_path / "open.stl"))
    with pytest.raises(FileNotFoundError):
        load_hull_mesh(tmp_path / "missing.stl")
