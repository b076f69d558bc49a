"""Loss factors of a propeller near the free surface: properties and the kernel against a slow
reference of the documented formulas."""

from __future__ import annotations

import math

import numpy as np
import pytest

from physics.config import load
from physics.config.propulsion import PropulsionConfig
from physics.constants import G
from physics.propeller import propeller_kernels as pk
from physics.propeller.openwater import wageningen_kt_kq
from physics.propeller.params import build_propeller_params, design_reynolds
from physics.propeller.ventilation import (
    fully_ventilated_ratio,
    thrust_loss_factor,
    torque_loss_factor,
)


@pytest.fixture(scope="module")
def cfg():
    return load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")


@pytest.fixture(scope="module")
def params(cfg):
    return build_propeller_params(cfg.propeller, cfg.shaft_line)


def beta_reference(x, beta_v, onset, width):
    """The documented formulas, written out independently."""
    if x <= -1:
        area = 0.0
    elif x >= 1:
        area = 1.0
    else:  # submerged share of a circle of radius 1 cut at height x above its centre
        seg = math.acos(x) - x * math.sqrt(1 - x * x)  # area above the cut, over R^2
        area = (math.pi - seg) / math.pi
    s = min(max((onset - x) / width, 0.0), 1.0)
    w = 3 * s * s - 2 * s ** 3
    return area * (1 - w * (1 - beta_v))


# a grid of operating points: ship speed u [m/s], shaft speed n [rev/s]
LOADINGS = [(12.35, 2.45), (8.0, 2.45), (3.0, 2.45), (0.0, 2.45), (12.35, 1.5), (6.0, 0.8),
            (-2.0, 2.0), (12.0, 0.0), (0.0, 0.0), (5.0, -1.5)]


def _betas(params, u, n, x):
    out = np.zeros(pk.N_OUTPUTS)
    r = 0.5 * params[pk.P_DIAMETER]
    bt = np.empty(x.shape)
    bq = np.empty(x.shape)
    for i, xi in enumerate(x):
        pk.propeller_forces(params, u, n, 0.3, 0.3 - xi * r, out)  # h = eta - z_prop = xi R
        bt[i], bq[i] = out[pk.O_BETA_T], out[pk.O_BETA_Q]
        assert out[pk.O_H_OVER_R] == pytest.approx(xi, abs=1e-12)
    return bt, bq


@pytest.mark.parametrize("u,n", LOADINGS)
def test_beta_is_one_when_deeply_submerged(params, u, n):
    x = np.linspace(max(1.0, params[pk.P_VENT_ONSET]), 10.0, 50)
    bt, bq = _betas(params, u, n, x)
    assert np.all(bt == 1.0) and np.all(bq == 1.0)


@pytest.mark.parametrize("u,n", LOADINGS)
def test_beta_decreases_monotonically_as_submergence_falls(params, u, n):
    x = np.linspace(3.0, -2.0, 2001)
    bt, bq = _betas(params, u, n, x)
    assert np.all(np.diff(bt) <= 1e-15)
    assert np.all(np.diff(bq) <= 1e-15)
    assert bt[0] == 1.0 and bt[-1] == 0.0
    # with the hub at the surface at most the submerged half of the disc works; a loaded screw
    # (J well below J0) also ventilates: less than a third of its thrust is left
    b0 = bt[np.argmin(np.abs(x))]
    assert b0 <= 0.5 + 1e-12
    j0 = params[pk.P_KT + 4]
    if n > 0 and (1 - params[pk.P_WAKE]) * u < 0.9 * j0 * n * params[pk.P_DIAMETER]:
        assert b0 < 0.35
    # smooth enough for the integrator: Lipschitz, slope d(beta)/d(h/R) below 15 everywhere
    assert np.max(np.abs(np.diff(bt))) / 0.0025 < 15.0


@pytest.mark.parametrize("u,n", LOADINGS)
def test_beta_is_zero_when_fully_emerged(params, u, n):
    x = np.linspace(-5.0, -1.0, 41)
    bt, bq = _betas(params, u, n, x)
    assert np.all(bt == 0.0) and np.all(bq == 0.0)
    out = np.zeros(pk.N_OUTPUTS)
    pk.propeller_forces(params, u, n, 0.0, 10.0, out)  # hub 10 m above the surface
    assert out[pk.O_THRUST] == 0.0 and out[pk.O_TORQUE] == 0.0


@pytest.mark.parametrize("u,n", LOADINGS)
def test_torque_factor_is_thrust_factor_to_the_085(params, u, n):
    x = np.linspace(-1.2, 2.0, 161)
    bt, bq = _betas(params, u, n, x)
    assert params[pk.P_TORQUE_EXPONENT] == 0.85
    np.testing.assert_allclose(bq, np.where(bt > 0, bt ** 0.85, 0.0), rtol=1e-14, atol=0)
    np.testing.assert_allclose(torque_loss_factor(bt), bq, rtol=1e-14, atol=0)


def test_kernel_matches_reference_formulas(cfg, params):
    re = design_reynolds(cfg.propeller, cfg.shaft_line)
    rng = np.random.default_rng(11)
    d = params[pk.P_DIAMETER]
    ae = params[pk.P_AREA_RATIO]
    out = np.zeros(pk.N_OUTPUTS)
    for _ in range(400):
        u = rng.uniform(-3, 14)
        n = rng.uniform(0.05, 2.6)
        x = rng.uniform(-1.5, 2.5)
        h = x * 0.5 * d
        pk.propeller_forces(params, u, n, 0.0, -h, out)
        va = (1 - params[pk.P_WAKE]) * u
        # beta_V from its formula with the open-water KT of the public function
        kt = float(wageningen_kt_kq(va / (n * d), 1.1, ae, 4, re)[0])
        hp = 0.5 * (h + math.sqrt(h * h + (0.25 * d) ** 2))
        a = 0.25 + 3 * ae * G * hp / ((va ** 2 + (0.7 * math.pi * n * d) ** 2) * abs(kt))
        bv = a / (1 + a ** 8) ** 0.125
        assert out[pk.O_BETA_V] == pytest.approx(bv, rel=1e-9)
        want = beta_reference(x, bv, params[pk.P_VENT_ONSET], params[pk.P_VENT_WIDTH])
        assert out[pk.O_BETA_T] == pytest.approx(want, rel=1e-12, abs=1e-14)


def test_public_wrappers_match_kernel_and_refuse_bad_input():
    x = np.linspace(-2, 3, 101)
    got = thrust_loss_factor(x, 0.4, 1.5, 1.0)
    want = [beta_reference(v, 0.4, 1.5, 1.0) for v in x]
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)
    bv = fully_ventilated_ratio([0.0, 2.0, 50.0], 10.0, 2.4, 5.3, 0.7, 0.16)
    a0 = 0.25 + 3 * 0.7 * G * (0.25 * 5.3 / 2) / ((10 ** 2 + (0.7 * math.pi * 2.4 * 5.3) ** 2)
                                                    * 0.16)
    assert bv[0] == pytest.approx(a0 / (1 + a0 ** 8) ** 0.125, rel=1e-12)
    assert bv[0] < bv[1] < bv[2] <= 1.0
    with pytest.raises(ValueError, match="width"):
        thrust_loss_factor(x, 0.4, 1.5, 0.0)
    with pytest.raises(ValueError, match="beta_v"):
        thrust_loss_factor(x, 1.5)
    with pytest.raises(ValueError, match="h_over_r"):
        thrust_loss_factor([0.5, math.nan], 0.4)
    with pytest.raises(ValueError, match="onset"):
        thrust_loss_factor(x, 0.4, math.nan)
    for beta_t in (2.0, -0.1, math.nan):
        with pytest.raises(ValueError, match="beta_t"):
            torque_loss_factor(beta_t)
    with pytest.raises(ValueError, match="exponent"):
        torque_loss_factor(0.5, -3.0)


@pytest.mark.parametrize("kwargs,match", [
    ({"diameter": -5.3}, "diameter.*-5.3.*\\[m\\].*0 < diameter"),
    ({"diameter": float("nan")}, "diameter.*nan"),
    ({"area_ratio": 0.0}, "area_ratio.*0.0.*0 < area_ratio"),
    ({"area_ratio": None}, "area_ratio.*None.*finite number"),
    ({"gravity": -9.81}, "gravity.*-9.81.*m/s\\^2"),
    ({"depth": [1.0, float("nan")]}, "depth.*\\[m\\].*finite"),
    ({"kt": [0.1, float("inf")]}, "kt.*finite"),
    ({"rev_per_s": "fast"}, "rev_per_s.*'fast'.*finite"),
])
def test_fully_ventilated_ratio_refuses_bad_input(kwargs, match):
    args = {"depth": [0.0, 2.0], "advance_speed": 10.0, "rev_per_s": 2.4, "diameter": 5.3,
            "area_ratio": 0.7, "kt": 0.16, "gravity": G} | kwargs
    with pytest.raises(ValueError, match=match):
        fully_ventilated_ratio(**args)


def test_heavier_loading_loses_more_when_ventilated(params):
    # at the same shaft speed, lower ship speed = heavier loading = lower beta_V
    out = np.zeros(pk.N_OUTPUTS)
    bvs = []
    for u in (12.0, 6.0, 0.0):
        pk.propeller_forces(params, u, 2.45, 0.0, -1.5, out)
        bvs.append(out[pk.O_BETA_V])
    assert bvs[0] > bvs[1] > bvs[2] >= 0.25
