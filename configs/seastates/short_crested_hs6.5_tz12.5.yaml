# Short-crested variant of the heavy-weather head sea: cos-2s spreading with s = 10.
hs: 6.5            # [m]
tz: 12.5           # [s]
gamma: 3.3         # [-]
heading_deg: 180   # mean heading [deg]
spreading:
  s: 10.0          # spreading exponent [-]
discretisation:
  # For physics.waves and `shipsim waves` only: the coupled simulator needs a long-crested
  # sea on the wavenumber grid, so a scenario cannot use this file (a scenario refuses
  # random_in_bins on load). random_in_bins: frequencies drawn in equal log-frequency bins,
  # the discretisation for wave statistics.
  n_components: 200
  method: random_in_bins
