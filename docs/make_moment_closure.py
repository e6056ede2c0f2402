"""Regenerate docs/moment-closure.md: the maximum-entropy closure against exact densities.

Run:  python docs/make_moment_closure.py > docs/moment-closure.md
Duffing's oscillator ẍ + c ẋ + k (x + ε x³) = g ξ (c = 0.4, k = 1, g = 1, so σ0² = g²/(2ck) =
1.25) at several ε σ0², and first-order systems dx = −h(x) dt + g dW with non-polynomial h,
whose exact stationary densities ∝ exp(−(2/g²)∫h) are integrated by scipy.integrate.quad.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import quad

import suspension_tf as st
from suspension_tf.linearization.moment_closure import maximum_entropy_closure

C, K, G = 0.4, 1.0, 1.0
SIGMA0 = G**2 / (2.0 * C * K)
FIRST_ORDER = {
    "quadratic orifice h = x + 2 x\\|x\\|": lambda x: x + 2.0 * x * np.abs(x),
    "Coulomb friction h = x + 0.8 tanh(x/0.05)": lambda x: x + 0.8 * np.tanh(x / 0.05),
    "bump stop h = x + 6 (|x| − 0.8)₊ sign x": lambda x: (
        x + 6.0 * np.maximum(np.abs(x) - 0.8, 0.0) * np.sign(x)
    ),
}


def _pct(value):
    if abs(value) < 1e-8:
        return "< 1e-6 %"
    return f"{100.0 * value:+.3g} %"


def duffing_rows():
    for strength in (0.1, 0.5, 1.0, 3.0, 10.0):
        eps = strength / SIGMA0
        a = np.array([[0.0, 1.0], [-K, -C]])
        b = np.array([[0.0], [-K * eps]])
        g = np.array([[0.0], [G]])
        res = {
            n: maximum_entropy_closure(a, b, lambda x: x[:, :1] ** 3, g, order=n) for n in (2, 4)
        }
        beta = 2.0 * C / G**2

        def density(x, eps=eps, beta=beta):
            return np.exp(-beta * K * (x**2 / 2.0 + eps * x**4 / 4.0))

        norm = quad(density, -np.inf, np.inf, epsabs=0, epsrel=1e-13)[0]
        exact = quad(lambda x: x**2 * density(x), -np.inf, np.inf, epsabs=0, epsrel=1e-13)[0] / norm
        yield (strength, _pct(res[2].covariance[0, 0] / exact - 1.0),
               _pct(res[4].covariance[0, 0] / exact - 1.0),
               "< 1e-10" if res[4].moment_residual < 1e-10 else f"{res[4].moment_residual:.1e}",
               res[4].iterations)  # fmt: skip


def first_order_rows():
    opts = dict(epsabs=0, epsrel=1e-11, limit=200, points=[0.0])
    for name, h in FIRST_ORDER.items():

        def density(x, h=h):
            return np.exp(-2.0 * quad(h, 0.0, x)[0])

        norm = quad(density, -8.0, 8.0, **opts)[0]
        exact = quad(lambda x: x**2 * density(x), -8.0, 8.0, **opts)[0] / norm
        cells = []
        for order in (2, 4, 6, 8):
            try:
                res = maximum_entropy_closure(np.array([[0.0]]), np.array([[-1.0]]), h,
                                              np.array([[1.0]]), order=order, nodes=801)  # fmt: skip
                cells.append(_pct(res.covariance[0, 0] / exact - 1.0))
            except st.ConvergenceError:
                cells.append("no confined solution")
        yield name, cells


def main():
    print("# The maximum-entropy closure against exact stationary densities\n")
    print(f"Made by `python docs/make_moment_closure.py` (suspension_tf {st.__version__}). The "
          "method: [theory.md](theory.md), section 9. Errors of the displacement variance "
          "against the exact density's (quadrature).\n")  # fmt: skip
    print("## Duffing: ẍ + c ẋ + k (x + ε x³) = g ξ\n")
    print(f"c = {C}, k = {K}, g = {G}: σ0² = g²/(2ck) = {SIGMA0} (the linear variance).\n")
    print("| ε σ0² | Gaussian closure (order 2) | maximum entropy, order 4 | moment residual "
          "| Newton iterations |")  # fmt: skip
    print("|---|---|---|---|---|")
    for row in duffing_rows():
        print("| " + " | ".join(str(c) for c in row) + " |")
    print("\nThe order-4 family holds Duffing's exact density, so the closure finds it.\n")
    print("## First-order systems dx = −h(x) dt + g dW, g = 1\n")
    print("Their densities ∝ exp(−2 ∫h) are in no family of finite order.\n")
    print("| force h | order 2 (Gaussian) | order 4 | order 6 | order 8 |")
    print("|---|---|---|---|---|")
    for name, cells in first_order_rows():
        print(f"| {name} | " + " | ".join(cells) + " |")
    print("\n\"No confined solution\": the moment equations' root in that family does not vanish at "
          "the grid's edge (8 standard deviations), and the closure raises ConvergenceError. "
          "Friction's density has a cusp at zero velocity (exp(−1.6 \\|x\\|) here).")  # fmt: skip


if __name__ == "__main__":
    main()
