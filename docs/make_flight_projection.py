"""Regenerate docs/flight-projection.md: the series with its flight part put on the free-fall ridge.

Run by hand (about twenty minutes on two cores):
    python docs/make_flight_projection.py > docs/flight-projection.md

An experiment, not part of the package. In flight the tire carries nothing and the strut's
velocity relaxes, in the orifice's time constant (about 2 ms), to the terminal velocity v*(z2)
at which the strut's whole force vanishes: both masses then fall freely (docs/derived-closure.md,
section `flights`). The quasi-moment series smears that ridge. The trial density here is the
series p_s with its flight part moved onto the ridge,

    p = p_s 1_C + P(p_s 1_F),   P: every flight point's ż2 replaced by v*(z2),

so that E_p[g] = E_s[g] + E_s[1_F (g(x̂) − g(x))], x̂ = x with ż2 = v*(z2). That is linear in
the series' coefficients, so the moment equations stay one linear solve about each reference,
with the flight terms added to the series' own matrix; the reference then moves to the
projected density's mean and covariance, to a fixed point. Nothing is fitted and there is no
parameter beyond the series'. It is the limit of a strut that relaxes at once (time constant
→ 0); the series alone is the other limit, a ridge it cannot hold.

The flight terms are integrated on nodes of the flight half-space zt < −W/kt in the grid's
coordinates rotated so that the first lies along zt (Gauss–Legendre in it up to the lift-off
level, Gauss–Hermite across it and in the body's and road's states): on the series' own grid
the oblique half-space's incomplete Hermite moments vary faster than its 27 nodes resolve
(the flight mass came out 0.23 there against the exact 0.0964 on lift-off design 5; on these
nodes 0.0963659, as the exact integral along zt).

Its later sections ask how long a point in flight has been off the road, in Monte Carlo and in
a model that needs only the series (``excursion_model``), try the flight moved only part of the
way to the ridge (``PartlyRelaxed``), and relax each flight point by its own depth below the
lift-off level, as that model's ages at that depth give it (``DepthRelaxed``).
"""

from __future__ import annotations

import functools
import math
import sys
import time
import warnings

import numpy as np
import scipy.linalg

import suspension_tf as st
import suspension_tf.linearization.quasi_moment as qm
from suspension_tf.linearization import quarter_car_closure as qcc
from suspension_tf.linearization.hermite_tables import hermite_table, tables

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent))
from make_derived_closure import RMS, SHORT, liftoff_grid, terminal_velocity

ORDER, NODES, WIDTH = 8, 27, 7.0  # the series of derived_closure with three grid states
ALONG, ACROSS, OTHER = 16, 24, 3  # flight nodes: along zt, across it, per other state


class Projected:
    """The series of ``derived_closure`` (three grid states) with its flight part projected."""

    def __init__(self, s, road):
        self.s = s
        self.a, self.b, self.force, self.g = qcc._system(s, road, True)
        self.breaks = qm._checked_breaks(qcc._breaks(s.strut, 3), 3)
        self.ridges = qm._checked_ridges(qcc._ridges(s, 5), 2, 5, 3)
        self.tab = tables(5, 3, ORDER, 2, NODES, WIDTH, None)
        self.level = -(s.unsprung_mass + s.sprung_mass) * s.gravity / s.tire_stiffness
        self.cols = sorted(self.tab.col, key=self.tab.col.get)

    def solve(self, mean, cov):
        """The projected series about one reference: its solution (a quasi_moment _Solution)."""
        mean, cov = qcc._exact_identities(np.asarray(mean, float), np.asarray(cov, float))
        tab, a, b, g = self.tab, self.a, self.b, self.g
        s_ = qm._cholesky(cov)
        sol = qm._Solution.__new__(qm._Solution)
        sol.tab, sol.mean, sol.s = tab, mean, s_
        sol.rules = tab.state_rules(qm._standardized_breaks(self.breaks, mean, s_, 3))
        axes = [t for t, _, _ in sol.rules]
        sol.u = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        sol.f = qm._force(self.force, mean + sol.u @ s_[:, :3].T, 2, s_, None)
        s_inv = scipy.linalg.solve_triangular(s_, np.eye(5), lower=True)
        products = tab.grid_products(sol.f, sol.rules,
                                     qm._ridge_products(tab, self.ridges, mean, s_))  # fmt: skip
        full = tab.matrix(s_inv @ a @ s_, s_inv @ (a @ mean), s_inv @ g @ g.T @ s_inv.T,
                          s_inv @ b, products)  # fmt: skip
        self.s_, self.s_inv, self.mean = s_, s_inv, mean
        self._flight_nodes()
        full = full + self._correction()
        mat, rhs = full[:, 1:], -full[:, 0]
        c = np.linalg.solve(mat, rhs)
        sol.c, sol.residual, sol.scale, sol.lu = c, float(np.max(np.abs(mat @ c - rhs))), 1.0, None
        return sol

    def _flight_nodes(self):
        s_, mean = self.s_, self.mean
        ah = s_[2, :3] / np.linalg.norm(s_[2, :3])  # zt's direction in the grid coordinates
        q, _ = np.linalg.qr(np.column_stack([ah, np.eye(3)[:, :2]]))
        q[:, 0] *= np.sign(q[:, 0] @ ah)
        top = min((self.level - mean[2]) / np.linalg.norm(s_[2, :3]), WIDTH + 1.0)
        gl, glw = np.polynomial.legendre.leggauss(ALONG)
        half = 0.5 * (top + WIDTH + 1.0)
        w0 = -WIDTH - 1.0 + half * (gl + 1.0)
        ww0 = half * glw * np.exp(-0.5 * w0**2) / math.sqrt(2.0 * math.pi)

        def hermite(n):
            x, w = np.polynomial.hermite_e.hermegauss(n)
            return x, w / w.sum()

        gh, ghw = hermite(ACROSS)
        w = np.stack(np.meshgrid(w0, gh, gh, indexing="ij"), -1).reshape(-1, 3)
        ww = functools.reduce(np.multiply.outer, [ww0, ghw, ghw]).ravel()
        gy, gyw = hermite(OTHER)
        yy = np.stack(np.meshgrid(gy, gy, indexing="ij"), -1).reshape(-1, 2)
        z = np.concatenate([np.repeat(w @ q.T, len(yy), 0), np.tile(yy, (len(w), 1))], 1)
        weight = np.multiply.outer(ww, np.multiply.outer(gyw, gyw).ravel()).ravel()
        keep = weight > 1e-18 * weight.max()
        self.fz, self.fw = z[keep], weight[keep]
        self.fx = mean + self.fz @ s_.T
        self.fxh = self.fx.copy()
        self.fxh[:, 1] = terminal_velocity(
            self.s, np.minimum(self.fx[:, 0], 0.999 * self.s.gas_limit_deflection)
        )
        self.ff, self.ffh = self.force(self.fx), self.force(self.fxh)

    def _tables(self, z):
        return [hermite_table(z[:, k], ORDER) for k in range(5)]

    def _basis(self, tab_z, idx):
        out = np.ones((len(idx), len(self.cols)))
        for j, be in enumerate(self.cols):
            for k in range(5):
                if be[k]:
                    out[:, j] *= tab_z[k][be[k]][idx]
        return out

    def _generator(self, tab_z, dz, dz2, idx):
        """𝓛 ψ_α at the nodes idx for every α of the series (∂_j ψ_α = √α_j ψ_(α−e_j))."""
        cache = {}

        def psi(e):
            if e not in cache:
                t = np.ones(len(idx))
                for k in range(5):
                    if e[k]:
                        t = t * tab_z[k][e[k]][idx]
                cache[e] = t
            return cache[e]

        pairs = [(i, j) for i in range(5) for j in range(5) if dz2[i, j] != 0.0]
        out = np.zeros((len(idx), len(self.tab.betas)))
        for r, al in enumerate(self.tab.betas):
            t = np.zeros(len(idx))
            for j in range(5):
                if al[j]:
                    t += math.sqrt(al[j]) * psi((*al[:j], al[j] - 1, *al[j + 1 :])) * dz[idx, j]
            for i, j in pairs:
                e = list(al)
                if e[i] == 0:
                    continue
                e[i] -= 1
                if e[j] == 0:
                    continue
                cf = math.sqrt(al[i] * e[j])
                e[j] -= 1
                t += 0.5 * dz2[i, j] * cf * psi(tuple(e))
            out[:, r] = t
        return out

    def _correction(self, chunk=6000):
        """E_φ[ψ_β 1_F (𝓛ψ_α(x̂) − 𝓛ψ_α(x))] for every row α and column β."""
        s_inv = self.s_inv
        dz2 = s_inv @ self.g @ self.g.T @ s_inv.T
        dz = (self.fx @ self.a.T + self.ff @ self.b.T) @ s_inv.T
        dzh = (self.fxh @ self.a.T + self.ffh @ self.b.T) @ s_inv.T
        tz, tzh = self._tables(self.fz), self._tables((self.fxh - self.mean) @ s_inv.T)
        out = np.zeros((len(self.tab.betas), len(self.cols)))
        for start in range(0, len(self.fz), chunk):
            idx = np.arange(start, min(start + chunk, len(self.fz)))
            basis = self._basis(tz, idx) * self.fw[idx, None]
            out += (
                self._generator(tzh, dzh, dz2, idx) - self._generator(tz, dz, dz2, idx)
            ).T @ basis
        return out

    def flight_shift(self, c, g):
        """E_s[1_F (g(x̂) − g(x))] for g(x, f) -> (n, k)."""
        dens = np.zeros(len(self.fz))
        tz = self._tables(self.fz)
        for start in range(0, len(self.fz), 6000):
            idx = np.arange(start, min(start + 6000, len(self.fz)))
            dens[idx] = self._basis(tz, idx) @ np.concatenate([[1.0], c])
        wd = dens * self.fw
        return wd @ g(self.fxh, self.ffh) - wd @ g(self.fx, self.ff)

    def moments(self, sol):
        """The projected density's mean and covariance."""
        m, cov = sol.moments()
        second = cov + np.outer(m, m)
        d = self.flight_shift(sol.c, lambda x, f: np.concatenate([x, x[:, 1:2] * x], 1))
        m = m + d[:5]
        second[1, :] += d[5:]
        second[:, 1] += d[5:]
        second[1, 1] -= d[6]
        cov = second - np.outer(m, m)
        return m, 0.5 * (cov + cov.T)


class PartlyRelaxed(Projected):
    """The flight part moved only part of the way to the ridge: ż2 → v* + A (ż2 − v*), the
    exponential relaxation's memory e^(−age/τ) replaced by one number A (A = 0: the
    projection above, A = 1: the series alone)."""

    memory = 0.0

    def _flight_nodes(self):
        super()._flight_nodes()
        v_star = self.fxh[:, 1]
        self.fxh[:, 1] = v_star + self.memory * (self.fx[:, 1] - v_star)
        self.ffh = self.force(self.fxh)


class DepthRelaxed(Projected):
    """The flight part relaxed by its depth: ż2 → v* + e^(−κ d) (ż2 − v*), d the point's depth
    below the lift-off level. In the excursion model (:func:`excursion_model`) a point at depth
    d has been off the road for the first-passage time of a Brownian motion with drift μ from
    d (the motion is reversible), an inverse Gaussian of mean d/μ and shape d²/q, whose
    Laplace transform at 1/τ is e^(−κ d) with κ = (μ/q)(√(1 + 2q/(μ²τ)) − 1); averaged over
    the depths it is the model's mean memory. With ``ages`` J > 1 each point carries J ages
    instead, the inverse Gaussian's quantiles at (j + ½)/J, each relaxed as e^(−age/τ):
    the flight's spread of velocities at one depth. μ, q and τ come from the product's
    series, nothing from Monte Carlo."""

    drift = intensity = tau = None
    ages = 1

    def _flight_nodes(self):
        super()._flight_nodes()
        v_star = self.fxh[:, 1].copy()
        depth = np.maximum(self.level - self.fx[:, 2], 1e-12)
        mu, q, j = self.drift, self.intensity, self.ages
        if j == 1:
            kappa = (mu / q) * (math.sqrt(1.0 + 2.0 * q / (mu**2 * self.tau)) - 1.0)
            memory = np.exp(-kappa * depth)[None, :]
        else:
            phi = depth * mu / q  # the age over its mean is an inverse Gaussian of shape φ
            age = np.stack([_inverse_gaussian_quantile((i + 0.5) / j, phi)
                            for i in range(j)]) * (depth / mu)  # fmt: skip
            memory = np.exp(-age / self.tau)
        self.fz, self.fw = np.tile(self.fz, (j, 1)), np.tile(self.fw / j, j)
        self.fx, self.ff = np.tile(self.fx, (j, 1)), np.tile(self.ff, (j, 1))
        self.fxh = self.fx.copy()
        v_star = np.tile(v_star, j)
        self.fxh[:, 1] = v_star + memory.ravel() * (self.fx[:, 1] - v_star)
        self.ffh = self.force(self.fxh)


def _inverse_gaussian_quantile(u, phi):
    """The u-quantile of the inverse Gaussian of mean 1 and shape φ (an array), checked
    against its CDF; where scipy's quantile misses it (extreme shapes), bisection on the CDF."""
    import scipy.stats

    def cdf(x):
        return scipy.stats.invgauss.cdf(x, 1.0 / phi, scale=phi)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # checked below
        x = scipy.stats.invgauss.ppf(u, 1.0 / phi, scale=phi)
    bad = ~np.isfinite(x) | (np.abs(cdf(np.where(np.isfinite(x), x, 1.0)) - u) > 1e-9)
    if np.any(bad):
        lo, hi = np.full(bad.sum(), -40.0), np.full(bad.sum(), 15.0)  # log x
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            below = scipy.stats.invgauss.cdf(np.exp(mid), 1.0 / phi[bad], scale=phi[bad]) < u
            lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
        x[bad] = np.exp(0.5 * (lo + hi))
    return x


def outputs(pr, sol):
    """RMS values, mean deflection and time off the road of the projected density."""
    s = pr.s
    res = sol.result(0)
    kt, weight = s.tire_stiffness, (s.unsprung_mass + s.sprung_mass) * s.gravity
    ell = np.array([0.0, 0.0, 1.0, 0.0, 0.0])

    def transmitted(z):
        return np.maximum(kt * z, -weight)

    tm = res.expect_linear(ell, transmitted, [pr.level])
    t2 = res.expect_linear(ell, lambda z: transmitted(z) ** 2, [pr.level])
    lift = res.expect_linear(ell, lambda z: (z < pr.level).astype(float), [pr.level])
    m, cov = pr.moments(sol)
    d = pr.flight_shift(sol.c, lambda x, f: np.stack([f[:, 0], f[:, 0] ** 2], -1))
    fm, f2 = res.force_mean[0] + d[0], res.force_second_moment[0, 0] + d[1]
    rms = dict(body_acceleration=math.sqrt(f2 - fm**2) / s.sprung_mass,
               suspension_deflection=math.sqrt(cov[0, 0]),
               suspension_velocity=math.sqrt(cov[1, 1]), tire_deflection=math.sqrt(cov[2, 2]),
               relative_dynamic_load=math.sqrt(t2 - tm**2) / weight)  # fmt: skip
    return rms, m[0], lift


def projected_closure(s, road, max_iter=60, tol=1e-5, memory=None, ages=None):
    """The fixed point from the product's own series: (outputs, reference moves); with
    ``memory`` A, the partly relaxed flight (:class:`PartlyRelaxed`); with ``ages`` J, the
    flight relaxed by its depth (:class:`DepthRelaxed`)."""
    base = qcc.derived_closure(s, road)
    if ages is not None:
        pr = DepthRelaxed(s, road)
        pr.drift, pr.intensity, pr.tau = _excursion(s, road, base)
        pr.ages = ages
    elif memory is None:
        pr = Projected(s, road)
    else:
        pr = PartlyRelaxed(s, road)
        pr.memory = memory
    mean, cov = base.moments.mean, base.moments.covariance
    step, last = 1.0, np.inf
    for it in range(1, max_iter + 1):
        sol = pr.solve(mean, cov)
        new_mean, new_cov = pr.moments(sol)
        ref = pr.s_ @ pr.s_.T
        move = max(np.max(np.abs(np.linalg.solve(pr.s_, new_mean - pr.mean))),
                   np.max(np.abs(np.sqrt(np.abs(np.diag(new_cov)) / np.diag(ref)) - 1.0)))  # fmt: skip
        if move < tol:
            return outputs(pr, sol), it
        if move > 0.9 * last:  # as quasi_moment_closure: shorter moves where they overshoot
            step = max(0.5 * step, 0.125)
        last = move
        mean, cov = pr.mean + step * (new_mean - pr.mean), ref + step * (new_cov - ref)
        qm._cholesky(cov)  # a covariance that is not positive definite ends the solve
    raise st.ConvergenceError(f"the projected series did not settle in {max_iter} moves")


def _errors(rms, mean, mc):
    e = [rms[n] / mc["rms"][n] - 1.0 for n in RMS]
    em = mean / mc["mean_deflection"] - 1.0
    se = (mean - mc["mean_deflection"]) / mc["mean_deflection_stderr"]
    return e, em, max(map(abs, e)) < 0.02 and (abs(em) < 0.05 or abs(se) < 3.0)


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    print("# The series with its flight on the free-fall ridge (an experiment)\n")
    print("Made by `python docs/make_flight_projection.py` (run by hand, about twenty minutes); "
          "the method is in the script's docstring and docs/theory.md, section 9. Every "
          "lift-off development design (docs/liftoff_grid.json; the test grid is left out, as "
          "from every choice): the product's series (`derived_closure`) and the same series "
          "with its flight part projected onto the ridge ż2 = v*(z2), errors against Monte "
          "Carlo in %.\n")  # fmt: skip
    print("| design | off road, MC | series: " + " | ".join(SHORT) + " | mean | projected: "
          + " | ".join(SHORT) + " | mean | off road | moves | s |")  # fmt: skip
    print("|---" * (2 * len(SHORT) + 7) + "|")
    rows = []
    for label, s, road, mc in liftoff_grid():
        try:
            base = qcc.derived_closure(s, road)
        except st.SuspensionTFError as err:
            print(f"| {label} | {mc['lift_off_fraction']:.3f} | {type(err).__name__} |"
                  + " |" * (2 * len(SHORT) + 4))  # fmt: skip
            continue
        eb, mb, okb = _errors(base.rms, base.mean_deflection, mc)
        t0 = time.perf_counter()
        try:
            (rms, mean, lift), moves = projected_closure(s, road)
        except st.SuspensionTFError as err:
            print(f"| {label} | {mc['lift_off_fraction']:.3f} | "
                  + " | ".join(f"{100 * e:+.2f}" for e in eb) + f" | {100 * mb:+.1f} | "
                  f"{type(err).__name__}: {str(err)[:40]} |" + " |" * (len(SHORT) + 3))  # fmt: skip
            rows.append((mc, eb, mb, okb, None))
            continue
        ep, mp, okp = _errors(rms, mean, mc)
        rows.append((mc, eb, mb, okb, (ep, mp, okp)))
        print(f"| {label} | {mc['lift_off_fraction']:.3f} | "
              + " | ".join(f"{100 * e:+.2f}" for e in eb) + f" | {100 * mb:+.1f} | "
              + " | ".join(f"{100 * e:+.2f}" for e in ep) + f" | {100 * mp:+.1f} | "
              f"{lift:.3f} | {moves} | {time.perf_counter() - t0:.0f} |")  # fmt: skip
    both = [r for r in rows if r[4] is not None]
    far = [r for r in both if r[2] > 0.2]
    bracket = [r for r in far if r[4][1] < 0.0]
    print(f"\nThe series solves {len(rows)} designs; the projected series solves "
          f"{len(both)} of them. Meeting the bar (every RMS within 2 %, the mean within 5 % or 3 "
          f"standard errors): the series {sum(r[3] for r in rows)}, the projected series "
          f"{sum(r[4][2] for r in both)}.")  # fmt: skip
    if far:
        lo, hi = min(r[2] for r in far), max(r[2] for r in far)
        plo, phi = min(r[4][1] for r in far), max(r[4][1] for r in far)
        print(f"Where both solve and the series' mean deflection is more than 20 % too large "
              f"({len(far)} designs: {100 * lo:+.0f} to {100 * hi:+.0f} %), the projected "
              f"series' is too small on {len(bracket)} of them ({100 * plo:+.0f} to "
              f"{100 * phi:+.0f} %): the two limits of the strut's relaxation bracket Monte "
              "Carlo's mean.")  # fmt: skip
    print()
    flight_lengths()
    flight_ages()
    depth_relaxed()


def flight_lengths(design=5, runs=2, duration=20.0):
    """The Monte Carlo's flights at its stored time step and at a quarter of it."""
    from suspension_tf.simulation import time_history

    label, s, road, mc = list(liftoff_grid())[design]
    weight = (s.unsprung_mass + s.sprung_mass) * s.gravity
    out = []
    for dt in (mc["dt"], mc["dt"] / 4.0):
        hist = [time_history(s, road, duration=duration, dt=dt, run=r, seed=0)
                for r in range(runs)]  # fmt: skip
        flight = [s.tire_stiffness * h.tire_deflection < -weight for h in hist]
        starts = sum(int(np.sum(f[1:] & ~f[:-1]) + f[0]) for f in flight)
        off = np.concatenate(flight)
        z2 = np.concatenate([h.suspension_deflection for h in hist])[off]
        v = np.concatenate([h.suspension_velocity for h in hist])[off]
        ridge = np.mean(np.abs(v / terminal_velocity(s, z2) - 1.0) < 0.1)
        out.append((dt, off.mean(), off.sum() * dt / starts, ridge))
    (dt0, off0, len0, r0), (_, off1, len1, r1) = out
    print(f"The flights have no length of their own: on lift-off design {label} the Monte "
          f"Carlo ({runs} runs × {duration:g} s) is off the road {off0:.3f} of the time at its "
          f"stored step ({1e3 * dt0:.3g} ms) and {off1:.3f} at a quarter of it, with "
          f"{100 * r0:.0f} and {100 * r1:.0f} % of the flight within 10 % of v_t, but its mean "
          f"flight is {1e3 * len0:.1f} ms and then {1e3 * len1:.1f} ms: the road's velocity is "
          "white noise, and the finer step resolves ever shorter flights.\n")  # fmt: skip


AGE_DESIGNS = (5, 13)  # the lift-off development designs of the partly relaxed trial
MEMORIES = (0.1, 0.2, 0.3)


def _flight_ages(s, road, dt, runs=2, duration=20.0):
    """Monte Carlo: every flight sample's age (time since its flight began, counted from the
    first sample off the road: at least dt) and the orifice's time constant there."""
    from suspension_tf.simulation import time_history

    m1, m2 = s.unsprung_mass, s.sprung_mass
    weight = (m1 + m2) * s.gravity
    ages, taus = [], []
    for r in range(runs):
        h = time_history(s, road, duration=duration, dt=dt, run=r, seed=0)
        flight = s.tire_stiffness * h.tire_deflection < -weight
        pos = np.arange(len(flight))
        start = flight & ~np.concatenate([[False], flight[:-1]])
        began = np.maximum.accumulate(np.where(start, pos, 0))
        ages.append(((pos - began + 1) * dt)[flight])
        z2 = h.suspension_deflection[flight]
        taus.append(_time_constant(s, z2))
    return np.concatenate(ages), np.concatenate(taus)


def _time_constant(s, z2):
    """m1 m2 / (m1 + m2) / (∂F/∂ż2) at the terminal velocity, s."""
    m1, m2 = s.unsprung_mass, s.sprung_mass
    vt = s.terminal_velocity(z2)
    h = 1e-4 * np.abs(vt)
    slope = (s.strut.force(z2, vt + h, m2 * s.gravity)
             - s.strut.force(z2, vt - h, m2 * s.gravity)) / (2 * h)  # fmt: skip
    return m1 * m2 / (m1 + m2) / slope


def excursion_model(s, road, res):
    """The flight's ages from the series alone, no Monte Carlo: (mean age s, E[e^(−age/τ)],
    τ s). Below the lift-off level the tire deflection zt is taken as a Brownian motion of the
    road's velocity intensity q with a constant drift μ back to the road, so its density in
    flight is p0 e^(2 μ ζ / q) (ζ the depth below the level) and the time off the road
    P_F = p0 q / (2 μ): μ from the series' own p0 and P_F. A flight is then an excursion of
    that motion, of length ℓ with measure ∝ ℓ^(−3/2) e^(−λ ℓ), λ = μ² / (2 q); a point in
    flight has age t with density ∝ n(L > t), of mean 1 / (4 λ), and
    E[e^(−age/τ)] = 2 (√(1 + r) − 1) / r with r = 1 / (λ τ)."""
    mu, q, tau = _excursion(s, road, res)
    lam = mu**2 / (2 * q)
    r = 1.0 / (lam * tau)
    return 1.0 / (4 * lam), 2 * (math.sqrt(1 + r) - 1) / r, tau


def _excursion(s, road, res):
    """(μ m/s, q m²/s, τ s) of :func:`excursion_model`: the drift back to the road, the
    road's velocity intensity and the orifice's time constant at the series' mean deflection."""
    weight = (s.unsprung_mass + s.sprung_mass) * s.gravity
    level = -weight / s.tire_stiffness
    ell = np.array([0.0, 0.0, 1.0, 0.0, 0.0])
    band = 0.02 * math.sqrt(res.moments.covariance[2, 2])
    inside = res.moments.expect_linear(
        ell, lambda z: (np.abs(z - level) < band).astype(float), [level - band, level + band]
    )
    p0, off = inside / (2 * band), res.lift_off_fraction
    q = road.velocity_intensity
    tau = float(np.ravel(_time_constant(s, np.array([res.mean_deflection])))[0])
    return p0 * q / (2 * off), q, tau


def flight_ages():
    """How long points in flight have been there: Monte Carlo against the excursion model,
    and the series with its flight partly relaxed."""
    print("## How long the flight has lasted: Monte Carlo against an excursion model\n")
    print("Between the two limits lies the strut's relaxation, which depends on how long a "
          "point in flight has been off the road (its age) against the orifice's time constant "
          "τ. Here, on every lift-off development design the series solves with the tire "
          "deflection on its grid, the Monte Carlo's ages (2 runs × 20 s at the stored step, "
          "each flight sample's time since its flight began, time-weighted) against the model "
          "of `excursion_model` (the script's docstring), which takes only the series' "
          "density at the lift-off level and its time off the road: the mean age, and the "
          "relaxation's mean memory E[e^(−age/τ)] (Monte Carlo at each sample's τ, the model "
          "at the series' mean deflection).\n")  # fmt: skip
    print("| design | mean age, ms: MC | model | τ, ms | E[e^(−age/τ)]: MC | model |")
    print("|---|---|---|---|---|---|")
    rows = []
    for i, (label, s, road, mc) in enumerate(liftoff_grid()):
        try:
            res = qcc.derived_closure(s, road)
        except st.SuspensionTFError:
            continue
        try:
            mean_age, memory, tau_model = excursion_model(s, road, res)
        except st.ParameterError:  # zt is not on the series' grid (two grid states)
            continue
        age, tau = _flight_ages(s, road, mc["dt"])
        if age.size == 0:
            continue
        mc_memory = float(np.mean(np.exp(-age / tau)))
        rows.append((i, age.mean(), mean_age, mc_memory, memory))
        print(f"| {label} | {1e3 * age.mean():.1f} | {1e3 * mean_age:.1f} | "
              f"{1e3 * tau_model:.2f} | {mc_memory:.3f} | {memory:.3f} |")  # fmt: skip
    near = [r for r in rows if abs(r[2] / r[1] - 1) < 0.25]
    ratio = [r[4] / r[3] for r in rows]
    print(f"\nThe model's mean age is within 25 % of Monte Carlo's on {len(near)} of "
          f"{len(rows)} designs (designs {', '.join(str(r[0]) for r in near)}); its memory is "
          f"{min(ratio):.2f}–{max(ratio):.2f} times Monte Carlo's (median "
          f"{np.median(ratio):.2f}). The Monte Carlo counts an age from its first sample off "
          "the road and misses contacts shorter than its step, both of which age it.\n")  # fmt: skip
    print("One number for that memory, the flight part moved only part of the way to the "
          "ridge (ż2 → v* + A (ż2 − v*), `PartlyRelaxed`; A = 0 is the projection above, "
          "A = 1 the series): errors against Monte Carlo in %.\n")  # fmt: skip
    print("| design | A | acc | z2 | ż2 | tire | load | mean | moves |")
    print("|---|---|---|---|---|---|---|---|---|")
    designs = list(liftoff_grid())
    for i in AGE_DESIGNS:
        label, s, road, mc = designs[i]
        for memory in MEMORIES:
            try:
                (rms, mean, _), moves = projected_closure(s, road, memory=memory)
            except st.SuspensionTFError as err:
                print(f"| {label} | {memory:g} | {type(err).__name__}: {str(err)[:60]} |"
                      + " |" * 6)  # fmt: skip
                continue
            e, em, _ = _errors(rms, mean, mc)
            print(f"| {label} | {memory:g} | " + " | ".join(f"{100 * x:+.2f}" for x in e)
                  + f" | {100 * em:+.1f} | {moves} |")  # fmt: skip
    print()


def depth_relaxed():
    """The flight relaxed by its depth (:class:`DepthRelaxed`), on every lift-off development
    design whose series has the tire deflection on its grid; three ages on AGE_DESIGNS."""
    print("## The flight relaxed by its depth\n")
    print("The excursion model gives more than a mean memory: a point at depth d below the "
          "lift-off level has been off the road for the first-passage time from d of its "
          "Brownian motion with drift μ, an inverse Gaussian (mean d/μ, shape d²/q), so its "
          "velocity keeps e^(−κ d) of its departure from the ridge on average, "
          "κ = (μ/q)(√(1 + 2q/(μ²τ)) − 1) (`DepthRelaxed`: shallow points hardly relaxed, deep "
          "ones on the ridge; μ, q and τ from the product's series, nothing from Monte Carlo). "
          "Errors against Monte Carlo in %, beside the product's series (grid-led where order 8 "
          "has not settled; the relaxed flight is added to the series of order 8).\n")  # fmt: skip
    print("| design | off road, MC | 1/κ, mm | series: worst RMS | mean | relaxed: "
          + " | ".join(SHORT) + " | mean (SE) | moves | s |")  # fmt: skip
    print("|---" * (len(SHORT) + 8) + "|")
    rows = []
    for label, s, road, mc in liftoff_grid():
        try:
            base = qcc.derived_closure(s, road)
            mu, q, tau = _excursion(s, road, base)
        except st.SuspensionTFError:  # no series, or zt not on its grid (two grid states)
            continue
        kappa = (mu / q) * (math.sqrt(1.0 + 2.0 * q / (mu**2 * tau)) - 1.0)
        eb, mb, okb = _errors(base.rms, base.mean_deflection, mc)
        worst = max(eb, key=abs)
        t0 = time.perf_counter()
        try:
            (rms, mean, _), moves = projected_closure(s, road, ages=1)
        except st.SuspensionTFError as err:
            print(f"| {label} | {mc['lift_off_fraction']:.3f} | {1e3 / kappa:.1f} | "
                  f"{100 * worst:+.2f} | {100 * mb:+.1f} | {type(err).__name__}: "
                  f"{str(err)[:40]} |" + " |" * (len(SHORT) + 2))  # fmt: skip
            rows.append((eb, mb, okb, None))
            continue
        e, em, ok = _errors(rms, mean, mc)
        se = (mean - mc["mean_deflection"]) / mc["mean_deflection_stderr"]
        rows.append((eb, mb, okb, (e, em, ok)))
        print(f"| {label} | {mc['lift_off_fraction']:.3f} | {1e3 / kappa:.1f} | "
              f"{100 * worst:+.2f} | {100 * mb:+.1f} | "
              + " | ".join(f"{100 * x:+.2f}" for x in e)
              + f" | {100 * em:+.1f} ({se:+.1f}) | {moves} | {time.perf_counter() - t0:.0f} |")  # fmt: skip
    both = [r for r in rows if r[3] is not None]

    def within(e):
        return max(map(abs, e)) < 0.02

    print(f"\nOf the {len(rows)} designs, the relaxed flight solves {len(both)}. Every RMS "
          f"within 2 %: the series on {sum(within(r[0]) for r in both)} of them, the relaxed "
          f"flight on {sum(within(r[3][0]) for r in both)}. Meeting the bar: the series "
          f"{sum(r[2] for r in both)}, the relaxed flight {sum(r[3][2] for r in both)}. Where "
          "the series' mean is more than 20 % too large, the relaxed flight's mean: "
          + ", ".join(f"{100 * r[3][1]:+.0f}" for r in both if r[1] > 0.2)
          + " %.\n")  # fmt: skip
    print("Each point given three ages instead (the inverse Gaussian's quantiles at 1/6, 1/2 "
          "and 5/6, each relaxed as e^(−age/τ)), errors in %:\n")  # fmt: skip
    print("| design | " + " | ".join(SHORT) + " | mean | moves |")
    print("|---" * (len(SHORT) + 3) + "|")
    designs = list(liftoff_grid())
    for i in AGE_DESIGNS:
        label, s, road, mc = designs[i]
        try:
            (rms, mean, _), moves = projected_closure(s, road, ages=3)
        except st.SuspensionTFError as err:
            print(f"| {label} | {type(err).__name__}: {str(err)[:60]} |" + " |" * len(SHORT))
            continue
        e, em, _ = _errors(rms, mean, mc)
        print(f"| {label} | " + " | ".join(f"{100 * x:+.2f}" for x in e)
              + f" | {100 * em:+.1f} | {moves} |")  # fmt: skip
    print()


if __name__ == "__main__":
    main()
