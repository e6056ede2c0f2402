"""Covariances of an equivalent linear vehicle on its road, the wheelbase delay exact.

Every wheel i reads its track at its own place: w_i(t) = ξ_t(t − τ_i), τ_i = (x_1 − x_i)/v,
with ξ_t the filtered ISO 8608 road (Eq. 34) of track t. By superposition the car's state is
x = Σ_g x_g, x_g the response to the wheels of one delay group g (an axle), and
x_g(t) = x_g'(t − τ_g) with x_g' the response to the undelayed road. With
z̄ = (ξ, x_1', …, x_G') stationary (Ā z̄ + B̄ n), P̄ from its Lyapunov equation and
E[z̄(t + d) z̄(t)ᵀ] = e^{Ād} P̄ (d ≥ 0), every delayed cross term is a block of one matrix
exponential times P̄ (Van Loan): no Padé, no quadrature.

Two tracks: ``"identical"`` is one source for every wheel, ``"uncorrelated"`` one source per
track. A partial coherence (a cross-spectrum coh(Ω) S(Ω) that is no rational function) is the
uncorrelated covariance plus the cross-track terms
``∫₀^∞ 2 Re[Y_i(ω) Y_j(ω)* e^{−jω(τ_i − τ_j)}] coh(ω/v) G(ω) dω`` (i left, j right), integrated
by Gauss–Legendre panels placed on the car's resonances, on the oscillation of the delay and
on a logarithmic grid out to 10³ times the fastest mode.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from ..errors import UnstableSystemError
from ..linear.weighting import weighting_matrices

__all__ = ["coherence_correction", "frequency_grid", "state_covariance"]


def _source_covariance(a, b, wheels, delays, pole, intensity, n_w):
    """Covariance of u = (w_1 … w_N, x) due to one road source feeding ``wheels``."""
    n = a.shape[0]
    groups = {}
    for i in wheels:
        groups.setdefault(delays[i], []).append(i)
    size = 1 + len(groups) * n
    big = np.zeros((size, size))
    big[0, 0] = -pole
    pieces = [(slice(0, 1), delays[i], slice(i, i + 1)) for i in wheels]
    x_part = slice(n_w, n_w + n)
    for g, (tau, idx) in enumerate(groups.items()):
        s = slice(1 + g * n, 1 + (g + 1) * n)
        big[s, s] = a
        big[s, 0] = b[:, idx].sum(axis=1)
        pieces.append((s, tau, x_part))
    noise = np.zeros((size, size))
    noise[0, 0] = intensity
    p = scipy.linalg.solve_continuous_lyapunov(big, -noise)
    cache = {}

    def lagged(d):  # E[z̄(t + d) z̄(t)ᵀ], d ≥ 0
        if d not in cache:
            cache[d] = scipy.linalg.expm(big * d) @ p if d > 0.0 else p
        return cache[d]

    cov = np.zeros((n_w + n, n_w + n))
    for bp, tp, up in pieces:
        for bq, tq, uq in pieces:
            d = tq - tp  # E[z̄_p(t − τ_p) z̄_q(t − τ_q)ᵀ] = R(τ_q − τ_p)
            cov[up, uq] += lagged(d)[bp, bq] if d >= 0.0 else lagged(-d)[bq, bp].T
    return cov


def state_covariance(a, b, delays, road, sources):
    """Covariance of u = (w_1 … w_N, x) of ``ẋ = a x + b w`` with the delayed road inputs.

    ``sources`` lists, per independent road track, the wheel indices it feeds.
    """
    if np.max(np.linalg.eigvals(a).real) >= 0.0:
        raise UnstableSystemError("the equivalent linear vehicle is not asymptotically stable")
    n_w = b.shape[1]
    pole, intensity = road.cutoff_angular_frequency, road.velocity_intensity
    return sum(_source_covariance(a, b, s, delays, pole, intensity, n_w) for s in sources)


def frequency_grid(a, delays, road, order=8, per_decade=32, reach=1e3):
    """Gauss–Legendre nodes and weights on [0, ∞) (rad/s) for the coherence integral.

    Panel edges: a log grid (``per_decade``) from 10⁻³ of the slowest pole (or the road's
    cut-off) to ``reach`` times the fastest, each mode's ω ± (0, 1, 2, 4)·damping, and below
    3× the fastest mode a uniform grid of a quarter period of the longest delay.
    """
    poles = np.linalg.eigvals(a)
    mags = np.abs(poles)
    lo = 1e-3 * min(mags.min(), road.cutoff_angular_frequency or mags.min())
    hi = reach * mags.max()
    decades = math.log10(hi / lo)
    edges = [0.0, *np.geomspace(lo, hi, int(decades * per_decade) + 1)]
    for pole in poles[poles.imag > 0.0]:
        edges += [pole.imag + c * abs(pole.real) for c in (-4, -2, -1, 0, 1, 2, 4)]
    spread = max(delays) - min(delays)
    if spread > 0.0:
        top = 3.0 * mags.max()
        edges += list(np.arange(0.0, top, 0.5 * math.pi / spread))
    edges = np.unique(np.clip(edges, 0.0, hi))
    x, w = np.polynomial.legendre.leggauss(order)
    left, width = edges[:-1], np.diff(edges)
    nodes = (left[:, None] + 0.5 * width[:, None] * (x[None, :] + 1.0)).ravel()
    weights = (0.5 * width[:, None] * w[None, :]).ravel()
    return nodes, weights


def _weighting_response(omega):
    aw, bw, cw, dw = weighting_matrices("k")
    s = 1j * omega
    h = np.linalg.solve(
        s[:, None, None] * np.eye(aw.shape[0]) - aw, np.broadcast_to(bw, (s.size, *bw.shape))
    )
    return (cw @ h)[:, 0, 0] + dw[0, 0]


def _output_transfer(a, b, c, s):
    """C (sI − A)⁻¹ B at every s, (frequencies, outputs, inputs): by the modes of A when they
    are well conditioned (a diagonal resolvent: no solve per frequency), else by solves."""
    poles, v = np.linalg.eig(a)
    if np.linalg.cond(v) < 1e8:
        left, right = c @ v, np.linalg.solve(v, b)
        resolvent = 1.0 / (s[:, None] - poles[None, :])
        modal = (left[:, :, None] * right[None, :, :]).transpose(1, 0, 2)  # (modes, out, in)
        out = resolvent @ np.ascontiguousarray(modal.reshape(poles.size, -1))
        return out.reshape(s.size, c.shape[0], b.shape[1])
    n = a.shape[0]
    eye = np.eye(n)
    transfer = np.linalg.solve(
        s[:, None, None] * eye - a, np.broadcast_to(b, (s.size, n, b.shape[1]))
    )
    return np.einsum("ok,fki->foi", c, transfer)


def coherence_correction(a, b, delays, road, rows, weighted, tracks, grid):
    """The cross-track part of each output's variance under a partial coherence.

    ``rows`` (outputs × (N + n)) map u = (w, x) to the outputs; ``weighted`` marks the outputs
    that pass the ISO 2631-1 Wk filter; ``tracks`` is (left wheels, right wheels, B): the
    wheel indices on each track and the distance between the tracks, m. Every left/right
    pair shares coh(Ω; B), so their sum is ``2 Re[Y_L Y_R*]`` with Y_L, Y_R the delayed
    responses summed over each track. Returns the variance to add, per output.
    """
    omega, weight = grid
    n_w = b.shape[1]
    s = 1j * omega
    y = rows[None, :, :n_w] + _output_transfer(a, b, rows[:, n_w:], s)
    if np.any(weighted):
        y[:, weighted, :] *= _weighting_response(omega)[:, None, None]
    y *= np.exp(-s[:, None] * np.asarray(delays))[:, None, :]
    left, right, width = tracks
    y_left, y_right = y[:, :, left].sum(axis=2), y[:, :, right].sum(axis=2)
    level = road.temporal_psd_angular(omega) * weight
    g = 2.0 * level * road.track_coherence(omega / road.speed, width)
    return g @ (y_left.real * y_right.real + y_left.imag * y_right.imag)


def pade_sections(tau, order):
    """(A, B, C, D) of the [N/N] Padé approximant of e^{−sτ}, as a cascade of all-pass sections.

    The approximant is Q(−s)/Q(s), Q(s) = Σ_k (2N − k)! N! / ((2N)! k! (N − k)!) (sτ)^k; with
    its poles p (the roots of Q) it is the product of −(s + p)/(s − p) over real p and of
    (s² + 2σ s + r²)/(s² − 2σ s + r²) over pairs σ ± jω (r = |p|). Each section is realised
    with entries of the size of its pole, so the cascade stays well conditioned at high orders
    where the companion form of Q loses every digit.
    """
    if tau == 0.0:
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
    n = int(order)
    coeff = [math.factorial(2 * n - k) * math.factorial(n)
             / (math.factorial(2 * n) * math.factorial(k) * math.factorial(n - k))
             for k in range(n + 1)]  # fmt: skip
    roots = np.roots(coeff[::-1]) / tau  # poles in s
    sections = []
    for p in roots:
        if abs(p.imag) <= 1e-12 * abs(p):
            sections.append((np.array([[p.real]]), np.array([[1.0]]),
                             np.array([[-2.0 * p.real]]), np.array([[-1.0]])))  # fmt: skip
        elif p.imag > 0.0:
            sigma, r = p.real, abs(p)
            sections.append((np.array([[0.0, r], [-r, 2.0 * sigma]]), np.array([[0.0], [1.0]]),
                             np.array([[0.0, 4.0 * sigma]]), np.array([[1.0]])))  # fmt: skip
    a, b, c, d = np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
    for a2, b2, c2, d2 in sections:  # series: the previous output drives the next section
        n1 = a.shape[0]
        a = np.block([[a, np.zeros((n1, a2.shape[0]))], [b2 @ c, a2]])
        b = np.vstack([b, b2 @ d])
        c = np.hstack([d2 @ c, c2])
        d = d2 @ d
    return a, b, c, d


def pade_covariance(a, b, delays, road, sources, order):
    """As :func:`state_covariance`, each delay replaced by its [N/N] Padé cascade."""
    if np.max(np.linalg.eigvals(a).real) >= 0.0:
        raise UnstableSystemError("the equivalent linear vehicle is not asymptotically stable")
    n, n_w = a.shape[0], b.shape[1]
    cov = np.zeros((n_w + n, n_w + n))
    for wheels in sources:
        taus = sorted({delays[i] for i in wheels})
        blocks = [pade_sections(t, order) for t in taus]
        n_d = sum(blk[0].shape[0] for blk in blocks)
        size = 1 + n_d + n
        big = np.zeros((size, size))
        big[0, 0] = -road.cutoff_angular_frequency
        out = np.zeros((n_w, size))  # w_i over the augmented state
        start = 1
        for tau, (ad, bd, cd, dd) in zip(taus, blocks):
            s = slice(start, start + ad.shape[0])
            big[s, s], big[s, 0] = ad, bd[:, 0]
            for i in wheels:
                if delays[i] == tau:
                    out[i, s], out[i, 0] = cd[0], dd[0, 0]
            start = s.stop
        car = slice(1 + n_d, size)
        big[car, car] = a
        big[car, :] += b @ out
        noise = np.zeros((size, size))
        noise[0, 0] = road.velocity_intensity
        p = scipy.linalg.solve_continuous_lyapunov(big, -noise)
        to_u = np.vstack([out, np.hstack([np.zeros((n, 1 + n_d)), np.eye(n)])])
        cov += to_u @ p @ to_u.T
    return cov
