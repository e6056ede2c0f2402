"""Statistical linearization of every strut of a vehicle at once, the wheelbase delay exact.

The equivalent linear vehicle (one track): generalised coordinates q = (z, θ, z_u1 … z_uN),
mass matrix diag(M, Iy, m_u1 …), strut i with deflection z2_i = j_i·q, j_i = (−1, −x_i, e_i),
force k_i z2_i + λ_i ż2_i, tire kt_i (w_i − z_ui). Axle i reads the road at its place:
w_i(t) = ξ(t − τ_i), τ_i = (x_1 − x_i)/v, with ξ the filtered ISO 8608 road (Eq. 34).

The delay, exactly (no Padé, no quadrature): by superposition x = Σ x_i, x_i the response to the
road at axle i alone; x_i(t) = x_i'(t − τ_i) with x_i' the response to the undelayed road. With
z̄ = (ξ, x_1', …, x_N') stationary (Ā z̄ + B̄ n), P̄ from its Lyapunov equation and
E[z̄(t + τ) z̄(t)ᵀ] = e^{Āτ} P̄ (τ ≥ 0), every delayed cross term is a block of one matrix
exponential times P̄: E[u_p(t) u_q(t)ᵀ] = R_pq(τ_q − τ_p) for any two of the w_i and x_i.

The fixed point: the struts' equivalents (λ_i, k_i) from their deflection and velocity
variances by the quarter car's force elements (each strut charged for its static load W_i),
solved by Newton's method on (log λ_i, log k_i).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..errors import ConvergenceError, ParameterError, UnstableSystemError
from ..linear.weighting import weighting_matrices
from ..model.vehicle import Vehicle
from ..road.iso8608 import ISO8608Road
from .elements import force_elements

__all__ = ["VehicleLinearizationResult", "linearize_vehicle"]


@dataclass(frozen=True)
class VehicleLinearizationResult:
    """The equivalent linear vehicle and its responses (SI units).

    Attributes
    ----------
    equivalent_damping, equivalent_stiffness, mean_deflection : dict
        Per wheel name: λ (N·s/m), k (N/m), the mean strut deflection (m).
    rms : dict
        ``heave_acceleration`` (m/s²), ``pitch_acceleration`` (rad/s²), per body point
        ``<point>.acceleration`` and ``<point>.weighted_acceleration`` (m/s², ISO 2631-1 Wk),
        and per wheel
        ``<wheel>.suspension_deflection`` (m), ``.suspension_velocity`` (m/s),
        ``.tire_deflection`` (m), ``.relative_dynamic_load`` (1: the dynamic tire force over
        the wheel's static load W_i + m_u g).
    lift_off_probability : dict
        Per wheel, P(relative dynamic load < −1) for a Gaussian load.
    iterations : int
    """

    vehicle: Vehicle
    road: ISO8608Road
    equivalent_damping: dict
    equivalent_stiffness: dict
    mean_deflection: dict
    rms: dict
    lift_off_probability: dict
    iterations: int


def _matrices(vehicle, lam, k):
    """(A, input columns B_i, strut rows J, mass matrix) of the equivalent linear vehicle."""
    axles = vehicle.axles
    n_q = 2 + len(axles)
    mass = np.diag([vehicle.body_mass, vehicle.pitch_inertia, *[a.unsprung_mass for a in axles]])
    jac = np.zeros((len(axles), n_q))
    stiff, damp = np.zeros((n_q, n_q)), np.zeros((n_q, n_q))
    inputs = np.zeros((n_q, len(axles)))
    for i, axle in enumerate(axles):
        jac[i, 0], jac[i, 1], jac[i, 2 + i] = -1.0, -axle.position, 1.0
        stiff += k[i] * np.outer(jac[i], jac[i])
        damp += lam[i] * np.outer(jac[i], jac[i])
        stiff[2 + i, 2 + i] += axle.tire_stiffness
        inputs[2 + i, i] = axle.tire_stiffness
    inv = np.linalg.inv(mass)
    a = np.block([[np.zeros((n_q, n_q)), np.eye(n_q)], [-inv @ stiff, -inv @ damp]])
    b = np.vstack([np.zeros((n_q, len(axles))), inv @ inputs])
    return a, b, jac, inv


def _with_weighting(a, b, rows):
    """The car's state extended by an ISO 2631-1 Wk filter for each acceleration row (the
    filter is linear and time-invariant, so each partial response gets its own copy)."""
    if not rows:
        return a, b
    aw, bw, _, _ = weighting_matrices("k")
    n, nw = a.shape[0], aw.shape[0]
    big_a = np.zeros((n + nw * len(rows), n + nw * len(rows)))
    big_a[:n, :n] = a
    for r, row in enumerate(rows):
        s = slice(n + r * nw, n + (r + 1) * nw)
        big_a[s, :n] = bw @ row[None, :]
        big_a[s, s] = aw
    return big_a, np.vstack([b, np.zeros((nw * len(rows), b.shape[1]))])


def _covariance(vehicle, road, lam, k, weighted_rows=()):
    """Covariance of u = (w_1 … w_N, x) with the delays exact, and the system's matrices.

    ``weighted_rows`` (acceleration rows over the car's state) add a Wk filter each to x.
    """
    a0, b0, jac, inv = _matrices(vehicle, lam, k)
    a, b = _with_weighting(a0, b0, list(weighted_rows))
    n, n_ax = a.shape[0], len(vehicle.axles)
    pole = road.cutoff_angular_frequency
    big = np.zeros((1 + n_ax * n, 1 + n_ax * n))
    big[0, 0] = -pole
    for i in range(n_ax):
        s = slice(1 + i * n, 1 + (i + 1) * n)
        big[s, s] = a
        big[s, 0] = b[:, i]
    noise = np.zeros((1 + n_ax * n, 1))
    noise[0, 0] = math.sqrt(road.velocity_intensity)
    if np.max(np.linalg.eigvals(big).real) >= 0.0:
        raise UnstableSystemError("the equivalent linear vehicle is not asymptotically stable")
    p = scipy.linalg.solve_continuous_lyapunov(big, -noise @ noise.T)
    x0 = vehicle.axles[0].position
    delays = [(x0 - ax.position) / road.speed for ax in vehicle.axles]
    blocks = [slice(0, 1)] * n_ax + [slice(1 + i * n, 1 + (i + 1) * n) for i in range(n_ax)]
    lags = delays + delays
    cache = {}

    def lagged(tau):  # E[z(t + tau) z(t)^T] for tau >= 0
        if tau not in cache:
            cache[tau] = scipy.linalg.expm(big * tau) @ p if tau > 0.0 else p
        return cache[tau]

    sizes = [1] * n_ax + [n] * n_ax
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    cov = np.zeros((offsets[-1], offsets[-1]))
    for pi, (bp, tp) in enumerate(zip(blocks, lags)):
        for qi, (bq, tq) in enumerate(zip(blocks, lags)):
            d = tq - tp
            block = lagged(d)[bp, bq] if d >= 0.0 else lagged(-d)[bq, bp].T
            cov[offsets[pi] : offsets[pi + 1], offsets[qi] : offsets[qi + 1]] = block
    # u = (w, x_1 … x_N) → (w, x = Σ x_i)
    to_x = np.zeros((n_ax + n, offsets[-1]))
    to_x[:n_ax, :n_ax] = np.eye(n_ax)
    for i in range(n_ax):
        to_x[n_ax:, offsets[n_ax + i] : offsets[n_ax + i + 1]] = np.eye(n)
    return to_x @ cov @ to_x.T, a0, jac, inv


def _responses(vehicle, road, lam, k, points=False):
    """Variances of every output of the equivalent vehicle (dict) and each strut's (σz², σv²).

    With ``points``, also each body point's vertical acceleration and its Wk-weighted RMS.
    """
    n_ax = len(vehicle.axles)
    n_q = 2 + n_ax
    a0 = _matrices(vehicle, lam, k)[0]
    point_rows = [a0[n_q] + x * a0[n_q + 1] for x in vehicle.points.values()] if points else []
    cov, a, jac, _ = _covariance(vehicle, road, lam, k, point_rows)
    n_w = cov.shape[0] - n_ax - 2 * n_q  # the weighting filters' states, after x
    pad = np.zeros(n_w)
    rows = {}
    for i in range(n_ax):
        defl = np.concatenate([np.zeros(n_ax), jac[i], np.zeros(n_q), pad])
        vel = np.concatenate([np.zeros(n_ax), np.zeros(n_q), jac[i], pad])
        tire = np.zeros(n_ax + 2 * n_q + n_w)
        tire[i], tire[n_ax + 2 + i] = 1.0, -1.0
        rows[i] = (defl, vel, tire)
    acc = np.hstack([np.zeros((n_q, n_ax)), a[n_q:, :], np.zeros((n_q, n_w))])  # q̈ = A[n_q:] x
    var = {"heave_acceleration": acc[0] @ cov @ acc[0], "pitch_acceleration": acc[1] @ cov @ acc[1]}
    if points:
        _, _, cw, dw = weighting_matrices("k")
        nw = cw.shape[1]
        for r, (name, x) in enumerate(vehicle.points.items()):
            row = acc[0] + x * acc[1]
            var[f"{name}.acceleration"] = row @ cov @ row
            wrow = float(dw[0, 0]) * row
            start = n_ax + 2 * n_q + r * nw
            wrow[start : start + nw] += cw[0]
            var[f"{name}.weighted_acceleration"] = wrow @ cov @ wrow
    strut = []
    g = vehicle.gravity
    for i, name in enumerate(vehicle.wheel_names):
        defl, vel, tire = rows[i]
        axle = vehicle.axles[i]
        var[f"{name}.suspension_deflection"] = defl @ cov @ defl
        var[f"{name}.suspension_velocity"] = vel @ cov @ vel
        var[f"{name}.tire_deflection"] = tire @ cov @ tire
        load = axle.tire_stiffness / (vehicle.static_loads[i] + axle.unsprung_mass * g)
        var[f"{name}.relative_dynamic_load"] = load * load * var[f"{name}.tire_deflection"]
        strut.append((var[f"{name}.suspension_deflection"], var[f"{name}.suspension_velocity"]))
    return var, strut


def _equivalents(vehicle, strut_variances, spring, nodes):
    """Each strut's (λ, k, m) at its deflection and velocity std (the quarter car's elements)."""
    out = []
    idx = np.array([0])
    for axle, load, (vz, vv) in zip(vehicle.axles, vehicle.static_loads, strut_variances):
        el = force_elements(axle.strut, load, spring, nodes)
        sv, sz = np.array([math.sqrt(vv)]), np.array([math.sqrt(vz)])
        lam, mean_force = 0.0, 0.0
        for e in el.velocity_elements:
            part, force = e.damping(idx, sv)
            lam += float(np.asarray(part)[0])
            mean_force += 0.0 if force is None else float(np.asarray(force)[0])
        m, k, failures = el.spring.solve_mean(idx, sz, np.array([-mean_force]))
        if failures:
            f = failures[0]
            raise f.error(f.message(0))
        out.append((lam, float(k[0]), float(m[0])))
    return out


def linearize_vehicle(vehicle: Vehicle, road: ISO8608Road | None = None, spring: str = "taylor",
                      *, tol: float = 1e-10, max_iter: int = 50,
                      quadrature_nodes: int = 20) -> VehicleLinearizationResult:  # fmt: skip
    """Equivalent linear vehicle: every strut linearized at once, the wheelbase delay exact.

    Parameters
    ----------
    vehicle : Vehicle
        One track (a half car, a multi-axle truck on its centre line).
    road : ISO8608Road, optional
        Filtered model (its road displacement is stationary); class C at 20 m/s by default.
    spring : {"taylor", "gaussian"}, optional
    tol, max_iter, quadrature_nodes
        As for :func:`~suspension_tf.linearize`.

    Returns
    -------
    VehicleLinearizationResult

    Examples
    --------
    >>> from suspension_tf.model.strut import Strut
    >>> from suspension_tf.model.vehicle import Axle
    >>> truck = Vehicle(6500.0, 2.0e4, [Axle(1.8, 650.0, 7.8e5, Strut.paper()),
    ...                                  Axle(-2.2, 650.0, 7.8e5, Strut.paper())])
    >>> res = linearize_vehicle(truck)
    >>> sorted(res.equivalent_stiffness)
    ['front', 'rear']
    """
    road = ISO8608Road("C", speed=20.0) if road is None else road
    if not isinstance(vehicle, Vehicle):
        raise ParameterError(f"vehicle must be a Vehicle, got {type(vehicle).__name__}")
    if not isinstance(road, ISO8608Road) or road.model != "filtered":
        raise ParameterError(
            "the vehicle needs an ISO8608Road with model='filtered' (a stationary road "
            "displacement: its axles read it at different places)"
        )
    names = vehicle.wheel_names
    lam0 = []
    for axle, load in zip(vehicle.axles, vehicle.static_loads):
        k1 = axle.strut.linear_stiffness(load)
        lam0.append((k1, 2.0 * 0.3 * math.sqrt(k1 * load / vehicle.gravity)))
    x = np.log(np.array([[lam, k] for k, lam in lam0]).ravel())

    def residual(xv):
        ex = np.exp(xv).reshape(-1, 2)
        _, strut = _responses(vehicle, road, ex[:, 0], ex[:, 1])
        eq = _equivalents(vehicle, strut, spring, quadrature_nodes)
        new = np.log(np.array([[lam, k] for lam, k, _ in eq]).ravel())
        return new - xv, eq

    f, eq = residual(x)
    iterations = 0
    for _ in range(max_iter):
        if np.max(np.abs(f)) < tol:
            break
        iterations += 1
        jac = np.empty((x.size, x.size))
        for j in range(x.size):
            step = np.zeros(x.size)
            step[j] = 1e-7
            jac[:, j] = (residual(x + step)[0] - f) / 1e-7
        x = x - np.linalg.solve(jac, f)
        f, eq = residual(x)
    if np.max(np.abs(f)) >= tol:
        raise ConvergenceError(
            f"the vehicle's statistical linearization did not converge in {max_iter} Newton "
            f"steps (relative residual {float(np.max(np.abs(f))):.3g})"
        )
    ex = np.exp(x).reshape(-1, 2)
    var, _ = _responses(vehicle, road, ex[:, 0], ex[:, 1], points=True)
    from scipy.special import ndtr

    rms = {key: math.sqrt(v) for key, v in var.items()}
    return VehicleLinearizationResult(
        vehicle=vehicle,
        road=road,
        equivalent_damping={n: float(ex[i, 0]) for i, n in enumerate(names)},
        equivalent_stiffness={n: float(ex[i, 1]) for i, n in enumerate(names)},
        mean_deflection={n: eq[i][2] for i, n in enumerate(names)},
        rms=rms,
        lift_off_probability={
            n: float(ndtr(-1.0 / rms[f"{n}.relative_dynamic_load"])) for n in names
        },
        iterations=iterations,
    )
