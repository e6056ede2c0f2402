"""The response to the damper force's residual, for arrays of equivalent linear cars.

The statistical linearization writes the damper force as ``F_d = λ ż2 + e``. The residual e is
uncorrelated with ż2 (least squares), so it carries no power on average, but its variance is
not zero. For a Gaussian ż2 of normalized autocorrelation ρ(τ), Mehler's formula gives its
autocovariance exactly,

    R_e(τ) = Σ_n n! e_n² ρ(τ)^n  (n = 3, 5, ...),

with e_n the Hermite coefficients of F_d(σ ξ) − λ σ ξ: ``e_n = R σ² a_n + Ff b_n``,
``a_n = 4 φ(0) He_{n-3}(0) / n!`` (for ξ|ξ|, by Stein's lemma three times) and
``b_n = 2 φ(0) He_{n-1}(0) / n!`` (for sign ξ). ρ(τ) is a sum of exponentials over the poles of
the road-augmented system (modal form), so ρ^n is one too, and so is R_e: its Laplace
transform L_e(s) = Σ_m c_m / (s − π_m) with π_m the sums of n poles. The variance of any linear
response y = g * e then follows by residues, with no integral: for y = G(s) e,
``σ_y² = 2 Σ_i Res_{q_i}[G(s) G(−s)] L_e(−q_i)`` over the poles q_i of G.

:func:`residual_responses` gives, per unit residual variance, the tire deflection's variance
and the Wk-weighted variance of e/m2 (the residual's share of the body acceleration). The
fitted closure (``closure="fitted"``, :mod:`.closure`) scales them by its own residual variance.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

__all__ = ["hermite_coefficients", "residual_responses"]

_PHI0 = 1.0 / math.sqrt(2.0 * math.pi)
ORDERS = (3, 5)


def _he0(n):
    """He_n(0): 0 for odd n, (-1)^(n/2) (n-1)!! for even n."""
    if n % 2:
        return 0.0
    return (-1.0) ** (n // 2) * float(np.prod(np.arange(n - 1, 0, -2))) if n else 1.0


def hermite_coefficients(n):
    """(a_n, b_n): Hermite coefficients E[f He_n]/n! of ξ|ξ| and of sign ξ (standard normal ξ).

    Examples
    --------
    >>> a1, b1 = hermite_coefficients(1)
    >>> round(a1, 6), round(b1, 6)  # E|ξ|³ = 2 sqrt(2/π), E|ξ| = sqrt(2/π)
    (1.595769, 0.797885)
    """
    if n == 1:
        return 2.0 * math.sqrt(2.0 / math.pi), math.sqrt(2.0 / math.pi)
    a = 4.0 * _PHI0 * _he0(n - 3) / math.factorial(n) if n >= 3 else 0.0
    b = 2.0 * _PHI0 * _he0(n - 1) / math.factorial(n)
    return a, b


def _augmented(m1, m2, kt, k, lam, intensity, cutoff, filtered):
    """Batched (A, B, C_v, B_F, C_z1) of the road-augmented car (velocity-input form)."""
    n_designs = m1.size
    nf = 1 if filtered else 0
    nx = nf + 4
    a = np.zeros((n_designs, nx, nx))
    car = np.zeros((n_designs, 4, 4))
    car[:, 0, 2] = -1.0
    car[:, 1, 2], car[:, 1, 3] = 1.0, -1.0
    car[:, 2, 0], car[:, 2, 1] = kt / m1, -k / m1
    car[:, 2, 2], car[:, 2, 3] = -lam / m1, lam / m1
    car[:, 3, 1], car[:, 3, 2], car[:, 3, 3] = k / m2, lam / m2, -lam / m2
    a[:, nf:, nf:] = car
    b = np.zeros((n_designs, nx))
    gain = np.sqrt(intensity)
    if filtered:
        a[:, 0, 0] = -cutoff
        a[:, nf, 0] = -cutoff  # ż1 = road velocity - żu, road velocity = -a zr + b w
        b[:, 0] = gain
        b[:, nf] = gain
    else:
        b[:, 0] = gain
    cv = np.zeros((n_designs, nx))
    cv[:, nf + 2], cv[:, nf + 3] = 1.0, -1.0
    bf = np.zeros((n_designs, nx))
    bf[:, nf + 2], bf[:, nf + 3] = -1.0 / m1, 1.0 / m2
    cz1 = np.zeros((n_designs, nx))
    cz1[:, nf] = 1.0
    return a, b, cv, bf, cz1


def residual_responses(m1, m2, kt, k, lam, intensity, cutoff, hydraulic_damping, friction_force,
                       filtered=True):  # fmt: skip
    """Per unit residual variance: (tire-deflection variance, Wk-weighted variance of e/m2).

    Parameters
    ----------
    m1, m2, kt, k, lam, intensity, cutoff : ndarray
        The equivalent linear cars and their roads (kg, N/m, N·s/m, m²/s, rad/s).
    hydraulic_damping, friction_force : ndarray
        R (N·s²/m²) and Ff (N): they set the residual's spectral shape through e_n.
    filtered : bool
        Road model of the batch.

    Returns
    -------
    (tire, weighted) : tuple of ndarray
        m²/N² and (m/s²)²/N²: multiply by the residual's variance (N²).
    """
    from ..linear.weighting import _residues

    a, b, cv, bf, cz1 = _augmented(m1, m2, kt, k, lam, intensity, cutoff, filtered)
    w, v = np.linalg.eig(a)  # (N, nx), (N, nx, nx)
    vi = np.linalg.inv(v)
    # state covariance in modal coordinates: X_ij = -(V⁻¹ B)(V⁻¹ B)^H_ij / (λ_i + conj λ_j)
    beta = np.einsum("nij,nj->ni", vi, b)
    x = -(beta[:, :, None] * beta[:, None, :].conj()) / (w[:, :, None] + w[:, None, :].conj())
    p = np.einsum("nij,njk,nlk->nil", v, x, v.conj()).real  # P = V X V^H
    var_v = np.einsum("ni,nij,nj->n", cv, p, cv)
    # ρ(τ) = Σ_j r_j e^{λ_j τ}: r_j = (C_v V)_j (V⁻¹ P C_vᵀ)_j / σ²
    r = np.einsum("ni,nij->nj", cv, v) * np.einsum("nij,njk,nk->ni", vi, p, cv) / var_v[:, None]
    sigma = np.sqrt(var_v)
    # the residual's autocovariance: Σ_n n! e_n² ρ^n as Σ_m c_m e^{π_m τ}
    poles, coefs = [], []
    nx = w.shape[1]
    for order in ORDERS:
        an, bn = hermite_coefficients(order)
        en = hydraulic_damping * sigma**2 * an + friction_force * bn
        weight = math.factorial(order) * en**2
        for combo in itertools.combinations_with_replacement(range(nx), order):
            counts = np.bincount(combo, minlength=nx)
            multi = math.factorial(order) / np.prod([math.factorial(c) for c in counts])
            # sums and products term by term, not reductions: a row then does not depend on
            # how many rows there are (numpy's reductions may pair terms differently)
            pole, coef = w[:, combo[0]], r[:, combo[0]]
            for j in combo[1:]:
                pole, coef = pole + w[:, j], coef * r[:, j]
            poles.append(pole)
            coefs.append(weight * multi * coef)
    poles, coefs = np.stack(poles, axis=1), np.stack(coefs, axis=1)
    total = coefs.sum(axis=1).real  # R_e(0)
    coefs = coefs / total[:, None]  # unit residual variance

    def laplace(mu):  # L_e(μ) = Σ c_m / (μ - π_m), μ: (N, K)
        return (coefs[:, None, :] / (mu[:, :, None] - poles[:, None, :])).sum(axis=2)

    # tire: G(s) = C_z1 (sI - A)^-1 B_F; residues of G(s)G(-s) at the poles λ_i
    gi = np.einsum("ni,nij->nj", cz1, v) * np.einsum("nij,nj->ni", vi, bf)  # Res_{λ_i} G
    g_minus = (gi[:, None, :] / (-w[:, :, None] - w[:, None, :])).sum(axis=2)  # G(-λ_i)
    tire = 2.0 * (gi * g_minus * laplace(-w)).sum(axis=1).real
    # Wk-weighted e/m2: the weighting's poles and residues of W(s)W(-s)
    wpoles, wrho = _residues("k")
    mu = np.broadcast_to(-wpoles[None, :], (m1.size, wpoles.size))
    weighted = 2.0 * (wrho[None, :] * laplace(mu)).sum(axis=1).real / m2**2
    return tire, weighted
