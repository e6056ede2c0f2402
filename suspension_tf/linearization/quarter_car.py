"""Statistical (equivalent) linearization of the hydropneumatic quarter car, Eq. 7–24.

Each nonlinear force is replaced by its mean-square-optimal Gaussian equivalent:

* orifice damping ``R ż2|ż2|`` → ``λ2 ż2`` with ``λ2 = sqrt(8/π) R σ_ż2`` (Eq. 8);
* Coulomb friction ``Ff sign(ż2)`` → ``λ3 ż2`` with ``λ3 = sqrt(2/π) Ff / σ_ż2`` (Eq. 15;
  the energy balance of Eq. 10–14 gives the same coefficient as least squares);
* gas spring → ``k (z2 - m_z2)`` around a mean deflection ``m_z2`` fixed by ``E[F_k] = 0``
  (the static load is already carried by ``p0 A = m2 g``):

  - ``spring="taylor"`` (the paper): ``F_k ≈ k1 z2 + k2 z2²`` (Eq. 18) gives
    ``k = sqrt(k1² - 4 k2² σ_z2²)`` and ``m_z2 = (k - k1) / (2 k2)`` (Eq. 22);
  - ``spring="gaussian"`` (beyond the paper): the full gas law, ``k = E[F_k'(z2)]`` and
    ``E[F_k(z2)] = 0`` for ``z2 ~ N(m_z2, σ_z2²)``, by Gauss–Hermite quadrature.

The variances come from the linear system of Eq. 24 on the road, so (λ, k) is a fixed point,
solved by Newton's method on (log λ, log k) with a finite-difference Jacobian and
backtracking (:mod:`suspension_tf.fixed_point`, the engine that
:func:`~suspension_tf.linearize_batch` runs on arrays: :func:`linearize` is its batch of one).

Gas-volume limit (``spring="gaussian"``): ``F_k`` is infinite at ``A z2 = V0`` and its
singularity ``(V0 - A z2)^-n`` with n > 1 is not integrable, so the true Gaussian expectation
of the gas law diverges for every σ > 0: an "exact" Gaussian linearization must leave the
far tail out. We use an N-node Gauss–Hermite rule (default 20 nodes, reaching 7.62 σ) and
require every node to lie inside the gas volume; the Gaussian probability beyond the limit,
which the rule leaves out, is reported as ``gas_limit_probability``. If a node reaches the
limit, :class:`GasVolumeExhaustedError` is raised.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..errors import ConvergenceError, ParameterError, SuspensionTFWarning, check_positive
from ..linear.metrics import METRIC_UNITS, RMS_NAMES, quantity_lines
from ..linear.quarter_car import QuarterCar
from ..model.suspension import HydropneumaticSuspension
from ..model.vehicle import Vehicle
from ..road.iso8608 import ISO8608Road
from ..road.measured import MeasuredRoad
from .closure import check_closure, check_closure_order, default_spring
from .evaluation import design_columns, evaluate
from .quarter_car_closure import derived_columns, gaussian_only
from .validity import messages, statics, table_outside

__all__ = ["LinearizationResult", "linearize"]

SPRINGS = ("taylor", "gaussian")


@dataclass(frozen=True)
class LinearizationResult:
    """The equivalent linear suspension found by :func:`linearize`.

    Attributes
    ----------
    suspension : HydropneumaticSuspension
    road : ISO8608Road
    spring : str
        ``"taylor"`` or ``"gaussian"``.
    equivalent_damping : float
        λ = λ2 + λ3, N·s/m.
    hydraulic_equivalent_damping : float
        λ2 from the orifice, N·s/m.
    friction_equivalent_damping : float
        λ3 from Coulomb friction, N·s/m.
    equivalent_stiffness : float
        k, N/m.
    mean_deflection : float
        m_z2, m. Negative: the strut rides extended. The Taylor spring stiffens in
        compression (k2 > 0), so a symmetric oscillation would push more than it pulls; the
        mean shifts to extension until the expected spring force is zero again (Section VI).
    deflection_std, velocity_std : float
        σ_z2 (m) and σ_ż2 (m/s) of the equivalent linear system.
    rms : dict
        RMS of the five responses (m/s², m, m/s, m, dimensionless) and of the ISO 2631-1
        Wk-weighted body acceleration ``weighted_body_acceleration`` (m/s²), from the closed
        forms of the equivalent linear system.
    car : QuarterCar
        The equivalent linear quarter car (Eq. 24).
    iterations : int
        Newton iterations taken.
    residual : float
        Largest relative mismatch of (λ, k) with their equations at the returned point.
    converged : bool
    history : tuple
        ``(λ, k, residual)`` of each iterate.
    gas_limit_probability : float
        Gaussian probability that z2 exceeds the gas-volume limit V0/A.
    lift_off_probability : float
        P(relative dynamic load < -1): the fraction of time the tire would leave the road.
    stroke : float or None
        Available stroke from the static position, m (as given to :func:`linearize`).
    bump_stop_rate : float or None
        Expected stop contacts per km (Rice's formula); None without a stroke.
    stroke_exceedance_probability : float or None
        Fraction of time beyond either stop; None without a stroke.
    closure : str
        ``"gaussian"`` (the paper), ``"fitted"`` (``iterations`` and ``history`` are then those
        of its own fixed point, which starts from the Gaussian one) or ``"non-gaussian"`` (the
        derived closure: ``iterations`` are its reference's moves, ``residual`` its moment
        residual relative to the imbalance it corrects, ``history`` the Gaussian start's;
        ``hydraulic_equivalent_damping`` and ``friction_equivalent_damping`` are NaN, the
        regression not being split by force element).
    warnings : tuple of ValidityWarning
        The validity checks this result fails (:mod:`suspension_tf.validity`); each was also
        issued as a :class:`~suspension_tf.SuspensionTFWarning`. Empty in the paper's case.
    damper_mean_force : float or None
        Expected damper force E[F_d], N (non-zero for an asymmetric orifice or a table; None
        for the paper's strut, where it is 0).
    asymmetry_mean_shift : float or None
        The part of ``mean_deflection`` due to that force, m: the mean deflection minus the
        one the spring (and stops) would take without it at the same deflection std.
    bump_stop_contact_fraction, compression_stop_fraction, extension_stop_fraction : float or None
        Fraction of time on either stop, on the compression stop, on the extension stop
        (Gaussian deflection); None without stops.
    bump_stop_mean_force : float or None
        Expected bump-stop force, N; None without stops.
    lift_off_fraction, equivalent_tire_stiffness, tire_mean_deflection : float or None
        With ``tire_contact="unilateral"``: the Gaussian fraction of time off the road, the
        tire's equivalent stiffness kt Φ(α) (N/m) and its mean deflection (m, negative: the
        wheel rides higher); ``tire_deflection`` is then the RMS of the geometric deflection
        w − z1 about its mean and ``relative_dynamic_load`` that of the force the tire
        transmits. None with the paper's bilateral tire.
    regression : dict or None
        ``closure="non-gaussian"``: the strut force's least-squares regression on every state
        of the car and road (keys ``suspension_deflection`` N/m, ``suspension_velocity``
        N·s/m, ``tire_deflection`` N/m, ``sprung_velocity`` N·s/m, ``road_displacement``
        N/m, the states of :data:`~suspension_tf.linearization.quarter_car_closure.STATES`);
        None otherwise.
    order_change, order_mean_change : float or None
        ``closure="non-gaussian"``: the largest relative change of the five RMS values
        (dimensionless), and the change of the mean deflection (m), from the series' order
        below to its last (6 to 8 by default): the closure's own estimate of its truncation
        error (the ``derived-order-change`` warning beyond 2 %); None otherwise.
    closure_order : int or None
        ``closure="non-gaussian"``: the order of the series the result is of (8, 14 where
        the grid-led series continued an order 8 that had not settled, or the
        ``closure_order`` asked for); None otherwise.
    """

    suspension: HydropneumaticSuspension
    road: ISO8608Road
    spring: str
    equivalent_damping: float
    hydraulic_equivalent_damping: float
    friction_equivalent_damping: float
    equivalent_stiffness: float
    mean_deflection: float
    deflection_std: float
    velocity_std: float
    rms: dict
    car: QuarterCar
    iterations: int
    residual: float
    converged: bool
    history: tuple = field(repr=False, default=())
    gas_limit_probability: float = 0.0
    lift_off_probability: float = 0.0
    stroke: float | None = None
    bump_stop_rate: float | None = None
    stroke_exceedance_probability: float | None = None
    warnings: tuple = ()
    closure: str = "gaussian"
    damper_mean_force: float | None = None
    asymmetry_mean_shift: float | None = None
    bump_stop_contact_fraction: float | None = None
    compression_stop_fraction: float | None = None
    extension_stop_fraction: float | None = None
    bump_stop_mean_force: float | None = None
    lift_off_fraction: float | None = None
    equivalent_tire_stiffness: float | None = None
    tire_mean_deflection: float | None = None
    regression: dict | None = None
    order_change: float | None = None
    order_mean_change: float | None = None
    closure_order: int | None = None

    @property
    def system(self):
        """The equivalent linear system (Eq. 24) as a named ``control.StateSpace``."""
        return self.car.state_space()

    @property
    def damping_ratio(self) -> float:
        """ξe = λ / (2 m2 ω0), dimensionless."""
        return self.car.dimensionless.damping_ratio

    @property
    def frequency_ratio(self) -> float:
        """γ = ω0 / ωt, dimensionless."""
        return self.car.dimensionless.frequency_ratio

    @property
    def mass_ratio(self) -> float:
        """μ = m2 / m1, dimensionless."""
        return self.car.dimensionless.mass_ratio

    @property
    def body_frequency(self) -> float:
        """ω0 = sqrt(k / m2), rad/s."""
        return math.sqrt(self.equivalent_stiffness / self.suspension.sprung_mass)

    def _repr_pretty_(self, p, cycle):
        """What Jupyter shows: the equivalent car, the RMS responses and the warnings' codes,
        SI units (``repr`` keeps every field)."""
        how = (f"the series of order {self.closure_order}" if self.closure_order is not None
               else f"{self.iterations} iterations")  # fmt: skip
        head = (f"LinearizationResult ({self.closure} closure, {self.spring} spring; "
                f"{'converged' if self.converged else 'not converged'}, {how})")  # fmt: skip
        car = {"equivalent_stiffness": self.equivalent_stiffness,
               "equivalent_damping": self.equivalent_damping,
               "mean_deflection": self.mean_deflection, "damping_ratio": self.damping_ratio,
               "frequency_ratio": self.frequency_ratio}  # fmt: skip
        units = dict(METRIC_UNITS, equivalent_stiffness="N/m", equivalent_damping="N*s/m",
                     mean_deflection="m", damping_ratio="1", frequency_ratio="1")  # fmt: skip
        codes = ", ".join(w.code for w in self.warnings) or "none"
        off = ("" if self.lift_off_fraction is None  # a unilateral tire's time off the road
               else f"lift_off_fraction {self.lift_off_fraction:.4g}\n")  # fmt: skip
        p.text(f"{head}\n{quantity_lines(car, units)}\nRMS\n{quantity_lines(self.rms)}\n"
               f"{off}warnings: {codes}")  # fmt: skip

    def as_dict(self) -> dict:
        """Plain SI numbers, the keys of ``suspension-tf analyze --json``."""
        out = {
            "equivalent_damping": self.equivalent_damping,
            "equivalent_stiffness": self.equivalent_stiffness,
            "mean_deflection": self.mean_deflection,
            "damping_ratio": self.damping_ratio,
            "frequency_ratio": self.frequency_ratio,
            "mass_ratio": self.mass_ratio,
            "iterations": self.iterations,
            "converged": self.converged,
            "residual": self.residual,
            "rms": dict(self.rms),
            "lift_off_probability": self.lift_off_probability,
            "closure": self.closure,
            "warnings": [{"code": w.code, "message": w.message} for w in self.warnings],
        }
        for name in ("damper_mean_force", "asymmetry_mean_shift", "bump_stop_contact_fraction",
                     "compression_stop_fraction", "extension_stop_fraction",
                     "bump_stop_mean_force", "order_change", "order_mean_change",
                     "closure_order"):  # fmt: skip
            if getattr(self, name) is not None:
                out[name] = getattr(self, name)
        if self.regression is not None:  # the derived closure's force regression, SI
            out["regression"] = dict(self.regression)
        if self.stroke is not None:
            out["stroke"] = self.stroke
            out["bump_stop_rate"] = self.bump_stop_rate
            out["stroke_exceedance_probability"] = self.stroke_exceedance_probability
        return out


def _check_choice(name, value, choices):
    if value not in choices:
        raise ParameterError(f"{name} must be one of {choices}, got {value!r}")


def _check_options(spring, tol, max_iter, quadrature_nodes):
    _check_choice("spring", spring, SPRINGS)
    if not (
        isinstance(quadrature_nodes, (int, np.integer))
        and not isinstance(quadrature_nodes, bool)
        and 2 <= quadrature_nodes <= 200
    ):
        raise ParameterError(
            f"quadrature_nodes must be an int in [2, 200], got {quadrature_nodes!r}"
        )
    if isinstance(tol, bool) or not (isinstance(tol, (int, float)) and 0 < tol < 1):
        raise ParameterError(f"tol must be a number in (0, 1), got {tol!r}")
    if isinstance(max_iter, bool) or not (
        isinstance(max_iter, (int, np.integer)) and 1 <= max_iter <= 10_000
    ):
        raise ParameterError(f"max_iter must be an int in [1, 10000], got {max_iter!r}")


def linearize(
    suspension: HydropneumaticSuspension,
    road: ISO8608Road | None = None,
    spring: str | None = None,
    *,
    tol: float = 1e-10,
    max_iter: int = 50,
    quadrature_nodes: int = 20,
    stroke: float | None = None,
    closure: str = "gaussian",
    method: str = "exact",
    pade_order: int = 10,
    closure_order: int | None = None,
) -> LinearizationResult:
    """Equivalent linear suspension of ``suspension`` on ``road`` (the paper's method).

    A :class:`~suspension_tf.Vehicle` is linearized strut by strut at once
    (:func:`~suspension_tf.linearization.vehicle.linearize_vehicle`, its wheelbase delay by
    ``method`` = ``"exact"`` or ``"pade"`` of ``pade_order``; ``closure="non-gaussian"``:
    the corner closure, each strut from the derived closure of its corner).

    Parameters
    ----------
    suspension : HydropneumaticSuspension
    road : ISO8608Road or MeasuredRoad, optional
        Defaults to ``ISO8608Road("C", speed=20.0)`` (filtered model, ISO convention). On a
        :class:`~suspension_tf.MeasuredRoad` the variances are integrals of the response
        spectra over its measured spectrum (quadrature), not closed forms.
    spring : {"taylor", "gaussian"}, optional
        Two-term Taylor gas spring (the paper) or the full gas law linearized in the Gaussian
        sense. Default: ``"taylor"`` for ``closure="gaussian"`` (the paper's method),
        ``"gaussian"`` (the gas law) for ``closure="fitted"`` or ``"non-gaussian"``. With
        ``closure="non-gaussian"`` it is the law of the model the derived closure closes:
        ``"taylor"`` the car with the Taylor spring, whose Monte Carlo is
        ``simulate(..., spring="taylor")``.
    tol : float, optional
        Relative tolerance on λ and k (the returned point satisfies its equations to it).
    max_iter : int, optional
        Newton iterations allowed.
    quadrature_nodes : int, optional
        Gauss–Hermite nodes for ``spring="gaussian"``.
    stroke : float, optional
        Available stroke from the static position in both directions, m: adds the bump-stop
        contact rate (per km) and the stroke-exceedance probability. Must exceed the
        magnitude of the mean deflection.
    closure : {"gaussian", "fitted", "non-gaussian"}, optional
        ``"gaussian"``: the paper's method (the deflection velocity taken Gaussian).
        ``"fitted"``: coefficients for the velocity's actual, flatter distribution, a
        mean damper force, and the damper force's residual in the body acceleration
        (:mod:`suspension_tf.closure`; semi-empirical, see docs/validation.md).
        ``"non-gaussian"``: the closure derived from the moment equations over the car's
        whole state, nothing fitted (:func:`~suspension_tf.linearization.derived_closure`,
        the quasi-moment series of order 8; docs/theory.md, section 9): any strut, either
        tire; k and λ are then the strut force's regression on z2 and ż2, ``regression``
        its regression on every state, and the RMS values are the closed density's.
    closure_order : int, optional
        ``closure="non-gaussian"`` only: the series' order, an even int in [2, 10]. Default:
        8, continued to the grid-led series of order 14 where 8 has not settled. A lower order
        is a coarser truncation, for a design whose order 8 has no solution (the error says
        which order has); 2 is the Gaussian closure with the gas law.

    Returns
    -------
    LinearizationResult

    Raises
    ------
    NoRealSolutionError
        Taylor spring: the deflection std exceeds k1/(2 k2).
    GasVolumeExhaustedError
        Gaussian spring: the quadrature reaches the gas-volume limit.
    ConvergenceError
        Newton's method did not reach ``tol`` in ``max_iter`` iterations.

    Examples
    --------
    >>> import suspension_tf as st
    >>> res = st.linearize(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"))
    >>> res.converged, res.residual < 1e-10
    (True, True)
    >>> round(res.damping_ratio, 2), round(res.rms["body_acceleration"], 2)  # -, m/s²
    (0.51, 1.25)
    >>> round(res.rms["weighted_body_acceleration"], 2)  # ISO 2631-1 Wk, m/s²
    0.94
    """
    if isinstance(suspension, Vehicle):  # every strut of a vehicle at once
        return _vehicle(suspension, road, spring, tol, max_iter, quadrature_nodes, stroke,
                        closure, method, pade_order, closure_order)  # fmt: skip
    if method != "exact":
        raise ParameterError(
            f"method = {method!r}: a quarter car has no wheelbase delay; method applies to a "
            "Vehicle"
        )
    road, spring, stroke = _checked(suspension, road, spring, tol, max_iter, quadrature_nodes,
                                    stroke, closure)  # fmt: skip
    closure_order = check_closure_order(closure_order, closure)
    s = suspension
    # The scalar call is the batch of one (evaluation.evaluate): one engine, and a batch row
    # equals this result bit for bit. It costs about 0.6 ms, most of it numpy's per-call
    # overhead on arrays of one (some 500 array operations); a float-only copy of the engine
    # would be faster but would be a second implementation to keep equal. For many designs,
    # linearize_batch does 10^5 per second.
    spectrum = road.quadrature_grid() if isinstance(road, MeasuredRoad) else None
    cols, sol, error = evaluate(design_columns(s, road, stroke), None, spring, road.model,
                                road.convention, road.cutoff, tol, max_iter, quadrature_nodes,
                                history=True, closure=closure, table=s.damper_table,
                                spectrum=spectrum)  # fmt: skip
    if error[0] is not None:
        if sol.error[0] is not None:
            sol.raise_for(0)
        raise error[0](cols["error"][0].split(": ", 1)[1])
    row = {name: _plain(col[0]) for name, col in cols.items()}
    # the engine's flags come from the Gaussian solution: their sentences quote its values
    found = _validity_warnings(s, row, road, closure)
    if closure == "non-gaussian":  # the derived closure, from the Gaussian one just solved
        found = tuple(w for w in found if not gaussian_only(w.code, s))
        found += _derived(s, road, row, found, closure_order, spring)
    for w in found:
        warnings.warn(SuspensionTFWarning(str(w)), stacklevel=2)
    return _result(s, road, spring, closure, stroke, row, tuple(sol.history[0]), found)


def _derived(s, road, row, found, order=None, spring="gaussian"):
    """Overwrite ``row`` with the derived closure's columns (the series of ``order``, None:
    the default); its own validity warnings. A failure outside the validated box says where
    the design lies."""
    try:
        row.update(derived_columns(s, road, order, spring))
    except ConvergenceError as err:
        outside = [w for w in found if w.code == "outside-validated-domain"]
        if not outside:
            raise
        raise ConvergenceError(f"{err} - {outside[0].message}") from None
    return tuple(messages(row.pop("derived_warnings"), row))


def _vehicle(vehicle, road, spring, tol, max_iter, nodes, stroke, closure, method, pade_order,
             closure_order):  # fmt: skip
    """:func:`~.vehicle.linearize_vehicle`, refusing the quarter car's own options."""
    from .vehicle import linearize_vehicle

    if stroke is not None:
        raise ParameterError(
            f"stroke = {stroke!r} does not apply to a Vehicle (bump stops are fields of each Strut)"
        )
    options = dict(tol=tol, max_iter=max_iter, quadrature_nodes=nodes, method=method,
                   pade_order=pade_order, closure=closure, closure_order=closure_order)  # fmt: skip
    return linearize_vehicle(vehicle, road, spring, **options)


def _checked(suspension, road, spring, tol, max_iter, quadrature_nodes, stroke, closure):
    """The inputs of :func:`linearize`, checked: (road, spring, stroke) with the defaults."""
    if road is None:
        road = ISO8608Road("C", speed=20.0)
    if not isinstance(suspension, HydropneumaticSuspension):
        raise ParameterError(
            f"suspension must be a HydropneumaticSuspension, got {type(suspension).__name__}"
        )
    if not isinstance(road, (ISO8608Road, MeasuredRoad)):
        raise ParameterError(
            f"road must be an ISO8608Road or a MeasuredRoad, got {type(road).__name__}"
        )
    check_closure(closure)
    if isinstance(road, MeasuredRoad) and closure != "gaussian":
        raise ParameterError(
            f"closure={closure!r} needs a rational road spectrum (an ISO8608Road); on a "
            "MeasuredRoad use closure='gaussian'"
        )
    spring = default_spring(spring, closure)
    _check_options(spring, tol, max_iter, quadrature_nodes)
    if stroke is not None:
        stroke = check_positive("stroke", stroke, "m")
    return road, spring, stroke


def _validity_warnings(s, row, road, closure="gaussian"):
    """The validity warnings of a solved design, with the values their sentences quote."""
    taylor_limit = s.gas_volume / ((s.polytropic_index + 1.0) * s.piston_area)
    values = dict(row, gas_limit=s.gas_limit_deflection, taylor_limit=taylor_limit,
                  closure=closure, compression_coefficient=s.compression_coefficient,
                  rebound_coefficient=s.rebound_coefficient)  # fmt: skip
    values.update(statics(s.unsprung_mass, s.sprung_mass, s.tire_stiffness, s.gravity,
                          s.piston_area, road.speed))  # fmt: skip
    if s.damper_table is not None:
        values.update(table_low=s.damper_table.velocity[0], table_high=s.damper_table.velocity[-1],
                      table_outside_fraction=float(table_outside(s.damper_table,
                                                                 row["velocity_std"])))  # fmt: skip
    return tuple(messages([c for c in row["warnings"].split(";") if c], values))


def _result(s, road, spring, closure, stroke, row, history, found):
    """The :class:`LinearizationResult` of a solved design's row of columns."""
    lam, k = row["equivalent_damping"], row["equivalent_stiffness"]
    m, sz = row["mean_deflection"], row["deflection_std"]
    car = QuarterCar(sprung_mass=s.sprung_mass, unsprung_mass=s.unsprung_mass,
                     tire_stiffness=row.get("equivalent_tire_stiffness", s.tire_stiffness),
                     stiffness=k, damping=lam,
                     gravity=s.gravity, tire_damping=s.tire_damping)  # fmt: skip
    tail = 0.5 * math.erfc(min((s.gas_limit_deflection - m) / (sz * math.sqrt(2.0)), 1e300))
    optional = ("bump_stop_rate", "stroke_exceedance_probability", "damper_mean_force",
                "asymmetry_mean_shift", "bump_stop_contact_fraction", "compression_stop_fraction",
                "extension_stop_fraction", "bump_stop_mean_force", "lift_off_fraction",
                "equivalent_tire_stiffness", "tire_mean_deflection", "regression",
                "order_change", "order_mean_change")  # fmt: skip
    order = row.get("closure_order")
    return LinearizationResult(
        suspension=s,
        road=road,
        spring=spring,
        equivalent_damping=lam,
        hydraulic_equivalent_damping=row["hydraulic_equivalent_damping"],
        friction_equivalent_damping=row["friction_equivalent_damping"],
        equivalent_stiffness=k,
        mean_deflection=m,
        deflection_std=sz,
        velocity_std=row["velocity_std"],
        rms={name: row[name] for name in RMS_NAMES},
        car=car,
        iterations=row["iterations"],
        residual=row["residual"],
        converged=True,
        history=history,
        gas_limit_probability=tail,
        lift_off_probability=row["lift_off_probability"],
        stroke=stroke,
        warnings=found,
        closure=closure,
        closure_order=None if order is None or math.isnan(order) else int(order),
        **{name: _none_if_nan(row.get(name)) for name in optional},
    )


def _none_if_nan(v):
    """None for a missing optional value (a NaN column: no lower order to compare with)."""
    return None if isinstance(v, float) and math.isnan(v) else v


def _plain(v):
    return v.item() if isinstance(v, np.generic) else v
