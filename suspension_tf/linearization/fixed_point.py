"""The statistical-linearization fixed point, solved for many designs at once.

One implementation serves :func:`~suspension_tf.linearize` (a batch of one) and
:func:`~suspension_tf.linearize_batch`. Each design's iterates depend on that design alone
(every operation is elementwise or a per-row sum, each design stops iterating on its own),
so a row of a batch equals the scalar call bit for bit (``tests/test_batch.py``). Keep it so:
a BLAS product over rows, or an iteration that runs on until the slowest design converges,
would make a design's last bits depend on its neighbours.

The map (λ, k) → (λ', k'), Eq. 7–24:

1. the deflection and velocity variances of the Eq. 24 car on the road, in closed form
   (:func:`~suspension_tf.closed_forms.deflection_variances`);
2. the velocity elements' equivalent damping at σ_ż2 (Eq. 8, 15) and their mean force;
3. the displacement elements' mean deflection m and equivalent stiffness k at σ_z2
   (Eq. 20–22, or the full gas law), with the expected strut force zero.

Newton's method on x = (log λ, log k) with a forward-difference Jacobian and backtracking,
started from the white-road closed form of λ (Eq. 33) and k = k1.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import (
    ConvergenceError,
    GasVolumeExhaustedError,
    NoRealSolutionError,
    UnstableSystemError,
)
from ..linear.closed_forms import deflection_variances, white_road_damping_unchecked
from ..linear.damped_tire import damped_tire_variances
from ..linear.quadrature import tabulated_deflection_variances
from ..model.strut import StrutArrays
from .elements import force_elements

__all__ = ["Problem", "Solution", "build_problem", "solve"]

_FD_STEP = 1e-7  # forward-difference step in log λ and log k
_MIN_STEP = 1e-3  # smallest backtracking factor before giving up
_RETRYABLE = (NoRealSolutionError, GasVolumeExhaustedError)


@dataclass
class Problem:
    """The designs: car and road arrays of length n, and the strut's force elements.

    Attributes
    ----------
    m1, m2, kt, gravity : ndarray
        Unsprung and sprung mass (kg), tire stiffness (N/m), g (m/s²).
    intensity : ndarray
        Road-velocity intensity W, m²/s.
    cutoff : ndarray
        Road filter pole a, rad/s (0: white-velocity road).
    velocity_elements : list
        Elements with ``damping(idx, sigma_v) -> (λ_i, mean force)``.
    spring : object
        The displacement element, with ``solve_mean(idx, sigma_z, load) -> (m, k, failures)``.
    k1 : ndarray
        Small-deflection stiffness, N/m: the starting k.
    start_damping : ndarray
        Starting λ, N·s/m.
    """

    m1: np.ndarray
    m2: np.ndarray
    kt: np.ndarray
    gravity: np.ndarray
    intensity: np.ndarray
    cutoff: np.ndarray
    velocity_elements: list
    spring: object
    k1: np.ndarray
    start_damping: np.ndarray
    spring_kind: str = "taylor"
    nodes: int = 20
    spectrum: tuple | None = None
    tire_damping: np.ndarray | None = None  # ct, N·s/m; None: the paper's undamped tire

    @property
    def n(self) -> int:
        return self.m1.size


@dataclass
class Solution:
    """Per-design results of :func:`solve` (NaN where a design failed).

    ``damping_parts`` holds each velocity element's share of λ (N·s/m), in the order of
    ``Problem.velocity_elements``. ``error`` is the exception class (None where solved) and
    ``message`` its sentence. ``history`` (if asked for) lists, per design, the iterates
    ``(λ, k, residual)``.
    """

    damping: np.ndarray
    stiffness: np.ndarray
    mean_deflection: np.ndarray
    deflection_std: np.ndarray
    velocity_std: np.ndarray
    damping_parts: list
    iterations: np.ndarray
    converged: np.ndarray
    residual: np.ndarray
    error: np.ndarray
    message: np.ndarray
    history: list | None = field(default=None)

    def copy_empty(self) -> Solution:
        """A Solution of the same size with every design unsolved (NaN, no error yet)."""
        n = self.damping.size
        nan = np.full(n, np.nan)
        return Solution(
            damping=nan.copy(), stiffness=nan.copy(), mean_deflection=nan.copy(),
            deflection_std=nan.copy(), velocity_std=nan.copy(),
            damping_parts=[nan.copy() for _ in self.damping_parts],
            iterations=np.zeros(n, dtype=np.int64), converged=np.zeros(n, dtype=bool),
            residual=nan.copy(), error=np.full(n, None, dtype=object),
            message=np.full(n, None, dtype=object),
            history=None if self.history is None else [[] for _ in range(n)],
        )  # fmt: skip

    def merge(self, idx, part: Solution, prefix: str = ""):
        """Put the designs of ``part`` (a solve of the subset ``idx``) into this one."""
        for name in ("damping", "stiffness", "mean_deflection", "deflection_std",
                     "velocity_std", "iterations", "converged", "residual"):  # fmt: skip
            getattr(self, name)[idx] = getattr(part, name)
        for mine, theirs in zip(self.damping_parts, part.damping_parts):
            mine[idx] = theirs
        for j, i in enumerate(idx):
            if part.error[j] is not None:
                self.error[i], self.message[i] = part.error[j], prefix + part.message[j]
            if self.history is not None and part.history is not None:
                self.history[i] = part.history[j]

    def raise_for(self, i: int):
        """Raise design i's error, if it has one."""
        err = self.error[i]
        if err is None:
            return
        if err is ConvergenceError:
            steps = self.history[i] if self.history is not None else None
            raise ConvergenceError(self.message[i], history=tuple(steps or ()))
        raise err(self.message[i])


class _Evaluation:
    """The map at a set of points: residual f = log(map(x)) - x and the intermediate values.

    ``fail`` marks the points where the map has no value; ``error`` and ``message`` (None
    when nothing failed) give each failing point's exception class and message.
    """

    __slots__ = ("error", "f", "fail", "m", "message", "parts", "sv", "sz")

    def __init__(self, problem: Problem, idx, x):
        ex = np.exp(x)
        lam, k = ex[:, 0], ex[:, 1]
        p = problem
        if p.spectrum is None:
            var_z, var_v = deflection_variances(
                p.m1[idx], p.m2[idx], p.kt[idx], k, lam, p.intensity[idx], p.cutoff[idx]
            )
            if p.tire_damping is not None:  # damped tires: Lyapunov, row by row
                var_z, var_v = _damped(p, idx, k, lam, var_z, var_v)
        else:  # a tabulated (measured) road spectrum: quadrature over frequency
            var_z, var_v = tabulated_deflection_variances(
                p.m1[idx], p.m2[idx], p.kt[idx], k, lam, p.spectrum
            )
        good = (var_z > 0.0) & (var_v > 0.0) & np.isfinite(var_z * var_v)
        if not good.all():
            var_z = np.where(good, var_z, 1.0)
            var_v = np.where(good, var_v, 1.0)
        sz, sv = np.sqrt(var_z), np.sqrt(var_v)
        parts = []
        load = None
        for element in p.velocity_elements:
            lam_i, mean_force = element.damping(idx, sv)
            parts.append(lam_i)
            if mean_force is not None:
                load = -mean_force if load is None else load - mean_force
        lam_new = parts[0] if len(parts) == 1 else sum(parts[1:], parts[0])
        m, k_new, failures = p.spring.solve_mean(idx, sz, 0.0 if load is None else load)
        f = np.empty_like(x)
        f[:, 0] = np.log(lam_new)  # λ' > 0 and k' > 0 (failed points carry k' = 1)
        f[:, 1] = np.log(k_new)
        f -= x
        self.fail = ~good
        self.error = self.message = None
        if failures or not good.all():
            self.error = np.full(idx.size, None, dtype=object)
            self.message = np.full(idx.size, None, dtype=object)
            if not good.all():
                self.error[~good] = UnstableSystemError
                self.message[~good] = _unstable_messages(p, idx, lam, k, ~good)
            for failure in failures:
                new = failure.mask & ~self.fail
                if new.any():
                    self.error[new] = failure.error
                    for j in np.flatnonzero(new):
                        self.message[j] = failure.message
                    self.fail |= new
            f[self.fail] = np.nan
        self.f, self.parts, self.m, self.sz, self.sv = f, parts, m, sz, sv

    def retryable(self):
        """Points that failed with no real solution or an exhausted gas volume."""
        if self.error is None:
            return self.fail
        return np.array([e in _RETRYABLE for e in self.error], dtype=bool)

    def text(self, j) -> str:
        """The message of failing point j (element messages are formatted here, once)."""
        msg = self.message[j]
        return msg(j) if callable(msg) else msg


def _unstable_messages(p, idx, lam, k, mask):
    out = []
    for j in np.flatnonzero(mask):
        i = idx[j]
        out.append(
            f"the equivalent linear system has no finite stationary variance at "
            f"lambda = {lam[j]:.6g} N*s/m, k = {k[j]:.6g} N/m: with sprung mass "
            f"m2 = {p.m2[i]:.6g} kg, unsprung mass m1 = {p.m1[i]:.6g} kg, tire stiffness "
            f"kt = {p.kt[i]:.6g} N/m and road intensity W = {p.intensity[i]:.6g} m^2/s "
            f"its variances over- or underflow double precision"
        )
    return out


def _convergence_hint(p, i, history):
    """The likely cause of a stalled iteration, in words, with the design's numbers."""
    weight = p.m2[i] * p.gravity[i]
    friction = sum(
        float(e.force[i]) for e in p.velocity_elements if hasattr(e, "force")
    )  # Coulomb elements carry .force
    if friction >= weight:
        return (
            f"the Coulomb friction Ff = {friction:.4g} N is at or above the static load m2 g = "
            f"{weight:.4g} N: the strut sticks, which the sliding-friction equivalent "
            f"sqrt(2/pi) Ff/sigma does not describe, and its fixed point may be ill-posed"
        )
    if history and len(history) >= 3:
        last = [h[2] for h in history[-3:]]
        if last[-1] > 0.5 * last[0]:
            return (
                "the residual stalled (not shrinking between iterations): the design is far "
                "from where the equivalent linear system is well defined; check its inputs"
            )
    return "raise max_iter, or loosen tol"


def _worst(f):
    """Largest relative mismatch max |λ'/λ - 1|, |k'/k - 1| of each row of residuals."""
    return np.max(np.abs(np.expm1(f)), axis=1)


def solve(problem: Problem, *, tol: float, max_iter: int, history: bool = False) -> Solution:
    """Newton's method on (log λ, log k) for every design of ``problem``; failures are marked.

    A design fails with the error its map raised at the current point (or, in the
    finite-difference Jacobian, at both the forward and the backward point; or in
    backtracking, once the step has been halved below 1e-3), or with
    :class:`ConvergenceError` after ``max_iter`` iterations.
    """
    nw = _Newton(problem, history)
    for it in range(1, max_iter + 1):
        act = nw.check_convergence(tol, it)
        if act.size == 0:
            break
        act, jac = nw.jacobian(act)
        if act.size == 0:
            continue
        nw.backtrack(act, _newton_step(nw.f[act], jac))
    return nw.solution(tol, max_iter)


def _damped(p, idx, k, lam, var_z, var_v):
    """The deflection variances of the designs whose tire is damped, by Lyapunov."""
    ct = p.tire_damping[idx]
    rows = np.flatnonzero(ct > 0.0)
    if rows.size == 0:
        return var_z, var_v
    ii = idx[rows]
    got = damped_tire_variances(p.m1[ii], p.m2[ii], p.kt[ii], ct[rows], k[rows], lam[rows],
                                p.intensity[ii], p.cutoff[ii], p.gravity[ii])  # fmt: skip
    var_z, var_v = var_z.copy(), var_v.copy()
    var_z[rows], var_v[rows] = got["suspension_deflection"], got["suspension_velocity"]
    return var_z, var_v


class _Newton:
    """The iterates of every design: x = (log λ, log k), the map's residual and its results.

    Each design moves on its own (its rows of every array), and stops on its own: converged,
    failed (the first failure is the one it reports) or out of iterations.
    """

    def __init__(self, problem, history):
        n = problem.n
        self.problem = problem
        self.x = np.column_stack([np.log(problem.start_damping), np.log(problem.k1)])
        ev = _Evaluation(problem, np.arange(n), self.x)
        self.f = ev.f
        self.parts = [q.copy() for q in ev.parts]
        self.m, self.sz, self.sv = ev.m.copy(), ev.sz.copy(), ev.sv.copy()
        self.error = np.full(n, None, dtype=object)
        self.message = np.full(n, None, dtype=object)
        for j in np.flatnonzero(ev.fail):
            self.error[j], self.message[j] = ev.error[j], ev.text(j)
        self.active = ~ev.fail
        self.converged = np.zeros(n, dtype=bool)
        self.iterations = np.zeros(n, dtype=np.int64)
        self.hist = [[] for _ in range(n)] if history else None
        self.last_err = np.full(n, np.nan)

    def fail(self, i_designs, ev_points, evaluation):
        """Mark designs failed, with the error of their point in ``evaluation``."""
        # the first failure of a design is the one it reports (the scalar loop raised there)
        for i, j in zip(i_designs, ev_points):
            if self.error[i] is None:
                self.error[i], self.message[i] = evaluation.error[j], evaluation.text(j)
                self.active[i] = False

    def check_convergence(self, tol, it):
        """Record the residuals, retire the converged designs; the designs still going."""
        act = np.flatnonzero(self.active)
        if act.size == 0:
            return act
        err = _worst(self.f[act])
        self.last_err[act] = err
        if self.hist is not None:
            lk = np.exp(self.x[act])
            for i, (lam_i, k_i), e in zip(act, lk, err):
                self.hist[i].append((float(lam_i), float(k_i), float(e)))
        done = err <= tol
        self.converged[act[done]] = True
        self.iterations[act[done]] = it - 1
        self.active[act[done]] = False
        return act[~done]

    def jacobian(self, act):
        """Forward-difference Jacobians (backward where the forward point fails): (act, jac)."""
        problem, x, f = self.problem, self.x, self.f
        # both columns in one evaluation; where the forward point has no real solution or
        # leaves the gas volume, a backward difference instead
        na = act.size
        xp = np.concatenate([x[act], x[act]])
        xp[:na, 0] += _FD_STEP
        xp[na:, 1] += _FD_STEP
        evp = _Evaluation(problem, np.concatenate([act, act]), xp)
        retryable = evp.retryable()
        jac = np.empty((na, 2, 2))
        jac[:, :, 0] = (evp.f[:na] - f[act]) / _FD_STEP
        jac[:, :, 1] = (evp.f[na:] - f[act]) / _FD_STEP
        retry = np.flatnonzero(evp.fail & retryable)
        evb = None
        if retry.size:
            xb = xp[retry].copy()
            xb[np.arange(retry.size), retry // na] -= 2.0 * _FD_STEP
            evb = _Evaluation(problem, act[retry % na], xb)
            jac[retry % na, :, retry // na] = (f[act[retry % na]] - evb.f) / _FD_STEP
        for col in (0, 1):
            points = np.arange(col * na, (col + 1) * na)
            hard = points[evp.fail[points] & ~retryable[points]]
            self.fail(act[hard % na], hard, evp)
            if evb is not None:
                back = np.flatnonzero(evb.fail & (retry // na == col))
                self.fail(act[retry[back] % na], back, evb)
        sel = self.active[act]
        return act[sel], jac[sel]

    def backtrack(self, act, dx):
        """Halve the step until the map can be evaluated and the residual does not grow."""
        problem, x, f = self.problem, self.x, self.f
        t = np.ones(act.size)
        pending = np.arange(act.size)
        fmax = np.max(np.abs(f[act]), axis=1)
        while pending.size:
            rows = act[pending]
            xt = x[rows] + t[pending, None] * dx[pending]
            evt = _Evaluation(problem, rows, xt)
            small = t[pending] < _MIN_STEP
            grew = np.max(np.abs(evt.f), axis=1) > fmax[pending]
            accept = ~evt.fail & (~grew | small)
            terminal = evt.fail & small
            if accept.any():
                a = np.flatnonzero(accept)
                ia = rows[a]
                x[ia] = xt[a]
                f[ia] = evt.f[a]
                for q_all, q_new in zip(self.parts, evt.parts):
                    q_all[ia] = q_new[a]
                self.m[ia], self.sz[ia], self.sv[ia] = evt.m[a], evt.sz[a], evt.sv[a]
            if terminal.any():
                tj = np.flatnonzero(terminal)
                self.fail(rows[tj], tj, evt)
            again = ~accept & ~terminal
            t[pending[again]] *= 0.5
            pending = pending[again]

    def solution(self, tol, max_iter):
        """The :class:`Solution`: NaN where a design failed, ConvergenceError where it ran out."""
        hist, f = self.hist, self.f
        for i in np.flatnonzero(self.active):
            self.error[i] = ConvergenceError
            self.message[i] = (
                f"statistical linearization did not converge in {max_iter} iterations "
                f"(relative residual {self.last_err[i]:.3g} > tol {tol:.3g}); "
                + _convergence_hint(self.problem, i, hist[i] if hist is not None else None)
            )
        solved = self.converged
        nan = np.where(solved, 0.0, np.nan)
        lam, k = np.exp(self.x[:, 0]) + nan, np.exp(self.x[:, 1]) + nan
        return Solution(
            damping=lam,
            stiffness=k,
            mean_deflection=self.m + nan,
            deflection_std=self.sz + nan,
            velocity_std=self.sv + nan,
            damping_parts=[q + nan for q in self.parts],
            iterations=self.iterations,
            converged=self.converged,
            residual=np.where(solved, _worst(np.where(np.isfinite(f), f, 0.0)), np.nan),
            error=self.error,
            message=self.message,
            history=hist,
        )


def _newton_step(fa, jac):
    """The Newton step -J⁻¹ f of each design (a plain fixed-point step where J is singular)."""
    det = jac[:, 0, 0] * jac[:, 1, 1] - jac[:, 0, 1] * jac[:, 1, 0]
    ok = np.isfinite(det) & (det != 0.0)
    safe = np.where(ok, det, 1.0)
    dx = np.empty_like(fa)
    dx[:, 0] = -(jac[:, 1, 1] * fa[:, 0] - jac[:, 0, 1] * fa[:, 1]) / safe
    dx[:, 1] = -(-jac[:, 1, 0] * fa[:, 0] + jac[:, 0, 0] * fa[:, 1]) / safe
    dx[~ok] = fa[~ok]  # a singular Jacobian: one plain fixed-point step
    return dx


def start_damping(hydraulic_damping, friction_force, tire_stiffness, intensity):
    """Starting λ: the white-road closed form (exact there, close on a filtered road)."""
    return np.atleast_1d(
        white_road_damping_unchecked(hydraulic_damping, friction_force, tire_stiffness, intensity)
    )


def build_problem(params: dict, intensity, cutoff, spring: str, nodes: int = 20,
                  table=None, spectrum=None) -> Problem:  # fmt: skip
    """The problem of arrays of designs: the car, the road and the strut's force elements.

    Parameters
    ----------
    params : dict of ndarray
        The fields of :class:`~suspension_tf.HydropneumaticSuspension`, equal-length arrays;
        optionally ``compression_damping`` and ``rebound_damping`` (N·s²/m²) and
        ``bump_stop_compression``, ``bump_stop_extension`` (m, inf: none) and
        ``bump_stop_stiffness`` (N/m).
    intensity, cutoff : ndarray
        Road-velocity intensity W (m²/s) and filter pole a (rad/s, 0 for a white road).
    spring : {"taylor", "gaussian"}
    nodes : int
        Gauss–Hermite nodes of the Gaussian spring.
    table : DamperTable, optional
        A tabulated damper added to the orifice (the same for every design).
    spectrum : (f, weights, G), optional
        A tabulated road spectrum (Hz, Hz, m²/Hz one-sided) instead of the rational one of
        ``intensity`` and ``cutoff`` (which then give only the starting damping).

    The velocity elements are, in this order, the orifice, the Coulomb friction and (with a
    table) the tabulated damper.
    """
    m1, m2, kt = params["unsprung_mass"], params["sprung_mass"], params["tire_stiffness"]
    g = params["gravity"]
    struts = StrutArrays.from_columns(params, table)
    elements = force_elements(struts, m2 * g, spring, nodes)
    velocity_elements = elements.velocity_elements
    r, ff = elements.mean_orifice, struts.friction_force
    if table is not None:
        lam0 = _table_start(r, ff, kt, intensity, velocity_elements[-1])
    else:
        lam0 = start_damping(r, ff, kt, intensity)
    return Problem(
        m1=m1,
        m2=m2,
        kt=kt,
        gravity=g,
        intensity=intensity,
        cutoff=cutoff,
        velocity_elements=velocity_elements,
        spring=elements.spring,
        k1=elements.k1,
        start_damping=lam0,
        spring_kind=spring,
        nodes=nodes,
        spectrum=spectrum,
        tire_damping=_tire_damping(params),
    )


def _tire_damping(params):
    ct = params.get("tire_damping")
    return None if ct is None or not np.any(ct > 0.0) else np.asarray(ct, dtype=float)


def _table_start(r, ff, kt, intensity, damper):
    """Starting λ with a tabulated damper: the white-road balance λ σ² = kt W / 2, iterated."""
    from ..linear.closed_forms import SQRT_2_OVER_PI, SQRT_8_OVER_PI

    lam = np.full(np.shape(kt), float(np.max(damper.slopes)))
    for _ in range(30):
        sv = np.sqrt(kt * intensity / (2.0 * lam))
        lam_t, _ = damper.expectations(sv)
        new = SQRT_8_OVER_PI * r * sv + SQRT_2_OVER_PI * ff / sv + lam_t
        lam = np.sqrt(lam * new)  # geometric damping of the iteration: it cannot overshoot
    return lam
