"""Monte Carlo of the nonlinear whole vehicle on its road tracks, the linearization beside it.

Each run draws its own road: one or two tracks in space (:func:`~suspension_tf.road.tracks.
track_profiles`, left and right with the road's coherence), sampled every v dt, long enough for
the transient, the record and the wheelbase. The front axle reads its track at s = v t + x_1,
axle i the same piecewise-linear profile at s = v t + x_i, so the rear reads exactly what the
front read (x_1 − x_i)/v before. Run i's numbers come from child i of
``numpy.random.SeedSequence(seed)`` alone: they do not depend on the chunking or the executor.
"""

from __future__ import annotations

import concurrent.futures
import math
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from .._threads import one_blas_thread
from ..errors import LinearizationError, MissingDependencyError, ParameterError
from ..linear.metrics import estimate_lines, output_unit
from ..linearization.vehicle import linearize_vehicle
from ..linearization.vehicle_closure import check_closure
from ..model.vehicle import Vehicle
from ..road.iso8608 import ISO8608Road
from ..road.tracks import track_ensemble
from . import _kernels, _vehicle_kernel
from ._checks import (
    _MIN_EPS,
    SIM_SPRINGS,
    SimulationError,
    _check_int,
    _check_step_count,
    _validate,
    step_rate,
)

__all__ = ["VehicleMonteCarloResult", "simulate_vehicle", "vehicle_time_step_limit"]

_BLOCK = 1 << 14


@dataclass(frozen=True)
class VehicleMonteCarloResult:
    """Ensemble statistics of the nonlinear vehicle, with the linearization beside them.

    Attributes
    ----------
    rms, rms_stderr, mean, mean_stderr : dict
        Keyed ``heave_acceleration`` (m/s²), ``pitch_acceleration``, ``roll_acceleration``
        (rad/s²; two tracks), ``<point>.acceleration`` and ``<point>.weighted_acceleration``
        (m/s², ISO 2631-1 Wk: the filter in time on the sampled acceleration) and per wheel
        ``<wheel>.suspension_deflection`` (m), ``.suspension_velocity`` (m/s),
        ``.tire_deflection`` (m), ``.relative_dynamic_load`` (1). RMS about the mean; standard
        errors over runs (jackknife for the RMS).
    events, events_stderr : dict
        Per wheel ``<wheel>.lift_off_fraction`` (samples with kt (w − z_u) below −(W + m_u g):
        a unilateral tire off the road, a bilateral one pulling) and, with bump stops,
        ``<wheel>.compression_stop_fraction`` and ``<wheel>.extension_stop_fraction``.
    prediction : dict or None
        The linearization's RMS of the same outputs (``None`` if it has no solution).
    prediction_mean_deflection : dict or None
        Its mean strut deflections, m.
    linearization : VehicleLinearizationResult or None
    prediction_note : str
    runs, duration, dt, transient, seed, spring, elapsed
        Run settings (s for times) and wall time, s.
    """

    rms: dict
    rms_stderr: dict
    mean: dict
    mean_stderr: dict
    events: dict
    events_stderr: dict
    prediction: dict | None
    prediction_mean_deflection: dict | None
    prediction_note: str
    runs: int
    duration: float
    dt: float
    transient: float
    seed: int
    spring: str
    elapsed: float
    linearization: object = field(default=None, repr=False)

    @property
    def steps_per_second(self) -> float:
        """Trajectory-steps per second of wall time (transient included)."""
        return step_rate(self.runs, self.duration, self.transient, self.dt, self.elapsed)

    @property
    def relative_error(self) -> dict:
        """(prediction − Monte Carlo) / Monte Carlo of each RMS."""
        if self.prediction is None:
            return {}
        return {k: self.prediction[k] / v - 1.0 for k, v in self.rms.items() if v > 0.0}

    def _repr_pretty_(self, p, cycle):
        """What Jupyter shows: each RMS with its standard error and the prediction's error,
        SI units (``repr`` keeps every field)."""
        units = {k: output_unit(k) for k in self.rms}
        lines = [f"VehicleMonteCarloResult ({self.runs} runs × {self.duration:g} s, dt "
                 f"{self.dt:g} s, {self.spring} spring; {self.elapsed:.3g} s)",
                 "RMS ± standard error",
                 *estimate_lines(self.rms, self.rms_stderr, units,
                                 self.relative_error).splitlines(),
                 f"prediction: {self.prediction_note}"]  # fmt: skip
        p.text("\n".join(lines))

    def as_dict(self) -> dict:
        """Plain numbers in SI units (the keys of ``suspension-tf simulate --vehicle --json``)."""
        return {
            "rms": dict(self.rms),
            "rms_stderr": dict(self.rms_stderr),
            "mean": dict(self.mean),
            "mean_stderr": dict(self.mean_stderr),
            "events": dict(self.events),
            "events_stderr": dict(self.events_stderr),
            "prediction": self.prediction,
            "prediction_mean_deflection": self.prediction_mean_deflection,
            "prediction_note": self.prediction_note,
            "relative_error": self.relative_error,
            "runs": self.runs,
            "duration": self.duration,
            "dt": self.dt,
            "transient": self.transient,
            "seed": self.seed,
            "spring": self.spring,
            "elapsed": self.elapsed,
        }


def output_names(vehicle: Vehicle) -> list:
    """The outputs the simulator measures, in the kernel's order."""
    names = ["heave_acceleration", "pitch_acceleration", "roll_acceleration"]
    names += [f"{p}.acceleration" for p in vehicle.points]
    names += [f"{p}.weighted_acceleration" for p in vehicle.points]
    outs = ("suspension_deflection", "suspension_velocity", "tire_deflection",
            "relative_dynamic_load")  # fmt: skip
    for w in vehicle.wheels:
        names += [f"{w.name}.{o}" for o in outs]
    return names


def _wheel_rows(vehicle, spring, dt):
    """The kernel's parameter row of every wheel's strut (the quarter car's layout)."""
    rows, tables = [], []
    inv_mass = _body_inverse(vehicle)
    for w in vehicle.wheels:
        s = w.strut
        k1, k2, _ = s.taylor_coefficients(w.static_load)
        mobility = 1.0 / w.unsprung_mass + inv_mass[0] + w.x**2 * inv_mass[1] + w.y**2 * inv_mass[2]
        eps = max(_MIN_EPS, 2.0 * s.friction_force * dt * mobility)
        kind = _kernels.SPRING_GAS if spring == "exact" else _kernels.SPRING_TAYLOR
        sc, se = s.bump_stop_compression, s.bump_stop_extension
        table = s.damper_table
        rows.append([kind, k1, k2, s.gas_limit_deflection, w.static_load, s.polytropic_index,
                     0.0, s.compression_coefficient, eps, s.friction_force,
                     s.rebound_coefficient, math.inf if sc is None else sc,
                     math.inf if se is None else se, s.bump_stop_stiffness,
                     0.0 if table is None else 1.0, 0.0])  # fmt: skip
        tables.append(((0.0, 1.0), (0.0, 0.0)) if table is None else (table.velocity, table.force))
    return np.array(rows), tables


def _body_inverse(vehicle):
    return np.array([1.0 / vehicle.body_mass, 1.0 / vehicle.pitch_inertia,
                     1.0 / vehicle.roll_inertia if vehicle.two_tracks else 0.0])  # fmt: skip


def vehicle_time_step_limit(vehicle: Vehicle, velocity_scale) -> float:
    """Largest time step for ``vehicle``, s: min over wheels of 0.2/ω_i and 1/r_i.

    ω_i = sqrt((kt + k1 + kb)/m_u) is the wheel's hop mode (0.2 rad a step), r_i the damping
    rate ``c (1/m_u + 1/M + x²/Iy + y²/Ix)`` with c the orifice's tangent 2 R v at
    ``velocity_scale`` (m/s, per wheel) plus the damper table's steepest slope.
    """
    inv = _body_inverse(vehicle)
    limit = math.inf
    for w, sv in zip(vehicle.wheels, velocity_scale):
        s = w.strut
        k = s.linear_stiffness(w.static_load) + s.bump_stop_stiffness
        omega = math.sqrt((w.tire_stiffness + k) / w.unsprung_mass)
        slope = 0.0 if s.damper_table is None else float(np.max(s.damper_table.slopes))
        c = 2.0 * max(s.compression_coefficient, s.rebound_coefficient) * sv + slope
        rate = c * (1.0 / w.unsprung_mass + inv[0] + w.x**2 * inv[1] + w.y**2 * inv[2])
        limit = min(limit, 0.2 / omega, 1.0 / rate if rate > 0.0 else math.inf)
    return limit


@dataclass(frozen=True)
class _VehicleSpec:
    vehicle: Vehicle
    road: ISO8608Road
    dt: float
    n_transient: int
    n_record: int
    rows: np.ndarray
    tables: tuple
    spring: str


def _geometry(vehicle, road, dt):
    """(track, base, frac, samples before the front) of every wheel on profiles of spacing v dt."""
    h = road.speed * dt
    x0 = vehicle.axles[0].position
    lag = np.array([(x0 - w.x) / h for w in vehicle.wheels])
    whole = np.floor(lag + 1e-9)  # a lag within 1e-9 of a sample reads that sample exactly
    frac = np.clip(lag - whole, 0.0, None)
    frac[frac < 1e-9] = 0.0
    lead = int(whole.max()) + 2
    base = (lead - whole).astype(np.int64)
    track = np.array([1 if w.side == "right" else 0 for w in vehicle.wheels], dtype=np.int64)
    return track, base, frac, lead


def _run_chunk(spec: _VehicleSpec, seeds):
    """Accumulators and status of the runs with the given SeedSequence children."""
    v = spec.vehicle
    track, base, frac, lead = _geometry(v, spec.road, spec.dt)
    total = spec.n_transient + spec.n_record
    samples = lead + total + 2
    h = spec.road.speed * spec.dt
    tracks = 2 if v.two_tracks else 1
    widths = [a.track_width for a in v.axles]
    width = None if not v.two_tracks else float(np.mean(widths))
    n_runs, n_w = len(seeds), len(v.wheels)
    profile = track_ensemble(spec.road, samples * h, h, list(seeds), tracks, width, samples)
    n = 3 + n_w
    phi, g0, g1, cw = _weighting_steps(spec.dt)
    x = np.zeros((n_runs, 2 * n + len(v.points) * (phi.shape[0] + 1)))
    pose_rows = np.array([(1.0, w.x, w.y) for w in v.wheels])
    w0 = profile[np.arange(n_runs)[:, None], track[None, :], base[None, :]]  # frac ignored: rest
    x[:, 3:n] = w0
    x[:, :3] = np.linalg.lstsq(pose_rows, w0.T, rcond=None)[0].T  # at rest on the road
    n_out = len(output_names(v))
    acc = np.zeros((n_runs, 2 * n_out + 1 + 3 * n_w))
    status = np.zeros((n_runs, 2), dtype=np.int64)
    longest = max(len(t[0]) for t in spec.tables)
    tv = np.zeros((n_w, longest))
    tf = np.zeros((n_w, longest))
    tlen = np.array([len(t[0]) for t in spec.tables], dtype=np.int64)
    for i, (vel, force) in enumerate(spec.tables):
        tv[i, : len(vel)], tf[i, : len(vel)] = vel, force
    g = v.gravity
    wx = np.array([w.x for w in v.wheels])
    wy = np.array([w.y for w in v.wheels])
    inv_mu = np.array([1.0 / w.unsprung_mass for w in v.wheels])
    kt = np.array([w.tire_stiffness for w in v.wheels])
    load_norm = kt / np.array([w.static_load + w.unsprung_mass * g for w in v.wheels])
    points = np.array(list(v.points.values()), dtype=float).reshape(-1, 2)
    load_floor = np.array([-1.0 if w.tire_contact == "unilateral" else -np.inf for w in v.wheels])
    for start in range(0, total, _BLOCK):
        _vehicle_kernel.advance_vehicle(
            x, min(_BLOCK, total - start), start, spec.n_transient, spec.dt, _body_inverse(v),
            wx, wy, inv_mu, kt, load_norm, spec.rows, tv, tf, tlen, profile, track, base, frac,
            points, acc, status, load_floor, phi, g0, g1, cw,
        )  # fmt: skip
    return acc, status


def _weighting_steps(dt):
    """ISO 2631-1 Wk for an input linear between samples dt apart (first-order hold, exact):
    (Φ, Γ0, Γ1, C) from the matrix exponential of [[A, B, 0], [0, 0, 1/dt], [0, 0, 0]] dt."""
    import scipy.linalg

    from ..linear.weighting import weighting_matrices

    a, b, c, _ = weighting_matrices("k")
    n = a.shape[0]
    big = np.zeros((n + 2, n + 2))
    big[:n, :n], big[:n, n], big[n, n + 1] = a, b[:, 0], 1.0 / dt
    e = scipy.linalg.expm(big * dt)
    return e[:n, :n].copy(), e[:n, n].copy(), e[:n, n + 1].copy(), c[0].copy()


def _statistics(acc, n_out):
    n = acc[:, 2 * n_out : 2 * n_out + 1]
    m, ms = acc[:, :n_out] / n, acc[:, n_out : 2 * n_out] / n
    runs = m.shape[0]
    mean = m.mean(axis=0)
    rms = np.sqrt(np.maximum(ms.mean(axis=0) - mean**2, 0.0))
    mean_j = (runs * mean - m) / (runs - 1)  # delete-one jackknife over runs
    rms_j = np.sqrt(np.maximum((runs * ms.mean(axis=0) - ms) / (runs - 1) - mean_j**2, 0.0))
    rms_se = np.sqrt((runs - 1) / runs * ((rms_j - rms_j.mean(axis=0)) ** 2).sum(axis=0))
    return mean, rms, rms_se, m.std(axis=0, ddof=1) / math.sqrt(runs)


def simulate_vehicle(vehicle: Vehicle, road: ISO8608Road | None = None, *, duration: float = 60.0,
                     dt: float = 1e-3, runs: int = 16, seed: int = 0, transient: float = 5.0,
                     spring: str = "exact", prediction: str | None = None,
                     executor: concurrent.futures.Executor | None = None,
                     chunk_size: int | None = None, max_steps: float = 2e11,
                     closure: str = "gaussian") -> VehicleMonteCarloResult:  # fmt: skip
    """Monte Carlo ensemble of the nonlinear vehicle on ``road`` (see the module docstring).

    Parameters
    ----------
    vehicle : Vehicle
    road : ISO8608Road, optional
        Filtered model; class C at 20 m/s by default; its ``coherence`` relates the tracks.
    duration, dt, transient : float, optional
        Recorded length of each run, time step and discarded start, s.
    runs : int, optional
        Independent runs (>= 2, for standard errors).
    seed : int, optional
        Root seed: run i uses child i of ``numpy.random.SeedSequence(seed)``.
    spring : {"exact", "taylor"}, optional
        The gas law, or its two-term Taylor series.
    prediction : {"taylor", "gaussian"}, optional
        Spring of the linearization reported beside the Monte Carlo values (default "taylor"
        with the Gaussian closure, "gaussian", the exact law, with the corner closure).
    executor : concurrent.futures.Executor, optional
        Run chunks of runs on it (a process pool made with the "spawn" context).
    chunk_size : int, optional
        Runs per chunk (default: all at once locally, 8 chunks on an executor).
    max_steps : float, optional
        Largest number of trajectory-steps the call may take.
    closure : {"gaussian", "non-gaussian"}, optional
        The linearization reported beside the Monte Carlo values: every strut's Gaussian
        equivalents at once, or the corner closure (``linearize(vehicle,
        closure="non-gaussian")``).

    Returns
    -------
    VehicleMonteCarloResult

    Examples
    --------
    >>> from suspension_tf import Axle, Strut, Vehicle
    >>> truck = Vehicle(6500.0, 2.0e4, [Axle(1.8, 650.0, 7.8e5, Strut.paper()),
    ...                                  Axle(-2.2, 650.0, 7.8e5, Strut.paper())])
    >>> mc = simulate_vehicle(truck, duration=4.0, transient=1.0, runs=2)
    >>> sorted(mc.rms)[:2]
    ['front.relative_dynamic_load', 'front.suspension_deflection']
    """
    if not _kernels.HAVE_NUMBA:
        raise MissingDependencyError("the time-domain simulation needs numba")
    road, prediction = _checked_options(road, spring, prediction, closure)
    duration, dt, transient, runs = _validate(duration, dt, transient, runs)
    _check_step_count(runs, duration, transient, dt, max_steps)
    with one_blas_thread():  # its idle threads would take the cores from the kernel's
        lin, note = _linearization(vehicle, road, prediction, closure)
        scale = [
            4.0 * (lin.rms[f"{w.name}.suspension_velocity"] if lin else 1.0) for w in vehicle.wheels
        ]
        limit = vehicle_time_step_limit(vehicle, scale)
        if dt > limit:
            raise ParameterError(
                f"dt = {dt:g} s is too large for this vehicle: its stiffest wheel mode or damping "
                f"rate needs dt <= {limit:.4g} s"
            )
        rows, tables = _wheel_rows(vehicle, spring, dt)
        spec = _VehicleSpec(vehicle, road, dt, round(transient / dt), round(duration / dt), rows,
                            tuple(tables), spring)  # fmt: skip
        children = np.random.SeedSequence(_check_int("seed", seed, 0)).spawn(runs)
        t0 = time.perf_counter()
        acc, status = _ensemble(spec, children, executor, chunk_size)
        elapsed = time.perf_counter() - t0
    bad = np.flatnonzero(status[:, 0])
    if bad.size:
        i = int(bad[0])
        what = ("reached the gas-volume limit A z2 >= V0" if status[i, 0] == 1
                else "became non-finite")  # fmt: skip
        raise SimulationError(f"run {i} {what} at t = {status[i, 1] * dt:.4g} s "
                              f"({bad.size} run(s) failed)")  # fmt: skip
    return _result(vehicle, spec, acc, lin, note, runs, duration, transient, seed, elapsed)


def _checked_options(road, spring, prediction, closure):
    """(road, prediction) with their defaults: class C at 20 m/s, and the spring the closure
    linearizes by default (the Taylor spring for the Gaussian closure, the exact law for the
    corner closure)."""
    road = ISO8608Road("C", speed=20.0) if road is None else road
    if not isinstance(road, ISO8608Road) or road.model != "filtered":
        raise ParameterError("the vehicle's simulation needs an ISO8608Road with model='filtered'")
    if spring not in SIM_SPRINGS:
        raise ParameterError(f"spring must be one of {SIM_SPRINGS}, got {spring!r}")
    check_closure(closure)
    if prediction is None:
        prediction = "taylor" if closure == "gaussian" else "gaussian"
    if prediction not in ("taylor", "gaussian"):
        raise ParameterError(f"prediction must be 'taylor' or 'gaussian', got {prediction!r}")
    return road, prediction


def _linearization(vehicle, road, prediction, closure="gaussian"):
    how = ("statistical linearization of every strut" if closure == "gaussian"
           else "the corner closure of every strut")  # fmt: skip
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return linearize_vehicle(vehicle, road, spring=prediction, closure=closure), (
                f"{how}, {prediction} spring"
            )
    except LinearizationError as exc:
        return None, f"no linearization: {exc}"


def _ensemble(spec, children, executor, chunk_size):
    runs = len(children)
    if chunk_size is None:
        chunk_size = runs if executor is None else max(1, math.ceil(runs / 8))
    chunk_size = _check_int("chunk_size", chunk_size, 1)
    chunks = [slice(i, min(i + chunk_size, runs)) for i in range(0, runs, chunk_size)]
    parts = {}
    if executor is None:
        for sl in chunks:
            parts[sl.start] = _run_chunk(spec, children[sl])
    else:
        futures = {executor.submit(_run_chunk, spec, children[sl]): sl for sl in chunks}
        for fut in concurrent.futures.as_completed(futures):
            parts[futures[fut].start] = fut.result()
    acc = np.vstack([parts[k][0] for k in sorted(parts)])
    status = np.vstack([parts[k][1] for k in sorted(parts)])
    return acc, status


def _result(vehicle, spec, acc, lin, note, runs, duration, transient, seed, elapsed):
    names = output_names(vehicle)
    if not vehicle.two_tracks:
        keep = [i for i, n in enumerate(names) if n != "roll_acceleration"]
    else:
        keep = list(range(len(names)))
    n_out = len(names)
    mean, rms, rms_se, mean_se = _statistics(acc, n_out)
    pick = [names[i] for i in keep]
    counts = acc[:, 2 * n_out : 2 * n_out + 1]
    ev = acc[:, 2 * n_out + 1 :] / counts
    per_run = {}
    stops = any(w.strut.bump_stop_stiffness > 0 for w in vehicle.wheels)
    for i, w in enumerate(vehicle.wheels):
        per_run[f"{w.name}.lift_off_fraction"] = ev[:, 3 * i]
        if stops:
            per_run[f"{w.name}.compression_stop_fraction"] = ev[:, 3 * i + 1]
            per_run[f"{w.name}.extension_stop_fraction"] = ev[:, 3 * i + 2]
    pred = None if lin is None else {k: lin.rms[k] for k in pick}
    return VehicleMonteCarloResult(
        rms={names[i]: float(rms[i]) for i in keep},
        rms_stderr={names[i]: float(rms_se[i]) for i in keep},
        mean={names[i]: float(mean[i]) for i in keep},
        mean_stderr={names[i]: float(mean_se[i]) for i in keep},
        events={k: float(v.mean()) for k, v in per_run.items()},
        events_stderr={k: float(v.std(ddof=1) / math.sqrt(runs)) for k, v in per_run.items()},
        prediction=pred,
        prediction_mean_deflection=None if lin is None else dict(lin.mean_deflection),
        prediction_note=note,
        runs=runs,
        duration=duration,
        dt=spec.dt,
        transient=transient,
        seed=int(seed),
        spring=spec.spring,
        elapsed=elapsed,
        linearization=lin,
    )
