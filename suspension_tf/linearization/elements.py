"""Force elements of the strut and their Gaussian equivalents: the seam of the linearization.

The strut force is a sum of elements, each a function of the suspension deflection z2 (m,
positive in compression) *or* of its velocity ż2 (m/s). The statistical linearization replaces
the sum by ``k (z2 - m) + λ ż2`` with, for z2 ~ N(m, σz²) and ż2 ~ N(0, σv²) independent
(a stationary response):

* ``λ = Σ E[∂F/∂ż2]`` over the velocity elements (the mean-square-optimal damping: for a
  Gaussian ż2, ``E[ż2 F]/σv² = E[F']`` by Stein's lemma);
* ``k = Σ E[∂F/∂z2]`` over the displacement elements, which is ``dE[F]/dm``;
* ``m`` such that the expected strut force carries no load beyond the static one:
  ``Σ E[F] = 0`` (the gas pressure p0 A = m2 g already carries the body).

Every element works on arrays: it holds one parameter array per field, one entry per design,
and its methods take ``idx`` (the designs being evaluated, an integer array, repeated entries
allowed) with arrays of statistics of the same length. A new element (an asymmetric or
tabulated damper, a bump stop) plugs in by providing the same methods.

A failure (no real solution, gas volume exhausted) is returned, not raised, as a
:class:`Failure` whose message is formatted only if the engine keeps it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import GasVolumeExhaustedError, NoRealSolutionError
from ..linear.closed_forms import SQRT_2_OVER_PI, SQRT_8_OVER_PI
from ..model.damper_table import table_segments
from ..model.strut import Strut, StrutArrays

__all__ = [
    "SQRT_2_OVER_PI",
    "SQRT_8_OVER_PI",
    "AsymmetricOrificeDamper",
    "BumpStops",
    "CoulombFriction",
    "Failure",
    "ForceElements",
    "GaussianGasSpring",
    "OrificeDamper",
    "SpringWithStops",
    "TabulatedDamper",
    "TaylorGasSpring",
    "force_elements",
]


@dataclass(frozen=True)
class Failure:
    """Points of an evaluation where an element has no valid equivalent.

    Attributes
    ----------
    mask : ndarray of bool
        Over the evaluated points.
    error : type
        The :class:`~suspension_tf.errors.LinearizationError` subclass to raise.
    message : callable
        ``message(j)`` gives the sentence for evaluated point ``j`` (only called for points
        whose failure is final, so building it costs nothing otherwise).
    """

    mask: np.ndarray
    error: type
    message: Callable[[int], str]


def _as_array(value, n):
    return np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()


# --- velocity elements ------------------------------------------------------------------------
class OrificeDamper:
    """Quadratic orifice damping ``R ż2|ż2|`` (Eq. 3–5): ``λ2 = sqrt(8/π) R σv`` (Eq. 8).

    Parameters
    ----------
    coefficient : array_like
        R, N·s²/m², one per design.
    """

    def __init__(self, coefficient):
        self.coefficient = np.atleast_1d(np.asarray(coefficient, dtype=float))

    def damping(self, idx, sigma_v):
        """(E[∂F/∂ż2] in N·s/m, E[F] in N or None if 0) for ż2 ~ N(0, σv²)."""
        return SQRT_8_OVER_PI * self.coefficient[idx] * sigma_v, None


class CoulombFriction:
    """Coulomb friction ``Ff sign(ż2)``: ``λ3 = sqrt(2/π) Ff / σv`` (Eq. 15).

    Parameters
    ----------
    force : array_like
        Ff, N, one per design.
    """

    def __init__(self, force):
        self.force = np.atleast_1d(np.asarray(force, dtype=float))

    def damping(self, idx, sigma_v):
        """(E[∂F/∂ż2] in N·s/m, E[F] in N or None if 0) for ż2 ~ N(0, σv²)."""
        return SQRT_2_OVER_PI * self.force[idx] / sigma_v, None


class AsymmetricOrificeDamper:
    """Orifice damping with a compression and a rebound coefficient (check valves).

    ``F = Rc ż2²`` for ż2 > 0 (compression) and ``-Rr ż2²`` for ż2 < 0 (rebound). For
    ż2 ~ N(0, σv²): ``E[F'] = sqrt(2/π) (Rc + Rr) σv`` (= sqrt(8/π) R σv for Rc = Rr = R) and
    ``E[F] = (Rc - Rr) σv² / 2``: with the rebound heavier the mean damper force pulls the
    strut into rebound on average, and the mean deflection moves to carry it.

    Parameters
    ----------
    compression, rebound : array_like
        Rc and Rr, N·s²/m², one per design.
    """

    def __init__(self, compression, rebound):
        self.compression = np.atleast_1d(np.asarray(compression, dtype=float))
        self.rebound = np.atleast_1d(np.asarray(rebound, dtype=float))

    def damping(self, idx, sigma_v):
        """(E[∂F/∂ż2] in N·s/m, E[F] in N) for ż2 ~ N(0, σv²)."""
        rc, rr = self.compression[idx], self.rebound[idx]
        # written as the symmetric orifice's sqrt(8/π) R σ with R the mean coefficient, so that
        # Rc = Rr = R gives the paper's value to the last bit
        lam = SQRT_8_OVER_PI * (0.5 * (rc + rr)) * sigma_v
        return lam, 0.5 * (rc - rr) * sigma_v * sigma_v


def interval_probability(a, b):
    """P(a < x < b) for a standard normal x, without cancellation in either tail."""
    from scipy.special import ndtr

    return np.where(a > 0.0, ndtr(-a) - ndtr(-b), ndtr(b) - ndtr(a))


def _pdf(x):
    return np.exp(-0.5 * x * x) / math.sqrt(2.0 * math.pi)


class TabulatedDamper:
    """A damper given by its force–velocity table (:class:`~suspension_tf.DamperTable`).

    Piecewise linear, ``F = c_i + s_i ż2`` on segment i (the end segments continued to ±inf),
    so for ż2 ~ N(0, σ²), with a_i, b_i the segment's ends over σ and P_i = Φ(b_i) - Φ(a_i):
    ``E[F'] = Σ s_i P_i`` and ``E[F] = Σ [c_i P_i + s_i σ (φ(a_i) - φ(b_i))]``.

    Interpolation error, for a table sampled from ``R v|v|`` at spacing h with a row at 0:
    the chord slope of a segment is F' at its midpoint, so ``E[F']`` is the midpoint rule of
    ``∫ 2R|v| p(v) dv``. On each segment the rule's error is ``-p'(mid) h³/12`` to leading
    order; summed over v > 0 (and doubled for v < 0) it is ``(h²/12) · 4R p(0)``, so
    ``λ_table / λ_orifice - 1 = h² / (12 σ²) + O(h⁴/σ⁴)`` (tests/test_struts.py).

    Parameters
    ----------
    table : DamperTable
        The same table for every design.
    """

    def __init__(self, table):

        self.table = table
        knots, self.intercepts, self.slopes = table_segments(table)
        self.knots = knots

    def expectations(self, sigma_v):
        """(E[F'] in N·s/m, E[F] in N) for ż2 ~ N(0, σv²), arrays over σv."""
        sig = np.asarray(sigma_v, dtype=float)[:, None]
        inner = self.knots[None, :] / sig
        lo = np.concatenate([np.full_like(sig, -np.inf), inner], axis=1)
        hi = np.concatenate([inner, np.full_like(sig, np.inf)], axis=1)
        prob = interval_probability(lo, hi)
        dens = np.where(np.isfinite(lo), _pdf(lo), 0.0) - np.where(np.isfinite(hi), _pdf(hi), 0.0)
        # row sums, not BLAS: a design's value does not depend on its batch
        slope = (prob * self.slopes[None, :]).sum(axis=1)
        mean = (prob * self.intercepts[None, :] + sig * dens * self.slopes[None, :]).sum(axis=1)
        return slope, mean

    def damping(self, idx, sigma_v):
        """(E[∂F/∂ż2] in N·s/m, E[F] in N) for ż2 ~ N(0, σv²)."""
        return self.expectations(sigma_v)


# --- displacement elements ----------------------------------------------------------------------
class BumpStops:
    """Linear bump stops: ``kb (z2 - sc)`` above sc, ``kb (z2 + se)`` below -se, 0 between.

    Clearances sc (compression) and se (extension) are measured from the static position, m;
    an infinite clearance is no stop. For z2 ~ N(m, σ²), with αc = (sc - m)/σ and
    αe = (-se - m)/σ: ``E[F] = kb [σ φ(αc) + (m - sc) Q(αc)] + kb [(m + se) Φ(αe) - σ φ(αe)]``,
    ``E[F'] = dE[F]/dm = kb [Q(αc) + Φ(αe)]``, and the fractions of time on the stops are
    Q(αc) and Φ(αe) (Q = 1 - Φ).

    Parameters
    ----------
    stiffness : array_like
        kb, N/m (0: no stops).
    compression, extension : array_like
        sc and se, m (inf: no stop on that side).
    """

    def __init__(self, stiffness, compression, extension):
        self.stiffness = np.atleast_1d(np.asarray(stiffness, dtype=float))
        self.compression = np.atleast_1d(np.asarray(compression, dtype=float))
        self.extension = np.atleast_1d(np.asarray(extension, dtype=float))
        self.active = (self.stiffness > 0.0) & (
            np.isfinite(self.compression) | np.isfinite(self.extension)
        )

    def statistics(self, idx, m, sigma):
        """(E[F] N, E[F'] N/m, fraction on the compression stop, on the extension stop)."""
        from scipy.special import ndtr

        kb, sc, se = self.stiffness[idx], self.compression[idx], self.extension[idx]
        has_c, has_e = np.isfinite(sc), np.isfinite(se)
        # a side without a stop is evaluated at a harmless clearance and then zeroed
        sc, se = np.where(has_c, sc, 0.0), np.where(has_e, se, 0.0)
        ac, ae = (sc - m) / sigma, (-se - m) / sigma
        qc = np.where(has_c, ndtr(-ac), 0.0)
        pe = np.where(has_e, ndtr(ae), 0.0)
        fc = np.where(has_c, sigma * _pdf(ac) + (m - sc) * qc, 0.0)
        fe = np.where(has_e, (m + se) * pe - sigma * _pdf(ae), 0.0)
        return kb * (fc + fe), kb * (qc + pe), qc, pe


class SpringWithStops:
    """A gas spring and bump stops in parallel: the mean deflection balances both.

    Designs without stops keep the spring's own solution (bit for bit); the others start from it
    and solve ``E[F_spring] + E[F_stops] = load`` for m by Newton's method (its derivative is
    the total equivalent stiffness, positive), each design stopping on its own.
    """

    def __init__(self, spring, stops):
        self.spring, self.stops = spring, stops

    def solve_mean(self, idx, sigma, load):
        m, k, failures = self.spring.solve_mean(idx, sigma, load)
        bad = np.zeros(m.shape, dtype=bool)
        for f in failures:
            bad |= f.mask
        todo = np.flatnonzero(self.stops.active[idx] & ~bad)
        if todo.size == 0:
            return m, k, failures
        m, k = m.copy(), k.copy()
        target = np.broadcast_to(np.asarray(load, dtype=float), m.shape)
        last = np.full(m.size, np.inf)
        limit = getattr(self.spring, "limit", None)
        reach = None if limit is None else self.spring.nodes[-1] * sigma
        out = np.zeros(m.shape, dtype=bool)
        for _ in range(80):
            if todo.size == 0:
                break
            ii = idx[todo]
            ms, ss = m[todo], sigma[todo]
            fb, kb, _, _ = self.stops.statistics(ii, ms, ss)
            g = self.spring.mean_force(ii, ms, ss) + fb - target[todo]
            slope = self.spring.stiffness(ii, ms, ss) + kb
            step = g / slope
            m[todo] = ms - step
            if reach is not None:
                gone = m[todo] + reach[todo] >= limit[ii]
                out[todo[gone]] = True
            size = np.abs(step)
            going = (size > 1e-14 * np.maximum(np.abs(m[todo]), sigma[todo])) & (
                size < 0.5 * last[todo]
            )
            last[todo] = size
            going &= ~out[todo]
            todo = todo[going]
        act = np.flatnonzero(self.stops.active[idx] & ~bad & ~out)
        if act.size:
            ii = idx[act]
            _, kb, _, _ = self.stops.statistics(ii, m[act], sigma[act])
            k[act] = self.spring.stiffness(ii, m[act], sigma[act]) + kb
        if out.any():
            lim = limit[idx]

            def message(j):
                return (
                    f"the gas volume is too small for this load, road and bump stops: the "
                    f"deflection std sigma = {sigma[j]:.4g} m puts the Gauss-Hermite rule of "
                    f"the full gas law beyond the gas-volume limit V0/A = {lim[j]:.4g} m"
                )

            failures = [*failures, Failure(out, GasVolumeExhaustedError, message)]
        return m, k, failures


class TaylorGasSpring:
    """The paper's two-term Taylor gas spring ``k1 z2 + k2 z2²`` (Eq. 17–18).

    For z2 ~ N(m, σ²): ``E[F] = k1 m + k2 (σ² + m²)`` and ``E[F'] = k1 + 2 k2 m`` (Eq. 20). With
    ``E[F] = load`` the root that vanishes with σ is
    ``m = (sqrt(k1² - 4 k2 (k2 σ² - load)) - k1) / (2 k2)`` and ``k = sqrt(...)`` (Eq. 22 for
    load 0).

    Parameters
    ----------
    k1, k2 : array_like
        Taylor coefficients, N/m and N/m², one per design.
    volume, area, index : array_like
        V0 (m³), A (m²) and n, only for the messages.
    """

    def __init__(self, k1, k2, volume, area, index):
        self.k1, self.k2 = np.atleast_1d(k1).astype(float), np.atleast_1d(k2).astype(float)
        self.volume = np.atleast_1d(volume).astype(float)
        self.area = np.atleast_1d(area).astype(float)
        self.index = np.atleast_1d(index).astype(float)

    def mean_force(self, idx, m, sigma):
        return self.k1[idx] * m + self.k2[idx] * (sigma * sigma + m * m)

    def stiffness(self, idx, m, sigma):
        return self.k1[idx] + 2.0 * self.k2[idx] * m

    def solve_mean(self, idx, sigma, load):
        """(m, k, failures) with ``E[F](m) = load`` on the branch through m = 0 at σ = 0."""
        k1, k2 = self.k1[idx], self.k2[idx]
        disc = k1 * k1 - 4.0 * k2 * (k2 * sigma * sigma - load)
        bad = ~(disc > 0.0)
        k = np.sqrt(np.where(bad, 1.0, disc) if bad.any() else disc)
        # (k - k1)/(2 k2) without its cancellation: k - k1 = (disc - k1²)/(k + k1)
        m = -2.0 * (k2 * sigma * sigma - load) / (k + k1)
        failures = []
        if bad.any():
            with np.errstate(all="ignore"):
                limit = k1 / (2.0 * k2)
            v0, area, n = self.volume[idx], self.area[idx], self.index[idx]
            loads = np.broadcast_to(np.asarray(load, dtype=float), sigma.shape)

            def message(j):
                return _taylor_message(k1[j], k2[j], sigma[j], loads[j], limit[j], v0[j],
                                       area[j], n[j])  # fmt: skip

            failures.append(Failure(bad, NoRealSolutionError, message))
        return m, k, failures


class GaussianGasSpring:
    """The full gas law ``[(1 - z2/L)^-n - 1] m2 g``, L = V0/A, in the Gaussian sense.

    ``E[F] = load`` and ``k = E[F']`` for z2 ~ N(m, σ²) by an N-node Gauss–Hermite rule. The
    exact expectation diverges (the singularity at z2 = L is not integrable), so the rule
    stands for it and every node must lie inside the gas volume (``m + x_N σ < L``).

    Parameters
    ----------
    index : array_like
        Polytropic index n.
    limit : array_like
        Gas-volume limit L = V0/A, m.
    weight : array_like
        Static load m2 g, N.
    k1, k2 : array_like
        Taylor coefficients, for the starting mean ``-k2 σ²/k1``.
    volume, area : array_like
        V0 (m³) and A (m²), for the messages.
    nodes : int, optional
        Gauss–Hermite nodes.
    """

    def __init__(self, index, limit, weight, k1, k2, volume, area, nodes=20):
        self.index = np.atleast_1d(index).astype(float)
        self.limit = np.atleast_1d(limit).astype(float)
        self.weight = np.atleast_1d(weight).astype(float)
        self.k1, self.k2 = np.atleast_1d(k1).astype(float), np.atleast_1d(k2).astype(float)
        self.volume = np.atleast_1d(volume).astype(float)
        self.area = np.atleast_1d(area).astype(float)
        x, w = np.polynomial.hermite_e.hermegauss(nodes)
        self.nodes, self.weights = x, w / w.sum()

    def _moments(self, idx, m, sigma):
        """E[r^-n] - 1 and E[r^(-n-1)] by the rule, with r = 1 - z/L (points × nodes).

        The first is summed as expm1(-n log1p(-z/L)), so that it keeps its relative precision
        when the deflections are small against L (it is then of order (σ/L)²).
        """
        n, lim = self.index[idx][:, None], self.limit[idx][:, None]
        u = (m[:, None] + sigma[:, None] * self.nodes[None, :]) / lim
        t = -n * np.log1p(-u)
        # sums per row, not BLAS: a row then does not depend on how many rows there are
        w = self.weights
        return (np.expm1(t) * w).sum(axis=1), (np.exp(t) / (1.0 - u) * w).sum(axis=1)

    def mean_force(self, idx, m, sigma):
        e0m1, _ = self._moments(idx, m, sigma)
        return self.weight[idx] * e0m1

    def stiffness(self, idx, m, sigma):
        _, e1 = self._moments(idx, m, sigma)
        return self.weight[idx] * self.index[idx] / self.limit[idx] * e1

    def solve_mean(self, idx, sigma, load):
        """(m, k, failures) with ``E[F](m) = load``, by Newton's method on E[r^-n] - 1."""
        n, lim, wgt = self.index[idx], self.limit[idx], self.weight[idx]
        reach = self.nodes[-1] * sigma
        target = load / wgt if np.any(load) else np.zeros_like(sigma)
        m0 = -self.k2[idx] * sigma * sigma / self.k1[idx]
        m = m0.copy()
        bad = np.zeros(m.shape, dtype=bool)
        todo = np.arange(m.size)
        last = np.full(m.size, np.inf)
        for _ in range(60):
            out = m[todo] + reach[todo] >= lim[todo]
            bad[todo[out]] = True
            todo = todo[~out]
            if todo.size == 0:
                break
            e0m1, e1 = self._moments(idx[todo], m[todo], sigma[todo])
            step = (e0m1 - target[todo]) / (n[todo] * e1 / lim[todo])
            m[todo] -= step
            size = np.abs(step)
            # quadratic convergence: stop at a relative step of 1e-13, or once the steps stop
            # shrinking (the rounding floor of the node sum)
            going = (size > 1e-13 * np.abs(m[todo])) & (size < 0.5 * last[todo])
            last[todo] = size
            todo = todo[going]
            if todo.size == 0:
                break
        bad |= m + reach >= lim
        # harmless values (r = 1) where the rule left the gas volume: those points fail anyway
        _, e1 = self._moments(idx, np.where(bad, 0.0, m), np.where(bad, 0.0, sigma))
        k = wgt * n / lim * e1
        failures = []
        if bad.any():
            v0, area = self.volume[idx], self.area[idx]
            x_n = float(self.nodes[-1])

            def message(j):
                return (
                    f"the gas volume V0 = {v0[j]:.4g} m^3 is too small for this load and road: "
                    f"the suspension deflection std sigma = {sigma[j]:.4g} m puts the "
                    f"{self.nodes.size}-node Gauss-Hermite rule of the full gas law "
                    f"(mean about -k2 sigma^2/k1 = {m0[j]:.3g} m, nodes to +{x_n:.3g} sigma) "
                    f"at or beyond the gas-volume limit V0/A = {lim[j]:.4g} m "
                    f"(A = {area[j]:.4g} m^2)"
                )

            failures.append(Failure(bad, GasVolumeExhaustedError, message))
        return m, k, failures


@dataclass(frozen=True)
class ForceElements:
    """The force elements of arrays of struts: the seam between a strut and the engine.

    Attributes
    ----------
    velocity_elements : list
        The orifice (symmetric or asymmetric), the Coulomb friction and, with a table, the
        tabulated damper, in that order: each with ``damping(idx, sigma_v)``.
    spring : object
        The displacement element (gas spring, with the stops if any), with
        ``solve_mean(idx, sigma_z, load)``.
    k1 : ndarray
        The gas spring's small-deflection stiffness, N/m.
    mean_orifice : ndarray
        The orifice coefficient (Rc + Rr)/2, N·s²/m², for the starting damping.
    """

    velocity_elements: list
    spring: object
    k1: np.ndarray
    mean_orifice: np.ndarray


def force_elements(strut, static_load, spring: str = "taylor", nodes: int = 20) -> ForceElements:
    """The Gaussian-equivalent force elements of a strut (or arrays of struts) under a load.

    Parameters
    ----------
    strut : Strut or StrutArrays
        One strut, or many (one entry per design).
    static_load : array_like
        The static load W each strut carries, N (``m2 g`` on the quarter car): the gas spring
        is charged for it.
    spring : {"taylor", "gaussian"}, optional
        The paper's two-term Taylor spring or the full gas law by Gauss–Hermite.
    nodes : int, optional
        Gauss–Hermite nodes of the full gas law.

    Examples
    --------
    >>> from suspension_tf.model.strut import Strut
    >>> el = force_elements(Strut.paper(), 3250.0 * 9.80665)
    >>> [type(e).__name__ for e in el.velocity_elements], type(el.spring).__name__
    (['OrificeDamper', 'CoulombFriction'], 'TaylorGasSpring')
    """
    s = StrutArrays.of(strut) if isinstance(strut, Strut) else strut
    n, area, volume = s.polytropic_index, s.piston_area, s.gas_volume
    weight = static_load
    ratio = area / volume
    k1 = weight * n * ratio
    k2 = weight * n * (n + 1.0) / 2.0 * ratio * ratio
    if spring == "taylor":
        element = TaylorGasSpring(k1, k2, volume, area, n)
    else:
        element = GaussianGasSpring(n, volume / area, weight, k1, k2, volume, area, nodes)
    if s.bump_stop_stiffness is not None:
        stops = BumpStops(s.bump_stop_stiffness, s.bump_stop_compression, s.bump_stop_extension)
        if stops.active.any():
            element = SpringWithStops(element, stops)
    r = s.hydraulic_damping
    if s.compression_damping is not None:
        rc, rr = s.compression_damping, s.rebound_damping
        orifice = OrificeDamper(rc) if np.array_equal(rc, rr) else AsymmetricOrificeDamper(rc, rr)
        r = 0.5 * (rc + rr)
    else:
        orifice = OrificeDamper(r)
    elements = [orifice, CoulombFriction(s.friction_force)]
    if s.damper_table is not None:
        elements.append(TabulatedDamper(s.damper_table))
    return ForceElements(elements, element, k1, r)


def _taylor_message(k1, k2, sigma, load, limit, v0, area, n):
    """Why the Taylor spring has no real equivalent stiffness: the true cause, with numbers."""
    head = (
        "the Taylor spring's equivalent stiffness sqrt(k1^2 - 4 k2 (k2 sigma^2 - L)) is imaginary"
    )
    if not (k1 * k1 > 0.0 and k2 > 0.0 and math.isfinite(k1 * k1) and math.isfinite(limit)):
        return (
            f"{head}: its coefficients k1 = {k1:.4g} N/m and k2 = {k2:.4g} N/m^2 are outside "
            f"double precision (A/V0 = {area / v0:.4g} 1/m with V0 = {v0:.4g} m^3 and "
            f"A = {area:.4g} m^2): give a plausible gas volume and piston area"
        )
    if sigma <= limit:  # the deflection is fine: the mean force it must carry is not
        most = k1 * k1 / (4.0 * k2) - k2 * sigma * sigma
        return (
            f"{head}: the mean force it must carry, L = {load:.4g} N (the damper's mean force "
            f"with the sign of a pull into rebound), is beyond what the Taylor spring can carry "
            f"at the deflection std sigma = {sigma:.4g} m, -(k1^2/(4 k2) - k2 sigma^2) = "
            f"{-most:.4g} N: the damper is too asymmetric for this spring model"
        )
    need = (n + 1.0) * area * sigma
    return (
        f"{head}: the suspension deflection std sigma = {sigma:.4g} m exceeds the Taylor "
        f"limit k1/(2 k2) = V0/((n+1) A) = {limit:.4g} m. The gas volume V0 = {v0:.4g} m^3 is "
        f"too small for this road at piston area A = {area:.4g} m^2 (it would need "
        f"V0 > (n+1) A sigma = {need:.3g} m^3 at this sigma), or the road is too rough for "
        f"this suspension"
    )
