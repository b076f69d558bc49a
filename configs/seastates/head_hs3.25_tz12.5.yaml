# Head seas of the seed's moderate case: the Hs 6.5 m sea scaled 1:2 in height.
hs: 3.25           # [m]
tz: 12.5           # [s]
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
