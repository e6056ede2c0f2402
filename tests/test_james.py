import itertools
import math

import numpy as np
import pytest
import scipy.integrate
from hypothesis import given, settings
from hypothesis import strategies as st

from suspension_tf import UnstableSystemError, james_integral

# The table of James, Nichols & Phillips (1947), ascending coefficients c0.., d0..
# (docs/reference.md, with its source).


def table(c, d):
    n = len(d) - 1
    c = list(c) + [0.0] * (n - len(c))
    if n == 1:
        return c[0] ** 2 / (2 * d[0] * d[1])
    if n == 2:
        return (c[1] ** 2 * d[0] + c[0] ** 2 * d[2]) / (2 * d[0] * d[1] * d[2])
    if n == 3:
        c0, c1, c2 = c
        d0, d1, d2, d3 = d
        return (c2**2 * d0 * d1 + (c1**2 - 2 * c0 * c2) * d0 * d3 + c0**2 * d2 * d3) / (
            2 * d0 * d3 * (d1 * d2 - d0 * d3)
        )
    c0, c1, c2, c3 = c
    d0, d1, d2, d3, d4 = d
    num = (
        c3**2 * (d0 * d1 * d2 - d0**2 * d3)
        + (c2**2 - 2 * c1 * c3) * d0 * d1 * d4
        + (c1**2 - 2 * c0 * c2) * d0 * d3 * d4
        + c0**2 * (d2 * d3 * d4 - d1 * d4**2)
    )
    return num / (2 * d0 * d4 * (d1 * d2 * d3 - d0 * d3**2 - d1**2 * d4))


stable_pole = st.tuples(st.floats(0.05, 20.0), st.floats(0.0, 30.0))  # (-σ, ω)


@st.composite
def rational(draw, max_order=5):
    """A strictly proper c/d with Hurwitz d of an order drawn in [1, max_order], exactly."""
    order = draw(st.integers(1, max_order))
    poles = []
    while len(poles) < order:
        sig, om = draw(stable_pole)
        if om > 0.5 and len(poles) + 2 <= order:
            poles += [complex(-sig, om), complex(-sig, -om)]
        else:
            poles.append(complex(-sig, 0.0))
    d = np.real(np.poly(poles))
    c = draw(st.lists(st.floats(-5.0, 5.0), min_size=order, max_size=order))
    return np.array(c), d


@settings(max_examples=200)
@given(rational(max_order=4))
def test_recursion_equals_table_up_to_order_4(cd):
    c, d = cd
    assert 1 <= len(d) - 1 <= 4  # every drawn case is checked against the table
    ref = table(c[::-1], d[::-1])
    assert james_integral(c, d) == pytest.approx(ref, rel=1e-9, abs=1e-300)


@settings(max_examples=60)
@given(rational(max_order=7))
def test_recursion_equals_quadrature_any_order(cd):
    c, d = cd

    def f(w):
        return abs(np.polyval(c, 1j * w) / np.polyval(d, 1j * w)) ** 2

    marks = sorted({abs(r.imag) for r in np.roots(d)} | {0.0})
    total = sum(
        scipy.integrate.quad(f, a, b, epsabs=0, epsrel=1e-12, limit=1000)[0]
        for a, b in itertools.pairwise(marks)
    )
    total += scipy.integrate.quad(f, marks[-1], np.inf, epsabs=0, epsrel=1e-12, limit=1000)[0]
    ref = 2 * total / (2 * math.pi)
    assert james_integral(c, d) == pytest.approx(ref, rel=1e-7, abs=1e-14 * abs(ref) + 1e-300)


def test_order_one_and_leading_zeros():
    assert james_integral([1.0], [1.0, 2.0]) == 0.25
    assert james_integral([0.0, 0.0, 1.0], [1.0, 2.0]) == 0.25


def test_unstable_and_improper():
    with pytest.raises(UnstableSystemError, match="Hurwitz"):
        james_integral([1.0], [1.0, -1.0, 2.0])
    with pytest.raises(UnstableSystemError):
        james_integral([1.0], [1.0, 0.0, 4.0])  # undamped
    with pytest.raises(ValueError, match="degree"):
        james_integral([1.0, 0.0], [1.0, 2.0])
