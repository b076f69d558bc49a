# Seakeeping settings of the Wigley hull (configs/ships/wigley.yaml).
# Resistance: ITTC-1957 friction on the wetted surface at T (1,487 m^2) with a form factor
# 1 + k = 1.10; the wave resistance is left out (a lower bound above Fn ~0.25, 16 kn). The
# Wigley is a validation hull: its tests run at zero speed (tests/physics/test_wigley.py).
resistance:
  speeds_kn:     [0, 4, 8, 10, 12, 14, 16, 18, 20]
  resistance_kn: [0, 6.8, 24.9, 37.8, 53.1, 70.9, 91.0, 113.5, 138.3]
integrator:
  method: rk4
  dt: 0.1               # s
  radiation: convolution
roll_damping:
  linear_ratio: 0.02    # fraction of critical (viscous part)
  quadratic: 0.1        # 1/rad
autopilot:
  rudder_area: 7.5      # m^2, ~1.2 % of L T
  rudder_x: -48.0       # m from the CG
capsize_roll_deg: 45.0
