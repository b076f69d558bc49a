"""A seeded realisation of an irregular sea: a finite sum of regular wave components.

The elevation of the realised sea at an earth-fixed point (x, y) and time t is

    eta(x, y, t) = sum_j a_j cos(k_j (x cos(mu_j) + y sin(mu_j)) - omega_j t + phi_j),

with mu_j the direction the component travels towards, measured from the earth x axis (the mean
course): mu = pi (180 deg) is a head sea, waves travelling towards -x.

Two discretisations of the spectrum (``method`` of
:class:`~physics.config.WaveDiscretisationConfig`):

``random_in_bins``
    The frequency range that holds ``energy_fraction`` of m0 (the rest split equally below and
    above), its upper end raised if needed to hold ``m2_fraction`` of m2, is cut into N bins of
    equal width in log(omega) (fine at the peak, coarse in the tail); one frequency is drawn
    uniformly inside each bin, and a_j = sqrt(2 S_bin d_omega_j) with S_bin the mean of S over
    the bin (computed by Simpson's rule on 16 sub-intervals), so every bin carries exactly its
    share of the energy and the variance does not depend on where in the bin the frequency
    fell. The record does not repeat within any practical duration. This is the discretisation
    for statistics.
``wavenumber_grid``
    Wavenumbers on an equal grid k_j = j dk (j integer) spanning the m0 range, omega_j from the
    dispersion relation, a_j = sqrt(2 S(omega_j) (d omega / d k)_j dk). An equal k grid is
    coarse at the (low-frequency) peak, so it needs more components than ``random_in_bins`` for
    the same fidelity, and the m2 criterion is not applied (it would put the grid's components
    into the short-wave tail); its Tz is then a few per cent above the target. The frequencies are
    incommensurate, so the record does not repeat in time; the spatial period 2 pi / dk is
    kilometres, far longer than the ship. The grid lets the force kernels evaluate
    exp(k_j (z - i x)) by complex recurrence over j (:mod:`physics.waves.grid_kernels`); it is
    the only method a coupled simulation accepts (a scenario refuses the other on load).

Random numbers, in this order, from the one :class:`numpy.random.Generator` passed in: the
in-bin frequency offsets (``random_in_bins`` only), the phases phi_j ~ U[0, 2 pi), and, for a
short-crested sea, the directions mu_j (one per component, drawn from the cos-2s spreading
function by inverse transform: the single-summation method, which keeps the components'
directions and frequencies distinct so that the sea stays ergodic).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from physics.config.sea import SeaStateConfig
from physics.constants import G
from physics.waves.spectrum import JonswapShape, energy_range, jonswap, peak_frequency

__all__ = ["WaveComponents", "realise", "regular_wave", "dispersion_wavenumber",
           "encounter_frequency"]


def dispersion_wavenumber(omega, depth: float | None = None):
    """Wavenumber k [rad/m] of linear waves of angular frequency omega [rad/s].

    Deep water (``depth`` None or inf): k = omega^2 / g. Finite depth [m]: omega^2 = g k tanh(k d),
    solved by Newton iteration to machine precision. g is :data:`physics.constants.G`.
    """
    omega = np.asarray(omega, dtype=float)
    k0 = omega**2 / G
    if depth is None or math.isinf(depth):
        return k0
    if not depth > 0.0:
        raise ValueError(f"depth = {depth!r} m is outside the allowed range depth > 0 m")
    # start from the Eckart approximation, then Newton on f(k) = g k tanh(k d) - omega^2
    k = k0 / np.sqrt(np.tanh(k0 * depth) + 1e-300)
    for _ in range(50):
        th = np.tanh(k * depth)
        f = G * k * th - omega**2
        df = G * th + G * k * depth * (1.0 - th**2)
        dk = f / df
        k = k - dk
        if np.all(np.abs(dk) <= 1e-15 * np.abs(k)):
            break
    return k


def _domega_dk(k, omega, depth: float | None):
    """Group velocity d omega / d k [m/s] of linear waves."""
    if depth is None or math.isinf(depth):
        return 0.5 * omega / k
    kd = k * depth
    return 0.5 * omega / k * (1.0 + 2.0 * kd / np.sinh(2.0 * kd))


def encounter_frequency(omega, k, speed: float, mu):
    """Encounter frequency omega_e = omega - k U cos(mu) [rad/s] seen from a ship at speed U [m/s].

    ``mu`` [rad] is the direction the wave travels towards relative to the ship's course
    (pi = head seas, where omega_e = omega + k U).
    """
    return np.asarray(omega) - np.asarray(k) * speed * np.cos(mu)


@dataclass(frozen=True)
class WaveComponents:
    """The regular components of a realised sea (all arrays of length N, float64).

    Attributes
    ----------
    amplitude : ndarray
        a_j [m].
    omega : ndarray
        Angular frequency omega_j [rad/s] (earth-fixed).
    wavenumber : ndarray
        k_j [rad/m].
    direction : ndarray
        mu_j [rad], the direction each component travels towards, from the earth x axis.
    phase : ndarray
        phi_j [rad].
    depth : float
        Water depth [m]; inf for deep water.
    d_omega : ndarray
        Frequency width each component represents [rad/s] (a_j^2 / 2 = S(omega_j) d_omega_j).
    """

    amplitude: np.ndarray
    omega: np.ndarray
    wavenumber: np.ndarray
    direction: np.ndarray
    phase: np.ndarray
    depth: float = math.inf
    d_omega: np.ndarray = field(default=None)

    def __post_init__(self):
        n = len(self.amplitude)
        for name in ("omega", "wavenumber", "direction", "phase"):
            arr = getattr(self, name)
            if arr.shape != (n,):
                raise ValueError(f"{name} has shape {arr.shape}; expected ({n},) like amplitude")
        for name in ("amplitude", "omega", "wavenumber", "direction", "phase"):
            arr = np.ascontiguousarray(getattr(self, name), dtype=np.float64)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def n(self) -> int:
        """Number of components."""
        return len(self.amplitude)

    @property
    def variance(self) -> float:
        """Variance of the elevation sum(a^2)/2 [m^2]."""
        return float(0.5 * np.sum(self.amplitude**2))

    @property
    def cos_direction(self) -> np.ndarray:
        """cos(mu_j) [-]."""
        return np.cos(self.direction)

    @property
    def sin_direction(self) -> np.ndarray:
        """sin(mu_j) [-]."""
        return np.sin(self.direction)

    def scaled(self, factor: float) -> WaveComponents:
        """The same realisation with every amplitude multiplied by ``factor`` [-] (>= 0).

        The seed scales one realisation 1:2 in height (Hs 3.25 m and 6.5 m) so that the two
        responses differ only in wave height.
        """
        if not factor >= 0.0:
            raise ValueError(f"factor = {factor!r} [-] is outside the allowed range factor >= 0")
        return WaveComponents(self.amplitude * factor, self.omega, self.wavenumber,
                              self.direction, self.phase, self.depth, self.d_omega)

    def wavenumber_grid(self) -> tuple[int, float]:
        """(j0, dk) if the wavenumbers lie on an equal grid k_j = (j0 + j) dk, else ValueError.

        The fast kernels of :mod:`physics.waves.grid_kernels` need this form (and one direction).
        """
        k = self.wavenumber
        if self.n == 1:  # a regular wave: the grid k_j = j k_0 with j0 = 1
            return 1, float(k[0])
        dk = (k[-1] - k[0]) / (self.n - 1)
        j = k / dk
        j0 = int(round(j[0]))
        if j0 < 1 or np.max(np.abs(j - (j0 + np.arange(self.n)))) > 1e-6:
            raise ValueError("the wavenumbers are not on an equal grid k_j = j dk; realise the "
                             "sea with discretisation.method = 'wavenumber_grid'")
        return j0, float(k[0] / j0)


def _spreading_directions(rng: np.random.Generator, n: int, mean: float, s: float) -> np.ndarray:
    """Draw n directions from D(theta) ~ cos^(2s)((theta - mean) / 2) on (-pi, pi] around mean."""
    theta = np.linspace(-math.pi, math.pi, 4001)
    dens = np.cos(theta / 2.0) ** (2.0 * s)
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (dens[1:] + dens[:-1]) * np.diff(theta))])
    cdf /= cdf[-1]
    u = rng.random(n)
    return mean + np.interp(u, cdf, theta)


def realise(sea: SeaStateConfig, rng: np.random.Generator) -> WaveComponents:
    """Draw a realisation of the sea state ``sea`` from the generator ``rng``.

    Parameters
    ----------
    sea : SeaStateConfig
        Spectrum (Hs [m], Tz or Tp [s], gamma), heading, spreading and discretisation.
    rng : numpy.random.Generator
        The only source of randomness (see the module docstring for the order of the draws).

    Returns
    -------
    WaveComponents
        N components; for Hs = 0 all amplitudes are zero (still water).
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    disc = sea.discretisation
    n = disc.n_components
    shape = JonswapShape(sea.gamma, sea.sigma_a, sea.sigma_b)
    wp = peak_frequency(tp=sea.tp, tz=sea.tz, gamma=sea.gamma, sigma_a=sea.sigma_a,
                        sigma_b=sea.sigma_b)
    m2_fraction = disc.m2_fraction if disc.method == "random_in_bins" else None
    w_lo, w_hi = energy_range(wp, shape, disc.energy_fraction, m2_fraction)
    depth = math.inf if sea.depth is None else float(sea.depth)

    def spectrum(w):
        return jonswap(w, sea.hs, tp=2.0 * math.pi / wp, gamma=sea.gamma, sigma_a=sea.sigma_a,
                       sigma_b=sea.sigma_b)

    if disc.method == "random_in_bins":
        edges = np.geomspace(w_lo, w_hi, n + 1)
        dw = np.diff(edges)
        omega = edges[:-1] + rng.random(n) * dw
        k = dispersion_wavenumber(omega, depth)
        d_omega = dw
        sub = edges[:-1, None] + dw[:, None] * np.linspace(0.0, 1.0, 17)[None, :]
        simpson = np.ones(17)
        simpson[1:-1:2] = 4.0
        simpson[2:-1:2] = 2.0
        s_bin = spectrum(sub) @ simpson / 48.0
        amplitude = np.sqrt(2.0 * s_bin * d_omega)
    else:  # wavenumber_grid
        k_lo, k_hi = dispersion_wavenumber(np.array([w_lo, w_hi]), depth)
        dk = (k_hi - k_lo) / n
        j0 = max(1, int(round(k_lo / dk + 0.5)))
        k = (j0 + np.arange(n)) * dk
        omega = np.sqrt(G * k * (np.tanh(k * depth) if math.isfinite(depth) else 1.0))
        d_omega = _domega_dk(k, omega, depth) * dk
        amplitude = np.sqrt(2.0 * spectrum(omega) * d_omega)
    phase = rng.random(n) * (2.0 * math.pi)
    if sea.spreading is None:
        direction = np.full(n, sea.heading)
    else:
        direction = _spreading_directions(rng, n, sea.heading, sea.spreading.s)
    return WaveComponents(amplitude, omega, k, direction, phase, depth, d_omega)


def regular_wave(amplitude: float, omega: float, heading: float = math.pi, phase: float = 0.0,
                 depth: float | None = None) -> WaveComponents:
    """A single regular (Airy) wave: amplitude [m], frequency [rad/s], direction [rad], phase."""
    for name, v, unit in (("amplitude", amplitude, "m"), ("omega", omega, "rad/s")):
        if not (math.isfinite(v) and v >= 0.0):
            raise ValueError(f"{name} = {v!r} {unit} is outside the allowed range >= 0 {unit}")
    if not omega > 0.0:
        raise ValueError(f"omega = {omega!r} rad/s is outside the allowed range omega > 0 rad/s")
    k = dispersion_wavenumber(np.array([omega]), depth)
    return WaveComponents(np.array([amplitude]), np.array([omega]), k, np.array([heading]),
                          np.array([phase]), math.inf if depth is None else float(depth),
                          np.array([0.0]))
