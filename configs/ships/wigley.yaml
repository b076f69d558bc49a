# The Wigley hull: the classic mathematical hull of seakeeping benchmarks,
# y = B/2 (1 - (2x/L)^2)(1 - (zeta/T)^2) below the waterline (zeta: height above it), here at
# L 100 m, B 10 m, T 6.25 m (L/B 10, B/T 1.6: the proportions of the Wigley models of the
# seakeeping literature), vertical sides above the waterline to a flat deck at 10 m.
# Exact hydrostatics at T: volume 4/9 L B T = 2,777.8 m^3, waterplane 2/3 L B = 666.7 m^2,
# KB 5/8 T = 3.906 m, BM_T = I_T / V = 1.371 m with I_T = 32/105 (B/2)^3 L.
# The default mesh below (40 x 10 panels) displaces 2,763.7 m^3 (-0.5 %), KB 3.909 m, BM_T
# 1.374 m: mass_t = 1.025 t/m^3 x that volume floats it at T; KG 4.683 m gives GM_T 0.60 m.
# Its hydrodynamic database (Capytaine, `shipsim hydro build ships/wigley.yaml`) is committed
# in physics/data/hydro. Tutorial: docs/own_ship.md.
name: wigley
hull:
  form: wigley
  lpp: 100.0            # m
  beam: 10.0            # m
  depth: 10.0           # m, flat deck
  draft: 6.25           # m
mesh:                   # 40 stations (cosine-clustered to the ends) x 10 girth panels below
  n_stations: 40        # the waterline, 2 above, 2 across the deck: 2,230 panels
  n_below: 10
  n_above: 2
  n_deck: 2
mass:
  mass_t: 2832.75       # t: 2,763.65 m^3 x 1.025 t/m^3 (the default mesh's volume at T)
  lcg: -0.0355          # m: the default mesh's LCB (the panels' diagonals make it not quite 0)
  tcg: 0.0
  vcg: 4.683            # m above the keel: KM 5.283 m - GM 0.60 m
  kxx: 3.5              # m, 0.35 B
  kyy: 25.0             # m, 0.25 L (the radius of the benchmark models)
  kzz: 25.0             # m, 0.25 L
hydro:
  omega_min: 0.2        # rad/s
  omega_max: 2.6        # rad/s; the BEM mesh (40 stations) resolves waves down to ~15 m
  n_omega: 25           # every 0.1 rad/s
  headings_deg: [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0]
  speeds_kn: [0.0, 12.0]
  band_omega_min: 0.3
  band_omega_max: 2.0
  bem_mesh:             # the BEM's mesh: its wet part (port/starboard symmetry used) + a lid
    n_stations: 40
    n_below: 8
    n_above: 1
    n_deck: 2
