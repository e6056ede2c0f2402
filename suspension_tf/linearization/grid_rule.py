"""The quadrature rule of a closure's grid states: uniform, or split where the force is not smooth.

The series' grid integrals are E_φ[g(t)] = ∫ g(t) φ(t) dt per grid state (t in reference
standard deviations, φ the standard normal density), truncated at ± ``width``. For a smooth g
the uniform trapezoid rule is spectrally accurate there (the integrand and its derivatives
vanish at the ends). A kink or a jump of g between two nodes makes it second order: a bump
stop's kink at 1.5 σ moves the quarter car's small mean deflection by up to 16 % of Monte
Carlo's between 41 and 161 nodes (docs/derived-closure.md, section `breaks`). Splitting the
range at the known non-smooth points into Gauss–Legendre panels makes each panel's integrand
smooth and the rule high order again, with a few more nodes.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

__all__ = ["GridRule", "panel_rule", "uniform_rule"]

MIN_PANEL_NODES = 16
"""Fewest Gauss–Legendre nodes in a panel (the stretch between two breaks): exact for
polynomials of degree 31, the highest the order-8 series integrates (ψ_15 ψ_15 φ ... with a
smooth force, which the rule then sees as a smooth factor)."""


@dataclass(frozen=True)
class GridRule:
    """Nodes and weights of one grid state, in reference standard deviations.

    Attributes
    ----------
    axis : ndarray
        The nodes t_i, increasing, inside [−width, width].
    weights : ndarray
        w_i with Σ w_i g(t_i) ≈ ∫ g(t) φ(t) dt (φ, the standard normal density, included).
    """

    axis: np.ndarray
    weights: np.ndarray


@functools.lru_cache(maxsize=64)
def _legendre(n):
    return np.polynomial.legendre.leggauss(n)


def uniform_rule(nodes: int, width: float) -> GridRule:
    """The trapezoid rule on ``nodes`` equally spaced points of [−width, width].

    Examples
    --------
    >>> r = uniform_rule(61, 10.0)  # beyond ± 10 the tails are below 1e-20
    >>> round(float(r.weights @ r.axis**2), 12)  # E[t²] = 1
    1.0
    """
    axis = np.linspace(-width, width, nodes)
    w = (axis[1] - axis[0]) * np.exp(-0.5 * axis**2) / math.sqrt(2.0 * math.pi)
    w[[0, -1]] *= 0.5
    return GridRule(axis, w)


def panel_rule(nodes: int, width: float, breaks) -> GridRule:
    """Gauss–Legendre panels on [−width, width], split at ``breaks``.

    A panel (the stretch between two breaks) gets the nodes the uniform rule of ``nodes``
    nodes would give its length, and at least :data:`MIN_PANEL_NODES`: the series' integrands
    are polynomials of degree up to 2 (2N − 1) times the Gaussian and the force, which a short
    panel must still resolve. The rule therefore has ``nodes`` nodes or a few more. Breaks
    outside the range, or closer than 1e-9 to an end or to each other, are dropped; without a
    break inside, it is :func:`uniform_rule`.

    Parameters
    ----------
    nodes : int
        Nodes of the uniform rule it stands for (≥ :data:`MIN_PANEL_NODES`).
    width : float
        Half-width of the range, standard deviations.
    breaks : sequence of float
        Where the integrand has a kink or a jump, standard deviations.

    Examples
    --------
    A ramp (t − 1.3)₊ has E = φ(1.3) − 1.3 (1 − Φ(1.3)) = 0.0455...:

    >>> import numpy as np
    >>> from scipy.stats import norm
    >>> exact = norm.pdf(1.3) - 1.3 * norm.sf(1.3)
    >>> r = panel_rule(61, 10.0, [1.3])
    >>> bool(abs(r.weights @ np.maximum(r.axis - 1.3, 0.0) - exact) < 1e-12)
    True
    """
    if not (isinstance(nodes, int) and nodes >= MIN_PANEL_NODES):
        raise ParameterError(f"nodes must be an integer >= {MIN_PANEL_NODES}, got {nodes!r}")
    inside = sorted(float(b) for b in np.ravel(breaks) if abs(b) < width - 1e-9)
    edges = [-width]
    for b in inside:
        if b - edges[-1] > 1e-9:
            edges.append(b)
    edges.append(width)
    if len(edges) == 2:
        return uniform_rule(nodes, width)
    axis, weights = [], []
    for lo, hi in itertools.pairwise(edges):
        n = max(MIN_PANEL_NODES, math.ceil(nodes * (hi - lo) / (2.0 * width)))
        x, w = _legendre(n)
        t = 0.5 * (hi - lo) * x + 0.5 * (hi + lo)
        axis.append(t)
        weights.append(0.5 * (hi - lo) * w * np.exp(-0.5 * t**2) / math.sqrt(2.0 * math.pi))
    return GridRule(np.concatenate(axis), np.concatenate(weights))
