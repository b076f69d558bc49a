# Head seas of the seed's heavy-weather case: JONSWAP, Hs 6.5 m, Tz 12.5 s (Acanfora et al. 2022).
hs: 6.5            # significant wave height [m]
tz: 12.5           # mean zero-upcrossing period [s]
gamma: 3.3         # peak enhancement [-]
heading_deg: 180   # wave heading relative to the course [deg]; 180 = head seas
discretisation:
  # The coupled simulator (physics.plant) and the envs (ship_env) realise this sea on the
  # equal wavenumber grid (method wavenumber_grid, m2_fraction null; the grid the fast
  # Froude-Krylov sums need; README "The physics, in short") whatever `method` says;
  # `method` applies to physics.waves.realise used directly.
  n_components: 100
  method: random_in_bins
  energy_fraction: 0.995
