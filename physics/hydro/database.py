"""The hydrodynamic database: build (Capytaine), NetCDF cache keyed by a hash, and loading.

A database is an :class:`xarray.Dataset` with

- coordinates ``omega`` [rad/s] (wave frequency; at forward speed read it as the encounter
  frequency for radiation, see :mod:`physics.hydro.bem`), ``heading`` [rad] (pi = head seas),
  ``dof`` / ``dof_j`` (surge, sway, heave, roll, pitch, yaw; rotations about the CG);
- ``added_mass(omega, dof, dof_j)`` [kg, kg m, kg m^2], ``radiation_damping(omega, dof, dof_j)``
  [kg/s, ...], ``added_mass_inf(dof, dof_j)`` and ``added_mass_zero(dof, dof_j)``; element
  ``[i, j]`` is the force in mode i due to motion in mode j;
- ``excitation_re/_im(omega, heading, dof)``, ``froude_krylov_re/_im``,
  ``diffraction_re/_im`` [N/m, N m/m]: transfer functions per unit wave amplitude, phase in the
  ``e^{+i omega t}`` convention relative to the wave crest at the CG's mean position (see
  :mod:`physics.hydro.bem`), ready for superposition over wave components;
- ``hydrostatic_stiffness(dof, dof_j)`` [N/m, N, N m] (Capytaine's, for reference);
- attributes: ``key`` (the hash), the settings, mass, CG, floating position and panel counts.

Files live in the cache folder (``$SHIPSIM_HYDRO_CACHE``, default ``~/.cache/shipsim/hydro``)
as ``<name>-<key>.nc``; the reference ship's database is committed in ``physics/data/hydro``,
so simulation and training need neither Capytaine nor a solve.
"""

from __future__ import annotations

import hashlib
import importlib.resources
import json
import os
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np

from physics.atomic import atomic_path, builder_lock
from physics.config.base import to_mapping
from physics.config.hull import ShipConfig
from physics.constants import G
from physics.hull.forms import hull_mesh
from physics.hull.hydrostatics import pose_for_draft
from physics.hull.mesh import HullMesh

__all__ = ["DOF_NAMES", "database_key", "cache_dir", "find_database", "load_database",
           "build_database", "bem_frequencies", "bem_mesh", "FORMAT_VERSION", "DatabaseError",
           "check_database", "stored_database_problem"]

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
FORMAT_VERSION = 2
"""Bumped when the layout of the stored dataset changes (part of the key)."""


def bem_mesh(cfg: ShipConfig) -> HullMesh:
    """The hull mesh the BEM solver gets (resolution ``cfg.hydro.bem_mesh``).

    A mesh-file hull gives its file's panels.
    """
    return hull_mesh(cfg.hull, cfg.hydro.bem_mesh, name=f"{cfg.name}_bem")


def bem_frequencies(cfg: ShipConfig) -> np.ndarray:
    """The database's wave frequencies [rad/s] (equal steps, without 0 and infinity)."""
    h = cfg.hydro
    return np.linspace(h.omega_min, h.omega_max, h.n_omega)


def database_key(cfg: ShipConfig, mesh: HullMesh | None = None) -> str:
    """Hash (16 hex digits) of the BEM mesh and every setting that changes the database."""
    mesh = mesh or bem_mesh(cfg)
    h = hashlib.sha256()
    h.update(np.round(mesh.vertices, 6).astype(np.float64).tobytes())
    h.update(np.asarray(mesh.faces, dtype=np.int64).tobytes())
    hydro = to_mapping(cfg.hydro)
    # settings of the time-domain post-processing do not change the stored database
    for k in ("retardation_dt", "retardation_t_max", "truncation_tol", "band_omega_min",
              "band_omega_max", "speeds_kn"):
        hydro.pop(k)
    # the solve depends on the floating position (design draft and trim) and the rotation
    # centre (the CG), not on the mass or the radii of gyration
    settings = {"hydro": hydro, "cg": list(cfg.mass.cg), "draft": cfg.hull.draft,
                "trim_deg": cfg.hull.trim_deg, "rho": cfg.water_density, "g": G,
                "format": FORMAT_VERSION}
    h.update(json.dumps(settings, sort_keys=True).encode())
    return h.hexdigest()[:16]


def cache_dir() -> Path:
    """The cache folder (``$SHIPSIM_HYDRO_CACHE`` or ``~/.cache/shipsim/hydro``)."""
    env = os.environ.get("SHIPSIM_HYDRO_CACHE")
    return Path(env).expanduser() if env else Path.home() / ".cache" / "shipsim" / "hydro"


def _package_dir() -> Path:
    return Path(str(importlib.resources.files("physics") / "data" / "hydro"))


def find_database(cfg: ShipConfig, key: str | None = None) -> Path | None:
    """Path of a stored database for ``cfg`` (package data first, then the cache), or None."""
    key = key or database_key(cfg)
    for folder in (_package_dir(), cache_dir()):
        hits = sorted(folder.glob(f"*-{key}.nc")) if folder.is_dir() else []
        if hits:
            return hits[0]
    return None


class DatabaseError(ValueError):
    """A stored database that cannot be used: unreadable, or not what its key promises."""


_PASSIVITY_TOL = 1.0e-6
"""Relative tolerance of the damping check: the symmetric part of B(omega) may have
eigenvalues down to -tol x its largest (the shipped database's least is -2e-9 of it, numerical
noise at the lowest frequencies where B vanishes)."""


def check_database(ds, cfg: ShipConfig, key: str, path: str | Path) -> None:
    """Check a loaded database against what ``cfg`` and ``key`` require.

    The stored key and format version, the frequency grid (:func:`bem_frequencies`), the
    headings (``cfg.hydro.headings_deg``), every variable finite, and the radiation damping
    passive (the symmetric part of B(omega) positive semi-definite to :data:`_PASSIVITY_TOL`,
    so that radiation takes energy out of the motions, never puts it in).

    Raises
    ------
    DatabaseError
        Naming ``path`` and what failed.
    """
    where = f"hydrodynamic database {path}"
    if ds.attrs.get("key") != key:
        raise DatabaseError(f"{where}: its key {ds.attrs.get('key')!r} is not the file name's "
                            f"and the ship's {key!r}")
    if int(ds.attrs.get("format_version", -1)) != FORMAT_VERSION:
        raise DatabaseError(f"{where}: format version {ds.attrs.get('format_version')!r}; "
                            f"expected {FORMAT_VERSION}")
    required = ("added_mass", "radiation_damping", "added_mass_inf", "added_mass_zero",
                "excitation_re", "excitation_im", "froude_krylov_re", "froude_krylov_im",
                "diffraction_re", "diffraction_im")
    missing = [v for v in required if v not in ds.data_vars]
    if missing:
        raise DatabaseError(f"{where}: missing variables {', '.join(missing)}")
    omega = np.asarray(ds.omega.values, float)
    expected = bem_frequencies(cfg)
    if omega.shape != expected.shape or not np.allclose(omega, expected, rtol=1e-9):
        raise DatabaseError(f"{where}: its {omega.size} frequencies are not the config's "
                            f"{expected.size} from {expected[0]} to {expected[-1]} rad/s")
    headings = np.sort(np.asarray(ds.heading.values, float))
    want = np.sort(np.radians(cfg.hydro.headings_deg))
    if headings.shape != want.shape or not np.allclose(headings, want, atol=1e-9):
        raise DatabaseError(f"{where}: headings {np.degrees(headings).round(3).tolist()} deg; "
                            f"the config has {sorted(cfg.hydro.headings_deg)} deg")
    for name in required:
        if not np.all(np.isfinite(ds[name].values)):
            raise DatabaseError(f"{where}: {name} holds non-finite values")
    b = np.asarray(ds.radiation_damping.values, float)
    sym = 0.5 * (b + np.swapaxes(b, 1, 2))
    eig = np.linalg.eigvalsh(sym)
    scale = np.maximum(np.abs(eig).max(axis=1), 1e-300)
    worst = int(np.argmin(eig[:, 0] / scale))
    if eig[worst, 0] < -_PASSIVITY_TOL * scale[worst]:
        raise DatabaseError(f"{where}: radiation damping is not passive at omega = "
                            f"{omega[worst]:.3f} rad/s (least eigenvalue of its symmetric "
                            f"part {eig[worst, 0]:.3g}, largest {scale[worst]:.3g}): the "
                            "radiation would feed energy into the motions")


def _read(path: Path):
    import xarray as xr

    try:
        with xr.open_dataset(path, engine="h5netcdf") as ds:
            return ds.load()
    except (OSError, ValueError, KeyError, RuntimeError) as exc:
        raise DatabaseError(f"hydrodynamic database {path} cannot be read ({type(exc).__name__}"
                            f": {str(exc)[:200]}); it is probably truncated or corrupt") from exc


def load_database(cfg: ShipConfig):
    """Open and check the ship's database (committed or cached) as an :class:`xarray.Dataset`.

    Raises
    ------
    FileNotFoundError
        If none is stored for this hull and these settings: it names the key and the command
        that builds it.
    DatabaseError
        If the stored file is unreadable or fails :func:`check_database`: it names the file
        and how to rebuild it.
    """
    key = database_key(cfg)
    path = find_database(cfg, key)
    if path is None:
        raise FileNotFoundError(
            f"no hydrodynamic database for ship '{cfg.name}' with key {key} (hull mesh and hydro "
            f"settings) in {_package_dir()} or {cache_dir()}; build it with "
            f"`shipsim hydro build <ship.yaml>` (needs the 'hydro' extra, Capytaine)")
    try:
        ds = _read(path)
        check_database(ds, cfg, key, path)
    except DatabaseError as exc:
        raise DatabaseError(f"{exc}. Rebuild it with `shipsim hydro build <ship.yaml>` (a "
                            "corrupt cache file is replaced)") from None
    return ds


def stored_database_problem(cfg: ShipConfig, path: Path, key: str) -> str | None:
    """Why the stored file ``path`` cannot be used for ``cfg`` (None if it can)."""
    try:
        check_database(_read(path), cfg, key, path)
    except DatabaseError as exc:
        return str(exc)
    return None


def _to_project_dataset(capy, cfg: ShipConfig, eq, key: str, n_panels: int, n_lid: int):
    """Turn Capytaine's dataset into the stored layout."""
    import xarray as xr

    omegas = bem_frequencies(cfg)
    dofs = list(DOF_NAMES)
    dof_names = {"Surge": "surge", "Sway": "sway", "Heave": "heave", "Roll": "roll",
                 "Pitch": "pitch", "Yaw": "yaw"}

    def mat(var, w):
        da = capy[var].sel(omega=w, method="nearest") if np.isfinite(w) else capy[var].sel(
            omega=w)
        da = da.rename({"influenced_dof": "dof", "radiating_dof": "dof_j"})
        da = da.assign_coords(dof=[dof_names[d] for d in da.dof.values],
                              dof_j=[dof_names[d] for d in da.dof_j.values])
        return da.transpose("dof", "dof_j").sel(dof=dofs, dof_j=dofs).values.astype(float)

    a = np.stack([mat("added_mass", w) for w in omegas])
    b = np.stack([mat("radiation_damping", w) for w in omegas])

    def exc(var):
        da = capy[var].sel(omega=omegas, method="nearest")
        da = da.rename({"influenced_dof": "dof", "wave_direction": "heading"})
        da = da.assign_coords(dof=[dof_names[d] for d in da.dof.values])
        # e^{-i w t} (Capytaine) -> e^{+i w t} (project): complex conjugate
        return np.conj(da.transpose("omega", "heading", "dof").sel(dof=dofs).values)

    fk, dif = exc("Froude_Krylov_force"), exc("diffraction_force")
    headings = np.asarray(capy.wave_direction.values, dtype=float)
    coords = {"omega": omegas, "heading": headings, "dof": dofs, "dof_j": dofs}
    d3 = ("omega", "dof", "dof_j")
    e3 = ("omega", "heading", "dof")
    data = {
        "added_mass": (d3, a), "radiation_damping": (d3, b),
        "added_mass_inf": (("dof", "dof_j"), mat("added_mass", np.inf)),
        "added_mass_zero": (("dof", "dof_j"), mat("added_mass", 0.0)),
        "excitation_re": (e3, (fk + dif).real), "excitation_im": (e3, (fk + dif).imag),
        "froude_krylov_re": (e3, fk.real), "froude_krylov_im": (e3, fk.imag),
        "diffraction_re": (e3, dif.real), "diffraction_im": (e3, dif.imag),
    }
    ds = xr.Dataset(data, coords=coords)
    units = {"added_mass": "kg, kg m, kg m^2", "radiation_damping": "kg/s, kg m/s, kg m^2/s",
             "excitation_re": "N/m, N m/m"}
    for k, u in units.items():
        ds[k].attrs["units"] = u
    ds.omega.attrs["units"] = "rad/s"
    ds.heading.attrs["units"] = "rad"
    ds.attrs.update({
        "key": key, "format_version": FORMAT_VERSION, "ship": cfg.name,
        "config": json.dumps({"hull": to_mapping(cfg.hull), "mass": to_mapping(cfg.mass),
                              "hydro": to_mapping(cfg.hydro)}, sort_keys=True),
        "rho": cfg.water_density, "g": G,
        "cg_hull_frame": np.asarray(cfg.mass.cg, dtype=float),
        "floating_draft": eq.draft, "floating_trim": eq.trim,
        "n_panels_hull": n_panels, "n_panels_lid": n_lid,
        "rotation_centre": "CG", "phase_convention": "exp(+i omega t); wave crest at the CG's "
        "mean horizontal position at t = 0; F = a |X| cos(omega t + phi + arg X)",
        "forward_speed": "zero-speed coefficients; encounter-frequency correction in the time "
                         "domain",
        "solver": "capytaine " + __import__("capytaine").__version__,
    })
    return ds


class _Floating:
    def __init__(self, draft: float, trim: float):
        self.draft, self.trim = draft, trim


def build_database(cfg: ShipConfig, *, out_dir: str | Path | None = None,
                   progress: Callable[[int, int, float], None] | None = None,
                   force: bool = False) -> Path:
    """Solve the database with Capytaine and store it in the cache (or ``out_dir``).

    Parameters
    ----------
    cfg : ShipConfig
        The ship (hull form, mass, hydro settings).
    out_dir : str or Path, optional
        Folder to write to (default :func:`cache_dir`).
    progress : callable, optional
        ``progress(done, total, elapsed_s)`` after each frequency.
    force : bool
        Solve even if a valid database with the same key is stored (a stored file that fails
        :func:`check_database` is solved again without it).

    Concurrent builders of one database take turns (:func:`physics.atomic.builder_lock`); the
    file is written under a unique temporary name and moved into place, so a reader finds a
    whole database or none.

    Returns
    -------
    Path
        The NetCDF file.
    """
    mesh = bem_mesh(cfg)
    key = database_key(cfg, mesh)
    folder = Path(out_dir) if out_dir is not None else cache_dir()
    path = folder / f"{cfg.name}-{key}.nc"
    with builder_lock(path):
        # first writer wins: a builder that waited for the lock finds the finished file
        if path.is_file() and not force:
            problem = stored_database_problem(cfg, path, key)
            if problem is None:
                return path
            warnings.warn(f"{problem}; solving it again", stacklevel=2)
        ds = _solve(cfg, mesh, key, progress)
        encoding = {v: {"zlib": True, "complevel": 4} for v in ds.data_vars}
        with atomic_path(path) as tmp:
            ds.to_netcdf(tmp, engine="h5netcdf", encoding=encoding)
    return path


def _solve(cfg: ShipConfig, mesh: HullMesh, key: str, progress):
    """The BEM solve of :func:`build_database`, as the stored dataset."""
    from physics.hydro.bem import bem_body, solve_database

    # the BEM mesh floats at the configured design draft and trim (the equilibrium of the mass
    # and CG on the default mesh, checked in the tests): its waterline row then lies exactly on
    # the free surface; re-solving the equilibrium on the coarser BEM mesh would move it by
    # the mesh's volume error (about 1 cm)
    pose = pose_for_draft(cfg.mass.cg, cfg.hull.draft, 0.0, cfg.hull.trim)
    eq = _Floating(draft=cfg.hull.draft, trim=cfg.hull.trim)
    body = bem_body(mesh, pose, cfg.mass.cg, cfg.mass.mass, lid=cfg.hydro.lid,
                    omega_max=cfg.hydro.omega_max, g=G)
    capy = solve_database(body, bem_frequencies(cfg), np.radians(cfg.hydro.headings_deg),
                          rho=cfg.water_density, g=G, progress=progress)
    n_lid = 0 if body.lid_mesh is None else int(body.lid_mesh.nb_faces)
    return _to_project_dataset(capy, cfg, eq, key, int(body.mesh.nb_faces), n_lid)
