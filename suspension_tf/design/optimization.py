"""Optimisation over a duty cycle of roads: minimise a response or a metric within bounds.

:func:`optimize` varies chosen parameters within bounds, subject to constraints, on one road or
a duty cycle of several: a coarse batched grid (:func:`~suspension_tf.linearize_batch`) finds a
start, SLSQP refines it.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import scipy.optimize

from ..errors import InfeasibleDesignError, ParameterError
from ..linear.metrics import RMS_NAMES
from ..linearization.batch import linearize_batch
from ..linearization.evaluation import STRUT_FIELDS, SUSPENSION_FIELDS, strut_flat
from ..linearization.quarter_car import SPRINGS, linearize
from ..model.suspension import HydropneumaticSuspension
from ..road.iso8608 import ISO8608Road
from .matching import _number

__all__ = ["OBJECTIVES", "OptimizationResult", "optimize"]

OBJECTIVES = (*RMS_NAMES, "lift_off_probability", "bump_stop_rate", "stroke_exceedance_probability")
"""What :func:`optimize` can minimise."""


@dataclass(frozen=True)
class OptimizationResult:
    """The outcome of :func:`optimize`.

    Attributes
    ----------
    suspension : HydropneumaticSuspension
        The optimal design.
    objective : float
        Its objective value, in the unit of the objective (m/s², m, ..., 1/km), combined over
        the duty cycle.
    margins : dict
        Constraint name → relative margin ``1 - value/limit`` on the worst road (positive when
        satisfied).
    active : tuple of str
        The constraints with a margin below 1e-3, and the bounds reached
        (``"gas_volume:upper"``).
    objective_name : str
    roads : tuple of ISO8608Road
    weights : tuple of float
        The duty-cycle time fractions (summing to 1).
    linearizations : tuple of LinearizationResult
        The optimal design on each road.
    grid_objective : float
        The best feasible point of the starting grid (the optimum is at or below it).
    evaluations : int
        Designs linearized in all.
    message : str
    """

    suspension: HydropneumaticSuspension
    objective: float
    margins: dict
    active: tuple
    objective_name: str
    roads: tuple
    weights: tuple
    linearizations: tuple
    grid_objective: float
    evaluations: int
    message: str


def _combine(name, values, weights, speeds):
    """Duty-cycle value of ``name`` from its per-road values (arrays over designs)."""
    if name in RMS_NAMES:
        return np.sqrt(np.sum(weights[:, None] * values**2, axis=0))  # time-weighted mean square
    if name == "bump_stop_rate":  # contacts per km: weighted by the distance on each road
        dist = weights * speeds
        return np.sum(dist[:, None] * values, axis=0) / dist.sum()
    return np.sum(weights[:, None] * values, axis=0)  # fractions of time


class _Evaluator:
    """Objective and constraint margins of arrays of designs, over the roads."""

    def __init__(self, base, roads, weights, objective, over, stroke, limits, spring):
        self.base, self.roads, self.weights = base, roads, weights
        self.objective, self.over, self.stroke = objective, over, stroke
        self.limits, self.spring = limits, spring
        self.speeds = np.array([r.speed for r in roads])
        self.count = 0

    def __call__(self, values):
        """values (M, d) of the ``over`` parameters → (objective (M,), margins dict of (M,))."""
        m = values.shape[0]
        params = {f: np.full(m, float(getattr(self.base, f))) for f in SUSPENSION_FIELDS}
        if not self.base.is_paper_strut or any(n in STRUT_FIELDS for n in self.over):
            params.update({f: np.full(m, v) for f, v in strut_flat(self.base).items()})
        for j, name in enumerate(self.over):
            params[name] = values[:, j]
        per_road = {name: [] for name in (self.objective, *self.limits)}
        failed = np.zeros(m, dtype=bool)
        for road in self.roads:
            p = dict(params, roughness=road.roughness_coefficient, speed=road.speed)
            res = linearize_batch(p, spring=self.spring, model=road.model, progress=False,
                                  convention=road.convention, cutoff=road.cutoff,
                                  stroke=self.stroke,
                                  damper_table=self.base.damper_table)  # fmt: skip
            self.count += m
            failed |= ~res["converged"]
            for name in per_road:
                col = "relative_dynamic_load" if name == "max_relative_dynamic_load" else (
                    "bump_stop_rate" if name == "max_bump_stop_rate" else name)  # fmt: skip
                per_road[name].append(np.asarray(res[col], dtype=float))
        obj = _combine(self.objective, np.array(per_road[self.objective]), self.weights,
                       self.speeds)  # fmt: skip
        margins = {}
        for name, limit in self.limits.items():
            worst = np.max(np.array(per_road[name]), axis=0)
            margins[name] = 1.0 - worst / limit
        obj = np.where(failed | ~np.isfinite(obj), np.inf, obj)
        for name in margins:
            margins[name] = np.where(failed | ~np.isfinite(margins[name]), -np.inf,
                                     margins[name])  # fmt: skip
        return obj, margins, failed


def optimize(
    suspension: HydropneumaticSuspension,
    roads,
    *,
    objective: str = "weighted_body_acceleration",
    over=("hydraulic_damping", "gas_volume"),
    bounds: dict | None = None,
    max_bump_stop_rate: float | None = None,
    stroke: float | None = None,
    max_relative_dynamic_load: float | None = None,
    weights=None,
    spring: str = "taylor",
    grid_points: int | None = None,
) -> OptimizationResult:
    """Minimise ``objective`` over the parameters ``over``, subject to the constraints given.

    Parameters
    ----------
    suspension : HydropneumaticSuspension
        The design to start from; the parameters not in ``over`` stay as they are.
    roads : ISO8608Road or sequence of ISO8608Road
        One road, or several (roads or speeds) making a duty cycle.
    objective : str, optional
        One of :data:`OBJECTIVES`: an RMS response (m/s², m, m/s, m, 1) or a metric. Over a
        duty cycle, RMS values combine as the root of the time-weighted mean square,
        fractions of time as their time-weighted mean, and ``bump_stop_rate`` (1/km) weighted
        by the distance driven on each road.
    over : sequence of str, optional
        Fields of :class:`HydropneumaticSuspension` to vary.
    bounds : dict, optional
        Field → (low, high), in the field's SI unit. Default: a factor of 10 either way of the
        starting value (friction: 0 to 10× the value or 5 % of m2 g; polytropic index: 1.01 to
        1.67).
    max_bump_stop_rate : float, optional
        Largest stop contacts per km on every road (needs ``stroke``).
    stroke : float, optional
        Available stroke from static, m.
    max_relative_dynamic_load : float, optional
        Largest RMS of the relative dynamic tire load on every road, dimensionless.
    weights : sequence of float, optional
        Time fraction of each road (normalised to sum 1); equal by default.
    spring : {"taylor", "gaussian"}, optional
    grid_points : int, optional
        Points per parameter of the starting grid (default: about 600 designs in all).

    Returns
    -------
    OptimizationResult

    Raises
    ------
    InfeasibleDesignError
        No point of the grid satisfies the constraints; the message names the constraint and
        the best value found.

    Examples
    --------
    >>> import suspension_tf as st
    >>> res = optimize(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"),
    ...                stroke=0.05, max_bump_stop_rate=1.0)
    >>> res.margins["max_bump_stop_rate"] >= -1e-6, "max_bump_stop_rate" in res.active
    (True, True)
    """
    roads, over, stroke, limits, w = _checked(suspension, roads, objective, over, stroke,
                                              max_bump_stop_rate, max_relative_dynamic_load,
                                              weights, spring)  # fmt: skip
    box = _bounds(suspension, over, bounds)
    ev = _Evaluator(suspension, roads, w, objective, over, stroke, limits, spring)
    start, grid_best = _grid_start(ev, box, over, limits, grid_points)
    t_best, o_best, m_best, message = _refine(ev, box, start, grid_best, limits)
    values = _box_maps(box)[1](t_best)
    design = dataclasses.replace(suspension, **dict(zip(over, (float(v) for v in values))))
    lins = tuple(linearize(design, road, spring=spring, stroke=stroke) for road in roads)
    return OptimizationResult(
        suspension=design,
        objective=o_best,
        margins=m_best,
        active=_active(m_best, over, t_best),
        objective_name=objective,
        roads=roads,
        weights=tuple(float(x) for x in w),
        linearizations=lins,
        grid_objective=grid_best,
        evaluations=ev.count,
        message=message,
    )


def _active(margins, over, t):
    """The constraints within 1e-3 of their limit, and the bounds reached (``name:upper``)."""
    active = [name for name, v in margins.items() if v < 1e-3]
    for name, tj in zip(over, t):
        if tj <= 1e-6:
            active.append(f"{name}:lower")
        elif tj >= 1.0 - 1e-6:
            active.append(f"{name}:upper")
    return tuple(active)


def _checked(suspension, roads, objective, over, stroke, max_bump_stop_rate,
             max_relative_dynamic_load, weights, spring):  # fmt: skip
    """The inputs of :func:`optimize`, checked: (roads, over, stroke, limits, weights)."""
    if not isinstance(suspension, HydropneumaticSuspension):
        raise ParameterError(
            f"suspension must be a HydropneumaticSuspension, got {type(suspension).__name__}"
        )
    roads = (roads,) if isinstance(roads, ISO8608Road) else tuple(roads)
    if not roads or not all(isinstance(r, ISO8608Road) for r in roads):
        raise ParameterError("roads must be an ISO8608Road or a non-empty sequence of them")
    if objective not in OBJECTIVES:
        raise ParameterError(f"objective must be one of {', '.join(OBJECTIVES)}, got {objective!r}")
    if spring not in SPRINGS:
        raise ParameterError(f"spring must be one of {SPRINGS}, got {spring!r}")
    over = (over,) if isinstance(over, str) else tuple(over)
    numeric = [f for f in (*SUSPENSION_FIELDS, *STRUT_FIELDS) if f != "gravity"]
    bad = [name for name in over if name not in numeric]
    if not over or bad or len(set(over)) != len(over):
        raise ParameterError(
            f"over must name distinct fields among {', '.join(numeric)}, got {over!r}"
        )
    if stroke is not None:
        stroke = _number("stroke", stroke, "m")
    needs_stroke = max_bump_stop_rate is not None or objective in (
        "bump_stop_rate", "stroke_exceedance_probability")  # fmt: skip
    if needs_stroke and stroke is None:
        raise ParameterError(
            "a stroke (m) is needed for the bump-stop rate and the stroke-exceedance "
            "probability: give stroke="
        )
    limits = {}
    if max_bump_stop_rate is not None:
        limits["max_bump_stop_rate"] = _number("max_bump_stop_rate", max_bump_stop_rate, "1/km")
    if max_relative_dynamic_load is not None:
        limits["max_relative_dynamic_load"] = _number(
            "max_relative_dynamic_load", max_relative_dynamic_load
        )
    return roads, over, stroke, limits, _duty_weights(weights, len(roads))


def _duty_weights(weights, n):
    """The duty cycle's time fractions: equal by default, normalised to sum 1."""
    if weights is None:
        return np.full(n, 1.0 / n)
    w = np.asarray(weights, dtype=float)
    if w.shape != (n,) or not np.all(np.isfinite(w)) or np.any(w < 0) or w.sum() <= 0:
        raise ParameterError(
            f"weights must be {n} finite non-negative numbers with a positive sum, got {weights!r}"
        )
    return w / w.sum()


def _grid_start(ev, box, over, limits, grid_points):
    """The best feasible point of a coarse batched grid (log-spaced, linear where a bound is 0)."""
    d = len(over)
    per = grid_points or max(3, round(600 ** (1.0 / d)))
    axes = [_axis(lo, hi, per) for lo, hi in box]
    mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, d)
    obj, margins, _ = ev(mesh)
    feasible = np.isfinite(obj)
    for name in margins:
        feasible &= margins[name] >= 0.0
    if not feasible.any():
        raise InfeasibleDesignError(_infeasible_message(mesh, obj, margins, over, limits))
    start = mesh[np.flatnonzero(feasible)[np.argmin(obj[feasible])]]
    return start, float(obj[feasible].min())


def _refine(ev, box, start, grid_best, limits):
    """SLSQP from the grid's best point in unit-box coordinates: (t, objective, margins, note)."""
    to_x, from_x = _box_maps(box)
    cache = {}

    def evaluate(t):
        key = tuple(np.round(t, 15))
        if key not in cache:
            o, mg, _ = ev(from_x(np.clip(t, 0.0, 1.0))[None, :])
            cache[key] = (float(o[0]), {k: float(v[0]) for k, v in mg.items()})
        return cache[key]

    # the objective scaled by the grid's best (a best of exactly 0, e.g. no lift-off at all
    # on a smooth road, is scaled by 1: the grid point is then already optimal)
    scale = grid_best if grid_best > 0.0 else 1.0

    def fun(t):
        o = evaluate(t)[0]
        return o / scale if math.isfinite(o) else 1e6

    cons = [
        {"type": "ineq", "fun": (lambda t, name=name: max(evaluate(t)[1][name], -1e3))}
        for name in limits
    ]
    sol = scipy.optimize.minimize(fun, to_x(start), method="SLSQP",
                                  bounds=[(0.0, 1.0)] * len(box), constraints=cons,
                                  options={"maxiter": 200, "ftol": 1e-12,
                                           "eps": 1e-7})  # fmt: skip
    t_best = np.clip(sol.x, 0.0, 1.0)
    o_best, m_best = evaluate(t_best)
    ok = math.isfinite(o_best) and all(v >= -1e-9 for v in m_best.values())
    if not ok or o_best > grid_best:
        t_best = to_x(start)
        o_best, m_best = evaluate(t_best)
        return (
            t_best,
            o_best,
            m_best,
            (f"SLSQP did not improve on the grid ({sol.message}); the best grid point"),
        )
    return t_best, o_best, m_best, f"SLSQP: {sol.message}"


def _current(s, name):
    """The value a field has in effect (an orifice coefficient defaults to R), or None."""
    if name == "compression_damping":
        return float(s.compression_coefficient)
    if name == "rebound_damping":
        return float(s.rebound_coefficient)
    value = getattr(s, name)
    return None if value is None else float(value)


def _bounds(s, over, bounds):
    bounds = {} if bounds is None else dict(bounds)
    unknown = [k for k in bounds if k not in over]
    if unknown:
        raise ParameterError(f"bounds given for {unknown}, which are not in over={over!r}")
    box = []
    for name in over:
        v = _current(s, name)
        if name in bounds:
            pair = bounds[name]
            try:
                lo, hi = pair
            except (TypeError, ValueError):
                raise ParameterError(
                    f"bounds[{name!r}] must be a pair (low, high) in the field's SI unit, got "
                    f"{pair!r}"
                ) from None
            if isinstance(lo, bool) or isinstance(hi, bool):
                raise ParameterError(f"bounds[{name!r}] must be numbers, got {pair!r}")
            try:
                lo, hi = float(lo), float(hi)
            except (TypeError, ValueError):
                raise ParameterError(f"bounds[{name!r}] must be numbers, got {pair!r}") from None
        elif v is None:
            raise ParameterError(
                f"{name} is not set on this strut (no {name.replace('_', ' ')}): give "
                f"bounds[{name!r}] = (low, high) in its SI unit"
            )
        elif name == "friction_force":
            lo, hi = 0.0, max(10.0 * v, 0.05 * s.sprung_mass * s.gravity)
        elif name == "polytropic_index":
            lo, hi = 1.01, 1.67
        else:
            lo, hi = v / 10.0, v * 10.0
        floor = 0.0 if name in ("friction_force", "hydraulic_damping") else 1e-300
        if name == "polytropic_index":
            floor = 1.0 + 1e-12
        if not (math.isfinite(lo) and math.isfinite(hi) and floor <= lo < hi):
            raise ParameterError(
                f"bounds[{name!r}] must be finite with {floor:g} <= low < high, got ({lo}, {hi})"
            )
        box.append((lo, hi))
    return box


def _axis(lo, hi, n):
    return np.linspace(lo, hi, n) if lo <= 0.0 else np.geomspace(lo, hi, n)


def _box_maps(box):
    logs = [lo > 0.0 for lo, _ in box]

    def to_x(values):
        out = []
        for (lo, hi), lg, v in zip(box, logs, values):
            out.append(math.log(v / lo) / math.log(hi / lo) if lg else (v - lo) / (hi - lo))
        return np.array(out)

    def from_x(t):
        out = []
        for (lo, hi), lg, tj in zip(box, logs, t):
            out.append(lo * (hi / lo) ** tj if lg else lo + tj * (hi - lo))
        return np.array(out)

    return to_x, from_x


def _infeasible_message(mesh, obj, margins, over, limits):
    if not np.isfinite(obj).any():
        return (
            f"no design of the {len(mesh)}-point grid over {', '.join(over)} could be "
            "linearized on every road (no real solution or gas volume exhausted); narrow the "
            "bounds"
        )
    parts = []
    for name, limit in limits.items():
        mg = margins[name]
        i = int(np.argmax(mg))
        best = (1.0 - mg[i]) * limit
        at = ", ".join(f"{n} = {v:.4g}" for n, v in zip(over, mesh[i]))
        parts.append(f"{name} = {limit:g}: the lowest value found is {best:.4g} (at {at})")
    return "no design within the bounds satisfies the constraints; " + "; ".join(parts)
