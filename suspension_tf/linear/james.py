"""Variance integrals of rational spectra: the James–Nichols–Phillips table, any order.

``I_n = (1/2π) ∫ |c(jω)/d(jω)|² dω`` over the whole real line, for a strictly proper c/d
with Hurwitz d. Evaluated by Åström's recursion (Åström 1970, ch. 5), which is the Routh
algorithm applied to d with the numerator reduced alongside; it needs no table and detects
an unstable d on the way.
"""

from __future__ import annotations

import numpy as np

from ..errors import UnstableSystemError

__all__ = ["james_integral"]


def james_integral(numerator, denominator) -> float:
    """``(1/2π) ∫_{-∞}^{∞} |c(jω)/d(jω)|² dω`` for a stable, strictly proper c/d.

    Parameters
    ----------
    numerator : array_like
        Coefficients of c(s), highest power first (as ``numpy.polyval``), degree < deg d.
    denominator : array_like
        Coefficients of d(s), highest power first; d must be Hurwitz.

    Returns
    -------
    float
        The integral. With c/d the transfer function from a white noise of unit intensity,
        it is the variance of the output.

    Raises
    ------
    UnstableSystemError
        If d is not Hurwitz (a Routh pivot is not positive).
    ValueError
        If c/d is not strictly proper.

    Examples
    --------
    I1 = c0² / (2 d0 d1): for c = 1, d = s + 2,

    >>> james_integral([1.0], [1.0, 2.0])
    0.25
    """
    a = np.trim_zeros(np.atleast_1d(np.asarray(denominator, dtype=float)), "f")
    b = np.trim_zeros(np.atleast_1d(np.asarray(numerator, dtype=float)), "f")
    n = a.size - 1
    if n < 1:
        raise ValueError("denominator must have degree >= 1")
    if b.size > n:
        raise ValueError(
            f"numerator degree {b.size - 1} must be below denominator degree {n} "
            "(the variance of a non-strictly-proper response is infinite)"
        )
    if a[0] < 0:
        a, b = -a, -b
    # b padded to n coefficients b_1 ... b_n (powers s^(n-1) ... s^0).
    b = np.concatenate([np.zeros(n - b.size), b])
    total = 0.0
    for k in range(n, 0, -1):
        # a: a_0 ... a_k of A_k; b: b_1 ... b_k of B_k (degree k-1).
        if a[1] <= 0.0 or a[0] <= 0.0:
            raise UnstableSystemError(
                f"denominator {np.asarray(denominator).tolist()} is not Hurwitz "
                f"(Routh pivot {a[1]:.3g} at order {k})"
            )
        alpha = a[0] / a[1]
        beta = b[0] / a[1]
        total += beta * beta / (2.0 * alpha)
        # odd part of A_k: a_1 s^(k-1) + a_3 s^(k-3) + ...
        odd = np.zeros(k + 1)
        odd[1::2] = a[1::2]
        # A_{k-1} = A_k - alpha s Ā_k  (leading term cancels)
        shifted = np.zeros(k + 1)
        shifted[:-1] = odd[1:]  # s * Ā_k, aligned to powers s^k ... s^0
        a = (a - alpha * shifted)[1:]
        # B_{k-1} = B_k - beta Ā_k  (leading term cancels)
        b = (b - beta * odd[1:])[1:]
    return float(total)
