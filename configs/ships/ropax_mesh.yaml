# The reference ro-pax's hull read from a mesh file, standing for a hull from a CAD or meshing
# tool: meshes/ropax_180m.stl is the surface of ships/ropax.yaml at its default resolution (36
# stations x 12 panels below the waterline, 2,958 triangles), so the ship floats as the
# reference does and the plant and the environments run on it unchanged
# (scenarios/head_hs6.5_mesh_hull.yaml; docs/own_ship.md, step 6). The file's panels are used
# for the hydrostatics, the Froude-Krylov pressure and the BEM: at 36 stations the BEM
# resolves waves down to about 30 m, so the database stops at 1.5 rad/s (the reference ship's,
# on a 60-station BEM mesh, at 2.0 rad/s). Its database is committed in physics/data/hydro
# (`shipsim hydro build ships/ropax_mesh.yaml`).
name: ropax_mesh
hull:
  form: mesh_file
  mesh_file: ships/meshes/ropax_180m.stl
  lpp: 180.0
  beam: 28.0
  depth: 14.5
  draft: 6.6
mass:                   # as ships/ropax.yaml (the same surface)
  mass_t: 19796.57
  lcg: 0.6963
  tcg: 0.0
  vcg: 13.078
  kxx: 8.92
  kyy: 45.0
  kzz: 46.8
hydro:
  omega_min: 0.1
  omega_max: 1.5
  n_omega: 29           # every 0.05 rad/s
  headings_deg: [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0]
  speeds_kn: [0.0, 15.0, 24.0]
  lid: true
  band_omega_min: 0.25
  band_omega_max: 1.5
  retardation_dt: 0.05
  retardation_t_max: 120.0
  truncation_tol: 0.01
