"""The readings of a decay's natural period
(:func:`physics.seakeeping.validation.decay_period_readings`) against closed forms for constant
coefficients, and what they give for the reference ro-pax."""

import math

import numpy as np
import pytest

from physics.config import load
from physics.config.hull import ShipConfig
from physics.config.seakeeping import SeakeepingConfig
from physics.hydro.database import load_database
from physics.seakeeping.ship import build_ship_motions
from physics.seakeeping.validation import decay_period_readings, first_cycle_period

M, C, ZETA = 2.0e7, 1.6e7, 0.2   # kg, N/m, -: omega_n 0.894 rad/s, T_n 7.02 s
WN = math.sqrt(C / M)
B = 2.0 * ZETA * math.sqrt(C * M)
OMEGA = np.linspace(0.01, 30.0, 3000)   # to the reference's omega_max: no high-frequency tail


def analytic_decay(t):
    """x(t) / x0 of m x'' + b x' + c x = 0 from rest at x0."""
    wd = WN * math.sqrt(1.0 - ZETA**2)
    return np.exp(-ZETA * WN * t) * (np.cos(wd * t) + ZETA / math.sqrt(1 - ZETA**2)
                                     * np.sin(wd * t))


@pytest.fixture(scope="module")
def constant():
    half = 0.5 * M  # split into inertia and a constant added mass (A_inf = A)
    return decay_period_readings(OMEGA, np.full_like(OMEGA, half), np.full_like(OMEGA, B),
                                 half, half, C, duration=40.0)


def test_first_cycle_reading_is_exact_for_a_damped_oscillator():
    t = np.arange(0.0, 40.0, 0.05)
    tn, zeta = first_cycle_period(t, 0.3 * analytic_decay(t), 0.3)
    assert tn == pytest.approx(2 * math.pi / WN, rel=2e-4)  # parabola through 0.05 s samples
    assert zeta == pytest.approx(ZETA, rel=1e-3)
    with pytest.raises(ValueError, match="does not cross"):
        first_cycle_period(t, np.exp(-t), 1.0)


def test_readings_of_a_constant_coefficient_oscillator(constant):
    """All readings have closed forms here: T_n for the estimate, the fit and the first cycle
    (measured within 0.02 %; tolerance 0.1 %: the inverse Fourier transform's midpoint rule,
    and its B falls to 0 below 0.01 rad/s);
    T_n / sqrt(1 - 2 zeta^2) for the response peak; the decay spectrum's peak against the
    zero-padded FFT of the analytic record (0.5 %: its frequency step)."""
    tn = 2 * math.pi / WN
    assert constant["estimate"] == pytest.approx(tn, rel=1e-6)
    assert constant["fit"] == pytest.approx(tn, rel=1e-3)
    assert constant["first_cycle"] == pytest.approx(tn, rel=1e-3)
    assert constant["response_peak"] == pytest.approx(tn / math.sqrt(1 - 2 * ZETA**2), rel=1e-3)
    dt, n = 0.05, 2**20
    t = np.arange(int(200 / dt)) * dt
    spec = np.abs(np.fft.rfft(analytic_decay(t), n))
    w = 2 * math.pi * np.fft.rfftfreq(n, dt)
    assert constant["decay_spectrum_peak"] == pytest.approx(2 * math.pi / w[np.argmax(spec)],
                                                            rel=0.005)


def test_the_readings_part_for_the_ropax_pitch_not_for_its_roll():
    """Exact linear decays from the database (no time-domain model). Roll, damped at 2 % of
    critical: the readings agree within 1 %. Pitch, damped at about 23 % over a band where
    A55 changes by 60 %: they span more than twice the 3 % tolerance of the validation target on the
    decay period against the estimate (measured: -0.8 % for the decay spectrum's
    peak to +7.7 % for the fitted damped cosine; heave -3.3 % to +0.9 %), so which reading is
    "the period" decides the comparison, and no physics of the time-domain model enters it."""
    ship = load(ShipConfig, "ships/ropax.yaml")
    db = load_database(ship)
    _, part = build_ship_motions(ship, load(SeakeepingConfig, "seakeeping/ropax.yaml"),
                                 speed=0.0)
    spans = {}
    for dof, i, inertia, duration in (("roll", 3, part.inertia[0, 0], 160.0),
                                      ("pitch", 4, part.inertia[1, 1], 40.0)):
        r = decay_period_readings(db.omega.values, db.added_mass.values[:, i, i],
                                  db.radiation_damping.values[:, i, i],
                                  float(db.added_mass_inf.values[i, i]), inertia,
                                  part.stiffness[i, i], duration=duration)
        assert r["estimate"] == pytest.approx(2 * math.pi / part.uncoupled_frequencies[dof],
                                              rel=1e-6)
        rel = np.array([v / r["estimate"] - 1.0 for v in r.values()])
        spans[dof] = rel.max() - rel.min()
        print(dof, {k: f"{v / r['estimate'] - 1:+.1%}" for k, v in r.items()})
    assert spans["roll"] < 0.01
    assert spans["pitch"] > 0.06
