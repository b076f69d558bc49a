"""Fast kernels for a long-crested sea on an equal wavenumber grid (k_j = j dk).

On the grid, the spatial factor of component j at a point (x, y, z) is

    exp(k_j z) exp(i k_j x') = E^j,    E = exp(dk (z + i x')),   x' = x cos(mu) + y sin(mu),

so it follows from one ``exp``/``cos``/``sin`` per point and a complex multiply-add per
component (Horner's rule in E) instead of an ``exp`` and a ``cos`` per point-component pair
(numba has no vectorised libm here; ``benchmarks/waves.py`` times the kernel against a NumPy
reference, last figures in ``docs/performance.md``).
The time factor c_j(t) = a_j exp(i (phi_j - omega_j t)) is computed once per time for all
points by :func:`component_phasors`, and then

    eta = Re sum_j c_j exp(i k_j x'),     p_d = rho g Re sum_j c_j exp(k_j z) exp(i k_j x')

(deep water, no stretching). Points are in a frame moving at ``frame_speed`` U along earth x;
the phasors then carry the term k_j cos(mu) U t. The sum over j is a polynomial in E, evaluated by
Horner's rule (:func:`grid_sum_factors`), whose relative round-off is about N * 1e-16 for N
components, far below 1e-12 for the grids used.

Only deep water and a single direction mu (long-crested seas) are supported here; other seas use
the general kernels of :mod:`physics.waves.kinematics_kernels`.
"""

from __future__ import annotations

import math

from physics._jit import njit


@njit
def component_phasors(amp, omega, k, phase, cmu, t, frame_speed, c_re, c_im):
    """c_j = a_j exp(i (phi_j - omega_j t + k_j cos(mu) U t)) into ``c_re``/``c_im`` (N,)."""
    component_phasors_about(amp, omega, k, phase, t, cmu * frame_speed * t, c_re, c_im)


@njit
def component_phasors_about(amp, omega, k, phase, t, x_origin, c_re, c_im):
    """c_j = a_j exp(i (phi_j - omega_j t + k_j x_o)) into ``c_re``/``c_im`` (N,).

    The phasors of points whose coordinate along the wave direction, x', is measured from
    x' = ``x_origin`` [m] instead of from the earth origin, so that the point factors
    exp(i k x') have small arguments wherever the points are (within about 1 rad for a ship's
    hull: the series of :mod:`physics.series_kernels` apply).
    """
    for j in range(amp.shape[0]):
        arg = phase[j] - omega[j] * t + k[j] * x_origin
        c_re[j] = amp[j] * math.cos(arg)
        c_im[j] = amp[j] * math.sin(arg)


@njit
def rotation_factors(omega, h, r_re, r_im):
    """R_j = exp(-i omega_j h) into ``r_re``/``r_im`` (N,): what moves phasors h [s] later."""
    for j in range(omega.shape[0]):
        r_re[j] = math.cos(omega[j] * h)
        r_im[j] = -math.sin(omega[j] * h)


@njit
def rotate_phasors(src_re, src_im, r_re, r_im, dst_re, dst_im):
    """dst_j = src_j R_j (:func:`rotation_factors`): the phasors h later (``dst`` may be ``src``).

    A complex product per component instead of a cos and a sin.
    """
    for j in range(src_re.shape[0]):
        a = src_re[j]
        b = src_im[j]
        dst_re[j] = a * r_re[j] - b * r_im[j]
        dst_im[j] = a * r_im[j] + b * r_re[j]


@njit
def phasors_about(t_re, t_im, j0, dk, x_origin, c_re, c_im):
    """c_j = T_j exp(i k_j x_o) on the grid k_j = (j0 + j) dk, into ``c_re``/``c_im`` (N,).

    :func:`component_phasors_about` from the phasors T_j of points at x' = 0
    (``component_phasors_about`` with ``x_origin`` 0, ``t_re``, ``t_im``) without a cos and a
    sin per component: exp(i k_j x_o) follows from those of the first line and of the grid step
    by a complex product per component (relative round-off about N * 1e-16).
    """
    a = j0 * dk * x_origin
    pr = math.cos(a)
    pi = math.sin(a)
    er = math.cos(dk * x_origin)
    ei = math.sin(dk * x_origin)
    for j in range(t_re.shape[0]):
        c_re[j] = t_re[j] * pr - t_im[j] * pi
        c_im[j] = t_re[j] * pi + t_im[j] * pr
        pr, pi = pr * er - pi * ei, pr * ei + pi * er


@njit
def _grid_setup(n_pts, x, y, cmu, smu, dk, j0, work):
    """Per point: x' dk and the trig factors of exp(i dk x') and exp(i j0 dk x') into ``work``.

    Rows of ``work`` (>= 10, >= n_pts): 0, 1 = cos, sin(dk x'); 2, 3 = cos, sin(j0 dk x').
    """
    for p in range(n_pts):
        dkx = dk * (x[p] * cmu + y[p] * smu)
        work[0, p] = math.cos(dkx)
        work[1, p] = math.sin(dkx)
        work[2, p] = math.cos(j0 * dkx)
        work[3, p] = math.sin(j0 * dkx)


@njit
def _grid_sum(n_pts, c_re, c_im, j0, dk, z, use_z, acc, work):
    """acc[p] = Re sum_j c_j exp((j0 + j) dk (z_p + i x'_p)) for p < n_pts.

    Needs the trig rows of :func:`_grid_setup` in ``work``; rows 4-9 are scratch. With
    ``use_z`` False, z is taken as 0 (the elevation) and no ``exp`` is evaluated. The sum over
    components is :func:`grid_sum_factors` (vectorised over points).
    """
    e_re, e_im, w_re, w_im = work[4], work[5], work[6], work[7]
    for p in range(n_pts):
        if use_z:
            eu = math.exp(dk * z[p])
            w0 = math.exp(j0 * dk * z[p])
        else:
            eu = 1.0
            w0 = 1.0
        e_re[p] = eu * work[0, p]
        e_im[p] = eu * work[1, p]
        w_re[p] = w0 * work[2, p]
        w_im[p] = w0 * work[3, p]
    grid_sum_factors(n_pts, c_re, c_im, acc, work)


@njit(fastmath={"contract"})
def grid_sum_factors(n_pts, c_re, c_im, acc, work):
    """acc[p] = Re W_p sum_j c_j E_p^j for p < n_pts, from factors the caller put in ``work``.

    Rows 4, 5 of ``work`` hold E = exp(dk (z + i x')) and rows 6, 7 W = exp(j0 dk (z + i x'))
    (real, imaginary parts) of each point; rows 8, 9 are overwritten (the partial sums).

    The polynomial s = sum_j c_j E^j is evaluated by Horner's rule from the highest component,
    s <- s E + c_j, four components per pass over the points (a quarter of the loads and
    stores of the partial sums; with more per pass the coefficients no longer stay in
    registers), and acc = Re(W s) at the end. The loop over points has no dependency between
    iterations and no library call, so the compiler vectorises it. Each step is written as
    Re: (s_r E_r + c_r) - s_i E_i, Im: (s_r E_i + c_i) + s_i E_r, and compiled with
    floating-point contraction (``fastmath={"contract"}``), so that it is four fused
    multiply-adds (one rounding each, the coefficient inside the first): the dependency chain
    from one step to the next is two fused operations. Contraction changes no other rule of
    IEEE arithmetic and gives the same result on every run on one machine. It runs in the
    precision of the arrays it is given (float64, or float32 for the Froude-Krylov kernel).
    Round-off: relative to sum_j |c_j| |E|^j, about (n_components + 1) u at worst (u = 1.1e-16
    in double, 6e-8 in single precision), as for the recurrence E^j = E^(j-1) E that this
    replaces (the timings are in ``docs/performance.md``).
    """
    e_re, e_im, w_re, w_im, s_re, s_im = work[4], work[5], work[6], work[7], work[8], work[9]
    n_c = c_re.shape[0]
    for p in range(n_pts):
        s_re[p] = 0.0
        s_im[p] = 0.0
    j = n_c - 1
    r = n_c % 4
    while r > 0:                      # the top n_c mod 4 components, one per pass
        cr = c_re[j]
        ci = c_im[j]
        for p in range(n_pts):
            sr = s_re[p]
            si = s_im[p]
            er = e_re[p]
            ei = e_im[p]
            s_re[p] = (sr * er + cr) - si * ei
            s_im[p] = (sr * ei + ci) + si * er
        j -= 1
        r -= 1
    while j >= 3:                     # then four per pass: j, j - 1, j - 2, j - 3
        a3r = c_re[j]
        a3i = c_im[j]
        a2r = c_re[j - 1]
        a2i = c_im[j - 1]
        a1r = c_re[j - 2]
        a1i = c_im[j - 2]
        a0r = c_re[j - 3]
        a0i = c_im[j - 3]
        for p in range(n_pts):
            sr = s_re[p]
            si = s_im[p]
            er = e_re[p]
            ei = e_im[p]
            tr = (sr * er + a3r) - si * ei
            ti = (sr * ei + a3i) + si * er
            sr = (tr * er + a2r) - ti * ei
            si = (tr * ei + a2i) + ti * er
            tr = (sr * er + a1r) - si * ei
            ti = (sr * ei + a1i) + si * er
            s_re[p] = (tr * er + a0r) - ti * ei
            s_im[p] = (tr * ei + a0i) + ti * er
        j -= 4
    for p in range(n_pts):
        acc[p] = w_re[p] * s_re[p] - w_im[p] * s_im[p]


@njit
def factor_power(n_pts, j0, work):
    """W = E^j0 into rows 6, 7 of ``work`` from E in rows 4, 5 (p < n_pts); rows 8, 9 scratch.

    Binary exponentiation (about 2 log2 j0 complex products per point, in the precision of
    ``work``), with the loop over points innermost so that it vectorises: the first-component
    factor exp(j0 dk (z + i x')) of :func:`grid_sum_factors` without a library call.
    """
    e_re, e_im, w_re, w_im, b_re, b_im = work[4], work[5], work[6], work[7], work[8], work[9]
    for p in range(n_pts):
        w_re[p] = 1.0
        w_im[p] = 0.0
        b_re[p] = e_re[p]
        b_im[p] = e_im[p]
    m = j0
    while m > 0:
        if m & 1:
            for p in range(n_pts):
                wr = w_re[p]
                w_re[p] = wr * b_re[p] - w_im[p] * b_im[p]
                w_im[p] = wr * b_im[p] + w_im[p] * b_re[p]
        m >>= 1
        if m > 0:
            for p in range(n_pts):
                br = b_re[p]
                b_re[p] = br * br - b_im[p] * b_im[p]
                b_im[p] = 2.0 * br * b_im[p]


@njit
def grid_elevation_pressure(x, y, z, j0, dk, cmu, smu, c_re, c_im, rho_g, stretching, eta_out,
                            p_out, work):
    """Elevation [m] above (x, y) and dynamic pressure [Pa] at (x, y, z) for P points.

    Parameters
    ----------
    x, y, z : ndarray (P,)
        Point coordinates [m] in the moving frame (z up, 0 at the calm water plane).
    j0 : int
        Grid index of the first component (k_0 = j0 dk).
    dk : float
        Wavenumber step [rad/m].
    cmu, smu : float
        cos and sin of the direction the waves travel towards.
    c_re, c_im : ndarray (N,)
        Component phasors from :func:`component_phasors`.
    rho_g : float
        Water density times gravity [N/m^3].
    stretching : int
        0: linear (exp(k z) continued above z = 0); 1: Wheeler, exp(k (z - eta)).
    eta_out, p_out : ndarray (>= P,)
        Outputs: elevation above the point [m] and dynamic pressure at the point [Pa].
    work : ndarray (10, >= P)
        Scratch space.
    """
    n_pts = x.shape[0]
    _grid_setup(n_pts, x, y, cmu, smu, dk, j0, work)
    _grid_sum(n_pts, c_re, c_im, j0, dk, z, False, eta_out, work)
    zz = work[8]
    for p in range(n_pts):
        zz[p] = z[p] - eta_out[p] if stretching == 1 else z[p]
    _grid_sum(n_pts, c_re, c_im, j0, dk, zz, True, p_out, work)
    for p in range(n_pts):
        p_out[p] *= rho_g


@njit
def grid_elevation(x, y, j0, dk, cmu, smu, c_re, c_im, eta_out, work):
    """Elevation [m] above P points (x, y) [m] on the grid; ``work`` is (10, >= P) scratch."""
    n_pts = x.shape[0]
    _grid_setup(n_pts, x, y, cmu, smu, dk, j0, work)
    _grid_sum(n_pts, c_re, c_im, j0, dk, x, False, eta_out, work)


@njit
def grid_dynamic_pressure(x, y, z, j0, dk, cmu, smu, c_re, c_im, rho_g, p_out, work):
    """Dynamic pressure rho g Re sum_j c_j exp(k_j (z + i x')) [Pa] at P points (x, y, z).

    ``z`` is the (possibly stretched) height [m]; ``work`` is (10, >= P) scratch.
    """
    n_pts = x.shape[0]
    _grid_setup(n_pts, x, y, cmu, smu, dk, j0, work)
    _grid_sum(n_pts, c_re, c_im, j0, dk, z, True, p_out, work)
    for p in range(n_pts):
        p_out[p] *= rho_g
