"""The empirical head-wave added resistance (STAwave-2 type) and its estimate for the ro-pax."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from physics.config import load
from physics.config.seakeeping import SeakeepingConfig
from physics.constants import KNOT, RHO_SEAWATER, G
from physics.seakeeping.added_resistance import (
    irregular_added_resistance,
    motion_added_resistance,
    reflection_added_resistance,
)
from physics.seakeeping.dynamics_kernels import resistance
from physics.waves.spectrum import jonswap

SHIP = {"lpp": 180.0, "beam": 28.0, "draft": 6.6, "cb": 0.5806, "kyy": 0.25}


def test_motion_part_peaks_at_the_scaled_frequency_with_the_fitted_height():
    u = 20.0 * KNOT
    fr = u / math.sqrt(G * 180.0)
    w_peak = 1.17 * fr**-0.143 / (math.sqrt(180.0 / G) * 0.25 ** (1 / 3))
    w = np.linspace(0.2, 1.5, 2601)
    r = motion_added_resistance(w, u, **SHIP)
    assert w[np.argmax(r)] == pytest.approx(w_peak, abs=1e-3)
    height = 4 * 60.3 * 0.5806**1.34 * fr**1.5 * math.exp(-3.5 * fr)
    assert r.max() / (RHO_SEAWATER * G * 28.0**2 / 180.0) == pytest.approx(height, rel=1e-4)


def test_reflection_part_limits():
    u = 20.0 * KNOT
    fr = u / math.sqrt(G * 180.0)
    short, long_ = reflection_added_resistance(np.array([4.0, 0.05]), u, lpp=180.0, beam=28.0,
                                               draft=6.6)
    assert short == pytest.approx(0.5 * RHO_SEAWATER * G * 28.0 * (1 + 5 * fr), rel=1e-3)
    assert long_ < 1e-6 * short


def test_out_of_range_ship_is_refused():
    with pytest.raises(ValueError, match="C_B"):
        motion_added_resistance([0.5], 10.0, lpp=180.0, beam=28.0, draft=6.6, cb=0.4, kyy=0.25)


def test_ropax_estimate_in_heavy_head_seas():
    """The independent estimate the time-domain model's speed loss is compared with (see
    test_seakeeping_ropax.py::test_speed_drop_in_heavy_head_seas_and_no_blow_up): in Hs 6.5 m,
    Tz 12.5 s head seas at 20 kn, R_AW = 0.33 MN (motions) + 0.09 MN (reflection; 0.04 MN
    without the speed factor), and at the thrust of 24 kn in calm water the speed falls to
    21.2 kn (a 2.8 kn loss; 2.4 kn without the reflection speed factor). The time-domain
    model (test_seakeeping_ropax.py::test_speed_drop_in_heavy_head_seas_and_no_blow_up) loses
    2.33 kn; its mean wave force in earth x at its reduced speed, 21.7 kn, is -0.38 MN
    (Froude-Krylov and hydrostatic -0.74, diffraction -0.14, radiation +0.54, the added-mass
    inertia of the turning hull about +0.04 MN; seed 1, 600-3,600 s)."""
    sk = load(SeakeepingConfig, "seakeeping/ropax.yaml")
    res_u = np.array(sk.resistance.speeds_kn) * KNOT
    res_r = np.array(sk.resistance.resistance_kn) * 1e3
    w = np.linspace(0.05, 3.0, 6001)
    s = jonswap(w, 6.5, tz=12.5, gamma=3.3)
    ml, rl = irregular_added_resistance(w, s, 20.0 * KNOT, **SHIP)
    assert ml == pytest.approx(0.33e6, rel=0.03)
    assert rl == pytest.approx(0.09e6, rel=0.05)
    thrust = float(resistance(res_u, res_r, 24.0 * KNOT))

    def surplus(kn, factor=True):
        a, b = irregular_added_resistance(w, s, kn * KNOT, reflection_speed_factor=factor,
                                          **SHIP)
        return thrust - float(resistance(res_u, res_r, kn * KNOT)) - a - b

    drop = 24.0 - brentq(surplus, 17.0, 24.0)
    drop0 = 24.0 - brentq(lambda kn: surplus(kn, False), 17.0, 24.0)
    print(f"empirical speed loss at constant thrust: {drop:.2f} kn ({drop0:.2f} kn without the "
          "reflection speed factor)")
    assert 2.6 < drop < 3.0 and 2.3 < drop0 < drop


def _td_and_empirical(omegas):
    from physics.config.hull import ShipConfig
    from physics.seakeeping.ship import build_ship_motions
    from physics.seakeeping.validation import regular_wave_added_resistance

    ship = load(ShipConfig, "ships/ropax.yaml")
    sk = load(SeakeepingConfig, "seakeeping/ropax.yaml")
    u = 20.0 * KNOT
    sm, _ = build_ship_motions(ship, sk, speed=u)
    norm = RHO_SEAWATER * G * 28.0**2 / 180.0
    td = np.array([regular_wave_added_resistance(sm, w, speed=u) for w in omegas]) / norm
    emp = (motion_added_resistance(omegas, u, **SHIP)
           + reflection_added_resistance(omegas, u, lpp=180.0, beam=28.0, draft=6.6)) / norm
    for w, a, b in zip(omegas, td, emp, strict=True):
        lam = 2 * np.pi * G / w**2 / 180.0
        print(f"omega {w:.2f} rad/s, lambda/L {lam:.2f}: model {a:.2f}, empirical {b:.2f}")
    return td, emp


@pytest.mark.slow
def test_regular_wave_added_resistance_peaks_where_the_empirical_one_does(tmp_path):
    """Regular head waves of 1 m at 20 kn (speed held), sigma_aw = R_aw / (rho g zeta^2 B^2/L).
    Measured: model 0.96 / 5.22 / 7.96 / 4.75 / 0.70 at lambda/L 1.94 / 1.27 / 1.09 / 0.89 /
    0.70, empirical 1.00 / 5.94 / 5.42 / 3.21 / 2.35: the peaks lie at lambda/L 1.1-1.3 in both,
    the model's 1.5 x the empirical height (the empirical formula is a fit with a scatter of
    tens of per cent; the blended model lacks the second-order waterline and velocity terms of
    the radiated and diffracted waves); below lambda/L ~ 0.8 the model has almost no added
    resistance (no mean diffraction force in the blended model: the reflection part is
    missing)."""
    from physics.seakeeping.validation import plot_added_resistance_comparison

    omegas = np.array([0.42, 0.52, 0.56, 0.62, 0.70])
    td, emp = _td_and_empirical(omegas)
    # the figure of docs/seakeeping_added_resistance.png (there with 13 frequencies)
    plot_added_resistance_comparison(omegas, td, emp, 180.0, tmp_path / "raw.png", speed_kn=20.0)
    assert (tmp_path / "raw.png").stat().st_size > 10_000
    assert np.argmax(td) in (1, 2) and np.argmax(emp) in (1, 2)
    assert td.max() < 1.7 * emp.max()
    assert td[-1] < 0.5 * emp[-1]


@pytest.mark.slow
def test_long_wave_added_resistance_is_small():
    """In long head waves the added resistance is small, as the empirical one: the ship follows
    the wave. Measured sigma_aw: -0.25 (empirical 0.14) at lambda/L 2.8, 0.96 (1.00) at 1.94,
    against a peak of about 8. The check of the rotation term of the mean force (Pinkster's
    alpha x F^(1) with the *total* first-order force): with the radiation and diffraction forces
    applied along earth axes instead of turning with the hull the model gave 1.15 and 2.90
    here, 3-8 x the empirical values (physics.seakeeping.dynamics_kernels)."""
    td, emp = _td_and_empirical(np.array([0.35, 0.42]))
    assert abs(td[0]) < 0.5
    assert td[1] == pytest.approx(emp[1], rel=0.3)
