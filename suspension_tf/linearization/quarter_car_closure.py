"""The quarter car closed over its whole state: a closure derived, not fitted.

The nonlinear quarter car on an ISO 8608 road is the Itô diffusion (states in this order)

    x = (z2, ż2, zt, żs, zr)      z2 = zu − zs, zt = zr − zu the tire deflection, zr the road
    ż2 = (kt zt + f_t(zt) − F(z2, ż2)) / m1 − F(z2, ż2) / m2
    żt = −a zr − żs − ż2 + σ ξ,   z̈s = F(z2, ż2) / m2,   żr = −a zr + σ ξ

with F the whole strut force beyond the static load (gas law, stops, orifice, table,
friction), f_t the unilateral tire's clip max(kt zt, −(m1 + m2) g) − kt zt (zero for the
bilateral tire), a = 2π n0 v and σ² the road's velocity intensity (on the white road model the
road state drops out, a = 0). Two closures of its moment equations E[𝓛 φ] = 0 are offered,
nothing fitted in either (docs/theory.md, section 9):

* ``method="quasi-moment"`` (the default):
  :func:`~suspension_tf.linearization.quasi_moment.quasi_moment_closure`, the Gram–Charlier
  series about the density's own Gaussian part with every quasi-moment above order 8
  neglected (degree ≤ 2 in zt, żs and zr, which the forces do not depend on): one linear solve
  per move of the reference, continued from the orders 4 and 6;
* ``method="maximum-entropy"``:
  :func:`~suspension_tf.linearization.moment_closure.maximum_entropy_closure`, the density
  ∝ exp(−Σ λ_α x^α) over every monomial of degree ≤ 4 in all five states, by Newton's method.

Either way the strut's states go on a trapezoid grid (and the tire deflection too when the
tire lifts off the road); the series integrates the other states exactly, maximum entropy by
Gauss–Hermite quadrature. The series is what ``linearize(..., closure="non-gaussian")`` and
``linearize_batch(..., closure="non-gaussian")`` run (:func:`derived_columns`,
:func:`derived_rows`).

The outputs are the density's own: the RMS of z2, ż2 and zt, the body acceleration from the
exact identity m2 z̈s = F (its variance E[F²] − E[F]², not a linear part plus a residual), the
transmitted tire force and the time off the road. The Wk-weighted body acceleration needs a
spectrum, which a stationary density does not give: it is the equivalent linear car's (the
force regressed on every state, A + B Cᵀ, whose Lyapunov covariance is the density's), with
the residual force's variance spread like the linear part's (docs/theory.md, section 9).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.special

from .._threads import one_blas_thread
from ..errors import ConvergenceError, ParameterError
from ..linear.metrics import METRIC_UNITS, lift_off_probability, quantity_lines
from ..linear.weighting import weighting_matrices
from ..road.iso8608 import ISO8608Road
from .evaluation import design_columns, evaluate
from .moment_closure import MomentClosureResult, maximum_entropy_closure, monomials
from .quasi_moment import quasi_moment_closure
from .validity import THRESHOLDS

__all__ = ["DerivedClosureResult", "derived_closure", "derived_columns", "derived_rows"]

EDGE_TOLERANCE = 1e-3
"""Largest density at the grid's edge (7 reference standard deviations), relative to the peak,
that the car's closure accepts: its solutions can have heavier tails than a Gaussian in the
grid's directions, and their moments do not move when the grid is widened."""

METHODS = ("quasi-moment", "maximum-entropy")
"""The closures ``derived_closure`` offers: the Gram–Charlier series with the quasi-moments
above its order neglected (a linear solve per reference), or the maximum-entropy density
(Newton on its exponent)."""

FAMILIES = ("auto", "full", "hermite-2")
"""The exponent families ``derived_closure`` accepts (``"auto"``: full, then hermite-2)."""

SPRINGS = ("gaussian", "taylor")
"""The gas spring's laws the derived closure takes (``spring`` of :func:`derived_closure`)."""

DEFAULT_ORDER = 8
"""The series' order by default."""

TIRE_DEGREE = 4
"""With the tire deflection off the grid (two grid states), the series carries it to degree 4
(``lead_degree`` of :func:`~suspension_tf.linearization.quasi_moment.quasi_moment_closure`:
at most 2 of that in żs and zr, up to total degree 6), the other Hermite states to 2. The
section `degree` of docs/derived-closure.md measures it on the real struts and the paper's
truck (bump stops at 1.5-2 σz apart): at degree 2 the tire deflection's RMS came out 0.08-2.04 %
low, the most with an asymmetric orifice; at 4 it is within -0.51 to +0.68 %, and every
Hermite state at degree 4 moves no RMS value by more than 0.21 % from there. At degree 2 the
series also had no solution at order 6 on three development designs (class D, heavy
friction), which it has now. With the tire deflection on the grid it has the full order
already."""

GRID_LED_ORDER = 14
"""Where the default order has not settled (``derived-order-change``), the series is continued
from its fixed point to the grid-led series of this order: every term of order 8, and the
terms with j Hermite factors (j ≤ 2) up to degree 14 − 2 j, so that it goes furthest in the
grid states, where the force acts (``base`` of
:func:`~suspension_tf.linearization.quasi_moment.quasi_moment_closure`). It is kept where it
solves and its largest RMS change from its order below (12) is smaller than order 8's from 6:
docs/derived-closure.md, section `led`, chose the degrees and that rule on the development
sets (docs/theory.md, section 9)."""

GRID_LED_MOVES = 40
"""The reference moves each order of the grid-led continuation is given (the series' own
``max_iter`` where that is lower). On the development sets every grid-led series that was kept
settled in at most 29 moves per order (order 12 on development design 14); the attempts that
went on longer, to 85 moves or to the 100 allowed, all ended unsolved or not kept, and took
most of their design's time (2-4 s on lift-off designs 13 and 19)."""

INTERMEDIATE_TOL = 1e-2
"""The reference's tolerance at the series' intermediate orders below the one just under the
last (order 4 by default): they only bring it near the next order's fixed point (a looser or
tighter value changes no RMS of docs/derived-closure.md by 0.01 %, measured on the development
grid and the paper's truck). The order just below the last is solved to the full tolerance: its
outputs are compared with the last order's (``DerivedClosureResult.order_change``)."""

LIFT_OFF_NEGLIGIBLE = 1e-6
"""Time off the road, by the reference Gaussian, below which a unilateral tire's deflection goes
on Gauss–Hermite nodes like the bilateral tire's (its clip then moves the moments by about that
much); above it, on the trapezoid grid."""

BAR_RESPONSES = ("body_acceleration", "suspension_deflection", "suspension_velocity",
                 "tire_deflection", "relative_dynamic_load")  # fmt: skip
"""The responses of the accuracy bar (docs/derived-closure.md): every RMS within 2 %."""

STATES = ("suspension_deflection", "suspension_velocity", "tire_deflection",
          "sprung_velocity", "road_displacement")  # fmt: skip


@dataclass(frozen=True)
class DerivedClosureResult:
    """Stationary statistics of the nonlinear quarter car by the derived closure.

    Attributes
    ----------
    rms : dict
        ``body_acceleration`` (m/s²), ``suspension_deflection`` (m), ``suspension_velocity``
        (m/s), ``tire_deflection`` (m), ``relative_dynamic_load`` (dimensionless) and
        ``weighted_body_acceleration`` (m/s², ISO 2631-1 Wk): standard deviations about the
        means.
    mean_deflection : float
        E[z2], m (positive in compression).
    lift_off_fraction : float
        Share of the time the tire force is zero (0 for the bilateral tire); with the tire
        deflection on Gauss–Hermite nodes (``grid_states = 2``), the Gaussian closure's.
    regression : ndarray (5,) or (4,)
        The strut force's least-squares regression on the states (:data:`STATES`), N per unit.
    family : str
        The family that solved: ``"full"`` (every monomial of degree ≤ 4), ``"hermite-2"``
        (degree ≤ 2 in the Gauss–Hermite states; the series), ``"grid-led"`` (the series of
        :data:`GRID_LED_ORDER`, where the default order had not settled), or ``"gaussian"``
        (maximum entropy of order 2).
    method : str
        ``"quasi-moment"`` or ``"maximum-entropy"``.
    moments : MomentClosureResult
        The closure itself (its density, residual and iterations; for the series a
        :class:`~suspension_tf.linearization.quasi_moment.QuasiMomentResult`).
    order : int or None
        The series' order (8 by default); None for maximum entropy.
    compared_order : int or None
        The lower order the series was continued from, whose outputs ``order_change`` and
        ``mean_change`` compare (6 by default); None where there is none (order 4, maximum
        entropy).
    order_change : dict or None
        Per key of ``rms``, the relative change from ``compared_order`` to ``order``
        (``rms[name] / rms_lower[name] − 1``): the series' own estimate of its truncation
        error, measured on no Monte Carlo (docs/derived-closure.md compares it with the
        actual error).
    mean_change : float or None
        ``mean_deflection`` minus the lower order's, m.
    gas_tail_share : float or None
        The share of E[F²] (the strut force's second moment beyond the static load, which
        gives the body acceleration) that comes from deflections beyond half the gas limit,
        z2 > V0/(2A); None for a strut without a gas law's limit. Near V0/A the true density
        vanishes (the gas spring's potential diverges there), a truncated series' tail does
        not, and the force there is large: where this share is not small the body
        acceleration is the tail's (``derived-gas-tail``).
    """

    rms: dict
    mean_deflection: float
    lift_off_fraction: float
    regression: np.ndarray
    family: str
    method: str
    moments: MomentClosureResult
    order: int | None = None
    compared_order: int | None = None
    order_change: dict | None = None
    mean_change: float | None = None
    gas_tail_share: float | None = None

    def _repr_pretty_(self, p, cycle):
        """What Jupyter shows: the series, its own error estimate, the RMS responses, the
        mean deflection and the strut force's regression, SI units (``repr`` keeps every
        field, the closure's density among them)."""
        order = "" if self.order is None else f" of order {self.order}"
        head = f"DerivedClosureResult ({self.method}{order}, family {self.family}"
        if self.largest_order_change is not None:
            head += (f"; RMS moved up to {100 * self.largest_order_change:.2g} % from order "
                     f"{self.compared_order}")  # fmt: skip
        units = ("N/m", "N*s/m", "N/m", "N*s/m", "N/m")  # of STATES, in order
        regression = {name: f"{v:10.4g} {u}" for name, v, u in zip(STATES, self.regression,
                                                                      units)}  # fmt: skip
        values = dict(self.rms, mean_deflection=self.mean_deflection,
                      lift_off_fraction=self.lift_off_fraction)  # fmt: skip
        units_of = dict(METRIC_UNITS, mean_deflection="m")
        p.text(f"{head})\n{quantity_lines(values, units_of)}\nthe strut force's regression "
               f"on each state\n{quantity_lines(regression, {})}")  # fmt: skip

    @property
    def largest_order_change(self) -> float | None:
        """max |order_change| over the five responses of the accuracy bar (body
        acceleration, deflection, its velocity, tire deflection, dynamic load); None where
        there is no lower order.

        Examples
        --------
        >>> import suspension_tf as st
        >>> r = derived_closure(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"))
        >>> r.compared_order, r.order, r.largest_order_change < 0.02
        (6, 8, True)
        """
        if self.order_change is None:
            return None
        return max(abs(self.order_change[name]) for name in BAR_RESPONSES)


def derived_closure(suspension, road, *, method: str = "quasi-moment", order: int | None = None,
                    nodes: int | None = None, hermite_nodes: int | None = None,
                    width: float = 7.0, tol: float | None = None, max_iter: int | None = None,
                    family: str = "auto", grid_states: int | None = None,
                    tire_degree: int | None = None, spring: str = "gaussian",
                    ) -> DerivedClosureResult:  # fmt: skip
    """Close the nonlinear quarter car on an ISO 8608 road over its whole state.

    Parameters
    ----------
    suspension : HydropneumaticSuspension
        Any strut (gas law, asymmetric orifice, damper table, friction, bump stops), either
        ``tire_contact``, and a damped tire (``tire_damping`` > 0, bilateral: its force
        ct żt takes the road's white velocity straight to the wheel, a noise on ż2; the
        relative dynamic load is then the elastic part kt zt, as in the Gaussian
        linearization, docs/theory.md section 7).
    road : ISO8608Road
        The road, filtered or white model (one-sided ISO 8608 displacement PSD).
    method : {"quasi-moment", "maximum-entropy"}, optional
        The closure (:data:`METHODS`; module docstring).
    order : int, optional
        The series' order (≥ 2; default :data:`DEFAULT_ORDER`, 8) or the exponent's degree
        (2 or 4, default 4); 2 is the Gaussian closure with the gas law either way.
    nodes : int, optional
        Trapezoid nodes per grid state (default 41; 27 for maximum entropy with three grid
        states).
    hermite_nodes : int, optional
        Maximum entropy only: Gauss–Hermite nodes per other state (default 5). The series
        integrates those states exactly and refuses the argument.
    grid_states : {2, 3}, optional
        States on the trapezoid grid: the deflection and its velocity (2), and the tire
        deflection too (3). The grid sees the density's tails, the Gauss–Hermite nodes only
        near the middle; a unilateral tire's clip acts only where the grid reaches. Default: 3
        for a unilateral tire that the reference Gaussian lifts off the road for more than
        :data:`LIFT_OFF_NEGLIGIBLE` of the time, else 2.
    tire_degree : int, optional
        The series only, with the tire deflection off the grid (two grid states): its degree
        there (≥ 2, default :data:`TIRE_DEGREE`, 4; 2 keeps it at the other Hermite states'
        degree). With three grid states it has the full order and the argument has no effect.
    width : float, optional
        Half-width of the grid in standard deviations of the Gaussian closure.
    spring : {"gaussian", "taylor"}, optional
        The gas spring's law in the model that is closed: ``"gaussian"`` (the default) the
        exact gas law (named as ``linearize``'s ``spring``, whose Gaussian linearization of
        it is the reference), ``"taylor"`` the paper's two-term Taylor spring
        k1 z2 + k2 z2² (Eq. 17; ``simulate(..., spring="taylor")`` is its Monte Carlo), with
        the Gaussian linearization of that spring as the reference. The Taylor spring has no
        gas limit, but its force falls again beyond z2 = −k1/(2 k2) in extension; the
        Gaussian reference refuses a design whose deflection's standard deviation exceeds
        k1/(2 k2).
    tol, max_iter : float, int, optional
        The series: the tolerance on the reference's move (relative, default 1e-5) and the
        moves allowed (100: shortened moves where the full ones do not contract, as
        :data:`~suspension_tf.linearization.quasi_moment.MIN_STEP` says, can need that many).
        Maximum entropy: Newton's tolerance on the moment residual (1e-10)
        and its iterations (60).
    family : {"auto", "full", "hermite-2"}, optional
        Maximum entropy only: the exponent's monomials (``"auto"``: full, then hermite-2).

    Returns
    -------
    DerivedClosureResult

    Raises
    ------
    ParameterError
        A road without a rational spectrum, an unknown method, family or spring, a
        ``tire_degree`` below 2 or given to maximum entropy.
    GasVolumeExhaustedError
        The Gaussian linearization (the closure's reference) finds the gas volume exhausted.
    ConvergenceError
        The series' reference did not settle, or its covariance is not positive definite
        (the truncated series has no stationary solution of that order: on the sets measured,
        only where the wheel leaves the road often, docs/derived-closure.md); maximum entropy:
        no confined solution of this order, or Newton stalled (with the wheel off the road,
        the message says how often).

    Examples
    --------
    >>> import suspension_tf as st
    >>> s, road = st.HydropneumaticSuspension.paper(), st.ISO8608Road("C", speed=20.0)
    >>> r = derived_closure(s, road)
    >>> round(r.rms["suspension_deflection"] * 1e3, 2)  # mm; Monte Carlo 8.37 ± 0.01 (below)
    8.36
    >>> r = derived_closure(s, road, method="maximum-entropy")
    >>> round(r.rms["suspension_deflection"] * 1e3, 2)
    8.46

    The Monte Carlo is design 0 of docs/validation_grid.json (128 runs × 300 s); the paper's
    Gaussian linearization gives 7.9 mm there.
    """
    # BLAS on one thread: its spinning workers slowed the series' solves 2.5-3x on two cores
    with one_blas_thread():
        return _derived_closure(suspension, road, method, order, nodes, hermite_nodes, width,
                                tol, max_iter, family, grid_states, tire_degree,
                                spring)  # fmt: skip


def _derived_closure(s, road, method, order, nodes, hermite_nodes, width, tol, max_iter, family,
                     grid_states, tire_degree, spring="gaussian"):  # fmt: skip
    _check_inputs(s, road, family, method, tire_degree, spring)
    unilateral = s.tire_contact == "unilateral"
    a, b, _, g = _system(s, road, unilateral, spring)
    reference = _reference(s, road, a, b, g, spring)
    k = _grid_states(s, unilateral, grid_states, reference)
    # the clip acts in the closure only where zt is on the grid
    system = _system(s, road, unilateral and k == 3, spring)
    nodes = _default_nodes(method, k) if nodes is None else nodes
    if method == "quasi-moment":
        if hermite_nodes is not None:
            raise ParameterError(
                f"hermite_nodes = {hermite_nodes!r} is for method='maximum-entropy': the series "
                "integrates the states off the grid exactly"
            )
        lead = TIRE_DEGREE if tire_degree is None else tire_degree
        kw = dict(nodes=nodes, width=width, grid_states=k, hermite_degree=2,
                  lead_degree=lead if k == 2 else None, breaks=_breaks(s.strut, k),
                  ridges=_ridges(s, system[0].shape[0]) if unilateral and k == 3 else None,
                  tol=1e-5 if tol is None else tol,
                  max_iter=100 if max_iter is None else max_iter)  # fmt: skip
        try:
            res, lower = _quasi_moment(system, reference, order, kw)
        except ConvergenceError as err:
            lift = _gaussian_lift_off(s, reference) if unilateral else 0.0
            if lift <= THRESHOLDS["derived-lift-off"]:
                raise
            why = (f"{err}; the Gaussian closure puts the wheel off the road {lift:.2g} of the "
                   "time, where the series often has no solution: in flight the strut extends "
                   "at its terminal velocity, a ridge of the density (docs/derived-closure.md, "
                   "section `flights`)")  # fmt: skip
            raise _with_lower(ConvergenceError(why), getattr(err, "lower_order", None)) from None
        used, gauss = "hermite-2", reference
    else:
        kw = dict(nodes=nodes, width=width, tol=1e-10 if tol is None else tol,
                  max_iter=60 if max_iter is None else max_iter, grid_states=k,
                  hermite_nodes=5 if hermite_nodes is None else hermite_nodes)  # fmt: skip
        res, used, gauss = _maximum_entropy(s, system, reference, 4 if order is None else order,
                                            family, kw)  # fmt: skip
    out = _outputs(s, road, system, res, unilateral and k == 3, used, method)
    if method == "quasi-moment":

        def outputs(r, family=used):
            return _outputs(s, road, system, r, unilateral and k == 3, family, method)

        out = _compared(out, lower, outputs)
        if order is None and _unsettled(out):
            out = _grid_led(system, res, kw, out, outputs)
    if unilateral and k == 2:  # the clip is not on the grid: the Gaussian closure's share
        out = dataclasses.replace(out, lift_off_fraction=_gaussian_lift_off(s, gauss))
    return out


def _unsettled(out):
    change = out.largest_order_change
    return change is not None and not_settled(change, out.mean_change,
                                              out.rms["suspension_deflection"])  # fmt: skip


def _grid_led(system, res, kw, out, outputs):
    """``out`` (the default order, not settled) or the grid-led series of
    :data:`GRID_LED_ORDER` continued from its fixed point ``res``, where that solves and its
    largest RMS change from its order below is the smaller."""
    a, b, force, g = system
    reference, solved = (res.mean, res.covariance), []
    kw = dict(kw, max_iter=min(kw["max_iter"], GRID_LED_MOVES))
    try:
        # the order below the last first, from order 8's fixed point: it is what the last is
        # compared with, so without it the series is not continued
        for n in (GRID_LED_ORDER - 2, GRID_LED_ORDER):
            solved.append(quasi_moment_closure(a, b, force, g, order=n, reference=reference,
                                               identities=_exact_identities,
                                               base=DEFAULT_ORDER, **kw))  # fmt: skip
            reference = (solved[-1].mean, solved[-1].covariance)
        lower, top = solved
        led = _compared(outputs(top, "grid-led"), lower, outputs)
    except ConvergenceError:
        return out
    if led.order_change is None or led.largest_order_change >= out.largest_order_change:
        return out
    return led


def _compared(out, lower, outputs):
    """``out`` with its series order and the change of its outputs from the lower order's
    solution ``lower`` (None: nothing to compare)."""
    order = _series_order(out.moments)
    if lower is None:
        return dataclasses.replace(out, order=order)
    low = outputs(lower)
    change = {name: out.rms[name] / low.rms[name] - 1.0 for name in out.rms}
    return dataclasses.replace(out, order=order, compared_order=_series_order(lower),
                               order_change=change,
                               mean_change=out.mean_deflection - low.mean_deflection)  # fmt: skip


def _series_order(res):
    return max(sum(beta) for beta in res.exponents)


def _default_nodes(method, k):
    """Nodes per grid state: 41; 27 with three grid states. For the series the grid's rule is
    then split at the strut's kinks and the tire's clip integrated along zt (``breaks``,
    ``ridges``), and its outputs at 27, 41 and 55 nodes agree to the printed 0.01 % on the
    paper's truck on class E (docs/derived-closure.md, section `quadrature`); on the uniform rule 27
    had no solution on the paper's truck on class E at 20 m/s. Maximum entropy's
    Gauss–Hermite nodes multiply the grid."""
    return 27 if k == 3 else 41


def _maximum_entropy(s, system, reference, order, family, kw):
    """(result, family, Gaussian closure): the order-2 closure on the same grid, then the
    families tried in turn from it; with the wheel off the road the error says how often."""
    a, b, force, g = system
    gauss = maximum_entropy_closure(a, b, force, g, order=2, reference=reference, **kw)
    tried = ("full", "hermite-2") if family == "auto" else (family,)
    for j, fam in enumerate(tried if order > 2 else ()):
        try:
            res = maximum_entropy_closure(a, b, force, g, order=order,
                                          reference=_exact_identities(gauss.mean,
                                                                      gauss.covariance),
                                          exponents=_family(fam, a.shape[0], kw["grid_states"],
                                                            order),
                                          edge_tolerance=EDGE_TOLERANCE, **kw)  # fmt: skip
        except ConvergenceError as err:
            if j < len(tried) - 1:
                continue
            lift = _lift_off(s, gauss) if s.tire_contact == "unilateral" else 0.0
            if lift > LIFT_OFF_NEGLIGIBLE:
                raise ConvergenceError(
                    f"{err} - with the wheel off the road ({lift:.2g} of the time "
                    "by the Gaussian closure) the order-4 closure has not been found to converge "
                    "(docs/theory.md, section 9); order=2 gives the Gaussian closure"
                ) from None
            raise
        return res, fam, gauss
    return gauss, "gaussian", gauss


def _quasi_moment(system, reference, order, kw):
    """(result, lower): the series of the given order (default :data:`DEFAULT_ORDER`),
    continued from the fixed points of the even orders below it (4, 6, …): about the Gaussian
    alone the higher orders can start too far from their fixed point to reach it. An
    intermediate order that does not settle is stepped over; the last one's error is the
    closure's. ``lower`` is the last intermediate order that solved (None if none did), to the
    full tolerance (its outputs are compared with the result's)."""
    a, b, force, g = system
    last = DEFAULT_ORDER if order is None else order
    steps = [n for n in range(4, last, 2)] + [last]
    lower, loose_order = None, None
    for n in steps:
        # an intermediate order only has to bring the reference near the next one's fixed
        # point, except the one just below, whose outputs are the truncation's estimate
        final = n == last
        loose = n < last - 2
        step = dict(kw, tol=max(kw["tol"], INTERMEDIATE_TOL)) if loose else kw
        try:
            res = quasi_moment_closure(a, b, force, g, order=n, reference=reference,
                                       identities=_exact_identities, **step)  # fmt: skip
        except ConvergenceError as err:
            if n < last:
                continue
            if lower is None or loose_order is not None:
                raise
            low = _series_order(lower)
            why = (f"{err}; order {low} has a solution, a coarser truncation "
                   f"(derived_closure(..., order={low}); docs/derived-closure.md, section "
                   "`unsolved`)")  # fmt: skip
            raise _with_lower(ConvergenceError(why), low) from None
        if final:
            return res, _tightened(system, lower, loose_order, kw)
        lower, loose_order = res, (n if loose else None)
        reference = (res.mean, res.covariance)


def _with_lower(err, order):
    """``err`` carrying ``lower_order``: the lower series order that solved (None: none did),
    which :func:`derived_columns` tries before it offers it to ``linearize``."""
    err.lower_order = order
    return err


def _tightened(system, lower, loose_order, kw):
    """``lower`` solved to the full tolerance from where it stopped, if it was solved loosely
    (the order just below the last had no solution); unchanged if it already was, or if the
    tightened solve fails (then the loose one is compared, the closest there is)."""
    if lower is None or loose_order is None:
        return lower
    a, b, force, g = system
    try:
        return quasi_moment_closure(a, b, force, g, order=loose_order,
                                    reference=(lower.mean, lower.covariance),
                                    identities=_exact_identities, **kw)  # fmt: skip
    except ConvergenceError:
        return lower


def _check_inputs(s, road, family, method, tire_degree=None, spring="gaussian"):
    """A ParameterError that names the input the closure cannot take, before any work."""
    if spring not in SPRINGS:
        raise ParameterError(
            f"spring must be one of {SPRINGS} (the exact gas law, or the paper's two-term "
            f"Taylor spring), got {spring!r}"
        )
    if not isinstance(road, ISO8608Road):
        raise ParameterError(
            f"the derived closure needs an ISO8608Road (a rational spectrum), got "
            f"{type(road).__name__}"
        )
    if family not in FAMILIES:
        raise ParameterError(f"family must be one of {FAMILIES}, got {family!r}")
    if method not in METHODS:
        raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
    if tire_degree is not None and method != "quasi-moment":
        raise ParameterError(
            f"tire_degree = {tire_degree!r} is for method='quasi-moment': maximum entropy "
            "has no Hermite degrees"
        )
    if tire_degree is not None and not (isinstance(tire_degree, int) and tire_degree >= 2):
        raise ParameterError(f"tire_degree must be an integer >= 2, got {tire_degree!r}")


def _grid_states(s, unilateral, grid_states, reference):
    """2 or 3 grid states: 3 by default only where the reference Gaussian lifts the wheel off
    the road for more than :data:`LIFT_OFF_NEGLIGIBLE` of the time (the clip then matters and
    needs zt on the grid, whose tails it also sees)."""
    if grid_states is None:
        lifts = unilateral and _gaussian_lift_off(s, reference) > LIFT_OFF_NEGLIGIBLE
        return 3 if lifts else 2
    if grid_states not in (2, 3):
        raise ParameterError(f"grid_states must be 2 or 3, got {grid_states!r}")
    return grid_states


def _gaussian_lift_off(s, gaussian):
    """P(kt zt < −(m1 + m2) g) under a Gaussian (mean, covariance) or a closure's."""
    mean, cov = (gaussian.mean, gaussian.covariance) if hasattr(gaussian, "mean") else gaussian
    weight = (s.unsprung_mass + s.sprung_mass) * s.gravity
    sd = math.sqrt(cov[2, 2])
    return float(scipy.special.ndtr((-weight / s.tire_stiffness - mean[2]) / sd))


def _breaks(strut, k):
    """Per grid state, where the strut's force is not smooth: the bump stops' contacts in z2;
    in ż2 the damper's change of law at 0 (friction's jump, the orifice's two branches) and a
    damper table's rows. The series' grid is split there (``breaks`` of
    :func:`~suspension_tf.linearization.quasi_moment.quasi_moment_closure`): a stop's kink
    between uniform nodes moved the mean deflection by up to 16 % of Monte Carlo's between 41
    and 161 nodes (docs/derived-closure.md, section `breaks`). The tire's clip, in zt, is
    oblique to the grid's coordinates: it is integrated along zt instead (:func:`_ridges`)."""
    stops = [c for c in (strut.bump_stop_compression,
                         None if strut.bump_stop_extension is None
                         else -strut.bump_stop_extension) if c is not None]  # fmt: skip
    table = () if strut.damper_table is None else strut.damper_table.velocity
    velocity = sorted({0.0, *table})
    return [stops, velocity] + [[]] * (k - 2)


def _ridges(s, d):
    """The tire's clip (−W − kt zt)₊ as a ridge of zt (``ridges`` of
    :func:`~suspension_tf.linearization.quasi_moment.quasi_moment_closure`): its kink is
    oblique to the grid, so its terms in the moment equations are integrated along zt."""
    weight = (s.unsprung_mass + s.sprung_mass) * s.gravity
    kt = s.tire_stiffness
    ell = np.zeros(d)
    ell[2] = 1.0
    return [None, (ell, lambda z: np.maximum(-weight - kt * z, 0.0), [-weight / kt])]


def _exact_identities(mean, cov):
    """The Gaussian closure's mean and covariance with E[ż2] = 0 and E[z2 ż2] = 0 made exact
    (both hold in any stationary state): ż2 is then a function of its own grid coordinate
    alone (the Cholesky factor's S[1, 0] = 0 exactly), so that the grid can be split at
    ż2 = 0, where friction's sign(ż2) jumps (:func:`_breaks`); a correlation of 1e-13 would
    make the jump oblique to the grid, which cannot be split along it."""
    mean, cov = mean.copy(), cov.copy()
    mean[1] = 0.0
    cov[0, 1] = cov[1, 0] = 0.0
    return mean, cov


def _lift_off(s, res):
    """Share of the closed density's mass where the tire would pull (kt zt < −(m1 + m2) g)."""
    weight = (s.unsprung_mass + s.sprung_mass) * s.gravity
    level = -weight / s.tire_stiffness
    if hasattr(res, "expect_linear"):  # the series, zt on its grid: exact in closed form
        return res.expect_linear(_tire_deflection(res), lambda z: (z < level).astype(float),
                                 [level])  # fmt: skip
    return float(res.expect(lambda x: (x[:, 2] < level).astype(float)))


def _tire_deflection(res):
    """ℓ with ℓ·x = zt, the tire deflection."""
    ell = np.zeros(res.mean.size)
    ell[2] = 1.0
    return ell


def _family(family, d, k, order):
    if family == "full":
        return None
    if family == "hermite-2":  # degree ≤ 2 in the Hermite states: Gaussian given the grid's
        return [al for al in monomials(d, order) if sum(al[k:]) <= 2]
    raise ParameterError(f"family must be one of {FAMILIES}, got {family!r}")


GAUSSIAN_ONLY = ("damping-asymmetry",)
"""Validity codes of the Gaussian solution that ``closure="non-gaussian"`` drops for an orifice
strut: they name the Gaussian closure's own error (the Gaussian velocity's mean orifice force
overstates the jacking), which the derived closure does not share. Every asymmetric orifice of
docs/derived-closure.md's real struts (Rr/Rc 1-4 on classes C and D) meets the accuracy bar
with it. A damper table keeps the warning: no table has been measured against Monte Carlo
with the derived closure."""


def gaussian_only(code, suspension) -> bool:
    """Whether the Gaussian solution's validity ``code`` is dropped by the derived closure for
    this suspension (:data:`GAUSSIAN_ONLY`, orifice struts)."""
    return code in GAUSSIAN_ONLY and suspension.damper_table is None


def derived_rows(flat, cols, errors, model, convention, cutoff, table=None, order=None,
                 spring="gaussian"):  # fmt: skip
    """Replace the solved rows of the engine's ``cols`` (the Gaussian closure with the gas
    law) by :func:`derived_columns`, in place; a row the derived closure refuses is marked
    failed with its error, as the engine marks its own. ``errors`` (per row, the exception
    class or None) is updated too."""
    from ..errors import SuspensionTFError

    for i in np.flatnonzero(cols["converged"]):
        s, road = _row_design(flat, i, model, convention, cutoff, table)
        try:
            got = derived_columns(s, road, order, spring)
        except SuspensionTFError as err:
            cols["converged"][i] = False
            outside = "outside-validated-domain" in cols["warnings"][i].split(";")
            where = (" - the design lies outside the box the derived closure was measured on "
                     "(docs/derived-closure.md)") if outside else ""  # fmt: skip
            cols["error"][i] = f"{type(err).__name__}: {err}{where}"
            errors[i] = type(err)
            for name, col in cols.items():
                if name in _DERIVED_COLUMNS and col.dtype.kind == "f":
                    col[i] = np.nan
            cols["warnings"][i] = ""
            continue
        got.pop("regression")
        codes = [c for c in cols["warnings"][i].split(";") if c and not gaussian_only(c, s)]
        codes += got.pop("derived_warnings")
        cols["warnings"][i] = ";".join(codes)
        for name, value in got.items():
            if name in _ORDER_COLUMNS and name not in cols:
                cols[name] = np.full(len(cols["converged"]), np.nan)
            if name in cols:
                cols[name][i] = value
    return cols, errors


_DERIVED_COLUMNS = ("equivalent_damping", "equivalent_stiffness", "mean_deflection",
                    "damping_ratio", "frequency_ratio", "hydraulic_equivalent_damping",
                    "friction_equivalent_damping", "deflection_std", "velocity_std", "residual",
                    "body_acceleration", "suspension_deflection", "suspension_velocity",
                    "tire_deflection", "relative_dynamic_load", "weighted_body_acceleration",
                    "lift_off_probability", "lift_off_fraction", "equivalent_tire_stiffness",
                    "tire_mean_deflection", "mass_ratio", "order_change",
                    "order_mean_change", "closure_order")  # fmt: skip


_ORDER_COLUMNS = ("order_change", "order_mean_change", "closure_order")
"""The derived closure's own columns, beside the engine's (NaN where a row did not solve)."""


def _row_design(flat, i, model, convention, cutoff, table):
    """(HydropneumaticSuspension, ISO8608Road) of row i of the engine's flat arrays."""
    from ..model.suspension import HydropneumaticSuspension
    from .evaluation import SUSPENSION_FIELDS

    kw = {name: float(flat[name][i]) for name in SUSPENSION_FIELDS}
    if "compression_damping" in flat:
        kw["compression_damping"] = float(flat["compression_damping"][i])
        kw["rebound_damping"] = float(flat["rebound_damping"][i])
        for side in ("bump_stop_compression", "bump_stop_extension"):
            v = float(flat[side][i])
            kw[side] = None if math.isinf(v) else v
        kw["bump_stop_stiffness"] = float(flat["bump_stop_stiffness"][i])
    unilateral = "unilateral" in flat and bool(flat["unilateral"][i])
    contact = "unilateral" if unilateral else "bilateral"
    s = HydropneumaticSuspension(**kw, damper_table=table, tire_contact=contact)
    road = ISO8608Road(roughness=float(flat["roughness"][i]), speed=float(flat["speed"][i]),
                       model=model, convention=convention, cutoff=cutoff)  # fmt: skip
    return s, road


REFERENCE_RULE = 20
"""Gauss–Hermite nodes of the reference's gas law (coarser rules where this one reaches V0/A:
:data:`~suspension_tf.linearization.evaluation.REFERENCE_NODES`)."""


def _reference(s, road, a, b, g, spring="gaussian"):
    """The Gaussian that standardizes the first grid: the paper's statistical linearization
    (of the model's spring: the gas law, or the Taylor spring), k z2 + λ ż2 about its mean
    deflection, as a linear car's Lyapunov solution."""
    cols, sol, error = evaluate(design_columns(s, road), None, spring, road.model,
                                road.convention, road.cutoff, 1e-10, 50, REFERENCE_RULE,
                                closure="non-gaussian", table=s.damper_table)  # fmt: skip
    if error[0] is not None:  # what linearize(s, road, closure="non-gaussian") raises
        if sol.error[0] is not None:
            sol.raise_for(0)
        raise error[0](cols["error"][0].split(": ", 1)[1])
    c = np.zeros(a.shape[0])
    c[0], c[1] = cols["equivalent_stiffness"][0], cols["equivalent_damping"][0]
    a_eq = a + np.outer(b[:, 0], c)
    p = scipy.linalg.solve_continuous_lyapunov(a_eq, -g @ g.T)
    mean = np.zeros(a.shape[0])
    mean[0] = cols["mean_deflection"][0]
    return mean, 0.5 * (p + p.T)


def derived_columns(suspension, road, order=None, spring="gaussian") -> dict:
    """One design's engine columns (:data:`~suspension_tf.batch.BATCH_COLUMNS` names) from
    the derived closure of the series' ``order`` (None: the default, 8 continued to the
    grid-led series where 8 has not settled): what ``closure="non-gaussian"`` reports.

    The equivalent stiffness and damping are the strut force's regression on z2 and ż2 (N/m,
    N·s/m; the full regression on every state is ``regression``, keyed by :data:`STATES`);
    the closure does not split the damping into the orifice's and the friction's parts
    (those columns are NaN). ``residual`` is the moment residual relative to the imbalance it
    corrects, ``iterations`` the reference's moves at the last order; ``order_change`` the
    largest relative change of the five RMS values from the order below (dimensionless),
    ``order_mean_change`` that of the mean deflection (m) and ``closure_order`` the series'
    order the result is of (8, 14 for the grid-led series, or ``order``);
    ``derived_warnings`` the validity codes of the closure's own result
    (``derived-order-change``, ``derived-lift-off``, ``derived-friction-stick``,
    ``derived-gas-tail``), ``derived_friction_share`` and
    ``derived_gas_tail_share`` the measures of the last two.

    Examples
    --------
    >>> import suspension_tf as st
    >>> cols = derived_columns(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"))
    >>> round(cols["suspension_deflection"] * 1e3, 2)  # mm
    8.36
    """
    s = suspension
    try:
        r = derived_closure(s, road, order=order, spring=spring)
    except ConvergenceError as err:  # what a caller of closure="non-gaussian" can do instead
        raise ConvergenceError(
            f"{err}{_lower_hint(s, road, getattr(err, 'lower_order', None), spring)}; "
            "closure='gaussian' gives the Gaussian linearization, and simulate the Monte Carlo "
            "of the nonlinear model"
        ) from None
    k, lam = float(r.regression[0]), float(r.regression[1])
    if not (k > 0.0 and lam > 0.0):
        raise ConvergenceError(
            f"the derived closure's equivalent stiffness {k:.4g} N/m and damping {lam:.4g} N·s/m "
            "(the strut force's regression on z2 and ż2) must both be > 0 for an equivalent "
            "linear car, and are not: its truncated series is far from a density there "
            f"(negative mass {r.moments.negative_mass:.3g}); closure='gaussian' gives the "
            "Gaussian linearization, and simulate the Monte Carlo of the nonlinear model"
        )
    m1, m2, kt = s.unsprung_mass, s.sprung_mass, s.tire_stiffness
    w0 = math.sqrt(k / m2) if k > 0.0 else math.nan
    res = r.moments
    out = dict(
        equivalent_damping=lam, equivalent_stiffness=k, mean_deflection=r.mean_deflection,
        damping_ratio=lam / (2.0 * m2 * w0), frequency_ratio=w0 / math.sqrt(kt / m1),
        hydraulic_equivalent_damping=math.nan, friction_equivalent_damping=math.nan,
        deflection_std=r.rms["suspension_deflection"], velocity_std=r.rms["suspension_velocity"],
        residual=res.moment_residual / max(getattr(res, "moment_scale", 1.0), 1e-300),
        iterations=res.iterations, **r.rms,
        regression=dict(zip(STATES, (float(v) for v in r.regression))),
    )  # fmt: skip
    _own_warnings(s, r, out)
    if s.tire_contact == "unilateral":
        lift = r.lift_off_fraction
        if lift > THRESHOLDS["derived-lift-off"] or lift < 0.0:
            out["derived_warnings"].append("derived-lift-off")
        clip = res.force_regression[2, 1] if res.force_regression.shape[1] > 1 else 0.0
        if not kt + clip > 0.0:
            raise ConvergenceError(
                f"the derived closure's equivalent tire stiffness {kt + clip:.4g} N/m (the tire "
                "force's regression on its deflection) must be > 0 for an equivalent linear "
                "car, and is not: its truncated series is far from a density there (negative "
                f"mass {res.negative_mass:.3g}, the wheel off the road {lift:.2g} of the time); "
                "closure='gaussian' gives the Gaussian linearization, and simulate the Monte "
                "Carlo of the nonlinear model"
            )
        out.update(lift_off_fraction=r.lift_off_fraction, lift_off_probability=r.lift_off_fraction,
                   equivalent_tire_stiffness=kt + float(clip),
                   tire_mean_deflection=float(res.mean[2]))  # fmt: skip
    else:
        out["lift_off_probability"] = float(lift_off_probability(r.rms["relative_dynamic_load"]))
    return out


def _lower_hint(s, road, low, spring="gaussian"):
    """Whether ``closure_order=low`` gives a linearization, found by trying it ("" where no
    lower order solved)."""
    if low is None:
        return ""
    try:
        derived_columns(s, road, low, spring)
    except ConvergenceError as err:
        return f"; linearize(..., closure_order={low}) fails too ({str(err).split('; ')[0]})"
    return f"; linearize(..., closure_order={low}) gives that series"


def _own_warnings(s, r, out):
    """The derived closure's own validity codes (``out["derived_warnings"]``) but the
    lift-off's, and their measures, into ``out`` (the columns of :func:`derived_columns`)."""
    codes = out["derived_warnings"] = []
    change = r.largest_order_change
    out["order_change"] = math.nan if change is None else change
    out["order_mean_change"] = math.nan if r.mean_change is None else r.mean_change
    out["closure_order"] = float(r.order)
    if change is None:
        if r.order >= 6:  # no lower order solved: the series has no estimate of its own error
            codes.append("derived-order-change")
    elif not_settled(change, r.mean_change, out["deflection_std"]):
        codes.append("derived-order-change")
    out["derived_gas_tail_share"] = math.nan if r.gas_tail_share is None else r.gas_tail_share
    if abs(out["derived_gas_tail_share"]) > THRESHOLDS["derived-gas-tail"]:
        codes.append("derived-gas-tail")
    out["derived_friction_share"] = friction_share(s.friction_force, out["velocity_std"],
                                                   out["equivalent_damping"])  # fmt: skip
    if out["derived_friction_share"] > THRESHOLDS["derived-friction-stick"]:
        codes.append("derived-friction-stick")


def friction_share(friction_force, velocity_std, equivalent_damping):
    """The ``derived-friction-stick`` measure: the friction's Gaussian equivalent damping
    √(2/π) Ff/σ_ż2 (N·s/m, for Ff in N and σ_ż2 in m/s) over the equivalent damping
    (N·s/m); 0 without friction.

    Examples
    --------
    >>> round(friction_share(800.0, 0.04, 40000.0), 3)
    0.399
    """
    if friction_force == 0.0:
        return 0.0
    return math.sqrt(2.0 / math.pi) * friction_force / velocity_std / equivalent_damping


def not_settled(order_change, mean_change, deflection_std):
    """The ``derived-order-change`` rule: an RMS value moved by more than
    ``THRESHOLDS["derived-order-change"]`` (2 %, relative) from the order below, or the mean
    deflection by more than that share of the deflection's RMS (both m).

    Examples
    --------
    >>> not_settled(0.019, 0.0, 0.01), not_settled(0.021, 0.0, 0.01), not_settled(0.0, 2.1e-4, 0.01)
    (False, True, True)
    """
    limit = THRESHOLDS["derived-order-change"]
    return bool(order_change > limit or abs(mean_change) > limit * deflection_std)


def _system(s, road, unilateral, spring="gaussian"):
    """(A, B, force, G) of the quarter car in the states of :data:`STATES`, its gas spring
    the exact law (``spring="gaussian"``) or the two-term Taylor spring (``"taylor"``)."""
    m1, m2, kt = s.unsprung_mass, s.sprung_mass, s.tire_stiffness
    weight = (m1 + m2) * s.gravity
    static = m2 * s.gravity
    sigma = math.sqrt(road.velocity_intensity)
    filtered = road.model == "filtered"
    pole = road.cutoff_angular_frequency if filtered else 0.0
    n = 5 if filtered else 4
    a = np.zeros((n, n))
    a[0, 1] = 1.0
    a[1, 2] = kt / m1
    a[2, 1] = a[2, 3] = -1.0
    if filtered:
        a[2, 4] = -pole
        a[4, 4] = -pole
    b = np.zeros((n, 2))
    b[1, 0], b[3, 0] = -(1.0 / m1 + 1.0 / m2), 1.0 / m2
    b[1, 1] = 1.0 / m1
    cap = 0.999 * s.gas_limit_deflection
    g = np.zeros((n, 1))
    g[2, 0] = sigma
    if filtered:
        g[4, 0] = sigma
    ct = float(getattr(s, "tire_damping", 0.0))
    if ct > 0.0:  # ct żt on the wheel, żt = ẇ − ż2 − żs: the road's velocity drives it directly
        a[1, 1] -= ct / m1
        a[1, 3] -= ct / m1
        if filtered:
            a[1, 4] -= ct * pole / m1
        g[1, 0] = ct * sigma / m1

    k1, k2, _ = s.taylor_coefficients

    def force(x):
        if spring == "taylor":  # Eq. 17's two terms, as simulate(..., spring="taylor") has it
            z = x[:, 0]
            strut = (k1 * z + k2 * z * z + s.strut.bump_stop_force(z)
                     + s.strut.damper_force(x[:, 1]))  # fmt: skip
        else:
            # nodes beyond the gas limit (weightless where the density lives inside it; the
            # Gaussian linearization of the reference already refuses an exhausted volume)
            # take the force at 99.9 % of V0/A: large and finite, so that weight × drift
            # stays zero
            strut = s.strut.force(np.minimum(x[:, 0], cap), x[:, 1], static)
        tire = kt * x[:, 2]
        clip = np.maximum(tire, -weight) - tire if unilateral else np.zeros_like(tire)
        return np.column_stack([strut, clip])

    force.spring = spring
    return a, b, force, g


def _outputs(s, road, system, res, unilateral, family, method):
    m1, m2, kt = s.unsprung_mass, s.sprung_mass, s.tire_stiffness
    weight = (m1 + m2) * s.gravity
    a, b, _, g = system
    cov, fm = res.covariance, res.force_mean
    force_var = res.force_second_moment[0, 0] - fm[0] ** 2
    if unilateral:

        def transmitted(z):
            return np.maximum(kt * z, -weight)

        if hasattr(res, "expect_linear"):
            # the series: the clip's kink is oblique to the grid, whose rule would be first
            # order across it; along zt alone the integral is exact
            level, ell = -weight / kt, _tire_deflection(res)
            tm = res.expect_linear(ell, transmitted, [level])
            load_var = res.expect_linear(ell, lambda z: (transmitted(z) - tm) ** 2, [level])
        else:
            tm = float(res.expect(lambda x: transmitted(x[:, 2])))
            load_var = float(res.expect(lambda x: (transmitted(x[:, 2]) - tm) ** 2))
        lift = _lift_off(s, res)
    else:
        load_var, lift = kt**2 * cov[2, 2], 0.0
    c = res.force_regression  # (n, 2): the strut's and the clip's regressions
    a_eq = a + b @ c.T
    _check_positive(res, body_acceleration=force_var, relative_dynamic_load=load_var)
    if not np.all(np.linalg.eigvals(a_eq).real < 0.0):
        raise ConvergenceError(
            "the derived closure's equivalent linear car (the force regressed on every state) "
            "is unstable, so it has no weighted body acceleration: its truncated series is far "
            f"from a density there (negative mass {_negative_mass(res)})"
        )
    weighted = _weighted_acceleration(a_eq, g, c[:, 0] / m2, force_var / m2**2, cov)
    rms = {
        "body_acceleration": math.sqrt(force_var) / m2,
        "suspension_deflection": math.sqrt(cov[0, 0]),
        "suspension_velocity": math.sqrt(cov[1, 1]),
        "tire_deflection": math.sqrt(cov[2, 2]),
        "relative_dynamic_load": math.sqrt(load_var) / weight,
        "weighted_body_acceleration": weighted,
    }
    if not all(np.isfinite(v) for v in rms.values()):
        raise ConvergenceError("the derived closure's moments are not finite")
    return DerivedClosureResult(rms=rms, mean_deflection=float(res.mean[0]),
                                lift_off_fraction=lift, regression=c[:, 0].copy(),
                                family=family, method=method, moments=res,
                                gas_tail_share=_gas_tail_share(s, system[2], res))  # fmt: skip


def _gas_tail_share(s, force, res):
    """E[F² 1(z2 > V0/(2A))] / E[F²] under the closure's density (F the strut's force); None
    for the Taylor spring, which has no gas limit."""
    limit = s.gas_limit_deflection
    if getattr(force, "spring", "gaussian") == "taylor" or not math.isfinite(limit):
        return None
    expect = getattr(res, "expect_grid", None) or res.expect

    def square(x):
        return force(x)[:, 0] ** 2

    whole = float(expect(square))
    return float(expect(lambda x: square(x) * (x[:, 0] > 0.5 * limit))) / whole


def _negative_mass(res):
    mass = getattr(res, "negative_mass", None)
    return "not measured" if mass is None else f"{mass:.3g}"


def _check_positive(res, **variances):
    """A variance the truncated density gives ≤ 0 (or not finite) has no RMS: refused."""
    for name, value in variances.items():
        if not (np.isfinite(value) and value > 0.0):
            raise ConvergenceError(
                f"the derived closure's {name} variance is {value:.3g}, not positive: its "
                f"truncated series is far from a density there (negative mass "
                f"{_negative_mass(res)})"
            )


def _weighted_acceleration(a_eq, g, out, acc_var, cov):
    """Wk-weighted RMS of the body acceleration: the equivalent linear car's weighted variance,
    scaled by the ratio of the exact acceleration variance to the linear part's."""
    aw, bw, cw, dw = weighting_matrices("k")
    n, m = a_eq.shape[0], aw.shape[0]
    big = np.block([[a_eq, np.zeros((n, m))], [bw @ out[None, :], aw]])
    gg = np.vstack([g, np.zeros((m, g.shape[1]))])
    p = scipy.linalg.solve_continuous_lyapunov(big, -gg @ gg.T)
    row = np.hstack([dw[0, 0] * out, cw[0]])
    weighted_lin = row @ p @ row
    linear = out @ cov @ out
    return math.sqrt(weighted_lin * acc_var / linear)
