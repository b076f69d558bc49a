# Still water (Hs = 0); the spectrum's shape parameters are kept only for completeness.
hs: 0.0            # [m]
tz: 12.5           # [s]
heading_deg: 180   # [deg]
discretisation:
  # The coupled simulator (physics.plant) and the envs (ship_env) realise this sea on the
  # equal wavenumber grid (method wavenumber_grid, m2_fraction null; the grid the fast
  # Froude-Krylov sums need; README "The physics, in short") whatever `method` says;
  # `method` applies to physics.waves.realise used directly.
  n_components: 1
