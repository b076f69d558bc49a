"""Thrust and torque of the propellers in waves: kernel vs a slow reference, the depth geometry,
independent port and starboard screws, the reference plant's design point and the figures."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from physics.config import load
from physics.config.propulsion import PropulsionConfig
from physics.propeller import propeller_kernels as pk
from physics.propeller.openwater import wageningen_kt_kq
from physics.propeller.params import (
    build_propeller_params,
    correction_reynolds,
    design_reynolds,
)
from shipsim.cli import main


@pytest.fixture(scope="module")
def cfg():
    return load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")


@pytest.fixture(scope="module")
def params(cfg):
    return build_propeller_params(cfg.propeller, cfg.shaft_line)


def test_forces_match_slow_reference(cfg, params):
    p = cfg.propeller
    re = design_reynolds(p, cfg.shaft_line)
    rng = np.random.default_rng(5)
    out = np.zeros(pk.N_OUTPUTS)
    for _ in range(300):
        u = rng.uniform(-4.0, 14.0)
        n = rng.uniform(0.1, 2.8)
        eta = rng.uniform(-3.0, 3.0)
        z = rng.uniform(-7.0, -1.0)
        pk.propeller_forces(params, u, n, eta, z, out)
        va = (1 - p.wake_fraction) * u
        j = va / (n * p.diameter)
        kt, kq = (float(v) for v in wageningen_kt_kq(j, p.pitch_ratio, p.area_ratio, p.blades,
                                                      re))
        bt = out[pk.O_BETA_T]
        t_ref = p.water_density * n * n * p.diameter ** 4 * bt * kt
        q_ref = p.water_density * n * n * p.diameter ** 5 * bt ** 0.85 * kq
        assert out[pk.O_J] == pytest.approx(j, rel=1e-12)
        assert out[pk.O_THRUST] == pytest.approx(t_ref, rel=1e-10, abs=1e-6)
        assert out[pk.O_TORQUE] == pytest.approx(q_ref, rel=1e-10, abs=1e-6)
        assert out[pk.O_HULL_THRUST] == pytest.approx((1 - p.thrust_deduction) * t_ref,
                                                      rel=1e-10, abs=1e-6)
        assert out[pk.O_POWER] == pytest.approx(2 * math.pi * n * q_ref, rel=1e-10, abs=1e-5)
        assert out[pk.O_H_OVER_R] == pytest.approx((eta - z) / p.radius, rel=1e-12)
        assert out[pk.O_KT_EFF] == pytest.approx(bt * kt, rel=1e-10, abs=1e-14)


def test_never_nan_in_any_quadrant(params):
    out = np.zeros(pk.N_OUTPUTS)
    for u in (-12.0, -1.0, 0.0, 1.0, 13.0):
        for n in (-2.5, -1e-9, 0.0, 1e-9, 2.5):
            for h in (-4.0, 0.0, 4.0):
                pk.propeller_forces(params, u, n, 0.0, -h, out)
                assert np.all(np.isfinite(out)), (u, n, h, out)


def rotation(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def test_position_helper_matches_rotation_matrices():
    rng = np.random.default_rng(2)
    out = np.zeros(3)
    for _ in range(100):
        pose = np.concatenate([rng.uniform(-50, 50, 3), rng.uniform(-0.6, 0.6, 3)])
        r = rng.uniform(-90, 90, 3)
        pk.propeller_position(pose, r[0], r[1], r[2], out)
        np.testing.assert_allclose(out, pose[:3] + rotation(*pose[3:]) @ r, rtol=0, atol=1e-11)


def test_port_and_starboard_are_independent_in_roll(cfg):
    """Roll to starboard (positive roll, z-y-x, y to port) lifts the port screw."""
    pp = build_propeller_params(cfg.propeller, cfg.shaft_line, "port")
    ps = build_propeller_params(cfg.propeller, cfg.shaft_line, "starboard")
    assert pp[pk.P_Y] == -ps[pk.P_Y] > 0
    # the CG of configs/ships/ropax.yaml is 6.48 m above the waterline at the design draft
    pose = np.array([0.0, 0.0, 6.48, math.radians(25.0), 0.0, 0.0])
    pos_p, pos_s = np.zeros(3), np.zeros(3)
    pk.propeller_position(pose, pp[pk.P_X], pp[pk.P_Y], pp[pk.P_Z], pos_p)
    pk.propeller_position(pose, ps[pk.P_X], ps[pk.P_Y], ps[pk.P_Z], pos_s)
    assert pos_p[2] > pos_s[2]
    op, os_ = np.zeros(pk.N_OUTPUTS), np.zeros(pk.N_OUTPUTS)
    u, n = 12.0, 2.4
    pk.propeller_forces(pp, u, n, 0.0, pos_p[2], op)
    pk.propeller_forces(ps, u, n, 0.0, pos_s[2], os_)
    assert op[pk.O_H_OVER_R] < os_[pk.O_H_OVER_R]
    assert op[pk.O_THRUST] < os_[pk.O_THRUST]
    assert os_[pk.O_BETA_T] == 1.0 and op[pk.O_BETA_T] < 1.0
    # upright, in calm water, both hubs are 4.0 m below the surface: h/R = 4.0 / 2.65
    pk.propeller_position(np.array([0, 0, 6.48, 0, 0, 0]), pp[pk.P_X], pp[pk.P_Y], pp[pk.P_Z],
                          pos_p)
    assert -pos_p[2] / cfg.propeller.radius == pytest.approx(4.0 / 2.65)


def test_design_point_absorbs_mcr(cfg, params):
    """At 24 kn and MCR shaft speed each screw absorbs the engine's MCR less the line losses."""
    sl = cfg.shaft_line
    n = sl.propeller_rated_rpm / 60.0
    out = np.zeros(pk.N_OUTPUTS)
    pk.propeller_forces(params, cfg.propeller.design_speed, n, 0.0, -4.0, out)
    delivered = sl.engine_rated_power * sl.gear_efficiency
    assert out[pk.O_POWER] == pytest.approx(delivered, rel=0.02)
    # resistance balanced by both screws: 1.2-1.35 MN (2 x 12 MW x 0.65 / 12.35 m/s = 1.26 MN)
    assert 1.2e6 < 2 * out[pk.O_HULL_THRUST] < 1.35e6
    assert 130 < sl.propeller_rated_rpm < 150
    assert cfg.machine.rated_power <= 0.15 * sl.engine_rated_power


def test_small_screw_with_reynolds_correction_is_refused_by_name(cfg):
    """D = 0.4 m at 514 rpm: Re_0.75R = 1.65e6 is below the correction's range; the error names
    the config field, the computed Re, the range and the fix (not a bare 'reynolds' error)."""
    small = dataclasses.replace(cfg.propeller, diameter=0.4, inertia=1.0)
    direct = dataclasses.replace(cfg.shaft_line, gear_ratio=1.0)  # the screw at 514 rpm
    assert design_reynolds(small, direct) == pytest.approx(1.65e6, rel=0.01)
    with pytest.raises(ValueError, match=r"propeller\.reynolds_correction = true.*"
                                         r"Re_0\.75R = 1\.65\d*e\+06.*"
                                         r"2e\+06 <= Re <= 2e\+09.*"
                                         r"set propeller\.reynolds_correction: false"):
        build_propeller_params(small, direct)
    # the documented fix: the uncorrected polynomials
    off = dataclasses.replace(small, reynolds_correction=False)
    assert correction_reynolds(off, direct) is None
    p = build_propeller_params(off, direct)
    assert np.all(np.isfinite(p))
    # the reference plant: the Re it is built at is the design Re, unchanged
    assert correction_reynolds(cfg.propeller, cfg.shaft_line) == design_reynolds(
        cfg.propeller, cfg.shaft_line)


def test_cli_writes_both_figures(tmp_path, capsys):
    assert main(["propeller", "--out", str(tmp_path)]) == 0
    for name in ("open_water.png", "loss_factor.png"):
        f = tmp_path / name
        assert f.is_file() and f.stat().st_size > 10_000
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "open_water.png" in capsys.readouterr().out
