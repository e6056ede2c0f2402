"""Command line: ``suspension-tf analyze`` (statistical linearization on a road)."""

from __future__ import annotations

import argparse
import json
import math
import sys

from .errors import SuspensionTFError
from .linearization import linearize
from .parameters import STANDARD_GRAVITY, HydropneumaticSuspension
from .quarter_car import RESPONSE_UNITS, RESPONSES
from .road import ROAD_CLASSES, ISO8608Road

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line on stderr, exit code 2."""

    def error(self, message):
        raise _UsageError(message)


class _UsageError(Exception):
    pass


def _add_suspension_arguments(p):
    d = HydropneumaticSuspension.paper()
    g = p.add_argument_group("suspension (defaults: the paper's Table 2, masses unswapped)")
    g.add_argument("--sprung-mass", type=float, default=d.sprung_mass, help="sprung mass m2, kg")
    g.add_argument(
        "--unsprung-mass", type=float, default=d.unsprung_mass, help="unsprung mass m1, kg"
    )
    g.add_argument(
        "--tire-stiffness", type=float, default=d.tire_stiffness, help="tire stiffness kt, N/m"
    )
    g.add_argument("--piston-area", type=float, default=d.piston_area, help="piston area A, m^2")
    g.add_argument(
        "--gas-volume",
        type=float,
        default=d.gas_volume,
        help="gas volume at static equilibrium V0, m^3",
    )
    g.add_argument(
        "--polytropic-index",
        type=float,
        default=d.polytropic_index,
        help="polytropic index n of the gas (> 1), dimensionless",
    )
    damp = g.add_mutually_exclusive_group()
    damp.add_argument(
        "--hydraulic-damping",
        type=float,
        default=None,
        help=f"quadratic orifice damping R, N*s^2/m^2 (default {d.hydraulic_damping:g})",
    )
    damp.add_argument(
        "--orifice-area",
        type=float,
        default=None,
        help="orifice area Ac, m^2: derive R = (A/(Cd*Ac))^2*rho*A/2 with Cd = 0.65, "
        "rho = --oil-density",
    )
    g.add_argument(
        "--oil-density",
        type=float,
        default=880.0,
        help="oil density rho, kg/m^3 (with --orifice-area)",
    )
    g.add_argument(
        "--friction", type=float, default=d.friction_force, help="Coulomb friction force Ff, N"
    )
    g.add_argument("--gravity", type=float, default=STANDARD_GRAVITY, help="gravity g, m/s^2")


def _add_road_arguments(p):
    g = p.add_argument_group("road (ISO 8608)")
    which = g.add_mutually_exclusive_group()
    which.add_argument(
        "--road-class",
        default=None,
        choices=list(ROAD_CLASSES),
        help="ISO 8608 class at its geometric-mean roughness (default C)",
    )
    which.add_argument(
        "--road-roughness",
        type=float,
        default=None,
        help="roughness Gd(n0) at n0 = 0.1 cycles/m, m^3 (one-sided spatial PSD)",
    )
    g.add_argument("--speed", type=float, default=20.0, help="vehicle speed v, m/s (default 20)")
    g.add_argument(
        "--road-model",
        choices=["filtered", "white"],
        default="filtered",
        help="filtered: first-order filtered noise (Eq. 34, default); white: white road velocity",
    )
    g.add_argument(
        "--cutoff",
        type=float,
        default=0.011,
        help="low cut-off n00 of the filtered model, cycles/m (default 0.011)",
    )
    g.add_argument(
        "--convention",
        choices=["iso", "paper"],
        default="iso",
        help="PSD convention: iso = ISO 8608 one-sided (default); paper = 2x, as Eq. 31",
    )


def _suspension(args) -> HydropneumaticSuspension:
    common = dict(
        sprung_mass=args.sprung_mass,
        unsprung_mass=args.unsprung_mass,
        tire_stiffness=args.tire_stiffness,
        piston_area=args.piston_area,
        gas_volume=args.gas_volume,
        polytropic_index=args.polytropic_index,
        friction_force=args.friction,
        gravity=args.gravity,
    )
    if args.orifice_area is not None:
        return HydropneumaticSuspension.from_orifice(
            orifice_area=args.orifice_area, oil_density=args.oil_density, **common
        )
    r = HydropneumaticSuspension.paper().hydraulic_damping
    return HydropneumaticSuspension(
        hydraulic_damping=r if args.hydraulic_damping is None else args.hydraulic_damping,
        **common,
    )


def _road(args) -> ISO8608Road:
    return ISO8608Road(
        road_class=args.road_class,
        roughness=args.road_roughness,
        speed=args.speed,
        model=args.road_model,
        cutoff=args.cutoff,
        convention=args.convention,
    )


def _report(res) -> str:
    s, d = res.suspension, res.car.dimensionless
    lines = [
        "suspension_tf — statistical linearization of a hydropneumatic quarter car",
        f"road: {res.road.describe()}",
        f"spring: {res.spring}; converged in {res.iterations} Newton iterations, "
        f"relative residual {res.residual:.2e}",
        "",
        "equivalent linear suspension (Eq. 24)",
        f"  damping lambda        {res.equivalent_damping:12.6g} N*s/m   "
        f"(orifice {res.hydraulic_equivalent_damping:.6g}, friction "
        f"{res.friction_equivalent_damping:.6g})",
        f"  stiffness k           {res.equivalent_stiffness:12.6g} N/m     "
        f"(small-deflection k1 = {s.linear_stiffness:.6g})",
        f"  mean deflection m_z2  {res.mean_deflection * 1e3:12.6g} mm",
        f"  damping ratio xi_e    {d.damping_ratio:12.6g}",
        f"  frequency ratio gamma {d.frequency_ratio:12.6g}   "
        f"(body {res.body_frequency / (2 * math.pi):.4g} Hz, "
        f"tire {d.tire_frequency / (2 * math.pi):.4g} Hz)",
        f"  mass ratio mu         {d.mass_ratio:12.6g}",
        "",
        "RMS responses",
    ]
    for name in RESPONSES:
        unit = RESPONSE_UNITS[name]
        lines.append(f"  {name:24s}{res.rms[name]:12.6g} {'' if unit == '1' else unit}")
    lines += [
        "",
        f"static gas pressure p0 = m2 g / A = {s.static_gas_pressure / 1e6:.4g} MPa "
        f"(the paper's Table 2 prints 5 MPa; see docs/errata.md)",
    ]
    return "\n".join(lines)


def _analyze(args) -> int:
    res = linearize(_suspension(args), _road(args), spring=args.spring)
    if args.plots:
        _write_plots(res, args.plots)
    if args.json:
        print(json.dumps(res.as_dict(), indent=2))
    else:
        print(_report(res))
        if args.plots:
            print(f"\nplots written to {args.plots}/")
    return 0


def _write_plots(res, folder):
    import os

    from .plots import bode_plot, psd_plot

    os.makedirs(folder, exist_ok=True)
    bode_plot(res.car).savefig(os.path.join(folder, "bode.png"), dpi=110)
    psd_plot(res.car, res.road).savefig(os.path.join(folder, "psd.png"), dpi=110)


def _simulate(args) -> int:
    from .simulation import simulate

    res = simulate(
        _suspension(args),
        _road(args),
        duration=args.duration,
        dt=args.dt,
        runs=args.runs,
        seed=args.seed,
        transient=args.transient,
        spring=args.spring,
        prediction=args.prediction,
        progress=None if args.progress is None else args.progress == "on",
    )
    if args.plots:
        _write_simulation_plots(res, args)
    if args.json:
        print(json.dumps(res.as_dict(), indent=2))
        return 0
    print(_simulation_report(res, args))
    return 0


def _simulation_report(res, args) -> str:
    lines = [
        "suspension_tf — Monte Carlo of the nonlinear hydropneumatic quarter car",
        f"road: {_road(args).describe()}",
        f"model: {res.spring} gas spring; {res.runs} runs x {res.duration:g} s after a "
        f"{res.transient:g} s transient, dt = {res.dt:g} s, seed {res.seed}; "
        f"{res.steps_per_second:.3g} steps/s",
        f"prediction: {res.prediction_note}",
        "",
        f"  {'response':24s}{'Monte Carlo RMS':>17s}{'std. error':>12s}{'linearized':>12s}"
        f"{'error':>9s}",
    ]
    err = res.relative_error
    for name in RESPONSES:
        unit = RESPONSE_UNITS[name]
        pred = "" if res.prediction is None else f"{res.prediction[name]:12.5g}"
        e = "" if not err else f"{100 * err[name]:+8.2f}%"
        lines.append(
            f"  {name:24s}{res.rms[name]:13.5g} {'' if unit == '1' else unit:5s}"
            f"{res.rms_stderr[name]:10.2g}{pred}{e}"
        )
    pm = res.prediction_mean_deflection
    lines.append(
        f"  {'mean_deflection':24s}{res.mean_deflection:13.5g} m    "
        f"{res.mean_stderr['suspension_deflection']:10.2g}" + ("" if pm is None else f"{pm:12.5g}")
    )
    return "\n".join(lines)


def _write_simulation_plots(res, args):
    import os

    from .plots import monte_carlo_plot, time_history_plot
    from .simulation import time_history

    os.makedirs(args.plots, exist_ok=True)
    monte_carlo_plot(res).savefig(os.path.join(args.plots, "monte_carlo.png"), dpi=110)
    hist = time_history(
        _suspension(args), _road(args), duration=min(args.duration, 10.0), dt=args.dt,
        seed=args.seed, transient=args.transient, spring=args.spring,
    )  # fmt: skip
    time_history_plot(hist).savefig(os.path.join(args.plots, "time_history.png"), dpi=110)


def build_parser() -> argparse.ArgumentParser:
    """The ``suspension-tf`` argument parser."""
    parser = _Parser(
        prog="suspension-tf",
        description="Nonlinear hydropneumatic suspension on an ISO 8608 random road, by "
        "statistical linearization (Zhang, Cao & Ruan 2018). SI units throughout.",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    a = sub.add_parser(
        "analyze",
        help="equivalent linear suspension and RMS responses",
        description="Equivalent linear suspension and RMS responses on the paper's defaults "
        "unless told otherwise.",
    )
    _add_suspension_arguments(a)
    _add_road_arguments(a)
    a.add_argument(
        "--spring",
        choices=["taylor", "gaussian"],
        default="taylor",
        help="taylor: the paper's two-term Taylor gas spring; gaussian: the full gas law",
    )
    a.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
    a.add_argument("--plots", metavar="DIR", help="write bode.png and psd.png to DIR")
    a.set_defaults(func=_analyze)

    s = sub.add_parser(
        "simulate",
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
        help="gas spring simulated: exact gas law (default) or its two-term Taylor series",
    )
    s.add_argument(
        "--prediction",
        choices=["taylor", "gaussian"],
        default="taylor",
        help="spring of the linearization shown beside the Monte Carlo values",
    )
    s.add_argument("--runs", type=int, default=16, help="independent runs (>= 2; default 16)")
    s.add_argument(
        "--duration", type=float, default=60.0, help="recorded length of each run, s (default 60)"
    )
    s.add_argument("--dt", type=float, default=1e-3, help="time step, s (default 0.001)")
    s.add_argument("--seed", type=int, default=0, help="root seed, a non-negative integer")
    s.add_argument(
        "--transient", type=float, default=5.0, help="discarded start of each run, s (default 5)"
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
        help="print one JSON object (SI units): rms, rms_stderr, mean_deflection, ...",
    )
    s.add_argument("--plots", metavar="DIR", help="write monte_carlo.png and time_history.png")
    s.set_defaults(func=_simulate)
    return parser


def main(argv=None) -> int:
    """Entry point of ``suspension-tf``; returns the exit code."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        return args.func(args)
    except _UsageError as exc:
        print(f"suspension-tf: error: {exc}", file=sys.stderr)
        return 2
    except (SuspensionTFError, ValueError, OSError) as exc:
        msg = " ".join(str(exc).split())
        print(f"suspension-tf: error: {msg}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
