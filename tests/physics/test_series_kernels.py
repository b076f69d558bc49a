"""The small-argument series against the library's cos, sin and exp."""

import numpy as np
import pytest

from physics.series_kernels import SERIES_LIMIT, cis_array, exp_array


def ulps(a, ref):
    return np.max(np.abs(a - ref) / np.spacing(np.maximum(np.abs(ref), 1e-300)))


@pytest.mark.parametrize("scale", [1e-6, 0.1, 1.0])
def test_series_are_within_a_few_ulp(scale):
    x = np.random.default_rng(1).uniform(-scale, scale, 100_000) * SERIES_LIMIT
    c, s, e = np.empty_like(x), np.empty_like(x), np.empty_like(x)
    cis_array(x, x.size, c, s)
    exp_array(x, x.size, e)
    assert ulps(c, np.cos(x)) <= 2.0
    assert ulps(s, np.sin(x)) <= 2.0
    assert ulps(e, np.exp(x)) <= 4.0


def test_large_arguments_take_the_library_functions():
    x = np.array([0.3, -2.5, 40.0, -1e4])
    c, s, e = np.empty(4), np.empty(4), np.empty(4)
    cis_array(x, 4, c, s)
    exp_array(x, 4, e)
    np.testing.assert_array_equal(c, np.cos(x))
    np.testing.assert_array_equal(s, np.sin(x))
    np.testing.assert_allclose(e, np.exp(x), rtol=1e-15)


def test_only_the_first_n_are_written():
    x = np.full(5, 0.2)
    c = np.full(5, 7.0)
    s = np.full(5, 7.0)
    cis_array(x, 3, c, s)
    assert c[3] == 7.0 and s[4] == 7.0 and c[2] == pytest.approx(np.cos(0.2), rel=1e-15)
