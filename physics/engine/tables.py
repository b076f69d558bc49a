"""Crank-angle tables of the cycle model, built once from the config.

Volume, wall area and valve flow areas are tabulated per crank degree so the crank-angle
kernel does no trigonometry; Wiebe burn fractions and the orifice flow function are tabulated
over their non-dimensional arguments.
"""

from __future__ import annotations

import numpy as np

from physics.engine.layout import N_PSI, N_WIEBE

__all__ = ["cylinder_volume", "valve_lift", "wiebe_cumulative", "flow_function", "PSI_GAMMA",
           "POLY_MOTORED"]

PSI_GAMMA = 1.36
"""Ratio of specific heats of the orifice flow function (one value for air and exhaust; the
true value, 1.30-1.40 over the cycle, changes the flow by under 2 %)."""

POLY_MOTORED = 1.35
"""Polytropic exponent of the motored pressure in Woschni's combustion term."""


def cylinder_volume(theta_deg, bore, stroke, conrod, compression_ratio):
    """Cylinder volume [m^3] and wall area [m^2] at crank angles ``theta_deg`` [deg].

    Slider-crank kinematics; the wall area is the liner wetted above the piston plus twice the
    piston crown area (head and piston).
    """
    theta = np.radians(np.asarray(theta_deg, dtype=float))
    vd = np.pi / 4.0 * bore**2 * stroke
    vc = vd / (compression_ratio - 1.0)
    r = 0.5 * stroke
    s = r * (1.0 - np.cos(theta)) + conrod - np.sqrt(conrod**2 - (r * np.sin(theta)) ** 2)
    area_piston = np.pi / 4.0 * bore**2
    vol = vc + area_piston * s
    wall = 2.0 * area_piston + np.pi * bore * (s + vc / area_piston)
    return vol, wall


def valve_lift(theta_deg, opens_deg, closes_deg, max_lift):
    """Valve lift [m] vs crank angle [deg]: a smooth cam profile sin^2 between the events.

    Angles wrap over the 720 deg cycle. The sin^2 shape (zero slope at seating, peak at mid
    event) stands in for the real cam's polynomial profile.
    """
    theta = np.asarray(theta_deg, dtype=float)
    rel = np.mod(theta - opens_deg, 720.0)
    dur = closes_deg - opens_deg
    lift = np.where(rel < dur, max_lift * np.sin(np.pi * rel / dur) ** 2, 0.0)
    return lift


def wiebe_cumulative(a, m):
    """Cumulative Wiebe burnt fraction on ``N_WIEBE`` points y = 0..1 [-]: 1 - exp(-a y^(m+1)).

    Normalised so the last entry is exactly 1 (all the latched fuel burns).
    """
    y = np.linspace(0.0, 1.0, N_WIEBE)
    xb = 1.0 - np.exp(-a * y ** (m + 1.0))
    return xb / xb[-1]


def flow_function(gamma=PSI_GAMMA):
    """Orifice flow function psi(r) on ``N_PSI`` points r = p_down / p_up = 0..1 [-].

    Mass flow = Cd A p_up / sqrt(R T_up) psi(r); choked (constant) below the critical ratio.
    """
    r = np.linspace(0.0, 1.0, N_PSI)
    rc = (2.0 / (gamma + 1.0)) ** (gamma / (gamma - 1.0))
    rr = np.maximum(r, rc)
    psi = np.sqrt(2.0 * gamma / (gamma - 1.0)
                  * np.maximum(rr ** (2.0 / gamma) - rr ** ((gamma + 1.0) / gamma), 0.0))
    return psi
