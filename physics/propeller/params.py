"""Parameters of the propeller kernel from the config (one vector per side)."""

from __future__ import annotations

import numpy as np

from physics.config.propulsion import PropellerConfig, ShaftLineConfig
from physics.constants import G
from physics.propeller import propeller_kernels as k
from physics.propeller.openwater import extended_blocks, reynolds_number
from physics.propeller.openwater_kernels import N_EXT
from physics.propeller.wageningen_data import SERIES_RANGE

__all__ = ["design_reynolds", "correction_reynolds", "build_propeller_params"]


def design_reynolds(propeller: PropellerConfig, shaft: ShaftLineConfig) -> float:
    """Reynolds number at 0.75 R at the design point (design speed, propeller speed at MCR) [-].

    The Reynolds correction is applied at this one Reynolds number: it changes KT by about 1e-3
    between half and full speed of the reference ship (log10 Re varies by 0.3), far below the
    polynomials' own scatter, so the per-step kernel keeps fixed cubic coefficients.
    """
    va = (1.0 - propeller.wake_fraction) * propeller.design_speed
    n = shaft.propeller_rated_rpm / 60.0
    return reynolds_number(va, n, propeller.diameter, propeller.area_ratio, propeller.blades,
                           propeller.kinematic_viscosity)


def correction_reynolds(propeller: PropellerConfig, shaft: ShaftLineConfig) -> float | None:
    """Reynolds number at which the open-water curves are built: None without the correction.

    With ``propeller.reynolds_correction`` on, the design-point Reynolds number
    (:func:`design_reynolds`), checked against the range of the Oosterveld & van Oossanen
    correction (2e6 <= Re <= 2e9). It is not silently skipped: a screw whose design point lies
    outside that range (a small or slow one, e.g. D = 0.4 m at 514 rpm: Re ~ 1.6e6) is refused,
    and the message says to switch the correction off.

    Raises
    ------
    ValueError
        Naming ``propeller.reynolds_correction``, the computed Re, the allowed range and the fix.
    """
    if not propeller.reynolds_correction:
        return None
    re = design_reynolds(propeller, shaft)
    lo, hi = SERIES_RANGE["reynolds"]
    if not lo <= re <= hi:
        raise ValueError(
            f"propeller.reynolds_correction = true, but the design-point Reynolds number "
            f"Re_0.75R = {re:.4g} [-] (D = {propeller.diameter:g} m, "
            f"{shaft.propeller_rated_rpm:.4g} rpm at MCR, {propeller.design_speed_kn:g} kn) is "
            f"outside the range of the Oosterveld & van Oossanen correction, "
            f"{lo:g} <= Re <= {hi:g} [-]; set propeller.reynolds_correction: false to use the "
            f"uncorrected (Re = 2e6) polynomials")
    return re


def build_propeller_params(propeller: PropellerConfig, shaft: ShaftLineConfig,
                           side: str = "port") -> np.ndarray:
    """Flat parameter vector of :func:`physics.propeller.propeller_kernels.propeller_forces`.

    Parameters
    ----------
    propeller : PropellerConfig
        The (port) propeller.
    shaft : ShaftLineConfig
        Its shaft line (propeller speed at MCR, for the design Reynolds number).
    side : {"port", "starboard"}
        Which propeller: starboard is the port one mirrored in y.

    Raises
    ------
    ValueError
        For a side other than port / starboard, a propeller outside the B-series, non-physical
        open-water curves, or (with ``propeller.reynolds_correction`` on) a design-point
        Reynolds number outside the correction's range (:func:`correction_reynolds`).
    """
    if side not in ("port", "starboard"):
        raise ValueError(f"side = {side!r} must be 'port' or 'starboard'")
    if not propeller.diameter > 0.0:
        raise ValueError(f"diameter = {propeller.diameter!r} [m] must be > 0")
    re = correction_reynolds(propeller, shaft)
    et, eq = extended_blocks(propeller.pitch_ratio, propeller.area_ratio, propeller.blades, re)
    pos = propeller.position if side == "port" else propeller.position_starboard
    p = np.zeros(k.N_PARAMS)
    p[k.P_DIAMETER] = propeller.diameter
    p[k.P_RHO] = propeller.water_density
    p[k.P_WAKE] = propeller.wake_fraction
    p[k.P_THRUST_DEDUCTION] = propeller.thrust_deduction
    p[k.P_AREA_RATIO] = propeller.area_ratio
    p[k.P_GRAVITY] = G
    p[k.P_X], p[k.P_Y], p[k.P_Z] = pos
    p[k.P_VENT_ONSET] = propeller.ventilation.onset_h_over_r
    p[k.P_VENT_WIDTH] = propeller.ventilation.width_h_over_r
    p[k.P_TORQUE_EXPONENT] = propeller.ventilation.torque_exponent
    p[k.P_KT:k.P_KT + N_EXT] = et
    p[k.P_KQ:k.P_KQ + N_EXT] = eq
    return p
