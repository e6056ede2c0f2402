"""The nonlinear quarter car (Eq. 1–6) in time, and Monte Carlo validation of the linearization.

The model, in absolute coordinates (zr road, zu wheel, zs body; z2 = zu - zs):

``m1 z̈u = kt (zr - zu) - F``,  ``m2 z̈s = F``,
``F = F_k(z2) + R ż2|ż2| + Ff sat(ż2 / ε)``,

with the exact gas law ``F_k = [(V0/(V0 - A z2))**n - 1] m2 g`` (``spring="exact"``) or its
two-term Taylor series (``spring="taylor"``, to separate truncation from linearization error).
A linear :class:`QuarterCar` runs through the same code with ``F = k z2 + λ ż2``.

Coulomb friction: ``sign(ż2)`` is replaced by the saturation ``sat(ż2/ε)``, linear for
``|ż2| < ε``, with ``ε = max(1e-4 m/s, 2 Ff dt (1/m1 + 1/m2))``: the smallest band in which an
explicit step does not chatter across ż2 = 0 (its stick-zone rate ``Ff/ε (1/m1+1/m2)`` stays
below ``1/(2 dt)``). As dt → 0 it tends to the sign function with sign(0) = 0; at the default
dt, ε is below 2 % of σ_ż2 for the paper's vehicle.

Road: sampled exactly (:func:`suspension_tf.realisation.road_step_parameters`) and taken linear
in time within a step. Integrator: Heun's method (2nd order) in a compiled loop (numba).
"""

from __future__ import annotations

import concurrent.futures
import concurrent.futures.process
import dataclasses
import math
import sys
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from .._threads import one_blas_thread
from ..errors import (
    GasVolumeExhaustedError,
    LinearizationError,
    MissingDependencyError,
    ParameterError,
    SuspensionTFWarning,
    check_positive,
)
from ..linear.metrics import METRIC_UNITS, estimate_lines
from ..linear.quarter_car import RESPONSES, QuarterCar
from ..linear.spectra import rms_lyapunov
from ..linearization.closure import check_closure, check_closure_order, default_spring
from ..linearization.quarter_car import linearize
from ..linearization.validity import ValidityWarning, monte_carlo_warnings
from ..model.suspension import HydropneumaticSuspension
from ..progress import progress_bar
from ..road.iso8608 import ISO8608Road
from ..road.measured import MeasuredRoad
from ..road.realisation import road_step_parameters
from . import _kernels
from ._checks import (
    _MIN_EPS,
    DEFAULT_MAX_STEPS,
    MAX_HISTORY_SAMPLES,
    SIM_SPRINGS,
    SimulationError,
    _check_int,
    _check_step_count,
    _validate,
    step_rate,
)

__all__ = [
    "MonteCarloResult",
    "SimulationError",
    "TimeHistory",
    "TimeStepCheck",
    "check_time_step",
    "max_time_step",
    "simulate",
    "time_history",
]

_BLOCK = 1 << 14  # steps per kernel call (progress granularity); does not change any number


# --- set-up -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Spec:
    """Everything a chunk of runs needs; plain tuples so that it pickles to any executor."""

    p: tuple
    q: tuple
    weights: tuple
    n_transient: int
    n_record: int
    initial_road_std: float
    table_velocity: tuple = (0.0, 1.0)
    table_force: tuple = (0.0, 0.0)
    road_input: np.ndarray | None = None  # a replayed road, zr (m) at every step


def _masses(system):
    if isinstance(system, (HydropneumaticSuspension, QuarterCar)):
        return system.unsprung_mass, system.sprung_mass, system.tire_stiffness, system.gravity
    raise ParameterError(
        f"system must be a HydropneumaticSuspension or a QuarterCar, got {type(system).__name__}"
    )


def _time_step_limits(system, road):
    """(tire limit, damping limit, ω, velocity scale): see :func:`max_time_step`."""
    m1, m2, kt, _ = _masses(system)
    if isinstance(system, QuarterCar):
        k, c, vscale = system.stiffness, system.damping, 0.0
    else:
        from ..linear.closed_forms import white_road_damping

        r_mean = 0.5 * (system.compression_coefficient + system.rebound_coefficient)
        r_max = max(system.compression_coefficient, system.rebound_coefficient)
        table = system.damper_table
        slope = 0.0 if table is None else float(np.max(table.slopes))
        lam = white_road_damping(r_mean, system.friction_force, kt, road.velocity_intensity)
        if table is not None:  # the table's damping at a typical velocity, roughly
            lam = lam + slope
        vscale = 4.0 * math.sqrt(road.velocity_intensity * kt / (2.0 * lam))
        k = system.linear_stiffness + system.bump_stop_stiffness
        c = 2.0 * r_max * vscale + slope
    omega = math.sqrt((kt + k) / m1)
    rate = c * (1.0 / m1 + 1.0 / m2) + getattr(system, "tire_damping", 0.0) / m1
    return 0.2 / omega, (1.0 / rate if rate > 0 else math.inf), omega, vscale


def max_time_step(system, road: ISO8608Road | None = None) -> float:
    """Largest time step allowed for ``system`` on ``road``, s.

    ``min(0.2/ω, 1/r)``. ω = sqrt((kt + k)/m1) is the tire (wheel-hop) mode, k the
    suspension's small-deflection stiffness: 0.2 rad per step resolves it (31 steps a
    period). ``r = c (1/m1 + 1/m2)`` is the damping rate, c = λ for a linear car, or the
    quadratic damping's tangent ``2 R v`` at ``v = 4 σ_ż2`` (white-road closed form).

    Examples
    --------
    >>> from suspension_tf import HydropneumaticSuspension
    >>> round(max_time_step(HydropneumaticSuspension.paper()), 5)  # class C, 20 m/s
    0.00352
    """
    road = ISO8608Road("C", speed=20.0) if road is None else road
    tire, damping, _, _ = _time_step_limits(system, road)
    return min(tire, damping)


def _spec(system, road, spring, dt, duration, transient, substeps=1, stroke=None, force_bin=0.0,
          runs=1, loop=False):  # fmt: skip
    if not _kernels.HAVE_NUMBA:
        raise MissingDependencyError(
            "the time-domain simulation needs numba: pip install 'suspension-tf[simulation]'"
        )
    m1, m2, kt, g = _masses(system)
    if isinstance(system, QuarterCar):
        p = [_kernels.SPRING_LINEAR, system.stiffness, 0.0, 1.0, 0.0, 1.0, system.damping, 0.0, 1.0,
             0.0]  # fmt: skip
    else:
        if spring not in SIM_SPRINGS:
            raise ParameterError(f"spring must be one of {SIM_SPRINGS}, got {spring!r}")
        k1, k2, _ = system.taylor_coefficients
        ff = system.friction_force
        eps = max(_MIN_EPS, 2.0 * ff * dt * (1.0 / m1 + 1.0 / m2))
        kind = _kernels.SPRING_GAS if spring == "exact" else _kernels.SPRING_TAYLOR
        p = [kind, k1, k2, system.gas_limit_deflection, m2 * g, system.polytropic_index, 0.0,
             system.compression_coefficient, eps, ff]  # fmt: skip
        sc, se = system.bump_stop_compression, system.bump_stop_extension
        table = system.damper_table
        p += [system.rebound_coefficient, math.inf if sc is None else sc,
              math.inf if se is None else se, system.bump_stop_stiffness,
              0.0 if table is None else 1.0]  # fmt: skip
    if len(p) == 10:  # a linear car: Rr = 0 as Rc, no stops, no table
        p += [0.0, math.inf, math.inf, 0.0, 0.0]
    p.append(force_bin)  # P_FORCE_BIN
    tire, damping, omega, vscale = _time_step_limits(system, road)
    if dt > tire:
        raise ParameterError(
            f"dt = {dt:g} s is too large: the tire mode omega = sqrt((kt + k)/m1) = "
            f"{omega:.4g} rad/s needs dt <= 0.2/omega = {tire:.4g} s"
        )
    if dt > damping:
        what = (
            "the damping rate lambda (1/m1 + 1/m2)"
            if isinstance(system, QuarterCar)
            else f"the orifice damping's tangent 2 R v at v = 4 sigma = {vscale:.3g} m/s"
        )
        raise ParameterError(f"dt = {dt:g} s is too large: {what} needs dt <= {damping:.4g} s")
    road_input = None
    if isinstance(road, MeasuredRoad):
        n_steps = runs * round(duration / dt) + round(transient / dt) + 1
        road_input = _replayed_road(road, dt, n_steps, loop)
        phi, s, weights, initial = 1.0, 0.0, (1.0,), 0.0
    else:
        fine = dt / substeps
        phi_f, s_f = road_step_parameters(road, fine)
        phi, s = road_step_parameters(road, dt)
        weights = tuple(phi_f ** (substeps - 1 - j) * s_f / s for j in range(substeps))
        initial = 0.0 if road.model == "white" else math.sqrt(road.displacement_variance)
        if initial > _MAX_ROAD_STD:
            raise ParameterError(
                f"cutoff = {road.cutoff:g} cycles/m gives the filtered road a displacement std "
                f"of {initial:.3g} m: in double precision a simulation in absolute displacements "
                f"cannot resolve the car's motion on top of that; use a cutoff of at least "
                f"{road.cutoff * (initial / _MAX_ROAD_STD) ** 2:.3g} cycles/m, or the white model"
            )
    unilateral = getattr(system, "tire_contact", "bilateral") == "unilateral"
    floor = -1.0 if unilateral else -math.inf  # of the relative dynamic tire load
    q = (m1, m2, kt, phi, s, dt, kt / ((m1 + m2) * g), math.inf if stroke is None else stroke,
         float(getattr(system, "tire_damping", 0.0)), floor)  # fmt: skip
    tv, tf = (0.0, 1.0), (0.0, 0.0)
    if isinstance(system, HydropneumaticSuspension) and system.damper_table is not None:
        tv, tf = system.damper_table.velocity, system.damper_table.force
    return _Spec(tuple(p), q, weights, round(transient / dt), round(duration / dt),
                 initial, tv, tf, road_input)  # fmt: skip


_MAX_ROAD_STD = 1e4  # m: beyond it, eps times the road's level swamps the suspension's motion


def _replayed_road(road, dt, n_steps, loop):
    """The profile under the wheel at every step (m, linear between samples, about its mean).

    Runs take consecutive stretches of the profile; a profile too short for them is refused
    with the length they need, unless ``loop`` (then it repeats, with a seam at its end).
    """
    profile = road.profile
    need = road.speed * dt * (n_steps - 1)
    if need > profile.length and not loop:
        raise ParameterError(
            f"the runs need {need:.6g} m of road profile (runs x duration + transient at "
            f"{road.speed:g} m/s) but the profile is {profile.length:.6g} m long: use fewer "
            "or shorter runs, a lower speed, a longer profile, or loop=True to repeat it"
        )
    s = road.speed * dt * np.arange(n_steps)
    if loop:
        s = np.mod(s, profile.length)
    zr = np.interp(profile.distance[0] + s, profile.distance, profile.elevation)
    return zr - float(np.mean(profile.elevation))


def _seed_states(seed, runs):
    """One xoshiro256** state per run from ``SeedSequence(seed).spawn(runs)``."""
    seed = _check_int("seed", seed, 0)
    children = np.random.SeedSequence(seed).spawn(runs)
    states = np.array([c.generate_state(4, np.uint64) for c in children], dtype=np.uint64)
    bad = ~states.any(axis=1)
    states[bad, 0] = np.uint64(0x9E3779B97F4A7C15)  # the all-zero state is a fixed point
    return states


# --- one chunk of runs (runs anywhere: threads, processes, a cluster) ---------------------------
def _run_chunk(spec: _Spec, states, history_steps: int = 0, progress=None, first_run: int = 0):
    """Run the ensemble ``states`` (R, 4): (acc (R, N_ACC + N_FORCE_BINS), status (R, 2), history).

    The last N_FORCE_BINS columns of acc are each run's histogram of |F|.
    """
    states = np.array(states, dtype=np.uint64, copy=True)
    n_runs = states.shape[0]
    spare = np.zeros((n_runs, 2))
    g0 = _kernels.first_normals(states, spare, 1)[:, 0]
    x = np.zeros((n_runs, _kernels.N_STATE))
    x[:, 0] = x[:, 1] = x[:, 2] = spec.initial_road_std * g0  # body and wheel at rest on the road
    p, q, w = (np.array(v, dtype=float) for v in (spec.p, spec.q, spec.weights))
    acc = np.zeros((n_runs, _kernels.N_ACC))
    fhist = np.zeros((n_runs, _kernels.N_FORCE_BINS))
    status = np.zeros((n_runs, 2), dtype=np.int64)
    hist = np.zeros((history_steps, 10))
    tv, tf = np.array(spec.table_velocity), np.array(spec.table_force)
    road_input, offsets = np.zeros(0), np.zeros(n_runs, dtype=np.int64)
    if spec.road_input is not None:  # run i replays the stretch after run i - 1's record
        road_input = spec.road_input
        offsets = (first_run + np.arange(n_runs, dtype=np.int64)) * spec.n_record
        x[:, 0] = x[:, 1] = x[:, 2] = road_input[offsets]
    total = spec.n_transient + spec.n_record
    for start in range(0, total, _BLOCK):
        n = min(_BLOCK, total - start)
        _kernels.advance(x, states, spare, n, start, spec.n_transient, p, q, w, acc, hist, status,
                         tv, tf, fhist, road_input, offsets)  # fmt: skip
        if progress is not None:
            progress(n * n_runs)
    return np.hstack([acc, fhist]), status, hist


def _raise_failures(status, dt, offset=0):
    bad = np.nonzero(status[:, 0])[0]
    if bad.size == 0:
        return
    i = int(bad[0])
    t = status[i, 1] * dt
    if status[i, 0] == _kernels.STATUS_GAS_LIMIT:
        raise GasVolumeExhaustedError(
            f"run {offset + i} reached the gas-volume limit A z2 >= V0 at t = {t:.4g} s "
            f"({bad.size} run(s) failed): the road is too rough for this gas volume"
        )
    raise SimulationError(
        f"run {offset + i} became non-finite at t = {t:.4g} s ({bad.size} run(s) failed)"
    )


class _Progress:
    """Counts trajectory-steps into a tqdm bar (rate and ETA), or does nothing."""

    def __init__(self, total, enabled):
        self.bar = progress_bar(total=total, enabled=enabled, unit="step")

    def __call__(self, n):
        self.bar.update(n)

    def close(self):
        self.bar.close()


# --- results ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class MonteCarloResult:
    """Ensemble statistics of the nonlinear model, with the linearization beside them.

    ``rms`` is the RMS of each response's fluctuation about its mean (its standard deviation),
    the quantity the linearization predicts; ``mean`` is the mean. Standard errors come from the
    spread between independent runs (jackknife for the RMS). Units: m/s², m, m/s, m, 1.

    Attributes
    ----------
    rms, rms_stderr, mean, mean_stderr : dict
    prediction : dict or None
        RMS of the equivalent linear system (``None`` if the linearization has no solution).
    prediction_mean_deflection : float or None
        Its mean suspension deflection m_z2, m.
    prediction_note : str
        Which linearization made the prediction, or why there is none.
    runs, duration, dt, transient, seed, spring : run settings (s for times)
    elapsed : float
        Wall time, s.
    per_run_mean, per_run_mean_square : ndarray
        (runs, 5) time averages of each run, for further statistics.
    events, events_stderr : dict
        Counted in time, with standard errors over runs: ``lift_off_probability`` (fraction
        of samples with the relative dynamic load below -1) and, with a stroke,
        ``bump_stop_rate`` (up-crossings of +S and down-crossings of -S by the deflection, per
        km) and ``stroke_exceedance_probability`` (fraction of samples beyond ±S); with
        bump stops, ``compression_stop_fraction``, ``extension_stop_fraction`` and
        ``bump_stop_contact_fraction`` (fractions of samples on the stops). Always, the
        dynamic strut force F (beyond the static load): ``strut_force_peak``, the largest |F|
        of any sample (N), and ``strut_force_p999``, the 99.9th percentile of |F| (N, from a
        2048-bin histogram over 25 predicted standard deviations of F; NaN if beyond it).
    prediction_events : dict or None
        The same metrics from the linearization's Gaussian response.
    stroke : float or None
        Available stroke S from static, m.
    moments : dict
        Shape of the distributions (see :func:`_moments`): the velocity's E|ż2|/σ, E|ż2|³/σ³
        and kurtosis, the deflection's skewness and kurtosis.
    warnings : tuple of ValidityWarning
        The linearization's validity warnings and ``prediction-disagrees`` where the
        prediction is off the Monte Carlo by more than the documented accuracy (each also
        issued as a :class:`~suspension_tf.SuspensionTFWarning`).
    """

    rms: dict
    rms_stderr: dict
    mean: dict
    mean_stderr: dict
    prediction: dict | None
    prediction_mean_deflection: float | None
    prediction_note: str
    runs: int
    duration: float
    dt: float
    transient: float
    seed: int
    spring: str
    elapsed: float
    per_run_mean: np.ndarray = field(repr=False)
    per_run_mean_square: np.ndarray = field(repr=False)
    events: dict = field(default_factory=dict)
    events_stderr: dict = field(default_factory=dict)
    prediction_events: dict | None = None
    stroke: float | None = None
    warnings: tuple = ()
    moments: dict = field(default_factory=dict)

    @property
    def mean_deflection(self) -> float:
        """Mean suspension deflection, m."""
        return self.mean["suspension_deflection"]

    @property
    def steps_per_second(self) -> float:
        """Trajectory-steps per second of wall time (transient included)."""
        return step_rate(self.runs, self.duration, self.transient, self.dt, self.elapsed)

    @property
    def relative_error(self) -> dict:
        """(prediction - Monte Carlo) / Monte Carlo for each response's RMS."""
        if self.prediction is None:
            return {}
        return {k: self.prediction[k] / self.rms[k] - 1.0 for k in RESPONSES}

    def _repr_pretty_(self, p, cycle):
        """What Jupyter shows: each RMS with its standard error and the prediction's error,
        the mean deflection, and the warnings' codes, SI units (``repr`` keeps every field)."""
        values = {name: self.rms[name] for name in RESPONSES}
        stderr = {name: self.rms_stderr[name] for name in RESPONSES}
        values["mean_deflection"] = self.mean_deflection
        stderr["mean_deflection"] = self.mean_stderr["suspension_deflection"]
        rows = estimate_lines(values, stderr, dict(METRIC_UNITS, mean_deflection="m"),
                              self.relative_error)  # fmt: skip
        lines = [f"MonteCarloResult ({self.runs} runs × {self.duration:g} s, dt {self.dt:g} s, "
                 f"{self.spring} spring; {self.elapsed:.3g} s)",
                 "RMS ± standard error", *rows.splitlines(),
                 f"prediction: {self.prediction_note}",
                 "warnings: " + (", ".join(w.code for w in self.warnings) or "none")]  # fmt: skip
        p.text("\n".join(lines))

    def as_dict(self) -> dict:
        """Plain numbers in SI units (the keys of ``suspension-tf simulate --json``)."""
        return {
            "rms": dict(self.rms),
            "rms_stderr": dict(self.rms_stderr),
            "mean": dict(self.mean),
            "mean_stderr": dict(self.mean_stderr),
            "mean_deflection": self.mean_deflection,
            "mean_deflection_stderr": self.mean_stderr["suspension_deflection"],
            "prediction": None if self.prediction is None else dict(self.prediction),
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
            **{k: v for k, v in self.events.items()},
            **{f"{k}_stderr": v for k, v in self.events_stderr.items()},
            "prediction_events": None
            if self.prediction_events is None
            else dict(self.prediction_events),
            "stroke": self.stroke,
            "warnings": [{"code": w.code, "message": w.message} for w in self.warnings],
            "moments": dict(self.moments),
        }


def _statistics(acc):
    n = acc[:, 10:11]
    m = acc[:, :5] / n
    ms = acc[:, 5:10] / n
    runs = m.shape[0]
    mean = m.mean(axis=0)
    var = ms.mean(axis=0) - mean**2
    rms = np.sqrt(np.maximum(var, 0.0))
    # delete-one jackknife over runs
    mean_j = (runs * mean - m) / (runs - 1)
    var_j = (runs * ms.mean(axis=0) - ms) / (runs - 1) - mean_j**2
    rms_j = np.sqrt(np.maximum(var_j, 0.0))
    rms_se = np.sqrt((runs - 1) / runs * ((rms_j - rms_j.mean(axis=0)) ** 2).sum(axis=0))
    mean_se = m.std(axis=0, ddof=1) / math.sqrt(runs)
    return m, ms, mean, rms, rms_se, mean_se


def _force_bin(system, road):
    """Width of the |F| histogram's bins, N: 25 standard deviations of F over the bins."""
    if isinstance(system, QuarterCar):
        sigma = system.sprung_mass * rms_lyapunov(system, road)["body_acceleration"]
    else:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", SuspensionTFWarning)
                res = linearize(system, road)
            sigma = system.sprung_mass * res.rms["body_acceleration"]
        except (LinearizationError, ParameterError):
            sigma = system.sprung_mass * system.gravity  # a scale; the run will tell
    return 25.0 * sigma / _kernels.N_FORCE_BINS


def _force_tail(acc, bin_width):
    """Peak |F| (N) and the 99.9th percentile of |F| (N) of the dynamic strut force."""
    k = _kernels
    counts = acc[:, k.N_ACC :].sum(axis=0)
    total = counts.sum()
    out = {"strut_force_peak": float(acc[:, k.A_FMAX].max())}
    if total == 0 or bin_width <= 0:
        out["strut_force_p999"] = math.nan
        return out
    cum = np.cumsum(counts)
    j = int(np.searchsorted(cum, 0.999 * total))
    if j >= counts.size - 1:  # in the open last bin: beyond the histogram's range
        out["strut_force_p999"] = math.nan
        return out
    below = cum[j - 1] if j > 0 else 0.0
    frac = (0.999 * total - below) / counts[j]
    out["strut_force_p999"] = float((j + frac) * bin_width)
    return out


def _events(acc, dt, speed, stroke, stops=False):
    """Per-run event fractions and rates: (means, standard errors over runs)."""
    k = _kernels
    n = acc[:, k.A_COUNT]
    # the samples with kt (zr - zu) below -(m1 + m2) g: the time a unilateral tire is off
    # the road (a bilateral one would pull the wheel down then)
    per_run = {
        "lift_off_probability": acc[:, k.A_LIFT] / n,
        "lift_off_fraction": acc[:, k.A_LIFT] / n,
    }
    if stops:
        per_run["compression_stop_fraction"] = acc[:, k.A_STOP_C] / n
        per_run["extension_stop_fraction"] = acc[:, k.A_STOP_E] / n
        per_run["bump_stop_contact_fraction"] = (acc[:, k.A_STOP_C] + acc[:, k.A_STOP_E]) / n
    if stroke is not None:
        seconds = (n - 1.0) * dt  # a crossing needs two recorded samples
        crossings = acc[:, k.A_UP] + acc[:, k.A_DOWN]
        per_run["bump_stop_rate"] = crossings / seconds * 1000.0 / speed
        per_run["stroke_exceedance_probability"] = acc[:, k.A_BEYOND] / n
    runs = acc.shape[0]
    mean = {k: float(v.mean()) for k, v in per_run.items()}
    se = {k: float(v.std(ddof=1) / math.sqrt(runs)) for k, v in per_run.items()}
    return mean, se


def _moments(acc):
    """Shape of the deflection and velocity distributions, pooled over the runs.

    ``velocity_abs_mean`` E|ż2|/σ (Gaussian: sqrt(2/π) = 0.798), ``velocity_abs_cube``
    E|ż2|³/σ³ (Gaussian: sqrt(8/π) = 1.596), ``velocity_kurtosis`` E[ż2⁴]/σ⁴ (3), the
    asymmetry ``velocity_signed_square`` E[ż2|ż2|]/σ² and ``friction_sign_mean`` E[sat(ż2/ε)]
    (both 0 if symmetric), the damper force's mean square ``damper_force_ms`` (N²),
    ``damper_force_velocity`` E[F_d ż2] (W) and their correlation, and the skewness and
    kurtosis of the deflection about its mean (0, 3). The velocity's mean is zero in a
    stationary run, so its moments are taken about 0.
    """
    k = _kernels
    n = acc[:, k.A_COUNT].sum()
    s1, s2 = acc[:, 1].sum() / n, acc[:, 6].sum() / n
    z3, z4 = acc[:, k.A_Z3].sum() / n, acc[:, k.A_Z4].sum() / n
    var_z = s2 - s1 * s1
    c3 = z3 - 3 * s1 * s2 + 2 * s1**3
    c4 = z4 - 4 * s1 * z3 + 6 * s1 * s1 * s2 - 3 * s1**4
    v2 = acc[:, 7].sum() / n
    fd2, fdv = acc[:, k.A_FD2].sum() / n, acc[:, k.A_FDV].sum() / n
    return {
        "velocity_signed_square": acc[:, k.A_V_ABS_V].sum() / n / v2,
        "friction_sign_mean": acc[:, k.A_SAT].sum() / n,
        "damper_force_ms": fd2,
        "damper_force_velocity": fdv,
        "damper_correlation": fdv / math.sqrt(fd2 * v2) if fd2 > 0 else math.nan,
        "velocity_abs_mean": acc[:, k.A_ABS_V].sum() / n / math.sqrt(v2),
        "velocity_abs_cube": acc[:, k.A_ABS_V3].sum() / n / v2**1.5,
        "velocity_kurtosis": acc[:, k.A_V4].sum() / n / v2**2,
        "deflection_skewness": c3 / var_z**1.5,
        "deflection_kurtosis": c4 / var_z**2,
    }


def _prediction(system, road, prediction, stroke=None, closure="gaussian", closure_order=None):
    """(RMS dict, mean deflection, note, event metrics) of the linear prediction."""
    if isinstance(system, QuarterCar):
        from ..linear.metrics import lift_off_probability, stroke_metrics

        pred = rms_lyapunov(system, road)
        lift = float(lift_off_probability(pred["relative_dynamic_load"]))
        events = {"lift_off_probability": lift, "lift_off_fraction": lift}
        if stroke is not None:
            rate, exceed = stroke_metrics(stroke, 0.0, pred["suspension_deflection"],
                                          pred["suspension_velocity"], road.speed)  # fmt: skip
            events.update(bump_stop_rate=float(rate), stroke_exceedance_probability=float(exceed))
        return pred, 0.0, "linear system, Lyapunov equation", events
    try:
        res = linearize(system, road, spring=prediction, stroke=stroke, closure=closure,
                        closure_order=closure_order)  # fmt: skip
    except LinearizationError as exc:
        return None, None, f"no linearization: {exc}", None
    except ParameterError as exc:  # a stroke inside the mean deflection
        res = linearize(system, road, spring=prediction, closure=closure,
                        closure_order=closure_order)  # fmt: skip
        stroke_note = f" ({exc})"
    else:
        stroke_note = ""
    # the five responses the simulator measures (the Wk-weighted one is not filtered in time)
    pred = {name: res.rms[name] for name in RESPONSES}
    events = {"lift_off_probability": res.lift_off_probability,
              "lift_off_fraction": res.lift_off_probability}  # fmt: skip
    if res.bump_stop_contact_fraction is not None:
        events.update(compression_stop_fraction=res.compression_stop_fraction,
                      extension_stop_fraction=res.extension_stop_fraction,
                      bump_stop_contact_fraction=res.bump_stop_contact_fraction)  # fmt: skip
    if res.stroke is not None:
        events.update(bump_stop_rate=res.bump_stop_rate,
                      stroke_exceedance_probability=res.stroke_exceedance_probability)  # fmt: skip
    order = "" if res.closure_order is None else f" of order {res.closure_order}"
    note = (f"statistical linearization, {prediction} spring, {closure} closure{order}"
            f"{stroke_note}")  # fmt: skip
    return pred, res.mean_deflection, note, events


def simulate(
    system,
    road: ISO8608Road | None = None,
    *,
    duration: float = 60.0,
    dt: float = 1e-3,
    runs: int = 16,
    seed: int = 0,
    transient: float = 5.0,
    spring: str = "exact",
    prediction: str | None = None,
    executor: concurrent.futures.Executor | None = None,
    chunk_size: int | None = None,
    progress: bool | None = None,
    stroke: float | None = None,
    max_steps: float = DEFAULT_MAX_STEPS,
    closure: str = "gaussian",
    loop: bool = False,
    closure_order: int | None = None,
) -> MonteCarloResult:
    """Monte Carlo ensemble of the nonlinear quarter car on ``road``.

    Parameters
    ----------
    system : HydropneumaticSuspension, QuarterCar or Vehicle
        The nonlinear suspension, or a linear car (to check the simulator against Lyapunov),
        or a whole vehicle (then :func:`~suspension_tf.simulation.vehicle.simulate_vehicle`
        with these options, and a :class:`~.vehicle.VehicleMonteCarloResult`).
    road : ISO8608Road or MeasuredRoad, optional
        Defaults to ``ISO8608Road("C", speed=20.0)``. A :class:`~suspension_tf.MeasuredRoad`
        is replayed: its profile under the wheel at its speed (linear between samples), run i
        on the stretch after run i - 1's record, so the runs' records are consecutive.
    duration : float, optional
        Recorded length of each run after the transient, s.
    dt : float, optional
        Time step, s (see :func:`max_time_step`).
    runs : int, optional
        Independent runs (>= 2, for standard errors).
    seed : int, optional
        Root seed; run i uses child i of ``numpy.random.SeedSequence(seed)``, so the numbers do
        not depend on how the runs are chunked or where they run.
    transient : float, optional
        Discarded start of each run, s.
    spring : {"exact", "taylor"}, optional
        Gas law, or its two-term Taylor series (ignored for a QuarterCar).
    prediction : {"taylor", "gaussian"}, optional
        Spring of the statistical linearization reported beside the Monte Carlo values
        (default by ``closure``, as for :func:`~suspension_tf.linearize`; with
        ``closure="non-gaussian"`` and ``spring="taylor"``, the Taylor car the Monte Carlo
        runs).
    executor : concurrent.futures.Executor, optional
        Run chunks of runs on it (a Dask ``Client.get_executor()``, or a process pool made with
        ``mp_context=multiprocessing.get_context("spawn")``: numba's OpenMP threads do not
        survive ``fork``). By default the runs share this machine's cores through numba's
        threads.
    chunk_size : int, optional
        Runs per chunk; default: all runs in one chunk locally, 8 chunks on an executor.
    progress : bool, optional
        Progress bar on stderr (tqdm, with rate and ETA); default: on for long runs when
        stderr is a terminal.
    stroke : float, optional
        Available stroke S from the static position, m: count stop contacts and the time
        beyond ±S (``events``), beside the linearization's Rice prediction.
    closure : {"gaussian", "fitted", "non-gaussian"}, optional
        Closure of the linearization reported beside the Monte Carlo values.
    closure_order : int, optional
        ``closure="non-gaussian"``: the series' order, as for :func:`~suspension_tf.linearize`.
    max_steps : float, optional
        Largest number of trajectory-steps (runs × steps per run, transient included) that
        the call may take; the default, 2e11, is about an hour and a half on two cores.
        Raise it on purpose for longer runs.
    loop : bool, optional
        On a MeasuredRoad, repeat the profile when the runs need more than its length
        (otherwise that is refused with the length they need).

    Returns
    -------
    MonteCarloResult

    Examples
    --------
    >>> from suspension_tf import HydropneumaticSuspension, ISO8608Road
    >>> mc = simulate(HydropneumaticSuspension.paper(), ISO8608Road("C"), duration=5.0,
    ...               transient=1.0, runs=2, seed=1)
    >>> sorted(mc.rms) == sorted(mc.prediction)
    True
    """
    from ..model.vehicle import Vehicle

    if isinstance(system, Vehicle):
        return _simulate_vehicle(system, road, duration=duration, dt=dt, runs=runs, seed=seed,
                                 transient=transient, spring=spring, prediction=prediction,
                                 executor=executor, chunk_size=chunk_size, max_steps=max_steps,
                                 stroke=stroke, closure=closure, loop=loop,
                                 closure_order=closure_order)  # fmt: skip
    return _simulate_quarter_car(
        system, road, duration=duration, dt=dt, runs=runs, seed=seed, transient=transient,
        spring=spring, prediction=prediction, executor=executor, chunk_size=chunk_size,
        progress=progress, max_steps=max_steps, stroke=stroke, closure=closure, loop=loop,
        closure_order=closure_order,
    )  # fmt: skip


def _simulate_quarter_car(system, road, *, duration, dt, runs, seed, transient, spring,
                          prediction, executor, chunk_size, progress, max_steps, stroke, closure,
                          loop, closure_order):  # fmt: skip
    """:func:`simulate` of a quarter car, its arguments as given."""
    with one_blas_thread():  # BLAS's idle threads would take the cores from the kernel's
        road, duration, dt, transient, runs, prediction, stroke = _checked(
            road, duration, dt, transient, runs, prediction, stroke, max_steps, closure, spring
        )
        closure_order = check_closure_order(closure_order, closure)
        spec = _spec(system, road, spring, dt, duration, transient, stroke=stroke, runs=runs,
                     loop=bool(loop))  # fmt: skip
        # the |F| histogram's bins, now that the inputs are known to be valid
        spec = dataclasses.replace(spec, p=(*spec.p[:-1], _force_bin(system, road)))
        t0 = time.perf_counter()
        acc, status = _run_ensemble(spec, _seed_states(seed, runs), executor, chunk_size, progress)
        elapsed = time.perf_counter() - t0
        _raise_failures(status, dt)
        return _result(system, road, spec, acc, spring=spring, prediction=prediction,
                       closure=closure, stroke=stroke, runs=runs, duration=duration, dt=dt,
                       transient=transient, seed=seed, elapsed=elapsed,
                       closure_order=closure_order)  # fmt: skip


def _simulate_vehicle(vehicle, road, *, stroke, closure, loop, prediction, closure_order,
                      **options):  # fmt: skip
    """A whole vehicle: :func:`~.vehicle.simulate_vehicle`, refusing the quarter car's options."""
    from .vehicle import simulate_vehicle

    for name, value, default in (("stroke", stroke, None), ("loop", loop, False),
                                 ("closure_order", closure_order, None)):  # fmt: skip
        if value != default:
            raise ParameterError(
                f"{name} = {value!r} does not apply to a Vehicle (an ISO 8608 road; bump stops "
                "are fields of each Strut)"
            )
    return simulate_vehicle(vehicle, road, prediction=prediction, closure=closure, **options)


def _checked(road, duration, dt, transient, runs, prediction, stroke, max_steps, closure,
             spring="exact"):  # fmt: skip
    """The inputs of :func:`simulate`, checked, with the defaults filled in."""
    road = ISO8608Road("C", speed=20.0) if road is None else road
    if not isinstance(road, (ISO8608Road, MeasuredRoad)):
        raise ParameterError(
            f"road must be an ISO8608Road or a MeasuredRoad, got {type(road).__name__}"
        )
    duration, dt, transient, runs = _validate(duration, dt, transient, runs)
    check_closure(closure)
    prediction = default_spring(prediction, closure, simulated=spring)
    if prediction not in ("taylor", "gaussian"):
        raise ParameterError(f"prediction must be 'taylor' or 'gaussian', got {prediction!r}")
    if stroke is not None:
        stroke = check_positive("stroke", stroke, "m")
    _check_step_count(runs, duration, transient, dt, max_steps)
    return road, duration, dt, transient, runs, prediction, stroke


def _result(system, road, spec, acc, *, spring, prediction, closure, stroke, runs, duration, dt,
            transient, seed, elapsed, closure_order=None):  # fmt: skip
    """The :class:`MonteCarloResult` of the accumulators, with the prediction and warnings."""
    m, ms, mean, rms, rms_se, mean_se = _statistics(acc)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SuspensionTFWarning)
        pred, pred_mean, note, pred_events = _prediction(system, road, prediction, stroke,
                                                         closure, closure_order)  # fmt: skip
    found = [w.message for w in caught if isinstance(w.message, SuspensionTFWarning)]
    stops = isinstance(system, HydropneumaticSuspension) and system.bump_stop_stiffness > 0
    events, events_se = _events(acc, dt, road.speed, stroke, stops)
    events.update(_force_tail(acc, spec.p[_kernels.P_FORCE_BIN]))
    names = list(RESPONSES)
    rms_d, se_d = dict(zip(names, rms.tolist())), dict(zip(names, rms_se.tolist()))
    checks = []
    if pred is not None:
        checks = monte_carlo_warnings({k: pred[k] / rms_d[k] - 1.0 for k in names}, rms_d, se_d,
                                      closure=closure if not isinstance(system, QuarterCar)
                                      else "linear")  # fmt: skip
    valid = tuple(_as_validity(w) for w in found) + tuple(checks)
    for w in valid:
        warnings.warn(SuspensionTFWarning(str(w)), stacklevel=3)
    return MonteCarloResult(
        rms=dict(zip(names, rms.tolist())),
        rms_stderr=dict(zip(names, rms_se.tolist())),
        mean=dict(zip(names, mean.tolist())),
        mean_stderr=dict(zip(names, mean_se.tolist())),
        prediction=pred,
        prediction_mean_deflection=pred_mean,
        prediction_note=note,
        runs=runs,
        duration=duration,
        dt=dt,
        transient=transient,
        seed=int(seed),
        spring="linear" if isinstance(system, QuarterCar) else spring,
        elapsed=elapsed,
        per_run_mean=m,
        per_run_mean_square=ms,
        events=events,
        events_stderr=events_se,
        prediction_events=pred_events,
        stroke=stroke,
        warnings=valid,
        moments=_moments(acc),
    )


def _run_ensemble(spec, states, executor, chunk_size, progress):
    """Every run's accumulators and status, chunk by chunk, here or on ``executor``."""
    runs = states.shape[0]
    if chunk_size is None:
        chunk_size = runs if executor is None else max(1, math.ceil(runs / 8))
    chunk_size = _check_int("chunk_size", chunk_size, 1)
    total = runs * (spec.n_transient + spec.n_record)
    if progress is None:
        progress = sys.stderr.isatty() and total > 5e8
    bar = _Progress(total, bool(progress))
    chunks = [slice(i, min(i + chunk_size, runs)) for i in range(0, runs, chunk_size)]
    acc = np.zeros((runs, _kernels.N_ACC + _kernels.N_FORCE_BINS))
    status = np.zeros((runs, 2), dtype=np.int64)
    if executor is None:
        for sl in chunks:
            acc[sl], status[sl], _ = _run_chunk(spec, states[sl], 0, bar, sl.start)
    else:
        futures = {executor.submit(_run_chunk, spec, states[sl], 0, None, sl.start): sl
                   for sl in chunks}  # fmt: skip
        try:
            for fut in concurrent.futures.as_completed(futures):
                sl = futures[fut]
                acc[sl], status[sl], _ = fut.result()
                bar((sl.stop - sl.start) * (spec.n_transient + spec.n_record))
        except concurrent.futures.process.BrokenProcessPool as exc:
            raise SimulationError(
                "a worker process died. numba's OpenMP threads do not survive fork(): create the "
                "pool with mp_context=multiprocessing.get_context('spawn') (or 'forkserver')"
            ) from exc
    bar.close()
    return acc, status


def _as_validity(w):
    code, _, message = str(w).partition(": ")
    return ValidityWarning(code, message)


# --- time histories ----------------------------------------------------------------------------
@dataclass(frozen=True)
class TimeHistory:
    """Time histories of one run (Figs. 16–20 of the paper), SI units.

    Attributes
    ----------
    time : ndarray, s
    road_displacement, unsprung_displacement, sprung_displacement : ndarray, m
    road_velocity : ndarray, m/s (forward difference of the exact road samples; for the white
        model its variance is W/dt, i.e. it grows as dt shrinks)
    body_acceleration : m/s²; suspension_deflection : m; suspension_velocity : m/s;
    tire_deflection : m; relative_dynamic_load : dimensionless
    """

    time: np.ndarray
    road_displacement: np.ndarray
    road_velocity: np.ndarray
    unsprung_displacement: np.ndarray
    sprung_displacement: np.ndarray
    body_acceleration: np.ndarray
    suspension_deflection: np.ndarray
    suspension_velocity: np.ndarray
    tire_deflection: np.ndarray
    relative_dynamic_load: np.ndarray


def time_history(
    system,
    road: ISO8608Road | None = None,
    *,
    duration: float = 10.0,
    dt: float = 1e-3,
    seed: int = 0,
    run: int = 0,
    transient: float = 5.0,
    spring: str = "exact",
) -> TimeHistory:
    """Record run ``run`` of the ensemble ``simulate(..., seed=seed)`` after its transient.

    Examples
    --------
    >>> from suspension_tf import HydropneumaticSuspension
    >>> h = time_history(HydropneumaticSuspension.paper(), duration=1.0, transient=0.5)
    >>> h.body_acceleration.shape
    (1000,)
    """
    road = ISO8608Road("C", speed=20.0) if road is None else road
    duration, dt, transient, _ = _validate(duration, dt, transient, 2)
    run = _check_int("run", run, 0)
    _check_step_count(1, duration, transient, dt, DEFAULT_MAX_STEPS)
    samples = round(duration / dt)
    if samples > MAX_HISTORY_SAMPLES:
        raise ParameterError(
            f"a time history of {duration:g} s at dt = {dt:g} s keeps {samples:.3g} samples "
            f"(10 signals, {samples * 80 / 1e9:.3g} GB), above {MAX_HISTORY_SAMPLES:.0e}; "
            f"record less or use simulate(), which keeps no history"
        )
    spec = _spec(system, road, spring, dt, duration, transient)
    states = _seed_states(seed, run + 1)[run : run + 1]
    _, status, hist = _run_chunk(spec, states, spec.n_record)
    _raise_failures(status, dt, offset=run)
    return TimeHistory(
        time=hist[:, 0],
        road_displacement=hist[:, 6],
        road_velocity=hist[:, 9],
        unsprung_displacement=hist[:, 7],
        sprung_displacement=hist[:, 8],
        body_acceleration=hist[:, 1],
        suspension_deflection=hist[:, 2],
        suspension_velocity=hist[:, 3],
        tire_deflection=hist[:, 4],
        relative_dynamic_load=hist[:, 5],
    )


# --- integrator error ---------------------------------------------------------------------------
MAX_STEP_FACTOR = 16  # the fine run's cost grows with it; 16 already resolves 4 halvings


@dataclass(frozen=True)
class TimeStepCheck:
    """The same runs at dt and at dt/``factor`` on the same road paths (common random numbers).

    ``relative_difference[name] = rms(dt) / rms(dt/factor) - 1`` with its jackknife standard
    error ``stderr[name]``; the mean deflection (m) and the time off the road (the fraction of
    time the relative dynamic load is below −1) at either step, and the mean's difference
    with the standard error of the paired per-run differences (m). ``rms_half`` is the RMS at
    the fine step (dt/2 with the default ``factor``; the name is kept from before ``factor``).
    """

    dt: float
    rms: dict
    rms_half: dict
    relative_difference: dict
    stderr: dict
    factor: int = 2
    mean_deflection: float = math.nan
    mean_deflection_fine: float = math.nan
    mean_difference_stderr: float = math.nan
    lift_off_fraction: float = math.nan
    lift_off_fraction_fine: float = math.nan

    @property
    def mean_difference(self) -> float:
        """Mean deflection at dt minus that at dt/``factor``, m."""
        return self.mean_deflection - self.mean_deflection_fine


def check_time_step(
    system,
    road: ISO8608Road | None = None,
    *,
    dt: float = 1e-3,
    duration: float = 60.0,
    runs: int = 8,
    seed: int = 0,
    transient: float = 5.0,
    spring: str = "exact",
    factor: int = 2,
) -> TimeStepCheck:
    """Integrator error: the same runs at dt and at dt/``factor``, on the same road paths.

    The run at dt takes each road step from ``factor`` fine draws combined exactly (the sum of
    ``factor`` steps of the road's exact recursion), so both runs see one realisation of the
    road, and their difference is the integrator's alone, with far less noise than two
    independent Monte Carlo runs would have.

    Parameters
    ----------
    system : HydropneumaticSuspension or QuarterCar
        The car, either tire.
    road : ISO8608Road, optional
        An ISO 8608 road (one-sided displacement PSD); default class C at 20 m/s.
    dt : float, optional
        The coarse time step, s (the fine one is dt/``factor``).
    duration, transient : float, optional
        Recorded time per run and the transient discarded before it, s.
    runs : int, optional
        Independent runs (≥ 2), each with its own seeded road.
    seed : int, optional
        Seed of the runs' streams.
    spring : {"exact", "taylor"}, optional
        The gas law in the simulation.
    factor : int, optional
        The step's refinement, an int in 2–16 (default 2).

    Returns
    -------
    TimeStepCheck

    Raises
    ------
    ParameterError
        A ``factor`` outside 2–16, or what :func:`simulate` refuses.

    Examples
    --------
    >>> from suspension_tf import HydropneumaticSuspension, ISO8608Road
    >>> chk = check_time_step(HydropneumaticSuspension.paper(), ISO8608Road("C", speed=20.0),
    ...                       dt=1e-3, duration=10.0, runs=3, factor=4)
    >>> abs(chk.relative_difference["body_acceleration"]) < 0.01  # dt = 1 ms against 0.25 ms
    True
    >>> abs(chk.mean_difference) < 1e-4  # m
    True
    """
    road = ISO8608Road("C", speed=20.0) if road is None else road
    duration, dt, transient, runs = _validate(duration, dt, transient, runs)
    if (isinstance(factor, bool) or not isinstance(factor, (int, np.integer))
            or not 2 <= factor <= MAX_STEP_FACTOR):  # fmt: skip
        raise ParameterError(
            f"factor must be an int in 2–{MAX_STEP_FACTOR} (the fine step is dt/factor), "
            f"got {factor!r}"
        )
    factor = int(factor)
    _check_step_count((1 + factor) * runs, duration, transient, dt, DEFAULT_MAX_STEPS)
    coarse = _spec(system, road, spring, dt, duration, transient, substeps=factor)
    fine = _spec(system, road, spring, dt / factor, duration, transient, substeps=1)
    states = _seed_states(seed, runs)
    acc_c, st_c, _ = _run_chunk(coarse, states)
    acc_f, st_f, _ = _run_chunk(fine, states)
    _raise_failures(st_c, dt)
    _raise_failures(st_f, dt / factor)
    return _paired_check(acc_c, acc_f, dt, factor)


def _paired_check(acc_c, acc_f, dt, factor):
    """The :class:`TimeStepCheck` of the accumulators of the same runs at dt and dt/factor."""
    runs = acc_c.shape[0]
    m_c, _, mean_c, rms_c, _, _ = _statistics(acc_c)
    m_f, _, mean_f, rms_f, _, _ = _statistics(acc_f)
    # jackknife of the ratio over runs
    ratios = []
    for i in range(runs):
        keep = np.arange(runs) != i
        ratios.append(_statistics(acc_c[keep])[3] / _statistics(acc_f[keep])[3])
    ratios = np.array(ratios)
    se = np.sqrt((runs - 1) / runs * ((ratios - ratios.mean(axis=0)) ** 2).sum(axis=0))
    names = list(RESPONSES)
    z2 = names.index("suspension_deflection")
    paired = m_c[:, z2] - m_f[:, z2]  # per run: the same road, so most of the noise cancels
    lift_c = acc_c[:, _kernels.A_LIFT] / acc_c[:, _kernels.A_COUNT]
    lift_f = acc_f[:, _kernels.A_LIFT] / acc_f[:, _kernels.A_COUNT]
    return TimeStepCheck(
        dt=dt,
        rms=dict(zip(names, rms_c.tolist())),
        rms_half=dict(zip(names, rms_f.tolist())),
        relative_difference=dict(zip(names, (rms_c / rms_f - 1.0).tolist())),
        stderr=dict(zip(names, se.tolist())),
        factor=factor,
        mean_deflection=float(mean_c[z2]),
        mean_deflection_fine=float(mean_f[z2]),
        mean_difference_stderr=float(paired.std(ddof=1) / math.sqrt(runs)),
        lift_off_fraction=float(lift_c.mean()),
        lift_off_fraction_fine=float(lift_f.mean()),
    )
