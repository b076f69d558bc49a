"""Retardation functions, Ogilvie rebuild, convolution and state-space kernels.

References: the closed-form cosine transform of w exp(-w); a NumPy trapezoidal convolution;
the BEM A(omega), B(omega) of the committed database (Ogilvie's relations and a driven
single-DOF convolution must reproduce them to 5 % and 5 deg).
"""

import math

import numpy as np
import pytest

from physics.config.hull import ShipConfig
from physics.config.loader import load
from physics.hydro import statespace as rk
from physics.hydro.database import load_database
from physics.hydro.retardation import cosine_transform, ogilvie, retardation_functions
from physics.hydro.statespace import evaluate_modes
from physics.hydro.timedomain import radiation_model
from physics.seakeeping.radiation_kernels import (
    add_current_sample,
    convolution_history,
    push_history,
    state_space_memory,
)
from physics.seakeeping.ship import state_space_matrices


class Memory:
    """The seakeeping model's convolution (ring buffer, trapezoidal rule) on a database table."""

    def __init__(self, model):
        self.kernel = np.ascontiguousarray(model.kernel.T)  # (n_lag, n_pairs)
        self.pairs = model.pairs
        self.dt = model.dt
        self.hist = np.zeros((self.kernel.shape[0], 6))
        self.head, self.fill = -1, 0

    def force(self, vel, out):
        """Push the velocity of time t, return mu(t) into ``out``."""
        self.head, self.fill = push_history(self.hist, self.head, self.fill, vel)
        convolution_history(self.kernel, self.pairs, self.hist, self.head, self.fill, self.dt,
                            out)
        add_current_sample(self.kernel, self.pairs, self.dt, vel, out)

DOF = {"surge": 0, "sway": 1, "heave": 2, "roll": 3, "pitch": 4, "yaw": 5}


@pytest.fixture(scope="module")
def ship():
    return load(ShipConfig, "ships/ropax.yaml")


@pytest.fixture(scope="module")
def db(ship):
    return load_database(ship)


@pytest.fixture(scope="module")
def model(ship, db):
    h = ship.hydro
    return radiation_model(db, dt=h.retardation_dt, t_max=h.retardation_t_max,
                           tol=h.truncation_tol, statespace=True)


def band(ship, db):
    w = db.omega.values
    return (w >= ship.hydro.band_omega_min - 1e-9) & (w <= ship.hydro.band_omega_max + 1e-9)


def test_cosine_transform_is_exact_for_a_known_pair():
    w = np.linspace(0.0, 60.0, 60001)
    t = np.array([0.0, 0.5, 1.0, 3.0, 10.0, 50.0])
    got = cosine_transform(w, w * np.exp(-w), t)
    exact = (1 - t**2) / (1 + t**2) ** 2
    np.testing.assert_allclose(got, exact, atol=2e-6)


def test_truncation_time_follows_the_decay(model, ship, db):
    ret = model.retardation
    h = ship.hydro
    assert 10.0 < ret.truncation_time < h.retardation_t_max
    # beyond the table the kernels stay below tol x peak: recompute them untruncated (tol = 0
    # keeps every sample) out to twice t_max and check every sample after the truncation time,
    # not only the ones the truncation itself looked at (a kernel growing again after t_max,
    # or a table cut too early, fails here)
    full = retardation_functions(db.omega.values, db.radiation_damping.values,
                                 db.added_mass_inf.values, dt=h.retardation_dt,
                                 t_max=2.0 * h.retardation_t_max, tol=0.0)
    n = ret.kernel.shape[2]
    assert full.t[-1] == pytest.approx(2.0 * h.retardation_t_max)
    for i, j in ret.pairs:
        k = np.abs(full.kernel[i, j])
        np.testing.assert_array_equal(ret.kernel[i, j], full.kernel[i, j, :n])
        assert k[n:].max() <= h.truncation_tol * k.max(), (i, j, k[n:].max() / k.max())
    # port/starboard symmetry: symmetric and antisymmetric modes do not couple
    assert not ret.significant[0, 1] and not ret.significant[2, 3]


@pytest.mark.parametrize("dof", ["surge", "sway", "heave", "roll", "pitch", "yaw"])
def test_ogilvie_rebuild_matches_the_bem(model, db, ship, dof):
    """A(w), B(w) from K and A_inf within 5 % of the BEM over the scenario band.

    The error is measured relative to the largest |value| of the coefficient over the band
    (B -> 0 at the ends of the band, so a pointwise ratio would measure nothing physical).
    """
    i = DOF[dof]
    sel = band(ship, db)
    w = db.omega.values[sel]
    a, b = ogilvie(model.retardation, w)
    a_bem = db.added_mass.values[sel, i, i]
    b_bem = db.radiation_damping.values[sel, i, i]
    assert np.abs(a[:, i, i] - a_bem).max() <= 0.05 * np.abs(a_bem).max()
    assert np.abs(b[:, i, i] - b_bem).max() <= 0.05 * np.abs(b_bem).max()


def convolution_reference(kernel_row, dt, v_hist):
    """mu(t_n) = trapz over k of K(k dt) v(t_n - k dt), history zero before t = 0."""
    n_t = len(kernel_row)
    out = np.zeros(len(v_hist))
    for n in range(len(v_hist)):
        ks = np.arange(min(n_t, n + 1))
        vals = kernel_row[ks] * v_hist[n - ks]
        wts = np.ones(len(ks))
        if n_t > 1:
            wts[0] = 0.5
            if len(ks) == n_t:
                wts[-1] = 0.5
        out[n] = dt * np.sum(wts * vals)
    return out


def test_convolution_kernel_matches_numpy_reference(model):
    rng = np.random.default_rng(3)
    n_t = model.kernel.shape[1]
    steps = n_t + 50
    v = rng.normal(size=(steps, 6))
    out = np.empty(6)
    got = np.empty((steps, 6))
    mem = Memory(model)
    for n in range(steps):
        mem.force(v[n], out)
        got[n] = out
    exp = np.zeros((steps, 6))
    for p, (i, j) in enumerate(model.pairs):
        exp[:, i] += convolution_reference(model.kernel[p], model.dt, v[:, j])
    scale = np.abs(exp).max()
    np.testing.assert_allclose(got[n_t:], exp[n_t:], atol=1e-10 * scale)


@pytest.mark.parametrize("dof, omega", [("heave", 0.6), ("heave", 1.0), ("pitch", 0.7),
                                        ("roll", 0.36), ("sway", 0.5)])
def test_single_dof_convolution_reproduces_frequency_domain_force(model, db, dof, omega):
    """x = sin(w t): -A_inf xdd - K * xd vs -A(w) xdd - B(w) xd, amplitude 5 %, phase 5 deg."""
    i = DOF[dof]
    dt = model.dt
    mem = Memory(model)
    t = dt * np.arange(int(round((model.retardation.truncation_time + 4 * 2 * math.pi / omega)
                                 / dt)))
    vel = np.zeros(6)
    mu = np.empty(6)
    force = np.empty(len(t))
    for n, tn in enumerate(t):
        vel[i] = omega * math.cos(omega * tn)
        mem.force(vel, mu)
        acc = -omega**2 * math.sin(omega * tn)
        force[n] = -model.added_mass_inf[i, i] * acc - mu[i]
    a = np.interp(omega, db.omega.values, db.added_mass.values[:, i, i])
    b = np.interp(omega, db.omega.values, db.radiation_damping.values[:, i, i])
    # steady state: the last two periods; complex amplitude by projection
    sel = t >= t[-1] - 2 * 2 * math.pi / omega
    ts, fs = t[sel], force[sel]
    basis = np.stack([np.sin(omega * ts), np.cos(omega * ts)], axis=1)
    cs, cc = np.linalg.lstsq(basis, fs, rcond=None)[0]
    # F = a w^2 sin(wt) - b w cos(wt) = cs sin + cc cos: compare (cs, -cc) with (a w^2, b w)
    expected = complex(a * omega**2, b * omega)
    got = complex(cs, -cc)
    assert abs(got) == pytest.approx(abs(expected), rel=0.05)
    dphase = math.degrees(abs(np.angle(got / expected)))
    assert dphase < 5.0


def test_statespace_fit_error_and_kernels(model):
    ss = model.statespace
    assert ss.n_states == int(ss.order.sum())
    assert np.all(ss.fit_error < 0.05)
    # evaluate the fitted K of each pair against the table
    ret = model.retardation
    for p, (i, j) in enumerate(ss.pairs):
        m = ss.modes[ss.modes[:, rk.M_PAIR] == p]
        poles = m[:, rk.M_SRE] + 1j * m[:, rk.M_SIM]
        res = m[:, rk.M_RRE] + 1j * m[:, rk.M_RIM]
        k_fit = evaluate_modes(poles, res, ret.t)
        k = ret.kernel[i, j]
        err = np.sqrt(np.mean((k_fit - k) ** 2)) / np.sqrt(np.mean(k**2))
        assert err == pytest.approx(ss.fit_error[p], rel=1e-6, abs=1e-9)
    # the (A, B, C) blocks the seakeeping kernel integrates have the fitted impulse responses
    a_m, b_m, c_m, order, pairs = state_space_matrices(ss)
    from scipy.linalg import expm

    for p in range(len(pairs)):
        m = ss.modes[ss.modes[:, 0] == p]
        k_modes = evaluate_modes(m[:, 1] + 1j * m[:, 2], m[:, 3] + 1j * m[:, 4], ret.t[:50])
        n = order[p]
        k_abc = np.array([c_m[p, :n] @ expm(a_m[p, :n, :n] * tt) @ b_m[p, :n]
                          for tt in ret.t[:50]])
        np.testing.assert_allclose(k_abc, k_modes, atol=1e-9 * np.abs(k_modes).max())
    # the kernel against a NumPy reference of the same equations
    rng = np.random.default_rng(5)
    x = rng.normal(size=len(pairs) * a_m.shape[1])
    vel = rng.normal(size=6)
    dx, out = np.empty_like(x), np.empty(6)
    state_space_memory(a_m, b_m, c_m, order, pairs, x, vel, out, dx)
    dx_ref, out_ref = np.zeros_like(x), np.zeros(6)
    nmax = a_m.shape[1]
    for p, (i, j) in enumerate(pairs):
        n = order[p]
        xs = x[p * nmax:p * nmax + n]
        dx_ref[p * nmax:p * nmax + n] = a_m[p, :n, :n] @ xs + b_m[p, :n] * vel[j]
        out_ref[i] += c_m[p, :n] @ xs
    np.testing.assert_allclose(dx, dx_ref, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(out, out_ref, rtol=1e-12, atol=1e-9 * np.abs(out_ref).max())


def test_statespace_reproduces_frequency_domain_force(model, db):
    """Heave driven harmonically through the state-space model, integrated with RK4."""
    a_m, b_m, c_m, order, pairs = state_space_matrices(model.statespace)
    i, omega, dt = 2, 0.6, 0.05
    n_x = len(pairs) * a_m.shape[1]
    x = np.zeros(n_x)
    k1, k2, k3, k4 = (np.empty(n_x) for _ in range(4))
    vel = np.zeros(6)
    mu = np.empty(6)

    def f(t, xs, out):
        vel[i] = omega * math.cos(omega * t)
        state_space_memory(a_m, b_m, c_m, order, pairs, xs, vel, mu, out)

    t_end = 120.0 + 2 * 2 * math.pi / omega
    ts, fs = [], []
    t = 0.0
    while t < t_end:
        f(t, x, k1)
        f(t + dt / 2, x + dt / 2 * k1, k2)
        f(t + dt / 2, x + dt / 2 * k2, k3)
        f(t + dt, x + dt * k3, k4)
        x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += dt
        if t > t_end - 2 * 2 * math.pi / omega:
            f(t, x, k1)  # mu at the new state
            acc = -omega**2 * math.sin(omega * t)
            ts.append(t)
            fs.append(-model.added_mass_inf[i, i] * acc - mu[i])
    ts, fs = np.array(ts), np.array(fs)
    cs, cc = np.linalg.lstsq(np.stack([np.sin(omega * ts), np.cos(omega * ts)], 1), fs,
                             rcond=None)[0]
    a = np.interp(omega, db.omega.values, db.added_mass.values[:, i, i])
    b = np.interp(omega, db.omega.values, db.radiation_damping.values[:, i, i])
    expected = complex(a * omega**2, b * omega)
    got = complex(cs, -cc)
    assert abs(got) == pytest.approx(abs(expected), rel=0.05)
    assert math.degrees(abs(np.angle(got / expected))) < 5.0
