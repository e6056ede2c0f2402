"""Statistical linearization of every strut of a vehicle at once, the wheelbase delay exact.

The equivalent linear vehicle: generalised coordinates q = (z, θ[, φ], z_u per wheel), mass
matrix diag(M, Iy[, Ix], m_u …), strut i with deflection z2_i = J_i·q,
J_i = (−1, −x_i[, −y_i], e_i), force k_i z2_i + λ_i ż2_i, tire kt_i (w_i − z_ui). Wheel i reads
its track at its place: w_i(t) = ξ(t − τ_i), τ_i = (x_1 − x_i)/v (the covariances, the delay
exact, are in :mod:`.vehicle_covariance`).

The fixed point: the struts' equivalents (λ_i, k_i) from their deflection and velocity
variances by the quarter car's force elements (each strut charged for its static load W_i),
the mean strut forces and the mean pose from the body's equilibria with the tires' compliance,
solved by Newton's method on (log λ, log k) per axle (mirror wheels are alike).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr

from .._threads import one_blas_thread
from ..errors import ConvergenceError, ParameterError, SuspensionTFWarning
from ..linear.metrics import output_unit, quantity_lines
from ..linear.weighting import weighting_matrices
from ..model.vehicle import Vehicle
from ..road.iso8608 import ISO8608Road
from .elements import force_elements
from .quarter_car_closure import STATES
from .tire import unilateral_tire
from .vehicle_closure import (
    check_closure,
    corner_closures,
    corner_means,
    corner_tires,
    residual_variances,
)
from .vehicle_covariance import (
    coherence_correction,
    frequency_grid,
    pade_covariance,
    state_covariance,
)
from .vehicle_system import _delays, _matrices, _outputs, _tracks, _with_weighting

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
    mean_pose : dict
        The body's mean ``heave`` (m), ``pitch`` and (two tracks) ``roll`` (rad) on the road,
        relative to its static pose.
    method : str
        ``"exact"`` or ``"pade"``: how the wheelbase delay was taken.
    pade_error : float or None
        With ``"pade"``: the largest relative error of the RMS outputs against the exact delay
        at the same equivalent vehicle.
    equivalent_tire_stiffness, tire_mean_deflection : dict
        Per wheel: the tire's (equivalent) stiffness, N/m (kt Φ(α) for a unilateral tire,
        else kt) and its mean deflection, m. With a unilateral tire the wheel's
        ``tire_deflection`` is the geometric w − z_u about its mean, its
        ``relative_dynamic_load`` the force the tire transmits and ``lift_off_probability``
        the Gaussian time off the road.
    closure : str
        ``"gaussian"`` (every strut's Gaussian equivalents at once) or ``"non-gaussian"``
        (the corner closure, :mod:`.vehicle_closure`: ``equivalent_stiffness`` and
        ``equivalent_damping`` are then each strut force's regression on its deflection and
        velocity, and ``iterations`` 0: there is no vehicle fixed point).
    regression : dict or None
        ``closure="non-gaussian"``: per wheel, its strut force's regression on its corner's
        states (keys ``suspension_deflection`` N/m, ``suspension_velocity`` N·s/m,
        ``tire_deflection`` N/m, ``sprung_velocity`` N·s/m, ``road_displacement`` N/m);
        None otherwise.
    residual_force_std : dict or None
        ``closure="non-gaussian"``: per wheel, the RMS of its strut force beyond that
        regression, N (added to the body's accelerations).
    mean_strut_force : dict or None
        Per wheel, F̄, N: the mean dynamic strut force the body's equilibria share out (zero on
        two axles of one track; three axles, four wheels: statically indeterminate), with the
        mean pose.
    tire_regression : dict or None
        ``closure="non-gaussian"``: per wheel, its tire's clip force (what keeps a unilateral
        tire from pulling) regressed on the same states, SI (zeros for a bilateral tire);
        ``equivalent_tire_stiffness`` is then kt plus its term in the tire deflection.
    """

    vehicle: Vehicle
    road: ISO8608Road
    equivalent_damping: dict
    equivalent_stiffness: dict
    mean_deflection: dict
    rms: dict
    lift_off_probability: dict
    iterations: int
    mean_pose: dict
    method: str = "exact"
    pade_error: float | None = None
    equivalent_tire_stiffness: dict | None = None
    tire_mean_deflection: dict | None = None
    closure: str = "gaussian"
    regression: dict | None = None
    residual_force_std: dict | None = None
    tire_regression: dict | None = None
    mean_strut_force: dict | None = None

    def _repr_pretty_(self, p, cycle):
        """What Jupyter shows: a row per wheel (the equivalent strut and its RMS responses)
        and the body's RMS, SI units (``repr`` keeps every field)."""
        names = self.vehicle.wheel_names
        width = max(len("wheel"), *(len(n) for n in names))
        head = ("k N/m", "lambda N*s/m", "mean z2 m", "RMS z2 m", "RMS z2_dot m/s",
                "RMS tire m", "RMS load")  # fmt: skip
        per = ("suspension_deflection", "suspension_velocity", "tire_deflection",
               "relative_dynamic_load")  # fmt: skip
        how = (f"{self.iterations} iterations" if self.closure == "gaussian"
               else "the corner closure")  # fmt: skip
        lines = [f"VehicleLinearizationResult ({len(names)} wheels, {how}, wheelbase delay "
                 f"{self.method})",
                 f"{'wheel':<{width}}" + "".join(f"{h:>15}" for h in head)]  # fmt: skip
        for n in names:
            values = (self.equivalent_stiffness[n], self.equivalent_damping[n],
                      self.mean_deflection[n], *(self.rms[f"{n}.{r}"] for r in per))  # fmt: skip
            lines.append(f"{n:<{width}}" + "".join(f"{v:15.4g}" for v in values))
        body = {k: v for k, v in self.rms.items() if k.split(".")[0] not in names}
        units = {k: output_unit(k) for k in body}
        lines += ["body", *quantity_lines(body, units).splitlines()]
        p.text("\n".join(lines))

    def _vectors(self):
        """(λ, k, tire stiffness, strut regressions, tire clip regressions) per wheel: the
        corner closure's tires are kt with their clip's regression, not kt_eq."""
        names = self.vehicle.wheel_names

        def rows(d):
            return None if d is None else np.array([list(d[n].values()) for n in names])

        tire = None if self.regression is not None else self.equivalent_tire_stiffness
        return (np.array([self.equivalent_damping[n] for n in names]),
                np.array([self.equivalent_stiffness[n] for n in names]),
                None if tire is None else np.array([tire[n] for n in names]),
                rows(self.regression), rows(self.tire_regression))  # fmt: skip

    @property
    def system(self):
        """The equivalent linear vehicle as a ``control.StateSpace``: inputs ``road_<wheel>``
        (the road under each wheel, m; the delays and the coherence relate them), the
        unweighted outputs of ``rms`` by name, dots as underscores
        (``front_suspension_deflection``); with the corner closure, its regressions (the
        residual forces are not in it)."""
        from .vehicle_spectra import equivalent_system

        return equivalent_system(self.vehicle, *self._vectors())

    def psd(self, output, frequency):
        """One-sided PSD per Hz of an output of ``rms`` at ``frequency`` (Hz), in its unit²/Hz,
        with the wheelbase delay and the left/right coherence exact.

        Examples
        --------
        >>> from suspension_tf import Axle, Strut, Vehicle, linearize
        >>> truck = Vehicle(6500.0, 2.0e4, [Axle(1.8, 650.0, 7.8e5, Strut.paper()),
        ...                                  Axle(-2.2, 650.0, 7.8e5, Strut.paper())])
        >>> res = linearize(truck)
        >>> res.psd("heave_acceleration", [1.0, 2.0]).shape
        (2,)
        """
        from .vehicle_spectra import output_psd

        lam, k, tire, reg, clip = self._vectors()
        return output_psd(self.vehicle, self.road, lam, k, tire, output, frequency, reg, clip)


def _responses(vehicle, road, lam, k, points=False, grid=None, pade_order=None, tire=None,
               regression=None, clip=None):  # fmt: skip
    """Variances of the outputs (dict) and each strut's (σz², σv²), per wheel.

    Without ``points`` only the struts' (what the fixed point needs); with it, every output.
    ``tire``: the wheels' (equivalent) tire stiffnesses, N/m; ``regression``: the corner
    closure's strut force regressions and ``clip`` its tires' (:func:`.vehicle_system._matrices`).
    """
    a, b, jac, _ = _matrices(vehicle, lam, k, tire, regression, clip)
    outs = _outputs(vehicle, a, jac, points, b)
    weighted = [row for _, row, wt in outs if wt]
    big_a, big_b = _with_weighting(a, b, weighted)
    delays = _delays(vehicle, road)
    sources, tracks = _tracks(vehicle, road)
    if pade_order is None:
        cov = state_covariance(big_a, big_b, delays, road, sources)
    else:
        cov = pade_covariance(big_a, big_b, delays, road, sources, pade_order)
    extra = big_a.shape[0] - a.shape[0]
    _, _, cw, dw = weighting_matrices("k")
    nw = cw.shape[1]
    var, r = {}, 0
    for name, row, wt in outs:
        full = np.r_[row, np.zeros(extra)]
        if wt:
            full[: row.size] *= float(dw[0, 0])
            start = row.size + r * nw
            full[start : start + nw] += cw[0]
            r += 1
        value = float(full @ cov @ full)
        # a variance that cancels to zero (roll on identical tracks) can round below it
        var[name] = (
            max(value, 0.0) if value > -1e-12 * float(abs(full) @ abs(cov) @ abs(full)) else value
        )
    if tracks is not None:
        rows = np.array([row for _, row, _ in outs])
        mask = np.array([wt for _, _, wt in outs])
        grid = frequency_grid(a, delays, road) if grid is None else grid
        extra_var = coherence_correction(a, b, delays, road, rows, mask, tracks, grid)
        for (name, _, _), dv in zip(outs, extra_var):
            var[name] += float(dv)
    g = vehicle.gravity
    strut = []
    for wheel in vehicle.wheels:
        n = wheel.name
        if points:
            load = wheel.tire_stiffness / (wheel.static_load + wheel.unsprung_mass * g)
            var[f"{n}.relative_dynamic_load"] = load * load * var[f"{n}.tire_deflection"]
        strut.append((var[f"{n}.suspension_deflection"], var[f"{n}.suspension_velocity"]))
    return var, strut


def _damping(wheel, spring, nodes, sv):
    """(λ, mean damper force, the element set) of a wheel's strut at velocity std ``sv``."""
    el = force_elements(wheel.strut, wheel.static_load, spring, nodes)
    lam, mean_force = 0.0, 0.0
    for e in el.velocity_elements:
        part, force = e.damping(_IDX, np.array([sv]))
        lam += float(np.asarray(part)[0])
        mean_force += 0.0 if force is None else float(np.asarray(force)[0])
    return lam, mean_force, el


_IDX = np.array([0])


def _equivalents(vehicle, strut_variances, spring, nodes, tire_std=None, shift=None):
    """Each strut's (λ, k, m) at its deflection and velocity std, the mean pose and the mean
    dynamic strut (and tire) forces F̄.

    The mean strut forces F̄ need not vanish (three axles, four wheels: statically
    indeterminate); with the tires' compliance they and the mean pose (z̄, θ̄[, φ̄]) solve
    the body's equilibria Σ P_i F̄_i = 0 and each wheel's compatibility
    m_i(F̄_i) + y_i(F̄_i) + P_i·pose = 0, P_i = (1, x_i[, y_i]), y_i the mean tire deflection
    (F̄_i/kt_i; a unilateral tire's from :mod:`.tire` at its deflection std ``tire_std[i]``),
    by Newton's method (dm_i/dF̄_i = 1/k_i, dy_i/dF̄_i = 1/kt_eq). With two axles on one
    track that gives F̄ = 0 at once. ``shift``: per wheel, m added to m_i(F̄_i) (the corner
    closure's, :func:`.vehicle_closure.corner_means`).
    """
    wheels = vehicle.wheels
    n_b = 3 if vehicle.two_tracks else 2
    damp = [
        _damping(w, spring, nodes, math.sqrt(vv)) for w, (_, vv) in zip(wheels, strut_variances)
    ]
    sz = [np.array([math.sqrt(vz)]) for vz, _ in strut_variances]
    pose_rows = np.array([(1.0, w.x, w.y)[:n_b] for w in wheels])
    compliance = np.array([1.0 / w.tire_stiffness for w in wheels])
    force = np.zeros(len(wheels))
    scale = max(w.static_load for w in wheels)
    g = vehicle.gravity

    def springs(f):
        m, kk = np.empty(f.size), np.empty(f.size)
        for i, (_, mean_damper, el) in enumerate(damp):
            mi, ki, failures = el.spring.solve_mean(_IDX, sz[i], np.array([f[i] - mean_damper]))
            if failures:
                raise failures[0].error(failures[0].message(0))
            m[i], kk[i] = float(mi[0]), float(ki[0])
        return (m, kk) if shift is None else (m + shift, kk)

    def tires(f):
        mean, slope = f * compliance, compliance.copy()
        for i, sigma in (tire_std or {}).items():
            w = wheels[i]
            t = unilateral_tire(w.tire_stiffness, w.static_load + w.unsprung_mass * g, sigma,
                                f[i])  # fmt: skip
            mean[i], slope[i] = float(t["mean_deflection"]), 1.0 / float(t["equivalent_stiffness"])
        return mean, slope

    n_w = len(wheels)
    kkt = np.zeros((n_w + n_b, n_w + n_b))
    kkt[:n_w, n_w:], kkt[n_w:, :n_w] = pose_rows, pose_rows.T
    pose = np.zeros(n_b)
    for _ in range(60):
        m, kk = springs(force)
        tire_mean, tire_slope = tires(force)
        rhs = -np.r_[m + tire_mean + pose_rows @ pose, pose_rows.T @ force]
        kkt[:n_w, :n_w] = np.diag(1.0 / kk + tire_slope)
        step = np.linalg.solve(kkt, rhs)
        force, pose = force + step[:n_w], pose + step[n_w:]
        if np.max(np.abs(step[:n_w])) <= 1e-13 * scale:
            break
    m, kk = springs(force)
    return [(d[0], float(kk[i]), float(m[i])) for i, d in enumerate(damp)], pose, force


def linearize_vehicle(vehicle: Vehicle, road: ISO8608Road | None = None,
                      spring: str | None = None, *, tol: float = 1e-10, max_iter: int = 50,
                      quadrature_nodes: int = 20, method: str = "exact", pade_order: int = 10,
                      closure: str = "gaussian",
                      closure_order: int | None = None) -> VehicleLinearizationResult:  # fmt: skip
    """Equivalent linear vehicle: every strut linearized at once, the wheelbase delay exact.

    Parameters
    ----------
    vehicle : Vehicle
        One track (a half car, a multi-axle truck on its centre line) or two (a full car).
    road : ISO8608Road, optional
        Filtered model (its road displacement is stationary); class C at 20 m/s by default.
        Its ``coherence`` relates the left and right tracks.
    spring : {"taylor", "gaussian"}, optional
        The gas law: the paper's Taylor spring, or the exact law in the Gaussian sense
        (default "taylor" with the Gaussian closure, "gaussian" with the corner closure).
    tol, max_iter, quadrature_nodes
        As for :func:`~suspension_tf.linearize` (``tol`` and ``max_iter``: the Gaussian
        closure's fixed point).
    method : {"exact", "pade"}, optional
        The wheelbase delay: exact (matrix exponentials), or each delay replaced by its
        [N/N] Padé approximant in one Lyapunov equation (then ``pade_error`` reports the
        responses' largest relative error against exact at the same equivalents). A partial
        coherence's cross-track terms are always integrated with the exact delay.
    pade_order : int, optional
        N, for ``method="pade"`` (1–40).
    closure : {"gaussian", "non-gaussian"}, optional
        ``"gaussian"``: every strut's Gaussian equivalents at once (the paper's method).
        ``"non-gaussian"``: the corner closure (:mod:`.vehicle_closure`): each strut's force
        from the derived closure of its corner (its strut, wheel and tire under its static
        load, on the same track), either tire; docs/vehicle-closure.md measures it.
    closure_order : int, optional
        With ``"non-gaussian"``: the corners' series order (default the derived closure's).

    Returns
    -------
    VehicleLinearizationResult

    Raises
    ------
    ParameterError
        A bad vehicle, road, method, order or closure.
    ConvergenceError
        The Gaussian fixed point did not converge, or a corner's derived closure has no
        solution.

    Examples
    --------
    >>> from suspension_tf.model.strut import Strut
    >>> from suspension_tf.model.vehicle import Axle
    >>> truck = Vehicle(6500.0, 2.0e4, [Axle(1.8, 650.0, 7.8e5, Strut.paper()),
    ...                                  Axle(-2.2, 650.0, 7.8e5, Strut.paper())])
    >>> res = linearize_vehicle(truck)
    >>> sorted(res.equivalent_stiffness)
    ['front', 'rear']
    >>> better = linearize_vehicle(truck, closure="non-gaussian")  # the corner closure
    >>> round(better.rms["front.suspension_deflection"] * 1e3, 2)  # mm
    7.55
    """
    road = ISO8608Road("C", speed=20.0) if road is None else road
    _check_inputs(vehicle, road, method, pade_order)
    spring = _checked_closure(closure, spring, closure_order)
    if closure == "non-gaussian":
        with one_blas_thread():
            return _corner_result(vehicle, road, spring, quadrature_nodes, method, pade_order,
                                  closure_order)  # fmt: skip
    fp = _FixedPoint(vehicle, road, spring, quadrature_nodes,
                     pade_order if method == "pade" else None)  # fmt: skip
    with one_blas_thread():
        x, (eq, pose, force), iterations = fp.solve(tol, max_iter)
    return fp.result(x, eq, pose, force, iterations, method)


def _corner_result(vehicle, road, spring, nodes, method, pade_order, closure_order):
    """The corner closure (:mod:`.vehicle_closure`): the vehicle with each strut's and each
    unilateral tire's regression from its corner, the residual forces in the body's
    accelerations, the corners' means and tire loads moved by the vehicle's Gaussian change."""
    corners = corner_closures(vehicle, road, spring, closure_order)
    for c in {id(c): c for c in corners}.values():  # one warning per axle
        for w in c.warnings:
            warnings.warn(SuspensionTFWarning(str(w)), stacklevel=3)
    reg = np.array([c.regression for c in corners])
    clip = np.array([c.clip_regression for c in corners])
    zeros = np.zeros(len(corners))
    a, _, jac, inv = _matrices(vehicle, zeros, zeros, None, reg, clip)
    coherent = _tracks(vehicle, road)[1] is not None
    grid = frequency_grid(a, _delays(vehicle, road), road) if coherent else None
    order = pade_order if method == "pade" else None

    def variances(order):
        var, strut = _responses(vehicle, road, zeros, zeros, points=True, grid=grid,
                                pade_order=order, regression=reg, clip=clip)  # fmt: skip
        return residual_variances(vehicle, corners, var, inv, jac), strut

    var, strut = variances(order)
    wheels, names = vehicle.wheels, vehicle.wheel_names
    uni = [i for i, w in enumerate(wheels) if w.tire_contact == "unilateral"]
    tire_std = {i: math.sqrt(var[f"{names[i]}.tire_deflection"]) for i in uni} or None
    axle_of = np.array([w.axle for w in wheels])
    eq, pose, force = corner_means(vehicle, corners, _axle_mean(strut, axle_of), spring, nodes,
                                   _equivalents, tire_std)  # fmt: skip
    tires = corner_tires(vehicle, corners, var, force)
    for i, t in tires.items():  # the force the tire transmits
        load = wheels[i].static_load + wheels[i].unsprung_mass * vehicle.gravity
        var[f"{names[i]}.relative_dynamic_load"] = (t["force_std"] / load) ** 2
    rms = {key: math.sqrt(v) for key, v in var.items()}
    pade_error = None
    if order is not None:
        exact, _ = variances(None)
        pade_error = max(abs(rms[key] / math.sqrt(v) - 1.0) for key, v in exact.items()
                         if v > 0 and not key.endswith("relative_dynamic_load"))  # fmt: skip
    lift = {n: float(ndtr(-1.0 / rms[f"{n}.relative_dynamic_load"])) for n in names}
    lift.update({names[i]: t["lift_off"] for i, t in tires.items()})
    tire_mean = [tires[i]["mean_deflection"] if i in tires
                 else float(force[i]) / w.tire_stiffness for i, w in enumerate(wheels)]  # fmt: skip
    return VehicleLinearizationResult(
        vehicle=vehicle, road=road,
        equivalent_damping={n: float(c.regression[1]) for n, c in zip(names, corners)},
        equivalent_stiffness={n: float(c.regression[0]) for n, c in zip(names, corners)},
        mean_deflection={n: eq[i][2] for i, n in enumerate(names)}, rms=rms,
        lift_off_probability=lift, iterations=0,
        mean_pose=dict(zip(("heave", "pitch", "roll"), map(float, pose))),
        mean_strut_force=dict(zip(names, map(float, force))),
        method=method, pade_error=pade_error,
        equivalent_tire_stiffness={n: float(w.tire_stiffness + c.clip_regression[2])
                                   for n, w, c in zip(names, wheels, corners)},
        tire_mean_deflection=dict(zip(names, map(float, tire_mean))),
        closure="non-gaussian",
        regression={n: dict(zip(STATES, map(float, c.regression))) for n, c in zip(names, corners)},
        residual_force_std={n: math.sqrt(c.residual_variance) for n, c in zip(names, corners)},
        tire_regression={n: dict(zip(STATES, map(float, c.clip_regression)))
                         for n, c in zip(names, corners)},
    )  # fmt: skip


def _checked_closure(closure, spring, closure_order):
    """The spring, its default the closure's: the Taylor spring for the Gaussian closure, the
    exact gas law for the corner closure (the derived closure's own)."""
    check_closure(closure)
    if spring is None:
        spring = "taylor" if closure == "gaussian" else "gaussian"
    if spring not in ("taylor", "gaussian"):
        raise ParameterError(f"spring must be 'taylor' or 'gaussian', got {spring!r}")
    if closure_order is not None and closure != "non-gaussian":
        raise ParameterError(
            f"closure_order = {closure_order!r} applies to closure='non-gaussian' (the "
            "corners' series), not to closure='gaussian'"
        )
    return spring


def _check_inputs(vehicle, road, method, pade_order):
    if not isinstance(vehicle, Vehicle):
        raise ParameterError(f"vehicle must be a Vehicle, got {type(vehicle).__name__}")
    if not isinstance(road, ISO8608Road) or road.model != "filtered":
        raise ParameterError(
            "the vehicle needs an ISO8608Road with model='filtered' (a stationary road "
            "displacement: its axles read it at different places)"
        )
    if method not in ("exact", "pade"):
        raise ParameterError(f"method must be 'exact' or 'pade', got {method!r}")
    if isinstance(pade_order, bool) or not isinstance(pade_order, int) or not 1 <= pade_order <= 40:
        raise ParameterError(f"pade_order must be an int in 1–40, got {pade_order!r}")


class _FixedPoint:
    """The vehicle's fixed point: one (log λ, log k) pair per axle (mirror wheels share their
    equivalents: the vehicle and the road's statistics are symmetric left/right), and for
    unilateral tires an outer fixed point on their equivalent stiffness kt Φ(α)."""

    def __init__(self, vehicle, road, spring, nodes, order):
        self.vehicle, self.road, self.spring, self.nodes, self.order = (
            vehicle, road, spring, nodes, order)  # fmt: skip
        wheels = vehicle.wheels
        self.axle_of = np.array([w.axle for w in wheels])
        self.first = [int(np.flatnonzero(self.axle_of == i)[0]) for i in range(len(vehicle.axles))]
        start = []
        for i in self.first:
            w = wheels[i]
            k1 = w.strut.linear_stiffness(w.static_load)
            start.append((2.0 * 0.3 * math.sqrt(k1 * w.static_load / vehicle.gravity), k1))
        self.x0 = np.log(np.array(start).ravel())
        a0 = _matrices(vehicle, *self.equivalents(self.x0).T)[0]
        coherent = _tracks(vehicle, road)[1] is not None
        self.grid = frequency_grid(a0, _delays(vehicle, road), road) if coherent else None
        self.uni = [i for i, w in enumerate(wheels) if w.tire_contact == "unilateral"]
        self.kt = np.array([w.tire_stiffness for w in wheels])
        self.tire, self.tire_std = self.kt.copy(), None

    def equivalents(self, x):
        """(λ, k) per wheel from the unknowns."""
        return np.exp(x).reshape(-1, 2)[self.axle_of]

    def responses(self, x, points=False, order="same"):
        ex = self.equivalents(x)
        order = self.order if order == "same" else order
        return _responses(self.vehicle, self.road, ex[:, 0], ex[:, 1], points=points,
                          grid=self.grid, pade_order=order, tire=self.tire)  # fmt: skip

    def residual(self, x):
        _, strut = self.responses(x)
        eq, pose, force = _equivalents(self.vehicle, _axle_mean(strut, self.axle_of),
                                       self.spring, self.nodes, self.tire_std)  # fmt: skip
        new = np.log(np.array([eq[i][:2] for i in self.first]).ravel())
        return new - x, (eq, pose, force)

    def solve(self, tol, max_iter):
        x, extra, iterations = _solve(self.residual, self.x0, tol, max_iter)
        for _ in range(200 if self.uni else 0):
            var, _ = self.responses(x, points=True)
            tire = _tires(self.vehicle, self.uni, var, extra[2])
            new = self.kt.copy()
            new[self.uni] = [float(tire[i]["equivalent_stiffness"]) for i in self.uni]
            moving = np.max(np.abs(new / self.tire - 1.0)) > 0.1 * tol
            self.tire = new
            self.tire_std = {i: math.sqrt(var[f"{self.vehicle.wheels[i].name}.tire_deflection"])
                             for i in self.uni}  # fmt: skip
            if not moving:
                break
            x, extra, more = _solve(self.residual, x, tol, max_iter)
            iterations += more
        return x, extra, iterations

    def result(self, x, eq, pose, force, iterations, method):
        vehicle, wheels = self.vehicle, self.vehicle.wheels
        var, _ = self.responses(x, points=True)
        tire = _tires(vehicle, self.uni, var, force)
        for i, t in tire.items():  # the force the tire transmits
            w = wheels[i]
            load = w.static_load + w.unsprung_mass * vehicle.gravity
            var[f"{w.name}.relative_dynamic_load"] = (float(t["force_std"]) / load) ** 2
        rms = {key: math.sqrt(v) for key, v in var.items()}
        pade_error = None
        if self.order is not None:
            exact, _ = self.responses(x, points=True, order=None)
            pade_error = max(abs(rms[key] / math.sqrt(v) - 1.0) for key, v in exact.items()
                             if v > 0 and not key.endswith("relative_dynamic_load"))  # fmt: skip
        names = vehicle.wheel_names
        lift = {n: float(ndtr(-1.0 / rms[f"{n}.relative_dynamic_load"])) for n in names}
        lift.update({names[i]: float(t["lift_off"]) for i, t in tire.items()})
        ex = self.equivalents(x)
        tire_mean = [float(tire[i]["mean_deflection"]) if i in tire
                     else float(force[i]) / wheels[i].tire_stiffness
                     for i in range(len(wheels))]  # fmt: skip
        return VehicleLinearizationResult(
            vehicle=vehicle,
            road=self.road,
            equivalent_damping={n: float(ex[i, 0]) for i, n in enumerate(names)},
            equivalent_stiffness={n: float(ex[i, 1]) for i, n in enumerate(names)},
            mean_deflection={n: eq[i][2] for i, n in enumerate(names)},
            rms=rms,
            lift_off_probability=lift,
            iterations=iterations,
            mean_pose=dict(zip(("heave", "pitch", "roll"), map(float, pose))),
            mean_strut_force=dict(zip(names, map(float, force))),
            method=method,
            pade_error=pade_error,
            equivalent_tire_stiffness=dict(zip(names, map(float, self.tire))),
            tire_mean_deflection=dict(zip(names, tire_mean)),
        )


def _tires(vehicle, uni, var, force):
    """The unilateral wheels' tire equivalents (:func:`.tire.unilateral_tire`), by index."""
    out = {}
    for i in uni:
        w = vehicle.wheels[i]
        load = w.static_load + w.unsprung_mass * vehicle.gravity
        sigma = math.sqrt(var[f"{w.name}.tire_deflection"])
        out[i] = unilateral_tire(w.tire_stiffness, load, sigma, force[i])
    return out


def _jacobian(residual, x, f):
    jac = np.empty((x.size, x.size))
    for j in range(x.size):
        step = np.zeros(x.size)
        step[j] = 1e-7
        jac[:, j] = (residual(x + step)[0] - f) / 1e-7
    return jac


def _solve(residual, x, tol, max_iter):
    """Newton's method on ``residual`` with a finite-difference Jacobian, refreshed by Broyden's
    rank-one updates while they keep the residual falling (each update costs one evaluation
    instead of one per unknown), rebuilt when they stop doing so."""
    f, extra = residual(x)
    jac = None
    for iterations in range(max_iter + 1):
        size = np.max(np.abs(f))
        if size < tol:
            return x, extra, iterations
        if iterations == max_iter:
            break
        if jac is None:
            jac = _jacobian(residual, x, f)
        step = -np.linalg.solve(jac, f)
        f_new, extra_new = residual(x + step)
        if not np.max(np.abs(f_new)) < 0.5 * size:  # NaN too
            jac = None  # the update has drifted: rebuild the Jacobian at the next step
        else:
            jac = jac + np.outer(f_new - f - jac @ step, step) / (step @ step)
        x, f, extra = x + step, f_new, extra_new
    raise ConvergenceError(
        f"the vehicle's statistical linearization did not converge in {max_iter} Newton "
        f"steps (relative residual {float(np.max(np.abs(f))):.3g})"
    )


def _axle_mean(strut, axle_of):
    """Each wheel's (σz², σv²) replaced by its axle's mean (mirror wheels: equal up to
    rounding; the mean keeps the left/right symmetry exact)."""
    arr = np.array(strut)
    out = np.empty_like(arr)
    for i in np.unique(axle_of):
        out[axle_of == i] = arr[axle_of == i].mean(axis=0)
    return [tuple(r) for r in out]
