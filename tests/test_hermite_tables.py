"""linearization.hermite_tables: the series' Hermite algebra against numpy's Hermite_e module
(an independent implementation: hermeval, hermemul) and direct quadrature."""

import itertools
import math

import numpy as np
import pytest
from numpy.polynomial import hermite_e

from suspension_tf.linearization import hermite_tables as ht
from suspension_tf.linearization.hermite_tables import (
    hermite_table,
    product_coefficients,
    tables,
)


def test_the_table_is_numpys_hermite_e_normalized():
    t = np.linspace(-6.0, 6.0, 13)
    table = hermite_table(t, 14)
    for r in range(15):
        ref = hermite_e.hermeval(t, [0.0] * r + [1.0]) / math.sqrt(math.factorial(r))
        assert np.allclose(table[r], ref, rtol=1e-12, atol=1e-12), r


@pytest.mark.parametrize("p", range(9))
def test_the_product_rule_is_numpys_hermemul(p):
    for q in range(9):
        series = np.zeros(p + q + 1)
        for r, c in product_coefficients(p, q):
            series[r] += c / math.sqrt(math.factorial(r))
        ref = hermite_e.hermemul([0.0] * p + [1.0], [0.0] * q + [1.0])
        ref = ref / math.sqrt(math.factorial(p) * math.factorial(q))
        assert np.allclose(series, ref, rtol=1e-12, atol=1e-12), (p, q)


def test_the_normalized_polynomials_are_orthonormal_on_the_grid():
    tab = tables(2, 2, 4, 4, 201, 10.0)  # ψ_0 … ψ_8: degree 16 products
    w = tab.weights
    gram = (tab.psi * w) @ tab.psi.T
    assert np.allclose(gram, np.eye(len(gram)), atol=1e-10)


@pytest.mark.parametrize("k", [1, 2, 3])
def test_grid_products_are_the_direct_quadrature(k):
    """E[ψ_a ψ_b f] from the force's Hermite moments and the product rule, against the sum
    over the nodes of ψ_a ψ_b f w, for a force with a jump and a kink."""
    tab = tables(k + 1, k, 5, 2, 15, 6.0)
    u = np.stack(np.meshgrid(*[tab.axis] * k, indexing="ij"), axis=-1).reshape(-1, k)
    f = np.sign(u[:, 0]) + np.abs(u[:, -1]) * u[:, 0] ** 2
    w = np.prod(np.interp(u, tab.axis, tab.weights), axis=1)

    def psi(multi):
        return np.prod([np.interp(u[:, i], tab.axis, tab.psi[n]) for i, n in enumerate(multi)],
                       axis=0)  # fmt: skip

    got = tab.grid_products(f)[0]
    ref = np.array([[np.sum(w * f * psi(a) * psi(b)) for b in tab.ub] for a in tab.ua])
    assert np.allclose(got, ref, rtol=1e-10, atol=1e-12)


def test_the_series_keeps_its_degree_rule():
    tab = tables(4, 2, 6, 2, 11, 4.0)
    assert all(1 <= sum(be) <= 6 and sum(be[2:]) <= 2 for be in tab.betas)
    assert (0, 0, 1, 1) in tab.betas and (0, 0, 3, 0) not in tab.betas
    assert tab.norms[tab.betas.index((2, 0, 1, 0)) - 0] == pytest.approx(math.sqrt(2.0))


def test_the_grid_led_series_keeps_its_degree_rule():
    """Above its base order the grid-led series keeps every term of the base series and the
    terms with j Hermite factors up to degree order − 2 j: a downward-closed set (lowering any
    index keeps a term in it), which the moment equations of quasi-moment neglect need."""
    base = set(tables(5, 3, 8, 2, 11, 4.0).betas)
    led = tables(5, 3, 14, 2, 11, 4.0, base=8).betas
    assert base <= set(led)
    for be in set(led) - base:
        j = sum(be[3:])
        assert j <= 2 and 8 < sum(be) <= 14 - 2 * j
    assert (14, 0, 0, 0, 0) in led and (11, 0, 0, 1, 0) in led and (8, 0, 0, 1, 1) in led
    assert (12, 0, 0, 1, 0) not in led and (10, 0, 0, 0, 2) not in led
    kept = set(led)
    for be in led:
        for i, n in enumerate(be):
            if n:
                lower = (*be[:i], n - 1, *be[i + 1 :])
                assert sum(lower) == 0 or lower in kept, (be, lower)
    assert tables(5, 3, 8, 2, 11, 4.0, base=8).betas == tables(5, 3, 8, 2, 11, 4.0).betas


@pytest.mark.parametrize(("dim", "degree"), [(1, 5), (3, 6), (5, 4)])
def test_the_multi_indices_are_each_degrees_all_in_reverse_lexicographic_order(dim, degree):
    """The series' index set, built by compositions, is the brute-force one: every multi-index
    of degree 0 … ``degree`` once, degree by degree, each degree's in reverse lexicographic
    order (the columns' layout)."""
    brute = [a for n in range(degree + 1)
             for a in sorted((a for a in itertools.product(range(n + 1), repeat=dim)
                              if sum(a) == n), reverse=True)]  # fmt: skip
    assert ht._lower(dim, degree) == brute
