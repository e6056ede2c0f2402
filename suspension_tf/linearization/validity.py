"""Validity checks: when a linearization is computed but should not be trusted, say so.

Each check has a code, a threshold and a reason (``docs/validity.md`` gives them in a table):

``friction-holds-load``
    Ff >= m2 g. Seal friction able to carry the static load means the strut sticks for long
    spells; the Gaussian equivalent sqrt(2/π) Ff/σ assumes it slides almost always.
``tire-lift-off``
    P(relative dynamic load < -1) > 1e-3. The linear tire pulls the wheel down when the real
    one leaves the road; beyond 0.1 % of the time the load and deflection statistics, and
    road holding, are outside the model.
``gas-volume-limit``
    |m_z2| + 3 σ_z2 > V0/(2A): three-sigma strokes compress more than half the gas volume,
    where the gas law's stiffness has grown by 2^(n+1) (5.3 for n = 1.4) and a Gaussian
    linearization of it is questionable.
``taylor-limit``
    σ_z2 > k1/(4 k2) (Taylor spring): half of the limit beyond which the Taylor spring has no
    real equivalent stiffness; its truncation error is no longer small there.
``damping-ratio``
    ξe < 0.05 or ξe > 2: far outside the range of vehicle suspensions (0.1–1).
``body-acceleration``
    RMS body acceleration > 10 m/s² (about 1 g): beyond what a body on a road can sustain
    while the tire stays on the road.
``outside-validated-domain``
    a dimensionless feature of the design (mass and frequency ratios, damping ratio, the
    friction's share, the gas volume's use, the tire load) lies outside the box of the
    development grid on which the documented accuracy was measured (:mod:`.domain`); with
    ``closure="non-gaussian"``, of the designs the derived closure was measured on.
``closure-extrapolated``
    (``closure="fitted"``) a feature of the design lies more than 5 % of its range
    outside the box of the designs the closure was fitted to.
``derived-lift-off``
    (``closure="non-gaussian"``, unilateral tire) the derived closure puts the wheel off the
    road more than 1 % of the time, or its truncated density gives a negative time: there its
    accuracy is not established (docs/derived-closure.md, the lift-off development grid). In
    flight the strut's force vanishes and it extends at its terminal velocity (the orifice
    balancing the gas spring), within milliseconds: the density has a ridge there that a
    Hermite series about one Gaussian smears.
``derived-order-change``
    (``closure="non-gaussian"``) an RMS value of the derived closure moved by more than 2 %
    from the series' order below to its last (6 to 8; 12 to 14 for the grid-led series that
    continues an order 8 not settled, where that moves less), or its mean deflection by more
    than 2 % of the deflection's RMS: the series has not settled in its order, and its error
    is of that size (the truncation's own estimate, no Monte Carlo; docs/derived-closure.md
    compares it with the measured error). Also where no lower order has a solution to compare
    with (from order 6 on): the series then has no estimate of its own error.
``derived-friction-stick``
    (``closure="non-gaussian"``) the Coulomb friction's Gaussian equivalent √(2/π) Ff/σ_ż2
    is more than 0.4 of the derived closure's equivalent damping: the strut sticks often (in
    Monte Carlo ż2 held at 0, the friction force anywhere below Ff, up to 22 % of the
    time), mass on ż2 = 0 that a smooth series cannot hold; it counts the friction's whole
    ±Ff in the body acceleration, which came out 1.3–2.6 % high on the development designs
    beyond 0.4, against at most 1.1 % on those below (docs/derived-closure.md, section `breaks`).
``derived-gas-tail``
    (``closure="non-gaussian"``) more than 0.1 of E[F²], the strut force's second moment that
    gives the body acceleration, comes from deflections beyond half the gas limit V0/(2A).
    The true density vanishes toward V0/A, where the gas spring's potential diverges; a
    truncated series' tail does not, and the gas force there is large, so the body
    acceleration is the tail's. On the development sets the share is at most 0.02 where the
    closure meets the accuracy bar; on development design 8 it is 0.42 and the body
    acceleration 32 % high; the other responses are not affected (docs/derived-closure.md,
    section `gas`).
``bump-stop-contact``
    The strut is on a bump stop more than 1 % of the time (Gaussian deflection). A stop is a
    kink the Gaussian equivalent smooths over; with more contact the response is far from
    Gaussian and the RMS errors grow past those of the stop-free strut (docs/validation.md).
``damping-asymmetry``
    Rr/Rc or Rc/Rr of 2 or more: the Gaussian velocity's mean orifice force (Rc − Rr) σ²/2
    overstates the jacking, and the deflection's error grows with the ratio
    (docs/validation.md). Not raised with ``closure="non-gaussian"`` on an orifice strut,
    which the derived closure meets the bar on up to Rr/Rc = 4 (docs/derived-closure.md).

:func:`check` works on arrays of designs; :func:`messages` turns the codes of one into
sentences with its numbers. The default case (the paper's vehicle, class C, 20 m/s) raises
none.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "DOCUMENTED_ACCURACY",
    "THRESHOLDS",
    "ValidityWarning",
    "check",
    "messages",
    "monte_carlo_warnings",
]

THRESHOLDS = {
    "friction-holds-load": 1.0,  # Ff / (m2 g)
    "tire-lift-off": 1e-3,  # P(relative dynamic load < -1)
    "gas-volume-limit": 0.5,  # (|m| + 3σ) / (V0/A)
    "taylor-limit": 0.5,  # σ / (k1 / (2 k2))
    "damping-ratio": (0.05, 2.0),  # ξe
    "body-acceleration": 10.0,  # m/s² RMS
    "bump-stop-contact": 0.01,  # fraction of time on either stop
    "damping-asymmetry": 2.0,  # max/min of the damper force at ±σv (orifice and table)
    "stroke-exceeded": 0.01,  # P(|z2| beyond the stroke)
    "table-extrapolated": 0.01,  # P(ż2 outside the damper table's velocities)
    "implausible-tire-deflection": 0.2,  # m: static tire deflection (m1 + m2) g / kt
    "implausible-gas-pressure": 50e6,  # Pa: static gas pressure m2 g / A
    "implausible-speed": 100.0,  # m/s (360 km/h)
    "derived-lift-off": 0.01,  # the derived closure's time off the road
    "derived-order-change": 0.02,  # RMS change from the order below (relative), mean's (σ_z2)
    "derived-friction-stick": 0.4,  # sqrt(2/π) Ff/σv over the derived equivalent damping
    "derived-gas-tail": 0.1,  # share of E[F²] from z2 > V0/(2A) under the derived density
}
"""The thresholds of the checks (see the module docstring for the reasons)."""


@dataclass(frozen=True)
class ValidityWarning:
    """One validity warning: a code of :data:`THRESHOLDS` and a sentence with the numbers."""

    code: str
    message: str

    def __str__(self):
        return f"{self.code}: {self.message}"


def check(
    *,
    friction_force,
    sprung_mass,
    gravity,
    lift_off_probability,
    mean_deflection,
    deflection_std,
    gas_limit,
    taylor_limit,
    damping_ratio,
    body_acceleration,
    taylor=True,
    bump_stop_contact_fraction=None,
    damping_asymmetry=None,
    stroke_exceedance_probability=None,
    table_outside_fraction=None,
    static_tire_deflection=None,
    gas_pressure=None,
    speed=None,
):
    """Codes of the checks each design fails: a dict code → boolean array (NaN rows False)."""
    t = THRESHOLDS
    with np.errstate(invalid="ignore"):
        out = {
            "friction-holds-load": friction_force >= t["friction-holds-load"] * sprung_mass
            * gravity,
            "tire-lift-off": lift_off_probability > t["tire-lift-off"],
            "gas-volume-limit": np.abs(mean_deflection) + 3.0 * deflection_std
            > t["gas-volume-limit"] * gas_limit,
            "taylor-limit": (deflection_std > t["taylor-limit"] * taylor_limit)
            & bool(taylor),
            "damping-ratio": (damping_ratio < t["damping-ratio"][0])
            | (damping_ratio > t["damping-ratio"][1]),
            "body-acceleration": body_acceleration > t["body-acceleration"],
        }  # fmt: skip
        if bump_stop_contact_fraction is not None:
            out["bump-stop-contact"] = bump_stop_contact_fraction > t["bump-stop-contact"]
        if damping_asymmetry is not None:
            out["damping-asymmetry"] = damping_asymmetry >= t["damping-asymmetry"]
        if stroke_exceedance_probability is not None:
            out["stroke-exceeded"] = stroke_exceedance_probability > t["stroke-exceeded"]
        if table_outside_fraction is not None:
            out["table-extrapolated"] = table_outside_fraction > t["table-extrapolated"]
        for code, value in (("implausible-tire-deflection", static_tire_deflection),
                            ("implausible-gas-pressure", gas_pressure),
                            ("implausible-speed", speed)):  # fmt: skip
            if value is not None:
                out[code] = np.asarray(value) > t[code]
    return {k: np.asarray(v, dtype=bool) for k, v in out.items()}


def statics(m1, m2, kt, gravity, piston_area, speed):
    """The static quantities the plausibility checks read: tire deflection (m), gas pressure
    (Pa) and speed (m/s), arrays."""
    return {
        "static_tire_deflection": (m1 + m2) * gravity / kt,
        "gas_pressure": m2 * gravity / piston_area,
        "speed": speed,
    }


def damper_asymmetry(compression, rebound, velocity_std, table=None):
    """max/min of the damper's force magnitude at +σv and −σv (orifice plus table), arrays:
    Rr/Rc for the orifice alone, and the same measure for any way of entering the damper."""
    sv = np.asarray(velocity_std, dtype=float)
    push = compression * sv * sv
    pull = rebound * sv * sv
    if table is not None:
        push = push + np.asarray(table.force_at(sv))
        pull = pull - np.asarray(table.force_at(-sv))
    with np.errstate(divide="ignore", invalid="ignore"):
        lo, hi = np.minimum(push, pull), np.maximum(push, pull)
        return np.where(lo > 0.0, hi / np.where(lo > 0.0, lo, 1.0), np.inf)


def table_outside(table, velocity_std):
    """P(ż2 outside the table's velocities) for ż2 ~ N(0, σv²), arrays."""
    from scipy.special import ndtr

    sv = np.asarray(velocity_std, dtype=float)
    lo, hi = table.velocity[0], table.velocity[-1]
    return ndtr(lo / sv) + ndtr(-hi / sv)


def _friction_holds_load(v):
    return (
        f"the Coulomb friction Ff = {v['friction_force']:.4g} N is at or above the "
        f"static load m2 g = {v['sprung_mass'] * v['gravity']:.4g} N: the strut sticks "
        f"for long spells, which the Gaussian equivalent sqrt(2/pi) Ff/sigma (sliding "
        f"friction) does not describe; expect the Monte Carlo to disagree"
    )


def _tire_lift_off(v):
    return (
        f"the relative dynamic tire load has RMS {v['relative_dynamic_load']:.3g}: the "
        f"tire would leave the road {100 * v['lift_off_probability']:.3g} % of the time "
        f"(P(load < -1) > {100 * THRESHOLDS['tire-lift-off']:g} %), which the linear "
        f"tire of the model cannot do"
    )


def _gas_volume_limit(v):
    return (
        f"|m_z2| + 3 sigma_z2 = {abs(v['mean_deflection']) + 3 * v['deflection_std']:.4g}"
        f" m is more than half the gas-volume limit V0/A = {v['gas_limit']:.4g} m: the "
        f"gas spring is strongly nonlinear over the strokes"
    )


def _taylor_limit(v):
    return (
        f"the deflection std {v['deflection_std']:.4g} m is more than half the Taylor "
        f"limit k1/(2 k2) = {v['taylor_limit']:.4g} m: the two-term series is no longer "
        f"close to the gas law; use spring='gaussian'"
    )


def _damping_ratio(v):
    lo, hi = THRESHOLDS["damping-ratio"]
    return (
        f"the equivalent damping ratio xi_e = {v['damping_ratio']:.4g} is far outside "
        f"what a vehicle suspension has ({lo:g} to {hi:g}); check the damping, masses "
        f"and stiffnesses"
    )


def _closure_extrapolated(v):
    return (
        "the design's features (damper relaxation against velocity frequency, friction "
        "share, spring asymmetry) lie outside the box the fitted closure was "
        "fitted to (docs/make_closure_fit.py): its shape factors are extrapolated"
    )


def _bump_stop_contact(v):
    return (
        f"the strut is on a bump stop {100 * v['bump_stop_contact_fraction']:.3g} % of "
        f"the time (more than {100 * THRESHOLDS['bump-stop-contact']:g} %): the Gaussian "
        "equivalent of the stops smooths a kink the response keeps hitting; check the "
        "accuracy against Monte Carlo (simulate; docs/validation.md)"
    )


def _damping_asymmetry(v):
    return (
        f"the damper is asymmetric by {v['damping_asymmetry']:.3g}x (its force at "
        f"+/- the velocity std {v['velocity_std']:.3g} m/s, orifice and table): the "
        "Gaussian mean damper force overstates the mean-deflection shift, and the "
        "deflection error grows with the ratio (measured from 2x on: docs/validation.md)"
    )


def _stroke_exceeded(v):
    return (
        f"the deflection is beyond the stroke {v['stroke']:.4g} m "
        f"{100 * v['stroke_exceedance_probability']:.3g} % of the time (more than "
        f"{100 * THRESHOLDS['stroke-exceeded']:g} %): the strut would live on its stops, "
        "which the model without bump stops does not have; give the stops "
        "(bump_stop_compression, bump_stop_extension, bump_stop_stiffness)"
    )


def _table_extrapolated(v):
    return (
        f"the deflection velocity (std {v['velocity_std']:.3g} m/s) lies outside the "
        f"damper table's {v['table_low']:.4g} to {v['table_high']:.4g} m/s "
        f"{100 * v['table_outside_fraction']:.3g} % of the time: the table's end slopes "
        "are extrapolated there; measure the damper at higher velocities"
    )


def _implausible_tire_deflection(v):
    return (
        f"the static tire deflection (m1 + m2) g / kt = "
        f"{v['static_tire_deflection']:.4g} m is implausible for a tire (more than "
        f"{THRESHOLDS['implausible-tire-deflection']:g} m): check tire_stiffness "
        f"({v['tire_stiffness']:.4g} N/m) and the masses"
    )


def _implausible_gas_pressure(v):
    return (
        f"the static gas pressure m2 g / A = {v['gas_pressure'] / 1e6:.4g} MPa is "
        f"implausible for a hydropneumatic strut (more than "
        f"{THRESHOLDS['implausible-gas-pressure'] / 1e6:g} MPa): check piston_area "
        f"({v['piston_area']:.4g} m^2) and sprung_mass"
    )


def _implausible_speed(v):
    return (
        f"the speed {v['speed']:.4g} m/s is implausible for a road vehicle (more than "
        f"{THRESHOLDS['implausible-speed']:g} m/s, "
        f"{3.6 * THRESHOLDS['implausible-speed']:g} km/h): check speed"
    )


def _outside_validated_domain(v):
    from .domain import describe_inputs_outside, describe_outside, domain_features

    gas_limit = v["gas_limit"]
    feats = domain_features(v["mass_ratio"], v["frequency_ratio"], v["damping_ratio"],
                            v["hydraulic_equivalent_damping"], v["friction_equivalent_damping"],
                            v["mean_deflection"], v["deflection_std"], gas_limit,
                            v["relative_dynamic_load"])  # fmt: skip
    closure = v.get("closure", "gaussian")
    inputs = describe_inputs_outside(v, closure)
    if closure == "non-gaussian":
        return (
            f"the design lies outside the box of the designs on which the derived closure's "
            f"accuracy was measured (docs/derived-closure.md): {describe_outside(feats, closure)}"
            + (f"; in its inputs: {inputs}" if inputs else "")
        )
    return (
        f"the design lies outside the box of the development grid on which the accuracy of "
        f"docs/validation.md was measured: {describe_outside(feats)}"
        + (f"; in its inputs: {inputs}" if inputs else "")
        + "; see the test grid there for how far the errors grow"
    )


def _body_acceleration(v):
    return (
        f"the RMS body acceleration {v['body_acceleration']:.4g} m/s^2 is beyond "
        f"{THRESHOLDS['body-acceleration']:g} m/s^2 (about 1 g), physically implausible "
        f"for a body on a road; check the inputs"
    )


def _derived_lift_off(v):
    lift = v["lift_off_fraction"]
    text = (f"the derived closure puts the wheel off the road {lift:.3g} of the time; beyond "
            f"{THRESHOLDS['derived-lift-off']:g} its accuracy is not established (see the "
            "lift-off development grid, docs/derived-closure.md, section `liftoff`, for how far "
            "it misses, the "
            "mean deflection most): in flight the strut extends at the velocity where its "
            "orifice balances its gas spring, a ridge of the density that the series smears; "
            "the Monte Carlo of the nonlinear model (simulate) measures it")  # fmt: skip
    if lift < 0.0:
        text += ("; the truncated series is negative there, so that time is not a "
                 "probability")  # fmt: skip
    return text


def _derived_order_change(v):
    limit = THRESHOLDS["derived-order-change"]
    if not math.isfinite(v["order_change"]):
        return (
            f"the derived closure has no estimate of its own error: no lower order of its "
            f"series (below {v['closure_order']:.0f}) has a solution to compare its outputs "
            "with, and on the designs measured such a series can miss by several per cent "
            "(docs/derived-closure.md, section `tables`); the Monte Carlo of the nonlinear "
            "model (simulate, or suspension-tf simulate) checks it"
        )
    return (
        f"the derived closure's RMS values moved by up to {100 * v['order_change']:.2g} % and "
        f"its mean deflection by {1e3 * v['order_mean_change']:+.3g} mm "
        f"({v['order_mean_change'] / v['deflection_std']:+.2g} of the deflection RMS) from "
        f"the series' order below to its last; beyond {100 * limit:g} % (or {limit:g} RMS) "
        "the series has not settled in its order and its error is likely of that size "
        "(docs/derived-closure.md); the Monte Carlo of the nonlinear model (simulate, or "
        "suspension-tf simulate) checks it"
    )


def _derived_friction_stick(v):
    return (
        f"the Coulomb friction's Gaussian equivalent sqrt(2/pi) Ff/sigma_v is "
        f"{v['derived_friction_share']:.2g} of the derived closure's equivalent damping, "
        f"beyond {THRESHOLDS['derived-friction-stick']:g}: the strut sticks often (zero "
        "velocity, the friction force below Ff), which the series' smooth density does not "
        "hold; its body acceleration came out 1.3-2.6 % high on the development designs "
        "beyond that (docs/derived-closure.md, section `breaks`); the Monte Carlo of the "
        "nonlinear model (simulate) measures it"
    )


def _derived_gas_tail(v):
    return (
        f"the deflections beyond half the gas limit V0/(2A) contribute "
        f"{v['derived_gas_tail_share']:+.2g} of the strut force's second moment (the body "
        f"acceleration's), beyond ±{THRESHOLDS['derived-gas-tail']:g}: there the truncated "
        "series' tail stands in for a density that vanishes toward V0/A, so its body "
        "acceleration is not to be trusted (32 % high on a development design; "
        "docs/derived-closure.md, section `gas`); the Monte Carlo of the nonlinear model "
        "(simulate) measures it"
    )


_TEXTS = {
    "derived-gas-tail": _derived_gas_tail,
    "derived-order-change": _derived_order_change,
    "derived-friction-stick": _derived_friction_stick,
    "derived-lift-off": _derived_lift_off,
    "friction-holds-load": _friction_holds_load,
    "tire-lift-off": _tire_lift_off,
    "gas-volume-limit": _gas_volume_limit,
    "taylor-limit": _taylor_limit,
    "damping-ratio": _damping_ratio,
    "closure-extrapolated": _closure_extrapolated,
    "bump-stop-contact": _bump_stop_contact,
    "damping-asymmetry": _damping_asymmetry,
    "stroke-exceeded": _stroke_exceeded,
    "table-extrapolated": _table_extrapolated,
    "implausible-tire-deflection": _implausible_tire_deflection,
    "implausible-gas-pressure": _implausible_gas_pressure,
    "implausible-speed": _implausible_speed,
    "body-acceleration": _body_acceleration,
    "outside-validated-domain": _outside_validated_domain,
}
"""The sentence of each validity code, from the design's values (SI units)."""


def messages(codes, v: dict) -> list[ValidityWarning]:
    """The warnings of one design: ``codes`` it fails, ``v`` its scalar values (SI)."""
    return [ValidityWarning(code, _TEXTS[code](v)) for code in codes]


DOCUMENTED_ACCURACY = {
    "gaussian": {
        "body_acceleration": 0.025,
        "suspension_deflection": 0.07,
        "suspension_velocity": 0.07,
        "tire_deflection": 0.02,
        "relative_dynamic_load": 0.02,
    },
    "fitted": {
        "body_acceleration": 0.02,
        "suspension_deflection": 0.02,
        "suspension_velocity": 0.01,
        "tire_deflection": 0.025,
        "relative_dynamic_load": 0.025,
    },
    # the derived closure: the bar, which docs/derived-closure.md measures on every
    # stored Monte Carlo design (and lists the designs where it is missed)
    "non-gaussian": dict.fromkeys(
        ("body_acceleration", "suspension_deflection", "suspension_velocity",
         "tire_deflection", "relative_dynamic_load"), 0.02),
    "linear": dict.fromkeys(
        ("body_acceleration", "suspension_deflection", "suspension_velocity",
         "tire_deflection", "relative_dynamic_load"), 0.0),
}  # fmt: skip
"""Relative accuracy against Monte Carlo that the docs claim, per closure and response
(``docs/validation.md`` measures the Gaussian and fitted closures on its grid,
``docs/derived-closure.md`` the derived one; a linear car must agree within its standard
errors). ``simulate`` warns with code ``prediction-disagrees`` when a measured error exceeds it
by more than 3 standard errors."""


def monte_carlo_warnings(relative_error, rms, rms_stderr, closure="gaussian"):
    """``prediction-disagrees`` warnings of a Monte Carlo result (empty if all agree)."""
    accuracy = DOCUMENTED_ACCURACY[closure]
    out = []
    for name, err in relative_error.items():
        se = rms_stderr[name] / rms[name]
        if abs(err) > accuracy[name] + 3.0 * se:
            out.append(
                ValidityWarning(
                    "prediction-disagrees",
                    f"the linearized {name} RMS is {100 * err:+.2f} % off the Monte Carlo "
                    f"(standard error {100 * se:.2f} %), beyond the documented accuracy "
                    f"+/-{100 * accuracy[name]:g} % (docs/validation.md)",
                )
            )
    return out
