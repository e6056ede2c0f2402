"""Reports that stand alone: the text and JSON of ``suspension-tf analyze``, ``simulate`` and
``match``.

Text: the inputs used, the static quantities, the equivalent system with its coupled modes,
the responses (displacements in mm), the definitions of γ, μ, ξe and the relative dynamic
load, and the validity warnings. JSON: SI throughout, the inputs echoed under ``inputs``, and
a ``units`` map with the unit of every key.
"""

from __future__ import annotations

import math
import textwrap

from .linear.metrics import RMS_NAMES
from .linear.transfer import RESPONSES
from .linear.weighting import comfort_reaction
from .linearization.batch import INPUT_UNITS, UNITS
from .linearization.evaluation import STRUT_FIELDS, SUSPENSION_FIELDS
from .model.suspension import HydropneumaticSuspension

__all__ = [
    "analyze_json",
    "analyze_text",
    "inputs_of",
    "road_json",
    "road_text",
    "simulate_json",
    "simulate_text",
    "vehicle_json",
    "vehicle_text",
]

SUSPENSION_UNITS = {name: INPUT_UNITS[name] for name in SUSPENSION_FIELDS}
ROAD_UNITS = {
    "road_class": "",
    "roughness": "m^3",
    "speed": "m/s",
    "model": "",
    "cutoff": "cycles/m",
    "convention": "",
    "road_profile": "",
    "waviness": "1",
    "band": "cycles/m",
}
DEFINITIONS = (
    "definitions: mu = m2/m1 (mass ratio); omega_t = sqrt(kt/m1) and omega_0 = sqrt(k/m2); "
    "gamma = omega_0/omega_t (frequency ratio); xi_e = lambda/(2 m2 omega_0) (equivalent "
    "damping ratio); relative dynamic load = dynamic tire force / static load (m1+m2) g "
    "(below -1 the tire leaves the road). RMS values are standard deviations about the mean; "
    "PSDs are ISO 8608 one-sided (or the paper's 2x with --convention paper)."
)
_LABELS = {
    "body_acceleration": ("body acceleration", "m/s^2", 1.0),
    "weighted_body_acceleration": ("ISO 2631-1 Wk-weighted body accel.", "m/s^2", 1.0),
    "suspension_deflection": ("suspension deflection", "mm", 1e3),
    "suspension_velocity": ("suspension deflection velocity", "m/s", 1.0),
    "tire_deflection": ("tire deflection", "mm", 1e3),
    "relative_dynamic_load": ("relative dynamic tire load", "-", 1.0),
}


STRUT_UNITS = {**{name: INPUT_UNITS[name] for name in STRUT_FIELDS}, "damper_table": "m/s, N"}


def inputs_of(suspension, road, **extra) -> dict:
    """The inputs of a run as plain SI numbers (the ``inputs`` object of ``--json``).

    A real strut adds its orifice coefficients, stops and table (rows of [m/s, N]).
    """
    out = {name: float(getattr(suspension, name)) for name in SUSPENSION_UNITS}
    s = suspension
    if not s.is_paper_strut:
        out.update(compression_damping=s.compression_coefficient,
                   rebound_damping=s.rebound_coefficient,
                   bump_stop_compression=s.bump_stop_compression,
                   bump_stop_extension=s.bump_stop_extension,
                   bump_stop_stiffness=s.bump_stop_stiffness)  # fmt: skip
        if s.damper_table is not None:
            out["damper_table"] = [list(r) for r in zip(s.damper_table.velocity,
                                                          s.damper_table.force)]  # fmt: skip
    if road.model == "measured":
        fit = road.fit()
        out.update(road_profile=road.profile.name or None, road_class=fit.road_class,
                   roughness=fit.roughness, waviness=fit.waviness, speed=road.speed,
                   model="measured", band=list(road.band), convention="iso")  # fmt: skip
    else:
        out.update(
            road_class=road.road_class,
            roughness=road.roughness_coefficient,
            speed=road.speed,
            model=road.model,
            cutoff=road.cutoff if road.model == "filtered" else None,
            convention=road.convention,
        )
    out["tire_contact"] = getattr(s, "tire_contact", "bilateral")
    out.update(extra)
    return out


def _input_units(inputs):
    units = {**SUSPENSION_UNITS, **STRUT_UNITS, **ROAD_UNITS, "spring": "", "stroke": "m",
             "closure": "",
             "prediction": "", "runs": "1", "duration": "s", "dt": "s", "transient": "s",
             "seed": "", "damping_ratio": "1", "frequency_ratio": "1"}  # fmt: skip
    return {k: units.get(k, "") for k in inputs}


def _fmt(x, digits=5):
    return "-" if x is None else f"{x:.{digits}g}"


def _road_text(road):
    if road.model == "measured":
        fit = road.fit()
        return (f"{road.describe()} (quadrature of the measured spectrum; its ISO 8608 fit: "
                f"class {fit.road_class}, Gd(n0) = {fit.roughness:.4g} m^3, w = "
                f"{fit.waviness:.3g})")  # fmt: skip
    where = f"ISO 8608 class {road.road_class}" if road.road_class else "explicit roughness"
    return (f"{where}: Gd(n0) = {road.roughness_coefficient:.4g} m^3 at n0 = 0.1 "
            f"cycles/m, v = {road.speed:g} m/s, {road.model} model"
            + (f" (n00 = {road.cutoff:g} cycles/m)" if road.model == "filtered" else "")
            + (", ISO 8608 one-sided PSD" if road.convention == "iso"
               else ", the paper's 2x PSD"))  # fmt: skip


def _inputs_lines(s, road, spring_text):
    items = [
        ("vehicle", f"sprung mass m2 {s.sprung_mass:g} kg, unsprung mass m1 "
                    f"{s.unsprung_mass:g} kg, tire stiffness kt {s.tire_stiffness:g} N/m, "
                    + (f"tire damping ct {s.tire_damping:g} N*s/m, " if s.tire_damping else "")
                    + f"g {s.gravity:g} m/s^2"),
        ("strut", f"piston area A {s.piston_area:g} m^2, gas volume V0 {s.gas_volume:g} m^3, "
                  f"polytropic index n {s.polytropic_index:g}, {_orifice_text(s)}Coulomb "
                  f"friction Ff {s.friction_force:g} N"),
        *_real_strut_items(s),
        ("road", _road_text(road)),
        ("model", spring_text),
    ]  # fmt: skip
    lines = ["inputs"]
    for head, text in items:
        lines += _wrap(text, f"  {head:9s}")
    return lines


def _damper_word(s):
    if s.damper_table is None:
        return "orifice"
    return "damper table" if s.hydraulic_damping == 0.0 else "orifice and table"


def _orifice_text(s):
    """The strut line's orifice: R with its area, or nothing where Rc/Rr or a table stand in."""
    asymmetric = (s.compression_coefficient != s.hydraulic_damping
                  or s.rebound_coefficient != s.hydraulic_damping)  # fmt: skip
    if asymmetric or (s.damper_table is not None and s.hydraulic_damping == 0.0):
        return ""
    return (f"orifice coefficient R {s.hydraulic_damping:g} N*s^2/m^2 (orifice area "
            f"{_fmt(s.orifice_area(), 4)} m^2 at 880 kg/m^3, Cd 0.65), ")  # fmt: skip


def _real_strut_items(s):
    """The report's lines for an asymmetric orifice, a damper table and bump stops."""
    items = []
    if (
        s.compression_coefficient != s.hydraulic_damping
        or s.rebound_coefficient != s.hydraulic_damping
    ):
        items.append(("orifice", f"compression Rc {s.compression_coefficient:g} N*s^2/m^2, "
                                 f"rebound Rr {s.rebound_coefficient:g} N*s^2/m^2"))  # fmt: skip
    t = s.damper_table
    if t is not None:
        text = (f"damper table of {len(t.velocity)} rows, {t.velocity[0]:g} to "
                f"{t.velocity[-1]:g} m/s, {t.force[0]:g} to {t.force[-1]:g} N (linear between "
                "rows, end slopes beyond)"
                + (", added to the orifice" if s.hydraulic_damping or s.compression_damping
                   else ", the whole damper"))  # fmt: skip
        items.append(("table", text))
    if s.bump_stop_stiffness > 0:
        sides = []
        if s.bump_stop_compression is not None:
            sides.append(f"compression at +{s.bump_stop_compression * 1e3:g} mm")
        if s.bump_stop_extension is not None:
            sides.append(f"extension at -{s.bump_stop_extension * 1e3:g} mm")
        items.append(("stops", f"bump stops kb {s.bump_stop_stiffness:g} N/m, "
                               + ", ".join(sides) + " from static"))  # fmt: skip
    return items


def _wrap(text, first, width=96):
    return textwrap.wrap(text, width=width, initial_indent=first,
                         subsequent_indent=" " * len(first))  # fmt: skip


def _static_lines(s):
    k1, k2, _ = s.taylor_coefficients
    body = math.sqrt(k1 / s.sprung_mass) / (2 * math.pi)  # Hz
    wheel = math.sqrt((s.tire_stiffness + k1) / s.unsprung_mass) / (2 * math.pi)
    paper = HydropneumaticSuspension.paper()
    note = ""
    if (s.sprung_mass, s.piston_area, s.gravity) == (paper.sprung_mass, paper.piston_area,
                                                     paper.gravity):  # fmt: skip
        note = " (Table 2 prints 5 MPa; docs/errata.md E3)"
    limit = s.gas_volume / ((s.polytropic_index + 1) * s.piston_area)
    return [
        "static (at rest)",
        f"  gas pressure p0 = m2 g / A {s.static_gas_pressure / 1e6:.4g} MPa{note}",
        f"  static load m2 g {s.sprung_mass * s.gravity:.5g} N",
        f"  Taylor coefficients k1 = n m2 g A/V0 {k1:.6g} N/m, k2 = n(n+1)/2 m2 g (A/V0)^2 "
        f"{k2:.6g} N/m^2",
        f"  gas-volume limit V0/A {s.gas_limit_deflection * 1e3:.5g} mm; Taylor limit "
        f"k1/(2 k2) = V0/((n+1) A) {limit * 1e3:.5g} mm",
        f"  uncoupled frequencies: body sqrt(k1/m2) {body:.4g} Hz, wheel sqrt((kt+k1)/m1) "
        f"{wheel:.4g} Hz",
    ]


def _warning_lines(warnings):
    if not warnings:
        return ["validity: no warning (docs/validity.md lists the checks)"]
    out = ["validity warnings (also on stderr):"]
    for w in warnings:
        out += _wrap(str(w), "  ! ")
    return out


def analyze_text(res, version: str = "") -> str:
    """The text report of ``suspension-tf analyze``."""
    s, d = res.suspension, res.car.dimensionless
    spring = (
        "two-term Taylor gas spring (the paper)"
        if res.spring == "taylor"
        else "full gas law, Gaussian expectations"
    )
    spring += {
        "gaussian": "; Gaussian closure (the paper's)",
        "fitted": "; fitted closure (semi-empirical, docs/validation.md)",
        "non-gaussian": "; non-gaussian closure (derived from the moment equations, nothing "
        "fitted, docs/derived-closure.md)",
    }[res.closure]
    solved = (
        f"the series of order {res.closure_order}: its reference settled in {res.iterations} "
        "moves, moment residual "
        f"{res.residual:.1e} of the imbalance"
        + (
            ""
            if res.order_change is None
            else f"; its RMS values moved by up to {100 * res.order_change:.2g} % from the "
            "order below (the series' own error estimate)"
        )
        if res.closure == "non-gaussian"
        else f"Newton converged in {res.iterations} iterations, relative residual "
        f"{res.residual:.1e}"
    )
    parts = (
        "the force regressed on every state; not split by element"
        if res.closure == "non-gaussian"
        else f"{_damper_word(res.suspension)} {res.hydraulic_equivalent_damping:.6g}, friction "
        f"{res.friction_equivalent_damping:.6g}"
    )
    modes = res.car.modes()
    lines = [
        f"suspension_tf {version} - statistical linearization of a hydropneumatic quarter car",
        "",
        *_inputs_lines(
            s,
            res.road,
            f"{spring}; {solved}",
        ),
        "",
        *_static_lines(s),
        "",
        "equivalent linear suspension (Eq. 24)",
        f"  damping lambda            {res.equivalent_damping:12.6g} N*s/m ({parts})",
        f"  stiffness k               {res.equivalent_stiffness:12.6g} N/m",
        f"  mean deflection m_z2      {res.mean_deflection * 1e3:12.5g} mm   "
        + (
            "(negative: the strut rides extended;"
            if res.mean_deflection < 0
            else "(positive: the strut sits compressed;"
        ),
        "                                            "
        + (
            "the gas spring is stiffer in compression)"
            if res.mean_deflection < 0
            else "the mean damper force pulls it down)"
        ),
        f"  damping ratio xi_e        {d.damping_ratio:12.5g}",
        f"  frequency ratio gamma     {d.frequency_ratio:12.5g}   (omega_0/2pi = "
        f"{res.body_frequency / (2 * math.pi):.4g} Hz, omega_t/2pi = "
        f"{d.tire_frequency / (2 * math.pi):.4g} Hz: uncoupled)",
        f"  mass ratio mu             {d.mass_ratio:12.5g}",
        "  coupled modes             "
        + "; ".join(
            f"{name} {f:.4g} Hz, damping ratio {z:.3g}"
            for name, (f, z) in zip(("body", "wheel hop"), modes)
        ),
        "",
        "RMS responses",
    ]
    for name in RMS_NAMES:
        label, unit, scale = _LABELS[name]
        extra = ""
        if name == "weighted_body_acceleration":
            extra = f"  ISO 2631-1 Annex C: {comfort_reaction(res.rms[name])}"
        lines.append(f"  {label:34s}{res.rms[name] * scale:12.5g} {unit}{extra}")
    lines.append(f"  tire lift-off probability P(load < -1)  {res.lift_off_probability:.3g}")
    if res.lift_off_fraction is not None:
        lines.append(f"  unilateral tire: off the road {100 * res.lift_off_fraction:.3g} % of the "
                     f"time, equivalent stiffness {res.equivalent_tire_stiffness:.5g} N/m, mean "
                     f"deflection {1e3 * res.tire_mean_deflection:+.4g} mm (the wheel rides "
                     "higher); the dynamic load is the force the tire transmits")  # fmt: skip
    if res.damper_mean_force is not None:
        lines.append(f"  mean damper force E[F_d] {res.damper_mean_force:.5g} N: shifts the mean "
                     f"deflection by {res.asymmetry_mean_shift * 1e3:+.4g} mm")  # fmt: skip
    if res.bump_stop_contact_fraction is not None:
        lines.append(f"  time on the bump stops {100 * res.bump_stop_contact_fraction:.3g} % "
                     f"(compression {100 * res.compression_stop_fraction:.3g} %, extension "
                     f"{100 * res.extension_stop_fraction:.3g} %), mean stop force "
                     f"{res.bump_stop_mean_force:.4g} N")  # fmt: skip
    if res.stroke is not None:
        lines += [
            f"  stroke S = {res.stroke * 1e3:g} mm from static: bump-stop contacts "
            f"{res.bump_stop_rate:.4g} per km, time beyond +/-S "
            f"{100 * res.stroke_exceedance_probability:.3g} %",
        ]
    lines += ["", *_warning_lines(res.warnings), "", *_wrap(DEFINITIONS, "")]
    return "\n".join(lines)


def _units_of(obj, key_units):
    """The unit of every key of a JSON object (nested objects get nested maps)."""
    out = {}
    for k, v in obj.items():
        if k in ("units",):
            continue
        if isinstance(v, dict) and k in ("rms", "rms_stderr", "mean", "mean_stderr",
                                         "prediction", "relative_error"):  # fmt: skip
            unit = "1" if k == "relative_error" else None
            out[k] = {n: unit or UNITS.get(n, "") for n in v}
        elif isinstance(v, dict) and k == "inputs":
            out[k] = _input_units(v)
        elif isinstance(v, dict):
            out[k] = _units_of(v, key_units)
        else:
            out[k] = key_units.get(k, UNITS.get(k, ""))
    return out


_EXTRA_UNITS = {
    "lift_off_fraction": "1",
    "order_change": "1",
    "order_mean_change": "m",
    "closure_order": "1",
    "equivalent_tire_stiffness": "N/m",
    "tire_mean_deflection": "m",
    "tire_contact": "",
    "modes": "Hz, 1",
    "comfort_reaction": "",
    "warnings": "",
    "bump_stop_rate": "1/km",
    "stroke": "m",
    "static_gas_pressure": "Pa",
    "linear_stiffness": "N/m",
    "gas_limit_deflection": "m",
    "taylor_limit_deflection": "m",
    "elapsed": "s",
    "runs": "1",
    "duration": "s",
    "dt": "s",
    "transient": "s",
    "seed": "",
    "spring": "",
    "closure": "",
    "prediction_note": "",
    "prediction_mean_deflection": "m",
    "mean_deflection_stderr": "m",
    "orifice_area": "m^2",
    "bump_stop_rate_stderr": "1/km",
    "lift_off_probability_stderr": "1",
    "stroke_exceedance_probability_stderr": "1",
    "prediction_events": "",
    "strut_force_peak": "N",
    "strut_force_p999": "N",
    "damper_mean_force": "N",
    "asymmetry_mean_shift": "m",
    "bump_stop_mean_force": "N",
}


def analyze_json(res, **extra_inputs) -> dict:
    """The object printed by ``suspension-tf analyze --json`` (SI units)."""
    s = res.suspension
    k1, k2, _ = s.taylor_coefficients
    out = res.as_dict()
    out["comfort_reaction"] = comfort_reaction(res.rms["weighted_body_acceleration"])
    out["modes"] = [
        {"name": name, "frequency": f, "damping_ratio": z}
        for name, (f, z) in zip(("body", "wheel_hop"), res.car.modes())
    ]
    out["static"] = {
        "static_gas_pressure": s.static_gas_pressure,
        "linear_stiffness": k1,
        "gas_limit_deflection": s.gas_limit_deflection,
        "taylor_limit_deflection": k1 / (2 * k2),
    }
    if res.lift_off_fraction is not None:  # a unilateral tire
        out.update(lift_off_fraction=res.lift_off_fraction,
                   equivalent_tire_stiffness=res.equivalent_tire_stiffness,
                   tire_mean_deflection=res.tire_mean_deflection)  # fmt: skip
    out["inputs"] = inputs_of(s, res.road, spring=res.spring, closure=res.closure, **extra_inputs)
    units = _units_of(out, _EXTRA_UNITS)
    units["modes"] = {"frequency": "Hz", "damping_ratio": "1", "name": ""}
    units["warnings"] = {"code": "", "message": ""}
    out["units"] = units
    return out


def simulate_text(mc, suspension, road, version: str = "") -> str:
    """The text report of ``suspension-tf simulate``."""
    model = f"{mc.spring} gas spring" if mc.spring != "linear" else "linear car"
    lines = [
        f"suspension_tf {version} - Monte Carlo of the nonlinear hydropneumatic quarter car",
        "",
        *_inputs_lines(
            suspension,
            road,
            f"{model} in time (Heun, dt = {mc.dt:g} s); "
            f"{mc.runs} runs x {mc.duration:g} s after a "
            f"{mc.transient:g} s transient, seed {mc.seed}; "
            f"{mc.steps_per_second:.3g} steps/s",
        ),
        f"  prediction  {mc.prediction_note}",
        "",
        *_static_lines(suspension),
        "",
        f"  {'response':34s}{'Monte Carlo':>13s}{'std. err.':>11s}{'linearized':>12s}{'error':>9s}",
    ]
    err = mc.relative_error
    for name in RESPONSES:
        label, unit, scale = _LABELS[name]
        pred = "" if mc.prediction is None else f"{mc.prediction[name] * scale:12.5g}"
        e = "" if not err else f"{100 * err[name]:+8.2f}%"
        lines.append(
            f"  {label + ' (' + unit + ')':34s}{mc.rms[name] * scale:13.5g}"
            f"{mc.rms_stderr[name] * scale:11.2g}{pred}{e}"
        )
    pm = mc.prediction_mean_deflection
    lines.append(
        f"  {'mean deflection m_z2 (mm)':34s}{mc.mean_deflection * 1e3:13.5g}"
        f"{mc.mean_stderr['suspension_deflection'] * 1e3:11.2g}"
        + ("" if pm is None else f"{pm * 1e3:12.5g}")
    )
    pe = mc.prediction_events or {}
    for name, label, unit in (
        ("lift_off_probability", "tire lift-off P(load < -1)", "-"),
        ("bump_stop_rate", "bump-stop contacts", "1/km"),
        ("stroke_exceedance_probability", "time beyond +/- stroke", "-"),
        ("bump_stop_contact_fraction", "time on the bump stops", "-"),
        ("compression_stop_fraction", "  on the compression stop", "-"),
        ("extension_stop_fraction", "  on the extension stop", "-"),
    ):
        if name in mc.events:
            pred = f"{pe[name]:12.4g}" if name in pe else ""
            lines.append(f"  {label + ' (' + unit + ')':34s}{mc.events[name]:13.4g}"
                         f"{mc.events_stderr[name]:11.2g}{pred}")  # fmt: skip
    peak, p999 = mc.events.get("strut_force_peak"), mc.events.get("strut_force_p999")
    if peak is not None:
        lines.append(f"  dynamic strut force |F|: peak {peak:.5g} N, 99.9th percentile "
                     f"{_fmt(p999)} N")  # fmt: skip
    lines += ["", *_warning_lines(getattr(mc, "warnings", ())), "", *_wrap(DEFINITIONS, "")]
    return "\n".join(lines)


def simulate_json(mc, suspension, road, **extra_inputs) -> dict:
    """The object printed by ``suspension-tf simulate --json`` (SI units)."""
    out = mc.as_dict()
    out["warnings"] = [{"code": w.code, "message": w.message} for w in getattr(mc, "warnings", ())]
    out["inputs"] = inputs_of(suspension, road, **extra_inputs)
    units = _units_of(out, _EXTRA_UNITS)
    units["warnings"] = {"code": "", "message": ""}
    if isinstance(out.get("prediction_events"), dict):
        units["prediction_events"] = {k: UNITS.get(k, "") for k in out["prediction_events"]}
    out["units"] = units
    return out


# --- a measured road ----------------------------------------------------------------------------
ROAD_REPORT_UNITS = {
    "iri": "m/km",
    "segments": "start m, end m, iri m/km",
    "roughness": "m^3 (Gd(n0) at n0 = 0.1 cycles/m, one-sided spatial PSD)",
    "waviness": "1",
    "road_class": "ISO 8608 class A-H",
    "band": "cycles/m",
    "length": "m",
    "spacing": "m",
}


def road_json(profile, fit, iri_result) -> dict:
    """The ``suspension-tf road`` JSON: IRI (whole, per segment), ISO 8608 fit, units."""
    return {
        "profile": profile.name,
        "length": profile.length,
        "spacing": profile.spacing,
        "regular": profile.is_regular,
        "iri": iri_result.iri,
        "segments": [{"start": a, "end": b, "iri": v} for a, b, v in iri_result.segments],
        "roughness": fit.roughness,
        "roughness_interval": list(fit.roughness_interval),
        "waviness": fit.waviness,
        "waviness_interval": list(fit.waviness_interval),
        "waviness_low": fit.waviness_low,
        "waviness_high": fit.waviness_high,
        "road_class": fit.road_class,
        "band": list(fit.band),
        "r_squared": fit.r_squared,
        "units": ROAD_REPORT_UNITS,
    }


def road_text(profile, fit, iri_result, version: str = "") -> str:
    """The ``suspension-tf road`` report: class, Gd(n0), w, band, IRI whole and per segment."""
    lines = [f"suspension_tf {version} - road profile {profile.name}".rstrip(), ""]
    spacing = "regular" if profile.is_regular else "irregular (median)"
    lines.append(f"profile   {profile.length:.6g} m, {profile.distance.size} samples, spacing "
                 f"{profile.spacing:.4g} m ({spacing})")  # fmt: skip
    lo, hi = fit.roughness_interval
    wl, wh = fit.waviness_interval
    lines += [
        f"ISO 8608  class {fit.road_class}: Gd(n0) = {fit.roughness:.4g} m^3 (95 % "
        f"{lo:.3g}-{hi:.3g}) at n0 = 0.1 cycles/m, waviness w = {fit.waviness:.3f} (95 % "
        f"{wl:.3f}-{wh:.3f}), fitted on octave bands over {fit.band[0]:.3g}-{fit.band[1]:.3g} "
        f"cycles/m (one-sided spatial PSD; R^2 {fit.r_squared:.3f})",
    ]
    if fit.waviness_low is not None:
        lines.append(f"          two slopes: w1 = {fit.waviness_low:.3f} below n0, "
                     f"w2 = {fit.waviness_high:.3f} above")  # fmt: skip
    smooth = ", 250 mm moving average" if iri_result.smoothed else ""
    lines.append(f"IRI       {iri_result.iri:.3f} m/km over {iri_result.length:.6g} m "
                 f"(ASTM E1926{smooth})")  # fmt: skip
    if iri_result.segments:
        lines += ["", "  start m     end m   IRI m/km"]
        lines += [f"  {a:7.6g}  {b:8.6g}   {v:8.3f}" for a, b, v in iri_result.segments]
    out = []
    for line in lines:
        out += (
            _wrap(line, "") if len(line) > 100 and not line.startswith(("wheel", " ")) else [line]
        )
    return "\n".join(out)


# --- a whole vehicle ----------------------------------------------------------------------------
def vehicle_json(res, source="") -> dict:
    """The JSON of ``suspension-tf analyze --vehicle``: per wheel and body, SI units."""
    v = res.vehicle
    corner, corner_units = {}, {}
    if res.regression is not None:  # the corner closure's own
        corner = {"regression": res.regression, "residual_force_std": res.residual_force_std,
                  "tire_regression": res.tire_regression}  # fmt: skip
        corner_units = {
            "regression": "per wheel: suspension_deflection N/m, suspension_velocity N*s/m, "
            "tire_deflection N/m, sprung_velocity N*s/m, road_displacement N/m",
            "residual_force_std": "N",
            "tire_regression": "per wheel, as regression (zeros: a bilateral tire)",
        }
    return {
        "vehicle": str(source),
        "wheels": list(v.wheel_names),
        "static_loads": {w.name: w.static_load for w in v.wheels},
        "equivalent_damping": res.equivalent_damping,
        "equivalent_stiffness": res.equivalent_stiffness,
        "mean_deflection": res.mean_deflection,
        "mean_pose": res.mean_pose,
        "rms": res.rms,
        "lift_off_probability": res.lift_off_probability,
        "method": res.method,
        "pade_error": res.pade_error,
        "closure": res.closure,
        "mean_strut_force": res.mean_strut_force,
        **corner,
        "road": {
            "roughness": res.road.roughness_coefficient,
            "speed": res.road.speed,
            "model": res.road.model,
            "cutoff": res.road.cutoff,
            "coherence": _coherence_json(res.road),
        },
        "units": {
            "static_loads": "N",
            "equivalent_damping": "N*s/m",
            "equivalent_stiffness": "N/m",
            "mean_deflection": "m",
            "mean_pose": "heave m, pitch and roll rad",
            "mean_strut_force": "N",
            **corner_units,
            "rms": "heave and point accelerations m/s^2, pitch and roll rad/s^2, deflection m, "
            "velocity m/s, tire deflection m, relative dynamic load 1",
            "road": "roughness m^3 (Gd(n0), one-sided spatial), speed m/s, cutoff cycles/m",
        },
    }


def _coherence_json(road):
    c = road.track_coherence
    if c.kind != "parametric":
        return c.kind
    return {"omega_p": c.omega_p, "p": c.p, "a": c.a, "w": c.w}


def vehicle_text(res, source="", version="") -> str:
    """The report of ``suspension-tf analyze --vehicle``."""
    v = res.vehicle
    lines = [f"suspension_tf {version} - whole vehicle {source}".rstrip(), "",
             f"body      M {v.body_mass:g} kg, Iy {v.pitch_inertia:g} kg m^2"
             + (f", Ix {v.roll_inertia:g} kg m^2" if v.two_tracks else "")
             + f"; {len(v.axles)} axles on {'two tracks' if v.two_tracks else 'one track'}; "
             f"road {res.road.describe()}", "",
             "wheel          x m   W (N)  lambda N*s/m    k (N/m)  m_z2 mm  z2 mm  ż2 m/s  z1 mm  "
             "load   P(lift)"]  # fmt: skip
    for wheel in v.wheels:
        r, name = res.rms, wheel.name
        lines.append(
            f"{name:13s}{wheel.x:5.3g} {wheel.static_load:7.5g} "
            f"{res.equivalent_damping[name]:13.6g} {res.equivalent_stiffness[name]:10.6g} "
            f"{1e3 * res.mean_deflection[name]:8.4g} "
            f"{1e3 * r[name + '.suspension_deflection']:6.4g} "
            f"{r[name + '.suspension_velocity']:7.4g} {1e3 * r[name + '.tire_deflection']:6.4g} "
            f"{r[name + '.relative_dynamic_load']:6.4g} {res.lift_off_probability[name]:9.3g}"
        )
    heave, pitch = res.rms["heave_acceleration"], res.rms["pitch_acceleration"]
    lines += ["", f"body      heave acceleration {heave:.4g} m/s^2 RMS, pitch acceleration "
                  f"{pitch:.4g} rad/s^2 RMS"]  # fmt: skip
    if v.two_tracks:
        lines[-1] += f", roll acceleration {res.rms['roll_acceleration']:.4g} rad/s^2 RMS"
    for p, (x, y) in v.points.items():
        acc, wk = res.rms[p + ".acceleration"], res.rms[p + ".weighted_acceleration"]
        lines.append(f"point     {p} (x = {x:g} m, y = {y:g} m): {acc:.4g} m/s^2 RMS, "
                     f"Wk-weighted {wk:.4g} m/s^2 (ISO 2631-1)")  # fmt: skip
    tracks = ""
    if v.two_tracks:
        c = res.road.track_coherence
        tracks = (f"left/right coherence {c.kind}" if c.kind != "parametric" else
                  f"left/right coherence (1 + (Omega B^{c.a:g} / {c.omega_p:g})^{c.w:g})"
                  f"^-{c.p:g}, its cross-track terms by quadrature") + "; "  # fmt: skip
    delay = ("the wheelbase delay exact (matrix exponentials of the augmented Lyapunov "
             "system); ") if res.method == "exact" else (
             f"the wheelbase delay by Pade approximants (largest RMS error against exact "
             f"{res.pade_error:.2g}); ")  # fmt: skip
    how = (f"Newton converged in {res.iterations} iterations; " if res.closure == "gaussian"
           else "the corner closure (each strut's force regressed on its corner's states by the "
           "derived closure of its corner, nothing fitted: lambda and k are its regression on "
           "the deflection and its velocity; docs/vehicle-closure.md); ")  # fmt: skip
    lines += ["", how + delay + tracks +
                  "RMS values about the mean; the relative dynamic load is the dynamic tire "
                  "force over the wheel's static load."]  # fmt: skip
    out = []
    for line in lines:
        out += _wrap(line, "") if len(line) > 100 else [line]
    return "\n".join(out)


def vehicle_simulation_text(res, source="", version="") -> str:
    """The report of ``suspension-tf simulate --vehicle``: Monte Carlo beside the linearization."""
    lines = [f"suspension_tf {version} - Monte Carlo of the whole vehicle {source}".rstrip(), "",
             f"{res.runs} runs x {res.duration:g} s (after {res.transient:g} s), dt "
             f"{res.dt:g} s, {res.spring} gas spring; {res.elapsed:.3g} s wall time", "",
             f"{'output':36s} {'Monte Carlo':>12s} {'+- SE':>9s} {'linearized':>12s} "
             f"{'error':>8s}"]  # fmt: skip
    for key, value in res.rms.items():
        pred = None if res.prediction is None else res.prediction[key]
        err = "" if pred is None or value == 0.0 else f"{pred / value - 1.0:+8.2%}"
        lines.append(f"{key:36s} {value:12.5g} {res.rms_stderr[key]:9.2g} "
                     f"{'' if pred is None else format(pred, '12.5g'):>12s} {err:>8s}")  # fmt: skip
    lines += ["", "mean strut deflection (m): Monte Carlo, linearized"]
    for wheel in res.prediction_mean_deflection or {}:
        key = f"{wheel}.suspension_deflection"
        lines.append(f"  {wheel:14s} {res.mean[key]:11.4g} +- {res.mean_stderr[key]:.2g}  "
                     f"{res.prediction_mean_deflection[wheel]:11.4g}")  # fmt: skip
    for key, value in res.events.items():
        lines.append(f"{key:36s} {value:12.4g} +- {res.events_stderr[key]:.2g}")
    lines += ["", "RMS about the mean: accelerations m/s^2 (pitch and roll rad/s^2), "
              "deflections m, velocities m/s, relative dynamic load 1. " + res.prediction_note
              + "."]  # fmt: skip
    return "\n".join(lines)
