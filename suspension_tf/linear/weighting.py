"""ISO 2631-1 frequency weighting of whole-body vibration (Wk, vertical; Wd, horizontal).

ISO 2631-1:1997 weights an acceleration before its RMS is taken. Each weighting is the product
of four analogue filters (s = j2πf, ωi = 2π fi):

* band-limiting high pass ``Hh = s² / (s² + √2 ω1 s + ω1²)``;
* band-limiting low pass ``Hl = ω2² / (s² + √2 ω2 s + ω2²)``;
* acceleration–velocity transition ``Ht = (ω4²/ω3) (s + ω3) / (s² + (ω4/Q4) s + ω4²)``;
* upward step ``Hs = (s² + (ω5/Q5) s + ω5²) / (s² + (ω6/Q6) s + ω6²)`` (Wk only).

Multiplied out, the order-8 polynomials of Wk span about twelve orders of magnitude, so the
filter is realised here as a cascade of its second-order sections, each with states scaled by
its natural frequency. Two routes give the weighted variance of a linear system's output:
the Lyapunov equation of that cascade in series with the system (:func:`weighting_filter`),
and, for arrays of designs, :func:`weighted_variance`, which needs no state space at all.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from ..errors import ParameterError

__all__ = [
    "COMFORT_REACTIONS",
    "WEIGHTINGS",
    "WeightingParameters",
    "comfort_reaction",
    "frequency_weighting",
    "weighted_variance",
    "weighting_filter",
    "weighting_sections",
]

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class WeightingParameters:
    """Corner frequencies (Hz) and quality factors of an ISO 2631-1 weighting (its Table 3).

    ``f5 = None`` means no upward step (Hs = 1).
    """

    f1: float
    f2: float
    f3: float
    f4: float
    q4: float
    f5: float | None = None
    q5: float | None = None
    f6: float | None = None
    q6: float | None = None


WEIGHTINGS = {
    "k": WeightingParameters(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
    "d": WeightingParameters(0.4, 100.0, 2.0, 2.0, 0.63),
}
"""Wk: vertical, seated (comfort and health). Wd: horizontal."""

COMFORT_REACTIONS = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, math.inf, "extremely uncomfortable"),
)
"""Likely reactions to the overall weighted RMS a_w in m/s² (ISO 2631-1 Annex C, indicative;
the bands overlap on purpose)."""


def _key(weighting):
    key = str(weighting).lower().removeprefix("w")
    if key not in WEIGHTINGS:
        raise ParameterError(f"weighting must be one of 'Wk', 'Wd', got {weighting!r}")
    return key


def _parameters(weighting):
    return WEIGHTINGS[_key(weighting)]


def weighting_sections(weighting: str = "k"):
    """The second-order sections of a weighting: list of (numerator, denominator), rad/s.

    Coefficients in descending powers of s, three each, in the order Hs, Hh, Ht, Hl (the
    cascade order of :func:`weighting_filter`; Hs is left out of Wd).

    Examples
    --------
    >>> len(weighting_sections("k")), len(weighting_sections("d"))
    (4, 3)
    """
    p = _parameters(weighting)
    w1, w2, w3, w4 = (_TWO_PI * f for f in (p.f1, p.f2, p.f3, p.f4))
    sections = []
    if p.f5 is not None:
        w5, w6 = _TWO_PI * p.f5, _TWO_PI * p.f6
        sections.append(([1.0, w5 / p.q5, w5 * w5], [1.0, w6 / p.q6, w6 * w6]))
    sections += [
        ([1.0, 0.0, 0.0], [1.0, math.sqrt(2.0) * w1, w1 * w1]),
        ([0.0, w4 * w4 / w3, w4 * w4], [1.0, w4 / p.q4, w4 * w4]),
        ([0.0, 0.0, w2 * w2], [1.0, math.sqrt(2.0) * w2, w2 * w2]),
    ]
    return sections


def frequency_weighting(frequency, weighting: str = "k"):
    """Complex frequency response of an ISO 2631-1 weighting at ``frequency`` (Hz).

    Parameters
    ----------
    frequency : array_like
        Frequency f, Hz.
    weighting : {"k", "d"}, optional
        Wk (vertical, the default) or Wd (horizontal).

    Returns
    -------
    ndarray of complex
        Dimensionless.

    Examples
    --------
    >>> round(float(abs(frequency_weighting(1.0))), 3)  # the standard's table: 0.482
    0.482
    """
    s = _TWO_PI * 1j * np.asarray(frequency, dtype=float)
    h = np.ones_like(s)
    for num, den in weighting_sections(weighting):
        h = h * np.polyval(num, s) / np.polyval(den, s)
    return h


def _section_matrices(num, den):
    """Scaled realisation of (b2 s² + b1 s + b0)/(s² + a1 s + a0): states O(1) at resonance."""
    b2, b1, b0 = num
    _, a1, a0 = den
    w = math.sqrt(a0)
    p1, p0 = b1 - b2 * a1, b0 - b2 * a0
    return (
        np.array([[0.0, w], [-w, -a1]]),
        np.array([[0.0], [w]]),
        np.array([[p0 / (w * w), p1 / w]]),
        np.array([[b2]]),
    )


def weighting_matrices(weighting: str = "k"):
    """(A, B, C, D) of the weighting as a cascade of scaled second-order sections."""
    a = np.zeros((0, 0))
    b = np.zeros((0, 1))
    c = np.zeros((1, 0))
    d = np.ones((1, 1))
    for num, den in weighting_sections(weighting):
        a2, b2, c2, d2 = _section_matrices(num, den)
        n1 = a.shape[0]
        a = np.block([[a, np.zeros((n1, 2))], [b2 @ c, a2]])
        b = np.vstack([b, b2 @ d])
        c = np.hstack([d2 @ c, c2])
        d = d2 @ d
    return a, b, c, d


def weighting_filter(weighting: str = "k") -> control.StateSpace:
    """The weighting as a python-control system: acceleration in, weighted acceleration out.

    Both signals in m/s². Strictly proper (D = 0) for Wk and Wd.

    Examples
    --------
    >>> sys = weighting_filter()
    >>> sys.nstates, sys.input_labels, sys.output_labels
    (8, ['acceleration'], ['weighted_acceleration'])
    """
    a, b, c, d = weighting_matrices(weighting)
    n = a.shape[0]
    return control.ss(
        a,
        b,
        c,
        d,
        inputs=["acceleration"],
        outputs=["weighted_acceleration"],
        states=[f"w{i}" for i in range(n)],
        name=f"iso2631_w{_key(weighting)}",
    )


def _residues(weighting):
    """Poles λ_i of the weighting and ρ_i = Res_{s=λ_i} W(s) W(-s) (cached per weighting)."""
    cached = _RESIDUE_CACHE.get(weighting)
    if cached is not None:
        return cached
    sections = weighting_sections(weighting)
    poles, rho = [], []
    for i, (num, den) in enumerate(sections):
        for p in np.roots(den):
            r = np.polyval(num, p) / np.polyval(np.polyder(den), p)
            for j, (n2, d2) in enumerate(sections):
                if j != i:
                    r *= np.polyval(n2, p) / np.polyval(d2, p)
            mirror = np.prod([np.polyval(n2, -p) / np.polyval(d2, -p) for n2, d2 in sections])
            poles.append(p)
            rho.append(r * mirror)
    out = (np.array(poles), np.array(rho))
    _RESIDUE_CACHE[weighting] = out
    return out


_RESIDUE_CACHE: dict = {}
_CAUSAL_CACHE: dict = {}


def _causal_system(p):
    """Index, sign and quadratic-form arrays that build the p×p causal-part system at once."""
    if p not in _CAUSAL_CACHE:
        i, j = np.meshgrid(np.arange(p), np.arange(p), indexing="ij")
        idx = 2 * i - j
        inside = (idx >= 0) & (idx <= p)
        take = np.where(inside, idx, p + 1)  # column p + 1 of the padded array is 0
        sign = np.where(inside, 2.0 * (-1.0) ** j, 0.0)
        quad = np.zeros((p * p, p))
        for row in range(p):
            for ll in range(p):
                if 0 <= 2 * row - ll < p:
                    quad[ll * p + (2 * row - ll), row] += (-1.0) ** ll
        _CAUSAL_CACHE[p] = (take, sign, quad)
    return _CAUSAL_CACHE[p]


def weighted_variance(numerator, denominator, scale, weighting: str = "k"):
    """Variance of ``W(s) n(s)/d(s)`` driven by unit-intensity white noise, for arrays of n/d.

    The polynomials are in the scaled variable ``x = s / scale`` (``scale`` in rad/s, one per
    design), which keeps their coefficients near 1; the weighting stays in physical units.

    Method: the autocovariance R(τ) of the unweighted output has the Laplace transform
    ``L(s) = N⁺(s)/d(s)``, the causal part of its spectrum, fixed by
    ``N⁺(s) d(-s) + N⁺(-s) d(s) = n(s) n(-s)`` (a p×p linear system per design, p = deg d).
    With ``W(s)W(-s) = Σ ρ_i [1/(s - λ_i) - 1/(s + λ_i)]`` over the weighting's poles λ_i,
    ``σ_w² = 2 Σ ρ_i L(-λ_i)``. No root of d is needed.

    Parameters
    ----------
    numerator : array_like, shape (N, q)
        Coefficients of n(x), descending, q <= p.
    denominator : array_like, shape (N, p + 1)
        Coefficients of d(x), descending; d Hurwitz.
    scale : array_like, shape (N,)
        The frequency scale, rad/s.
    weighting : {"k", "d"}, optional

    Returns
    -------
    ndarray, shape (N,)
        The weighted variance of the output (its unit squared); NaN where the sum over the
        weighting's poles cancels to rounding (car and weighting frequencies decades apart),
        or the linear system is singular.

    Examples
    --------
    First order, n/d = 1/(x + 1) at scale 1 rad/s: the unweighted variance would be 1/2.

    >>> float(weighted_variance([[1.0]], [[1.0, 1.0]], [1.0])[0]) < 0.5
    True
    """
    num = np.atleast_2d(np.asarray(numerator, dtype=float))
    den = np.atleast_2d(np.asarray(denominator, dtype=float))
    scale = np.atleast_1d(np.asarray(scale, dtype=float))
    n_designs, p1 = den.shape
    p = p1 - 1
    if p < 1 or num.shape[1] > p or num.shape[0] != n_designs:
        raise ParameterError(
            f"weighted_variance needs a strictly proper n/d, one row per design: numerator "
            f"shape {num.shape} (q <= p coefficients), denominator shape {den.shape} (p + 1); "
            f"got q = {num.shape[1]}, p = {p}"
        )
    # ascending coefficients, numerator padded to p terms
    da = den[:, ::-1] / den[:, :1]
    na = np.zeros((n_designs, p))
    na[:, : num.shape[1]] = num[:, ::-1] / den[:, :1]
    take, sign, quad = _causal_system(p)
    # M_ij = 2 (-1)^j d_(2i-j) (0 outside 0..p); rhs_i = Σ_l (-1)^l n_l n_(2i-l)
    padded = np.concatenate([da, np.zeros((n_designs, 1))], axis=1)
    mat = padded[:, take] * sign
    rhs = (na[:, :, None] * na[:, None, :]).reshape(n_designs, p * p) @ quad
    try:
        cplus = np.linalg.solve(mat, rhs[:, :, None])[:, :, 0]
    except np.linalg.LinAlgError:  # some design's system is singular (absurd parameters)
        cplus = np.full((n_designs, p), np.nan)
        for i in range(n_designs):
            try:
                cplus[i] = np.linalg.solve(mat[i], rhs[i])
            except np.linalg.LinAlgError:
                pass
    poles, rho = _residues(_key(weighting))
    # upper-half-plane poles only: the conjugates add the complex conjugate
    upper = poles.imag > 0
    x = -poles[upper][None, :] / scale[:, None]  # (N, n_upper)
    powers = x[:, :, None] ** np.arange(p + 1)[None, None, :]
    lap = (powers[:, :, :p] @ cplus[:, :, None])[:, :, 0] / (powers @ da[:, :, None])[:, :, 0]
    # L(μ) of the physical system is L̃(μ/scale) of the scaled one: no other factor
    terms = 4.0 * (rho[upper][None, :] * lap).real
    total = terms.sum(axis=1)
    # a sum that cancelled down to rounding (the car's frequencies decades away from the
    # weighting's) has no digits left: NaN, which the callers report as a failure
    lost = ~(total > 1e-11 * np.abs(terms).sum(axis=1))
    return np.where(lost, np.nan, total)


def comfort_reaction(weighted_rms) -> str:
    """ISO 2631-1 Annex C: the likely comfort reaction to an overall weighted RMS a_w (m/s²).

    Where the standard's bands overlap, both reactions are named.

    Examples
    --------
    >>> comfort_reaction(0.2)
    'not uncomfortable'
    >>> comfort_reaction(0.55)
    'a little uncomfortable to fairly uncomfortable'
    """
    aw = float(weighted_rms)
    if not (aw >= 0.0 and math.isfinite(aw)):
        raise ParameterError(f"weighted_rms must be finite and >= 0 m/s^2, got {weighted_rms!r}")
    names = [name for lo, hi, name in COMFORT_REACTIONS if lo <= aw < hi]
    return names[0] if len(names) == 1 else f"{names[0]} to {names[-1]}"
