"""Radiation memory kernels against the analytic response of a known retardation function.

K(t) = exp(-alpha t) cos(beta t) has the one-sided transform
K_hat(omega) = int_0^inf K e^{-i omega t} dt = 1/2 [1/(alpha + i(omega - beta)) +
1/(alpha + i(omega + beta))], so a harmonic velocity cos(omega t) gives, in steady state,
mu(t) = Re(K_hat e^{i omega t}). The same K is exactly a 2-state model
A = [[-alpha, beta], [-beta, -alpha]], B = [1, 0], C = [1, 0].
"""

import numpy as np
import pytest

from physics.seakeeping.radiation_kernels import (
    add_current_sample,
    convolution_history,
    push_history,
    state_space_memory,
)


def convolution_memory(kernel, pairs, hist, head, n_valid, dt, dnu, out):
    convolution_history(kernel, pairs, hist, head, n_valid, dt, out)
    add_current_sample(kernel, pairs, dt, dnu, out)

ALPHA, BETA = 0.4, 0.9


def k_hat(w):
    return 0.5 * (1 / (ALPHA + 1j * (w - BETA)) + 1 / (ALPHA + 1j * (w + BETA)))


@pytest.mark.parametrize("omega", [0.3, 0.8, 1.5])
def test_convolution_reproduces_frequency_domain(omega):
    dt = 0.02
    n_lag = int(30.0 / dt) + 1  # K decays to e^-12 by 30 s
    lags = np.arange(n_lag) * dt
    kernel = (np.exp(-ALPHA * lags) * np.cos(BETA * lags))[:, None].copy()
    pairs = np.array([[3, 3]], dtype=np.int64)
    hist = np.zeros((n_lag, 6))
    head, n_valid = -1, 0
    out = np.zeros(6)
    mus, ts = [], []
    for step in range(int(80.0 / dt)):
        t = step * dt
        dnu = np.zeros(6)
        dnu[3] = np.cos(omega * t)
        head, n_valid = push_history(hist, head, n_valid, dnu)
        convolution_memory(kernel, pairs, hist, head, n_valid, dt, dnu, out)
        mus.append(out[3])
        ts.append(t)
    ts, mus = np.array(ts), np.array(mus)
    late = ts > 50.0
    expected = np.real(k_hat(omega) * np.exp(1j * omega * ts[late]))
    # trapezoid error O(dt^2 K'') ~ 1e-4 relative at dt = 0.02 s
    np.testing.assert_allclose(mus[late], expected, atol=2e-3 * abs(k_hat(omega)))


def test_convolution_matches_direct_sum_reference():
    rng = np.random.default_rng(0)
    n_lag, dt = 40, 0.1
    kernel = rng.normal(size=(n_lag, 3))
    pairs = np.array([[0, 0], [2, 4], [4, 2]], dtype=np.int64)
    hist = np.zeros((n_lag, 6))
    head, n_valid = -1, 0
    vel = rng.normal(size=(120, 6))
    out = np.zeros(6)
    for step in range(120):
        head, n_valid = push_history(hist, head, n_valid, vel[step])
        convolution_memory(kernel, pairs, hist, head, n_valid, dt, vel[step], out)
        ref = np.zeros(6)
        for c, (i, j) in enumerate(pairs):
            for k in range(n_lag):
                if step - k < 0:
                    break
                w = 0.5 if k in (0, n_lag - 1) else 1.0
                ref[i] += w * kernel[k, c] * vel[step - k, j] * dt
        np.testing.assert_allclose(out, ref, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("omega", [0.3, 0.8, 1.5])
def test_state_space_reproduces_frequency_domain(omega):
    a = np.zeros((1, 3, 3))
    a[0, :2, :2] = [[-ALPHA, BETA], [-BETA, -ALPHA]]
    b = np.array([[1.0, 0.0, 0.0]])
    c = np.array([[1.0, 0.0, 0.0]])
    order = np.array([2], dtype=np.int64)
    pairs = np.array([[2, 2]], dtype=np.int64)
    x = np.zeros(3)
    mu, dx = np.zeros(6), np.zeros(3)
    dt = 0.01
    ts = np.arange(0.0, 80.0, dt)
    out = []

    def f(t, x):
        dnu = np.zeros(6)
        dnu[2] = np.cos(omega * t)
        state_space_memory(a, b, c, order, pairs, x, dnu, mu, dx)
        return dx.copy(), mu[2]

    for t in ts:  # RK4
        k1, m = f(t, x)
        out.append(m)
        k2, _ = f(t + dt / 2, x + dt / 2 * k1)
        k3, _ = f(t + dt / 2, x + dt / 2 * k2)
        k4, _ = f(t + dt, x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    out = np.array(out)
    late = ts > 50.0
    np.testing.assert_allclose(out[late], np.real(k_hat(omega) * np.exp(1j * omega * ts[late])),
                               atol=1e-6)
    assert dx[2] == 0.0  # padded slot stays inert


def test_history_at_the_step_end_equals_the_history_after_the_next_sample():
    """The integrator's stages at t + dt take the history part with lags from t + dt
    (``convolution_history`` on the ring one row ahead): the same sum as after the velocity at
    t + dt has been pushed, whatever that velocity, including across the ring's wrap."""
    rng = np.random.default_rng(3)
    n_lag, dt = 7, 0.1
    kernel = rng.normal(size=(n_lag, 2))
    pairs = np.array([[2, 2], [4, 2]], dtype=np.int64)
    hist = np.zeros((n_lag, 6))
    head, n_valid = -1, 0
    for _ in range(2 * n_lag + 3):  # wraps the ring twice
        head, n_valid = push_history(hist, head, n_valid, rng.normal(size=6))
        ahead = np.zeros(6)
        nxt = head + 1 if head + 1 < n_lag else 0
        convolution_history(kernel, pairs, hist, nxt, n_valid + 1, dt, ahead)
        h2 = hist.copy()
        head2, n2 = push_history(h2, head, n_valid, rng.normal(size=6))
        after = np.zeros(6)
        convolution_history(kernel, pairs, h2, head2, n2, dt, after)
        np.testing.assert_allclose(ahead, after, rtol=0, atol=1e-12)
