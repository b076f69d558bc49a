"""Open-water characteristics: the collapsed cubics against a plain loop over the table, pinned
reference values, the Reynolds correction (and its offset at Re = 2e6), the four-quadrant
extension, the tested series' ranges, the sanity check of the built curves and the refusal of bad
propellers and inputs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from physics.config import ConfigError, from_mapping
from physics.config.propulsion import PropellerConfig
from physics.propeller import openwater_kernels as ok
from physics.propeller.openwater import (
    OpenWaterCurveError,
    blade_chord_075,
    check_open_water_curves,
    check_series_range,
    extended_blocks,
    open_water_cubics,
    open_water_efficiency,
    reynolds_number,
    wageningen_kt_kq,
)
from physics.propeller.wageningen_data import (
    DKQ_TERMS,
    DKT_TERMS,
    KQ_TERMS,
    KT_TERMS,
    SERIES_AREA_RATIO_BY_BLADES,
)


def table_value(rows, j, pd, ae, z, re=None):
    """Plain-Python sum over the published rows (C, s, t, u, v[, w]) at one J."""
    total = 0.0
    for row in rows.tolist():
        c, s, t, u, v = row[:5]
        term = c * j ** int(s) * pd ** int(t) * ae ** int(u) * z ** int(v)
        if len(row) > 5:
            term *= (math.log10(re) - 0.301) ** int(row[5])
        total += term
    return total


def test_table_sizes_and_first_rows():
    # the published table (Oosterveld & van Oossanen 1975): 39 KT and 47 KQ terms
    assert KT_TERMS.shape == (39, 5) and KQ_TERMS.shape == (47, 5)
    assert DKT_TERMS.shape == (9, 6) and DKQ_TERMS.shape == (13, 6)
    assert KT_TERMS[0].tolist() == [0.00880496, 0, 0, 0, 0]
    assert KQ_TERMS[0].tolist() == [0.00379368, 0, 0, 0, 0]
    assert KT_TERMS[-1].tolist() == [-0.00146564, 0, 3, 2, 2]
    assert KQ_TERMS[-1].tolist() == [0.0000554194, 1, 6, 2, 2]


@pytest.mark.parametrize("pd", [0.8, 1.0, 1.2])
def test_b4_70_collapse_equals_plain_table_sum(pd):
    """The collapse into cubics vs a plain sum over the *same* rows: this checks the collapse and
    the evaluation, not the transcription of the table (see the pinned values below)."""
    et, _ = extended_blocks(pd, 0.70, 4)
    j = np.linspace(0.0, et[ok.E_J0], 101)
    kt, kq = wageningen_kt_kq(j, pd, 0.70, 4)
    ref_kt = np.array([table_value(KT_TERMS, x, pd, 0.70, 4) for x in j])
    ref_kq = np.array([table_value(KQ_TERMS, x, pd, 0.70, 4) for x in j])
    # collapse into a cubic only reorders the sums: agreement to round-off (1e-9 required)
    assert np.max(np.abs(kt - ref_kt)) < 1e-9
    assert np.max(np.abs(kq - ref_kq)) < 1e-9
    # J0 is a zero of the table's KT
    assert abs(table_value(KT_TERMS, et[ok.E_J0], pd, 0.70, 4)) < 1e-12


def test_b4_70_pinned_reference_values():
    """Pinned values of the B4-70 at P/D = 1.0, J = 0, Re = 2e6 table (no correction).

    Source, stated honestly: KT(0) = 0.45474, 10 KQ(0) = 0.67538 and J0 = 1.0618 are the
    Oosterveld & van Oossanen (1975) polynomials evaluated outside this module (as quoted by the
    code review of this module), i.e. the same published fit, not independent measurements: they
    guard against a change of the coefficient table or of its collapse, to 5 digits. They agree
    with the B4-70 open-water chart of Bernitsas et al. (1981, the same polynomials plotted) to
    chart-reading accuracy; no independent tabulated test data were available to pin here.
    """
    kt, kq = wageningen_kt_kq(np.array([0.0]), 1.0, 0.70, 4)
    assert float(kt[0]) == pytest.approx(0.45474, abs=5e-6)
    assert 10.0 * float(kq[0]) == pytest.approx(0.67538, abs=5e-6)
    et, _ = extended_blocks(1.0, 0.70, 4)
    assert et[ok.E_J0] == pytest.approx(1.0618, abs=5e-5)


def test_reynolds_correction_rows_match_carlton():
    """The dKT rows against an independent printed transcription of Oosterveld & van Oossanen's
    Table 6: Carlton, *Marine Propellers and Propulsion*, eq. (6.18), term by term
    (C, J exponent, P/D exponent, AE/A0 exponent, Z exponent, (log Re - 0.301) exponent)."""
    carlton = [
        (0.000353485, 0, 0, 0, 0, 0),
        (-0.00333758, 2, 0, 1, 0, 0),
        (-0.00478125, 1, 1, 1, 0, 0),
        (0.000257792, 2, 0, 1, 0, 2),
        (0.0000643192, 2, 6, 0, 0, 1),
        (-0.0000110636, 2, 6, 0, 0, 2),
        (-0.0000276305, 2, 0, 1, 1, 2),
        (0.0000954, 1, 1, 1, 1, 1),
        (0.0000032049, 1, 3, 1, 2, 1),
    ]
    assert sorted(map(tuple, DKT_TERMS.tolist())) == sorted(carlton)


def test_reynolds_none_and_2e6_differ_by_the_correction_offset():
    """None is the uncorrected table; Re = 2e6 applies the correction, which is not exactly zero
    at its base Re: dKT(J = 0) = +0.000353485 for every propeller (the only J^0 dKT row)."""
    for pd, ae, z in ((1.0, 0.70, 4), (0.6, 0.40, 3), (1.4, 1.05, 5)):
        ct0, cq0 = open_water_cubics(pd, ae, z)
        ct1, cq1 = open_water_cubics(pd, ae, z, 2e6)
        assert ct1[0] - ct0[0] == pytest.approx(0.000353485, rel=1e-9)
        j = np.linspace(0.0, 1.0, 11)
        kt0, kq0 = wageningen_kt_kq(j, pd, ae, z)
        kt1, kq1 = wageningen_kt_kq(j, pd, ae, z, reynolds=2e6)
        assert 1e-4 < np.max(np.abs(kt1 - kt0)) < 2e-3
        assert np.max(np.abs(kq1 - kq0)) < 3e-4
    _, cq0 = open_water_cubics(1.0, 0.70, 4)
    _, cq1 = open_water_cubics(1.0, 0.70, 4, 2e6)
    assert cq1[0] - cq0[0] == pytest.approx(1.887e-5, rel=1e-3)


@pytest.mark.parametrize("pd,re", [(0.8, 1e7), (1.0, 5e7), (1.2, 3e8)])
def test_reynolds_correction_equals_table_sum(pd, re):
    et, _ = extended_blocks(pd, 0.70, 4, re)
    j = np.linspace(0.0, et[ok.E_J0], 41)
    kt, kq = wageningen_kt_kq(j, pd, 0.70, 4, reynolds=re)
    ref_kt = np.array([table_value(KT_TERMS, x, pd, 0.7, 4) + table_value(DKT_TERMS, x, pd, 0.7,
                                                                            4, re) for x in j])
    ref_kq = np.array([table_value(KQ_TERMS, x, pd, 0.7, 4) + table_value(DKQ_TERMS, x, pd, 0.7,
                                                                            4, re) for x in j])
    assert np.max(np.abs(kt - ref_kt)) < 1e-9
    assert np.max(np.abs(kq - ref_kq)) < 1e-9
    # the correction is small: a few thousandths at full-scale Re (Oosterveld's Fig. 7 order)
    kt0, kq0 = wageningen_kt_kq(j, pd, 0.70, 4)
    assert 1e-5 < np.max(np.abs(kt - kt0)) < 0.01
    assert 1e-5 < np.max(np.abs(kq - kq0)) < 0.003


@pytest.mark.parametrize("pd,j_lo,j_hi,eta_lo,eta_hi", [
    # B4-70 open-water charts (Bernitsas et al. 1981): the efficiency peak lies a little below
    # J0 (at J/J0 ~ 0.75-0.85) and rises with P/D, from ~0.63 (P/D 0.8) to ~0.72 (P/D 1.2)
    (0.8, 0.60, 0.70, 0.61, 0.67),
    (1.0, 0.80, 0.90, 0.66, 0.72),
    (1.2, 0.98, 1.08, 0.70, 0.76),
])
def test_open_water_efficiency_peaks_where_expected(pd, j_lo, j_hi, eta_lo, eta_hi):
    et, _ = extended_blocks(pd, 0.70, 4)
    j = np.linspace(0.0, et[ok.E_J0], 2001)
    kt, kq = wageningen_kt_kq(j, pd, 0.70, 4)
    eta = open_water_efficiency(j, kt, kq)
    k = int(np.argmax(eta))
    assert j_lo < j[k] < j_hi
    assert eta_lo < eta[k] < eta_hi
    assert 0 < k < j.size - 1  # an interior maximum


def test_extension_is_c1_and_never_nan():
    et, eq = extended_blocks(1.0, 0.70, 4)
    j0 = et[ok.E_J0]
    eps = 1e-7
    for x in (0.0, j0):
        lo, hi = wageningen_kt_kq(np.array([x - eps, x, x + eps]), 1.0, 0.7, 4)
        for k in (lo, hi):
            assert abs(k[0] - k[1]) < 1e-6 and abs(k[2] - k[1]) < 1e-6
            # slopes either side agree (C1): second difference ~ 0
            assert abs((k[2] - k[1]) - (k[1] - k[0])) < 1e-9
    j = np.linspace(-50.0, 50.0, 10001)
    kt, kq = wageningen_kt_kq(j, 1.0, 0.7, 4)
    assert np.all(np.isfinite(kt)) and np.all(np.isfinite(kq))
    # braking beyond J0: thrust negative; astern inflow (J < 0): thrust above bollard value
    assert np.all(kt[j > j0 + 1e-9] < 0.0)
    assert np.all(kt[j < 0.0] > et[ok.E_K_0])


def test_n2k_kernel_matches_definition_in_all_quadrants():
    et, eq = extended_blocks(1.1, 0.70, 4)
    d = 5.3
    rng = np.random.default_rng(3)
    for _ in range(500):
        n = rng.uniform(-3.0, 3.0)
        va = rng.uniform(-15.0, 15.0)
        for e in (et, eq):
            got = ok.n2_k(e, n, va, d)
            if n > 0:
                want = n * n * wageningen_kt_kq(va / (n * d), 1.1, 0.7, 4)[0 if e is et else 1]
            else:  # point symmetry
                want = -(n * n) * wageningen_kt_kq(-va / (-n * d), 1.1, 0.7, 4)[
                    0 if e is et else 1]
            assert got == pytest.approx(float(want), rel=1e-10, abs=1e-12)
    # finite and continuous through n = 0
    for va in (-5.0, 0.0, 5.0):
        vals = [ok.n2_k(et, n, va, d) for n in (-1e-6, 0.0, 1e-6)]
        assert all(math.isfinite(v) for v in vals)
        assert max(abs(v) for v in vals) < 1e-4


def test_reynolds_number_of_the_design_point():
    re = reynolds_number(10.86, 146.9 / 60, 5.3, 0.70, 4)
    # c_0.75R = 2.073 * 0.7 * 5.3 / 4 = 1.923 m, V_0.75R = sqrt(10.86^2 + (0.75 pi n D)^2)
    v = math.hypot(10.86, 0.75 * math.pi * 146.9 / 60 * 5.3)
    assert re == pytest.approx(2.073 * 0.7 * 5.3 / 4 * v / 1.19e-6, rel=1e-12)
    assert 3e7 < re < 8e7


@pytest.mark.parametrize("kwargs,match", [
    ({"pitch_ratio": 1.6}, "pitch_ratio.*1.6.*0.5 <= .* <= 1.4"),
    ({"pitch_ratio": 0.3}, "pitch_ratio.*0.3"),
    ({"area_ratio": 0.2}, "area_ratio.*0.2.*0.3 <= .* <= 1.05"),
    ({"area_ratio": 1.2}, "area_ratio.*1.2"),
    ({"blades": 8}, "blades.*8.*2 <= .* <= 7"),
    ({"blades": 4.5}, "blades.*4.5"),
    ({"reynolds": 1e5}, "reynolds.*100000.*2e\\+06"),
    ({"reynolds": float("nan")}, "reynolds"),
    ({"reynolds": -3e7}, "reynolds.*-30000000.0.*2e\\+06 <= .* <= 2e\\+09"),
    # the tested blade-number x area-ratio matrix, not the rectangle
    ({"blades": 7, "area_ratio": 0.30}, "area_ratio.*0.3.*B7.*0.55 <= .* <= 0.85"),
    ({"blades": 2, "area_ratio": 1.05}, "area_ratio.*1.05.*B2.*0.3 <= .* <= 0.38"),
    ({"blades": 3, "area_ratio": 0.85}, "area_ratio.*0.85.*B3.*0.35 <= .* <= 0.8"),
    ({"blades": 6, "area_ratio": 0.45}, "area_ratio.*0.45.*B6.*0.5 <= .* <= 0.8"),
    # inputs that are not numbers: clear messages, not raw conversion errors
    ({"blades": float("nan")}, "blades.*nan.*finite number.*2 <= blades"),
    ({"blades": True}, "blades.*True.*finite number"),
    ({"pitch_ratio": None}, "pitch_ratio.*None.*finite number.*0.5 <= pitch_ratio"),
    ({"pitch_ratio": float("inf")}, "pitch_ratio.*inf.*finite number"),
    ({"area_ratio": "0.7"}, "area_ratio.*'0.7'.*finite number"),
    ({"reynolds": "5e7"}, "reynolds.*'5e7'.*finite number"),
])
def test_bad_propeller_is_refused(kwargs, match):
    args = {"pitch_ratio": 1.0, "area_ratio": 0.7, "blades": 4, "reynolds": None} | kwargs
    with pytest.raises(ValueError, match=match):
        wageningen_kt_kq(0.5, **args)
    with pytest.raises(ValueError, match=match):
        check_series_range(**args)


@pytest.mark.parametrize("z", sorted(SERIES_AREA_RATIO_BY_BLADES))
def test_tested_series_is_accepted_and_physical(z):
    """Every tested blade number over its area-ratio span and the whole P/D range passes the range
    check and the sanity check of the curves, uncorrected and at a full-scale Re."""
    lo, hi = SERIES_AREA_RATIO_BY_BLADES[z]
    for ae in np.linspace(lo, hi, 4):
        for pd in np.linspace(0.5, 1.4, 7):
            for re in (None, 5e7):
                et, eq = extended_blocks(pd, ae, z, re)
                j = np.linspace(0.0, et[ok.E_J0], 201)
                kt, kq = wageningen_kt_kq(j, pd, ae, z, re)
                assert np.all(kq > 0) and np.all(np.diff(kt) < 0)
                assert np.max(open_water_efficiency(j, kt, kq)) < 1.0


def test_sanity_check_of_the_curves():
    ct, cq = open_water_cubics(1.0, 0.70, 4)
    check_open_water_curves(ct, cq, 1.0618)  # the B4-70: physical
    with pytest.raises(OpenWaterCurveError, match="KQ = .* at J = .*allowed: KQ > 0"):
        check_open_water_curves(ct, cq - np.array([0.05, 0.0, 0.0, 0.0]), 1.0618)
    with pytest.raises(OpenWaterCurveError, match="dKT/dJ = .*allowed: dKT/dJ < 0"):
        check_open_water_curves(np.array([0.3, 0.2, -0.5, 0.0]), cq, 1.0)
    with pytest.raises(OpenWaterCurveError, match="max eta0 = .*allowed: eta0 < 1"):
        check_open_water_curves(ct, 0.3 * cq, 1.0618)
    assert issubclass(OpenWaterCurveError, ValueError)
    # a tested screw whose corrected curves break at the top of the correction's range
    with pytest.raises(OpenWaterCurveError, match="B2-30 at P/D = 1, Re = 2e\\+09: max eta0"):
        wageningen_kt_kq(0.5, 1.0, 0.30, 2, reynolds=2e9)


@pytest.mark.parametrize("kwargs,match", [
    ({"kinematic_viscosity": -1.19e-6}, "kinematic_viscosity.*-1.19e-06.*m\\^2/s.*> 0"),
    ({"kinematic_viscosity": 0.0}, "kinematic_viscosity"),
    ({"diameter": -5.3}, "diameter.*-5.3.*\\[m\\].*> 0"),
    ({"area_ratio": 0.0}, "area_ratio.*0.0.*> 0"),
    ({"blades": 0}, "blades.*0.*>= 1"),
    ({"blades": 3.5}, "blades.*3.5"),
    ({"advance_speed": float("nan")}, "advance_speed.*nan.*finite"),
    ({"rev_per_s": None}, "rev_per_s.*None.*finite"),
])
def test_bad_reynolds_number_inputs_are_refused(kwargs, match):
    args = {"advance_speed": 10.86, "rev_per_s": 2.45, "diameter": 5.3, "area_ratio": 0.7,
            "blades": 4, "kinematic_viscosity": 1.19e-6} | kwargs
    with pytest.raises(ValueError, match=match):
        reynolds_number(**args)
    # astern and negative shaft speed still give a positive Re
    assert reynolds_number(-3.0, -1.0, 5.3, 0.7, 4) > 0


def test_blade_chord_is_validated():
    assert blade_chord_075(5.3, 0.7, 4) == pytest.approx(2.073 * 0.7 * 5.3 / 4, rel=1e-15)
    with pytest.raises(ValueError, match="diameter.*-1.0.*\\[m\\].*> 0"):
        blade_chord_075(-1.0, 0.7, 4)
    with pytest.raises(ValueError, match="area_ratio.*nan.*finite"):
        blade_chord_075(5.3, float("nan"), 4)
    with pytest.raises(ValueError, match="blades.*4.2"):
        blade_chord_075(5.3, 0.7, 4.2)
    with pytest.raises(ValueError, match="blades.*None.*finite"):
        blade_chord_075(5.3, 0.7, None)


def test_non_finite_advance_ratio_is_refused():
    with pytest.raises(ValueError, match="finite"):
        wageningen_kt_kq([0.1, float("nan")], 1.0, 0.7, 4)


def _prop_mapping(**over):
    m = {"diameter": 5.3, "blades": 4, "area_ratio": 0.7, "pitch_ratio": 1.1,
         "wake_fraction": 0.12, "thrust_deduction": 0.18, "position": [-84.5, 5.4, -10.0],
         "design_speed_kn": 24.0, "inertia": 33000.0}
    m.update(over)
    return m


@pytest.mark.parametrize("key,value,match", [
    ("diameter", -5.3, "diameter.*-5.3.*\\[m\\].*0 < value"),
    ("diameter", 0.0, "diameter"),
    ("pitch_ratio", 1.6, "pitch_ratio.*1.6.*0.5 <= value <= 1.4"),
    ("area_ratio", 0.2, "area_ratio.*0.2.*0.3 <= value <= 1.05"),
    ("blades", 9, "blades.*9"),
    ("position", [1.0, 2.0], "position.*3 values"),
    ("area_ratio", 1.05, "area_ratio.*1.05.*B4-series.*0.4 <= area_ratio <= 1"),
    ("blades", 2, "area_ratio.*0.7.*B2-series.*0.3 <= area_ratio <= 0.38"),
])
def test_bad_propeller_config_is_refused(key, value, match):
    with pytest.raises(ConfigError, match=match):
        from_mapping(PropellerConfig, _prop_mapping(**{key: value}))
