"""Command line: ``suspension-tf analyze | simulate | sweep | match``.

Every quantity is in SI units (the help of each flag names its unit and default). Bad input
exits with code 2 and one line on stderr; validity warnings go one per line to stderr with exit
code 0.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import traceback
import warnings

import numpy as np

from .errors import ParameterError, SuspensionTFError, SuspensionTFWarning
from .model.suspension import STANDARD_GRAVITY, HydropneumaticSuspension
from .road.iso8608 import ROAD_CLASSES, ISO8608Road

__all__ = ["build_parser", "main"]

_PAPER = HydropneumaticSuspension.paper()


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line on stderr, exit code 2.

    It reads negative numbers in scientific notation (``-1e-6``) as values, not as options, so
    that the value's own range check speaks.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def error(self, message):
        raise _UsageError(message)


class _UsageError(Exception):
    pass


_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def _repeated_flag(argv):
    """The first option given twice in ``argv`` (its later value would silently win), or None."""
    seen = set()
    for token in argv:
        if token == "--":
            break
        if token.startswith("--") and len(token) > 2:
            flag = token.split("=", 1)[0]
            if flag in seen:
                return flag
            seen.add(flag)
    return None


_PYTHON_TO_FLAGS = (
    (re.compile(r"\bloop=True\b"), "--loop-profile"),
    (
        re.compile(r"\b(spring|closure|road_model|convention)='([\w-]+)'"),
        lambda m: f"--{m.group(1).replace('_', '-')} {m.group(2)}",
    ),
    (re.compile(r"\bgive stroke=$"), "give --stroke"),
    (re.compile(r"derived_closure\(\.\.\., order=\d+\); "), ""),
    (re.compile(r"linearize\(\.\.\., closure_order=(\d+)\)"), r"--closure-order \1"),
    (re.compile(r"\bclosure_order( =| must)"), r"--closure-order\1"),
)


def _cli_words(text: str) -> str:
    """A library message in the command line's words: flags, not Python arguments."""
    for pattern, repl in _PYTHON_TO_FLAGS:
        text = pattern.sub(repl, text)
    return text


class _Formatter(argparse.HelpFormatter):
    def __init__(self, prog):
        super().__init__(prog, max_help_position=34, width=100)


# --- arguments --------------------------------------------------------------------------------
_SUSPENSION_FLAGS = (
    # flag, field, unit, help
    ("--sprung-mass", "sprung_mass", "kg", "sprung (body) mass m2"),
    ("--unsprung-mass", "unsprung_mass", "kg", "unsprung (wheel) mass m1"),
    ("--tire-stiffness", "tire_stiffness", "N/m", "tire stiffness kt"),
    ("--piston-area", "piston_area", "m^2", "equivalent piston area A"),
    ("--gas-volume", "gas_volume", "m^3", "gas volume at static equilibrium V0"),
    ("--polytropic-index", "polytropic_index", "-", "polytropic index n of the gas (> 1)"),
    ("--tire-damping", "tire_damping", "N*s/m", "tire damping ct (0: the paper's tire)"),
)


def _number(text):
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid float value: {text!r}") from None


def _values(text):
    """A sweep value: one number, a comma list, or start:stop:num (inclusive linspace)."""
    text = text.strip()
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise argparse.ArgumentTypeError(f"expected start:stop:num, got {text!r}")
        start, stop = _number(parts[0]), _number(parts[1])
        try:
            num = int(parts[2])
        except ValueError:
            raise argparse.ArgumentTypeError(f"num must be an integer in {text!r}") from None
        if num < 1:
            raise argparse.ArgumentTypeError(f"num must be >= 1 in {text!r}")
        return list(np.linspace(start, stop, num))
    return [_number(t) for t in text.split(",")]


def _add_suspension_arguments(p, sweep=False):
    conv = _values if sweep else _number
    metavar = "V[,V...|A:B:N]" if sweep else None
    # argparse does not wrap a group's title, only its description
    g = p.add_argument_group(
        "suspension",
        "Defaults: the paper's Table 2, with the sprung mass 3250 kg and the unsprung 650 kg, "
        "which the table prints the other way round.",
    )
    for flag, field, unit, text in _SUSPENSION_FLAGS:
        g.add_argument(
            flag,
            type=conv,
            default=None,
            metavar=metavar,
            help=f"{text}, {unit} (default {getattr(_PAPER, field):g})",
        )
    damp = g.add_mutually_exclusive_group()
    damp.add_argument(
        "--hydraulic-damping",
        type=conv,
        default=None,
        metavar=metavar,
        help=f"quadratic orifice damping R, N*s^2/m^2 (default {_PAPER.hydraulic_damping:g})",
    )
    damp.add_argument(
        "--orifice-area",
        type=conv,
        default=None,
        metavar=metavar,
        help="orifice area Ac, m^2: sets R = (A/(Cd Ac))^2 rho A/2 (Eq. 5) with Cd = 0.65 and "
        "the oil density below (default: R is given)",
    )
    g.add_argument(
        "--oil-density",
        type=conv,
        default=None,
        metavar=metavar,
        help="oil density rho, kg/m^3, with --orifice-area (default 880)",
    )
    g.add_argument(
        "--friction",
        type=conv,
        default=None,
        metavar=metavar,
        help=f"Coulomb friction force Ff, N (default {_PAPER.friction_force:g})",
    )
    g.add_argument(
        "--gravity",
        type=conv,
        default=None,
        metavar=metavar,
        help=f"gravity g, m/s^2 (default {STANDARD_GRAVITY:g})",
    )
    g.add_argument(
        "--tire-contact",
        choices=["bilateral", "unilateral"],
        default="bilateral",
        help="bilateral: the paper's tire, which also pulls the wheel down; unilateral: a "
        "tire that only pushes (its force kt z1 + (m1 + m2) g never below 0 N), so the "
        "wheel leaves the road (default bilateral)"
        + ("; one for the whole sweep" if sweep else ""),
    )
    _add_strut_arguments(p, conv, metavar)


def _add_strut_arguments(p, conv, metavar):
    g = p.add_argument_group(
        "real strut (default: the paper's symmetric orifice, no table, no bump stops)"
    )
    for flag, text in (
        ("--compression-damping", "orifice coefficient in compression Rc (dz2/dt > 0), "
                                  "N*s^2/m^2; with --rebound-damping, instead of "
                                  "--hydraulic-damping (default: R both ways)"),
        ("--rebound-damping", "orifice coefficient in rebound Rr (dz2/dt < 0), N*s^2/m^2; "
                              "with --compression-damping (default: R)"),
        ("--bump-stop-clearance", "clearance from static to both bump stops, m "
                                  "(needs --bump-stop-stiffness; default: no stops)"),
        ("--bump-stop-compression", "clearance to the compression stop sc, m (instead of "
                                    "--bump-stop-clearance, to differ; default: none)"),
        ("--bump-stop-extension", "clearance to the extension stop se, m (instead of "
                                  "--bump-stop-clearance, to differ; default: none)"),
        ("--bump-stop-stiffness", "bump-stop stiffness kb, N/m (default: no stops)"),
    ):  # fmt: skip
        g.add_argument(flag, type=conv, default=None, metavar=metavar, help=text)
    g.add_argument(
        "--damper-table",
        metavar="FILE.csv",
        default=None,
        help="measured damper: CSV of velocity (m/s) and force (N) rows, linear between rows, "
        "velocity positive in compression and force positive resisting it (rebound rows "
        "negative in both); added to the orifice, whose R then defaults to 0 (default: no table)",
    )


def _add_road_arguments(p, sweep=False):
    conv = _values if sweep else _number
    metavar = "V[,V...|A:B:N]" if sweep else None
    g = p.add_argument_group("road (ISO 8608)")
    which = g.add_mutually_exclusive_group()
    if sweep:
        which.add_argument(
            "--road-class",
            default=None,
            metavar="C[,C...]",
            help="ISO 8608 classes A-H at their geometric-mean roughness, comma list (default C)",
        )
    else:
        which.add_argument(
            "--road-class",
            default=None,
            type=str.upper,
            choices=list(ROAD_CLASSES),
            metavar="{A-H}",  # the usage line cannot wrap inside the group: keep it short
            help="ISO 8608 class A-H at its geometric-mean roughness, either case (default C)",
        )
    which.add_argument(
        "--road-roughness",
        type=conv,
        default=None,
        metavar=metavar or "GD",
        help="roughness Gd(n0) at n0 = 0.1 cycles/m, m^3, one-sided spatial PSD "
        "(default: the class's)",
    )
    if not sweep:
        which.add_argument(
            "--road-profile",
            default=None,
            metavar="FILE",
            help="a measured road: two-column text/CSV file of distance (m) and elevation "
            "(m); its measured spectrum drives the linearization, the profile itself the "
            "simulation (default: none, an ISO 8608 road)",
        )
        g.add_argument(
            "--profile-units",
            default="m",
            metavar="U[,U]",
            help="unit of both columns of --road-profile, or distance,elevation: m, mm, cm, km, "
            "in, ft (default m)",
        )
    g.add_argument(
        "--speed",
        type=conv,
        default=None,
        metavar=metavar,
        help="vehicle speed v, m/s (default 20)",
    )
    g.add_argument(
        "--road-model",
        choices=["filtered", "white"],
        default="filtered",
        help="filtered: first-order filtered noise (Eq. 34); white: white road "
        "velocity (Eq. 28) (default filtered)",
    )
    g.add_argument(
        "--cutoff",
        type=conv,
        default=None,
        metavar=metavar,
        help="low cut-off n00 of the filtered model, cycles/m (default 0.011)",
    )
    g.add_argument(
        "--convention",
        choices=["iso", "paper"],
        default="iso",
        help="PSD convention: iso = ISO 8608 one-sided; paper = 2x, as Eq. 31 (default iso)",
    )
    g.add_argument(
        "--coherence",
        type=_coherence,
        default="loehe-zehelein",
        metavar="NAME|OMEGA_P,P,A[,W]",
        help="left/right track coherence of a two-track --vehicle (normalised cross-spectrum): "
        "identical, uncorrelated, loehe-zehelein (the class's preset; uncorrelated for F-H) "
        "or the parameters of (1 + (Omega B^a / Omega_p)^w)^-p, Omega_p in rad "
        "(default loehe-zehelein)",
    )


def _closure_order(text):
    """--closure-order: an int (the library checks its range and the closure)."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"must be an even integer in [2, 10], got {text!r}"
        ) from None


def _add_closure(p, what="the linearization"):
    p.add_argument(
        "--closure",
        choices=["gaussian", "non-gaussian", "fitted"],
        default="gaussian",
        help=f"closure of {what}: gaussian = the paper's (Gaussian deflection velocity); "
        "non-gaussian = derived from the moment equations over the whole state, nothing "
        "fitted, any strut and either tire (docs/derived-closure.md; with --vehicle, each "
        "strut's corner: docs/vehicle-closure.md); fitted = the semi-empirical closure for "
        "the paper's strut (docs/validation.md) (default gaussian)",
    )
    p.add_argument(
        "--closure-order",
        type=_closure_order,
        default=None,
        metavar="N",
        help="with --closure non-gaussian: the series' order, an even integer 2-10 (default 8, "
        "continued to the grid-led 14 where 8 has not settled); a lower order is a coarser "
        "truncation, for a design whose order 8 has no solution",
    )


def _add_stroke(p, sweep=False):
    p.add_argument(
        "--stroke",
        type=_values if sweep else _number,
        default=None,
        metavar="V[,V...|A:B:N]" if sweep else None,
        help="available stroke from static in both directions, m: adds the bump-stop "
        "contact rate per km and the time beyond the stops (default: none)",
    )


def _suspension(args) -> HydropneumaticSuspension:
    common = {
        field: (getattr(_PAPER, field) if getattr(args, field) is None else getattr(args, field))
        for _, field, _, _ in _SUSPENSION_FLAGS
    }
    common["friction_force"] = _PAPER.friction_force if args.friction is None else args.friction
    common["gravity"] = STANDARD_GRAVITY if args.gravity is None else args.gravity
    common["tire_contact"] = getattr(args, "tire_contact", "bilateral")
    if args.orifice_area is not None:
        rho = 880.0 if args.oil_density is None else args.oil_density
        return HydropneumaticSuspension.from_orifice(
            orifice_area=args.orifice_area, oil_density=rho, **common
        )
    if args.oil_density is not None:
        raise ParameterError("--oil-density needs --orifice-area (it sets R by Eq. 5)")
    strut = _strut_options(args)
    default_r = 0.0 if "damper_table" in strut else _PAPER.hydraulic_damping
    if "compression_damping" in strut:
        default_r = 0.5 * (strut["compression_damping"] + strut["rebound_damping"])
    r = default_r if args.hydraulic_damping is None else args.hydraulic_damping
    return HydropneumaticSuspension(hydraulic_damping=r, **common, **strut)


def _strut_options(args):
    """The real-strut fields of the flags, checked for the combinations that contradict."""
    out = {}
    rc, rr = args.compression_damping, args.rebound_damping
    if (rc is None) != (rr is None):
        raise ParameterError("give --compression-damping and --rebound-damping together")
    if rc is not None:
        if args.hydraulic_damping is not None or args.orifice_area is not None:
            raise ParameterError(
                "give --hydraulic-damping (or --orifice-area) or the pair --compression-damping "
                "--rebound-damping, not both"
            )
        out.update(compression_damping=rc, rebound_damping=rr)
    s, sc, se = args.bump_stop_clearance, args.bump_stop_compression, args.bump_stop_extension
    if s is not None and (sc is not None or se is not None):
        raise ParameterError(
            "give --bump-stop-clearance (both stops) or --bump-stop-compression / "
            "--bump-stop-extension, not both"
        )
    if s is not None:
        sc = se = s
    if sc is not None:
        out["bump_stop_compression"] = sc
    if se is not None:
        out["bump_stop_extension"] = se
    if args.bump_stop_stiffness is not None:
        out["bump_stop_stiffness"] = args.bump_stop_stiffness
    table = _table_of(args)
    if table is not None:
        out["damper_table"] = table
    return out


def _coherence(text):
    if "," not in text:
        return text
    try:
        return tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--coherence {text!r}: give a name or OMEGA_P,P,A[,W] as numbers"
        ) from None


def _road(args):
    if getattr(args, "road_profile", None) is not None:
        return _measured_road(args)
    if args.road_model == "white" and args.cutoff is not None:
        raise _UsageError("--cutoff is the filtered road's low cut-off; --road-model white has "
                          "none (drop --cutoff, or use --road-model filtered)")  # fmt: skip
    return ISO8608Road(
        road_class=args.road_class,
        roughness=args.road_roughness,
        speed=20.0 if args.speed is None else args.speed,
        model=args.road_model,
        cutoff=0.011 if args.cutoff is None else args.cutoff,
        convention=args.convention,
        coherence=getattr(args, "coherence", "loehe-zehelein"),
    )


def _measured_road(args):
    from .road.measured import MeasuredRoad
    from .road.profile import RoadProfile

    for flag, value, default in (("--road-model", args.road_model, "filtered"),
                                 ("--cutoff", args.cutoff, None),
                                 ("--convention", args.convention, "iso")):  # fmt: skip
        if value != default:
            raise _UsageError(f"{flag} describes an ISO 8608 road; it does not apply to "
                              "--road-profile")  # fmt: skip
    units = args.profile_units
    profile = RoadProfile.read(args.road_profile, units=tuple(units.split(",")) if "," in units
                               else units)  # fmt: skip
    return MeasuredRoad(profile, speed=20.0 if args.speed is None else args.speed)


# --- commands ---------------------------------------------------------------------------------
def _version():
    from . import __version__

    return __version__


def _emit_warnings(ws):
    for w in ws:
        print(f"suspension-tf: warning: {_cli_words(str(w))}", file=sys.stderr)


def _check_plot_folder(folder):
    if folder and os.path.exists(folder) and not os.path.isdir(folder):
        raise ParameterError(f"--plots {folder}: exists and is not a directory")


def _analyze(args) -> int:
    from .linearization.quarter_car import linearize
    from .report import analyze_json, analyze_text

    if args.vehicle is not None:
        return _analyze_vehicle(args)
    if args.delay_method != "exact" or args.pade_order != 10:
        raise _UsageError("--delay-method and --pade-order apply to --vehicle (a quarter car has "
                          "no wheelbase delay)")  # fmt: skip
    _check_plot_folder(args.plots)
    susp, road = _suspension(args), _road(args)
    res = linearize(susp, road, spring=args.spring, stroke=args.stroke, closure=args.closure,
                    closure_order=args.closure_order)  # fmt: skip
    if args.plots:
        _write_plots(res, args.plots)
    extra = {"stroke": args.stroke} if args.stroke is not None else {}
    if args.closure_order is not None:
        extra["closure_order"] = args.closure_order
    if args.json:
        print(json.dumps(analyze_json(res, **extra), indent=2))
    else:
        print(analyze_text(res, _version()))
        if args.plots:
            print(f"\nplots written to {args.plots}/")
    _emit_warnings(res.warnings)
    return 0


def _vehicle_of(args, closures=("gaussian", "non-gaussian"), orders=False):
    """The --vehicle file's Vehicle, refusing the quarter car's flags beside it (a --closure
    not in ``closures``; --closure-order unless ``orders``, with --closure non-gaussian)."""
    from .model.vehicle_file import read_vehicle

    given = [flag for flag, field, _, _ in _SUSPENSION_FLAGS if getattr(args, field) is not None]
    own = ("hydraulic_damping", "orifice_area", "friction", "stroke", "plots")
    if not orders or args.closure != "non-gaussian":
        own += ("closure_order",)
    given += [f"--{n.replace('_', '-')}" for n in own
              if getattr(args, n, None) is not None]  # fmt: skip
    if getattr(args, "loop_profile", False):
        given.append("--loop-profile")
    if getattr(args, "tire_contact", "bilateral") != "bilateral":
        given.append("--tire-contact (give each [[axle]] a tire_contact)")
    if (
        orders
        and getattr(args, "closure_order", None) is not None
        and args.closure != "non-gaussian"
    ):
        raise _UsageError("--closure-order applies with --closure non-gaussian (the series "
                          "order of the corner closure's corners)")  # fmt: skip
    closure = args.closure not in closures
    if given or closure or args.road_profile is not None:
        extra = given[0] if given else (f"--closure {args.closure}" if closure else
                                        "--road-profile")  # fmt: skip
        which = " or ".join(closures)
        raise _UsageError(f"{extra} does not apply to --vehicle (the file gives the vehicle; "
                          f"the {which} closure on an ISO 8608 road)")  # fmt: skip
    return read_vehicle(args.vehicle)


def _simulate_vehicle(args) -> int:
    from .report import vehicle_simulation_text
    from .simulation.vehicle import simulate_vehicle

    vehicle = _vehicle_of(args)
    res = simulate_vehicle(vehicle, _road(args), duration=args.duration, dt=args.dt,
                           runs=args.runs, seed=args.seed, transient=args.transient,
                           spring=args.spring, prediction=args.prediction,
                           max_steps=args.max_steps, closure=args.closure)  # fmt: skip
    if args.json:
        units = {"rms": "heave and point accelerations m/s^2, pitch and roll rad/s^2, "
                 "deflections m, velocities m/s, relative dynamic load 1 (the same for "
                 "rms_stderr, mean, mean_stderr, prediction)",
                 "events": "fractions of the samples, 1", "prediction_mean_deflection": "m",
                 "duration": "s", "dt": "s", "transient": "s", "elapsed": "s"}  # fmt: skip
        print(json.dumps({"vehicle": str(args.vehicle), **res.as_dict(), "units": units},
                         indent=2))  # fmt: skip
    else:
        print(vehicle_simulation_text(res, args.vehicle, _version()))
    return 0


def _analyze_vehicle(args) -> int:
    from .linearization.vehicle import linearize_vehicle
    from .report import vehicle_json, vehicle_text

    vehicle = _vehicle_of(args, orders=True)
    road = _road(args)
    res = linearize_vehicle(vehicle, road, spring=args.spring, method=args.delay_method,
                            pade_order=args.pade_order, closure=args.closure,
                            closure_order=args.closure_order)  # fmt: skip
    if args.json:
        print(json.dumps(vehicle_json(res, args.vehicle), indent=2))
    else:
        print(vehicle_text(res, args.vehicle, _version()))
    return 0


def _write_plots(res, folder):
    from .plots import bode_plot, psd_plot

    os.makedirs(folder, exist_ok=True)
    bode_plot(res.car).savefig(os.path.join(folder, "bode.png"), dpi=110)
    psd_plot(res.car, res.road).savefig(os.path.join(folder, "psd.png"), dpi=110)


def _simulate(args) -> int:
    from .report import simulate_json, simulate_text
    from .simulation.monte_carlo import simulate

    if args.vehicle is not None:
        return _simulate_vehicle(args)
    _check_plot_folder(args.plots)
    susp, road = _suspension(args), _road(args)
    res = simulate(
        susp,
        road,
        duration=args.duration,
        dt=args.dt,
        runs=args.runs,
        seed=args.seed,
        transient=args.transient,
        spring=args.spring,
        prediction=args.prediction,
        progress=None if args.progress is None else args.progress == "on",
        stroke=args.stroke,
        max_steps=args.max_steps,
        closure=args.closure,
        loop=args.loop_profile,
        closure_order=args.closure_order,
    )
    if args.plots:
        _write_simulation_plots(res, args)
    from .linearization.closure import default_spring

    prediction = default_spring(args.prediction, args.closure, simulated=args.spring)
    extra = dict(spring=args.spring, prediction=prediction, closure=args.closure)
    if args.closure_order is not None:
        extra["closure_order"] = args.closure_order
    if args.stroke is not None:
        extra["stroke"] = args.stroke
    if args.json:
        print(json.dumps(simulate_json(res, susp, road, **extra), indent=2))
    else:
        print(simulate_text(res, susp, road, _version()))
    _emit_warnings(res.warnings)
    return 0


def _write_simulation_plots(res, args):
    from .plots import monte_carlo_plot, time_history_plot
    from .simulation.monte_carlo import time_history

    os.makedirs(args.plots, exist_ok=True)
    monte_carlo_plot(res).savefig(os.path.join(args.plots, "monte_carlo.png"), dpi=110)
    hist = time_history(
        _suspension(args),
        _road(args),
        duration=min(args.duration, 10.0),
        dt=args.dt,
        seed=args.seed,
        transient=args.transient,
        spring=args.spring,
    )
    time_history_plot(hist).savefig(os.path.join(args.plots, "time_history.png"), dpi=110)


_SWEEP_FIELDS = {
    "sprung_mass": "sprung_mass",
    "unsprung_mass": "unsprung_mass",
    "tire_stiffness": "tire_stiffness",
    "piston_area": "piston_area",
    "gas_volume": "gas_volume",
    "polytropic_index": "polytropic_index",
    "hydraulic_damping": "hydraulic_damping",
    "orifice_area": "orifice_area",
    "oil_density": "oil_density",
    "friction": "friction_force",
    "gravity": "gravity",
    "tire_damping": "tire_damping",
    "road_roughness": "roughness",
    "speed": "speed",
    "cutoff": "cutoff",
    "stroke": "stroke",
    "compression_damping": "compression_damping",
    "rebound_damping": "rebound_damping",
    "bump_stop_clearance": "bump_stop_clearance",
    "bump_stop_compression": "bump_stop_compression",
    "bump_stop_extension": "bump_stop_extension",
    "bump_stop_stiffness": "bump_stop_stiffness",
}


def _table_of(args):
    """The --damper-table, its warnings (a force at zero velocity) printed one line each."""
    if args.damper_table is None:
        return None
    from .model.damper_table import DamperTable

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SuspensionTFWarning)
        table = DamperTable.from_csv(args.damper_table)
    for w in caught:
        print(f"suspension-tf: warning: {w.message}", file=sys.stderr)
    return table


def _sweep(args) -> int:
    from .linearization.batch import sweep

    if args.oil_density is not None and args.orifice_area is None:
        raise ParameterError("--oil-density needs --orifice-area (it sets R by Eq. 5)")
    # the product's order: suspension flags, then the road (class first), then the stroke;
    # the last varies fastest
    grid = {}
    for attr, name in _SWEEP_FIELDS.items():
        if attr == "road_roughness" and args.road_class is not None:
            classes = [c.strip().upper() for c in args.road_class.split(",")]
            bad = [c for c in classes if c not in ROAD_CLASSES]
            if bad:
                raise ParameterError(
                    f"--road-class must be a comma list of {', '.join(ROAD_CLASSES)}, got "
                    f"{bad[0]!r}"
                )
            grid["road_class"] = classes
        value = getattr(args, attr)
        if value is not None:
            grid[name] = value
    if not grid:
        grid = {"speed": [20.0]}
    if args.output and os.path.isdir(args.output):
        raise ParameterError(f"--output {args.output}: is a directory")
    res = sweep(
        grid,
        spring=args.spring,
        model=args.road_model,
        convention=args.convention,
        progress=None if args.progress is None else args.progress == "on",
        chunk_size=args.chunk_size,
        closure=args.closure,
        damper_table=_table_of(args),
        tire_contact=args.tire_contact,
        closure_order=args.closure_order,
    )
    if args.json:
        text = json.dumps(res.to_json(), indent=1, allow_nan=False)
    else:
        text = res.to_csv()
    if args.output:
        with open(args.output, "w", encoding="utf-8", newline="") as fh:
            fh.write(text if text.endswith("\n") else text + "\n")
    else:
        sys.stdout.write(text if text.endswith("\n") else text + "\n")
    failed = int(np.count_nonzero(res.failed))
    if failed:
        print(
            f"suspension-tf: warning: {failed} of {len(res)} designs have no linearization "
            "(see the error column)",
            file=sys.stderr,
        )
    warned = int(np.count_nonzero(np.asarray(res["warnings"], dtype=str) != ""))
    if warned:
        print(
            f"suspension-tf: warning: {warned} of {len(res)} designs fail a validity check "
            "(see the warnings column; docs/validity.md)",
            file=sys.stderr,
        )
    return 0


def _match(args) -> int:
    from .design.matching import match
    from .linearization.quarter_car import linearize
    from .report import analyze_json, analyze_text

    for flag, value in (("--hydraulic-damping", args.hydraulic_damping),
                        ("--orifice-area", args.orifice_area),
                        ("--gas-volume", args.gas_volume)):  # fmt: skip
        if value is not None:
            raise _UsageError(f"{flag} is what match computes: do not give it")
    susp, road = _suspension(args), _road(args)
    design = match(
        susp,
        road,
        damping_ratio=args.damping_ratio,
        frequency_ratio=args.frequency_ratio,
        spring=args.spring,
        closure=args.closure,
        closure_order=args.closure_order,
    )
    res = linearize(design, road, spring=args.spring, stroke=args.stroke, closure=args.closure,
                    closure_order=args.closure_order)  # fmt: skip
    ac = design.orifice_area()
    if args.json:
        given = {} if args.closure_order is None else {"closure_order": args.closure_order}
        out = analyze_json(
            res, damping_ratio=args.damping_ratio, frequency_ratio=args.frequency_ratio, **given
        )
        out["matched"] = {
            "hydraulic_damping": design.hydraulic_damping,
            "orifice_area": ac,
            "gas_volume": design.gas_volume,
        }
        out["units"]["matched"] = {
            "hydraulic_damping": "N*s^2/m^2",
            "orifice_area": "m^2",
            "gas_volume": "m^3",
        }
        print(json.dumps(out, indent=2))
    else:
        print(
            f"matched design for xi_e = {args.damping_ratio:g}, gamma = "
            f"{args.frequency_ratio:g} ({res.spring} spring, {args.closure} closure)\n"
            f"  orifice coefficient R  {design.hydraulic_damping:.6g} N*s^2/m^2\n"
            f"  orifice area Ac        {ac * 1e6:.6g} mm^2 (Eq. 5, rho 880 kg/m^3, Cd 0.65)\n"
            f"  gas volume V0          {design.gas_volume * 1e3:.6g} L "
            f"({design.gas_volume:.6g} m^3)\n"
        )
        print(analyze_text(res, _version()))
    _emit_warnings(res.warnings)
    return 0


# --- parser -----------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    """The ``suspension-tf`` argument parser."""
    parser = _Parser(
        prog="suspension-tf",
        formatter_class=_Formatter,
        description="Nonlinear hydropneumatic suspension on an ISO 8608 random road, by "
        "statistical linearization (Zhang, Cao & Ruan 2018). SI units throughout.",
    )
    parser.add_argument("--version", action="version", version=f"suspension-tf {_version()}")
    parser.add_argument(
        "--debug",
        action="store_true",
        help="show the traceback of an internal error (default: one line)",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    for add in (_add_analyze, _add_simulate, _add_sweep, _add_match, _add_road):
        add(sub)
    return parser


def _add_analyze(sub):
    """The ``analyze`` command: one design's linearization."""
    a = sub.add_parser(
        "analyze",
        formatter_class=_Formatter,
        help="equivalent linear suspension and RMS responses",
        description="Equivalent linear suspension and RMS responses, on the paper's vehicle "
        "(Table 2) on a class C road at 20 m/s unless told otherwise.",
    )
    _add_suspension_arguments(a)
    _add_road_arguments(a)
    a.add_argument(
        "--spring",
        choices=["taylor", "gaussian"],
        default=None,
        help="taylor: the paper's two-term Taylor gas spring; gaussian: the full "
        "gas law (default taylor with --closure gaussian, gaussian with non-gaussian)",
    )
    _add_stroke(a)
    _add_closure(a)
    a.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object (SI units, with inputs and units)",
    )
    a.add_argument("--plots", metavar="DIR", help="write bode.png and psd.png to DIR")
    a.add_argument(
        "--vehicle",
        metavar="FILE.toml",
        default=None,
        help="a whole vehicle (half car, full car, multi-axle truck) from a TOML "
        "file, every strut linearized at once with the wheelbase delay exact "
        "(default: the quarter car of the flags)",
    )
    a.add_argument(
        "--delay-method",
        choices=["exact", "pade"],
        default="exact",
        help="with --vehicle: the wheelbase delay exact (matrix exponentials), or by a Pade "
        "approximant of --pade-order, reporting its error against exact (default exact)",
    )
    a.add_argument(
        "--pade-order",
        type=int,
        default=10,
        help="order N of the [N/N] Pade delay, 1-40 (default 10)",
    )
    a.set_defaults(func=_analyze)


def _add_simulate(sub):
    """The ``simulate`` command: Monte Carlo beside the linearization."""
    s = sub.add_parser(
        "simulate",
        formatter_class=_Formatter,
        help="Monte Carlo of the nonlinear model, beside the linearization",
        description="Monte Carlo ensemble of the nonlinear quarter car (Eq. 1-6) in time, with "
        "the statistical linearization's prediction beside it.",
    )
    _add_suspension_arguments(s)
    _add_road_arguments(s)
    s.add_argument(
        "--spring",
        choices=["exact", "taylor"],
        default="exact",
        help="gas spring simulated: the exact gas law or its two-term Taylor series "
        "(default exact)",
    )
    s.add_argument(
        "--prediction",
        choices=["taylor", "gaussian"],
        default=None,
        help="spring of the linearization shown beside the Monte Carlo values (default "
        "taylor with --closure gaussian; with non-gaussian the simulated --spring's law, "
        "gaussian for exact; gaussian with fitted)",
    )
    _add_stroke(s)
    _add_closure(s, "the linearization shown beside the Monte Carlo")
    s.add_argument("--runs", type=int, default=16, help="independent runs (>= 2; default 16)")
    s.add_argument(
        "--duration", type=_number, default=60.0, help="recorded length of each run, s (default 60)"
    )
    s.add_argument("--dt", type=_number, default=1e-3, help="time step, s (default 0.001)")
    s.add_argument(
        "--seed", type=int, default=0, help="root seed, a non-negative integer (default 0)"
    )
    s.add_argument(
        "--transient", type=_number, default=5.0, help="discarded start of each run, s (default 5)"
    )
    s.add_argument(
        "--max-steps",
        type=_number,
        default=2e11,
        help="refuse runs of more trajectory-steps (runs x steps) than this "
        "(default 2e11, about 1.5 h)",
    )
    s.add_argument(
        "--loop-profile",
        action="store_true",
        help="with --road-profile: repeat the profile when the runs need more than its length "
        "(default: refuse, with the length they need)",
    )
    s.add_argument(
        "--progress",
        choices=["on", "off"],
        default=None,
        help="progress bar on stderr (default: on for long runs on a terminal)",
    )
    s.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object (SI units): rms, rms_stderr, inputs, units, ...",
    )
    s.add_argument("--plots", metavar="DIR", help="write monte_carlo.png and time_history.png")
    s.add_argument(
        "--vehicle",
        metavar="FILE.toml",
        default=None,
        help="Monte Carlo of a whole vehicle (half car, full car, multi-axle truck) from a TOML "
        "file, each run on its own road tracks in space (default: the quarter car of the flags)",
    )
    s.set_defaults(func=_simulate)


def _add_sweep(sub):
    """The ``sweep`` command: the Cartesian product of value lists."""
    w = sub.add_parser(
        "sweep",
        formatter_class=_Formatter,
        help="linearize every combination of the given values (CSV or JSON rows)",
        description="Statistical linearization of the Cartesian product of the values given. "
        "Every numeric flag takes one value, a comma list or start:stop:num (inclusive "
        "linspace); --road-class a comma list. One row per combination with the columns of "
        "linearize_batch (inputs under their field names: friction_force for --friction, "
        "roughness for --road-roughness), in the order of the flags below, the last varying "
        "fastest.",
    )
    _add_suspension_arguments(w, sweep=True)
    _add_road_arguments(w, sweep=True)
    w.add_argument(
        "--spring",
        choices=["taylor", "gaussian"],
        default=None,
        help="spring of the linearization (default taylor with --closure gaussian, "
        "gaussian with non-gaussian)",
    )
    _add_stroke(w, sweep=True)
    _add_closure(w)
    w.add_argument(
        "--json", action="store_true", help="print a JSON array of row objects instead of CSV"
    )
    w.add_argument("--output", metavar="FILE", help="write to FILE instead of stdout")
    w.add_argument(
        "--chunk-size",
        type=int,
        default=50_000,
        help="designs per chunk, bounds the memory (default 50000)",
    )
    w.add_argument(
        "--progress",
        choices=["on", "off"],
        default=None,
        help="progress on stderr: a bar on a terminal (after the first second), else a line "
        "every 5 s (default on; off: nothing)",
    )
    w.set_defaults(func=_sweep)


def _add_match(sub):
    """The ``match`` command: the R and V0 for a target damping and frequency ratio."""
    m = sub.add_parser(
        "match",
        formatter_class=_Formatter,
        help="orifice and gas volume for a target damping ratio and frequency ratio",
        description="The orifice coefficient R (and orifice area) and gas volume V0 that give "
        "the target equivalent damping ratio and frequency ratio on the road, and the "
        "linearization of that design.",
    )
    m.add_argument(
        "--damping-ratio",
        type=_number,
        required=True,
        help="target equivalent damping ratio xi_e, dimensionless",
    )
    m.add_argument(
        "--frequency-ratio",
        type=_number,
        required=True,
        help="target frequency ratio gamma = omega_0/omega_t, dimensionless",
    )
    _add_suspension_arguments(m)
    _add_road_arguments(m)
    m.add_argument(
        "--spring",
        choices=["taylor", "gaussian"],
        default=None,
        help="spring of the linearization to match (default taylor with --closure gaussian, "
        "gaussian with non-gaussian)",
    )
    _add_stroke(m)
    _add_closure(m, "the linearization to match (non-gaussian: Newton from the Gaussian match)")
    m.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
    m.set_defaults(func=_match)


def _add_road(sub):
    """The ``road`` command: a measured profile's class, waviness and IRI."""
    r = sub.add_parser(
        "road",
        formatter_class=_Formatter,
        help="ISO 8608 class, waviness and IRI (ASTM E1926) of a measured road profile",
        description="Read a road profile (two columns: distance, elevation; text or CSV) and "
        "report its ISO 8608 fit (class, roughness Gd(n0) in m^3 at n0 = 0.1 cycles/m, "
        "waviness w, the band fitted; one-sided spatial PSD) and its International Roughness "
        "Index in m/km (ASTM E1926), for the whole profile and per segment.",
    )
    r.add_argument("file", metavar="FILE", help="the profile file")
    r.add_argument(
        "--segment-length",
        type=_number,
        default=None,
        help="also the IRI of fixed segments of this length, m, e.g. 100 (default: none)",
    )
    r.add_argument(
        "--units",
        default="m",
        metavar="U[,U]",
        help="unit of both columns, or distance,elevation: m, mm, cm, km, in, ft (default m)",
    )
    r.add_argument(
        "--delimiter",
        default=None,
        help="column separator (default: commas, semicolons, tabs or whitespace)",
    )
    r.add_argument("--skiprows", type=int, default=0, help="lines to skip at the top (default 0)")
    r.add_argument(
        "--columns",
        default="0,1",
        metavar="I,J",
        help="zero-based columns of distance and elevation (default 0,1)",
    )
    r.add_argument(
        "--two-slope",
        action="store_true",
        help="also fit separate waviness below and above n0 (default: one)",
    )
    r.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object: iri (m/km), segments, roughness (m^3), "
        "waviness, road_class, band (cycles/m), units",
    )
    r.add_argument(
        "--plots",
        metavar="DIR",
        help="write profile.png, psd.png (on the ISO 8608 classes) and iri.png",
    )
    r.set_defaults(func=_road_command)


def _road_command(args) -> int:
    from .report import road_json, road_text
    from .road.profile import RoadProfile

    _check_plot_folder(args.plots)
    units = tuple(args.units.split(",")) if "," in args.units else args.units
    try:
        columns = tuple(int(c) for c in args.columns.split(","))
    except ValueError:
        raise _UsageError(f"--columns must be two integers I,J, got {args.columns!r}") from None
    profile = RoadProfile.read(args.file, delimiter=args.delimiter, skiprows=args.skiprows,
                               columns=columns, units=units)  # fmt: skip
    spectrum = profile.psd()
    fit = profile.fit_iso8608(two_slope=args.two_slope)
    result = profile.iri(segment_length=args.segment_length)
    if args.plots:
        from .plots import iri_plot, profile_plot, profile_psd_plot

        os.makedirs(args.plots, exist_ok=True)
        profile_plot(profile).savefig(os.path.join(args.plots, "profile.png"), dpi=110)
        profile_psd_plot(spectrum, fit).savefig(os.path.join(args.plots, "psd.png"), dpi=110)
        iri_plot(result).savefig(os.path.join(args.plots, "iri.png"), dpi=110)
    if args.json:
        print(json.dumps(road_json(profile, fit, result), indent=2))
    else:
        print(road_text(profile, fit, result, _version()))
        if args.plots:
            print(f"\nplots written to {args.plots}/")
    return 0


def main(argv=None) -> int:
    """Entry point of ``suspension-tf``; returns the exit code.

    Bad input (a value out of range, a file that cannot be read, a design the method cannot
    linearize) exits 2 with one line on stderr; anything else is a defect of suspension_tf and
    exits 1 with one line asking for a report (``--debug`` shows the traceback).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]
    parser = build_parser()
    if not argv:
        parser.print_help()
        return 2
    try:
        repeated = _repeated_flag(argv)
        if repeated:
            raise _UsageError(f"{repeated} is given twice: give each flag once")
        args = parser.parse_args(argv)
        with warnings.catch_warnings():
            # the commands print their validity warnings themselves, one line each
            warnings.simplefilter("ignore", SuspensionTFWarning)
            return args.func(args)
    except _UsageError as exc:
        print(f"suspension-tf: error: {_cli_words(str(exc))}", file=sys.stderr)
        return 2
    except (SuspensionTFError, OSError) as exc:
        msg = " ".join(_cli_words(str(exc)).split())
        print(f"suspension-tf: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("suspension-tf: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # a defect: say so, not "bad input"
        if debug:
            traceback.print_exc()
        msg = " ".join(str(exc).split())
        print(f"suspension-tf: internal error (a defect of suspension_tf, please report it "
              f"with the command line; --debug shows the traceback): "
              f"{type(exc).__name__}: {msg}", file=sys.stderr)  # fmt: skip
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
