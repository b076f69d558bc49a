"""Radiation memory forces of the Cummins equation (numba kernels), two interchangeable forms.

The radiation force on the ship in body axes is

    F_rad(t) = -A_inf nu_dot(t) - mu(t),   mu_i(t) = sum_j int_0^T K_ij(tau) dnu_j(t - tau) dtau,

with dnu the body velocities relative to the steady forward motion (surge minus the reference
speed; the other five as they are) and K_ij the retardation functions from the hydrodynamic
database. A_inf moves to the mass side of the equations of motion; mu is computed either

``convolution``
    by the trapezoidal rule over a ring buffer of past velocities sampled at the outer time step
    dt (:func:`convolution_history`, evaluated twice per step: with the lags from the step's
    start t and from its end t + dt, the stages taking their linear interpolation in time; see
    :func:`physics.seakeeping.dynamics_kernels.step`), plus the tau = 0 term of the velocity
    being integrated (:func:`add_current_sample`, at every stage of the integrator), or
``state_space``
    by linear state-space models K_ij(t) ~= C_ij exp(A_ij t) B_ij, one per significant pair
    (i, j), whose states x_ij obey x_dot = A x + B dnu_j and give mu_i += C x. Their states are
    integrated with the rest of the ship's state.

Only the pairs listed in ``pairs`` (n_pairs, 2) are evaluated (for a port-starboard symmetric
hull: the vertical-plane pairs 11, 13, 15, 31, 33, 35, 51, 53, 55 and the horizontal-plane
pairs 22, 24, 26, 42, 44, 46, 62, 64, 66).
"""

from __future__ import annotations

from physics._jit import njit


@njit
def convolution_history(kernel, pairs, history, head, n_valid, dt, out):
    """History part of the memory force: lags k >= 1 of the trapezoidal rule, into ``out`` (6,).

    Parameters
    ----------
    kernel : ndarray (n_lag, n_pairs)
        K_ij(k dt) for k = 0 .. n_lag-1 [force per unit velocity per second].
    pairs : ndarray (n_pairs, 2) of int64
        The (i, j) of each column of ``kernel``.
    history : ndarray (n_hist, 6), n_hist >= n_lag
        Ring buffer of relative velocities dnu sampled every dt; row ``head`` is the newest,
        dnu(t), which is the tau = 0 sample and is not used here; row head - k is dnu(t - k dt).
    head : int
        Row of the newest sample.
    n_valid : int
        Number of valid samples in the ring (the ship was in steady motion before t = 0, so
        missing samples count as zero).
    dt : float
        Sample spacing [s].
    out : ndarray (6,)
        Output: sum_k w_k K(k dt) dnu(t - k dt) dt with w = 1, and 1/2 at the last lag.
    """
    for i in range(6):
        out[i] = 0.0
    n_lag = kernel.shape[0]
    n_hist = history.shape[0]
    n_use = min(n_valid - 1, n_lag - 1)
    for c in range(pairs.shape[0]):
        i = pairs[c, 0]
        j = pairs[c, 1]
        s = 0.0
        row = head
        for k in range(1, n_use + 1):
            row -= 1
            if row < 0:
                row += n_hist
            w = 0.5 if k == n_lag - 1 else 1.0
            s += w * kernel[k, c] * history[row, j]
        out[i] += s * dt


@njit
def add_current_sample(kernel, pairs, dt, dnu_now, out):
    """Add the tau = 0 term 1/2 K(0) dnu(t) dt of the trapezoidal rule to ``out`` (6,)."""
    for c in range(pairs.shape[0]):
        out[pairs[c, 0]] += 0.5 * kernel[0, c] * dnu_now[pairs[c, 1]] * dt


@njit
def push_history(history, head, n_valid, dnu):
    """Store ``dnu`` (6,) as the newest sample; returns the new (head, n_valid)."""
    n_hist = history.shape[0]
    head = head + 1
    if head >= n_hist:
        head = 0
    for j in range(6):
        history[head, j] = dnu[j]
    if n_valid < n_hist:
        n_valid += 1
    return head, n_valid


@njit
def state_space_memory(a_mat, b_vec, c_vec, order, pairs, x, dnu, mu_out, dx_out):
    """Memory force mu (6,) and state derivatives of the state-space radiation models.

    Parameters
    ----------
    a_mat : ndarray (n_pairs, n_max, n_max)
        State matrices A_ij [1/s] (padded with zeros beyond each pair's order).
    b_vec, c_vec : ndarray (n_pairs, n_max)
        Input and output vectors (B_ij C_ij carry the units of K_ij).
    order : ndarray (n_pairs,) of int64
        Order of each pair's model.
    pairs : ndarray (n_pairs, 2) of int64
        (i, j) of each model: input dnu_j, output added to mu_i.
    x : ndarray (n_pairs * n_max,)
        States of all models, pair by pair, n_max slots each.
    dnu : ndarray (6,)
        Relative body velocity.
    mu_out : ndarray (6,)
        Output mu.
    dx_out : ndarray like ``x``
        Output state derivatives (unused slots set to 0).
    """
    for i in range(6):
        mu_out[i] = 0.0
    n_max = a_mat.shape[1]
    for c in range(pairs.shape[0]):
        base = c * n_max
        i = pairs[c, 0]
        j = pairs[c, 1]
        m = order[c]
        y = 0.0
        for r in range(m):
            s = b_vec[c, r] * dnu[j]
            for q in range(m):
                s += a_mat[c, r, q] * x[base + q]
            dx_out[base + r] = s
            y += c_vec[c, r] * x[base + r]
        for r in range(m, n_max):
            dx_out[base + r] = 0.0
        mu_out[i] += y
