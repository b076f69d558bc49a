"""The empirical head-wave added resistance (STAwave-2 type) and its estimate for the ro-pax."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from physics.config import load
from physics.config.seakeeping import KNOT, SeakeepingConfig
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
    fr = u / math.sqrt(9.81 * 180.0)
    w_peak = 1.17 * fr**-0.143 / (math.sqrt(180.0 / 9.81) * 0.25 ** (1 / 3))
    w = np.linspace(0.2, 1.5, 2601)
    r = motion_added_resistance(w, u, **SHIP)
    assert w[np.argmax(r)] == pytest.approx(w_peak, abs=1e-3)
    height = 4 * 60.3 * 0.5806**1.34 * fr**1.5 * math.exp(-3.5 * fr)
    assert r.max() / (1025 * 9.81 * 28.0**2 / 180.0) == pytest.approx(height, rel=1e-4)


def test_reflection_part_limits():
    u = 20.0 * KNOT
    fr = u / math.sqrt(9.81 * 180.0)
    short, long_ = reflection_added_resistance(np.array([4.0, 0.05]), u, lpp=180.0, beam=28.0,
                                               draft=6.6)
    assert short == pytest.approx(0.5 * 1025 * 9.81 * 28.0 * (1 + 5 * fr), rel=1e-3)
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
    model's mean wave force at its reduced speed is -0.63 MN, about 1.5 x this estimate."""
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
