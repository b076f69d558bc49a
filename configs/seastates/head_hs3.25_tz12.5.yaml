# Head seas of the seed's moderate case: the Hs 6.5 m sea scaled 1:2 in height.
hs: 3.25           # [m]
tz: 12.5           # [s]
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
