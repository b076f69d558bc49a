"""Config sections of the ship's hull: form, panel resolution, mass properties, hydro database.

The top-level :class:`ShipConfig` is what ``configs/ships/*.yaml`` hold (sections ``hull``,
``mesh``, ``mass``, ``hydro``). Lengths in metres, angles in degrees where the key says ``_deg``
(the radian value is then a property), masses in tonnes where the key says ``_t``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from physics.config.base import param
from physics.constants import RHO_SEAWATER

__all__ = ["HullFormConfig", "MeshResolutionConfig", "MassConfig", "HydroDatabaseConfig",
           "ShipConfig"]


@dataclass(frozen=True)
class HullFormConfig:
    """The hull's form: principal particulars and how its surface is made (``form``).

    ``form`` selects the surface (:func:`physics.hull.forms.hull_mesh`):

    - ``ropax`` (default): the parametric twin-screw ro-pax of the reference ship, shaped by
      the section-shape parameters below (:func:`physics.hull.ropax.ropax_hull`);
    - ``wigley``: the Wigley hull y = B/2 (1 - (2x/L)^2)(1 - (zeta/T)^2) below the waterline,
      vertical sides above it up to a flat deck at ``depth``
      (:func:`physics.hull.shapes.wigley_hull`); the section-shape parameters are not used;
    - ``mesh_file``: a closed triangle mesh read from ``mesh_file`` (STL, OBJ, PLY ... through
      trimesh, :func:`physics.hull.io.load_hull_mesh`), scaled by ``mesh_file_scale`` and
      shifted by ``mesh_file_offset`` into the hull frame. Its panels are used as they are at
      every resolution: the ship's ``mesh`` and ``hydro.bem_mesh`` resolutions and a fidelity's
      ``mesh`` do not apply (the environments' training mesh is not used for it), and a
      fidelity's ``mesh_scale`` other than 1 is refused.

    ``lpp``, ``beam``, ``depth`` and ``draft`` are the particulars of every form (a mesh file's
    are checked against its extents). The hull frame has x forward from midships (Lpp / 2
    forward of the aft perpendicular), y to port and z up from the baseline.
    """

    lpp: float = param(unit="m", gt=10.0, le=500.0, doc="length between perpendiculars")
    beam: float = param(unit="m", gt=1.0, le=80.0, doc="moulded breadth B")
    depth: float = param(unit="m", gt=1.0, le=60.0,
                         doc="moulded depth to the watertight (freeboard) deck at midships")
    draft: float = param(unit="m", gt=0.5, le=30.0, doc="design draft T at midships")
    trim_deg: float = param(0.0, unit="deg", ge=-5.0, le=5.0,
                            doc="design trim angle (positive: bow down)")
    form: str = param("ropax", choices=("ropax", "wigley", "mesh_file"),
                      doc="how the surface is made: the parametric ro-pax, the Wigley hull, or "
                          "a mesh file")
    mesh_file: str | None = param(
        None, doc="hull mesh file of form 'mesh_file' (absolute, relative to the working "
                  "directory, or to the configs folder)")
    mesh_file_scale: float = param(1.0, unit="-", gt=0.0, le=1000.0,
                                   doc="factor from the mesh file's unit to metres (0.001 for "
                                       "millimetres)")
    mesh_file_offset: tuple[float, ...] = param(
        (0.0, 0.0, 0.0), unit="m", ge=-1000.0, le=1000.0,
        doc="added to the scaled mesh-file coordinates to put the origin at midships on the "
            "baseline")

    parallel_aft: float = param(0.2, unit="-", ge=0.0, lt=0.9,
                                doc="aft end of the parallel midbody, fraction of Lpp/2 aft of "
                                    "midships")
    parallel_fwd: float = param(0.1, unit="-", ge=0.0, lt=0.9,
                                doc="forward end of the parallel midbody, fraction of Lpp/2 "
                                    "forward of midships")
    fwd_waterline_exponent: float = param(2.0, unit="-", ge=1.0, le=10.0,
                                          doc="p of the forebody waterline b = B/2 (1 - u^p)")
    bow_flare_exponent: float = param(3.0, unit="-", ge=1.0, le=12.0,
                                      doc="p of the forebody deck line (> waterline value: flare)")
    stem_rake_deg: float = param(20.0, unit="deg", ge=0.0, le=60.0,
                                 doc="forward rake of the stem above the waterline")
    aft_waterline_exponent: float = param(2.0, unit="-", ge=1.0, le=10.0,
                                          doc="p of the aft-body waterline taper to the transom")
    transom_width: float = param(0.7, unit="-", ge=0.0, le=1.0,
                                 doc="half-breadth of the transom at the waterline / (B/2)")
    transom_deck_width: float = param(0.85, unit="-", ge=0.0, le=1.0,
                                      doc="half-breadth of the transom at the deck / (B/2)")
    transom_immersion: float = param(0.8, unit="m", ge=0.0, le=10.0,
                                     doc="depth of the transom's lower edge below the design "
                                         "waterline")
    run_exponent: float = param(1.6, unit="-", ge=1.0, le=6.0,
                                doc="exponent of the keel rise in the run towards the transom")
    midship_coefficient: float = param(0.975, unit="-", gt=0.6, lt=1.0,
                                       doc="midship section coefficient Cm (sets the bilge)")
    bow_section_exponent: float = param(2.0, unit="-", ge=1.0, le=20.0,
                                        doc="superellipse exponent of the section at the stem "
                                            "(2: elliptic, 1: V)")
    stern_section_exponent: float = param(6.0, unit="-", ge=1.0, le=40.0,
                                          doc="superellipse exponent of the section at the transom")
    sheer_fwd: float = param(1.5, unit="m", ge=0.0, le=10.0, doc="deck sheer rise at the stem")
    sheer_aft: float = param(0.5, unit="m", ge=0.0, le=10.0, doc="deck sheer rise at the transom")

    def _validate(self) -> None:
        if self.draft >= self.depth:
            raise ValueError(f"draft = {self.draft} m must be below depth = {self.depth} m")
        if (self.form == "mesh_file") != (self.mesh_file is not None):
            raise ValueError(f"form = {self.form!r} with mesh_file = {self.mesh_file!r}: set "
                             "hull.form: mesh_file together with hull.mesh_file, or remove "
                             "hull.mesh_file")
        if len(self.mesh_file_offset) != 3:
            raise ValueError(f"mesh_file_offset = {list(self.mesh_file_offset)} m: give three "
                             "values (x, y, z)")
        if self.form == "ropax" and self.transom_immersion >= self.draft:
            raise ValueError(f"transom_immersion = {self.transom_immersion} m must be below "
                             f"draft = {self.draft} m")

    @property
    def trim(self) -> float:
        """Design trim angle [rad] (positive: bow down)."""
        return math.radians(self.trim_deg)

    @property
    def stem_rake(self) -> float:
        """Stem rake [rad]."""
        return math.radians(self.stem_rake_deg)


@dataclass(frozen=True)
class MeshResolutionConfig:
    """Panel counts of the generated hull mesh (scale all four to mesh coarse or fine)."""

    n_stations: int = param(36, unit="-", ge=4, le=2000, doc="panels along the length")
    n_below: int = param(12, unit="-", ge=2, le=400, doc="panels along the girth below the WL")
    n_above: int = param(3, unit="-", ge=1, le=200, doc="panels along the side above the WL")
    n_deck: int = param(4, unit="-", ge=1, le=200, doc="panels across the half deck")

    def scaled(self, factor: float) -> MeshResolutionConfig:
        """The same mesh with every panel count multiplied by ``factor`` [-] (at least 1)."""
        return MeshResolutionConfig(
            n_stations=max(4, round(self.n_stations * factor)),
            n_below=max(2, round(self.n_below * factor)),
            n_above=max(1, round(self.n_above * factor)),
            n_deck=max(1, round(self.n_deck * factor)),
        )


@dataclass(frozen=True)
class MassConfig:
    """Mass properties of the loaded ship (lightship plus deadweight)."""

    mass_t: float = param(unit="t", gt=0.0, le=1.0e6, doc="displacement mass")
    vcg: float = param(unit="m", gt=0.0, le=60.0, doc="vertical CG above the keel (KG)")
    kxx: float = param(unit="m", gt=0.0, le=60.0, doc="roll radius of gyration about the CG")
    kyy: float = param(unit="m", gt=0.0, le=150.0, doc="pitch radius of gyration about the CG")
    kzz: float = param(unit="m", gt=0.0, le=150.0, doc="yaw radius of gyration about the CG")
    lcg: float = param(0.0, unit="m", ge=-250.0, le=250.0,
                       doc="longitudinal CG, forward of midships")
    tcg: float = param(0.0, unit="m", ge=-40.0, le=40.0, doc="transverse CG, to port")

    @property
    def mass(self) -> float:
        """Displacement mass [kg]."""
        return self.mass_t * 1000.0

    @property
    def cg(self) -> tuple[float, float, float]:
        """Centre of gravity in the hull frame [m]."""
        return (self.lcg, self.tcg, self.vcg)


@dataclass(frozen=True)
class HydroDatabaseConfig:
    """Settings of the frequency-domain hydrodynamic database (Capytaine BEM) and its time domain.

    Radiation coefficients are computed at zero speed and used at the encounter frequency (the
    encounter-frequency correction); see :mod:`physics.hydro.database`.

    Of the time-domain settings, ``retardation_t_max`` [s] and ``truncation_tol`` [-] are used
    by the seakeeping model (:func:`physics.seakeeping.ship.build_ship_motions`), whereas
    ``retardation_dt`` [s] is the step of the tables of ``shipsim hydro info`` (and of
    ``benchmarks/hydrostatics.py``) only: the model
    samples the retardation functions K at its integrator step (``integrator.dt``).
    ``speeds_kn`` [kn] is not used by the model either (the database is zero-speed, with the
    encounter-frequency correction); it lists the speeds at which the scenario band
    ``band_omega_min``..``band_omega_max`` is checked to be covered (the hydro-database tests).
    None of these changes the stored database (they are left out of its cache key).
    """

    omega_min: float = param(0.1, unit="rad/s", gt=0.0, le=5.0, doc="lowest wave frequency")
    omega_max: float = param(2.0, unit="rad/s", gt=0.0, le=20.0, doc="highest wave frequency")
    n_omega: int = param(39, unit="-", ge=4, le=400, doc="number of frequencies (equal steps)")
    headings_deg: tuple[float, ...] = param(
        (0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0), unit="deg", ge=0.0, le=180.0,
        doc="wave headings of the excitation (0: following, 180: head seas)")
    speeds_kn: tuple[float, ...] = param(
        (0.0, 15.0, 24.0), unit="kn", ge=0.0, le=40.0,
        doc="ship speeds whose encounter frequencies the band must cover (checked by "
            "tests/physics/test_hydro_database.py only; not used by the model: the database "
            "is zero-speed, used at the encounter frequency)")
    bem_mesh: MeshResolutionConfig = param(
        MeshResolutionConfig(n_stations=60, n_below=10, n_above=1, n_deck=6),
        doc="resolution of the hull mesh given to the BEM solver (its wet part is used)")
    lid: bool = param(True, doc="add a waterplane lid to remove irregular frequencies")
    band_omega_min: float = param(0.3, unit="rad/s", gt=0.0, le=10.0,
                                  doc="lower end of the scenarios' encounter-frequency band")
    band_omega_max: float = param(1.5, unit="rad/s", gt=0.0, le=10.0,
                                  doc="upper end of the scenarios' encounter-frequency band")
    retardation_dt: float = param(
        0.05, unit="s", gt=0.0, le=1.0,
        doc="time step of the retardation functions reported by 'shipsim hydro info' (and "
            "benchmarks/hydrostatics.py) only "
            "(the seakeeping model samples K at its integrator step integrator.dt)")
    retardation_t_max: float = param(120.0, unit="s", gt=1.0, le=1000.0,
                                     doc="longest retardation time considered")
    truncation_tol: float = param(0.01, unit="-", gt=0.0, lt=0.5,
                                  doc="K is truncated where |K| stays below tol * max|K|")

    def _validate(self) -> None:
        if self.omega_max <= self.omega_min:
            raise ValueError(f"omega_max = {self.omega_max} rad/s must exceed omega_min = "
                             f"{self.omega_min} rad/s")
        if not self.omega_min <= self.band_omega_min < self.band_omega_max <= self.omega_max:
            raise ValueError("the scenario band band_omega_min..band_omega_max [rad/s] must lie "
                             f"inside omega_min..omega_max = {self.omega_min}..{self.omega_max}")


@dataclass(frozen=True)
class ShipConfig:
    """A ship: hull form, panel mesh resolution, mass properties and hydro-database settings.

    There is no gravity key: the hydrostatics, the Froude-Krylov pressure, the BEM database and
    the waves' dispersion relation omega^2 = g k all use the one constant
    :data:`physics.constants.G` = 9.81 m/s^2, so that the incident wave and the ship's wave
    forces agree on the wavelength of a frequency.
    """

    hull: HullFormConfig = param(doc="hull form")
    mass: MassConfig = param(doc="mass properties")
    name: str = param("ship", doc="label of the ship")
    mesh: MeshResolutionConfig = param(MeshResolutionConfig(), doc="default panel resolution")
    hydro: HydroDatabaseConfig = param(HydroDatabaseConfig(), doc="hydro database settings")
    water_density: float = param(RHO_SEAWATER, unit="kg/m^3", ge=990.0, le=1035.0,
                                 doc="sea-water density")
