"""Irregular waves: the JONSWAP spectrum, seeded realisations, and the wave field at any point.

- :mod:`physics.waves.spectrum`: S(omega), spectral moments, period ratios, energy range.
- :mod:`physics.waves.realisation`: a sea state drawn into N regular components.
- :mod:`physics.waves.kinematics`: elevation, dynamic pressure, particle velocity and
  acceleration at arrays of points and times (numba kernels in ``kinematics_kernels``).
"""

from physics.waves.kinematics import dynamic_pressure, elevation, kinematics
from physics.waves.realisation import (
    WaveComponents,
    dispersion_wavenumber,
    encounter_frequency,
    realise,
    regular_wave,
)
from physics.waves.spectrum import (
    JonswapShape,
    energy_range,
    jonswap,
    peak_frequency,
    period_ratios,
)

__all__ = [
    "WaveComponents", "realise", "regular_wave", "dispersion_wavenumber",
    "encounter_frequency",
    "JonswapShape", "jonswap", "peak_frequency", "period_ratios", "energy_range",
    "elevation", "dynamic_pressure", "kinematics",
]
