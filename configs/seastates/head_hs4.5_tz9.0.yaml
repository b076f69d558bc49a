# The seed's parametric-roll sea: head seas, Hs 4.5 m, Tz 9.0 s (wavelength near ship length).
hs: 4.5            # [m]
tz: 9.0            # [s]
gamma: 3.3         # [-]
heading_deg: 180   # [deg]
discretisation:
  # Equal wavenumber grid k_j = j dk (m2_fraction is not applied to it): the grid the fast
  # Froude-Krylov sums of the coupled simulator (physics.plant) and the envs (ship_env) need,
  # and the only method a scenario accepts (README "The physics, in short");
  # random_in_bins is for wave statistics with physics.waves alone.
  n_components: 100
  method: wavenumber_grid
  energy_fraction: 0.995
