"""The static clairvoyant-machine estimate of load smoothing."""

import dataclasses

import numpy as np
import pytest

from agents.bounds import clairvoyant_residual_std, machine_capacities
from physics.config import load
from physics.config.propulsion import PropulsionConfig


def test_residual_of_a_sine_beyond_the_capacity():
    """d = A sin: with capacity c >= A nothing remains; with c = 0 all of it; in between the
    residual (A sin - c)+ has the closed-form variance of a clipped sine."""
    t = np.linspace(0.0, 200.0 * np.pi, 400001)[:-1]
    a = 2.0
    p = 10.0 + a * np.sin(t)
    assert clairvoyant_residual_std(p, 2.0, 2.0) == pytest.approx(0.0, abs=1e-12)
    assert clairvoyant_residual_std(p, 0.0, 0.0) == pytest.approx(a / np.sqrt(2), rel=1e-6)
    c = 1.0  # symmetric capacity a/2: residual a sin - c where |a sin| > c
    th0 = np.arcsin(c / a)
    th = np.linspace(th0, np.pi - th0, 200001)
    mean_sq = 2 * np.trapezoid((a * np.sin(th) - c) ** 2, th) / (2 * np.pi)
    assert clairvoyant_residual_std(p, c, c) == pytest.approx(np.sqrt(mean_sq), rel=1e-4)


def test_reference_plant_capacities():
    prop = load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")
    pto, pti = machine_capacities(prop.machine, prop.hotel)
    assert (pto, pti) == (1.3e6, 2.3e6)          # 0.5 MW of hotel load on each machine
    hotel = dataclasses.replace(prop.hotel, through_pto=False)
    assert machine_capacities(prop.machine, hotel) == (1.8e6, 1.8e6)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="two samples"):
        clairvoyant_residual_std(np.ones(1), 1.0, 1.0)
    with pytest.raises(ValueError, match=">= 0"):
        clairvoyant_residual_std(np.ones(5), -1.0, 1.0)
