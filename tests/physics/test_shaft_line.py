"""Shaft line: kernel vs a slow reference, the inertia sum, and the time constant of the
response to an engine-torque step against the linearised prediction."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import optimize

from physics.config import ConfigError, from_mapping, load, to_mapping
from physics.config.propulsion import PropulsionConfig, ShaftLineConfig
from physics.propeller import propeller_kernels as pk
from physics.propeller.openwater import wageningen_kt_kq
from physics.propeller.params import build_propeller_params, design_reynolds
from physics.shaft import build_shaft_params
from physics.shaft import shaft_kernels as sk


@pytest.fixture(scope="module")
def cfg():
    return load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")


def reference_inertia(c):
    s, p, m = c.shaft_line, c.propeller, c.machine
    i = s.gear_ratio
    return (s.engine_inertia * i ** 2 + s.gear_input_inertia * i ** 2
            + m.rotor_inertia * (i * m.speed_ratio) ** 2 + s.gear_output_inertia
            + s.shaft_inertia + p.inertia + p.entrained_water_fraction * p.inertia)


def reference_derivative(c, w, q_e, q_m, q_p):
    s = c.shaft_line
    q_in = q_e + c.machine.speed_ratio * q_m
    th = math.tanh(w / s.friction_smoothing_speed)
    q_loss = (1 - s.gear_efficiency) * s.gear_ratio * abs(q_in) * th  # opposes the rotation
    q_gear = s.gear_ratio * q_in - q_loss
    q_f = s.friction_coulomb * th + s.friction_viscous * w
    return (q_gear - q_p - q_f) / reference_inertia(c)


def test_inertia_and_parameters(cfg):
    p = build_shaft_params(cfg.shaft_line, cfg.propeller, cfg.machine)
    assert p[sk.P_INERTIA] == pytest.approx(reference_inertia(cfg), rel=1e-14)
    assert p[sk.P_GEAR_RATIO] == 3.5 and p[sk.P_MACHINE_RATIO] == cfg.machine.speed_ratio


def test_kernel_matches_reference(cfg):
    p = build_shaft_params(cfg.shaft_line, cfg.propeller, cfg.machine)
    rng = np.random.default_rng(7)
    ds = np.zeros(sk.N_STATES)
    out = np.zeros(sk.N_OUTPUTS)
    for _ in range(300):
        w = rng.uniform(-2.0, 17.0)
        q_e = rng.uniform(-5e4, 2.5e5)
        q_m = rng.uniform(-1.2e4, 1.2e4)
        q_p = rng.uniform(-1e5, 9e5)
        sk.shaft_derivatives(p, np.array([w]), q_e, q_m, q_p, ds, out)
        assert ds[0] == pytest.approx(reference_derivative(cfg, w, q_e, q_m, q_p), rel=1e-12,
                                      abs=1e-12)
        # the losses computed independently from the inputs (not from the kernel's outputs):
        # gear loss = (1 - eta_g) x |power transmitted into the gear| x tanh(|w| / w_s)
        s = cfg.shaft_line
        w_e = s.gear_ratio * w
        p_engine = q_e * w_e
        p_machine = q_m * cfg.machine.speed_ratio * w_e
        gear_loss = ((1 - s.gear_efficiency) * abs(p_engine + p_machine)
                     * math.tanh(abs(w) / s.friction_smoothing_speed))
        friction_loss = (s.friction_coulomb * math.tanh(w / s.friction_smoothing_speed)
                         + s.friction_viscous * w) * w
        scale = abs(p_engine) + abs(p_machine) + abs(q_p * w) + 1.0
        assert out[sk.O_ENGINE_POWER] == pytest.approx(p_engine, rel=1e-12, abs=1e-6)
        assert out[sk.O_MACHINE_POWER] == pytest.approx(p_machine, rel=1e-12, abs=1e-6)
        assert out[sk.O_GEAR_LOSS] == pytest.approx(gear_loss, rel=1e-9, abs=1e-9 * scale)
        assert out[sk.O_FRICTION_LOSS] == pytest.approx(friction_loss, rel=1e-12, abs=1e-9)
        assert out[sk.O_PROPELLER_POWER] == pytest.approx(q_p * w, rel=1e-12, abs=1e-9)
        # power balance from the independent pieces and the reference derivative:
        # engine + machine = gear loss + friction + propeller + d(KE)/dt
        kinetic = reference_inertia(cfg) * w * reference_derivative(cfg, w, q_e, q_m, q_p)
        assert p_engine + p_machine == pytest.approx(
            gear_loss + friction_loss + q_p * w + kinetic, rel=1e-9, abs=1e-9 * scale)
        assert out[sk.O_ENGINE_SPEED] == pytest.approx(3.5 * w)
        assert out[sk.O_GEAR_LOSS] >= -1e-6  # the gear never creates power
        assert out[sk.O_FRICTION_LOSS] >= 0.0
    # ahead power flow well above the smoothing speed: exactly i eta_g Q_in, and the gear loss
    # is (1 - eta_g) times the transmitted power
    sk.shaft_derivatives(p, np.array([15.0]), 1e5, 0.0, 0.0, ds, out)
    assert out[sk.O_GEAR_TORQUE] == pytest.approx(3.5 * 0.985 * 1e5, rel=1e-12)
    assert out[sk.O_GEAR_LOSS] == pytest.approx(0.015 * 1e5 * 3.5 * 15.0, rel=1e-9)
    # the same with the power flowing back from the propeller (windmilling): still a loss
    sk.shaft_derivatives(p, np.array([15.0]), -1e5, 0.0, 0.0, ds, out)
    assert out[sk.O_GEAR_LOSS] == pytest.approx(0.015 * 1e5 * 3.5 * 15.0, rel=1e-9)


def test_step_in_engine_torque_gives_predicted_time_constant(cfg):
    """I dw/dt = Q_gear - Q_p(w) - Q_f(w): tau = I / (dQ_p/dw + dQ_f/dw), within 2 %."""
    sp = build_shaft_params(cfg.shaft_line, cfg.propeller, cfg.machine)
    pp = build_propeller_params(cfg.propeller, cfg.shaft_line)
    prop = cfg.propeller
    u = 10.0  # ship speed held (the surge dynamics are much slower than the shaft's)
    z_prop = -4.0
    pout = np.zeros(pk.N_OUTPUTS)
    sout = np.zeros(sk.N_OUTPUTS)
    ds = np.zeros(1)

    def rhs(w, q_e):
        pk.propeller_forces(pp, u, w / (2 * math.pi), 0.0, z_prop, pout)
        sk.shaft_derivatives(sp, np.array([w]), q_e, 0.0, pout[pk.O_TORQUE], ds, sout)
        return ds[0]

    q_e0 = 0.6 * cfg.shaft_line.engine_rated_power / cfg.shaft_line.engine_rated_speed
    w0 = optimize.brentq(lambda w: rhs(w, q_e0), 3.0, 20.0, xtol=1e-13)
    q_e1 = 1.01 * q_e0
    w1 = optimize.brentq(lambda w: rhs(w, q_e1), 3.0, 20.0, xtol=1e-13)

    # linearised prediction from independent pieces: the public open-water function and the
    # friction law, at the initial operating point
    re = design_reynolds(prop, cfg.shaft_line)
    n0 = w0 / (2 * math.pi)
    va = (1 - prop.wake_fraction) * u
    j = va / (n0 * prop.diameter)
    kq = float(wageningen_kt_kq(j, prop.pitch_ratio, prop.area_ratio, prop.blades, re)[1])
    h = 1e-6
    dkq = float((wageningen_kt_kq(j + h, prop.pitch_ratio, prop.area_ratio, prop.blades, re)[1]
                 - wageningen_kt_kq(j - h, prop.pitch_ratio, prop.area_ratio, prop.blades,
                                    re)[1]) / (2 * h))
    dq_dn = prop.water_density * prop.diameter ** 5 * n0 * (2 * kq - j * dkq)
    s = cfg.shaft_line
    dqf_dw = (s.friction_coulomb / s.friction_smoothing_speed
              / math.cosh(w0 / s.friction_smoothing_speed) ** 2 + s.friction_viscous)
    tau = reference_inertia(cfg) / (dq_dn / (2 * math.pi) + dqf_dw)
    assert 0.5 < tau < 10.0  # seconds: a plausible line

    # integrate the step response (RK4, dt = tau / 400)
    dt = tau / 400.0
    w = w0
    t_hist = [0.0]
    w_hist = [w0]
    for k in range(2400):
        k1 = rhs(w, q_e1)
        k2 = rhs(w + 0.5 * dt * k1, q_e1)
        k3 = rhs(w + 0.5 * dt * k2, q_e1)
        k4 = rhs(w + dt * k3, q_e1)
        w += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t_hist.append((k + 1) * dt)
        w_hist.append(w)
    frac = (np.array(w_hist) - w0) / (w1 - w0)
    assert frac[-1] == pytest.approx(1.0, abs=1e-2)
    t63 = float(np.interp(1 - math.exp(-1), frac, t_hist))
    assert t63 == pytest.approx(tau, rel=0.02)


def _shaft_mapping(cfg, **over):
    m = to_mapping(cfg.shaft_line)
    m.update(over)
    return m


@pytest.mark.parametrize("key,value,match", [
    ("engine_inertia", -1.0, "engine_inertia.*-1.0.*kg m\\^2"),
    ("gear_efficiency", 1.2, "gear_efficiency.*1.2"),
    ("gear_ratio", 0.5, "gear_ratio.*0.5.*1 <= value <= 20"),
    ("friction_viscous", -3.0, "friction_viscous"),
])
def test_bad_shaft_config_is_refused(cfg, key, value, match):
    with pytest.raises(ConfigError, match=match):
        from_mapping(ShaftLineConfig, _shaft_mapping(cfg, **{key: value}))


def test_kernels_compose_inside_njit(cfg):
    """The propeller, shaft and hybrid kernels called from one @njit function (as the coupled
    step will): a twin-screw plant run for 60 s at constant engine torque in calm water."""
    from physics._jit import njit
    from physics.hybrid import battery_kernels as bk
    from physics.hybrid import build_hybrid_params, initial_battery_state
    from physics.hybrid import hybrid_kernels as hk

    @njit
    def run(pp, ps, sp, hp, omega, batt, q_e, q_cmd, u, dt, steps, hist):
        pout = np.zeros(pk.N_OUTPUTS)
        sout = np.zeros(sk.N_OUTPUTS)
        hout = np.zeros(hk.N_OUTPUTS)
        ds = np.zeros(sk.N_STATES)
        db = np.zeros(bk.N_STATES)
        wm = np.zeros(2)
        qm = np.zeros(2)
        for k in range(steps):
            for s in range(2):
                wm[s] = omega[s] * sp[sk.P_GEAR_RATIO] * sp[sk.P_MACHINE_RATIO]
            hk.hybrid_derivatives(hp, batt, wm, q_cmd, qm, db, hout)
            for s in range(2):
                p = pp if s == 0 else ps
                pk.propeller_forces(p, u, omega[s] / (2 * np.pi), 0.0, -4.0, pout)
                sk.shaft_derivatives(sp, omega[s:s + 1], q_e, qm[s], pout[pk.O_TORQUE], ds,
                                     sout)
                omega[s] += dt * ds[0]
            for i in range(bk.N_STATES):
                batt[i] += dt * db[i]
            hist[k] = omega[0]
        return omega

    pp = build_propeller_params(cfg.propeller, cfg.shaft_line, "port")
    ps = build_propeller_params(cfg.propeller, cfg.shaft_line, "starboard")
    sp = build_shaft_params(cfg.shaft_line, cfg.propeller, cfg.machine)
    hp = build_hybrid_params(cfg.machine, cfg.battery, cfg.hotel)
    q_e = 0.8 * cfg.shaft_line.engine_rated_power / cfg.shaft_line.engine_rated_speed
    hist = np.zeros(3000)
    w = run(pp, ps, sp, hp, np.array([12.0, 12.0]), initial_battery_state(cfg.battery), q_e,
            np.array([0.0, 0.0]), 11.0, 0.02, 3000, hist)
    assert np.all(np.isfinite(hist))
    assert w[0] == pytest.approx(w[1], rel=1e-12)  # identical screws in calm water
    assert abs(hist[-1] - hist[-2]) < 1e-6  # settled
