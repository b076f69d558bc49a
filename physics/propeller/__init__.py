"""Propellers in waves: open water, ventilation losses, thrust and torque of each screw.

Wageningen B-series open-water characteristics, ventilation and emergence losses, and the thrust
and torque of each screw from its own submergence.

Public API: :func:`wageningen_kt_kq` (open water), :mod:`physics.propeller.ventilation` (loss
factors), :func:`build_propeller_params` (kernel parameters from a config) and the kernels
:func:`physics.propeller.propeller_kernels.propeller_forces` and
:func:`physics.propeller.propeller_kernels.propeller_position` for the coupled step.
"""

from physics.propeller.openwater import (
    OpenWaterCurveError,
    check_open_water_curves,
    check_series_range,
    open_water_efficiency,
    reynolds_number,
    thrust_zero_advance_ratio,
    wageningen_kt_kq,
)
from physics.propeller.params import build_propeller_params, correction_reynolds, design_reynolds

__all__ = [
    "wageningen_kt_kq", "open_water_efficiency", "check_series_range", "check_open_water_curves",
    "OpenWaterCurveError", "reynolds_number", "thrust_zero_advance_ratio",
    "build_propeller_params", "design_reynolds", "correction_reynolds",
]
