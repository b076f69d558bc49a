# Short-crested variant of the heavy-weather head sea: cos-2s spreading with s = 10.
hs: 6.5            # [m]
tz: 12.5           # [s]
gamma: 3.3         # [-]
heading_deg: 180   # mean heading [deg]
spreading:
  s: 10.0          # spreading exponent [-]
discretisation:
  # The coupled simulator (physics.plant) and the envs (ship_env) realise this sea on the
  # equal wavenumber grid (method wavenumber_grid, m2_fraction null; the grid the fast
  # Froude-Krylov sums need; README "The physics, in short") whatever `method` says;
  # `method` applies to physics.waves.realise used directly.
  n_components: 200
  method: random_in_bins
