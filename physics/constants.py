"""Physical constants and unit conversions of the project, each defined once.

Every module takes these from here (numba kernels too: module-level floats are compile-time
constants). Conversions are "SI per unit": multiply a value in the unit by the constant to get
SI (``speed_kn * KNOT`` [m/s], ``rpm * RPM`` [rad/s]), divide to go back (``omega / RPM``).

Gravity: the waves (dispersion relation omega^2 = g k tanh(k d), wave pressure and kinematics)
and the ship (hydrostatics, Froude-Krylov pressure, BEM database, roll damping, added
resistance, propeller ventilation) use one and the same ``G = 9.81`` m/s^2. It is 9.81 and not
the standard gravity 9.80665 m/s^2 because the shipped hydrodynamic database
(``physics/data/hydro``) and the hydrostatics were computed with 9.81; with one value the
incident wave and the ship's wave forces agree exactly on the wavelength of a frequency.
"""

from __future__ import annotations

import math

__all__ = ["G", "RHO_SEAWATER", "KNOT", "RPM", "KWH", "BAR"]

G = 9.81
"""Gravitational acceleration [m/s^2], waves and ship alike (see the module docstring)."""

RHO_SEAWATER = 1025.0
"""Default sea-water density [kg/m^3] (the configs' ``water_density`` default)."""

KNOT = 1852.0 / 3600.0
"""One knot [m/s] (one nautical mile, 1852 m, per hour)."""

RPM = 2.0 * math.pi / 60.0
"""One revolution per minute [rad/s]."""

KWH = 3.6e6
"""One kilowatt-hour [J]."""

BAR = 1.0e5
"""One bar [Pa]."""
