"""Coefficients of the Wageningen B-series open-water polynomials (embedded; no file is read).

KT and KQ at Reynolds number Re = 2e6 (Oosterveld & van Oossanen 1975, "Further computer-analyzed
data of the Wageningen B-screw series", International Shipbuilding Progress 22(251), Table 5;
reproduced by Bernitsas, Ray & Kinley 1981, "KT, KQ and efficiency curves for the Wageningen
B-series propellers", Univ. of Michigan report 237):

    KT = sum_i C_i J^s_i (P/D)^t_i (AE/A0)^u_i Z^v_i        (39 terms)
    KQ = sum_i C_i J^s_i (P/D)^t_i (AE/A0)^u_i Z^v_i        (47 terms)

Each row below is (C, s, t, u, v). The rows were transcribed from the published table (as in the MSS
toolbox file ``WageningData.txt``) and are checked in the tests against an independent loop.

Reynolds-number correction for 2e6 <= Re <= 2e9 (Oosterveld & van Oossanen 1975, Table 6; also
Bernitsas et al. 1981):

    dKT = sum_i C_i J^s_i (P/D)^t_i (AE/A0)^u_i Z^v_i (log10 Re - 0.301)^w_i     (9 terms)
    dKQ = sum_i C_i J^s_i (P/D)^t_i (AE/A0)^u_i Z^v_i (log10 Re - 0.301)^w_i     (13 terms)

Each correction row is (C, s, t, u, v, w). The correction coefficients were cross-checked between
several independent public transcriptions of Table 6, which agree on every digit used here.

The published correction is *not* exactly zero at its base Re = 2e6 (log10 Re - 0.301 = 6, and
the rows with w = 0 are constants): e.g. dKT(J = 0) = +0.000353485 for every propeller, and for
the B4-70 at P/D = 1.0 dKQ(J = 0) = +1.9e-5. Over the series the offset at Re = 2e6 is at most
about 1.3e-3 in KT and 1.4e-4 in KQ, well inside the scatter of the fit, but a corrected
evaluation at Re = 2e6 differs from the uncorrected table by that much.

Extent of the series: the polynomials were fitted to the open-water tests of the B-screws of
van Lammeren, van Manen & Oosterveld (1969), a blade-number / blade-area-ratio matrix (Carlton,
*Marine Propellers and Propulsion*, Table 6.4; Kuiper 1992, *The Wageningen Propeller Series*),
not to the full rectangle Z = 2..7 x AE/A0 = 0.30..1.05: ``SERIES_AREA_RATIO_BY_BLADES`` holds
the tested area-ratio span of each blade number.
"""

from __future__ import annotations

import numpy as np

__all__ = ["KT_TERMS", "KQ_TERMS", "DKT_TERMS", "DKQ_TERMS", "SERIES_RANGE",
           "SERIES_AREA_RATIO_BY_BLADES"]

#: KT rows (C, s, t, u, v), Re = 2e6.
KT_TERMS = np.array([
    (0.00880496, 0, 0, 0, 0),
    (-0.204554, 1, 0, 0, 0),
    (0.166351, 0, 1, 0, 0),
    (0.158114, 0, 2, 0, 0),
    (-0.147581, 2, 0, 1, 0),
    (-0.481497, 1, 1, 1, 0),
    (0.415437, 0, 2, 1, 0),
    (0.0144043, 0, 0, 0, 1),
    (-0.0530054, 2, 0, 0, 1),
    (0.0143481, 0, 1, 0, 1),
    (0.0606826, 1, 1, 0, 1),
    (-0.0125894, 0, 0, 1, 1),
    (0.0109689, 1, 0, 1, 1),
    (-0.133698, 0, 3, 0, 0),
    (0.00638407, 0, 6, 0, 0),
    (-0.00132718, 2, 6, 0, 0),
    (0.168496, 3, 0, 1, 0),
    (-0.0507214, 0, 0, 2, 0),
    (0.0854559, 2, 0, 2, 0),
    (-0.0504475, 3, 0, 2, 0),
    (0.010465, 1, 6, 2, 0),
    (-0.00648272, 2, 6, 2, 0),
    (-0.00841728, 0, 3, 0, 1),
    (0.0168424, 1, 3, 0, 1),
    (-0.00102296, 3, 3, 0, 1),
    (-0.0317791, 0, 3, 1, 1),
    (0.018604, 1, 0, 2, 1),
    (-0.00410798, 0, 2, 2, 1),
    (-0.000606848, 0, 0, 0, 2),
    (-0.0049819, 1, 0, 0, 2),
    (0.0025983, 2, 0, 0, 2),
    (-0.000560528, 3, 0, 0, 2),
    (-0.00163652, 1, 2, 0, 2),
    (-0.000328787, 1, 6, 0, 2),
    (0.000116502, 2, 6, 0, 2),
    (0.000690904, 0, 0, 1, 2),
    (0.00421749, 0, 3, 1, 2),
    (0.0000565229, 3, 6, 1, 2),
    (-0.00146564, 0, 3, 2, 2),
], dtype=np.float64)

#: KQ rows (C, s, t, u, v), Re = 2e6.
KQ_TERMS = np.array([
    (0.00379368, 0, 0, 0, 0),
    (0.00886523, 2, 0, 0, 0),
    (-0.032241, 1, 1, 0, 0),
    (0.00344778, 0, 2, 0, 0),
    (-0.0408811, 0, 1, 1, 0),
    (-0.108009, 1, 1, 1, 0),
    (-0.0885381, 2, 1, 1, 0),
    (0.188561, 0, 2, 1, 0),
    (-0.00370871, 1, 0, 0, 1),
    (0.00513696, 0, 1, 0, 1),
    (0.0209449, 1, 1, 0, 1),
    (0.00474319, 2, 1, 0, 1),
    (-0.00723408, 2, 0, 1, 1),
    (0.00438388, 1, 1, 1, 1),
    (-0.0269403, 0, 2, 1, 1),
    (0.0558082, 3, 0, 1, 0),
    (0.0161886, 0, 3, 1, 0),
    (0.00318086, 1, 3, 1, 0),
    (0.015896, 0, 0, 2, 0),
    (0.0471729, 1, 0, 2, 0),
    (0.0196283, 3, 0, 2, 0),
    (-0.0502782, 0, 1, 2, 0),
    (-0.030055, 3, 1, 2, 0),
    (0.0417122, 2, 2, 2, 0),
    (-0.0397722, 0, 3, 2, 0),
    (-0.00350024, 0, 6, 2, 0),
    (-0.0106854, 3, 0, 0, 1),
    (0.00110903, 3, 3, 0, 1),
    (-0.000313912, 0, 6, 0, 1),
    (0.0035985, 3, 0, 1, 1),
    (-0.00142121, 0, 6, 1, 1),
    (-0.00383637, 1, 0, 2, 1),
    (0.0126803, 0, 2, 2, 1),
    (-0.00318278, 2, 3, 2, 1),
    (0.00334268, 0, 6, 2, 1),
    (-0.00183491, 1, 1, 0, 2),
    (0.000112451, 3, 2, 0, 2),
    (-0.0000297228, 3, 6, 0, 2),
    (0.000269551, 1, 0, 1, 2),
    (0.00083265, 2, 0, 1, 2),
    (0.00155334, 0, 2, 1, 2),
    (0.000302683, 0, 6, 1, 2),
    (-0.0001843, 0, 0, 2, 2),
    (-0.000425399, 0, 3, 2, 2),
    (0.0000869243, 3, 3, 2, 2),
    (-0.0004659, 0, 6, 2, 2),
    (0.0000554194, 1, 6, 2, 2),
], dtype=np.float64)

#: Reynolds correction of KT, rows (C, s, t, u, v, w).
DKT_TERMS = np.array([
    (0.000353485, 0, 0, 0, 0, 0),
    (-0.00333758, 2, 0, 1, 0, 0),
    (-0.00478125, 1, 1, 1, 0, 0),
    (0.000257792, 2, 0, 1, 0, 2),
    (0.0000643192, 2, 6, 0, 0, 1),
    (-0.0000110636, 2, 6, 0, 0, 2),
    (-0.0000276305, 2, 0, 1, 1, 2),
    (0.0000954, 1, 1, 1, 1, 1),
    (0.0000032049, 1, 3, 1, 2, 1),
], dtype=np.float64)

#: Reynolds correction of KQ, rows (C, s, t, u, v, w).
DKQ_TERMS = np.array([
    (-0.000591412, 0, 0, 0, 0, 0),
    (0.00696898, 0, 1, 0, 0, 0),
    (-0.0000666654, 0, 6, 0, 1, 0),
    (0.0160818, 0, 0, 2, 0, 0),
    (-0.000938091, 0, 1, 0, 0, 1),
    (-0.00059593, 0, 2, 0, 0, 1),
    (0.0000782099, 0, 2, 0, 0, 2),
    (0.0000052199, 2, 0, 1, 1, 1),
    (-0.00000088528, 1, 1, 1, 1, 2),
    (0.0000230171, 0, 6, 0, 1, 1),
    (-0.00000184341, 0, 6, 0, 1, 2),
    (-0.00400252, 0, 0, 2, 0, 1),
    (0.000220915, 0, 0, 2, 0, 2),
], dtype=np.float64)

SERIES_RANGE = {
    "blades": (2, 7),
    "area_ratio": (0.30, 1.05),
    "pitch_ratio": (0.50, 1.40),
    "reynolds": (2.0e6, 2.0e9),
}
"""Envelope of the series the polynomials were fitted to (Bernitsas et al. 1981): Z = 2..7 blades,
0.30 <= AE/A0 <= 1.05, 0.5 <= P/D <= 1.4; the Reynolds correction for 2e6 <= Re <= 2e9. Inside the
envelope the area ratio is further limited per blade number (``SERIES_AREA_RATIO_BY_BLADES``)."""

SERIES_AREA_RATIO_BY_BLADES = {
    2: (0.30, 0.38),
    3: (0.35, 0.80),
    4: (0.40, 1.00),
    5: (0.45, 1.05),
    6: (0.50, 0.80),
    7: (0.55, 0.85),
}
"""Tested area-ratio span AE/A0 [-] of each blade number Z of the B-series (smallest and largest
model of that blade number). Z = 3..7: the end points of Carlton's Table 6.4 (after van Lammeren
et al. 1969): B3-35..B3-80, B4-40..B4-100, B5-45..B5-105, B6-50..B6-80, B7-55..B7-85. Z = 2:
Carlton's table lists only the B2-30; the upper end 0.38 (B2-38, Kuiper 1992) is taken from the
review of this module and was not checked against a primary source here. Outside these spans the
polynomials extrapolate: e.g. the (untested) B7-30 and B6-30 at P/D >= 1.3 give a KT that rises
with J near J = 0. Even inside them the Reynolds correction can break the curves at the top of
its range (the B2-30 at Re = 2e9 and P/D ~ 1 gives eta0 > 1 with KQ -> 0), hence the sanity check
of the built curves in :func:`physics.propeller.openwater.check_open_water_curves`."""
