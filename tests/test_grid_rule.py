"""linearization.grid_rule: the grid's rule against Gaussian integrals in closed form.

The references are Stein's identity E[He_n(t) g(t)] = E[g⁽ⁿ⁾(t)] for t standard normal: for
the ramp g = (t − b)₊ (g'' = δ(t − b)) it gives E[He_n g] = He_(n−2)(b) φ(b) for n ≥ 2,
E[He_1 g] = Q(b) and E[g] = φ(b) − b Q(b); for the step 1(t > b), E[He_n] = He_(n−1)(b) φ(b)
for n ≥ 1 and Q(b) for n = 0 (φ, Q: the standard normal density and upper tail).
"""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.polynomial import hermite_e
from scipy.stats import norm

from suspension_tf.errors import ParameterError
from suspension_tf.linearization.grid_rule import panel_rule, uniform_rule


def _he(n, t):
    return hermite_e.hermeval(t, [0.0] * n + [1.0])


def _ramp_moment(n, b):
    if n == 0:
        return norm.pdf(b) - b * norm.sf(b)
    if n == 1:
        return norm.sf(b)
    return _he(n - 2, b) * norm.pdf(b)


def _step_moment(n, b):
    return norm.sf(b) if n == 0 else _he(n - 1, b) * norm.pdf(b)


def _truncated_moment(n, w):
    """∫ t^n φ(t) dt over [−w, w]: I_n = −2 w^(n−1) φ(w) + (n − 1) I_(n−2) (by parts)."""
    if n % 2:
        return 0.0
    out = 1.0 - 2.0 * norm.sf(w)
    for m in range(2, n + 1, 2):
        out = -2.0 * w ** (m - 1) * norm.pdf(w) + (m - 1) * out
    return out


def test_the_uniform_rule_has_the_gaussian_moments_of_low_degree():
    r = uniform_rule(41, 7.0)
    for n in range(0, 9, 2):
        assert r.weights @ r.axis**n == pytest.approx(_truncated_moment(n, 7.0), rel=1e-7), n


@given(st.floats(-5.0, 5.0))
def test_panels_split_at_a_kink_integrate_the_ramp_exactly(b):
    r = panel_rule(61, 10.0, [b])  # at 10 σ the neglected tails are below 1e-20
    g = np.maximum(r.axis - b, 0.0)
    for n in range(16):
        assert r.weights @ (_he(n, r.axis) * g) == pytest.approx(
            _ramp_moment(n, b), abs=1e-11 * math.sqrt(math.factorial(n))
        ), n


@given(st.floats(-5.0, 5.0))
def test_panels_split_at_a_jump_integrate_the_step_exactly(b):
    r = panel_rule(61, 10.0, [b])
    g = (r.axis > b).astype(float)
    for n in range(16):
        assert r.weights @ (_he(n, r.axis) * g) == pytest.approx(
            _step_moment(n, b), abs=1e-11 * math.sqrt(math.factorial(n))
        ), n


def test_the_uniform_rule_is_second_order_across_a_kink():
    # what the panels are for: the same nodes without the split miss the ramp's moments
    b = 1.5 + 0.5 / 2  # halfway between two nodes
    r = uniform_rule(41, 10.0)
    err = abs(r.weights @ np.maximum(r.axis - b, 0.0) - _ramp_moment(0, b))
    assert err > 1e-4 * _ramp_moment(0, b)


def test_several_breaks_keep_the_smooth_moments_to_the_series_degree():
    """A short panel keeps at least 16 nodes: the truncated moments up to degree 32 (the
    series' ψ_15 ψ_15 at order 8) to 1e-10, where the uniform rule of 41 nodes on ± 7 misses
    degree 32 by 3e-3."""
    r = panel_rule(41, 7.0, [-2.1, 0.0, 1.5, 6.99, 9.0])  # 9.0 is outside: dropped
    assert np.all(np.diff(r.axis) > 0) and len(r.axis) == 4 * 16 + 17  # 5.49 σ: 41 × 5.49 / 14
    for n in range(0, 33, 2):
        exact = _truncated_moment(n, 7.0)
        assert r.weights @ r.axis**n == pytest.approx(exact, rel=1e-10), n
    u = uniform_rule(41, 7.0)
    assert abs(u.weights @ u.axis**32 / _truncated_moment(32, 7.0) - 1.0) > 1e-3


def test_no_break_inside_is_the_uniform_rule():
    a, b = panel_rule(41, 7.0, [8.0]), uniform_rule(41, 7.0)
    assert np.array_equal(a.axis, b.axis) and np.array_equal(a.weights, b.weights)


@pytest.mark.parametrize("nodes", [7, 4.5])
def test_too_few_nodes_is_refused(nodes):
    with pytest.raises(ParameterError, match="nodes must be an integer >= 16, got"):
        panel_rule(nodes, 7.0, [0.0])
