"""Regenerate docs/validation.md: the linearizations against Monte Carlo on the validation grid.

Run:  python docs/make_validation.py > docs/validation.md
Reads docs/validation_grid.json (made by docs/make_validation_grid.py: the Monte Carlo
reference values and their standard errors) and computes the predictions of both closures
here, so that a change of the linearization shows in the table at once.
"""

from __future__ import annotations

import json
import pathlib
import sys
import warnings

import suspension_tf as st
from suspension_tf.linear.quarter_car import RESPONSES
from suspension_tf.linearization.validity import DOCUMENTED_ACCURACY, THRESHOLDS

sys.path.insert(0, str(pathlib.Path(__file__).parent))  # make_strut_validation, beside this

GRID = pathlib.Path(__file__).with_name("validation_grid.json")
SHORT = {
    "body_acceleration": "body acc.",
    "suspension_deflection": "susp. defl.",
    "suspension_velocity": "susp. vel.",
    "tire_deflection": "tire defl.",
    "relative_dynamic_load": "dyn. load",
}
LIFT = 1e-3  # the tire-lift-off threshold of suspension_tf.linearization.validity
CLOSURES = (("gaussian", "taylor"), ("gaussian", "gaussian"), ("fitted", "gaussian"),
            ("fitted", "taylor"))  # fmt: skip
SHIPPED = {"gaussian": ("gaussian", "taylor"), "fitted": ("fitted", "gaussian")}
"""Each closure with its default spring (suspension_tf.linearization.closure.default_spring)."""


def label(key):
    closure, spring = key
    default = SHIPPED[closure] == key
    if default:
        return closure
    return f"{closure} ({'gas law' if spring == 'gaussian' else 'Taylor spring'})"


def design(row):
    inp = row["inputs"]
    susp = st.HydropneumaticSuspension.paper(
        **{k: v for k, v in inp.items() if k not in ("road_class", "speed")}
    )
    return susp, st.ISO8608Road(inp["road_class"], speed=inp["speed"])


def predictions(row):
    susp, road = design(row)
    out = {}
    for closure, spring in CLOSURES:
        try:
            res = st.linearize(susp, road, spring=spring, closure=closure)
        except st.LinearizationError as exc:
            out[(closure, spring)] = type(exc).__name__
            continue
        out[(closure, spring)] = res
    return out


def comparison(summary, se):
    """(cases closer, list of cases farther by over 2 SE, cases) of the shipped closures."""
    ng, g = summary[SHIPPED["fitted"]], summary[SHIPPED["gaussian"]]
    better, worse, total = 0, [], 0
    for n in RESPONSES:
        gauss = dict(g[n])
        for i, e in ng[n]:
            if i not in gauss:
                continue
            total += 1
            better += abs(e) < abs(gauss[i])
            if abs(e) > abs(gauss[i]) + 2 * se[i][n]:
                worse.append(f"design {i} {SHORT[n]} ({gauss[i]:+.2f} → {e:+.2f} %)")
    return better, worse, total


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    grid = json.loads(GRID.read_text(encoding="utf-8"))
    rows = [r for r in grid["designs"] if r["status"] == "ok"]
    preds = [predictions(r) for r in rows]
    valid = [r["lift_off_fraction"] <= LIFT for r in rows]

    print("# Statistical linearization against Monte Carlo\n")
    print(
        f"Made by `python docs/make_validation.py` (suspension_tf {st.__version__}) from "
        f"`docs/validation_grid.json`, which `python docs/make_validation_grid.py` made "
        f"(suspension_tf {grid['suspension_tf']}, Python {grid['python']}).\n"
    )
    worst_se = max(r["rms_stderr"][n] / r["rms"][n] for r in rows for n in RESPONSES)
    dt_worst = max(abs(v) for r in rows for v in r["dt_check"].values())
    n_lift = len(rows) - sum(valid)
    print(
        f"**The grid.** {len(grid['designs'])} designs: the paper's vehicle (design 0) and 32 "
        "from a Latin hypercube over ISO 8608 classes B to E, speed 10-30 m/s, orifice R from "
        "half to twice the paper's, Coulomb friction 0-1000 N, gas volume 0.6-1.5 times the "
        "paper's, sprung and unsprung mass each ±30 %. Monte Carlo of the nonlinear model with "
        f"the exact gas law: {grid['runs']} runs (512 where needed) × {grid['duration']:g} s "
        f"after a {grid['transient']:g} s transient; the largest standard error of any RMS is "
        f"{100 * worst_se:.3f} %. Integrator: the same road paths at dt and dt/2 differ by at "
        f"most {100 * dt_worst:.3f} % in any RMS. {n_lift} designs lift the tire off the road "
        f"more than {100 * LIFT:g} % of the time in the simulation (the linear tire of the "
        "model then pulls the wheel down; marked *lift* below): they are outside the model and "
        "out of the accuracy figures, as the accuracy goal sets.\n"
    )
    print(
        "**The closures.** *gaussian*: the paper's method (Taylor spring; with the full gas law "
        'as a check). *fitted*: `closure="fitted"` with its default spring, the '
        "full gas law (`suspension_tf.linearization.closure`: coefficients for the actual distributions of "
        "the deflection velocity and the deflection, fitted to a separate training grid, "
        "`docs/make_closure_fit.py`); with the Taylor spring as a check. Entries: linearized / "
        "Monte Carlo − 1 in %, and the Monte Carlo standard error of each response in the "
        "header row of the design.\n"
    )

    summary = {(c, s): {n: [] for n in (*RESPONSES, "mean")} for c, s in CLOSURES}
    se = {}
    print("| # | design | response: | " + " | ".join(SHORT.values()) + " | mean defl. |")
    print("|---|---|---|" + "---|" * (len(RESPONSES) + 1))
    for i, (r, p, ok) in enumerate(zip(rows, preds, valid)):
        inp = r["inputs"]
        text = (f"{inp['road_class']}, {inp['speed']:.0f} m/s, R {inp['hydraulic_damping']:.3g}, "
                 f"Ff {inp['friction_force']:.0f} N, V0 {1e3 * inp['gas_volume']:.2f} L"
                 + ("" if ok else " *lift*"))  # fmt: skip
        ses = " | ".join(f"±{100 * r['rms_stderr'][n] / r['rms'][n]:.2f}" for n in RESPONSES)
        mse = 100 * r["mean_deflection_stderr"] / abs(r["mean_deflection"])
        print(f"| {i} | {text} | Monte Carlo SE | {ses} | ±{mse:.2f} |")
        for key in CLOSURES:
            res = p[key]
            name = label(key)
            if isinstance(res, str):
                print(f"| | | {name} | {res} |" + " |" * len(RESPONSES))
                continue
            errs = [100 * (res.rms[n] / r["rms"][n] - 1) for n in RESPONSES]
            merr = 100 * (res.mean_deflection / r["mean_deflection"] - 1)
            if ok:
                for n, e in zip(RESPONSES, errs):
                    summary[key][n].append((i, e))
                summary[key]["mean"].append((i, merr))
                se[i] = {n: 100 * r["rms_stderr"][n] / r["rms"][n] for n in RESPONSES}
            print(f"| | | {name} | " + " | ".join(f"{e:+.2f}" for e in errs) + f" | {merr:+.1f} |")

    print(f"\n## Worst errors on the {sum(valid)} designs with the tire on the road\n")
    print("| closure | " + " | ".join(SHORT.values()) + " | mean defl. |")
    print("|---|" + "---|" * (len(RESPONSES) + 1))
    worst = {}
    for key in CLOSURES:
        w = {n: max(abs(e) for _, e in v) for n, v in summary[key].items() if v}
        worst[key] = w
        name = label(key)
        print(f"| {name} | " + " | ".join(f"{w[n]:.2f} %" for n in RESPONSES)
              + f" | {w['mean']:.1f} % |")  # fmt: skip
    ng = worst[SHIPPED["fitted"]]
    met_rms = all(ng[n] <= 2.0 for n in RESPONSES)
    met_mean = ng["mean"] <= 5.0
    failing = [SHORT[n] for n in RESPONSES if ng[n] > 2.0]
    print()
    if met_rms and met_mean:
        print("**The accuracy goal is met on this grid**: every RMS of the non-Gaussian closure "
              "within 2 % of the Monte Carlo and the mean deflection within 5 %.")  # fmt: skip
    else:
        print("**The accuracy goal (every RMS within 2 %, the mean deflection within 5 %) is "
              "not met everywhere**: the non-Gaussian closure exceeds it for "
              + ", ".join(failing + ([] if met_mean else ["the mean deflection"]))
              + ".")  # fmt: skip
        misses = [(i, n, e) for n in RESPONSES for i, e in summary[SHIPPED["fitted"]][n]
                  if abs(e) > 2.0]  # fmt: skip
        misses += [(i, "mean", e) for i, e in summary[SHIPPED["fitted"]]["mean"]
                   if abs(e) > 5.0]  # fmt: skip
        designs = sorted({i for i, _, _ in misses})
        print(f"It is met on {sum(valid) - len(designs)} of the {sum(valid)} designs; the misses: "
              + "; ".join(f"design {i} {SHORT.get(n, 'mean defl.')} {e:+.2f} % (standard error "
                          f"{se[i][n] if n in se[i] else float('nan'):.2f} %)"
                          for i, n, e in misses) + ".")  # fmt: skip
    better, worse, total = comparison(summary, se)
    print(f"\nAgainst the paper's closure, on the {sum(valid)} designs with the tire on the road "
          f"and the five RMS responses: the non-Gaussian closure is closer to the Monte Carlo "
          f"in {better} of {total} cases, and farther by more than two standard errors in "
          f"{len(worse)}" + (": " + ", ".join(worse) if worse else "") + ".")  # fmt: skip
    g = worst[("gaussian", "taylor")]
    kurt = [(r["moments"]["velocity_kurtosis"], r["inputs"]["friction_force"])
            for r, ok in zip(rows, valid) if ok]  # fmt: skip
    flat = [k for k, _ in kurt if k < 3.0]
    peaked = [(k, f) for k, f in kurt if k >= 3.0]
    tail = ""
    if peaked:
        tail = (f"; the other {len(peaked)}, kurtosis up to {max(k for k, _ in peaked):.2f}, have "
                f"Coulomb friction of {min(f for _, f in peaked):.0f} N or more, which piles the "
                "velocity up near zero")  # fmt: skip
    print(
        f"\nThe Gaussian method's deflection and velocity errors (up to "
        f"{g['suspension_deflection']:.1f} % and {g['suspension_velocity']:.1f} %) come from its "
        "assumption of a Gaussian deflection velocity. The simulated velocity is flatter than "
        f"Gaussian on {len(flat)} of the {len(kurt)} designs (kurtosis {min(flat):.2f} to "
        f"{max(flat):.2f}){tail}. Where it is flatter, E|ż2|³ is smaller than the Gaussian "
        "value that sets λ2, and the linear system is overdamped. The full gas law moves the "
        "Gaussian closure's predictions by little: the spring is not the cause of that error.\n"
    )
    print("The accuracy the code claims (`suspension_tf.linearization.validity.DOCUMENTED_ACCURACY`, used by "
          "`simulate`'s `prediction-disagrees` warning) against these worst errors:\n")  # fmt: skip
    print("| closure | " + " | ".join(SHORT.values()) + " |")
    print("|---|" + "---|" * len(RESPONSES))
    for closure, key in SHIPPED.items():
        acc = DOCUMENTED_ACCURACY[closure]
        w = worst[key]
        cells = [f"±{100 * acc[n]:g} % ({'holds' if w[n] <= 100 * acc[n] else 'VIOLATED'})"
                 for n in RESPONSES]  # fmt: skip
        print(f"| {closure} | " + " | ".join(cells) + " |")
    print("\nThe closures tried on the way to the shipped one, and what each achieved: "
          "[closure-candidates.md](closure-candidates.md).")  # fmt: skip
    struts()
    from vehicle_tables import test_grid, tires, vehicles

    test_grid()
    tires()
    vehicles()


STRUTS = pathlib.Path(__file__).with_name("strut_validation.json")


def struts():
    """The real struts (check valves, bump stops) against docs/strut_validation.json."""
    from make_strut_validation import suspension_of

    data = json.loads(STRUTS.read_text(encoding="utf-8"))
    rows = data["designs"]
    print("\n## Real struts: asymmetric orifice and bump stops\n")
    print(f"Made from `docs/strut_validation.json` (`python docs/make_strut_validation.py`, "
          f"suspension_tf {data['suspension_tf']}): the paper's vehicle at 20 m/s on classes C "
          f"and D; {data['runs']} runs × {data['duration']:g} s of the nonlinear model with the "
          "exact gas law. *Asymmetric*: Rr/Rc from 1 to 4 at the mean coefficient "
          "(Rc + Rr)/2 = R of the paper. *Stops*: linear bump stops of stiffness 10 k1 at "
          "clearances of 1.5 to 4 σz (σz of the stop-free linearization) in both directions. "
          "The linearization is the Gaussian one (the non-Gaussian closure is fitted to the "
          "paper's strut and refuses these), with the Taylor spring and with the full gas law. "
          "Entries: linearized / Monte Carlo − 1 in %; the stop columns give the fraction of "
          "time on either stop, Monte Carlo then linearized.\n")  # fmt: skip
    print("| # | strut | road | | " + " | ".join(SHORT.values())
          + " | mean defl. | on the stops (MC / lin.) |")  # fmt: skip
    print("|---|---|---|---|" + "---|" * (len(RESPONSES) + 2))
    base_mean = {}
    found = []
    for i, d in enumerate(rows):
        s, road = suspension_of(d), st.ISO8608Road(d["road_class"], speed=20.0)
        what = (f"Rr/Rc = {d['ratio']:g}" if d["kind"] == "asymmetric"
                else f"stops at ±{d['clearance_sigmas']:g} σz "
                     f"({1e3 * d['bump_stop_compression']:.1f} mm)")  # fmt: skip
        ses = " | ".join(f"±{100 * d['rms_stderr'][n] / d['rms'][n]:.2f}" for n in RESPONSES)
        mse = 100 * d["mean_deflection_stderr"] / abs(d["mean_deflection"])
        ev = d["events"]
        stops = ""
        if d["kind"] == "stops":
            stops = (f"{100 * ev['bump_stop_contact_fraction']:.3g} % "
                     f"(±{100 * d['events_stderr']['bump_stop_contact_fraction']:.2g})")  # fmt: skip
        print(f"| {i} | {what} | {d['road_class']} | Monte Carlo SE | {ses} | ±{mse:.2f} | "
              f"{stops} |")  # fmt: skip
        for spring in ("taylor", "gaussian"):
            res = st.linearize(s, road, spring=spring)
            errs = {n: 100 * (res.rms[n] / d["rms"][n] - 1) for n in RESPONSES}
            merr = 100 * (res.mean_deflection / d["mean_deflection"] - 1)
            lin = ("" if res.bump_stop_contact_fraction is None
                   else f"{100 * res.bump_stop_contact_fraction:.3g} %")  # fmt: skip
            name = "Gaussian, Taylor spring" if spring == "taylor" else "Gaussian, gas law"
            print(f"| | | | {name} | " + " | ".join(f"{e:+.2f}" for e in errs.values())
                  + f" | {merr:+.1f} | {lin} |")  # fmt: skip
            found.append((d, spring, errs, merr, res))
            if d["kind"] == "asymmetric" and d["ratio"] == 1.0:
                base_mean[(d["road_class"], spring)] = (d["mean_deflection"], res.mean_deflection)
    # the jacking: the mean-deflection shift from Rr/Rc = 1, simulated and predicted
    print("\nThe mean-deflection shift that the asymmetry causes (from the same road with "
          "Rr/Rc = 1), Monte Carlo against the gas-law linearization:\n")  # fmt: skip
    print("| road | Rr/Rc | shift, Monte Carlo (mm) | shift, linearized (mm) | error |")
    print("|---|---|---|---|---|")
    over = []
    for d, spring, _, _, res in found:
        if d["kind"] != "asymmetric" or d["ratio"] == 1.0 or spring != "gaussian":
            continue
        mc0, lin0 = base_mean[(d["road_class"], spring)]
        mc_shift, lin_shift = d["mean_deflection"] - mc0, res.mean_deflection - lin0
        over.append(100 * (lin_shift / mc_shift - 1))
        print(f"| {d['road_class']} | {d['ratio']:g} | {1e3 * mc_shift:.3f} | "
              f"{1e3 * lin_shift:.3f} | {over[-1]:+.1f} % |")  # fmt: skip
    asym = [(d, e) for d, sp, e, _, _ in found if d["kind"] == "asymmetric" and sp == "gaussian"]
    worst4 = max(abs(e["suspension_deflection"]) for d, e in asym if d["ratio"] == 4.0)
    worst1 = max(abs(e["suspension_deflection"]) for d, e in asym if d["ratio"] == 1.0)
    stops = [(d, e) for d, sp, e, _, _ in found if d["kind"] == "stops" and sp == "gaussian"]

    def worst_ratio(r, n):
        return max(abs(e[n]) for d, e in asym if d["ratio"] == r)

    acc1, acc4 = worst_ratio(1.0, "body_acceleration"), worst_ratio(4.0, "body_acceleration")
    tire1, tire4 = (worst_ratio(1.0, "relative_dynamic_load"),
                    worst_ratio(4.0, "relative_dynamic_load"))  # fmt: skip
    warned = sorted({d["clearance_sigmas"] for d, sp, _, _, res in found
                     if d["kind"] == "stops" and sp == "gaussian"
                     and "bump-stop-contact" in [w.code for w in res.warnings]})  # fmt: skip
    flagged = " and ".join(f"{c:g}" for c in warned) or "no clearance"

    free = {d["road_class"]: e for d, e in asym if d["ratio"] == 1.0}
    far = max(abs(e[n] - free[d["road_class"]][n]) for d, e in stops
              if d["clearance_sigmas"] >= 3.0 for n in RESPONSES)  # fmt: skip

    def worst_at(c, n):
        return max(abs(e[n]) for d, e in stops if d["clearance_sigmas"] == c)

    print(f"\n**Where the Gaussian linearization stops being useful.** *Asymmetric orifice*: "
          f"the deflection error grows from {worst1:.1f} % at Rr/Rc = 1 (the paper's strut) to "
          f"{worst4:.1f} % at 4, and the jacking (the shift of the mean deflection) is "
          f"overstated by {min(over):.0f} to {max(over):.0f} %: the Gaussian velocity's mean "
          "force (Rc − Rr) σ²/2 is too large for the real, flatter velocity. The body "
          f"acceleration's error is {acc1:.1f} % at Rr/Rc = 1 and at most {acc4:.1f} % at 4; "
          "the tire load's, "
          f"{tire1:.1f} % and {tire4:.1f} %. The tool warns (`damping-asymmetry`) from Rr/Rc = "
          f"{THRESHOLDS['damping-asymmetry']:g}. *Bump stops*: at 3 and 4 σz the "
          f"errors are within {far:.2f} % of the stop-free strut's; at 2 σz the body "
          "acceleration is "
          f"{worst_at(2.0, 'body_acceleration'):.1f} % off and at 1.5 σz "
          f"{worst_at(1.5, 'body_acceleration'):.1f} % (tire load "
          f"{worst_at(1.5, 'relative_dynamic_load'):.1f} %), with the time on the stops "
          "underestimated: there the response is far from Gaussian. The tool warns "
          f"(`bump-stop-contact`) when the stops take more than "
          f"{100 * THRESHOLDS['bump-stop-contact']:g} % of the time, which here "
          f"flags the designs with stops at {flagged} σz.")  # fmt: skip
    chk = data["dt_check"]
    worst_dt = max(abs(v) for v in chk["relative_difference"].values())
    print(f"\nIntegrator: on the stiffest design (stops at ±{chk['design']['clearance_sigmas']:g} "
          f"σz, class {chk['design']['road_class']}) halving dt changes no RMS by more than "
          f"{100 * worst_dt:.2f} %.")  # fmt: skip


if __name__ == "__main__":
    main()
