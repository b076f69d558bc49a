"""Compressor and turbine steady maps: generic non-dimensional shapes scaled to a design point.

The "design point" of the config is the *map scaling point*: the values the normalised point
(speed 1, head or expansion ratio 1, flow 1) is scaled to. It is not a consistent match point of
compressor, turbine and engine; the default engine at MCR settles at compressor pressure ratio
4.05 (scaling point 4.6) and turbine expansion ratio 3.54 (3.8).

Compressor. In normalised coordinates, head ``psi_n = (PR^k - 1) / (PR_d^k - 1)`` (k = 0.2857)
and corrected flow ``phi_n = m_corr / m_corr_d`` at normalised corrected speed
``N_n = (omega / sqrt(T_in / 288.15)) / omega_d``, each speed line is
``phi_n = C0 N_n sqrt(1 - (psi_n / (H0 N_n^2))^6)`` (shut-off head H0 N_n^2 growing with the
square of speed, choke flow proportional to speed, the usual shape of a centrifugal stage), with
``C0`` fixed so the design point (1, 1) lies on the design speed line. The surge line is
``psi_n = K phi_n^1.2`` through the design speed line at 72 % of design flow. Efficiency
is a paraboloid about a peak at 0.95 N_n flow and N_n = 0.9.

Turbine. Corrected flow follows Stodola's ellipse law ``phi ~ sqrt(1 - PR^-2)`` (a few per cent
more flow at low speed), efficiency the classic parabola in blade speed ratio,
``eta / eta_max = 2 b - b^2`` with ``b = (u / c_s) / (u / c_s)_opt``: only the ratio to the
optimum enters, so the config's ``design_blade_speed_ratio`` cancels and is not used.

Both are tabulated on fixed uniform grids (:mod:`physics.engine.layout`) and read by bilinear
interpolation in the kernels. The compressor table's second coordinate is the head coefficient
``y = psi_n / N_n^2`` (head over the square of speed, the fan-law similarity variable), not the
head itself: every speed line then has its shut-off at the same column (``y = H0``), and
interpolating between two speed lines never mixes a point on one line with a point beyond the
other's shut-off (on a (speed, head) grid that makes a false low-efficiency region between the
lines, in which the turbocharger can find a second stable match). A user compressor map (.npz,
normalised speed and head) is resampled onto the same grid after checking that it covers the
design point.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from physics._jit import njit
from physics.engine import layout as L

__all__ = [
    "K_COMP", "KG_TURB", "SURGE_EXP", "CP_TURB", "T_STD", "P_STD", "generic_compressor_map",
    "load_compressor_map", "check_compressor_map", "generic_turbine_map", "compressor_point",
    "turbine_point", "compressor_grid", "compressor_points", "turbine_grid", "surge_flows",
]

K_COMP = 0.4 / 1.4
"""(gamma - 1) / gamma of air in the compressor [-]."""
KG_TURB = 0.333 / 1.333
"""(gamma - 1) / gamma of exhaust gas in the turbine [-]."""
CP_TURB = 1150.0
"""Specific heat of exhaust gas for the isentropic spouting velocity [J/(kg K)]."""
T_STD, P_STD = 288.15, 101325.0
"""Reference state of corrected speed and flow [K], [Pa]."""

_H0, _EXP = 1.22, 6.0
_C0 = 1.0 / math.sqrt(1.0 - (1.0 / _H0) ** _EXP)
_SURGE_FLOW_AT_DESIGN_SPEED = 0.72
SURGE_EXP = 1.2
"""Exponent p of the surge line psi_n = K phi_n^p [-]."""


def compressor_grid():
    """Normalised speeds N_n [-] and head coefficients y = psi_n / N_n^2 [-] of the table."""
    return np.linspace(L.CN_0, L.CN_1, L.N_CN), np.linspace(L.CH_0, L.CH_1, L.N_CH)


def compressor_points():
    """Normalised speed N_n and head psi_n = y N_n^2 [-] of every table point, (N_CN, N_CH)."""
    n, y = compressor_grid()
    nn = np.broadcast_to(n[:, None], (L.N_CN, L.N_CH))
    return nn, y[None, :] * nn**2


def turbine_grid():
    """Normalised corrected speeds [-] and pressure ratios [-] of the turbine table."""
    return np.linspace(L.TN_0, L.TN_1, L.N_TN), np.linspace(L.TP_0, L.TP_1, L.N_TP)


def _generic_speed_line(n, head):
    return _C0 * n * np.sqrt(np.maximum(1.0 - (head / (_H0 * n * n)) ** _EXP, 0.0))


def generic_compressor_map():
    """Generic compressor map on the fixed grid.

    Returns
    -------
    flow : ndarray (N_CN, N_CH)
        Normalised corrected flow [-].
    eta : ndarray (N_CN, N_CH)
        Efficiency relative to the peak [-].
    surge_k : float
        Surge-line coefficient K of ``psi_n = K phi_n^SURGE_EXP`` [-].
    """
    nn, heads = compressor_points()
    flow = _generic_speed_line(nn, heads)
    rho = flow / (0.95 * nn)
    eta = np.clip(1.0 - 0.6 * (rho - 1.0) ** 2 - 0.25 * (nn - 0.9) ** 2, 0.3, 1.0)
    phi_s = _SURGE_FLOW_AT_DESIGN_SPEED
    head_s = _H0 * (1.0 - (phi_s / _C0) ** 2) ** (1.0 / _EXP)
    return flow, eta, head_s / phi_s**SURGE_EXP


def check_compressor_map(speed, head, flow, name="compressor map"):
    """Refuse a normalised compressor map that does not cover the design point (1, 1).

    Raises
    ------
    ValueError
        Naming the map, the range it covers and the design point.
    """
    speed = np.asarray(speed, dtype=float)
    head = np.asarray(head, dtype=float)
    if not (speed.min() <= 1.0 <= speed.max()):
        raise ValueError(
            f"{name}: normalised corrected speed covers {speed.min():g} .. {speed.max():g} [-], "
            "which does not include the design speed 1.0; the map must cover the design point")
    if not (head.min() <= 1.0 <= head.max()):
        raise ValueError(
            f"{name}: normalised head covers {head.min():g} .. {head.max():g} [-], which does not "
            "include the design pressure ratio (head 1.0); the map must cover the design point")
    from scipy.interpolate import RegularGridInterpolator

    f = RegularGridInterpolator((speed, head), np.asarray(flow, dtype=float))
    at_design = float(f([[1.0, 1.0]])[0])
    if not (0.9 <= at_design <= 1.1):
        raise ValueError(
            f"{name}: normalised flow at the design point is {at_design:.3g} [-]; a map scaled "
            "to the design point must give 1.0 there (allowed 0.9 .. 1.1)")


def surge_flows(flow, surge_k):
    """Normalised surge flow [-] on each speed line: where the line meets psi_n = K phi_n^p.

    ``flow`` is the (N_CN, N_CH) normalised flow table; a line is scanned from low to high head
    and the surge point is the last head whose flow still lies right of the parabola.
    """
    _, heads = compressor_points()
    out = np.empty(flow.shape[0])
    for i in range(flow.shape[0]):
        h = heads[i]
        phi_line = (h / surge_k) ** (1.0 / SURGE_EXP)  # flow of the surge parabola at each head
        right = flow[i] >= phi_line
        j = int(np.nonzero(right)[0].max()) if right.any() else 0
        if j + 1 < h.size:
            # linear crossing between j and j+1 of flow - phi_line
            d0 = flow[i, j] - phi_line[j]
            d1 = flow[i, j + 1] - phi_line[j + 1]
            s = d0 / (d0 - d1) if d0 != d1 else 0.0
            out[i] = flow[i, j] + s * (flow[i, j + 1] - flow[i, j])
        else:
            out[i] = flow[i, j]
    return out


def load_compressor_map(path):
    """Read a normalised compressor map (.npz: speed, head, flow, efficiency, surge_k).

    The map is checked with :func:`check_compressor_map` and resampled onto the fixed grid.
    Returns the same triple as :func:`generic_compressor_map`.
    """
    path = Path(path)
    with np.load(path) as data:
        missing = [k for k in ("speed", "head", "flow", "efficiency", "surge_k") if k not in data]
        if missing:
            raise ValueError(f"compressor map {path}: missing arrays {missing}")
        speed, head = data["speed"], data["head"]
        flow, eff, surge_k = data["flow"], data["efficiency"], float(data["surge_k"])
    check_compressor_map(speed, head, flow, name=f"compressor map {path}")
    from scipy.interpolate import RegularGridInterpolator

    nn, heads = compressor_points()
    pts = np.stack([np.clip(nn, speed.min(), speed.max()),
                    np.clip(heads, head.min(), head.max())], axis=-1)
    fi = RegularGridInterpolator((speed, head), flow)(pts)
    ei = RegularGridInterpolator((speed, head), eff)(pts)
    return fi, ei, surge_k


def generic_turbine_map(design_pressure_ratio):
    """Generic turbine map on the fixed grid: normalised corrected flow and relative efficiency.

    The blade speed ratio relative to its design value is ``b = N_n sqrt((1 - PR_d^-k) /
    (1 - PR^-k))`` (the wheel radius is the one that puts the optimum blade speed ratio at the
    scaling point, so the optimum's value cancels), and the map needs only the design expansion
    ratio.

    Parameters
    ----------
    design_pressure_ratio : float
        Expansion ratio of the design point [-].
    """
    n, pr = turbine_grid()
    nn, pp = np.meshgrid(n, pr, indexing="ij")
    stodola = np.sqrt(np.maximum(1.0 - pp**-2.0, 0.0))
    flow = stodola / math.sqrt(1.0 - design_pressure_ratio**-2.0) * (1.0 + 0.04 * (1.0 - nn))
    drop = np.maximum(1.0 - pp**-KG_TURB, 1e-9)
    b = nn * np.sqrt((1.0 - design_pressure_ratio**-KG_TURB) / drop)
    eta = np.clip(2.0 * b - b * b, 0.05, 1.0)
    return flow, eta


@njit
def _bilinear_pair(params, off_a, off_b, ni, nj, x0, x1, y0, y1, x, y):
    """Bilinear values at (x, y) of two tables (ni, nj) on the same grid, one set of weights.

    The tables start at ``params[off_a]`` and ``params[off_b]`` (row-major, x along the rows);
    the grid spans [x0, x1] x [y0, y1].
    """
    fx = (x - x0) / (x1 - x0) * (ni - 1)
    fy = (y - y0) / (y1 - y0) * (nj - 1)
    # clamped to the tables (constant beyond their edges); "not >=" also catches NaN, so a
    # non-physical state never reads outside them (numba does no bounds check)
    if not fx >= 0.0:
        fx = 0.0
    if fx > ni - 1.000001:
        fx = ni - 1.000001
    if not fy >= 0.0:
        fy = 0.0
    if fy > nj - 1.000001:
        fy = nj - 1.000001
    i = int(fx)
    j = int(fy)
    wx = fx - i
    wy = fy - j
    w00 = (1.0 - wx) * (1.0 - wy)
    w01 = (1.0 - wx) * wy
    w10 = wx * (1.0 - wy)
    w11 = wx * wy
    k = i * nj + j
    ka = off_a + k
    kb = off_b + k
    return (w00 * params[ka] + w01 * params[ka + 1] + w10 * params[ka + nj]
            + w11 * params[ka + nj + 1],
            w00 * params[kb] + w01 * params[kb + 1] + w10 * params[kb + nj]
            + w11 * params[kb + nj + 1])


@njit
def compressor_point(params, p_in, t_in, p_out, omega):
    """Compressor operating point from the map.

    Parameters
    ----------
    params : float64 array
        Engine parameters (layout in :mod:`physics.engine.layout`).
    p_in, t_in : float
        Inlet total pressure [Pa] and temperature [K].
    p_out : float
        Delivery pressure [Pa].
    omega : float
        Turbocharger speed [rad/s].

    Returns
    -------
    mdot [kg/s], t_out [K], eta [-], surge_margin [-], corrected flow [kg/s], pressure ratio [-]
    """
    pr = p_out / p_in
    if pr < 1.0:
        pr = 1.0
    head_n = (math.exp(K_COMP * math.log(pr)) - 1.0) / params[L.P_C_HEAD_D]
    theta = math.sqrt(t_in / T_STD)
    n_n = omega / theta / params[L.P_C_SPEED_D]
    # head coefficient y = head_n / N_n^2 at the table's speed: outside its speeds the edge
    # line is read at the actual head (a plain clamp of the speed)
    n_y = min(max(n_n, L.CN_0), L.CN_1)
    y = head_n / (n_y * n_y)
    phi, eta_rel = _bilinear_pair(params, L.T_C_FLOW, L.T_C_ETA, L.N_CN, L.N_CH, L.CN_0,
                                  L.CN_1, L.CH_0, L.CH_1, n_n, y)
    eta = eta_rel * params[L.P_C_ETA_MAX]
    mcorr = phi * params[L.P_C_FLOW_D]
    mdot = mcorr * (p_in / P_STD) / theta
    head = head_n * params[L.P_C_HEAD_D]
    t_out = t_in * (1.0 + head / eta)
    fx = (n_n - L.CN_0) / (L.CN_1 - L.CN_0) * (L.N_CN - 1)
    if not fx >= 0.0:  # also NaN: stay inside the table
        fx = 0.0
    fx = min(fx, L.N_CN - 1.000001)
    i = int(fx)
    w = fx - i
    phi_s = (1.0 - w) * params[L.T_C_SURGE + i] + w * params[L.T_C_SURGE + i + 1]
    sm = 1.0 - phi_s / phi if phi > 1e-9 else -1.0
    return mdot, t_out, eta, sm, mcorr, pr


@njit
def turbine_point(params, p_in, t_in, p_out, omega):
    """Turbine operating point from the map.

    Parameters
    ----------
    params : float64 array
        Engine parameters.
    p_in, t_in : float
        Inlet pressure [Pa] and temperature [K].
    p_out : float
        Outlet static pressure [Pa].
    omega : float
        Turbocharger speed [rad/s].

    Returns
    -------
    mdot [kg/s], isentropic temperature ratio drop 1 - PR^-k [-], eta [-]
    """
    pr = p_in / p_out
    if pr <= 1.0:
        return 0.0, 0.0, 0.0
    theta = math.sqrt(t_in / T_STD)
    n_n = omega / theta / params[L.P_T_SPEED_D]
    phi, eta_rel = _bilinear_pair(params, L.T_T_FLOW, L.T_T_ETA, L.N_TN, L.N_TP, L.TN_0,
                                  L.TN_1, L.TP_0, L.TP_1, n_n, pr)
    eta = params[L.P_T_ETA_MAX] * eta_rel
    mdot = phi * params[L.P_T_FLOW_D] * (p_in / P_STD) / theta
    drop = 1.0 - math.exp(-KG_TURB * math.log(pr))
    return mdot, drop, eta
