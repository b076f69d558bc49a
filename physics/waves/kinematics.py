"""Elevation, dynamic pressure and particle kinematics of a realised sea at points and times.

Public wrappers around :mod:`physics.waves.kinematics_kernels`: they validate and coerce the
inputs, allocate the outputs and call the numba kernels. Points are given as an array of shape
(P, 2) or (P, 3) [m] (x, y[, z]) in a frame that translates at ``frame_speed`` [m/s] along the
earth x axis: a ship sailing its mean course at speed U sees the sea at its body points with
``frame_speed=U`` (the encounter frequency omega - k U cos mu appears by itself). Times are a
scalar or a 1-D array [s]. Outputs have a leading time axis: (T, P) or (T, P, 3).
"""

from __future__ import annotations

import math

import numpy as np

from physics.constants import RHO_SEAWATER, G
from physics.waves import kinematics_kernels as _k
from physics.waves.realisation import WaveComponents

__all__ = ["elevation", "dynamic_pressure", "kinematics"]

_STRETCHING = {"none": _k.STRETCH_NONE, "wheeler": _k.STRETCH_WHEELER}


def _points(points, need_z: bool):
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim == 1:
        pts = pts[None, :]
    ncol = 3 if need_z else 2
    if pts.ndim != 2 or pts.shape[1] < ncol:
        raise ValueError(f"points must have shape (P, {ncol}) [m]; got {np.shape(points)}")
    if not np.all(np.isfinite(pts[:, :ncol])):
        raise ValueError("points [m] must be finite")
    cols = [np.ascontiguousarray(pts[:, i]) for i in range(ncol)]
    return cols


def _times(t):
    arr = np.ascontiguousarray(np.atleast_1d(np.asarray(t, dtype=np.float64)))
    if arr.ndim != 1 or not np.all(np.isfinite(arr)):
        raise ValueError(f"t [s] must be a finite scalar or 1-D array; got shape {np.shape(t)}")
    return arr


def _comp(c: WaveComponents):
    if not isinstance(c, WaveComponents):
        raise TypeError(f"components must be WaveComponents, got {type(c).__name__}")
    return (c.amplitude, c.omega, c.wavenumber, np.ascontiguousarray(c.cos_direction),
            np.ascontiguousarray(c.sin_direction), c.phase)


def _frame_speed(u: float) -> float:
    u = float(u)
    if not math.isfinite(u) or abs(u) > 30.0:
        raise ValueError(f"frame_speed = {u!r} m/s is outside the allowed range |U| <= 30 m/s")
    return u


def elevation(components: WaveComponents, points, t, *, frame_speed: float = 0.0) -> np.ndarray:
    """Surface elevation eta [m], shape (T, P), at horizontal points (x, y) [m] and times t [s]."""
    x, y = _points(points, need_z=False)
    tt = _times(t)
    out = np.empty((tt.shape[0], x.shape[0]))
    _k.elevation_kernel(x, y, tt, *_comp(components), _frame_speed(frame_speed), out)
    return out


def _stretch(name: str) -> int:
    if name not in _STRETCHING:
        raise ValueError(f"stretching = {name!r} is not one of {sorted(_STRETCHING)}")
    return _STRETCHING[name]


def dynamic_pressure(components: WaveComponents, points, t, *, frame_speed: float = 0.0,
                     stretching: str = "none", rho: float = RHO_SEAWATER) -> np.ndarray:
    """Dynamic (wave) pressure p_d [Pa], shape (T, P), at points (x, y, z) [m] and times t [s].

    The total pressure of the undisturbed incident wave is p = -rho g z + p_d. ``stretching``
    is ``"none"`` (linear theory continued above z = 0) or ``"wheeler"`` (see the kernels).
    ``rho`` is the water density [kg/m^3].
    """
    x, y, z = _points(points, need_z=True)
    tt = _times(t)
    out = np.empty((tt.shape[0], x.shape[0]))
    _k.pressure_kernel(x, y, z, tt, *_comp(components), float(components.depth),
                       _frame_speed(frame_speed), _stretch(stretching), float(rho), G, out)
    return out


def kinematics(components: WaveComponents, points, t, *, frame_speed: float = 0.0,
               stretching: str = "none") -> tuple[np.ndarray, np.ndarray]:
    """Particle velocity [m/s] and local acceleration [m/s^2], each (T, P, 3), at (x, y, z) [m]."""
    x, y, z = _points(points, need_z=True)
    tt = _times(t)
    vel = np.empty((tt.shape[0], x.shape[0], 3))
    acc = np.empty_like(vel)
    _k.kinematics_kernel(x, y, z, tt, *_comp(components), float(components.depth),
                         _frame_speed(frame_speed), _stretch(stretching), vel, acc)
    return vel, acc
