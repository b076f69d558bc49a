# The seed's parametric-roll sea: head seas, Hs 4.5 m, Tz 9.0 s (wavelength near ship length).
hs: 4.5            # [m]
tz: 9.0            # [s]
gamma: 3.3         # [-]
heading_deg: 180   # [deg]
discretisation:
  # The coupled simulator (physics.plant) and the envs (ship_env) realise this sea on the
  # equal wavenumber grid (method wavenumber_grid, m2_fraction null; the grid the fast
  # Froude-Krylov sums need; README "The physics, in short") whatever `method` says;
  # `method` applies to physics.waves.realise used directly.
  n_components: 100
  method: random_in_bins
  energy_fraction: 0.995
