# Still water (Hs = 0); the spectrum's shape parameters are kept only for completeness.
hs: 0.0            # [m]
tz: 12.5           # [s]
heading_deg: 180   # [deg]
discretisation:
  # Equal wavenumber grid k_j = j dk (m2_fraction is not applied to it): the grid the fast
  # Froude-Krylov sums of the coupled simulator (physics.plant) and the envs (ship_env) need,
  # and the only method a scenario accepts (README "The physics, in short");
  # random_in_bins is for wave statistics with physics.waves alone.
  n_components: 1
  method: wavenumber_grid
