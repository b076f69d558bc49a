"""Open-water characteristics of Wageningen B-series propellers, in all four quadrants.

First quadrant (n > 0, 0 <= J <= J0, J0 = J at KT = 0): the published polynomials
(:mod:`physics.propeller.wageningen_data`) at Re = 2e6, plus the Oosterveld & van Oossanen (1975)
Reynolds-number correction dK(J, P/D, AE/A0, Z, log10 Re - 0.301) when a Reynolds number is given:

    KT(J) = sum C J^s (P/D)^t (AE/A0)^u Z^v + dKT,    KQ(J) = ... + dKQ,
    eta0 = J KT / (2 pi KQ).

``reynolds=None`` means the uncorrected table. It is *not* the same as ``reynolds=2e6``: the
published correction is not exactly zero at its base Reynolds number (dKT(J = 0) = +3.5e-4 for
every propeller, and over the series up to ~1.3e-3 in KT and ~1.4e-4 in KQ at Re = 2e6), so
the two differ by that small offset.

Only propellers of the tested series are accepted (:func:`check_series_range`: P/D, and the
area-ratio span of each blade number), and the built curves are checked to be physical
(:func:`check_open_water_curves`: KQ > 0 and KT decreasing on [0, J0], eta0 < 1).

The Reynolds number is the usual one of the series, at 0.75 R (Bernitsas et al. 1981):

    Re = c_0.75R sqrt(Va^2 + (0.75 pi n D)^2) / nu,   c_0.75R = 2.073 (AE/A0) D / Z.

**Beyond the first quadrant (defined here; the series has no data there).** The polynomials are
fitted on 0 <= J <= J0 only and diverge as a cubic outside it, so K is extended linearly from the
end points, with the end value and slope (continuous in value and slope, C1):

- J < 0 (n > 0, Va < 0: ship moving astern with the screw turning ahead, crash-stop-like states):
  K(J) = K(0) + K'(0) J. KT then grows above the bollard value as in four-quadrant measurements
  (e.g. the B4-70 data of Roddy, Hess & Faller 2006), only linearly.
- J > J0 (windmilling / braking, and n -> 0 with Va > 0): K(J) = K(J0) + K'(J0) (J - J0); the
  thrust becomes negative (drag), the torque falls and eventually turns negative (windmilling).
- n < 0: point symmetry T(n, Va) = -T(-n, -Va), Q(n, Va) = -Q(-n, -Va), i.e. the astern
  characteristics are taken equal to the ahead ones (real B-screws give less thrust astern).

Thrust and torque are then T = rho D^4 n^2 KT, Q = rho D^5 n^2 KQ evaluated as the finite product
``n^2 K`` (:func:`physics.propeller.openwater_kernels.n2_k`): a locked screw (n = 0) gives
T = Q = 0 (its drag is not modelled). Nothing is NaN for finite inputs.
"""

from __future__ import annotations

import math

import numpy as np

from physics.propeller import openwater_kernels as _k
from physics.propeller.wageningen_data import (
    DKQ_TERMS,
    DKT_TERMS,
    KQ_TERMS,
    KT_TERMS,
    SERIES_AREA_RATIO_BY_BLADES,
    SERIES_RANGE,
)

__all__ = [
    "OpenWaterCurveError",
    "check_series_range",
    "check_open_water_curves",
    "open_water_cubics",
    "thrust_zero_advance_ratio",
    "extended_blocks",
    "wageningen_kt_kq",
    "open_water_efficiency",
    "blade_chord_075",
    "reynolds_number",
]


class OpenWaterCurveError(ValueError):
    """The open-water curves built for a propeller are not physical.

    Raised by :func:`check_open_water_curves` (a :class:`ValueError`).
    """


def _fail(name: str, value, unit: str, lo, hi, what: str) -> None:
    raise ValueError(f"{name} = {value!r} [{unit}] is outside the {what} range "
                     f"{lo:g} <= {name} <= {hi:g} [{unit}]")


def _real(name: str, value, unit: str, allowed: str) -> float:
    """``value`` as a finite float, or a ValueError naming it (None, bools, strings, NaN, inf)."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name} = {value!r} [{unit}] must be a finite number; "
                         f"allowed: {allowed}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} = {value!r} [{unit}] must be a finite number; "
                         f"allowed: {allowed}")
    return v


def _positive(name: str, value, unit: str) -> float:
    """``value`` as a finite float > 0, or a ValueError naming it."""
    v = _real(name, value, unit, f"0 < {name} < inf [{unit}]")
    if not v > 0.0:
        raise ValueError(f"{name} = {value!r} [{unit}] must be > 0 (allowed: 0 < {name} < inf "
                         f"[{unit}])")
    return v


def _blade_count(value, lo: int = 1, hi: int | None = None) -> int:
    """``value`` as an integer number of blades, or a ValueError naming it."""
    rng = f"{lo} <= blades (Z) <= {hi}" if hi is not None else f"blades (Z) >= {lo}"
    what = "Wageningen B-series (integer)" if hi is not None else "integer"
    v = _real("blades (Z)", value, "-", f"an integer, {rng} [-]")
    if v != int(v) or v < lo or (hi is not None and v > hi):
        raise ValueError(f"blades (Z) = {value!r} [-] is outside the {what} range "
                         f"{rng} [-]")
    return int(v)


def check_series_range(pitch_ratio: float, area_ratio: float, blades: int,
                       reynolds: float | None = None) -> None:
    """Refuse a propeller outside the tested Wageningen B-series.

    The envelope is that of Bernitsas et al. (1981); inside it the area ratio must lie in the
    tested span of the blade number (``SERIES_AREA_RATIO_BY_BLADES``: Z = 2: 0.30..0.38,
    3: 0.35..0.80, 4: 0.40..1.00, 5: 0.45..1.05, 6: 0.50..0.80, 7: 0.55..0.85).

    Parameters
    ----------
    pitch_ratio : float
        Pitch ratio P/D [-], 0.5..1.4.
    area_ratio : float
        Expanded blade area ratio AE/A0 [-], 0.30..1.05 and the span of ``blades``.
    blades : int
        Number of blades Z [-], an integer 2..7.
    reynolds : float, optional
        Reynolds number at 0.75 R [-], 2e6..2e9 (None: the uncorrected table, fitted at
        Re = 2e6; not identical to ``reynolds=2e6``, see the module docstring).

    Raises
    ------
    ValueError
        Naming the quantity, its value, its unit and the allowed range (also for None, NaN or
        a non-number).
    """
    lo, hi = SERIES_RANGE["pitch_ratio"]
    allowed = f"{lo:g} <= pitch_ratio (P/D) <= {hi:g} [-]"
    pd = _real("pitch_ratio (P/D)", pitch_ratio, "-", allowed)
    if not lo <= pd <= hi:
        _fail("pitch_ratio (P/D)", pitch_ratio, "-", lo, hi, "Wageningen B-series")
    lo, hi = SERIES_RANGE["area_ratio"]
    allowed = f"{lo:g} <= area_ratio (AE/A0) <= {hi:g} [-]"
    ae = _real("area_ratio (AE/A0)", area_ratio, "-", allowed)
    if not lo <= ae <= hi:
        _fail("area_ratio (AE/A0)", area_ratio, "-", lo, hi, "Wageningen B-series")
    lo, hi = SERIES_RANGE["blades"]
    z = _blade_count(blades, lo, hi)
    lo, hi = SERIES_AREA_RATIO_BY_BLADES[z]
    if not lo <= ae <= hi:
        _fail("area_ratio (AE/A0)", area_ratio, "-", lo, hi,
              f"tested Wageningen B{z}-series (blades = {z})")
    if reynolds is not None:
        lo, hi = SERIES_RANGE["reynolds"]
        allowed = f"{lo:g} <= reynolds (Re at 0.75 R) <= {hi:g} [-]"
        re = _real("reynolds (Re at 0.75 R)", reynolds, "-", allowed)
        if not lo <= re <= hi:
            _fail("reynolds (Re at 0.75 R)", reynolds, "-", lo, hi,
                  "Oosterveld & van Oossanen Reynolds-correction")


def check_open_water_curves(ct, cq, j0: float, label: str = "propeller") -> None:
    """Refuse open-water curves that are not physical on the polynomials' range 0 <= J <= J0.

    Checks (all exact for the cubics, plus a dense grid for eta0):

    - KQ(J) > 0 on [0, J0] (the screw absorbs torque while it gives thrust);
    - dKT/dJ < 0 on [0, J0] (thrust falls as the advance ratio grows);
    - max eta0 = max J KT / (2 pi KQ) < 1 on [0, J0].

    Parameters
    ----------
    ct, cq : array_like
        Cubic coefficients of KT(J) and KQ(J) [-] (:func:`open_water_cubics`).
    j0 : float
        Advance ratio at KT = 0 [-] (:func:`thrust_zero_advance_ratio`).
    label : str
        Names the propeller in the message.

    Raises
    ------
    OpenWaterCurveError
        A :class:`ValueError` naming the failed quantity, its value, unit, where and the
        allowed range.
    """
    ct = np.asarray(ct, dtype=np.float64)
    cq = np.asarray(cq, dtype=np.float64)
    j0 = float(j0)

    def inside(roots):
        return [float(r.real) for r in np.atleast_1d(roots)
                if abs(r.imag) < 1e-12 and 0.0 < r.real < j0]

    # KQ on [0, J0]: minimum at an end point or at a stationary point of the cubic
    cand = [0.0, j0] + inside(np.roots([3.0 * cq[3], 2.0 * cq[2], cq[1]]))
    kq_min, j_kq = min((_k.cubic(cq, x), x) for x in cand)
    if not kq_min > 0.0:
        raise OpenWaterCurveError(
            f"{label}: KQ = {kq_min:.6g} [-] at J = {j_kq:.4g} [-]; allowed: KQ > 0 [-] on "
            f"0 <= J <= J0 = {j0:.4g} (the polynomials are not physical here)")
    # dKT/dJ on [0, J0]: a quadratic, maximum at an end point or at its vertex
    cand = [0.0, j0]
    if ct[3] != 0.0:
        jv = -ct[2] / (3.0 * ct[3])
        if 0.0 < jv < j0:
            cand.append(jv)
    s_max, j_s = max((_k.cubic_slope(ct, x), x) for x in cand)
    if not s_max < 0.0:
        raise OpenWaterCurveError(
            f"{label}: dKT/dJ = {s_max:.6g} [-] at J = {j_s:.4g} [-]; allowed: dKT/dJ < 0 [-] "
            f"on 0 <= J <= J0 = {j0:.4g} (KT must decrease with J)")
    j = np.linspace(0.0, j0, 2001)
    kt = ct[0] + j * (ct[1] + j * (ct[2] + j * ct[3]))
    kq = cq[0] + j * (cq[1] + j * (cq[2] + j * cq[3]))
    eta = j * kt / (2.0 * math.pi * kq)
    k = int(np.argmax(eta))
    if not eta[k] < 1.0:
        raise OpenWaterCurveError(
            f"{label}: max eta0 = {eta[k]:.6g} [-] at J = {j[k]:.4g} [-]; allowed: "
            f"eta0 < 1 [-] on 0 <= J <= J0 = {j0:.4g} (efficiency above the ideal)")


def open_water_cubics(pitch_ratio: float, area_ratio: float, blades: int,
                      reynolds: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Coefficients of KT(J) and KQ(J) as cubics in J for one propeller.

    Parameters
    ----------
    pitch_ratio, area_ratio : float
        P/D [-] and AE/A0 [-].
    blades : int
        Number of blades Z [-].
    reynolds : float, optional
        Reynolds number at 0.75 R [-]; None means the uncorrected table (fitted at Re = 2e6).
        ``reynolds=2e6`` applies the correction, which is not exactly zero there (dKT(J = 0) =
        +3.5e-4): the two differ by that small offset.

    Returns
    -------
    (ndarray, ndarray)
        ``ct[0:4]``, ``cq[0:4]``: KT = ct[0] + ct[1] J + ct[2] J^2 + ct[3] J^3 [-], KQ likewise.
    """
    check_series_range(pitch_ratio, area_ratio, blades, reynolds)
    ct = np.zeros(4)
    cq = np.zeros(4)
    pd, ae, z = float(pitch_ratio), float(area_ratio), float(blades)
    _k.collapse_in_j(KT_TERMS, pd, ae, z, 0.0, ct)
    _k.collapse_in_j(KQ_TERMS, pd, ae, z, 0.0, cq)
    if reynolds is not None:
        log_re = math.log10(reynolds) - 0.301
        _k.collapse_in_j(DKT_TERMS, pd, ae, z, log_re, ct)
        _k.collapse_in_j(DKQ_TERMS, pd, ae, z, log_re, cq)
    return ct, cq


def thrust_zero_advance_ratio(ct: np.ndarray) -> float:
    """Advance ratio J0 at which KT = 0: the first root of the cubic in (0, 3] [-].

    Raises
    ------
    ValueError
        If KT(0) <= 0 or KT has no zero up to J = 3 (not a propeller of the series).
    """
    ct = np.asarray(ct, dtype=np.float64)
    if not _k.cubic(ct, 0.0) > 0.0:
        raise ValueError(f"KT(J=0) = {_k.cubic(ct, 0.0):g} [-] is not positive")
    grid = np.linspace(0.0, 3.0, 3001)
    vals = ct[0] + grid * (ct[1] + grid * (ct[2] + grid * ct[3]))
    idx = np.nonzero(vals <= 0.0)[0]
    if idx.size == 0:
        raise ValueError("KT(J) has no zero for 0 <= J <= 3 [-]")
    a, b = grid[idx[0] - 1], grid[idx[0]]
    for _ in range(200):  # bisection to round-off
        m = 0.5 * (a + b)
        if _k.cubic(ct, m) > 0.0:
            a = m
        else:
            b = m
        if b - a < 1e-15:
            break
    return 0.5 * (a + b)


def extended_blocks(pitch_ratio: float, area_ratio: float, blades: int,
                    reynolds: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The extended coefficient blocks of KT and KQ (layout ``E_*`` of the kernels module).

    Parameters as in :func:`open_water_cubics`. Returns ``(et, eq)``, float64 arrays of length
    ``N_EXT``: cubic coefficients, J0, end values and end slopes.

    Raises
    ------
    ValueError
        For a propeller outside the series (:func:`check_series_range`), or
        :class:`OpenWaterCurveError` for curves that are not physical
        (:func:`check_open_water_curves`).
    """
    ct, cq = open_water_cubics(pitch_ratio, area_ratio, blades, reynolds)
    j0 = thrust_zero_advance_ratio(ct)
    re = "uncorrected (Re = 2e6 table)" if reynolds is None else f"Re = {reynolds:.4g}"
    check_open_water_curves(
        ct, cq, j0, f"B{int(blades)}-{round(100 * float(area_ratio))} at P/D = "
                    f"{float(pitch_ratio):g}, {re}")
    blocks = []
    for c in (ct, cq):
        e = np.zeros(_k.N_EXT)
        e[0:4] = c
        e[_k.E_J0] = j0
        e[_k.E_K_J0] = _k.cubic(c, j0)
        e[_k.E_S_J0] = _k.cubic_slope(c, j0)
        e[_k.E_K_0] = c[0]
        e[_k.E_S_0] = c[1]
        blocks.append(e)
    return blocks[0], blocks[1]


def wageningen_kt_kq(j, pitch_ratio: float, area_ratio: float, blades: int,
                     reynolds: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Thrust and torque coefficients KT(J), KQ(J) of a Wageningen B-series propeller.

    Inside 0 <= J <= J0 (J0: KT = 0) these are the published polynomials (with the Reynolds
    correction when ``reynolds`` is given); outside they are the linear C1 extensions described
    in this module's docstring (never NaN).

    Parameters
    ----------
    j : float or array_like
        Advance ratio J = Va / (n D) [-], finite.
    pitch_ratio : float
        Pitch ratio P/D [-], 0.5..1.4.
    area_ratio : float
        Expanded blade area ratio AE/A0 [-], 0.30..1.05 and within the tested span of the blade
        number (:func:`check_series_range`).
    blades : int
        Number of blades Z [-], 2..7.
    reynolds : float, optional
        Reynolds number at 0.75 R [-], 2e6..2e9; None (default) gives the uncorrected table
        (fitted at Re = 2e6), which differs from ``reynolds=2e6`` by the correction's small
        offset at its base (dKT(J = 0) = +3.5e-4).

    Returns
    -------
    (ndarray, ndarray)
        KT [-] and KQ [-], float64 arrays of the shape of ``j``.

    Raises
    ------
    ValueError
        For a propeller outside the series, a Reynolds number outside the correction's range,
        non-physical curves (:class:`OpenWaterCurveError`) or a non-finite J.
    """
    jj = np.asarray(j, dtype=np.float64)
    if not np.all(np.isfinite(jj)):
        raise ValueError("j (advance ratio J) [-] must be finite; got non-finite values")
    et, eq = extended_blocks(pitch_ratio, area_ratio, blades, reynolds)
    kt = np.empty(jj.shape)
    kq = np.empty(jj.shape)
    _k.extended_k_many(et, eq, np.ascontiguousarray(jj.ravel()), kt.reshape(-1),
                       kq.reshape(-1))
    return kt, kq


def open_water_efficiency(j, kt, kq) -> np.ndarray:
    """Open-water efficiency eta0 = J KT / (2 pi KQ) [-] (0 where KQ = 0).

    Parameters
    ----------
    j, kt, kq : array_like
        Advance ratio [-], thrust and torque coefficients [-].
    """
    j, kt, kq = (np.asarray(x, dtype=np.float64) for x in (j, kt, kq))
    with np.errstate(divide="ignore", invalid="ignore"):
        eta = np.where(kq != 0.0, j * kt / (2.0 * math.pi * kq), 0.0)
    return eta


def blade_chord_075(diameter: float, area_ratio: float, blades: int) -> float:
    """Blade chord at 0.75 R of a B-series screw, c = 2.073 (AE/A0) D / Z [m].

    Parameters
    ----------
    diameter : float
        Propeller diameter D [m], > 0.
    area_ratio : float
        AE/A0 [-], > 0.
    blades : int
        Number of blades Z [-], an integer >= 1.

    Raises
    ------
    ValueError
        For a non-finite or non-positive D or AE/A0, or a non-integer Z (naming the quantity,
        value, unit and allowed range).
    """
    d = _positive("diameter (D)", diameter, "m")
    ae = _positive("area_ratio (AE/A0)", area_ratio, "-")
    z = _blade_count(blades)
    return 2.073 * ae * d / z


def reynolds_number(advance_speed: float, rev_per_s: float, diameter: float, area_ratio: float,
                    blades: int, kinematic_viscosity: float = 1.19e-6) -> float:
    """Reynolds number of the series at 0.75 R, c_0.75R sqrt(Va^2 + (0.75 pi n D)^2) / nu [-].

    Parameters
    ----------
    advance_speed : float
        Va [m/s], finite (any sign).
    rev_per_s : float
        Shaft speed n [rev/s], finite (any sign).
    diameter : float
        D [m], > 0.
    area_ratio : float
        AE/A0 [-], > 0.
    blades : int
        Z [-], an integer >= 1.
    kinematic_viscosity : float
        nu of the water [m^2/s], > 0 (1.19e-6: sea water at 15 degC, ITTC 7.5-02-01-03).

    Raises
    ------
    ValueError
        For a non-finite speed, or a non-positive diameter, area ratio or viscosity, or a
        non-integer blade number (the result is then never negative).
    """
    va = _real("advance_speed (Va)", advance_speed, "m/s", "a finite speed [m/s]")
    n = _real("rev_per_s (n)", rev_per_s, "rev/s", "a finite shaft speed [rev/s]")
    nu = _positive("kinematic_viscosity (nu)", kinematic_viscosity, "m^2/s")
    d = _positive("diameter (D)", diameter, "m")
    v = math.hypot(va, 0.75 * math.pi * n * d)
    return blade_chord_075(d, area_ratio, blades) * v / nu
