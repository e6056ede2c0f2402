"""The corner closure: a whole vehicle's struts closed by the derived closure of their corners.

The derived closure (:mod:`.quarter_car_closure`) closes a quarter car over its whole state; a
vehicle's whole state is too large for its grid. The corner closure takes each strut's force
as the derived closure finds it in the strut's *corner*: the quarter car of that strut, wheel
and tire under the strut's static load W_i (sprung mass W_i/g) on the same road track. There
the force's least-squares regression on every state, c_i over (z2, ż2, zt, ż_s, w), replaces
k z2 + λ ż2 at the strut's place in the vehicle (:func:`.vehicle_system._matrices`: ż_s is the
body's velocity above the strut, w the road under its wheel). What the regression leaves, the
residual force ε_i (variance E[F_i²] − c_iᵀ P c_i, uncorrelated with the corner's states by
construction), is added to the body's accelerations as uncorrelated between the struts; each
Wk-weighted acceleration is scaled with its unweighted one, as the quarter car's closure
scales its own. The mean deflection is the corner's, moved by what the vehicle changes in the
Gaussian sense: m_i = m_i,corner + m_G(σ_i; F̄_i) − m_G(σ_i,corner; 0), with m_G the Gaussian
mean deflection of the strut's force elements at a deflection and velocity std, σ_i the
vehicle's, and F̄_i the mean strut force the body's equilibria share out (three axles, four
wheels), solved with the mean pose. A unilateral tire's clip force (what keeps it from
pulling) is regressed on the same states in its corner and acts on its wheel alone; the force
the tire transmits, its time off the road and its mean deflection are the corner's, moved by
the vehicle's Gaussian change in the same way (:func:`corner_tires`).

It is an approximation of the vehicle's density, not its closure: exact where the corners
decouple (the strut's corner is then the vehicle's quarter), measured against Monte Carlo of
whole vehicles elsewhere (docs/vehicle-closure.md). Nothing in it is fitted.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..errors import ConvergenceError, ParameterError
from ..model.suspension import HydropneumaticSuspension
from ..road.iso8608 import ISO8608Road
from .quarter_car_closure import _own_warnings, derived_closure
from .tire import unilateral_tire
from .validity import THRESHOLDS, ValidityWarning, messages

__all__ = ["CornerClosure", "corner_closures", "corner_suspension"]

_DEFAULT_COHERENCE = next(f.default for f in dataclasses.fields(ISO8608Road)
                          if f.name == "coherence")  # fmt: skip


@dataclass(frozen=True)
class CornerClosure:
    """The derived closure of one strut's corner (SI units).

    Attributes
    ----------
    suspension : HydropneumaticSuspension
        The corner: the strut, wheel and tire under the strut's static load.
    regression : ndarray
        The strut force's regression on (z2, ż2, zt, ż_s, w): N/m, N·s/m, N/m, N·s/m, N/m.
    residual_variance : float
        E[ε²], N²: the strut force's variance beyond its regression.
    mean_deflection, deflection_std, velocity_std : float
        The corner's mean deflection (m), deflection RMS (m) and velocity RMS (m/s).
    warnings : tuple of ValidityWarning
        The corner's own derived-closure warnings (``derived-order-change``, …).
    clip_regression : ndarray
        A unilateral tire's clip force (what keeps the tire from pulling) regressed on the same
        states (zeros for a bilateral tire, or where the closure keeps the clip off its grid).
    tire_deflection_std, tire_mean_deflection, transmitted_force_std, lift_off_fraction : float
        The corner's tire deflection RMS (m) and mean (m), the RMS of the force its tire
        transmits (N) and its time off the road.
    """

    suspension: HydropneumaticSuspension
    regression: np.ndarray
    residual_variance: float
    mean_deflection: float
    deflection_std: float
    velocity_std: float
    warnings: tuple = ()
    clip_regression: np.ndarray | None = None
    tire_deflection_std: float = 0.0
    tire_mean_deflection: float = 0.0
    transmitted_force_std: float = 0.0
    lift_off_fraction: float = 0.0


def corner_suspension(vehicle, wheel) -> HydropneumaticSuspension:
    """The quarter car of one wheel of ``vehicle``: its strut under the strut's static load
    W (sprung mass W/g, kg), its unsprung mass (kg) and tire (N/m).

    Examples
    --------
    >>> import suspension_tf as st
    >>> truck = st.Vehicle(6500.0, 2.0e4, [st.Axle(1.8, 650.0, 7.8e5, st.Strut.paper()),
    ...                                    st.Axle(-2.2, 650.0, 7.8e5, st.Strut.paper())])
    >>> round(corner_suspension(truck, truck.wheels[0]).sprung_mass)  # kg: 2.2/4.0 of 6500
    3575
    """
    return HydropneumaticSuspension.from_strut(
        wheel.strut, sprung_mass=wheel.static_load / vehicle.gravity,
        unsprung_mass=wheel.unsprung_mass, tire_stiffness=wheel.tire_stiffness,
        gravity=vehicle.gravity, tire_contact=wheel.tire_contact,
    )  # fmt: skip


def corner_closures(vehicle, road: ISO8608Road, spring: str = "gaussian",
                    order: int | None = None) -> list:  # fmt: skip
    """The derived closure of every wheel's corner (:class:`CornerClosure`, one per wheel;
    mirror wheels share their axle's).

    Parameters
    ----------
    vehicle : Vehicle
    road : ISO8608Road
        Each track's road (filtered model).
    spring : {"gaussian", "taylor"}, optional
        The gas law the corners close: the exact one, or the paper's Taylor spring.
    order : int, optional
        The series' order (:func:`.derived_closure`; default its own).

    Raises
    ------
    ConvergenceError
        A corner's closure has no solution, or its tire's equivalent stiffness is not
        positive (the message names the wheel).

    Examples
    --------
    >>> import suspension_tf as st
    >>> truck = st.Vehicle(6500.0, 2.0e4, [st.Axle(1.8, 650.0, 7.8e5, st.Strut.paper()),
    ...                                    st.Axle(-2.2, 650.0, 7.8e5, st.Strut.paper())])
    >>> front = corner_closures(truck, st.ISO8608Road("C", speed=20.0))[0]
    >>> round(front.deflection_std * 1e3, 2)  # mm
    8.67
    """
    by_axle = {}
    out = []
    for w in vehicle.wheels:
        if w.axle not in by_axle:
            by_axle[w.axle] = _corner(vehicle, w, road, spring, order)
        out.append(by_axle[w.axle])
    return out


def _corner(vehicle, wheel, road, spring, order):
    s = corner_suspension(vehicle, wheel)
    # one track of the road: its coherence across tracks is the vehicle's, not the corner's
    track = dataclasses.replace(road, coherence=_DEFAULT_COHERENCE)
    try:
        r = derived_closure(s, track, order=order, spring=spring)
    except ConvergenceError as err:
        raise ConvergenceError(
            f"the corner of wheel {wheel.name!r} (its strut under {wheel.static_load:.6g} N): "
            f"{err}; closure='gaussian' linearizes the vehicle"
        ) from None
    mo = r.moments
    c = np.asarray(r.regression, dtype=float)
    variance = float(mo.force_second_moment[0, 0] - mo.force_mean[0] ** 2)
    residual = variance - float(c @ mo.covariance @ c)
    row = {"deflection_std": r.rms["suspension_deflection"],
           "velocity_std": r.rms["suspension_velocity"],
           "equivalent_damping": float(c[1]), "lift_off_fraction": r.lift_off_fraction}  # fmt: skip
    _own_warnings(s, r, row)
    unilateral = s.tire_contact == "unilateral"
    clip = np.zeros_like(c)
    if unilateral:
        lift = r.lift_off_fraction
        if lift > THRESHOLDS["derived-lift-off"] or lift < 0.0:
            row["derived_warnings"].append("derived-lift-off")
        clip = np.asarray(mo.force_regression[:, 1], dtype=float)
        if not s.tire_stiffness + clip[2] > 0.0:
            raise ConvergenceError(
                f"the corner of wheel {wheel.name!r}: its tire's equivalent stiffness "
                f"{s.tire_stiffness + clip[2]:.4g} N/m (the tire force's regression on its "
                "deflection) is not > 0: the corner's series is far from a density there; "
                "closure='gaussian' linearizes the vehicle"
            )
    found = tuple(ValidityWarning(w.code, f"wheel {wheel.name!r}'s corner: {w.message}")
                  for w in messages(row.pop("derived_warnings"), row))  # fmt: skip
    weight = (s.unsprung_mass + s.sprung_mass) * s.gravity
    return CornerClosure(suspension=s, regression=c, residual_variance=max(residual, 0.0),
                         mean_deflection=r.mean_deflection,
                         deflection_std=r.rms["suspension_deflection"],
                         velocity_std=r.rms["suspension_velocity"], warnings=found,
                         clip_regression=clip, tire_deflection_std=r.rms["tire_deflection"],
                         tire_mean_deflection=float(mo.mean[2]),
                         transmitted_force_std=r.rms["relative_dynamic_load"] * weight,
                         lift_off_fraction=r.lift_off_fraction)  # fmt: skip


def residual_variances(vehicle, corners, var, inverse_mass, jac):
    """``var`` (the equivalent linear vehicle's output variances) with each corner's residual
    force added to the body's accelerations, uncorrelated between the struts (the Wk-weighted
    ones scaled with their unweighted ones)."""
    n_w, n_q = jac.shape
    n_b = n_q - n_w
    inv = np.diag(inverse_mass)[:n_b]
    eps = np.array([c.residual_variance for c in corners])
    # q̈_body gets −inv_r J_i[r] ε_i from strut i
    gain = -(inv[None, :] * jac[:, :n_b])  # (wheels, body coordinates)
    out = dict(var)
    linear = {}
    names = ("heave_acceleration", "pitch_acceleration", "roll_acceleration")[:n_b]
    rows = {name: np.eye(n_b)[r] for r, name in enumerate(names)}
    for name, (x, y) in vehicle.points.items():
        rows[f"{name}.acceleration"] = np.array([1.0, x, y])[:n_b]
    for name, row in rows.items():
        if name in out:
            linear[name] = out[name]
            out[name] += float(np.sum((gain @ row) ** 2 * eps))
    for name in vehicle.points:
        key = f"{name}.weighted_acceleration"
        base = f"{name}.acceleration"
        if key in out and linear.get(base, 0.0) > 0.0:
            out[key] *= out[base] / linear[base]
    return out


def corner_means(vehicle, corners, strut_variances, spring, nodes, equivalents, tire_std=None):
    """Each strut's shift of the Gaussian mean deflection to its corner's: m_i,corner −
    m_G(σ_i,corner; 0), the Gaussian mean of its force elements at the corner's own deflection
    and velocity std with no mean strut force (``equivalents``: the vehicle's Gaussian
    :func:`~.vehicle._equivalents`, which adds m_G at the vehicle's σ_i and F̄_i; ``tire_std``:
    its unilateral tires' deflection std, by wheel index)."""
    from .elements import force_elements

    shifts = []
    index = np.array([0])
    for w, c in zip(vehicle.wheels, corners):
        el = force_elements(w.strut, w.static_load, spring, nodes)
        mean_damper = 0.0
        for e in el.velocity_elements:
            _, force = e.damping(index, np.array([c.velocity_std]))
            mean_damper += 0.0 if force is None else float(np.asarray(force)[0])
        m, _, failures = el.spring.solve_mean(index, np.array([c.deflection_std]),
                                              np.array([-mean_damper]))  # fmt: skip
        if failures:
            raise failures[0].error(failures[0].message(0))
        shifts.append(c.mean_deflection - float(m[0]))
    return equivalents(vehicle, strut_variances, spring, nodes, tire_std, shift=np.array(shifts))


def corner_tires(vehicle, corners, var, force):
    """Per unilateral wheel (by index): its tire's corner values moved by what the vehicle
    changes in the Gaussian sense (:func:`.tire.unilateral_tire` at the vehicle's tire
    deflection std and mean force F̄ against the corner's own std and none): the mean
    deflection and the time off the road shifted (the latter floored at 0), the transmitted
    force's RMS scaled."""
    out = {}
    for i, (w, c) in enumerate(zip(vehicle.wheels, corners)):
        if w.tire_contact != "unilateral":
            continue
        load = w.static_load + w.unsprung_mass * vehicle.gravity
        sigma = var[f"{w.name}.tire_deflection"] ** 0.5
        here = unilateral_tire(w.tire_stiffness, load, sigma, force[i])
        there = unilateral_tire(w.tire_stiffness, load, c.tire_deflection_std, 0.0)
        ratio = float(here["force_std"]) / float(there["force_std"])
        out[i] = {
            "mean_deflection": c.tire_mean_deflection + float(here["mean_deflection"])
            - float(there["mean_deflection"]),
            "lift_off": max(c.lift_off_fraction + float(here["lift_off"])
                            - float(there["lift_off"]), 0.0),
            "force_std": c.transmitted_force_std * ratio,
        }  # fmt: skip
    return out


def check_closure(closure):
    """The vehicle's closures: ``"gaussian"`` (the paper's, every strut at once) or
    ``"non-gaussian"`` (the corner closure)."""
    if closure not in ("gaussian", "non-gaussian"):
        raise ParameterError(
            f"closure must be 'gaussian' or 'non-gaussian' for a vehicle (the corner closure; "
            f"'fitted' is the paper's strut's quarter car only), got {closure!r}"
        )
    return closure
