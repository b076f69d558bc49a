# The Wigley hull of ships/wigley.yaml read from a mesh file: the example of a ship whose hull
# comes from a CAD or meshing tool (STL, OBJ, PLY ... through trimesh, the `mesh` extra).
# meshes/wigley_100m.stl holds the surface of ships/wigley.yaml at its BEM resolution (40
# stations x 8 panels below the waterline, 1,750 triangles): the same hull, so its
# hydrostatics and RAOs agree with the parametric one (tests/physics/test_wigley.py). A mesh
# file's panels are used as they are for the hydrostatics, the Froude-Krylov pressure and the
# BEM; the `mesh` and `hydro.bem_mesh` resolutions do not apply. Its hydrodynamic database
# is committed in physics/data/hydro (`shipsim hydro build ships/wigley_mesh.yaml`).
name: wigley_mesh
hull:
  form: mesh_file
  mesh_file: ships/meshes/wigley_100m.stl   # relative to the configs folder (or the working
  mesh_file_scale: 1.0                      # directory, or absolute); the file is in metres
  mesh_file_offset: [0.0, 0.0, 0.0]         # already in the hull frame: x from midships,
  lpp: 100.0                                # z up from the keel
  beam: 10.0
  depth: 10.0
  draft: 6.25
mass:                   # the file's mesh displaces 2,757.44 m^3 at T (LCB -0.044 m, KM 5.288 m)
  mass_t: 2826.38       # t: that volume x 1.025 t/m^3 floats it at T
  lcg: -0.0443          # m, = LCB
  tcg: 0.0
  vcg: 4.683            # m: GM_T 0.61 m
  kxx: 3.5
  kyy: 25.0
  kzz: 25.0
hydro:
  omega_min: 0.2
  omega_max: 2.6
  n_omega: 25
  headings_deg: [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0]
  speeds_kn: [0.0, 12.0]
  band_omega_min: 0.3
  band_omega_max: 2.0
