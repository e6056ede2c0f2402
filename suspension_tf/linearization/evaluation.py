"""Designs through the engine and every result column: the one path of linearize and the batch.

:func:`evaluate` runs the fixed point (:mod:`suspension_tf.fixed_point`) on arrays of designs,
then computes the responses, metrics and validity flags, and marks each design that fails,
with the exception class and message that :func:`~suspension_tf.linearize` raises for it:
the engine's own errors, a stroke inside the mean deflection, and responses that are not
finite in double precision (inputs many decades outside physical ranges).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import (
    ConvergenceError,
    GasVolumeExhaustedError,
    ParameterError,
    UnstableSystemError,
)
from ..linear.damped_tire import damped_tire_variances
from ..linear.metrics import RMS_NAMES, lift_off_probability, response_rms, stroke_metrics
from ..linear.quadrature import tabulated_rms
from ..road.iso8608 import road_arrays
from .closure import is_fitted
from .domain import domain_features, outside_domain
from .fixed_point import build_problem, solve
from .tire import unilateral_tire
from .validity import check, damper_asymmetry, statics, table_outside

__all__ = ["STRUT_FIELDS", "SUSPENSION_FIELDS", "design_columns", "evaluate", "strut_flat"]

SUSPENSION_FIELDS = (
    "sprung_mass",
    "unsprung_mass",
    "tire_stiffness",
    "piston_area",
    "gas_volume",
    "polytropic_index",
    "hydraulic_damping",
    "friction_force",
    "gravity",
    "tire_damping",
)


STRUT_FIELDS = (
    "compression_damping",
    "rebound_damping",
    "bump_stop_compression",
    "bump_stop_extension",
    "bump_stop_stiffness",
)
"""Inputs of a real strut (check valves, bump stops): present in a batch only when one of them is
given. In the flat arrays a missing clearance is inf and no stops is a stiffness of 0."""

STRUT_COLUMNS = ("damper_mean_force", "asymmetry_mean_shift")
STOP_COLUMNS = (
    "bump_stop_contact_fraction",
    "compression_stop_fraction",
    "extension_stop_fraction",
    "bump_stop_mean_force",
)


def strut_flat(suspension):
    """The :data:`STRUT_FIELDS` of a suspension as scalars (inf: no stop on that side)."""
    s = suspension
    inf = math.inf
    return {
        "compression_damping": s.compression_coefficient,
        "rebound_damping": s.rebound_coefficient,
        "bump_stop_compression": inf
        if s.bump_stop_compression is None
        else s.bump_stop_compression,
        "bump_stop_extension": inf if s.bump_stop_extension is None else s.bump_stop_extension,
        "bump_stop_stiffness": s.bump_stop_stiffness,
    }


def design_columns(s, road, stroke=None):
    """One design (a suspension, an ISO 8608 road, a stroke in m or None) as the engine's
    columns: arrays of length 1."""
    flat = {name: np.array([float(getattr(s, name))]) for name in SUSPENSION_FIELDS}
    if not s.is_paper_strut:
        flat.update({name: np.array([v]) for name, v in strut_flat(s).items()})
    flat["roughness"] = np.array([road.roughness_coefficient])
    flat["speed"] = np.array([road.speed])
    if stroke is not None:
        flat["stroke"] = np.array([stroke])
    if s.tire_contact == "unilateral":
        flat["unilateral"] = np.array([True])
    return flat


def evaluate(flat, classes, spring, model, convention, cutoff, tol, max_iter, nodes,
             history=False, closure="gaussian", table=None, spectrum=None):  # fmt: skip
    """Linearize the designs of ``flat`` and compute every column.

    Returns
    -------
    (columns, solution, error_classes)
        The result columns (see :data:`~suspension_tf.batch.BATCH_COLUMNS`), the engine's
        :class:`~suspension_tf.fixed_point.Solution`, and per design the exception class of
        its failure (None where solved).

    With ``spectrum`` (a measured road's quadrature grid: f in Hz, weights in Hz, G in m²/Hz)
    every variance is an integral over that grid instead of a closed form.
    """

    def run(columns):
        return _evaluate(columns, classes, spring, model, convention, cutoff, tol, max_iter,
                         nodes, history, closure, table, spectrum)  # fmt: skip

    with np.errstate(all="ignore"):  # overflow shows as a failed design, not as a warning
        if "unilateral" not in flat:
            return run(flat)
        return _unilateral(flat, run, tol)


_TIRE_ITERATIONS = 200


def _unilateral(flat, run, tol):
    """Designs some of whose tires only push (``flat["unilateral"]``): the engine's fixed point
    inside an outer one on the tire's equivalent stiffness kt Φ(α) (:mod:`.tire`), each row on
    its own; then the tire's columns: the force it transmits, its mean deflection, the time
    off the road. Rows with a bilateral tire come out as without this wrapper."""
    uni = flat["unilateral"]
    base = {k: v for k, v in flat.items() if k != "unilateral"}
    kt = base["tire_stiffness"]
    load = (base["unsprung_mass"] + base["sprung_mass"]) * base["gravity"]
    ratio = np.ones(kt.size)
    for _ in range(_TIRE_ITERATIONS):
        cols, sol, errors = run({**base, "tire_stiffness": kt * ratio})
        tire = unilateral_tire(kt, load, cols["tire_deflection"])
        new = np.where(uni, tire["equivalent_stiffness"] / kt, 1.0)
        # a row stops moving on its own (so that a batch row is the scalar call bit for bit);
        # NaN (a failed row) stops too
        change = np.abs(new / ratio - 1.0)
        moving = change > 0.1 * tol
        if not moving.any():
            break
        ratio = np.where(moving, new, ratio)
    for i in np.flatnonzero(moving):  # still moving: a failure of its own, not a result
        cols["converged"][i] = False
        cols["error"][i] = (
            f"ConvergenceError: the unilateral tire's equivalent stiffness kt Phi(alpha) did not "
            f"settle in {_TIRE_ITERATIONS} outer iterations (last change "
            f"{change[i]:.3g})"
        )
        errors[i] = ConvergenceError
        for name in RMS_NAMES:
            cols[name][i] = np.nan
    cols["tire_stiffness"] = kt.copy()
    cols["equivalent_tire_stiffness"] = np.where(cols["converged"], kt * ratio, np.nan)
    cols["tire_mean_deflection"] = np.where(uni, tire["mean_deflection"], 0.0)
    cols["relative_dynamic_load"] = np.where(uni, tire["force_std"] / load,
                                             cols["relative_dynamic_load"])  # fmt: skip
    cols["lift_off_probability"] = np.where(uni, tire["lift_off"], cols["lift_off_probability"])
    cols["lift_off_fraction"] = cols["lift_off_probability"].copy()
    for i in np.flatnonzero(uni):  # lift-off is modelled here, not a model's limit
        codes = [c for c in cols["warnings"][i].split(";") if c and c != "tire-lift-off"]
        cols["warnings"][i] = ";".join(codes)
    return cols, sol, errors


def _closure_solve(flat, problem, sol, tol, max_iter, history):
    """The fitted closure (closure="fitted"): shape factors at the Gaussian solution, then its
    fixed point.

    Returns the closure's Solution (the Gaussian one's errors kept where it failed), the shape
    factors and the mask of designs whose features lie outside the training box.
    """
    from .closure import (
        ShapedCoulombFriction,
        ShapedGasSpring,
        ShapedOrificeDamper,
        ShapedTaylorSpring,  # fmt: skip
        features,
        shape_factors,
    )

    n, m2, g = flat["polytropic_index"], flat["sprung_mass"], flat["gravity"]
    ratio = flat["piston_area"] / flat["gas_volume"]
    k1 = m2 * g * n * ratio
    k2 = m2 * g * n * (n + 1.0) / 2.0 * ratio * ratio
    feats = features(flat["unsprung_mass"], m2, flat["tire_stiffness"], sol.stiffness,
                     sol.damping, sol.damping_parts[1], k1, k2, problem.intensity,
                     problem.cutoff)  # fmt: skip
    shape, outside = shape_factors(feats)
    good = sol.converged
    idx = np.flatnonzero(good)
    sub = {key: v[idx] for key, v in flat.items() if key not in ("road_class",)}
    shaped = build_problem(sub, problem.intensity[idx], problem.cutoff[idx], problem.spring_kind,
                           problem.nodes)  # fmt: skip
    shaped.velocity_elements = [
        ShapedOrificeDamper(sub["hydraulic_damping"], shape["abs_cube"][idx],
                            shape["asym_velocity"][idx]),
        ShapedCoulombFriction(sub["friction_force"], shape["abs_mean"][idx],
                              shape["asym_friction"][idx]),
    ]  # fmt: skip
    skew = shape["asym_deflection"][idx]
    if problem.spring_kind == "taylor":
        shaped.spring = ShapedTaylorSpring(shaped.spring, skew)
    else:
        shaped.spring = ShapedGasSpring(shaped.spring, skew,
                                        shape["deflection_kurtosis"][idx] - 3.0)  # fmt: skip
    shaped.start_damping = sol.damping[idx]  # from the Gaussian solution: a few steps away
    shaped.k1 = sol.stiffness[idx]
    part = solve(shaped, tol=tol, max_iter=max_iter, history=history)
    out = sol.copy_empty()
    out.merge(idx, part, prefix="fitted closure: ")
    for i in np.flatnonzero(~good):  # the Gaussian step's failure is the design's
        out.error[i], out.message[i] = sol.error[i], sol.message[i]
        if history:
            out.history[i] = sol.history[i]
    return out, shape, outside


def _strut_columns(problem, sol, ok):
    """Mean damper force, the mean-deflection shift it causes, and the bump-stop statistics."""
    from .elements import SpringWithStops

    n = ok.size
    out = {name: np.full(n, np.nan) for name in STRUT_COLUMNS}
    spring = problem.spring
    stops = spring.stops if isinstance(spring, SpringWithStops) else None
    if stops is not None:
        out.update({name: np.full(n, np.nan) for name in STOP_COLUMNS})
    sel = np.flatnonzero(ok)
    if sel.size == 0:
        return out
    sv, sz, m = sol.velocity_std[sel], sol.deflection_std[sel], sol.mean_deflection[sel]
    mean = np.zeros(sel.size)
    for element in problem.velocity_elements:
        _, f = element.damping(sel, sv)
        if f is not None:
            mean = mean + f
    out["damper_mean_force"][sel] = mean
    # the same spring (and stops) carrying no damper force, at the same deflection std
    m0, _, _ = spring.solve_mean(sel, sz, np.zeros(sel.size))
    out["asymmetry_mean_shift"][sel] = m - m0
    if stops is not None:
        fb, _, qc, pe = stops.statistics(sel, m, sz)
        out["compression_stop_fraction"][sel] = qc
        out["extension_stop_fraction"][sel] = pe
        out["bump_stop_contact_fraction"][sel] = qc + pe
        out["bump_stop_mean_force"][sel] = fb
    return out


def _add_residual(rms, ok, shape, flat, lam, k, sigma_v, intensity, a, filtered):
    """The fitted closure's residual damper force in the responses it reaches.

    Its variance is (λ σ)² (1/ρ² − 1), ρ the damper force's correlation with ż2. The body
    acceleration takes it whole (m2 z̈s = F, exactly); the tire, for which there is no such
    identity, and the Wk-weighted acceleration take its response as an independent force
    with the spectrum of a Gaussian velocity's residual (:mod:`suspension_tf.residual`).
    """
    from .residual import residual_responses

    sel = np.flatnonzero(ok)
    m1, m2, kt = (flat[key][sel] for key in ("unsprung_mass", "sprung_mass", "tire_stiffness"))
    rho = shape["force_correlation"][sel]
    e_var = (lam[sel] * sigma_v[sel]) ** 2 * (1.0 / rho**2 - 1.0)
    tire, weighted = residual_responses(
        m1, m2, kt, k[sel], lam[sel], intensity[sel], a[sel], flat["hydraulic_damping"][sel],
        flat["friction_force"][sel], filtered=filtered,
    )  # fmt: skip
    acc = rms["body_acceleration"]
    acc[sel] = np.sqrt(acc[sel] ** 2 + e_var / m2**2)
    wacc = rms["weighted_body_acceleration"]
    wacc[sel] = np.sqrt(wacc[sel] ** 2 + e_var * weighted)
    ratio = np.sqrt(1.0 + e_var * tire / rms["tire_deflection"][sel] ** 2)
    rms["tire_deflection"][sel] *= ratio
    rms["relative_dynamic_load"][sel] *= ratio


def _check_closure_strut(flat, table, closure="fitted"):
    strut = "compression_damping" in flat and (
        np.any(flat["compression_damping"] != flat["rebound_damping"])
        or np.any(flat["bump_stop_stiffness"] > 0)
        or np.any(flat["compression_damping"] != flat["hydraulic_damping"])
    )
    if table is not None or strut:
        raise ParameterError(
            f"closure={closure!r} is fitted to the paper's strut (one orifice coefficient, "
            "Coulomb friction, no table, no bump stops); use closure='gaussian' for this strut"
        )
    if "tire_damping" in flat and np.any(flat["tire_damping"] > 0.0):
        raise ParameterError(
            f"closure={closure!r} is for the paper's undamped tire; with tire_damping > 0 "
            "use closure='gaussian'"
        )


REFERENCE_NODES = (16, 12, 10, 8)
"""Coarser Gauss–Hermite rules for the derived closure's reference, tried in turn where the
rule asked for (20 nodes, reaching 7.62 σ) puts its top node at or beyond the gas limit V0/A,
until one solves. The reference only starts the series: its fixed point moves the reference
to the density's own mean and covariance, so the result does not depend on the rule it
started from
(tests/test_derived_closure.py::test_the_derived_closure_does_not_depend_on_its_references_rule).
The 8-node rule reaches 4.14 σ and is exact for polynomials of degree 15."""


def _name_the_reference(cols, sol, coarser, nodes):
    """Say that a failure of the Gaussian step is the derived closure's reference's: the
    closure starts from that solution and cannot run without it. An exhausted gas volume is
    the Gaussian's quadrature reaching V0/A, not the nonlinear model's (its gas force keeps
    z2 inside, and its Monte Carlo may still run); ``coarser`` marks the designs whose
    reference was tried on the coarser rules too."""
    tried = ", ".join(str(n) for n in (nodes, *REFERENCE_NODES) if n <= nodes)
    for i, err in enumerate(sol.error):
        if err is None:
            continue
        note = f" (rules of {tried} nodes tried)" if coarser[i] else ""
        if err is GasVolumeExhaustedError or coarser[i]:
            note += ("; the nonlinear model's Monte Carlo (simulate) may still run: its gas "
                     "force keeps z2 below V0/A")  # fmt: skip
        sol.message[i] = ("non-gaussian closure: its reference, the Gaussian linearization "
                          f"with the full gas law, failed: {sol.message[i]}{note}")  # fmt: skip
        cols["error"][i] = f"{err.__name__}: {sol.message[i]}"


def _evaluate(flat, classes, spring, model, convention, cutoff, tol, max_iter, nodes, history,
              closure="gaussian", table=None, spectrum=None):  # fmt: skip
    def rule(columns, row_classes, n):
        return _evaluate_rule(columns, row_classes, spring, model, convention, cutoff, tol,
                              max_iter, n, history, closure, table, spectrum)  # fmt: skip

    result = rule(flat, classes, nodes)
    if closure != "non-gaussian":
        return result
    cols, sol, errors = result
    coarser = np.array([e is GasVolumeExhaustedError for e in errors], dtype=bool)
    if not any(r < nodes for r in REFERENCE_NODES):
        coarser[:] = False
    for n in (r for r in REFERENCE_NODES if r < nodes):
        idx = np.flatnonzero(coarser & np.array([e is not None for e in errors]))
        if idx.size == 0:
            break
        sub = {key: v[idx] for key, v in flat.items()}
        part_cols, part, part_errors = rule(sub, None if classes is None else classes[idx], n)
        for name, col in part_cols.items():
            cols[name][idx] = col
        sol.error[idx], sol.message[idx] = None, None
        sol.merge(idx, part)
        errors[idx] = part_errors
    _name_the_reference(cols, sol, coarser, nodes)
    return cols, sol, errors


def _evaluate_rule(flat, classes, spring, model, convention, cutoff, tol, max_iter, nodes,
                   history, closure="gaussian", table=None, spectrum=None):  # fmt: skip
    """One pass of the engine and every column, the gas law on a ``nodes``-node rule."""
    intensity, a = road_arrays(flat, model, convention, cutoff)
    if is_fitted(closure):
        _check_closure_strut(flat, table, closure)
    undamped = _undamped(flat, table)
    if undamped is not None:  # solved with a stand-in orifice, then marked failed
        flat = dict(flat)
        for name in ("hydraulic_damping", "compression_damping", "rebound_damping"):
            if name in flat:
                flat[name] = np.where(undamped, 1.0, flat[name])
    problem = build_problem(flat, intensity, a, spring, nodes, table=table, spectrum=spectrum)
    sol = solve(problem, tol=tol, max_iter=max_iter, history=history)
    shape = outside = None
    if is_fitted(closure):
        sol, shape, outside = _closure_solve(flat, problem, sol, tol, max_iter, history)
    ok = sol.converged.copy()
    strut = "compression_damping" in flat
    cols = _input_columns(flat, classes, strut)
    cols.update(_equivalent_columns(flat, sol, ok, table))
    rms = _rms_columns(flat, sol, ok, shape, intensity, a, model == "filtered", spectrum)
    cols.update(rms)
    if strut or table is not None:
        cols.update(_strut_columns(problem, sol, ok))
    cols["lift_off_probability"] = lift_off_probability(rms["relative_dynamic_load"])
    if "stroke" in flat:
        rate, exceed = stroke_metrics(flat["stroke"], sol.mean_deflection, sol.deflection_std,
                                      sol.velocity_std, flat["speed"])  # fmt: skip
        cols["bump_stop_rate"] = rate
        cols["stroke_exceedance_probability"] = exceed
    if strut or table is not None:
        cols["damping_asymmetry"] = np.where(ok, _asymmetry(flat, sol, table), np.nan)
    flags = _validity_flags(flat, sol, cols, spring, strut, table)
    flags["outside-validated-domain"] = outside_domain(_features(flat, sol, cols), closure)
    if outside is not None:
        flags["closure-extrapolated"] = outside
    warn = np.full(ok.size, "", dtype=object)
    for code, mask in flags.items():
        for i in np.flatnonzero(mask & ok):
            warn[i] = code if not warn[i] else f"{warn[i]};{code}"
    cols["warnings"] = warn
    if undamped is not None:
        for name in ("hydraulic_damping", "compression_damping", "rebound_damping"):
            if name in cols:
                cols[name] = np.where(undamped, 0.0, cols[name])
    return _close(flat, cols, sol, ok, intensity, undamped)


def _features(flat, sol, cols):
    """The dimensionless features of :mod:`.domain` of every design."""
    return domain_features(cols["mass_ratio"], cols["frequency_ratio"], cols["damping_ratio"],
                           cols["hydraulic_equivalent_damping"],
                           cols["friction_equivalent_damping"], sol.mean_deflection,
                           sol.deflection_std, flat["gas_volume"] / flat["piston_area"],
                           cols["relative_dynamic_load"])  # fmt: skip


def _undamped(flat, table):
    """Designs with no orifice, no friction and no table (no stationary response), or None."""
    if table is not None:
        return None
    if "compression_damping" in flat:
        r_zero = (flat["compression_damping"] == 0.0) & (flat["rebound_damping"] == 0.0)
    else:
        r_zero = flat["hydraulic_damping"] == 0.0
    mask = r_zero & (flat["friction_force"] == 0.0)
    return mask if mask.any() else None


def _input_columns(flat, classes, strut):
    """The inputs, as the first columns of the result."""
    cols = {}
    if classes is not None:
        cols["road_class"] = classes.astype(object)
    for name in (*SUSPENSION_FIELDS, "roughness", "speed"):
        cols[name] = flat[name].copy()
    if "stroke" in flat:
        cols["stroke"] = flat["stroke"].copy()
    if strut:
        for name in STRUT_FIELDS:
            cols[name] = flat[name].copy()
    return cols


def _equivalent_columns(flat, sol, ok, table):
    """The equivalent linear car: λ, k, m and its characteristic parameters (ξe, γ, μ)."""
    m1, m2, kt = flat["unsprung_mass"], flat["sprung_mass"], flat["tire_stiffness"]
    lam, k = sol.damping, sol.stiffness
    wt = np.sqrt(kt / m1)
    w0 = np.sqrt(k / m2)
    parts = sol.damping_parts
    return dict(
        equivalent_damping=lam,
        equivalent_stiffness=k,
        mean_deflection=sol.mean_deflection,
        damping_ratio=lam / (2.0 * m2 * w0),
        frequency_ratio=w0 / wt,
        mass_ratio=np.where(ok, m2 / m1, np.nan),
        hydraulic_equivalent_damping=parts[0] if table is None else parts[0] + parts[2],
        friction_equivalent_damping=parts[1],
        deflection_std=sol.deflection_std,
        velocity_std=sol.velocity_std,
        residual=sol.residual,
    )


def _rms_columns(flat, sol, ok, shape, intensity, a, filtered, spectrum=None):
    """The RMS responses of the solved designs (NaN elsewhere), with the closure's residual."""
    m1, m2, kt, g = (flat[k] for k in ("unsprung_mass", "sprung_mass", "tire_stiffness",
                                       "gravity"))  # fmt: skip
    lam, k = sol.damping, sol.stiffness
    rms = {name: np.full(lam.size, np.nan) for name in RMS_NAMES}
    if ok.any():
        sel = np.flatnonzero(ok)
        if spectrum is None:
            got = response_rms(m1[sel], m2[sel], kt[sel], k[sel], lam[sel], intensity[sel],
                               a[sel], g[sel], filtered=filtered)  # fmt: skip
            got = _damped_rms(flat, sel, got, k, lam, intensity, a)
        else:
            got = tabulated_rms(m1[sel], m2[sel], kt[sel], k[sel], lam[sel], g[sel], spectrum)
        for name in RMS_NAMES:
            rms[name][sel] = got[name]
    if shape is not None and ok.any():
        _add_residual(rms, ok, shape, flat, lam, k, sol.velocity_std, intensity, a, filtered)
    return rms


def _asymmetry(flat, sol, table):
    """The damper's asymmetry at ±σv (orifice and table): see ``validity.damper_asymmetry``."""
    if "compression_damping" in flat:
        rc, rr = flat["compression_damping"], flat["rebound_damping"]
    else:
        rc = rr = flat["hydraulic_damping"]
    return damper_asymmetry(rc, rr, sol.velocity_std, table)


def _damped_rms(flat, sel, got, k, lam, intensity, a):
    """The RMS of the solved designs whose tire is damped, by Lyapunov (the rest as given)."""
    ct = flat.get("tire_damping")
    if ct is None or not np.any(ct[sel] > 0.0):
        return got
    rows = np.flatnonzero(ct[sel] > 0.0)
    ii = sel[rows]
    var = damped_tire_variances(
        flat["unsprung_mass"][ii],
        flat["sprung_mass"][ii],
        flat["tire_stiffness"][ii],
        ct[ii],
        k[ii],
        lam[ii],
        intensity[ii],
        a[ii],
        flat["gravity"][ii],
        weighted=True,
    )
    got = {name: np.array(v, dtype=float, copy=True) for name, v in got.items()}
    for name, v in var.items():
        got[name][rows] = np.sqrt(v)
    return got


def _validity_flags(flat, sol, cols, spring, strut, table=None):
    """Per validity code, the designs outside the method's validity (see :mod:`.validity`)."""
    extra = statics(flat["unsprung_mass"], flat["sprung_mass"], flat["tire_stiffness"],
                    flat["gravity"], flat["piston_area"], flat["speed"])  # fmt: skip
    if table is not None:
        extra["table_outside_fraction"] = table_outside(table, sol.velocity_std)
    return check(
        **extra,
        stroke_exceedance_probability=cols.get("stroke_exceedance_probability"),
        friction_force=flat["friction_force"],
        sprung_mass=flat["sprung_mass"],
        gravity=flat["gravity"],
        lift_off_probability=cols["lift_off_probability"],
        mean_deflection=sol.mean_deflection,
        deflection_std=sol.deflection_std,
        gas_limit=flat["gas_volume"] / flat["piston_area"],
        taylor_limit=flat["gas_volume"] / ((flat["polytropic_index"] + 1.0) * flat["piston_area"]),
        damping_ratio=cols["damping_ratio"],
        body_acceleration=cols["body_acceleration"],
        taylor=spring == "taylor",
        bump_stop_contact_fraction=cols.get("bump_stop_contact_fraction"),
        damping_asymmetry=cols.get("damping_asymmetry"),
    )


_REPORTED = ("equivalent_damping", "equivalent_stiffness", "mean_deflection", "damping_ratio",
             "frequency_ratio", "deflection_std", "velocity_std", *RMS_NAMES)  # fmt: skip
"""Columns that must be finite for a design to count as solved."""


def _close(flat, cols, sol, ok, intensity, undamped=None):
    """Mark the designs whose results are unusable as failed; NaN their result columns."""
    cls = np.array(sol.error, dtype=object)
    messages = np.array(sol.message, dtype=object)
    if undamped is not None:
        for i in np.flatnonzero(undamped):
            cls[i], messages[i] = (
                ParameterError,
                (
                    "hydraulic_damping and friction_force are both 0: an undamped suspension has "
                    "no stationary response to a random road; give one of them a value > 0"
                ),
            )
        ok &= ~undamped
    # responses that overflow or underflow double precision: the design fails, with the why
    finite = np.ones(ok.size, dtype=bool)
    for name in _REPORTED:
        finite &= np.isfinite(cols[name])
    for i in np.flatnonzero(ok & ~finite):
        cls[i], messages[i] = UnstableSystemError, _overflow_message(flat, cols, i, intensity)
    ok &= finite
    if "stroke" in flat:
        inside = ~(flat["stroke"] > np.abs(sol.mean_deflection))
        for i in np.flatnonzero(inside & ok):
            cls[i], messages[i] = (
                ParameterError,
                (
                    f"stroke must exceed the magnitude of the mean deflection "
                    f"|m_z2| = {abs(sol.mean_deflection[i]):.4g} m (the strut would sit on a "
                    f"stop), got {float(flat['stroke'][i])!r} m"
                ),
            )
        ok &= ~inside
    for name in (*_REPORTED, "lift_off_probability", "hydraulic_equivalent_damping",
                 "damping_asymmetry",
                 "friction_equivalent_damping", "residual", "mass_ratio",
                 "bump_stop_rate", "stroke_exceedance_probability", *STRUT_COLUMNS,
                 *STOP_COLUMNS):  # fmt: skip
        if name in cols:
            cols[name] = np.where(ok, cols[name], np.nan)
    cols["warnings"] = np.where(ok, cols["warnings"], "")
    cols["iterations"] = sol.iterations
    cols["converged"] = ok
    errors = np.full(ok.size, "", dtype=object)
    for i in np.flatnonzero(~ok):
        errors[i] = f"{cls[i].__name__}: {messages[i]}"
        messages[i] = str(messages[i])
    cols["error"] = errors
    return cols, sol, np.where(ok, None, cls)


def _overflow_message(flat, cols, i, intensity):
    bad = [n for n in _REPORTED if not math.isfinite(cols[n][i])]
    return (
        f"the equivalent linear system (lambda = {cols['equivalent_damping'][i]:.6g} N*s/m, "
        f"k = {cols['equivalent_stiffness'][i]:.6g} N/m) has no finite {', '.join(bad)} in "
        f"double precision: with m2 = {flat['sprung_mass'][i]:.6g} kg, "
        f"m1 = {flat['unsprung_mass'][i]:.6g} kg, kt = {flat['tire_stiffness'][i]:.6g} N/m, "
        f"g = {flat['gravity'][i]:.6g} m/s^2 and road intensity W = {intensity[i]:.6g} m^2/s "
        f"the inputs are too far outside physical ranges"
    )
