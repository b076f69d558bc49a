# Head seas of the seed's heavy-weather case: JONSWAP, Hs 6.5 m, Tz 12.5 s (Acanfora et al. 2022).
hs: 6.5            # significant wave height [m]
tz: 12.5           # mean zero-upcrossing period [s]
gamma: 3.3         # peak enhancement [-]
heading_deg: 180   # wave heading relative to the course [deg]; 180 = head seas
discretisation:
  # Equal wavenumber grid k_j = j dk (m2_fraction is not applied to it): the grid the fast
  # Froude-Krylov sums of the coupled simulator (physics.plant) and the envs (ship_env) need,
  # and the only method a scenario accepts (README "The physics, in short");
  # random_in_bins is for wave statistics with physics.waves alone.
  n_components: 100
  method: wavenumber_grid
  energy_fraction: 0.995
